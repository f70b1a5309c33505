//! A figure in device pixels: the flattened, clipped curves and their control points,
//! ready to be drawn. All numerics happen here, none in the renderer.

use crate::error::{Error, Result};
use crate::fit::FittedFile;
use crate::flatten::{MAX_VERTICES, flatten_fast_runs, flatten_per_segment_limited};
use crate::style::{Color, Dash, MarkerShape, Style};
use crate::text::TextStyle;
use crate::util::timing::Timings;
use crate::view::Viewport;
use crate::view::{Scale, View};

mod box3d;
mod clip;
mod cull;
mod curves;
mod layout;
pub(crate) mod legend;
mod legend_place;
pub use legend::LegendLayout;
mod looks;
mod messages;
use messages::{Told, messages, y_of_x_fits};
pub(crate) mod marks;
mod place;
mod point_labels;

use clip::*;
use cull::*;
use curves::*;
use legend::*;
use legend_place::{LegendPlace, LegendSide, legend_obstacles, place_legend};
pub(crate) use looks::series_color;
use looks::*;
use point_labels::*;

use layout::{Room, TEXT_GAP, layout};
use place::{LabelRequest, Obstacles, Rect};

/// One curve of a figure, in device pixels.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// // run.dat: one curve of 4 points, drawn with axes and a legend.
/// let curve = &scene.curves[0];
/// assert_eq!((curve.points.len(), curve.closed, curve.lone), (4, false, false));
/// assert!(curve.paths[0].len() > 4); // flattened within the style's tolerance
/// # Ok::<(), splinefig::Error>(())
/// ```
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
///
/// ```
/// use splinefig::scene::{OverlayKind, build_figure};
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file};
/// # let file = parse_points(b"0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// let style = Style { tangents: true, ..Default::default() };
/// let scene = build_figure(&fitted, &style, None)?;
/// assert!(scene.curves[0].overlays.iter().any(|o| o.kind == OverlayKind::Tangent));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OverlayKind {
    /// A tangent arrow (shaft or head) at a knot.
    Tangent,
    /// A tooth of the curvature comb.
    CombTooth,
    /// The envelope through the comb's tips.
    CombEnvelope,
    /// A smoothed point's residual: from the measured point to its fitted point, in the
    /// curve's colour.
    Residual,
    /// The interpolating spline through a smoothed curve's measured points (a stretch of
    /// its flattened polyline), for comparison.
    Interpolant,
    /// A tick across the curve at a knot.
    KnotTick,
}

/// A thin overlay polyline, pixels.
///
/// ```
/// use splinefig::scene::{OverlayKind, build_figure};
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file};
/// # let file = parse_points(b"0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// let scene = build_figure(&fitted, &Style { knots: true, ..Default::default() }, None)?;
/// let ticks: Vec<_> = scene.curves[0].overlays.iter().filter(|o| o.kind == OverlayKind::KnotTick).collect();
/// assert_eq!(ticks.len(), 4); // one across the curve at every knot
/// assert_eq!(ticks[0].points.len(), 2);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Overlay {
    /// What it shows (it sets the colour).
    pub kind: OverlayKind,
    /// The vertices.
    pub points: Vec<[f64; 2]>,
}

/// One line of the legend.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// // run.dat: one series named "run 7".
/// assert_eq!(scene.legend_entries[0].name, "run 7");
/// assert!(scene.legend_entries[0].overlay.is_none());
/// # Ok::<(), splinefig::Error>(())
/// ```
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
///
/// ```
/// use splinefig::scene::{LegendOverlay, build_figure};
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// let style = Style { legend: true, polygon: true, ..Default::default() };
/// let scene = build_figure(&fitted, &style, None)?;
/// assert!(scene.legend_entries.iter().any(|e| e.overlay == Some(LegendOverlay::Polygon)));
/// # Ok::<(), splinefig::Error>(())
/// ```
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
    /// The interpolating spline beside a smoothing spline.
    Interpolant,
}

