//! Reading images: PNG (the fast path for RGBA8) and the image crate's other formats, every
//! size checked against the limits before a pixel is decoded. Vector files (SVG, PDF) are
//! drawn into images by `diff`, which calls these for the rest.

use std::path::Path;

use super::Image;
use crate::error::{Error, Result};
use crate::util::limits::{MAX_PIXELS, MAX_SIDE};

/// Decodes an image file (PNG, JPEG, BMP, GIF, TIFF, WebP) into RGBA8.
///
/// The header is read first: an image beyond the size limits ([`MAX_SIDE`], [`MAX_PIXELS`])
/// is refused before any pixel memory is taken.
///
/// ```
/// use splinefig::{Image, diff::decode_image};
/// let png = splinefig::image::png::encode_png(&Image::new(2, 3).unwrap(), 96.0, Default::default())?;
/// let back = decode_image(&png, std::path::Path::new("memory.png"))?;
/// assert_eq!((back.width, back.height), (2, 3));
/// assert!(decode_image(b"not an image", std::path::Path::new("x.png")).is_err());
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn decode_image(bytes: &[u8], path: &Path) -> Result<Image> {
    let unreadable = |e: ::image::ImageError| Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: format!("not an image this tool can read ({e})"),
    };
    header_dimensions(bytes, path)?;
    if let Some(img) = decode_rgba_png(bytes) {
        return Ok(img);
    }
    let mut reader = ::image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| unreadable(e.into()))?;
    let mut limits = ::image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(MAX_PIXELS * 4 + (1 << 20));
    reader.limits(limits);
    let img = reader.decode().map_err(unreadable)?;
    let rgba = img.into_rgba8();
    Ok(Image {
        width: rgba.width(),
        height: rgba.height(),
        data: rgba.into_raw().into(),
    })
}

/// The fast path for the common case, an 8-bit RGBA PNG (as splinefig and most tools write
/// them): decoded straight into the image's buffer (in huge pages when big, so a 1600x1200
/// image is one page fault, not two thousand). `None` for anything else, or an error, which
/// the general decoder then reports.
pub(crate) fn decode_rgba_png(bytes: &[u8]) -> Option<Image> {
    if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        return None;
    }
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_limits(png::Limits {
        bytes: (MAX_PIXELS * 4) as usize + (1 << 20),
    });
    let mut reader = decoder.read_info().ok()?;
    let info = reader.info();
    if info.color_type != png::ColorType::Rgba
        || info.bit_depth != png::BitDepth::Eight
        || info.is_animated()
    {
        return None;
    }
    let (width, height) = (info.width, info.height);
    let len = reader.output_buffer_size()?;
    if len != 4 * width as usize * height as usize {
        return None;
    }
    let mut data = super::Pixels::zeroed(len)?;
    reader.next_frame(&mut data).ok()?;
    Some(Image {
        width,
        height,
        data,
    })
}

/// The size of a byte-identical pair, checked without decoding pixels: a PNG must pass
/// [`super::png::walk_png`] (signature, IHDR, CRCs, IEND) and have a size within the
/// limits; other formats are decoded once.
pub(crate) fn checked_dimensions(bytes: &[u8], path: &Path) -> Result<(u32, u32)> {
    if !bytes.starts_with(b"\x89PNG") {
        let img = decode_image(bytes, path)?;
        return Ok((img.width, img.height));
    }
    let info = super::png::walk_png(bytes).map_err(|what| Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: what,
    })?;
    check_size(info.width, info.height, path)?;
    Ok((info.width, info.height))
}

/// The size an image's header declares, refused beyond the limits.
pub(crate) fn header_dimensions(bytes: &[u8], path: &Path) -> Result<(u32, u32)> {
    let (w, h) = ::image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .ok()
        .and_then(|r| r.into_dimensions().ok())
        .ok_or_else(|| Error::Parse {
            source_name: path.display().to_string(),
            line: 1,
            column: None,
            message: "not an image this tool can read".into(),
        })?;
    check_size(w, h, path)?;
    Ok((w, h))
}

/// Refuses an image beyond the size limits of every image this tool reads or writes
/// ([`MAX_SIDE`] a side, [`MAX_PIXELS`] in all).
pub(crate) fn check_size(w: u32, h: u32, path: &Path) -> Result<()> {
    if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(Error::LimitExceeded(format!(
            "{}: a {w}x{h} image is beyond the limits ({MAX_SIDE} pixels a side, {MAX_PIXELS} in all)",
            path.display()
        )));
    }
    Ok(())
}

impl Image {
    /// Reads an image file (PNG, JPEG, GIF, BMP, TIFF or WebP) as straight RGBA8.
    ///
    /// # Errors
    ///
    /// [`crate::Error::Io`] when the file cannot be read, [`crate::Error::Parse`] when
    /// it is not an image this tool decodes, [`crate::Error::LimitExceeded`] beyond the
    /// image limits.
    pub fn open(path: impl AsRef<std::path::Path>) -> crate::Result<Image> {
        let path = path.as_ref();
        let bytes = std::fs::read(path).map_err(|source| crate::Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        decode_image(&bytes, path)
    }
}
