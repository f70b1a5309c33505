//! Layout: margins that fit what is drawn around the plot (tight layout), the viewport,
//! and the axes: a frame with ticks for flat views, an axis box for 3D projections.

use crate::axes;
use crate::error::Result;
use crate::spline::CubicSpline;
use crate::style::Style;
use crate::text::{self, TextStyle};
use crate::view::View;
use crate::view::{Viewport, viewport_in_cached};

use super::{Box3d, FigureAxes};

/// Gaps around text, in ems.
pub(super) const TEXT_GAP: f64 = 0.4;

/// What a layout must leave room for besides the curves.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Room {
    /// Pixels kept free inside the plot area on each side `[left, top, right, bottom]`
    /// (for overlays that reach beyond the curve).
    pub inset: [f64; 4],
    /// Pixels right of the plot area (a legend outside it).
    pub right: f64,
    /// Pixels below the axis labels (a legend below the plot).
    pub bottom: f64,
    /// No markers are drawn (`--marker auto` on points too close for them): no room is
    /// kept for them.
    pub no_markers: bool,
    /// The splines along the horizontal and vertical axis were fitted in log space
    /// ([`crate::view::ViewOptions::fitted_log`]).
    pub fitted_log: [bool; 2],
    /// The horizontal and vertical axis show dates or times (seconds since 1970 UTC):
    /// calendar ticks.
    pub time_axes: [bool; 2],
}

/// The viewport, the axes (when asked for) and the 3D axis box (when asked for on a
/// projected view). Margins are the style's border plus exactly what the tick labels, axis
/// labels and title need; the ticks come from the window the plot area actually shows
/// (a few passes, since the labels' size moves the plot area and equal scales move the
/// window).
pub(super) fn layout(
    splines: &[&CubicSpline],
    dim: usize,
    style: &Style,
    ts: &TextStyle,
    room: Room,
) -> Result<(Viewport, Option<FigureAxes>, Option<Box3d>)> {
    let opts = crate::view::ViewOptions {
        fitted_log: room.fitted_log,
        ..style.view
    };
    let (view, proj) = crate::view::projection(style.view.projection, dim);
    let plane = matches!(view, View::Xy | View::Xz | View::Yz);
    let wants_axes = style.axes || style.grid;
    let draw_box = wants_axes && !plane;
    let has_text = wants_axes || style.title.is_some();
    let mx = Measure::new(style, ts, wants_axes && plane)?;
    let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
    let m = style.view.margin;
    let pad = marker_pad(style, &room);
    let inner_of = |plot: [f64; 4], extra: f64| {
        [
            plot[0] + pad[0] + room.inset[0] + extra,
            plot[1] + pad[1] + room.inset[1] + extra,
            plot[2] - pad[0] - room.inset[2] - extra,
            plot[3] - pad[1] - room.inset[3] - extra,
        ]
    };
    // The 3D axis box: the data's bounding box, its corners inside the window.
    let corners = if draw_box {
        box_corners(splines)
    } else {
        Vec::new()
    };
    let box_room = if draw_box {
        mx.tick_len + 2.0 * mx.gap + 2.5 * mx.font
    } else {
        0.0
    };
    let mut plot = [m, m, w - m - room.right, h - m - room.bottom];
    if !has_text {
        let mut vp = viewport_in_cached(
            splines,
            dim,
            &opts,
            inner_of(plot, 0.0),
            &corners,
            &mut None,
        )?;
        vp.plot = plot;
        return Ok((vp, None, None));
    }
    // A title wider than the image is set on two lines, or smaller, never cut off.
    let title = style
        .title
        .as_deref()
        .map_or((Vec::new(), 1.2 * mx.font), |t| {
            super::fit_title(ts, t, 1.2 * mx.font, w - 2.0 * m)
        });
    let mut result = None;
    let mut extents = None;
    for _ in 0..4 {
        let inner = inner_of(plot, box_room);
        let vp = viewport_in_cached(splines, dim, &opts, inner, &corners, &mut extents)?;
        let (vp, fig_axes, next) = mx.pass(vp, plot, &title, &room);
        let settled = next.iter().zip(&plot).all(|(a, b)| (a - b).abs() < 0.5);
        result = Some((vp, fig_axes));
        if settled {
            break;
        }
        plot = next;
        if !(plot[2] - plot[0] > 1.0 && plot[3] - plot[1] > 1.0) {
            return Err(crate::error::Error::InvalidOption(format!(
                "no room left for the plot in a {}x{} image (the labels and titles take it all; \
                 try a smaller --font-size or --margin)",
                style.view.width, style.view.height
            )));
        }
    }
    let (vp, a) = result.expect("the layout loop runs at least once");
    let minus = |s: &str| mx.minus(s);
    let box3d = draw_box.then(|| axis_box(&vp, &corners, proj, style, ts, &minus));
    Ok((vp, Some(a), box3d))
}

