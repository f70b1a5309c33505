//! Output settings that are not part of the figure: how a backend encodes the drawing.
//! The figure's options hold them (a style file may set them) but the figure never reads
//! them; only the encoders do.

/// PNG compression: speed against file size.
///
/// ```
/// use splinefig::{Image, image::png::{Compression, encode_png}};
/// let img = Image::from_rgba8(64, 64, (0..64 * 64 * 4).map(|i| (i % 7) as u8).collect()).unwrap();
/// let (fastest, best) = (encode_png(&img, 96.0, Compression::Fastest)?, encode_png(&img, 96.0, Compression::Best)?);
/// assert!(best.len() <= fastest.len());
/// let decode = |png: &[u8]| splinefig::diff::decode_image(png, std::path::Path::new("a.png"));
/// assert_eq!(decode(&best)?, decode(&fastest)?); // lossless either way
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Compression {
    /// fdeflate with the Paeth filter, RGBA as rendered: the quickest on one core, files
    /// about 1.7x [`Compression::Fast`]'s.
    Fastest,
    /// Rows unfiltered or with the Up filter, and deflate level 2, in bands on all cores
    /// (see [`crate::image::png::encode_png`]).
    #[default]
    Fast,
    /// Balanced.
    Default,
    /// Smallest files, slowest.
    Best,
}
