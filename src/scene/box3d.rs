//! The 3D axis box: its edges (the three behind it light), ticks and labels along the
//! edges nearest the viewer, and the axis names clear of the labels.

use super::Box3d;
use super::layout::{TEXT_GAP, exponent_text};
use crate::axes;
use crate::style::Style;
use crate::text::{self, TextStyle};
use crate::view::Viewport;

/// The axis box of a 3D view: the bounding box's edges (the three meeting at the corner
/// farthest from the viewer drawn as hidden), ticks and labels along one x edge and one y
/// edge at the bottom, nearest the viewer, and along the leftmost vertical edge.
pub(super) fn axis_box(
    vp: &Viewport,
    corners: &[[f64; 3]],
    proj: crate::view::Projection,
    style: &Style,
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
    font: f64,
) -> Box3d {
    let mut b = Box3d {
        font_px: font,
        ..Box3d::default()
    };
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
    // Two labelled edges that meet share a corner: the later one keeps its ticks clear of
    // it, so that no label there is dropped and every edge keeps its count.
    let mut used: Vec<usize> = Vec::new();
    // Each edge's labels (their range in b.labels) and the fewest it should keep.
    let mut spans: Vec<(usize, usize, usize)> = Vec::new();
    for (k, name) in names.iter().enumerate() {
        if let Some((i, j)) = view.edge_of(k) {
            let clear = [used.contains(&i), used.contains(&j)];
            let start = b.labels.len();
            let min = label_box_axis(
                &mut b,
                &view,
                (i, j, k),
                clear,
                name,
                (style, font),
                ts,
                minus,
            );
            spans.push((start, b.labels.len(), min));
            used.extend([i, j]);
        }
    }
    let keep = drop_colliding_labels(&mut b, ts, font);
    b.short = spans.iter().any(|&(start, end, min)| {
        keep.get(start..end)
            .is_some_and(|k| k.iter().filter(|k| **k).count() < min)
    });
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
    (style, font): (&Style, f64),
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
) -> usize {
    let gap = TEXT_GAP * font;
    let tick_len = 0.5 * font;
    let line = text::ascent(font) + text::descent(font);
    let (a, c) = (view.px[i], view.px[j]);
    let len = (c[0] - a[0]).hypot(c[1] - a[1]);
    if len < 2.0 * font {
        return 0;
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
    let t = edge_ticks(&edge, clear, &b.labels, (style, font), ts, minus);
    let min = axes::TickCount::for_axis(len, style.dpi, 2).min;
    let mut reach = 0.0f64;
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
    // On the page, a name reads as part of a tick label ("z 10") when it sits level with it
    // and near it; and it must not meet a name placed before. The clearance is how far the
    // name at fraction f keeps from both, pixels (negative: it reads with a label or meets
    // a name).
    let f = name_fraction(&fractions, edge.len, line, |f| {
        let p = edge.at(f);
        let at = [p[0] + out[0] * d, p[1] + out[1] * d];
        let reads = b
            .labels
            .iter()
            .map(|(lc, lt)| {
                // (In ems of the figure's font, also where the box's labels are smaller.)
                let em = style.pt(style.font_size).max(font);
                let level = (lc[1] - at[1]).abs() - 0.8 * em;
                let near =
                    (lc[0] - at[0]).abs() - (ts.width_plain(lt, font) + name_w) / 2.0 - 2.0 * em;
                level.max(near)
            })
            .fold(f64::INFINITY, f64::min);
        let meets = b
            .names
            .iter()
            .map(|(nc, nt)| {
                let apart_y = (nc[1] - at[1]).abs() - line - gap;
                let apart_x = (nc[0] - at[0]).abs() - (ts.width(nt, font) + name_w) / 2.0 - gap;
                apart_y.max(apart_x)
            })
            .fold(f64::INFINITY, f64::min);
        reads.min(meets)
    });
    let p = [a[0] + f * (c[0] - a[0]), a[1] + f * (c[1] - a[1])];
    b.names
        .push(([p[0] + out[0] * d, p[1] + out[1] * d], name.to_string()));
    min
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
    (style, font): (&Style, f64),
    ts: &TextStyle,
    minus: &dyn Fn(&str) -> String,
) -> axes::AxisTicks {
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
/// that come closer than two label gaps (names are kept); which labels were kept, in
/// their order before.
fn drop_colliding_labels(b: &mut Box3d, ts: &TextStyle, font: f64) -> Vec<bool> {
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
    keep
}
