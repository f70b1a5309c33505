//! Markers drawn by stamping pre-rendered sprites.
//!
//! Every distinct marker (shape, size, colours) is rendered once per sub-pixel phase
//! (a 4 x 4 grid, so positions are kept to 1/8 pixel) into a small premultiplied sprite,
//! then composited source-over at each point. A figure of a million points draws its
//! markers in a fraction of a second instead of filling a million paths.

use tiny_skia::{FillRule, Mask, Paint, Pixmap, PixmapMut, Stroke, Transform};

use super::bands::{BAND_ROWS, Bands, Share};
use super::blend;
use super::marker::{MarkerPaint, marker_path};
use crate::paint::{Color, MarkerShape};

/// Sub-pixel phases per axis.
const PHASES: usize = 4;

/// Largest marker drawn from sprites, pixels; bigger ones (few, since they must fit the
/// image) are filled as paths, so no sprite ever takes more than a few hundred kilobytes.
pub(super) const SPRITE_MAX: f64 = 96.0;

/// What makes two markers look the same.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct MarkerKey {
    pub shape: MarkerShape,
    /// `f64::to_bits` of the size in pixels.
    pub size: u64,
    pub fill: Color,
    pub outline: Option<Color>,
}

struct Sprites {
    /// Side of every sprite, pixels.
    side: usize,
    /// Offset of the marker centre from the sprite's top-left corner at phase 0.
    centre: f64,
    /// Premultiplied RGBA8 of each phase `py * PHASES + px`.
    phases: Vec<Vec<[u8; 4]>>,
    /// Per phase and row, a bit per pixel that is not transparent (sprites up to 64 wide).
    rows: Vec<Vec<u64>>,
    /// Per phase and row, the stretch `[start, end)` of pixels that are not transparent.
    spans: Vec<Vec<(u16, u16)>>,
    /// Per phase and row, the longest stretch `[start, end)` of opaque pixels (copied
    /// whole, where nothing clips them).
    opaque: Vec<Vec<(u16, u16)>>,
}

/// Sprites rendered so far in a figure.
#[derive(Default)]
pub(super) struct SpriteCache {
    /// A few distinct markers per figure (shape, size and colours): a list, searched from
    /// the last one used (markers come in long runs of one key), no hashing per marker.
    sprites: Vec<(MarkerKey, Sprites)>,
    last: usize,
}

/// Whether marker `key` is drawn from sprites (else as a path, by [`draw_big`]).
pub(super) fn has_sprite(key: MarkerKey) -> bool {
    f64::from_bits(key.size) <= SPRITE_MAX
}

/// A marker too big for a sprite ([`has_sprite`] false), filled as a path into `pixmap`.
pub(super) fn draw_big(
    pixmap: &mut PixmapMut<'_>,
    key: MarkerKey,
    x: f64,
    y: f64,
    mask: Option<&Mask>,
) {
    let size = f64::from_bits(key.size);
    draw_marker(pixmap, key, x as f32, y as f32, size as f32, mask);
}