/// How far a curve's points keep from the plot's edge, pixels (x, y). The curve keeps
/// clear of the plot's edge by half the stroke and a pixel without markers (none asked, or
/// none drawn by `--marker auto`); with markers, a marker's centre keeps a whole marker
/// (twice its radius) from a frame, so that at least its radius of space is left between
/// them, and half a marker and two pixels without a frame. Not on an axis whose window is
/// given: that window is shown exactly.
fn marker_pad(style: &Style, room: &Room) -> [f64; 2] {
    let base = if style.marker == crate::style::MarkerShape::None || room.no_markers {
        0.5 * style.stroke_width + 1.0
    } else if style.axes || style.grid {
        style.marker_size.max(0.5 * style.stroke_width) + 1.0
    } else {
        0.5 * style.marker_size.max(style.stroke_width) + 2.0
    };
    [
        if style.view.xlim.is_some() { 0.0 } else { base },
        if style.view.ylim.is_some() { 0.0 } else { base },
    ]
}

/// An axis' ticks: major (value and label), minor values, and the factor's exponent.
type AxisTicks = (Vec<axes::Tick>, Vec<f64>, i32);

/// The text measures of one layout: font sizes in pixels and the gaps between things.
struct Measure<'a> {
    style: &'a Style,
    ts: &'a TextStyle,
    zone: jiff::tz::TimeZone,
    draw_axes: bool,
    /// The font size, pixels.
    font: f64,
    /// One line of text, pixels.
    line: f64,
    /// The gap between text and what it labels.
    gap: f64,
    tick_len: f64,
}

