//! Output settings that are not part of the figure: how a backend encodes the drawing.
//! The figure's options hold them (a style file may set them) but the figure never reads
//! them; only the encoders do.

/// PNG compression: speed against file size.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Compression {
    /// fdeflate with the Paeth filter, RGBA as rendered: the quickest on one core, files
    /// about 1.7x [`Compression::Fast`]'s.
    Fastest,
    /// The Up filter and deflate level 2 in bands on all cores (see [`crate::png_out::encode_png`]).
    #[default]
    Fast,
    /// Balanced.
    Default,
    /// Smallest files, slowest.
    Best,
}
