//! Vector files as pixels, for comparing them: SVG rasterised by resvg (the crate, pinned),
//! PDF normalised (creation and modification dates and IDs removed) and, when the content
//! still differs, its first page rasterised by poppler's `pdftoppm` where it is installed.
//!
//! Both give an [`Image`] of straight (not premultiplied) RGBA, as a decoded PNG is, so
//! vector goldens are compared by the same pixel rules as raster ones.

use std::path::Path;

use crate::error::{Error, Result};
use crate::limits::{MAX_PIXELS, MAX_SIDE};
use crate::raster::Image;

/// The kinds of vector file compared as pixels.
///
/// ```
/// use splinefig::diff::vector::VectorKind;
/// use std::path::Path;
/// assert_eq!(VectorKind::of(Path::new("fig.SVG")), Some(VectorKind::Svg));
/// assert_eq!(VectorKind::of(Path::new("fig.png")), None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VectorKind {
    /// An SVG document.
    Svg,
    /// A PDF document (its first page).
    Pdf,
}

impl VectorKind {
    /// The kind of `path` by its extension (any case), if it is one.
    pub fn of(path: &Path) -> Option<VectorKind> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(VectorKind::Svg),
            "pdf" => Some(VectorKind::Pdf),
            _ => None,
        }
    }
}

fn bad(path: &Path, why: String) -> Error {
    Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: why,
    }
}

/// The fonts an SVG's text is drawn with: the faces its own `@font-face` rules embed (as
/// base64 `data:` URIs; splinefig's `--svg-text text` writes them), matched by family and
/// italic or not, and the embedded DejaVu Sans and its oblique for everything else. No
/// system fonts: the same pixels on every machine.
struct SvgFonts {
    /// `(family, italic, font file)` of each `@font-face` rule that parsed.
    faces: Vec<(String, bool, std::sync::Arc<Vec<u8>>)>,
}

/// The key of DejaVu Sans; its oblique is 1, the SVG's own faces 2 and on.
const DEJAVU_KEY: u64 = 0;

impl SvgFonts {
    /// The `@font-face` rules of `svg` with a base64 data URI source (others are skipped:
    /// no file or network is read).
    fn of(svg: &str) -> SvgFonts {
        use base64::Engine as _;
        let mut faces = Vec::new();
        let mut rest = svg;
        while let Some(at) = rest.find("@font-face") {
            rest = &rest[at + "@font-face".len()..];
            let Some(end) = rest.find('}') else { break };
            let rule = &rest[..end];
            rest = &rest[end..];
            let value = |name: &str| -> Option<&str> {
                let v = &rule[rule.find(name)? + name.len()..];
                Some(v[..v.find(';').unwrap_or(v.len())].trim())
            };
            let Some(family) = value("font-family:") else {
                continue;
            };
            let family = family.trim_matches(|c| c == '"' || c == '\'');
            let italic = value("font-style:").is_some_and(|v| v != "normal");
            let Some(data) = rule
                .find("base64,")
                .map(|i| &rule[i + "base64,".len()..])
                .and_then(|d| d.split(')').next())
            else {
                continue;
            };
            let Ok(bytes) = base64::engine::general_purpose::STANDARD.decode(data.trim()) else {
                continue;
            };
            if ttf_parser::Face::parse(&bytes, 0).is_ok() {
                faces.push((family.to_string(), italic, std::sync::Arc::new(bytes)));
            }
        }
        SvgFonts { faces }
    }
}

