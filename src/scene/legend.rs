//! The legend's entries and size, and titles and axis labels fitted to their room.

use crate::fit::FittedFile;
use crate::scene::{LegendEntry, LegendOverlay, Look, look, series_name};
use crate::style::{Dash, MarkerShape};
use crate::text::TextStyle;
use crate::{Color, Style, text};

/// The legend's lines: one per series, as many as fit `height` pixels, the rest counted
/// in a last line.
pub(super) fn legend_entries(
    file: &FittedFile,
    style: &Style,
    looks: &[Look],
    series_count: usize,
    height: f64,
    font: f64,
) -> Vec<LegendEntry> {
    let row = text::ascent(font) + text::descent(font) + 0.3 * font;
    let fits = (((height - font) / row).floor().max(1.0)) as usize;
    let shown = if series_count > fits {
        fits - 1
    } else {
        series_count
    };
    let look_of = |s: usize| {
        file.curves
            .iter()
            .zip(looks)
            .find(|(c, _)| c.series == s)
            .map(|(_, l)| *l)
            .unwrap_or_else(|| look(style, s, true))
    };
    let mut entries: Vec<LegendEntry> = (0..shown)
        .map(|s| {
            let l = look_of(s);
            LegendEntry {
                name: series_name(file, style, s),
                color: l.color,
                dash: l.dash,
                marker: l.marker,
                overlay: None,
            }
        })
        .collect();
    if shown < series_count {
        entries.push(LegendEntry {
            name: format!("and {} more", series_count - shown),
            color: Color::TRANSPARENT,
            dash: Dash::Solid,
            marker: MarkerShape::None,
            overlay: None,
        });
    }
    entries
}

/// The legend's lines for the overlays drawn, each with its own sample glyph.
pub(super) fn overlay_entries(style: &Style) -> Vec<LegendEntry> {
    [
        (style.polygon, "control polygon", LegendOverlay::Polygon),
        (style.tangents, "tangents", LegendOverlay::Tangents),
        (
            style.curvature_comb,
            "curvature comb",
            LegendOverlay::CurvatureComb,
        ),
        (style.knots, "knots", LegendOverlay::Knots),
    ]
    .into_iter()
    .filter(|(on, _, _)| *on)
    .map(|(_, name, kind)| LegendEntry {
        name: name.to_string(),
        color: Color::TRANSPARENT,
        dash: Dash::Solid,
        marker: MarkerShape::None,
        overlay: Some(kind),
    })
    .collect()
}

/// Width and height of the legend box, pixels: a sample, then the longest name (names cut
/// to fit 40 % of the image's width).
pub(super) fn legend_size(entries: &[LegendEntry], style: &Style, ts: &TextStyle) -> (f64, f64) {
    let font = style.pt(style.font_size);
    let line = text::ascent(font) + text::descent(font);
    let pad = 0.5 * font;
    let widest = entries
        .iter()
        .map(|e| ts.width(&e.name, font))
        .fold(0.0, f64::max)
        .min(LEGEND_NAME_SHARE * f64::from(style.view.width));
    let w = 3.0 * pad + LEGEND_SAMPLE * font + widest;
    let h = 2.0 * pad + entries.len() as f64 * (line + 0.3 * font) - 0.3 * font;
    (w, h)
}

/// The widest legend name, as a share of the image's width: longer names are cut.
pub(super) const LEGEND_NAME_SHARE: f64 = 0.4;

/// Length of a legend line sample, ems.
pub(crate) const LEGEND_SAMPLE: f64 = 2.5;
/// The lines of a title and their size: `title` at `size` when it fits `avail` pixels,
/// else on two lines broken at the space nearest its middle (outside markup groups), else
/// smaller until it fits.
pub(super) fn fit_title(ts: &TextStyle, title: &str, size: f64, avail: f64) -> (Vec<String>, f64) {
    let avail = avail.max(1.0);
    if ts.width(title, size) <= avail {
        return (vec![title.to_string()], size);
    }
    let lines = break_in_two(title);
    let widest = lines.iter().map(|l| ts.width(l, size)).fold(0.0, f64::max);
    let size = if widest > avail {
        size * avail / widest
    } else {
        size
    };
    (lines, size)
}

/// An axis label set to fit `avail` pixels: at `size`, else at 80 % of it, else on two lines
/// at 80 %; `false` when even that is too wide (then the two lines at 80 % are returned).
pub(super) fn fit_axis_label(
    ts: &TextStyle,
    label: &str,
    size: f64,
    avail: f64,
) -> (Vec<String>, f64, bool) {
    let small = 0.8 * size;
    for s in [size, small] {
        if ts.width(label, s) <= avail {
            return (vec![label.to_string()], s, true);
        }
    }
    let lines = break_in_two(label);
    let fits = lines.iter().all(|l| ts.width(l, small) <= avail);
    (lines, small, fits)
}

/// `text` broken at the space nearest its middle outside markup groups (`{...}`), or as it
/// is when it has none.
pub(super) fn break_in_two(title: &str) -> Vec<String> {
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
    match spaces
        .iter()
        .min_by_key(|&&i| (2 * i).abs_diff(title.len()))
    {
        Some(&i) => vec![title[..i].trim().to_string(), title[i..].trim().to_string()],
        None => vec![title.to_string()],
    }
}
