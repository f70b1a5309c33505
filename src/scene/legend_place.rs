//! Where the legend goes: inside the plot where it covers nothing (regular, then compact),
//! else outside on the side that keeps the plot largest, unless that leaves the plot less
//! than 60 % of the figure: then inside where it covers the least, with a note.

use super::legend::LegendLayout;
use super::place::{self, Obstacles};
use super::{Box3d, FigureCurve, LegendEntry, marker_reach};
use crate::style::Style;
use crate::text::TextStyle;
use crate::view::Viewport;

/// What [`place_legend`] decided.
pub(super) enum LegendPlace {
    /// Drawn with this layout in this box (none when it fits nowhere at all), with a note
    /// when it covers data.
    At(LegendLayout, Option<[f64; 4]>, Option<String>),
    /// To go outside on this side, which needs this many pixels: lay the plot out again.
    Outside(LegendSide, f64),
}

/// Where the legend of `entries` goes in the plot of `vp`, the room outside on `side`
/// having been kept for it already when `side` is given.
pub(super) fn place_legend(
    side: Option<LegendSide>,
    entries: &[LegendEntry],
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
    obstacles: &Obstacles,
) -> LegendPlace {
    let font = style.pt(style.font_size);
    if let Some(side) = side {
        let (l, r) = outside_legend(side, entries, style, ts, vp);
        return LegendPlace::At(l, Some(r), None);
    }
    if let Some((l, r)) = inside_legend(entries, style, ts, vp, obstacles) {
        return LegendPlace::At(l, Some(r), None);
    }
    if let Some((side, need)) = best_outside(entries, style, ts, vp) {
        return LegendPlace::Outside(side, need);
    }
    // Outside, the plot would shrink below 60 % of the figure: inside, where it covers the
    // least.
    let l = LegendLayout::compact(font).sized(entries, style, ts, 1);
    let (w, h) = l.size(entries.len(), font);
    match place::least_covered_spot(w, h, vp.plot, l.pad, obstacles) {
        Some(r) => LegendPlace::At(
            l,
            Some(r),
            Some("--legend: no free spot inside the plot, and outside it would leave the plot less than 60 % of the figure: the legend is drawn inside where it covers the least".to_string()),
        ),
        None => LegendPlace::At(l, None, None),
    }
}

/// Where a legend outside the plot goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum LegendSide {
    /// Right of the plot, one column, top aligned.
    Right,
    /// Below the axis labels, in rows, centred under the plot.
    Below,
}

/// The share of the figure's width (right) or height (below) a legend outside never takes
/// the plot below.
const LEGEND_MIN_PLOT_SHARE: f64 = 0.6;

/// A free spot inside the plot: the regular layout first, then the compact one.
fn inside_legend(
    entries: &[LegendEntry],
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
    obstacles: &Obstacles,
) -> Option<(LegendLayout, [f64; 4])> {
    let font = style.pt(style.font_size);
    [LegendLayout::regular(font), LegendLayout::compact(font)]
        .into_iter()
        .find_map(|l| {
            let l = l.sized(entries, style, ts, 1);
            let (w, h) = l.size(entries.len(), font);
            place::free_spot(w, h, vp.plot, l.pad, obstacles).map(|r| (l, r))
        })
}

/// The layout of a legend below the plot: as many entries per row as fit its width.
fn below_layout(entries: &[LegendEntry], style: &Style, ts: &TextStyle) -> LegendLayout {
    let font = style.pt(style.font_size);
    let avail = f64::from(style.view.width) - 2.0 * style.view.margin;
    let mut l = LegendLayout::regular(font).sized(entries, style, ts, entries.len());
    while l.columns > 1 && l.size(entries.len(), font).0 > avail {
        l.columns -= 1;
    }
    l
}

