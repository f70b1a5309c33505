//! The pipeline from a point file to a figure: read, fit every curve, build the figure,
//! draw it. The glue the CLI and tools call; each step lives in its own module.

use crate::error::{Error, Result};
use crate::input::{PointFile, ReadOptions, read_points};
use crate::raster::Image;
use crate::render;
use crate::scene;
use crate::spline::{FitOptions, FittedFile, fit_curve};
use crate::style::{FitSpace, Scale, Style};
use crate::util::timing::Timings;

/// Draws every curve of a fitted file into an image: [`crate::scene::build_figure`], then [`render`].
///
/// ```
/// use splinefig::{FitOptions, Style, parse_points, pipeline::{fit_point_file, render_file}};
/// let file = parse_points(b"0 0\n1 1\n2 0\n", "a.dat", &Default::default())?;
/// let image = render_file(&fit_point_file(&file, FitOptions::default())?, &Style::default())?;
/// assert_eq!(image.width, Style::default().width);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn render_file(file: &FittedFile, style: &Style) -> Result<Image> {
    render_file_timed(file, style, &mut Timings::default())
}

/// [`render_file`], adding the time of each phase to `timings`.
///
/// ```
/// use splinefig::{FitOptions, Style, parse_points, util::timing::Timings};
/// use splinefig::pipeline::{fit_point_file, render_file, render_file_timed};
/// let file = parse_points(b"0 0\n1 1\n2 0\n", "a.dat", &Default::default())?;
/// let fitted = fit_point_file(&file, FitOptions::default())?;
/// let mut timings = Timings::default();
/// assert_eq!(render_file_timed(&fitted, &Style::default(), &mut timings)?, render_file(&fitted, &Style::default())?);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn render_file_timed(file: &FittedFile, style: &Style, timings: &mut Timings) -> Result<Image> {
    let figure = scene::build_figure_timed(file, style, timings)?;
    render::render_timed(&figure, style, timings)
}

/// Reads a point file (`-` for standard input) and fits every curve in it.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("p.csv");
/// std::fs::write(&path, "x,y\n0,0\n1,1\n2,0\n")?;
/// let file = splinefig::pipeline::fit_file(&path, &Default::default(), Default::default())?;
/// assert_eq!(file.curves[0].spline.segment_count(), 2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn fit_file(
    path: &std::path::Path,
    read: &ReadOptions,
    options: FitOptions,
) -> Result<FittedFile> {
    let file = read_points(path, read)?;
    fit_point_file(&file, options)
}

