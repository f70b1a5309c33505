//! How each series looks: colour, dash, markers, and its name.

use crate::fit::FittedFile;
use crate::style::{
    AUTO_MARKER_SPACING, Dash, MarkerShape, SERIES_DASHES, SERIES_MARKERS, SeriesStyle,
};
use crate::{Color, Style};

/// How one curve is drawn: the look of its series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Look {
    pub color: Color,
    pub dash: Dash,
    pub marker: MarkerShape,
    pub first_marker: MarkerShape,
}

/// The look of series `s` of `count`: colour from `--stroke-color` or the palette; dash and marker
/// from the style, or cycled with `--series-style auto`; `--marker auto` already decided
/// (`sparse`: the points are far enough apart for markers).
pub(super) fn look(style: &Style, s: usize, count: usize, sparse: bool) -> Look {
    let color = series_color(style, s, count);
    let auto = style.series_style == SeriesStyle::Auto;
    let dash = if auto {
        SERIES_DASHES[s % SERIES_DASHES.len()]
    } else {
        style.dash
    };
    let marker = match style.marker {
        MarkerShape::Auto if !sparse => MarkerShape::None,
        MarkerShape::Auto if auto => SERIES_MARKERS[s % SERIES_MARKERS.len()],
        MarkerShape::Auto => MarkerShape::Circle,
        m => m,
    };
    Look {
        color,
        dash,
        marker,
        first_marker: style.mark_start.unwrap_or(marker),
    }
}

/// The colour of series `s` of `count`: the style's (cycling), or the palette's
/// ([`crate::style::Palette::color`]: the grey ramp is spread over the `count` series).
pub(crate) fn series_color(style: &Style, s: usize, count: usize) -> Color {
    if style.stroke_colors.is_empty() {
        style.palette.color(s, count)
    } else {
        style.stroke_colors[s % style.stroke_colors.len()]
    }
}

/// `--marker auto`: true when consecutive control points are on average at least
/// [`AUTO_MARKER_SPACING`] marker widths apart on the page (or there are no pairs).
pub(super) fn sparse_enough(markers: &[Vec<[f64; 2]>], marker_size: f64) -> bool {
    let (mut sum, mut n) = (0.0, 0usize);
    for pts in markers {
        for w in pts.windows(2) {
            sum += (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            n += 1;
        }
    }
    n == 0 || sum / n as f64 >= AUTO_MARKER_SPACING * marker_size
}
/// The legend name of series `s`: from `--name`/`--names`, else from the file, else
/// "curve N".
pub(super) fn series_name(file: &FittedFile, style: &Style, s: usize) -> String {
    given_name(file, style, s).unwrap_or_else(|| format!("curve {}", s + 1))
}

/// The name series `s` was given, on the command line or in the file; a smoothed series
/// says so, with its degrees of freedom ("run 2 (smoothing spline, df = 7.3)", or
/// "smoothing spline, df = 7.3" alone).
pub(super) fn given_name(file: &FittedFile, style: &Style, s: usize) -> Option<String> {
    let name = style.names.get(s).cloned().or_else(|| {
        file.series
            .get(s)
            .and_then(|x| x.name.as_deref())
            .map(clip_text)
    });
    let smoothed = file
        .curves
        .iter()
        .find(|c| c.series == s)
        .and_then(|c| c.smoothing.as_ref());
    match (name, smoothed) {
        (name, None) => name,
        (None, Some(sm)) => Some(format!("smoothing spline, df = {:.1}", sm.df)),
        (Some(n), Some(sm)) => Some(format!("{n} (smoothing spline, df = {:.1})", sm.df)),
    }
}

pub(super) use crate::input::clip_text;
