//! Flattening against the true curve: named hard cases, the fixed mode, arc length.

use super::*;
use crate::spline::{EndCondition, FitOptions, Parameterization};
use crate::test_util::assert_close;

/// The single cubic Bezier `p` as a spline (a 2-point clamped spline is the Hermite cubic).
pub(crate) fn bezier(p: [[f64; 2]; 4]) -> CubicSpline {
    let pts = [[p[0][0], p[0][1], 0.0], [p[3][0], p[3][1], 0.0]];
    let start = [3.0 * (p[1][0] - p[0][0]), 3.0 * (p[1][1] - p[0][1]), 0.0];
    let end = [3.0 * (p[3][0] - p[2][0]), 3.0 * (p[3][1] - p[2][1]), 0.0];
    let opts = FitOptions {
        end_condition: EndCondition::Clamped { start, end },
        ..Default::default()
    };
    CubicSpline::fit(&pts, 2, vec![0.0, 1.0], opts).unwrap()
}

fn dist_to_chord(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab: [f64; 3] = std::array::from_fn(|k| b[k] - a[k]);
    let ap: [f64; 3] = std::array::from_fn(|k| p[k] - a[k]);
    let l2 = dot(ab, ab);
    let s = if l2 > 0.0 {
        (dot(ap, ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    norm(std::array::from_fn(|k| ap[k] - s * ab[k]))
}

/// The largest distance from dense samples of the true (mapped) curve to the chord that
/// covers their parameter: a bound on the Hausdorff distance that does not trust the
/// flattener's own check.
pub(crate) fn measured_deviation(spline: &CubicSpline, m: &Affine, line: &Polyline) -> f64 {
    let mut worst = 0.0f64;
    for w in 0..line.len().saturating_sub(1) {
        let (t0, t1) = (line.t[w], line.t[w + 1]);
        let (a, b) = (line.points[w], line.points[w + 1]);
        let seg = spline.segment(line.segment[w + 1] as usize);
        for j in 0..=64 {
            let t = t0 + (t1 - t0) * j as f64 / 64.0;
            let p = m.apply(seg.eval_local(t - seg.t0));
            worst = worst.max(dist_to_chord(p, a, b));
        }
    }
    worst
}

fn check(spline: &CubicSpline, m: &Affine, tol: f64) -> (Polyline, FlattenStats) {
    let (line, stats) = flatten(spline, m, tol).unwrap();
    let dev = measured_deviation(spline, m, &line);
    assert!(
        dev <= tol * (1.0 + 1e-9),
        "deviation {dev} > tolerance {tol}"
    );
    assert!(stats.max_deviation <= tol * (1.0 + 1e-9));
    assert!(stats.segments <= stats.wang_count, "{stats:?}");
    // Ends are the exact knots.
    assert_eq!(line.points[0], m.apply(spline.point(0)));
    let n = spline.segment_count();
    assert_eq!(line.points[line.len() - 1], m.apply(spline.point(n)));
    (line, stats)
}

#[test]
fn cusp() {
    check(
        &bezier([[0.0, 0.0], [300.0, 300.0], [0.0, 300.0], [300.0, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
}

#[test]
fn loop_curve() {
    check(
        &bezier([[0.0, 0.0], [400.0, 300.0], [-100.0, 300.0], [300.0, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
}

#[test]
fn s_curve_and_near_straight_s_curve() {
    check(
        &bezier([[0.0, 0.0], [100.0, 200.0], [200.0, -200.0], [300.0, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
    check(
        &bezier([[0.0, 0.0], [100.0, 0.5], [200.0, -0.5], [300.0, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
}

#[test]
fn hairpin_of_20000_px() {
    let (_, stats) = check(
        &bezier([[0.0, 0.0], [20000.0, 0.0], [20000.0, 10.0], [0.0, 10.0]]),
        &Affine::IDENTITY,
        0.1,
    );
    assert!(stats.segments > 10);
}

#[test]
fn sub_pixel_and_degenerate_segments() {
    check(
        &bezier([[0.0, 0.0], [0.1, 0.2], [0.2, 0.1], [0.3, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
    let (line, _) = check(&bezier([[5.0, 5.0]; 4]), &Affine::IDENTITY, 0.1);
    assert_eq!(line.len(), 2);
    // Collinear control points that double back along the line.
    check(
        &bezier([[0.0, 0.0], [300.0, 0.0], [-100.0, 0.0], [100.0, 0.0]]),
        &Affine::IDENTITY,
        0.1,
    );
}

#[test]
fn huge_offset() {
    let m = Affine {
        linear: [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 0.0]],
        translation: [-1.0e6, 1.0e6, 0.0],
    };
    let base = 1.0e6;
    check(
        &bezier([
            [base, base],
            [base + 300.0, base + 100.0],
            [base - 50.0, base + 300.0],
            [base + 200.0, base + 250.0],
        ]),
        &m,
        0.1,
    );
}

#[test]
fn straight_chords_have_one_segment() {
    let (line, stats) = check(
        &bezier([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]),
        &Affine::IDENTITY,
        0.01,
    );
    assert_eq!(line.len(), 2);
    assert_eq!(stats.wang_count, 1);
}

#[test]
fn a_circle_needs_about_the_optimal_count() {
    // A periodic spline through 64 points of a circle of radius 500 px.
    let pts: Vec<[f64; 3]> = (0..=64)
        .map(|i| {
            let a = std::f64::consts::TAU * (i % 64) as f64 / 64.0;
            [500.0 * a.cos(), 500.0 * a.sin(), 0.0]
        })
        .collect();
    let knots = (0..=64).map(|i| i as f64).collect();
    let opts = FitOptions {
        end_condition: EndCondition::Periodic,
        ..Default::default()
    };
    let s = CubicSpline::fit(&pts, 2, knots, opts).unwrap();
    let tol = 0.1;
    let (line, stats) = check(&s, &Affine::IDENTITY, tol);
    // Exact: a circle of radius r needs pi / acos(1 - tol / r) chords; every knot is a
    // vertex, so each of the 64 segments needs the ceiling of its share.
    let exact = std::f64::consts::PI / (1.0 - tol / 500.0).acos();
    let per_segment = (exact / 64.0).ceil() * 64.0;
    assert!(
        (stats.segments as f64) <= 1.15 * per_segment,
        "{} vs {per_segment}",
        stats.segments
    );
    assert!(stats.segments <= stats.optimal_estimate + 1, "{stats:?}");
    assert_eq!(line.points[0], line.points[line.len() - 1]);
}

#[test]
fn bad_tolerances_are_errors() {
    let s = bezier([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]]);
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            flatten(&s, &Affine::IDENTITY, tol),
            Err(Error::InvalidOption(_))
        ));
    }
    assert!(matches!(
        flatten(&s, &Affine::IDENTITY, 1e-300),
        Err(Error::LimitExceeded(_))
    ));
}

#[test]
fn fixed_mode_reproduces_sample_per_segment() {
    let pts = [
        [0.0, 0.0, 0.0],
        [1.0, 2.0, 0.0],
        [3.0, 1.0, 0.0],
        [4.0, 4.0, 0.0],
    ];
    let s = CubicSpline::fit(&pts, 2, vec![0.0, 1.0, 2.0, 3.0], FitOptions::default()).unwrap();
    let line = flatten_per_segment(&s, &Affine::IDENTITY, 4).unwrap();
    let samples = sample_per_segment(&s, 4).unwrap();
    assert!(matches!(
        sample_per_segment(&s, usize::MAX),
        Err(Error::LimitExceeded(_))
    ));
    assert_eq!(line.len(), samples.len());
    for (p, q) in line.points.iter().zip(&samples) {
        assert_eq!(*p, q.point);
    }
}

#[test]
fn arc_length_of_a_line_and_a_parabola_match_closed_forms() {
    let line = bezier([[0.0, 0.0], [1.0, 4.0 / 3.0], [2.0, 8.0 / 3.0], [3.0, 4.0]]);
    assert_close(segment_arc_length(&line.segment(0)), 5.0, 1e-12);
    // y = x^2 on x in [0, 2]: Bezier of the parabola (degree-elevated quadratic).
    let par = bezier([
        [0.0, 0.0],
        [2.0 / 3.0, 0.0],
        [4.0 / 3.0, 4.0 / 3.0],
        [2.0, 4.0],
    ]);
    let exact = 17f64.sqrt() + (4.0 + 17f64.sqrt()).ln() / 4.0;
    let got = segment_arc_length(&par.segment(0));
    assert!(((got - exact) / exact).abs() <= 1e-10, "{got} vs {exact}");
}

#[test]
fn arc_length_sampling_is_evenly_spaced() {
    let par = bezier([
        [0.0, 0.0],
        [2.0 / 3.0, 0.0],
        [4.0 / 3.0, 4.0 / 3.0],
        [2.0, 4.0],
    ]);
    let total = segment_arc_length(&par.segment(0));
    let samples = sample_by_arc_length(&par, ArcSpacing::Count(11)).unwrap();
    assert_eq!(samples.len(), 11);
    let seg = par.segment(0);
    for (j, s) in samples.iter().enumerate() {
        let len = super::arc_length_between(&seg, 0.0, s.t);
        assert_close(len, total * j as f64 / 10.0, 1e-9);
    }
    let stepped = sample_by_arc_length(&par, ArcSpacing::Step(1.0)).unwrap();
    assert_eq!(stepped.len(), total.floor() as usize + 2);
    assert_eq!(stepped.last().unwrap().point, [2.0, 4.0, 0.0]);
}

/// Composite 5-point Gauss-Legendre on `n` equal pieces: a brute-force reference.
fn brute_length(seg: &Segment, u0: f64, u1: f64, n: usize) -> f64 {
    (0..n)
        .map(|i| {
            let a = u0 + (u1 - u0) * i as f64 / n as f64;
            let b = u0 + (u1 - u0) * (i + 1) as f64 / n as f64;
            super::gl5(seg, a, b)
        })
        .sum()
}

/// Clamped ends with absurd tangents make loops whose speed nearly vanishes somewhere: the
/// quadrature once recursed for minutes on these. Now bounded, and still accurate.
#[test]
fn arc_length_of_hostile_tangents_is_fast_and_accurate() {
    /// Points, start tangent, end tangent.
    type Case<'a> = (&'a [[f64; 3]], [f64; 3], [f64; 3]);
    let cases: [Case; 3] = [
        (
            &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
            [1e6, 0.0, 0.0],
            [1.0, 1.0, 0.0],
        ),
        (
            &[
                [0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0],
                [2.0, 0.0, 0.0],
                [3.0, 1.0, 0.0],
                [4.0, 0.0, 0.0],
            ],
            [1e4, 0.0, 0.0],
            [1e4, 1e4, 0.0],
        ),
        // An exact cusp: P'(1/2) = 0.
        (
            &[[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
            [1.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
        ),
    ];
    for (points, start, end) in cases {
        let opts = FitOptions {
            end_condition: EndCondition::Clamped { start, end },
            ..Default::default()
        };
        let knots = (0..points.len()).map(|i| i as f64).collect();
        let s = CubicSpline::fit(points, 2, knots, opts).unwrap();
        for seg in s.segments() {
            let got = segment_arc_length(&seg);
            let want = brute_length(&seg, 0.0, seg.h(), 200_000);
            assert!(
                (got - want).abs() <= 1e-10 * want.max(1e-300),
                "{got} vs {want}"
            );
        }
        let total: f64 = arc_lengths(&s).iter().sum();
        let samples = sample_by_arc_length(&s, ArcSpacing::Count(11)).unwrap();
        let lengths = arc_lengths(&s);
        for (j, smp) in samples.iter().enumerate().take(10) {
            let seg = s.segment(smp.segment);
            let before = lengths[..smp.segment].iter().sum::<f64>();
            let at = before + brute_length(&seg, 0.0, smp.t - seg.t0, 20_000);
            assert!(
                (at - total * j as f64 / 10.0).abs() <= 1e-9 * total,
                "sample {j}: {at} vs {}",
                total * j as f64 / 10.0
            );
        }
    }
}

#[test]
fn roots_of_cubics_are_found_in_the_open_interval() {
    let mut r = Vec::new();
    // (u - 0.25)(u - 0.5)(u - 0.75) = u^3 - 1.5 u^2 + 0.6875 u - 0.09375
    super::cubic_roots_in([-0.09375, 0.6875, -1.5, 1.0], 1.0, &mut r);
    assert_eq!(r.len(), 3);
    for (got, want) in r.iter().zip([0.25, 0.5, 0.75]) {
        assert_close(*got, want, 1e-15);
    }
    r.clear();
    super::cubic_roots_in([1.0, 0.0, 0.0, 0.0], 1.0, &mut r);
    assert!(r.is_empty());
    super::cubic_roots_in([-1.0, 2.0, 0.0, 0.0], 1.0, &mut r);
    assert_eq!(r.len(), 1);
    assert_close(r[0], 0.5, 1e-15);
}

/// The quick rule against brute force on the segments of random walks (where near-cusps
/// are common), for every parameterization: within the 1e-11 contract, and the same as the
/// adaptive table to it.
#[test]
fn quick_arc_lengths_of_random_walks_meet_the_tolerance() {
    let points = crate::test_util::random_walk(400, 0x9e37_79b9_7f4a_7c15);
    for param in [
        Parameterization::Uniform,
        Parameterization::ChordLength,
        Parameterization::Centripetal,
    ] {
        let mut knots = vec![0.0];
        for w in points.windows(2) {
            let step = param.step(&w[0], &w[1]);
            knots.push(knots.last().unwrap() + step);
        }
        let opts = FitOptions {
            parameterization: param,
            ..Default::default()
        };
        let s = CubicSpline::fit(&points, 2, knots, opts).unwrap();
        for (seg, quick) in s.segments().zip(arc_lengths(&s)) {
            let want = brute_length(&seg, 0.0, seg.h(), 4_000);
            assert!(
                (quick - want).abs() <= 1e-11 * want,
                "{param:?}: {quick} vs {want}"
            );
            let mut table = super::ArcTable::default();
            table.build(&seg);
            assert!((quick - table.length()).abs() <= 2e-11 * want);
        }
    }
}

/// The adaptive table (arc-length sampling) meets the tolerance on the walk segment where
/// its 5-point rule alone accepted a length 3.2e-9 short (a 40-digit quadrature gives
/// 0.18250825659272983).
#[test]
fn the_arc_table_meets_the_tolerance_where_five_points_agreed_wrongly() {
    let seg = Segment {
        t0: 0.0,
        t1: 1.0,
        a: [0.28188060093478434, 0.10974000534311107, 0.0],
        b: [-0.4512645487632623, 0.10524662440354088, 0.0],
        c: [0.25998694782847853, -0.11984062974665222, 0.0],
        d: [-6.055666, 64.342509, 0.0],
    };
    let exact = 0.182_508_256_592_729_83;
    let mut table = super::ArcTable::default();
    table.build(&seg);
    assert!(
        (table.length() - exact).abs() <= 1e-11 * exact,
        "{}",
        table.length()
    );
    assert!((segment_arc_length(&seg) - exact).abs() <= 1e-11 * exact);
}
