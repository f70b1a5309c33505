//! Figure layout checked geometrically, second half: tick labels per centimetre, 3D box
//! labels, log axes fitted in their space, date ticks, long axis labels, overlays in the
//! legend, markers clear of the frame. Each test states the rule; none compares against
//! earlier output.

use crate::common::fit_file;
use crate::figure_layout::{axes, contains, load};
use splinefig::{
    FitOptions, ReadOptions, Style, display::Item, display::display_list, fit::FittedFile,
    scene::build_figure, style::MarkerShape, style::PointLabels, text::TextStyle, view::Scale,
    view::View,
};

/// The labels of an axis as numbers (the minus sign read as `-`).
fn label_values(ticks: &[(f64, String)]) -> Vec<f64> {
    ticks
        .iter()
        .map(|(_, l)| l.replace('\u{2212}', "-").parse::<f64>().unwrap())
        .collect()
}

#[test]
fn every_axis_of_two_centimetres_or_more_has_three_to_one_per_cm_labels_in_nice_steps() {
    let dir = tempfile::tempdir().unwrap();
    // A 6 in x 2 in signal: one period of a damped sine, 200 samples.
    let signal = dir.path().join("signal.csv");
    let text: String = (0..200)
        .map(|i| {
            let t = f64::from(i) / 20.0;
            format!("{t},{}\n", (-0.2 * t).exp() * (2.0 * t).sin())
        })
        .collect();
    std::fs::write(&signal, text).unwrap();
    let cm = |px: f64, dpi: f64| px / (dpi / 2.54);
    let at = |w: u32, h: u32, dpi: f64| Style {
        dpi,
        view: splinefig::view::ViewOptions {
            aspect: splinefig::view::Aspect::Fill,
            ..(axes(w, h)).view
        },
        ..axes(w, h)
    };
    let cases: Vec<(FittedFile, Style, &str)> = vec![
        // 8 cm x 6 cm at 300 dpi: the y axis had the single label 0.0.
        (
            load("tests/data/airfoils/naca2412_selig.dat"),
            Style {
                view: splinefig::view::ViewOptions {
                    aspect: splinefig::view::Aspect::Equal,
                    ..(at(945, 709, 300.0)).view
                },
                ..at(945, 709, 300.0)
            },
            "airfoil 8x6 cm",
        ),
        (
            fit_file(&signal, &ReadOptions::default(), FitOptions::default()).unwrap(),
            at(576, 192, 96.0),
            "signal 6x2 in",
        ),
        (load("tests/data/survey.csv"), at(400, 300, 96.0), "survey"),
        (
            load("examples/seed.csv"),
            at(300, 220, 100.0),
            "seed 100 dpi",
        ),
    ];
    let ts = TextStyle::dejavu();
    for (file, style, name) in cases {
        let fig = build_figure(&file, &style, None).unwrap();
        let a = fig.axes.as_ref().unwrap();
        let frame = a.frame.unwrap();
        let font = style.pt(style.font_size);
        for (ticks, len, across) in [
            (&a.x_ticks, frame[2] - frame[0], true),
            (&a.y_ticks, frame[3] - frame[1], false),
        ] {
            let len_cm = cm(len, style.dpi);
            let n = ticks.len();
            let min = if len_cm >= 2.0 { 3 } else { 2 };
            assert!(
                n >= min,
                "{name}: {n} labels on a {len_cm:.1} cm axis: {ticks:?}"
            );
            assert!(
                n <= len_cm.floor() as usize + 1,
                "{name}: {n} labels on a {len_cm:.1} cm axis"
            );
            // One step, 1, 2, 2.5 or 5 times a power of ten.
            let v = label_values(ticks);
            let step = (v[1] - v[0]).abs();
            assert!(
                v.windows(2)
                    .all(|w| ((w[1] - w[0]).abs() - step).abs() < 1e-9 * step.max(1.0))
            );
            let p = 10f64.powf(step.log10().floor());
            let m = step / p;
            assert!(
                [1.0, 2.0, 2.5, 5.0].iter().any(|x| (m - x).abs() < 1e-6),
                "{name}: step {step}"
            );
            // No two labels overlap (widths across, heights down).
            for w in ticks.windows(2) {
                let room = (w[1].0 - w[0].0).abs();
                let need = if across {
                    (ts.width_plain(&w[0].1, font) + ts.width_plain(&w[1].1, font)) / 2.0
                } else {
                    font
                };
                assert!(room >= need, "{name}: labels {w:?} overlap");
            }
        }
    }
}

