//! Text: fonts, shaping, and glyph outlines in pixels.
//!
//! The embedded DejaVu Sans (Bitstream Vera licence, shipped beside it in
//! `src/render/fonts/`) is the default and the fallback for any glyph another font lacks;
//! no system font is ever looked up, so a figure is the same on every machine. A text run
//! is laid out once, here, into a [`ShapedText`] (glyph ids with positions along the
//! baseline), which every backend draws as it is.

use std::sync::{Mutex, OnceLock};

use crate::error::Result;
use crate::figure::display::PathOp;
use crate::style::Style;

static DEJAVU: &[u8] = include_bytes!("../render/fonts/DejaVuSans.ttf");

/// A font in the registry: its bytes (alive for the whole run) and its names.
#[derive(Debug)]
pub struct FontData {
    /// The font file's bytes.
    pub data: &'static [u8],
    /// Index of the face in a collection.
    pub index: u32,
    /// The PostScript name (for PDF), or a made-up one.
    pub postscript_name: String,
    /// The family name (for SVG `<text>`).
    pub family: String,
}

impl FontData {
    /// The parsed face; `None` only for data that stopped parsing (never for a registered
    /// font, which was parsed when registered).
    pub fn face(&self) -> Option<ttf_parser::Face<'static>> {
        ttf_parser::Face::parse(self.data, self.index).ok()
    }
}

/// A font of the registry, by index: 0 is the embedded DejaVu Sans.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FontId(pub u16);

/// The embedded DejaVu Sans.
pub const DEFAULT_FONT: FontId = FontId(0);

fn registry() -> &'static Mutex<Vec<&'static FontData>> {
    static REGISTRY: OnceLock<Mutex<Vec<&'static FontData>>> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        let dejavu: &'static FontData = Box::leak(Box::new(FontData {
            data: DEJAVU,
            index: 0,
            postscript_name: "DejaVuSans".into(),
            family: "DejaVu Sans".into(),
        }));
        Mutex::new(vec![dejavu])
    })
}

/// The font `id` of the registry (the default font for an unknown id).
pub fn font(id: FontId) -> &'static FontData {
    let fonts = registry().lock().unwrap_or_else(|e| e.into_inner());
    fonts
        .get(usize::from(id.0))
        .or_else(|| fonts.first())
        .copied()
        .unwrap_or_else(|| unreachable!("the registry always holds the default font"))
}

fn default_face() -> Option<ttf_parser::Face<'static>> {
    static FACE: OnceLock<Option<ttf_parser::Face<'static>>> = OnceLock::new();
    FACE.get_or_init(|| ttf_parser::Face::parse(DEJAVU, 0).ok())
        .clone()
}

/// Pixels per font unit at `size` pixels per em.
fn scale_of(face: &ttf_parser::Face<'_>, size: f64) -> f64 {
    size / f64::from(face.units_per_em())
}

/// Height above the baseline of the default font's tallest glyphs, pixels.
pub fn ascent(size: f64) -> f64 {
    default_face().map_or(size * 0.76, |f| {
        f64::from(f.ascender()) * scale_of(&f, size)
    })
}

/// Depth below the baseline of the default font, pixels (positive).
pub fn descent(size: f64) -> f64 {
    default_face().map_or(size * 0.24, |f| {
        -f64::from(f.descender()) * scale_of(&f, size)
    })
}

/// One glyph of a shaped run.
#[derive(Clone, Debug, PartialEq)]
pub struct Glyph {
    /// Its font.
    pub font: FontId,
    /// Glyph id in that font.
    pub id: u16,
    /// Pen position along the baseline from the run's origin, pixels.
    pub x: f64,
    /// Height above the baseline (superscripts up, subscripts down), pixels.
    pub rise: f64,
    /// Size, pixels per em.
    pub size: f64,
    /// Advance, pixels.
    pub advance: f64,
    /// The characters this glyph shows (for text extraction and `<text>` output).
    pub chars: String,
}

