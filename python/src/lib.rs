//! `splinefig._splinefig`: the native half of the Python package. Thin: every function
//! converts its arguments, releases the GIL, calls the splinefig library and converts the
//! result back; the Python half (`python/splinefig/__init__.py`) gives it Python's
//! conventions (keyword arguments, scalars or arrays, warnings, Jupyter reprs).
//!
//! No panic reaches Python as a `PanicException` (a `BaseException` that `except
//! Exception` would miss): [`guard`] turns one into `splinefig.Error`.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

mod figure;
mod images;
mod spline;

create_exception!(
    _splinefig,
    Error,
    PyException,
    "Every error splinefig raises."
);
create_exception!(
    _splinefig,
    ReadError,
    Error,
    "A point file (or an image) could not be read: `file`, `line` and `column` say where."
);
create_exception!(
    _splinefig,
    FitError,
    Error,
    "The points cannot be fitted as asked (too few, not increasing, not finite)."
);
create_exception!(
    _splinefig,
    LimitError,
    Error,
    "A size limit was reached (points, vertices, pixels, memory)."
);
create_exception!(
    _splinefig,
    OptionError,
    Error,
    "An option or its value was refused (the message names the nearest option)."
);
create_exception!(
    _splinefig,
    OutputError,
    Error,
    "A file could not be written (nothing partial is left)."
);

/// The Python exception for a library error, with `file`, `line` and `column` set on the
/// ones that have a place (`None` where unknown).
pub(crate) fn to_py(e: splinefig::Error) -> PyErr {
    use splinefig::Error as E;
    let message = e.to_string();
    let (err, file, line, column) = match &e {
        E::Parse {
            source_name,
            line,
            column,
            ..
        } => (
            ReadError::new_err(message),
            Some(source_name.clone()),
            Some(*line),
            *column,
        ),
        E::Numeric {
            source_name, line, ..
        } => (
            ReadError::new_err(message),
            Some(source_name.clone()),
            Some(*line),
            None,
        ),
        E::NoData { source_name, .. } | E::Column { source_name, .. } => (
            ReadError::new_err(message),
            Some(source_name.clone()),
            None,
            None,
        ),
        E::Io { path, .. } => (
            ReadError::new_err(message),
            Some(path.display().to_string()),
            None,
            None,
        ),
        E::TooFewPoints {
            source_name, line, ..
        }
        | E::TooFewPointsForClosed {
            source_name, line, ..
        } => (
            FitError::new_err(message),
            Some(source_name.clone()),
            Some(*line),
            None,
        ),
        E::Fit(_) => (FitError::new_err(message), None, None, None),
        E::LimitExceeded(_) => (LimitError::new_err(message), None, None, None),
        E::InvalidOption(_) => (OptionError::new_err(message), None, None, None),
        E::Output { path, .. } => (
            OutputError::new_err(message),
            Some(path.display().to_string()),
            None,
            None,
        ),
        _ => (Error::new_err(message), None, None, None),
    };
    Python::attach(|py| {
        let v = err.value(py);
        let _ = v.setattr("file", file);
        let _ = v.setattr("line", line);
        let _ = v.setattr("column", column);
    });
    err
}

/// Runs `f` with the GIL released, a panic turned into `splinefig.Error` and a library
/// error into its exception.
pub(crate) fn guard<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> Result<T, splinefig::Error> + Send,
) -> PyResult<T> {
    let outcome = py.detach(|| catch_unwind(AssertUnwindSafe(f)));
    match outcome {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(to_py(e)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown".into());
            Err(Error::new_err(format!(
                "internal error (a bug in splinefig, please report it): {what}"
            )))
        }
    }
}

/// Runs the `splinefig` command line `argv` (program name first) in this process and
/// returns its exit status: what the wheel's `splinefig` command calls.
#[pyfunction]
fn main(py: Python<'_>, argv: Vec<String>) -> PyResult<u8> {
    guard(py, || Ok(splinefig::cli::run_args(argv)))
}

/// Writes `data` to `path` atomically (a temporary file in the same folder, then a rename).
#[pyfunction]
fn write_atomic(py: Python<'_>, path: std::path::PathBuf, data: Vec<u8>) -> PyResult<()> {
    guard(py, move || {
        splinefig::util::output::write_atomic(&path, &data)
    })
}

/// The names of every figure option (the CLI's `render` flags without `--`).
#[pyfunction]
fn option_names() -> Vec<&'static str> {
    splinefig::options::OPTIONS.iter().map(|o| o.name).collect()
}

/// The switches among them (options without a value: `true` or `false`).
#[pyfunction]
fn switch_names() -> Vec<&'static str> {
    splinefig::options::OPTIONS
        .iter()
        .filter(|o| o.is_switch())
        .map(|o| o.name)
        .collect()
}

#[pymodule]
fn _splinefig(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("ReadError", py.get_type::<ReadError>())?;
    m.add("FitError", py.get_type::<FitError>())?;
    m.add("LimitError", py.get_type::<LimitError>())?;
    m.add("OptionError", py.get_type::<OptionError>())?;
    m.add("OutputError", py.get_type::<OutputError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(main, m)?)?;
    m.add_function(wrap_pyfunction!(write_atomic, m)?)?;
    m.add_function(wrap_pyfunction!(option_names, m)?)?;
    m.add_function(wrap_pyfunction!(switch_names, m)?)?;
    spline::register(m)?;
    figure::register(m)?;
    images::register(m)?;
    Ok(())
}
