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
            .unwrap_or_else(|| look(style, s, series_count, true))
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
        (
            style.interpolant,
            "interpolating spline",
            LegendOverlay::Interpolant,
        ),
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

/// How the legend's entries are laid out in its box, pixels: the padding, the length of a
/// line sample, the gap between rows, and the entries per row (1: one column, beside or
/// inside the plot; more: rows of entries, for a legend below the plot).
///
/// The regular layout pads by half an em and draws samples 2.5 em long; the compact one
/// (tried inside the plot before the legend goes outside) pads by 0.3 em and draws
/// samples 1.6 em long.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegendLayout {
    /// Space inside the frame and between a sample and its name, pixels.
    pub pad: f64,
    /// Length of a line sample, pixels.
    pub sample: f64,
    /// Space between rows, pixels.
    pub row_gap: f64,
    /// Entries per row.
    pub columns: usize,
    /// Width of one entry (sample, pad, name), pixels.
    pub cell: f64,
}

impl LegendLayout {
    /// The regular layout at `font` pixels, one column.
    pub fn regular(font: f64) -> LegendLayout {
        LegendLayout {
            pad: 0.5 * font,
            sample: LEGEND_SAMPLE * font,
            row_gap: 0.3 * font,
            columns: 1,
            cell: 0.0,
        }
    }

    /// The compact layout at `font` pixels, one column.
    pub fn compact(font: f64) -> LegendLayout {
        LegendLayout {
            pad: 0.3 * font,
            sample: 1.6 * font,
            row_gap: 0.15 * font,
            columns: 1,
            cell: 0.0,
        }
    }

    /// This layout with `columns` entries per row for `entries`, its cell width set.
    pub(super) fn sized(
        self,
        entries: &[LegendEntry],
        style: &Style,
        ts: &TextStyle,
        columns: usize,
    ) -> LegendLayout {
        let font = style.pt(style.font_size);
        let widest = entries
            .iter()
            .map(|e| ts.width(&e.name, font))
            .fold(0.0, f64::max)
            .min(LEGEND_NAME_SHARE * f64::from(style.view.width));
        LegendLayout {
            columns: columns.clamp(1, entries.len().max(1)),
            cell: self.sample + self.pad + widest,
            ..self
        }
    }

    /// Width and height of the box for `count` entries with text `font` pixels high.
    pub fn size(&self, count: usize, font: f64) -> (f64, f64) {
        let line = text::ascent(font) + text::descent(font);
        let cols = self.columns.clamp(1, count.max(1)) as f64;
        let rows = count.div_ceil(self.columns.max(1)).max(1) as f64;
        let w = 2.0 * self.pad + cols * self.cell + (cols - 1.0) * 2.0 * self.pad;
        let h = 2.0 * self.pad + rows * line + (rows - 1.0) * self.row_gap;
        (w, h)
    }

    /// The left end of entry `i`'s sample, on the middle of its line, in a box whose top
    /// left corner is `origin`.
    pub fn entry_at(&self, origin: [f64; 2], i: usize, font: f64) -> [f64; 2] {
        let line = text::ascent(font) + text::descent(font);
        let cols = self.columns.max(1);
        let (row, col) = ((i / cols) as f64, (i % cols) as f64);
        [
            origin[0] + self.pad + col * (self.cell + 2.0 * self.pad),
            origin[1] + self.pad + line / 2.0 + row * (line + self.row_gap),
        ]
    }
}

/// The widest legend name, as a share of the image's width: longer names are cut.
pub(super) const LEGEND_NAME_SHARE: f64 = 0.4;

/// Length of a legend line sample, ems.
pub(crate) const LEGEND_SAMPLE: f64 = 2.5;

/// A title set to fit `avail` pixels: on one line at `size`, else broken in two at the
/// space nearest its middle, smaller if need be, but never below `floor` (the tick labels'
/// size): there it is wrapped on as many lines as it takes instead (only a word wider than
/// the figure at the floor is set smaller still, so that nothing is cut off). Breaks fall only at
/// spaces outside markup groups (`{...}`, `$...$`).
pub(crate) fn fit_title(
    ts: &TextStyle,
    title: &str,
    size: f64,
    avail: f64,
    floor: f64,
) -> (Vec<String>, f64) {
    let avail = avail.max(1.0);
    if ts.width(title, size) <= avail {
        return (vec![title.to_string()], size);
    }
    let lines = break_in_two(title);
    let widest = lines.iter().map(|l| ts.width(l, size)).fold(0.0, f64::max);
    if widest <= avail {
        return (lines, size);
    }
    let smaller = size * avail / widest;
    if smaller >= floor || lines.len() < 2 {
        // (One word: smaller, below the floor if need be, never cut off.)
        return (lines, smaller);
    }
    let size = floor.min(size);
    let lines = wrap(ts, title, size, avail);
    // A word wider than the figure even at the floor: smaller after all, never cut off.
    let widest = lines.iter().map(|l| ts.width(l, size)).fold(0.0, f64::max);
    let size = if widest > avail {
        size * avail / widest
    } else {
        size
    };
    (lines, size)
}

/// `text` on lines of at most `avail` pixels at `size`, greedily, broken at the spaces
/// outside markup groups (a word wider than `avail` gets a line of its own).
fn wrap(ts: &TextStyle, text: &str, size: f64, avail: f64) -> Vec<String> {
    let mut lines = Vec::new();
    let mut start = 0;
    let mut last_fit: Option<usize> = None;
    for i in break_points(text).into_iter().chain([text.len()]) {
        if ts.width(text[start..i].trim(), size) <= avail {
            last_fit = Some(i);
            continue;
        }
        match last_fit {
            Some(j) if j > start => {
                lines.push(text[start..j].trim().to_string());
                start = j;
                last_fit = (ts.width(text[start..i].trim(), size) <= avail).then_some(i);
                if last_fit.is_none() {
                    lines.push(text[start..i].trim().to_string());
                    start = i;
                }
            }
            _ => {
                lines.push(text[start..i].trim().to_string());
                start = i;
                last_fit = None;
            }
        }
    }
    if start < text.len() && !text[start..].trim().is_empty() {
        lines.push(text[start..].trim().to_string());
    }
    lines
}

/// The byte offsets of the spaces where `text` may break: outside `{...}` and `$...$`.
fn break_points(text: &str) -> Vec<usize> {
    let mut depth = 0i32;
    let mut escaped = false;
    let mut math = false;
    let mut spaces = Vec::new();
    for (i, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '{' => depth += 1,
            '}' => depth -= 1,
            '$' => math = !math,
            ' ' if depth == 0 && !math => spaces.push(i),
            _ => {}
        }
    }
    spaces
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

/// `text` broken at the space nearest its middle outside markup groups (`{...}`, `$...$`),
/// or as it is when it has none.
pub(super) fn break_in_two(title: &str) -> Vec<String> {
    match break_points(title)
        .iter()
        .min_by_key(|&&i| (2 * i).abs_diff(title.len()))
    {
        Some(&i) => vec![title[..i].trim().to_string(), title[i..].trim().to_string()],
        None => vec![title.to_string()],
    }
}
