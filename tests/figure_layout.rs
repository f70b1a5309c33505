//! Figure layout checked geometrically: labels that never collide, overlays inside the
//! plot, the legend off the data, the axis factor clear of the labels, no grid line on the
//! frame, one-axis windows, log axes, 3D axis boxes and halos, marker density, series
//! styles. Each test states the rule; none compares against earlier output.

use crate::common::root;
use splinefig::{
    Color, FitOptions, ReadOptions, Style, display::Item, display::display_list,
    pipeline::fit_file, scene::build_figure, scene::file_viewport, spline::FittedFile, style::Dash,
    style::MarkerShape, style::Palette, style::PointLabels, style::Scale, style::SeriesStyle,
    style::View, text::TextStyle,
};

fn load(input: &str) -> FittedFile {
    load_with(input, &ReadOptions::default(), FitOptions::default())
}

fn load_with(input: &str, read: &ReadOptions, fit: FitOptions) -> FittedFile {
    fit_file(&root().join(input), read, fit).unwrap()
}

fn axes(width: u32, height: u32) -> Style {
    Style {
        width,
        height,
        axes: true,
        ..Style::default()
    }
}

type Rect = [f64; 4];

fn overlap(a: Rect, b: Rect) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

fn contains(outer: Rect, inner: Rect) -> bool {
    inner[0] >= outer[0] && inner[1] >= outer[1] && inner[2] <= outer[2] && inner[3] <= outer[3]
}

/// The boxes of every text item of a display list.
fn text_boxes(list: &splinefig::display::DisplayList) -> Vec<Rect> {
    list.items
        .iter()
        .filter_map(|i| match i {
            Item::Text(t) if t.angle == 0.0 => {
                let [x, y] = t.origin;
                let s = &t.text;
                Some([x, y - s.ascent, x + s.width, y + s.descent])
            }
            _ => None,
        })
        .collect()
}

#[test]
fn point_labels_overlap_nothing_and_stay_in_the_frame() {
    // Labels on every point of two crowded files, with axes, a title and a legend.
    for (input, labels) in [
        ("examples/seed.csv", PointLabels::Coords),
        ("tests/data/world.dat", PointLabels::Index),
        ("tests/data/layout/survey_close.csv", PointLabels::Coords),
    ] {
        let file = load(input);
        let style = Style {
            labels: Some(labels),
            legend: true,
            title: Some("A title over the plot".into()),
            xlabel: Some("x".into()),
            ylabel: Some("y".into()),
            ..axes(500, 320)
        };
        let fig = build_figure(&file, &style).unwrap();
        let ts = TextStyle::from_style(&style).unwrap();
        let frame = fig.axes.as_ref().unwrap().frame.unwrap();
        let mut boxes: Vec<Rect> = Vec::new();
        let mut count = 0;
        for c in &fig.curves {
            for (at, text) in &c.labels {
                let s = ts.shape(text, fig.font_px);
                let h = s.ascent + s.descent;
                boxes.push([
                    at[0] - s.width / 2.0,
                    at[1] - h / 2.0,
                    at[0] + s.width / 2.0,
                    at[1] + h / 2.0,
                ]);
                count += 1;
            }
        }
        assert!(count > 0, "{input}: some label is placed");
        let list = display_list(&fig, &style).unwrap();
        // Every other text: tick labels, title, axis labels, legend names.
        let label_texts = count;
        let all = text_boxes(&list);
        let legend_texts = if fig.legend.is_some() {
            fig.legend_entries.len()
        } else {
            0
        };
        let others: Vec<Rect> = all[..all.len() - label_texts - legend_texts].to_vec();
        for (i, b) in boxes.iter().enumerate() {
            assert!(
                contains(frame, *b),
                "{input}: label {b:?} leaves the frame {frame:?}"
            );
            for o in &boxes[..i] {
                assert!(!overlap(*b, *o), "{input}: labels {b:?} and {o:?} overlap");
            }
            if let Some(l) = fig.legend {
                assert!(!overlap(*b, l), "{input}: label {b:?} over the legend");
            }
            for o in &others {
                assert!(!overlap(*b, *o), "{input}: label {b:?} over text {o:?}");
            }
            // No marker under a label.
            for c in &fig.curves {
                let r = if c.lone {
                    (2.0 * style.stroke_width).max(3.0) / 2.0
                } else if c.marker == MarkerShape::None {
                    continue;
                } else {
                    style.marker_size / 2.0
                };
                for p in &c.points {
                    assert!(
                        !overlap(*b, [p[0] - r, p[1] - r, p[0] + r, p[1] + r]),
                        "{input}: label {b:?} over the marker at {p:?}"
                    );
                }
            }
        }
        let shown: usize = file.curves.iter().map(|c| c.spline.knots().len()).sum();
        if count < shown.min(10_000) {
            assert!(
                fig.warnings
                    .iter()
                    .any(|w| w.contains("point labels left out")),
                "{input}: dropped labels are counted: {:?}",
                fig.warnings
            );
        }
    }
}

