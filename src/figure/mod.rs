//! A figure in device pixels: the flattened, clipped curves and their control points,
//! ready to be drawn. All numerics happen here, none in the renderer.

use crate::FittedFile;
use crate::axes;
use crate::error::Result;
use crate::flatten::{Affine, MAX_VERTICES, flatten_fast_points, flatten_per_segment_limited};
use crate::style::{Color, MarkerShape, PALETTE, Style, View};
use crate::text::{self, TextStyle};

pub mod display;
use crate::timing::Timings;
use crate::view::{Viewport, viewport, viewport_in};

/// One curve of a figure, in device pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureCurve {
    /// Polylines to stroke (one, or several where clipping cut the curve, or where a
    /// stretch lies wholly under opaque markers drawn over it and is left out).
    pub paths: Vec<Vec<[f64; 2]>>,
    /// True when the single path is a closed loop.
    pub closed: bool,
    /// The control points (the fitted points), pixels.
    pub points: Vec<[f64; 2]>,
    /// Curve colour.
    pub color: Color,
    /// A lone point: no curve, only its marker.
    pub lone: bool,
    /// Diagnostic overlays (tangent arrows, curvature comb, knot ticks): thin polylines.
    pub overlays: Vec<Vec<[f64; 2]>>,
    /// Point labels: the centre of each label and its text.
    pub labels: Vec<([f64; 2], String)>,
    /// The curve's name for a legend.
    pub name: String,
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
    /// The title as set: one line, or two when it is wider than the image.
    pub title_lines: Vec<String>,
    /// The title's size, pixels per em (smaller than 1.2 x the font when even two lines
    /// would not fit).
    pub title_px: f64,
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
    /// The legend box `[left, top, right, bottom]`, in the plot corner the curves cross least.
    pub legend: Option<[f64; 4]>,
    /// The legend's entries: one per series, its name and colour.
    pub legend_entries: Vec<(String, Color)>,
    /// Text size for labels and the legend, pixels per em.
    pub font_px: f64,
    /// Width of overlay lines, pixels.
    pub overlay_width: f64,
}

/// Builds the figure of every curve of `file`: the viewport from their exact extent (or
/// the style's window), each curve flattened within `style.tolerance` pixels (or at
/// `style.per_segment` steps), clipped, with palette colours unless one is given.
pub fn build_figure(file: &FittedFile, style: &Style) -> Result<Figure> {
    build_figure_timed(file, style, &mut Timings::default())
}

