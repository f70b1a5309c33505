//! The scanlines of the fast PNG encoding: each row unfiltered (type 0, None) or with the
//! Up filter (type 2: each byte minus the one above it), whichever suits it.
//!
//! # The rule
//!
//! A row is Up where it is the row above again (all zeros), or where its differences from
//! the row above change from pixel to pixel less than half as often as the row itself
//! (a grid line or a band of colour crossing the row is then long runs of zeros); else it
//! is None. The first row of the image has nothing above it and is None.
//!
//! Why not Up throughout: a figure is flat colours and repeated shapes (markers, glyphs,
//! dashes), which deflate finds again as they are, where the Up filter turns each copy into
//! differences that depend on what is above it. Measured with deflate level 2 on the 42
//! golden images: 586 KB with this rule, 594 KB all None, 764 KB all Up; on the 10 000-point
//! walk with circle markers 639 KB against 843 KB all Up; on the article's figure with axes
//! and grid 70.5 KB, as all Up, against 91 KB all None.
//!
//! # Cost
//!
//! Rows are compared with the row above in blocks of [`BLOCK`] pixels. Only the blocks
//! that differ are converted (to RGB) and counted: the unfiltered bytes and the changes
//! inside each block of the row above are kept, and an equal block's are the same. A
//! figure's background rows cost a comparison and a copy.

/// Pixels per block.
const BLOCK: usize = 16;

/// The rows of one band, one after the other: the state kept from the row above.
pub(super) struct Scanlines {
    channels: usize,
    width: usize,
    /// The pixels of the blocks that differ, of the row and of the row above (RGBA bytes
    /// of little-endian `u32`s, copied: the image's bytes need not be aligned), and their
    /// Up differences.
    row: Vec<u32>,
    above: Vec<u32>,
    up: Vec<u32>,
    /// The row above as unfiltered bytes (`channels` a pixel); per block, how many of its
    /// pixels differ from the pixel before them inside the block; and how many in all.
    /// Valid when `known`.
    plain: Vec<u8>,
    inner: Vec<u32>,
    total: i64,
    known: bool,
    /// Per block: differs from the block above (scratch).
    differs: Vec<bool>,
}

impl Scanlines {
    /// The scanlines of rows `width` pixels wide, `channels` bytes a pixel (3 drops alpha,
    /// 4 keeps it).
    pub(super) fn new(width: usize, channels: usize) -> Scanlines {
        let blocks = width.div_ceil(BLOCK);
        Scanlines {
            channels,
            width,
            row: vec![0; width],
            above: vec![0; width],
            up: vec![0; width],
            plain: vec![0; channels * width],
            inner: vec![0; blocks],
            total: 0,
            known: false,
            differs: vec![true; blocks],
        }
    }

    /// Appends the scanline of RGBA row `src` under RGBA row `above` (`None` for the
    /// image's first row; else the row given before, when there was one) to `piece`: its
    /// filter byte, then its bytes. Returns the AND of the alpha bytes of its pixels that
    /// differ from the row above (the others are that row's, checked with it): 255 when
    /// they are all opaque; always 255 with 4 channels.
    pub(super) fn push(&mut self, src: &[u8], above: Option<&[u8]>, piece: &mut Vec<u8>) -> u8 {
        let (ch, width) = (self.channels, self.width);
        let mut any = false;
        for (b, d) in self.differs.iter_mut().enumerate() {
            let r = block(b, width);
            *d = above
                .is_none_or(|a| !same(&src[4 * r.start..4 * r.end], &a[4 * r.start..4 * r.end]));
            any |= *d;
        }
        if !any {
            // The row above again: all zeros; the kept state stays true.
            piece.push(2);
            piece.resize(piece.len() + ch * width, 0);
            return 255;
        }
        let alpha = self.update(src, above);
        let up = above.is_some() && self.up_suits();
        if up {
            piece.push(2);
            let at = piece.len();
            piece.resize(at + ch * width, 0);
            for b in (0..self.differs.len()).filter(|&b| self.differs[b]) {
                let r = block(b, width);
                let out = &mut piece[at + ch * r.start..at + ch * r.end];
                write_pixels(&self.up[r], out, ch);
            }
        } else {
            piece.push(0);
            piece.extend_from_slice(&self.plain);
        }
        if ch == 4 { 255 } else { alpha }
    }

