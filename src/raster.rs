//! A plain RGBA8 image, the hand-off between the renderer, PNG output and image diffs.

/// An image of straight (not premultiplied) RGBA8 pixels, row-major, top row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// `4 * width * height` bytes: R, G, B, A per pixel.
    pub data: Vec<u8>,
}

impl Image {
    /// The pixel at `(x, y)` as `[r, g, b, a]`.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y as usize * self.width as usize + x as usize);
        [
            self.data[i],
            self.data[i + 1],
            self.data[i + 2],
            self.data[i + 3],
        ]
    }

    /// True when every pixel is fully opaque.
    pub fn is_opaque(&self) -> bool {
        // A fold without early exit vectorises; images are mostly opaque anyway.
        self.data.chunks_exact(4).fold(255u8, |acc, p| acc & p[3]) == 255
    }
}
