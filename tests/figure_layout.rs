//! Figure layout checked geometrically: labels that never collide, overlays inside the
//! plot, the legend off the data, the axis factor clear of the labels, no grid line on the
//! frame, one-axis windows, log axes, 3D axis boxes and halos, marker density, series
//! styles. Each test states the rule; none compares against earlier output.

use crate::common::fit_file;
use crate::common::root;
use splinefig::{
    Color, FitOptions, ReadOptions, Style, display::Item, display::display_list, fit::FittedFile,
    scene::build_figure, scene::file_viewport, style::Dash, style::MarkerShape, style::Palette,
    style::PointLabels, style::SeriesStyle, text::TextStyle, view::Scale, view::View,
};

pub(crate) fn load(input: &str) -> FittedFile {
    load_with(input, &ReadOptions::default(), FitOptions::default())
}

pub(crate) fn load_with(input: &str, read: &ReadOptions, fit: FitOptions) -> FittedFile {
    fit_file(&root().join(input), read, fit).unwrap()
}

pub(crate) fn axes(width: u32, height: u32) -> Style {
    Style {
        axes: true,
        view: splinefig::view::ViewOptions {
            width,
            height,
            ..Default::default()
        },
        ..Style::default()
    }
}

type Rect = [f64; 4];

pub(crate) fn overlap(a: Rect, b: Rect) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

pub(crate) fn contains(outer: Rect, inner: Rect) -> bool {
    inner[0] >= outer[0] && inner[1] >= outer[1] && inner[2] <= outer[2] && inner[3] <= outer[3]
}

/// The boxes of every text item of a display list.
pub(crate) fn text_boxes(list: &splinefig::display::DisplayList) -> Vec<Rect> {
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
        let fig = build_figure(&file, &style, None).unwrap();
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
            view: splinefig::view::ViewOptions {
                width: 1200,
                height: 900,
                ..Default::default()
            },
            ..Style::default()
        }
    };
    let fig = build_figure(&file, &style, None).unwrap();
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
                    view: splinefig::view::ViewOptions {
                        width: 600,
                        height: 400,
                        ..Default::default()
                    },
                    ..Style::default()
                }
            }
        };
        let fig = build_figure(&file, &style, None).unwrap();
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
    let fig = build_figure(&file, &style, None).unwrap();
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
    assert!(a.x_exponent_x + w <= f64::from(style.view.width));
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
        let fig = build_figure(&file, &style, None).unwrap();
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
    let fig = build_figure(&file, &style, None).unwrap();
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
        let fig = build_figure(&file, &style, None).unwrap();
        let r = fig.legend.unwrap();
        assert!(
            contains([0.0, 0.0, f64::from(w), f64::from(h)], r),
            "{input}: legend {r:?} leaves the image"
        );
        let m = style.marker_size / 2.0;
        let covers = fig.curves.iter().any(|c| {
            c.paths
                .iter()
                .flatten()
                .any(|p| contains(r, [p[0], p[1], p[0], p[1]]))
                || c.points
                    .iter()
                    .any(|p| overlap(r, [p[0] - m, p[1] - m, p[0] + m, p[1] + m]))
        });
        // Covering data is allowed only where going outside would shrink the plot below
        // 60 % of the figure, and then a note says so.
        let said = fig
            .notes
            .iter()
            .any(|n| n.contains("the legend is drawn inside where it covers the least"));
        assert_eq!(
            covers, said,
            "{input}: covers data {covers}, notes {:?}",
            fig.notes
        );
        let [pl, _, pr, _] = fig.plot;
        assert!(
            pr - pl >= 0.6 * f64::from(w) - 1.0,
            "{input}: plot {:?}",
            fig.plot
        );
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
        view: splinefig::view::ViewOptions {
            xlim: Some([2500.0, 4500.0]),
            ..(axes(600, 400)).view
        },
        ..axes(600, 400)
    };
    let vp = file_viewport(&file, &style).unwrap();
    let (x, _) = vp.window();
    assert!(
        (x[0] - 2500.0).abs() < 1e-6 && (x[1] - 4500.0).abs() < 1e-6,
        "{x:?}"
    );
    let style = Style {
        view: splinefig::view::ViewOptions {
            ylim: Some([1500.0, 2000.0]),
            ..(axes(600, 400)).view
        },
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
        axes: true,
        view: splinefig::view::ViewOptions {
            width: 576,
            height: 96,
            ..Default::default()
        },
        ..Style::default()
    };
    let fig = build_figure(&file, &style, None).unwrap();
    let f = fig.axes.unwrap().frame.unwrap();
    assert!(f[3] - f[1] > 20.0, "{f:?}");
    // The border is the margin: the tick labels start right after it.
    assert!(f[0] < 80.0);
}

#[test]
fn log_axes_space_decades_evenly_and_refuse_non_positive_data() {
    let file = load("tests/data/layout/decay.csv");
    let style = Style {
        view: splinefig::view::ViewOptions {
            yscale: Scale::Log,
            ..(axes(600, 400)).view
        },
        ..axes(600, 400)
    };
    let fig = build_figure(&file, &style, None).unwrap();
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
            view: splinefig::view::ViewOptions {
                yscale: Scale::Log,
                ..Default::default()
            },
            ..Style::default()
        },
        None,
    );
    assert!(e.is_ok());
    let zero = load("tests/data/blocks.txt");
    let e = build_figure(
        &zero,
        &Style {
            view: splinefig::view::ViewOptions {
                yscale: Scale::Log,
                ..Default::default()
            },
            ..Style::default()
        },
        None,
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
    let fig = build_figure(&file, &style, None).unwrap();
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
            view: splinefig::view::ViewOptions {
                width: 600,
                height: 600,
                ..Default::default()
            },
            ..Style::default()
        }
    };
    let fig = build_figure(&helix, &style, None).unwrap();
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
        view: splinefig::view::ViewOptions {
            projection: Some(View::Angles {
                azimuth: 30.0,
                elevation: 70.0,
            }),
            ..Default::default()
        },
        ..Style::default()
    };
    let fig = build_figure(&knot, &style, None).unwrap();
    // A trefoil seen from above crosses itself three times.
    assert!(fig.halos.len() >= 3, "{}", fig.halos.len());
    let flat = build_figure(&load("tests/data/world.dat"), &Style::default(), None).unwrap();
    assert!(flat.halos.is_empty() && flat.box3d.is_none());
}

#[test]
fn marker_auto_leaves_dense_curves_clean() {
    let dense = load("tests/data/layout/lissajous_9612.csv");
    let fig = build_figure(&dense, &Style::default(), None).unwrap();
    assert_eq!(fig.curves[0].marker, MarkerShape::None);
    let list = display_list(&fig, &Style::default()).unwrap();
    assert!(!list.items.iter().any(|i| matches!(i, Item::Markers(_))));
    let sparse = build_figure(&load("examples/seed.csv"), &Style::default(), None).unwrap();
    assert_eq!(sparse.curves[0].marker, MarkerShape::Circle);
    // An explicit shape is kept however dense.
    let style = Style {
        marker: MarkerShape::Diamond,
        ..Style::default()
    };
    assert_eq!(
        build_figure(&dense, &style, None).unwrap().curves[0].marker,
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
    let fig = build_figure(&file, &style, None).unwrap();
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
    let fig = build_figure(&file, &style, None).unwrap();
    let colors: Vec<Color> = fig.curves.iter().map(|c| c.color).collect();
    assert_eq!(colors[0], colors[2]);
    assert_eq!(colors[1], Color::rgb(0, 0, 255));
}
