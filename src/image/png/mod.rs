//! PNG encoding with resolution and metadata.

use std::io::Write;
use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::image::Image;

mod filter;

pub use crate::encoding::Compression;

/// Encodes `image` as PNG, 8 bits: RGB when every pixel is opaque, else RGBA; a pHYs chunk
/// for `dpi` (pixels per metre = dpi / 0.0254); a tEXt `Software` entry naming this version;
/// no timestamp, so the same image gives the same bytes on every run and every machine.
///
/// [`Compression::Fast`] is rows unfiltered or with the Up filter, whichever suits each row,
/// with deflate level 2 (zlib-rs), in bands on every core (benches/peers/png_size.py and
/// `cargo bench --bench encode` measure it; the README has the tables).
///
/// ```
/// use splinefig::image::png::{Compression, encode_png};
/// let img = splinefig::Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// let a = encode_png(&img, 300.0, Compression::Fast)?;
/// assert_eq!(a, encode_png(&img, 300.0, Compression::Fast)?); // the same bytes every run
/// assert_eq!(&a[1..4], b"PNG");
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn encode_png(image: &Image, dpi: f64, compression: Compression) -> Result<Vec<u8>> {
    encode_png_with_text(image, dpi, compression, &[])
}

/// [`encode_png`] with more tEXt entries `(keyword, text)` (Latin-1, keywords of 1 to 79
/// characters), after `Software`.
///
/// ```
/// use splinefig::{Image, image::png::{Compression, encode_png_with_text}};
/// let png = encode_png_with_text(&Image::new(1, 1).unwrap(), 300.0, Compression::Fast, &[("Source", "run.csv")])?;
/// assert!(png.windows(14).any(|w| w == b"Source\0run.csv"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn encode_png_with_text(
    image: &Image,
    dpi: f64,
    compression: Compression,
    texts: &[(&str, &str)],
) -> Result<Vec<u8>> {
    let mut out = Vec::with_capacity(image.data.len() / 8 + 1024);
    // The fast level learns opacity while it drops the alpha bytes (one pass over the
    // image, not two: a pass costs about 1.2 ms at 1600x1200).
    let (fast_idat, opaque) = if compression == Compression::Fast {
        let (idat, opaque) = deflate_rows_parallel(image)?;
        (Some(idat), opaque)
    } else {
        (
            None,
            compression != Compression::Fastest && image.is_opaque(),
        )
    };

    {
        let mut enc = png::Encoder::new(&mut out, image.width, image.height);
        enc.set_color(if opaque {
            png::ColorType::Rgb
        } else {
            png::ColorType::Rgba
        });
        enc.set_depth(png::BitDepth::Eight);
        match compression {
            // The image data is made by `deflate_rows_parallel`; this only names it.
            Compression::Fast => enc.set_deflate_compression(png::DeflateCompression::Level(2)),
            Compression::Fastest => {
                enc.set_compression(png::Compression::Fastest);
                enc.set_filter(png::Filter::Paeth);
            }
            Compression::Default => enc.set_compression(png::Compression::Balanced),
            Compression::Best => enc.set_compression(png::Compression::High),
        }
        let ppm = (dpi / 0.0254).round() as u32;
        enc.set_pixel_dims(Some(png::PixelDimensions {
            xppu: ppm,
            yppu: ppm,
            unit: png::Unit::Meter,
        }));
        enc.add_text_chunk(
            "Software".to_string(),
            format!("splinefig {}", env!("CARGO_PKG_VERSION")),
        )
        .map_err(encode_error)?;
        for (key, text) in texts {
            enc.add_text_chunk(key.to_string(), text.to_string())
                .map_err(encode_error)?;
        }
        let mut writer = enc.write_header().map_err(encode_error)?;
        if let Some(idat) = fast_idat {
            writer
                .write_chunk(png::chunk::IDAT, &idat)
                .map_err(encode_error)?;
        } else if opaque {
            // Rows streamed through one row buffer: no RGB copy of the whole image.
            let mut stream = writer.stream_writer().map_err(encode_error)?;
            let mut row = vec![0u8; 3 * image.width as usize];
            for src in image.data.chunks_exact(4 * image.width as usize) {
                rgba_to_rgb(src, &mut row);
                stream.write_all(&row).map_err(|e| encode_error(e.into()))?;
            }
            stream.finish().map_err(encode_error)?;
        } else {
            writer.write_image_data(&image.data).map_err(encode_error)?;
        }
        writer.finish().map_err(encode_error)?;
    }
    Ok(out)
}