impl<'a> Measure<'a> {
    fn new(style: &'a Style, ts: &'a TextStyle, draw_axes: bool) -> Result<Measure<'a>> {
        let zone = match style.timezone.as_deref() {
            Some(z) => crate::axes::time::time_zone(z)?,
            None => jiff::tz::TimeZone::UTC,
        };
        let font = style.pt(style.font_size);
        Ok(Measure {
            style,
            ts,
            zone,
            draw_axes,
            font,
            line: text::ascent(font) + text::descent(font),
            gap: TEXT_GAP * font,
            tick_len: 0.5 * font,
        })
    }

    /// A tick label with the minus sign (U+2212), as it is drawn, unless ASCII is asked for;
    /// a date's hyphens stay ASCII.
    fn minus(&self, s: &str) -> String {
        if self.style.ascii_minus {
            s.to_string()
        } else {
            crate::text::minus_signs(s)
        }
    }

    /// The width of a tick label, pixels.
    fn width(&self, s: &str) -> f64 {
        self.ts.width_plain(&self.minus(s), self.font)
    }

    /// The ticks of an axis over `lo..hi` drawn `len` pixels long: about one tick per
    /// `ems` ems, at least 3 on an axis of 2 cm or more and at most about one per
    /// centimetre (the overlap check thins them where labels are wide); calendar ticks on a
    /// time axis, decades on a log one.
    #[allow(clippy::too_many_arguments)]
    fn axis(
        &self,
        (lo, hi): (f64, f64),
        len: f64,
        ems: f64,
        log: bool,
        time: bool,
        gap: f64,
        wf: &dyn Fn(&str) -> f64,
    ) -> AxisTicks {
        let target = ((len / (ems * self.font)).round() as usize).clamp(3, 10);
        let count = || axes::TickCount::for_axis(len, self.style.dpi, target);
        if time && !log {
            let ticks = crate::axes::time::time_ticks(lo, hi, count(), len, gap, wf, &self.zone);
            (ticks, Vec::new(), 0)
        } else if log {
            let (major, minor) = axes::log_ticks(lo, hi, len, gap, wf);
            (major, minor, 0)
        } else {
            let t = axes::ticks_counted(lo, hi, count(), len, gap, wf);
            let minor = if self.style.minor_ticks {
                axes::minor_ticks(lo, hi, t.step)
            } else {
                Vec::new()
            };
            (t.ticks, minor, t.exponent)
        }
    }

    /// An axis label fitted to its axis (smaller, then on two lines: see fit_axis_label),
    /// and whether it fits.
    fn fit_label(&self, l: &Option<String>, avail: f64) -> ((Vec<String>, f64), bool) {
        l.as_deref()
            .filter(|_| self.draw_axes)
            .map_or(((Vec::new(), self.font), true), |l| {
                let (lines, px, fits) = super::fit_axis_label(self.ts, l, self.font, avail);
                ((lines, px), fits)
            })
    }

    /// One pass of the layout: the ticks of the window `vp` shows in `plot`, the axes they
    /// make, and the plot rectangle their labels leave room for.
    fn pass(
        &self,
        vp: Viewport,
        plot: [f64; 4],
        title: &(Vec<String>, f64),
        room: &Room,
    ) -> (Viewport, FigureAxes, [f64; 4]) {
        let (style, font, gap, line) = (self.style, self.font, self.gap, self.line);
        let (xw, yw) = vp.window_of(plot);
        let (x_len, y_len) = (plot[2] - plot[0], plot[3] - plot[1]);
        let width = |s: &str| self.width(s);
        let (xt, yt) = if self.draw_axes {
            let x = self.axis(
                (xw[0], xw[1]),
                x_len,
                5.0,
                vp.log[0],
                room.time_axes[0],
                2.0 * gap,
                &width,
            );
            // Vertical labels only need their height to fit.
            let y = self.axis(
                (yw[0], yw[1]),
                y_len,
                3.5,
                vp.log[1],
                room.time_axes[1],
                gap,
                &|_| line,
            );
            (Some(x), Some(y))
        } else {
            (None, None)
        };
        let (x_lab, x_fits) = self.fit_label(&style.xlabel, x_len);
        let (y_lab, y_fits) = self.fit_label(&style.ylabel, y_len);
        let (right_need, x_exp_x) = self.right_need(&vp, plot, &xt);
        let next = self.plot_rect(&yt, [&x_lab, &y_lab], title, right_need, room);
        let to_px =
            |t: &Option<AxisTicks>, f: &dyn Fn(f64) -> f64| -> (Vec<(f64, String)>, Vec<f64>) {
                t.as_ref().map_or_else(Default::default, |t| {
                    (
                        t.0.iter()
                            .map(|k| (f(k.value), self.minus(&k.label)))
                            .collect(),
                        t.1.iter().map(|&v| f(v)).collect(),
                    )
                })
            };
        let (x_ticks, x_minor) = to_px(&xt, &|v| vp.x_px(v));
        let (y_ticks, y_minor) = to_px(&yt, &|v| vp.y_px(v));
        let exp_of = |t: &Option<AxisTicks>| {
            t.as_ref()
                .filter(|t| t.2 != 0)
                .map(|t| self.minus(&exponent_text(t.2)))
        };
        let draw_axes = self.draw_axes;
        let fig_axes = FigureAxes {
            frame: draw_axes.then_some(plot),
            x_ticks,
            y_ticks,
            x_minor,
            y_minor,
            x_exponent: exp_of(&xt),
            x_exponent_x: x_exp_x,
            y_exponent: exp_of(&yt),
            grid: style.grid && draw_axes,
            font_px: font,
            tick_len: self.tick_len,
            line_width: style.pt(0.75).max(1.0),
            title: style.title.clone(),
            title_lines: title.0.clone(),
            title_px: title.1,
            xlabel: style.xlabel.clone().filter(|_| draw_axes),
            ylabel: style.ylabel.clone().filter(|_| draw_axes),
            label_lines: [x_lab, y_lab],
            label_too_long: [!x_fits, !y_fits],
        };
        let mut vp = vp;
        vp.plot = plot;
        (vp, fig_axes, next)
    }

    /// Right of the frame: half the last x label, and the axis factor after it, a gap
    /// apart; and where the factor starts.
    fn right_need(&self, vp: &Viewport, plot: [f64; 4], xt: &Option<AxisTicks>) -> (f64, f64) {
        let gap = self.gap;
        let (mut right_need, mut x_exp_x) = (0.0f64, plot[2] + gap);
        if let Some((ticks, _, exponent)) = xt {
            if let Some(k) = ticks.last() {
                right_need = vp.x_px(k.value) + self.width(&k.label) / 2.0 - plot[2];
            }
            if *exponent != 0 {
                let start = (right_need + gap).max(gap);
                x_exp_x = plot[2] + start;
                right_need = start + self.width(&exponent_text(*exponent));
            }
        }
        (right_need, x_exp_x)
    }

    /// The plot rectangle that the tick labels (`yt` for the widest y label), the axis
    /// labels and the title leave in the image.
    fn plot_rect(
        &self,
        yt: &Option<AxisTicks>,
        [x_lab, y_lab]: [&(Vec<String>, f64); 2],
        title: &(Vec<String>, f64),
        right_need: f64,
        room: &Room,
    ) -> [f64; 4] {
        let (style, gap, line) = (self.style, self.gap, self.line);
        let m = style.view.margin;
        let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
        let axes = self.draw_axes;
        let label_w = yt.as_ref().map_or(0.0, |t| {
            t.0.iter().map(|k| self.width(&k.label)).fold(0.0, f64::max)
        });
        let lines_h = |(lines, px): &(Vec<String>, f64)| {
            lines.len() as f64 * (text::ascent(*px) + text::descent(*px))
        };
        let when = |on: bool, v: f64| if on { v } else { 0.0 };
        let left = m
            + when(axes, self.tick_len + gap + label_w)
            + when(axes && style.ylabel.is_some(), lines_h(y_lab) + gap);
        let bottom = m
            + room.bottom
            + when(axes, self.tick_len + gap + line)
            + when(axes && style.xlabel.is_some(), lines_h(x_lab) + gap);
        let title_rows = title.0.len().max(1) as f64;
        let title_line = text::ascent(title.1) + text::descent(title.1);
        let y_exp = yt.as_ref().is_some_and(|t| t.2 != 0);
        let top = m
            + when(style.title.is_some(), title_rows * title_line + gap)
            + when(axes, 0.5 * line)
            + when(y_exp, line);
        let right = m + room.right + right_need.max(0.0);
        [left, top, w - right, h - bottom]
    }
}

