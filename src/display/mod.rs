//! The display list: a [`Scene`] as drawing primitives in device pixels, in paint order.
//!
//! This is the one description every backend draws (the raster one in `render/raster`,
//! SVG in `render/svg.rs`, PDF in `render/pdf.rs`). It holds paths with their stroke or
//! fill, sets of markers (one symbol, many positions), shaped text runs (glyphs with
//! positions) and an optional clip rectangle; nothing of any backend. A new figure element
//! is added once, here; a backend only knows how to draw the primitives.
//!
//! Units are device pixels, y down, origin at the top left. A vector backend maps pixels
//! to its own units (SVG user units are pixels; PDF points are `72 / dpi` pixels).

use crate::error::Result;
use crate::style::{Color, MarkerShape, Style};
use crate::text::{ShapedText, TextStyle};

use crate::scene::{OverlayKind, Scene};

pub use crate::outline::PathOp;

mod axes;
pub(crate) use axes::title_bottoms;
mod legend;

use axes::*;
pub(crate) use axes::{Anchor, text_at};
use legend::*;

/// How the ends of an open stroke look.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::{Item, LineCap};
/// // The control polygon and axes are strokes; their caps are one of two kinds.
/// assert!(list.items.iter().any(|i| matches!(i, Item::Stroke(s) if s.cap == LineCap::Butt || s.cap == LineCap::Round)));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineCap {
    /// Cut square at the end point.
    Butt,
    /// A half disc around the end point.
    Round,
}

/// How a stroke turns a corner.
///
/// ```
/// use splinefig::display::{LineCap, LineJoin, StrokeItem};
/// let frame = StrokeItem { path: vec![], width: 1.0, color: splinefig::Color::BLACK, cap: LineCap::Butt,
///     join: LineJoin::Miter, dash: None, clipped: false };
/// assert_eq!(frame.join, LineJoin::Miter);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineJoin {
    /// A sharp corner (limited to 4 times the width, as SVG and PDF default to).
    Miter,
    /// A round corner.
    Round,
}

/// A stroked path.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::Item;
/// let strokes = list.items.iter().filter(|i| matches!(i, Item::Stroke(_))).count();
/// assert!(strokes > 0); // the axes' frame and ticks
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct StrokeItem {
    /// The path, pixels.
    pub path: Vec<PathOp>,
    /// Stroke width, pixels.
    pub width: f64,
    /// Colour (straight alpha).
    pub color: Color,
    /// End caps.
    pub cap: LineCap,
    /// Corners.
    pub join: LineJoin,
    /// Dash pattern (on, off, ... in pixels), none for a solid line.
    pub dash: Option<Vec<f64>>,
    /// Clipped to the display list's clip rectangle.
    pub clipped: bool,
}

/// A filled path (non-zero winding).
///
/// ```
/// use splinefig::display::{FillItem, circle};
/// let dot = FillItem { path: circle([5.0, 5.0], 2.0), color: splinefig::Color::BLACK, clipped: false };
/// assert_eq!(dot.path.len(), 6);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct FillItem {
    /// The path, pixels.
    pub path: Vec<PathOp>,
    /// Colour (straight alpha).
    pub color: Color,
    /// Clipped to the display list's clip rectangle.
    pub clipped: bool,
}

/// A curve: long polylines stroked with round caps and joins. The pieces of consecutive
/// curve items of one colour are one shape (their union), so a translucent series has no
/// darker overlaps where its pieces or passes cross.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::Item;
/// let Some(Item::Curve(c)) = list.items.iter().find(|i| matches!(i, Item::Curve(_))) else { panic!("a curve") };
/// assert_eq!(c.width, style.stroke_width);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct CurveItem {
    /// Polylines, pixels.
    pub paths: Vec<Vec<[f64; 2]>>,
    /// The first polyline is a closed loop (joined where it ends).
    pub closed: bool,
    /// Stroke width, pixels.
    pub width: f64,
    /// Colour (straight alpha).
    pub color: Color,
    /// Clipped to the display list's clip rectangle.
    pub clipped: bool,
}

