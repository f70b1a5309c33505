//! Drawing a [`Figure`] with tiny-skia: the only module that imports it.
//!
//! Everything arrives in device pixels (f64) and is converted to f32 only here, with an
//! identity transform; drawing never panics (paths tiny-skia refuses are skipped).

mod coverage;
mod marker;
mod sprite;

use tiny_skia::{
    FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, PixmapMut, Rect, Stroke, StrokeDash,
    Transform,
};

use crate::error::{Error, Result};
use crate::figure::{Figure, FigureAxes};
use crate::raster::{Image, Pixels};
use crate::style::{Color, MarkerShape, Style};
use crate::text;
use crate::timing::Timings;

/// Vertices per stroked chunk of a long opaque curve.
const STROKE_CHUNK: usize = 512;

/// Colour of the control polygon.
const POLYGON_COLOR: Color = Color::rgba(96, 96, 96, 200);

/// Draws the figure: background, control polygons (dashed), curves (round caps and
/// joins), then markers on top, in file order.
pub fn render(figure: &Figure, style: &Style) -> Result<Image> {
    render_timed(figure, style, &mut Timings::default())
}

/// [`render`], adding the time of strokes, markers and text to `timings`.
pub fn render_timed(figure: &Figure, style: &Style, timings: &mut Timings) -> Result<Image> {
    let mut clock = std::time::Instant::now();
    // The background, premultiplied, written once while allocating (no clear-then-fill).
    let bg = style.background;
    let premultiplied = tiny_skia::ColorU8::from_rgba(bg.r, bg.g, bg.b, bg.a).premultiply();
    let pixel = [
        premultiplied.red(),
        premultiplied.green(),
        premultiplied.blue(),
        premultiplied.alpha(),
    ];
    let no_memory = || {
        Error::LimitExceeded(format!(
            "not enough memory for a {}x{} image",
            figure.width, figure.height
        ))
    };
    let bytes = 4 * figure.width as usize * figure.height as usize;
    // Taken fallibly: a big image on a small machine is an error, not an abort.
    let mut pixels = Pixels::filled(bytes, pixel).ok_or_else(no_memory)?;
    let mut pixmap =
        PixmapMut::from_bytes(&mut pixels, figure.width, figure.height).ok_or_else(no_memory)?;
    timings.canvas += Timings::lap(&mut clock);

    let mask = if figure.clipped {
        let [l, t, r, b] = figure.plot.map(|v| v as f32);
        let mut mask = Mask::new(figure.width, figure.height)
            .ok_or_else(|| Error::InvalidOption("cannot allocate the clip mask".into()))?;
        if let Some(rect) = Rect::from_ltrb(l, t, r, b) {
            mask.fill_path(
                &PathBuilder::from_rect(rect),
                FillRule::Winding,
                false,
                Transform::identity(),
            );
        }
        Some(mask)
    } else {
        None
    };
    let mask = mask.as_ref();

    if let Some(axes) = &figure.axes {
        draw_grid(&mut pixmap, axes);
    }

    if style.polygon {
        let stroke = Stroke {
            width: 1.0,
            dash: StrokeDash::new(vec![6.0, 4.0], 0.0),
            ..Stroke::default()
        };
        let paint = paint(POLYGON_COLOR);
        for c in figure.curves.iter().filter(|c| c.points.len() > 1) {
            let mut pb = PathBuilder::new();
            pb.move_to(c.points[0][0] as f32, c.points[0][1] as f32);
            for p in &c.points[1..] {
                pb.line_to(p[0] as f32, p[1] as f32);
            }
            if c.closed {
                pb.close();
            }
            if let Some(path) = pb.finish() {
                pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), mask);
            }
        }
    }

    let radius = style.stroke_width / 2.0;
    if radius <= coverage::MAX_RADIUS {
        // Our coverage rasteriser: each run of curves of one colour (the pieces of a series)
        // is one union, composited once.
        let mut canvas = coverage::MaskCanvas::new(figure.width, figure.height);
        let clip = figure.clipped.then_some(figure.plot);
        let curves = &figure.curves;
        let mut i = 0;
        while i < curves.len() {
            let color = curves[i].color;
            let mut j = i;
            while j < curves.len() && curves[j].color == color {
                for (k, path) in curves[j].paths.iter().enumerate() {
                    canvas.stroke(path, radius, curves[j].closed && k == 0);
                }
                j += 1;
            }
            canvas.composite(pixmap.data_mut(), color, clip);
            i = j;
        }
    } else {
        stroke_with_tiny_skia(&mut pixmap, figure, style, mask);
    }

    // Diagnostic overlays above the curves, below the markers.
    let overlay_stroke = Stroke {
        width: figure.overlay_width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    for c in &figure.curves {
        let paint = paint(Color { a: 200, ..c.color });
        for ov in c.overlays.iter().filter(|o| o.len() > 1) {
            let mut pb = PathBuilder::new();
            pb.move_to(ov[0][0] as f32, ov[0][1] as f32);
            for p in &ov[1..] {
                pb.line_to(p[0] as f32, p[1] as f32);
            }
            if let Some(path) = pb.finish() {
                pixmap.stroke_path(&path, &paint, &overlay_stroke, Transform::identity(), mask);
            }
        }
    }

    timings.stroke += Timings::lap(&mut clock);
    let front_to_back = marker_count(figure) >= 256
        && style.marker_size <= 56.0
        && marker_overdraw(figure, style.marker_size) >= HEAVY_OVERDRAW;
    draw_markers(&mut pixmap, figure, style, mask, front_to_back);

    timings.markers += Timings::lap(&mut clock);
    if let Some(axes) = &figure.axes {
        draw_axes(&mut pixmap, axes, figure);
    }
    for c in &figure.curves {
        for (at, label) in &c.labels {
            draw_text(
                &mut pixmap,
                label,
                *at,
                figure.font_px,
                Anchor::Centre,
                false,
            );
        }
    }
    if let Some(rect) = figure.legend {
        draw_legend(&mut pixmap, figure, style, rect);
    }

    timings.text += Timings::lap(&mut clock);
    // Source-over onto an opaque background keeps every pixel opaque, and opaque
    // premultiplied pixels are already straight: no pass needed.
    if bg.a != 255 {
        demultiply(pixmap.data_mut());
    }
    Ok(Image {
        width: figure.width,
        height: figure.height,
        data: pixels,
    })
}

