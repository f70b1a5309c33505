//! Fitting and evaluating splines, and reading point files, with numpy arrays in and out.

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use splinefig::fit::fit_curve;
use splinefig::input::{ColumnRef, Curve, IndexSelection};
use splinefig::{CubicSpline, EndCondition, FitOptions, Parameterization, ReadOptions};

use crate::{OptionError, guard};

/// The name splinefig's messages give points passed from Python.
const SOURCE: &str = "points";

/// A fitted parametric cubic spline (the Python `Spline` wraps it).
#[pyclass(name = "_Spline", module = "splinefig._splinefig", frozen)]
pub struct PySpline {
    pub(crate) inner: CubicSpline,
    /// What a smoothing fit chose, with the measured points.
    pub(crate) smoothing: Option<splinefig::fit::SmoothingReport>,
}

fn parameterization(name: &str) -> PyResult<Parameterization> {
    Ok(match name {
        "uniform" => Parameterization::Uniform,
        "chord" | "chord-length" | "chord_length" => Parameterization::ChordLength,
        "centripetal" => Parameterization::Centripetal,
        "column" | "t" => Parameterization::Column,
        "x" => Parameterization::X,
        _ => {
            return Err(OptionError::new_err(format!(
                "param \"{name}\" is not one of uniform, chord, centripetal, x (or column, with t=)"
            )));
        }
    })
}

fn tangent(v: Option<Vec<f64>>, dim: usize, which: &str) -> PyResult<[f64; 3]> {
    let v = v.ok_or_else(|| {
        OptionError::new_err(format!(
            "bc=\"clamped\" needs {which}_tangent (a vector of {dim} numbers)"
        ))
    })?;
    if v.len() != dim || !v.iter().all(|x| x.is_finite()) {
        return Err(OptionError::new_err(format!(
            "{which}_tangent must be {dim} finite numbers, got {v:?}"
        )));
    }
    let mut out = [0.0; 3];
    out[..dim].copy_from_slice(&v);
    Ok(out)
}

/// The fit options of `param`, `bc`, `closed` and the end tangents.
pub(crate) fn fit_options(
    param: &str,
    bc: &str,
    closed: bool,
    start_tangent: Option<Vec<f64>>,
    end_tangent: Option<Vec<f64>>,
    dim: usize,
) -> PyResult<FitOptions> {
    let end_condition = match (bc, closed) {
        ("periodic", _) | (_, true) => EndCondition::Periodic,
        ("natural", false) => EndCondition::Natural,
        ("not-a-knot" | "not_a_knot", false) => EndCondition::NotAKnot,
        ("clamped", false) => EndCondition::Clamped {
            start: tangent(start_tangent.clone(), dim, "start")?,
            end: tangent(end_tangent.clone(), dim, "end")?,
        },
        _ => {
            return Err(OptionError::new_err(format!(
                "bc \"{bc}\" is not one of natural, not-a-knot, clamped, periodic"
            )));
        }
    };
    if (start_tangent.is_some() || end_tangent.is_some())
        && !matches!(end_condition, EndCondition::Clamped { .. })
    {
        return Err(OptionError::new_err(
            "start_tangent and end_tangent are the ends of bc=\"clamped\"",
        ));
    }
    Ok(FitOptions {
        parameterization: parameterization(param)?,
        end_condition,
        ..FitOptions::default()
    })
}

/// The rows of an (N, 2) or (N, 3) array as a curve.
pub(crate) fn curve_of(points: &PyReadonlyArray2<'_, f64>) -> PyResult<Curve> {
    let a = points.as_array();
    let dim = a.ncols();
    if !(2..=3).contains(&dim) {
        return Err(OptionError::new_err(format!(
            "points must have 2 or 3 columns (x, y[, z]), got an array of shape {:?}",
            a.shape()
        )));
    }
    let rows: Vec<[f64; 3]> = a
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], if dim == 3 { r[2] } else { 0.0 }])
        .collect();
    Ok(Curve::new(rows, dim))
}

