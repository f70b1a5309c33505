//! What is drawn along the curves besides their strokes: diagnostic overlays (tangent
//! arrows, curvature comb, knot ticks), dash patterns, flattening through a log axis, and
//! the halos that show which strand is in front where a 3D curve crosses itself.

use crate::error::Result;
use crate::flatten::{Affine, flatten_limited};
use crate::spline::{CubicSpline, Segment};
use crate::style::Style;
use crate::view::View;
use crate::view::Viewport;

use super::{FigureCurve, Halo, Overlay, OverlayKind};
use crate::fit::FittedFile;

/// Length of the longest tangent arrow and comb tooth, as a fraction of the plot diagonal.
const OVERLAY_SCALE: f64 = 0.08;

/// Pixel-space position, first and second derivative of segment `seg` at local parameter
/// `u`: exact through a linear map, central differences through a log axis.
pub(super) fn px_derivs(vp: &Viewport, seg: &Segment, u: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    if vp.is_linear() {
        let p = vp.transform.apply(seg.eval_local(u));
        let d = vp.transform.apply_linear(seg.deriv_local(u));
        let dd = vp.transform.apply_linear(seg.deriv2_local(u));
        return ([p[0], p[1]], [d[0], d[1]], [dd[0], dd[1]]);
    }
    let h = (seg.h() * 1e-4).max(1e-12);
    let at = |u: f64| vp.map(seg.eval_local(u)).unwrap_or([f64::NAN; 2]);
    let (a, p, b) = (at(u - h), at(u), at(u + h));
    let d = [(b[0] - a[0]) / (2.0 * h), (b[1] - a[1]) / (2.0 * h)];
    let dd = [
        (b[0] - 2.0 * p[0] + a[0]) / (h * h),
        (b[1] - 2.0 * p[1] + a[1]) / (h * h),
    ];
    (p, d, dd)
}

/// Overlay vertices at most for one curve: with the knots thinned to one per pixel along
/// the curve this is never reached by a figure within the size limits.
const OVERLAY_MAX_VERTICES: usize = 2_000_000;

/// Tangent arrows at the knots, a curvature comb and knot ticks, in pixels (not yet
/// clipped), and the stride `k` of the knots they are drawn at.
///
/// Bounded work: when the curve has more knots than pixels along it, the overlays are
/// drawn at every `k`-th knot only (`k` the knots per pixel, rounded up; the comb then has
/// one tooth at each such knot instead of 24 per segment), so their vertices grow with the
/// figure's size, not with the number of points.
pub(super) fn overlays(
    s: &CubicSpline,
    vp: &Viewport,
    style: &Style,
    lone: bool,
) -> (Vec<Overlay>, usize) {
    let mut out = Vec::new();
    if lone || !(style.tangents || style.curvature_comb || style.knots) {
        return (out, 1);
    }
    let line = |kind: OverlayKind, points: Vec<[f64; 2]>| Overlay { kind, points };
    let diag = (vp.plot[2] - vp.plot[0]).hypot(vp.plot[3] - vp.plot[1]);
    let n = s.segment_count();
    // (point, derivative) at every knot, pixels.
    let at_knots: Vec<([f64; 2], [f64; 2])> = (0..=n)
        .map(|i| {
            let (seg, u) = if i < n {
                (s.segment(i), 0.0)
            } else {
                let g = s.segment(n - 1);
                let h = g.h();
                (g, h)
            };
            let (p, d, _) = px_derivs(vp, &seg, u);
            (p, d)
        })
        .filter(|(p, d)| p.iter().chain(d).all(|v| v.is_finite()))
        .collect();
    // Pixels along the curve, through its knots; one knot per pixel at most.
    let length: f64 = at_knots
        .windows(2)
        .map(|w| (w[1].0[0] - w[0].0[0]).hypot(w[1].0[1] - w[0].0[1]))
        .sum();
    let per_knot = |teeth: usize| {
        5 * usize::from(style.tangents)
            + 2 * usize::from(style.knots)
            + 3 * teeth * usize::from(style.curvature_comb)
    };
    let knots = at_knots.len();
    let by_pixels = (knots as f64 / length.max(1.0)).ceil().max(1.0) as usize;
    let stride = if by_pixels == 1 && knots * per_knot(24) <= OVERLAY_MAX_VERTICES {
        1
    } else {
        let by_budget = (knots * per_knot(1)).div_ceil(OVERLAY_MAX_VERTICES);
        by_pixels.max(by_budget).max(2)
    };
    let at_knots: Vec<([f64; 2], [f64; 2])> = if stride > 1 {
        at_knots.into_iter().step_by(stride).collect()
    } else {
        at_knots
    };
    if style.tangents {
        tangent_arrows(&at_knots, style, diag, &mut out);
    }
    if style.curvature_comb {
        curvature_comb(s, vp, stride, diag, &mut out);
    }
    if style.knots {
        let half = style.stroke_width + 0.4 * style.pt(style.font_size);
        for (p, d) in &at_knots {
            let speed = d[0].hypot(d[1]);
            if speed > 0.0 {
                let nrm = [-d[1] / speed * half, d[0] / speed * half];
                out.push(line(
                    OverlayKind::KnotTick,
                    vec![
                        [p[0] - nrm[0], p[1] - nrm[1]],
                        [p[0] + nrm[0], p[1] + nrm[1]],
                    ],
                ));
            }
        }
    }
    (out, stride)
}

