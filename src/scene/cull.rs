//! Marker culling: the curve segments that markers hide entirely are not drawn.

use crate::fit::FittedFile;
use crate::scene::{Look, inside, to_px};
use crate::style::MarkerShape;
use crate::view::Viewport;
use crate::{Color, Style};

/// The radius around a marker's centre within which every pixel is painted by the marker
/// alone (fully covered by its opaque fill), or `None` when the marker hides nothing (no
/// fill, a translucent fill, strokes only). The fill's inscribed circle, less half a pixel
/// diagonal and the sprites' 1/8-pixel placement.
pub(super) fn marker_core(shape: MarkerShape, size: f64, fill: Color) -> Option<f64> {
    if fill.a != 255 {
        return None;
    }
    let r = size / 2.0;
    let inscribed = match shape {
        MarkerShape::Circle => r,
        MarkerShape::Square => 0.886 * r,
        MarkerShape::Diamond => r * std::f64::consts::FRAC_1_SQRT_2,
        MarkerShape::Triangle => 0.5 * r,
        MarkerShape::Cross | MarkerShape::Plus | MarkerShape::None | MarkerShape::Auto => {
            return None;
        }
    };
    let core = inscribed - std::f64::consts::FRAC_1_SQRT_2 - 0.125 - 0.05;
    (core > 0.0).then_some(core)
}

/// Which segments of `s` lie wholly under the opaque core of the marker at one of their
/// ends, so that not one of their stroke's pixels would show: all four Bezier control
/// points (the cubic lies in their hull) within the core less the stroke's half-width
/// and half a pixel diagonal. `None` when no marker hides anything. `markers` are the
/// curve's marker positions ([`super::curves::marker_points`]): when there is one per
/// knot, they are the knots' pixels, and are not computed again.
pub(super) fn hidden_segments(
    s: &crate::spline::CubicSpline,
    vp: &Viewport,
    style: &Style,
    look: &Look,
    markers: &[[f64; 2]],
) -> Option<Vec<bool>> {
    let fill = style.marker_color.unwrap_or(look.color);
    let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
    let limit = |shape: MarkerShape| {
        marker_core(shape, style.marker_size, fill)
            .map(|c| c - reach)
            .filter(|&l| l > 0.0)
    };
    let usual = limit(look.marker);
    let first = limit(look.first_marker);
    if usual.is_none() && first.is_none() {
        return None;
    }
    let n = s.segment_count();
    let knots = n + 1;
    let closed = s.is_closed();
    // Every knot's marker is drawn only on a linear map without clipping, where
    // `marker_points` gives each knot's pixel in order: the same values.
    let computed;
    let px: &[[f64; 2]] = if markers.len() == knots && vp.is_linear() && !vp.clipped {
        markers
    } else {
        let mut px = vec![[0.0f64; 2]; knots];
        crate::util::parallel::fill(&mut px, PIECE, |start, chunk| {
            for (k, p) in (start..).zip(chunk.iter_mut()) {
                *p = to_px(&vp.transform, s.point(k));
            }
        });
        computed = px;
        &computed
    };
    // The limit at knot k, when its marker is drawn.
    let at = |k: usize| -> Option<f64> {
        let k = if closed && k == n { 0 } else { k };
        if vp.clipped && !inside(px[k], vp.plot) {
            return None;
        }
        if k == 0 { first } else { usual }
    };
    let d2 = |p: [f64; 2], c: [f64; 2]| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
    let planar = s.dim() == 2;
    let hides = |i: usize| {
        // The control points in pixels. The ends are the knots, whose pixels `px` holds;
        // a planar segment's inner points come without z (bezier's values, z = 0).
        let b = if planar {
            let [p1, p2] = s.inner_controls_2d(i);
            let map = |p: [f64; 2]| to_px(&vp.transform, [p[0], p[1], 0.0]);
            [px[i], map(p1), map(p2), px[i + 1]]
        } else {
            s.bezier(i).map(|p| to_px(&vp.transform, p))
        };
        let (la, lb) = (at(i), at(i + 1));
        // Inside one marker's core.
        let one = [(i, la), (i + 1, lb)]
            .iter()
            .any(|&(k, l)| l.is_some_and(|l| b.iter().all(|&p| d2(p, px[k]) <= l * l)));
        // Inside the union of the two: it holds the capsule of half-width
        // w = sqrt(core^2 - (D/2)^2) around the segment between the knots.
        let both = || {
            let (Some(la), Some(lb)) = (la, lb) else {
                return false;
            };
            let core = la.min(lb) + reach;
            let (c1, c2) = (px[i], px[i + 1]);
            let half = d2(c1, c2).sqrt() / 2.0;
            let w = (core * core - half * half).max(0.0).sqrt() - reach;
            w > 0.0 && b.iter().all(|&p| segment_distance(p, c1, c2) <= w)
        };
        one || both()
    };
    let mut hidden = vec![false; n];
    crate::util::parallel::fill(&mut hidden, PIECE, |start, chunk| {
        for (i, h) in (start..).zip(chunk.iter_mut()) {
            *h = hides(i);
        }
    });
    hidden.contains(&true).then_some(hidden)
}

