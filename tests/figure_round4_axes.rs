//! Figures, round 4 (issue 41), the axes' rules: log and date ticks, the data margin,
//! small figures, reversed axes and weights; checked on the scene's geometry.

use super::figure_round4::{scene, two_series};
use splinefig::{Figure, FitOptions, fit::fit_point_file, parse_points};

/// Rule 4: log axes as a careful hand draws them: a major tick on every decade, the
/// labelled ones on a regular stride, minor ticks at 2..9 always; under two decades the
/// multiples 2, 3 and 5 are labelled too.
#[test]
fn log_axes_tick_every_decade_and_label_a_regular_stride() {
    // Log-log over 1e-3 .. 1e5 by 1e-2 .. 1e9 (a power law), single column.
    let power: String = (0..=16)
        .map(|i| {
            let x = 10f64.powf(-3.0 + 0.5 * f64::from(i));
            format!(
                "{x:e} {:e}\n",
                1e-2 * 10f64.powf(11.0 * f64::from(i) / 16.0)
            )
        })
        .collect();
    let flags = [
        ("size", "8.5cmx6cm"),
        ("dpi", "300"),
        ("axes", "true"),
        ("xscale", "log"),
        ("yscale", "log"),
    ];
    let (s, _) = scene(&power, &flags);
    let a = s.axes.as_ref().unwrap();
    for (ticks, minor, decades) in [(&a.x_ticks, &a.x_minor, 9), (&a.y_ticks, &a.y_minor, 12)] {
        // Every decade of the data has a tick (the 5 % margin may show one more each side),
        // evenly spaced.
        assert!(ticks.len() >= decades, "a tick on every decade: {ticks:?}");
        let step = ticks[1].0 - ticks[0].0;
        assert!(
            ticks
                .windows(2)
                .all(|w| (w[1].0 - w[0].0 - step).abs() < 0.5)
        );
        let labelled: Vec<usize> = (0..ticks.len())
            .filter(|&i| !ticks[i].1.is_empty())
            .collect();
        assert!(labelled.len() >= 3, "{ticks:?}");
        let stride = labelled[1] - labelled[0];
        assert!(
            labelled.windows(2).all(|w| w[1] - w[0] == stride),
            "irregular: {ticks:?}"
        );
        // Minor ticks in every decade (2..9, or 2 and 5 where decades are tight).
        let between = |i: usize| {
            let (a, b) = (ticks[i].0, ticks[i + 1].0);
            minor
                .iter()
                .filter(|m| (a.min(b)..a.max(b)).contains(m))
                .count()
        };
        assert!(
            (0..ticks.len() - 1).all(|i| [2, 8].contains(&between(i))),
            "{minor:?}"
        );
    }
    // Semilog over 2 .. 30: 2, 3 and 5 are labelled below 10, and minor ticks are drawn.
    let semi: String = (0..=14)
        .map(|i| {
            format!(
                "{} {}\n",
                f64::from(i),
                2.0 * 15f64.powf(f64::from(i) / 14.0)
            )
        })
        .collect();
    let (s, _) = scene(
        &semi,
        &[
            ("size", "8.5cmx6cm"),
            ("dpi", "300"),
            ("axes", "true"),
            ("yscale", "log"),
        ],
    );
    let a = s.axes.as_ref().unwrap();
    let labels: Vec<&str> = a.y_ticks.iter().map(|t| t.1.as_str()).collect();
    // (2, 3, 5 where the labels fit; on this 6 cm figure 2 and 5.)
    for want in ["2", "5", "10", "20"] {
        assert!(labels.contains(&want), "{labels:?}");
    }
    assert!(!a.y_minor.is_empty());
}

