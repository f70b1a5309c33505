//! Flattening speed and quality on spline-like data at 0.1 px, side by side with kurbo's
//! `flatten` and uniform subdivision by Wang's bound on the same cubics (converted exactly
//! to Bezier). `cargo bench --bench flatten` prints the comparison table first.

use std::hint::black_box;
use std::time::Instant;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kurbo::{CubicBez, ParamCurveNearest, PathEl, Point};
use splinefig::{
    CubicSpline, FitOptions, Parameterization, fit::fit_curve, flatten::Affine, flatten::flatten,
};

#[path = "common/mod.rs"]
mod common;
use common::random_walk;

const TOL: f64 = 0.1;

/// A spline through `n` random-walk points and the map that fits its points into a
/// 1600x1200 figure (y up, 40 px margin), as a renderer would.
fn figure(n: usize) -> (CubicSpline, Affine) {
    let curve = random_walk(n);
    let opts = FitOptions {
        parameterization: Parameterization::Centripetal,
        ..Default::default()
    };
    let s = fit_curve(&curve, "bench", opts).unwrap().spline;
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in &curve.points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let scale = ((1600.0 - 80.0) / (hi[0] - lo[0])).min((1200.0 - 80.0) / (hi[1] - lo[1]));
    let m = Affine {
        linear: [[scale, 0.0, 0.0], [0.0, -scale, 0.0], [0.0, 0.0, 0.0]],
        translation: [40.0 - lo[0] * scale, 1160.0 + lo[1] * scale, 0.0],
    };
    (s, m)
}

fn beziers(s: &CubicSpline, m: &Affine) -> Vec<CubicBez> {
    s.segments()
        .map(|seg| {
            let b = seg.to_bezier().map(|p| {
                let q = m.apply(p);
                Point::new(q[0], q[1])
            });
            CubicBez::new(b[0], b[1], b[2], b[3])
        })
        .collect()
}

fn kurbo_flatten(cubics: &[CubicBez], out: &mut Vec<Vec<Point>>) {
    out.clear();
    for c in cubics {
        let mut pts = vec![c.p0];
        kurbo::flatten(
            [PathEl::MoveTo(c.p0), PathEl::CurveTo(c.p1, c.p2, c.p3)],
            TOL,
            |el| {
                if let PathEl::LineTo(p) = el {
                    pts.push(p);
                }
            },
        );
        out.push(pts);
    }
}

fn wang_flatten(cubics: &[CubicBez], out: &mut Vec<Vec<Point>>) {
    out.clear();
    for c in cubics {
        let dd =
            |a: Point, b: Point, c: Point| (a.x - 2.0 * b.x + c.x).hypot(a.y - 2.0 * b.y + c.y);
        let m = dd(c.p0, c.p1, c.p2).max(dd(c.p1, c.p2, c.p3));
        let n = ((6.0 * m / (8.0 * TOL)).sqrt().ceil() as usize).max(1);
        let mut pts = Vec::with_capacity(n + 1);
        for j in 0..=n {
            pts.push(kurbo::ParamCurve::eval(c, j as f64 / n as f64));
        }
        out.push(pts);
    }
}

fn ours(s: &CubicSpline, m: &Affine, out: &mut Vec<Vec<Point>>) {
    let (line, _) = flatten(s, m, TOL).unwrap();
    out.clear();
    out.resize(s.segment_count(), Vec::new());
    let pt = |j: usize| Point::new(line.points[j][0], line.points[j][1]);
    // Chord w joins vertices w and w + 1 and belongs to the segment of its end.
    for w in 0..line.len() - 1 {
        let poly = &mut out[line.segment[w + 1] as usize];
        if poly.is_empty() {
            poly.push(pt(w));
        }
        poly.push(pt(w + 1));
    }
}

/// The largest distance from dense samples of each cubic to its own polyline.
fn worst_deviation(cubics: &[CubicBez], polylines: &[Vec<Point>]) -> f64 {
    let mut worst = 0.0f64;
    for (c, pts) in cubics.iter().zip(polylines) {
        for j in 0..=200 {
            let p = kurbo::ParamCurve::eval(c, j as f64 / 200.0);
            let d = pts
                .windows(2)
                .map(|w| {
                    kurbo::Line::new(w[0], w[1])
                        .nearest(p, 1e-12)
                        .distance_sq
                        .sqrt()
                })
                .fold(f64::MAX, f64::min);
            worst = worst.max(d);
        }
    }
    worst
}

/// A flattener filling one polyline per cubic.
type Method<'a> = dyn Fn(&mut Vec<Vec<Point>>) + 'a;

fn median_time(mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..21)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[10]
}

fn comparison_table() {
    println!("\nflattening at {TOL} px, 1600x1200 figure (median of 21 runs, one thread)");
    println!(
        "| data | method | segments | vs splinefig | worst deviation / tol | time | vs splinefig |"
    );
    println!("|---|---|---|---|---|---|---|");
    for n in [1_000usize, 10_000] {
        let (s, m) = figure(n);
        let cubics = beziers(&s, &m);
        let mut buf = Vec::new();
        let rows: [(&str, Box<Method>); 3] = [
            (
                "splinefig",
                Box::new(|o: &mut Vec<Vec<Point>>| ours(&s, &m, o)),
            ),
            (
                "kurbo flatten",
                Box::new(|o: &mut Vec<Vec<Point>>| kurbo_flatten(&cubics, o)),
            ),
            (
                "uniform (Wang)",
                Box::new(|o: &mut Vec<Vec<Point>>| wang_flatten(&cubics, o)),
            ),
        ];
        let mut base = (0.0, 0.0);
        for (name, f) in rows.iter() {
            f(&mut buf);
            let count: usize = buf.iter().map(|p| p.len() - 1).sum();
            let dev = worst_deviation(&cubics, &buf);
            let time = median_time(|| f(black_box(&mut buf)));
            if *name == "splinefig" {
                base = (count as f64, time);
            }
            println!(
                "| {n} points | {name} | {count} | {:.3} | {:.3} | {:.3} ms | {:.2} |",
                count as f64 / base.0,
                dev / TOL,
                time * 1e3,
                time / base.1
            );
        }
    }
    println!();
}

fn bench_flatten(c: &mut Criterion) {
    comparison_table();
    let mut group = c.benchmark_group("flatten_0.1px");
    for n in [1_000usize, 10_000] {
        let (s, m) = figure(n);
        let segments = flatten(&s, &m, TOL).unwrap().1.segments;
        group.throughput(Throughput::Elements(segments as u64));
        group.bench_with_input(
            BenchmarkId::new("spline_segments", n - 1),
            &(s, m),
            |b, (s, m)| b.iter(|| flatten(black_box(s), m, TOL).unwrap()),
        );
    }
    group.finish();
}

criterion_group!(benches, bench_flatten);
criterion_main!(benches);
