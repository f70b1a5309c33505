//! Thin strokes as the union of disc stamps along the curve.

use crate::render::raster::coverage::{FULL, MaskCanvas, TILE, table};

/// Thin-stroke chords longer than this (pixels) are filled as rectangles, not stamped.
const LONG_CHORD: f64 = 2.0;
/// Longest rectangle piece of a thin-stroke chord, pixels: its pixel box, walked whole,
/// stays small even for a diagonal chord.
const PIECE: f64 = 8.0;
/// How far each rectangle piece reaches into the next, pixels (more than the table's offset
/// step, so that no sample falls in a crack between them).
const OVERLAP: f64 = 1.0 / 64.0;

/// Sub-pixel positions of a disc stamp per axis (1/16 pixel).
const PHASES: usize = 16;
/// A phase of [`Discs`] not made yet.
const UNMADE: u64 = u64::MAX;

/// The sample masks of a disc of radius `r` at each of `PHASES x PHASES` sub-pixel
/// positions of its centre, made when first needed: a thin stroke is the union of such
/// discs along the curve.
///
/// Each phase keeps only a square of `pad` pixels a side from the corner of its non-empty
/// box (5 x 5 of the 7 x 7 sprite for a 3 px stroke; the box itself is 15.5 pixels on
/// average), row after row in one pool: a stamp reads a few cache lines, not a line for
/// each of its rows, and ORs the same number of masks every time, so its loops are the
/// same length from stamp to stamp (the padding ORs zeros).
pub(super) struct Discs {
    r: f64,
    /// The disc's pixels start `reach` pixels left of (above) its centre's pixel.
    reach: usize,
    side: usize,
    /// The side of every phase's square of masks: the most pixels a disc of radius `r` can
    /// touch along an axis, `ceil(2 r) + 1`.
    pad: usize,
    /// Per phase `py * PHASES + px`, once made ([`UNMADE`] before): where its masks start
    /// in `pool` (the high 32 bits), and the box `[x0, y0, x1, y1]` of its non-empty
    /// pixels (sprite pixels, a byte each): 8 bytes, so the 256 phases share 32 cache lines.
    phases: Vec<u64>,
    /// The masks of every phase made: `pad` rows of `pad` masks from its box's corner.
    pool: Vec<u64>,
}

/// One phase of a disc: the masks of the `pad x pad` square from its box's corner, row
/// after row, and the box `[x0, y0, x1, y1]` of its non-empty sprite pixels.
type DiscPhase<'a> = (&'a [u64], [usize; 4]);

impl Discs {
    fn new(r: f64) -> Discs {
        let reach = r.ceil() as usize + 1;
        let side = 2 * reach + 1;
        Discs {
            r,
            reach,
            side,
            pad: ((2.0 * r).ceil() as usize + 1).min(side),
            phases: vec![UNMADE; PHASES * PHASES],
            pool: Vec::new(),
        }
    }