impl SpriteCache {
    /// Stamps the marker `key` ([`has_sprite`]) centred on `(x, y)` (pixels) into the rows
    /// of `bands` (an image `w x h`), through `mask` (the clip's coverage, a byte per pixel
    /// of the image).
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &mut self,
        bands: &mut Bands<'_>,
        (w, h): (usize, usize),
        key: MarkerKey,
        x: f64,
        y: f64,
        mask: Option<&[u8]>,
    ) {
        let Some((si, phase, ix, iy)) = self.place(key, x, y) else {
            return;
        };
        let s = &self.sprites[si].1;
        let sprite = &s.phases[phase];
        let side = s.side as i64;
        if !bands.share().owns_any(iy as f64, (iy + side - 1) as f64) {
            return;
        }
        // One load from each row first: the image is larger than the caches, and the
        // sprite's rows are far apart in it, so their cache lines are fetched together
        // rather than one row's blending after another's.
        let xi = (ix + side / 2).clamp(0, w as i64 - 1) as usize;
        let mut touch = 0u8;
        for dy in iy.max(0)..(iy + side).min(h as i64) {
            if let Some(data) = bands.row_mut(dy as usize) {
                touch ^= data[4 * xi];
            }
        }
        std::hint::black_box(touch);
        for sy in 0..side {
            let dy = iy + sy;
            if dy < 0 || dy >= h as i64 {
                continue;
            }
            let Some(data) = bands.row_mut(dy as usize) else {
                continue;
            };
            let (a, b) = s.spans[phase][sy as usize];
            let x0 = (-ix).max(i64::from(a));
            let x1 = (w as i64 - ix).min(i64::from(b));
            if x0 >= x1 {
                // The row's pixels are all off the image's side (or none are painted).
                continue;
            }
            // The opaque stretch is copied whole where no clip mask applies; the pixels
            // either side of it are blended one by one.
            let (oa, ob) = match mask {
                None => {
                    let (oa, ob) = s.opaque[phase][sy as usize];
                    (i64::from(oa).clamp(x0, x1), i64::from(ob).clamp(x0, x1))
                }
                Some(_) => (x1, x1),
            };
            if oa < ob {
                let src = &sprite[(sy * side + oa) as usize..(sy * side + ob) as usize];
                let at = 4 * (ix + oa) as usize;
                data[at..at + 4 * src.len()].copy_from_slice(bytemuck::cast_slice(src));
            }
            for sx in (x0..oa).chain(ob..x1) {
                let xi = (ix + sx) as usize;
                let at = dy as usize * w + xi;
                let Some(src) = masked(sprite[(sy * side + sx) as usize], mask, at) else {
                    continue;
                };
                // src + dst (1 - src.a): an opaque pixel is copied.
                let src = u32::from_le_bytes(src);
                let px = if src >> 24 == 255 {
                    src
                } else {
                    blend::over(src, blend::load(data, xi))
                };
                blend::store(data, xi, px);
            }
        }
    }

    /// Stamps the marker `key` at `(x, y)` *under* what the premultiplied `layer` already
    /// holds (markers drawn front to back): pixels the layer has made opaque are skipped,
    /// and so is every marker whose pixels all lie under opaque ones already (`cells`, a
    /// bit per pixel). Composited over the image at the end, the layer gives what drawing
    /// the markers back to front gives (source-over is associative), less the overdraw.
    /// Only the rows of the layer's share are drawn.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_under(
        &mut self,
        layer: &mut TileLayer,
        cells: &mut Cells,
        key: MarkerKey,
        x: f64,
        y: f64,
        mask: Option<&[u8]>,
    ) {
        let Some((si, phase, ix, iy)) = self.place(key, x, y) else {
            return;
        };
        let (w, h) = (layer.width as i64, layer.height as i64);
        let s = &self.sprites[si].1;
        let sprite = &s.phases[phase];
        let side = s.side as i64;
        let share = layer.share;
        // The sprite's rows this worker draws (one stretch, or row by row when the sprite
        // is taller than a band).
        let (rows, by_row) = match share.owned_rows(iy, side) {
            Some(r) if r.is_empty() => return,
            Some(r) => (r.start - iy..r.end - iy, false),
            None => (0..side, true),
        };
        if side <= 64
            && ix >= 0
            && iy >= 0
            && ix + side <= w
            && iy + side <= h
            && cells.covered(
                &s.rows[phase][rows.start as usize..rows.end as usize],
                ix as usize,
                (iy + rows.start) as usize,
                share,
            )
        {
            return;
        }
        let inside = side <= 64 && ix >= 0 && ix + side <= w;
        for sy in rows {
            let dy = iy + sy;
            if dy < 0 || dy >= h || (by_row && !share.owns(dy as usize)) {
                continue;
            }
            let dyu = dy as usize;
            let row = &sprite[(sy * side) as usize..((sy + 1) * side) as usize];
            let blend = |sx: i64, cells: &mut Cells, layer: &mut TileLayer| {
                under_pixel(
                    row[sx as usize],
                    mask,
                    layer,
                    cells,
                    (ix + sx) as usize,
                    dyu,
                );
            };
            if inside {
                // Only the pixels this row paints that are not opaque yet.
                let mut need = s.rows[phase][sy as usize] & !cells.row(ix as usize, dyu);
                while need != 0 {
                    let sx = i64::from(need.trailing_zeros());
                    need &= need - 1;
                    blend(sx, cells, layer);
                }
            } else {
                let (a, b) = s.spans[phase][sy as usize];
                for sx in (-ix).max(i64::from(a))..(w - ix).min(i64::from(b)) {
                    blend(sx, cells, layer);
                }
            }
        }
    }

    /// Where marker `key` centred on `(x, y)` goes: its sprite, the phase nearest the
    /// centre's 1/PHASES position, and the image pixel of the sprite's corner.
    fn place(&mut self, key: MarkerKey, x: f64, y: f64) -> Option<(usize, usize, i64, i64)> {
        if self.sprites.get(self.last).is_none_or(|(k, _)| *k != key) {
            self.last = match self.sprites.iter().position(|(k, _)| *k == key) {
                Some(i) => i,
                None => {
                    self.sprites.push((key, Sprites::render(key)));
                    self.sprites.len() - 1
                }
            };
        }
        let s = &self.sprites[self.last].1;
        if s.phases.is_empty() || !(x.abs() <= 1e9 && y.abs() <= 1e9) {
            return None;
        }
        // The nearest 1/PHASES position (no libm: shifted to be positive, then truncated).
        const SHIFT: f64 = 1_000_000_000.0;
        let q = |v: f64| ((v - s.centre + SHIFT) * PHASES as f64 + 0.5) as i64;
        let (qx, qy) = (q(x), q(y));
        let base = SHIFT as i64;
        let p = PHASES as i64;
        Some((
            self.last,
            (qy.rem_euclid(p) * p + qx.rem_euclid(p)) as usize,
            qx.div_euclid(p) - base,
            qy.div_euclid(p) - base,
        ))
    }
}