/// Rows per band of [`deflate_rows_parallel`] are chosen so that a band holds about this many
/// scanline bytes: fewer bands compress better (each starts with an empty window), more
/// bands share out better. At 1600x1200 RGB: 4 bands, encoded in 3.4-3.8 ms on 2 cores
/// (1 MiB: 6 bands, 4.0 ms; 2 MiB: 3 bands, 4.2 ms; the file within 0.6 %).
const BAND_BYTES: usize = 3 << 19;

/// Scanlines are handed to the compressor this many bytes at a time, from one buffer
/// that stays in cache (a whole band's buffer costs its page faults: 2 ms at 1600x1200).
const PIECE_BYTES: usize = 64 << 10;

/// Deflate level of [`Compression::Fast`]. Level 2 of zlib-rs against fdeflate with Paeth
/// (the earlier default) on the article's figure with axes and grid at 1600x1200: 71 KB
/// against 123 KB; level 1 is zlib-rs' static-Huffman "quick" strategy, 145 KB there.
const FAST_LEVEL: u32 = 2;

/// The zlib stream of the image's rows, each unfiltered or with the Up filter
/// ([`filter`]), and whether it is RGB (every pixel opaque: tried first, checked while
/// the alpha bytes are dropped) rather than RGBA; made as pigz and mtpng make theirs: the
/// rows are cut into bands of a size fixed by the image alone ([`BAND_BYTES`]), each band is deflated on its own (in parallel on
/// rayon's global pool; one after the other on a thread of a pool, such as `batch -j N`'s
/// workers, which keep every core busy with figures), every band but the last
/// ending with a sync flush on a byte boundary, and the Adler-32 values are combined. The
/// bytes are the same whatever the number of threads.
fn deflate_rows_parallel(image: &Image) -> Result<(Vec<u8>, bool)> {
    match deflate_row_bands(image, 3)? {
        Some(rgb) => Ok((rgb, true)),
        None => deflate_row_bands(image, 4)?
            .map(|rgba| (rgba, false))
            .ok_or_else(unreachable_rgba),
    }
}

/// The error for RGBA bands claiming a translucent pixel, which they never check for.
fn unreachable_rgba() -> Error {
    Error::Output {
        path: PathBuf::from("<png encoder>"),
        source: std::io::Error::other("RGBA bands refused"),
    }
}

/// [`deflate_rows_parallel`] with `channels` 3 (RGB; `None` when a pixel is not opaque) or
/// 4 (RGBA).
fn deflate_row_bands(image: &Image, channels: usize) -> Result<Option<Vec<u8>>> {
    use rayon::prelude::*;
    let line_bytes = 1 + channels * image.width as usize;
    let height = image.height as usize;
    let rows_per_band = (BAND_BYTES / line_bytes).max(1);
    let bands: Vec<(usize, usize)> = (0..height)
        .step_by(rows_per_band)
        .map(|start| (start, (start + rows_per_band).min(height)))
        .collect();
    let last = bands.len().saturating_sub(1);
    let band = |(index, &(start, end)): (usize, &(usize, usize))| {
        deflate_band(image, channels, start..end, index == last)
    };
    // Inside a pool (a batch's workers) the figures already use every core; a worker that
    // waited on its bands would steal a whole figure meanwhile, and the batch ran at the
    // speed of one core (measured: 89 figures/s with -j 2 as with -j 1).
    let pieces = if rayon::current_thread_index().is_some() {
        bands
            .iter()
            .enumerate()
            .map(band)
            .collect::<Result<Vec<_>>>()?
    } else {
        bands
            .par_iter()
            .enumerate()
            .map(band)
            .collect::<Result<Vec<_>>>()?
    };
    let Some(pieces) = pieces.into_iter().collect::<Option<Vec<Band>>>() else {
        return Ok(None);
    };
    let total: usize = pieces.iter().map(|p| p.bytes.len()).sum();
    let mut out = Vec::with_capacity(total + 6);
    // CMF: deflate, 32 KiB window; FLG: the "fast" level, check bits so that the pair is a
    // multiple of 31.
    out.extend_from_slice(&[0x78, 0x5e]);
    let mut adler = 1u32;
    for piece in &pieces {
        out.extend_from_slice(&piece.bytes);
        adler = zlib_rs::adler32::adler32_combine(adler, piece.adler, piece.len);
    }
    out.extend_from_slice(&adler.to_be_bytes());
    Ok(Some(out))
}

