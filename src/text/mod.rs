//! Text: fonts, shaping, and glyph outlines in pixels.
//!
//! The embedded DejaVu Sans (Bitstream Vera licence, shipped beside it in
//! `src/text/fonts/`) is the default and the fallback for any glyph another font lacks;
//! no system font is ever looked up, so a figure is the same on every machine. A text run
//! is laid out once, here, into a [`ShapedText`] (glyph ids with positions along the
//! baseline), which every backend draws as it is. Runs are shaped with rustybuzz
//! (kerning and the font's standard ligatures); labels accept a small math markup
//! ([`markup`]).

pub mod markup;
mod minus;
pub use minus::minus_signs;
use minus::script_minus;

use std::sync::{Mutex, OnceLock};

use crate::error::{Error, Result};
use crate::outline::PathOp;
use crate::style::Style;

mod outline;
pub use outline::*;

pub(crate) static DEJAVU: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
/// DejaVu Sans Oblique, the same version, for the Latin letters of `$...$`.
pub(crate) static DEJAVU_OBLIQUE: &[u8] = include_bytes!("fonts/DejaVuSans-Oblique.ttf");
/// DejaVu Sans Bold, the same version, for `\mathbf{...}`.
pub(crate) static DEJAVU_BOLD: &[u8] = include_bytes!("fonts/DejaVuSans-Bold.ttf");

/// A font in the registry: its bytes (alive for the whole run) and its names.
///
/// ```
/// use splinefig::text::{DEFAULT_FONT, font};
/// let f = font(DEFAULT_FONT);
/// assert_eq!(f.family, "DejaVu Sans");
/// assert!(f.face().is_some());
/// ```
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

/// A font of the registry, by index: 0 is the embedded DejaVu Sans, 1 its oblique, 2 its
/// bold, then the fonts of `--font` in the order they were loaded.
///
/// ```
/// use splinefig::text::{FontId, MATH_ITALIC_FONT, font};
/// assert_eq!(MATH_ITALIC_FONT, FontId(1));
/// assert_eq!(font(MATH_ITALIC_FONT).postscript_name, "DejaVuSans-Oblique");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FontId(pub u16);

/// The embedded DejaVu Sans.
pub const DEFAULT_FONT: FontId = FontId(0);

/// The embedded DejaVu Sans Oblique: the italic letters of math (`$x$`).
pub const MATH_ITALIC_FONT: FontId = FontId(1);

/// The embedded DejaVu Sans Bold: what `\mathbf{...}` holds.
pub const BOLD_FONT: FontId = FontId(2);

fn registry() -> &'static Mutex<Vec<&'static FontData>> {
    static REGISTRY: OnceLock<Mutex<Vec<&'static FontData>>> = OnceLock::new();
    REGISTRY.get_or_init(|| {
        let dejavu: &'static FontData = Box::leak(Box::new(FontData {
            data: DEJAVU,
            index: 0,
            postscript_name: "DejaVuSans".into(),
            family: "DejaVu Sans".into(),
        }));
        let oblique: &'static FontData = Box::leak(Box::new(FontData {
            data: DEJAVU_OBLIQUE,
            index: 0,
            postscript_name: "DejaVuSans-Oblique".into(),
            family: "DejaVu Sans".into(),
        }));
        let bold: &'static FontData = Box::leak(Box::new(FontData {
            data: DEJAVU_BOLD,
            index: 0,
            postscript_name: "DejaVuSans-Bold".into(),
            family: "DejaVu Sans".into(),
        }));
        Mutex::new(vec![dejavu, oblique, bold])
    })
}

/// The font `id` of the registry (the default font for an unknown id).
///
/// ```
/// use splinefig::text::{FontId, font};
/// // An id no font was loaded for falls back to the default font.
/// assert_eq!(font(FontId(999)).postscript_name, "DejaVuSans");
/// ```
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
///
/// ```
/// use splinefig::text::{ascent, descent};
/// let (a, d) = (ascent(100.0), descent(100.0));
/// assert!(a > 70.0 && a < 100.0 && d > 20.0 && d < 30.0);
/// ```
pub fn ascent(size: f64) -> f64 {
    default_face().map_or(size * 0.76, |f| {
        f64::from(f.ascender()) * scale_of(&f, size)
    })
}

