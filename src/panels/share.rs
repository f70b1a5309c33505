//! Shared axes: which panels keep their tick labels, and the window of each group.

use super::{Panel, PanelGrid, Share};
use crate::style::Style;
use crate::view::{Aspect, Scale};

/// Whether each panel keeps its x and its y tick labels: a shared x axis (all, or by
/// column) keeps them on the lowest panel of each column, a shared y axis (all, or by row)
/// on the leftmost panel of each row.
pub(super) fn tick_labels(at: &[(usize, usize)], grid: &PanelGrid) -> Vec<[bool; 2]> {
    let lowest = |c: usize| at.iter().filter(|p| p.1 == c).map(|p| p.0).max();
    let leftmost = |r: usize| at.iter().filter(|p| p.0 == r).map(|p| p.1).min();
    at.iter()
        .map(|&(r, c)| {
            let x = !matches!(grid.share_x, Share::All | Share::Column) || lowest(c) == Some(r);
            let y = !matches!(grid.share_y, Share::All | Share::Row) || leftmost(r) == Some(c);
            [x, y]
        })
        .collect()
}

/// The group of the panel at `(r, c)` along an axis shared so.
fn group(share: Share, (r, c): (usize, usize)) -> Option<usize> {
    match share {
        Share::None => None,
        Share::All => Some(0),
        Share::Row => Some(r),
        Share::Column => Some(c),
    }
}

/// Sets the window of every shared axis: the union of its group's data (exact bounding
/// boxes of the splines, overshoot included) with the data margin, in decades on a log
/// axis. Flat 2D panels only; returns the notes of what was changed for it.
pub(super) fn windows(
    panels: &[Panel],
    at: &[(usize, usize)],
    grid: &PanelGrid,
    styles: &mut [Style],
) -> Vec<String> {
    let mut notes = Vec::new();
    for (k, share) in [(0, grid.share_x), (1, grid.share_y)] {
        if share == Share::None {
            continue;
        }
        // Each group's union, in axis space (log10 on a log axis).
        let mut union: Vec<Option<[f64; 2]>> = vec![None; grid.rows.max(grid.cols)];
        let ranges: Vec<Option<[f64; 2]>> = panels
            .iter()
            .zip(styles.iter())
            .map(|(p, s)| extent(p, s, k))
            .collect();
        for (i, r) in ranges.iter().enumerate() {
            if let (Some(g), Some(r)) = (group(share, at[i]), r) {
                let u = &mut union[g];
                *u = Some(u.map_or(*r, |u| [u[0].min(r[0]), u[1].max(r[1])]));
            }
        }
        let mut filled = 0;
        for (i, s) in styles.iter_mut().enumerate() {
            let (Some(g), Some(_)) = (group(share, at[i]), ranges[i]) else {
                continue;
            };
            let Some([lo, hi]) = union[g] else { continue };
            let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
            let pad = s.view.data_margin * span;
            let (lo, hi) = (lo - pad, hi + pad);
            let window = if scale_of(s, k) == Scale::Log {
                [10f64.powf(lo), 10f64.powf(hi)]
            } else {
                [lo, hi]
            };
            if k == 0 {
                s.view.xlim = Some(window);
            } else {
                s.view.ylim = Some(window);
            }
            if fill_for_sharing(s) {
                filled += 1;
            }
        }
        if filled > 0 {
            notes.push(format!(
                "--share-{}: {filled} panel{} fill{} the plot (--aspect fill), since one scale for both axes would give each its own window",
                ["x", "y"][k],
                if filled == 1 { "" } else { "s" },
                if filled == 1 { "s" } else { "" }
            ));
        }
    }
    notes
}

/// A flat 2D panel's data along axis `k`, in axis space; `None` for a 3D panel, a panel
/// with a window of its own on that axis, or no finite data.
fn extent(panel: &Panel, style: &Style, k: usize) -> Option<[f64; 2]> {
    let file = panel.figure.file();
    let own = if k == 0 {
        style.view.xlim
    } else {
        style.view.ylim
    };
    if own.is_some() || file.curves.iter().any(|c| c.spline.dim() == 3) {
        return None;
    }
    let log = scale_of(style, k) == Scale::Log;
    let mut range: Option<[f64; 2]> = None;
    for c in &file.curves {
        let [lo, hi] = c.spline.bbox()[k];
        // The spline's values are log10 of the data where it was fitted in log space.
        let (lo, hi) = match (log, file.log_coords[k]) {
            (true, true) | (false, false) => (lo, hi),
            (true, false) if lo > 0.0 => (lo.log10(), hi.log10()),
            (true, false) => continue,
            (false, true) => (10f64.powf(lo), 10f64.powf(hi)),
        };
        if lo.is_finite() && hi.is_finite() {
            range = Some(range.map_or([lo, hi], |r| [r[0].min(lo), r[1].max(hi)]));
        }
    }
    range
}

/// The shared-axis scale of a style's axis `k` (0 x, 1 y).
fn scale_of(style: &Style, k: usize) -> Scale {
    if k == 0 {
        style.view.xscale
    } else {
        style.view.yscale
    }
}

/// A shared flat panel fills its plot: [`Aspect::Equal`] would widen each panel's window
/// to its own scale again.
fn fill_for_sharing(style: &mut Style) -> bool {
    if style.view.aspect == Aspect::Fill {
        return false;
    }
    style.view.aspect = Aspect::Fill;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outer_panels_keep_the_shared_labels() {
        let mut g = PanelGrid::new(2, 2);
        g.share_x = Share::Column;
        g.share_y = Share::All;
        let at = [(0, 0), (0, 1), (1, 0), (1, 1)];
        assert_eq!(
            tick_labels(&at, &g),
            [[false, true], [false, false], [true, true], [true, false]]
        );
        // An empty cell below: the panel above it is the lowest of its column.
        assert_eq!(tick_labels(&at[..3], &g)[1], [true, false]);
    }
}
