//! One figure on several threads (bands of rows): the same bytes whatever the number.

use splinefig::display::display_list;
use splinefig::fit::fit_point_file;
use splinefig::render::raster::{PARALLEL_MARKERS, PARALLEL_VERTICES, draw_with_threads};
use splinefig::scene::build_figure;
use splinefig::style::{Color, MarkerShape, Style};
use splinefig::util::timing::Timings;
use splinefig::{FitOptions, Image, parse_points};

/// A random walk of `n` points (xorshift, full-precision steps up to 1.25).
fn walk_csv(n: usize, seed: u64) -> String {
    let mut state = seed;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut x, mut y) = (0.0f64, 0.0f64);
    let mut csv = String::from("x,y\n");
    for _ in 0..n {
        x += 2.5 * rnd();
        y += 2.5 * rnd();
        csv.push_str(&format!("{x},{y}\n"));
    }
    csv
}

fn render(csv: &str, style: &Style, threads: usize) -> Image {
    let points = parse_points(csv.as_bytes(), "walk.csv", &Default::default()).unwrap();
    let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
    let list = display_list(&build_figure(&fitted, style, None).unwrap(), style).unwrap();
    draw_with_threads(&list, Some(threads), &mut Timings::default()).unwrap()
}

fn base() -> Style {
    Style {
        axes: true,
        grid: true,
        view: splinefig::view::ViewOptions {
            width: 640,
            height: 480,
            ..Default::default()
        },
        ..Style::default()
    }
}

#[test]
fn every_thread_count_draws_the_same_bytes() {
    let walk = walk_csv(3000, 0x2545_f491_4f6c_dd1d);
    // Every path of the rasteriser: thin strokes (disc stamps), thick ones (chords and
    // wedges), tiny-skia's beyond those, translucent, markers back to front and front to
    // back (the walk piles them up), and markers too big for a sprite.
    let cases: Vec<(&str, Style)> = vec![
        (
            "thin",
            Style {
                marker: MarkerShape::None,
                ..base()
            },
        ),
        (
            "hairline",
            Style {
                marker: MarkerShape::None,
                stroke_width: 1.0,
                ..base()
            },
        ),
        (
            "thick",
            Style {
                marker: MarkerShape::None,
                stroke_width: 9.0,
                ..base()
            },
        ),
        (
            "tiny-skia",
            Style {
                marker: MarkerShape::None,
                stroke_width: 40.0,
                ..base()
            },
        ),
        (
            "translucent",
            Style {
                marker: MarkerShape::None,
                stroke_colors: vec![Color {
                    r: 20,
                    g: 90,
                    b: 200,
                    a: 120,
                }],
                ..base()
            },
        ),
        (
            "circles",
            Style {
                marker: MarkerShape::Circle,
                ..base()
            },
        ),
        (
            "small squares",
            Style {
                marker: MarkerShape::Square,
                marker_size: 3.0,
                ..base()
            },
        ),
        (
            "translucent markers",
            Style {
                marker: MarkerShape::Circle,
                marker_color: Some(Color {
                    r: 200,
                    g: 30,
                    b: 60,
                    a: 100,
                }),
                ..base()
            },
        ),
        (
            "big markers",
            Style {
                marker: MarkerShape::Circle,
                marker_size: 120.0,
                ..base()
            },
        ),
        (
            "transparent background",
            Style {
                marker: MarkerShape::Circle,
                background: Color {
                    r: 255,
                    g: 255,
                    b: 255,
                    a: 0,
                },
                ..base()
            },
        ),
    ];
    for (name, style) in &cases {
        let one = render(&walk, style, 1);
        assert!(
            one.data.chunks(4).any(|p| p[..3] != [255, 255, 255]),
            "{name}: drawn"
        );
        for threads in [2, 3, 8] {
            let many = render(&walk, style, threads);
            assert!(one == many, "{name}: {threads} threads differ from one");
        }
    }
}

#[test]
fn the_walk_is_big_enough_to_be_shared_out() {
    // Otherwise the test above would compare one thread with one thread.
    use splinefig::display::Item;
    let walk = walk_csv(3000, 0x2545_f491_4f6c_dd1d);
    let points = parse_points(walk.as_bytes(), "walk.csv", &Default::default()).unwrap();
    let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
    for (marker, vertices_wanted, markers_wanted) in [
        (MarkerShape::None, PARALLEL_VERTICES, 0),
        (MarkerShape::Circle, 0, PARALLEL_MARKERS),
    ] {
        let style = Style { marker, ..base() };
        let list = display_list(&build_figure(&fitted, &style, None).unwrap(), &style).unwrap();
        let (mut vertices, mut markers) = (0, 0);
        for item in &list.items {
            match item {
                Item::Curve(c) => vertices += c.paths.iter().map(Vec::len).sum::<usize>(),
                Item::Markers(m) => markers += m.centres.len(),
                _ => {}
            }
        }
        assert!(
            vertices >= vertices_wanted,
            "{marker:?}: {vertices} vertices"
        );
        assert!(markers >= markers_wanted, "{marker:?}: {markers} markers");
    }
}

#[test]
fn render_gives_the_same_file_on_one_thread_and_on_two() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("walk.csv");
    std::fs::write(&input, walk_csv(5000, 99)).unwrap();
    let mut files = Vec::new();
    for (threads, marker) in [
        ("1", "none"),
        ("2", "none"),
        ("1", "circle"),
        ("2", "circle"),
    ] {
        let out = dir.path().join(format!("walk-{threads}-{marker}.png"));
        let status = std::process::Command::new(env!("CARGO_BIN_EXE_splinefig"))
            .args(["render", "--marker", marker, "-o"])
            .arg(&out)
            .arg(&input)
            .env("RAYON_NUM_THREADS", threads)
            .stderr(std::process::Stdio::null())
            .status()
            .unwrap();
        assert!(status.success());
        files.push(std::fs::read(&out).unwrap());
    }
    assert!(
        files[0] == files[1],
        "--marker none: 1 and 2 threads differ"
    );
    assert!(
        files[2] == files[3],
        "--marker circle: 1 and 2 threads differ"
    );
    assert!(files[0] != files[2]);
}

#[test]
fn a_figure_made_inside_a_pool_worker_is_the_figure_made_on_every_thread() {
    // Inside a pool's worker (as in `batch -j N`) the figure is built and drawn on that one
    // thread: the data window, the culling under markers, the flattening and the bands all
    // take their serial paths. Outside, they share out. The bytes must not tell.
    let walk = walk_csv(20_000, 0x9e37_79b9_7f4a_7c15);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    for marker in [MarkerShape::Circle, MarkerShape::None, MarkerShape::Square] {
        let style = Style {
            marker,
            view: splinefig::view::ViewOptions {
                width: 900,
                height: 700,
                ..(base()).view
            },
            ..base()
        };
        let render = |csv: &str| {
            let points = parse_points(csv.as_bytes(), "walk.csv", &Default::default()).unwrap();
            let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
            let list = display_list(&build_figure(&fitted, &style, None).unwrap(), &style).unwrap();
            splinefig::render::raster::draw(&list, &mut Timings::default()).unwrap()
        };
        let shared = render(&walk);
        let alone = pool.install(|| render(&walk));
        assert!(shared == alone, "{marker:?}: the figures differ");
    }
}
