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
use crate::text::{self, ShapedText, TextStyle};

use super::{Box3d, FigureAxes, OverlayKind, Scene};

pub use crate::path::PathOp;

/// How the ends of an open stroke look.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineCap {
    /// Cut square at the end point.
    Butt,
    /// A half disc around the end point.
    Round,
}

/// How a stroke turns a corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineJoin {
    /// A sharp corner (limited to 4 times the width, as SVG and PDF default to).
    Miter,
    /// A round corner.
    Round,
}

/// A stroked path.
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
    /// What the user should hear about (glyphs no font has, ...), each once.
    pub warnings: Vec<String>,
    /// What the figure chose that the user might not expect (see [`Scene::notes`]).
    pub notes: Vec<String>,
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
/// Colour of the comb's envelope.
pub const COMB_ENVELOPE_COLOR: Color = Color::rgba(90, 90, 90, 200);
/// Colour of the hidden edges of a 3D axis box.
pub const HIDDEN_EDGE: Color = Color::rgb(190, 190, 190);

fn polyline_path(pts: &[[f64; 2]]) -> Vec<PathOp> {
    let mut path = vec![PathOp::Move(pts[0])];
    path.extend(pts[1..].iter().map(|&p| PathOp::Line(p)));
    path
}

/// The display list of `figure` drawn with `style`: grid, control polygons (dashed), curves
/// (round caps and joins), overlays, markers, then axes, point labels and the legend.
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
    let mut warnings = figure.warnings.clone();
    warnings.extend(text_style.warnings());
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
        warnings,
        notes: figure.notes.clone(),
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

fn grid(items: &mut Vec<Item>, axes: &FigureAxes) {
    let (Some([l, t, r, b]), true) = (axes.frame, axes.grid) else {
        return;
    };
    let w = axes.line_width.round().max(1.0);
    let crisp = |v: f64| snap(v, w);
    // No grid line where the frame is, or so close to it that it doubles the frame.
    let clear = (0.4 * axes.font_px).max(3.0 * w);
    for (x, _) in &axes.x_ticks {
        if (crisp(*x) - crisp(l)).abs() > clear && (crisp(r) - crisp(*x)).abs() > clear {
            items.push(line_item([crisp(*x), t], [crisp(*x), b], w, GRID));
        }
    }
    for (y, _) in &axes.y_ticks {
        if (crisp(*y) - crisp(t)).abs() > clear && (crisp(b) - crisp(*y)).abs() > clear {
            items.push(line_item([l, crisp(*y)], [r, crisp(*y)], w, GRID));
        }
    }
}

/// Anchor of a text box relative to its position.
#[derive(Clone, Copy)]
enum Anchor {
    /// Centred horizontally, top at the position.
    TopCentre,
    /// Right end at the position, centred vertically.
    MiddleRight,
    /// Centred horizontally, bottom at the position.
    BottomCentre,
    /// Left end at the position, bottom at the position.
    BottomLeft,
    /// Centred both ways.
    Centre,
    /// Left end at the position, centred vertically.
    MiddleLeft,
}

/// A text item placed by its box's `anchor` at `at`; `vertical` reads bottom to top.
fn text_at(text: ShapedText, at: [f64; 2], anchor: Anchor, vertical: bool) -> Item {
    let (w, asc, desc) = (text.width, text.ascent, text.descent);
    let h = asc + desc;
    // Baseline origin in the text's own frame, then rotated for vertical text.
    let (dx, dy) = match anchor {
        Anchor::TopCentre => (-w / 2.0, asc),
        Anchor::MiddleRight => (-w, asc - h / 2.0),
        Anchor::BottomCentre => (-w / 2.0, -desc),
        Anchor::BottomLeft => (0.0, -desc),
        Anchor::Centre => (-w / 2.0, asc - h / 2.0),
        Anchor::MiddleLeft => (0.0, asc - h / 2.0),
    };
    let (origin, angle) = if vertical {
        // Reading bottom to top: the text's x runs up the image, its y runs right.
        ([at[0] + dy, at[1] - dx], -90.0)
    } else {
        ([at[0] + dx, at[1] + dy], 0.0)
    };
    Item::Text(TextItem {
        text,
        origin,
        angle,
        color: INK,
    })
}

