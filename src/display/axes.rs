//! The axes, grid and 3D box as display items: lines snapped to pixels, tick labels anchored.

use crate::display::{GRID, HIDDEN_EDGE, INK, Item, TextItem, line_item, snap};
use crate::scene::{Box3d, FigureAxes, Scene};
use crate::text;
use crate::text::{ShapedText, TextStyle};

pub(super) fn grid(items: &mut Vec<Item>, axes: &FigureAxes) {
    let (Some([l, t, r, b]), true) = (axes.frame, axes.grid) else {
        return;
    };
    let w = axes.line_width.round().max(1.0);
    let crisp = |v: f64| snap(v, w);
    // No grid line where the frame is, or so close to it that it doubles the frame.
    let clear = (0.4 * axes.font_px).max(3.0 * w);
    for (x, _) in &axes.x_ticks {
        if (crisp(*x) - crisp(l)).abs() > clear && (crisp(r) - crisp(*x)).abs() > clear {
            items.push(line_item([crisp(*x), t], [crisp(*x), b], w, GRID));
        }
    }
    for (y, _) in &axes.y_ticks {
        if (crisp(*y) - crisp(t)).abs() > clear && (crisp(b) - crisp(*y)).abs() > clear {
            items.push(line_item([l, crisp(*y)], [r, crisp(*y)], w, GRID));
        }
    }
}

/// Anchor of a text box relative to its position.
#[derive(Clone, Copy)]
pub(crate) enum Anchor {
    /// Centred horizontally, top at the position.
    TopCentre,
    /// Right end at the position, centred vertically.
    MiddleRight,
    /// Centred horizontally, bottom at the position.
    BottomCentre,
    /// Left end at the position, bottom at the position.
    BottomLeft,
    /// Centred both ways.
    Centre,
    /// Left end at the position, centred vertically.
    MiddleLeft,
    /// Right end at the position, top at the position.
    TopRight,
}

/// A text item placed by its box's `anchor` at `at`; `vertical` reads bottom to top.
pub(crate) fn text_at(text: ShapedText, at: [f64; 2], anchor: Anchor, vertical: bool) -> Item {
    let (w, asc, desc) = (text.width, text.ascent, text.descent);
    let h = asc + desc;
    // Baseline origin in the text's own frame, then rotated for vertical text.
    let (dx, dy) = match anchor {
        Anchor::TopCentre => (-w / 2.0, asc),
        Anchor::MiddleRight => (-w, asc - h / 2.0),
        Anchor::BottomCentre => (-w / 2.0, -desc),
        Anchor::BottomLeft => (0.0, -desc),
        Anchor::Centre => (-w / 2.0, asc - h / 2.0),
        Anchor::MiddleLeft => (0.0, asc - h / 2.0),
        Anchor::TopRight => (-w, asc),
    };
    let (origin, angle) = if vertical {
        // Reading bottom to top: the text's x runs up the image, its y runs right.
        ([at[0] + dy, at[1] - dx], -90.0)
    } else {
        ([at[0] + dx, at[1] + dy], 0.0)
    };
    Item::Text(TextItem {
        text,
        origin,
        angle,
        color: INK,
    })
}

