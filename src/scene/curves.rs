//! The curves in pixels: flattened, clipped to the plot, cut where markers hide them.

use crate::Style;
use crate::error::{Error, Result};
use crate::fit::FittedFile;
use crate::scene::{
    COVER_WORTH_IT, FigureCurve, Look, MAX_VERTICES, MarkerCover, Overlay, clip_into,
    clip_polyline, flatten_fast_runs, flatten_per_segment_limited, hidden_segments, inside, look,
    marks, series_name, sparse_enough,
};
use crate::style::{Dash, MarkerShape};
use crate::util::timing::Timings;
use crate::view::Viewport;

/// Half the size of what is drawn at a curve's points (for keeping text off them).
pub(super) fn marker_reach(style: &Style, c: &FigureCurve) -> f64 {
    if c.lone {
        (style.marker_size / 2.0).max(style.stroke_width)
    } else if c.marker == MarkerShape::None && c.first_marker == MarkerShape::None {
        style.stroke_width / 2.0
    } else {
        style.marker_size / 2.0 + 1.0
    }
}

/// The curves in pixels: markers, flattened and clipped paths (dashed when asked), and
/// overlays; with the looks of their series.
/// Where each curve's markers go, pixels: its knots (a closed curve's last is its first)
/// inside the figure.
pub(super) fn marker_points(file: &FittedFile, vp: &Viewport) -> Vec<Vec<[f64; 2]>> {
    file.curves
        .iter()
        .map(|c| {
            let s = &c.spline;
            let knots = s.knots().len();
            let shown = if s.is_closed() { knots - 1 } else { knots };
            // A smoothing spline's markers are the measured points, off the curve.
            let point = |k: usize| {
                c.smoothing
                    .as_ref()
                    .map_or_else(|| s.point(k), |m| m.measured[k])
            };
            if vp.is_linear() && !vp.clipped {
                // Every knot maps and none is clipped: written in place.
                let mut out = vec![[0.0f64; 2]; shown];
                crate::util::parallel::fill(&mut out, 8192, |start, chunk| {
                    for (k, p) in (start..).zip(chunk.iter_mut()) {
                        let q = vp.transform.apply(point(k));
                        *p = [q[0], q[1]];
                    }
                });
                return out;
            }
            crate::util::parallel::pieces(shown, 8192, |r| {
                r.filter_map(|k| vp.map(point(k)))
                    .filter(|p| !vp.clipped || inside(*p, vp.plot))
                    .collect::<Vec<_>>()
            })
            .concat()
        })
        .collect()
}

/// `--marker auto` draws no markers in this viewport (the points are too close), and no
/// first marker is asked for: the layout needs no room for markers.
pub(super) fn auto_markers_off(file: &FittedFile, style: &Style, vp: &Viewport) -> bool {
    style.marker == MarkerShape::Auto
        && style.mark_start.is_none()
        && !sparse_enough(&marker_points(file, vp), style.marker_size)
}

