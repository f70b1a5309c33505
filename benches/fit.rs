//! Fitting speed: chord-length natural splines through random-walk 2D points (fresh, and
//! refitted into reused memory), and evaluation at 16 samples per segment.
//! `cargo bench --bench fit`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use splinefig::{FitOptions, Parameterization, fit::fit_curve, fit::refit_curve};

#[path = "common/mod.rs"]
mod common;
use common::random_walk;

fn bench_fit(c: &mut Criterion) {
    let options = FitOptions {
        parameterization: Parameterization::ChordLength,
        ..FitOptions::default()
    };
    let mut group = c.benchmark_group("fit_chord_natural");
    for n in [1_000usize, 100_000, 1_000_000] {
        let curve = random_walk(n);
        group.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            group.sample_size(20);
        }
        group.bench_with_input(BenchmarkId::from_parameter(n), &curve, |b, curve| {
            b.iter(|| fit_curve(black_box(curve), "bench", options).unwrap())
        });
    }
    group.finish();

    // The same fits into one reused spline (no fresh memory after the first).
    let mut group = c.benchmark_group("refit_chord_natural");
    for n in [1_000usize, 100_000, 1_000_000] {
        let curve = random_walk(n);
        group.throughput(Throughput::Elements(n as u64));
        if n >= 100_000 {
            group.sample_size(20);
        }
        let mut fitted = fit_curve(&curve, "bench", options).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(n), &curve, |b, curve| {
            b.iter(|| refit_curve(&mut fitted, black_box(curve), "bench", options).unwrap())
        });
    }
    group.finish();

    let mut group = c.benchmark_group("eval_16_per_segment");
    for n in [1_000usize, 100_000] {
        let spline = fit_curve(&random_walk(n), "bench", options).unwrap().spline;
        group.throughput(Throughput::Elements((16 * (n - 1)) as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &spline, |b, spline| {
            b.iter(|| {
                let mut acc = [0.0f64; 2];
                for seg in spline.segments() {
                    let h = seg.h();
                    for j in 0..16 {
                        let p = seg.eval_local(h * j as f64 / 16.0);
                        acc[0] += p[0];
                        acc[1] += p[1];
                    }
                }
                black_box(acc)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_fit);
criterion_main!(benches);
