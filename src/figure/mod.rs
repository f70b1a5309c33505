//! A figure in device pixels: the flattened, clipped curves and their control points,
//! ready to be drawn. All numerics happen here, none in the renderer.

use crate::error::{Error, Result};
use crate::flatten::{MAX_VERTICES, flatten_fast_points, flatten_per_segment_limited};
use crate::spline::FittedFile;
use crate::style::{
    AUTO_MARKER_SPACING, Color, Dash, MarkerShape, SERIES_DASHES, SERIES_MARKERS, Scale,
    SeriesStyle, Style, View,
};
use crate::text::{self, TextStyle};
use crate::timing::Timings;
use crate::view::Viewport;

pub mod display;
mod layout;
mod marks;
mod place;

use layout::{Room, TEXT_GAP, layout};
use place::{LabelRequest, Obstacles, Rect};

/// One curve of a figure, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureCurve {
    /// Polylines to stroke (one, or several where clipping cut the curve, where a dash
    /// pattern breaks it, or where a stretch lies wholly under opaque markers drawn over it
    /// and is left out).
    pub paths: Vec<Vec<[f64; 2]>>,
    /// True when the single path is a closed loop.
    pub closed: bool,
    /// The control points (the fitted points), pixels.
    pub points: Vec<[f64; 2]>,
    /// Curve colour.
    pub color: Color,
    /// A lone point: no curve, only its marker.
    pub lone: bool,
    /// Diagnostic overlays (tangent arrows, curvature comb, knot ticks), clipped to the
    /// plot area.
    pub overlays: Vec<Overlay>,
    /// Point labels: the centre of each label and its text.
    pub labels: Vec<([f64; 2], String)>,
    /// The curve's name for a legend.
    pub name: String,
    /// The marker at every control point but the first (never [`MarkerShape::Auto`]).
    pub marker: MarkerShape,
    /// The marker at the first control point.
    pub first_marker: MarkerShape,
    /// The curve's line pattern (already applied to `paths`).
    pub dash: Dash,
    /// The overlays are drawn at every this-many-th knot (1: at every knot).
    pub overlay_stride: usize,
}

/// What an overlay line shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OverlayKind {
    /// A tangent arrow (shaft or head) at a knot.
    Tangent,
    /// A tooth of the curvature comb.
    CombTooth,
    /// The envelope through the comb's tips.
    CombEnvelope,
    /// A tick across the curve at a knot.
    KnotTick,
}

/// A thin overlay polyline, pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Overlay {
    /// What it shows (it sets the colour).
    pub kind: OverlayKind,
    /// The vertices.
    pub points: Vec<[f64; 2]>,
}

/// One line of the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// The series' name (or "and N more").
    pub name: String,
    /// Its colour; transparent for the "and N more" line, which has no sample.
    pub color: Color,
    /// Its line pattern.
    pub dash: Dash,
    /// Its marker.
    pub marker: MarkerShape,
    /// For an overlay's line (`--tangents`, `--curvature-comb`, `--knots`, `--polygon`):
    /// which, drawn with its own sample glyph; `None` for a series.
    pub overlay: Option<LegendOverlay>,
}

/// An overlay listed in the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LegendOverlay {
    /// The dashed control polygon.
    Polygon,
    /// Tangent arrows.
    Tangents,
    /// The curvature comb.
    CurvatureComb,
    /// Knot ticks.
    Knots,
}

/// A piece of a curve drawn again over a strand that passes behind it in a 3D view,
/// with a background-coloured border that opens a small gap in the farther strand.
#[derive(Clone, Debug, PartialEq)]
pub struct Halo {
    /// The nearer strand's piece at the crossing, pixels.
    pub points: Vec<[f64; 2]>,
    /// Its colour.
    pub color: Color,
}

/// The axis box of a 3D view, pixels.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Box3d {
    /// The twelve edges; `true` for the three hidden behind the box (drawn light).
    pub edges: Vec<([f64; 2], [f64; 2], bool)>,
    /// Tick marks.
    pub ticks: Vec<([f64; 2], [f64; 2])>,
    /// Tick labels: centre and text.
    pub labels: Vec<([f64; 2], String)>,
    /// Axis names (x, y, z or the axis labels): centre and text.
    pub names: Vec<([f64; 2], String)>,
    /// Line width, pixels.
    pub line_width: f64,
}

/// Axes, grid and titles in device pixels: what the renderer draws around the plot.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureAxes {
    /// The frame `[left, top, right, bottom]` (the plot area), or `None` without axes.
    pub frame: Option<[f64; 4]>,
    /// Ticks along the bottom: pixel column and label.
    pub x_ticks: Vec<(f64, String)>,
    /// Ticks along the left: pixel row and label.
    pub y_ticks: Vec<(f64, String)>,
    /// Minor (unlabelled) ticks along the bottom, pixel columns.
    pub x_minor: Vec<f64>,
    /// Minor ticks along the left, pixel rows.
    pub y_minor: Vec<f64>,
    /// A common factor of the x labels ("x 1e7"), shown at the axis end.
    pub x_exponent: Option<String>,
    /// Pixel column where the x factor starts (a gap right of the last tick label).
    pub x_exponent_x: f64,
    /// A common factor of the y labels.
    pub y_exponent: Option<String>,
    /// Grid lines at the ticks.
    pub grid: bool,
    /// Text size, pixels per em.
    pub font_px: f64,
    /// Tick length, pixels.
    pub tick_len: f64,
    /// Width of frame, tick and grid lines, pixels (0.75 pt).
    pub line_width: f64,
    /// Title above the plot.
    pub title: Option<String>,
    /// The title as set: one line, or two when it is wider than the image.
    pub title_lines: Vec<String>,
    /// The title's size, pixels per em (smaller than 1.2 x the font when even two lines
    /// would not fit).
    pub title_px: f64,
    /// Label below the x tick labels.
    pub xlabel: Option<String>,
    /// Label left of the y tick labels (rotated).
    pub ylabel: Option<String>,
    /// The axis labels as set (x, y): their lines (one, or two broken at a space) and size,
    /// pixels per em: the font size, else 80 % of it, else two lines at 80 %, so that each
    /// fits the length of its axis.
    pub label_lines: [(Vec<String>, f64); 2],
    /// An axis label (x, y) that fits its axis in none of those ways (it is drawn on two
    /// lines at 80 % anyway, and the figure warns).
    pub label_too_long: [bool; 2],
}