/// `markers_off`: `--marker auto` was decided to draw none (see [`auto_markers_off`]).
pub(super) fn build_curves(
    file: &FittedFile,
    style: &Style,
    vp: &Viewport,
    markers_off: bool,
    timings: &mut Timings,
    clock: &mut std::time::Instant,
) -> Result<(Vec<FigureCurve>, Vec<Look>)> {
    let bounds = clip_bounds(style, vp);
    let mut curves = Vec::with_capacity(file.curves.len());
    // Every curve of the figure shares one budget of vertices.
    let mut budget = MAX_VERTICES;
    // Where the markers go (pass 1), and which segments they hide (pass 2).
    let markers = marker_points(file, vp);
    let sparse = !markers_off
        && (style.marker != MarkerShape::Auto || sparse_enough(&markers, style.marker_size));
    let count = file.curves.iter().map(|c| c.series + 1).max().unwrap_or(0);
    let looks: Vec<Look> = file
        .curves
        .iter()
        .map(|c| look(style, c.series, count, sparse))
        .collect();
    let hidden = hidden_under_markers(file, style, vp, &markers, &looks);
    timings.view += Timings::lap(clock);
    for (((c, points), hidden), look) in file.curves.iter().zip(markers).zip(hidden).zip(&looks) {
        let s = &c.spline;
        let lone = s.segment_count() == 0;
        let mut paths = Vec::new();
        if !lone {
            budget -= curve_paths(s, style, vp, hidden.as_deref(), bounds, budget, &mut paths)?;
        }
        let mut closed = s.is_closed() && paths.len() == 1 && paths[0].len() > 2 && {
            let p = &paths[0];
            p[0] == p[p.len() - 1]
        };
        if let Some(pattern) = look.dash.pattern() {
            paths = marks::dash_paths(&paths, pattern, style.stroke_width);
            closed = false;
        }
        let (made, overlay_stride) = marks::overlays(s, vp, style, lone);
        // The overlays share the figure's vertex budget.
        let needed: usize = made.iter().map(|o| o.points.len()).sum();
        if needed > budget {
            return Err(Error::LimitExceeded(format!(
                "the figure and its overlays need more than {MAX_VERTICES} vertices; raise --tolerance or drop an overlay"
            )));
        }
        budget -= needed;
        let mut overlays = Vec::new();
        if let (true, Some(sm)) = (style.interpolant, &c.smoothing) {
            budget -= interpolant_overlays(s, sm, style, vp, bounds, budget, &mut overlays)?;
        }
        if let (true, Some(sm)) = (style.residuals, &c.smoothing) {
            for (k, m) in sm.measured.iter().enumerate() {
                if let (Some(a), Some(b)) = (vp.map(*m), vp.map(s.point(k))) {
                    for piece in clip_polyline(&[a, b], vp.plot) {
                        overlays.push(Overlay {
                            kind: crate::scene::OverlayKind::Residual,
                            points: piece,
                        });
                    }
                }
            }
        }
        for o in made {
            for piece in clip_polyline(&o.points, vp.plot) {
                overlays.push(Overlay {
                    kind: o.kind,
                    points: piece,
                });
            }
        }
        curves.push(FigureCurve {
            paths,
            closed,
            points,
            color: look.color,
            lone,
            overlays,
            labels: Vec::new(),
            name: series_name(file, style, c.series),
            marker: look.marker,
            first_marker: look.first_marker,
            dash: look.dash,
            overlay_stride,
        });
    }
    Ok((curves, looks))
}

/// The interpolating spline through a smoothed curve's measured points (the smoothing
/// spline's knots and ends), flattened as the curves are, as overlays; returns the
/// vertices used.
fn interpolant_overlays(
    s: &crate::spline::CubicSpline,
    sm: &crate::fit::SmoothingReport,
    style: &Style,
    vp: &Viewport,
    bounds: [f64; 4],
    budget: usize,
    overlays: &mut Vec<Overlay>,
) -> Result<usize> {
    let ends = crate::FitOptions {
        end_condition: if s.is_closed() {
            crate::EndCondition::Periodic
        } else {
            crate::EndCondition::Natural
        },
        ..crate::FitOptions::default()
    };
    let Ok(through) =
        crate::spline::CubicSpline::fit(&sm.measured, s.dim(), s.knots().to_vec(), ends)
    else {
        return Ok(0);
    };
    let mut paths = Vec::new();
    let used = curve_paths(&through, style, vp, None, bounds, budget, &mut paths)?;
    overlays.extend(paths.into_iter().map(|points| Overlay {
        kind: crate::scene::OverlayKind::Interpolant,
        points,
    }));
    Ok(used)
}

/// The rectangle curves are clipped to, pixels: the plot (or the image) with room for a
/// stroke and a marker around it.
fn clip_bounds(style: &Style, vp: &Viewport) -> [f64; 4] {
    let pad = style.stroke_width + style.marker_size + 2.0;
    if vp.clipped {
        [
            vp.plot[0] - pad,
            vp.plot[1] - pad,
            vp.plot[2] + pad,
            vp.plot[3] + pad,
        ]
    } else {
        [
            -pad,
            -pad,
            f64::from(style.view.width) + pad,
            f64::from(style.view.height) + pad,
        ]
    }
}

