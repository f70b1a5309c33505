//! Figures: the library's `Figure` builder driven from Python, so a figure from Python is
//! the figure `splinefig render` draws with the same options (the same option table,
//! defaults, checks and bytes).

use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use splinefig::style::Color;
use splinefig::util::timing::Timings;
use splinefig::{CurveStyle, Figure, Notice, OutputFormat, Point2, Point3, Spline};

use crate::spline::{PySpline, curve_of, fit_options, read_options};
use crate::{OptionError, guard};

/// One curve given to the figure: points to fit, or a spline fitted already.
enum CurveIn {
    Points2(Vec<[f64; 2]>),
    Points3(Vec<[f64; 3]>),
    Fitted(splinefig::CubicSpline),
}

fn style_of(name: Option<String>, color: Option<String>) -> PyResult<CurveStyle> {
    let mut style = CurveStyle {
        name,
        ..CurveStyle::default()
    };
    if let Some(c) = color {
        style.color = Some(
            Color::parse(&c).map_err(|m| OptionError::new_err(format!("color \"{c}\": {m}")))?,
        );
    }
    Ok(style)
}

fn curve_in(data: &Bound<'_, PyAny>) -> PyResult<CurveIn> {
    if let Ok(s) = data.cast::<PySpline>() {
        return Ok(CurveIn::Fitted(s.get().inner.clone()));
    }
    let points: PyReadonlyArray2<'_, f64> = data.extract()?;
    let curve = curve_of(&points)?;
    Ok(if curve.dim == 3 {
        CurveIn::Points3(curve.points)
    } else {
        CurveIn::Points2(curve.points.iter().map(|p| [p[0], p[1]]).collect())
    })
}

fn format_of(name: &str) -> PyResult<OutputFormat> {
    OutputFormat::ALL
        .into_iter()
        .find(|f| f.extension() == name)
        .ok_or_else(|| OptionError::new_err(format!("format \"{name}\" is not png, svg or pdf")))
}

/// Draws a figure: `curves` as (data, name, color) with data an (N, 2|3) float array or a
/// `_Spline`; `settings` the figure options as (name, value in flag syntax); the point
/// file `points_file` (read with `read`'s options) first if given. Returns the bytes of
/// `format` and what the figure said as (text, kind): kind `warning`, `note` or `routine`
/// (a default taken in the ordinary way, said only when asked).
#[pyfunction]
#[pyo3(signature = (curves, settings, format, style_file=None, points_file=None, read=None, param="uniform", bc="natural", closed=false, smooth=None))]
#[allow(clippy::too_many_arguments)]
fn render<'py>(
    py: Python<'py>,
    curves: Vec<(Bound<'py, PyAny>, Option<String>, Option<String>)>,
    settings: Vec<(String, String)>,
    format: &str,
    style_file: Option<std::path::PathBuf>,
    points_file: Option<std::path::PathBuf>,
    read: Option<&Bound<'py, PyDict>>,
    param: &str,
    bc: &str,
    closed: bool,
    smooth: Option<String>,
) -> PyResult<Rendered<'py>> {
    let format = format_of(format)?;
    let read = read_options(read)?;
    let mut fit = fit_options(param, bc, closed, None, None, 2)?;
    if let Some(spec) = &smooth {
        fit.smoothing = spec
            .parse()
            .map_err(|e: String| crate::OptionError::new_err(e.replace("--smooth", "smooth=")))?;
    }
    let mut given = Vec::with_capacity(curves.len());
    for (data, name, color) in &curves {
        given.push((curve_in(data)?, style_of(name.clone(), color.clone())?));
    }
    let (bytes, said) = guard(py, move || {
        let mut figure = match &points_file {
            Some(path) => Figure::from_points_file(splinefig::read_points(path, &read)?),
            None => Figure::new(),
        };
        if let Some(path) = &style_file {
            figure = figure.style_file(path)?;
        }
        for (name, value) in &settings {
            figure = figure.set(name, value)?;
        }
        figure = figure.fit(fit);
        for (data, style) in given {
            figure = match data {
                CurveIn::Points2(p) => figure.curve(p, style),
                CurveIn::Points3(p) => figure.curve(p, style),
                CurveIn::Fitted(s) if s.dim() == 3 => {
                    figure.curve(Spline::<Point3>::from_inner(s).ok_or_else(unfit)?, style)
                }
                CurveIn::Fitted(s) => {
                    figure.curve(Spline::<Point2>::from_inner(s).ok_or_else(unfit)?, style)
                }
            };
        }
        let mut timings = Timings::default();
        let fitted = figure.into_fitted(Some(&mut timings))?;
        let mut said: Vec<(String, &'static str)> = Vec::new();
        let mut note = |n: Notice<'_>| match n {
            Notice::Warning(w) => said.push((w.to_string(), "warning")),
            Notice::Note(w) => said.push((w.to_string(), "note")),
            Notice::Routine(w) => said.push((w.to_string(), "routine")),
        };
        fitted.fit_notices(&mut note);
        let bytes = fitted.render_with(format, Some(&mut timings), &mut note)?;
        Ok((bytes, said))
    })?;
    Ok((PyBytes::new(py, &bytes), said))
}

/// The figure's bytes and what it said, as (text, kind).
type Rendered<'py> = (Bound<'py, PyBytes>, Vec<(String, &'static str)>);

fn unfit() -> splinefig::Error {
    splinefig::Error::InvalidOption("a spline of another dimension".into())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(render, m)?)?;
    Ok(())
}