/// Depth below the baseline of the default font, pixels (positive).
///
/// ```
/// use splinefig::text::descent;
/// assert!((descent(20.0) - 2.0 * descent(10.0)).abs() < 1e-12); // proportional to the size
/// ```
pub fn descent(size: f64) -> f64 {
    default_face().map_or(size * 0.24, |f| {
        -f64::from(f.descender()) * scale_of(&f, size)
    })
}

/// One glyph of a shaped run.
///
/// ```
/// use splinefig::text::TextStyle;
/// let run = TextStyle::dejavu().shape("AV", 20.0);
/// assert_eq!(run.glyphs.len(), 2);
/// assert_eq!(run.glyphs[1].chars, "V");
/// assert!(run.glyphs[1].x > 0.0 && run.glyphs[1].advance > 0.0);
/// ```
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
///
/// ```
/// use splinefig::text::TextStyle;
/// let run = TextStyle::dejavu().shape("x^{2}", 20.0);
/// let raised: Vec<_> = run.spans.iter().filter(|s| s.rise > 0.0).collect();
/// assert_eq!(raised.len(), 1);
/// assert!(raised[0].size < 20.0);
/// ```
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
///
/// ```
/// use splinefig::text::TextStyle;
/// let run = TextStyle::dejavu().shape("\\alpha_{1}", 20.0);
/// assert_eq!(run.plain(), "α1");
/// assert!(run.width > 0.0 && run.ascent > 0.0);
/// ```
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

/// Size of superscripts and subscripts, relative to the text's.
const SCRIPT_SCALE: f64 = 0.7;
/// Rise of a superscript's baseline, ems of the text.
const SUPER_RISE: f64 = 0.36;
/// Drop of a subscript's baseline, ems of the text.
const SUB_DROP: f64 = 0.14;