/// The markers of `figure` over `pixmap`. Back to front, each sprite straight onto the
/// image; or, when `front_to_back` (heavy overdraw: markers covering the same place many
/// times), front to back into a layer that skips what it has already made opaque, then the
/// layer over the image. The two give the same picture (source-over is associative) up to
/// 8-bit rounding: a level or two for opaque markers, a few where many translucent ones
/// stack (each blend rounds once).
fn draw_markers(
    pixmap: &mut PixmapMut<'_>,
    figure: &Figure,
    style: &Style,
    mask: Option<&Mask>,
    front_to_back: bool,
) {
    let mut sprites = sprite::SpriteCache::default();
    let key_of = |c: &crate::figure::FigureCurve, i: usize| -> Option<sprite::MarkerKey> {
        let mut shape = if i == 0 {
            style.mark_start.unwrap_or(style.marker)
        } else {
            style.marker
        };
        let mut size = style.marker_size;
        if shape == MarkerShape::None && c.lone {
            // A lone point is only its marker: never let it vanish.
            shape = MarkerShape::Circle;
            size = (2.0 * style.stroke_width).max(3.0);
        }
        (shape != MarkerShape::None).then(|| sprite::MarkerKey {
            shape,
            size: size.to_bits(),
            fill: style.marker_color.unwrap_or(c.color),
            outline: style.marker_outline,
        })
    };
    let (w, h) = (figure.width as usize, figure.height as usize);
    if front_to_back {
        let mask_data = mask.map(|m| m.data());
        let mut cells = sprite::Cells::new(w, h);
        let mut layer = sprite::TileLayer::new(w, h);
        for c in figure.curves.iter().rev() {
            for (i, p) in c.points.iter().enumerate().rev() {
                if let Some(key) = key_of(c, i) {
                    sprites.draw_under(&mut layer, &mut cells, key, p[0], p[1], mask_data);
                }
            }
        }
        layer.composite_over(pixmap.data_mut());
    } else {
        for c in &figure.curves {
            for (i, p) in c.points.iter().enumerate() {
                if let Some(key) = key_of(c, i) {
                    sprites.draw(pixmap, key, p[0], p[1], mask);
                }
            }
        }
    }
}

