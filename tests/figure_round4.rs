//! Figures, round 4 (issue 41): the rules an editor's send-backs asked for, each checked on
//! the geometry of the scene (none compares against earlier output).

use splinefig::{Figure, FitOptions, Style, fit::fit_point_file, parse_points, scene::Scene};

/// The scene of `text` (a point file) drawn with `flags` (the CLI's names and values).
pub(super) fn scene(text: &str, flags: &[(&str, &str)]) -> (Scene, Style) {
    let mut figure = Figure::new();
    for (k, v) in flags {
        figure = figure.set(k, v).unwrap();
    }
    let style = figure.resolved_style().unwrap();
    let file = parse_points(text.as_bytes(), "round4.dat", &Default::default()).unwrap();
    let fitted = fit_point_file(&file, style.file_fit(FitOptions::default(), file.dim())).unwrap();
    let scene = splinefig::scene::build_figure(&fitted, &style, None).unwrap();
    (scene, style)
}

/// Two named series of a damped oscillation, 12 points each: the editor's figure.
pub(super) fn two_series() -> String {
    let mut s = String::from("# name: measured\n");
    for i in 0..12 {
        let x = f64::from(i) * 0.5;
        s += &format!("{x} {}\n", (-0.3 * x).exp() * (2.0 * x).cos());
    }
    s += "\n\n# name: model\n";
    for i in 0..12 {
        let x = f64::from(i) * 0.5;
        s += &format!("{x} {}\n", 0.8 * (-0.25 * x).exp() * (2.0 * x + 0.2).cos());
    }
    s
}

const SINGLE_COLUMN: [(&str, &str); 6] = [
    ("size", "8.5cmx6cm"),
    ("dpi", "300"),
    ("axes", "true"),
    ("xlabel", "time (s)"),
    ("ylabel", "amplitude (V)"),
    ("title", "Damped response"),
];

fn with(extra: &[(&'static str, &'static str)]) -> Vec<(&'static str, &'static str)> {
    SINGLE_COLUMN.iter().chain(extra).copied().collect()
}

fn covers(scene: &Scene, r: [f64; 4], marker: f64) -> bool {
    let inside = |p: &[f64; 2], m: f64| {
        p[0] + m > r[0] && p[0] - m < r[2] && p[1] + m > r[1] && p[1] - m < r[3]
    };
    scene.curves.iter().any(|c| {
        c.paths.iter().flatten().any(|p| inside(p, 0.0))
            || c.points.iter().any(|p| inside(p, marker / 2.0))
    })
}

/// Send-back 1: the legend of a small two-series figure with a title sits inside where it
/// covers nothing (compact if need be), instead of squeezing the plot to a third of the
/// figure; the plot keeps its width and its markers.
#[test]
fn a_single_column_legend_does_not_squeeze_the_plot() {
    let (plain, style) = scene(&two_series(), &with(&[]));
    let (legend, _) = scene(&two_series(), &with(&[("legend", "true")]));
    let r = legend.legend.expect("a legend for two named series");
    let width = f64::from(style.view.width);
    let plot_w = legend.plot[2] - legend.plot[0];
    assert!(plot_w >= 0.6 * width, "plot {plot_w} of {width}");
    // Inside: on nothing, or where it covers the least, and then a note says so.
    let said = legend.notes.iter().any(|n| n.contains("covers the least"));
    assert!(
        !covers(&legend, r, style.marker_size) || said,
        "legend {r:?}: {:?}",
        legend.notes
    );
    assert!(
        r[0] >= legend.plot[0]
            && r[2] <= legend.plot[2]
            && r[1] >= legend.plot[1]
            && r[3] <= legend.plot[3],
        "inside the plot: {r:?} {:?}",
        legend.plot
    );
    // The marker decision does not depend on the legend.
    for (a, b) in plain.curves.iter().zip(&legend.curves) {
        assert_eq!(a.marker, b.marker);
    }
}

/// A zigzag through the whole plot, one series per row of `names`: no inside spot is free.
fn dense(names: &[&str], points: usize) -> String {
    let mut s = String::new();
    for (k, n) in names.iter().enumerate() {
        s += &format!("# name: {n}\n");
        for i in 0..points {
            let y = if (i + k) % 2 == 0 { 0.0 } else { 1.0 };
            s += &format!("{} {}\n", i as f64 / (points - 1) as f64, y);
        }
        s += "\n\n";
    }
    s
}

