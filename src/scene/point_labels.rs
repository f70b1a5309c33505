//! Labels beside the control points, placed where they collide with nothing.

use crate::fit::FittedFile;
use crate::scene::{
    Box3d, FigureAxes, FigureCurve, LabelRequest, Obstacles, Rect, TEXT_GAP, clip_text, inside,
    marker_reach, marks, place,
};
use crate::text::TextStyle;
use crate::view::Viewport;
use crate::{Style, text};

/// Decimals that print every coordinate of the figure's points exactly, but no more than
/// one beyond what tells the closest neighbours apart: one number format per figure.
pub(super) fn coordinate_decimals(file: &FittedFile) -> usize {
    let mut exact = 0usize;
    let mut apart = 0usize;
    for c in &file.curves {
        let s = &c.spline;
        let n = s.knots().len();
        for k in 0..s.dim() {
            let mut min_gap = f64::INFINITY;
            for i in 0..n {
                let v = file.to_data(s.point(i))[k];
                while exact < 12 && {
                    let scale = 10f64.powi(exact as i32);
                    ((v * scale).round() / scale - v).abs() > 1e-9 * v.abs().max(1.0)
                } {
                    exact += 1;
                }
                if i > 0 {
                    let d = (v - file.to_data(s.point(i - 1))[k]).abs();
                    if d > 0.0 {
                        min_gap = min_gap.min(d);
                    }
                }
            }
            if min_gap.is_finite() {
                apart = apart.max((-min_gap.log10()).ceil().clamp(0.0, 12.0) as usize);
            }
        }
    }
    exact.min(apart + 1)
}

/// Point labels, placed where they overlap no other label, no tick label, title, axis
/// label, legend or marker, inside the frame (or the image); the ones with no free place
/// are left out and counted in a warning.
#[allow(clippy::too_many_arguments)]
pub(super) fn place_point_labels(
    file: &FittedFile,
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
    axes: Option<&FigureAxes>,
    box3d: Option<&Box3d>,
    legend: Option<Rect>,
    curves: &mut [FigureCurve],
    warnings: &mut Vec<String>,
) {
    let Some(mode) = &style.labels else {
        return;
    };
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let (iw, ih) = (f64::from(style.view.width), f64::from(style.view.height));
    let mut obstacles = label_obstacles(style, curves, legend);
    let frame = axes.and_then(|a| a.frame);
    // Inside the frame (so clear of ticks, tick labels, axis labels and title), else inside
    // the image and below the title.
    let region = match frame {
        Some(f) => {
            let w = axes.map_or(1.0, |a| a.line_width) + 1.0;
            [f[0] + w, f[1] + w, f[2] - w, f[3] - w]
        }
        None => [1.0, 1.0, iw - 1.0, ih - 1.0],
    };
    if frame.is_none()
        && let Some(a) = axes
        && a.title.is_some()
    {
        obstacles.add_box([0.0, 0.0, iw, vp.plot[1] - TEXT_GAP * font]);
    }
    if let Some(b) = box3d {
        for (c, t) in b.labels.iter().chain(&b.names) {
            let w = ts.width_plain(t, font);
            obstacles.add_box([
                c[0] - w / 2.0,
                c[1] - line / 2.0,
                c[0] + w / 2.0,
                c[1] + line / 2.0,
            ]);
        }
    }
    let decimals = coordinate_decimals(file);
    let minus = |s: String| {
        if style.ascii_minus {
            s
        } else {
            crate::text::minus_signs(&s)
        }
    };
    let (mut total, mut dropped) = (0usize, 0usize);
    // Bounded work: once the figure is full (labels cover the region, or this many in a
    // row find no room), the rest are counted as left out without being placed.
    const MISSES_WHEN_FULL: usize = 1000;
    let region_area = (region[2] - region[0]).max(0.0) * (region[3] - region[1]).max(0.0);
    let (mut misses, mut covered, mut full) = (0usize, 0.0f64, false);
    for (c, fc) in file.curves.iter().zip(curves.iter_mut()) {
        let s = &c.spline;
        let n = s.segment_count();
        let shown = if s.is_closed() { n } else { n + 1 };
        for i in 0..shown {
            if full {
                total += 1;
                dropped += 1;
                continue;
            }
            let point = s.point(i);
            let label = label_text(mode, file, c, i, decimals, &minus);
            if label.is_empty() {
                continue;
            }
            let Some(p) = vp.map(point) else { continue };
            if vp.clipped && !inside(p, vp.plot) {
                continue;
            }
            let nrm = outward(vp, s, i);
            total += 1;
            let request = LabelRequest {
                point: p,
                normal: nrm,
                width: ts.width(&label, font),
                height: line,
                clearance: marker_reach(style, fc) + 0.3 * font,
            };
            match place::place_one(&request, &mut obstacles, region) {
                Some(c) => {
                    fc.labels.push((c, label));
                    misses = 0;
                    covered += request.width * request.height;
                }
                None => {
                    dropped += 1;
                    misses += 1;
                }
            }
            full = misses >= MISSES_WHEN_FULL || covered >= region_area;
        }
    }
    if dropped > 0 {
        warnings.push(format!(
            "{dropped} of {total} point labels left out: no room for them without overlapping other text, markers or the plot's edge"
        ));
    }
}

