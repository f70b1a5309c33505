//! The pipeline from a point file to a figure: read, fit every curve, build the figure,
//! draw it. The glue the CLI and tools call; each step lives in its own module.

use crate::error::Result;
use crate::figure;
use crate::input::{PointFile, ReadOptions, read_points};
use crate::raster::Image;
use crate::render;
use crate::spline::{FitOptions, FittedFile, fit_curve};
use crate::style::Style;
use crate::timing::Timings;

/// Draws every curve of a fitted file into an image: [`build_figure`], then [`render`].
pub fn render_file(file: &FittedFile, style: &Style) -> Result<Image> {
    render_file_timed(file, style, &mut Timings::default())
}

/// [`render_file`], adding the time of each phase to `timings`.
pub fn render_file_timed(file: &FittedFile, style: &Style, timings: &mut Timings) -> Result<Image> {
    let figure = figure::build_figure_timed(file, style, timings)?;
    render::render_timed(&figure, style, timings)
}

/// Reads a point file (`-` for standard input) and fits every curve in it.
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
    })
}