/// The side outside the plot that keeps it largest, with the pixels it needs, or `None`
/// when every side would leave the plot less than [`LEGEND_MIN_PLOT_SHARE`] of the figure.
/// Above and below shrink the plot alike; below is taken (the title is above).
fn best_outside(
    entries: &[LegendEntry],
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
) -> Option<(LegendSide, f64)> {
    let font = style.pt(style.font_size);
    let (fw, fh) = (f64::from(style.view.width), f64::from(style.view.height));
    let [l, t, r, b] = vp.plot;
    let (pw, ph) = (r - l, b - t);
    let gap = 0.5 * font;
    let right = LegendLayout::regular(font).sized(entries, style, ts, 1);
    let (rw, rh) = right.size(entries.len(), font);
    let below = below_layout(entries, style, ts);
    let (bw, bh) = below.size(entries.len(), font);
    let mut best: Option<(f64, LegendSide, f64)> = None;
    let mut consider = |side, keep_w: f64, keep_h: f64, need: f64, fits: bool| {
        let share = match side {
            LegendSide::Right => keep_w / fw,
            LegendSide::Below => keep_h / fh,
        };
        if fits
            && share >= LEGEND_MIN_PLOT_SHARE
            && best.is_none_or(|(a, _, _)| keep_w * keep_h > a)
        {
            best = Some((keep_w * keep_h, side, need));
        }
    };
    consider(
        LegendSide::Right,
        pw - rw - gap,
        ph,
        rw + gap,
        rh <= fh - 2.0 * style.view.margin,
    );
    consider(
        LegendSide::Below,
        pw,
        ph - bh - gap,
        bh + gap,
        bw <= fw - 2.0 * style.view.margin,
    );
    best.map(|(_, side, need)| (side, need))
}

/// The legend's layout and box on `side` of the plot (the room was kept for it).
fn outside_legend(
    side: LegendSide,
    entries: &[LegendEntry],
    style: &Style,
    ts: &TextStyle,
    vp: &Viewport,
) -> (LegendLayout, [f64; 4]) {
    let font = style.pt(style.font_size);
    let gap = 0.5 * font;
    match side {
        LegendSide::Right => {
            let l = LegendLayout::regular(font).sized(entries, style, ts, 1);
            let (w, h) = l.size(entries.len(), font);
            let x = vp.plot[2] + gap;
            (l, [x, vp.plot[1], x + w, vp.plot[1] + h])
        }
        LegendSide::Below => {
            let l = below_layout(entries, style, ts);
            let (w, h) = l.size(entries.len(), font);
            let (fw, fh, m) = (
                f64::from(style.view.width),
                f64::from(style.view.height),
                style.view.margin,
            );
            let x = ((vp.plot[0] + vp.plot[2] - w) / 2.0).clamp(m, (fw - m - w).max(m));
            let y = fh - m - h;
            (l, [x, y, x + w, y + h])
        }
    }
}

/// What the legend may not cover: the curves, markers and overlays, the 3D box and its
/// labels.
pub(super) fn legend_obstacles(
    style: &Style,
    ts: &TextStyle,
    curves: &[FigureCurve],
    box3d: Option<&Box3d>,
) -> Obstacles {
    let font = style.pt(style.font_size);
    let mut obstacles = Obstacles::new(
        f64::from(style.view.width),
        f64::from(style.view.height),
        32.0,
    );
    for c in curves {
        for p in &c.paths {
            obstacles.add_polyline(p);
        }
        let r = marker_reach(style, c);
        for p in &c.points {
            obstacles.add_box([p[0] - r, p[1] - r, p[0] + r, p[1] + r]);
        }
        for o in &c.overlays {
            obstacles.add_polyline(&o.points);
        }
    }
    // The 3D axis box and its labels are data too.
    if let Some(b) = box3d {
        for (p, q, _) in &b.edges {
            obstacles.add_polyline(&[*p, *q]);
        }
        for (c, t) in b.labels.iter().chain(&b.names) {
            let w = ts.width_plain(t, font) / 2.0;
            obstacles.add_box([c[0] - w, c[1] - font, c[0] + w, c[1] + font]);
        }
    }
    obstacles
}
