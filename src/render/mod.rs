//! Drawing a [`Figure`] with tiny-skia: the only module that imports it.
//!
//! Everything arrives in device pixels (f64) and is converted to f32 only here, with an
//! identity transform; drawing never panics (paths tiny-skia refuses are skipped).

mod marker;
mod sprite;

use tiny_skia::{
    FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash,
    Transform,
};

use crate::error::{Error, Result};
use crate::figure::Figure;
use crate::raster::Image;
use crate::style::{Color, MarkerShape, Style};

/// Vertices per stroked chunk of a long opaque curve.
const STROKE_CHUNK: usize = 512;

/// Colour of the control polygon.
const POLYGON_COLOR: Color = Color::rgba(96, 96, 96, 200);

/// Draws the figure: background, control polygons (dashed), curves (round caps and
/// joins), then markers on top, in file order.
pub fn render(figure: &Figure, style: &Style) -> Result<Image> {
    // The background, premultiplied, written once while allocating (no clear-then-fill).
    let bg = style.background;
    let premultiplied = tiny_skia::ColorU8::from_rgba(bg.r, bg.g, bg.b, bg.a).premultiply();
    let pixel = [
        premultiplied.red(),
        premultiplied.green(),
        premultiplied.blue(),
        premultiplied.alpha(),
    ];
    let size = tiny_skia::IntSize::from_wh(figure.width, figure.height);
    let mut pixmap = size
        .and_then(|size| {
            Pixmap::from_vec(
                pixel.repeat(size.width() as usize * size.height() as usize),
                size,
            )
        })
        .ok_or_else(|| {
            Error::InvalidOption(format!(
                "cannot allocate a {}x{} image",
                figure.width, figure.height
            ))
        })?;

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

    let mut sprites = sprite::SpriteCache::default();
    for c in &figure.curves {
        let fill = style.marker_color.unwrap_or(c.color);
        for (i, p) in c.points.iter().enumerate() {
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
            if shape == MarkerShape::None {
                continue;
            }
            let key = sprite::MarkerKey {
                shape,
                size: size.to_bits(),
                fill,
                outline: style.marker_outline,
            };
            sprites.draw(&mut pixmap, key, p[0], p[1], mask);
        }
    }

    // Source-over onto an opaque background keeps every pixel opaque, and opaque
    // premultiplied pixels are already straight: no pass needed.
    let data = if bg.a == 255 {
        pixmap.take()
    } else {
        demultiply(pixmap.take())
    };
    Ok(Image {
        width: figure.width,
        height: figure.height,
        data,
    })
}

/// Premultiplied to straight alpha in place; opaque and empty pixels, the most common,
/// take no division.
fn demultiply(mut data: Vec<u8>) -> Vec<u8> {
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
    data
}

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.r, c.g, c.b, c.a);
    p.anti_alias = true;
    p
}
