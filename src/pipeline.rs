//! The pipeline from a point file to a figure: read, fit every curve, build the figure,
//! draw it. The glue the CLI and tools call; each step lives in its own module.

use crate::error::{Error, Result};
use crate::figure;
use crate::input::{PointFile, ReadOptions, read_points};
use crate::raster::Image;
use crate::render;
use crate::spline::{FitOptions, FittedFile, fit_curve};
use crate::style::{FitSpace, Scale, Style};
use crate::timing::Timings;

/// Draws every curve of a fitted file into an image: [`crate::figure::build_figure`], then [`render`].
pub fn render_file(file: &FittedFile, style: &Style) -> Result<Image> {
    render_file_timed(file, style, &mut Timings::default())
}

/// [`render_file`], adding the time of each phase to `timings`.
pub fn render_file_timed(file: &FittedFile, style: &Style, timings: &mut Timings) -> Result<Image> {
    let figure = figure::build_figure_timed(file, style, timings)?;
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
                            crate::numfmt::fmt_sig6(p[k]),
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