#[test]
fn three_d_box_edges_get_three_labels_and_corner_labels_keep_apart() {
    let file = load("tests/data/helix.txt");
    let style = Style {
        dpi: 300.0,
        view: splinefig::view::ViewOptions {
            projection: Some(View::Iso),
            ..(axes(1417, 1417)).view
        },
        ..axes(1417, 1417)
    };
    let fig = build_figure(&file, &style, None).unwrap();
    let b = fig.box3d.as_ref().unwrap();
    // z runs 0 to 1.5: four labels where there were two.
    let z: Vec<&str> = b
        .labels
        .iter()
        .map(|(_, l)| l.as_str())
        .filter(|l| l.contains('.'))
        .collect();
    assert!(z.len() >= 3, "{:?}", b.labels);
    let ts = TextStyle::dejavu();
    let font = style.pt(style.font_size);
    for (i, (p, s)) in b.labels.iter().enumerate() {
        for (q, t) in &b.labels[..i] {
            let apart =
                (p[0] - q[0]).abs() - (ts.width_plain(s, font) + ts.width_plain(t, font)) / 2.0;
            let below = (p[1] - q[1]).abs() - font;
            assert!(
                apart > 0.0 || below > 0.0,
                "labels {s} at {p:?} and {t} at {q:?} collide"
            );
        }
    }
}

/// Twelve decades of y = 10^(t - 6), t = 0..12, as a point file.
fn decades() -> splinefig::PointFile {
    let text: String = (0..=12)
        .map(|t| format!("{t},{:e}\n", 10f64.powi(t - 6)))
        .collect();
    splinefig::parse_points(text.as_bytes(), "decades.csv", &ReadOptions::default()).unwrap()
}

#[test]
fn on_a_log_axis_the_spline_is_fitted_in_the_axis_space_and_never_dips_across_decades() {
    let points = decades();
    let style = Style {
        view: splinefig::view::ViewOptions {
            yscale: Scale::Log,
            ..(axes(500, 400)).view
        },
        ..axes(500, 400)
    };
    let file = splinefig::fit::fit_point_file(
        &points,
        style.file_fit(FitOptions::default(), points.dim()),
    )
    .unwrap();
    assert_eq!(file.log_coords, [false, true, false]);
    let fig = build_figure(&file, &style, None).unwrap();
    let c = &fig.curves[0];
    // log10 y is linear in t: the drawn curve is the straight line through the markers.
    let (a, b) = (c.points[0], c.points[c.points.len() - 1]);
    for p in c.paths.iter().flatten() {
        let f = (p[0] - a[0]) / (b[0] - a[0]);
        let line_y = a[1] + f * (b[1] - a[1]);
        assert!(
            (p[1] - line_y).abs() < 0.5,
            "{p:?} is off the line by {}",
            p[1] - line_y
        );
    }
    // In data space the same points dip between the knots far below their neighbours.
    let data = Style {
        fit_space: splinefig::style::FitSpace::Data,
        view: splinefig::view::ViewOptions {
            ylim: Some([1e-9, 1e7]),
            ..(style.clone()).view
        },
        ..style.clone()
    };
    let file =
        splinefig::fit::fit_point_file(&points, data.file_fit(FitOptions::default(), points.dim()))
            .unwrap();
    assert_eq!(file.log_coords, [false; 3]);
    let fig = build_figure(&file, &data, None).unwrap();
    let c = &fig.curves[0];
    // Between t = 4 and t = 7 the curve goes well below the marker at t = 4 (y down).
    let (m4, m7) = (c.points[4], c.points[7]);
    let lowest = c
        .paths
        .iter()
        .flatten()
        .filter(|p| p[0] > m4[0] && p[0] < m7[0])
        .map(|p| p[1])
        .fold(f64::MIN, f64::max);
    assert!(lowest > m4[1] + 20.0, "{lowest} vs the marker at {}", m4[1]);
    // Labels and the window stay in data units.
    let labelled = Style {
        labels: Some(PointLabels::Coords),
        ..style.clone()
    };
    let file = splinefig::fit::fit_point_file(
        &points,
        labelled.file_fit(FitOptions::default(), points.dim()),
    )
    .unwrap();
    let fig = build_figure(&file, &labelled, None).unwrap();
    let texts: Vec<&str> = fig.curves[0]
        .labels
        .iter()
        .map(|(_, t)| t.as_str())
        .collect();
    assert!(texts.contains(&"(6.000000, 1.000000)"), "{texts:?}");
    let a = fig.axes.as_ref().unwrap();
    let ys: Vec<&str> = a.y_ticks.iter().map(|(_, l)| l.as_str()).collect();
    assert!(
        ys.contains(&"10⁶") && ys.iter().any(|l| l.ends_with('⁶') && l.contains('⁻')),
        "{ys:?}"
    );
}