/// Everything to draw, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// The plot area `[left, top, right, bottom]`.
    pub plot: [f64; 4],
    /// Clip drawing to the plot area (a fixed data window was given).
    pub clipped: bool,
    /// The curves in file order.
    pub curves: Vec<FigureCurve>,
    /// Axes and titles, when asked for.
    pub axes: Option<FigureAxes>,
    /// The axis box of a 3D view with `--axes`.
    pub box3d: Option<Box3d>,
    /// Depth cues where curves cross in a 3D view.
    pub halos: Vec<Halo>,
    /// The legend box `[left, top, right, bottom]`: inside the plot where it covers no
    /// curve and no marker, else right of the plot.
    pub legend: Option<[f64; 4]>,
    /// The legend's entries: one per series shown.
    pub legend_entries: Vec<LegendEntry>,
    /// Text size for labels and the legend, pixels per em.
    pub font_px: f64,
    /// Width of overlay lines, pixels.
    pub overlay_width: f64,
    /// What the user should hear about (labels left out for lack of room, ...).
    pub warnings: Vec<String>,
    /// What the figure chose where the user might expect otherwise (no legend for a lone
    /// unnamed series, ...): printed as `note:` lines.
    pub notes: Vec<String>,
}

/// How one curve is drawn: the look of its series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Look {
    pub color: Color,
    pub dash: Dash,
    pub marker: MarkerShape,
    pub first_marker: MarkerShape,
}

/// The look of series `s`: colour from `--stroke-color` or the palette; dash and marker
/// from the style, or cycled with `--series-style auto`; `--marker auto` already decided
/// (`sparse`: the points are far enough apart for markers).
fn look(style: &Style, s: usize, sparse: bool) -> Look {
    let color = series_color(style, s);
    let auto = style.series_style == SeriesStyle::Auto;
    let dash = if auto {
        SERIES_DASHES[s % SERIES_DASHES.len()]
    } else {
        style.dash
    };
    let marker = match style.marker {
        MarkerShape::Auto if !sparse => MarkerShape::None,
        MarkerShape::Auto if auto => SERIES_MARKERS[s % SERIES_MARKERS.len()],
        MarkerShape::Auto => MarkerShape::Circle,
        m => m,
    };
    Look {
        color,
        dash,
        marker,
        first_marker: style.mark_start.unwrap_or(marker),
    }
}

/// The colour of series `s`: the style's (cycling), or the palette's.
fn series_color(style: &Style, s: usize) -> Color {
    if style.stroke_colors.is_empty() {
        let p = style.palette.colors();
        p[s % p.len()]
    } else {
        style.stroke_colors[s % style.stroke_colors.len()]
    }
}