/// One marker symbol drawn at many positions, in order.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::Item;
/// let Some(Item::Markers(m)) = list.items.iter().find(|i| matches!(i, Item::Markers(_))) else { panic!("markers") };
/// assert_eq!(m.centres.len(), 4); // run.dat's 4 points
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MarkerItem {
    /// The shape.
    pub shape: MarkerShape,
    /// Full width, pixels.
    pub size: f64,
    /// Fill colour (the stroke colour of the line shapes, cross and plus).
    pub fill: Color,
    /// Outline of the filled shapes.
    pub outline: Option<Color>,
    /// Centres, pixels.
    pub centres: Vec<[f64; 2]>,
    /// Clipped to the display list's clip rectangle.
    pub clipped: bool,
}

impl MarkerItem {
    /// The marker's path centred on the origin: filled for circle, square, diamond and
    /// triangle (and then outlined with [`MarkerItem::outline_width`]), stroked at
    /// [`MarkerItem::line_width`] for cross and plus. Circles are four cubic arcs.
    pub fn symbol_path(&self) -> Vec<PathOp> {
        let r = self.size / 2.0;
        let polygon = |pts: &[[f64; 2]]| {
            let mut ops = vec![PathOp::Move(pts[0])];
            ops.extend(pts[1..].iter().map(|&p| PathOp::Line(p)));
            ops.push(PathOp::Close);
            ops
        };
        match self.shape {
            MarkerShape::None | MarkerShape::Auto => Vec::new(),
            MarkerShape::Circle => circle([0.0, 0.0], r),
            MarkerShape::Square => {
                let s = r * 0.886; // same area as the circle
                polygon(&[[-s, -s], [s, -s], [s, s], [-s, s]])
            }
            MarkerShape::Diamond => polygon(&[[0.0, -r], [r, 0.0], [0.0, r], [-r, 0.0]]),
            MarkerShape::Triangle => {
                // An equilateral triangle with its centroid on the point.
                let h = r * 1.5;
                let half = h / 3f64.sqrt();
                polygon(&[[0.0, -h * 2.0 / 3.0], [half, h / 3.0], [-half, h / 3.0]])
            }
            MarkerShape::Cross => {
                let d = r * std::f64::consts::FRAC_1_SQRT_2;
                vec![
                    PathOp::Move([-d, -d]),
                    PathOp::Line([d, d]),
                    PathOp::Move([-d, d]),
                    PathOp::Line([d, -d]),
                ]
            }
            MarkerShape::Plus => vec![
                PathOp::Move([-r, 0.0]),
                PathOp::Line([r, 0.0]),
                PathOp::Move([0.0, -r]),
                PathOp::Line([0.0, r]),
            ],
        }
    }

    /// True for the shapes drawn as strokes (cross and plus, with round caps).
    pub fn is_stroked(&self) -> bool {
        matches!(self.shape, MarkerShape::Cross | MarkerShape::Plus)
    }

    /// Stroke width of cross and plus, pixels.
    pub fn line_width(&self) -> f64 {
        (self.size / 5.0).max(1.5)
    }

    /// Width of the outline of a filled shape, pixels.
    pub fn outline_width(&self) -> f64 {
        1.0
    }
}

/// A circle of radius `r` around `c` as four cubic arcs (within 0.03 % of the radius).
///
/// ```
/// use splinefig::display::{PathOp, circle};
/// let c = circle([10.0, 10.0], 4.0);
/// assert_eq!(c[0], PathOp::Move([14.0, 10.0]));
/// assert_eq!(c.last(), Some(&PathOp::Close));
/// ```
pub fn circle(c: [f64; 2], r: f64) -> Vec<PathOp> {
    // The control distance that makes a quarter arc.
    let k = 0.552_284_749_830_793_4 * r;
    let [x, y] = c;
    vec![
        PathOp::Move([x + r, y]),
        PathOp::Cubic([x + r, y + k], [x + k, y + r], [x, y + r]),
        PathOp::Cubic([x - k, y + r], [x - r, y + k], [x - r, y]),
        PathOp::Cubic([x - r, y - k], [x - k, y - r], [x, y - r]),
        PathOp::Cubic([x + k, y - r], [x + r, y - k], [x + r, y]),
        PathOp::Close,
    ]
}

