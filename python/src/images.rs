//! Image comparison (pixelmatch's metric, the counts `splinefig diff` reports) on files or
//! numpy RGBA arrays, and folder suites with their HTML and JUnit reports.

use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray3, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use splinefig::diff::{AlphaBackground, DiffBudget, DiffStyle};
use splinefig::suite::{SuiteOptions, compare_dirs};
use splinefig::{DiffOptions, Image, compare};

use crate::{OptionError, ReadError, guard};

/// An image given as a path or as an (H, W, 4) uint8 array.
fn image_of(v: &Bound<'_, PyAny>) -> PyResult<Image> {
    if let Ok(a) = v.extract::<PyReadonlyArray3<'_, u8>>() {
        let a = a.as_array();
        let (h, w, c) = a.dim();
        if c != 4 {
            return Err(OptionError::new_err(format!(
                "an image array must be (height, width, 4) RGBA uint8, got shape {:?}",
                a.shape()
            )));
        }
        let data: Vec<u8> = a.iter().copied().collect();
        let (w, h) = (u32::try_from(w), u32::try_from(h));
        return match (w, h) {
            (Ok(w), Ok(h)) => Image::from_rgba8(w, h, data)
                .ok_or_else(|| OptionError::new_err("an empty or oversized image array")),
            _ => Err(OptionError::new_err("an image array too large")),
        };
    }
    let path: std::path::PathBuf = v.extract().map_err(|_| {
        ReadError::new_err("an image is a path or an (height, width, 4) uint8 numpy array")
    })?;
    let py = v.py();
    guard(py, move || Image::open(&path))
}

fn image_array<'py>(py: Python<'py>, img: &Image) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let shape = (img.height as usize, img.width as usize, 4);
    let a = Array3::from_shape_vec(shape, img.data.to_vec())
        .map_err(|e| crate::Error::new_err(e.to_string()))?;
    Ok(a.into_pyarray(py))
}

/// The diff options of `diff`'s keyword arguments (pixelmatch's names).
fn diff_options(
    threshold: f64,
    include_aa: bool,
    alpha_background: &str,
    style: &str,
    ignore: Vec<[u32; 4]>,
) -> PyResult<DiffOptions> {
    if !(0.0..=1.0).contains(&threshold) {
        return Err(OptionError::new_err(format!(
            "threshold {threshold} is not between 0 and 1"
        )));
    }
    Ok(DiffOptions {
        threshold,
        include_aa,
        ignore,
        want_image: true,
        alpha_background: match alpha_background {
            "white" => AlphaBackground::White,
            "checkerboard" => AlphaBackground::Checkerboard,
            o => {
                return Err(OptionError::new_err(format!(
                    "alpha_background \"{o}\" is not white or checkerboard"
                )));
            }
        },
        style: match style {
            "overlay" => DiffStyle::Overlay,
            "mask" => DiffStyle::Mask,
            "side-by-side" | "side_by_side" => DiffStyle::SideBySide,
            o => {
                return Err(OptionError::new_err(format!(
                    "style \"{o}\" is not overlay, mask or side-by-side"
                )));
            }
        },
        ..DiffOptions::default()
    })
}

