//! The curve rasteriser's coverage against the exact coverage of the stroke (the union of
//! round-capped capsules around the figure's polyline, supersampled 16 x 16 per pixel), on
//! the test curves; tiny-skia's error on the same polylines is printed beside it.
//!
//! Run with `--nocapture` to see the table the README quotes.

use crate::common::root;

use crate::common::fit_file;
use splinefig::{
    Color, FitOptions, Parameterization, ReadOptions, Style, fit::FittedFile, fit::fit_curve,
    input::Curve, render::render, scene::build_figure, style::MarkerShape,
};

/// A uniform grid of chords for the reference's distance queries.
struct Grid {
    cell: f64,
    cols: usize,
    rows: usize,
    cells: Vec<Vec<([f64; 2], [f64; 2])>>,
}

impl Grid {
    fn new(paths: &[Vec<[f64; 2]>], w: usize, h: usize, reach: f64) -> Grid {
        let cell = 4.0;
        let (cols, rows) = (
            (w as f64 / cell).ceil() as usize + 1,
            (h as f64 / cell).ceil() as usize + 1,
        );
        let mut cells = vec![Vec::new(); cols * rows];
        for p in paths {
            let chords: Vec<([f64; 2], [f64; 2])> = if p.len() == 1 {
                vec![(p[0], p[0])]
            } else {
                p.windows(2).map(|w| (w[0], w[1])).collect()
            };
            for (a, b) in chords {
                let x0 = ((a[0].min(b[0]) - reach) / cell).floor().max(0.0) as usize;
                let y0 = ((a[1].min(b[1]) - reach) / cell).floor().max(0.0) as usize;
                let x1 = (((a[0].max(b[0]) + reach) / cell).floor() as usize).min(cols - 1);
                let y1 = (((a[1].max(b[1]) + reach) / cell).floor() as usize).min(rows - 1);
                for y in y0..=y1 {
                    for x in x0..=x1 {
                        cells[y * cols + x].push((a, b));
                    }
                }
            }
        }
        Grid {
            cell,
            cols,
            rows,
            cells,
        }
    }

    fn near(&self, p: [f64; 2]) -> &[([f64; 2], [f64; 2])] {
        let x = ((p[0] / self.cell).floor().max(0.0) as usize).min(self.cols - 1);
        let y = ((p[1] / self.cell).floor().max(0.0) as usize).min(self.rows - 1);
        &self.cells[y * self.cols + x]
    }
}

fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let s = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - s * dx).hypot(p[1] - a[1] - s * dy)
}

/// Coverage of a pixel from a black stroke of alpha `a` over white: `1 - v / 255 = a c`.
fn coverage_of(v: u8, a: f64) -> f64 {
    ((1.0 - f64::from(v) / 255.0) / a).clamp(0.0, 1.0)
}

/// (mean, max) error of ours and tiny-skia's against the exact coverage, over the pixels
/// within 2 px of the stroke.
fn errors(file: &FittedFile, style: &Style) -> ((f64, f64), (f64, f64)) {
    let figure = build_figure(file, style, None).unwrap();
    let (w, h) = (style.view.width as usize, style.view.height as usize);
    let r = style.stroke_width / 2.0;
    let alpha = f64::from(style.stroke_colors.first().map_or(255, |c| c.a)) / 255.0;
    let ours = render(
        &splinefig::display::display_list(&figure, style).unwrap(),
        None,
    )
    .unwrap();
    // tiny-skia: the same polylines, round caps and joins, one path per curve.
    let mut pixmap = tiny_skia::Pixmap::new(w as u32, h as u32).unwrap();
    pixmap.fill(tiny_skia::Color::WHITE);
    let mut paint = tiny_skia::Paint::default();
    paint.set_color_rgba8(0, 0, 0, style.stroke_colors.first().map_or(255, |c| c.a));
    paint.anti_alias = true;
    let stroke = tiny_skia::Stroke {
        width: style.stroke_width as f32,
        line_cap: tiny_skia::LineCap::Round,
        line_join: tiny_skia::LineJoin::Round,
        ..tiny_skia::Stroke::default()
    };
    let paths: Vec<Vec<[f64; 2]>> = figure.curves.iter().flat_map(|c| c.paths.clone()).collect();
    let mut pb = tiny_skia::PathBuilder::new();
    for p in &paths {
        pb.move_to(p[0][0] as f32, p[0][1] as f32);
        for q in &p[1..] {
            pb.line_to(q[0] as f32, q[1] as f32);
        }
    }
    if let Some(path) = pb.finish() {
        pixmap.stroke_path(
            &path,
            &paint,
            &stroke,
            tiny_skia::Transform::identity(),
            None,
        );
    }
    let grid = Grid::new(&paths, w, h, r + 2.0);
    let (mut sum, mut max, mut tsum, mut tmax, mut count) = (0.0, 0.0f64, 0.0, 0.0f64, 0usize);
    for y in 0..h {
        for x in 0..w {
            let c = [x as f64 + 0.5, y as f64 + 0.5];
            let chords = grid.near(c);
            let d = chords
                .iter()
                .map(|(a, b)| segment_distance(c, *a, *b))
                .fold(f64::INFINITY, f64::min);
            if d > r + 2.0 {
                continue;
            }
            let mut inside = 0;
            for j in 0..16 {
                for i in 0..16 {
                    let p = [
                        x as f64 + (i as f64 + 0.5) / 16.0,
                        y as f64 + (j as f64 + 0.5) / 16.0,
                    ];
                    if chords.iter().any(|(a, b)| segment_distance(p, *a, *b) <= r) {
                        inside += 1;
                    }
                }
            }
            let exact = f64::from(inside) / 256.0;
            let o = coverage_of(ours.pixel(x as u32, y as u32)[0], alpha);
            let t = coverage_of(
                pixmap.pixel(x as u32, y as u32).map_or(255, |p| p.red()),
                alpha,
            );
            sum += (o - exact).abs();
            max = max.max((o - exact).abs());
            tsum += (t - exact).abs();
            tmax = tmax.max((t - exact).abs());
            count += 1;
        }
    }
    let n = count as f64;
    ((sum / n, max), (tsum / n, tmax))
}