    /// Brings the kept state from the row above to `src` (the blocks that differ, or every
    /// block when it is not known yet), and returns the AND of the alpha bytes converted.
    fn update(&mut self, src: &[u8], above: Option<&[u8]>) -> u8 {
        let (ch, width) = (self.channels, self.width);
        let px = |bytes: &[u8], i: usize| {
            u32::from_le_bytes([
                bytes[4 * i],
                bytes[4 * i + 1],
                bytes[4 * i + 2],
                bytes[4 * i + 3],
            ])
        };
        let boundary = |bytes: &[u8], i: usize| i64::from(px(bytes, i) != px(bytes, i - 1));
        let mut alpha = u8::MAX;
        let all = !self.known;
        if all {
            self.total = 0;
        }
        for b in 0..self.differs.len() {
            let r = block(b, width);
            if !(all || self.differs[b]) {
                continue;
            }
            copy_pixels(&src[4 * r.start..4 * r.end], &mut self.row[r.clone()]);
            if let Some(a) = above {
                copy_pixels(&a[4 * r.start..4 * r.end], &mut self.above[r.clone()]);
            }
            let out = &mut self.plain[ch * r.start..ch * r.end];
            alpha &= write_pixels(&self.row[r.clone()], out, ch);
            let inner = changes(&self.row[r.clone()]);
            if all {
                self.total += i64::from(inner);
                if r.start > 0 {
                    self.total += boundary(src, r.start);
                }
            } else {
                self.total += i64::from(inner) - i64::from(self.inner[b]);
                // The boundary into this block, unless the block before (which differs
                // too) has counted it as its way out, and the boundary out of it.
                if r.start > 0 && !self.differs[b - 1] {
                    self.total +=
                        boundary(src, r.start) - above.map_or(0, |a| boundary(a, r.start));
                }
                if r.end < width {
                    self.total += boundary(src, r.end) - above.map_or(0, |a| boundary(a, r.end));
                }
            }
            self.inner[b] = inner;
        }
        self.known = true;
        alpha
    }

    /// Whether the row (which differs from the row above) is Up by the rule: the differences of
    /// the blocks that differ are computed into `up` (zero elsewhere), and their changes
    /// counted where they can be other than zero.
    fn up_suits(&mut self) -> bool {
        let width = self.width;
        let mut up_changes = 0u32;
        for (b, &differs) in self.differs.iter().enumerate() {
            if !differs {
                continue;
            }
            let r = block(b, width);
            for ((u, &x), &a) in self.up[r.clone()]
                .iter_mut()
                .zip(&self.row[r.clone()])
                .zip(&self.above[r.clone()])
            {
                *u = up_word(x, a);
            }
            up_changes += changes(&self.up[r.clone()]);
            // Into this block from the one before (zero there when it is equal), and out of
            // it into an equal one (zero).
            if r.start > 0 {
                let before = if self.differs[b - 1] {
                    self.up[r.start - 1]
                } else {
                    0
                };
                up_changes += u32::from(self.up[r.start] != before);
            }
            if r.end < width && !self.differs[b + 1] {
                up_changes += u32::from(self.up[r.end - 1] != 0);
            }
        }
        2 * i64::from(up_changes) < self.total
    }
}

/// The pixels of block `b` of a row `width` pixels wide.
fn block(b: usize, width: usize) -> std::ops::Range<usize> {
    b * BLOCK..((b + 1) * BLOCK).min(width)
}