/// [`build_figure`], adding the time of the view and of flattening to `timings`.
pub fn build_figure_timed(
    file: &FittedFile,
    style: &Style,
    timings: &mut Timings,
) -> Result<Figure> {
    let mut clock = std::time::Instant::now();
    style.validate()?;
    let ts = TextStyle::from_style(style)?;
    // A file's name line (an airfoil's name, say) titles a figure with axes.
    let titled;
    let style = if style.title.is_none() && (style.axes || style.grid) && file.title.is_some() {
        titled = Style {
            title: file.title.clone(),
            ..style.clone()
        };
        &titled
    } else {
        style
    };
    let splines: Vec<_> = file.curves.iter().map(|c| &c.spline).collect();
    let dim = splines.first().map_or(2, |s| s.dim());
    let (vp, axes) = layout(&splines, dim, style, &ts)?;
    timings.view += Timings::lap(&mut clock);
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
    // Every curve of the figure shares one budget of vertices.
    let mut budget = MAX_VERTICES;
    // Where the markers go (pass 1), and which segments they hide (pass 2): the segments
    // under one or two of their own markers' cores, then, when many are left, those under
    // the union of every marker's core.
    let markers: Vec<Vec<[f64; 2]>> = file
        .curves
        .iter()
        .map(|c| {
            let s = &c.spline;
            let knots = s.knots().len();
            let shown = if s.is_closed() { knots - 1 } else { knots };
            (0..shown)
                .map(|k| to_px(&vp.transform, s.point(k)))
                .filter(|p| !vp.clipped || inside(*p, vp.plot))
                .collect()
        })
        .collect();
    let mut hidden: Vec<Option<Vec<bool>>> = file
        .curves
        .iter()
        .map(|c| {
            let color = series_color(style, c.series);
            (style.per_segment.is_none() && c.spline.segment_count() > 0)
                .then(|| hidden_segments(&c.spline, &vp, style, color))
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
        && style.per_segment.is_none()
        && let Some(cover) = MarkerCover::build(file, style, &markers)
    {
        for (c, h) in file.curves.iter().zip(hidden.iter_mut()) {
            if c.spline.segment_count() > 0 {
                cover.hide(&c.spline, &vp, style, h);
            }
        }
    }
    for ((c, points), hidden) in file.curves.iter().zip(markers).zip(hidden) {
        let s = &c.spline;
        let color = series_color(style, c.series);
        let lone = s.segment_count() == 0;
        let paths = if lone {
            Vec::new()
        } else if let Some(hidden) = hidden {
            // Only the runs of segments that markers do not hide are flattened and stroked.
            let mut paths = Vec::new();
            let n = s.segment_count();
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
                let mut pts = Vec::new();
                let made = flatten_fast_points(
                    s,
                    &vp.transform,
                    style.tolerance,
                    budget,
                    start..i,
                    &mut pts,
                )?;
                budget = budget.saturating_sub(made);
                clip_into(pts, bounds, &mut paths);
            }
            paths
        } else {
            let pts = match style.per_segment {
                Some(n) => {
                    let line = flatten_per_segment_limited(s, &vp.transform, n, budget)?;
                    line.points.iter().map(|p| [p[0], p[1]]).collect()
                }
                None => {
                    let mut pts = Vec::new();
                    flatten_fast_points(
                        s,
                        &vp.transform,
                        style.tolerance,
                        budget,
                        0..usize::MAX,
                        &mut pts,
                    )?;
                    pts
                }
            };
            budget = budget.saturating_sub(pts.len());
            let mut paths = Vec::new();
            clip_into(pts, bounds, &mut paths);
            paths
        };
        let closed = s.is_closed() && paths.len() == 1 && paths[0].len() > 2 && {
            let p = &paths[0];
            p[0] == p[p.len() - 1]
        };
        let overlays = overlays(s, &vp, style, lone);
        let labels = point_labels(s, c.labels.as_deref(), &vp, style, &ts, vp.clipped);
        let name = series_name(file, c.series);
        curves.push(FigureCurve {
            paths,
            closed,
            points,
            color,
            lone,
            overlays,
            labels,
            name,
        });
    }
    timings.flatten += Timings::lap(&mut clock);
    let series_count = file.curves.iter().map(|c| c.series + 1).max().unwrap_or(0);
    // As many entries as fit the plot's height; the rest are counted in a last line.
    let font = style.pt(style.font_size);
    let row = text::ascent(font) + text::descent(font) + 0.3 * font;
    let fits = (((vp.plot[3] - vp.plot[1] - font) / row).floor().max(1.0)) as usize;
    let shown = if series_count > fits {
        fits - 1
    } else {
        series_count
    };
    let mut legend_entries: Vec<(String, Color)> = (0..shown)
        .map(|s| (series_name(file, s), series_color(style, s)))
        .collect();
    if shown < series_count {
        legend_entries.push((
            format!("and {} more", series_count - shown),
            Color::TRANSPARENT,
        ));
    }
    let legend = (style.legend && legend_entries.len() > 1)
        .then(|| legend_box(&legend_entries, &curves, vp.plot, style, &ts));
    Ok(Figure {
        width: style.width,
        height: style.height,
        plot: vp.plot,
        clipped: vp.clipped,
        curves,
        axes,
        legend,
        legend_entries,
        font_px: style.pt(style.font_size),
        overlay_width: style.pt(0.75).max(1.0),
    })
}

/// The radius around a marker's centre within which every pixel is painted by the marker
/// alone (fully covered by its opaque fill), or `None` when the marker hides nothing (no
/// fill, a translucent fill, strokes only). The fill's inscribed circle, less half a pixel
/// diagonal and the sprites' 1/8-pixel placement.
fn marker_core(shape: MarkerShape, size: f64, fill: Color) -> Option<f64> {
    if fill.a != 255 {
        return None;
    }
    let r = size / 2.0;
    let inscribed = match shape {
        MarkerShape::Circle => r,
        MarkerShape::Square => 0.886 * r,
        MarkerShape::Diamond => r * std::f64::consts::FRAC_1_SQRT_2,
        MarkerShape::Triangle => 0.5 * r,
        MarkerShape::Cross | MarkerShape::Plus | MarkerShape::None => return None,
    };
    let core = inscribed - std::f64::consts::FRAC_1_SQRT_2 - 0.125 - 0.05;
    (core > 0.0).then_some(core)
}

/// Which segments of `s` lie wholly under the opaque core of the marker at one of their
/// ends, so that not one of their stroke's pixels would show: all four Bezier control
/// points (the cubic lies in their hull) within the core less the stroke's half-width
/// and half a pixel diagonal. `None` when no marker hides anything.
fn hidden_segments(
    s: &crate::spline::CubicSpline,
    vp: &Viewport,
    style: &Style,
    color: Color,
) -> Option<Vec<bool>> {
    let fill = style.marker_color.unwrap_or(color);
    let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
    let limit = |shape: MarkerShape| {
        marker_core(shape, style.marker_size, fill)
            .map(|c| c - reach)
            .filter(|&l| l > 0.0)
    };
    let usual = limit(style.marker);
    let first = limit(style.mark_start.unwrap_or(style.marker));
    if usual.is_none() && first.is_none() {
        return None;
    }
    let n = s.segment_count();
    let knots = n + 1;
    let closed = s.is_closed();
    let px: Vec<[f64; 2]> = (0..knots)
        .map(|k| to_px(&vp.transform, s.point(k)))
        .collect();
    // The limit at knot k, when its marker is drawn.
    let at = |k: usize| -> Option<f64> {
        let k = if closed && k == n { 0 } else { k };
        if vp.clipped && !inside(px[k], vp.plot) {
            return None;
        }
        if k == 0 { first } else { usual }
    };
    let mut hidden = vec![false; n];
    let mut any = false;
    let d2 = |p: [f64; 2], c: [f64; 2]| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2);
    for (i, h) in hidden.iter_mut().enumerate() {
        let b = s.bezier(i).map(|p| to_px(&vp.transform, p));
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
        if one || both() {
            *h = true;
            any = true;
        }
    }
    any.then_some(hidden)
}