impl resvg::usvg::FontResolver for SvgFonts {
    fn select_font(&self, font: &resvg::usvg::Font) -> Option<resvg::usvg::FontKey> {
        let italic = font.style() != resvg::usvg::FontStyle::Normal;
        for family in font.families() {
            if let resvg::usvg::FontFamily::Named(name) = family
                && let Some(i) = self
                    .faces
                    .iter()
                    .position(|(f, it, _)| f == name && *it == italic)
            {
                return Some(resvg::usvg::FontKey(2 + i as u64));
            }
        }
        Some(resvg::usvg::FontKey(DEJAVU_KEY + u64::from(italic)))
    }
    fn select_fallback(
        &self,
        c: char,
        font: &resvg::usvg::Font,
        used: &[resvg::usvg::FontKey],
    ) -> Option<resvg::usvg::FontKey> {
        // A character the SVG's own face lacks: DejaVu Sans (or its oblique), once.
        let italic = font.style() != resvg::usvg::FontStyle::Normal;
        let key = resvg::usvg::FontKey(DEJAVU_KEY + u64::from(italic));
        let data = if italic {
            crate::text::DEJAVU_OBLIQUE
        } else {
            crate::text::DEJAVU
        };
        let has = ttf_parser::Face::parse(data, 0).is_ok_and(|f| f.glyph_index(c).is_some());
        (has && !used.contains(&key)).then_some(key)
    }
    fn load(&self, key: resvg::usvg::FontKey) -> Option<resvg::usvg::FontData> {
        match key.0 {
            0 => Some(resvg::usvg::FontData::new(crate::text::DEJAVU, 0)),
            1 => Some(resvg::usvg::FontData::new(crate::text::DEJAVU_OBLIQUE, 0)),
            i => {
                let bytes = self.faces.get(usize::try_from(i - 2).ok()?)?.2.clone();
                Some(resvg::usvg::FontData::new(ArcBytes(bytes), 0))
            }
        }
    }
}

/// A shared font file as the `AsRef<[u8]>` that usvg keeps.
struct ArcBytes(std::sync::Arc<Vec<u8>>);

impl AsRef<[u8]> for ArcBytes {
    fn as_ref(&self) -> &[u8] {
        &self.0
    }
}

/// The SVG `bytes` drawn at their own size (text set in the faces its `@font-face` rules
/// embed, else in the embedded DejaVu Sans, the figures' font), within the image size
/// limits.
///
/// ```
/// use splinefig::diff::vector::rasterize_svg;
/// let svg = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?;
/// let image = rasterize_svg(&svg, std::path::Path::new("fig.svg"))?;
/// assert_eq!((image.width, image.height), (64, 48));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize_svg(bytes: &[u8], path: &Path) -> Result<Image> {
    let options = resvg::usvg::Options {
        font_family: "DejaVu Sans".into(),
        ..resvg::usvg::Options::default()
    };
    let fonts = SvgFonts::of(&String::from_utf8_lossy(bytes));
    let resolvers = resvg::usvg::Resolvers {
        font: &fonts,
        ..resvg::usvg::Resolvers::default()
    };
    let tree = resvg::usvg::Tree::from_data(bytes, &options, &resolvers)
        .map_err(|e| bad(path, format!("not an SVG this tool can read ({e})")))?;
    let size = tree.size().to_int_size();
    let (w, h) = (size.width(), size.height());
    if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(Error::LimitExceeded(format!(
            "{}: an SVG of {w}x{h} pixels is beyond the limits ({MAX_SIDE} a side, {MAX_PIXELS} in all)",
            path.display()
        )));
    }
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or_else(|| {
        Error::LimitExceeded(format!("{}: no memory for {w}x{h}", path.display()))
    })?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let mut data = Vec::with_capacity(pixmap.data().len());
    for p in pixmap.pixels() {
        let c = p.demultiply();
        data.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    Ok(Image {
        width: w,
        height: h,
        data: data.into(),
    })
}

