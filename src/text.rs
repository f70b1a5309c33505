//! Text with the embedded DejaVu Sans font (Bitstream Vera licence, shipped beside it in
//! `src/render/fonts/`): metrics for layout and glyph outlines as path operations in
//! pixels. No system font is ever looked up, so a figure is the same on every machine.

use std::sync::OnceLock;

static FONT_DATA: &[u8] = include_bytes!("render/fonts/DejaVuSans.ttf");

fn face() -> Option<&'static ttf_parser::Face<'static>> {
    static FACE: OnceLock<Option<ttf_parser::Face<'static>>> = OnceLock::new();
    FACE.get_or_init(|| ttf_parser::Face::parse(FONT_DATA, 0).ok())
        .as_ref()
}

/// One path operation in pixels (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathOp {
    /// Start a contour.
    Move([f64; 2]),
    /// Straight line.
    Line([f64; 2]),
    /// Quadratic Bezier (control, end).
    Quad([f64; 2], [f64; 2]),
    /// Cubic Bezier (control, control, end).
    Cubic([f64; 2], [f64; 2], [f64; 2]),
    /// Close the contour.
    Close,
}

/// Pixels per font unit at `size` pixels per em.
fn scale(size: f64) -> f64 {
    face().map_or(0.0, |f| size / f64::from(f.units_per_em()))
}

/// Height above the baseline of the font's tallest glyphs, pixels.
pub fn ascent(size: f64) -> f64 {
    face().map_or(size * 0.76, |f| f64::from(f.ascender()) * scale(size))
}

/// Depth below the baseline, pixels (positive).
pub fn descent(size: f64) -> f64 {
    face().map_or(size * 0.24, |f| -f64::from(f.descender()) * scale(size))
}

/// Width of `text` at `size` pixels per em (advances; no kerning).
pub fn text_width(text: &str, size: f64) -> f64 {
    let Some(f) = face() else { return 0.0 };
    let s = scale(size);
    text.chars()
        .map(|c| {
            f.glyph_index(c)
                .or_else(|| f.glyph_index('?'))
                .and_then(|g| f.glyph_hor_advance(g))
                .map_or(0.0, |a| f64::from(a) * s)
        })
        .sum()
}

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

/// The outlines of `text` with its baseline starting at `origin` (pixels), reading along
/// the direction `angle` (0: left to right; -90 degrees: bottom to top, for y labels).
pub fn text_path(text: &str, origin: [f64; 2], size: f64, angle_degrees: f64) -> Vec<PathOp> {
    let mut ops = Vec::new();
    let Some(f) = face() else { return ops };
    let s = scale(size);
    let (sin, cos) = angle_degrees.to_radians().sin_cos();
    let mut pen = 0.0f64;
    for c in text.chars() {
        let Some(g) = f.glyph_index(c).or_else(|| f.glyph_index('?')) else {
            continue;
        };
        let start = pen;
        let map = move |x: f32, y: f32| {
            // Font units: y up. Local: along the baseline u, up v; then rotate into pixels.
            let (u, v) = (start + f64::from(x) * s, f64::from(y) * s);
            [origin[0] + u * cos + v * sin, origin[1] + u * sin - v * cos]
        };
        let mut b = Builder {
            ops: &mut ops,
            map: &map,
        };
        let _ = f.outline_glyph(g, &mut b);
        pen += f.glyph_hor_advance(g).map_or(0.0, |a| f64::from(a) * s);
    }
    ops
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_loads_and_measures() {
        assert!(face().is_some());
        let w = text_width("0123456789", 10.0);
        // DejaVu Sans digits are 0.636 em wide.
        assert!((w - 63.6).abs() < 0.5, "{w}");
        assert!(ascent(10.0) > 7.0 && descent(10.0) > 1.0);
        let ops = text_path("A", [0.0, 20.0], 10.0, 0.0);
        assert!(matches!(ops[0], PathOp::Move(_)));
        // Glyph A sits on the baseline and rises above it (y down).
        let ys: Vec<f64> = ops
            .iter()
            .filter_map(|o| {
                if let PathOp::Line(p) = o {
                    Some(p[1])
                } else {
                    None
                }
            })
            .collect();
        assert!(ys.iter().all(|&y| y <= 20.0 + 1e-9) && ys.iter().any(|&y| y < 14.0));
    }
}