#[pyfunction]
#[pyo3(signature = (points, param, bc, closed, start_tangent=None, end_tangent=None, t=None, smooth=None, weights=None))]
#[allow(clippy::too_many_arguments)]
fn fit(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    param: &str,
    bc: &str,
    closed: bool,
    start_tangent: Option<Vec<f64>>,
    end_tangent: Option<Vec<f64>>,
    t: Option<Vec<f64>>,
    smooth: Option<String>,
    weights: Option<Vec<f64>>,
) -> PyResult<(PySpline, Vec<String>)> {
    let mut curve = curve_of(&points)?;
    // Knots given as t= are the parameterization: with the default param they replace it,
    // with another one named the two would disagree.
    let param = match (&t, param) {
        (Some(_), "uniform" | "column") => "column",
        (Some(_), other) => {
            return Err(OptionError::new_err(format!(
                "t= gives the knots; param=\"{other}\" would give others (leave param out)"
            )));
        }
        (None, p) => p,
    };
    let mut options = fit_options(param, bc, closed, start_tangent, end_tangent, curve.dim)?;
    if let Some(spec) = &smooth {
        options.smoothing = spec
            .parse()
            .map_err(|e: String| OptionError::new_err(e.replace("--smooth", "smooth=")))?;
    } else if weights.is_some() {
        return Err(OptionError::new_err(
            "weights= weights the points of a smoothing spline: give smooth= too",
        ));
    }
    if let Some(t) = t {
        if t.len() != curve.points.len() {
            return Err(OptionError::new_err(format!(
                "t has {} values for {} points",
                t.len(),
                curve.points.len()
            )));
        }
        curve.t = Some(t);
    } else if options.parameterization == Parameterization::Column {
        return Err(OptionError::new_err("param=\"column\" needs t="));
    }
    // The checks of the Rust `Spline::fit`: one point is an error, not an empty spline.
    let fitted = guard(py, move || {
        splinefig::fit::check_points(&curve)?;
        match smooth {
            Some(_) => splinefig::fit::smooth_curve(&curve, SOURCE, options, weights.as_deref()),
            None => fit_curve(&curve, SOURCE, options),
        }
    })?;
    let warnings = fitted.warnings.iter().map(|w| w.to_string()).collect();
    Ok((
        PySpline {
            inner: fitted.spline,
            smoothing: fitted.smoothing.map(|b| *b),
        },
        warnings,
    ))
}

fn rows_to_array<'py>(py: Python<'py>, rows: &[[f64; 3]], dim: usize) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::<f64>::zeros((rows.len(), dim));
    for (i, r) in rows.iter().enumerate() {
        for k in 0..dim {
            a[[i, k]] = r[k];
        }
    }
    a.into_pyarray(py)
}

