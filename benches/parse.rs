//! Reading speed: `parse_points` on CSV and whitespace files of random-walk points (the file
//! already in memory): six decimals as instruments write them, and 17-digit round-trip forms.
//! `cargo bench --bench parse`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use splinefig::{ReadOptions, parse_points};

#[path = "common/mod.rs"]
mod common;
use common::random_walk_csv;

fn bench_parse(c: &mut Criterion) {
    let mut group = c.benchmark_group("parse_points");
    group.sample_size(20);
    for n in [1_000usize, 1_000_000] {
        let csv = random_walk_csv(n, false);
        let whitespace: Vec<u8> = csv
            .iter()
            .map(|&b| if b == b',' { b' ' } else { b })
            .collect();
        let full = random_walk_csv(n, true);
        group.throughput(Throughput::Elements(n as u64));
        for (name, bytes) in [
            ("csv", &csv),
            ("whitespace", &whitespace),
            ("csv_17_digits", &full),
        ] {
            group.bench_with_input(BenchmarkId::new(name, n), bytes, |b, bytes| {
                b.iter(|| {
                    parse_points(black_box(bytes), "bench.csv", &ReadOptions::default()).unwrap()
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_parse);
criterion_main!(benches);