/// Rule 5: date axes dense enough: 5 to 9 ticks on 16 cm on calendar steps, the context
/// (year or date) written once as the axis' offset instead of widening the first label,
/// and half-monthly ticks that start every month with its name.
#[test]
fn date_axes_get_five_to_nine_ticks_on_calendar_steps() {
    let series = |start: i64, step: i64, n: i64| {
        let mut s = String::from("time,value\n");
        for i in 0..n {
            let t = jiff::Timestamp::from_second(start + i * step).unwrap();
            s += &format!("{},{}\n", t.strftime("%Y-%m-%dT%H:%M:%S"), (i * 7) % 13);
        }
        s
    };
    let start = 1_773_014_400; // 2026-03-09T00:00:00Z
    let wide = [("size", "16cmx6cm"), ("dpi", "150"), ("axes", "true")];
    // 3 days of hourly data; 90 minutes of data every 10 s.
    for text in [series(start, 3600, 72), series(start + 36_000, 10, 540)] {
        let (s, _) = scene(&text, &wide);
        let a = s.axes.as_ref().unwrap();
        let n = a.x_ticks.len();
        assert!((5..=9).contains(&n), "{n} ticks: {:?}", a.x_ticks);
        assert_eq!(a.x_offset.as_deref(), Some("2026-03-09"), "{:?}", a.x_ticks);
        // No label repeats the date the offset carries.
        assert!(
            a.x_ticks.iter().all(|t| !t.1.contains("2026")),
            "{:?}",
            a.x_ticks
        );
        // One calendar step (hours and minutes are uniform in UTC): equal pixel gaps.
        let gaps: Vec<f64> = a.x_ticks.windows(2).map(|w| w[1].0 - w[0].0).collect();
        assert!(gaps.iter().all(|g| (g - gaps[0]).abs() < 0.5), "{gaps:?}");
    }
    // Four months of days: ticks on the 1st and 15th, the months named.
    let (s, _) = scene(&series(1_772_323_200, 86_400, 120), &wide);
    let labels: Vec<&str> = s
        .axes
        .as_ref()
        .unwrap()
        .x_ticks
        .iter()
        .map(|t| t.1.as_str())
        .collect();
    for want in ["Mar", "15", "Apr", "May", "Jun"] {
        assert!(labels.contains(&want), "{labels:?}");
    }
}

/// Rule 6: with axes drawn, the data keeps a margin of 5 % of its span from the frame by
/// default (matplotlib's); `--data-margin` sets it, 0 allowed; a bad value is refused.
#[test]
fn curves_keep_a_data_margin_from_the_frame() {
    let line: String = (0..=10).map(|i| format!("{i} {}\n", i * i)).collect();
    let gaps = |margin: Option<&'static str>| {
        let mut flags = vec![("axes", "true"), ("marker", "none"), ("aspect", "fill")];
        if let Some(m) = margin {
            flags.push(("data-margin", m));
        }
        let (s, _) = scene(&line, &flags);
        let f = s.axes.as_ref().unwrap().frame.unwrap();
        let pts: Vec<[f64; 2]> = s.curves.iter().flat_map(|c| c.points.clone()).collect();
        let min = |k: usize| pts.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
        let max = |k: usize| pts.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
        let (w, h) = (f[2] - f[0], f[3] - f[1]);
        [
            (min(0) - f[0]) / w,
            (f[2] - max(0)) / w,
            (min(1) - f[1]) / h,
            (f[3] - max(1)) / h,
        ]
    };
    // 5 % of the span on each side: 0.05 / 1.1 of the frame, and a pixel for the stroke.
    for g in gaps(None) {
        assert!(g > 0.045 && g < 0.06, "{:?}", gaps(None));
    }
    for g in gaps(Some("0")) {
        assert!(g < 0.01, "{:?}", gaps(Some("0")));
    }
    for g in gaps(Some("10%")) {
        assert!(g > 0.08, "{:?}", gaps(Some("10%")));
    }
    let err = Figure::new()
        .set("data-margin", "-1")
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("data-margin") && err.contains("fraction"),
        "{err}"
    );
}

/// Rule 11: weights that fit the size: at 8.5 x 6 cm the default curve and markers are at
/// most matplotlib's 1.5 pt and 6 pt, the default figure keeps 2.25 pt and 9 pt, a width
/// given is kept, and the SVG keeps the exact physical size asked.
#[test]
fn default_weights_fit_the_figure_size_and_svg_keeps_the_size() {
    let style = |flags: &[(&str, &str)]| {
        let mut f = Figure::new();
        for (k, v) in flags {
            f = f.set(k, v).unwrap();
        }
        f.resolved_style().unwrap()
    };
    let column = style(&[("size", "8.5cmx6cm"), ("dpi", "600")]);
    assert!(column.stroke_width <= column.pt(1.5) && column.stroke_width >= column.pt(0.5));
    assert!(column.marker_size <= column.pt(6.0) && column.marker_size >= column.pt(4.0));
    let default = style(&[]);
    assert!((default.stroke_width - default.pt(2.25)).abs() < 1e-9);
    assert!((default.marker_size - default.pt(9.0)).abs() < 1e-9);
    let given = style(&[
        ("size", "8.5cmx6cm"),
        ("dpi", "600"),
        ("stroke-width", "2pt"),
    ]);
    assert!((given.stroke_width - given.pt(2.0)).abs() < 1e-9);
    let svg = Figure::new()
        .set("size", "8.5cmx6cm")
        .unwrap()
        .set("dpi", "300")
        .unwrap()
        .curve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], Default::default())
        .fitted()
        .unwrap()
        .render_with(splinefig::OutputFormat::Svg, None, |_| {})
        .unwrap();
    let head = String::from_utf8_lossy(&svg[..400.min(svg.len())]).to_string();
    // 8.5 cm = 240.9449 pt and 6 cm = 170.0787 pt, not 1004 and 709 pixels at 300 dpi.
    assert!(
        head.contains(r#"width="240.9449pt" height="170.0787pt""#),
        "{head}"
    );
}