/// A run of shaped text.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::Item;
/// let texts = list.items.iter().filter(|i| matches!(i, Item::Text(_))).count();
/// assert!(texts >= 2); // tick labels and the legend's name
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct TextItem {
    /// The glyphs and their positions relative to `origin` along the baseline.
    pub text: ShapedText,
    /// Start of the baseline, pixels.
    pub origin: [f64; 2],
    /// Reading direction, degrees: 0 left to right, -90 bottom to top.
    pub angle: f64,
    /// Colour.
    pub color: Color,
}

/// One drawing primitive.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::display::Item;
/// // Drawn in order: curves before markers, text last.
/// let first_curve = list.items.iter().position(|i| matches!(i, Item::Curve(_))).unwrap();
/// let first_marker = list.items.iter().position(|i| matches!(i, Item::Markers(_))).unwrap();
/// assert!(first_curve < first_marker);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A stroked path.
    Stroke(StrokeItem),
    /// A filled path.
    Fill(FillItem),
    /// A curve of the figure.
    Curve(CurveItem),
    /// Markers.
    Markers(MarkerItem),
    /// Text.
    Text(TextItem),
}

/// A figure as primitives in paint order (see the module docs).
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// assert_eq!((list.width, list.height, list.dpi), (style.view.width, style.view.height, style.dpi));
/// assert_eq!(list.background, style.background);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayList {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Resolution the pixels are meant at, dots per inch (for physical sizes).
    pub dpi: f64,
    /// The physical size asked, inches (the PDF page), when it was given in units.
    pub page: Option<[f64; 2]>,
    /// Background colour (may be transparent).
    pub background: Color,
    /// The clip rectangle `[left, top, right, bottom]` of the items marked clipped.
    pub clip: Option<[f64; 4]>,
    /// The primitives, back to front.
    pub items: Vec<Item>,
    /// Named runs of the items (the panels of a panel figure: `panel-a`, ...), none
    /// clipped: SVG wraps each in a `<g id="...">`; the other backends draw them as the rest.
    pub groups: Vec<(String, std::ops::Range<usize>)>,
    /// What the user should hear about (glyphs no font has, ...), each once.
    pub warnings: Vec<String>,
    /// What the figure chose that the user might not expect (see [`Scene::notes`]).
    pub notes: Vec<String>,
    /// Defaults taken in the ordinary way (see [`Scene::routine`]).
    pub routine: Vec<String>,
    /// The PNG compression its file is written with.
    pub compression: crate::encoding::Compression,
    /// How its SVG file writes text.
    pub svg_text: crate::paint::SvgText,
}

/// Colour of frames, ticks and text.
pub const INK: Color = Color::rgb(34, 34, 34);
/// Colour of grid lines.
pub const GRID: Color = Color::rgb(222, 222, 222);
/// Colour of the control polygon.
pub const POLYGON_COLOR: Color = Color::rgba(96, 96, 96, 200);
/// Colour of tangent arrows and knot ticks.
pub const TANGENT_COLOR: Color = Color::rgb(40, 40, 40);
/// Colour of the curvature comb's teeth: light and translucent.
pub const COMB_COLOR: Color = Color::rgba(120, 120, 120, 110);
/// Colour of the interpolating spline drawn beside a smoothing spline (`--interpolant`).
pub const INTERPOLANT_COLOR: Color = Color::rgba(120, 120, 120, 170);
/// Colour of the comb's envelope.
pub const COMB_ENVELOPE_COLOR: Color = Color::rgba(90, 90, 90, 200);
/// Colour of the hidden edges of a 3D axis box.
pub const HIDDEN_EDGE: Color = Color::rgb(190, 190, 190);

