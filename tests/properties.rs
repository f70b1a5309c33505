//! Property tests of the fit: interpolation, continuity and end conditions over random
//! point sets of 2..500 points at scales from 1e-6 to 1e7, for every parameterization and
//! end condition.

use proptest::prelude::*;
use splinefig::{EndCondition, FitOptions, Parameterization, fit::fit_curve, input::Curve};

#[derive(Clone, Debug)]
struct Case {
    points: Vec<[f64; 3]>,
    t: Vec<f64>,
    dim: usize,
    scale: f64,
    param: Parameterization,
    end: EndCondition,
}

fn case() -> impl Strategy<Value = Case> {
    (
        2usize..500,
        -6i32..=7,
        prop_oneof![Just(2usize), Just(3usize)],
        0usize..4,
        0usize..4,
        any::<u64>(),
    )
        .prop_map(|(n, exp, dim, which_param, e, seed)| {
            let scale = 10f64.powi(exp);
            // End tangents on the scale of the parametric speed |dP/dt| of each parameterization.
            let speed = match which_param {
                1 => 1.0,
                2 => scale.sqrt(),
                _ => scale,
            };
            // A deterministic random walk from the seed (xorshift), offset from the origin.
            let mut s = seed | 1;
            let mut next = move || {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            };
            let end = match e {
                0 => EndCondition::Natural,
                1 => EndCondition::NotAKnot,
                2 => {
                    // 2D tangents have no z (NaN: not given).
                    let z = |v: f64| if dim == 2 { f64::NAN } else { v };
                    EndCondition::Clamped {
                        start: [next() * speed, next() * speed, z(next() * speed)],
                        end: [next() * speed, next() * speed, z(next() * speed)],
                    }
                }
                _ => EndCondition::Periodic,
            };
            let n = if end == EndCondition::Periodic {
                n.max(3)
            } else {
                n
            };
            let mut p = [
                next() * 3.0 * scale,
                next() * 3.0 * scale,
                next() * 3.0 * scale,
            ];
            let mut points = Vec::with_capacity(n);
            let mut t = Vec::with_capacity(n);
            let mut tv = next() * 10.0;
            for _ in 0..n {
                points.push(if dim == 2 { [p[0], p[1], 0.0] } else { p });
                t.push(tv);
                for v in p.iter_mut() {
                    *v += next() * scale;
                }
                tv += 0.05 + next().abs() * 3.0;
            }
            let param = [
                Parameterization::Uniform,
                Parameterization::ChordLength,
                Parameterization::Centripetal,
                Parameterization::Column,
            ][which_param];
            if end == EndCondition::Periodic && param == Parameterization::Column {
                // The period comes from a last row that repeats the first point.
                points.push(points[0]);
                t.push(tv);
            }
            Case {
                points,
                t,
                dim,
                scale,
                param,
                end,
            }
        })
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn fits_interpolate_are_c2_and_meet_their_end_conditions(c in case()) {
        let curve = Curve {
            name: None,
            points: c.points.clone(),
            dim: c.dim,
            t: Some(c.t.clone()),
            labels: None,
            lines: (1..=c.points.len()).collect(),
            ..Curve::default()
        };
        let options = FitOptions { parameterization: c.param, end_condition: c.end, ..FitOptions::default() };
        let fitted = fit_curve(&curve, "random", options).unwrap();
        let s = &fitted.spline;
        let n = s.segment_count();
        let closed = c.end == EndCondition::Periodic;
        let repeats_first = closed && c.param == Parameterization::Column;
        prop_assert_eq!(n, if closed && !repeats_first { c.points.len() } else { c.points.len() - 1 });
        let segs: Vec<_> = s.segments().collect();
        let tol_pos = 1e-9 * c.scale.max(max_abs(c.points.iter().flat_map(|p| p.iter().copied())) * 1e-7);

        // Interpolation: every segment starts at its point and ends at the next one.
        for (i, g) in segs.iter().enumerate() {
            let p0 = c.points[i];
            let p1 = c.points[(i + 1) % c.points.len()];
            let end = g.eval_local(g.h());
            for k in 0..c.dim {
                prop_assert_eq!(g.d[k], p0[k]);
                prop_assert!((end[k] - p1[k]).abs() <= tol_pos, "segment {} end {} vs {}", i, end[k], p1[k]);
            }
        }

        // Continuity of P' and P'' at interior knots (and across the seam when closed).
        let d1 = max_abs(segs.iter().flat_map(|g| g.deriv_local(0.0)));
        let d2 = max_abs(segs.iter().flat_map(|g| g.deriv2_local(0.0)))
            .max(max_abs(segs.iter().flat_map(|g| g.deriv2_local(g.h()))));
        let joints = if closed { n } else { n - 1 };
        for j in 0..joints {
            let (l, r) = (&segs[j], &segs[(j + 1) % n]);
            let (dl, dr) = (l.deriv_local(l.h()), r.deriv_local(0.0));
            let (sl, sr) = (l.deriv2_local(l.h()), r.deriv2_local(0.0));
            for k in 0..c.dim {
                prop_assert!((dl[k] - dr[k]).abs() <= 1e-9 * d1.max(1e-300), "P' jump {} at joint {}", dl[k] - dr[k], j);
                prop_assert!((sl[k] - sr[k]).abs() <= 1e-8 * d2.max(1e-300), "P'' jump {} at joint {}", sl[k] - sr[k], j);
            }
        }

        // End conditions.
        let first = &segs[0];
        let last = &segs[n - 1];
        match c.end {
            EndCondition::Natural => {
                for k in 0..c.dim {
                    prop_assert!(first.deriv2_local(0.0)[k].abs() <= 1e-9 * d2);
                    prop_assert!(last.deriv2_local(last.h())[k].abs() <= 1e-9 * d2.max(1e-300));
                }
            }
            EndCondition::NotAKnot if n >= 3 => {
                let a = max_abs(segs.iter().flat_map(|g| g.a));
                for k in 0..c.dim {
                    prop_assert!((segs[0].a[k] - segs[1].a[k]).abs() <= 1e-8 * a.max(1e-300));
                    prop_assert!((segs[n - 2].a[k] - segs[n - 1].a[k]).abs() <= 1e-8 * a.max(1e-300));
                }
            }
            EndCondition::NotAKnot if n == 2 => {
                for k in 0..c.dim {
                    prop_assert!(segs[0].a[k].abs() <= 1e-9 * d2.max(1e-300) / segs[0].h());
                }
            }
            EndCondition::NotAKnot => {
                for k in 0..c.dim {
                    prop_assert_eq!(segs[0].a[k], 0.0);
                    prop_assert_eq!(segs[0].b[k], 0.0);
                }
            }
            EndCondition::Clamped { start, end } => {
                let (ds, de) = (first.deriv_local(0.0), last.deriv_local(last.h()));
                for k in 0..c.dim {
                    prop_assert!((ds[k] - start[k]).abs() <= 1e-9 * d1.max(start[k].abs()));
                    prop_assert!((de[k] - end[k]).abs() <= 1e-9 * d1.max(end[k].abs()));
                }
            }
            EndCondition::Periodic => {} // the seam is checked with the joints above
        }
    }
}