/// Fits every curve of an already read point file.
///
/// ```
/// use splinefig::{FitOptions, parse_points, pipeline::fit_point_file};
/// let file = parse_points(b"0 0\n1 1\n2 0\n\n5 5\n6 6\n", "two.dat", &Default::default())?;
/// let fitted = fit_point_file(&file, FitOptions::default())?;
/// assert_eq!(fitted.curves.len(), 2); // one spline per block
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn fit_point_file(file: &PointFile, options: FitOptions) -> Result<FittedFile> {
    let mut warnings = file.warnings.clone();
    let mut curves = Vec::with_capacity(file.curves.len());
    for curve in &file.curves {
        let fitted = fit_curve(curve, &file.source_name, options)?;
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

/// The coordinates (x, y, z) that `style` fits in log space: those shown on a log axis of a
/// flat view (`--xscale log` is the view's horizontal coordinate: x for xy and xz, y for
/// yz), unless `--fit-space data`.
///
/// ```
/// use splinefig::{Style, pipeline::log_fit_coords, style::FitSpace, view::Scale};
/// let log_y = Style { yscale: Scale::Log, ..Default::default() };
/// assert_eq!(log_fit_coords(&log_y, 2), [false, true, false]); // fitted through log10 y
/// let linear_fit = Style { fit_space: FitSpace::Data, ..log_y };
/// assert_eq!(log_fit_coords(&linear_fit, 2), [false; 3]);
/// ```
pub fn log_fit_coords(style: &Style, dim: usize) -> [bool; 3] {
    let mut coords = [false; 3];
    if style.fit_space != FitSpace::Axis {
        return coords;
    }
    let (view, _) = crate::view::projection(style.view, dim);
    // Log axes need a flat view; the figure says so.
    let Some((h, v)) = crate::view::flat_axes(view) else {
        return coords;
    };
    coords[h] = style.xscale == Scale::Log;
    coords[v] = style.yscale == Scale::Log;
    coords
}

/// Fits every curve of `file` in the space of `style`'s axes: through log10 of the data on
/// each log axis ([`log_fit_coords`]), so that the curve drawn on that axis never dips
/// across decades between its points nor reaches zero; in data space otherwise.
///
/// # Errors
/// As [`fit_point_file`]; and [`Error::Numeric`] for a point that is not positive on a
/// coordinate fitted in log space (file, line, coordinate and value).
///
/// ```
/// use splinefig::{FitOptions, Style, parse_points, pipeline::fit_point_file_for, view::Scale};
/// let file = parse_points(b"1 1\n2 100\n3 10000\n", "decades.dat", &Default::default())?;
/// let style = Style { yscale: Scale::Log, ..Default::default() };
/// let fitted = fit_point_file_for(&file, FitOptions::default(), &style)?;
/// assert_eq!(fitted.log_coords, [false, true, false]);
/// assert_eq!(fitted.curves[0].spline.point(1)[1], 2.0); // log10 of 100
/// assert_eq!(fitted.to_data(fitted.curves[0].spline.point(1))[1], 100.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn fit_point_file_for(
    file: &PointFile,
    options: FitOptions,
    style: &Style,
) -> Result<FittedFile> {
    let dim = file.curves.first().map_or(2, |c| c.dim);
    let mut flags = ["a log axis"; 3];
    if let Some((h, v)) = crate::view::flat_axes(crate::view::projection(style.view, dim).0) {
        flags[h] = "--xscale log";
        flags[v] = "--yscale log";
    }
    fit_logged(file, options, log_fit_coords(style, dim), flags)
}

/// [`fit_point_file`] with the coordinates `log_coords` fitted through log10 of the data.
///
/// # Errors
/// As [`fit_point_file_for`].
///
/// ```
/// use splinefig::{FitOptions, parse_points, pipeline::fit_point_file_in};
/// let file = parse_points(b"1 10\n2 1000\n3 10\n", "a.dat", &Default::default())?;
/// let fitted = fit_point_file_in(&file, FitOptions::default(), [true, true, false])?;
/// assert_eq!(fitted.curves[0].spline.point(1)[..2], [2f64.log10(), 3.0]);
/// // Data that a log axis cannot show is refused, with its line.
/// let bad = parse_points(b"1 1\n2 -1\n3 1\n", "b.dat", &Default::default())?;
/// assert!(fit_point_file_in(&bad, FitOptions::default(), [false, true, false]).unwrap_err().to_string().contains("b.dat:2"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn fit_point_file_in(
    file: &PointFile,
    options: FitOptions,
    log_coords: [bool; 3],
) -> Result<FittedFile> {
    fit_logged(
        file,
        options,
        log_coords,
        ["--xscale log", "--yscale log", "a log axis"],
    )
}

/// [`fit_point_file_in`], naming the flag that made each coordinate logarithmic.
fn fit_logged(
    file: &PointFile,
    options: FitOptions,
    log_coords: [bool; 3],
    flags: [&str; 3],
) -> Result<FittedFile> {
    if log_coords == [false; 3] {
        return fit_point_file(file, options);
    }
    const NAMES: [&str; 3] = ["x", "y", "z"];
    let mut logged = file.clone();
    for curve in &mut logged.curves {
        for (p, &line) in curve.points.iter_mut().zip(&curve.lines) {
            for k in (0..3).filter(|&k| log_coords[k]) {
                if !(p[k] > 0.0 && p[k].is_finite()) {
                    return Err(Error::Numeric {
                        source_name: file.source_name.clone(),
                        line,
                        message: format!(
                            "{} needs positive {n} values, but {n} = {}: the spline goes through log10 {n} (--fit-space data fits it in data space)",
                            flags[k],
                            crate::util::numfmt::fmt_sig6(p[k]),
                            n = NAMES[k],
                        ),
                    });
                }
                p[k] = p[k].log10();
            }
        }
    }
    let mut fitted = fit_point_file(&logged, options)?;
    fitted.log_coords = log_coords;
    Ok(fitted)
}
