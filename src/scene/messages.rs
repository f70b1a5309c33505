//! What a figure says about itself: warnings (something cannot be shown as asked) and
//! notes (a choice made), from the parts of the scene that decide them.

use super::{FigureAxes, FigureCurve, LEGEND_NAME_SHARE, LegendEntry, TextStyle, layout};
use crate::Style;
use crate::fit::FittedFile;
use crate::view::Viewport;

/// What a figure tells about itself: the parts `messages` reads.
pub(super) struct Told<'a> {
    pub(super) style: &'a Style,
    pub(super) ts: &'a TextStyle,
    pub(super) vp: &'a Viewport,
    pub(super) axes: Option<&'a FigureAxes>,
    pub(super) lone_unnamed: bool,
    pub(super) legend_drawn: bool,
    pub(super) series_count: usize,
    pub(super) entries: &'a [LegendEntry],
    pub(super) curves: &'a [FigureCurve],
    /// Why the axes are not one quantity, when they are not (`--aspect auto` fills).
    pub(super) unlike: Option<String>,
    /// Every curve of a 2D file, fitted in a parameter t, has x increasing strictly: the
    /// curve y(x) (`--param x`) may be the one meant.
    pub(super) y_of_x: bool,
}

/// True when a 2D file was fitted in a parameter other than x although every curve of 3
/// points or more has x increasing strictly (and there is one).
pub(super) fn y_of_x_fits(file: &FittedFile) -> bool {
    let curves: Vec<_> = file
        .curves
        .iter()
        .filter(|c| c.spline.knots().len() >= 3)
        .collect();
    !curves.is_empty()
        && curves.iter().all(|c| {
            let s = &c.spline;
            s.dim() == 2
                && s.options().parameterization != crate::spline::Parameterization::X
                && (1..s.knots().len()).all(|i| s.point(i)[0] > s.point(i - 1)[0])
        })
}

/// What a figure says about itself, in three kinds.
pub(super) struct Said {
    /// Something cannot be shown as asked.
    pub(super) warnings: Vec<String>,
    /// A choice made that the user might not expect.
    pub(super) notes: Vec<String>,
    /// A default taken in the ordinary way (the aspect `auto` chose, a hint that
    /// `--param x` exists): said only when asked (`-v`).
    pub(super) routine: Vec<String>,
}

/// The figure's warnings (something cannot be shown as asked), notes (a choice made) and
/// routine notes (a default taken in the ordinary way).
pub(super) fn messages(t: &Told<'_>) -> Said {
    let style = t.style;
    let font = style.pt(style.font_size);
    let mut warnings = Vec::new();
    let mut routine = Vec::new();
    let mut notes = Vec::new();
    if let Some(a) = t.axes {
        for (k, (label, name)) in [(&a.xlabel, "x"), (&a.ylabel, "y")].into_iter().enumerate() {
            if let (Some(l), true) = (label, a.label_too_long[k]) {
                warnings.push(format!(
                    "the {name} axis label \"{l}\" is longer than its axis even at 80 % of the font size on two lines: it overflows"
                ));
            }
        }
        for (ticks, name) in [(&a.x_ticks, "x"), (&a.y_ticks, "y")] {
            let n = ticks.iter().filter(|t| !t.1.is_empty()).count();
            if a.frame.is_some() && n < 2 {
                warnings.push(format!(
                    "the {name} axis has room for {n} labelled tick{} even with the text at {} pt: \
                     make the figure larger (--size) or leave out a title or axis label",
                    if n == 1 { "" } else { "s" },
                    layout::MIN_TICK_PT
                ));
            }
        }
    }
    if t.y_of_x && t.axes.is_some_and(|a| a.frame.is_some()) {
        routine.push(
            "x increases along every curve: --param x draws y as a function of x (the curve \
             scipy's CubicSpline(x, y) gives); the default --param uniform fits x and y in t = 0, 1, 2, ..."
                .to_string(),
        );
    }
    if style.view.aspect == crate::view::Aspect::Auto
        && !t.vp.equal_scales
        && t.vp.log == [false, false]
    {
        routine.push(match &t.unlike {
            Some(why) => format!(
                "--aspect auto: {why}, so each axis fills the plot (--aspect equal keeps one scale)"
            ),
            None => "--aspect auto: equal scales would leave more than half of the plot empty, so each axis fills it (--aspect equal keeps one scale)"
                .to_string(),
        });
    }
    if style.legend && t.lone_unnamed && !t.legend_drawn {
        notes.push(
            "--legend: one series and no name for it, so no legend is drawn (name it with --name or a `# name:` line)"
                .to_string(),
        );
    }
    if style.names.len() > t.series_count {
        warnings.push(format!(
            "--names gives {} names for {} series: {} not used",
            style.names.len(),
            t.series_count,
            style.names[t.series_count..]
                .iter()
                .map(|n| format!("\"{n}\""))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    if t.legend_drawn {
        let cut = LEGEND_NAME_SHARE * f64::from(style.view.width);
        for (s, e) in t
            .entries
            .iter()
            .filter(|e| e.overlay.is_none())
            .enumerate()
            .take(t.series_count)
        {
            if t.ts.width(&e.name, font) > cut + 1.0 {
                warnings.push(format!(
                    "legend: the name of series {} (\"{}\") is cut to fit 40 % of the figure's width",
                    s + 1,
                    e.name
                ));
            }
        }
    }
    for (i, c) in t.curves.iter().enumerate() {
        if c.overlay_stride > 1 {
            warnings.push(format!(
                "curve {}: more knots than pixels along it: the overlays are drawn at every {}th knot",
                i + 1,
                c.overlay_stride
            ));
        }
    }
    Said {
        warnings,
        notes,
        routine,
    }
}