#[pymethods]
impl PySpline {
    /// A smoothing spline's figures (method, lambda, df, gcv, rss, rms), or None.
    #[getter]
    fn smoothing<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(sm) = &self.smoothing else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("method", sm.method)?;
        for (k, v) in [
            ("lambda", sm.lambda),
            ("df", sm.df),
            ("gcv", sm.gcv),
            ("rss", sm.rss),
            ("rms", sm.rms),
        ] {
            d.set_item(k, v)?;
        }
        Ok(Some(d))
    }

    /// A smoothing spline's residuals, measured minus fitted, (N, dim); None otherwise.
    #[getter]
    fn residuals<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        let sm = self.smoothing.as_ref()?;
        let rows: Vec<[f64; 3]> = (0..sm.measured.len())
            .map(|i| sm.residual(&self.inner, i))
            .collect();
        Some(rows_to_array(py, &rows, self.inner.dim()))
    }

    /// 2 or 3.
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// The knots t_0 < ... < t_N.
    #[getter]
    fn knots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.inner.knots().to_vec()).into_pyarray(py)
    }

    /// (segments, dim, 4): a, b, c, d of `v(t) = a u^3 + b u^2 + c u + d`, `u = t - t_i`.
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        let dim = self.inner.dim();
        let n = self.inner.segment_count();
        let mut a = Array3::<f64>::zeros((n, dim, 4));
        for (i, s) in self.inner.segments().enumerate() {
            for k in 0..dim {
                a[[i, k, 0]] = s.a[k];
                a[[i, k, 1]] = s.b[k];
                a[[i, k, 2]] = s.c[k];
                a[[i, k, 3]] = s.d[k];
            }
        }
        a.into_pyarray(py)
    }

    /// `uniform`, `chord`, `centripetal` or `column`.
    #[getter]
    fn param(&self) -> &'static str {
        self.inner.options().parameterization.name()
    }

    /// `natural`, `not-a-knot`, `clamped` or `periodic`.
    #[getter]
    fn bc(&self) -> &'static str {
        self.inner.options().end_condition.name()
    }

    /// True for a closed (periodic) curve.
    #[getter]
    fn closed(&self) -> bool {
        self.inner.is_closed()
    }

    /// The `order`-th derivative (0 to 3) at every `t`: an array (len(t), dim).
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'_, f64>,
        order: u8,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        if order > 3 {
            return Err(OptionError::new_err(format!(
                "order {order}: a cubic has derivatives of order 0 to 3"
            )));
        }
        let t = t.as_array().to_vec();
        let s = &self.inner;
        let rows = guard(py, || {
            Ok(t.iter()
                .map(|&t| match order {
                    0 => s.eval(t),
                    1 => s.deriv(t),
                    2 => s.deriv2(t),
                    _ => s
                        .locate(t)
                        .map_or([0.0; 3], |(i, _)| s.segment(i).a.map(|a| 6.0 * a)),
                })
                .collect::<Vec<_>>())
        })?;
        Ok(rows_to_array(py, &rows, s.dim()))
    }

    /// `per_segment` equal parameter steps per segment: (t, points).
    fn sample<'py>(&self, py: Python<'py>, per_segment: usize) -> PyResult<Samples<'py>> {
        let s = &self.inner;
        let samples = guard(py, || {
            splinefig::flatten::sample_per_segment(s, per_segment)
        })?;
        samples_out(py, &samples, s.dim())
    }

    /// Vertices within `tolerance` (data units) of the curve: (t, points).
    fn flatten<'py>(&self, py: Python<'py>, tolerance: f64) -> PyResult<Samples<'py>> {
        let s = &self.inner;
        let samples = guard(py, || {
            splinefig::flatten::sample_by_tolerance(s, tolerance).map(|(v, _)| v)
        })?;
        samples_out(py, &samples, s.dim())
    }

    /// The arc length of each segment, data units.
    fn arc_lengths<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let s = &self.inner;
        let l = guard(py, || Ok(splinefig::flatten::arc_lengths(s)))?;
        Ok(Array1::from(l).into_pyarray(py))
    }

    /// `n` points evenly spaced along the curve: (t, points).
    fn sample_by_arc_length<'py>(&self, py: Python<'py>, n: usize) -> PyResult<Samples<'py>> {
        let s = &self.inner;
        let samples = guard(py, || {
            splinefig::flatten::sample_by_arc_length(s, splinefig::flatten::ArcSpacing::Count(n))
        })?;
        samples_out(py, &samples, s.dim())
    }
}

/// Parameter values and points (N, dim).
type Samples<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

fn samples_out<'py>(
    py: Python<'py>,
    samples: &[splinefig::flatten::Sample],
    dim: usize,
) -> PyResult<Samples<'py>> {
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let rows: Vec<[f64; 3]> = samples.iter().map(|s| s.point).collect();
    Ok((
        Array1::from(t).into_pyarray(py),
        rows_to_array(py, &rows, dim),
    ))
}

