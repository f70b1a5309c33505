//! Glyph outlines as path operations: placed in pixels, or in font units for backends that
//! define each glyph once.

use crate::text::{FontId, Glyph, PathOp, font, scale_of};

struct Builder<'a> {
    ops: &'a mut Vec<PathOp>,
    map: &'a dyn Fn(f32, f32) -> [f64; 2],
}

impl ttf_parser::OutlineBuilder for Builder<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        self.ops.push(PathOp::Move((self.map)(x, y)));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.ops.push(PathOp::Line((self.map)(x, y)));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.ops
            .push(PathOp::Quad((self.map)(x1, y1), (self.map)(x, y)));
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.ops.push(PathOp::Cubic(
            (self.map)(x1, y1),
            (self.map)(x2, y2),
            (self.map)(x, y),
        ));
    }
    fn close(&mut self) {
        self.ops.push(PathOp::Close);
    }
}

/// Appends to `ops` the outline of `glyph` of a run whose baseline starts at `origin`
/// (pixels) and reads along `angle_degrees` (0: left to right; -90: bottom to top).
///
/// ```
/// use splinefig::text::{TextStyle, glyph_outline};
/// let run = TextStyle::dejavu().shape("O", 20.0);
/// let mut ops = Vec::new();
/// glyph_outline(&run.glyphs[0], [10.0, 30.0], 0.0, &mut ops);
/// assert!(ops.len() > 4); // two closed contours of curves
/// ```
pub fn glyph_outline(glyph: &Glyph, origin: [f64; 2], angle_degrees: f64, ops: &mut Vec<PathOp>) {
    let Some(f) = font(glyph.font).face() else {
        return;
    };
    let s = scale_of(&f, glyph.size);
    let (sin, cos) = angle_degrees.to_radians().sin_cos();
    let (start, rise) = (glyph.x, glyph.rise);
    let map = move |x: f32, y: f32| {
        // Font units: y up. Local: along the baseline u, up v; then rotate into pixels.
        let (u, v) = (start + f64::from(x) * s, rise + f64::from(y) * s);
        [origin[0] + u * cos + v * sin, origin[1] + u * sin - v * cos]
    };
    let mut b = Builder { ops, map: &map };
    let _ = f.outline_glyph(ttf_parser::GlyphId(glyph.id), &mut b);
}

/// The outline of glyph `id` of `font` in font units (y up), for backends that define
/// each glyph once and place it many times.
///
/// ```
/// use splinefig::text::{DEFAULT_FONT, TextStyle, glyph_outline_units};
/// let g = TextStyle::dejavu().shape("O", 20.0).glyphs[0].id;
/// let (ops, units_per_em) = glyph_outline_units(DEFAULT_FONT, g);
/// assert_eq!(units_per_em, 2048.0);
/// assert!(!ops.is_empty());
/// ```
pub fn glyph_outline_units(font_id: FontId, id: u16) -> (Vec<PathOp>, f64) {
    let mut ops = Vec::new();
    let Some(f) = font(font_id).face() else {
        return (ops, 1000.0);
    };
    let map = |x: f32, y: f32| [f64::from(x), f64::from(y)];
    let mut b = Builder {
        ops: &mut ops,
        map: &map,
    };
    let _ = f.outline_glyph(ttf_parser::GlyphId(id), &mut b);
    (ops, f64::from(f.units_per_em()))
}