fn style(w: u32, h: u32) -> Style {
    Style {
        marker: MarkerShape::None,
        stroke_colors: vec![Color::BLACK],
        view: splinefig::view::ViewOptions {
            width: w,
            height: h,
            margin: 20.0,
            ..Default::default()
        },
        ..Style::default()
    }
}

fn walk(n: usize, seed: u64) -> Curve {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut p = [0.0f64; 3];
    Curve::new(
        (0..n)
            .map(|_| {
                p[0] += next();
                p[1] += next();
                p
            })
            .collect(),
        2,
    )
}

fn single(curve: Curve, options: FitOptions) -> FittedFile {
    FittedFile {
        source_name: "case".into(),
        title: None,
        name_line: None,
        time_axes: [false; 3],
        x_text: vec![],
        series: vec![],
        curves: vec![fit_curve(&curve, "case", options).unwrap()],
        warnings: vec![],
        log_coords: [false; 3],
    }
}

#[test]
fn coverage_is_within_its_bound_of_the_exact_union_and_beside_tiny_skias() {
    let seed = fit_file(
        &root().join("examples/seed.csv"),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap();
    // Two passes 1 to 3 px apart: a hairpin.
    let hairpin = Curve::new(
        vec![
            [0.0, 0.0, 0.0],
            [100.0, 0.0, 0.0],
            [102.0, 1.0, 0.0],
            [100.0, 2.0, 0.0],
            [0.0, 2.2, 0.0],
        ],
        2,
    );
    // A cusp: clamped ends turning straight back.
    let cusp = Curve::new(
        vec![[0.0, 0.0, 0.0], [60.0, 20.0, 0.0], [0.0, 20.0, 0.0]],
        2,
    );
    let chord = FitOptions {
        parameterization: Parameterization::ChordLength,
        ..FitOptions::default()
    };
    let translucent = Style {
        stroke_colors: vec![Color::rgba(0, 0, 0, 128)],
        ..style(400, 300)
    };
    let cases: Vec<(&str, FittedFile, Style)> = vec![
        ("article example", seed, style(400, 300)),
        (
            "1 000-point random walk",
            single(walk(1000, 7), FitOptions::default()),
            style(600, 450),
        ),
        (
            "two passes 1-3 px apart",
            single(hairpin, FitOptions::default()),
            style(400, 300),
        ),
        ("cusp", single(cusp, chord), style(300, 240)),
        (
            "translucent stroke (alpha 0.5)",
            single(walk(300, 11), FitOptions::default()),
            translucent,
        ),
        (
            "1 px hairline",
            single(walk(200, 5), FitOptions::default()),
            Style {
                stroke_width: 1.0,
                ..style(400, 300)
            },
        ),
    ];
    println!("| curve | splinefig mean | splinefig max | tiny-skia mean | tiny-skia max |");
    println!("|---|---|---|---|---|");
    for (name, file, style) in cases {
        let ((mean, max), (tmean, tmax)) = errors(&file, &style);
        println!("| {name} | {mean:.4} | {max:.3} | {tmean:.4} | {tmax:.3} |");
        assert!(mean <= 0.02, "{name}: mean error {mean}");
        assert!(max <= 0.2, "{name}: largest error {max}");
    }
}