/// One band of [`deflate_rows_parallel`]: raw deflate, its input's Adler-32 and length.
struct Band {
    bytes: Vec<u8>,
    adler: u32,
    len: u64,
}

/// Rows `rows` of `image` as PNG scanlines, each with the filter [`filter`] picks
/// (`channels` 3 drops alpha), deflated raw at [`FAST_LEVEL`] and ended by a sync flush, or
/// by the final block when `last`. `None` (at once) when `channels` is 3 and a pixel is not
/// opaque.
fn deflate_band(
    image: &Image,
    channels: usize,
    rows: std::ops::Range<usize>,
    last: bool,
) -> Result<Option<Band>> {
    let width = image.width as usize;
    let row_bytes = channels * width;
    let source_row = |y: usize| &image.data[y * 4 * width..(y + 1) * 4 * width];
    let rows_per_piece = (PIECE_BYTES / (1 + row_bytes)).max(1);
    let mut piece = Vec::with_capacity(rows_per_piece * (1 + row_bytes));
    let mut compress = flate2::Compress::new(flate2::Compression::new(FAST_LEVEL), false);
    let mut band = Band {
        bytes: Vec::with_capacity(PIECE_BYTES),
        adler: 1,
        len: 0,
    };
    let mut lines = filter::Scanlines::new(width, channels);
    for y in rows.clone() {
        let above = (y > 0).then(|| source_row(y - 1));
        if lines.push(source_row(y), above, &mut piece) != 255 {
            return Ok(None);
        }
        let end = y + 1 == rows.end;
        if end || piece.len() + 1 + row_bytes > piece.capacity() {
            band.adler = zlib_rs::adler32::adler32(band.adler, &piece);
            band.len += piece.len() as u64;
            let flush = match (end, last) {
                (false, _) => flate2::FlushCompress::None,
                (true, false) => flate2::FlushCompress::Sync,
                (true, true) => flate2::FlushCompress::Finish,
            };
            deflate_into(&mut compress, &piece, &mut band.bytes, flush)?;
            piece.clear();
        }
    }
    Ok(Some(band))
}

/// Feeds all of `data` to `compress`, growing `out` as needed, and carries out `flush`
/// (`None`: input taken; `Sync`: output up to a byte boundary; `Finish`: the final block).
fn deflate_into(
    compress: &mut flate2::Compress,
    data: &[u8],
    out: &mut Vec<u8>,
    flush: flate2::FlushCompress,
) -> Result<()> {
    let start = compress.total_in();
    loop {
        if out.capacity() - out.len() < 64 {
            out.reserve(out.capacity().max(4096));
        }
        let taken = (compress.total_in() - start) as usize;
        let status = compress
            .compress_vec(&data[taken..], out, flush)
            .map_err(|e| Error::Output {
                path: PathBuf::from("<png encoder>"),
                source: std::io::Error::other(e),
            })?;
        let all_in = (compress.total_in() - start) as usize == data.len();
        let room_left = out.len() < out.capacity();
        let done = match flush {
            flate2::FlushCompress::Finish => status == flate2::Status::StreamEnd,
            _ => all_in && room_left,
        };
        if done {
            return Ok(());
        }
        if room_left {
            // No progress with room to spare does not happen in zlib; grow rather than spin.
            out.reserve(out.capacity().max(4096));
        }
    }
}