/// Segments (or knots) per piece of the culling handed to a thread.
const PIECE: usize = 2048;

/// Segments left visible by their own markers beyond which the union of every marker's
/// core is worth building (a bit per pixel, a few rows per marker).
pub(super) const COVER_WORTH_IT: usize = 1000;

/// The pixels that markers paint alone (their centres within some drawn marker's opaque
/// core), a bit per pixel.
pub(super) struct MarkerCover {
    words: usize,
    width: usize,
    height: usize,
    bits: Vec<u64>,
}

impl MarkerCover {
    /// The cover of every marker the figure draws, or `None` when no marker hides anything.
    ///
    /// Many markers are drawn on rayon's threads, each thread setting the bits of its own
    /// bands of [`COVER_BAND`] rows (an OR of the same discs, so the same bits).
    pub(super) fn build(
        file: &FittedFile,
        style: &Style,
        markers: &[Vec<[f64; 2]>],
        looks: &[Look],
    ) -> Option<MarkerCover> {
        let (width, height) = (style.view.width as usize, style.view.height as usize);
        let words = width.div_ceil(64);
        // Each curve's markers with the radius of their cores (the first marker's own).
        let curves: Vec<CoverCurve<'_>> = file
            .curves
            .iter()
            .zip(markers)
            .zip(looks)
            // Lone points are drawn as dots of their own size.
            .filter(|((c, _), _)| c.spline.segment_count() > 0)
            .map(|((_, points), look)| {
                let fill = style.marker_color.unwrap_or(look.color);
                let core = |shape| marker_core(shape, style.marker_size, fill);
                (&points[..], core(look.first_marker), core(look.marker))
            })
            .collect();
        let any = curves.iter().any(|&(points, first, usual)| {
            (!points.is_empty() && first.is_some()) || (points.len() > 1 && usual.is_some())
        });
        if !any {
            return None;
        }
        let mut bits = vec![0u64; words * height];
        let count: usize = curves.iter().map(|c| c.0.len()).sum();
        let workers = if count >= 2048 && crate::util::parallel::may_share() {
            rayon::current_num_threads().clamp(1, 8)
        } else {
            1
        };
        // Band b of the rows to worker b % workers.
        let mut shares: Vec<Vec<&mut [u64]>> = (0..workers).map(|_| Vec::new()).collect();
        for (b, chunk) in bits.chunks_mut((COVER_BAND * words).max(1)).enumerate() {
            shares[b % workers].push(chunk);
        }
        let draw = |k: usize, bands: &mut Vec<&mut [u64]>| {
            for &(points, first, usual) in &curves {
                for (i, p) in points.iter().enumerate() {
                    let Some(core) = (if i == 0 { first } else { usual }) else {
                        continue;
                    };
                    disc_rows(*p, core, width, height, workers, k, |y, x0, x1| {
                        let band = &mut bands[y / COVER_BAND / workers];
                        let at = (y % COVER_BAND) * words;
                        set_bits(&mut band[at..at + words], x0, x1);
                    });
                }
            }
        };
        if workers == 1 {
            shares.iter_mut().enumerate().for_each(|(k, b)| draw(k, b));
        } else {
            use rayon::prelude::*;
            shares
                .par_iter_mut()
                .enumerate()
                .for_each(|(k, b)| draw(k, b));
        }
        Some(MarkerCover {
            words,
            width,
            height,
            bits,
        })
    }

