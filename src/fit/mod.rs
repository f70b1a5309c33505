//! Fitting point files: the stage between the reader (`input`) and the splines (`spline`).
//! A file's curves come with source lines, series, labels and time columns; each is fitted
//! into a [`CubicSpline`](crate::CubicSpline) whose knots keep their lines, so that every
//! error and warning names the file and line it is about.
//!
//! - [`fit_point_file`]: the one entry point for a file already read (in data space, or
//!   through log10 of the data on log axes: [`FileFit`]);
//! - [`fit_curve`] and [`refit_curve`]: one curve;
//! - [`Spline::fit`](crate::Spline::fit): points in memory, fitted the same way.
//!
//! The spline module knows nothing of files: it takes points and knots.

mod curve;
mod function;
mod points;
mod smoothed;

pub use curve::*;
pub use points::check_points;
pub(crate) use points::curve_of;
pub use smoothed::SmoothingReport;

use crate::error::{Error, Result};
use crate::input::PointFile;
use crate::spline::FitOptions;

/// How a point file is fitted: the spline's options, and the coordinates (x, y, z) whose
/// splines go through log10 of the data (for log axes: `--fit-space axis`, the default).
///
/// A [`FitOptions`] converts into a fit in data space, so `fit_point_file(&file, options)`
/// is the common call.
///
/// ```
/// use splinefig::{FitOptions, fit::FileFit};
/// let data: FileFit = FitOptions::default().into();
/// assert_eq!(data.log_coords, [false; 3]);
/// let log_y = FileFit::log(FitOptions::default(), [false, true, false]);
/// assert_eq!(log_y.log_flags[1], "--yscale log"); // named in an error about a value <= 0
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FileFit {
    /// Knots and end conditions.
    pub spline: FitOptions,
    /// The coordinates fitted through log10 of the data; all `false` for data space.
    pub log_coords: [bool; 3],
    /// The option that made each coordinate logarithmic, named when a value is not positive
    /// (`--xscale log`, `--yscale log`, or "a log axis").
    pub log_flags: [&'static str; 3],
}

impl FileFit {
    /// The flags named by default: x on `--xscale log`, y on `--yscale log`.
    pub const FLAGS: [&'static str; 3] = ["--xscale log", "--yscale log", "a log axis"];

    /// A fit through log10 of the data on the coordinates `log_coords`.
    pub fn log(spline: FitOptions, log_coords: [bool; 3]) -> FileFit {
        FileFit {
            spline,
            log_coords,
            log_flags: FileFit::FLAGS,
        }
    }
}

impl Default for FileFit {
    fn default() -> FileFit {
        FitOptions::default().into()
    }
}

impl From<FitOptions> for FileFit {
    fn from(spline: FitOptions) -> FileFit {
        FileFit::log(spline, [false; 3])
    }
}

/// Fits every curve of an already read point file: in data space for [`FitOptions`], or
/// through log10 of the data on the [`FileFit::log_coords`] (so that a curve drawn on a log
/// axis never dips across decades between its points nor reaches zero). Reader and fit
/// warnings come back together, in line order.
///
/// # Errors
/// [`Error::Numeric`] for a curve that cannot be fitted (too few points for the end
/// condition, knots that do not increase...) and for a value that is not positive on a
/// coordinate fitted in log space, naming the file, the line and the flag.
///
/// ```
/// use splinefig::{FitOptions, parse_points, fit::{FileFit, fit_point_file}};
/// let file = parse_points(b"0 1\n1 100\n2 10000\n\n5 5\n6 6\n", "two.dat", &Default::default())?;
/// let fitted = fit_point_file(&file, FitOptions::default())?;
/// assert_eq!(fitted.curves.len(), 2); // one spline per block
/// let logged = fit_point_file(&file, FileFit::log(FitOptions::default(), [false, true, false]))?;
/// assert_eq!(logged.curves[0].spline.point(1)[1], 2.0); // log10 of 100
/// assert_eq!(logged.to_data(logged.curves[0].spline.point(1))[1], 100.0);
/// // Data that a log axis cannot show is refused, with its line.
/// let bad = parse_points(b"1 1\n2 -1\n3 1\n", "b.dat", &Default::default())?;
/// let e = fit_point_file(&bad, FileFit::log(FitOptions::default(), [false, true, false])).unwrap_err();
/// assert!(e.to_string().starts_with("b.dat:2: --yscale log needs positive y values"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn fit_point_file(file: &PointFile, fit: impl Into<FileFit>) -> Result<FittedFile> {
    let fit = fit.into();
    if fit.log_coords == [false; 3] {
        return fit_in_data_space(file, fit.spline);
    }
    let logged = logged_points(file, fit)?;
    let mut fitted = fit_in_data_space(&logged, fit.spline)?;
    fitted.log_coords = fit.log_coords;
    Ok(fitted)
}

fn fit_in_data_space(file: &PointFile, options: FitOptions) -> Result<FittedFile> {
    let mut warnings = file.warnings.clone();
    let mut curves = Vec::with_capacity(file.curves.len());
    for curve in &file.curves {
        let fitted = if options.smoothing == crate::Smoothing::Interpolate {
            fit_curve(curve, &file.source_name, options)?
        } else {
            curve::smoothed_curve(curve, &file.source_name, options, file.weights.as_deref())?
        };
        warnings.extend(fitted.warnings.iter().cloned());
        curves.push(fitted);
    }
    warnings.sort_by_key(|w| w.line);
    Ok(FittedFile {
        source_name: file.source_name.clone(),
        title: file.title.clone(),
        name_line: file.name_line.clone(),
        time_axes: file.time_axes,
        x_text: file.x_text.clone(),
        series: file.series.clone(),
        curves,
        warnings,
        log_coords: [false; 3],
    })
}

/// A copy of `file` with log10 of the coordinates `fit.log_coords`, refusing a value that is
/// not positive (file, line, flag, coordinate and value).
fn logged_points(file: &PointFile, fit: FileFit) -> Result<PointFile> {
    const NAMES: [&str; 3] = ["x", "y", "z"];
    let mut logged = file.clone();
    for curve in &mut logged.curves {
        for (p, &line) in curve.points.iter_mut().zip(&curve.lines) {
            for k in (0..3).filter(|&k| fit.log_coords[k]) {
                if !(p[k] > 0.0 && p[k].is_finite()) {
                    return Err(Error::Numeric {
                        source_name: file.source_name.clone(),
                        line,
                        message: format!(
                            "{} needs positive {n} values, but {n} = {}: the spline goes through log10 {n} (--fit-space data fits it in data space)",
                            fit.log_flags[k],
                            crate::util::numfmt::fmt_sig6(p[k]),
                            n = NAMES[k],
                        ),
                    });
                }
                p[k] = p[k].log10();
            }
        }
    }
    Ok(logged)
}

/// A point file with every curve fitted.
///
/// ```
/// use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// let file = parse_points(b"x y\n0 0\n1 1\n2 0\n", "a.dat", &Default::default())?;
/// let fitted = fit_point_file(&file, FitOptions::default())?;
/// assert_eq!((fitted.source_name.as_str(), fitted.curves.len()), ("a.dat", 1));
/// assert_eq!(fitted.to_data([1.0, 2.0, 0.0]), [1.0, 2.0, 0.0]); // fitted in data space
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct FittedFile {
    /// File name or `<stdin>`.
    pub source_name: String,
    /// The file's name line, if any (a default title).
    pub title: Option<String>,
    /// The first line when it was not data (a name line or a header), and what it was.
    pub name_line: Option<crate::input::NameLine>,
    /// Which coordinates were read from dates or times (seconds since 1970 UTC).
    pub time_axes: [bool; 3],
    /// The original text of each x value read from a date or time, by source line.
    pub x_text: Vec<(usize, String)>,
    /// The series of the file (each curve names its own by index).
    pub series: Vec<crate::input::Series>,
    /// One fitted spline per curve (piece of a series) of the file, lone points included.
    pub curves: Vec<FittedCurve>,
    /// Everything worth telling the user, in file order (reader and fit warnings).
    pub warnings: Vec<crate::input::Warning>,
    /// The coordinates (x, y, z) whose splines were fitted through log10 of the data (for a
    /// log axis, `--fit-space axis`): on these the splines' values and coefficients are
    /// log10 of data units. All `false` for a fit in data space.
    pub log_coords: [bool; 3],
}

impl FittedFile {
    /// Point `p` of a spline of this file in data units: 10^v on the coordinates fitted in
    /// log space ([`FittedFile::log_coords`]), rounded to 15 significant digits so that a
    /// data value comes back as it was read (100, not 99.99999999999997).
    pub fn to_data(&self, p: [f64; 3]) -> [f64; 3] {
        let mut q = p;
        for k in (0..3).filter(|&k| self.log_coords[k]) {
            let v = 10f64.powf(p[k]);
            q[k] = format!("{v:.14e}").parse().unwrap_or(v);
        }
        q
    }
}

#[cfg(test)]
mod tests;