thread_local! {
    /// Parsed shaping faces, per font (the data lives for the whole run).
    static SHAPERS: std::cell::RefCell<Vec<Option<rustybuzz::Face<'static>>>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs `f` with the shaping face of `font` (`None` when it does not parse).
fn with_shaper<R>(font: FontId, f: impl FnOnce(Option<&rustybuzz::Face<'static>>) -> R) -> R {
    SHAPERS.with(|cell| {
        let mut faces = cell.borrow_mut();
        let i = usize::from(font.0);
        if faces.len() <= i {
            faces.resize_with(i + 1, || None);
        }
        if faces[i].is_none() {
            let data = self::font(font);
            faces[i] = rustybuzz::Face::from_slice(data.data, data.index);
        }
        f(faces[i].as_ref())
    })
}

/// How text is set for one figure: its fonts (the one asked for, then the embedded
/// default for what it lacks), and the characters no font had (each warned about once).
///
/// ```
/// use splinefig::{Style, text::TextStyle};
/// let ts = TextStyle::from_style(&Style::default())?;
/// assert_eq!(ts.width("10", 12.0), 2.0 * ts.width("1", 12.0)); // tabular digits
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct TextStyle {
    fonts: Vec<FontId>,
    missing: std::cell::RefCell<std::collections::BTreeSet<char>>,
    /// The `\names` of the markup met that it does not know, in order.
    unknown: std::cell::RefCell<Vec<String>>,
    /// Keep the ASCII hyphen-minus before digits in scripts (`--ascii-minus`).
    ascii_minus: bool,
}

impl TextStyle {
    /// Text in the embedded DejaVu Sans alone.
    pub fn dejavu() -> TextStyle {
        TextStyle {
            fonts: vec![DEFAULT_FONT],
            missing: Default::default(),
            unknown: Default::default(),
            ascii_minus: false,
        }
    }

    /// The text style of `style`: its `font` (loaded once per run) before DejaVu Sans.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidOption`] for a font file that cannot be read or is not a TrueType or
    /// OpenType font.
    pub fn from_style(style: &Style) -> Result<TextStyle> {
        let mut ts = TextStyle::dejavu();
        ts.ascii_minus = style.ascii_minus;
        if let Some(path) = &style.font {
            ts.fonts.insert(0, load_font(path)?);
        }
        Ok(ts)
    }

    /// Lays out `text` with the label markup (`^{...}`, `_{...}`, `\alpha`, `$...$`: the
    /// README lists it) at `size` pixels per em. A
    /// hyphen before a digit in a raised or lowered group is the minus sign U+2212, as in
    /// tick labels (`m s^{-2}`), unless the style keeps ASCII (`--ascii-minus`). The Latin
    /// letters of `$...$` are set in DejaVu Sans Oblique, whatever `--font` is.
    pub fn shape(&self, text: &str, size: f64) -> ShapedText {
        if text.contains('\\') {
            let mut unknown = self.unknown.borrow_mut();
            for name in markup::unknown_commands(text) {
                if !unknown.contains(&name) {
                    unknown.push(name);
                }
            }
        }
        let mut pieces = markup::parse_pieces(text);
        if !self.ascii_minus {
            for p in &mut pieces {
                if p.level != markup::Level::Base && p.text.contains('-') {
                    p.text = script_minus(&p.text);
                }
            }
        }
        self.shape_pieces(&pieces, size)
    }

    /// Lays out `text` as it is (no markup) at `size` pixels per em.
    pub fn shape_plain(&self, text: &str, size: f64) -> ShapedText {
        self.shape_pieces(
            &[markup::Piece {
                text: text.to_string(),
                level: markup::Level::Base,
                italic: false,
                bold: false,
            }],
            size,
        )
    }

    /// Lays out `text` as it is (no markup) in bold at `size` pixels per em: DejaVu Sans
    /// Bold for the characters it has, the other fonts for the rest.
    pub fn shape_bold(&self, text: &str, size: f64) -> ShapedText {
        self.shape_pieces(
            &[markup::Piece {
                text: text.to_string(),
                level: markup::Level::Base,
                italic: false,
                bold: true,
            }],
            size,
        )
    }

    fn shape_pieces(&self, pieces: &[markup::Piece], size: f64) -> ShapedText {
        let mut out = ShapedText {
            glyphs: Vec::new(),
            spans: Vec::new(),
            width: 0.0,
            ascent: ascent(size),
            descent: descent(size),
            size,
        };
        let mut pen = 0.0f64;
        for piece in pieces {
            let (sz, rise) = match piece.level {
                markup::Level::Base => (size, 0.0),
                markup::Level::Super => (SCRIPT_SCALE * size, SUPER_RISE * size),
                markup::Level::Sub => (SCRIPT_SCALE * size, -SUB_DROP * size),
            };
            // One span per level: italic and upright neighbours of one level share it.
            match out.spans.last_mut() {
                Some(last) if last.rise.to_bits() == rise.to_bits() && last.size == sz => {
                    last.text.push_str(&piece.text);
                }
                _ => out.spans.push(Span {
                    text: piece.text.clone(),
                    x: pen,
                    rise,
                    size: sz,
                }),
            }
            for (run, font) in self.font_runs(&piece.text, piece.italic, piece.bold) {
                pen = shape_run(run, font, sz, rise, pen, &mut out.glyphs);
            }
            out.ascent = out.ascent.max(rise + ascent(sz));
            out.descent = out.descent.max(descent(sz) - rise);
        }
        out.width = pen;
        out
    }

    /// `text` cut into runs of one font: each character in the first font that has it (the
    /// one asked for, then DejaVu Sans); one that none has stays in the first font, which
    /// draws its .notdef box, and is remembered for a warning.
    fn font_runs<'t>(&self, text: &'t str, italic: bool, bold: bool) -> Vec<(&'t str, FontId)> {
        let mut runs: Vec<(&'t str, FontId)> = Vec::new();
        let mut start = 0;
        let mut current: Option<FontId> = None;
        for (i, c) in text.char_indices() {
            let font = if italic && has_glyph(MATH_ITALIC_FONT, c) {
                MATH_ITALIC_FONT
            } else if bold && has_glyph(BOLD_FONT, c) {
                BOLD_FONT
            } else {
                self.font_for(c)
            };
            if current.is_some_and(|f| f != font) {
                runs.push((&text[start..i], current.unwrap_or(DEFAULT_FONT)));
                start = i;
            }
            current = Some(font);
        }
        if let Some(f) = current {
            runs.push((&text[start..], f));
        }
        runs
    }

    fn font_for(&self, c: char) -> FontId {
        if c.is_whitespace() || c.is_control() {
            // Spaces come from the text's own font; controls draw nothing.
            return self.fonts[0];
        }
        for &f in &self.fonts {
            if has_glyph(f, c) {
                return f;
            }
        }
        self.missing.borrow_mut().insert(c);
        self.fonts[0]
    }

    /// What went wrong while setting text so far: each character no font has, and each
    /// markup command it does not know (drawn as written), once.
    pub fn warnings(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .unknown
            .borrow()
            .iter()
            .map(|name| {
                format!(
                    "label markup: \\{name} is not a command splinefig knows, so it is drawn as written (docs/styles.md lists the markup)"
                )
            })
            .collect();
        out.extend(self.missing.borrow().iter().map(|c| {
            format!(
                "no font has a glyph for {c:?} (U+{:04X}): it is drawn as the font's missing-glyph box",
                u32::from(*c)
            )
        }));
        out
    }

    /// Width of `text` (with the markup) at `size`, pixels.
    pub fn width(&self, text: &str, size: f64) -> f64 {
        self.shape(text, size).width
    }

    /// Width of `text` as it is (no markup) at `size`, pixels.
    pub fn width_plain(&self, text: &str, size: f64) -> f64 {
        self.shape_plain(text, size).width
    }
}

/// Shapes `run` in `font` (kerning and the font's default features) at `size` pixels per
/// em, its baseline `rise` above the line, starting at `pen`; appends the glyphs and
/// returns the pen after them.
fn shape_run(run: &str, font: FontId, size: f64, rise: f64, pen: f64, out: &mut Vec<Glyph>) -> f64 {
    // Controls (a stray tab or newline) are not drawn.
    let clean: String = run.chars().filter(|c| !c.is_control()).collect();
    if clean.is_empty() {
        return pen;
    }
    with_shaper(font, |face| {
        let Some(face) = face else { return pen };
        let s = size / f64::from(face.units_per_em());
        let mut buffer = rustybuzz::UnicodeBuffer::new();
        buffer.push_str(&clean);
        buffer.guess_segment_properties();
        let shaped = rustybuzz::shape(face, &[], buffer);
        let infos = shaped.glyph_infos();
        let positions = shaped.glyph_positions();
        let mut pen = pen;
        for (k, (info, pos)) in infos.iter().zip(positions).enumerate() {
            let start = info.cluster as usize;
            // The characters of this glyph's cluster, given to its first glyph.
            let first_of_cluster = k == 0 || infos[k - 1].cluster != info.cluster;
            let end = infos[k + 1..]
                .iter()
                .map(|i| i.cluster as usize)
                .find(|&c| c != start)
                .filter(|&c| c > start)
                .unwrap_or(clean.len());
            let chars = if first_of_cluster && start <= end && end <= clean.len() {
                clean.get(start..end).unwrap_or("").to_string()
            } else {
                String::new()
            };
            let advance = f64::from(pos.x_advance) * s;
            out.push(Glyph {
                font,
                id: info.glyph_id as u16,
                x: pen + f64::from(pos.x_offset) * s,
                rise: rise + f64::from(pos.y_offset) * s,
                size,
                advance,
                chars,
            });
            pen += advance;
        }
        pen
    })
}

/// True when `font` has a glyph for `c`.
fn has_glyph(font_id: FontId, c: char) -> bool {
    font(font_id)
        .face()
        .is_some_and(|face| face.glyph_index(c).is_some())
}

/// Width of `text` at `size` pixels per em in the default font, plain (no markup).
#[cfg(test)]
pub fn text_width(text: &str, size: f64) -> f64 {
    TextStyle::dejavu().shape_plain(text, size).width
}

/// Loads and checks the font file at `path` (see [`validate_font`]); it is kept for the run.
pub(crate) fn check_font(path: &std::path::Path) -> Result<()> {
    load_font(path).map(|_| ())
}

/// Registers the font file at `path` (once per path and run) and returns its id.
fn load_font(path: &std::path::Path) -> Result<FontId> {
    let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    static LOADED: OnceLock<Mutex<Vec<(std::path::PathBuf, FontId)>>> = OnceLock::new();
    let loaded = LOADED.get_or_init(|| Mutex::new(Vec::new()));
    let mut loaded = loaded.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, id)) = loaded.iter().find(|(p, _)| *p == key) {
        return Ok(*id);
    }
    let bad = |why: String| Error::InvalidOption(format!("--font {}: {why}", path.display()));
    let meta = std::fs::metadata(path).map_err(|e| bad(format!("cannot read it: {e}")))?;
    if !meta.is_file() {
        return Err(bad(
            "is not a regular file (a device, pipe or folder): give a .ttf or .otf file".into(),
        ));
    }
    if meta.len() > MAX_FONT_BYTES {
        return Err(bad(format!(
            "{} bytes is more than the {MAX_FONT_BYTES} a font file may have",
            meta.len()
        )));
    }
    let data = std::fs::read(path).map_err(|e| bad(format!("cannot read it: {e}")))?;
    let (family, postscript) = {
        let face = ttf_parser::Face::parse(&data, 0)
            .map_err(|e| bad(format!("not a TrueType or OpenType font ({e})")))?;
        let name = |id: u16| {
            face.names()
                .into_iter()
                .filter(|n| n.name_id == id && n.is_unicode())
                .find_map(|n| n.to_string())
        };
        let family = name(ttf_parser::name_id::FAMILY).unwrap_or_else(|| "sans-serif".into());
        // A PDF name: printable ASCII without delimiters.
        let postscript: String = name(ttf_parser::name_id::POST_SCRIPT_NAME)
            .unwrap_or_else(|| family.clone())
            .chars()
            .filter(|c| c.is_ascii_alphanumeric() || *c == '-')
            .collect();
        (family, postscript)
    };
    validate_font(&data).map_err(bad)?;
    let postscript = if postscript.is_empty() {
        "Font".to_string()
    } else {
        postscript
    };
    let data: &'static [u8] = Box::leak(data.into_boxed_slice());
    let font: &'static FontData = Box::leak(Box::new(FontData {
        data,
        index: 0,
        postscript_name: postscript,
        family,
    }));
    let mut fonts = registry().lock().unwrap_or_else(|e| e.into_inner());
    let id = FontId(u16::try_from(fonts.len()).map_err(|_| bad("too many fonts".into()))?);
    fonts.push(font);
    loaded.push((key, id));
    Ok(id)
}

