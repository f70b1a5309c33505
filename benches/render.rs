//! Drawing speed (`FittedFigure::render_image`: the layout, flattening, stroking, markers and
//! text of a fitted figure into its RGBA image, no PNG encoding) of three 1600x1200 figures:
//! the article's six points of examples/seed.csv, and 10 000 random-walk points (the benches'
//! walk of `common::random_walk`) with circle markers and with `marker = none` (the curve
//! alone). In one process, so warm: the process start, the file and the encoding that
//! `render --stats` also counts are left out. `cargo bench --bench render`
//! (`RAYON_NUM_THREADS=1` for one thread).

use std::hint::black_box;
use std::path::Path;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use splinefig::{Figure, ReadOptions, read_points};

#[path = "common/mod.rs"]
mod common;
use common::random_walk_points;

fn bench_render(c: &mut Criterion) {
    let walk = random_walk_points(10_000);
    let walk_figure = |marker: &str| {
        Figure::new()
            .curve(&walk[..], Default::default())
            .set("marker", marker)
            .unwrap()
    };
    let figures = [
        (
            "article",
            Figure::from_points_file(
                read_points(Path::new("examples/seed.csv"), &ReadOptions::default()).unwrap(),
            ),
        ),
        ("walk_10k_circles", walk_figure("circle")),
        ("walk_10k_none", walk_figure("none")),
    ];
    let mut group = c.benchmark_group("render_image");
    group.sample_size(30);
    for (name, figure) in figures {
        let fitted = figure.size("1600x1200").fitted().unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(name), &fitted, |b, fitted| {
            b.iter(|| black_box(fitted.render_image().unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_render);
criterion_main!(benches);