    /// True when every pixel of the box `[x0, x1) x [y0, y1)` inside the image is covered.
    fn covers(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> bool {
        // Truncation of the non-negative values is the floor; +1 is at least the ceiling.
        let xa = x0.max(0.0) as usize;
        let ya = y0.max(0.0) as usize;
        let xb = ((x1.max(0.0) as usize) + 1).min(self.width);
        let yb = ((y1.max(0.0) as usize) + 1).min(self.height);
        if xa >= xb || ya >= yb {
            return true; // nothing of it is in the image
        }
        (ya..yb).all(|y| {
            let row = &self.bits[y * self.words..(y + 1) * self.words];
            (xa / 64..=(xb - 1) / 64).all(|w| {
                let mask = word_mask(w, xa, xb);
                row[w] & mask == mask
            })
        })
    }

    /// Hides the segments of `s` every pixel of whose stroke (its control points' box,
    /// widened by the half-width and half a pixel diagonal) the cover paints.
    pub(super) fn hide(
        &self,
        s: &crate::spline::CubicSpline,
        vp: &Viewport,
        style: &Style,
        hidden: &mut Option<Vec<bool>>,
    ) {
        let n = s.segment_count();
        let flags = hidden.get_or_insert_with(|| vec![false; n]);
        let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
        let hides = |i: usize| {
            let b = s.bezier(i).map(|p| to_px(&vp.transform, p));
            let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
            for p in b {
                x0 = x0.min(p[0]);
                y0 = y0.min(p[1]);
                x1 = x1.max(p[0]);
                y1 = y1.max(p[1]);
            }
            self.covers(x0 - reach, y0 - reach, x1 + reach, y1 + reach)
        };
        crate::util::parallel::fill(flags, PIECE, |start, chunk| {
            for (i, h) in (start..).zip(chunk.iter_mut()) {
                if !*h {
                    *h = hides(i);
                }
            }
        });
    }
}

/// A curve's marker centres with the radius of the first marker's core and of the others'.
type CoverCurve<'a> = (&'a [[f64; 2]], Option<f64>, Option<f64>);

/// Rows per band of a [`MarkerCover`] drawn on several threads.
const COVER_BAND: usize = 64;

/// The pixels whose centres are within `r` of `c`, in an image `width x height`, as spans
/// `f(y, x0, x1)` of each row `y` of worker `k` of `workers` (rows in bands of
/// [`COVER_BAND`], band b being worker `b % workers`'s).
fn disc_rows(
    c: [f64; 2],
    r: f64,
    width: usize,
    height: usize,
    workers: usize,
    k: usize,
    mut f: impl FnMut(usize, usize, usize),
) {
    // Pixel y's centre is y + 0.5: rows from ceil(cy - r - 0.5) to floor(cy + r - 0.5).
    // Values are shifted to be positive before truncating (no libm rounding calls).
    const SHIFT: f64 = 1_000_000.0;
    let ceil = |v: f64| -> i64 {
        let t = (v + SHIFT) as i64;
        t - SHIFT as i64 + i64::from((t as f64) < v + SHIFT)
    };
    let floor = |v: f64| -> i64 { (v + SHIFT) as i64 - SHIFT as i64 };
    if !(c[0].abs() < SHIFT / 2.0 && c[1].abs() < SHIFT / 2.0) {
        return;
    }
    let y0 = ceil(c[1] - r - 0.5).max(0);
    let y1 = (floor(c[1] + r - 0.5) + 1).min(height as i64);
    if y0 >= y1 {
        return;
    }
    let mine = |y: i64| workers == 1 || (y as usize / COVER_BAND) % workers == k;
    if workers > 1 && !mine(y0) && !mine(y1 - 1) && (y1 - y0) as usize <= COVER_BAND {
        return; // another worker's rows only
    }
    for y in y0..y1 {
        if !mine(y) {
            continue;
        }
        let dy = y as f64 + 0.5 - c[1];
        let half = (r * r - dy * dy).max(0.0).sqrt();
        let x0 = ceil(c[0] - half - 0.5).max(0);
        let x1 = (floor(c[0] + half - 0.5) + 1).min(width as i64);
        if x0 < x1 {
            f(y as usize, x0 as usize, x1 as usize);
        }
    }
}

