//! Geometric checks of rendered figures that do not depend on earlier output: the exact
//! curve is stroke-coloured, far pixels are background, marker centres have the marker
//! colour.

use crate::common::root;
use crate::common::{fit_file, render_file};
use splinefig::{
    Color, FitOptions, ReadOptions, Style, fit::FittedFile, scene::file_viewport,
    style::MarkerShape,
};

const STROKE: Color = Color::rgb(10, 20, 200);
const MARKER: Color = Color::rgb(230, 120, 0);

fn load(input: &str) -> FittedFile {
    fit_file(
        &root().join(input),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap()
}

fn close(p: [u8; 4], c: Color, tol: u8) -> bool {
    p[0].abs_diff(c.r) <= tol
        && p[1].abs_diff(c.g) <= tol
        && p[2].abs_diff(c.b) <= tol
        && p[3].abs_diff(c.a) <= tol
}

/// Dense samples of every curve in pixels.
fn curve_pixels(file: &FittedFile, style: &Style) -> Vec<[f64; 2]> {
    let vp = file_viewport(file, style).unwrap();
    let mut out = Vec::new();
    for c in &file.curves {
        for seg in c.spline.segments() {
            for j in 0..400 {
                let p = vp
                    .transform
                    .apply(seg.eval_local(seg.h() * j as f64 / 400.0));
                out.push([p[0], p[1]]);
            }
        }
    }
    out
}

fn check_file(input: &str) {
    let file = load(input);
    let style = Style {
        stroke_colors: vec![STROKE],
        stroke_width: 3.0,
        marker_color: Some(MARKER),
        marker_size: 10.0,
        marker_outline: None,
        view: splinefig::view::ViewOptions {
            width: 400,
            height: 300,
            margin: 25.0,
            ..Default::default()
        },
        ..Style::default()
    };
    let img = render_file(&file, &style).unwrap();
    let vp = file_viewport(&file, &style).unwrap();
    let markers: Vec<[f64; 2]> = file
        .curves
        .iter()
        .flat_map(|c| {
            (0..c.spline.knots().len()).map(|i| {
                let p = vp.transform.apply(c.spline.point(i));
                [p[0], p[1]]
            })
        })
        .collect();
    let curve = curve_pixels(&file, &style);
    let near = |p: [f64; 2], set: &[[f64; 2]], r: f64| {
        set.iter().any(|q| (p[0] - q[0]).hypot(p[1] - q[1]) <= r)
    };

    // The exact curve is stroke-coloured (away from markers, drawn on top).
    let mut checked = 0;
    for p in curve.iter().step_by(7) {
        if near(*p, &markers, 5.0 + 2.0) {
            continue;
        }
        let px = img.pixel(p[0].floor() as u32, p[1].floor() as u32);
        assert!(
            close(px, STROKE, 2),
            "{input}: pixel {:?} at {p:?} is {px:?}, not the stroke colour",
            p
        );
        checked += 1;
    }
    assert!(
        checked > 100,
        "{input}: only {checked} curve pixels checked"
    );

    // Pixels farther than stroke width + 2 px from the curve and from every marker are background.
    let far = 3.0 + 2.0;
    let mut background = 0;
    for y in (0..300).step_by(2) {
        for x in (0..400).step_by(2) {
            let c = [x as f64 + 0.5, y as f64 + 0.5];
            if near(c, &curve, far) || near(c, &markers, 5.0 + far) {
                continue;
            }
            assert_eq!(
                img.pixel(x, y),
                [255, 255, 255, 255],
                "{input}: pixel ({x}, {y}) is not background"
            );
            background += 1;
        }
    }
    assert!(background > 10_000);

    // Each marker's centre pixel has the marker colour.
    for m in &markers {
        let px = img.pixel(m[0].floor() as u32, m[1].floor() as u32);
        assert!(
            close(px, MARKER, 2),
            "{input}: marker centre {m:?} is {px:?}"
        );
    }
}

#[test]
fn the_seed_figure_is_where_the_spline_is() {
    check_file("examples/seed.csv");
}

#[test]
fn survey_scale_coordinates_render_where_the_spline_is() {
    check_file("tests/data/survey.csv");
}

#[test]
fn several_curves_render_where_their_splines_are() {
    check_file("tests/data/blocks.txt");
}

#[test]
fn the_whole_curve_is_inside_the_margins_even_where_it_overshoots() {
    // The uneven points overshoot between control points: the exact bbox keeps it inside.
    let file = load("tests/data/uneven.csv");
    let style = Style {
        marker: MarkerShape::None,
        view: splinefig::view::ViewOptions {
            width: 400,
            height: 300,
            margin: 30.0,
            ..Default::default()
        },
        ..Style::default()
    };
    let curve = curve_pixels(&file, &style);
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in &curve {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // The plot area is inside the margin by half the stroke and a pixel (no markers).
    let e = 30.0 + 0.5 * style.stroke_width + 1.0;
    assert!(
        lo[0] >= e - 1e-6 && hi[0] <= 400.0 - e + 1e-6,
        "{lo:?} {hi:?}"
    );
    assert!(
        lo[1] >= e - 1e-6 && hi[1] <= 300.0 - e + 1e-6,
        "{lo:?} {hi:?}"
    );
    // ...and touches it on the constraining axis.
    assert!((lo[0] - e).abs() < 0.01 || (lo[1] - e).abs() < 0.01);
}

#[test]
fn a_coastline_file_is_one_series_in_one_colour_with_one_legend_entry() {
    let file = fit_file(
        &root().join("tests/data/world.dat"),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap();
    // Named (a lone unnamed series gets no legend line at all).
    let style = Style {
        legend: true,
        names: vec!["coastlines".into()],
        ..Style::default()
    };
    let fig = splinefig::scene::build_figure(&file, &style, None).unwrap();
    assert!(fig.curves.len() > 100);
    assert!(fig.curves.iter().all(|c| c.color == fig.curves[0].color));
    assert_eq!(fig.legend_entries.len(), 1);
    // Named blocks keep a colour and an entry each.
    let file = fit_file(
        &root().join("tests/data/blocks.txt"),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap();
    let style = Style {
        names: Vec::new(),
        ..style
    };
    let fig = splinefig::scene::build_figure(&file, &style, None).unwrap();
    let names: Vec<&str> = fig.legend_entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["first", "second", "third"]);
    assert!(fig.curves[0].color != fig.curves[1].color);
}

/// Curves hidden under opaque markers are not drawn, and the image is the same as if they
/// were: a figure built with a translucent marker fill (nothing culled), drawn with the
/// opaque one, gives identical bytes.
#[test]
fn culling_under_opaque_markers_changes_no_pixel() {
    let mut s = 0x853c_49e6_748f_ea9bu64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for (n, closed, size) in [
        (10_000usize, false, 12.0),
        (2_000, true, 20.0),
        (300, false, 12.0),
    ] {
        let mut p = [0.0f64; 3];
        let points: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                p[0] += next();
                p[1] += next();
                p
            })
            .collect();
        let curve = splinefig::input::Curve::new(points, 2);
        let options = FitOptions {
            end_condition: if closed {
                splinefig::EndCondition::Periodic
            } else {
                splinefig::EndCondition::Natural
            },
            ..FitOptions::default()
        };
        let fitted = splinefig::fit::fit_curve(&curve, "walk", options).unwrap();
        let file = FittedFile {
            source_name: "walk".into(),
            title: None,
            name_line: None,
            time_axes: [false; 3],
            x_text: vec![],
            series: vec![],
            curves: vec![fitted],
            warnings: vec![],
            log_coords: [false; 3],
        };
        let opaque = Style {
            marker_size: size,
            marker: MarkerShape::Circle,
            marker_color: Some(Color::rgb(200, 30, 30)),
            ..Style::default()
        };
        let translucent = Style {
            marker_color: Some(Color::rgba(200, 30, 30, 254)),
            ..opaque.clone()
        };
        let culled = splinefig::scene::build_figure(&file, &opaque, None).unwrap();
        let whole = splinefig::scene::build_figure(&file, &translucent, None).unwrap();
        let vertices =
            |f: &splinefig::scene::Scene| f.curves[0].paths.iter().map(Vec::len).sum::<usize>();
        if n >= 2000 {
            assert!(
                vertices(&culled) < vertices(&whole),
                "{n}: something is culled"
            );
        }
        let a = crate::common::render_file_scene(&culled, &opaque).unwrap();
        let b = crate::common::render_file_scene(&whole, &opaque).unwrap();
        assert!(a == b, "{n} points: the culled figure differs");
    }
}
