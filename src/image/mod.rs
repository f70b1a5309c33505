//! A plain RGBA8 image, the hand-off between the renderer, PNG output and image diffs:
//! the type and its pixels (here), PNG encoding with resolution and metadata ([`png`]),
//! and reading images back ([`decode`]: PNG and the image crate's formats, sizes checked
//! before pixels are decoded).

pub mod decode;
pub mod png;

use std::fmt;
use std::ops::{Deref, DerefMut};

/// An image of straight (not premultiplied) RGBA8 pixels, row-major, top row first.
///
/// ```
/// let mut img = splinefig::Image::new(4, 3).unwrap(); // transparent
/// assert_eq!((img.width, img.height, img.data.len()), (4, 3, 48));
/// img.data[..4].copy_from_slice(&[10, 20, 30, 255]);
/// assert_eq!(img.pixel(0, 0), [10, 20, 30, 255]);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// `4 * width * height` bytes: R, G, B, A per pixel.
    pub data: Pixels,
}

impl Image {
    /// A `width` x `height` image of transparent black, or `None` when it would exceed
    /// the image limits (`MAX_SIDE` a side, `MAX_PIXELS` in all) or the memory at hand.
    ///
    /// ```
    /// let img = splinefig::Image::new(4, 3).unwrap();
    /// assert_eq!((img.width, img.height, img.pixel(3, 2)), (4, 3, [0, 0, 0, 0]));
    /// ```
    pub fn new(width: u32, height: u32) -> Option<Image> {
        let len = Self::len_of(width, height)?;
        Some(Image {
            width,
            height,
            data: Pixels::zeroed(len)?,
        })
    }

    /// An image of the RGBA8 bytes `data` (straight alpha, rows top first), or `None`
    /// when `data` is not `4 * width * height` bytes or the size exceeds the limits.
    ///
    /// ```
    /// let img = splinefig::Image::from_rgba8(1, 1, vec![255, 0, 0, 255]).unwrap();
    /// assert_eq!(img.pixel(0, 0), [255, 0, 0, 255]);
    /// assert!(splinefig::Image::from_rgba8(2, 2, vec![0; 3]).is_none());
    /// ```
    pub fn from_rgba8(width: u32, height: u32, data: Vec<u8>) -> Option<Image> {
        (Self::len_of(width, height)? == data.len()).then(|| Image {
            width,
            height,
            data: data.into(),
        })
    }

    fn len_of(width: u32, height: u32) -> Option<usize> {
        let pixels = u64::from(width) * u64::from(height);
        if width == 0
            || height == 0
            || width > crate::util::limits::MAX_SIDE
            || height > crate::util::limits::MAX_SIDE
            || pixels > crate::util::limits::MAX_PIXELS
        {
            return None;
        }
        usize::try_from(4 * pixels).ok()
    }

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

/// Images at least this big (bytes) are taken from the system in whole huge pages when it
/// offers them.
const HUGE_ENOUGH: usize = 4 << 20;

/// The bytes of an [`Image`]: a plain slice to read and write (`Deref<Target = [u8]>`),
/// owned either by a `Vec` or, for big images, by an anonymous memory map advised to use
/// transparent huge pages.
///
/// A 1600 x 1200 figure is 7.7 MB; in 4 KiB pages, touching it the first time costs about
/// 1 900 page faults (2-4 ms, more than stroking a small figure). In 2 MiB pages it is a
/// handful. The map is only a hint to the kernel: where huge pages are not offered (or
/// not on Linux) the bytes are the same, only slower to touch. Equality, hashing of the
/// contents and [`Clone`] look at the bytes only.
///
/// ```
/// use splinefig::image::Pixels;
/// let px = Pixels::filled(8, [1, 2, 3, 4]).expect("memory for 2 pixels (8 bytes)");
/// assert_eq!(px.into_vec(), [1, 2, 3, 4, 1, 2, 3, 4]);
/// assert_eq!(Pixels::zeroed(4).map(Pixels::into_vec), Some(vec![0; 4]));
/// ```
pub struct Pixels(Storage);

enum Storage {
    Heap(Vec<u8>),
    Mapped {
        map: memmap2::MmapMut,
        start: usize,
        len: usize,
    },
}

impl Pixels {
    /// `len` bytes of `pixel` repeated (`len` a multiple of 4), or `None` when the memory
    /// cannot be had: an error to report, never an abort.
    pub fn filled(len: usize, pixel: [u8; 4]) -> Option<Pixels> {
        if len >= HUGE_ENOUGH
            && let Some(mut p) = Pixels::mapped(len)
        {
            // A fresh map is zero: a transparent background needs no pass (and no page
            // is touched until something is drawn there). Else each huge page is faulted
            // in and filled on one of rayon's threads, when the figure may use them.
            if pixel != [0; 4] {
                crate::util::parallel::fill(&mut p, crate::util::memory::HUGE_PAGE, |_, chunk| {
                    fill(chunk, pixel)
                });
            }
            return Some(p);
        }
        let mut buffer: Vec<u8> = Vec::new();
        buffer.try_reserve_exact(len).ok()?;
        // One pixel, then copies of what is there, doubling: a few large copies, and the
        // memory is written once (no clear-then-fill).
        buffer.extend_from_slice(&pixel[..len.min(4)]);
        while buffer.len() < len {
            let n = buffer.len().min(len - buffer.len());
            buffer.extend_from_within(..n);
        }
        Some(Pixels(Storage::Heap(buffer)))
    }

