//! A figure in device pixels: the flattened, clipped curves and their control points,
//! ready to be drawn. All numerics happen here, none in the renderer.

use crate::FittedFile;
use crate::axes;
use crate::error::Result;
use crate::flatten::{Affine, flatten, flatten_per_segment};
use crate::style::{Color, PALETTE, Style, View};
use crate::text;
use crate::view::{Viewport, viewport, viewport_in};

/// One curve of a figure, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureCurve {
    /// Polylines to stroke (one, or several where clipping cut the curve).
    pub paths: Vec<Vec<[f64; 2]>>,
    /// True when the single path is a closed loop.
    pub closed: bool,
    /// The control points (the fitted points), pixels.
    pub points: Vec<[f64; 2]>,
    /// Curve colour.
    pub color: Color,
    /// A lone point: no curve, only its marker.
    pub lone: bool,
}

/// Axes, grid and titles in device pixels: what the renderer draws around the plot.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureAxes {
    /// The frame `[left, top, right, bottom]` (the plot area), or `None` without axes.
    pub frame: Option<[f64; 4]>,
    /// Ticks along the bottom: pixel column and label.
    pub x_ticks: Vec<(f64, String)>,
    /// Ticks along the left: pixel row and label.
    pub y_ticks: Vec<(f64, String)>,
    /// A common factor of the x labels ("x 1e7"), shown at the axis end.
    pub x_exponent: Option<String>,
    /// A common factor of the y labels.
    pub y_exponent: Option<String>,
    /// Grid lines at the ticks.
    pub grid: bool,
    /// Text size, pixels per em.
    pub font_px: f64,
    /// Tick length, pixels.
    pub tick_len: f64,
    /// Width of frame, tick and grid lines, pixels (0.75 pt).
    pub line_width: f64,
    /// Title above the plot.
    pub title: Option<String>,
    /// Label below the x tick labels.
    pub xlabel: Option<String>,
    /// Label left of the y tick labels (rotated).
    pub ylabel: Option<String>,
}

/// Everything to draw, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// The plot area `[left, top, right, bottom]`.
    pub plot: [f64; 4],
    /// Clip drawing to the plot area (a fixed data window was given).
    pub clipped: bool,
    /// The curves in file order.
    pub curves: Vec<FigureCurve>,
    /// Axes and titles, when asked for.
    pub axes: Option<FigureAxes>,
}

/// Builds the figure of every curve of `file`: the viewport from their exact extent (or
/// the style's window), each curve flattened within `style.tolerance` pixels (or at
/// `style.per_segment` steps), clipped, with palette colours unless one is given.
pub fn build_figure(file: &FittedFile, style: &Style) -> Result<Figure> {
    style.validate()?;
    let splines: Vec<_> = file.curves.iter().map(|c| &c.spline).collect();
    let dim = splines.first().map_or(2, |s| s.dim());
    let (vp, axes) = layout(&splines, dim, style)?;
    let pad = style.stroke_width + style.marker_size + 2.0;
    let bounds = if vp.clipped {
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
            f64::from(style.width) + pad,
            f64::from(style.height) + pad,
        ]
    };
    let mut curves = Vec::with_capacity(file.curves.len());
    for (i, c) in file.curves.iter().enumerate() {
        let s = &c.spline;
        let color = style.stroke_color.unwrap_or(PALETTE[i % PALETTE.len()]);
        let knots = s.knots().len();
        let shown = if s.is_closed() { knots - 1 } else { knots };
        let points: Vec<[f64; 2]> = (0..shown)
            .map(|k| to_px(&vp.transform, s.point(k)))
            .filter(|p| !vp.clipped || inside(*p, vp.plot))
            .collect();
        let lone = s.segment_count() == 0;
        let paths = if lone {
            Vec::new()
        } else {
            let line = match style.per_segment {
                Some(n) => flatten_per_segment(s, &vp.transform, n),
                None => flatten(s, &vp.transform, style.tolerance)?.0,
            };
            let pts: Vec<[f64; 2]> = line.points.iter().map(|p| [p[0], p[1]]).collect();
            clip_polyline(&pts, bounds)
        };
        let closed = s.is_closed() && paths.len() == 1 && paths[0].len() > 2 && {
            let p = &paths[0];
            p[0] == p[p.len() - 1]
        };
        curves.push(FigureCurve {
            paths,
            closed,
            points,
            color,
            lone,
        });
    }
    Ok(Figure {
        width: style.width,
        height: style.height,
        plot: vp.plot,
        clipped: vp.clipped,
        curves,
        axes,
    })
}