/// Drops the alpha byte of every pixel of a row; four pixels at a time through `u32`s so
/// that the loop stays branch-free.
fn rgba_to_rgb(src: &[u8], dst: &mut [u8]) {
    let mut d = dst.chunks_exact_mut(12);
    let mut s = src.chunks_exact(16);
    for (out, px) in (&mut d).zip(&mut s) {
        let w = |i: usize| u32::from_le_bytes([px[i], px[i + 1], px[i + 2], px[i + 3]]);
        let (a, b, c, e) = (
            w(0) & 0xff_ffff,
            w(4) & 0xff_ffff,
            w(8) & 0xff_ffff,
            w(12) & 0xff_ffff,
        );
        out[0..4].copy_from_slice(&(a | (b << 24)).to_le_bytes());
        out[4..8].copy_from_slice(&((b >> 8) | (c << 16)).to_le_bytes());
        out[8..12].copy_from_slice(&((c >> 16) | (e << 8)).to_le_bytes());
    }
    for (out, px) in d
        .into_remainder()
        .chunks_exact_mut(3)
        .zip(s.remainder().chunks_exact(4))
    {
        out.copy_from_slice(&px[..3]);
    }
}

/// What a walk over a PNG's chunks found.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PngInfo {
    /// From IHDR.
    pub width: u32,
    /// From IHDR.
    pub height: u32,
    /// The tEXt entries, `(keyword, text)`.
    pub texts: Vec<(String, String)>,
}

/// Checks a PNG without decoding its pixels: the signature, an IHDR first, every chunk's
/// CRC, image data, and an IEND (a truncated file has none). With valid CRCs, the chunks
/// are the bytes that were written. `Err` says what is wrong.
pub(crate) fn walk_png(bytes: &[u8]) -> std::result::Result<PngInfo, String> {
    const SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";
    if !bytes.starts_with(SIGNATURE) {
        return Err("not a PNG (no PNG signature)".into());
    }
    let mut at = SIGNATURE.len();
    let mut info: Option<PngInfo> = None;
    let mut idat = false;
    loop {
        let Some(head) = bytes.get(at..at + 8) else {
            return Err("a truncated PNG: it ends before its IEND chunk".into());
        };
        let len = u32::from_be_bytes([head[0], head[1], head[2], head[3]]) as usize;
        let kind = &head[4..8];
        let Some(body) = bytes.get(at + 8..(at + 8).saturating_add(len)) else {
            return Err("a truncated PNG: a chunk runs past the end of the file".into());
        };
        let Some(crc) = bytes.get(at + 8 + len..at + 12 + len) else {
            return Err("a truncated PNG: a chunk's CRC is missing".into());
        };
        let mut h = crc32fast::Hasher::new();
        h.update(kind);
        h.update(body);
        if h.finalize() != u32::from_be_bytes([crc[0], crc[1], crc[2], crc[3]]) {
            return Err(format!(
                "a damaged PNG: the CRC of its {} chunk is wrong",
                String::from_utf8_lossy(kind)
            ));
        }
        match (kind, info.as_mut()) {
            (b"IHDR", None) if body.len() == 13 => {
                info = Some(PngInfo {
                    width: u32::from_be_bytes([body[0], body[1], body[2], body[3]]),
                    height: u32::from_be_bytes([body[4], body[5], body[6], body[7]]),
                    texts: Vec::new(),
                });
            }
            (_, None) => return Err("not a PNG: its first chunk is not a valid IHDR".into()),
            (b"IDAT", Some(_)) => idat = true,
            (b"tEXt", Some(i)) => {
                if let Some(z) = body.iter().position(|&b| b == 0) {
                    let latin1 = |b: &[u8]| b.iter().map(|&c| char::from(c)).collect::<String>();
                    i.texts.push((latin1(&body[..z]), latin1(&body[z + 1..])));
                }
            }
            (b"IEND", Some(_)) => break,
            _ => {}
        }
        at += 12 + len;
    }
    if !idat {
        return Err("a PNG without image data (no IDAT chunk)".into());
    }
    info.ok_or_else(|| "not a PNG".into())
}

fn encode_error(e: png::EncodingError) -> Error {
    Error::Output {
        path: PathBuf::from("<png encoder>"),
        source: std::io::Error::other(e),
    }
}

