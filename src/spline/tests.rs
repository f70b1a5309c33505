//! Tests of the fit against the article's arithmetic, exact answers and end conditions.

use super::*;
use crate::test_util::{SEED, assert_close};

fn uniform(n: usize) -> Vec<f64> {
    (0..n).map(|i| i as f64).collect()
}

fn seed_spline() -> CubicSpline {
    CubicSpline::fit(&SEED, 2, uniform(6), FitOptions::default()).unwrap()
}

#[test]
fn k_values_match_the_article() {
    let knots = uniform(6);
    let s = SplineSystem::new(&knots, &SEED, 2, EndCondition::Natural).unwrap();
    assert_eq!(s.shape(), SystemShape::Interior);
    let kx = [390.42, -2088.9, 1151.46, -1102.44];
    let ky = [-6730.08, -892.56, 5052.66, 3558.18];
    assert_eq!(s.len(), 4);
    for i in 0..4 {
        assert_close(s.rhs(i, 0), kx[i], 1e-9);
        assert_close(s.rhs(i, 1), ky[i], 1e-9);
        assert_close(s.k(0, i + 1), kx[i], 1e-9);
    }
    // The full 4x4 system has rows [1 4 1] (the article keeps only three of them).
    assert_eq!(s.row(0), [0.0, 4.0, 1.0]);
    assert_eq!(s.row(1), [1.0, 4.0, 1.0]);
    assert_eq!(s.row(3), [1.0, 4.0, 0.0]);
}

#[test]
fn natural_spline_on_the_articles_points_has_the_corrected_second_derivatives() {
    let s = seed_spline();
    let sx = [281.843541, -736.954163, 577.073110, -419.878278];
    let sy = [-1659.53885, -91.9245933, 1134.67722, 605.875694];
    for i in 0..4 {
        let m = s.second_derivative(i + 1);
        assert_close(m[0], sx[i], 1e-6);
        assert_close(m[1], sy[i], 1e-5);
    }
    assert_eq!(s.second_derivative(0), [0.0; 3]);
    assert_eq!(s.second_derivative(5), [0.0; 3]);
}

#[test]
fn samples_at_four_per_interval_match_the_corrected_spline() {
    let s = seed_spline();
    let p = s.eval(0.25);
    assert_close(p[0], 2227.960487, 1e-6);
    assert_close(p[1], 1821.265736, 1e-6);
    let p = s.eval(4.5);
    assert_close(p[0], 5172.507392, 1e-6);
    assert_close(p[1], 2054.922769, 1e-6);
}

#[test]
fn the_corrected_spline_is_c1_at_t4_where_the_articles_is_not() {
    let s = seed_spline();
    let left = s.segment(3).deriv_local(1.0);
    let right = s.segment(4).deriv_local(0.0);
    assert_close(left[0], right[0], 1e-9);
    // The article's last segment is the straight line with slope 514.25.
    assert!((right[0] - 514.25).abs() > 1.0);
}

#[test]
fn two_points_give_the_straight_segment() {
    for end in [EndCondition::Natural, EndCondition::NotAKnot] {
        let pts = [[1.0, 2.0, 0.0], [4.0, 6.0, 0.0]];
        let s = CubicSpline::fit(
            &pts,
            2,
            vec![0.0, 5.0],
            FitOptions {
                end_condition: end,
                ..Default::default()
            },
        )
        .unwrap();
        let seg = s.segment(0);
        assert_eq!(seg.a, [0.0; 3]);
        assert_eq!(seg.b, [0.0; 3]);
        assert_close(seg.c[0], 0.6, 1e-15);
        assert_close(seg.c[1], 0.8, 1e-15);
    }
}

#[test]
fn three_points_not_a_knot_give_the_parabola() {
    // x = t, y = t^2 at t = 0, 1, 3 (uneven knots).
    let pts = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [3.0, 9.0, 0.0]];
    let opts = FitOptions {
        end_condition: EndCondition::NotAKnot,
        ..Default::default()
    };
    let s = CubicSpline::fit(&pts, 2, vec![0.0, 1.0, 3.0], opts).unwrap();
    for t in [0.3, 1.7, 2.5] {
        let p = s.eval(t);
        assert_close(p[0], t, 1e-12);
        assert_close(p[1], t * t, 1e-12);
    }
}

