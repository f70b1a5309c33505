//! Figures: the library's `Figure` builder driven from Python, so a figure from Python is
//! the figure `splinefig render` draws with the same options (the same option table,
//! defaults, checks and bytes).

use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use splinefig::style::Color;
use splinefig::util::timing::Timings;
use splinefig::{CurveStyle, Figure, FittedFigure, Notice, OutputFormat, Point2, Point3, Spline};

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

/// One figure (or panel) as Python describes it, converted before the GIL is released.
struct Spec {
    curves: Vec<(CurveIn, CurveStyle)>,
    settings: Vec<(String, String)>,
    style_file: Option<std::path::PathBuf>,
    points_file: Option<std::path::PathBuf>,
    read: splinefig::ReadOptions,
    fit: splinefig::FitOptions,
}

/// A figure's Python description: curves as (data, name, color) with data an (N, 2|3)
/// float array or a `_Spline`; settings as (name, value in flag syntax).
type SpecIn<'py> = (
    Vec<(Bound<'py, PyAny>, Option<String>, Option<String>)>,
    Vec<(String, String)>,
    Option<std::path::PathBuf>,
    Option<std::path::PathBuf>,
    Option<Bound<'py, PyDict>>,
    (String, String, bool, Option<String>),
);

fn spec_of(given: SpecIn<'_>) -> PyResult<Spec> {
    let (curves, settings, style_file, points_file, read, (param, bc, closed, smooth)) = given;
    let read = read_options(read.as_ref())?;
    let mut fit = fit_options(&param, &bc, closed, None, None, 2)?;
    if let Some(spec) = &smooth {
        fit.smoothing = spec
            .parse()
            .map_err(|e: String| crate::OptionError::new_err(e.replace("--smooth", "smooth=")))?;
    }
    let mut converted = Vec::with_capacity(curves.len());
    for (data, name, color) in &curves {
        converted.push((curve_in(data)?, style_of(name.clone(), color.clone())?));
    }
    Ok(Spec {
        curves: converted,
        settings,
        style_file,
        points_file,
        read,
        fit,
    })
}