/// Segments left visible by their own markers beyond which the union of every marker's
/// core is worth building (a bit per pixel, a few rows per marker).
const COVER_WORTH_IT: usize = 1000;

/// The pixels that markers paint alone (their centres within some drawn marker's opaque
/// core), a bit per pixel.
struct MarkerCover {
    words: usize,
    width: usize,
    height: usize,
    bits: Vec<u64>,
}

impl MarkerCover {
    /// The cover of every marker the figure draws, or `None` when no marker hides anything.
    fn build(file: &FittedFile, style: &Style, markers: &[Vec<[f64; 2]>]) -> Option<MarkerCover> {
        let (width, height) = (style.width as usize, style.height as usize);
        let words = width.div_ceil(64);
        let mut cover = MarkerCover {
            words,
            width,
            height,
            bits: vec![0; words * height],
        };
        let mut any = false;
        for (c, points) in file.curves.iter().zip(markers) {
            if c.spline.segment_count() == 0 {
                continue; // lone points are drawn as dots of their own size
            }
            let fill = style.marker_color.unwrap_or(series_color(style, c.series));
            for (i, p) in points.iter().enumerate() {
                let shape = if i == 0 {
                    style.mark_start.unwrap_or(style.marker)
                } else {
                    style.marker
                };
                if let Some(core) = marker_core(shape, style.marker_size, fill) {
                    cover.disc(*p, core);
                    any = true;
                }
            }
        }
        any.then_some(cover)
    }

    /// Marks the pixels whose centres are within `r` of `c`.
    fn disc(&mut self, c: [f64; 2], r: f64) {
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
        let y1 = (floor(c[1] + r - 0.5) + 1).min(self.height as i64);
        for y in y0..y1 {
            let dy = y as f64 + 0.5 - c[1];
            let half = (r * r - dy * dy).max(0.0).sqrt();
            let x0 = ceil(c[0] - half - 0.5).max(0);
            let x1 = (floor(c[0] + half - 0.5) + 1).min(self.width as i64);
            if x0 < x1 {
                self.set(y as usize, x0 as usize, x1 as usize);
            }
        }
    }

