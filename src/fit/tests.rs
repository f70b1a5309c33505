//! Tests of fitting a file's curves: merged duplicates, closing, t columns, the fused
//! natural path against the general solver, refitting into used memory.

use super::*;
use crate::input::Curve;
use crate::spline::{EndCondition, FitOptions, Parameterization, SplineSystem};
use crate::test_util::{SEED, assert_close};

fn curve(points: &[[f64; 2]]) -> Curve {
    Curve {
        name: None,
        points: points.iter().map(|p| [p[0], p[1], 0.0]).collect(),
        dim: 2,
        t: None,
        labels: None,
        lines: (1..=points.len()).collect(),
        ..Curve::default()
    }
}

#[test]
fn fit_curve_merges_duplicates_for_chord_length_with_a_warning() {
    let c = curve(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [2.0, 1.0]]);
    let opts = FitOptions {
        parameterization: Parameterization::ChordLength,
        ..Default::default()
    };
    let f = fit_curve(&c, "f.csv", opts).unwrap();
    assert_eq!(f.spline.segment_count(), 2);
    assert_eq!(f.lines, vec![1, 2, 4]);
    assert_eq!(f.warnings.len(), 1);
    assert_eq!(f.warnings[0].line, 3);
    assert_close(f.spline.knots()[2], 1.0 + 2f64.sqrt(), 1e-15);
    // Uniform keeps them.
    let f = fit_curve(&c, "f.csv", FitOptions::default()).unwrap();
    assert_eq!(f.spline.segment_count(), 3);
    assert!(f.warnings.is_empty());
}

#[test]
fn fit_curve_closes_without_doubling_a_repeated_first_point() {
    let opts = FitOptions {
        end_condition: EndCondition::Periodic,
        ..Default::default()
    };
    let open = curve(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    let shut = curve(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]);
    let a = fit_curve(&open, "f", opts).unwrap();
    let b = fit_curve(&shut, "f", opts).unwrap();
    assert_eq!(a.spline.segment_count(), 4);
    assert_eq!(a.spline, b.spline);
    assert_eq!(a.lines, vec![1, 2, 3, 4, 1]);
    let two = curve(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]);
    assert!(matches!(
        fit_curve(&two, "f", opts),
        Err(Error::TooFewPointsForClosed { found: 2, .. })
    ));
}

#[test]
fn fit_curve_rejects_a_decreasing_t_column_naming_the_line() {
    let mut c = curve(&[[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]]);
    c.t = Some(vec![0.0, 2.0, 1.5]);
    c.lines = vec![4, 5, 6];
    let opts = FitOptions {
        parameterization: Parameterization::Column,
        ..Default::default()
    };
    let e = fit_curve(&c, "f.csv", opts).unwrap_err().to_string();
    assert_eq!(
        e,
        "f.csv:6: parameter t must increase strictly: 1.5 follows 2"
    );
}

#[test]
fn chord_length_fits_match_scipy() {
    let cases = [
        (
            EndCondition::Natural,
            [3838.187779572929, 1699.3762455674735],
            [-0.0007168225693228823, -0.000653096711810116],
        ),
        (
            EndCondition::NotAKnot,
            [3838.5650332267696, 1704.5576975891886],
            [-0.0006002580620504141, -0.0007494187001228819],
        ),
        (
            EndCondition::Periodic,
            [3836.5781057886215, 1698.2648034929193],
            [-0.0005389880280091766, -0.0005108039300597888],
        ),
    ];
    let c = Curve {
        name: None,
        points: SEED.to_vec(),
        dim: 2,
        t: None,
        labels: None,
        lines: (2..8).collect(),
        ..Curve::default()
    };
    for (end, at, m2) in cases {
        let opts = FitOptions {
            parameterization: Parameterization::ChordLength,
            end_condition: end,
            ..FitOptions::default()
        };
        let s = fit_curve(&c, "seed.csv", opts).unwrap().spline;
        let g = s.segment(2);
        let p = g.eval_local(0.3 * g.h());
        for k in 0..2 {
            assert_close(p[k], at[k], 1e-9);
            assert_close(s.second_derivative(2)[k], m2[k], 1e-15);
        }
    }
}