fn polyline_path(pts: &[[f64; 2]]) -> Vec<PathOp> {
    let mut path = vec![PathOp::Move(pts[0])];
    path.extend(pts[1..].iter().map(|&p| PathOp::Line(p)));
    path
}

/// The run of curve items from `items[i]` that share its colour, width and clip (the
/// pieces of one series), which every backend draws as one shape; and the index after
/// it. Empty when `items[i]` is not a curve.
///
/// ```
/// use splinefig::display::curve_run;
/// let (run, next) = curve_run(&[], 0);
/// assert!(run.is_empty() && next == 0);
/// ```
pub fn curve_run(items: &[Item], i: usize) -> (Vec<&CurveItem>, usize) {
    let mut run: Vec<&CurveItem> = Vec::new();
    let mut j = i;
    while let Some(Item::Curve(c)) = items.get(j) {
        if let Some(first) = run.first()
            && (c.color != first.color
                || c.width.to_bits() != first.width.to_bits()
                || c.clipped != first.clipped)
        {
            break;
        }
        run.push(c);
        j += 1;
    }
    (run, j)
}

/// The display list of `figure` drawn with `style`: grid, control polygons (dashed), curves
/// (round caps and joins), overlays, markers, then axes, point labels and the legend.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// // One list, three backends: PNG, SVG and PDF draw the same items.
/// let png = splinefig::render::render(&list, None)?;
/// assert_eq!((png.width, png.height), (list.width, list.height));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn display_list(figure: &Scene, style: &Style) -> Result<DisplayList> {
    let text_style = TextStyle::from_style(style)?;
    let mut items = Vec::new();
    if let Some(axes) = &figure.axes {
        grid(&mut items, axes);
    }
    // A 3D axis box is behind the curves; its ticks and labels come with the other text.
    if let Some(b) = &figure.box3d {
        box_lines(&mut items, b);
    }
    if style.polygon {
        for c in figure.curves.iter().filter(|c| c.points.len() > 1) {
            let mut path = vec![PathOp::Move(c.points[0])];
            path.extend(c.points[1..].iter().map(|&p| PathOp::Line(p)));
            if c.closed {
                path.push(PathOp::Close);
            }
            items.push(Item::Stroke(StrokeItem {
                path,
                width: 1.0,
                color: POLYGON_COLOR,
                cap: LineCap::Butt,
                join: LineJoin::Miter,
                dash: Some(vec![6.0, 4.0]),
                clipped: figure.clipped,
            }));
        }
    }
    for c in &figure.curves {
        items.push(Item::Curve(CurveItem {
            paths: c.paths.clone(),
            closed: c.closed,
            width: style.stroke_width,
            color: c.color,
            clipped: figure.clipped,
        }));
    }
    // Halos: where a 3D curve crosses itself, the nearer strand again over a gap.
    if !figure.halos.is_empty() {
        let bg = if style.background.a == 255 {
            style.background
        } else {
            Color::WHITE
        };
        let gap = (0.5 * style.stroke_width).max(1.5);
        for h in figure.halos.iter().filter(|h| h.points.len() > 1) {
            let path = polyline_path(&h.points);
            for (width, color) in [
                (style.stroke_width + 2.0 * gap, bg),
                (style.stroke_width, h.color),
            ] {
                items.push(Item::Stroke(StrokeItem {
                    path: path.clone(),
                    width,
                    color,
                    cap: LineCap::Butt,
                    join: LineJoin::Round,
                    dash: None,
                    clipped: figure.clipped,
                }));
            }
        }
    }
    markers(&mut items, figure, style);
    // Diagnostic overlays above the curves and markers, in colours of their own.
    for c in &figure.curves {
        for ov in c.overlays.iter().filter(|o| o.points.len() > 1) {
            let (color, width) = match ov.kind {
                OverlayKind::Tangent => (TANGENT_COLOR, figure.overlay_width * 1.5),
                OverlayKind::CombTooth => (COMB_COLOR, figure.overlay_width),
                OverlayKind::CombEnvelope => (COMB_ENVELOPE_COLOR, figure.overlay_width),
                OverlayKind::KnotTick => (TANGENT_COLOR, figure.overlay_width * 1.5),
                OverlayKind::Residual => (c.color, figure.overlay_width * 1.5),
                OverlayKind::Interpolant => (INTERPOLANT_COLOR, figure.overlay_width * 1.5),
            };
            items.push(Item::Stroke(StrokeItem {
                path: polyline_path(&ov.points),
                width,
                color,
                cap: LineCap::Round,
                join: LineJoin::Round,
                dash: None,
                clipped: true,
            }));
        }
    }
    if let Some(axes) = &figure.axes {
        axes_items(&mut items, axes, figure, &text_style);
    }
    if let Some(b) = &figure.box3d {
        box_labels(&mut items, b, figure, &text_style);
    }
    for c in &figure.curves {
        for (at, label) in &c.labels {
            let shaped = text_style.shape(label, figure.font_px);
            items.push(text_at(shaped, *at, Anchor::Centre, false));
        }
    }
    if let Some(rect) = figure.legend {
        legend(&mut items, figure, style, rect, &text_style);
    }
    let warnings = [figure.warnings.clone(), text_style.warnings()].concat();
    // Overlays are clipped to the plot area always; curves and markers with a fixed window.
    let overlays = figure.curves.iter().any(|c| !c.overlays.is_empty());
    Ok(DisplayList {
        width: figure.width,
        height: figure.height,
        dpi: style.dpi,
        page: style.page,
        background: style.background,
        clip: (figure.clipped || overlays).then_some(figure.plot),
        items,
        groups: Vec::new(),
        warnings,
        notes: figure.notes.clone(),
        routine: figure.routine.clone(),
        compression: style.compression,
        svg_text: style.svg_text,
    })
}