/// One sprite pixel under the layer's pixel `(x, y)` (see [`SpriteCache::draw_under`]).
#[inline(always)]
fn under_pixel(
    src: [u8; 4],
    mask: Option<&[u8]>,
    layer: &mut TileLayer,
    cells: &mut Cells,
    x: usize,
    y: usize,
) {
    let Some(src) = masked(src, mask, y * layer.width + x) else {
        return;
    };
    let dst = &mut layer.tile_mut(x, y)[(y % LAYER_TILE) * LAYER_TILE + x % LAYER_TILE];
    // dst + src (1 - dst.a): nothing to add under an opaque pixel.
    let d = u32::from_le_bytes(*dst);
    let under = match d >> 24 {
        255 => return,
        0 => u32::from_le_bytes(src),
        _ => blend::over(d, u32::from_le_bytes(src)),
    };
    *dst = under.to_le_bytes();
    if under >> 24 == 255 {
        cells.opaque(x, y);
    }
}

/// A sprite pixel seen through the clip mask at pixel `at`; `None` when nothing shows.
#[inline]
fn masked(src: [u8; 4], mask: Option<&[u8]>, at: usize) -> Option<[u8; 4]> {
    if src[3] == 0 {
        return None;
    }
    match mask.map(|m| u32::from(m[at])) {
        None | Some(255) => Some(src),
        Some(0) => None,
        Some(cov) => Some(blend::scale(u32::from_le_bytes(src), cov).to_le_bytes()),
    }
}

/// Side of a tile of a [`TileLayer`], pixels (a band of rows of the image is a whole
/// number of rows of tiles).
const LAYER_TILE: usize = 32;
const _: () = assert!(BAND_ROWS.is_multiple_of(LAYER_TILE));

/// A premultiplied RGBA layer in tiles made where something is drawn: markers drawn front
/// to back touch a small part of a large figure.
pub(super) struct TileLayer {
    width: usize,
    height: usize,
    tiles_x: usize,
    index: Vec<u32>,
    pool: Vec<Box<[[u8; 4]; LAYER_TILE * LAYER_TILE]>>,
    touched: Vec<u32>,
    /// The rows drawn: the others are another worker's.
    share: Share,
}