/// `×1e-6`: the common factor of an axis' labels.
pub(super) fn exponent_text(e: i32) -> String {
    format!("\u{d7}1e{e}")
}

/// The eight corners of the curves' bounding box (exact extents of the cubics), index
/// bit 0 for x, 1 for y, 2 for z (0 low, 1 high).
fn box_corners(splines: &[&CubicSpline]) -> Vec<[f64; 3]> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for s in splines {
        for k in 0..3 {
            let mut dir = [0.0; 3];
            dir[k] = 1.0;
            let (a, b) = s.range_along(dir);
            lo[k] = lo[k].min(a);
            hi[k] = hi[k].max(b);
        }
    }
    if !lo.iter().chain(&hi).all(|v| v.is_finite()) {
        return Vec::new();
    }
    (0..8)
        .map(|i| [0, 1, 2].map(|k| if i >> k & 1 == 1 { hi[k] } else { lo[k] }))
        .collect()
}

/// The axis box of a 3D view: the bounding box's edges (the three meeting at the corner
/// farthest from the viewer drawn as hidden), ticks and labels along one x edge and one y
/// edge at the bottom, nearest the viewer, and along the leftmost vertical edge.
fn axis_box(
    vp: &Viewport,
    corners: &[[f64; 3]],
    proj: crate::view::Projection,
    style: &Style,
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
) -> Box3d {
    let mut b = Box3d::default();
    if corners.len() != 8 {
        return b;
    }
    let view = BoxView::new(vp, corners, proj);
    for i in 0..8usize {
        for k in 0..3 {
            let j = i | (1 << k);
            if j != i {
                b.edges
                    .push((view.px[i], view.px[j], i == view.far || j == view.far));
            }
        }
    }
    let names = [
        style.xlabel.clone().unwrap_or_else(|| "x".into()),
        style.ylabel.clone().unwrap_or_else(|| "y".into()),
        "z".to_string(),
    ];
    let font = style.pt(style.font_size);
    // Two labelled edges that meet share a corner: the later one keeps its ticks clear of
    // it, so that no label there is dropped and every edge keeps its count.
    let mut used: Vec<usize> = Vec::new();
    for (k, name) in names.iter().enumerate() {
        if let Some((i, j)) = view.edge_of(k) {
            let clear = [used.contains(&i), used.contains(&j)];
            label_box_axis(&mut b, &view, (i, j, k), clear, name, style, ts, minus);
            used.extend([i, j]);
        }
    }
    drop_colliding_labels(&mut b, ts, font);
    b.line_width = style.pt(0.75).max(1.0);
    b
}

