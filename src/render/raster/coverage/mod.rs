//! The curve rasteriser: strokes of long polylines with the coverage of the union of their
//! pieces, composited once per curve.
//!
//! # Coverage model
//!
//! A stroke of half-width `r` along a polyline is the set of points within `r` of it: the
//! union of one rectangle per chord (`|dn| <= r`, `0 <= dt <= L` in the chord's frame) and,
//! at every vertex, the circular sector that fills the gap on the outer side of the bend
//! (round joins), with half discs at the two ends (round caps). A pixel's coverage is the
//! fraction of that union over the pixel's square.
//!
//! It is measured on 64 sample points per pixel, the Hammersley points
//! `((i + 1/2) / 64, (rev(i) + 1/2) / 64)` (a (0,6,2)-net: every elementary box of area 1/64
//! of the pixel holds exactly one sample). Each piece is an intersection of half-planes, and
//! the samples of a pixel on the inner side of a line come from a table (built by build.rs)
//! indexed by the line's direction (256 steps) and its offset from the pixel centre (1/128
//! pixel steps): a piece gives a 64-bit mask per pixel in a few operations, pixels well
//! inside a piece get the full mask without a lookup. The union is the bitwise OR of the
//! masks, so overlapping pieces and separate passes of the curve never count twice and never
//! under-count (unlike a maximum of per-piece coverages); the curve is composited once with
//! its colour, so a translucent stroke has no darker joins.
//!
//! Strokes up to 6 pixels wide (half-width up to 3) are built from disc stamps instead:
//! discs of radius `r` at every vertex and every `sqrt(r / 4)` pixels along each chord,
//! whose union differs from the stroke by scallops at most 1/32 pixel deep; each disc is an
//! OR of masks computed once per 1/16-pixel position of its centre.
//!
//! # Error bound
//!
//! Against the exact area: the offset table adds at most 1/256 pixel of edge position, the
//! direction table moves samples by at most 0.009 pixel, each arc of a join or cap is a fan
//! of triangles of the sector's area whose chords stray from the arc by at most
//! `r (1 - cos(D/2))` with `D` chosen so that each triangle's lens is below 1/512 pixel², and
//! 64 samples resolve an edge to about 1/64 of the pixel. Measured against 16 x 16
//! supersampling of the exact union (tests in this module and `tests/render_quality.rs`):
//! mean absolute error near the stroke below 0.02, largest error below 0.2 (tiny-skia's own
//! anti-aliasing quantizes coverage in steps of 1/4 and is off by up to 0.4 on the same cases).
//!
//! # Limits
//!
//! Half-widths up to [`MAX_RADIUS`] pixels; thicker strokes are left to tiny-skia. No dashes.

use super::bands::{BAND_ROWS, Bands, Share};
use super::blend;
use crate::paint::Color;

/// Directions in the half-plane table, over the full turn.
const ANGLES: usize = 256;
/// Offsets in the half-plane table.
const OFFSETS: usize = 184;
/// Offsets span `[-DMAX, DMAX]` pixels; every sample is nearer than this to the centre.
const DMAX: f64 = 92.0 / 128.0;
/// Every sample.
const FULL: u64 = u64::MAX;
/// Tiles of the mask buffer are `TILE x TILE` pixels (a band of rows of the image is a
/// whole number of rows of tiles).
const TILE: usize = 32;
const _: () = assert!(BAND_ROWS.is_multiple_of(TILE));
/// Largest half-width drawn here, pixels.
pub(super) const MAX_RADIUS: f64 = 16.0;
/// Largest area lost between an arc and its chord in a join or cap, pixels².
const ARC_LENS: f64 = 1.0 / 512.0;

mod discs;

use discs::Discs;

include!(concat!(env!("OUT_DIR"), "/coverage_lut.rs"));

/// Entries per table row: no sample, the offset bins, every sample.
const ROW: usize = OFFSETS + 2;