#[test]
fn coordinate_labels_keep_the_digits_that_tell_neighbours_apart() {
    let file = load("tests/data/layout/survey_close.csv");
    let style = Style {
        labels: Some(PointLabels::Coords),
        ..Style {
            width: 1200,
            height: 900,
            ..Style::default()
        }
    };
    let fig = build_figure(&file, &style).unwrap();
    let labels: Vec<&str> = fig.curves[0]
        .labels
        .iter()
        .map(|(_, t)| t.as_str())
        .collect();
    assert_eq!(labels.len(), 5, "{labels:?}");
    assert!(labels.contains(&"(3500180.8, 5402100.0)"), "{labels:?}");
    assert!(labels.contains(&"(3500180.9, 5402100.2)"), "{labels:?}");
    let mut unique = labels.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), labels.len(), "every label is different");
    // One format per figure: the same number of decimals everywhere.
    for l in &labels {
        for n in l.trim_matches(|c| c == '(' || c == ')').split(", ") {
            assert_eq!(n.split('.').nth(1).map(str::len), Some(1), "{l}");
        }
    }
}

#[test]
fn overlays_fit_inside_the_plot_in_their_own_colours_above_the_markers() {
    let file = load("examples/seed.csv");
    for with_axes in [true, false] {
        let style = Style {
            tangents: true,
            curvature_comb: true,
            knots: true,
            marker: MarkerShape::Circle,
            ..if with_axes {
                axes(600, 400)
            } else {
                Style {
                    width: 600,
                    height: 400,
                    ..Style::default()
                }
            }
        };
        let fig = build_figure(&file, &style).unwrap();
        let p = fig.plot;
        let mut n = 0;
        for c in &fig.curves {
            for o in &c.overlays {
                for q in &o.points {
                    n += 1;
                    // Strictly inside: nothing was cut at the frame.
                    assert!(
                        q[0] > p[0] + 1.0
                            && q[0] < p[2] - 1.0
                            && q[1] > p[1] + 1.0
                            && q[1] < p[3] - 1.0,
                        "overlay point {q:?} at the edge of {p:?} (axes {with_axes})"
                    );
                }
            }
        }
        assert!(n > 100);
        let list = display_list(&fig, &style).unwrap();
        let last_marker = list
            .items
            .iter()
            .rposition(|i| matches!(i, Item::Markers(_)))
            .unwrap();
        let curve = fig.curves[0].color;
        let overlay_idx: Vec<usize> = list
            .items
            .iter()
            .enumerate()
            .filter_map(|(k, i)| match i {
                Item::Stroke(s)
                    if s.width < style.stroke_width
                        && s.color != Color::rgb(222, 222, 222)
                        && s.color != Color::rgb(34, 34, 34) =>
                {
                    Some(k)
                }
                Item::Stroke(s) if s.color == splinefig::display::TANGENT_COLOR => Some(k),
                _ => None,
            })
            .collect();
        assert!(!overlay_idx.is_empty());
        for k in overlay_idx {
            assert!(k > last_marker, "overlays are drawn above the markers");
            if let Item::Stroke(s) = &list.items[k] {
                assert_ne!(
                    Color { a: 255, ..s.color },
                    curve,
                    "overlay in the curve's colour"
                );
            }
        }
    }
}

