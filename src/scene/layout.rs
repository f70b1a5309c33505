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
    let (view, proj) = crate::view::projection(style.view.projection, dim);
    let plane = matches!(view, View::Xy | View::Xz | View::Yz);
    let opts = view_options(style, &room, plane);
    let wants_axes = style.axes || style.grid;
    let draw_box = wants_axes && !plane;
    let has_text = wants_axes || style.title.is_some();
    let mx = Measure::new(style, ts, wants_axes && plane)?;
    let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
    let m = style.view.margin;
    let pad = marker_pad(style, &room);
    // The marker pad takes at most a quarter of a side: a 1 cm tall plot keeps half of
    // itself for the data.
    let inner_of = |plot: [f64; 4], extra: f64| {
        let px = pad[0].min(0.25 * (plot[2] - plot[0]));
        let py = pad[1].min(0.25 * (plot[3] - plot[1]));
        [
            plot[0] + px + room.inset[0] + extra,
            plot[1] + py + room.inset[1] + extra,
            plot[2] - px - room.inset[2] - extra,
            plot[3] - py - room.inset[3] - extra,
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
    let fixed = style.view.plot; // a panel's frame, aligned with its row and column
    let plot = fixed.unwrap_or([m, m, w - m - room.right, h - m - room.bottom]);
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
    let mut extents = None;
    // The layout with the title and axis labels at `base` pixels per em: a few passes,
    // since the labels' size moves the plot area, which moves the ticks.
    let mut attempt = |base: f64| -> Result<Option<(Measure, Viewport, FigureAxes)>> {
        let mx = mx.with_base(base);
        // A title wider than the image is set on two lines, or smaller, never cut off.
        let title = style
            .title
            .as_deref()
            .map_or((Vec::new(), 1.2 * base), |t| {
                title_lines(ts, t, base, w - 2.0 * m, style.view.title_inset)
            });
        let mut settle = |font: f64| -> Result<(Viewport, FigureAxes)> {
            let tick_mx = mx.with_tick_font(font);
            let mut plot = plot;
            // The smallest plot any pass asked for: where passes keep disagreeing (ticks
            // that change with the room), the last pass lays out in it, so every label has
            // its room.
            let mut tightest = plot;
            let mut pass = 0;
            loop {
                let inner = inner_of(plot, box_room);
                let vp = viewport_in_cached(splines, dim, &opts, inner, &corners, &mut extents)?;
                let (vp, fig_axes, next) = tick_mx.pass(vp, plot, &title, &room);
                let settled = next.iter().zip(&plot).all(|(a, b)| (a - b).abs() < 0.5);
                if settled || pass == 4 || fixed.is_some() {
                    return Ok((vp, fig_axes));
                }
                tightest = [
                    tightest[0].max(next[0]),
                    tightest[1].max(next[1]),
                    tightest[2].min(next[2]),
                    tightest[3].min(next[3]),
                ];
                plot = if pass == 3 { tightest } else { next };
                pass += 1;
                if !(plot[2] - plot[0] > 1.0 && plot[3] - plot[1] > 1.0) {
                    return Err(crate::error::Error::InvalidOption(
                        "no room left for the plot".to_string(),
                    ));
                }
            }
        };
        Ok(fit_tick_font(&mut settle, base, style)?.map(|(vp, a)| (mx, vp, a)))
    };
    let found = shrink_words(&mut attempt, mx.base, style)?;
    let Some((mx, vp, a)) = found else {
        return Err(no_room(style, &room));
    };
    let minus = |s: &str| mx.minus(s);
    // The box's labels: at the style's size, smaller (a tenth at a time, down to
    // MIN_TICK_PT) while an edge keeps fewer labelled ticks than its length asks for.
    let box3d = draw_box.then(|| {
        let floor = style.pt(MIN_TICK_PT).min(mx.base);
        let mut tenth = 10;
        loop {
            let font = (mx.base * f64::from(tenth) / 10.0).max(floor);
            let b = super::box3d::axis_box(&vp, &corners, proj, style, ts, &minus, font);
            if !b.short || font <= floor + 1e-9 {
                break b;
            }
            tenth -= 1;
        }
    });
    Ok((vp, Some(a), box3d))
}

/// Why the two axes of a flat view are not the same quantity, so that `--aspect auto`
/// fills the plot instead of keeping one scale: a date or time axis, or axis labels that
/// name different units (`time (s)` against `amplitude (V)`), or different names that are
/// not coordinates (`strain` against `stress`; `x`, `y`, `easting`, `northing`, `lon`, `lat`
/// and their like are coordinates). `None` when one scale may suit (no labels, the same
/// unit, coordinate names).
///
/// ```text
/// unlike_axes(time (s), amplitude (V)) = "the axes name different units (s, V)"
/// ```
pub(super) fn unlike_axes(style: &Style, time_axes: [bool; 2]) -> Option<String> {
    if let Some(k) = (0..2).find(|&k| time_axes[k]) {
        return Some(format!("{} is a date or time axis", ["x", "y"][k]));
    }
    let (Some(a), Some(b)) = (style.xlabel.as_deref(), style.ylabel.as_deref()) else {
        return None;
    };
    let unit = |l: &str| {
        let l = l.trim_end();
        let (open, close) = match l.chars().last()? {
            ')' => ('(', ')'),
            ']' => ('[', ']'),
            _ => return None,
        };
        let start = l.rfind(open)?;
        let inner = l[start + 1..l.len() - close.len_utf8()].trim();
        Some((inner.to_string(), l[..start].trim().to_string()))
    };
    let name_of = |l: &str| unit(l).map_or_else(|| l.trim().to_string(), |(_, n)| n);
    const COORDINATES: [&str; 14] = [
        "x",
        "y",
        "z",
        "east",
        "north",
        "easting",
        "northing",
        "lon",
        "lat",
        "longitude",
        "latitude",
        "x position",
        "y position",
        "distance",
    ];
    let coordinate = |l: &str| {
        let n = name_of(l).to_lowercase().replace('$', "");
        COORDINATES.contains(&n.as_str()) || n.chars().count() == 1
    };
    match (unit(a), unit(b)) {
        (Some((u, _)), Some((v, _))) if u != v => {
            Some(format!("the axes name different units ({u}, {v})"))
        }
        (Some(_), Some(_)) => None,
        _ if coordinate(a) && coordinate(b) => None,
        _ if name_of(a) != name_of(b) => Some(format!(
            "the axes name different quantities ({}, {})",
            name_of(a),
            name_of(b)
        )),
        _ => None,
    }
}

/// The title's lines and size in `room` pixels at `base` pixels per em (the title 1.2
/// times it): clear of `inset` pixels at each side (a panel's letter) on one or two lines
/// at its size where it can be; else in the whole room under an empty first line, which
/// the letter takes.
fn title_lines(
    ts: &TextStyle,
    title: &str,
    base: f64,
    room: f64,
    inset: f64,
) -> (Vec<String>, f64) {
    let inset = inset.max(0.0);
    if inset == 0.0 {
        return super::fit_title(ts, title, 1.2 * base, room, base);
    }
    let clear = super::fit_title(ts, title, 1.2 * base, room - 2.0 * inset, base);
    if clear.0.len() <= 2 && clear.1 >= 1.2 * base - 1e-9 {
        return clear;
    }
    let (mut lines, size) = super::fit_title(ts, title, 1.2 * base, room, base);
    lines.insert(0, String::new());
    (lines, size)
}

/// Tick labels at the style's size; smaller, a tenth at a time down to MIN_TICK_PT, while
/// the figure has no room for its plot or an axis has fewer labelled ticks than its length
/// asks for; at the floor, of the sizes that laid out the one whose poorer axis has the most
/// labelled ticks, then the most in all (the style's size when smaller labels win none). `None` when no size leaves room.
fn fit_tick_font(
    settle: &mut dyn FnMut(f64) -> Result<(Viewport, FigureAxes)>,
    base: f64,
    style: &Style,
) -> Result<Option<(Viewport, FigureAxes)>> {
    let floor = style.pt(MIN_TICK_PT).min(base);
    // A cap (the panels of one figure share a size) lowers the first size tried.
    let base = style
        .view
        .tick_font_max
        .map_or(base, |cap| base.min(cap.max(floor)));
    let mut laid_out: Option<(Viewport, FigureAxes)> = None;
    let labelled = layout_rank;
    for tenth in (1..=10).rev() {
        let font = base * f64::from(tenth) / 10.0;
        if font < floor - 1e-9 {
            break;
        }
        match settle(font) {
            Ok(r) if enough_ticks(&r.1, &r.0, style) => return Ok(Some(r)),
            Ok(r) => {
                if laid_out
                    .as_ref()
                    .is_none_or(|(_, best)| labelled(&r.1) > labelled(best))
                {
                    laid_out = Some(r);
                }
            }
            Err(crate::error::Error::InvalidOption(m)) if m.starts_with("no room left") => {}
            Err(e) => return Err(e),
        }
    }
    Ok(laid_out)
}

/// The layout with the words (title, axis labels) at the style's size; where that leaves
/// no room or too few ticks, the words shrink too, a fifth at a time down to the tick
/// labels' floor, before the figure is refused (rule 7). Of layouts that all miss, the best
/// by [`layout_rank`].
fn shrink_words<'a>(
    attempt: &mut dyn FnMut(f64) -> Result<Option<(Measure<'a>, Viewport, FigureAxes)>>,
    base: f64,
    style: &Style,
) -> Result<Option<(Measure<'a>, Viewport, FigureAxes)>> {
    let floor = style.pt(MIN_TICK_PT).min(base);
    let words = style.title.is_some() || style.xlabel.is_some() || style.ylabel.is_some();
    let mut found: Option<(Measure, Viewport, FigureAxes)> = None;
    for fifth in (0..=5).rev() {
        let size = (base * f64::from(fifth) / 5.0).max(floor);
        if let Some(r) = attempt(size)? {
            let good = enough_ticks(&r.2, &r.1, style);
            if good
                || found
                    .as_ref()
                    .is_none_or(|f| layout_rank(&r.2) > layout_rank(&f.2))
            {
                found = Some(r);
            }
            if good {
                break;
            }
        }
        if !words || size <= floor + 1e-9 {
            break;
        }
    }
    Ok(found)
}

/// How well a layout that missed a rule did, to pick the best of several: an axis with
/// 2 labelled ticks first, then axis labels that fit, then the poorer axis' labelled ticks
/// (2 + 2 beats 1 + 4), then all of them together.
fn layout_rank(a: &FigureAxes) -> (usize, bool, usize, usize) {
    let n = |t: &[(f64, String)]| t.iter().filter(|t| !t.1.is_empty()).count();
    let (x, y) = (n(&a.x_ticks), n(&a.y_ticks));
    (
        x.min(y).min(2),
        !a.label_too_long.contains(&true),
        x.min(y),
        x + y,
    )
}

/// The refusal of a figure too small for its plot, naming what takes the room: the border,
/// the tick labels (at their floor), the axis labels, the title, a legend outside.
fn no_room(style: &Style, room: &Room) -> crate::error::Error {
    let cm = |px: u32| {
        crate::util::numfmt::fmt_sig6((f64::from(px) / style.dpi * 2.54 * 100.0).round() / 100.0)
    };
    let mut parts = vec![format!(
        "the border (--margin {} pt)",
        crate::util::numfmt::fmt_sig6((style.view.margin * 72.0 / style.dpi * 10.0).round() / 10.0)
    )];
    if style.axes || style.grid {
        parts.push(format!("the tick labels (even at {MIN_TICK_PT} pt)"));
    }
    let words: Vec<&str> = [
        (&style.xlabel, "the x label"),
        (&style.ylabel, "the y label"),
        (&style.title, "the title"),
    ]
    .iter()
    .filter(|(l, _)| l.is_some())
    .map(|(_, name)| *name)
    .collect();
    if !words.is_empty() {
        parts.push(format!("{} (even at {MIN_TICK_PT} pt)", words.join(", ")));
    }
    if room.right > 0.0 || room.bottom > 0.0 {
        parts.push("the legend outside the plot".to_string());
    }
    crate::error::Error::InvalidOption(format!(
        "no room left for the plot in a {} x {} cm figure ({}x{} px at {} dpi): {} take it all; \
         make the figure larger (--size), or leave some of them out (a smaller --margin or --font-size)",
        cm(style.view.width),
        cm(style.view.height),
        style.view.width,
        style.view.height,
        crate::util::numfmt::fmt_sig6(style.dpi),
        parts.join(", ")
    ))
}

/// The view options a layout draws with: the style's, with `--aspect auto` filling the
/// plot where the axes are unlike quantities, and the data margin only where a flat view
/// has axes (without a frame the marker pad keeps curves off the edge).
fn view_options(style: &Style, room: &Room, plane: bool) -> crate::view::ViewOptions {
    let mut opts = crate::view::ViewOptions {
        fitted_log: room.fitted_log,
        ..style.view
    };
    if plane
        && opts.aspect == crate::view::Aspect::Auto
        && unlike_axes(style, room.time_axes).is_some()
    {
        opts.aspect = crate::view::Aspect::Fill;
    }
    if !((style.axes || style.grid) && plane) {
        opts.data_margin = 0.0;
    }
    opts
}

/// The smallest tick-label size, points, that a short axis may shrink its labels to.
pub(super) const MIN_TICK_PT: f64 = 5.0;

/// True when every linear or date axis drawn has the labelled ticks its length asks for: at
/// least 3 from 2 cm on, at least 2 below ([`axes::TickCount::for_axis`]). Log axes label
/// decades and are not counted.
fn enough_ticks(a: &FigureAxes, vp: &Viewport, style: &Style) -> bool {
    let Some(frame) = a.frame else {
        return true;
    };
    let lens = [frame[2] - frame[0], frame[3] - frame[1]];
    [&a.x_ticks, &a.y_ticks]
        .iter()
        .enumerate()
        .all(|(k, t)| vp.log[k] || t.len() >= axes::TickCount::for_axis(lens[k], style.dpi, 3).min)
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

/// An axis' ticks: major (value and label), minor values, the factor's exponent, and a
/// date axis' offset (the year or date its concise labels leave out).
type AxisTicks = (Vec<axes::Tick>, Vec<f64>, i32, Option<String>);

/// The text measures of one layout: font sizes in pixels and the gaps between things.
struct Measure<'a> {
    style: &'a Style,
    ts: &'a TextStyle,
    zone: jiff::tz::TimeZone,
    draw_axes: bool,
    /// The style's font size, pixels: axis labels and the title.
    base: f64,
    /// The tick labels' font size, pixels: the style's, or smaller on an axis too short for
    /// its ticks ([`MIN_TICK_PT`] the floor).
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
            base: font,
            font,
            line: text::ascent(font) + text::descent(font),
            gap: TEXT_GAP * font,
            tick_len: 0.5 * font,
        })
    }

    /// These measures with tick labels at `font` pixels (the gap between them scaled alike).
    /// The same measures with the title and axis labels at `base` pixels per em.
    fn with_base(&self, base: f64) -> Measure<'a> {
        Measure {
            zone: self.zone.clone(),
            base,
            ..*self
        }
    }

    fn with_tick_font(&self, font: f64) -> Measure<'a> {
        Measure {
            zone: self.zone.clone(),
            font,
            line: text::ascent(font) + text::descent(font),
            gap: TEXT_GAP * font,
            tick_len: 0.5 * font,
            ..*self
        }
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
            let t = crate::axes::time::time_ticks(lo, hi, count(), len, gap, wf, &self.zone);
            (t.ticks, Vec::new(), 0, t.offset)
        } else if log {
            let (major, minor) = axes::log_ticks(lo, hi, len, gap, wf);
            (major, minor, 0, None)
        } else {
            let t = axes::ticks_counted(lo, hi, count(), len, gap, wf);
            let minor = if self.style.minor_ticks {
                axes::minor_ticks(lo, hi, t.step)
            } else {
                Vec::new()
            };
            (t.ticks, minor, t.exponent, None)
        }
    }

    /// An axis label fitted to its axis (smaller, then on two lines: see fit_axis_label),
    /// and whether it fits.
    fn fit_label(&self, l: &Option<String>, avail: f64) -> ((Vec<String>, f64), bool) {
        l.as_deref()
            .filter(|_| self.draw_axes)
            .map_or(((Vec::new(), self.base), true), |l| {
                let (lines, px, fits) = super::fit_axis_label(self.ts, l, self.base, avail);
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
        // Ticks of the window low to high, whichever way an axis runs.
        let (xw, yw) = vp.window_of(plot);
        let (xw, yw) = (
            [xw[0].min(xw[1]), xw[0].max(xw[1])],
            [yw[0].min(yw[1]), yw[0].max(yw[1])],
        );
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
        let top_need = if self.draw_axes {
            self.top_need(&vp, plot, &yt)
        } else {
            0.0
        };
        let next = self.plot_rect(
            [&xt, &yt],
            [&x_lab, &y_lab],
            title,
            [right_need, top_need],
            room,
        );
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
        // A y date axis writes its offset where a factor goes (above the frame).
        let y_exponent = exp_of(&yt).or_else(|| yt.as_ref().and_then(|t| t.3.clone()));
        let draw_axes = self.draw_axes;
        let fig_axes = FigureAxes {
            frame: draw_axes.then_some(plot),
            x_ticks,
            y_ticks,
            x_minor,
            y_minor,
            x_exponent: exp_of(&xt),
            x_exponent_x: x_exp_x,
            y_exponent,
            x_offset: xt.as_ref().and_then(|t| t.3.clone()),
            grid: style.grid && draw_axes,
            font_px: font,
            tick_len: self.tick_len,
            line_width: style.pt(0.75).max(1.0),
            title: style.title.clone(),
            title_lines: title.0.clone(),
            title_px: title.1,
            top_need,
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
        if let Some((ticks, _, exponent, _)) = xt {
            // The rightmost label (the last tick, or the first on a reversed axis).
            if let Some(k) = if vp.reversed[0] {
                ticks.first()
            } else {
                ticks.last()
            } {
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

    /// Above the frame: what the top y tick label reaches past it (half a line when it
    /// sits on the frame's top edge, nothing when it is half a line or more below).
    fn top_need(&self, vp: &Viewport, plot: [f64; 4], yt: &Option<AxisTicks>) -> f64 {
        yt.as_ref().map_or(0.0, |t| {
            t.0.iter()
                .filter(|k| !k.label.is_empty())
                .map(|k| 0.5 * self.line - (vp.y_px(k.value) - plot[1]))
                .fold(0.0, f64::max)
        })
    }

    /// The plot rectangle that the tick labels (`yt` for the widest y label, `xt` for a
    /// date offset's line), the axis labels and the title leave in the image.
    fn plot_rect(
        &self,
        [xt, yt]: [&Option<AxisTicks>; 2],
        [x_lab, y_lab]: [&(Vec<String>, f64); 2],
        title: &(Vec<String>, f64),
        [right_need, top_need]: [f64; 2],
        room: &Room,
    ) -> [f64; 4] {
        let (style, gap, line) = (self.style, self.gap, self.line);
        let m = style.view.margin;
        let (w, h) = (f64::from(style.view.width), f64::from(style.view.height));
        let axes = self.draw_axes;
        let x_offset = xt.as_ref().is_some_and(|t| t.3.is_some());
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
            + when(axes && x_offset, line)
            + when(axes && style.xlabel.is_some(), lines_h(x_lab) + gap);
        let title_rows = title.0.len().max(1) as f64;
        let title_line = text::ascent(title.1) + text::descent(title.1);
        let y_exp = yt.as_ref().is_some_and(|t| t.2 != 0 || t.3.is_some());
        let top = m
            + when(style.title.is_some(), title_rows * title_line + gap)
            + when(axes, top_need)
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