    /// `len` zero bytes for a buffer written whole at once (a decoded image): from the
    /// allocator's zeroed memory (no fill pass), or huge pages when big. `None` when the
    /// memory cannot be had.
    pub fn zeroed(len: usize) -> Option<Pixels> {
        if len >= HUGE_ENOUGH {
            return Pixels::mapped(len);
        }
        let mut v: Vec<u8> = Vec::new();
        v.try_reserve_exact(len).ok()?;
        v.resize(len, 0);
        Some(Pixels(Storage::Heap(v)))
    }

    /// `len` zero bytes in a map advised to use huge pages.
    fn mapped(len: usize) -> Option<Pixels> {
        let (map, start) = crate::util::memory::huge_map(len)?;
        Some(Pixels(Storage::Mapped { map, start, len }))
    }

    /// The bytes as a `Vec` (a copy when they live in a map).
    pub fn into_vec(self) -> Vec<u8> {
        match self.0 {
            Storage::Heap(v) => v,
            Storage::Mapped { .. } => self.to_vec(),
        }
    }
}

/// Fills `bytes` with `pixel` by doubling copies.
fn fill(bytes: &mut [u8], pixel: [u8; 4]) {
    let len = bytes.len();
    if len < 4 {
        return;
    }
    bytes[..4].copy_from_slice(&pixel);
    let mut done = 4;
    while done < len {
        let n = done.min(len - done);
        bytes.copy_within(..n, done);
        done += n;
    }
}

impl Deref for Pixels {
    type Target = [u8];

    fn deref(&self) -> &[u8] {
        match &self.0 {
            Storage::Heap(v) => v,
            Storage::Mapped { map, start, len } => &map[*start..*start + *len],
        }
    }
}

impl DerefMut for Pixels {
    fn deref_mut(&mut self) -> &mut [u8] {
        match &mut self.0 {
            Storage::Heap(v) => v,
            Storage::Mapped { map, start, len } => &mut map[*start..*start + *len],
        }
    }
}

impl From<Vec<u8>> for Pixels {
    fn from(v: Vec<u8>) -> Pixels {
        Pixels(Storage::Heap(v))
    }
}

impl Clone for Pixels {
    fn clone(&self) -> Pixels {
        Pixels(Storage::Heap(self.to_vec()))
    }
}

impl PartialEq for Pixels {
    fn eq(&self, other: &Pixels) -> bool {
        **self == **other
    }
}

impl Eq for Pixels {}

impl PartialEq<Vec<u8>> for Pixels {
    fn eq(&self, other: &Vec<u8>) -> bool {
        **self == other[..]
    }
}

impl fmt::Debug for Pixels {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Pixels({} bytes)", self.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filled_pixels_repeat_the_pixel_on_the_heap_and_in_a_map() {
        for len in [0, 4, 12, 4096, HUGE_ENOUGH, HUGE_ENOUGH + 4 * 1001] {
            let p = Pixels::filled(len, [1, 2, 3, 4]).unwrap();
            assert_eq!(p.len(), len);
            assert!(p.chunks_exact(4).all(|c| c == [1, 2, 3, 4]), "{len}");
        }
        let clear = Pixels::filled(HUGE_ENOUGH, [0; 4]).unwrap();
        assert!(clear.iter().all(|&b| b == 0));
    }

    #[test]
    fn mapped_pixels_start_on_a_huge_page_and_compare_by_content() {
        let mut p = Pixels::filled(HUGE_ENOUGH, [9; 4]).unwrap();
        assert_eq!(
            p.as_ptr() as usize % crate::util::memory::HUGE_PAGE,
            0,
            "aligned for huge pages"
        );
        p[7] = 1;
        let mut v = vec![9u8; HUGE_ENOUGH];
        v[7] = 1;
        assert_eq!(p, v);
        assert_eq!(p.clone(), p);
        assert_eq!(p.into_vec(), v);
    }
}

impl From<image::RgbaImage> for Image {
    /// The `image` crate's buffer, without a copy.
    fn from(img: image::RgbaImage) -> Image {
        let (width, height) = img.dimensions();
        Image {
            width,
            height,
            data: img.into_raw().into(),
        }
    }
}

impl From<Image> for image::RgbaImage {
    /// An `image` crate buffer of the same pixels (a copy only for big images kept in a
    /// memory map). `data` of another length than `4 * width * height` (the fields are
    /// public) is cut or padded with transparent black to fit, never a panic.
    fn from(img: Image) -> image::RgbaImage {
        let (w, h) = (img.width, img.height);
        let mut bytes = img.data.into_vec();
        bytes.resize(4 * w as usize * h as usize, 0);
        image::RgbaImage::from_raw(w, h, bytes).unwrap_or_default()
    }
}

#[cfg(test)]
mod conversion_tests {
    use super::*;

    #[test]
    fn images_go_to_and_from_the_image_crate_and_files() {
        let img = Image::from_rgba8(2, 1, vec![1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        let buf: image::RgbaImage = img.clone().into();
        assert_eq!(buf.get_pixel(1, 0).0, [5, 6, 7, 8]);
        assert_eq!(Image::from(buf), img);
        assert!(Image::new(0, 5).is_none() && Image::new(40_000, 1).is_none());
        let mut odd = img.clone();
        odd.data = vec![9; 3].into();
        let padded: image::RgbaImage = odd.into();
        assert_eq!(padded.get_pixel(1, 0).0, [0, 0, 0, 0]);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("i.png");
        img.save(&path).unwrap();
        assert_eq!(Image::open(&path).unwrap(), img);
        assert!(Image::open(dir.path().join("none.png")).is_err());
    }
}