/// For each curve that can be culled, which segments its markers hide: those under one or
/// two of their own markers' cores, then, when many are left, those under the union of
/// every marker's core. Culling works on the linear map of solid curves only (a dash
/// pattern's phase runs along the whole curve).
fn hidden_under_markers(
    file: &FittedFile,
    style: &Style,
    vp: &Viewport,
    markers: &[Vec<[f64; 2]>],
    looks: &[Look],
) -> Vec<Option<Vec<bool>>> {
    let cull = |c: &crate::fit::FittedCurve, l: &Look| {
        vp.is_linear()
            && style.per_segment.is_none()
            && l.dash == Dash::Solid
            && c.spline.segment_count() > 0
            // Markers away from the curve hide none of it.
            && c.smoothing.is_none()
    };
    let mut hidden: Vec<Option<Vec<bool>>> = file
        .curves
        .iter()
        .zip(looks)
        .zip(markers)
        .map(|((c, l), m)| {
            cull(c, l)
                .then(|| hidden_segments(&c.spline, vp, style, l, m))
                .flatten()
        })
        .collect();
    let visible: usize = file
        .curves
        .iter()
        .zip(&hidden)
        .map(|(c, h)| match h {
            Some(h) => h.iter().filter(|&&x| !x).count(),
            None => c.spline.segment_count(),
        })
        .sum();
    if visible > COVER_WORTH_IT
        && vp.is_linear()
        && style.per_segment.is_none()
        && let Some(cover) = MarkerCover::build(file, style, markers, looks)
    {
        for ((c, h), l) in file.curves.iter().zip(hidden.iter_mut()).zip(looks) {
            if cull(c, l) {
                cover.hide(&c.spline, vp, style, h);
            }
        }
    }
    hidden
}

/// Flattens spline `s` into pixel polylines clipped to `bounds`, appended to `paths`:
/// through the log mapping, only the runs of segments that markers do not `hidden`, per
/// segment, or whole. Returns the vertices it used of `budget`.
fn curve_paths(
    s: &crate::spline::CubicSpline,
    style: &Style,
    vp: &Viewport,
    hidden: Option<&[bool]>,
    bounds: [f64; 4],
    budget: usize,
    paths: &mut Vec<Vec<[f64; 2]>>,
) -> Result<usize> {
    if !vp.is_linear() {
        let mut pieces = Vec::new();
        let made = marks::flatten_mapped(s, vp, style.tolerance, budget, &mut pieces)?;
        for p in pieces {
            clip_into(p, bounds, paths);
        }
        return Ok(made.min(budget));
    }
    if let Some(n) = style.per_segment {
        let line = flatten_per_segment_limited(s, &vp.transform, n, budget)?;
        let pts: Vec<[f64; 2]> = line.points.iter().map(|p| [p[0], p[1]]).collect();
        let made = pts.len().min(budget);
        clip_into(pts, bounds, paths);
        return Ok(made);
    }
    // Only the runs of segments that markers do not hide are flattened and stroked.
    let runs = match hidden {
        Some(hidden) => visible_runs(&hidden[..s.segment_count().min(hidden.len())]),
        None => std::iter::once(0..usize::MAX).collect(),
    };
    let mut used = 0usize;
    for pts in flatten_fast_runs(s, &vp.transform, style.tolerance, budget, &runs)? {
        used += pts.len();
        clip_into(pts, bounds, paths);
    }
    Ok(used.min(budget))
}

/// The runs of segments that are not `hidden`.
fn visible_runs(hidden: &[bool]) -> Vec<std::ops::Range<usize>> {
    let n = hidden.len();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if hidden[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && !hidden[i] {
            i += 1;
        }
        runs.push(start..i);
    }
    runs
}