/// The half-plane table: row `a` (`a * ROW`) holds, for the direction `u(a)` at angle
/// `2 pi a / ANGLES`, first the empty mask, then for each offset bin `k` the mask of the
/// samples `s` (relative to the pixel centre) with `s . u(a) <= d_k` (`d_k` the middle of the
/// bin), then the full mask: an offset is looked up with a clamp and no branch.
fn table() -> &'static [u64] {
    &TABLE
}

/// Row `row` of the table (its first entry's index) as an array, so that a clamped index
/// needs no bounds check.
#[inline]
fn row_slice(table: &'static [u64], row: usize) -> &'static [u64; ROW] {
    table
        .get(row..row + ROW)
        .and_then(|r| r.try_into().ok())
        .unwrap_or_else(full_row)
}

/// A row whose every entry is the full mask (for the unused edges of a piece).
#[inline]
fn full_row() -> &'static [u64; ROW] {
    static FULL_ROW: [u64; ROW] = [FULL; ROW];
    &FULL_ROW
}

/// The table row of the direction `(x, y)` (a unit vector).
#[inline]
fn row_of(x: f64, y: f64) -> usize {
    row_at(fast_angle(x, y))
}

/// The table row of the direction at angle `a` (radians, any value).
#[inline]
fn row_at(a: f64) -> usize {
    // Nearest step, without libm (no rounding instruction in the baseline x86-64 target).
    let steps = a * (ANGLES as f64 / std::f64::consts::TAU) + 0.5 + 1024.0 * ANGLES as f64;
    ((steps as i64) as usize % ANGLES) * ROW
}