impl TileLayer {
    /// A layer that draws the rows of `share`.
    pub(super) fn new(width: usize, height: usize, share: Share) -> TileLayer {
        let tiles_x = width.div_ceil(LAYER_TILE);
        TileLayer {
            width,
            height,
            tiles_x,
            index: vec![u32::MAX; tiles_x * height.div_ceil(LAYER_TILE)],
            pool: Vec::new(),
            touched: Vec::new(),
            share,
        }
    }

    #[inline(always)]
    fn tile_mut(&mut self, x: usize, y: usize) -> &mut [[u8; 4]; LAYER_TILE * LAYER_TILE] {
        let t = (y / LAYER_TILE) * self.tiles_x + x / LAYER_TILE;
        if self.index[t] == u32::MAX {
            self.index[t] = self.pool.len() as u32;
            self.pool.push(Box::new([[0; 4]; LAYER_TILE * LAYER_TILE]));
            self.touched.push(t as u32);
        }
        &mut self.pool[self.index[t] as usize]
    }

    /// The layer over the rows of premultiplied RGBA `image` (the layer's size), in place.
    pub(super) fn composite_over(&self, image: &mut Bands<'_>) {
        for &t in &self.touched {
            let t = t as usize;
            let tile = &self.pool[self.index[t] as usize];
            let (tx, ty) = (
                (t % self.tiles_x) * LAYER_TILE,
                (t / self.tiles_x) * LAYER_TILE,
            );
            for dy in 0..LAYER_TILE.min(self.height - ty) {
                let Some(row) = image.row_mut(ty + dy) else {
                    continue;
                };
                for dx in 0..LAYER_TILE.min(self.width - tx) {
                    let s = u32::from_le_bytes(tile[dy * LAYER_TILE + dx]);
                    match s >> 24 {
                        0 => {}
                        255 => blend::store(row, tx + dx, s),
                        _ => blend::store(row, tx + dx, blend::over(s, blend::load(row, tx + dx))),
                    }
                }
            }
        }
    }
}

/// Which pixels of a layer are opaque, a bit per pixel.
pub(super) struct Cells {
    words: usize,
    bits: Vec<u64>,
}

impl Cells {
    pub(super) fn new(w: usize, h: usize) -> Cells {
        let words = w.div_ceil(64) + 1;
        Cells {
            words,
            bits: vec![0; words * h],
        }
    }

    #[inline(always)]
    fn opaque(&mut self, x: usize, y: usize) {
        self.bits[y * self.words + x / 64] |= 1 << (x % 64);
    }

    /// The 64 bits of row `y` from column `x` on (columns past the image are 0).
    fn row(&self, x: usize, y: usize) -> u64 {
        let (i, shift) = (y * self.words + x / 64, x % 64);
        let lo = self.bits[i] >> shift;
        let hi = if shift == 0 {
            0
        } else {
            self.bits[i + 1] << (64 - shift)
        };
        lo | hi
    }

    /// True when every pixel a sprite paints is opaque already: `rows[j]` has bit `i` for
    /// sprite pixel `(i, j)`, placed at `(x0, y0)` (a sprite at most 64 pixels wide, wholly
    /// inside the image).
    /// Rows that are not `share`'s are not drawn by this worker, so count as covered.
    fn covered(&self, rows: &[u64], x0: usize, y0: usize, share: Share) -> bool {
        let mine = |y: usize| rows.len() <= BAND_ROWS || share.owns(y);
        rows.iter()
            .enumerate()
            .all(|(j, &m)| !mine(y0 + j) || self.row(x0, y0 + j) & m == m)
    }
}

/// How far (pixels) from a marker's centre `y` its sprite's rows reach: they lie in
/// `y - reach ..= y + reach`. [`SpriteCache::place`] puts the sprite's top row at
/// `iy = floor(y - c + 1 / (2 PHASES))` (to within rounding), `c = (side - 1) / 2`, so
/// the rows `iy ..= iy + side - 1` lie within `y - side / 2 - 1/2 + 1 / (2 PHASES)` and
/// `y + side / 2 - 1/2 + 1 / (2 PHASES)`: half the side and half a pixel.
pub(super) fn row_reach(size: f64) -> f64 {
    side_of(size) as f64 / 2.0 + 0.5
}

