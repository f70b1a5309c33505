//! One legend for a whole panel figure (`--panel-legend figure`): each series name once,
//! in a band below the panels.

use crate::display::{Anchor, Item, LineCap, LineJoin, MarkerItem, PathOp, StrokeItem, text_at};
use crate::paint::MarkerShape;
use crate::scene::{LegendEntry, Scene};
use crate::style::Style;
use crate::text::TextStyle;

/// Where the panels' legends go.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PanelLegend {
    /// Each panel's own, as `--legend` draws it (or none without `--legend`).
    #[default]
    Panel,
    /// One legend below the panels for the whole figure: each series name once (the
    /// panels draw none).
    Figure,
}

/// The figure legend's entries: the series of every panel, each name once, in panel order.
pub(super) fn entries(scenes: &[Scene]) -> Vec<LegendEntry> {
    let mut out: Vec<LegendEntry> = Vec::new();
    for e in scenes.iter().flat_map(|s| &s.legend_entries) {
        if e.overlay.is_none() && !out.iter().any(|o| o.name == e.name) {
            out.push(e.clone());
        }
    }
    out
}

/// The rows of entries (indices) that fit `width` pixels, and each entry's width.
fn rows(entries: &[LegendEntry], ts: &TextStyle, font: f64, width: f64) -> Vec<Vec<(usize, f64)>> {
    let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new()];
    let mut used = 0.0;
    for (i, e) in entries.iter().enumerate() {
        let w = 2.5 * font + ts.shape(&e.name, font).width + 1.5 * font;
        if used + w > width && rows.last().is_some_and(|r| !r.is_empty()) {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += w;
        if let Some(r) = rows.last_mut() {
            r.push((i, w));
        }
    }
    rows
}

/// The band's height for `entries` on a figure of `page`'s width, pixels (0 for none).
pub(super) fn height(entries: &[LegendEntry], ts: &TextStyle, page: &Style) -> f64 {
    if entries.is_empty() {
        return 0.0;
    }
    let font = page.pt(page.font_size);
    let width = f64::from(page.view.width) - 2.0 * page.view.margin;
    rows(entries, ts, font, width).len() as f64 * 1.6 * font + page.view.margin
}

/// Adds the figure's legend to `items` (nothing for per-panel legends); returns the note of
/// a figure legend that has no entry.
pub(super) fn draw(
    entries: &[LegendEntry],
    legend: PanelLegend,
    ts: &TextStyle,
    page: &Style,
    out: &mut Vec<Item>,
) -> Option<String> {
    out.extend(items(entries, ts, page));
    (legend == PanelLegend::Figure && entries.is_empty()).then(|| {
        "--panel-legend figure: no panel names a series (a `# name:` line, --names, or --panel-by series|group do), so no legend is drawn".to_string()
    })
}

/// The legend's items in the band that ends at the figure's bottom margin: per entry a
/// stroke of its colour and dash, its marker, its name; rows centred.
fn items(entries: &[LegendEntry], ts: &TextStyle, page: &Style) -> Vec<Item> {
    let font = page.pt(page.font_size);
    let (w, h) = (f64::from(page.view.width), f64::from(page.view.height));
    let width = w - 2.0 * page.view.margin;
    let rows = rows(entries, ts, font, width);
    let line = 1.6 * font;
    let top = h - page.view.margin - rows.len() as f64 * line;
    let mut out = Vec::new();
    for (r, row) in rows.iter().enumerate() {
        let total: f64 = row.iter().map(|(_, w)| w).sum();
        let mut x = (w - total) / 2.0;
        let y = top + (r as f64 + 0.5) * line;
        for &(i, width) in row {
            let e = &entries[i];
            let stroke = page.stroke_width.max(1.0);
            out.push(Item::Stroke(StrokeItem {
                path: vec![PathOp::Move([x, y]), PathOp::Line([x + 2.0 * font, y])],
                width: stroke,
                color: e.color,
                cap: LineCap::Butt,
                join: LineJoin::Round,
                dash: e
                    .dash
                    .pattern()
                    .map(|p| p.iter().map(|v| v * stroke).collect()),
                clipped: false,
            }));
            if !matches!(e.marker, MarkerShape::None | MarkerShape::Auto) {
                out.push(Item::Markers(MarkerItem {
                    shape: e.marker,
                    size: page.marker_size.min(font),
                    fill: e.color,
                    outline: None,
                    centres: vec![[x + font, y]],
                    clipped: false,
                }));
            }
            out.push(text_at(
                ts.shape(&e.name, font),
                [x + 2.5 * font, y],
                Anchor::MiddleLeft,
                false,
            ));
            x += width;
        }
    }
    out
}