/// Outside, the legend takes the side that keeps the plot largest: long names make a
/// legend on the right too wide (the plot would drop below 60 % of the width), and one row
/// below costs little height.
#[test]
fn outside_the_legend_takes_the_side_that_keeps_the_plot_largest() {
    let names = ["specimen A, annealed at 450 °C", "specimen B, quenched"];
    // No data margin: the zigzag fills the plot to its frame.
    let flags = [
        ("axes", "true"),
        ("legend", "true"),
        ("marker", "none"),
        ("data-margin", "0"),
    ];
    let (s, style) = scene(&dense(&names, 41), &flags);
    let r = s.legend.expect("a legend");
    let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
    assert!(
        r[1] > s.plot[3],
        "below the plot: legend {r:?}, plot {:?}",
        s.plot
    );
    assert!(r[3] <= h && r[0] >= 0.0 && r[2] <= w);
    assert!(s.plot[3] - s.plot[1] >= 0.6 * h && s.plot[2] - s.plot[0] >= 0.6 * w);
    // One row: both entries side by side.
    assert_eq!(s.legend_layout.columns, 2);
}

/// Where no side keeps 60 % of the figure, the legend goes inside where it covers the
/// least, and a note says so.
#[test]
fn a_legend_that_fits_nowhere_goes_inside_with_a_note() {
    let names = [
        "first run",
        "second run",
        "third run",
        "fourth run",
        "fifth run",
    ];
    let flags = [
        ("size", "6cmx4cm"),
        ("dpi", "300"),
        ("axes", "true"),
        ("legend", "true"),
        ("marker", "none"),
    ];
    let (s, style) = scene(&dense(&names, 41), &flags);
    let r = s.legend.expect("a legend");
    let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
    assert!(s.plot[2] - s.plot[0] >= 0.6 * w - 1.0, "{:?}", s.plot);
    assert!(s.plot[3] - s.plot[1] >= 0.5 * h, "{:?}", s.plot);
    assert!(
        r[0] >= s.plot[0] && r[2] <= s.plot[2],
        "inside: {r:?} {:?}",
        s.plot
    );
    assert!(
        s.notes.iter().any(|n| n.contains("covers the least")),
        "{:?}",
        s.notes
    );
}

/// Two nearly flat named series, 12 points each: on the full plot the markers are far
/// enough apart for `--marker auto`, on a plot squeezed to a third they would not be.
fn flat_series() -> String {
    let mut s = String::new();
    for (k, name) in ["measured", "model"].iter().enumerate() {
        s += &format!("# name: {name}\n");
        for i in 0..12 {
            let x = f64::from(i) * 0.5;
            s += &format!(
                "{x} {}\n",
                0.05 * (f64::from(i) + k as f64).sin() + 0.3 * k as f64
            );
        }
        s += "\n\n";
    }
    s
}

/// With `--marker auto`, markers are decided on the plot as it is before a legend takes
/// room outside it: the legend never turns them off.
#[test]
fn the_legend_never_turns_the_markers_off() {
    let (plain, _) = scene(&flat_series(), &with(&[]));
    let (legend, _) = scene(&flat_series(), &with(&[("legend", "true")]));
    assert!(legend.legend.is_some());
    for (a, b) in plain.curves.iter().zip(&legend.curves) {
        assert_ne!(
            a.marker,
            splinefig::style::MarkerShape::None,
            "markers without a legend"
        );
        assert_eq!(a.marker, b.marker);
        assert_eq!(a.points.len(), b.points.len());
    }
}

/// A 600 m x 300 m x 20 m survey path (x, y, z in metres).
fn survey() -> String {
    let mut s = String::from("x,y,z\n");
    for i in 0..25 {
        let t = f64::from(i) / 24.0;
        let y = 150.0 + 150.0 * (std::f64::consts::TAU * t).sin();
        s += &format!("{},{y},{}\n", 600.0 * t, 10.0 + 10.0 * (5.0 * t).sin());
    }
    s
}

/// A GPS track: 0.002 degrees of longitude and latitude against 50 m of altitude.
fn gps() -> String {
    let mut s = String::from("lon,lat,alt\n");
    for i in 0..30 {
        let t = f64::from(i) / 29.0;
        s += &format!(
            "{:.6},{:.6},{:.1}\n",
            8.54 + 0.002 * t,
            47.37 + 0.002 * (3.0 * t).sin(),
            400.0 + 50.0 * t * t
        );
    }
    s
}