/// The markers of every curve in file order: one item per run of points with the same
/// symbol (the first point may have its own with `--mark-start`).
fn markers(items: &mut Vec<Item>, figure: &Scene, style: &Style) {
    for c in &figure.curves {
        for (i, p) in c.points.iter().enumerate() {
            let mut shape = if i == 0 { c.first_marker } else { c.marker };
            let mut size = style.marker_size;
            if matches!(shape, MarkerShape::None | MarkerShape::Auto) && c.lone {
                // A lone point is only its marker: never let it vanish.
                shape = MarkerShape::Circle;
                size = (2.0 * style.stroke_width).max(3.0);
            }
            if matches!(shape, MarkerShape::None | MarkerShape::Auto) {
                continue;
            }
            let fill = style.marker_color.unwrap_or(c.color);
            let outline = style.marker_outline;
            match items.last_mut() {
                Some(Item::Markers(m))
                    if m.shape == shape
                        && m.size.to_bits() == size.to_bits()
                        && m.fill == fill
                        && m.outline == outline =>
                {
                    m.centres.push(*p);
                }
                _ => items.push(Item::Markers(MarkerItem {
                    shape,
                    size,
                    fill,
                    outline,
                    centres: vec![*p],
                    clipped: figure.clipped,
                })),
            }
        }
    }
}

fn line_item(a: [f64; 2], b: [f64; 2], width: f64, color: Color) -> Item {
    Item::Stroke(StrokeItem {
        path: vec![PathOp::Move(a), PathOp::Line(b)],
        width,
        color,
        cap: LineCap::Butt,
        join: LineJoin::Miter,
        dash: None,
        clipped: false,
    })
}

/// Snaps a line to the pixel grid so that it stays crisp: odd widths on pixel centres,
/// even widths on pixel edges.
fn snap(v: f64, width: f64) -> f64 {
    if (width.round() as i64) % 2 == 1 {
        v.floor() + 0.5
    } else {
        v.round()
    }
}