/// Tangent arrows `dP/dt` at the knots (`at_knots`: point and derivative, pixels), the
/// longest [`OVERLAY_SCALE`] of the plot's diagonal `diag`.
fn tangent_arrows(
    at_knots: &[([f64; 2], [f64; 2])],
    style: &Style,
    diag: f64,
    out: &mut Vec<Overlay>,
) {
    let line = |kind: OverlayKind, points: Vec<[f64; 2]>| Overlay { kind, points };
    let longest = at_knots
        .iter()
        .map(|(_, d)| d[0].hypot(d[1]))
        .fold(0.0, f64::max);
    if longest <= 0.0 {
        return;
    }
    let scale = OVERLAY_SCALE * diag / longest;
    let head = 0.25 * style.pt(style.font_size);
    for (p, d) in at_knots {
        let tip = [p[0] + d[0] * scale, p[1] + d[1] * scale];
        let len = d[0].hypot(d[1]) * scale;
        if len < 1.0 {
            continue;
        }
        let (ux, uy) = (d[0] / d[0].hypot(d[1]), d[1] / d[0].hypot(d[1]));
        let back = [tip[0] - ux * head * 1.6, tip[1] - uy * head * 1.6];
        out.push(line(OverlayKind::Tangent, vec![*p, tip]));
        out.push(line(
            OverlayKind::Tangent,
            vec![
                [back[0] - uy * head, back[1] + ux * head],
                tip,
                [back[0] + uy * head, back[1] - ux * head],
            ],
        ));
    }
}

/// The curvature comb: teeth along the normal, away from the centre of curvature, 24 per
/// segment (one per `stride`-th segment when the knots are denser than the pixels), the
/// longest [`OVERLAY_SCALE`] of `diag`, and their envelope.
fn curvature_comb(
    s: &CubicSpline,
    vp: &Viewport,
    stride: usize,
    diag: f64,
    out: &mut Vec<Overlay>,
) {
    const TEETH: usize = 24;
    let line = |kind: OverlayKind, points: Vec<[f64; 2]>| Overlay { kind, points };
    let n = s.segment_count();
    let mut teeth: Vec<([f64; 2], [f64; 2])> = Vec::new(); // (base, normal * curvature)
    let teeth_per = if stride > 1 { 1 } else { TEETH };
    for i in (0..n).step_by(stride) {
        let seg = s.segment(i);
        let last = if i + 1 == n { teeth_per } else { teeth_per - 1 };
        for j in 0..=last {
            let u = seg.h() * j as f64 / teeth_per as f64;
            let (p, d, dd) = px_derivs(vp, &seg, u);
            let speed = d[0].hypot(d[1]);
            if speed.is_nan() || speed <= 0.0 || !dd.iter().all(|v| v.is_finite()) {
                continue;
            }
            let k = (d[0] * dd[1] - d[1] * dd[0]) / speed.powi(3);
            // The comb points away from the centre of curvature.
            let normal = [d[1] / speed, -d[0] / speed];
            teeth.push((p, [normal[0] * k, normal[1] * k]));
        }
    }
    let biggest = teeth
        .iter()
        .map(|(_, v)| v[0].hypot(v[1]))
        .fold(0.0, f64::max);
    if biggest <= 0.0 {
        return;
    }
    let scale = OVERLAY_SCALE * diag / biggest;
    let tips: Vec<[f64; 2]> = teeth
        .iter()
        .map(|(p, v)| [p[0] + v[0] * scale, p[1] + v[1] * scale])
        .collect();
    for ((p, _), tip) in teeth.iter().zip(&tips) {
        out.push(line(OverlayKind::CombTooth, vec![*p, *tip]));
    }
    out.push(line(OverlayKind::CombEnvelope, tips));
}