    /// The masks of phase `(px, py)`: sample `k` of sprite pixel `(i, j)` is inside when
    /// it is within `r` of the centre `(reach + px / 16, reach + py / 16)` (pixel units from
    /// the sprite's corner).
    fn phase(&mut self, px: usize, py: usize) -> DiscPhase<'_> {
        let i = py * PHASES + px;
        if self.phases[i] == UNMADE {
            let (masks, bx) = self.sprite(px, py);
            let (side, pad) = (self.side, self.pad);
            let at = self.pool.len() as u64;
            for j in bx[1]..bx[1] + pad {
                for i in bx[0]..bx[0] + pad {
                    let inside = i < side && j < side;
                    self.pool.push(if inside { masks[j * side + i] } else { 0 });
                }
            }
            // A sprite is at most 2 * 4 + 1 = 9 pixels a side (radius 3) and the pool a
            // few thousand masks: both fit their fields.
            let b = bx.map(|v| v as u8);
            self.phases[i] = at << 32 | u64::from(u32::from_le_bytes(b));
        }
        let packed = self.phases[i];
        let at = (packed >> 32) as usize;
        let bx = (packed as u32).to_le_bytes().map(usize::from);
        (&self.pool[at..at + self.pad * self.pad], bx)
    }

    /// The whole `side x side` sprite of phase `(px, py)` and its non-empty box.
    fn sprite(&self, px: usize, py: usize) -> (Vec<u64>, [usize; 4]) {
        let (side, r) = (self.side, self.r);
        let c = [
            self.reach as f64 + px as f64 / PHASES as f64,
            self.reach as f64 + py as f64 / PHASES as f64,
        ];
        let mut masks = vec![0u64; side * side];
        let mut bx = [side, side, 0, 0];
        for j in 0..side {
            for i in 0..side {
                // The pixel square's nearest and farthest distances from the centre.
                let (x0, y0) = (i as f64, j as f64);
                let nx = c[0].clamp(x0, x0 + 1.0) - c[0];
                let ny = c[1].clamp(y0, y0 + 1.0) - c[1];
                if nx * nx + ny * ny > r * r {
                    continue;
                }
                let fx = (c[0] - x0).abs().max((c[0] - x0 - 1.0).abs());
                let fy = (c[1] - y0).abs().max((c[1] - y0 - 1.0).abs());
                let mask = if fx * fx + fy * fy <= r * r {
                    FULL
                } else {
                    // The samples from a table, the bits without branches.
                    let (ox, oy) = (x0 + 0.5 - c[0], y0 + 0.5 - c[1]);
                    SAMPLES.iter().enumerate().fold(0u64, |m, (k, &(sx, sy))| {
                        let (dx, dy) = (ox + sx, oy + sy);
                        m | (u64::from(dx * dx + dy * dy <= r * r) << k)
                    })
                };
                if mask != 0 {
                    masks[j * side + i] = mask;
                    bx = [
                        bx[0].min(i),
                        bx[1].min(j),
                        bx[2].max(i + 1),
                        bx[3].max(j + 1),
                    ];
                }
            }
        }
        if bx[0] >= bx[2] {
            // No pixel at all (a disc too small to hold a sample): an empty box.
            bx = [0, 0, 0, 0];
        }
        (masks, bx)
    }
}

/// The 64 samples relative to the pixel centre: the Hammersley points (as build.rs), sample
/// `k` at `((k + 1/2) / 64 - 1/2, (rev(k) + 1/2) / 64 - 1/2)`.
const SAMPLES: [(f64, f64); 64] = {
    let mut s = [(0.0, 0.0); 64];
    let mut k = 0;
    while k < 64 {
        let rev = (k as u32).reverse_bits() >> 26;
        s[k] = (
            (k as f64 + 0.5) / 64.0 - 0.5,
            (rev as f64 + 0.5) / 64.0 - 0.5,
        );
        k += 1;
    }
    s
};