/// Rule 9: a window whose first bound is larger draws that axis reversed, and
/// `--invert-x`/`--invert-y` reverse an automatic window, on linear, log and date axes.
#[test]
fn reversed_axes_run_the_other_way() {
    let num = |l: &str| l.replace('\u{2212}', "-").parse::<f64>().unwrap();
    // Labelled values along the axis, in pixel order (left to right, top to bottom).
    let along = |ticks: &[(f64, String)]| {
        let mut t: Vec<(f64, String)> = ticks.iter().filter(|t| !t.1.is_empty()).cloned().collect();
        t.sort_by(|a, b| a.0.total_cmp(&b.0));
        t
    };
    let depth: String = (0..=20)
        .map(|i| format!("{} {}\n", -3 * i, (i * 7) % 11))
        .collect();
    let (s, _) = scene(&depth, &[("axes", "true"), ("xlim", "0,-60")]);
    let a = s.axes.as_ref().unwrap();
    let x: Vec<f64> = along(&a.x_ticks).iter().map(|t| num(&t.1)).collect();
    assert!(
        x.windows(2).all(|w| w[1] < w[0]),
        "falling to the right: {x:?}"
    );
    assert_eq!((x[0], x[x.len() - 1]), (0.0, -60.0));
    // The first point (x = 0) is drawn at the left.
    let p0 = s.curves[0].points[0][0];
    assert!(s.curves[0].points.iter().all(|p| p[0] >= p0 - 1e-9));
    // The same axis by flag on the automatic window.
    let (s, _) = scene(&depth, &[("axes", "true"), ("invert-x", "true")]);
    let x: Vec<f64> = along(&s.axes.as_ref().unwrap().x_ticks)
        .iter()
        .map(|t| num(&t.1))
        .collect();
    assert!(x.windows(2).all(|w| w[1] < w[0]), "{x:?}");
    // A log y axis inverted: decades grow downwards.
    let power: String = (0..=8)
        .map(|i| format!("{i} {:e}\n", 10f64.powi(i)))
        .collect();
    let (s, _) = scene(
        &power,
        &[("axes", "true"), ("yscale", "log"), ("invert-y", "true")],
    );
    let y = along(&s.axes.as_ref().unwrap().y_ticks);
    assert!(
        y.first().unwrap().1.contains('⁰') || y.first().unwrap().1 == "1",
        "{y:?}"
    );
    // A date x axis reversed: the last day on the left.
    let mut dates = String::from("day,value\n");
    for d in 1..=20 {
        dates += &format!("2026-03-{d:02},{}\n", d % 7);
    }
    let (s, _) = scene(&dates, &[("axes", "true"), ("invert-x", "true")]);
    let pts = &s.curves[0].points;
    assert!(pts[0][0] > pts[pts.len() - 1][0]);
    // Equal bounds are refused, naming the rule.
    let err = Figure::new().set("xlim", "5,5").err().unwrap().to_string();
    assert!(err.contains("reversed"), "{err}");
}

