//! Drawing a [`Figure`] with tiny-skia: the only module that imports it.
//!
//! Everything arrives in device pixels (f64) and is converted to f32 only here, with an
//! identity transform; drawing never panics (paths tiny-skia refuses are skipped).

mod marker;

use tiny_skia::{
    FillRule, LineCap, LineJoin, Mask, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash,
    Transform,
};

use crate::error::{Error, Result};
use crate::figure::Figure;
use crate::raster::Image;
use crate::style::{Color, MarkerShape, Style};
use marker::{MarkerPaint, marker_path};

/// Colour of the control polygon.
const POLYGON_COLOR: Color = Color::rgba(96, 96, 96, 200);

/// Draws the figure: background, control polygons (dashed), curves (round caps and
/// joins), then markers on top, in file order.
pub fn render(figure: &Figure, style: &Style) -> Result<Image> {
    let mut pixmap = Pixmap::new(figure.width, figure.height).ok_or_else(|| {
        Error::InvalidOption(format!(
            "cannot allocate a {}x{} image",
            figure.width, figure.height
        ))
    })?;
    let bg = style.background;
    pixmap.fill(tiny_skia::Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));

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
        for (k, path) in c.paths.iter().enumerate() {
            let Some(first) = path.first() else { continue };
            let mut pb = PathBuilder::new();
            pb.move_to(first[0] as f32, first[1] as f32);
            for p in &path[1..] {
                pb.line_to(p[0] as f32, p[1] as f32);
            }
            if c.closed && k == 0 {
                pb.close();
            }
            if let Some(path) = pb.finish() {
                pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), mask);
            }
        }
    }

    let outline = style.marker_outline.map(|o| {
        (
            paint(o),
            Stroke {
                width: 1.0,
                ..Stroke::default()
            },
        )
    });
    for c in &figure.curves {
        let fill = paint(style.marker_color.unwrap_or(c.color));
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
            let (x, y) = (p[0] as f32, p[1] as f32);
            match marker_path(shape, x, y, size as f32) {
                Some(MarkerPaint::Fill(path)) => {
                    pixmap.fill_path(&path, &fill, FillRule::Winding, Transform::identity(), mask);
                    if let Some((paint, stroke)) = &outline {
                        pixmap.stroke_path(&path, paint, stroke, Transform::identity(), mask);
                    }
                }
                Some(MarkerPaint::Stroke(path, width)) => {
                    let s = Stroke {
                        width,
                        line_cap: LineCap::Round,
                        ..Stroke::default()
                    };
                    pixmap.stroke_path(&path, &fill, &s, Transform::identity(), mask);
                }
                None => {}
            }
        }
    }

    let data = pixmap
        .pixels()
        .iter()
        .flat_map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect();
    Ok(Image {
        width: figure.width,
        height: figure.height,
        data,
    })
}

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.r, c.g, c.b, c.a);
    p.anti_alias = true;
    p
}