/// Gaps around text, in ems.
const TEXT_GAP: f64 = 0.4;

/// The viewport, and the axes when asked for: margins grow to fit the tick labels and
/// titles, the ticks come from the window the plot area actually shows (two passes, since
/// the labels' size moves the plot area and equal scales move the window).
fn layout(
    splines: &[&crate::spline::CubicSpline],
    dim: usize,
    style: &Style,
) -> Result<(Viewport, Option<FigureAxes>)> {
    let wants_axes = style.axes || style.grid;
    let has_text = wants_axes || style.title.is_some();
    if !has_text {
        return Ok((viewport(splines, dim, style)?, None));
    }
    let (view, _) = crate::view::projection(style, dim);
    let plane = matches!(view, View::Xy | View::Xz | View::Yz);
    let draw_axes = wants_axes && plane;
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let gap = TEXT_GAP * font;
    let tick_len = 0.5 * font;
    let width = |s: &str| text::text_width(s, font);
    let (w, h) = (f64::from(style.width), f64::from(style.height));
    let m = style.margin;

    // Inside a frame the curve keeps clear of it by half a marker.
    let pad = if draw_axes {
        0.5 * style.marker_size.max(style.stroke_width) + 2.0
    } else {
        0.0
    };
    let mut plot = [m, m, w - m, h - m];
    let mut result = None;
    for _ in 0..3 {
        let inner = [plot[0] + pad, plot[1] + pad, plot[2] - pad, plot[3] - pad];
        let vp = viewport_in(splines, dim, style, inner)?;
        let (xw, yw) = vp.window_of(plot);
        let (x_len, y_len) = (plot[2] - plot[0], plot[3] - plot[1]);
        // About one tick per five ems across and three and a half down; the overlap check
        // thins them where labels are wide.
        let target = |len: f64, ems: f64| ((len / (ems * font)).round() as usize).clamp(3, 10);
        let xt = draw_axes
            .then(|| axes::ticks(xw[0], xw[1], target(x_len, 5.0), x_len, 2.0 * gap, &width));
        // Vertical labels only need their height to fit.
        let yt =
            draw_axes.then(|| axes::ticks(yw[0], yw[1], target(y_len, 3.5), y_len, gap, &|_| line));
        let label_w = yt.as_ref().map_or(0.0, |t| {
            t.ticks.iter().map(|k| width(&k.label)).fold(0.0, f64::max)
        });
        let left =
            m + if draw_axes {
                tick_len + gap + label_w
            } else {
                0.0
            } + if draw_axes && style.ylabel.is_some() {
                line + gap
            } else {
                0.0
            };
        let bottom =
            m + if draw_axes {
                tick_len + gap + line
            } else {
                0.0
            } + if draw_axes && style.xlabel.is_some() {
                line + gap
            } else {
                0.0
            };
        let exp_line = yt.as_ref().is_some_and(|t| t.exponent != 0);
        let top =
            m + if style.title.is_some() {
                1.2 * line + gap
            } else {
                0.0
            } + if draw_axes { 0.5 * line } else { 0.0 }
                + if exp_line { line } else { 0.0 };
        let last_x = xt
            .as_ref()
            .and_then(|t| t.ticks.last())
            .map_or(0.0, |k| width(&k.label) / 2.0);
        let x_exp_w = xt
            .as_ref()
            .filter(|t| t.exponent != 0)
            .map_or(0.0, |t| width(&exponent_text(t.exponent)) + gap);
        let right = m + last_x.max(x_exp_w);
        let next = [left, top, w - right, h - bottom];
        let settled = next.iter().zip(&plot).all(|(a, b)| (a - b).abs() < 0.5);
        let to_px = |t: &Option<axes::AxisTicks>, f: &dyn Fn(f64) -> f64| -> Vec<(f64, String)> {
            t.as_ref().map_or_else(Vec::new, |t| {
                t.ticks
                    .iter()
                    .map(|k| (f(k.value), k.label.clone()))
                    .collect()
            })
        };
        let fig_axes = FigureAxes {
            frame: draw_axes.then_some(plot),
            x_ticks: to_px(&xt, &|v| vp.x_px(v)),
            y_ticks: to_px(&yt, &|v| vp.y_px(v)),
            x_exponent: xt
                .as_ref()
                .filter(|t| t.exponent != 0)
                .map(|t| exponent_text(t.exponent)),
            y_exponent: yt
                .as_ref()
                .filter(|t| t.exponent != 0)
                .map(|t| exponent_text(t.exponent)),
            grid: style.grid && draw_axes,
            font_px: font,
            tick_len,
            line_width: style.pt(0.75).max(1.0),
            title: style.title.clone(),
            xlabel: style.xlabel.clone().filter(|_| draw_axes),
            ylabel: style.ylabel.clone().filter(|_| draw_axes),
        };
        result = Some((vp, fig_axes));
        if settled {
            break;
        }
        plot = next;
    }
    let (vp, a) = result.expect("the layout loop runs at least once");
    Ok((vp, Some(a)))
}