/// Reader options from the keyword arguments of `splinefig.read` (the CLI's reading flags
/// with `_` for `-`).
pub(crate) fn read_options(kw: Option<&Bound<'_, PyDict>>) -> PyResult<ReadOptions> {
    let mut o = ReadOptions::default();
    let Some(kw) = kw else { return Ok(o) };
    let column = |s: &str| {
        s.parse::<ColumnRef>()
            .map_err(|m| OptionError::new_err(format!("column \"{s}\": {m}")))
    };
    for (k, v) in kw.iter() {
        let key: String = k.extract()?;
        match key.as_str() {
            "columns" => {
                let names: Vec<String> = match v.extract::<String>() {
                    Ok(s) => s.split(',').map(str::to_string).collect(),
                    Err(_) => v.extract()?,
                };
                o.columns = Some(names.iter().map(|s| column(s)).collect::<PyResult<_>>()?);
            }
            "t_column" => o.t_column = v.extract()?,
            "labels" => o.label_column = Some(column(&v.extract::<String>()?)?),
            "three_d" | "dim3" => o.three_d = v.extract()?,
            "missing" => o.missing = v.extract()?,
            "decimal_comma" => o.decimal_comma = v.extract()?,
            "delimiter" => {
                use splinefig::input::Delimiter as D;
                let d: String = v.extract()?;
                o.delimiter = Some(match d.as_str() {
                    "comma" | "," => D::Comma,
                    "semicolon" | ";" => D::Semicolon,
                    "tab" | "\t" => D::Tab,
                    "whitespace" | " " => D::Whitespace,
                    _ => {
                        return Err(OptionError::new_err(format!(
                            "delimiter \"{d}\" is not one of comma, semicolon, tab, whitespace"
                        )));
                    }
                });
            }
            "index" => {
                let s: String = match v.extract::<usize>() {
                    Ok(n) => n.to_string(),
                    Err(_) => v.extract()?,
                };
                o.index = Some(s.parse::<IndexSelection>().map_err(OptionError::new_err)?);
            }
            "group" => o.group = Some(column(&v.extract::<String>()?)?),
            "timefmt" => o.timefmt = Some(v.extract()?),
            "skip_rows" => o.skip_rows = v.extract()?,
            "thousands" => {
                let sep: String = v.extract()?;
                o.thousands = match sep.as_str() {
                    "," | "." | "'" | "_" | " " => Some(sep.as_bytes()[0]),
                    _ => {
                        return Err(OptionError::new_err(format!(
                            "thousands \"{sep}\" is not one of , . ' _ or a space"
                        )));
                    }
                };
            }
            "gaps" => {
                let g: String = v.extract()?;
                o.gaps = match g.as_str() {
                    "break" => splinefig::input::Gaps::Break,
                    "join" => splinefig::input::Gaps::Join,
                    _ => {
                        return Err(OptionError::new_err(format!(
                            "gaps \"{g}\" is not break or join"
                        )));
                    }
                };
            }
            other => {
                return Err(OptionError::new_err(format!(
                    "no reader option \"{other}\" (columns, t_column, labels, three_d, missing, \
                     decimal_comma, delimiter, index, group, timefmt, skip_rows, thousands, gaps)"
                )));
            }
        }
    }
    Ok(o)
}

/// Reads a point file: its curves as dicts (name, points, lines, series, dataset, block,
/// t, labels) and what the reader said (text, kind).
#[pyfunction]
#[pyo3(signature = (path, **options))]
fn read<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<FileRead<'py>> {
    let opts = read_options(options)?;
    let file = guard(py, move || splinefig::read_points(&path, &opts))?;
    let mut curves = Vec::new();
    for c in &file.curves {
        let d = PyDict::new(py);
        d.set_item("name", c.name.clone())?;
        d.set_item("points", rows_to_array(py, &c.points, c.dim))?;
        d.set_item("lines", c.lines.clone())?;
        d.set_item("series", c.series)?;
        d.set_item("dataset", c.dataset)?;
        d.set_item("block", c.block)?;
        d.set_item("t", c.t.clone().map(|t| Array1::from(t).into_pyarray(py)))?;
        d.set_item("labels", c.labels.clone())?;
        curves.push(d);
    }
    let said = file
        .warnings
        .iter()
        .map(|w| (w.to_string(), said_kind(w)))
        .collect();
    Ok((curves, said, file.title.clone()))
}

/// `warning`, `note` or `routine` (a note of the ordinary reading, said only when asked).
pub(crate) fn said_kind(w: &splinefig::input::Warning) -> &'static str {
    match (w.routine, w.note) {
        (true, _) => "routine",
        (false, true) => "note",
        (false, false) => "warning",
    }
}

/// A point file's curves, what the reader said (text, kind) and its title.
type FileRead<'py> = (
    Vec<Bound<'py, PyDict>>,
    Vec<(String, &'static str)>,
    Option<String>,
);

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySpline>()?;
    m.add_function(wrap_pyfunction!(fit, m)?)?;
    m.add_function(wrap_pyfunction!(read, m)?)?;
    Ok(())
}