fn scene3d(text: &str, flags: &[(&str, &str)]) -> Scene {
    let mut figure = Figure::new();
    for (k, v) in flags {
        figure = figure.set(k, v).unwrap();
    }
    let style = figure.resolved_style().unwrap();
    let read = splinefig::ReadOptions {
        three_d: true,
        ..Default::default()
    };
    let file = parse_points(text.as_bytes(), "track.csv", &read).unwrap();
    let fitted = fit_point_file(&file, FitOptions::default()).unwrap();
    splinefig::scene::build_figure(&fitted, &style, None).unwrap()
}

/// The page lengths of the box's vertical (z) edges and of its slanted (x, y) edges in an
/// isometric view: (shortest vertical, shortest slanted).
fn edge_lengths(scene: &Scene) -> (f64, f64) {
    let b = scene.box3d.as_ref().expect("a 3D axis box");
    let mut vertical = f64::INFINITY;
    let mut slanted = f64::INFINITY;
    for (p, q, _) in &b.edges {
        let len = (q[0] - p[0]).hypot(q[1] - p[1]);
        if (q[0] - p[0]).abs() < 1e-6 {
            vertical = vertical.min(len);
        } else {
            slanted = slanted.min(len);
        }
    }
    (vertical, slanted)
}

const BOXED: [(&str, &str); 3] = [("axes", "true"), ("size", "16cmx12cm"), ("dpi", "150")];

/// Send-back 2: by default each axis of the 3D box is scaled to the box (4:4:3), so a
/// survey path is a box, not a slab; `--aspect equal` keeps one scale for geometry, and
/// `--box-aspect` sets the proportions (1:1:1 on an isometric view: three equal edges).
#[test]
fn a_3d_box_scales_each_axis_to_its_edge() {
    let (z, xy) = edge_lengths(&scene3d(&survey(), &BOXED));
    assert!(z >= 0.5 * xy, "z edge {z} px against {xy} px");
    let mut equal = BOXED.to_vec();
    equal.push(("aspect", "equal"));
    let (z, xy) = edge_lengths(&scene3d(&survey(), &equal));
    assert!(
        z < 0.1 * xy,
        "one scale: 20 m against 300 m: z {z} px, {xy} px"
    );
    let mut cube = BOXED.to_vec();
    cube.push(("box-aspect", "1:1:1"));
    let s = scene3d(&survey(), &cube);
    let b = s.box3d.as_ref().unwrap();
    let lens: Vec<f64> = b
        .edges
        .iter()
        .map(|(p, q, _)| (q[0] - p[0]).hypot(q[1] - p[1]))
        .collect();
    let (lo, hi) = lens
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &l| (a.min(l), b.max(l)));
    assert!(
        hi - lo < 0.01 * hi,
        "an isometric cube has equal edges: {lens:?}"
    );
}

/// Every labelled box edge of 2 cm or more gets at least 3 labelled ticks: the GPS track's
/// latitude edge included (its corner label met the longitude's and was dropped).
#[test]
fn every_long_box_edge_has_three_labelled_ticks() {
    let s = scene3d(&gps(), &BOXED);
    let labels = &s.box3d.as_ref().unwrap().labels;
    for prefix in ["8.54", "47.37", "4"] {
        let n = labels.iter().filter(|(_, t)| t.starts_with(prefix)).count();
        assert!(n >= 3, "{prefix}: {n} labels in {labels:?}");
    }
    let s = scene3d(&survey(), &BOXED);
    let labels = &s.box3d.as_ref().unwrap().labels;
    let z = labels
        .iter()
        .filter(|(_, t)| t.parse::<f64>().is_ok_and(|v| v > 0.0 && v < 20.0))
        .count();
    assert!(z >= 3, "z labels: {labels:?}");
}

/// An axis name never sits level with a tick label beside it, where "z" and "10" read as
/// one label "z 10".
#[test]
fn an_axis_name_never_reads_as_part_of_a_tick_label() {
    for text in [survey(), gps()] {
        for flags in [
            BOXED.to_vec(),
            [BOXED.as_slice(), &[("size", "8.5cmx6cm")]].concat(),
        ] {
            let s = scene3d(&text, &flags);
            let b = s.box3d.as_ref().unwrap();
            let em = s.font_px;
            for (c, name) in &b.names {
                for (l, label) in &b.labels {
                    let level = (l[1] - c[1]).abs() < 0.8 * em;
                    let near = (l[0] - c[0]).abs() < (label.len() as f64 * 0.35 + 2.0) * em;
                    assert!(
                        !(level && near),
                        "{name:?} at {c:?} reads with {label:?} at {l:?}"
                    );
                }
            }
        }
    }
}