fn exponent_text(e: i32) -> String {
    format!("\u{d7}1e{e}")
}

/// The viewport of a file's curves under a style (for tests and tools that map data to
/// pixels the way the renderer does).
pub fn file_viewport(file: &FittedFile, style: &Style) -> Result<Viewport> {
    let splines: Vec<_> = file.curves.iter().map(|c| &c.spline).collect();
    viewport(&splines, splines.first().map_or(2, |s| s.dim()), style)
}

fn to_px(m: &Affine, p: [f64; 3]) -> [f64; 2] {
    let q = m.apply(p);
    [q[0], q[1]]
}

fn inside(p: [f64; 2], r: [f64; 4]) -> bool {
    p[0] >= r[0] && p[0] <= r[2] && p[1] >= r[1] && p[1] <= r[3]
}

/// Cuts a polyline to the rectangle `[left, top, right, bottom]` (Liang-Barsky on each
/// chord), starting a new path wherever the curve leaves and re-enters.
fn clip_polyline(pts: &[[f64; 2]], r: [f64; 4]) -> Vec<Vec<[f64; 2]>> {
    let mut paths: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    if pts.len() == 1 {
        return vec![pts.to_vec()];
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if inside(a, r) && inside(b, r) {
            if current.is_empty() {
                current.push(a);
            }
            current.push(b);
            continue;
        }
        match clip_segment(a, b, r) {
            Some((p, q)) => {
                if current.last() != Some(&p) {
                    if current.len() > 1 {
                        paths.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                current.push(q);
                if q != b {
                    paths.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() > 1 {
                    paths.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        paths.push(current);
    }
    paths
}

/// Liang-Barsky: the part of the segment `a`-`b` inside the rectangle, if any.
fn clip_segment(a: [f64; 2], b: [f64; 2], r: [f64; 4]) -> Option<([f64; 2], [f64; 2])> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] - r[0]),
        (dx, r[2] - a[0]),
        (-dy, a[1] - r[1]),
        (dy, r[3] - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * dx, a[1] + t * dy];
    Some((
        if t0 > 0.0 { at(t0) } else { a },
        if t1 < 1.0 { at(t1) } else { b },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_splits_a_polyline_that_leaves_and_returns() {
        let r = [0.0, 0.0, 10.0, 10.0];
        let pts = [
            [1.0, 5.0],
            [5.0, 5.0],
            [15.0, 5.0],
            [20.0, 5.0],
            [5.0, 6.0],
            [5.0, 8.0],
        ];
        let paths = clip_polyline(&pts, r);
        assert_eq!(paths.len(), 2);
        assert_eq!(paths[0], vec![[1.0, 5.0], [5.0, 5.0], [10.0, 5.0]]);
        assert_eq!(paths[1][0][0], 10.0);
        assert_eq!(*paths[1].last().unwrap(), [5.0, 8.0]);
        let inside_only = clip_polyline(&[[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]], r);
        assert_eq!(inside_only, vec![vec![[1.0, 1.0], [2.0, 2.0], [3.0, 1.0]]]);
        assert!(clip_polyline(&[[20.0, 20.0], [30.0, 30.0]], r).is_empty());
    }
}