/// A piece of a curve drawn again over a strand that passes behind it in a 3D view,
/// with a background-coloured border that opens a small gap in the farther strand.
///
/// ```
/// use splinefig::scene::build_figure;
/// # use splinefig::{FitOptions, Style, ReadOptions, parse_points, fit::fit_point_file};
/// // A 3D curve that crosses itself on the page: the nearer strand gets a halo.
/// let helix: String = (0..=16).map(|i| { let a = i as f64 * 0.8; format!("{} {} {}\n", a.cos(), a.sin(), 0.1 * a) }).collect();
/// let file = parse_points(helix.as_bytes(), "helix.dat", &ReadOptions { three_d: true, ..Default::default() })?;
/// let scene = build_figure(&fit_point_file(&file, FitOptions::default())?, &Style::default(), None)?;
/// assert!(scene.halos.iter().all(|h| h.points.len() >= 2));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Halo {
    /// The nearer strand's piece at the crossing, pixels.
    pub points: Vec<[f64; 2]>,
    /// Its colour.
    pub color: Color,
}

/// The axis box of a 3D view, pixels.
///
/// ```
/// use splinefig::scene::build_figure;
/// # use splinefig::{FitOptions, Style, ReadOptions, parse_points, fit::fit_point_file};
/// let file = parse_points(b"0 0 0\n1 1 1\n2 0 2\n", "xyz.dat", &ReadOptions { three_d: true, ..Default::default() })?;
/// let style = Style { axes: true, ..Default::default() };
/// let scene = build_figure(&fit_point_file(&file, FitOptions::default())?, &style, None)?;
/// let b = scene.box3d.expect("3D axes are a box");
/// assert_eq!(b.edges.len(), 12);
/// assert_eq!(b.edges.iter().filter(|e| e.2).count(), 3); // hidden edges drawn light
/// # Ok::<(), splinefig::Error>(())
/// ```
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
    /// The size of the tick labels and names, pixels (the figure's font, or smaller when an
    /// edge of 2 cm or more would keep fewer than 3 labelled ticks at it).
    pub font_px: f64,
    /// Some edge keeps fewer labelled ticks than its length asks for, even at this size.
    pub short: bool,
}

/// Axes, grid and titles in device pixels: what the renderer draws around the plot.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// let axes = scene.axes.as_ref().expect("asked for axes");
/// let [left, top, right, bottom] = axes.frame.expect("a 2D frame");
/// assert!(left < right && top < bottom);
/// assert!(axes.x_ticks.iter().all(|(px, _)| (left - 0.5..=right + 0.5).contains(px)));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FigureAxes {
    /// The frame `[left, top, right, bottom]` (the plot area), or `None` without axes.
    pub frame: Option<[f64; 4]>,
    /// Major ticks along the bottom: pixel column and label (empty where a log axis skips
    /// the label of a decade).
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
    /// A date x axis' offset (the year or date its concise labels leave out), drawn once
    /// below the tick labels at the frame's right end.
    pub x_offset: Option<String>,
    /// Pixels above the frame that the top y tick label reaches (the title sits above).
    pub top_need: f64,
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
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// assert_eq!((scene.width, scene.height), (style.view.width, style.view.height));
/// assert_eq!(scene.curves.len(), 1);
/// assert!(scene.warnings.is_empty());
/// # Ok::<(), splinefig::Error>(())
/// ```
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
    /// curve and no marker (in the regular layout, else the compact one), else outside it on
    /// the side that keeps the plot largest (right, or below in rows), unless that leaves
    /// the plot less than 60 % of the figure: then inside, where it covers the least.
    pub legend: Option<[f64; 4]>,
    /// The legend's entries: one per series shown.
    pub legend_entries: Vec<LegendEntry>,
    /// How the entries are laid out in the legend box.
    pub legend_layout: LegendLayout,
    /// Text size for labels and the legend, pixels per em.
    pub font_px: f64,
    /// Width of overlay lines, pixels.
    pub overlay_width: f64,
    /// What the user should hear about (labels left out for lack of room, ...).
    pub warnings: Vec<String>,
    /// What the figure chose where the user might expect otherwise (no legend for a lone
    /// unnamed series, ...): printed as `note:` lines.
    pub notes: Vec<String>,
    /// Defaults taken in the ordinary way (the aspect `auto` chose...): said only when
    /// asked (`-v`), as [`crate::Notice::Routine`].
    pub routine: Vec<String>,
}

