//! Default line and marker weights that fit the figure's size.
//!
//! A 2.25 pt curve with 9 pt markers suits the default figure (1600 x 1200 px at 96 dpi,
//! 42.3 x 31.8 cm) but looks heavy in an 8.5 x 6 cm journal column, where matplotlib draws
//! 1.5 pt lines and 6 pt markers and journals ask for 0.5 to 1.5 pt. So `--stroke-width
//! auto` and `--marker-size auto` (the defaults) scale those weights by
//!
//! ```text
//! k = clamp(sqrt(d / d0), 0.6, 1)
//! ```
//!
//! where `d` is the figure's diagonal in centimetres and `d0` the default figure's (52.9
//! cm): 1 at the default size and larger (weights never grow), 0.87 at 30 x 30 cm, and
//! 0.6 from a diagonal of 19 cm down (16 x 10 cm, 8.5 x 6 cm: 1.35 pt lines, 5.4 pt
//! markers). A width given in pixels or units is taken as it is.
//!
//! The default `--margin` (8 pt) is likewise at most a twelfth of the figure's shorter side
//! (4.7 pt on a 2 cm strip); a margin given is kept.

use crate::style::{Length, Style};

use super::Setting;

/// The curve width on a figure of the default size.
pub(super) const DEFAULT_STROKE: Length = Length::pt(2.25);
/// The marker width on a figure of the default size.
pub(super) const DEFAULT_MARKER: Length = Length::pt(9.0);
/// The smallest share of the default weights a small figure gets.
const SMALLEST_SCALE: f64 = 0.6;

/// The factor `k` above for `style`'s size (pixels at its dpi).
///
/// ```
/// use splinefig::options::weight_scale;
/// use splinefig::Style;
/// assert_eq!(weight_scale(&Style::default()), 1.0);
/// ```
pub fn weight_scale(style: &Style) -> f64 {
    let diag = |w: f64, h: f64, dpi: f64| w.hypot(h) / dpi * 2.54;
    let d = diag(
        f64::from(style.view.width),
        f64::from(style.view.height),
        style.dpi,
    );
    let d0 = diag(1600.0, 1200.0, 96.0);
    if !(d.is_finite() && d > 0.0) {
        return 1.0;
    }
    (d / d0).sqrt().clamp(SMALLEST_SCALE, 1.0)
}

/// Scales the stroke and marker widths that are `auto` in the end to the figure's size:
/// the last of the flags, then of the file, says `auto`, or none is given and
/// `unset_is_auto` (a style built from the defaults; not one a caller gave whole).
pub(crate) fn settle(style: &mut Style, file: &[Setting], flags: &[Setting], unset_is_auto: bool) {
    let auto = |name: &str| {
        flags
            .iter()
            .rev()
            .chain(file.iter().rev())
            .find(|s| s.name == name)
            .map_or(unset_is_auto, |s| {
                s.value.trim().eq_ignore_ascii_case("auto")
            })
    };
    let given = |name: &str| flags.iter().chain(file).any(|s| s.name == name);
    if unset_is_auto && !given("margin") {
        // The default border is at most a twelfth of the shorter side, so a 16 x 2 cm
        // strip or a 2 x 1 cm inset keeps room for its plot.
        let side = f64::from(style.view.width.min(style.view.height));
        style.view.margin = style.view.margin.min(side / 12.0);
    }
    let k = weight_scale(style);
    if auto("stroke-width") {
        style.stroke_width = DEFAULT_STROKE.to_px(style.dpi) * k;
    }
    if auto("marker-size") {
        style.marker_size = DEFAULT_MARKER.to_px(style.dpi) * k;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sized(w: u32, h: u32, dpi: f64) -> Style {
        let mut s = Style {
            dpi,
            ..Style::default()
        };
        s.view.width = w;
        s.view.height = h;
        s
    }

    #[test]
    fn weights_shrink_with_the_figure_and_never_grow() {
        let cm = |c: f64, dpi: f64| (c / 2.54 * dpi).round() as u32;
        // A single column at 600 dpi: the smallest share.
        let column = sized(cm(8.5, 600.0), cm(6.0, 600.0), 600.0);
        assert_eq!(weight_scale(&column), SMALLEST_SCALE);
        // 30 x 30 cm: between.
        let k = weight_scale(&sized(cm(30.0, 96.0), cm(30.0, 96.0), 96.0));
        assert!(k > 0.8 && k < 0.95, "{k}");
        // A poster: as the default.
        assert_eq!(weight_scale(&sized(4000, 3000, 96.0)), 1.0);
        // Flags: a given width stays; `auto` in the flags beats a file's width.
        let set = |name: &'static str, value: &str| Setting {
            name,
            value: value.into(),
            origin: name.into(),
        };
        let mut s = column.clone();
        settle(&mut s, &[], &[set("stroke-width", "1pt")], true);
        assert_eq!(s.stroke_width, Style::default().stroke_width);
        assert!((s.marker_size - 9.0 * 600.0 / 72.0 * SMALLEST_SCALE).abs() < 1e-9);
        let mut s = column;
        settle(
            &mut s,
            &[set("stroke-width", "1pt")],
            &[set("stroke-width", "auto")],
            true,
        );
        assert!((s.stroke_width - 2.25 * 600.0 / 72.0 * SMALLEST_SCALE).abs() < 1e-9);
    }
}
