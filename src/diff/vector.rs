//! Vector files as pixels, for comparing them: SVG rasterised by resvg (the crate, pinned),
//! PDF normalised (creation and modification dates and IDs removed) and, when the content
//! still differs, its first page rasterised by poppler's `pdftoppm` where it is installed.
//!
//! Both give an [`Image`] of straight (not premultiplied) RGBA, as a decoded PNG is, so
//! vector goldens are compared by the same pixel rules as raster ones.

use std::path::Path;

#[cfg(not(feature = "vector-diff"))]
use crate::error::Error;
use crate::error::Result;
use crate::image::Image;
use crate::util::limits::MAX_PIXELS;

/// The kinds of vector file compared as pixels.
///
/// ```
/// use splinefig::diff::vector::VectorKind;
/// use std::path::Path;
/// assert_eq!(VectorKind::of(Path::new("fig.SVG")), Some(VectorKind::Svg));
/// assert_eq!(VectorKind::of(Path::new("fig.png")), None);
/// assert_eq!(VectorKind::of(Path::new("fig.pdf.new")), Some(VectorKind::Pdf));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VectorKind {
    /// An SVG document.
    Svg,
    /// A PDF document (its first page).
    Pdf,
}

impl VectorKind {
    /// The kind of `path` by its extension (any case), if it is one; a pending golden's
    /// `.new` suffix is passed over (`fig.svg.new` is an SVG).
    pub fn of(path: &Path) -> Option<VectorKind> {
        let name = path.file_name()?.to_str()?;
        let name = name.strip_suffix(".new").unwrap_or(name);
        let ext = Path::new(name).extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(VectorKind::Svg),
            "pdf" => Some(VectorKind::Pdf),
            _ => None,
        }
    }
}

/// The error of a vector file that cannot be read as its kind: `path`, line 1, `why`.
pub(super) fn bad(path: &Path, why: String) -> crate::error::Error {
    crate::error::Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: why,
    }
}

/// Characters of text one SVG may hold (all its `<text>` elements together).
pub const MAX_SVG_TEXT: usize = 100_000;
/// Characters of one `<text>` element (laying out one run costs more than linear time).
pub const MAX_SVG_TEXT_RUN: usize = 5_000;
/// Pixels of layers one SVG may draw besides its canvas: every group drawn on a layer of
/// its own (opacity, clip, mask, filter), once for the layer and once more for each filter
/// primitive, as resvg allocates them.
pub const MAX_SVG_LAYER_PIXELS: u64 = MAX_PIXELS;

/// Without the `vector-diff` feature: SVG files cannot be drawn, so comparing them as pixels
/// is an error saying so (byte-identical files are still answered without drawing).
#[cfg(not(feature = "vector-diff"))]
mod svg_absent {
    use super::*;

    fn absent(path: &Path) -> Error {
        Error::InvalidOption(format!(
            "{}: comparing SVG files as pixels needs splinefig built with its `vector-diff` feature (resvg)",
            path.display()
        ))
    }

    /// See the `vector-diff` feature's `rasterize_svg`.
    pub fn rasterize_svg(_bytes: &[u8], path: &Path) -> Result<Image> {
        Err(absent(path))
    }

    /// See the `vector-diff` feature's `rasterize_svg_noted`.
    pub fn rasterize_svg_noted(_bytes: &[u8], path: &Path) -> Result<(Image, Vec<String>)> {
        Err(absent(path))
    }
}
#[cfg(feature = "vector-diff")]
pub use super::svg::{rasterize_svg, rasterize_svg_noted};
#[cfg(not(feature = "vector-diff"))]
pub use svg_absent::{rasterize_svg, rasterize_svg_noted};

pub use super::pdf::{normalize_pdf, page_size, rasterize_pdf, stop_helpers};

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

/// [`rasterize`] with the notes of what was left out (see [`rasterize_svg_noted`]).
///
/// # Errors
/// As [`rasterize_svg_noted`] and [`rasterize_pdf`].
pub fn rasterize_noted(
    kind: VectorKind,
    bytes: &[u8],
    path: &Path,
) -> Result<(Image, Vec<String>)> {
    match kind {
        VectorKind::Svg => rasterize_svg_noted(bytes, path),
        VectorKind::Pdf => rasterize_pdf(bytes, path).map(|i| (i, Vec::new())),
    }
}