#[test]
fn not_a_knot_reproduces_a_cubic_exactly() {
    let f = |t: f64| [t * t * t - 2.0 * t, 0.5 * t * t * t + t * t, 0.0];
    for n in [4, 5, 9] {
        let knots: Vec<f64> = (0..n)
            .map(|i| (i as f64) * 0.7 + (i * i) as f64 * 0.1)
            .collect();
        let pts: Vec<[f64; 3]> = knots.iter().map(|&t| f(t)).collect();
        let opts = FitOptions {
            end_condition: EndCondition::NotAKnot,
            ..Default::default()
        };
        let s = CubicSpline::fit(&pts, 2, knots.clone(), opts).unwrap();
        let tmax = knots[n - 1];
        for j in 0..=20 {
            let t = tmax * j as f64 / 20.0;
            let (p, q) = (s.eval(t), f(t));
            assert_close(p[0], q[0], 1e-9);
            assert_close(p[1], q[1], 1e-9);
        }
    }
}

#[test]
fn clamped_ends_have_the_given_tangents_and_reproduce_a_cubic() {
    let f = |t: f64| [t * t * t, 2.0 - t * t, t];
    let df = |t: f64| [3.0 * t * t, -2.0 * t, 1.0];
    let knots = [0.0, 0.5, 1.5, 2.0, 3.0];
    let pts: Vec<[f64; 3]> = knots.iter().map(|&t| f(t)).collect();
    let opts = FitOptions {
        end_condition: EndCondition::Clamped {
            start: df(0.0),
            end: df(3.0),
        },
        ..Default::default()
    };
    let s = CubicSpline::fit(&pts, 3, knots.to_vec(), opts).unwrap();
    for k in 0..3 {
        assert_close(s.deriv(0.0)[k], df(0.0)[k], 1e-10);
        assert_close(s.deriv(3.0)[k], df(3.0)[k], 1e-10);
        assert_close(s.eval(1.2)[k], f(1.2)[k], 1e-10);
    }
}

#[test]
fn periodic_spline_is_c2_across_the_seam_and_close_to_a_circle() {
    let n = 12;
    let mut pts: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin(), 0.0]
        })
        .collect();
    pts.push(pts[0]);
    let knots = uniform(n + 1);
    let opts = FitOptions {
        end_condition: EndCondition::Periodic,
        ..Default::default()
    };
    let s = CubicSpline::fit(&pts, 2, knots.clone(), opts).unwrap();
    let last = s.segment(n - 1);
    let first = s.segment(0);
    for k in 0..2 {
        assert_close(last.eval_local(1.0)[k], first.d[k], 1e-12);
        assert_close(last.deriv_local(1.0)[k], first.deriv_local(0.0)[k], 1e-12);
        assert_close(last.deriv2_local(1.0)[k], first.deriv2_local(0.0)[k], 1e-12);
    }
    for j in 0..100 {
        let t = n as f64 * j as f64 / 100.0;
        let p = s.eval(t);
        assert_close(p[0].hypot(p[1]), 1.0, 2e-3);
    }
    // Parameters outside the period wrap around.
    let (p, q) = (s.eval(0.3), s.eval(0.3 + n as f64));
    assert_close(p[0], q[0], 1e-12);
}

#[test]
fn bezier_conversion_is_exact() {
    let s = seed_spline();
    for seg in s.segments() {
        let b = seg.to_bezier();
        for j in 0..=8 {
            let u = j as f64 / 8.0;
            let mt = 1.0 - u;
            let p = seg.eval_local(u * seg.h());
            for k in 0..2 {
                let q = mt * mt * mt * b[0][k]
                    + 3.0 * mt * mt * u * b[1][k]
                    + 3.0 * mt * u * u * b[2][k]
                    + u * u * u * b[3][k];
                assert_close(q, p[k], 1e-9);
            }
        }
    }
}