/// The side (pixels) of the sprite of a marker `size` pixels wide: room for the outline and
/// the anti-aliasing around it.
pub(super) fn side_of(size: f64) -> usize {
    (size + 4.0).ceil() as usize + 1
}

impl Sprites {
    fn render(key: MarkerKey) -> Sprites {
        let size = f64::from_bits(key.size);
        let side = side_of(size);
        let centre = (side as f64 - 1.0) / 2.0;
        let mut phases: Vec<Vec<[u8; 4]>> = Vec::with_capacity(PHASES * PHASES);
        for py in 0..PHASES {
            for px in 0..PHASES {
                let Some(mut pm) = Pixmap::new(side as u32, side as u32) else {
                    return Sprites {
                        side,
                        centre,
                        phases: Vec::new(),
                        rows: Vec::new(),
                        spans: Vec::new(),
                        opaque: Vec::new(),
                    };
                };
                let cx = (centre + px as f64 / PHASES as f64) as f32;
                let cy = (centre + py as f64 / PHASES as f64) as f32;
                draw_marker(&mut pm.as_mut(), key, cx, cy, size as f32, None);
                phases.push(
                    pm.pixels()
                        .iter()
                        .map(|p| [p.red(), p.green(), p.blue(), p.alpha()])
                        .collect(),
                );
            }
        }
        let rows = phases
            .iter()
            .map(|ph| {
                (0..side)
                    .map(|j| {
                        (0..side.min(64)).fold(0u64, |m, i| {
                            if ph[j * side + i][3] != 0 {
                                m | (1 << i)
                            } else {
                                m
                            }
                        })
                    })
                    .collect()
            })
            .collect();
        let spans = phases
            .iter()
            .map(|ph| {
                (0..side)
                    .map(|j| {
                        let row = &ph[j * side..(j + 1) * side];
                        let a = row.iter().position(|p| p[3] != 0).unwrap_or(0);
                        let b = row.iter().rposition(|p| p[3] != 0).map_or(0, |b| b + 1);
                        (a as u16, b.max(a) as u16)
                    })
                    .collect()
            })
            .collect();
        let opaque = phases
            .iter()
            .map(|ph| {
                (0..side)
                    .map(|j| opaque_stretch(&ph[j * side..(j + 1) * side]))
                    .collect()
            })
            .collect();
        Sprites {
            side,
            centre,
            phases,
            rows,
            spans,
            opaque,
        }
    }
}

/// The longest stretch `[start, end)` of opaque pixels of a sprite row (`(0, 0)` when it
/// has none).
fn opaque_stretch(row: &[[u8; 4]]) -> (u16, u16) {
    let (mut best, mut start) = ((0, 0), None);
    for (i, p) in row.iter().chain(std::iter::once(&[0; 4])).enumerate() {
        match (p[3] == 255, start) {
            (true, None) => start = Some(i),
            (false, Some(a)) => {
                if i - a > best.1 - best.0 {
                    best = (a, i);
                }
                start = None;
            }
            _ => {}
        }
    }
    (best.0 as u16, best.1 as u16)
}