fn marker_count(figure: &Figure) -> usize {
    figure.curves.iter().map(|c| c.points.len()).sum()
}

/// Markers per occupied cell (cells of the marker's size) above which drawing them front
/// to back pays. Measured on random walks of 3 000 to 1 000 000 points (12 px markers):
/// back to front was faster up to an overdraw of 6.4 (10 000 points: 4.2 against 5.2 ms),
/// front to back from 19 (30 000 points: 7.6 against 11.7 ms; 1 000 000: 87 against 323).
const HEAVY_OVERDRAW: f64 = 8.0;

/// How many times, on average, the markers of `figure` land on the same place: markers
/// per occupied cell of a grid whose cells are the marker's size.
fn marker_overdraw(figure: &Figure, size: f64) -> f64 {
    let cell = size.max(1.0);
    let cols = (f64::from(figure.width) / cell).ceil() as usize + 1;
    let rows = (f64::from(figure.height) / cell).ceil() as usize + 1;
    let mut seen = vec![0u64; (cols * rows).div_ceil(64)];
    let (mut count, mut occupied) = (0usize, 0usize);
    for p in figure.curves.iter().flat_map(|c| &c.points) {
        let (cx, cy) = ((p[0] / cell).floor(), (p[1] / cell).floor());
        if !(cx >= 0.0 && cy >= 0.0 && (cx as usize) < cols && (cy as usize) < rows) {
            continue;
        }
        let i = cy as usize * cols + cx as usize;
        count += 1;
        if seen[i / 64] & (1 << (i % 64)) == 0 {
            seen[i / 64] |= 1 << (i % 64);
            occupied += 1;
        }
    }
    count as f64 / occupied.max(1) as f64
}

/// Thick strokes (beyond the coverage rasteriser's half-width): tiny-skia's stroker.
fn stroke_with_tiny_skia(
    pixmap: &mut PixmapMut<'_>,
    figure: &Figure,
    style: &Style,
    mask: Option<&Mask>,
) {
    let stroke = Stroke {
        width: style.stroke_width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    for c in &figure.curves {
        let paint = paint(c.color);
        // tiny-skia sorts all edges of a path, so a path of millions of vertices costs
        // O(E log E) and much memory: opaque curves are stroked in overlapping chunks,
        // which covers the same pixels (only anti-aliased edge pixels at a seam can
        // differ by a level). Translucent curves are stroked whole, so no seam shows.
        let chunk = if c.color.a == 255 {
            STROKE_CHUNK
        } else {
            usize::MAX
        };
        for (k, path) in c.paths.iter().enumerate() {
            let whole_loop = c.closed && k == 0 && path.len() <= chunk;
            let mut start = 0;
            while start + 1 < path.len() || (start == 0 && path.len() == 1) {
                let end = start.saturating_add(chunk).min(path.len() - 1);
                let mut pb = PathBuilder::new();
                pb.move_to(path[start][0] as f32, path[start][1] as f32);
                for p in &path[start + 1..=end] {
                    pb.line_to(p[0] as f32, p[1] as f32);
                }
                if whole_loop {
                    pb.close();
                }
                if let Some(path) = pb.finish() {
                    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), mask);
                }
                if end <= start {
                    break;
                }
                start = end;
            }
        }
    }
}

/// Colour of frames, ticks and text.
const INK: Color = Color::rgb(34, 34, 34);
/// Colour of grid lines.
const GRID: Color = Color::rgb(222, 222, 222);