impl Image {
    /// Writes the image as a PNG at 96 dpi with the default compression, atomically (a
    /// temporary file in the same folder, then rename), as `render` writes figures.
    ///
    /// ```
    /// let dir = tempfile::tempdir().unwrap();
    /// let path = dir.path().join("red.png");
    /// splinefig::Image::from_rgba8(1, 1, vec![255, 0, 0, 255]).unwrap().save(&path).unwrap();
    /// assert_eq!(splinefig::Image::open(&path).unwrap().pixel(0, 0), [255, 0, 0, 255]);
    /// ```
    ///
    /// # Errors
    ///
    /// [`crate::Error::Output`] when the file cannot be written.
    pub fn save(&self, path: impl AsRef<std::path::Path>) -> crate::Result<()> {
        let png = encode_png(self, 96.0, Compression::Fast)?;
        crate::util::output::write_atomic(path.as_ref(), &png)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny(alpha: u8) -> Image {
        Image {
            width: 2,
            height: 1,
            data: vec![255, 0, 0, alpha, 0, 0, 255, 255].into(),
        }
    }

    /// A tall image of noise and flat runs (so that bands compress differently), with every
    /// pixel opaque or one translucent pixel at `(x, y)`.
    fn noisy(width: u32, height: u32, translucent: Option<(u32, u32)>) -> Image {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut data = Vec::with_capacity(4 * (width * height) as usize);
        for y in 0..height {
            for x in 0..width {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let v = if (x / 64 + y / 32) % 2 == 0 {
                    255
                } else {
                    state as u8
                };
                let a = if translucent == Some((x, y)) { 17 } else { 255 };
                data.extend_from_slice(&[v, v / 2, (state >> 8) as u8 & 0xf0, a]);
            }
        }
        Image {
            width,
            height,
            data: data.into(),
        }
    }

    fn decode_rgba(bytes: &[u8]) -> (png::ColorType, Vec<u8>) {
        let decoded = image::load_from_memory_with_format(bytes, image::ImageFormat::Png).unwrap();
        let color = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap()
            .info()
            .color_type;
        (color, decoded.to_rgba8().into_raw())
    }

    /// Encodes the image `make` draws with each translucent pixel of `cases` (or none) at
    /// the fast level and checks that it decodes to the image, as RGBA exactly when a
    /// pixel is translucent.
    fn decodes_to_the_image(make: fn(Option<(u32, u32)>) -> Image, cases: &[Option<(u32, u32)>]) {
        for &translucent in cases {
            let image = make(translucent);
            let bytes = encode_png(&image, 96.0, Compression::Fast).unwrap();
            let (color, pixels) = decode_rgba(&bytes);
            let want = if translucent.is_some() {
                png::ColorType::Rgba
            } else {
                png::ColorType::Rgb
            };
            assert_eq!(color, want, "{translucent:?}");
            assert!(pixels == *image.data, "{translucent:?}: pixels differ");
        }
    }

    #[test]
    fn fast_bands_decode_to_the_image_as_rgb_or_rgba() {
        // 700 x 1100 RGB rows of 2101 bytes: 748 rows per band, so two bands.
        decodes_to_the_image(
            |t| noisy(700, 1100, t),
            &[None, Some((3, 1099)), Some((699, 0)), Some((0, 750))],
        );
    }

    /// A white image of odd width with grey grid columns every 10 pixels and one dark pixel
    /// per row, every third row a copy of the one above (as in a figure's background),
    /// translucent at `translucent` and, when the row below is a copy, below it too: rows
    /// of all three kinds (unfiltered, Up, and Up of a row equal to the one above).
    fn sparse(width: u32, height: u32, translucent: Option<(u32, u32)>) -> Image {
        let (w, h) = (width as usize, height as usize);
        let mut data = vec![255u8; 4 * w * h];
        for y in 0..h {
            for x in (0..w).step_by(10) {
                data[4 * (y * w + x)..4 * (y * w + x) + 3].copy_from_slice(&[200, 200, 200]);
            }
            if y % 3 == 0 && y > 0 {
                data.copy_within(4 * w * (y - 1)..4 * w * y, 4 * w * y);
                continue;
            }
            let x = (y * 37) % w;
            data[4 * (y * w + x)..4 * (y * w + x) + 3].copy_from_slice(&[0, 114, y as u8]);
        }
        if let Some((x, y)) = translucent {
            let (x, y) = (x as usize, y as usize);
            data[4 * (y * w + x) + 3] = 17;
            if (y + 1) % 3 == 0 && y + 1 < h {
                data[4 * ((y + 1) * w + x) + 3] = 17;
            }
        }
        Image {
            width,
            height,
            data: data.into(),
        }
    }

    #[test]
    fn sparse_rows_decode_to_the_image_and_keep_translucency() {
        // 701 x 1100 RGB rows of 2104 bytes: 747 rows per band. A translucent pixel in a
        // band's last row whose copy starts the next band, in the first rows, at either end
        // of a row (the last one past the four-pixel steps of the alpha check), and in rows
        // whose copy follows.
        decodes_to_the_image(
            |t| sparse(701, 1100, t),
            &[
                None,
                Some((5, 746)),
                Some((0, 1)),
                Some((700, 2)),
                Some((350, 0)),
                Some((699, 1099)),
            ],
        );
    }

    #[test]
    fn fast_bands_give_the_same_bytes_in_parallel_and_one_after_the_other() {
        let image = noisy(900, 2000, None);
        let on = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| encode_png(&image, 150.0, Compression::Fast).unwrap())
        };
        // Outside a pool the bands go to the global pool in parallel; on a pool's thread
        // they are deflated one after the other.
        let parallel = encode_png(&image, 150.0, Compression::Fast).unwrap();
        let one = on(1);
        assert!(one == parallel && one == on(2) && one == on(4));
        // Several bands, each ended on a byte boundary, and a stream zlib accepts whole.
        let (_, pixels) = decode_rgba(&one);
        assert!(pixels == *image.data);
    }

    #[test]
    fn one_row_and_one_pixel_images_encode() {
        for (w, h) in [(1, 1), (5000, 1), (1, 5000)] {
            let image = noisy(w, h, None);
            let bytes = encode_png(&image, 96.0, Compression::Fast).unwrap();
            assert!(decode_rgba(&bytes).1 == *image.data, "{w}x{h}");
        }
    }

    #[test]
    fn rgb_rows_keep_every_colour_byte() {
        let src: Vec<u8> = (0..4 * 7).map(|i| i as u8).collect();
        let mut dst = vec![0u8; 3 * 7];
        rgba_to_rgb(&src, &mut dst);
        let want: Vec<u8> = src.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
        assert_eq!(dst, want);
    }

    #[test]
    fn the_chunk_walk_finds_texts_and_refuses_damage() {
        let bytes = encode_png_with_text(&tiny(255), 96.0, Compression::Fast, &[("Source", "abc")])
            .unwrap();
        let info = walk_png(&bytes).unwrap();
        assert_eq!((info.width, info.height), (2, 1));
        assert!(
            info.texts
                .contains(&("Source".to_string(), "abc".to_string()))
        );
        assert!(
            walk_png(&bytes[..bytes.len() - 12])
                .unwrap_err()
                .contains("truncated")
        );
        let mut bad = bytes.clone();
        let n = bad.len();
        bad[n - 20] ^= 1;
        assert!(walk_png(&bad).is_err());
        assert!(walk_png(b"GIF89a").is_err());
    }

    #[test]
    fn png_has_phys_and_software_and_round_trips() {
        let bytes = encode_png(&tiny(255), 300.0, Compression::Default).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let reader = decoder.read_info().unwrap();
        let info = reader.info();
        assert_eq!(info.color_type, png::ColorType::Rgb);
        let dims = info.pixel_dims.unwrap();
        assert_eq!(dims.xppu, (300.0f64 / 0.0254).round() as u32);
        assert!(
            info.uncompressed_latin1_text
                .iter()
                .any(|t| t.keyword == "Software" && t.text.starts_with("splinefig "))
        );
        let again = encode_png(&tiny(255), 300.0, Compression::Default).unwrap();
        assert_eq!(bytes, again);
        let fast = encode_png(&tiny(255), 96.0, Compression::Fast).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(&fast))
            .read_info()
            .unwrap();
        assert_eq!(reader.info().color_type, png::ColorType::Rgb);
        assert_eq!(
            reader.info().pixel_dims.unwrap().xppu,
            (96.0f64 / 0.0254).round() as u32
        );
        let rgba = encode_png(&tiny(128), 96.0, Compression::Best).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(&rgba))
            .read_info()
            .unwrap();
        assert_eq!(reader.info().color_type, png::ColorType::Rgba);
    }
}