/// Whether two runs of bytes (whole pixels) are equal: eight bytes at a time, with no
/// early exit (the loop vectorises).
#[inline]
fn same(a: &[u8], b: &[u8]) -> bool {
    let word = |s: &[u8]| u64::from_le_bytes(s.try_into().unwrap_or([0; 8]));
    let (wa, wb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail = wa
        .remainder()
        .iter()
        .zip(wb.remainder())
        .all(|(x, y)| x == y);
    tail && wa
        .zip(wb)
        .fold(0u64, |acc, (x, y)| acc | (word(x) ^ word(y)))
        == 0
}

/// How many pixels of `row` differ from the pixel before them (four `u32` counts at a
/// time).
pub(super) fn changes(row: &[u32]) -> u32 {
    let next = row.get(1..).unwrap_or_default();
    row.iter()
        .zip(next)
        .fold(0u32, |n, (a, b)| n + u32::from(a != b))
}

/// The bytewise wrapping difference `r - a` of four bytes in a `u32` (each byte's borrow
/// kept from the next: the high bits are subtracted apart).
#[inline(always)]
pub(super) fn up_word(r: u32, a: u32) -> u32 {
    const HIGH: u32 = 0x8080_8080;
    ((r | HIGH) - (a & !HIGH)) ^ ((r ^ !a) & HIGH)
}

/// RGBA bytes `src` as pixels in `dst` (little-endian `u32`s, one per pixel: a plain copy
/// on little-endian machines).
pub(super) fn copy_pixels(src: &[u8], dst: &mut [u32]) {
    for (d, c) in dst.iter_mut().zip(src.chunks_exact(4)) {
        *d = u32::from_le_bytes([c[0], c[1], c[2], c[3]]);
    }
}

/// Pixels as `channels` bytes each into `out`: RGBA, or RGB with the AND of the alpha
/// bytes returned (255 with 4 channels).
fn write_pixels(px: &[u32], out: &mut [u8], channels: usize) -> u8 {
    if channels == 3 {
        return pixels_to_rgb(px, out);
    }
    for (o, p) in out.chunks_exact_mut(4).zip(px) {
        o.copy_from_slice(&p.to_le_bytes());
    }
    255
}

/// The colour bytes of pixels (RGBA in little-endian `u32`s), alpha dropped, into `dst`
/// (3 bytes a pixel), and the AND of the alpha bytes; four pixels to three `u32`s.
pub(super) fn pixels_to_rgb(src: &[u32], dst: &mut [u8]) -> u8 {
    let mut d = dst.chunks_exact_mut(12);
    let mut s = src.chunks_exact(4);
    let mut alpha = u32::MAX;
    for (out, px) in (&mut d).zip(&mut s) {
        let (p, q, r, t) = (px[0], px[1], px[2], px[3]);
        alpha &= p & q & r & t;
        let (a, b, c, e) = (p & 0xff_ffff, q & 0xff_ffff, r & 0xff_ffff, t & 0xff_ffff);
        out[0..4].copy_from_slice(&(a | (b << 24)).to_le_bytes());
        out[4..8].copy_from_slice(&((b >> 8) | (c << 16)).to_le_bytes());
        out[8..12].copy_from_slice(&((c >> 16) | (e << 8)).to_le_bytes());
    }
    for (out, &px) in d.into_remainder().chunks_exact_mut(3).zip(s.remainder()) {
        out.copy_from_slice(&px.to_le_bytes()[..3]);
        alpha &= px;
    }
    (alpha >> 24) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule of the module's documentation, row by row with no kept state: the
    /// scanlines of `rows` (RGBA bytes, `width` pixels each) under `above`.
    fn reference(rows: &[Vec<u8>], above: Option<&[u8]>, channels: usize) -> Vec<u8> {
        let px = |r: &[u8]| {
            let mut v = vec![0u32; r.len() / 4];
            copy_pixels(r, &mut v);
            v
        };
        let bytes = |p: &[u32]| -> Vec<u8> {
            p.iter()
                .flat_map(|w| w.to_le_bytes()[..channels].to_vec())
                .collect()
        };
        let mut out = Vec::new();
        let mut prev = above.map(px);
        for r in rows {
            let row = px(r);
            match &prev {
                Some(a) => {
                    let up: Vec<u32> = row.iter().zip(a).map(|(&x, &y)| up_word(x, y)).collect();
                    if row == *a || 2 * changes(&up) < changes(&row) {
                        out.push(2);
                        out.extend(bytes(&up));
                    } else {
                        out.push(0);
                        out.extend(bytes(&row));
                    }
                }
                None => {
                    out.push(0);
                    out.extend(bytes(&row));
                }
            }
            prev = Some(row);
        }
        out
    }

    /// Rows of a figure-like image: a background with grid columns, runs of rows equal to
    /// the one above, shapes that move along the rows, and noise.
    fn figure_rows(width: usize, height: usize, seed: u64) -> Vec<Vec<u8>> {
        let mut state = seed | 1;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut rows: Vec<Vec<u8>> = Vec::new();
        for y in 0..height {
            let kind = next() % 5;
            let row = match (kind, rows.last()) {
                (0, Some(last)) => last.clone(),
                (1, Some(last)) => {
                    // The row above with a few pixels changed.
                    let mut r = last.clone();
                    for _ in 0..next() % 4 {
                        let x = (next() as usize) % width;
                        r[4 * x..4 * x + 4].copy_from_slice(&[0, 114, 178, 255]);
                    }
                    r
                }
                (2, _) => (0..width)
                    .flat_map(|_| {
                        let v = (next() % 256) as u8;
                        [v, v / 2, 255 - v, 255]
                    })
                    .collect(),
                _ => (0..width)
                    .flat_map(|x| {
                        if x % 10 == 0 {
                            [200, 200, 200, 255]
                        } else if (x + y) % 23 < 3 {
                            [0, 114, 178, 255]
                        } else {
                            [255; 4]
                        }
                    })
                    .collect(),
            };
            rows.push(row);
        }
        rows
    }

    #[test]
    fn scanlines_follow_the_rule_of_the_documentation() {
        for (width, seed) in [(1, 3), (15, 5), (16, 7), (17, 9), (33, 11), (250, 13)] {
            let mut rows = figure_rows(width, 60, seed);
            // Bands that start on a row like the one above but for a pixel, and on a row
            // equal to the one above, followed by one like it but for a pixel.
            let nudged = |r: &Vec<u8>| {
                let mut r = r.clone();
                r[0] ^= 0x40;
                r
            };
            rows[7] = nudged(&rows[6]);
            rows[12] = rows[11].clone();
            rows[13] = nudged(&rows[12]);
            for channels in [3, 4] {
                // A band from the image's first row, and ones that start under a row.
                for start in [0, 7, 12] {
                    let above = (start > 0).then(|| rows[start - 1].as_slice());
                    let mut lines = Scanlines::new(width, channels);
                    let mut piece = Vec::new();
                    for y in start..rows.len() {
                        let up = (y > 0).then(|| rows[y - 1].as_slice());
                        assert_eq!(lines.push(&rows[y], up, &mut piece), 255);
                    }
                    let want = reference(&rows[start..], above, channels);
                    assert!(
                        piece == want,
                        "width {width}, {channels} channels, from row {start}"
                    );
                }
            }
        }
    }

    #[test]
    fn every_filter_is_used_on_figure_rows() {
        let rows = figure_rows(250, 60, 13);
        let out = reference(&rows, None, 3);
        let types: Vec<u8> = out.chunks(1 + 3 * 250).map(|l| l[0]).collect();
        assert!(types.contains(&0) && types.contains(&2), "{types:?}");
        assert!(
            out.chunks(1 + 3 * 250)
                .any(|l| l[0] == 2 && l[1..].iter().all(|&b| b == 0)),
            "no row equal to the one above"
        );
    }

    #[test]
    fn translucent_pixels_are_reported_where_they_first_appear() {
        let width = 40;
        let mut rows = figure_rows(width, 6, 21);
        rows[2] = rows[1].clone();
        rows[3] = rows[2].clone();
        rows[2][4 * 33 + 3] = 17; // Translucent in row 2, and in row 3, its copy.
        rows[3][4 * 33 + 3] = 17;
        let mut lines = Scanlines::new(width, 3);
        let mut piece = Vec::new();
        let alphas: Vec<u8> = (0..rows.len())
            .map(|y| {
                lines.push(
                    &rows[y],
                    (y > 0).then(|| rows[y - 1].as_slice()),
                    &mut piece,
                )
            })
            .collect();
        assert_eq!(alphas[2], 17);
        assert_eq!(alphas[3], 255, "row 3 is row 2 again: checked with row 2");
    }

    #[test]
    fn filters_follow_what_the_row_repeats() {
        let px = |rgba: [u8; 4]| u32::from_le_bytes(rgba);
        let (white, grey) = (px([255; 4]), px([200, 200, 200, 255]));
        let row_of = |f: &dyn Fn(usize) -> u32| (0..100).map(f).collect::<Vec<u32>>();
        let grid = row_of(&|x| if x % 5 == 0 { grey } else { white });
        let mut crossed = grid.clone();
        crossed[50] = px([0, 0, 0, 255]);
        // 20 grey columns: 39 changes along the row (none before the first pixel); the
        // differences from the row above change twice, at the crossed pixel, 0 - 200.
        assert_eq!(changes(&crossed), 39);
        let up: Vec<u32> = crossed
            .iter()
            .zip(&grid)
            .map(|(&r, &a)| up_word(r, a))
            .collect();
        assert_eq!(up[50], px([56, 56, 56, 0]));
        assert_eq!(changes(&up), 2);
        assert_eq!((changes(&[]), changes(&[7])), (0, 0));
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..10_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let (r, a) = ((state >> 32) as u32, state as u32);
            let bytes: Vec<u8> = (r.to_le_bytes().iter().zip(a.to_le_bytes()))
                .map(|(x, y)| x.wrapping_sub(y))
                .collect();
            assert_eq!(
                up_word(r, a).to_le_bytes().to_vec(),
                bytes,
                "{r:#x} - {a:#x}"
            );
        }
    }

    #[test]
    fn pixels_become_rgb_with_the_and_of_their_alpha() {
        for n in 0..9 {
            let src: Vec<u8> = (0..4 * n).map(|i| (i * 37 % 256) as u8 | 1).collect();
            let mut pixels = vec![0u32; n];
            copy_pixels(&src, &mut pixels);
            let mut dst = vec![0u8; 3 * n];
            let alpha = pixels_to_rgb(&pixels, &mut dst);
            let want: Vec<u8> = src.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
            assert_eq!(dst, want, "{n} pixels");
            let want_alpha = src.chunks(4).fold(255u8, |a, p| a & p[3]);
            assert_eq!(alpha, want_alpha, "{n} pixels");
        }
    }
}