/// Rule 5: dates and times are written with the ASCII hyphen (a PDF search for 2026-03-01
/// finds it); the minus sign U+2212 stays for negative numbers.
#[test]
fn dates_keep_the_ascii_hyphen_and_negative_numbers_the_minus_sign() {
    let text = "date,value\n2026-03-01T00:00,-1\n2026-03-01T08:00,3\n2026-03-01T16:00,-2\n2026-03-02T00:00,5\n";
    let (s, _) = scene(text, &[("axes", "true")]);
    let axes = s.axes.as_ref().unwrap();
    // The date is the axis' offset, written once.
    let offset = axes.x_offset.as_deref().unwrap_or_default();
    assert_eq!(offset, "2026-03-01", "{:?}", axes.x_ticks);
    assert!(axes.x_ticks.iter().all(|(_, l)| !l.contains('\u{2212}')));
    assert!(
        axes.y_ticks.iter().any(|(_, l)| l.starts_with('\u{2212}')),
        "{:?}",
        axes.y_ticks
    );
}

/// Rule 10: `--palette grey` is a monotone ramp spread over the series drawn (no grey twice,
/// each series lighter than the one before), and Okabe-Ito's faint yellow comes last.
#[test]
fn grey_print_is_a_monotone_ramp_and_yellow_comes_last() {
    for n in [2usize, 3, 5, 8] {
        let names: Vec<String> = (0..n).map(|i| format!("run {i}")).collect();
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let (s, _) = scene(&dense(&refs, 5), &[("palette", "grey"), ("axes", "true")]);
        let greys: Vec<u8> = s.curves.iter().map(|c| c.color.r).collect();
        assert_eq!(greys.len(), n);
        assert!(
            greys.windows(2).all(|w| w[0] < w[1]),
            "{n} series: {greys:?}"
        );
        assert_eq!(greys[0], 0);
        assert!(
            *greys.last().unwrap() <= 176,
            "light enough to see: {greys:?}"
        );
        assert!(
            s.curves
                .iter()
                .all(|c| c.color.r == c.color.g && c.color.g == c.color.b)
        );
    }
    let yellow = splinefig::Color::hex(0xf0e442);
    let first7 = &splinefig::style::Palette::OkabeIto.colors()[..7];
    assert!(!first7.contains(&yellow));
}

/// Rule 3: at least 3 labelled ticks on any axis of 2 cm or more, never fewer than 2 on any
/// drawn axis: finer steps, then smaller tick labels (down to 5 pt), before giving up.
#[test]
fn small_figures_keep_their_ticks() {
    for (size, labels) in [
        ("4cmx3cm", false),
        ("5cmx4cm", true),
        ("8.5cmx6cm", true),
        ("6cmx4.5cm", false),
    ] {
        let mut flags = vec![("size", size), ("dpi", "300"), ("axes", "true")];
        if labels {
            flags.extend([("xlabel", "t"), ("ylabel", "v")]);
        }
        let (s, style) = scene(&two_series(), &flags);
        let a = s.axes.as_ref().unwrap();
        let f = a.frame.unwrap();
        for (ticks, len) in [(&a.x_ticks, f[2] - f[0]), (&a.y_ticks, f[3] - f[1])] {
            let cm = len / style.dpi * 2.54;
            let want = if cm >= 2.0 { 3 } else { 2 };
            assert!(
                ticks.len() >= want,
                "{size}: {} ticks on {cm:.2} cm: {ticks:?}",
                ticks.len()
            );
        }
        assert!(a.font_px >= style.pt(5.0) - 1e-9);
    }
}

/// Rule 8: the math report labels use is drawn (`\varepsilon \ell \hbar \AA \to \sim
/// \propto \langle \vartheta`...), spaces inside `$...$` are not drawn, and a command the
/// markup does not know is named in a warning instead of being drawn silently.
#[test]
fn math_labels_are_drawn_and_unknown_commands_are_named() {
    use splinefig::text::markup::{parse_pieces, unknown_commands};
    let text = r"$\varepsilon \ell \hbar \AA \to \sim \propto \langle \vartheta \rangle$";
    assert!(
        unknown_commands(text).is_empty(),
        "{:?}",
        unknown_commands(text)
    );
    let drawn: String = parse_pieces(text).iter().map(|p| p.text.as_str()).collect();
    assert!(
        !drawn.contains('\\') && drawn.contains('ε') && drawn.contains('ℓ'),
        "{drawn}"
    );
    let dt: String = parse_pieces(r"$\Delta T$")
        .iter()
        .map(|p| p.text.as_str())
        .collect();
    assert_eq!(dt, "ΔT");
    let mut warnings = Vec::new();
    Figure::new()
        .title(r"$\mathcal{L}$ against $\varepsilon$")
        .curve([[0.0, 0.0], [1.0, 1.0]], Default::default())
        .fitted()
        .unwrap()
        .render_with(splinefig::OutputFormat::Svg, None, |n| {
            if let splinefig::Notice::Warning(w) = n {
                warnings.push(w.to_string());
            }
        })
        .unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.contains(r"\mathcal") && !w.contains("varepsilon")),
        "{warnings:?}"
    );
}