/// What a point label may not cover: markers, curves, overlays, the legend.
fn label_obstacles(style: &Style, curves: &[FigureCurve], legend: Option<Rect>) -> Obstacles {
    let mut obstacles = Obstacles::new(
        f64::from(style.view.width),
        f64::from(style.view.height),
        32.0,
    );
    for c in curves {
        let r = marker_reach(style, c);
        for p in &c.points {
            obstacles.add_box([p[0] - r, p[1] - r, p[0] + r, p[1] + r]);
        }
        for p in &c.paths {
            obstacles.add_polyline(p);
        }
        for o in &c.overlays {
            obstacles.add_polyline(&o.points);
        }
    }
    if let Some(l) = legend {
        obstacles.add_box(l);
    }
    obstacles
}

/// The label of knot `i` of curve `c`: its index, its coordinates in data units (to
/// `decimals` places, no "-0"), or its label-column text.
fn label_text(
    mode: &crate::style::PointLabels,
    file: &FittedFile,
    c: &crate::fit::FittedCurve,
    i: usize,
    decimals: usize,
    minus: &dyn Fn(String) -> String,
) -> String {
    let s = &c.spline;
    match mode {
        crate::style::PointLabels::Index => format!("P{i}"),
        crate::style::PointLabels::Coords => {
            let c: Vec<String> = file.to_data(s.point(i))[..s.dim()]
                .iter()
                .map(|&v| {
                    let t = format!("{v:.decimals$}");
                    minus(if t.trim_start_matches(['-', '0', '.']).is_empty() {
                        t.trim_start_matches('-').to_string()
                    } else {
                        t
                    })
                })
                .collect();
            format!("({})", c.join(", "))
        }
        crate::style::PointLabels::Column(_) => c
            .labels
            .as_deref()
            .and_then(|c| c.get(i))
            .map(|l| clip_text(l))
            .unwrap_or_default(),
    }
}

/// The unit normal at knot `i` pointing away from the centre of curvature (or up on the
/// page for a straight piece), in pixels.
fn outward(vp: &Viewport, s: &crate::spline::CubicSpline, i: usize) -> [f64; 2] {
    let n = s.segment_count();
    let (d, dd) = if n == 0 {
        ([1.0, 0.0], [0.0, 0.0])
    } else if i < n {
        let (_, d, dd) = marks::px_derivs(vp, &s.segment(i), 0.0);
        (d, dd)
    } else {
        let g = s.segment(n - 1);
        let (_, d, dd) = marks::px_derivs(vp, &g, g.h());
        (d, dd)
    };
    let speed = d[0].hypot(d[1]).max(1e-300);
    let cross = d[0] * dd[1] - d[1] * dd[0];
    let nrm = [d[1] / speed, -d[0] / speed];
    if cross < 0.0 || (cross == 0.0 && nrm[1] > 0.0) {
        [-nrm[0], -nrm[1]]
    } else {
        nrm
    }
}
