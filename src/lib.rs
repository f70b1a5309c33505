//! # splinefig
//!
//! Smooth curves through points: read point files, fit parametric cubic splines
//! (x(t), y(t) and for 3D z(t) in one common parameter t), sample or flatten them, and
//! draw them into PNG figures.
//!
//! The method is that of the reference article "How to make a cubic spline curve
//! (parametric version)": knots t = 0..N, natural end conditions, a tridiagonal solve for
//! the second derivatives and per-segment coefficients a, b, c, d; done for the full
//! system (the article's worked example drops one equation) and extended with chord-length
//! and centripetal parameters, clamped, not-a-knot and periodic ends, closed curves and 3D.
//!
//! The crate root holds what most programs name: points ([`Point2`], [`Point3`], anything
//! [`IntoPoint`]), [`Spline`] and its [`FitOptions`], the [`Figure`] builder, [`Image`],
//! [`compare`] with [`DiffOptions`], and the one [`Error`]; `use splinefig::prelude::*`
//! brings them in. The named modules go further: [`input`] (the point-file reader),
//! [`fit`] (a file's curves fitted, with their lines), [`spline`] (the splines and their
//! systems), [`flatten`] (tessellation with a guaranteed error), [`view`] (the data-to-pixel
//! map), [`style`] and [`options`] (the typed options and the option table every front end
//! shares), [`paint`], [`panels`] (multi-panel figures), [`render`] (the backends),
//! [`image`] (pixels, PNG, decoding),
//! [`diff`], [`golden`] (image tests), [`suite`] (folder comparisons), [`batch`].
//!
//! The stages between the options and the backends (`scene`, `display`, `axes`, `text`,
//! `report`, `explain`) and the small utilities (`util`) are public for the command, the
//! Python package and the tests, but hidden from these pages: they are not API and change
//! without notice.
//!
//! ```
//! use splinefig::{CurveStyle, Figure, FitOptions, Point2, Spline};
//!
//! let points = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]];
//! let spline = Spline::fit(&points, FitOptions::default())?;
//! assert_eq!(spline.eval(1.0), Point2::new(1.0, 1.0)); // through the middle point: t = 0, 1, 2
//! let svg = Figure::new().axes(true).curve(&spline, CurveStyle::named("arch")).render_svg()?;
//! assert!(String::from_utf8_lossy(&svg).contains("<svg"));
//! # Ok::<(), splinefig::Error>(())
//! ```

#[doc(hidden)]
pub mod axes;
pub mod batch;
// The doc comments of the CLI are clap's help text (`x,y[,z]` is not a link).
#[doc(hidden)]
#[allow(rustdoc::broken_intra_doc_links)]
#[cfg(feature = "cli")]
pub mod cli;
mod cubic;
pub mod diff;
#[doc(hidden)]
pub mod display;
mod encoding;
mod error;
#[doc(hidden)]
pub mod explain;
mod figure;
pub mod fit;
pub mod flatten;
pub mod golden;
pub mod image;
pub mod input;
pub mod options;
mod outline;
pub mod paint;
pub mod panels;
mod point;
pub mod render;
#[doc(hidden)]
pub mod report;
#[doc(hidden)]
pub mod scene;
pub mod spline;
pub mod style;
pub mod suite;
#[cfg(test)]
mod test_util;
#[doc(hidden)]
pub mod text;
#[doc(hidden)]
pub mod util;
pub mod view;

pub use self::image::Image;
pub use diff::{Comparison, DiffOptions, DiffReport, DiffResult, compare, diff_files};
pub use error::{Error, Result};
pub use figure::{CurveData, CurveSource, CurveStyle, Figure, FittedFigure, Notice};
pub use input::{PointFile, ReadOptions, parse_points, read_points};
pub use point::{Coords, IntoPoint, Point2, Point3};
pub use render::OutputFormat;
pub use spline::{
    CubicSpline, EndCondition, FitOptions, POINTS_SOURCE, Parameterization, Segment, Smoothing,
    Spline,
};
pub use style::{Color, Style};

/// The names most programs use, for `use splinefig::prelude::*`.
///
/// ```
/// use splinefig::prelude::*;
///
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let image = Figure::new().curve(&s, CurveStyle::named("arch")).render_image()?;
/// assert_eq!(compare(&image, &image, &DiffOptions::default()).diff_pixels, 0);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub mod prelude {
    pub use crate::{
        Color, CurveStyle, DiffOptions, EndCondition, Error, Figure, FitOptions, Image, IntoPoint,
        OutputFormat, Parameterization, Point2, Point3, Spline, compare,
    };
}