/// Checks once, when a font is loaded, that every backend can use it: the tables text
/// needs are present and parse (cmap, hhea/hmtx, glyph outlines), the digit `0` (or, in a
/// font without digits, its first mapped character) has a glyph with an outline, the shaper
/// accepts the font, and a PDF subset of it can be made. A
/// truncated or damaged file fails here with the reason, instead of a figure without text.
fn validate_font(data: &[u8]) -> std::result::Result<(), String> {
    let face = ttf_parser::Face::parse(data, 0)
        .map_err(|e| format!("not a TrueType or OpenType font ({e})"))?;
    // A table that runs past the end of the file: the file was cut short.
    if let Some(t) = face
        .raw_face()
        .table_records
        .into_iter()
        .find(|t| u64::from(t.offset) + u64::from(t.length) > data.len() as u64)
    {
        return Err(format!(
            "the font is truncated: its {} table ends at byte {} of a {}-byte file",
            String::from_utf8_lossy(&t.tag.to_bytes()),
            u64::from(t.offset) + u64::from(t.length),
            data.len()
        ));
    }
    let tables = face.tables();
    let mut missing = Vec::new();
    if tables.cmap.is_none() {
        missing.push("cmap");
    }
    if tables.hmtx.is_none() {
        missing.push("hmtx");
    }
    if tables.glyf.is_none() && tables.cff.is_none() && tables.cff2.is_none() {
        missing.push("glyf or CFF");
    }
    if !missing.is_empty() {
        return Err(format!(
            "the font is damaged or truncated: its {} table{} cannot be read",
            missing.join(", "),
            if missing.len() == 1 { "" } else { "s" }
        ));
    }
    // A glyph to try: the digit 0, else (a font for one script, the rest drawn by the
    // DejaVu fallback) the first character the font maps.
    let mut first_mapped = None;
    if let Some(cmap) = face.tables().cmap {
        for sub in cmap.subtables {
            sub.codepoints(|c| {
                if first_mapped.is_none()
                    && let Some(ch) = char::from_u32(c)
                    && !ch.is_whitespace()
                    && !ch.is_control()
                {
                    first_mapped = face.glyph_index(ch);
                }
            });
            if first_mapped.is_some() {
                break;
            }
        }
    }
    let zero = face
        .glyph_index('0')
        .or(first_mapped)
        .ok_or("the font maps no character to a glyph")?;
    struct Count(usize);
    impl ttf_parser::OutlineBuilder for Count {
        fn move_to(&mut self, _: f32, _: f32) {
            self.0 += 1;
        }
        fn line_to(&mut self, _: f32, _: f32) {
            self.0 += 1;
        }
        fn quad_to(&mut self, _: f32, _: f32, _: f32, _: f32) {
            self.0 += 1;
        }
        fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, _: f32, _: f32) {
            self.0 += 1;
        }
        fn close(&mut self) {}
    }
    let mut count = Count(0);
    if face.outline_glyph(zero, &mut count).is_none() || count.0 == 0 {
        return Err(
            "the font is damaged or truncated: the outline of the digit 0 cannot be read".into(),
        );
    }
    if rustybuzz::Face::from_slice(data, 0).is_none() {
        return Err("the text shaper cannot read this font".into());
    }
    let mut remapper = subsetter::GlyphRemapper::new();
    remapper.remap(0);
    remapper.remap(zero.0);
    subsetter::subset(data, 0, &remapper).map_err(|e| {
        format!("the font is damaged or truncated: a PDF subset of it fails ({e:?})")
    })?;
    Ok(())
}