/// A piece of a run set in one size and rise (the markup's spans), for backends that
/// write text as text.
#[derive(Clone, Debug, PartialEq)]
pub struct Span {
    /// The characters.
    pub text: String,
    /// Start along the baseline, pixels.
    pub x: f64,
    /// Height above the baseline, pixels.
    pub rise: f64,
    /// Size, pixels per em.
    pub size: f64,
}

/// A laid-out run of text: glyphs along a baseline starting at 0.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapedText {
    /// The glyphs, in visual order.
    pub glyphs: Vec<Glyph>,
    /// The spans of the markup, in order.
    pub spans: Vec<Span>,
    /// Total advance, pixels.
    pub width: f64,
    /// Height of the box above the baseline, pixels.
    pub ascent: f64,
    /// Depth of the box below the baseline, pixels (positive).
    pub descent: f64,
    /// The base size, pixels per em.
    pub size: f64,
}

impl ShapedText {
    /// The plain characters of the run.
    pub fn plain(&self) -> String {
        self.spans.iter().map(|s| s.text.as_str()).collect()
    }
}

/// How text is set for one figure: its fonts (a primary one, then the embedded default
/// for what it lacks).
#[derive(Clone, Debug)]
pub struct TextStyle {
    fonts: Vec<FontId>,
}

impl TextStyle {
    /// The text style of `style`.
    pub fn from_style(_style: &Style) -> Result<TextStyle> {
        Ok(TextStyle {
            fonts: vec![DEFAULT_FONT],
        })
    }

    /// Lays out `text` (with the label markup) at `size` pixels per em.
    pub fn shape(&self, text: &str, size: f64) -> ShapedText {
        self.shape_plain(text, size)
    }

    /// Lays out `text` as it is (no markup) at `size` pixels per em.
    pub fn shape_plain(&self, text: &str, size: f64) -> ShapedText {
        let mut glyphs = Vec::new();
        let mut pen = 0.0f64;
        if let Some(f) = default_face() {
            let s = scale_of(&f, size);
            for c in text.chars() {
                let Some(g) = f.glyph_index(c).or_else(|| f.glyph_index('?')) else {
                    continue;
                };
                let advance = f.glyph_hor_advance(g).map_or(0.0, |a| f64::from(a) * s);
                glyphs.push(Glyph {
                    font: self.fonts[0],
                    id: g.0,
                    x: pen,
                    rise: 0.0,
                    size,
                    advance,
                    chars: c.to_string(),
                });
                pen += advance;
            }
        }
        ShapedText {
            glyphs,
            spans: vec![Span {
                text: text.to_string(),
                x: 0.0,
                rise: 0.0,
                size,
            }],
            width: pen,
            ascent: ascent(size),
            descent: descent(size),
            size,
        }
    }

    /// What went wrong while setting text so far (each once).
    pub fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Width of `text` (with the markup) at `size`, pixels.
    pub fn width(&self, text: &str, size: f64) -> f64 {
        self.shape(text, size).width
    }
}

/// Width of `text` at `size` pixels per em in the default font, plain (no markup).
pub fn text_width(text: &str, size: f64) -> f64 {
    TextStyle {
        fonts: vec![DEFAULT_FONT],
    }
    .shape_plain(text, size)
    .width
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

/// Appends to `ops` the outline of `glyph` of a run whose baseline starts at `origin`
/// (pixels) and reads along `angle_degrees` (0: left to right; -90: bottom to top).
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_loads_and_measures() {
        assert!(default_face().is_some());
        let w = text_width("0123456789", 10.0);
        // DejaVu Sans digits are 0.636 em wide.
        assert!((w - 63.6).abs() < 0.5, "{w}");
        assert!(ascent(10.0) > 7.0 && descent(10.0) > 1.0);
        let ts = TextStyle {
            fonts: vec![DEFAULT_FONT],
        };
        let shaped = ts.shape_plain("A", 10.0);
        let mut ops = Vec::new();
        glyph_outline(&shaped.glyphs[0], [0.0, 20.0], 0.0, &mut ops);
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