/// `bytes` of a PDF without what changes from run to run in other writers: the values of
/// `/CreationDate`, `/ModDate` and `/ID`.
///
/// ```
/// use splinefig::diff::vector::normalize_pdf;
/// let a = normalize_pdf(b"%PDF-1.7 /CreationDate (D:20260101) /ID [<01><02>]");
/// let b = normalize_pdf(b"%PDF-1.7 /CreationDate (D:20261218) /ID [<03><04>]");
/// assert_eq!(a, b);
/// ```
pub fn normalize_pdf(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    'scan: while i < bytes.len() {
        for key in [&b"/CreationDate"[..], b"/ModDate", b"/ID"] {
            if bytes[i..].starts_with(key) {
                out.extend_from_slice(key);
                let mut j = i + key.len();
                while j < bytes.len() && bytes[j].is_ascii_whitespace() {
                    j += 1;
                }
                let close = match bytes.get(j) {
                    Some(b'(') => b')',
                    Some(b'[') => b']',
                    _ => {
                        i += key.len();
                        continue 'scan;
                    }
                };
                match bytes[j..].iter().position(|&c| c == close) {
                    Some(k) => i = j + k + 1,
                    None => i = bytes.len(),
                }
                continue 'scan;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    out
}

/// The first page of the PDF `bytes` drawn at 96 dpi by `pdftoppm` (poppler-utils).
///
/// # Errors
/// When `pdftoppm` is not installed (the message says so) or cannot read the file.
///
/// ```
/// use splinefig::diff::vector::rasterize_pdf;
/// let pdf = splinefig::Figure::new().size("96x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_pdf()?;
/// // Needs pdftoppm (poppler-utils); without it the error says so.
/// match rasterize_pdf(&pdf, std::path::Path::new("fig.pdf")) {
///     Ok(image) => assert_eq!((image.width, image.height), (96, 48)),
///     Err(e) => assert!(e.to_string().contains("pdftoppm")),
/// }
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize_pdf(bytes: &[u8], path: &Path) -> Result<Image> {
    let dir = tempfile::tempdir().map_err(|source| Error::Io {
        path: std::env::temp_dir(),
        source,
    })?;
    let input = dir.path().join("in.pdf");
    std::fs::write(&input, bytes).map_err(|source| Error::Io {
        path: input.clone(),
        source,
    })?;
    let out = dir.path().join("page");
    let status = std::process::Command::new("pdftoppm")
        .args(["-png", "-r", "96", "-f", "1", "-l", "1", "-singlefile"])
        .arg(&input)
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .map_err(|e| {
            bad(
                path,
                format!("the PDFs differ and comparing their pages needs pdftoppm (poppler-utils), which did not run: {e}"),
            )
        })?;
    let png = dir.path().join("page.png");
    if !status.success() || !png.exists() {
        return Err(bad(path, "pdftoppm could not draw this PDF".into()));
    }
    let data = std::fs::read(&png).map_err(|source| Error::Io {
        path: png.clone(),
        source,
    })?;
    super::decode_image(&data, &png)
}

/// The file `bytes` of `kind` as pixels (see the module docs).
///
/// ```
/// use splinefig::diff::vector::{VectorKind, rasterize};
/// let svg = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?;
/// assert_eq!(rasterize(VectorKind::Svg, &svg, std::path::Path::new("f.svg"))?.width, 64);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize(kind: VectorKind, bytes: &[u8], path: &Path) -> Result<Image> {
    match kind {
        VectorKind::Svg => rasterize_svg(bytes, path),
        VectorKind::Pdf => rasterize_pdf(bytes, path),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pdf_dates_and_ids_are_normalised_away() {
        let a = b"<< /CreationDate (D:20240101) /ModDate (D:2) >>\ntrailer << /ID [<ab> <cd>] >>";
        let b = b"<< /CreationDate (D:20991231) /ModDate (D:3) >>\ntrailer << /ID [<ef> <01>] >>";
        assert_eq!(normalize_pdf(a), normalize_pdf(b));
        assert_ne!(normalize_pdf(b"/Contents 1"), normalize_pdf(b"/Contents 2"));
    }

    #[test]
    fn an_svg_is_drawn_at_its_size_in_straight_rgba() {
        let svg = br##"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="2"><rect width="2" height="2" fill="#ff0000" fill-opacity="0.5"/></svg>"##;
        let img = rasterize_svg(svg, Path::new("t.svg")).unwrap();
        assert_eq!((img.width, img.height), (4, 2));
        assert_eq!(img.pixel(0, 0), [255, 0, 0, 128]);
        assert_eq!(img.pixel(3, 1), [0, 0, 0, 0]);
        assert!(rasterize_svg(b"not svg", Path::new("t.svg")).is_err());
    }
}
