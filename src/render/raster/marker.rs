//! Marker shapes as tiny-skia paths.

use tiny_skia::{Path, PathBuilder, Rect};

use crate::paint::MarkerShape;

/// How a marker is painted.
pub(super) enum MarkerPaint {
    /// Filled (and optionally outlined).
    Fill(Path),
    /// Stroked lines of the given width.
    Stroke(Path, f32),
}

/// The marker of `shape` with full width `size` pixels centred on `(x, y)`; `None` for
/// [`MarkerShape::None`] or a degenerate size.
pub(super) fn marker_path(shape: MarkerShape, x: f32, y: f32, size: f32) -> Option<MarkerPaint> {
    let r = size / 2.0;
    let polygon = |pts: &[(f32, f32)]| {
        let mut pb = PathBuilder::new();
        pb.move_to(x + pts[0].0, y + pts[0].1);
        for p in &pts[1..] {
            pb.line_to(x + p.0, y + p.1);
        }
        pb.close();
        pb.finish()
    };
    match shape {
        MarkerShape::None | MarkerShape::Auto => None,
        MarkerShape::Circle => PathBuilder::from_circle(x, y, r).map(MarkerPaint::Fill),
        MarkerShape::Square => {
            let s = r * 0.886; // same area as the circle
            Rect::from_ltrb(x - s, y - s, x + s, y + s)
                .map(PathBuilder::from_rect)
                .map(MarkerPaint::Fill)
        }
        MarkerShape::Diamond => {
            polygon(&[(0.0, -r), (r, 0.0), (0.0, r), (-r, 0.0)]).map(MarkerPaint::Fill)
        }
        MarkerShape::Triangle => {
            // An equilateral triangle with its centroid on the point.
            let h = r * 1.5;
            let half = h / 3f32.sqrt();
            polygon(&[(0.0, -h * 2.0 / 3.0), (half, h / 3.0), (-half, h / 3.0)])
                .map(MarkerPaint::Fill)
        }
        MarkerShape::Cross | MarkerShape::Plus => {
            let mut pb = PathBuilder::new();
            let d = if shape == MarkerShape::Cross {
                r * std::f32::consts::FRAC_1_SQRT_2
            } else {
                r
            };
            if shape == MarkerShape::Cross {
                pb.move_to(x - d, y - d);
                pb.line_to(x + d, y + d);
                pb.move_to(x - d, y + d);
                pb.line_to(x + d, y - d);
            } else {
                pb.move_to(x - d, y);
                pb.line_to(x + d, y);
                pb.move_to(x, y - d);
                pb.line_to(x, y + d);
            }
            pb.finish()
                .map(|p| MarkerPaint::Stroke(p, (size / 5.0).max(1.5)))
        }
    }
}