/// Rule 6: `--aspect auto` keeps one scale only where both axes are the same quantity: a
/// date axis, or labels that name different units or quantities, fill the plot; the same
/// unit or coordinate names keep one scale where it fits.
#[test]
fn aspect_auto_fills_the_plot_for_unlike_axes() {
    let fills = |s: &Scene| {
        // The curve's leftmost and rightmost points sit near the plot's left and right.
        let xs: Vec<f64> = s
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p[0]))
            .collect();
        let (lo, hi) = xs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        let w = s.plot[2] - s.plot[0];
        lo - s.plot[0] < 0.1 * w && s.plot[2] - hi < 0.1 * w
    };
    // 20 days of a quantity of about 20: equal scales (1 day = 86 400 s against 1 unit)
    // are meaningless.
    let mut dates = String::from("day,value\n");
    for d in 1..=20 {
        dates += &format!("2026-03-{d:02},{}\n", d % 7);
    }
    let (s, _) = scene(&dates, &[("axes", "true")]);
    assert!(fills(&s));
    assert!(
        s.routine.iter().any(|n| n.contains("date or time axis")),
        "{:?}",
        s.routine
    );
    // A time series by number, 0..20 against values 0..20: one scale would fit (and pad x
    // to about -4..24), but the labels name different units.
    let series: String = (0..=20)
        .map(|i| format!("{i} {}\n", (i * 7) % 20))
        .collect();
    let units = [
        ("axes", "true"),
        ("xlabel", "time (s)"),
        ("ylabel", "amplitude (V)"),
        ("size", "16cmx6cm"),
    ];
    let (s, _) = scene(&series, &units);
    assert!(fills(&s), "plot {:?}", s.plot);
    assert!(
        s.routine
            .iter()
            .any(|n| n.contains("different units (s, V)")),
        "{:?}",
        s.routine
    );
    // Coordinates in one unit keep one scale (the x window is padded, not filled, here).
    let map = [
        ("axes", "true"),
        ("xlabel", "x (m)"),
        ("ylabel", "y (m)"),
        ("size", "16cmx6cm"),
    ];
    let (s, _) = scene(&series, &map);
    assert!(
        s.routine.iter().all(|n| !n.contains("different")),
        "{:?}",
        s.routine
    );
}

/// Rule 8, the constructions: `\mathrm{..}` upright, `\mathit{..}` italic, `\mathbf{..}`
/// bold (DejaVu Sans Bold), `\frac{a}{b}` inline as a/b and `\sqrt{x}` as √x, each part in
/// brackets when it is more than one term; none named as unknown, none drawn literally.
#[test]
fn math_constructions_are_drawn() {
    use splinefig::text::markup::{parse_pieces, unknown_commands};
    let text = r"$\mathrm{d}x/\mathrm{d}t$ $\frac{a+b}{2}$ $\sqrt{x}$ $\sqrt{x+1}$ $\mathbf{F}_{\mathrm{max}}$ $\mathit{eff}$";
    assert!(
        unknown_commands(text).is_empty(),
        "{:?}",
        unknown_commands(text)
    );
    let pieces = parse_pieces(text);
    let drawn: String = pieces.iter().map(|p| p.text.as_str()).collect();
    assert!(!drawn.contains('\\') && !drawn.contains('{'), "{drawn}");
    assert!(
        drawn.contains("(a + b)/2") && drawn.contains("√x") && drawn.contains("√(x + 1)"),
        "{drawn}"
    );
    let piece = |t: &str| pieces.iter().find(|p| p.text.contains(t)).unwrap();
    assert!(!piece("d").italic, "\\mathrm is upright: {pieces:?}");
    assert!(piece("F").bold && !piece("F").italic);
    assert!(piece("max").level == splinefig::text::markup::Level::Sub && !piece("max").italic);
    assert!(piece("eff").italic);
    // The bold letter is set in the bold face.
    let ts = splinefig::text::TextStyle::dejavu();
    let shaped = ts.shape(r"$\mathbf{F}$", 20.0);
    assert_eq!(shaped.glyphs[0].font, splinefig::text::BOLD_FONT);
}