/// `atan2(y, x)` within 0.005 radian (a fifth of a table step): octant reduction and
/// `atan z ~ z (pi/4 + 0.273 (1 - |z|))` (Rajan et al. 2006), with no libm call.
#[inline]
fn fast_angle(x: f64, y: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let (ax, ay) = (x.abs(), y.abs());
    if ax == 0.0 && ay == 0.0 {
        return 0.0;
    }
    let (z, swap) = if ay > ax {
        (ax / ay, true)
    } else {
        (ay / ax, false)
    };
    let mut a = z * (FRAC_PI_4 + 0.273 * (1.0 - z));
    if swap {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    if y < 0.0 { -a } else { a }
}

/// A line of a convex piece: samples with `s . u <= offset - (c . u)` are inside, for
/// pixel centre `c`.
#[derive(Clone, Copy, Debug)]
struct Edge {
    ux: f64,
    uy: f64,
    offset: f64,
    row: usize,
}

impl Edge {
    /// The half-plane `p . u <= offset` (u a unit vector) whose table row is `row`.
    #[inline]
    fn with_row(ux: f64, uy: f64, offset: f64, row: usize) -> Edge {
        Edge {
            ux,
            uy,
            offset,
            row,
        }
    }

    /// The half-plane `p . u <= offset` (u a unit vector).
    fn new(ux: f64, uy: f64, offset: f64) -> Edge {
        Edge::with_row(ux, uy, offset, row_of(ux, uy))
    }

    /// Signed room at pixel centre `(cx, cy)`: positive inside.
    #[inline(always)]
    fn room(&self, cx: f64, cy: f64) -> f64 {
        self.offset - (cx * self.ux + cy * self.uy)
    }
}

/// How far past a chord rectangle's box (pixels) a row or column of pixels can hold a
/// sample of its masks: a pixel's samples lie 1/128 to 127/128 pixel from its sides, and
/// the tables move each edge by at most 1/256 pixel (offset bins) plus 0.009 pixel
/// (directions), so the masks stay within 0.018 pixel of the box at its right-angled
/// corners. Rows and columns whose samples all lie more than 1/16 pixel past the box are
/// not walked: `floor(b - CHORD_REACH)` is the first pixel with a sample above
/// `b - 1/16`. (A sector's thin triangles have sharp corners, which the tables can move
/// much further; they keep [`DMAX`].)
const CHORD_REACH: f64 = 1.0 / 16.0 - 1.0 / 128.0;

/// Largest half-width stroked with disc stamps; thicker strokes are chords and wedges.
const STAMP_RADIUS: f64 = 3.0;

/// Per-pixel sample masks of one curve, in tiles allocated where the curve goes.
pub(super) struct MaskCanvas {
    width: usize,
    height: usize,
    tiles_x: usize,
    /// Index into the pool of each tile, or `u32::MAX`.
    index: Vec<u32>,
    /// The pool of tiles: slabs of [`SLAB_TILES`] tiles (2 MiB), each one huge page when
    /// the system offers them (a fresh 8 KiB tile would otherwise cost two page faults and
    /// a clearing pass).
    slabs: Vec<Slab>,
    /// Tiles of the pool in use (the rest are spare, zeroed).
    used: usize,
    /// Tile numbers in use, in the order they were first touched.
    touched: Vec<u32>,
    /// Disc stamps of the last thin radius used.
    discs: Option<Discs>,
    /// The rows drawn: the others are another worker's.
    share: Share,
}

impl MaskCanvas {
    /// A canvas of the whole image.
    #[cfg(test)]
    pub(super) fn new(width: u32, height: u32) -> MaskCanvas {
        MaskCanvas::with_share(width, height, Share::ALL)
    }

    /// A canvas that draws only the rows of `share`.
    pub(super) fn with_share(width: u32, height: u32, share: Share) -> MaskCanvas {
        let (width, height) = (width as usize, height as usize);
        let tiles_x = width.div_ceil(TILE);
        let tiles_y = height.div_ceil(TILE);
        MaskCanvas {
            width,
            height,
            tiles_x,
            index: vec![u32::MAX; tiles_x * tiles_y],
            slabs: Vec::new(),
            used: 0,
            touched: Vec::new(),
            discs: None,
            share,
        }
    }

    /// The masks of the tile holding pixel `(x, y)`, made when first touched.
    #[inline(always)]
    fn tile_mut(&mut self, x: usize, y: usize) -> &mut [u64; TILE * TILE] {
        let t = (y / TILE) * self.tiles_x + x / TILE;
        let mut i = self.index[t];
        if i == u32::MAX {
            if self.used == self.slabs.len() * SLAB_TILES {
                self.slabs.push(Slab::new());
            }
            i = self.used as u32;
            self.used += 1;
            self.index[t] = i;
            self.touched.push(t as u32);
        }
        pool_tile(&mut self.slabs, i as usize)
    }

    /// Adds a convex piece (the intersection of `edges`, at most four) within its box
    /// `bx` (`[left, top, right, bottom]`, pixels) widened by `reach`: [`DMAX`], every
    /// sample's distance from its pixel's centre, or [`CHORD_REACH`] for a chord's
    /// rectangle, whose masks do not stray past its box. Each row's span inside the edges
    /// is walked, each edge's room stepped in fixed point (1/65536 pixel) with integer adds
    /// only, from the corner of the box widened by [`DMAX`] whatever `reach` is (so the
    /// rooms round the same); the table index is `room * 128 + DMAX * 128 + 1`, clamped to
    /// the row.
    fn fill_convex(&mut self, table: &'static [u64], edges: &[Edge], bx: [f64; 4], reach: f64) {
        const ONE: f64 = 65536.0;
        const BIAS: i64 = (DMAX * ONE) as i64;
        // Truncation of non-negative values is the floor (no libm call).
        let floor = |v: f64| v.max(0.0) as usize;
        // The rooms are stepped from the corner of the box widened by DMAX, whatever the
        // reach: where they start sets how they round.
        let x0 = floor(bx[0] - DMAX);
        let y0 = floor(bx[1] - DMAX);
        let x1 = (floor(bx[2] + DMAX) + 1).min(self.width);
        // The pixels walked: the box widened by `reach`.
        let (wx0, wx1) = (floor(bx[0] - reach).max(x0), floor(bx[2] + reach) + 1);
        let wy0 = floor(bx[1] - reach).max(y0);
        let y1 = (floor(bx[3] + reach) + 1).min(self.height);
        if x0 >= x1 || wy0 >= y1 || !self.share.owns_any(wy0 as f64, (y1 - 1) as f64) {
            return;
        }
        let (cx0, cy0) = (x0 as f64 + 0.5, y0 as f64 + 0.5);
        let mut start = [i64::MAX / 4; 4];
        let mut dx = [0i64; 4];
        let mut dy = [0i64; 4];
        let mut rows: [&[u64; ROW]; 4] = [full_row(); 4];
        for (k, e) in edges.iter().take(4).enumerate() {
            start[k] = (e.room(cx0, cy0) * ONE) as i64 + BIAS;
            dx[k] = (e.ux * ONE) as i64;
            dy[k] = (e.uy * ONE) as i64;
            rows[k] = row_slice(table, e.row);
        }
        // The slopes' reciprocals once a piece: the spans then need no integer division.
        let inv = dx.map(|d| if d == 0 { 0.0 } else { 1.0 / d as f64 });
        let idx = |room: i64| ((room >> 9) + 1).clamp(0, ROW as i64 - 1) as usize;
        for k in 0..4 {
            start[k] -= dy[k] * (wy0 - y0) as i64;
        }
        for y in wy0..y1 {
            if !self.share.owns(y) {
                for k in 0..4 {
                    start[k] -= dy[k];
                }
                continue;
            }
            let tile_row = (y % TILE) * TILE;
            // Only the row's span inside every edge (room >= 0, where the mask can be other
            // than the empty one) is walked: the pixels left out would OR in nothing.
            let (lo, hi) = super::span::span(&start, &dx, &inv, x0, x1);
            let (lo, hi) = (lo.max(wx0), hi.min(wx1));
            let mut room = start;
            for k in 0..4 {
                room[k] -= dx[k] * (lo - x0) as i64;
            }
            let mut x = lo;
            while x < hi {
                // One tile at a time: its memory is found once.
                let tile_end = ((x / TILE + 1) * TILE).min(hi);
                let tile = self.tile_mut(x, y);
                for xi in x..tile_end {
                    let mask = rows[0][idx(room[0])]
                        & rows[1][idx(room[1])]
                        & rows[2][idx(room[2])]
                        & rows[3][idx(room[3])];
                    tile[tile_row + xi % TILE] |= mask;
                    for k in 0..4 {
                        room[k] -= dx[k];
                    }
                }
                x = tile_end;
            }
            for k in 0..4 {
                start[k] -= dy[k];
            }
        }
    }

    /// The rectangle of chord `a`-`b` (length > 0) at half-width `r`.
    fn chord(&mut self, table: &'static [u64], a: [f64; 2], b: [f64; 2], r: f64) {
        self.chord_reaching(table, a, b, r, CHORD_REACH);
    }

    /// [`MaskCanvas::chord`], walking its box widened by `reach` (tests compare
    /// [`CHORD_REACH`] with [`DMAX`]).
    #[inline(always)]
    fn chord_reaching(
        &mut self,
        table: &'static [u64],
        a: [f64; 2],
        b: [f64; 2],
        r: f64,
        reach: f64,
    ) {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        let (tx, ty) = (dx / len, dy / len);
        let (nx, ny) = (-ty, tx);
        let an = a[0] * nx + a[1] * ny;
        let at = a[0] * tx + a[1] * ty;
        // One angle gives the four rows: n is t turned by a quarter.
        let quarter = (ANGLES / 4) * ROW;
        let t_row = row_of(tx, ty);
        let turn = |k: usize| (t_row + k * quarter) % (ANGLES * ROW);
        let edges = [
            Edge::with_row(nx, ny, an + r, turn(1)),
            Edge::with_row(-nx, -ny, -an + r, turn(3)),
            Edge::with_row(-tx, -ty, -at, turn(2)),
            Edge::with_row(tx, ty, at + len, turn(0)),
        ];
        let (ex, ey) = (r * nx.abs(), r * ny.abs());
        let bx = [
            a[0].min(b[0]) - ex,
            a[1].min(b[1]) - ey,
            a[0].max(b[0]) + ex,
            a[1].max(b[1]) + ey,
        ];
        self.fill_convex(table, &edges, bx, reach);
    }

    /// The sector of radius `r` around `v` from direction angle `from` turning by `sweep`
    /// (radians, either sign), as a fan of triangles of the sector's area (their outer
    /// corners at `r sqrt(D / sin D)`), each losing less than [`ARC_LENS`] to its arc.
    fn sector(&mut self, table: &'static [u64], v: [f64; 2], r: f64, from: f64, sweep: f64) {
        if sweep.abs() < 1e-9 {
            return;
        }
        // r^2 (D - sin D) / 2 ~ r^2 D^3 / 12 <= ARC_LENS.
        let d_max = (12.0 * ARC_LENS / (r * r))
            .cbrt()
            .min(std::f64::consts::FRAC_PI_4);
        let pieces = (sweep.abs() / d_max).ceil().max(1.0) as usize;
        let d = sweep / pieces as f64;
        let reach = r * (d.abs() / d.abs().sin()).sqrt();
        let (mut s0, mut c0) = from.sin_cos();
        let (sd, cd) = d.sin_cos();
        for _ in 0..pieces {
            // The next direction by rotation: one sin_cos per sector.
            let (s1, c1) = (s0 * cd + c0 * sd, c0 * cd - s0 * sd);
            let p = [v[0] + reach * c0, v[1] + reach * s0];
            let q = [v[0] + reach * c1, v[1] + reach * s1];
            self.triangle(table, v, p, q);
            (s0, c0) = (s1, c1);
        }
    }

    /// The triangle `a b c` (either orientation).
    fn triangle(&mut self, table: &'static [u64], a: [f64; 2], b: [f64; 2], c: [f64; 2]) {
        let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if cross.abs() < 1e-12 {
            return;
        }
        let pts = if cross > 0.0 { [a, b, c] } else { [a, c, b] };
        let mut edges = [Edge::new(1.0, 0.0, 0.0); 3];
        for k in 0..3 {
            let (p, q) = (pts[k], pts[(k + 1) % 3]);
            let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
            let l = (ex * ex + ey * ey).sqrt();
            // Outward normal of a counter-clockwise (in y-down pixels: clockwise on screen)
            // edge; inside is `x . n <= p . n`.
            let (nx, ny) = (ey / l, -ex / l);
            edges[k] = Edge::new(nx, ny, p[0] * nx + p[1] * ny);
        }
        let bx = [
            a[0].min(b[0]).min(c[0]),
            a[1].min(b[1]).min(c[1]),
            a[0].max(b[0]).max(c[0]),
            a[1].max(b[1]).max(c[1]),
        ];
        self.fill_convex(table, &edges, bx, DMAX);
    }

    /// Strokes a polyline (pixels) at half-width `r`: chords, round joins and round caps
    /// (a closed loop joins its ends). A single point is a dot.
    pub(super) fn stroke(&mut self, path: &[[f64; 2]], r: f64, closed: bool) {
        let table = table();
        // Vertices that make a step (repeated points carry no direction): the path itself
        // when it has none (the rule), else a cleaned copy.
        let steps = |p: &[f64; 2], q: &[f64; 2]| (q[0] - p[0]).abs() + (q[1] - p[1]).abs() > 1e-9;
        let finite = |p: &[f64; 2]| p[0].is_finite() && p[1].is_finite();
        let clean = path.iter().all(finite) && path.windows(2).all(|w| steps(&w[0], &w[1]));
        let cleaned: Vec<[f64; 2]>;
        let mut pts: &[[f64; 2]] = if clean {
            path
        } else {
            let mut v: Vec<[f64; 2]> = Vec::with_capacity(path.len());
            for p in path.iter().filter(|p| finite(p)) {
                if v.last().is_none_or(|q| steps(q, p)) {
                    v.push(*p);
                }
            }
            cleaned = v;
            &cleaned
        };
        if closed && pts.len() > 2 && pts[0] == pts[pts.len() - 1] {
            pts = &pts[..pts.len() - 1];
        }
        let n = pts.len();
        if n == 0 {
            return;
        }
        if r <= STAMP_RADIUS {
            self.stamp_polyline(pts, r, closed);
            return;
        }
        if n == 1 {
            self.sector(table, pts[0], r, 0.0, std::f64::consts::TAU);
            return;
        }
        let chords = if closed && n > 2 { n } else { n - 1 };
        let dir = |i: usize| {
            let (a, b) = (pts[i % n], pts[(i + 1) % n]);
            (b[1] - a[1]).atan2(b[0] - a[0])
        };
        // Chord directions once (each serves two joins).
        for i in 0..chords {
            self.chord(table, pts[i], pts[(i + 1) % n], r);
        }
        // Joins: the sector between the two chords' normals on the outer side of the bend.
        let joins = if closed && n > 2 { 0..n } else { 1..n - 1 };
        for j in joins {
            let (before, after) = (dir((j + chords - 1) % chords), dir(j % chords));
            let turn = wrap(after - before);
            if turn.abs() < 1e-12 {
                continue;
            }
            // Turning towards +angle (y down: clockwise on screen), the outer side is the
            // one at -90 degrees from the direction.
            let side = if turn > 0.0 {
                -std::f64::consts::FRAC_PI_2
            } else {
                std::f64::consts::FRAC_PI_2
            };
            self.sector(table, pts[j], r, before + side, turn);
        }
        if !(closed && n > 2) {
            let (first, last) = (dir(0), dir(n - 2));
            let half = std::f64::consts::PI;
            self.sector(table, pts[0], r, first + std::f64::consts::FRAC_PI_2, half);
            self.sector(
                table,
                pts[n - 1],
                r,
                last - std::f64::consts::FRAC_PI_2,
                half,
            );
        }
    }

    /// The coverage of pixel `(x, y)`, 0 to 64 samples.
    #[cfg(test)]
    pub(super) fn samples(&self, x: usize, y: usize) -> u32 {
        let t = (y / TILE) * self.tiles_x + x / TILE;
        match self.index[t] {
            u32::MAX => 0,
            i => {
                let i = i as usize;
                self.slabs[i / SLAB_TILES].tile_ref(i % SLAB_TILES)[(y % TILE) * TILE + x % TILE]
                    .count_ones()
            }
        }
    }

    /// Composites the strokes so far with `color` onto premultiplied RGBA `pixels` (source
    /// over; the rows of this canvas's share), clipped to the rectangle `clip`
    /// `[left, top, right, bottom]` when given (its coverage of each pixel multiplies the
    /// stroke's), then forgets them.
    pub(super) fn composite(
        &mut self,
        pixels: &mut Bands<'_>,
        color: Color,
        clip: Option<[f64; 4]>,
    ) {
        let a = u32::from(color.a);
        // The colour at full alpha; `scale` premultiplies it by a pixel's alpha.
        let opaque = u32::from_le_bytes([color.r, color.g, color.b, 255]);
        let cover_1d = |lo: f64, hi: f64, p: usize| -> f64 {
            let (p0, p1) = (p as f64, p as f64 + 1.0);
            (p1.min(hi) - p0.max(lo)).clamp(0.0, 1.0)
        };
        let touched = std::mem::take(&mut self.touched);
        for &t in &touched {
            let t = t as usize;
            let i = self.index[t] as usize;
            self.index[t] = u32::MAX;
            let (tx, ty) = ((t % self.tiles_x) * TILE, (t / self.tiles_x) * TILE);
            let tile = pool_tile(&mut self.slabs, i);
            for dy in 0..TILE.min(self.height - ty) {
                let y = ty + dy;
                let fy = clip.map_or(1.0, |c| cover_1d(c[1], c[3], y));
                let row = match pixels.row_mut(y) {
                    Some(row) if fy != 0.0 => row,
                    // Not drawn (clipped, or another worker's row, which this canvas never
                    // marks): the tile row is left clear for the next curve.
                    _ => {
                        tile[dy * TILE..(dy + 1) * TILE].fill(0);
                        continue;
                    }
                };
                let masks = &mut tile[dy * TILE..dy * TILE + TILE.min(self.width - tx)];
                // A row the strokes missed (most of a tile's, along a thin curve) is passed
                // over in one test of its words.
                if masks.iter().fold(0, |a, &m| a | m) == 0 {
                    continue;
                }
                // The row's sample counts in a loop of their own, which the compiler turns
                // into two-lane bit counts (the baseline x86-64 has no popcnt instruction).
                let mut counts = [0u32; TILE];
                for (c, m) in counts.iter_mut().zip(masks.iter()) {
                    *c = m.count_ones();
                }
                masks.fill(0);
                for (dx, &cov) in counts[..masks.len()].iter().enumerate() {
                    if cov == 0 {
                        continue;
                    }
                    let x = tx + dx;
                    let mut cov = cov;
                    if let Some(c) = clip {
                        let f = fy * cover_1d(c[0], c[2], x);
                        cov = (f64::from(cov) * f).round() as u32;
                        if cov == 0 {
                            continue;
                        }
                    }
                    // alpha = a * cov / 64, straight colour premultiplied by it.
                    let alpha = (a * cov + 32) >> 6;
                    if alpha == 255 {
                        blend::store(row, x, opaque);
                        continue;
                    }
                    let src = blend::scale(opaque, alpha);
                    blend::store(row, x, blend::over(src, blend::load(row, x)));
                }
            }
            // Any rows past the image (the last tiles) are zero already.
        }
        self.used = 0;
        self.touched = touched;
        self.touched.clear();
    }
}

/// Tiles per slab of the pool: 2 MiB, one huge page.
const SLAB_TILES: usize = 256;

/// Tile `i` of the pool.
#[inline(always)]
fn pool_tile(slabs: &mut [Slab], i: usize) -> &mut [u64; TILE * TILE] {
    slabs[i / SLAB_TILES].tile(i % SLAB_TILES)
}

/// [`SLAB_TILES`] zeroed tiles: a huge-page map where the system gives one, else the heap.
enum Slab {
    Mapped { map: memmap2::MmapMut, start: usize },
    Heap(Box<[[u64; TILE * TILE]]>),
}

impl Slab {
    fn new() -> Slab {
        const BYTES: usize = SLAB_TILES * TILE * TILE * 8;
        if let Some((map, start)) = crate::util::memory::huge_map(BYTES)
            && bytemuck::try_cast_slice::<u8, u64>(&map[start..start + BYTES]).is_ok()
        {
            return Slab::Mapped { map, start };
        }
        Slab::Heap(vec![[0; TILE * TILE]; SLAB_TILES].into_boxed_slice())
    }

    #[inline(always)]
    fn tile(&mut self, k: usize) -> &mut [u64; TILE * TILE] {
        const TILE_BYTES: usize = TILE * TILE * 8;
        match self {
            Slab::Heap(tiles) => &mut tiles[k],
            Slab::Mapped { map, start } => {
                let at = *start + k * TILE_BYTES;
                // Aligned and in bounds: checked when the slab was made.
                bytemuck::from_bytes_mut(&mut map[at..at + TILE_BYTES])
            }
        }
    }

    #[cfg(test)]
    fn tile_ref(&self, k: usize) -> &[u64; TILE * TILE] {
        const TILE_BYTES: usize = TILE * TILE * 8;
        match self {
            Slab::Heap(tiles) => &tiles[k],
            Slab::Mapped { map, start } => {
                let at = *start + k * TILE_BYTES;
                bytemuck::from_bytes(&map[at..at + TILE_BYTES])
            }
        }
    }
}

/// An angle in (-pi, pi].
fn wrap(a: f64) -> f64 {
    let t = a.rem_euclid(std::f64::consts::TAU);
    if t > std::f64::consts::PI {
        t - std::f64::consts::TAU
    } else {
        t
    }
}

#[cfg(test)]
pub(crate) mod tests;