    fn set(&mut self, y: usize, x0: usize, x1: usize) {
        let row = &mut self.bits[y * self.words..(y + 1) * self.words];
        for (w, word) in row
            .iter_mut()
            .enumerate()
            .take((x1 - 1) / 64 + 1)
            .skip(x0 / 64)
        {
            let lo = x0.saturating_sub(w * 64).min(64);
            let hi = (x1 - w * 64).min(64);
            let mask = if hi - lo == 64 {
                u64::MAX
            } else {
                ((1u64 << (hi - lo)) - 1) << lo
            };
            *word |= mask;
        }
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
                let lo = xa.saturating_sub(w * 64).min(64);
                let hi = (xb - w * 64).min(64);
                let mask = if hi - lo == 64 {
                    u64::MAX
                } else {
                    ((1u64 << (hi - lo)) - 1) << lo
                };
                row[w] & mask == mask
            })
        })
    }

    /// Hides the segments of `s` every pixel of whose stroke (its control points' box,
    /// widened by the half-width and half a pixel diagonal) the cover paints.
    fn hide(
        &self,
        s: &crate::spline::CubicSpline,
        vp: &Viewport,
        style: &Style,
        hidden: &mut Option<Vec<bool>>,
    ) {
        let n = s.segment_count();
        let flags = hidden.get_or_insert_with(|| vec![false; n]);
        let reach = style.stroke_width / 2.0 + std::f64::consts::FRAC_1_SQRT_2;
        for (i, h) in flags.iter_mut().enumerate() {
            if *h {
                continue;
            }
            let b = s.bezier(i).map(|p| to_px(&vp.transform, p));
            let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
            for p in b {
                x0 = x0.min(p[0]);
                y0 = y0.min(p[1]);
                x1 = x1.max(p[0]);
                y1 = y1.max(p[1]);
            }
            *h = self.covers(x0 - reach, y0 - reach, x1 + reach, y1 + reach);
        }
    }
}

/// Distance from `p` to the segment `a`-`b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let s = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - s * dx).hypot(p[1] - a[1] - s * dy)
}

/// The colour of series `s`: the style's, or the palette's.
fn series_color(style: &Style, s: usize) -> Color {
    style.stroke_color.unwrap_or(PALETTE[s % PALETTE.len()])
}

/// The legend name of series `s`: from the file, else "curve N".
fn series_name(file: &FittedFile, s: usize) -> String {
    file.series
        .get(s)
        .and_then(|x| x.name.as_deref())
        .map(clip_text)
        .unwrap_or_else(|| format!("curve {}", s + 1))
}

/// Longest name or label drawn from a file, characters; longer ones end in an ellipsis.
pub const MAX_LABEL: usize = 100;

/// Text from a file cut to [`MAX_LABEL`] characters.
fn clip_text(s: &str) -> String {
    if s.chars().count() <= MAX_LABEL {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(MAX_LABEL - 1).collect();
        t.push('\u{2026}');
        t
    }
}

/// The legend's size from its entries, placed in the plot corner with the fewest curve
/// vertices under it (top right on a tie).
fn legend_box(
    entries: &[(String, Color)],
    curves: &[FigureCurve],
    plot: [f64; 4],
    style: &Style,
    ts: &TextStyle,
) -> [f64; 4] {
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let pad = 0.5 * font;
    let widest = entries
        .iter()
        .map(|(name, _)| ts.width(name, font))
        .fold(0.0, f64::max);
    let w = 3.0 * pad + 2.0 * font + widest;
    let h = 2.0 * pad + entries.len() as f64 * (line + 0.3 * font) - 0.3 * font;
    let [l, t, r, b] = plot;
    let corners = [
        [r - pad - w, t + pad],
        [l + pad, t + pad],
        [r - pad - w, b - pad - h],
        [l + pad, b - pad - h],
    ];
    let under = |c: &[f64; 2]| {
        let rect = [c[0], c[1], c[0] + w, c[1] + h];
        curves
            .iter()
            .flat_map(|k| k.paths.iter().flatten().chain(&k.points))
            .filter(|p| inside(**p, rect))
            .count()
    };
    let best = corners
        .iter()
        .min_by_key(|c| under(c))
        .copied()
        .unwrap_or(corners[0]);
    [best[0], best[1], best[0] + w, best[1] + h]
}

/// Length of the longest tangent arrow and comb tooth, as a fraction of the plot diagonal.
const OVERLAY_SCALE: f64 = 0.08;

/// Pixel-space derivatives of segment `seg` at local parameter `u`.
fn px_derivs(
    vp: &Viewport,
    seg: &crate::spline::Segment,
    u: f64,
) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let p = vp.transform.apply(seg.eval_local(u));
    let d = vp.transform.apply_linear(seg.deriv_local(u));
    let dd = vp.transform.apply_linear(seg.deriv2_local(u));
    ([p[0], p[1]], [d[0], d[1]], [dd[0], dd[1]])
}

