//! Smoothing splines y(x) (`--param x --smooth`): a given lambda, and lambda by GCV, on
//! noisy samples of sin x (`common::noisy_sine`). `cargo bench --bench smooth`;
//! benches/peers/smoothing.py runs scipy's make_smoothing_spline on the same numbers.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use splinefig::{FitOptions, Parameterization, Smoothing, fit::fit_curve};

#[path = "common/mod.rs"]
mod common;
use common::noisy_sine;

fn bench_smooth(c: &mut Criterion) {
    for (group, smoothing) in [
        ("smooth_lambda", Smoothing::Lambda(1e-3)),
        ("smooth_gcv", Smoothing::Gcv),
    ] {
        let options = FitOptions {
            parameterization: Parameterization::X,
            smoothing,
            ..FitOptions::default()
        };
        let mut group = c.benchmark_group(group);
        group.sample_size(10);
        for n in [100_000usize, 1_000_000] {
            let curve = noisy_sine(n);
            group.throughput(Throughput::Elements(n as u64));
            group.bench_with_input(BenchmarkId::from_parameter(n), &curve, |b, curve| {
                b.iter(|| fit_curve(black_box(curve), "bench", options).unwrap())
            });
        }
        group.finish();
    }
}

criterion_group!(benches, bench_smooth);
criterion_main!(benches);