fn axes_items(items: &mut Vec<Item>, axes: &FigureAxes, figure: &Scene, ts: &TextStyle) {
    let font = axes.font_px;
    let gap = 0.4 * font;
    let line_h = text::ascent(font) + text::descent(font);
    let w = axes.line_width.round().max(1.0);
    let crisp = |v: f64| snap(v, w);
    if let Some([l, t, r, b]) = axes.frame {
        let (cl, ct, cr, cb) = (crisp(l), crisp(t), crisp(r), crisp(b));
        let half = w / 2.0;
        for (p, q) in [
            ([cl - half, ct], [cr + half, ct]),
            ([cr, ct], [cr, cb]),
            ([cr + half, cb], [cl - half, cb]),
            ([cl, cb], [cl, ct]),
        ] {
            items.push(line_item(p, q, w, INK));
        }
        for (x, label) in &axes.x_ticks {
            items.push(line_item(
                [crisp(*x), cb],
                [crisp(*x), cb + axes.tick_len],
                w,
                INK,
            ));
            items.push(text_at(
                ts.shape_plain(label, font),
                [*x, cb + axes.tick_len + gap],
                Anchor::TopCentre,
                false,
            ));
        }
        for x in &axes.x_minor {
            items.push(line_item(
                [crisp(*x), cb],
                [crisp(*x), cb + 0.5 * axes.tick_len],
                w,
                INK,
            ));
        }
        for y in &axes.y_minor {
            items.push(line_item(
                [cl - 0.5 * axes.tick_len, crisp(*y)],
                [cl, crisp(*y)],
                w,
                INK,
            ));
        }
        let mut widest = 0.0f64;
        for (y, label) in &axes.y_ticks {
            items.push(line_item(
                [cl - axes.tick_len, crisp(*y)],
                [cl, crisp(*y)],
                w,
                INK,
            ));
            let shaped = ts.shape_plain(label, font);
            widest = widest.max(shaped.width);
            items.push(text_at(
                shaped,
                [cl - axes.tick_len - gap, *y],
                Anchor::MiddleRight,
                false,
            ));
        }
        if let Some(e) = &axes.x_exponent {
            items.push(text_at(
                ts.shape_plain(e, font),
                [axes.x_exponent_x, cb + axes.tick_len + gap + line_h],
                Anchor::BottomLeft,
                false,
            ));
        }
        if let Some(e) = &axes.y_exponent {
            items.push(text_at(
                ts.shape_plain(e, font),
                [cl, ct - gap],
                Anchor::BottomLeft,
                false,
            ));
        }
        if axes.xlabel.is_some() {
            let (lines, px) = &axes.label_lines[0];
            let row = text::ascent(*px) + text::descent(*px);
            let y = cb + axes.tick_len + 2.0 * gap + line_h;
            for (i, line) in lines.iter().enumerate() {
                items.push(text_at(
                    ts.shape(line, *px),
                    [(l + r) / 2.0, y + i as f64 * row],
                    Anchor::TopCentre,
                    false,
                ));
            }
        }
        if axes.ylabel.is_some() {
            let (lines, px) = &axes.label_lines[1];
            let row = text::ascent(*px) + text::descent(*px);
            let x = cl - axes.tick_len - 2.0 * gap - widest;
            // Vertical, reading upwards, centred on the frame; the last line's bottom (right
            // side) at x, the first further out.
            for (i, line) in lines.iter().enumerate() {
                let out = (lines.len() - 1 - i) as f64 * row;
                items.push(text_at(
                    ts.shape(line, *px),
                    [x - out, (t + b) / 2.0],
                    Anchor::BottomCentre,
                    true,
                ));
            }
        }
    }
    if axes.title.is_some() {
        let top = axes.frame.map_or(figure.plot[1], |f| f[1]);
        let exp_line = if axes.y_exponent.is_some() {
            line_h
        } else {
            0.0
        };
        let size = axes.title_px;
        let title_line = text::ascent(size) + text::descent(size);
        let bottom = top - gap - 0.5 * line_h - exp_line;
        let n = axes.title_lines.len();
        for (k, line) in axes.title_lines.iter().enumerate() {
            items.push(text_at(
                ts.shape(line, size),
                [
                    f64::from(figure.width) / 2.0,
                    bottom - (n - 1 - k) as f64 * title_line,
                ],
                Anchor::BottomCentre,
                false,
            ));
        }
    }
}

/// The legend box: a line sample and the name per series.
fn legend(items: &mut Vec<Item>, figure: &Scene, style: &Style, rect: [f64; 4], ts: &TextStyle) {
    let font = figure.font_px;
    let line_h = text::ascent(font) + text::descent(font);
    let pad = 0.5 * font;
    let sample = super::LEGEND_SAMPLE * font;
    let [x0, y0, x1, y1] = rect;
    if x1 > x0 && y1 > y0 {
        let path = vec![
            PathOp::Move([x0, y0]),
            PathOp::Line([x1, y0]),
            PathOp::Line([x1, y1]),
            PathOp::Line([x0, y1]),
            PathOp::Close,
        ];
        items.push(Item::Fill(FillItem {
            path: path.clone(),
            color: Color::rgba(255, 255, 255, 230),
            clipped: false,
        }));
        items.push(Item::Stroke(StrokeItem {
            path,
            width: figure.overlay_width,
            color: GRID,
            cap: LineCap::Butt,
            join: LineJoin::Miter,
            dash: None,
            clipped: false,
        }));
    }
    for (i, e) in figure.legend_entries.iter().enumerate() {
        let cy = y0 + pad + line_h / 2.0 + i as f64 * (line_h + 0.3 * font);
        if let Some(kind) = e.overlay {
            overlay_sample(
                items,
                kind,
                [x0 + pad, cy],
                sample,
                line_h,
                figure.overlay_width,
            );
        } else if e.color.a > 0 {
            let (a, b) = ([x0 + pad, cy], [x0 + pad + sample, cy]);
            let paths = match e.dash.pattern() {
                Some(p) => super::marks::dash_paths(&[vec![a, b]], p, style.stroke_width),
                None => vec![vec![a, b]],
            };
            items.push(Item::Curve(CurveItem {
                paths,
                closed: false,
                width: style.stroke_width,
                color: e.color,
                clipped: false,
            }));
            if !matches!(e.marker, MarkerShape::None | MarkerShape::Auto) {
                items.push(Item::Markers(MarkerItem {
                    shape: e.marker,
                    size: style.marker_size.min(line_h),
                    fill: style.marker_color.unwrap_or(e.color),
                    outline: style.marker_outline,
                    centres: vec![[x0 + pad + sample / 2.0, cy]],
                    clipped: false,
                }));
            }
        }
        let name = fit_width(ts, &e.name, font, x1 - (x0 + 2.0 * pad + sample) - pad);
        items.push(text_at(
            ts.shape(&name, font),
            [x0 + 2.0 * pad + sample, cy],
            Anchor::MiddleLeft,
            false,
        ));
    }
}

