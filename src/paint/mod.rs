//! The paint values the backends draw with: colours (with their parser and the
//! palettes), marker shapes, dash patterns and the SVG text mode. A small ground-floor
//! module: the options (`style`) choose these values, the display list carries them, and
//! `render` reads them from here, never from the option table.

mod color;

pub use color::*;

/// The shape drawn at each control point.
///
/// ```
/// use splinefig::{Figure, style::MarkerShape};
/// let f = Figure::new().set("marker", "diamond")?;
/// assert_eq!(f.resolved_style()?.marker, MarkerShape::Diamond);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MarkerShape {
    /// A filled disc.
    Circle,
    /// A filled axis-aligned square.
    Square,
    /// A filled square on its corner.
    Diamond,
    /// A filled triangle, point up.
    Triangle,
    /// Two diagonal strokes.
    Cross,
    /// A horizontal and a vertical stroke.
    Plus,
    /// Nothing (lone points still get a dot).
    None,
    /// Decided by density: the style's shape where consecutive points are on average at
    /// least [`crate::style::AUTO_MARKER_SPACING`] marker widths apart on the page, else none. A figure
    /// resolves it before drawing; a backend never sees it.
    Auto,
}

/// The line pattern of a curve.
///
/// ```
/// use splinefig::style::Dash;
/// assert_eq!(Dash::Solid.pattern(), None);
/// assert_eq!(Dash::Dashed.pattern(), Some(&[3.0, 2.6][..])); // multiples of the line width
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Dash {
    /// A continuous line.
    #[default]
    Solid,
    /// Dashes 3.7 line widths long with gaps of 1.6 (matplotlib's proportions).
    Dashed,
    /// Round dots one line width across, 2 line widths apart.
    Dotted,
    /// Dash, dot, dash, dot.
    DashDot,
}

impl Dash {
    /// The on/off pattern in multiples of the line width (on lengths are measured without
    /// the round caps, which add half a width at each end), `None` for solid.
    pub fn pattern(self) -> Option<&'static [f64]> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some(&[3.0, 2.6]),
            Dash::Dotted => Some(&[0.0, 2.2]),
            Dash::DashDot => Some(&[3.0, 2.2, 0.0, 2.2]),
        }
    }
}

/// How SVG output writes text.
///
/// ```
/// use splinefig::{Figure, style::SvgText};
/// let text = Figure::new().set("svg-text", "text")?;
/// assert_eq!(text.resolved_style()?.svg_text, SvgText::Text);
/// let svg = String::from_utf8(text.title("Run 7").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?).unwrap();
/// assert!(svg.contains("Run 7")); // selectable text, not glyph outlines
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SvgText {
    /// Glyph outlines: the figure looks the same everywhere, with or without the font.
    #[default]
    Paths,
    /// `<text>` elements, for editing the words (Inkscape, Illustrator); the viewer needs
    /// the font.
    Text,
}

#[cfg(test)]
mod tests;