impl MaskCanvas {
    /// ORs the disc of `discs` centred on `(cx, cy)` (pixels), its centre kept to 1/16 pixel.
    #[inline]
    fn stamp(&mut self, discs: &mut Discs, cx: f64, cy: f64) {
        let (qx, qy) = (cx * PHASES as f64 + 0.5, cy * PHASES as f64 + 0.5);
        if !(qx >= 0.0 && qy >= 0.0 && qx < 1e15 && qy < 1e15) {
            return;
        }
        let (qx, qy) = (qx as usize, qy as usize);
        let (ix, iy) = (qx / PHASES, qy / PHASES);
        let reach = discs.reach;
        if !self
            .share
            .owns_any(iy as f64 - reach as f64, (iy + reach) as f64)
        {
            return;
        }
        let pad = discs.pad;
        let (masks, bx) = discs.phase(qx % PHASES, qy % PHASES);
        // Image pixels of the disc's box (wrapping below 0 makes them huge, hence out).
        let (x0, y0) = (
            (ix + bx[0]).wrapping_sub(reach),
            (iy + bx[1]).wrapping_sub(reach),
        );
        let (x1, y1) = (
            (ix + bx[2]).wrapping_sub(reach),
            (iy + bx[3]).wrapping_sub(reach),
        );
        if x1 <= self.width
            && y1 <= self.height
            && x0 < x1
            && y0 < y1
            && x0 % TILE + pad <= TILE
            && y0 % TILE + pad <= TILE
            && self.share.owns(y0)
        {
            // The common case: the phase's whole square in one tile (its padding, past the
            // box, ORs zeros, which changes nothing whatever pixel it falls on).
            let tile = self.tile_mut(x0, y0);
            let corner = (y0 % TILE) * TILE + x0 % TILE;
            for (j, src) in masks.chunks_exact(pad).enumerate() {
                let at = corner + j * TILE;
                for (d, m) in tile[at..at + pad].iter_mut().zip(src) {
                    *d |= *m;
                }
            }
            return;
        }
        // Across tiles (or the image's edge): the box clipped to the image, in pieces of
        // one tile each, every piece's rows ORed whole.
        let (ox, oy) = (ix as i64 - reach as i64, iy as i64 - reach as i64);
        let clip = |lo: usize, hi: usize, o: i64, n: usize| {
            let lo = (o + lo as i64).clamp(0, n as i64) as usize;
            let hi = (o + hi as i64).clamp(0, n as i64) as usize;
            (lo, hi)
        };
        let (xa, xb) = clip(bx[0], bx[2], ox, self.width);
        let (ya, yb) = clip(bx[1], bx[3], oy, self.height);
        let mut y = ya;
        while y < yb {
            let y_end = ((y / TILE + 1) * TILE).min(yb);
            // A band is a whole number of tile rows: one owner for all of these rows.
            if self.share.owns(y) {
                let mut x = xa;
                while x < xb {
                    let x_end = ((x / TILE + 1) * TILE).min(xb);
                    let tile = self.tile_mut(x, y);
                    // Box column and row of the piece's first pixel.
                    let i0 = (x as i64 - ox) as usize - bx[0];
                    for row in y..y_end {
                        let j = (row as i64 - oy) as usize - bx[1];
                        let src = &masks[j * pad + i0..j * pad + i0 + (x_end - x)];
                        let at = (row % TILE) * TILE + x % TILE;
                        for (d, m) in tile[at..at + src.len()].iter_mut().zip(src) {
                            *d |= *m;
                        }
                    }
                    x = x_end;
                }
            }
            y = y_end;
        }
    }

