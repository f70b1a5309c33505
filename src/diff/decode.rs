//! Reading the files to compare: images through `image::decode`, SVG and PDF drawn, every
//! size checked before the pixels are.

use crate::diff::{Path, VectorKind, rasterize};
use crate::error::{Error, Result};
pub use crate::image::decode::decode_image;
pub(crate) use crate::image::decode::{check_size, checked_dimensions, header_dimensions};

pub(super) fn read(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The size in pixels of a vector file (SVG: its own size; PDF: its first `/MediaBox` at
/// 96 dpi), for reports on identical files.
pub(super) fn vector_size(
    kind: Option<VectorKind>,
    bytes: &[u8],
    path: &Path,
) -> Result<(u32, u32)> {
    match kind {
        Some(VectorKind::Svg) => {
            let img = rasterize(VectorKind::Svg, bytes, path)?;
            Ok((img.width, img.height))
        }
        Some(VectorKind::Pdf) => Ok(super::pdf::page_size(bytes).map_or((0, 0), |(w, h)| {
            (
                (w * 96.0 / 72.0).round() as u32,
                (h * 96.0 / 72.0).round() as u32,
            )
        })),
        None => checked_dimensions(bytes, path),
    }
}