#[test]
fn the_fused_natural_fit_equals_the_general_solver() {
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for n in [2usize, 3, 4, 7, 100, 1000] {
        for dim in [2usize, 3] {
            let mut p = [0.0f64; 3];
            let points: Vec<[f64; 3]> = (0..n)
                .map(|_| {
                    for v in p.iter_mut().take(dim) {
                        *v += next() * 10.0;
                    }
                    p
                })
                .collect();
            let curve = Curve::new(points.clone(), dim);
            for param in [
                Parameterization::Uniform,
                Parameterization::ChordLength,
                Parameterization::Centripetal,
            ] {
                let opts = FitOptions {
                    parameterization: param,
                    ..FitOptions::default()
                };
                let fused = fit_curve(&curve, "f", opts).unwrap().spline;
                let system =
                    SplineSystem::new(fused.knots(), &points, dim, EndCondition::Natural).unwrap();
                let general = system.solve().unwrap();
                for i in 0..n {
                    let m = fused.second_derivative(i);
                    for k in 0..dim {
                        let g = general[i * dim + k];
                        assert!(
                            (m[k] - g).abs() <= 1e-12 * (1.0 + g.abs()),
                            "n {n} dim {dim} {param:?} knot {i}: {} vs {g}",
                            m[k]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn refitting_into_used_memory_gives_the_same_spline() {
    let a = Curve::new(SEED.to_vec(), 2);
    let b = Curve::new(SEED.iter().map(|p| [p[1], p[0], 0.0]).collect(), 2);
    for param in [
        Parameterization::Uniform,
        Parameterization::ChordLength,
        Parameterization::Centripetal,
    ] {
        let opts = FitOptions {
            parameterization: param,
            ..FitOptions::default()
        };
        let mut fitted = fit_curve(&a, "a", opts).unwrap();
        refit_curve(&mut fitted, &b, "b", opts).unwrap();
        assert_eq!(fitted.spline, fit_curve(&b, "b", opts).unwrap().spline);
        // Other end conditions take the general path, into the same value.
        let closed = FitOptions {
            end_condition: EndCondition::Periodic,
            ..opts
        };
        refit_curve(&mut fitted, &a, "a", closed).unwrap();
        assert_eq!(fitted.spline, fit_curve(&a, "a", closed).unwrap().spline);
    }
}

/// A planar spline's extents take a shortcut for the segments inside the knots' range
/// (their inner control points made without z): the same extents as the general path
/// gives the same curve fitted in 3D with z = 0, in any direction, and the shortcut's
/// control points are `bezier`'s exactly.
#[test]
fn planar_extents_equal_the_general_path() {
    let mut next = crate::test_util::uniform(11);
    for (n, parameterization) in [
        (2, Parameterization::Uniform),
        (40, Parameterization::Centripetal),
        (5000, Parameterization::ChordLength),
        (9000, Parameterization::Uniform),
    ] {
        let walk = crate::test_util::random_walk(n, 5 + n as u64);
        let opts = FitOptions {
            parameterization,
            ..FitOptions::default()
        };
        let curve = |dim| Curve {
            points: walk.clone(),
            lines: (1..=n).collect(),
            dim,
            ..Curve::default()
        };
        let flat = fit_curve(&curve(2), "flat", opts).unwrap().spline;
        let solid = fit_curve(&curve(3), "solid", opts).unwrap().spline;
        for i in 0..flat.segment_count() {
            let b = flat.bezier(i);
            let [p1, p2] = flat.inner_controls_2d(i);
            assert_eq!([p1, p2], [[b[1][0], b[1][1]], [b[2][0], b[2][1]]], "{i}");
        }
        for _ in 0..20 {
            let dir = |next: &mut dyn FnMut() -> f64| [next() - 0.5, next() - 0.5, next() - 0.5];
            let dirs = [dir(&mut next), dir(&mut next)];
            assert_eq!(flat.ranges_along(dirs), solid.ranges_along(dirs), "{n}");
        }
        let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert_eq!(flat.ranges_along(axes), solid.ranges_along(axes), "{n}");
    }
}