    /// A thin stroke as disc stamps: at every vertex and along each chord every `spacing`
    /// pixels, where the scallops between neighbouring discs, `spacing^2 / (8 r)` deep, stay
    /// within 1/32 pixel (half a sample's share of a pixel's width).
    pub(super) fn stamp_polyline(&mut self, pts: &[[f64; 2]], r: f64, closed: bool) {
        let mut discs = match self.discs.take() {
            Some(d) if d.r == r => d,
            _ => Discs::new(r),
        };
        let spacing = (8.0 * r / 32.0).sqrt();
        let table = table();
        self.stamp(&mut discs, pts[0][0], pts[0][1]);
        let n = pts.len();
        let chords = if closed && n > 2 { n } else { n - 1 };
        for i in 0..chords {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            // Another worker's rows only: nothing to draw here.
            if !self
                .share
                .owns_any(a[1].min(b[1]) - r - 1.0, a[1].max(b[1]) + r + 1.0)
            {
                continue;
            }
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = (dx * dx + dy * dy).sqrt();
            if len > LONG_CHORD {
                // A long chord: its rectangle, in pieces whose pixel boxes stay small, each
                // reaching `OVERLAP` into the next so no sample falls between them; the
                // disc at its end makes the join or the cap.
                let pieces = ((len / PIECE).ceil() as usize).min(1 << 20);
                let (ux, uy) = (dx / len, dy / len);
                let step = 1.0 / pieces as f64;
                for k in 0..pieces {
                    let (f0, f1) = (k as f64 * step, (k + 1) as f64 * step);
                    let p = [a[0] + f0 * dx, a[1] + f0 * dy];
                    let q = [a[0] + f1 * dx + OVERLAP * ux, a[1] + f1 * dy + OVERLAP * uy];
                    self.chord(table, p, q, r);
                }
                self.stamp(&mut discs, b[0], b[1]);
                continue;
            }
            let steps = ((len / spacing) as usize + 1).min(1 << 20);
            let inv = 1.0 / steps as f64;
            for k in 1..=steps {
                let f = k as f64 * inv;
                self.stamp(&mut discs, a[0] + f * dx, a[1] + f * dy);
            }
        }
        self.discs = Some(discs);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every phase's box fits the square kept for it, at every thin radius, and the square
    /// holds the box's masks where the sprite has them.
    #[test]
    fn every_phase_fits_its_square() {
        for k in 1..=60 {
            let mut discs = Discs::new(f64::from(k) * 0.05);
            let pad = discs.pad;
            for (px, py) in (0..PHASES).flat_map(|y| (0..PHASES).map(move |x| (x, y))) {
                let (whole, _) = discs.sprite(px, py);
                let side = discs.side;
                let (square, bx) = discs.phase(px, py);
                assert!(
                    bx[2] - bx[0] <= pad && bx[3] - bx[1] <= pad,
                    "r {k}/20 {bx:?}"
                );
                for j in 0..side {
                    for i in 0..side {
                        let kept = (i >= bx[0] && i < bx[0] + pad && j >= bx[1] && j < bx[1] + pad)
                            .then(|| square[(j - bx[1]) * pad + i - bx[0]]);
                        assert_eq!(
                            kept.unwrap_or(0),
                            whole[j * side + i],
                            "r {k}/20 ({i}, {j})"
                        );
                    }
                }
            }
        }
    }

    /// Stamps across tiles' edges and off every side of the image OR the same masks as
    /// stamping each pixel on its own.
    #[test]
    fn stamps_across_tiles_and_edges_match_pixel_by_pixel() {
        let (w, h) = (70usize, 45usize);
        let mut canvas = MaskCanvas::new(w as u32, h as u32);
        let mut discs = Discs::new(2.5);
        let mut want = vec![0u64; w * h];
        let mut unit = crate::test_util::uniform(3);
        let mut next = move |m: f64| unit() * m;
        for k in 0..400 {
            // Near the tiles' edges (x 32 and 64, y 32) and the image's, half of them.
            let (cx, cy) = if k % 2 == 0 {
                (
                    [-2.0, 32.0, 64.0, 71.0][k / 2 % 4] + next(4.0) - 2.0,
                    next(50.0) - 2.5,
                )
            } else {
                (
                    next(76.0) - 3.0,
                    [-2.0, 32.0, 46.0][k / 2 % 3] + next(4.0) - 2.0,
                )
            };
            canvas.stamp(&mut discs, cx, cy);
            // Centres more than 1/32 px above the top or left of the left edge are not
            // drawn, though their discs reach into the image (as `stamp` does).
            let (fx, fy) = (cx * 16.0 + 0.5, cy * 16.0 + 0.5);
            if fx < 0.0 || fy < 0.0 {
                continue;
            }
            let (qx, qy) = (fx as i64, fy as i64);
            let reach = discs.reach as i64;
            let side = discs.side;
            // The whole sprite, made afresh: the pool's boxes are what is checked.
            let (masks, _) = discs.sprite((qx % 16) as usize, (qy % 16) as usize);
            for j in 0..side {
                for i in 0..side {
                    let (x, y) = (qx / 16 + i as i64 - reach, qy / 16 + j as i64 - reach);
                    if (0..w as i64).contains(&x) && (0..h as i64).contains(&y) {
                        want[y as usize * w + x as usize] |= masks[j * side + i];
                    }
                }
            }
        }
        for y in 0..h {
            for x in 0..w {
                assert_eq!(
                    canvas.samples(x, y),
                    want[y * w + x].count_ones(),
                    "pixel ({x}, {y})"
                );
            }
        }
    }
}