#[test]
fn a_point_that_is_not_positive_on_a_log_axis_fitted_in_its_space_is_an_error_naming_it() {
    let points = splinefig::parse_points(
        b"0,1\n1,10\n2,-5\n3,100\n",
        "neg.csv",
        &ReadOptions::default(),
    )
    .unwrap();
    let style = Style {
        view: splinefig::view::ViewOptions {
            yscale: Scale::Log,
            ..(axes(400, 300)).view
        },
        ..axes(400, 300)
    };
    let e = splinefig::fit::fit_point_file(
        &points,
        style.file_fit(FitOptions::default(), points.dim()),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("neg.csv:3: --yscale log needs positive y values, but y = -5"),
        "{e}"
    );
    assert!(e.contains("--fit-space data"), "{e}");
}

#[test]
fn a_date_column_gets_calendar_ticks_with_concise_labels() {
    // Every 5 days through 2012 and into 2013.
    let mut text = String::from("date,value\n");
    for i in 0..80 {
        let day = 1_325_376_000 + i * 5 * 86_400; // 2012-01-01 UTC
        let d = jiff::Timestamp::from_second(day).unwrap();
        text.push_str(&format!("{},{}\n", d.strftime("%Y-%m-%d"), (i % 7) as f64));
    }
    let points =
        splinefig::parse_points(text.as_bytes(), "dates.csv", &ReadOptions::default()).unwrap();
    let file = splinefig::fit::fit_point_file(&points, FitOptions::default()).unwrap();
    assert_eq!(file.time_axes, [true, false, false]);
    let style = Style {
        view: splinefig::view::ViewOptions {
            aspect: splinefig::view::Aspect::Fill,
            ..(axes(800, 400)).view
        },
        ..axes(800, 400)
    };
    let fig = build_figure(&file, &style, None).unwrap();
    let labels: Vec<&str> = fig
        .axes
        .as_ref()
        .unwrap()
        .x_ticks
        .iter()
        .map(|(_, l)| l.as_str())
        .collect();
    assert_eq!(labels.first(), Some(&"2012"), "{labels:?}");
    assert!(
        labels.contains(&"Mar") && labels.last() == Some(&"2013"),
        "{labels:?}"
    );
    // Months are spaced as the calendar has them: January + February (60 days in 2012) are
    // shorter than March + April (61).
    let x: Vec<f64> = fig
        .axes
        .as_ref()
        .unwrap()
        .x_ticks
        .iter()
        .map(|(x, _)| *x)
        .collect();
    assert!((x[1] - x[0]) < (x[2] - x[1]), "{x:?}");
    // In another zone the ticks move to its midnights; a zone the system lacks is refused.
    let berlin = Style {
        timezone: Some("+01:00".into()),
        ..style.clone()
    };
    let fig2 = build_figure(&file, &berlin, None).unwrap();
    let x2: Vec<f64> = fig2
        .axes
        .as_ref()
        .unwrap()
        .x_ticks
        .iter()
        .map(|(x, _)| *x)
        .collect();
    assert!(x2[1] < x[1], "{x2:?} vs {x:?}");
    let bad = Style {
        timezone: Some("Mars/Olympus".into()),
        ..style
    };
    assert!(build_figure(&file, &bad, None).is_err());
}