/// Rule 7: small and thin figures lay out: a 16 x 2 cm strip without flags, a 2 x 1 cm
/// inset; no empty band above a frame without a title; a refusal names what takes the
/// room; a wrapped title is never smaller than the tick labels.
#[test]
fn small_and_thin_figures_lay_out() {
    let strip = [("size", "16cmx2cm"), ("dpi", "300"), ("axes", "true")];
    let (s, style) = scene(&two_series(), &strip);
    let a = s.axes.as_ref().unwrap();
    for t in [&a.x_ticks, &a.y_ticks] {
        assert!(t.iter().filter(|t| !t.1.is_empty()).count() >= 2, "{t:?}");
    }
    // Above the frame: the border and at most half a tick label, not 13 pt.
    let frame = a.frame.unwrap();
    let line = a.font_px * 1.25;
    assert!(
        frame[1] <= style.view.margin + 0.5 * line + 1.0,
        "frame top {}",
        frame[1]
    );
    assert!(frame[1] < style.pt(13.0), "frame top {}", frame[1]);
    // A 2 x 1 cm inset lays out.
    let inset = [("size", "2cmx1cm"), ("dpi", "300"), ("axes", "true")];
    let (s, _) = scene(&two_series(), &inset);
    let a = s.axes.as_ref().unwrap();
    assert!(a.frame.is_some());
    // Even its 0.4 cm y axis keeps 2 labelled ticks (rule 3's floor).
    for t in [&a.x_ticks, &a.y_ticks] {
        assert!(t.iter().filter(|t| !t.1.is_empty()).count() >= 2, "{t:?}");
    }
    // With a title and both axis labels the words shrink with the tick labels: a 3 x 2 cm
    // inset keeps 2 labelled ticks a side and its labels fit; at 2 x 1.5 cm, where the
    // text at its floor leaves the y axis one tick, a warning says so.
    let words = [
        ("dpi", "600"),
        ("axes", "true"),
        ("title", "Response"),
        ("xlabel", "time (s)"),
        ("ylabel", "amp"),
    ];
    let with = |size: &'static str| {
        let opts: Vec<(&str, &str)> = words.iter().copied().chain([("size", size)]).collect();
        scene(&two_series(), &opts).0
    };
    let s = with("3cmx2cm");
    let a = s.axes.as_ref().unwrap();
    assert_eq!(a.label_too_long, [false, false]);
    // The title came down from 12 pt (at 600 dpi, 100 px) to make room.
    assert!(a.title_px < 90.0, "title {} px", a.title_px);
    for t in [&a.x_ticks, &a.y_ticks] {
        assert!(t.iter().filter(|t| !t.1.is_empty()).count() >= 2, "{t:?}");
    }
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let s = with("2cmx1.5cm");
    assert!(
        s.warnings
            .iter()
            .any(|w| w.contains("the y axis has room for 1 labelled tick")),
        "{:?}",
        s.warnings
    );
    // Too much text for 2 x 1 cm: the refusal names what takes the room.
    let mut figure = Figure::new();
    for (k, v) in inset
        .iter()
        .chain(&[("title", "Response"), ("xlabel", "time (s)")])
    {
        figure = figure.set(k, v).unwrap();
    }
    let style = figure.resolved_style().unwrap();
    let file = parse_points(two_series().as_bytes(), "round4.dat", &Default::default()).unwrap();
    let fitted = fit_point_file(&file, style.file_fit(FitOptions::default(), file.dim())).unwrap();
    let err = splinefig::scene::build_figure(&fitted, &style, None)
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("the title") && err.contains("the x label") && err.contains("2 x 1 cm"),
        "{err}"
    );
    // A long title on a small figure wraps rather than shrinking below the tick labels.
    let long =
        "Damped response of the second specimen after annealing at 450 degrees for two hours";
    let (s, _) = scene(
        &two_series(),
        &[
            ("size", "6cmx5cm"),
            ("dpi", "300"),
            ("axes", "true"),
            ("title", long),
        ],
    );
    let a = s.axes.as_ref().unwrap();
    assert!(
        a.title_px >= a.font_px - 1e-9,
        "title {} < ticks {}",
        a.title_px,
        a.font_px
    );
    assert!(a.title_lines.len() >= 2, "{:?}", a.title_lines);
}

/// Send-back 2, long axis names on a 3D box: each sits beyond its own edge's labels (not
/// both past the corner their edges share, where they met and left the figure).
#[test]
fn long_3d_axis_names_stay_apart_and_inside() {
    let path: String = (0..=12)
        .map(|i| {
            let u = f64::from(i) / 12.0;
            let n = 300.0 * (std::f64::consts::PI * u).sin() * (0.6 + 0.4 * u);
            let z = 10.0 + 10.0 * (2.5 * std::f64::consts::PI * u).sin();
            format!("{} {n} {z}\n", 600.0 * u)
        })
        .collect();
    let flags = [
        ("axes", "true"),
        ("xlabel", "easting (m)"),
        ("ylabel", "northing (m)"),
        ("size", "12cmx9cm"),
        ("dpi", "150"),
    ];
    let (s, style) = scene(&format!("x y z\n{path}"), &flags);
    let b = s.box3d.as_ref().expect("a 3D box");
    let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
    let ts = splinefig::text::TextStyle::dejavu();
    let font = style.pt(style.font_size);
    let rect = |(c, t): &([f64; 2], String)| {
        let hw = ts.width(t, font) / 2.0;
        [c[0] - hw, c[1] - font / 2.0, c[0] + hw, c[1] + font / 2.0]
    };
    let names: Vec<[f64; 4]> = b.names.iter().map(rect).collect();
    for r in &names {
        assert!(
            r[0] >= 0.0 && r[2] <= w && r[1] >= 0.0 && r[3] <= h,
            "{:?}",
            b.names
        );
    }
    // Three edges of 2 cm or more, each with at least 3 labelled ticks (the z edge's
    // labels set smaller to get them).
    assert!(b.labels.len() >= 9, "{:?}", b.labels);
    let (x, y) = (names[0], names[1]);
    assert!(
        x[2] < y[0] || y[2] < x[0] || x[3] < y[1] || y[3] < x[1],
        "{:?}",
        b.names
    );
}