/// Tangent arrows at the knots, a curvature comb and knot ticks, in pixels.
fn overlays(
    s: &crate::spline::CubicSpline,
    vp: &Viewport,
    style: &Style,
    lone: bool,
) -> Vec<Vec<[f64; 2]>> {
    let mut out = Vec::new();
    if lone || !(style.tangents || style.curvature_comb || style.knots) {
        return out;
    }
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
        .collect();
    if style.tangents {
        let longest = at_knots
            .iter()
            .map(|(_, d)| d[0].hypot(d[1]))
            .fold(0.0, f64::max);
        if longest > 0.0 {
            let scale = OVERLAY_SCALE * diag / longest;
            let head = 0.25 * style.pt(style.font_size);
            for (p, d) in &at_knots {
                let tip = [p[0] + d[0] * scale, p[1] + d[1] * scale];
                let len = d[0].hypot(d[1]) * scale;
                if len < 1.0 {
                    continue;
                }
                let (ux, uy) = (d[0] / d[0].hypot(d[1]), d[1] / d[0].hypot(d[1]));
                let back = [tip[0] - ux * head * 1.6, tip[1] - uy * head * 1.6];
                out.push(vec![*p, tip]);
                out.push(vec![
                    [back[0] - uy * head, back[1] + ux * head],
                    tip,
                    [back[0] + uy * head, back[1] - ux * head],
                ]);
            }
        }
    }
    if style.curvature_comb {
        const TEETH: usize = 24;
        let mut teeth: Vec<([f64; 2], [f64; 2])> = Vec::new(); // (base, normal * curvature)
        for i in 0..n {
            let seg = s.segment(i);
            let last = if i + 1 == n { TEETH } else { TEETH - 1 };
            for j in 0..=last {
                let u = seg.h() * j as f64 / TEETH as f64;
                let (p, d, dd) = px_derivs(vp, &seg, u);
                let speed = d[0].hypot(d[1]);
                if speed == 0.0 {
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
        if biggest > 0.0 {
            let scale = OVERLAY_SCALE * diag / biggest;
            let tips: Vec<[f64; 2]> = teeth
                .iter()
                .map(|(p, v)| [p[0] + v[0] * scale, p[1] + v[1] * scale])
                .collect();
            for ((p, _), tip) in teeth.iter().zip(&tips) {
                out.push(vec![*p, *tip]);
            }
            out.push(tips);
        }
    }
    if style.knots {
        let half = style.stroke_width + 0.4 * style.pt(style.font_size);
        for (p, d) in &at_knots {
            let speed = d[0].hypot(d[1]);
            if speed > 0.0 {
                let nrm = [-d[1] / speed * half, d[0] / speed * half];
                out.push(vec![
                    [p[0] - nrm[0], p[1] - nrm[1]],
                    [p[0] + nrm[0], p[1] + nrm[1]],
                ]);
            }
        }
    }
    out
}

/// Labels beside the control points, on the outer side of the curve's bend (away from
/// the centre of curvature, where the curve is not) and clear of the marker.
fn point_labels(
    s: &crate::spline::CubicSpline,
    column: Option<&[String]>,
    vp: &Viewport,
    style: &Style,
    ts: &TextStyle,
    clipped: bool,
) -> Vec<([f64; 2], String)> {
    let Some(mode) = &style.labels else {
        return Vec::new();
    };
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let n = s.segment_count();
    let shown = if s.is_closed() { n } else { n + 1 };
    let mut out = Vec::new();
    for i in 0..shown {
        let point = s.point(i);
        let label = match mode {
            crate::style::PointLabels::Index => format!("P{i}"),
            crate::style::PointLabels::Coords => {
                let c: Vec<String> = point[..s.dim()]
                    .iter()
                    .map(|&v| crate::report::fmt_sig6(v))
                    .collect();
                format!("({})", c.join(", "))
            }
            crate::style::PointLabels::Column(_) => column
                .and_then(|c| c.get(i))
                .map(|l| clip_text(l))
                .unwrap_or_default(),
        };
        if label.is_empty() {
            continue;
        }
        let (p, d, dd) = if n == 0 {
            let q = vp.transform.apply(point);
            ([q[0], q[1]], [1.0, 0.0], [0.0, 0.0])
        } else if i < n {
            px_derivs(vp, &s.segment(i), 0.0)
        } else {
            let g = s.segment(n - 1);
            let h = g.h();
            px_derivs(vp, &g, h)
        };
        if clipped && !inside(p, vp.plot) {
            continue;
        }
        let speed = d[0].hypot(d[1]).max(1e-300);
        let cross = d[0] * dd[1] - d[1] * dd[0];
        // Normal pointing away from the centre of curvature (or "up" on the screen for a straight piece).
        let mut nrm = [d[1] / speed, -d[0] / speed];
        if cross < 0.0 || (cross == 0.0 && nrm[1] > 0.0) {
            nrm = [-nrm[0], -nrm[1]];
        }
        let w = ts.width(&label, font);
        // Distance from the point to the label box's edge along the normal, then to its centre.
        let half_extent = (nrm[0].abs() * w + nrm[1].abs() * line) / 2.0;
        let dist = style.marker_size / 2.0 + 0.4 * font + half_extent;
        // Kept inside the image: nothing is clipped.
        let (iw, ih) = (f64::from(style.width), f64::from(style.height));
        let cx =
            (p[0] + nrm[0] * dist).clamp(w / 2.0 + 1.0, (iw - w / 2.0 - 1.0).max(w / 2.0 + 1.0));
        let cy = (p[1] + nrm[1] * dist).clamp(
            line / 2.0 + 1.0,
            (ih - line / 2.0 - 1.0).max(line / 2.0 + 1.0),
        );
        out.push(([cx, cy], label));
    }
    out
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
    ts: &TextStyle,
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
    // Tick labels with the minus sign (U+2212), as they are drawn, unless ASCII is asked for.
    let minus = |s: &str| {
        if style.ascii_minus {
            s.to_string()
        } else {
            s.replace('-', "\u{2212}")
        }
    };
    let width = |s: &str| ts.width_plain(&minus(s), font);
    let (w, h) = (f64::from(style.width), f64::from(style.height));
    let m = style.margin;
    // A title wider than the image is set on two lines, or smaller, never cut off.
    let (title_lines, title_px) = style
        .title
        .as_deref()
        .map_or((Vec::new(), 1.2 * font), |t| {
            fit_title(ts, t, 1.2 * font, w - 2.0 * m)
        });
    let title_rows = title_lines.len().max(1) as f64;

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
                title_rows * 1.2 * line + gap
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
                    .map(|k| (f(k.value), minus(&k.label)))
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
                .map(|t| minus(&exponent_text(t.exponent))),
            y_exponent: yt
                .as_ref()
                .filter(|t| t.exponent != 0)
                .map(|t| minus(&exponent_text(t.exponent))),
            grid: style.grid && draw_axes,
            font_px: font,
            tick_len,
            line_width: style.pt(0.75).max(1.0),
            title: style.title.clone(),
            title_lines: title_lines.clone(),
            title_px,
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

/// The lines of a title and their size: `title` at `size` when it fits `avail` pixels,
/// else on two lines broken at the space nearest its middle (outside markup groups), else
/// smaller until it fits.
fn fit_title(ts: &TextStyle, title: &str, size: f64, avail: f64) -> (Vec<String>, f64) {
    let avail = avail.max(1.0);
    if ts.width(title, size) <= avail {
        return (vec![title.to_string()], size);
    }
    // Spaces outside `{...}`, where a break cannot split a group of the markup.
    let mut depth = 0i32;
    let mut escaped = false;
    let mut spaces = Vec::new();
    for (i, c) in title.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '{' => depth += 1,
            '}' => depth -= 1,
            ' ' if depth == 0 => spaces.push(i),
            _ => {}
        }
    }
    let lines: Vec<String> = match spaces
        .iter()
        .min_by_key(|&&i| (2 * i).abs_diff(title.len()))
    {
        Some(&i) => vec![title[..i].trim().to_string(), title[i..].trim().to_string()],
        None => vec![title.to_string()],
    };
    let widest = lines.iter().map(|l| ts.width(l, size)).fold(0.0, f64::max);
    let size = if widest > avail {
        size * avail / widest
    } else {
        size
    };
    (lines, size)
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
/// [`clip_polyline`] appending to `paths`, and taking `pts` as it is (no copy) when every
/// vertex is inside: the common case.
fn clip_into(pts: Vec<[f64; 2]>, r: [f64; 4], paths: &mut Vec<Vec<[f64; 2]>>) {
    if pts.is_empty() {
        return;
    }
    if pts.iter().all(|&p| inside(p, r)) {
        paths.push(pts);
    } else {
        paths.extend(clip_polyline(&pts, r));
    }
}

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