/// Largest font file read, bytes (the largest CJK fonts are about 20 MB).
const MAX_FONT_BYTES: u64 = 64 << 20;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn math_letters_come_from_the_oblique_and_the_rest_stays_upright() {
        let ts = TextStyle::dejavu();
        let t = ts.shape("$v_{max} = 2x$ (m)", 20.0);
        let fonts: Vec<(String, FontId)> =
            t.glyphs.iter().map(|g| (g.chars.clone(), g.font)).collect();
        let of = |c: &str| fonts.iter().find(|(s, _)| s == c).map(|f| f.1);
        assert_eq!(of("v"), Some(MATH_ITALIC_FONT));
        assert_eq!(of("x"), Some(MATH_ITALIC_FONT));
        assert_eq!(of("a"), Some(MATH_ITALIC_FONT));
        assert_eq!(of("2"), Some(DEFAULT_FONT));
        assert_eq!(of("="), Some(DEFAULT_FONT));
        let last_m = fonts.iter().rev().find(|(s, _)| s == "m").map(|f| f.1);
        assert_eq!(last_m, Some(DEFAULT_FONT), "outside math: upright");
        assert_eq!(t.plain(), "vmax = 2x (m)");
        // The oblique's own shapes: its x is not the upright x.
        let upright = ts.shape("x", 20.0);
        let italic = ts.shape("$x$", 20.0);
        assert_eq!(upright.glyphs[0].font, DEFAULT_FONT);
        assert_ne!(
            glyph_outline_units(upright.glyphs[0].font, upright.glyphs[0].id).0,
            glyph_outline_units(italic.glyphs[0].font, italic.glyphs[0].id).0
        );
        // The scripts keep their minus sign and their size.
        let s = ts.shape("$x^{-2}$", 20.0);
        assert_eq!(s.glyphs[1].chars, "\u{2212}");
        assert!((s.glyphs[1].size - 14.0).abs() < 1e-9);
    }

    #[test]
    fn a_minus_before_a_digit_in_a_script_is_the_minus_sign() {
        let ts = TextStyle::dejavu();
        let spans = |t: &str| -> Vec<String> {
            ts.shape(t, 10.0)
                .spans
                .iter()
                .map(|s| s.text.clone())
                .collect()
        };
        assert_eq!(spans("a (m s^{-2})"), ["a (m s", "\u{2212}2", ")"]);
        assert_eq!(spans("10^{-.5}"), ["10", "\u{2212}.5"]);
        // Not before a letter, not in the base text.
        assert_eq!(spans("e^{-t}"), ["e", "-t"]);
        assert_eq!(spans("x-1"), ["x-1"]);
        let ascii = TextStyle {
            ascii_minus: true,
            ..TextStyle::dejavu()
        };
        let kept: Vec<String> = ascii
            .shape("m s^{-2}", 10.0)
            .spans
            .iter()
            .map(|s| s.text.clone())
            .collect();
        assert_eq!(kept, ["m s", "-2"]);
    }

    #[test]
    fn the_embedded_font_loads_and_measures() {
        assert!(default_face().is_some());
        let w = text_width("0123456789", 10.0);
        // DejaVu Sans digits are 0.636 em wide.
        assert!((w - 63.6).abs() < 0.5, "{w}");
        assert!(ascent(10.0) > 7.0 && descent(10.0) > 1.0);
        let ts = TextStyle::dejavu();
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