pub(super) fn axes_items(items: &mut Vec<Item>, axes: &FigureAxes, figure: &Scene, ts: &TextStyle) {
    let font = axes.font_px;
    let gap = 0.4 * font;
    let line_h = text::ascent(font) + text::descent(font);
    let w = axes.line_width.round().max(1.0);
    let crisp = |v: f64| snap(v, w);
    if let Some([l, t, r, b]) = axes.frame {
        let (cl, ct, cr, cb) = (crisp(l), crisp(t), crisp(r), crisp(b));
        let half = w / 2.0;
        for (p, q) in [
            ([cl - half, ct], [cr + half, ct]),
            ([cr, ct], [cr, cb]),
            ([cr + half, cb], [cl - half, cb]),
            ([cl, cb], [cl, ct]),
        ] {
            items.push(line_item(p, q, w, INK));
        }
        for (x, label) in &axes.x_ticks {
            items.push(line_item(
                [crisp(*x), cb],
                [crisp(*x), cb + axes.tick_len],
                w,
                INK,
            ));
            if label.is_empty() {
                // A major tick whose label gives way (a log axis' skipped decade).
                continue;
            }
            items.push(text_at(
                ts.shape_plain(label, font),
                [*x, cb + axes.tick_len + gap],
                Anchor::TopCentre,
                false,
            ));
        }
        for x in &axes.x_minor {
            items.push(line_item(
                [crisp(*x), cb],
                [crisp(*x), cb + 0.5 * axes.tick_len],
                w,
                INK,
            ));
        }
        for y in &axes.y_minor {
            items.push(line_item(
                [cl - 0.5 * axes.tick_len, crisp(*y)],
                [cl, crisp(*y)],
                w,
                INK,
            ));
        }
        let mut widest = 0.0f64;
        for (y, label) in &axes.y_ticks {
            items.push(line_item(
                [cl - axes.tick_len, crisp(*y)],
                [cl, crisp(*y)],
                w,
                INK,
            ));
            if label.is_empty() {
                continue;
            }
            let shaped = ts.shape_plain(label, font);
            widest = widest.max(shaped.width);
            items.push(text_at(
                shaped,
                [cl - axes.tick_len - gap, *y],
                Anchor::MiddleRight,
                false,
            ));
        }
        if let Some(e) = &axes.x_exponent {
            items.push(text_at(
                ts.shape_plain(e, font),
                [axes.x_exponent_x, cb + axes.tick_len + gap + line_h],
                Anchor::BottomLeft,
                false,
            ));
        }
        if let Some(o) = &axes.x_offset {
            // The date the concise labels leave out, once, under the right end.
            items.push(text_at(
                ts.shape_plain(o, font),
                [r, cb + axes.tick_len + gap + line_h],
                Anchor::TopRight,
                false,
            ));
        }
        if let Some(e) = &axes.y_exponent {
            items.push(text_at(
                ts.shape_plain(e, font),
                [cl, ct - gap],
                Anchor::BottomLeft,
                false,
            ));
        }
        axis_labels(items, axes, [l, t, r, b], cl, cb, widest, ts);
    }
    title_items(items, axes, figure, ts);
}
/// The x and y axis labels of the frame `[l, t, r, b]` (crisp left `cl` and bottom `cb`),
/// the y label clear of the `widest` tick label.
#[allow(clippy::too_many_arguments)]
fn axis_labels(
    items: &mut Vec<Item>,
    axes: &FigureAxes,
    [l, t, r, b]: [f64; 4],
    cl: f64,
    cb: f64,
    widest: f64,
    ts: &TextStyle,
) {
    let font = axes.font_px;
    let gap = 0.4 * font;
    let line_h = text::ascent(font) + text::descent(font);
    if axes.xlabel.is_some() {
        let (lines, px) = &axes.label_lines[0];
        let row = text::ascent(*px) + text::descent(*px);
        let offset_line = if axes.x_offset.is_some() { line_h } else { 0.0 };
        let y = cb + axes.tick_len + 2.0 * gap + line_h + offset_line;
        for (i, line) in lines.iter().enumerate() {
            items.push(text_at(
                ts.shape(line, *px),
                [(l + r) / 2.0, y + i as f64 * row],
                Anchor::TopCentre,
                false,
            ));
        }
    }
    if axes.ylabel.is_some() {
        let (lines, px) = &axes.label_lines[1];
        let row = text::ascent(*px) + text::descent(*px);
        let x = cl - axes.tick_len - 2.0 * gap - widest;
        // Vertical, reading upwards, centred on the frame; the last line's bottom (right
        // side) at x, the first further out.
        for (i, line) in lines.iter().enumerate() {
            let out = (lines.len() - 1 - i) as f64 * row;
            items.push(text_at(
                ts.shape(line, *px),
                [x - out, (t + b) / 2.0],
                Anchor::BottomCentre,
                true,
            ));
        }
    }
}

/// The title above the plot, its lines set from the bottom up.
fn title_items(items: &mut Vec<Item>, axes: &FigureAxes, figure: &Scene, ts: &TextStyle) {
    if axes.title.is_some() {
        let size = axes.title_px;
        for (line, bottom) in axes.title_lines.iter().zip(title_bottoms(axes, figure)) {
            if line.is_empty() {
                continue; // the line a panel's letter takes
            }
            items.push(text_at(
                ts.shape(line, size),
                [f64::from(figure.width) / 2.0, bottom],
                Anchor::BottomCentre,
                false,
            ));
        }
    }
}

/// The bottom of each line of the title, pixels, first line first (the lines are set from
/// the bottom up, the last one a gap above the tick labels' reach).
pub(crate) fn title_bottoms(axes: &FigureAxes, figure: &Scene) -> Vec<f64> {
    let font = axes.font_px;
    let gap = 0.4 * font;
    let line_h = text::ascent(font) + text::descent(font);
    let top = axes.frame.map_or(figure.plot[1], |f| f[1]);
    let exp_line = if axes.y_exponent.is_some() {
        line_h
    } else {
        0.0
    };
    let size = axes.title_px;
    let title_line = text::ascent(size) + text::descent(size);
    let bottom = top - gap - axes.top_need - exp_line;
    let n = axes.title_lines.len();
    (0..n)
        .map(|k| bottom - (n - 1 - k) as f64 * title_line)
        .collect()
}

/// The lines of a 3D axis box: hidden edges light, the rest in ink.
pub(super) fn box_lines(items: &mut Vec<Item>, b: &Box3d) {
    for (p, q, hidden) in &b.edges {
        items.push(line_item(
            *p,
            *q,
            b.line_width,
            if *hidden { HIDDEN_EDGE } else { INK },
        ));
    }
}

/// The ticks, tick labels and axis names of a 3D axis box, above the curves and markers
/// (as matplotlib draws its axes): a point on the box's edge has its marker there, and a
/// tick at it would hide under the marker.
pub(super) fn box_labels(items: &mut Vec<Item>, b: &Box3d, figure: &Scene, ts: &TextStyle) {
    for (p, q) in &b.ticks {
        items.push(line_item(*p, *q, b.line_width, INK));
    }
    let font = if b.font_px > 0.0 {
        b.font_px
    } else {
        figure.font_px
    };
    for (c, t) in &b.labels {
        items.push(text_at(ts.shape_plain(t, font), *c, Anchor::Centre, false));
    }
    for (c, t) in &b.names {
        items.push(text_at(ts.shape(t, font), *c, Anchor::Centre, false));
    }
}