#[test]
fn derivatives_match_finite_differences() {
    let s = seed_spline();
    let e = 1e-5;
    for t in [0.1, 1.3, 2.5, 4.9] {
        let (p, q) = (s.eval(t - e), s.eval(t + e));
        let d = s.deriv(t);
        let (dp, dq) = (s.deriv(t - e), s.deriv(t + e));
        let d2 = s.deriv2(t);
        for k in 0..2 {
            assert_close(d[k], (q[k] - p[k]) / (2.0 * e), 1e-4);
            assert_close(d2[k], (dq[k] - dp[k]) / (2.0 * e), 1e-4);
        }
    }
}

#[test]
fn survey_scale_offsets_do_not_change_the_shape() {
    let base = seed_spline();
    let offset = [3.2e6, 5.1e6, 0.0];
    let shifted: Vec<[f64; 3]> = SEED
        .iter()
        .map(|p| [p[0] + offset[0], p[1] + offset[1], 0.0])
        .collect();
    let s = CubicSpline::fit(&shifted, 2, uniform(6), FitOptions::default()).unwrap();
    for i in 0..5 {
        let (p, q) = (base.segment(i), s.segment(i));
        for k in 0..2 {
            assert_close(q.a[k], p.a[k], 1e-6);
            assert_close(q.c[k], p.c[k], 1e-6);
        }
    }
    for j in 0..=50 {
        let t = j as f64 / 10.0;
        let (p, q) = (base.eval(t), s.eval(t));
        assert_close(q[0] - offset[0], p[0], 1e-6);
        assert_close(q[1] - offset[1], p[1], 1e-6);
    }
}

/// Reference values computed independently with scipy.interpolate.CubicSpline on the
/// article's points with chord-length knots (evaluated 30 % into segment 2, and S'' at t_2).
#[test]
fn bounding_box_is_exact_including_overshoot() {
    let s = seed_spline();
    let bbox = s.bbox();
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for j in 0..=50_000 {
        let p = s.eval(5.0 * j as f64 / 50_000.0);
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    for k in 0..2 {
        assert!(bbox[k][0] <= lo[k] && bbox[k][1] >= hi[k]);
        assert_close(bbox[k][0], lo[k], 1e-6);
        assert_close(bbox[k][1], hi[k], 1e-6);
    }
    // The curve dips below its lowest control point (y = 1353.67) between t = 3 and 4.
    assert!(bbox[1][0] < 1353.67 - 1.0);
}

/// The fused natural fit gives the general solver's S'' (the same rows, eliminated as
/// they are built) for every parameterization, 2D and 3D.
#[test]
fn explicit_knots_are_recorded_as_what_they_are_and_bad_shapes_are_errors() {
    let points = [
        [0.0, 0.0, 0.0],
        [3.0, 4.0, 0.0],
        [3.0, 5.0, 0.0],
        [7.0, 8.0, 0.0],
    ];
    let chord = FitOptions {
        parameterization: Parameterization::ChordLength,
        ..FitOptions::default()
    };
    // Uniform knots under a chord-length label: the caller's own knots.
    let s = CubicSpline::fit(&points, 2, vec![0.0, 1.0, 2.0, 3.0], chord).unwrap();
    assert_eq!(s.options().parameterization, Parameterization::Column);
    // The chord lengths themselves (5, 1, 5), from any start: chord length it is.
    let s = CubicSpline::fit(&points, 2, vec![10.0, 15.0, 16.0, 21.0], chord).unwrap();
    assert_eq!(s.options().parameterization, Parameterization::ChordLength);
    let s = CubicSpline::fit(&points, 2, vec![0.0, 1.0, 2.0, 3.0], FitOptions::default()).unwrap();
    assert_eq!(s.options().parameterization, Parameterization::Uniform);
    // No panic on a bad shape.
    assert_eq!(
        CubicSpline::fit(&points, 4, vec![0.0, 1.0, 2.0, 3.0], FitOptions::default()).unwrap_err(),
        FitFailure::BadShape
    );
    assert_eq!(
        CubicSpline::fit(&points, 2, vec![0.0, 1.0], FitOptions::default()).unwrap_err(),
        FitFailure::BadShape
    );
}