/// `--marker auto`: true when consecutive control points are on average at least
/// [`AUTO_MARKER_SPACING`] marker widths apart on the page (or there are no pairs).
fn sparse_enough(markers: &[Vec<[f64; 2]>], marker_size: f64) -> bool {
    let (mut sum, mut n) = (0.0, 0usize);
    for pts in markers {
        for w in pts.windows(2) {
            sum += (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            n += 1;
        }
    }
    n == 0 || sum / n as f64 >= AUTO_MARKER_SPACING * marker_size
}

/// Builds the figure of every curve of `file`: the viewport from their exact extent (or
/// the style's window), each curve flattened within `style.tolerance` pixels (or at
/// `style.per_segment` steps), clipped, with palette colours unless one is given.
pub fn build_figure(file: &FittedFile, style: &Style) -> Result<Scene> {
    build_figure_timed(file, style, &mut Timings::default())
}

/// The control points of a log axis must be positive: the first that is not, by curve and
/// point, as an error.
fn check_log_points(file: &FittedFile, style: &Style, dim: usize) -> Result<()> {
    let (view, proj) = crate::view::projection(style.view, dim);
    let log = style.xscale == Scale::Log || style.yscale == Scale::Log;
    if log && !matches!(view, View::Xy | View::Xz | View::Yz) {
        return Err(Error::InvalidOption(
            "--xscale log and --yscale log need a flat view (xy, xz or yz), not a 3D projection"
                .into(),
        ));
    }
    let names = match view {
        View::Xz => ["x", "z"],
        View::Yz => ["y", "z"],
        _ => ["x", "y"],
    };
    for (k, (scale, flag)) in [(style.xscale, "--xscale"), (style.yscale, "--yscale")]
        .into_iter()
        .enumerate()
    {
        if scale != Scale::Log || fitted_axes(file, style, dim)[k] {
            continue; // linear, or fitted through log10 of positive data
        }
        let dir = if k == 0 { proj.right } else { proj.up };
        let lim = if k == 0 { style.xlim } else { style.ylim };
        if lim.is_some() {
            continue; // a window of positive values is checked, and the rest clipped
        }
        for (ci, c) in file.curves.iter().enumerate() {
            let s = &c.spline;
            for i in 0..s.knots().len() {
                let p = s.point(i);
                let v = dir[0] * p[0] + dir[1] * p[1] + dir[2] * p[2];
                if v <= 0.0 || !v.is_finite() {
                    return Err(Error::InvalidOption(format!(
                        "{flag} log needs positive {} values: point {} of curve {} has {} = {}",
                        names[k],
                        i + 1,
                        ci + 1,
                        names[k],
                        crate::numfmt::fmt_sig6(v)
                    )));
                }
            }
        }
    }
    Ok(())
}

/// [`build_figure`], adding the time of the view and of flattening to `timings`.
pub fn build_figure_timed(
    file: &FittedFile,
    style: &Style,
    timings: &mut Timings,
) -> Result<Scene> {
    let mut clock = std::time::Instant::now();
    style.validate()?;
    let ts = TextStyle::from_style(style)?;
    // A file's name line (an airfoil's name, say) titles a figure with axes.
    let titled;
    let style = if style.title.is_none() && (style.axes || style.grid) && file.title.is_some() {
        titled = Style {
            title: file.title.clone(),
            ..style.clone()
        };
        &titled
    } else {
        style
    };
    let splines: Vec<_> = file.curves.iter().map(|c| &c.spline).collect();
    let dim = splines.first().map_or(2, |s| s.dim());
    check_log_points(file, style, dim)?;
    let font = style.pt(style.font_size);
    let series_count = file.curves.iter().map(|c| c.series + 1).max().unwrap_or(0);
    let mut room = Room {
        fitted_log: fitted_axes(file, style, dim),
        time_axes: axes_of(file.time_axes, style, dim),
        ..Room::default()
    };
    let mut legend_outside = false;
    loop {
        let (vp, axes, box3d) = layout_with_overlays(file, &splines, dim, style, &ts, &mut room)?;
        timings.view += Timings::lap(&mut clock);
        // Room for markers only when they are drawn: `--marker auto` on close points draws
        // none, and then the figure is the one `--marker none` gives. Decided once.
        if !room.no_markers && auto_markers_off(file, style, &vp) {
            room.no_markers = true;
            continue;
        }
        let (mut curves, looks) =
            build_curves(file, style, &vp, room.no_markers, timings, &mut clock)?;
        // The legend: inside the plot where it covers nothing, else outside on the right.
        let plot_h = vp.plot[3] - vp.plot[1];
        // A lone series without a name has nothing to tell apart: no "curve 1" line (the
        // overlays drawn are still listed).
        let lone_unnamed = series_count == 1 && given_name(file, style, 0).is_none();
        let mut entries = if lone_unnamed {
            Vec::new()
        } else {
            legend_entries(file, style, &looks, series_count, plot_h, font)
        };
        entries.extend(overlay_entries(style));
        let mut legend = None;
        if style.legend && !entries.is_empty() {
            let (w, h) = legend_size(&entries, style, &ts);
            let mut obstacles =
                Obstacles::new(f64::from(style.width), f64::from(style.height), 32.0);
            for c in &curves {
                for p in &c.paths {
                    obstacles.add_polyline(p);
                }
                let r = marker_reach(style, c);
                for p in &c.points {
                    obstacles.add_box([p[0] - r, p[1] - r, p[0] + r, p[1] + r]);
                }
                for o in &c.overlays {
                    obstacles.add_polyline(&o.points);
                }
            }
            // The 3D axis box and its labels are data too.
            if let Some(b) = &box3d {
                for (p, q, _) in &b.edges {
                    obstacles.add_polyline(&[*p, *q]);
                }
                for (c, t) in b.labels.iter().chain(&b.names) {
                    let w = ts.width_plain(t, font) / 2.0;
                    obstacles.add_box([c[0] - w, c[1] - font, c[0] + w, c[1] + font]);
                }
            }
            let pad = 0.5 * font;
            if !legend_outside && let Some(r) = place::free_spot(w, h, vp.plot, pad, &obstacles) {
                legend = Some(r);
            } else if !legend_outside {
                legend_outside = true;
                room.right = w + pad;
                continue;
            } else {
                let x = vp.plot[2] + pad;
                legend = Some([x, vp.plot[1], x + w, vp.plot[1] + h]);
            }
        }
        let mut warnings = Vec::new();
        let mut notes = Vec::new();
        if let Some(a) = &axes {
            for (k, (label, name)) in [(&a.xlabel, "x"), (&a.ylabel, "y")].into_iter().enumerate() {
                if let (Some(l), true) = (label, a.label_too_long[k]) {
                    warnings.push(format!(
                        "the {name} axis label \"{l}\" is longer than its axis even at 80 % of the font size on two lines: it overflows"
                    ));
                }
            }
        }
        if style.aspect == crate::style::Aspect::Auto
            && !vp.equal_scales
            && vp.log == [false, false]
        {
            notes.push(
                "--aspect auto: equal scales would leave more than half of the plot empty, so each axis fills it (--aspect equal keeps one scale)"
                    .to_string(),
            );
        }
        if style.legend && lone_unnamed && legend.is_none() {
            notes.push(
                "--legend: one series and no name for it, so no legend is drawn (name it with --name or a `# name:` line)"
                    .to_string(),
            );
        }
        if style.names.len() > series_count {
            warnings.push(format!(
                "--names gives {} names for {series_count} series: {} not used",
                style.names.len(),
                style.names[series_count..]
                    .iter()
                    .map(|n| format!("\"{n}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        if legend.is_some() {
            let cut = LEGEND_NAME_SHARE * f64::from(style.width);
            for (s, e) in entries
                .iter()
                .filter(|e| e.overlay.is_none())
                .enumerate()
                .take(series_count)
            {
                if ts.width(&e.name, font) > cut + 1.0 {
                    warnings.push(format!(
                        "legend: the name of series {} (\"{}\") is cut to fit 40 % of the figure's width",
                        s + 1,
                        e.name
                    ));
                }
            }
        }
        for (i, c) in curves.iter().enumerate() {
            if c.overlay_stride > 1 {
                warnings.push(format!(
                    "curve {}: more knots than pixels along it: the overlays are drawn at every {}th knot",
                    i + 1,
                    c.overlay_stride
                ));
            }
        }
        place_point_labels(
            file,
            style,
            &ts,
            &vp,
            axes.as_ref(),
            box3d.as_ref(),
            legend,
            &mut curves,
            &mut warnings,
        );
        let halos = marks::halos(file, &vp, style, dim, &curves)?;
        timings.flatten += Timings::lap(&mut clock);
        return Ok(Scene {
            width: style.width,
            height: style.height,
            plot: vp.plot,
            clipped: vp.clipped,
            curves,
            axes,
            box3d,
            halos,
            legend,
            legend_entries: entries,
            font_px: font,
            overlay_width: style.pt(0.75).max(1.0),
            warnings,
            notes,
        });
    }
}

/// The layout, grown inside the plot until the overlays (tangent arrows, the comb) fit in
/// it: they are part of the automatic data window.
fn layout_with_overlays(
    file: &FittedFile,
    splines: &[&crate::spline::CubicSpline],
    dim: usize,
    style: &Style,
    ts: &TextStyle,
    room: &mut Room,
) -> Result<(Viewport, Option<FigureAxes>, Option<Box3d>)> {
    let mut result = layout(splines, dim, style, ts, *room)?;
    if !(style.tangents || style.curvature_comb || style.knots) {
        return Ok(result);
    }
    // A fixed window is shown as given: the overlays are clipped there instead.
    let free = [style.xlim.is_none(), style.ylim.is_none()];
    for _ in 0..8 {
        let vp = &result.0;
        let mut ext = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for c in &file.curves {
            for o in marks::overlays(&c.spline, vp, style, c.spline.segment_count() == 0).0 {
                for p in &o.points {
                    ext = [
                        ext[0].min(p[0]),
                        ext[1].min(p[1]),
                        ext[2].max(p[0]),
                        ext[3].max(p[1]),
                    ];
                }
            }
        }
        if !ext[0].is_finite() {
            break;
        }
        let p = vp.plot;
        // Each overlay keeps two pixels clear of the frame.
        let over = [p[0] - ext[0], p[1] - ext[1], ext[2] - p[2], ext[3] - p[3]].map(|o| o + 2.0);
        let mut grew = false;
        for k in 0..4 {
            if free[k % 2] && over[k] > 0.25 {
                room.inset[k] += over[k] + 1.0;
                grew = true;
            }
        }
        if !grew {
            break;
        }
        result = layout(splines, dim, style, ts, *room)?;
    }
    Ok(result)
}

/// Half the size of what is drawn at a curve's points (for keeping text off them).
fn marker_reach(style: &Style, c: &FigureCurve) -> f64 {
    if c.lone {
        (style.marker_size / 2.0).max(style.stroke_width)
    } else if c.marker == MarkerShape::None && c.first_marker == MarkerShape::None {
        style.stroke_width / 2.0
    } else {
        style.marker_size / 2.0 + 1.0
    }
}

/// The curves in pixels: markers, flattened and clipped paths (dashed when asked), and
/// overlays; with the looks of their series.
/// Where each curve's markers go, pixels: its knots (a closed curve's last is its first)
/// inside the figure.
fn marker_points(file: &FittedFile, vp: &Viewport) -> Vec<Vec<[f64; 2]>> {
    file.curves
        .iter()
        .map(|c| {
            let s = &c.spline;
            let knots = s.knots().len();
            let shown = if s.is_closed() { knots - 1 } else { knots };
            (0..shown)
                .filter_map(|k| vp.map(s.point(k)))
                .filter(|p| !vp.clipped || inside(*p, vp.plot))
                .collect()
        })
        .collect()
}

/// `--marker auto` draws no markers in this viewport (the points are too close), and no
/// first marker is asked for: the layout needs no room for markers.
fn auto_markers_off(file: &FittedFile, style: &Style, vp: &Viewport) -> bool {
    style.marker == MarkerShape::Auto
        && style.mark_start.is_none()
        && !sparse_enough(&marker_points(file, vp), style.marker_size)
}

/// `markers_off`: `--marker auto` was decided to draw none (see [`auto_markers_off`]).
fn build_curves(
    file: &FittedFile,
    style: &Style,
    vp: &Viewport,
    markers_off: bool,
    timings: &mut Timings,
    clock: &mut std::time::Instant,
) -> Result<(Vec<FigureCurve>, Vec<Look>)> {
    let pad = style.stroke_width + style.marker_size + 2.0;
    let bounds = if vp.clipped {
        [
            vp.plot[0] - pad,
            vp.plot[1] - pad,
            vp.plot[2] + pad,
            vp.plot[3] + pad,
        ]
    } else {
        [
            -pad,
            -pad,
            f64::from(style.width) + pad,
            f64::from(style.height) + pad,
        ]
    };
    let mut curves = Vec::with_capacity(file.curves.len());
    // Every curve of the figure shares one budget of vertices.
    let mut budget = MAX_VERTICES;
    // Where the markers go (pass 1), and which segments they hide (pass 2): the segments
    // under one or two of their own markers' cores, then, when many are left, those under
    // the union of every marker's core.
    let markers = marker_points(file, vp);
    let sparse = !markers_off
        && (style.marker != MarkerShape::Auto || sparse_enough(&markers, style.marker_size));
    let looks: Vec<Look> = file
        .curves
        .iter()
        .map(|c| look(style, c.series, sparse))
        .collect();
    // Culling works on the linear map of solid curves only (a dash pattern's phase runs
    // along the whole curve).
    let cull = |c: &crate::spline::FittedCurve, l: &Look| {
        vp.is_linear()
            && style.per_segment.is_none()
            && l.dash == Dash::Solid
            && c.spline.segment_count() > 0
    };
    let mut hidden: Vec<Option<Vec<bool>>> = file
        .curves
        .iter()
        .zip(&looks)
        .map(|(c, l)| {
            cull(c, l)
                .then(|| hidden_segments(&c.spline, vp, style, l))
                .flatten()
        })
        .collect();
    let visible: usize = file
        .curves
        .iter()
        .zip(&hidden)
        .map(|(c, h)| match h {
            Some(h) => h.iter().filter(|&&x| !x).count(),
            None => c.spline.segment_count(),
        })
        .sum();
    if visible > COVER_WORTH_IT
        && vp.is_linear()
        && style.per_segment.is_none()
        && let Some(cover) = MarkerCover::build(file, style, &markers, &looks)
    {
        for ((c, h), l) in file.curves.iter().zip(hidden.iter_mut()).zip(&looks) {
            if cull(c, l) {
                cover.hide(&c.spline, vp, style, h);
            }
        }
    }
    timings.view += Timings::lap(clock);
    for (((c, points), hidden), look) in file.curves.iter().zip(markers).zip(hidden).zip(&looks) {
        let s = &c.spline;
        let lone = s.segment_count() == 0;
        let mut paths = Vec::new();
        if lone {
        } else if !vp.is_linear() {
            let made = marks::flatten_mapped(s, vp, style.tolerance, budget, &mut paths)?;
            budget = budget.saturating_sub(made);
            let pieces = std::mem::take(&mut paths);
            for p in pieces {
                clip_into(p, bounds, &mut paths);
            }
        } else if let Some(hidden) = hidden {
            // Only the runs of segments that markers do not hide are flattened and stroked.
            let n = s.segment_count();
            let mut i = 0;
            while i < n {
                if hidden[i] {
                    i += 1;
                    continue;
                }
                let start = i;
                while i < n && !hidden[i] {
                    i += 1;
                }
                let mut pts = Vec::new();
                let made = flatten_fast_points(
                    s,
                    &vp.transform,
                    style.tolerance,
                    budget,
                    start..i,
                    &mut pts,
                )?;
                budget = budget.saturating_sub(made);
                clip_into(pts, bounds, &mut paths);
            }
        } else {
            let pts = match style.per_segment {
                Some(n) => {
                    let line = flatten_per_segment_limited(s, &vp.transform, n, budget)?;
                    line.points.iter().map(|p| [p[0], p[1]]).collect()
                }
                None => {
                    let mut pts = Vec::new();
                    flatten_fast_points(
                        s,
                        &vp.transform,
                        style.tolerance,
                        budget,
                        0..usize::MAX,
                        &mut pts,
                    )?;
                    pts
                }
            };
            budget = budget.saturating_sub(pts.len());
            clip_into(pts, bounds, &mut paths);
        }
        let mut closed = s.is_closed() && paths.len() == 1 && paths[0].len() > 2 && {
            let p = &paths[0];
            p[0] == p[p.len() - 1]
        };
        if let Some(pattern) = look.dash.pattern() {
            paths = marks::dash_paths(&paths, pattern, style.stroke_width);
            closed = false;
        }
        let mut overlays = Vec::new();
        let (made, overlay_stride) = marks::overlays(s, vp, style, lone);
        // The overlays share the figure's vertex budget.
        let needed: usize = made.iter().map(|o| o.points.len()).sum();
        if needed > budget {
            return Err(Error::LimitExceeded(format!(
                "the figure and its overlays need more than {MAX_VERTICES} vertices; raise --tolerance or drop an overlay"
            )));
        }
        budget -= needed;
        for o in made {
            for piece in clip_polyline(&o.points, vp.plot) {
                overlays.push(Overlay {
                    kind: o.kind,
                    points: piece,
                });
            }
        }
        curves.push(FigureCurve {
            paths,
            closed,
            points,
            color: look.color,
            lone,
            overlays,
            labels: Vec::new(),
            name: series_name(file, style, c.series),
            marker: look.marker,
            first_marker: look.first_marker,
            dash: look.dash,
            overlay_stride,
        });
    }
    Ok((curves, looks))
}

/// The legend's lines: one per series, as many as fit `height` pixels, the rest counted
/// in a last line.
fn legend_entries(
    file: &FittedFile,
    style: &Style,
    looks: &[Look],
    series_count: usize,
    height: f64,
    font: f64,
) -> Vec<LegendEntry> {
    let row = text::ascent(font) + text::descent(font) + 0.3 * font;
    let fits = (((height - font) / row).floor().max(1.0)) as usize;
    let shown = if series_count > fits {
        fits - 1
    } else {
        series_count
    };
    let look_of = |s: usize| {
        file.curves
            .iter()
            .zip(looks)
            .find(|(c, _)| c.series == s)
            .map(|(_, l)| *l)
            .unwrap_or_else(|| look(style, s, true))
    };
    let mut entries: Vec<LegendEntry> = (0..shown)
        .map(|s| {
            let l = look_of(s);
            LegendEntry {
                name: series_name(file, style, s),
                color: l.color,
                dash: l.dash,
                marker: l.marker,
                overlay: None,
            }
        })
        .collect();
    if shown < series_count {
        entries.push(LegendEntry {
            name: format!("and {} more", series_count - shown),
            color: Color::TRANSPARENT,
            dash: Dash::Solid,
            marker: MarkerShape::None,
            overlay: None,
        });
    }
    entries
}

/// The legend's lines for the overlays drawn, each with its own sample glyph.
fn overlay_entries(style: &Style) -> Vec<LegendEntry> {
    [
        (style.polygon, "control polygon", LegendOverlay::Polygon),
        (style.tangents, "tangents", LegendOverlay::Tangents),
        (
            style.curvature_comb,
            "curvature comb",
            LegendOverlay::CurvatureComb,
        ),
        (style.knots, "knots", LegendOverlay::Knots),
    ]
    .into_iter()
    .filter(|(on, _, _)| *on)
    .map(|(_, name, kind)| LegendEntry {
        name: name.to_string(),
        color: Color::TRANSPARENT,
        dash: Dash::Solid,
        marker: MarkerShape::None,
        overlay: Some(kind),
    })
    .collect()
}

/// Width and height of the legend box, pixels: a sample, then the longest name (names cut
/// to fit 40 % of the image's width).
fn legend_size(entries: &[LegendEntry], style: &Style, ts: &TextStyle) -> (f64, f64) {
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let pad = 0.5 * font;
    let widest = entries
        .iter()
        .map(|e| ts.width(&e.name, font))
        .fold(0.0, f64::max)
        .min(LEGEND_NAME_SHARE * f64::from(style.width));
    let w = 3.0 * pad + LEGEND_SAMPLE * font + widest;
    let h = 2.0 * pad + entries.len() as f64 * (line + 0.3 * font) - 0.3 * font;
    (w, h)
}

/// The widest legend name, as a share of the image's width: longer names are cut.
const LEGEND_NAME_SHARE: f64 = 0.4;

/// Length of a legend line sample, ems.
pub(crate) const LEGEND_SAMPLE: f64 = 2.5;

/// Decimals that print every coordinate of the figure's points exactly, but no more than
/// one beyond what tells the closest neighbours apart: one number format per figure.
fn coordinate_decimals(file: &FittedFile) -> usize {
    let mut exact = 0usize;
    let mut apart = 0usize;
    for c in &file.curves {
        let s = &c.spline;
        let n = s.knots().len();
        for k in 0..s.dim() {
            let mut min_gap = f64::INFINITY;
            for i in 0..n {
                let v = file.to_data(s.point(i))[k];
                while exact < 12 && {
                    let scale = 10f64.powi(exact as i32);
                    ((v * scale).round() / scale - v).abs() > 1e-9 * v.abs().max(1.0)
                } {
                    exact += 1;
                }
                if i > 0 {
                    let d = (v - file.to_data(s.point(i - 1))[k]).abs();
                    if d > 0.0 {
                        min_gap = min_gap.min(d);
                    }
                }
            }
            if min_gap.is_finite() {
                apart = apart.max((-min_gap.log10()).ceil().clamp(0.0, 12.0) as usize);
            }
        }
    }
    exact.min(apart + 1)
}

/// Point labels, placed where they overlap no other label, no tick label, title, axis
/// label, legend or marker, inside the frame (or the image); the ones with no free place
/// are left out and counted in a warning.
#[allow(clippy::too_many_arguments)]
fn place_point_labels(
    file: &FittedFile,
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
    axes: Option<&FigureAxes>,
    box3d: Option<&Box3d>,
    legend: Option<Rect>,
    curves: &mut [FigureCurve],
    warnings: &mut Vec<String>,
) {
    let Some(mode) = &style.labels else {
        return;
    };
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let (iw, ih) = (f64::from(style.width), f64::from(style.height));
    let mut obstacles = Obstacles::new(iw, ih, 32.0);
    for c in curves.iter() {
        let r = marker_reach(style, c);
        for p in &c.points {
            obstacles.add_box([p[0] - r, p[1] - r, p[0] + r, p[1] + r]);
        }
        for p in &c.paths {
            obstacles.add_polyline(p);
        }
        for o in &c.overlays {
            obstacles.add_polyline(&o.points);
        }
    }
    if let Some(l) = legend {
        obstacles.add_box(l);
    }
    let frame = axes.and_then(|a| a.frame);
    // Inside the frame (so clear of ticks, tick labels, axis labels and title), else inside
    // the image and below the title.
    let region = match frame {
        Some(f) => {
            let w = axes.map_or(1.0, |a| a.line_width) + 1.0;
            [f[0] + w, f[1] + w, f[2] - w, f[3] - w]
        }
        None => [1.0, 1.0, iw - 1.0, ih - 1.0],
    };
    if frame.is_none()
        && let Some(a) = axes
        && a.title.is_some()
    {
        obstacles.add_box([0.0, 0.0, iw, vp.plot[1] - TEXT_GAP * font]);
    }
    if let Some(b) = box3d {
        for (c, t) in b.labels.iter().chain(&b.names) {
            let w = ts.width_plain(t, font);
            obstacles.add_box([
                c[0] - w / 2.0,
                c[1] - line / 2.0,
                c[0] + w / 2.0,
                c[1] + line / 2.0,
            ]);
        }
    }
    let decimals = coordinate_decimals(file);
    let minus = |s: String| {
        if style.ascii_minus {
            s
        } else {
            s.replace('-', "\u{2212}")
        }
    };
    let (mut total, mut dropped) = (0usize, 0usize);
    // Bounded work: once the figure is full (labels cover the region, or this many in a
    // row find no room), the rest are counted as left out without being placed.
    const MISSES_WHEN_FULL: usize = 1000;
    let region_area = (region[2] - region[0]).max(0.0) * (region[3] - region[1]).max(0.0);
    let (mut misses, mut covered, mut full) = (0usize, 0.0f64, false);
    for (c, fc) in file.curves.iter().zip(curves.iter_mut()) {
        let s = &c.spline;
        let n = s.segment_count();
        let shown = if s.is_closed() { n } else { n + 1 };
        for i in 0..shown {
            if full {
                total += 1;
                dropped += 1;
                continue;
            }
            let point = s.point(i);
            let label = match mode {
                crate::style::PointLabels::Index => format!("P{i}"),
                crate::style::PointLabels::Coords => {
                    let c: Vec<String> = file.to_data(point)[..s.dim()]
                        .iter()
                        .map(|&v| {
                            let t = format!("{v:.decimals$}");
                            minus(if t.trim_start_matches(['-', '0', '.']).is_empty() {
                                t.trim_start_matches('-').to_string()
                            } else {
                                t
                            })
                        })
                        .collect();
                    format!("({})", c.join(", "))
                }
                crate::style::PointLabels::Column(_) => c
                    .labels
                    .as_deref()
                    .and_then(|c| c.get(i))
                    .map(|l| clip_text(l))
                    .unwrap_or_default(),
            };
            if label.is_empty() {
                continue;
            }
            let Some(p) = vp.map(point) else { continue };
            if vp.clipped && !inside(p, vp.plot) {
                continue;
            }
            let (d, dd) = if n == 0 {
                ([1.0, 0.0], [0.0, 0.0])
            } else if i < n {
                let (_, d, dd) = marks::px_derivs(vp, &s.segment(i), 0.0);
                (d, dd)
            } else {
                let g = s.segment(n - 1);
                let (_, d, dd) = marks::px_derivs(vp, &g, g.h());
                (d, dd)
            };
            let speed = d[0].hypot(d[1]).max(1e-300);
            let cross = d[0] * dd[1] - d[1] * dd[0];
            // Away from the centre of curvature (or up on the page for a straight piece).
            let mut nrm = [d[1] / speed, -d[0] / speed];
            if cross < 0.0 || (cross == 0.0 && nrm[1] > 0.0) {
                nrm = [-nrm[0], -nrm[1]];
            }
            total += 1;
            let request = LabelRequest {
                point: p,
                normal: nrm,
                width: ts.width(&label, font),
                height: line,
                clearance: marker_reach(style, fc) + 0.3 * font,
            };
            match place::place_one(&request, &mut obstacles, region) {
                Some(c) => {
                    fc.labels.push((c, label));
                    misses = 0;
                    covered += request.width * request.height;
                }
                None => {
                    dropped += 1;
                    misses += 1;
                }
            }
            full = misses >= MISSES_WHEN_FULL || covered >= region_area;
        }
    }
    if dropped > 0 {
        warnings.push(format!(
            "{dropped} of {total} point labels left out: no room for them without overlapping other text, markers or the plot's edge"
        ));
    }
}

/// The radius around a marker's centre within which every pixel is painted by the marker
/// alone (fully covered by its opaque fill), or `None` when the marker hides nothing (no
/// fill, a translucent fill, strokes only). The fill's inscribed circle, less half a pixel
/// diagonal and the sprites' 1/8-pixel placement.
fn marker_core(shape: MarkerShape, size: f64, fill: Color) -> Option<f64> {
    if fill.a != 255 {
        return None;
    }
    let r = size / 2.0;
    let inscribed = match shape {
        MarkerShape::Circle => r,
        MarkerShape::Square => 0.886 * r,
        MarkerShape::Diamond => r * std::f64::consts::FRAC_1_SQRT_2,
        MarkerShape::Triangle => 0.5 * r,
        MarkerShape::Cross | MarkerShape::Plus | MarkerShape::None | MarkerShape::Auto => {
            return None;
        }
    };
    let core = inscribed - std::f64::consts::FRAC_1_SQRT_2 - 0.125 - 0.05;
    (core > 0.0).then_some(core)
}

/// Which segments of `s` lie wholly under the opaque core of the marker at one of their
/// ends, so that not one of their stroke's pixels would show: all four Bezier control
/// points (the cubic lies in their hull) within the core less the stroke's half-width
/// and half a pixel diagonal. `None` when no marker hides anything.
fn hidden_segments(
    s: &crate::spline::CubicSpline,
    vp: &Viewport,
    style: &Style,
    look: &Look,
) -> Option<Vec<bool>> {
    let fill = style.marker_color.unwrap_or(look.color);
    let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
    let limit = |shape: MarkerShape| {
        marker_core(shape, style.marker_size, fill)
            .map(|c| c - reach)
            .filter(|&l| l > 0.0)
    };
    let usual = limit(look.marker);
    let first = limit(look.first_marker);
    if usual.is_none() && first.is_none() {
        return None;
    }
    let n = s.segment_count();
    let knots = n + 1;
    let closed = s.is_closed();
    let px: Vec<[f64; 2]> = (0..knots)
        .map(|k| to_px(&vp.transform, s.point(k)))
        .collect();
    // The limit at knot k, when its marker is drawn.
    let at = |k: usize| -> Option<f64> {
        let k = if closed && k == n { 0 } else { k };
        if vp.clipped && !inside(px[k], vp.plot) {
            return None;
        }
        if k == 0 { first } else { usual }
    };
    let mut hidden = vec![false; n];
    let mut any = false;
    let d2 = |p: [f64; 2], c: [f64; 2]| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
    for (i, h) in hidden.iter_mut().enumerate() {
        let b = s.bezier(i).map(|p| to_px(&vp.transform, p));
        let (la, lb) = (at(i), at(i + 1));
        // Inside one marker's core.
        let one = [(i, la), (i + 1, lb)]
            .iter()
            .any(|&(k, l)| l.is_some_and(|l| b.iter().all(|&p| d2(p, px[k]) <= l * l)));
        // Inside the union of the two: it holds the capsule of half-width
        // w = sqrt(core^2 - (D/2)^2) around the segment between the knots.
        let both = || {
            let (Some(la), Some(lb)) = (la, lb) else {
                return false;
            };
            let core = la.min(lb) + reach;
            let (c1, c2) = (px[i], px[i + 1]);
            let half = d2(c1, c2).sqrt() / 2.0;
            let w = (core * core - half * half).max(0.0).sqrt() - reach;
            w > 0.0 && b.iter().all(|&p| segment_distance(p, c1, c2) <= w)
        };
        if one || both() {
            *h = true;
            any = true;
        }
    }
    any.then_some(hidden)
}

/// Segments left visible by their own markers beyond which the union of every marker's
/// core is worth building (a bit per pixel, a few rows per marker).
const COVER_WORTH_IT: usize = 1000;

/// The pixels that markers paint alone (their centres within some drawn marker's opaque
/// core), a bit per pixel.
struct MarkerCover {
    words: usize,
    width: usize,
    height: usize,
    bits: Vec<u64>,
}

impl MarkerCover {
    /// The cover of every marker the figure draws, or `None` when no marker hides anything.
    fn build(
        file: &FittedFile,
        style: &Style,
        markers: &[Vec<[f64; 2]>],
        looks: &[Look],
    ) -> Option<MarkerCover> {
        let (width, height) = (style.width as usize, style.height as usize);
        let words = width.div_ceil(64);
        let mut cover = MarkerCover {
            words,
            width,
            height,
            bits: vec![0; words * height],
        };
        let mut any = false;
        for ((c, points), look) in file.curves.iter().zip(markers).zip(looks) {
            if c.spline.segment_count() == 0 {
                continue; // lone points are drawn as dots of their own size
            }
            let fill = style.marker_color.unwrap_or(look.color);
            for (i, p) in points.iter().enumerate() {
                let shape = if i == 0 {
                    look.first_marker
                } else {
                    look.marker
                };
                if let Some(core) = marker_core(shape, style.marker_size, fill) {
                    cover.disc(*p, core);
                    any = true;
                }
            }
        }
        any.then_some(cover)
    }

    /// Marks the pixels whose centres are within `r` of `c`.
    fn disc(&mut self, c: [f64; 2], r: f64) {
        // Pixel y's centre is y + 0.5: rows from ceil(cy - r - 0.5) to floor(cy + r - 0.5).
        // Values are shifted to be positive before truncating (no libm rounding calls).
        const SHIFT: f64 = 1_000_000.0;
        let ceil = |v: f64| -> i64 {
            let t = (v + SHIFT) as i64;
            t - SHIFT as i64 + i64::from((t as f64) < v + SHIFT)
        };
        let floor = |v: f64| -> i64 { (v + SHIFT) as i64 - SHIFT as i64 };
        if !(c[0].abs() < SHIFT / 2.0 && c[1].abs() < SHIFT / 2.0) {
            return;
        }
        let y0 = ceil(c[1] - r - 0.5).max(0);
        let y1 = (floor(c[1] + r - 0.5) + 1).min(self.height as i64);
        for y in y0..y1 {
            let dy = y as f64 + 0.5 - c[1];
            let half = (r * r - dy * dy).max(0.0).sqrt();
            let x0 = ceil(c[0] - half - 0.5).max(0);
            let x1 = (floor(c[0] + half - 0.5) + 1).min(self.width as i64);
            if x0 < x1 {
                self.set(y as usize, x0 as usize, x1 as usize);
            }
        }
    }

    fn set(&mut self, y: usize, x0: usize, x1: usize) {
        let row = &mut self.bits[y * self.words..(y + 1) * self.words];
        for (w, word) in row
            .iter_mut()
            .enumerate()
            .take((x1 - 1) / 64 + 1)
            .skip(x0 / 64)
        {
            let lo = x0.saturating_sub(w * 64).min(64);
            let hi = (x1 - w * 64).min(64);
            let mask = if hi - lo == 64 {
                u64::MAX
            } else {
                ((1u64 << (hi - lo)) - 1) << lo
            };
            *word |= mask;
        }
    }

    /// True when every pixel of the box `[x0, x1) x [y0, y1)` inside the image is covered.
    fn covers(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> bool {
        // Truncation of the non-negative values is the floor; +1 is at least the ceiling.
        let xa = x0.max(0.0) as usize;
        let ya = y0.max(0.0) as usize;
        let xb = ((x1.max(0.0) as usize) + 1).min(self.width);
        let yb = ((y1.max(0.0) as usize) + 1).min(self.height);
        if xa >= xb || ya >= yb {
            return true; // nothing of it is in the image
        }
        (ya..yb).all(|y| {
            let row = &self.bits[y * self.words..(y + 1) * self.words];
            (xa / 64..=(xb - 1) / 64).all(|w| {
                let lo = xa.saturating_sub(w * 64).min(64);
                let hi = (xb - w * 64).min(64);
                let mask = if hi - lo == 64 {
                    u64::MAX
                } else {
                    ((1u64 << (hi - lo)) - 1) << lo
                };
                row[w] & mask == mask
            })
        })
    }

    /// Hides the segments of `s` every pixel of whose stroke (its control points' box,
    /// widened by the half-width and half a pixel diagonal) the cover paints.
    fn hide(
        &self,
        s: &crate::spline::CubicSpline,
        vp: &Viewport,
        style: &Style,
        hidden: &mut Option<Vec<bool>>,
    ) {
        let n = s.segment_count();
        let flags = hidden.get_or_insert_with(|| vec![false; n]);
        let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
        for (i, h) in flags.iter_mut().enumerate() {
            if *h {
                continue;
            }
            let b = s.bezier(i).map(|p| to_px(&vp.transform, p));
            let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
            for p in b {
                x0 = x0.min(p[0]);
                y0 = y0.min(p[1]);
                x1 = x1.max(p[0]);
                y1 = y1.max(p[1]);
            }
            *h = self.covers(x0 - reach, y0 - reach, x1 + reach, y1 + reach);
        }
    }
}

/// Distance from `p` to the segment `a`-`b`.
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

/// The legend name of series `s`: from `--name`/`--names`, else from the file, else
/// "curve N".
fn series_name(file: &FittedFile, style: &Style, s: usize) -> String {
    given_name(file, style, s).unwrap_or_else(|| format!("curve {}", s + 1))
}

/// The name series `s` was given, on the command line or in the file.
fn given_name(file: &FittedFile, style: &Style, s: usize) -> Option<String> {
    style.names.get(s).cloned().or_else(|| {
        file.series
            .get(s)
            .and_then(|x| x.name.as_deref())
            .map(clip_text)
    })
}

use crate::input::clip_text;

/// The lines of a title and their size: `title` at `size` when it fits `avail` pixels,
/// else on two lines broken at the space nearest its middle (outside markup groups), else
/// smaller until it fits.
pub(super) fn fit_title(ts: &TextStyle, title: &str, size: f64, avail: f64) -> (Vec<String>, f64) {
    let avail = avail.max(1.0);
    if ts.width(title, size) <= avail {
        return (vec![title.to_string()], size);
    }
    let lines = break_in_two(title);
    let widest = lines.iter().map(|l| ts.width(l, size)).fold(0.0, f64::max);
    let size = if widest > avail {
        size * avail / widest
    } else {
        size
    };
    (lines, size)
}

/// An axis label set to fit `avail` pixels: at `size`, else at 80 % of it, else on two lines
/// at 80 %; `false` when even that is too wide (then the two lines at 80 % are returned).
pub(super) fn fit_axis_label(
    ts: &TextStyle,
    label: &str,
    size: f64,
    avail: f64,
) -> (Vec<String>, f64, bool) {
    let small = 0.8 * size;
    for s in [size, small] {
        if ts.width(label, s) <= avail {
            return (vec![label.to_string()], s, true);
        }
    }
    let lines = break_in_two(label);
    let fits = lines.iter().all(|l| ts.width(l, small) <= avail);
    (lines, small, fits)
}

/// `text` broken at the space nearest its middle outside markup groups (`{...}`), or as it
/// is when it has none.
fn break_in_two(title: &str) -> Vec<String> {
    // Spaces outside `{...}`, where a break cannot split a group of the markup.
    let mut depth = 0i32;
    let mut escaped = false;
    let mut spaces = Vec::new();
    for (i, c) in title.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '{' => depth += 1,
            '}' => depth -= 1,
            ' ' if depth == 0 => spaces.push(i),
            _ => {}
        }
    }
    match spaces
        .iter()
        .min_by_key(|&&i| (2 * i).abs_diff(title.len()))
    {
        Some(&i) => vec![title[..i].trim().to_string(), title[i..].trim().to_string()],
        None => vec![title.to_string()],
    }
}

/// The viewport of a file's curves under a style, as the renderer lays it out (for tests
/// and tools that map data to pixels the way the renderer does).
pub fn file_viewport(file: &FittedFile, style: &Style) -> Result<Viewport> {
    let splines: Vec<_> = file.curves.iter().map(|c| &c.spline).collect();
    let ts = TextStyle::from_style(style)?;
    let dim = splines.first().map_or(2, |s| s.dim());
    let room = Room {
        fitted_log: fitted_axes(file, style, dim),
        time_axes: axes_of(file.time_axes, style, dim),
        ..Room::default()
    };
    Ok(layout(&splines, dim, style, &ts, room)?.0)
}

/// Which of the view's axes (horizontal, vertical) show splines fitted in log space.
fn fitted_axes(file: &FittedFile, style: &Style, dim: usize) -> [bool; 2] {
    axes_of(file.log_coords, style, dim)
}

/// Per-coordinate flags (x, y, z) as flags of the view's horizontal and vertical axis.
fn axes_of(coords: [bool; 3], style: &Style, dim: usize) -> [bool; 2] {
    let (view, _) = crate::view::projection(style.view, dim);
    crate::view::flat_axes(view).map_or([false, false], |(h, v)| [coords[h], coords[v]])
}

fn to_px(m: &crate::flatten::Affine, p: [f64; 3]) -> [f64; 2] {
    let q = m.apply(p);
    [q[0], q[1]]
}

fn inside(p: [f64; 2], r: [f64; 4]) -> bool {
    p[0] >= r[0] && p[0] <= r[2] && p[1] >= r[1] && p[1] <= r[3]
}

/// Cuts a polyline to the rectangle `[left, top, right, bottom]` (Liang-Barsky on each
/// chord), starting a new path wherever the curve leaves and re-enters.
/// [`clip_polyline`] appending to `paths`, and taking `pts` as it is (no copy) when every
/// vertex is inside: the common case.
fn clip_into(pts: Vec<[f64; 2]>, r: [f64; 4], paths: &mut Vec<Vec<[f64; 2]>>) {
    if pts.is_empty() {
        return;
    }
    if pts.iter().all(|&p| inside(p, r)) {
        paths.push(pts);
    } else {
        paths.extend(clip_polyline(&pts, r));
    }
}

fn clip_polyline(pts: &[[f64; 2]], r: [f64; 4]) -> Vec<Vec<[f64; 2]>> {
    let mut paths: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    if pts.len() == 1 {
        return vec![pts.to_vec()];
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if inside(a, r) && inside(b, r) {
            if current.is_empty() {
                current.push(a);
            }
            current.push(b);
            continue;
        }
        match clip_segment(a, b, r) {
            Some((p, q)) => {
                if current.last() != Some(&p) {
                    if current.len() > 1 {
                        paths.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                current.push(q);
                if q != b {
                    paths.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() > 1 {
                    paths.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        paths.push(current);
    }
    paths
}

/// Liang-Barsky: the part of the segment `a`-`b` inside the rectangle, if any.
pub(super) fn clip_segment(a: [f64; 2], b: [f64; 2], r: [f64; 4]) -> Option<([f64; 2], [f64; 2])> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] - r[0]),
        (dx, r[2] - a[0]),
        (-dy, a[1] - r[1]),
        (dy, r[3] - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * dx, a[1] + t * dy];
    Some((
        if t0 > 0.0 { at(t0) } else { a },
        if t1 < 1.0 { at(t1) } else { b },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_a_polyline_that_leaves_and_returns() {
        let r = [0.0, 0.0, 10.0, 10.0];
        let pts = [
            [1.0, 5.0],
            [5.0, 5.0],
            [15.0, 5.0],
            [20.0, 5.0],
            [5.0, 6.0],
            [5.0, 8.0],
        ];
        let paths = clip_polyline(&pts, r);
        assert_eq!(paths.len(), 2);
        assert_eq!(paths[0], vec![[1.0, 5.0], [5.0, 5.0], [10.0, 5.0]]);
        assert_eq!(paths[1][0][0], 10.0);
        assert_eq!(*paths[1].last().unwrap(), [5.0, 8.0]);
        let inside_only = clip_polyline(&[[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]], r);
        assert_eq!(inside_only, vec![vec![[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]]]);
        assert!(clip_polyline(&[[20.0, 20.0], [30.0, 30.0]], r).is_empty());
    }
}
