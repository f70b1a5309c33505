//! PNG encoding speed (`image::png::encode_png`, `Compression::Fast`: each row unfiltered or
//! Up, deflate level 2 in bands) of two 1600x1200 figures drawn by `Figure`: the article's
//! six points of examples/seed.csv (a mostly blank image) and 10 000 random-walk points with
//! circle markers (a dense one). `cargo bench --bench encode`.

use std::hint::black_box;
use std::path::Path;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use splinefig::image::png::{Compression, encode_png};
use splinefig::{Figure, ReadOptions, read_points};

#[path = "common/mod.rs"]
mod common;
use common::random_walk_points;

fn bench_encode(c: &mut Criterion) {
    let walk = random_walk_points(10_000);
    let figures = [
        (
            "article",
            Figure::from_points_file(
                read_points(Path::new("examples/seed.csv"), &ReadOptions::default()).unwrap(),
            ),
        ),
        (
            "walk_10k_circles",
            Figure::new()
                .curve(&walk[..], Default::default())
                .set("marker", "circle")
                .unwrap(),
        ),
    ];
    let mut group = c.benchmark_group("encode_png");
    group.sample_size(30);
    for (name, figure) in figures {
        let image = figure.size("1600x1200").render_image().unwrap();
        group.bench_with_input(BenchmarkId::new("fast", name), &image, |b, image| {
            b.iter(|| encode_png(black_box(image), 96.0, Compression::Fast).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_encode);
criterion_main!(benches);