/// Flattens `s` through a viewport with a log axis: each segment split in parameter until
/// the mapped midpoint of every piece is within `tolerance` pixels of its chord's midpoint
/// (at least 8 pieces per segment, at most 2^16). A stretch where a log axis meets a value
/// that is not positive is left out (the path breaks there). Returns the vertices made.
pub(super) fn flatten_mapped(
    s: &CubicSpline,
    vp: &Viewport,
    tolerance: f64,
    budget: usize,
    out: &mut Vec<Vec<[f64; 2]>>,
) -> Result<usize> {
    let mut made = 0usize;
    let mut current: Vec<[f64; 2]> = Vec::new();
    for i in 0..s.segment_count() {
        let seg = s.segment(i);
        let h = seg.h();
        let map = |u: f64| vp.map(seg.eval_local(u));
        // Depth-first subdivision with an explicit stack, pieces emitted left to right.
        let mut work: Vec<(f64, f64, u32)> = vec![(0.0, h, 0)];
        if current.is_empty()
            && let Some(p) = map(0.0)
        {
            current.push(p);
        }
        while let Some((u0, u1, depth)) = work.pop() {
            let (a, m, b) = (map(u0), map(0.5 * (u0 + u1)), map(u1));
            let split = depth < 3
                || match (a, m, b) {
                    (Some(a), Some(m), Some(b)) => {
                        let c = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                        (m[0] - c[0]).hypot(m[1] - c[1]) > tolerance
                    }
                    (None, None, None) => false,
                    _ => true,
                };
            if split && depth < 16 {
                let um = 0.5 * (u0 + u1);
                work.push((um, u1, depth + 1));
                work.push((u0, um, depth + 1));
                continue;
            }
            match b {
                Some(p) if a.is_some() => {
                    current.push(p);
                    made += 1;
                }
                Some(p) => {
                    if current.len() > 1 {
                        out.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                None => {
                    if current.len() > 1 {
                        out.push(std::mem::take(&mut current));
                    }
                    current.clear();
                }
            }
            if made > budget {
                return Err(crate::error::Error::InvalidOption(format!(
                    "the figure needs more than {budget} vertices; raise --tolerance"
                )));
            }
        }
    }
    if current.len() > 1 {
        out.push(current);
    }
    Ok(made)
}

/// Cuts polylines into the pieces of a dash pattern (`pattern` in multiples of `width`,
/// on and off in turn; an on length of 0 is a dot, drawn by the round caps). The phase runs
/// on across the pieces of one curve. At most 4 million pieces; beyond, the line is solid.
pub(crate) fn dash_paths(
    paths: &[Vec<[f64; 2]>],
    pattern: &[f64],
    width: f64,
) -> Vec<Vec<[f64; 2]>> {
    // On lengths exclude the round caps (half a width each end): gaps include them.
    let lens: Vec<f64> = pattern
        .iter()
        .enumerate()
        .map(|(i, f)| {
            if i % 2 == 0 {
                f * width
            } else {
                (f + 1.0) * width
            }
        })
        .collect();
    let period: f64 = lens.iter().sum();
    let total: f64 = paths
        .iter()
        .flat_map(|p| p.windows(2))
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    if period.is_nan() || period <= 0.0 || total / period * (pattern.len() as f64) > 4e6 {
        return paths.to_vec();
    }
    let mut out = Vec::new();
    let (mut k, mut left) = (0usize, lens[0]);
    for path in paths {
        if path.len() < 2 {
            out.push(path.clone());
            continue;
        }
        let mut piece: Vec<[f64; 2]> = if k % 2 == 0 {
            vec![path[0]]
        } else {
            Vec::new()
        };
        for w in path.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let mut done = 0.0;
            while len - done >= left {
                done += left;
                let t = done / len;
                let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                if k % 2 == 0 {
                    piece.push(p);
                    out.push(std::mem::take(&mut piece));
                } else {
                    piece = vec![p];
                }
                k = (k + 1) % lens.len();
                left = lens[k];
            }
            left -= len - done;
            if k % 2 == 0 {
                piece.push(b);
            }
        }
        if k % 2 == 0 && !piece.is_empty() {
            out.push(piece);
        }
    }
    // A dot of on length 0 is its two equal points: one point is enough.
    for p in &mut out {
        p.dedup();
    }
    out
}

/// Longest fine polyline (all curves) searched for crossings.
const HALO_MAX_VERTICES: usize = 400_000;

/// Where curves of a 3D view cross on the page, the nearer strand's piece around the
/// crossing, to be drawn again over a background-coloured border (a halo). Crossings of
/// neighbouring pieces of one strand are not crossings. Nothing for flat views.
pub(super) fn halos(
    file: &FittedFile,
    vp: &Viewport,
    style: &Style,
    dim: usize,
    curves: &[FigureCurve],
) -> Result<Vec<Halo>> {
    let (view, proj) = crate::view::projection(style.view.projection, dim);
    if matches!(view, View::Xy | View::Xz | View::Yz) || !vp.is_linear() {
        return Ok(Vec::new());
    }
    let (r, u) = (proj.right, proj.up);
    let toward = [
        r[1] * u[2] - r[2] * u[1],
        r[2] * u[0] - r[0] * u[2],
        r[0] * u[1] - r[1] * u[0],
    ];
    let depth_map = Affine {
        linear: [
            vp.transform.linear[0],
            vp.transform.linear[1],
            [0, 1, 2].map(|k| toward[k] * vp.box_scale[k]),
        ],
        translation: [
            vp.transform.translation[0],
            vp.transform.translation[1],
            0.0,
        ],
    };
    // Fine polylines with depth: x, y in pixels, z towards the viewer in data units.
    let mut lines: Vec<(usize, Vec<[f64; 3]>)> = Vec::new();
    let mut total = 0usize;
    for (ci, c) in file.curves.iter().enumerate() {
        if c.spline.segment_count() == 0 {
            continue;
        }
        let tol = style.tolerance.max(0.25);
        let Ok((line, _)) = flatten_limited(&c.spline, &depth_map, tol, HALO_MAX_VERTICES) else {
            return Ok(Vec::new());
        };
        total += line.points.len();
        if total > HALO_MAX_VERTICES {
            return Ok(Vec::new());
        }
        lines.push((ci, line.points));
    }
    // A grid of segments, 16 px cells.
    let cell = 16.0;
    let (cols, rows) = (
        (f64::from(style.view.width) / cell).ceil() as usize + 1,
        (f64::from(style.view.height) / cell).ceil() as usize + 1,
    );
    let mut grid: Vec<Vec<(u32, u32)>> = vec![Vec::new(); cols * rows];
    let cell_of = |v: f64, n: usize| ((v / cell).floor().max(0.0) as usize).min(n - 1);
    for (li, (_, pts)) in lines.iter().enumerate() {
        for (i, w) in pts.windows(2).enumerate() {
            let (x0, x1) = (
                cell_of(w[0][0].min(w[1][0]), cols),
                cell_of(w[0][0].max(w[1][0]), cols),
            );
            let (y0, y1) = (
                cell_of(w[0][1].min(w[1][1]), rows),
                cell_of(w[0][1].max(w[1][1]), rows),
            );
            if (x1 - x0 + 1) * (y1 - y0 + 1) > 64 {
                continue;
            }
            for y in y0..=y1 {
                for x in x0..=x1 {
                    grid[y * cols + x].push((li as u32, i as u32));
                }
            }
        }
    }
    let reach = 2.0 * style.stroke_width + 3.0;
    let mut out = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for cellv in &grid {
        for (ai, &(la, ia)) in cellv.iter().enumerate() {
            for &(lb, ib) in &cellv[ai + 1..] {
                let (la, ia, lb, ib) = (la as usize, ia as usize, lb as usize, ib as usize);
                if la == lb && ia.abs_diff(ib) < 3 {
                    continue;
                }
                let key = (
                    la.min(lb),
                    if la <= lb { ia } else { ib },
                    la.max(lb),
                    if la <= lb { ib } else { ia },
                );
                let (pa, pb) = (&lines[la].1, &lines[lb].1);
                let Some((s, t)) = intersect(pa[ia], pa[ia + 1], pb[ib], pb[ib + 1]) else {
                    continue;
                };
                if !seen.insert(key) {
                    continue;
                }
                let za = pa[ia][2] + s * (pa[ia + 1][2] - pa[ia][2]);
                let zb = pb[ib][2] + t * (pb[ib + 1][2] - pb[ib][2]);
                let (line, i, f) = if za >= zb { (la, ia, s) } else { (lb, ib, t) };
                let piece = around(&lines[line].1, i, f, reach);
                out.push(Halo {
                    points: piece,
                    color: curves
                        .get(lines[line].0)
                        .map_or(crate::style::Color::BLACK, |c| c.color),
                });
                if out.len() >= 5000 {
                    return Ok(out);
                }
            }
        }
    }
    Ok(out)
}

/// Where segments `a0`-`a1` and `b0`-`b1` cross (pixels, the first two coordinates):
/// their parameters, or `None` when they do not cross properly.
fn intersect(a0: [f64; 3], a1: [f64; 3], b0: [f64; 3], b1: [f64; 3]) -> Option<(f64, f64)> {
    let (dx, dy) = (a1[0] - a0[0], a1[1] - a0[1]);
    let (ex, ey) = (b1[0] - b0[0], b1[1] - b0[1]);
    let den = dx * ey - dy * ex;
    if den.abs() < 1e-12 {
        return None;
    }
    let (fx, fy) = (b0[0] - a0[0], b0[1] - a0[1]);
    let s = (fx * ey - fy * ex) / den;
    let t = (fx * dy - fy * dx) / den;
    ((0.0..1.0).contains(&s) && (0.0..1.0).contains(&t)).then_some((s, t))
}

/// The piece of polyline `pts` within `reach` pixels (along it) of the point at fraction
/// `f` of segment `i`.
fn around(pts: &[[f64; 3]], i: usize, f: f64, reach: f64) -> Vec<[f64; 2]> {
    let c = [
        pts[i][0] + f * (pts[i + 1][0] - pts[i][0]),
        pts[i][1] + f * (pts[i + 1][1] - pts[i][1]),
    ];
    let mut piece = walk(pts, c, (0..=i).rev(), reach);
    piece.reverse();
    piece.extend(walk(pts, c, i + 1..pts.len(), reach).into_iter().skip(1));
    piece.dedup();
    piece
}

/// From `c` through the vertices `order` of `pts` until `reach` pixels are walked: `c`,
/// the vertices passed, and the point where the walk ends.
fn walk(
    pts: &[[f64; 3]],
    c: [f64; 2],
    order: impl Iterator<Item = usize>,
    reach: f64,
) -> Vec<[f64; 2]> {
    let mut out = vec![c];
    let (mut left, mut from) = (reach, c);
    for j in order {
        let p = [pts[j][0], pts[j][1]];
        let l = (p[0] - from[0]).hypot(p[1] - from[1]);
        if l >= left {
            let t = left / l.max(1e-12);
            out.push([
                from[0] + t * (p[0] - from[0]),
                from[1] + t * (p[1] - from[1]),
            ]);
            break;
        }
        left -= l;
        out.push(p);
        from = p;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_follow_the_pattern_along_the_line() {
        // A 100 px line, width 2, dashed 3 on (6 px) and 2.6 off (7.2 px with the caps).
        let pieces = dash_paths(&[vec![[0.0, 0.0], [100.0, 0.0]]], &[3.0, 2.6], 2.0);
        assert!(pieces.len() >= 7 && pieces.len() <= 8, "{}", pieces.len());
        let first = &pieces[0];
        assert_eq!(first[0], [0.0, 0.0]);
        assert!((first.last().unwrap()[0] - 6.0).abs() < 1e-9);
        assert!((pieces[1][0][0] - 13.2).abs() < 1e-9);
        // Dots are single points 2.2 + 1 widths apart.
        let dots = dash_paths(&[vec![[0.0, 0.0], [64.0, 0.0]]], &[0.0, 2.2], 2.0);
        assert!(dots.iter().all(|d| d.len() == 1));
        assert!((dots[1][0][0] - 6.4).abs() < 1e-9);
    }

    #[test]
    fn the_piece_around_a_crossing_reaches_both_ways() {
        let pts: Vec<[f64; 3]> = (0..=10).map(|k| [f64::from(k) * 10.0, 0.0, 0.0]).collect();
        let piece = around(&pts, 4, 0.5, 12.0);
        assert_eq!(piece.first(), Some(&[33.0, 0.0]));
        assert_eq!(piece.last(), Some(&[57.0, 0.0]));
        assert!(piece.windows(2).all(|w| w[0][0] < w[1][0]));
    }

    #[test]
    fn crossing_segments_meet_once() {
        let s = intersect(
            [0.0, 0.0, 0.0],
            [2.0, 2.0, 0.0],
            [0.0, 2.0, 1.0],
            [2.0, 0.0, 1.0],
        );
        assert_eq!(s, Some((0.5, 0.5)));
        assert!(
            intersect(
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0, 1.0, 0.0]
            )
            .is_none()
        );
    }
}
