//! Markers drawn by stamping pre-rendered sprites.
//!
//! Every distinct marker (shape, size, colours) is rendered once per sub-pixel phase
//! (a 4 x 4 grid, so positions are kept to 1/8 pixel) into a small premultiplied sprite,
//! then composited source-over at each point. A figure of a million points draws its
//! markers in a fraction of a second instead of filling a million paths.

use tiny_skia::{FillRule, Mask, Paint, Pixmap, Stroke, Transform};

use super::marker::{MarkerPaint, marker_path};
use crate::style::{Color, MarkerShape};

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
}

/// Sprites rendered so far in a figure.
#[derive(Default)]
pub(super) struct SpriteCache {
    /// A few distinct markers per figure (shape, size and colours): a list, searched from
    /// the last one used (markers come in long runs of one key), no hashing per marker.
    sprites: Vec<(MarkerKey, Sprites)>,
    last: usize,
}

impl SpriteCache {
    /// Stamps the marker `key` centred on `(x, y)` (pixels) into `pixmap`, through `mask`.
    pub fn draw(
        &mut self,
        pixmap: &mut Pixmap,
        key: MarkerKey,
        x: f64,
        y: f64,
        mask: Option<&Mask>,
    ) {
        let size = f64::from_bits(key.size);
        if size > SPRITE_MAX {
            draw_marker(pixmap, key, x as f32, y as f32, size as f32, mask);
            return;
        }
        let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
        let mask = mask.map(|m| m.data());
        self.stamp(pixmap.data_mut(), w, h, key, x, y, mask, None);
    }

    /// Stamps the marker `key` at `(x, y)` *under* what the premultiplied `layer` already
    /// holds (markers drawn front to back): pixels the layer has made opaque are skipped.
    /// Composited over the image at the end, the layer gives what drawing the markers back
    /// to front over it gives (source-over is associative), less the overdraw.
    ///
    /// `cells` counts the opaque pixels of each `CELL x CELL` block of the layer: a marker
    /// whose box lies in blocks that are wholly opaque is skipped without a look at its
    /// pixels (dense figures hide most markers under later ones).
    #[allow(clippy::too_many_arguments)]
    pub fn draw_under(
        &mut self,
        layer: &mut [u8],
        cells: &mut Cells,
        w: usize,
        h: usize,
        key: MarkerKey,
        x: f64,
        y: f64,
        mask: Option<&[u8]>,
    ) {
        self.stamp(layer, w, h, key, x, y, mask, Some(cells));
    }

    #[allow(clippy::too_many_arguments)]
    fn stamp(
        &mut self,
        data: &mut [u8],
        w: usize,
        h: usize,
        key: MarkerKey,
        x: f64,
        y: f64,
        mask: Option<&[u8]>,
        mut under: Option<&mut Cells>,
    ) {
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
        if s.phases.is_empty()
            || !(x.is_finite() && y.is_finite())
            || x.abs() > 1e9
            || y.abs() > 1e9
        {
            return;
        }
        // The nearest 1/PHASES position (no libm: shifted to be positive, then truncated).
        const SHIFT: f64 = 1_000_000_000.0;
        let q = |v: f64| ((v - s.centre + SHIFT) * PHASES as f64 + 0.5) as i64;
        let (qx, qy) = (q(x), q(y));
        let base = SHIFT as i64;
        let (ix, iy) = (
            qx.div_euclid(PHASES as i64) - base,
            qy.div_euclid(PHASES as i64) - base,
        );
        let (px, py) = (
            qx.rem_euclid(PHASES as i64) as usize,
            qy.rem_euclid(PHASES as i64) as usize,
        );
        let sprite = &s.phases[py * PHASES + px];
        let side = s.side as i64;
        let (wi, hi) = (w as i64, h as i64);
        if let Some(cells) = under.as_deref()
            && side <= 64
            && ix >= 0
            && iy >= 0
            && ix + side <= wi
            && iy + side <= hi
            && cells.covered(&s.rows[py * PHASES + px], ix as usize, iy as usize)
        {
            return;
        }
        for sy in 0..side {
            let dy = iy + sy;
            if dy < 0 || dy >= hi {
                continue;
            }
            let (x0, x1) = ((-ix).clamp(0, side), (wi - ix).clamp(0, side));
            for sx in x0..x1 {
                let mut src = sprite[(sy * side + sx) as usize];
                if src[3] == 0 {
                    continue;
                }
                let at = dy as usize * w + (ix + sx) as usize;
                if let Some(m) = mask {
                    let cov = u32::from(m[at]);
                    if cov == 0 {
                        continue;
                    }
                    if cov < 255 {
                        src = src.map(|v| div255(u32::from(v) * cov));
                    }
                }
                let dst = &mut data[4 * at..4 * at + 4];
                if let Some(cells) = under.as_deref_mut() {
                    // dst + src (1 - dst.a): nothing to add under an opaque pixel.
                    let inv = 255 - u32::from(dst[3]);
                    if inv == 0 {
                        continue;
                    }
                    if inv == 255 {
                        dst.copy_from_slice(&src);
                    } else {
                        for k in 0..4 {
                            dst[k] = (u32::from(dst[k])
                                + u32::from(div255(u32::from(src[k]) * inv)))
                            .min(255) as u8;
                        }
                    }
                    if dst[3] == 255 {
                        cells.opaque((ix + sx) as usize, dy as usize);
                    }
                } else {
                    // src + dst (1 - src.a): an opaque pixel is copied.
                    let inv = 255 - u32::from(src[3]);
                    if inv == 0 {
                        dst.copy_from_slice(&src);
                        continue;
                    }
                    for k in 0..4 {
                        dst[k] = (u32::from(src[k]) + u32::from(div255(u32::from(dst[k]) * inv)))
                            .min(255) as u8;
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
    fn covered(&self, rows: &[u64], x0: usize, y0: usize) -> bool {
        rows.iter()
            .enumerate()
            .all(|(j, &m)| self.row(x0, y0 + j) & m == m)
    }
}

/// `v / 255` rounded, for `v <= 255 * 255`.
fn div255(v: u32) -> u8 {
    ((v + 128 + ((v + 128) >> 8)) >> 8) as u8
}

impl Sprites {
    fn render(key: MarkerKey) -> Sprites {
        let size = f64::from_bits(key.size);
        let side = (size + 4.0).ceil() as usize + 1;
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
                    };
                };
                let cx = (centre + px as f64 / PHASES as f64) as f32;
                let cy = (centre + py as f64 / PHASES as f64) as f32;
                draw_marker(&mut pm, key, cx, cy, size as f32, None);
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
        Sprites {
            side,
            centre,
            phases,
            rows,
        }
    }
}

fn draw_marker(pm: &mut Pixmap, key: MarkerKey, x: f32, y: f32, size: f32, mask: Option<&Mask>) {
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
