//! What the panels of one figure share in their text: one tick-label size, titles that end
//! on one line across a row, and one line for a row's letters.

use crate::error::Result;
use crate::scene::{Scene, build_figure};
use crate::style::Style;
use crate::text;

use super::Panel;

/// One tick-label size for every framed panel: where a short axis made a panel's labels
/// smaller, the others are laid out again (in their fixed frames) with that size as their
/// cap, so that the panels read as one figure. A few rounds at most: a panel that must go
/// smaller still in its frame lowers the cap again.
pub(super) fn one_tick_size(
    panels: &[Panel],
    styles: &mut [Style],
    scenes: &mut [Scene],
) -> Result<()> {
    for _ in 0..3 {
        let sizes: Vec<Option<f64>> = scenes
            .iter()
            .map(|s| s.axes.as_ref().map(|a| a.font_px))
            .collect();
        let Some(least) = sizes.iter().flatten().copied().reduce(f64::min) else {
            return Ok(());
        };
        let mut again = false;
        for (i, size) in sizes.iter().enumerate() {
            if size.is_some_and(|f| f > least + 1e-9) {
                styles[i].view.tick_font_max = Some(least);
                scenes[i] = build_figure(panels[i].figure.file(), &styles[i], None)?;
                again = true;
            }
        }
        if !again {
            break;
        }
    }
    Ok(())
}

/// The bottom of each row's letters, pixels from the top of its cells: the highest first
/// title line of the row (a title too wide to keep clear of its letter leaves that line to
/// it; titles end on one line across a row), or just above the frames where no panel of
/// the row has a title; one line for the row's letters.
pub(super) fn letter_lines(
    scenes: &[Scene],
    at: &[(usize, usize)],
    rows: usize,
    font: f64,
) -> Vec<f64> {
    (0..rows)
        .map(|r| {
            let row = scenes.iter().zip(at).filter(|(_, p)| p.0 == r);
            let titled = row
                .clone()
                .filter_map(|(s, _)| {
                    let a = s.axes.as_ref().filter(|a| a.title.is_some())?;
                    crate::display::title_bottoms(a, s).first().copied()
                })
                .reduce(f64::min);
            titled.unwrap_or_else(|| {
                row.map(|(s, _)| s.plot[1] - 0.4 * font)
                    .fold(f64::INFINITY, f64::min)
            })
        })
        .collect()
}

/// The panel titles of one row on one line: each title sits above its frame, past what the
/// top y tick label and the axis factor reach; the row takes the highest of them.
pub(super) fn align_titles(scenes: &mut [Scene], at: &[(usize, usize)], rows: usize) {
    let reach = |s: &Scene| {
        s.axes.as_ref().map_or(0.0, |a| {
            let line = text::ascent(a.font_px) + text::descent(a.font_px);
            a.top_need + if a.y_exponent.is_some() { line } else { 0.0 }
        })
    };
    for r in 0..rows {
        let most = scenes
            .iter()
            .zip(at)
            .filter(|(_, p)| p.0 == r)
            .map(|(s, _)| reach(s))
            .fold(0.0, f64::max);
        for (s, _) in scenes.iter_mut().zip(at).filter(|(_, p)| p.0 == r) {
            let own = reach(s);
            if let Some(a) = s.axes.as_mut() {
                a.top_need += most - own;
            }
        }
    }
}