#[test]
fn axis_labels_longer_than_their_axis_shrink_then_wrap_then_warn() {
    let file = load("examples/seed.csv");
    let ts = TextStyle::dejavu();
    let at = |xlabel: &str| {
        let style = Style {
            xlabel: Some(xlabel.into()),
            dpi: 150.0,
            ..axes(472, 354)
        };
        let fig = build_figure(&file, &style, None).unwrap();
        let a = fig.axes.clone().unwrap();
        let frame = a.frame.unwrap();
        (
            a,
            frame[2] - frame[0],
            style.pt(style.font_size),
            fig.warnings,
        )
    };
    // Short: one line at the font size.
    let (a, _, font, w) = at("x (m)");
    assert_eq!(a.label_lines[0], (vec!["x (m)".to_string()], font));
    assert!(w.is_empty(), "{w:?}");
    // Long: two lines at 80 %, each within the axis.
    let (a, len, font, w) = at("Distance along the survey line from the first benchmark (m)");
    let (lines, px) = &a.label_lines[0];
    assert_eq!(lines.len(), 2);
    assert!((px - 0.8 * font).abs() < 1e-9);
    assert!(
        lines.iter().all(|l| ts.width(l, *px) <= len),
        "{lines:?} in {len}"
    );
    assert!(w.is_empty(), "{w:?}");
    // One long word: nothing fits, and the figure says so.
    let (_, _, _, w) = at("Distanceallalongthesurveylinefromthefirstbenchmarkandfurther");
    assert!(
        w.iter()
            .any(|w| w.contains("x axis label") && w.contains("overflows")),
        "{w:?}"
    );
}

#[test]
fn overlays_are_listed_in_the_legend_with_their_own_samples() {
    let file = load("examples/seed.csv");
    let style = Style {
        legend: true,
        tangents: true,
        knots: true,
        polygon: true,
        curvature_comb: true,
        names: vec!["natural spline".into()],
        ..axes(800, 560)
    };
    let fig = build_figure(&file, &style, None).unwrap();
    let names: Vec<&str> = fig.legend_entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "natural spline",
            "control polygon",
            "tangents",
            "curvature comb",
            "knots"
        ]
    );
    assert!(fig.legend_entries[1..].iter().all(|e| e.overlay.is_some()));
    // The samples are drawn inside the legend box.
    let list = display_list(&fig, &style).unwrap();
    let r = fig.legend.unwrap();
    let strokes_in_box = list
        .items
        .iter()
        .filter(|i| match i {
            Item::Stroke(s) => s.path.iter().all(|op| match op {
                splinefig::display::PathOp::Move(p) | splinefig::display::PathOp::Line(p) => {
                    contains(r, [p[0], p[1], p[0], p[1]])
                }
                _ => true,
            }),
            _ => false,
        })
        .count();
    assert!(strokes_in_box > 4, "{strokes_in_box}");
    // A lone unnamed series: no "curve 1" line, but the overlays are still listed.
    let lone = Style {
        names: Vec::new(),
        polygon: false,
        curvature_comb: false,
        knots: false,
        ..style
    };
    let fig = build_figure(&file, &lone, None).unwrap();
    let names: Vec<&str> = fig.legend_entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["tangents"]);
    assert!(
        fig.legend.is_some()
            && fig
                .notes
                .iter()
                .all(|n| n.starts_with("x increases along every curve")),
        "{:?}",
        fig.notes
    );
}

/// Markers keep at least their own radius of space from the frame: a marker's centre is a
/// whole marker (twice the radius) inside the plot area, on every side, at any size.
#[test]
fn markers_keep_their_radius_clear_of_the_frame() {
    for (input, w, h, size) in [
        ("examples/seed.csv", 600, 400, 9.0),
        ("tests/data/layout/decay.csv", 600, 400, 9.0),
        ("examples/seed.csv", 300, 200, 24.0),
        ("tests/data/negative.csv", 900, 120, 9.0),
    ] {
        let file = load(input);
        let style = Style {
            marker: MarkerShape::Circle,
            marker_size: size * 96.0 / 72.0,
            ..axes(w, h)
        };
        let fig = build_figure(&file, &style, None).unwrap();
        let plot = fig.plot;
        let list = display_list(&fig, &style).unwrap();
        let mut seen = 0;
        for item in &list.items {
            if let Item::Markers(m) = item {
                for c in &m.centres {
                    seen += 1;
                    let clear = (c[0] - plot[0])
                        .min(plot[2] - c[0])
                        .min(c[1] - plot[1])
                        .min(plot[3] - c[1]);
                    assert!(
                        clear >= style.marker_size,
                        "{input} at {size} pt: a marker centre {clear:.1} px from the frame, \
                         under the {:.1} px of a whole marker",
                        style.marker_size
                    );
                }
            }
        }
        assert!(seen > 0, "{input}: no markers drawn");
    }
}