/// The fitted figure of `spec` (as panel `panel` of a panel figure, 1-based, when given:
/// its style file's `[panel.N]` section applies), and what fitting said.
fn fitted_of(
    spec: Spec,
    panel: Option<usize>,
    said: &mut Vec<(String, &'static str)>,
) -> splinefig::Result<FittedFigure> {
    let mut figure = match &spec.points_file {
        Some(path) => Figure::from_points_file(splinefig::read_points(path, &spec.read)?),
        None => Figure::new(),
    };
    if let Some(path) = &spec.style_file {
        figure = figure.style_file(path)?;
    }
    for (name, value) in &spec.settings {
        figure = figure.set(name, value)?;
    }
    if let Some(number) = panel {
        figure = figure.panel_section(number);
    }
    figure = figure.fit(spec.fit);
    for (data, style) in spec.curves {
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
    fitted.fit_notices(|n| said.push(said_of(n)));
    Ok(fitted)
}

fn said_of(n: Notice<'_>) -> (String, &'static str) {
    match n {
        Notice::Warning(w) => (w.to_string(), "warning"),
        Notice::Note(w) => (w.to_string(), "note"),
        Notice::Routine(w) => (w.to_string(), "routine"),
    }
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
    read: Option<Bound<'py, PyDict>>,
    param: &str,
    bc: &str,
    closed: bool,
    smooth: Option<String>,
) -> PyResult<Rendered<'py>> {
    let format = format_of(format)?;
    let fit = (param.to_string(), bc.to_string(), closed, smooth);
    let spec = spec_of((curves, settings, style_file, points_file, read, fit))?;
    let (bytes, said) = guard(py, move || {
        let mut said = Vec::new();
        let fitted = fitted_of(spec, None, &mut said)?;
        let mut timings = Timings::default();
        let bytes = fitted.render_with(format, Some(&mut timings), |n| said.push(said_of(n)))?;
        Ok((bytes, said))
    })?;
    Ok((PyBytes::new(py, &bytes), said))
}

/// Draws panels as one figure: each panel described as [`render`]'s arguments are, the
/// page (size, dpi, fonts, `--title`) by its settings, the grid as (rows, cols, share_x,
/// share_y, labels, order, gap in pixels, legend, label weight) with shares
/// `none|all|row|column`, labels `a|A|i|none`, order `row|column`, legend `panel|figure`,
/// weight `bold|normal`. Returns the bytes and what was
/// said.
#[pyfunction]
fn render_panels<'py>(
    py: Python<'py>,
    panels: Vec<SpecIn<'py>>,
    page: Vec<(String, String)>,
    grid: (
        usize,
        usize,
        String,
        String,
        String,
        String,
        f64,
        String,
        String,
    ),
    format: &str,
) -> PyResult<Rendered<'py>> {
    use splinefig::panels::{Panel, PanelGrid, PanelLabels, PanelLegend, PanelOrder, Share};
    let format = format_of(format)?;
    let share = |s: &str| match s {
        "none" => Ok(Share::None),
        "all" => Ok(Share::All),
        "row" => Ok(Share::Row),
        "column" => Ok(Share::Column),
        o => Err(OptionError::new_err(format!(
            "share \"{o}\" is not none, all, row or column"
        ))),
    };
    let (rows, cols, sx, sy, labels, order, gap, legend, weight) = grid;
    if rows == 0 || cols == 0 || rows * cols > splinefig::panels::MAX_PANELS {
        return Err(OptionError::new_err(format!(
            "subplots({rows}, {cols}): a grid has 1 to {} cells",
            splinefig::panels::MAX_PANELS
        )));
    }
    let mut g = PanelGrid::new(rows, cols);
    g.share_x = share(&sx)?;
    g.share_y = share(&sy)?;
    g.labels = match labels.as_str() {
        "a" => PanelLabels::Lower,
        "A" => PanelLabels::Upper,
        "i" => PanelLabels::Roman,
        "none" => PanelLabels::None,
        o => {
            return Err(OptionError::new_err(format!(
                "labels \"{o}\" is not a, A, i or none"
            )));
        }
    };
    g.order = match order.as_str() {
        "row" => PanelOrder::Row,
        "column" => PanelOrder::Column,
        o => {
            return Err(OptionError::new_err(format!(
                "order \"{o}\" is not row or column"
            )));
        }
    };
    g.gap = gap;
    g.label_weight = match weight.as_str() {
        "bold" => splinefig::panels::LabelWeight::Bold,
        "normal" => splinefig::panels::LabelWeight::Normal,
        o => {
            return Err(OptionError::new_err(format!(
                "label_weight \"{o}\" is not bold or normal"
            )));
        }
    };
    g.legend = match legend.as_str() {
        "panel" => PanelLegend::Panel,
        "figure" => PanelLegend::Figure,
        o => {
            return Err(OptionError::new_err(format!(
                "legend \"{o}\" is not panel or figure"
            )));
        }
    };
    let specs = panels
        .into_iter()
        .map(spec_of)
        .collect::<PyResult<Vec<_>>>()?;
    let (bytes, said) = guard(py, move || {
        let mut said = Vec::new();
        let mut figure = Figure::new();
        for (name, value) in &page {
            figure = figure.set(name, value)?;
        }
        let page_style = figure.resolved_style()?;
        let mut built = Vec::with_capacity(specs.len());
        for (i, spec) in specs.into_iter().enumerate() {
            // The style file's [panel.N] section of this panel, over its other options.
            built.push(Panel {
                figure: fitted_of(spec, Some(i + 1), &mut said)?,
            });
        }
        let laid = splinefig::panels::layout(&built, &g, &page_style)?;
        for w in &laid.list.warnings {
            said.push((w.clone(), "warning"));
        }
        for n in &laid.list.notes {
            said.push((n.clone(), "note"));
        }
        for n in &laid.list.routine {
            said.push((n.clone(), "routine"));
        }
        Ok((laid.encode(format)?, said))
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
    m.add_function(wrap_pyfunction!(render_panels, m)?)?;
    Ok(())
}