/// Compares two images (paths or arrays): a dict of the counts `splinefig diff` reports
/// and the diff image as an (H, W, 4) array, also written to `diff_out` as a PNG if given.
#[pyfunction]
#[pyo3(signature = (expected, actual, threshold=0.1, include_aa=false, alpha_background="white", style="overlay", ignore=Vec::new(), diff_out=None))]
#[allow(clippy::too_many_arguments)]
fn diff<'py>(
    py: Python<'py>,
    expected: &Bound<'py, PyAny>,
    actual: &Bound<'py, PyAny>,
    threshold: f64,
    include_aa: bool,
    alpha_background: &str,
    style: &str,
    ignore: Vec<[u32; 4]>,
    diff_out: Option<std::path::PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = diff_options(threshold, include_aa, alpha_background, style, ignore)?;
    let (e, a) = (image_of(expected)?, image_of(actual)?);
    let c = guard(py, || {
        let c = compare(&e, &a, &opts);
        // The diff image as a PNG file too, written atomically (the pytest plugin's failures).
        if let (Some(path), Some(img)) = (&diff_out, &c.image) {
            img.save(path)?;
        }
        Ok(c)
    })?;
    let d = PyDict::new(py);
    d.set_item("diff_pixels", c.diff_pixels)?;
    d.set_item("aa_pixels", c.aa_pixels)?;
    d.set_item("ignored_pixels", c.ignored_pixels)?;
    d.set_item("total_pixels", c.total_pixels)?;
    d.set_item("diff_ratio", c.diff_ratio())?;
    d.set_item("bbox", c.bbox)?;
    d.set_item("max_channel_delta", c.max_channel_delta)?;
    d.set_item("rms", c.rms)?;
    d.set_item("psnr_db", c.psnr_db())?;
    d.set_item("size_mismatch", c.size_mismatch)?;
    d.set_item("expected_size", (e.width, e.height))?;
    d.set_item("actual_size", (a.width, a.height))?;
    match &c.image {
        Some(img) => d.set_item("diff_image", image_array(py, img)?)?,
        None => d.set_item("diff_image", py.None())?,
    }
    Ok(d)
}

/// Compares two folders of images as `splinefig diff EXPECTED ACTUAL` does: the suite
/// report as JSON text (items with status, reason, counts).
#[pyfunction]
#[pyo3(signature = (expected, actual, threshold=0.1, include_aa=false, max_diff_pixels=None, jobs=None, diff_dir=None))]
#[allow(clippy::too_many_arguments)]
fn diff_dirs(
    py: Python<'_>,
    expected: std::path::PathBuf,
    actual: std::path::PathBuf,
    threshold: f64,
    include_aa: bool,
    max_diff_pixels: Option<u64>,
    jobs: Option<usize>,
    diff_dir: Option<std::path::PathBuf>,
) -> PyResult<String> {
    let mut diff = diff_options(threshold, include_aa, "white", "overlay", Vec::new())?;
    diff.want_image = false;
    let opts = SuiteOptions {
        diff,
        budget: DiffBudget {
            max_diff_pixels,
            max_diff_ratio: None,
        },
        jobs,
        diff_dir,
    };
    guard(py, move || {
        let r = compare_dirs(&expected, &actual, &opts)?;
        serde_json::to_string(&r).map_err(|e| splinefig::Error::InvalidOption(e.to_string()))
    })
}

/// Compares `expected` and `actual` folders with pixelmatch's `threshold` (anti-aliased
/// pixels counted with `include_aa`) and writes `out/index.html` (the page of
/// `splinefig diff --report`, images embedded; `accept` the command it shows) and
/// `out/junit.xml`; returns the summary line. What the pytest plugin's
/// `--splinefig-report` makes.
#[pyfunction]
#[pyo3(signature = (expected, actual, out, title, threshold=0.1, include_aa=false, accept=None))]
#[allow(clippy::too_many_arguments)]
fn suite_report(
    py: Python<'_>,
    expected: std::path::PathBuf,
    actual: std::path::PathBuf,
    out: std::path::PathBuf,
    title: String,
    threshold: f64,
    include_aa: bool,
    accept: Option<String>,
) -> PyResult<String> {
    let diff = diff_options(threshold, include_aa, "white", "overlay", Vec::new())?;
    guard(py, move || {
        let opts = SuiteOptions {
            diff,
            diff_dir: Some(out.join("diff")),
            ..SuiteOptions::default()
        };
        let r = compare_dirs(&expected, &actual, &opts)?;
        let page_path = out.join("index.html");
        let page = splinefig::suite::html::report_page_accepting(
            &r,
            &page_path,
            splinefig::suite::html::ImageLinks::Embedded,
            &title,
            accept.as_deref(),
        )?;
        splinefig::util::output::write_atomic(&page_path, page.as_bytes())?;
        let junit = splinefig::suite::junit_xml(&r, true);
        splinefig::util::output::write_atomic(&out.join("junit.xml"), junit.as_bytes())?;
        Ok(r.summary())
    })
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(diff, m)?)?;
    m.add_function(wrap_pyfunction!(diff_dirs, m)?)?;
    m.add_function(wrap_pyfunction!(suite_report, m)?)?;
    Ok(())
}
