//! Vector files as pixels, for comparing them: SVG rasterised by resvg (the crate, pinned),
//! PDF normalised (creation and modification dates and IDs removed) and, when the content
//! still differs, its first page rasterised by poppler's `pdftoppm` where it is installed.
//!
//! Both give an [`Image`] of straight (not premultiplied) RGBA, as a decoded PNG is, so
//! vector goldens are compared by the same pixel rules as raster ones.

use std::path::Path;

use crate::error::{Error, Result};
use crate::raster::Image;
use crate::style::{MAX_PIXELS, MAX_SIDE};

/// The kinds of vector file compared as pixels.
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

/// Every text in the figures' one font, the embedded DejaVu Sans (no system fonts: the
/// same pixels on every machine).
struct OneFont;

impl resvg::usvg::FontResolver for OneFont {
    fn select_font(&self, _: &resvg::usvg::Font) -> Option<resvg::usvg::FontKey> {
        Some(resvg::usvg::FontKey(0))
    }
    fn select_fallback(
        &self,
        _: char,
        _: &resvg::usvg::Font,
        _: &[resvg::usvg::FontKey],
    ) -> Option<resvg::usvg::FontKey> {
        None
    }
    fn load(&self, _: resvg::usvg::FontKey) -> Option<resvg::usvg::FontData> {
        Some(resvg::usvg::FontData::new(crate::text::DEJAVU, 0))
    }
}

/// The SVG `bytes` drawn at their own size (text set in the embedded DejaVu Sans, the
/// figures' font), within the image size limits.
pub fn rasterize_svg(bytes: &[u8], path: &Path) -> Result<Image> {
    let options = resvg::usvg::Options {
        font_family: "DejaVu Sans".into(),
        ..resvg::usvg::Options::default()
    };
    let resolvers = resvg::usvg::Resolvers {
        font: &OneFont,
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
    crate::diff::decode_image(&data, &png)
}

/// The file `bytes` of `kind` as pixels (see the module docs).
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
