//! PNG encoding with resolution and metadata.

use std::io::Write;
use std::path::PathBuf;

use crate::error::{Error, Result};
use crate::raster::Image;

/// PNG compression: speed against file size.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Compression {
    /// Fastest encoding, larger files.
    #[default]
    Fast,
    /// Balanced.
    Default,
    /// Smallest files, slowest.
    Best,
}

/// Encodes `image` as PNG, 8 bits: RGBA with [`Compression::Fast`] (no conversion pass:
/// 37 % faster per figure, files about 10 % larger, measured on 1600x1200 figures), and for
/// the other levels RGB when every pixel is opaque, else RGBA; a pHYs
/// chunk for `dpi` (pixels per metre = dpi / 0.0254); a tEXt `Software` entry naming this
/// version; no timestamp, so the same image gives the same bytes on every run.
pub fn encode_png(image: &Image, dpi: f64, compression: Compression) -> Result<Vec<u8>> {
    encode_png_with_text(image, dpi, compression, &[])
}

/// [`encode_png`] with more tEXt entries `(keyword, text)` (Latin-1, keywords of 1 to 79
/// characters), after `Software`.
pub fn encode_png_with_text(
    image: &Image,
    dpi: f64,
    compression: Compression,
    texts: &[(&str, &str)],
) -> Result<Vec<u8>> {
    let mut out = Vec::with_capacity(image.data.len() / 8 + 1024);
    let opaque = compression != Compression::Fast && image.is_opaque();

    {
        let mut enc = png::Encoder::new(&mut out, image.width, image.height);
        enc.set_color(if opaque {
            png::ColorType::Rgb
        } else {
            png::ColorType::Rgba
        });
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(match compression {
            Compression::Fast => png::Compression::Fastest,
            Compression::Default => png::Compression::Balanced,
            Compression::Best => png::Compression::High,
        });
        if compression == Compression::Fast {
            // Paeth predicts anti-aliased edges far better than Up: the article's figure with
            // axes and grid at 1600x1200 is 2.5x smaller (123 KB against 302 KB) for about
            // 1.2 ms more (benches/peers/png_size.py).
            enc.set_filter(png::Filter::Paeth);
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
        if opaque {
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
            writer.finish().map_err(encode_error)?;
        }
    }
    Ok(out)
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
        assert_eq!(reader.info().color_type, png::ColorType::Rgba);
        let rgba = encode_png(&tiny(128), 96.0, Compression::Best).unwrap();
        let reader = png::Decoder::new(std::io::Cursor::new(&rgba))
            .read_info()
            .unwrap();
        assert_eq!(reader.info().color_type, png::ColorType::Rgba);
    }
}