/// The legend's sample of an overlay, `len` pixels long from `at` (its left end, on the
/// line's middle), in the overlay's own colours.
fn overlay_sample(
    items: &mut Vec<Item>,
    kind: super::LegendOverlay,
    at: [f64; 2],
    len: f64,
    line_h: f64,
    width: f64,
) {
    use super::LegendOverlay as O;
    let [x, y] = at;
    let stroke = |path: Vec<PathOp>, color: Color, width: f64, dash: Option<Vec<f64>>| {
        Item::Stroke(StrokeItem {
            path,
            width,
            color,
            cap: LineCap::Butt,
            join: LineJoin::Miter,
            dash,
            clipped: false,
        })
    };
    let h = 0.35 * line_h;
    match kind {
        O::Polygon => items.push(stroke(
            polyline_path(&[[x, y], [x + len, y]]),
            POLYGON_COLOR,
            1.0,
            Some(vec![6.0, 4.0]),
        )),
        O::Tangents => {
            let tip = [x + len, y];
            items.push(stroke(
                polyline_path(&[[x, y], tip]),
                TANGENT_COLOR,
                width,
                None,
            ));
            items.push(stroke(
                polyline_path(&[[tip[0] - h, y - 0.6 * h], tip, [tip[0] - h, y + 0.6 * h]]),
                TANGENT_COLOR,
                width,
                None,
            ));
        }
        O::CurvatureComb => {
            // Teeth from a baseline, their tips joined by the envelope.
            let base = y + h;
            let tips: Vec<[f64; 2]> = (0..6)
                .map(|k| {
                    let f = f64::from(k) / 5.0;
                    [x + f * len, base - h * (0.6 + 1.4 * f * (1.0 - f) * 2.0)]
                })
                .collect();
            for t in &tips {
                items.push(stroke(
                    polyline_path(&[[t[0], base], *t]),
                    COMB_COLOR,
                    width,
                    None,
                ));
            }
            items.push(stroke(
                polyline_path(&tips),
                COMB_ENVELOPE_COLOR,
                width,
                None,
            ));
        }
        O::Knots => {
            items.push(stroke(
                polyline_path(&[[x, y], [x + len, y]]),
                GRID,
                width,
                None,
            ));
            for f in [0.25, 0.75] {
                let cx = x + f * len;
                items.push(stroke(
                    polyline_path(&[[cx, y - h], [cx, y + h]]),
                    TANGENT_COLOR,
                    width,
                    None,
                ));
            }
        }
    }
}

/// `text` cut with an ellipsis to at most `avail` pixels.
fn fit_width(ts: &TextStyle, text: &str, size: f64, avail: f64) -> String {
    if ts.width(text, size) <= avail + 1.0 {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut n = chars.len();
    while n > 1 {
        n -= 1;
        let t: String = chars[..n].iter().collect::<String>() + "\u{2026}";
        if ts.width(&t, size) <= avail {
            return t;
        }
    }
    "\u{2026}".into()
}

/// The lines of a 3D axis box: hidden edges light, the rest in ink.
fn box_lines(items: &mut Vec<Item>, b: &Box3d) {
    for (p, q, hidden) in &b.edges {
        items.push(line_item(
            *p,
            *q,
            b.line_width,
            if *hidden { HIDDEN_EDGE } else { INK },
        ));
    }
}

/// The ticks, tick labels and axis names of a 3D axis box, above the curves and markers
/// (as matplotlib draws its axes): a point on the box's edge has its marker there, and a
/// tick at it would hide under the marker.
fn box_labels(items: &mut Vec<Item>, b: &Box3d, figure: &Scene, ts: &TextStyle) {
    for (p, q) in &b.ticks {
        items.push(line_item(*p, *q, b.line_width, INK));
    }
    let font = figure.font_px;
    for (c, t) in &b.labels {
        items.push(text_at(ts.shape_plain(t, font), *c, Anchor::Centre, false));
    }
    for (c, t) in &b.names {
        items.push(text_at(ts.shape(t, font), *c, Anchor::Centre, false));
    }
}