#[test]
fn the_axis_factor_keeps_a_gap_after_the_last_tick_label() {
    let file = load("tests/data/tiny_range.csv");
    let style = axes(400, 300);
    let fig = build_figure(&file, &style).unwrap();
    let a = fig.axes.as_ref().unwrap();
    assert!(a.x_exponent.is_some());
    let ts = TextStyle::from_style(&style).unwrap();
    let (x, label) = a.x_ticks.last().unwrap();
    let right = x + ts.width_plain(label, a.font_px) / 2.0;
    assert!(
        a.x_exponent_x >= right + 0.3 * a.font_px,
        "factor at {} touches the last label ending at {right}",
        a.x_exponent_x
    );
    // ...and stays inside the image.
    let w = ts.width_plain(a.x_exponent.as_deref().unwrap(), a.font_px);
    assert!(a.x_exponent_x + w <= f64::from(style.width));
}

#[test]
fn no_grid_line_lies_on_or_next_to_the_frame() {
    for input in [
        "examples/seed.csv",
        "tests/data/negative.csv",
        "tests/data/tiny_range.csv",
    ] {
        let file = load(input);
        let style = Style {
            grid: true,
            ..axes(500, 400)
        };
        let fig = build_figure(&file, &style).unwrap();
        let [l, t, r, b] = fig.axes.as_ref().unwrap().frame.unwrap();
        let list = display_list(&fig, &style).unwrap();
        let mut grid = 0;
        for i in &list.items {
            if let Item::Stroke(s) = i
                && s.color == splinefig::display::GRID
            {
                grid += 1;
                let pts: Vec<[f64; 2]> = s
                    .path
                    .iter()
                    .filter_map(|op| match op {
                        splinefig::display::PathOp::Move(p)
                        | splinefig::display::PathOp::Line(p) => Some(*p),
                        _ => None,
                    })
                    .collect();
                let vertical = pts[0][0] == pts[1][0];
                let v = if vertical { pts[0][0] } else { pts[0][1] };
                let (lo, hi) = if vertical { (l, r) } else { (t, b) };
                assert!(
                    (v - lo).abs() > 4.0 && (hi - v).abs() > 4.0,
                    "{input}: grid line at {v} next to the frame {lo}..{hi}"
                );
            }
        }
        assert!(grid >= 4, "{input}");
    }
}

#[test]
fn the_legend_shows_one_named_curve_with_its_marker_off_the_data() {
    let file = load("tests/data/layout/one_named.dat");
    let style = Style {
        legend: true,
        marker: MarkerShape::Square,
        ..axes(500, 300)
    };
    let fig = build_figure(&file, &style).unwrap();
    let rect = fig.legend.expect("a legend for one named curve");
    assert_eq!(fig.legend_entries[0].name, "calibration");
    let list = display_list(&fig, &style).unwrap();
    let in_legend = list.items.iter().any(|i| match i {
        Item::Markers(m) => m
            .centres
            .iter()
            .all(|c| contains(rect, [c[0], c[1], c[0], c[1]])),
        _ => false,
    });
    assert!(in_legend, "the sample has the marker");
}

#[test]
fn the_legend_covers_no_curve_or_marker_and_never_leaves_the_image() {
    for (input, w, h) in [
        ("tests/data/blocks.txt", 400, 300),
        ("tests/data/world.dat", 800, 500),
        ("tests/data/layout/many_series.dat", 400, 300),
        ("tests/data/layout/five_runs.dat", 500, 350),
    ] {
        let file = load(input);
        let style = Style {
            legend: true,
            // world.dat is one series without a name: named, so that it has a legend.
            names: if input.ends_with("world.dat") {
                vec!["coastlines".into()]
            } else {
                Vec::new()
            },
            ..axes(w, h)
        };
        let fig = build_figure(&file, &style).unwrap();
        let r = fig.legend.unwrap();
        assert!(
            contains([0.0, 0.0, f64::from(w), f64::from(h)], r),
            "{input}: legend {r:?} leaves the image"
        );
        for c in &fig.curves {
            for p in c.paths.iter().flatten() {
                assert!(
                    !contains(r, [p[0], p[1], p[0], p[1]]),
                    "{input}: curve under the legend"
                );
            }
            for p in &c.points {
                let m = style.marker_size / 2.0;
                assert!(
                    !overlap(r, [p[0] - m, p[1] - m, p[0] + m, p[1] + m]),
                    "{input}: marker under the legend"
                );
            }
        }
        if input.contains("many") {
            let last = &fig.legend_entries.last().unwrap().name;
            assert!(
                last.starts_with("and ") && last.ends_with(" more"),
                "{last}"
            );
        }
    }
}

