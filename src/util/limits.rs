//! The limits every module checks against, in one place: the figure, the rasteriser, the
//! image reader and the comparison all refuse the same sizes.

/// Longest title, axis label or other text option, characters.
pub const MAX_TEXT: usize = 1000;

/// Largest accepted image side, pixels.
pub const MAX_SIDE: u32 = 32_768;
/// Largest accepted image area, pixels (16384 x 16384).
pub const MAX_PIXELS: u64 = 268_435_456;