fn line(pixmap: &mut PixmapMut<'_>, a: [f64; 2], b: [f64; 2], width: f32, color: Color) {
    let mut pb = PathBuilder::new();
    pb.move_to(a[0] as f32, a[1] as f32);
    pb.line_to(b[0] as f32, b[1] as f32);
    if let Some(path) = pb.finish() {
        let stroke = Stroke {
            width,
            line_cap: LineCap::Butt,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(color), &stroke, Transform::identity(), None);
    }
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

fn draw_grid(pixmap: &mut PixmapMut<'_>, axes: &FigureAxes) {
    let (Some([l, t, r, b]), true) = (axes.frame, axes.grid) else {
        return;
    };
    let w = axes.line_width.round().max(1.0);
    let crisp = |v: f64| snap(v, w);
    for (x, _) in &axes.x_ticks {
        line(pixmap, [crisp(*x), t], [crisp(*x), b], w as f32, GRID);
    }
    for (y, _) in &axes.y_ticks {
        line(pixmap, [l, crisp(*y)], [r, crisp(*y)], w as f32, GRID);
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

fn draw_text(
    pixmap: &mut PixmapMut<'_>,
    s: &str,
    at: [f64; 2],
    size: f64,
    anchor: Anchor,
    vertical: bool,
) {
    let (w, asc, desc) = (
        text::text_width(s, size),
        text::ascent(size),
        text::descent(size),
    );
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
    let mut pb = PathBuilder::new();
    for op in text::text_path(s, origin, size, angle) {
        let f = |p: [f64; 2]| (p[0] as f32, p[1] as f32);
        match op {
            text::PathOp::Move(p) => {
                let (x, y) = f(p);
                pb.move_to(x, y)
            }
            text::PathOp::Line(p) => {
                let (x, y) = f(p);
                pb.line_to(x, y)
            }
            text::PathOp::Quad(c, p) => {
                let ((a, b), (x, y)) = (f(c), f(p));
                pb.quad_to(a, b, x, y)
            }
            text::PathOp::Cubic(c1, c2, p) => {
                let ((a, b), (c, d), (x, y)) = (f(c1), f(c2), f(p));
                pb.cubic_to(a, b, c, d, x, y)
            }
            text::PathOp::Close => pb.close(),
        }
    }
    if let Some(path) = pb.finish() {
        pixmap.fill_path(
            &path,
            &paint(INK),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

fn draw_axes(pixmap: &mut PixmapMut<'_>, axes: &FigureAxes, figure: &Figure) {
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
            line(pixmap, p, q, w as f32, INK);
        }
        for (x, label) in &axes.x_ticks {
            line(
                pixmap,
                [crisp(*x), cb],
                [crisp(*x), cb + axes.tick_len],
                w as f32,
                INK,
            );
            draw_text(
                pixmap,
                label,
                [*x, cb + axes.tick_len + gap],
                font,
                Anchor::TopCentre,
                false,
            );
        }
        let mut widest = 0.0f64;
        for (y, label) in &axes.y_ticks {
            line(
                pixmap,
                [cl - axes.tick_len, crisp(*y)],
                [cl, crisp(*y)],
                w as f32,
                INK,
            );
            draw_text(
                pixmap,
                label,
                [cl - axes.tick_len - gap, *y],
                font,
                Anchor::MiddleRight,
                false,
            );
            widest = widest.max(text::text_width(label, font));
        }
        if let Some(e) = &axes.x_exponent {
            draw_text(
                pixmap,
                e,
                [cr + gap, cb + axes.tick_len + gap + line_h],
                font,
                Anchor::BottomLeft,
                false,
            );
        }
        if let Some(e) = &axes.y_exponent {
            draw_text(pixmap, e, [cl, ct - gap], font, Anchor::BottomLeft, false);
        }
        if let Some(xl) = &axes.xlabel {
            let y = cb + axes.tick_len + 2.0 * gap + line_h;
            draw_text(
                pixmap,
                xl,
                [(l + r) / 2.0, y],
                font,
                Anchor::TopCentre,
                false,
            );
        }
        if let Some(yl) = &axes.ylabel {
            let x = cl - axes.tick_len - 2.0 * gap - widest;
            // Vertical, reading upwards, centred on the frame; its bottom (right side) at x.
            draw_text(
                pixmap,
                yl,
                [x, (t + b) / 2.0],
                font,
                Anchor::BottomCentre,
                true,
            );
        }
    }
    if let Some(title) = &axes.title {
        let top = axes.frame.map_or(figure.plot[1], |f| f[1]);
        let exp_line = if axes.y_exponent.is_some() {
            line_h
        } else {
            0.0
        };
        draw_text(
            pixmap,
            title,
            [
                figure.width as f64 / 2.0,
                top - gap - 0.5 * line_h - exp_line,
            ],
            1.2 * font,
            Anchor::BottomCentre,
            false,
        );
    }
}

/// The legend box: a line sample and the name per curve.
fn draw_legend(pixmap: &mut PixmapMut<'_>, figure: &Figure, style: &Style, rect: [f64; 4]) {
    let font = figure.font_px;
    let line_h = text::ascent(font) + text::descent(font);
    let pad = 0.5 * font;
    let sample = 2.0 * font;
    let (x0, y0, w, h) = (rect[0], rect[1], rect[2] - rect[0], rect[3] - rect[1]);
    if let Some(rect) = Rect::from_xywh(x0 as f32, y0 as f32, w as f32, h as f32) {
        let path = PathBuilder::from_rect(rect);
        pixmap.fill_path(
            &path,
            &paint(Color::rgba(255, 255, 255, 230)),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        let stroke = Stroke {
            width: figure.overlay_width as f32,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(GRID), &stroke, Transform::identity(), None);
    }
    for (i, (name, color)) in figure.legend_entries.iter().enumerate() {
        let cy = y0 + pad + line_h / 2.0 + i as f64 * (line_h + 0.3 * font);
        line(
            pixmap,
            [x0 + pad, cy],
            [x0 + pad + sample, cy],
            style.stroke_width as f32,
            *color,
        );
        draw_text(
            pixmap,
            name,
            [x0 + 2.0 * pad + sample, cy],
            font,
            Anchor::MiddleLeft,
            false,
        );
    }
}

/// Premultiplied to straight alpha in place; opaque and empty pixels, the most common,
/// take no division.
fn demultiply(data: &mut [u8]) {
    for px in data.chunks_exact_mut(4) {
        let a = u32::from(px[3]);
        match a {
            255 => {}
            0 => px[..3].fill(0),
            _ => {
                for c in &mut px[..3] {
                    *c = ((u32::from(*c) * 255 + a / 2) / a).min(255) as u8;
                }
            }
        }
    }
}

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.r, c.g, c.b, c.a);
    p.anti_alias = true;
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::style::Color;
    use crate::{FitOptions, ReadOptions, build_figure, fit_point_file, parse_points};

    /// A dense cloud: 3 000 points on a small spiral, so that markers land on one another.
    fn dense_figure(style: &Style) -> Figure {
        let mut csv = String::from("x,y\n");
        for i in 0..3000 {
            let t = i as f64 * 0.05;
            csv.push_str(&format!(
                "{},{}\n",
                t.cos() * (1.0 + 0.01 * t),
                t.sin() * (1.0 + 0.01 * t)
            ));
        }
        let points = parse_points(csv.as_bytes(), "dense.csv", &ReadOptions::default()).unwrap();
        let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
        build_figure(&fitted, style).unwrap()
    }

    fn markers_only(figure: &Figure, style: &Style, front_to_back: bool) -> Vec<u8> {
        let mut bytes = vec![255u8; 4 * figure.width as usize * figure.height as usize];
        let mut pixmap = PixmapMut::from_bytes(&mut bytes, figure.width, figure.height).unwrap();
        draw_markers(&mut pixmap, figure, style, None, front_to_back);
        bytes
    }

    #[test]
    fn both_marker_orders_paint_the_same_picture() {
        for fill in [
            None,
            Some(Color {
                r: 200,
                g: 30,
                b: 60,
                a: 128,
            }),
        ] {
            let style = Style {
                width: 300,
                height: 240,
                marker_color: fill,
                ..Style::default()
            };
            let figure = dense_figure(&style);
            assert!(marker_overdraw(&figure, style.marker_size) >= HEAVY_OVERDRAW);
            let back = markers_only(&figure, &style, false);
            let front = markers_only(&figure, &style, true);
            let worst = back
                .iter()
                .zip(&front)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap();
            // Opaque markers round only at their edges; translucent ones stacked many deep
            // round once per layer, in a different order.
            let bound = if fill.is_some() { 6 } else { 2 };
            assert!(
                worst <= bound,
                "{fill:?}: the orders differ by {worst} levels"
            );
            assert!(back.iter().any(|&v| v != 255), "markers were drawn");
        }
    }
}