#[test]
fn a_window_on_one_axis_is_shown_exactly_and_the_other_adapts() {
    let file = load("examples/seed.csv");
    let style = Style {
        xlim: Some([2500.0, 4500.0]),
        ..axes(600, 400)
    };
    let vp = file_viewport(&file, &style).unwrap();
    let (x, _) = vp.window();
    assert!(
        (x[0] - 2500.0).abs() < 1e-6 && (x[1] - 4500.0).abs() < 1e-6,
        "{x:?}"
    );
    let style = Style {
        ylim: Some([1500.0, 2000.0]),
        ..axes(600, 400)
    };
    let (_, y) = file_viewport(&file, &style).unwrap().window();
    assert!(
        (y[0] - 1500.0).abs() < 1e-6 && (y[1] - 2000.0).abs() < 1e-6,
        "{y:?}"
    );
}

#[test]
fn tight_margins_fit_a_wide_short_figure() {
    let file = load("examples/seed.csv");
    let style = Style {
        width: 576,
        height: 96,
        axes: true,
        ..Style::default()
    };
    let fig = build_figure(&file, &style).unwrap();
    let f = fig.axes.unwrap().frame.unwrap();
    assert!(f[3] - f[1] > 20.0, "{f:?}");
    // The border is the margin: the tick labels start right after it.
    assert!(f[0] < 80.0);
}