/// The control points of a log axis must be positive: the first that is not, by curve and
/// point, as an error.
fn check_log_points(file: &FittedFile, style: &Style, dim: usize) -> Result<()> {
    let (view, proj) = crate::view::projection(style.view.projection, dim);
    let log = style.view.xscale == Scale::Log || style.view.yscale == Scale::Log;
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
    for (k, (scale, flag)) in [
        (style.view.xscale, "--xscale"),
        (style.view.yscale, "--yscale"),
    ]
    .into_iter()
    .enumerate()
    {
        if scale != Scale::Log || fitted_axes(file, style, dim)[k] {
            continue; // linear, or fitted through log10 of positive data
        }
        let dir = if k == 0 { proj.right } else { proj.up };
        let lim = if k == 0 {
            style.view.xlim
        } else {
            style.view.ylim
        };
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
                        crate::util::numfmt::fmt_sig6(v)
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Builds the figure of every curve of `file`: the viewport from their exact extent (or
/// the style's window), each curve flattened within `style.tolerance` pixels (or at
/// `style.per_segment` steps), clipped, with palette colours unless one is given; the time
/// of the view and of flattening is added to `timings` when given.
///
/// ```
/// use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// let file = parse_points(b"0 0\n1 1\n2 0\n", "a.dat", &Default::default())?;
/// let scene = build_figure(&fit_point_file(&file, FitOptions::default())?, &Style::default(), None)?;
/// let [l, t, r, b] = scene.plot;
/// // Every vertex of the curve lies in the plot area.
/// assert!(scene.curves[0].paths[0].iter().all(|p| p[0] >= l - 1.0 && p[0] <= r + 1.0 && p[1] >= t - 1.0 && p[1] <= b + 1.0));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn build_figure(
    file: &FittedFile,
    style: &Style,
    timings: Option<&mut Timings>,
) -> Result<Scene> {
    let mut own = Timings::default();
    let timings = timings.unwrap_or(&mut own);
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
    let measured = measured_polylines(file);
    let splines = window_splines(file, &measured);
    let dim = splines.first().map_or(2, |s| s.dim());
    check_log_points(file, style, dim)?;
    let font = style.pt(style.font_size);
    let series_count = file.curves.iter().map(|c| c.series + 1).max().unwrap_or(0);
    let mut room = Room {
        fitted_log: fitted_axes(file, style, dim),
        time_axes: axes_of(file.time_axes, style, dim),
        ..Room::default()
    };
    let mut legend_side: Option<LegendSide> = None;
    let mut markers_decided = false;
    loop {
        let (vp, axes, box3d) = layout_with_overlays(file, &splines, dim, style, &ts, &mut room)?;
        timings.view += Timings::lap(&mut clock);
        // Room for markers only when they are drawn: `--marker auto` on close points draws
        // none, and then the figure is the one `--marker none` gives. Decided once, on the
        // plot before any room is given to a legend outside it: where the legend goes never
        // turns the markers off.
        if !markers_decided {
            markers_decided = true;
            if auto_markers_off(file, style, &vp) {
                room.no_markers = true;
                continue;
            }
        }
        let (mut curves, looks) =
            build_curves(file, style, &vp, room.no_markers, timings, &mut clock)?;
        let plot_h = vp.plot[3] - vp.plot[1];
        let (lone_unnamed, entries) = legend_lines(file, style, &looks, series_count, plot_h);
        let mut legend = None;
        let mut legend_layout = LegendLayout::regular(font).sized(&entries, style, &ts, 1);
        let mut legend_note = None;
        if style.legend && !entries.is_empty() {
            let obstacles = legend_obstacles(style, &ts, &curves, box3d.as_ref());
            match place_legend(legend_side, &entries, style, &ts, &vp, &obstacles) {
                LegendPlace::Outside(side, need) => {
                    legend_side = Some(side);
                    match side {
                        LegendSide::Right => room.right = need,
                        LegendSide::Below => room.bottom = need,
                    }
                    continue;
                }
                LegendPlace::At(l, r, note) => {
                    legend_layout = l;
                    legend = r;
                    legend_note = note;
                }
            }
        }
        let mut said = messages(&Told {
            style,
            ts: &ts,
            vp: &vp,
            axes: axes.as_ref(),
            lone_unnamed,
            legend_drawn: legend.is_some(),
            series_count,
            entries: &entries,
            curves: &curves,
            unlike: layout::unlike_axes(style, room.time_axes),
            y_of_x: y_of_x_fits(file),
        });
        place_point_labels(
            file,
            style,
            &ts,
            &vp,
            axes.as_ref(),
            box3d.as_ref(),
            legend,
            &mut curves,
            &mut said.warnings,
        );
        said.notes.extend(legend_note);
        let halos = marks::halos(file, &vp, style, dim, &curves)?;
        timings.flatten += Timings::lap(&mut clock);
        return Ok(Scene {
            width: style.view.width,
            height: style.view.height,
            plot: vp.plot,
            clipped: vp.clipped,
            curves,
            axes,
            box3d,
            halos,
            legend,
            legend_entries: entries,
            legend_layout,
            font_px: font,
            overlay_width: style.pt(0.75).max(1.0),
            warnings: said.warnings,
            notes: said.notes,
            routine: said.routine,
        });
    }
}

/// The legend's lines, and whether the figure is a lone unnamed series: that has nothing to
/// tell apart, so no "curve 1" line (the overlays drawn are still listed).
fn legend_lines(
    file: &FittedFile,
    style: &Style,
    looks: &[Look],
    series_count: usize,
    plot_h: f64,
) -> (bool, Vec<LegendEntry>) {
    let lone_unnamed = series_count == 1 && given_name(file, style, 0).is_none();
    let font = style.pt(style.font_size);
    let mut entries = if lone_unnamed {
        Vec::new()
    } else {
        legend_entries(file, style, looks, series_count, plot_h, font)
    };
    entries.extend(overlay_entries(style));
    (lone_unnamed, entries)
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
    let free = [style.view.xlim.is_none(), style.view.ylim.is_none()];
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

/// The measured points of the smoothing splines of `file`, as polylines: the data window
/// shows them as well as the curves (a smoothed curve does not reach its outlying points).
fn measured_polylines(file: &FittedFile) -> Vec<crate::spline::CubicSpline> {
    file.curves
        .iter()
        .filter_map(|c| {
            c.smoothing
                .as_ref()
                .map(|m| c.spline.polyline_at_knots(&m.measured))
        })
        .collect()
}

/// The splines whose extent makes the data window: the curves, then `measured`.
fn window_splines<'a>(
    file: &'a FittedFile,
    measured: &'a [crate::spline::CubicSpline],
) -> Vec<&'a crate::spline::CubicSpline> {
    file.curves
        .iter()
        .map(|c| &c.spline)
        .chain(measured)
        .collect()
}

/// The viewport of a file's curves under a style, as the renderer lays it out (for tests
/// and tools that map data to pixels the way the renderer does).
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// use splinefig::scene::file_viewport;
/// let v = file_viewport(&fitted, &style)?;
/// assert_eq!(v.plot, scene.plot); // the renderer's own layout
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn file_viewport(file: &FittedFile, style: &Style) -> Result<Viewport> {
    let measured = measured_polylines(file);
    let splines = window_splines(file, &measured);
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
    let (view, _) = crate::view::projection(style.view.projection, dim);
    crate::view::flat_axes(view).map_or([false, false], |(h, v)| [coords[h], coords[v]])
}

fn to_px(m: &crate::flatten::Affine, p: [f64; 3]) -> [f64; 2] {
    let q = m.apply(p);
    [q[0], q[1]]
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