/// Sets bits `x0..x1` (`x0 < x1`) of a row of words.
fn set_bits(row: &mut [u64], x0: usize, x1: usize) {
    for (w, word) in row
        .iter_mut()
        .enumerate()
        .take((x1 - 1) / 64 + 1)
        .skip(x0 / 64)
    {
        *word |= word_mask(w, x0, x1);
    }
}

/// The bits of word `w` (columns `64 w .. 64 w + 64`) that fall in columns `x0..x1`, for a
/// word those columns touch.
fn word_mask(w: usize, x0: usize, x1: usize) -> u64 {
    let lo = x0.saturating_sub(w * 64).min(64);
    let hi = (x1 - w * 64).min(64);
    if hi - lo == 64 {
        u64::MAX
    } else {
        ((1u64 << (hi - lo)) - 1) << lo
    }
}

/// Distance from `p` to the segment `a`-`b`.
pub(super) fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let s = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - s * dx).hypot(p[1] - a[1] - s * dy)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::fit_curve;
    use crate::fit::fit_point_file;
    use crate::input::Curve;
    use crate::scene::look;
    use crate::spline::FitOptions;

    /// A planar curve's segments are judged with their inner control points made without
    /// z and their ends from the knots' pixels: the same flags as the same walk fitted in
    /// 3D at z = 0, whose control points all go through `bezier` and the 3D map, with the
    /// knots' pixels computed afresh.
    #[test]
    fn planar_culling_equals_the_general_path() {
        for (n, size) in [(3000, 12.0), (20_000, 9.0)] {
            let walk = crate::test_util::random_walk(n, 3 + n as u64);
            // Shortest round-trip digits: the file holds the walk's values exactly.
            let rows: String = walk
                .iter()
                .map(|p| format!("{},{}\n", p[0], p[1]))
                .collect();
            let points = crate::parse_points(rows.as_bytes(), "walk.csv", &Default::default());
            let file = fit_point_file(&points.unwrap(), FitOptions::default()).unwrap();
            let solid = Curve {
                points: walk,
                dim: 3,
                lines: (1..=n).collect(),
                ..Curve::default()
            };
            let solid = fit_curve(&solid, "walk", FitOptions::default()).unwrap();
            assert_eq!((file.curves[0].spline.dim(), solid.spline.dim()), (2, 3));
            let style = Style {
                marker: MarkerShape::Circle,
                marker_size: size,
                marker_color: Some(Color::rgb(200, 30, 30)),
                ..Style::default()
            };
            let vp = super::super::file_viewport(&file, &style).unwrap();
            let look = look(&style, 0, 1, true);
            let markers = super::super::curves::marker_points(&file, &vp);
            assert_eq!(markers[0].len(), n);
            let planar = hidden_segments(&file.curves[0].spline, &vp, &style, &look, &markers[0]);
            let general = hidden_segments(&solid.spline, &vp, &style, &look, &[]);
            let hidden = planar
                .as_ref()
                .map_or(0, |h| h.iter().filter(|&&x| x).count());
            assert!(hidden > n / 100 && hidden < n, "{n}: {hidden} hidden");
            assert_eq!(planar, general, "{n}");
        }
    }
}