fn draw_marker(
    pm: &mut PixmapMut<'_>,
    key: MarkerKey,
    x: f32,
    y: f32,
    size: f32,
    mask: Option<&Mask>,
) {
    let paint = |c: Color| {
        let mut p = Paint::default();
        p.set_color_rgba8(c.r, c.g, c.b, c.a);
        p.anti_alias = true;
        p
    };
    let fill = paint(key.fill);
    match marker_path(key.shape, x, y, size) {
        Some(MarkerPaint::Fill(path)) => {
            pm.fill_path(&path, &fill, FillRule::Winding, Transform::identity(), mask);
            if let Some(o) = key.outline {
                let stroke = Stroke {
                    width: 1.0,
                    ..Stroke::default()
                };
                pm.stroke_path(&path, &paint(o), &stroke, Transform::identity(), mask);
            }
        }
        Some(MarkerPaint::Stroke(path, width)) => {
            let stroke = Stroke {
                width,
                line_cap: tiny_skia::LineCap::Round,
                ..Stroke::default()
            };
            pm.stroke_path(&path, &fill, &stroke, Transform::identity(), mask);
        }
        None => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_opaque_stretch_is_the_longest_run_of_alpha_255() {
        let px = |a: u8| [0, 0, 0, a];
        assert_eq!(opaque_stretch(&[]), (0, 0));
        assert_eq!(opaque_stretch(&[px(0), px(254), px(1)]), (0, 0));
        assert_eq!(opaque_stretch(&[px(255)]), (0, 1));
        assert_eq!(
            opaque_stretch(&[px(9), px(255), px(255), px(40), px(255), px(255), px(255)]),
            (4, 7)
        );
    }

    /// Markers partly or wholly off every side of the image draw what is inside and
    /// nothing else, with no clip mask and with one.
    #[test]
    fn markers_off_the_image_draw_only_inside_it() {
        let key = MarkerKey {
            shape: MarkerShape::Circle,
            size: 12.0f64.to_bits(),
            fill: Color::rgba(200, 30, 30, 255),
            outline: None,
        };
        let (w, h) = (40usize, 30usize);
        let full = vec![255u8; w * h];
        for mask in [None, Some(&full[..])] {
            for (x, y) in [
                (-9.3, 15.0),
                (-3.2, 4.4),
                (44.7, 12.0),
                (38.1, -2.6),
                (20.5, 34.9),
            ] {
                let mut data = vec![0u8; 4 * w * h];
                let mut cache = SpriteCache::default();
                let mut bands = Bands::split(&mut data, w, 1);
                cache.draw(&mut bands[0], (w, h), key, x, y, mask);
                drop(bands);
                // Every painted pixel is within the marker's reach of its centre.
                for (i, px) in data.chunks(4).enumerate() {
                    if px[3] != 0 {
                        let (px_x, px_y) = ((i % w) as f64 + 0.5, (i / w) as f64 + 0.5);
                        assert!((px_x - x).hypot(px_y - y) < 8.0, "({x}, {y}): pixel {i}");
                    }
                }
            }
        }
    }

    /// Every row of a placed sprite lies within `row_reach` of its centre, whatever the
    /// size and position, and comes within 1 / (2 PHASES) px of it.
    #[test]
    fn placed_sprites_rows_lie_within_their_reach() {
        let mut next = crate::test_util::uniform(7);
        let mut cache = SpriteCache::default();
        let mut tightest = f64::INFINITY;
        for size in [1.0, 4.5, 7.0, 12.0, 13.3, 30.0] {
            let key = MarkerKey {
                shape: MarkerShape::Circle,
                size: f64::to_bits(size),
                fill: Color::rgba(200, 30, 30, 255),
                outline: None,
            };
            let reach = row_reach(size);
            for _ in 0..4000 {
                let y = next() * 600.0 - 200.0;
                let (si, _, _, iy) = cache.place(key, 10.0, y).unwrap();
                let side = cache.sprites[si].1.side as f64;
                let (top, bottom) = (iy as f64, iy as f64 + side - 1.0);
                assert!(
                    top >= y - reach && bottom <= y + reach,
                    "size {size}, y {y}"
                );
                tightest = tightest.min((top - (y - reach)).min(y + reach - bottom));
            }
        }
        // The nearest a row comes to the reach is 1 / (2 PHASES) px.
        assert!(tightest < 0.5 / PHASES as f64 + 0.01, "{tightest}");
    }

    #[test]
    fn a_circle_sprite_copies_its_middle_and_blends_its_rim() {
        let key = MarkerKey {
            shape: MarkerShape::Circle,
            size: 12.0f64.to_bits(),
            fill: Color::rgba(200, 30, 30, 255),
            outline: None,
        };
        let s = Sprites::render(key);
        let mid = s.side / 2;
        for (phase, rows) in s.opaque.iter().enumerate() {
            let (a, b) = rows[mid];
            assert!(b - a >= 8, "phase {phase}: {a}..{b}");
            let row = &s.phases[phase][mid * s.side..(mid + 1) * s.side];
            assert!(row[a as usize..b as usize].iter().all(|p| p[3] == 255));
            assert!(a == 0 || row[a as usize - 1][3] < 255);
            assert!(b as usize == s.side || row[b as usize][3] < 255);
        }
    }
}
