//! Markers drawn by stamping pre-rendered sprites.
//!
//! Every distinct marker (shape, size, colours) is rendered once per sub-pixel phase
//! (a 4 x 4 grid, so positions are kept to 1/8 pixel) into a small premultiplied sprite,
//! then composited source-over at each point. A figure of a million points draws its
//! markers in a fraction of a second instead of filling a million paths.

use std::collections::HashMap;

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
}

/// Sprites rendered so far in a figure.
#[derive(Default)]
pub(super) struct SpriteCache {
    sprites: HashMap<MarkerKey, Sprites>,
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
        let s = self
            .sprites
            .entry(key)
            .or_insert_with(|| Sprites::render(key));
        if s.phases.is_empty() || !(x.is_finite() && y.is_finite()) {
            return;
        }
        let (ox, oy) = (x - s.centre, y - s.centre);
        let (fx, fy) = (ox.floor(), oy.floor());
        let (mut px, mut py) = (
            ((ox - fx) * PHASES as f64).round() as i64,
            ((oy - fy) * PHASES as f64).round() as i64,
        );
        let (mut ix, mut iy) = (fx as i64, fy as i64);
        if px == PHASES as i64 {
            px = 0;
            ix += 1;
        }
        if py == PHASES as i64 {
            py = 0;
            iy += 1;
        }
        let sprite = &s.phases[py as usize * PHASES + px as usize];
        let (w, h) = (i64::from(pixmap.width()), i64::from(pixmap.height()));
        let side = s.side as i64;
        let width = pixmap.width() as usize;
        let mask_data = mask.map(|m| m.data());
        let data = pixmap.data_mut();
        for sy in 0..side {
            let dy = iy + sy;
            if dy < 0 || dy >= h {
                continue;
            }
            for sx in 0..side {
                let dx = ix + sx;
                if dx < 0 || dx >= w {
                    continue;
                }
                let mut src = sprite[(sy * side + sx) as usize];
                if src[3] == 0 {
                    continue;
                }
                let at = dy as usize * width + dx as usize;
                if let Some(m) = mask_data {
                    let cov = u32::from(m[at]);
                    if cov == 0 {
                        continue;
                    }
                    src = src.map(|v| div255(u32::from(v) * cov));
                }
                let dst = &mut data[4 * at..4 * at + 4];
                let inv = 255 - u32::from(src[3]);
                for k in 0..4 {
                    dst[k] = (u32::from(src[k]) + u32::from(div255(u32::from(dst[k]) * inv)))
                        .min(255) as u8;
                }
            }
        }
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
        let mut phases = Vec::with_capacity(PHASES * PHASES);
        for py in 0..PHASES {
            for px in 0..PHASES {
                let Some(mut pm) = Pixmap::new(side as u32, side as u32) else {
                    return Sprites {
                        side,
                        centre,
                        phases: Vec::new(),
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
        Sprites {
            side,
            centre,
            phases,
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