/// The 3D box as the page shows it: its corners in pixels, their depth towards the
/// viewer, the farthest corner (its three edges are hidden) and the centre.
struct BoxView<'a> {
    corners: &'a [[f64; 3]],
    px: Vec<[f64; 2]>,
    depth: Vec<f64>,
    far: usize,
    centre: [f64; 2],
}

impl<'a> BoxView<'a> {
    fn new(vp: &Viewport, corners: &'a [[f64; 3]], proj: crate::view::Projection) -> BoxView<'a> {
        // Towards the viewer: right x up.
        let (r, u) = (proj.right, proj.up);
        let toward = [
            r[1] * u[2] - r[2] * u[1],
            r[2] * u[0] - r[0] * u[2],
            r[0] * u[1] - r[1] * u[0],
        ];
        // Depth in the box's own (scaled) space.
        let t = [0, 1, 2].map(|k| toward[k] * vp.box_scale[k]);
        let depth: Vec<f64> = corners
            .iter()
            .map(|p| p[0] * t[0] + p[1] * t[1] + p[2] * t[2])
            .collect();
        let px: Vec<[f64; 2]> = corners
            .iter()
            .map(|&c| vp.map(c).unwrap_or([0.0, 0.0]))
            .collect();
        let far = (0..8)
            .min_by(|&a, &b| depth[a].total_cmp(&depth[b]))
            .unwrap_or(0);
        let s = px
            .iter()
            .fold([0.0, 0.0], |a, p| [a[0] + p[0], a[1] + p[1]]);
        BoxView {
            corners,
            px,
            depth,
            far,
            centre: [s[0] / 8.0, s[1] / 8.0],
        }
    }

    /// The edge of axis k to label: among the visible edges at the bottom (z low) for x and
    /// y, the one nearest the viewer; for z, the visible vertical edge leftmost on the page.
    fn edge_of(&self, k: usize) -> Option<(usize, usize)> {
        let mut best: Option<(usize, usize, f64)> = None;
        for i in (0..8usize).filter(|i| i >> k & 1 == 0) {
            let j = i | (1 << k);
            if i == self.far || j == self.far || (k < 2 && i & 4 != 0) {
                continue;
            }
            let score = if k < 2 {
                -(self.depth[i] + self.depth[j])
            } else {
                self.px[i][0] + self.px[j][0]
            };
            if best.is_none_or(|b| score < b.2) {
                best = Some((i, j, score));
            }
        }
        best.map(|(i, j, _)| (i, j))
    }
}

/// Ticks, tick labels, the factor and the name of axis `k` along the box edge from corner
/// `i` to corner `j`, outwards from the box's centre.
#[allow(clippy::too_many_arguments)]
fn label_box_axis(
    b: &mut Box3d,
    view: &BoxView<'_>,
    (i, j, k): (usize, usize, usize),
    clear: [bool; 2],
    name: &str,
    style: &Style,
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
) {
    let font = style.pt(style.font_size);
    let gap = TEXT_GAP * font;
    let tick_len = 0.5 * font;
    let line = text::ascent(font) + text::descent(font);
    let (a, c) = (view.px[i], view.px[j]);
    let len = (c[0] - a[0]).hypot(c[1] - a[1]);
    if len < 2.0 * font {
        return;
    }
    let (lo, hi) = (view.corners[i][k], view.corners[j][k]);
    // Outwards: from the box's centre to the edge's middle, made perpendicular-ish.
    let mid = [(a[0] + c[0]) / 2.0, (a[1] + c[1]) / 2.0];
    let out = [mid[0] - view.centre[0], mid[1] - view.centre[1]];
    let n = out[0].hypot(out[1]);
    let out = if n > 0.0 {
        [out[0] / n, out[1] / n]
    } else {
        [0.0, 1.0]
    };
    let width = |s: &str| ts.width_plain(&minus(s), font);
    let extent = |w: f64| (out[0].abs() * w + out[1].abs() * line) / 2.0;
    let edge = Edge {
        a,
        c,
        len,
        lo,
        hi,
        out,
    };
    let t = edge_ticks(&edge, clear, &b.labels, style, ts, minus);
    let mut reach = 0.0f64;
    let first_label = b.labels.len();
    for tick in &t.ticks {
        let f = if hi > lo {
            (tick.value - lo) / (hi - lo)
        } else {
            0.0
        };
        let p = [a[0] + f * (c[0] - a[0]), a[1] + f * (c[1] - a[1])];
        let q = [p[0] + out[0] * tick_len, p[1] + out[1] * tick_len];
        b.ticks.push((p, q));
        let label = minus(&tick.label);
        let e = extent(width(&label));
        reach = reach.max(e * 2.0);
        let d = tick_len + gap + e;
        b.labels
            .push(([p[0] + out[0] * d, p[1] + out[1] * d], label));
    }
    if t.exponent != 0 {
        let label = minus(&exponent_text(t.exponent));
        let d = tick_len + gap + extent(width(&label));
        b.labels
            .push(([c[0] + out[0] * d, c[1] + out[1] * d + line], label));
    }
    let d = tick_len + 2.0 * gap + reach + extent(ts.width(name, font));
    let fractions: Vec<f64> = t
        .ticks
        .iter()
        .map(|tick| (tick.value - lo) / (hi - lo))
        .collect();
    let name_w = ts.width(name, font);
    let f = name_fraction(&fractions, edge.len, line, |f| {
        // How far the name at fraction f keeps from being level with a tick label of this
        // edge: their extents across `out` (along the edge), pixels (negative: level).
        let p = edge.at(f);
        let at = [p[0] + out[0] * d, p[1] + out[1] * d];
        let across = [-out[1], out[0]];
        let half = |w: f64| (across[0].abs() * w + across[1].abs() * line) / 2.0;
        let pos = |q: [f64; 2]| q[0] * across[0] + q[1] * across[1];
        b.labels[first_label..]
            .iter()
            .map(|(lc, lt)| {
                (pos(*lc) - pos(at)).abs() - half(ts.width_plain(lt, font)) - half(name_w)
            })
            .fold(f64::INFINITY, f64::min)
    });
    let p = [a[0] + f * (c[0] - a[0]), a[1] + f * (c[1] - a[1])];
    b.names
        .push(([p[0] + out[0] * d, p[1] + out[1] * d], name.to_string()));
}

/// One labelled edge of the 3D box on the page: from `a` to `c` (pixels, `len` long), the
/// data values `lo` to `hi` along it, labels outwards along `out` (unit).
struct Edge {
    a: [f64; 2],
    c: [f64; 2],
    len: f64,
    lo: f64,
    hi: f64,
    out: [f64; 2],
}

impl Edge {
    /// The point at fraction `f` of the edge.
    fn at(&self, f: f64) -> [f64; 2] {
        [
            self.a[0] + f * (self.c[0] - self.a[0]),
            self.a[1] + f * (self.c[1] - self.a[1]),
        ]
    }
}

/// The ticks of `edge`: as many as its length asks (at least 3 from 2 cm on), labels apart
/// across or along the page. Labels that would meet a label of an edge drawn before
/// (`earlier`, at a corner they share: the ends marked in `clear`) are dropped later; when
/// that would leave fewer than the edge's minimum, the shared corner is kept clear of
/// ticks for 3 ems instead, and finer steps fill the rest.
fn edge_ticks(
    edge: &Edge,
    clear: [bool; 2],
    earlier: &[([f64; 2], String)],
    style: &Style,
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
) -> axes::AxisTicks {
    let font = style.pt(style.font_size);
    let gap = TEXT_GAP * font;
    let tick_len = 0.5 * font;
    let line = text::ascent(font) + text::descent(font);
    let Edge {
        a,
        c,
        len,
        lo,
        hi,
        out,
    } = *edge;
    let width = |s: &str| ts.width_plain(&minus(s), font);
    let extent = |w: f64| (out[0].abs() * w + out[1].abs() * line) / 2.0;
    let count = ((len / (5.0 * font)).round() as usize).clamp(2, 8);
    let tick_count = axes::TickCount::for_axis(len, style.dpi, count);
    // The ticks in [lo, hi], the ends marked in `clear_ends` kept clear for 3 ems.
    let ticks_with = |clear_ends: [bool; 2]| {
        let keep = (3.0 * font / len).min(0.3);
        let tlo = if clear_ends[0] {
            lo + keep * (hi - lo)
        } else {
            lo
        };
        let thi = if clear_ends[1] {
            hi - keep * (hi - lo)
        } else {
            hi
        };
        // Two labels along the edge clear each other once they are apart across or along
        // the page: by their width over the edge's horizontal share, or their height over
        // its vertical share, whichever comes first.
        let e = [(c[0] - a[0]) / len, (c[1] - a[1]) / len];
        let need = |s: &str| {
            let by_width = if e[0].abs() > 1e-9 {
                width(s) / e[0].abs()
            } else {
                f64::INFINITY
            };
            let by_height = if e[1].abs() > 1e-9 {
                line / e[1].abs()
            } else {
                f64::INFINITY
            };
            by_width.min(by_height)
        };
        axes::ticks_counted(
            tlo,
            thi,
            tick_count,
            len * (thi - tlo) / (hi - lo),
            2.0 * gap,
            &need,
        )
    };
    // Labels that would meet a label of an edge drawn before (at a corner they share) are
    // dropped later; when that would leave fewer than the edge's minimum, the shared
    // corner is kept clear of ticks instead.
    let mut t = ticks_with([false; 2]);
    if clear != [false; 2] {
        let meets = |tick: &axes::Tick| {
            let f = (tick.value - lo) / (hi - lo);
            let p = [a[0] + f * (c[0] - a[0]), a[1] + f * (c[1] - a[1])];
            let label = minus(&tick.label);
            let (w, d) = (width(&label), tick_len + gap + extent(width(&label)));
            let at = [p[0] + out[0] * d, p[1] + out[1] * d];
            earlier.iter().any(|(lc, lt)| {
                let ow = ts.width_plain(lt, font) / 2.0 + w / 2.0 + 2.0 * gap;
                (lc[0] - at[0]).abs() < ow && (lc[1] - at[1]).abs() < line + gap / 2.0
            })
        };
        let kept = t.ticks.iter().filter(|tick| !meets(tick)).count();
        if kept < tick_count.min {
            t = ticks_with(clear);
        }
    }
    t
}

/// Where along its edge (0 to 1) an axis name goes: the middle, unless there it would sit
/// level with a tick label and read as part of it ("z 10"); then the midpoint between two
/// neighbouring ticks nearest the middle that is clear, or just past either end of the
/// edge (`line` pixels on an edge `len` long); else wherever it keeps the most clearance.
fn name_fraction(ticks: &[f64], len: f64, line: f64, clearance: impl Fn(f64) -> f64) -> f64 {
    let mut candidates = vec![0.5];
    let mut sorted: Vec<f64> = ticks.iter().copied().filter(|f| f.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let mut mids: Vec<f64> = sorted.windows(2).map(|w| (w[0] + w[1]) / 2.0).collect();
    mids.sort_by(|a, b| (a - 0.5).abs().total_cmp(&(b - 0.5).abs()));
    candidates.extend(mids);
    let past = 1.5 * line / len.max(1.0);
    candidates.extend([1.0 + past, -past]);
    if let Some(f) = candidates.iter().copied().find(|&f| clearance(f) >= 0.0) {
        return f;
    }
    candidates
        .iter()
        .copied()
        .max_by(|&a, &b| clearance(a).total_cmp(&clearance(b)))
        .unwrap_or(0.5)
}

/// Tick labels of two axes can meet at the corner they share: keeps the first of any two
/// that come closer than two label gaps (names are kept).
fn drop_colliding_labels(b: &mut Box3d, ts: &TextStyle, font: f64) {
    let gap = TEXT_GAP * font;
    let line = text::ascent(font) + text::descent(font);
    let boxes: Vec<[f64; 4]> = b
        .labels
        .iter()
        .map(|(c, t)| {
            let w = ts.width_plain(t, font) / 2.0 + gap;
            let h = line / 2.0 + gap / 4.0;
            [c[0] - w, c[1] - h, c[0] + w, c[1] + h]
        })
        .collect();
    let mut keep = vec![true; boxes.len()];
    for i in 0..boxes.len() {
        for j in 0..i {
            let (a, o) = (boxes[i], boxes[j]);
            if keep[j] && a[0] < o[2] && o[0] < a[2] && a[1] < o[3] && o[1] < a[3] {
                keep[i] = false;
                break;
            }
        }
    }
    let mut k = keep.iter();
    b.labels.retain(|_| *k.next().unwrap_or(&true));
}
