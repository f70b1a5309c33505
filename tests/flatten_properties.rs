//! Property tests of the tessellator on random splines from the fitting core: every
//! chord within tolerance of the true curve (measured on dense samples, not by the
//! flattener's own check), and the vertex count near the optimum and never above Wang's
//! uniform bound.

use proptest::prelude::*;
use splinefig::{
    CubicSpline, EndCondition, FitOptions, Parameterization, fit::fit_curve, flatten::Affine,
    flatten::flatten, input::Curve,
};

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dist_to_chord(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let (ab, ap) = (sub(b, a), sub(p, a));
    let l2 = dot(ab, ab);
    let s = if l2 > 0.0 {
        (dot(ap, ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let d = [ap[0] - s * ab[0], ap[1] - s * ab[1], ap[2] - s * ab[2]];
    dot(d, d).sqrt()
}

/// Independent estimates per segment: the optimal count (fine midpoint quadrature of
/// sqrt(|C' x C''| / |C'|)) and Wang's uniform count.
fn reference_counts(s: &CubicSpline, m: &Affine, tol: f64) -> (f64, f64) {
    let (mut opt, mut wang) = (0.0, 0.0);
    for seg in s.segments() {
        let h = seg.h();
        let d1 = |u: f64| m.apply_linear(seg.deriv_local(u));
        let d2 = |u: f64| m.apply_linear(seg.deriv2_local(u));
        let steps = 2000;
        let mut integral = 0.0;
        for j in 0..steps {
            let u = h * (j as f64 + 0.5) / steps as f64;
            let (a, b) = (d1(u), d2(u));
            let c = [
                a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0],
            ];
            let speed = dot(a, a).sqrt();
            if speed > 0.0 {
                integral += (dot(c, c).sqrt() / speed).sqrt() * h / steps as f64;
            }
        }
        opt += (integral / (8.0 * tol).sqrt()).ceil().max(1.0);
        // C'' over s in [0, 1] is h^2 P''(u); its largest norm is at an end.
        let n2 = |u: f64| {
            let v = d2(u);
            dot(v, v).sqrt() * h * h
        };
        wang += (n2(0.0).max(n2(h)) / (8.0 * tol)).sqrt().ceil().max(1.0);
    }
    (opt, wang)
}

fn random_curve(n: usize, dim: usize, seed: u64, scale: f64) -> Curve {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut p = [0.0f64; 3];
    let points = (0..n)
        .map(|_| {
            for v in p.iter_mut().take(dim) {
                *v += next() * scale;
            }
            p
        })
        .collect();
    Curve {
        name: None,
        points,
        dim,
        t: None,
        labels: None,
        lines: (1..=n).collect(),
        ..Curve::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn flattening_is_within_tolerance_and_near_the_fewest(
        n in 2usize..60,
        dim in 2usize..=3,
        seed in any::<u64>(),
        param in 0usize..3,
        end in 0usize..4,
        tol in prop_oneof![Just(0.01), Just(0.1), Just(1.0)],
        scale in prop_oneof![Just(20.0), Just(200.0)],
    ) {
        let n = if end == 3 { n.max(3) } else { n };
        let curve = random_curve(n, dim, seed, scale);
        let options = FitOptions {
            parameterization: [Parameterization::Uniform, Parameterization::ChordLength, Parameterization::Centripetal][param],
            end_condition: match end {
                0 => EndCondition::Natural,
                1 => EndCondition::NotAKnot,
                // End tangents on the scale of each parameterization's speed |dP/dt|.
                2 => {
                    let speed = [scale, 1.0, scale.sqrt()][param];
                    EndCondition::Clamped { start: [speed, 0.0, 0.0], end: [0.0, speed, 0.0] }
                }
                _ => EndCondition::Periodic,
            },
            ..FitOptions::default()
        };
        let Ok(fitted) = fit_curve(&curve, "random", options) else { return Ok(()) };
        let s = &fitted.spline;
        // 3D curves are projected as the renderer's iso view does (orthographic).
        let m = if dim == 3 {
            let (a, e) = (45f64.to_radians(), 35.264f64.to_radians());
            Affine {
                linear: [
                    [a.cos(), -a.sin(), 0.0],
                    [a.sin() * e.sin(), a.cos() * e.sin(), e.cos()],
                    [0.0, 0.0, 0.0],
                ],
                translation: [800.0, 600.0, 0.0],
            }
        } else {
            Affine { linear: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]], translation: [800.0, 600.0, 0.0] }
        };
        let (line, stats) = flatten(s, &m, tol).unwrap();
        let mut worst = 0.0f64;
        for w in 0..line.len() - 1 {
            let seg = s.segment(line.segment[w + 1] as usize);
            let (t0, t1) = (line.t[w], line.t[w + 1]);
            for j in 0..=48 {
                let t = t0 + (t1 - t0) * j as f64 / 48.0;
                let p = m.apply(seg.eval_local(t - seg.t0));
                worst = worst.max(dist_to_chord(p, line.points[w], line.points[w + 1]));
            }
        }
        prop_assert!(worst <= tol * (1.0 + 1e-9), "deviation {} > {}", worst, tol);
        prop_assert!(stats.max_deviation <= tol * (1.0 + 1e-9) && stats.max_deviation >= worst * (1.0 - 1e-6) - 1e-9 * tol, "reported {} measured {} tol {}", stats.max_deviation, worst, tol);
        prop_assert_eq!(stats.segments, line.len() - 1);
        let (opt, wang) = reference_counts(s, &m, tol);
        let count = (line.len() - 1) as f64;
        prop_assert!(count <= wang, "{} chords > Wang's {}", count, wang);
        // The optimal estimate is asymptotic (chord error ~ kappa ds^2 / 8): it holds once
        // chords turn through small angles, i.e. at a few chords per segment or more, and
        // on spline-like curves: clamped ends with arbitrary tangents can make near-cusps,
        // where the count is only bounded by Wang's (checked above).
        if opt >= 4.0 * s.segment_count() as f64 && end != 2 {
            prop_assert!(count <= (1.15 * opt).ceil(), "{} chords > 1.15 x optimal {}", count, opt);
        }
    }
}

/// Over a fixed set of spline-like curves (random walks through every parameterization and
/// end condition, at three tolerances) the total count is within 1.15x of the optimal
/// estimate, whatever the chords per segment.
#[test]
fn total_count_on_spline_like_data_is_within_1_15_of_optimal() {
    let (mut total, mut optimal, mut uniform) = (0.0, 0.0, 0.0);
    for seed in 1..200u64 {
        for &(tol, scale) in &[(0.01, 20.0), (0.1, 200.0), (1.0, 200.0)] {
            let curve = random_curve(3 + (seed as usize * 7) % 50, 2, seed * 7919, scale);
            let options = FitOptions {
                parameterization: [
                    Parameterization::Uniform,
                    Parameterization::ChordLength,
                    Parameterization::Centripetal,
                ][(seed % 3) as usize],
                end_condition: [
                    EndCondition::Natural,
                    EndCondition::NotAKnot,
                    EndCondition::Periodic,
                ][((seed / 3) % 3) as usize],
                ..FitOptions::default()
            };
            let s = fit_curve(&curve, "r", options).unwrap().spline;
            let (line, _) = flatten(&s, &Affine::IDENTITY, tol).unwrap();
            let (opt, wang) = reference_counts(&s, &Affine::IDENTITY, tol);
            total += (line.len() - 1) as f64;
            optimal += opt;
            uniform += wang;
        }
    }
    assert!(
        total <= 1.15 * optimal,
        "{total} chords vs optimal {optimal}"
    );
    assert!(total < uniform, "{total} chords vs Wang's {uniform}");
}