#[test]
fn log_axes_space_decades_evenly_and_refuse_non_positive_data() {
    let file = load("tests/data/layout/decay.csv");
    let style = Style {
        yscale: Scale::Log,
        ..axes(600, 400)
    };
    let fig = build_figure(&file, &style).unwrap();
    let a = fig.axes.as_ref().unwrap();
    let labels: Vec<&str> = a.y_ticks.iter().map(|(_, l)| l.as_str()).collect();
    // 10000 would need five digits: the whole axis is in powers of ten.
    assert_eq!(labels, ["10¹", "10²", "10³", "10⁴", "10⁵"], "{labels:?}");
    let gaps: Vec<f64> = a.y_ticks.windows(2).map(|w| w[0].0 - w[1].0).collect();
    for g in &gaps {
        assert!((g - gaps[0]).abs() < 1e-6, "{gaps:?}");
    }
    // 2, 3, ..., 9 times each decade: eight minor ticks between 10 and 100.
    let (y10, y100) = (a.y_ticks[0].0, a.y_ticks[1].0);
    let between = a.y_minor.iter().filter(|&&m| m < y10 && m > y100).count();
    assert_eq!(between, 8);
    let two = a.y_minor.iter().find(|&&m| m < y10).copied().unwrap();
    assert!(
        (two - (y10 + 2f64.log10() * (y100 - y10))).abs() < 1e-6,
        "20 is at log10 2 of a decade"
    );
    // The curve passes through the points as mapped: log10 of the counts.
    let c = &fig.curves[0];
    let p = c.points[3];
    let (y10, y100) = (a.y_ticks[0].0, a.y_ticks[1].0);
    let v = 1e5 * (-0.6f64 * 5.0).exp() + 3.0;
    let expect = y10 + (v.log10() - 1.0) * (y100 - y10);
    assert!((p[1] - expect).abs() < 0.01, "{} vs {expect}", p[1]);
    // Zero on a log axis is an error naming it.
    let e = build_figure(
        &load("examples/seed.csv"),
        &Style {
            yscale: Scale::Log,
            ..Style::default()
        },
    );
    assert!(e.is_ok());
    let zero = load("tests/data/blocks.txt");
    let e = build_figure(
        &zero,
        &Style {
            yscale: Scale::Log,
            ..Style::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("--yscale log needs positive y values"), "{e}");
}

#[test]
fn minor_ticks_sit_between_the_labelled_ones() {
    let file = load("examples/seed.csv");
    let style = Style {
        minor_ticks: true,
        ..axes(600, 400)
    };
    let fig = build_figure(&file, &style).unwrap();
    let a = fig.axes.unwrap();
    assert!(a.x_minor.len() >= 3 * (a.x_ticks.len() - 1));
    for m in &a.x_minor {
        assert!(a.x_ticks.iter().all(|(x, _)| (x - m).abs() > 1.0));
    }
}

#[test]
fn a_3d_view_with_axes_gets_a_box_and_crossings_get_halos() {
    let read = ReadOptions {
        three_d: true,
        ..ReadOptions::default()
    };
    let helix = load_with("tests/data/helix.txt", &read, FitOptions::default());
    let style = Style {
        axes: true,
        ..Style {
            width: 600,
            height: 600,
            ..Style::default()
        }
    };
    let fig = build_figure(&helix, &style).unwrap();
    let b = fig.box3d.as_ref().expect("an axis box");
    assert_eq!(b.edges.len(), 12);
    assert_eq!(
        b.edges.iter().filter(|e| e.2).count(),
        3,
        "three hidden edges"
    );
    assert!(b.ticks.len() >= 6 && b.labels.len() >= 6);
    assert_eq!(b.names.len(), 3);
    // Every box corner and label is inside the image.
    for (c, _) in b.labels.iter().chain(&b.names) {
        assert!(
            c[0] > 0.0 && c[1] > 0.0 && c[0] < 600.0 && c[1] < 600.0,
            "{c:?}"
        );
    }
    // The box's ticks come after the markers: a point on a box edge has its marker there,
    // and a tick at it stays visible on top.
    let list = display_list(&fig, &style).unwrap();
    let last_marker = list
        .items
        .iter()
        .rposition(|i| matches!(i, Item::Markers(_)))
        .expect("markers");
    for (p, q) in &b.ticks {
        let at = list
            .items
            .iter()
            .position(|i| match i {
                Item::Stroke(st) => {
                    st.path
                        == [
                            splinefig::display::PathOp::Move(*p),
                            splinefig::display::PathOp::Line(*q),
                        ]
                }
                _ => false,
            })
            .expect("a stroke for every box tick");
        assert!(at > last_marker, "a box tick under the markers");
    }
    let knot = load_with(
        "tests/data/layout/trefoil.txt",
        &read,
        FitOptions {
            end_condition: splinefig::EndCondition::Periodic,
            ..FitOptions::default()
        },
    );
    let style = Style {
        view: Some(View::Angles {
            azimuth: 30.0,
            elevation: 70.0,
        }),
        ..Style::default()
    };
    let fig = build_figure(&knot, &style).unwrap();
    // A trefoil seen from above crosses itself three times.
    assert!(fig.halos.len() >= 3, "{}", fig.halos.len());
    let flat = build_figure(&load("tests/data/world.dat"), &Style::default()).unwrap();
    assert!(flat.halos.is_empty() && flat.box3d.is_none());
}

#[test]
fn marker_auto_leaves_dense_curves_clean() {
    let dense = load("tests/data/layout/lissajous_9612.csv");
    let fig = build_figure(&dense, &Style::default()).unwrap();
    assert_eq!(fig.curves[0].marker, MarkerShape::None);
    let list = display_list(&fig, &Style::default()).unwrap();
    assert!(!list.items.iter().any(|i| matches!(i, Item::Markers(_))));
    let sparse = build_figure(&load("examples/seed.csv"), &Style::default()).unwrap();
    assert_eq!(sparse.curves[0].marker, MarkerShape::Circle);
    // An explicit shape is kept however dense.
    let style = Style {
        marker: MarkerShape::Diamond,
        ..Style::default()
    };
    assert_eq!(
        build_figure(&dense, &style).unwrap().curves[0].marker,
        MarkerShape::Diamond
    );
}

#[test]
fn series_styles_cycle_dashes_markers_and_colours() {
    let file = load("tests/data/layout/five_runs.dat");
    let style = Style {
        series_style: SeriesStyle::Auto,
        palette: Palette::Grey,
        legend: true,
        ..axes(600, 400)
    };
    let fig = build_figure(&file, &style).unwrap();
    let looks: Vec<(Dash, MarkerShape, Color)> = fig
        .curves
        .iter()
        .map(|c| (c.dash, c.marker, c.color))
        .collect();
    for (i, a) in looks.iter().enumerate() {
        for b in &looks[..i] {
            assert!(a.0 != b.0 || a.1 != b.1, "series look alike: {a:?} {b:?}");
        }
    }
    assert_eq!(looks[1].0, Dash::Dashed);
    assert!(
        looks.iter().all(|l| l.2.r == l.2.g && l.2.g == l.2.b),
        "greys"
    );
    // A dashed curve is cut into pieces.
    assert!(fig.curves[1].paths.len() > 5);
    // The legend shows each series' dash and marker.
    assert_eq!(fig.legend_entries[2].dash, Dash::Dotted);
    assert_eq!(fig.legend_entries[2].marker, MarkerShape::Triangle);
    // Colours given per series cycle.
    let style = Style {
        stroke_colors: vec![Color::rgb(255, 0, 0), Color::rgb(0, 0, 255)],
        ..axes(600, 400)
    };
    let fig = build_figure(&file, &style).unwrap();
    let colors: Vec<Color> = fig.curves.iter().map(|c| c.color).collect();
    assert_eq!(colors[0], colors[2]);
    assert_eq!(colors[1], Color::rgb(0, 0, 255));
}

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
        aspect: splinefig::style::Aspect::Fill,
        ..axes(w, h)
    };
    let cases: Vec<(FittedFile, Style, &str)> = vec![
        // 8 cm x 6 cm at 300 dpi: the y axis had the single label 0.0.
        (
            load("tests/data/airfoils/naca2412_selig.dat"),
            Style {
                aspect: splinefig::style::Aspect::Equal,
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
        let fig = build_figure(&file, &style).unwrap();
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
        view: Some(View::Iso),
        dpi: 300.0,
        ..axes(1417, 1417)
    };
    let fig = build_figure(&file, &style).unwrap();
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
        yscale: Scale::Log,
        ..axes(500, 400)
    };
    let file =
        splinefig::pipeline::fit_point_file_for(&points, FitOptions::default(), &style).unwrap();
    assert_eq!(file.log_coords, [false, true, false]);
    let fig = build_figure(&file, &style).unwrap();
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
        ylim: Some([1e-9, 1e7]),
        ..style.clone()
    };
    let file =
        splinefig::pipeline::fit_point_file_for(&points, FitOptions::default(), &data).unwrap();
    assert_eq!(file.log_coords, [false; 3]);
    let fig = build_figure(&file, &data).unwrap();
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
    let file =
        splinefig::pipeline::fit_point_file_for(&points, FitOptions::default(), &labelled).unwrap();
    let fig = build_figure(&file, &labelled).unwrap();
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
        yscale: Scale::Log,
        ..axes(400, 300)
    };
    let e = splinefig::pipeline::fit_point_file_for(&points, FitOptions::default(), &style)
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
    let file = splinefig::pipeline::fit_point_file(&points, FitOptions::default()).unwrap();
    assert_eq!(file.time_axes, [true, false, false]);
    let style = Style {
        aspect: splinefig::style::Aspect::Fill,
        ..axes(800, 400)
    };
    let fig = build_figure(&file, &style).unwrap();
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
    let fig2 = build_figure(&file, &berlin).unwrap();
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
    assert!(build_figure(&file, &bad).is_err());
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
        let fig = build_figure(&file, &style).unwrap();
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
    let fig = build_figure(&file, &style).unwrap();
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
    let fig = build_figure(&file, &lone).unwrap();
    let names: Vec<&str> = fig.legend_entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["tangents"]);
    assert!(
        fig.legend.is_some() && fig.notes.is_empty(),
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
        let fig = build_figure(&file, &style).unwrap();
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
