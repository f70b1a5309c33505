//! Golden-image assertions for tests: ours, and those of users' visual regression suites.
//!
//! `assert_matches("render/seed", &image, GoldenTolerance::Exact)` compares `image` with
//! `<golden dir>/render/seed.png` as decoded pixels, never bytes. On a mismatch it writes
//! `expected.png`, `actual.png`, `diff.png` and `report.json` into
//! `<target dir>/golden-failures/render/seed/` and panics with the numbers and that path.
//!
//! Updating: `UPDATE_GOLDEN=1` writes the new golden in place, `UPDATE_GOLDEN=new` writes
//! `<name>.png.new` beside it for review (`splinefig golden review|accept|reject`); either
//! way the run still fails, so that nobody ships an unreviewed golden by accident. When the
//! `CI` variable is set goldens are never written and a missing golden fails.
//!
//! The golden folder is `$SPLINEFIG_GOLDEN_DIR`, else `$CARGO_MANIFEST_DIR/golden`, else
//! `./golden`; the failure folder lives under `$CARGO_TARGET_DIR`, else
//! `$CARGO_MANIFEST_DIR/target`, else `./target`.

use std::path::{Path, PathBuf};

use crate::diff::{DiffOptions, compare, decode_image};
use crate::error::{Error, Result};
use crate::image::Image;
use crate::image::png::Compression;
use crate::image::png::encode_png;
use crate::util::output::write_atomic;

pub use crate::error::GoldenFailure;

mod review;
pub use review::*;

/// When an image matches its golden.
///
/// ```
/// use splinefig::golden::GoldenTolerance;
/// // Exact for our own renders; perceptual where a font or an antialiasing rule may move.
/// let loose = GoldenTolerance::Perceptual { threshold: 0.1, max_diff_pixels: 20 };
/// assert_ne!(loose, GoldenTolerance::Exact);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GoldenTolerance {
    /// Every pixel equal to within 1 in every channel (two fully transparent pixels are
    /// equal): the default for splinefig's own goldens.
    Exact,
    /// The perceptual metric of [`crate::compare`] with a threshold and a pixel budget.
    Perceptual {
        /// YIQ threshold, 0 to 1.
        threshold: f64,
        /// Differing pixels allowed.
        max_diff_pixels: u64,
    },
}

fn manifest_dir() -> Option<PathBuf> {
    std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from)
}

/// The golden folder (see the module docs).
///
/// ```
/// // `golden/` beside the Cargo.toml of the crate under test, or SPLINEFIG_GOLDEN_DIR.
/// assert!(splinefig::golden::golden_dir().ends_with("golden") || std::env::var_os("SPLINEFIG_GOLDEN_DIR").is_some());
/// ```
pub fn golden_dir() -> PathBuf {
    std::env::var_os("SPLINEFIG_GOLDEN_DIR")
        .map(PathBuf::from)
        .or_else(|| manifest_dir().map(|d| d.join("golden")))
        .unwrap_or_else(|| PathBuf::from("golden"))
}

/// Where failure reports go (see the module docs).
///
/// ```
/// assert!(splinefig::golden::failure_dir().ends_with("golden-failures"));
/// ```
pub fn failure_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .or_else(|| manifest_dir().map(|d| d.join("target")))
        .unwrap_or_else(|| PathBuf::from("target"))
        .join("golden-failures")
}

/// Number of pixels that differ by more than 1 in some channel (both fully transparent
/// counts as equal). Images must have the same size.
///
/// ```
/// use splinefig::{Image, golden::exact_differences};
/// let a = Image::from_rgba8(2, 1, vec![0, 0, 0, 255, 10, 0, 0, 255]).unwrap();
/// let b = Image::from_rgba8(2, 1, vec![1, 0, 0, 255, 0, 0, 0, 255]).unwrap();
/// assert_eq!(exact_differences(&a, &b), 1); // a delta of 1 is not counted
/// ```
pub fn exact_differences(a: &Image, b: &Image) -> u64 {
    a.data
        .chunks_exact(4)
        .zip(b.data.chunks_exact(4))
        .filter(|(p, q)| {
            !(p[3] == 0 && q[3] == 0) && p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 1)
        })
        .count() as u64
}

/// Compares `image` with the golden `name`; `Err` with a message naming the numbers and
/// the failure folder when it does not match (see the module docs for updates).
///
/// ```
/// use splinefig::golden::{GoldenTolerance, check};
/// use splinefig::{Error, Figure, golden::GoldenFailure};
///
/// let image = Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_image()?;
/// // `golden/<name>.png` beside Cargo.toml (SPLINEFIG_GOLDEN_DIR moves it).
/// match check("docs/no_such_golden", &image, GoldenTolerance::Exact) {
///     Ok(()) => {}
///     Err(Error::Golden { failure: GoldenFailure::Missing, .. }) => {} // UPDATE_GOLDEN=new writes it
///     Err(Error::Golden { failure: GoldenFailure::Written { path }, .. }) => {
///         let _ = std::fs::remove_file(path); // an update run wrote it: not wanted here
///     }
///     Err(e) => return Err(e),
/// }
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn check(name: &str, image: &Image, tolerance: GoldenTolerance) -> Result<()> {
    let path = golden_dir().join(format!("{name}.png"));
    record_checked(name);
    let mode = update_mode();
    let write_new = |why: &str| -> Error {
        match encode_png(image, 96.0, Compression::Best) {
            Ok(png) => write_update(name, &path, &png, mode, tolerance, why),
            Err(e) => e,
        }
    };
    let expected = match std::fs::read(&path) {
        Ok(bytes) => decode_image(&bytes, &path)?,
        Err(_) if mode.is_some() => return Err(write_new("missing")),
        Err(e) => return Err(missing(name, &path, &e)),
    };
    let (diff, aa) = count_differences(&expected, image, tolerance);
    if diff <= allowed(tolerance) {
        // A pass clears the name's failure from an earlier run, so the failure folders
        // hold only what fails now.
        clear_failure(name);
        return Ok(());
    }
    if mode.is_some() {
        return Err(write_new(&format!("{diff} pixels changed")));
    }
    let folder = failure_dir().join(name);
    let report = write_failure(&folder, &expected, image, diff, aa, tolerance).map_err(|e| {
        differs(
            name,
            diff,
            format!("golden {name}: {diff} pixels differ; writing the report failed: {e}"),
        )
    })?;
    Err(differs(
        name,
        diff,
        format!(
            "golden {name}: {diff} pixels differ from {} ({} x {} image, {aa} anti-aliased, {tolerance:?}); expected, actual, diff and {} are in {}; to accept the change: rerun with UPDATE_GOLDEN=new, then splinefig golden accept {name}",
            path.display(),
            image.width,
            image.height,
            report
                .file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or_default(),
            folder.display()
        ),
    ))
}

/// The error of a golden `name` that `pixels` pixels differ from.
fn differs(name: &str, pixels: u64, message: String) -> Error {
    Error::Golden {
        name: name.to_string(),
        failure: GoldenFailure::Differs { pixels },
        message,
    }
}

/// How goldens are updated in this run: `None` (compare only: always under `CI`),
/// `Some(false)` in place (`UPDATE_GOLDEN=1`), `Some(true)` for review (`=new`).
fn update_mode() -> Option<bool> {
    if std::env::var_os("CI").is_some() {
        return None;
    }
    match std::env::var("UPDATE_GOLDEN").as_deref() {
        Ok("1") => Some(false),
        Ok("new") => Some(true),
        _ => None,
    }
}

/// Writes `bytes` as the golden at `path` (in place) or beside it as `.new` with the
/// test's metric (for review), as `mode` says; returns the message that fails the test.
fn write_update(
    name: &str,
    path: &Path,
    bytes: &[u8],
    mode: Option<bool>,
    tolerance: GoldenTolerance,
    why: &str,
) -> Error {
    let review = mode == Some(true);
    let target = if review {
        PathBuf::from(format!("{}.new", path.display()))
    } else {
        path.to_path_buf()
    };
    if let Some(dir) = target.parent()
        && let Err(source) = std::fs::create_dir_all(dir)
    {
        return Error::Output {
            path: dir.to_path_buf(),
            source,
        };
    }
    if let Err(e) = write_atomic(&target, bytes) {
        return e;
    }
    let message = if review {
        write_metric(&target, tolerance);
        format!(
            "golden {name}: {why}; wrote {}: review it (splinefig golden review), then accept it (splinefig golden accept {name}) or reject it (splinefig golden reject {name})",
            target.display()
        )
    } else {
        format!(
            "golden {name}: {why}; wrote {} in place: look at it before you commit it (git diff shows it changed)",
            target.display()
        )
    };
    Error::Golden {
        name: name.to_string(),
        failure: GoldenFailure::Written { path: target },
        message,
    }
}

/// The message for a golden that does not exist (and whether a pending one waits).
fn missing(name: &str, path: &Path, e: &std::io::Error) -> Error {
    let pending = PathBuf::from(format!("{}.new", path.display()));
    let message = if pending.exists() {
        format!(
            "golden {} is missing ({e}), and {} is waiting for review: splinefig golden review, then splinefig golden accept {name}",
            path.display(),
            pending.display()
        )
    } else {
        format!(
            "golden {} is missing ({e}); run with UPDATE_GOLDEN=new to write it for review (then splinefig golden accept {name}), or UPDATE_GOLDEN=1 to write it in place",
            path.display()
        )
    };
    Error::Golden {
        name: name.to_string(),
        failure: GoldenFailure::Missing,
        message,
    }
}

/// Differing and anti-aliased pixels of `actual` against `expected` under `tolerance`
/// (every pixel differs when the sizes do).
fn count_differences(expected: &Image, actual: &Image, tolerance: GoldenTolerance) -> (u64, u64) {
    if (expected.width, expected.height) != (actual.width, actual.height) {
        return (u64::from(actual.width) * u64::from(actual.height), 0);
    }
    match tolerance {
        GoldenTolerance::Exact => (exact_differences(expected, actual), 0),
        GoldenTolerance::Perceptual { threshold, .. } => {
            let c = compare(
                expected,
                actual,
                &DiffOptions {
                    threshold,
                    ..DiffOptions::default()
                },
            );
            (c.diff_pixels, c.aa_pixels)
        }
    }
}

/// Differing pixels `tolerance` allows.
fn allowed(tolerance: GoldenTolerance) -> u64 {
    match tolerance {
        GoldenTolerance::Exact => 0,
        GoldenTolerance::Perceptual {
            max_diff_pixels, ..
        } => max_diff_pixels,
    }
}

/// The pixels of a golden file of format `format` (`png`, `svg` or `pdf`).
fn as_image(format: &str, bytes: &[u8], path: &Path) -> Result<Image> {
    use crate::diff::vector::{VectorKind, rasterize};
    match format {
        "svg" => rasterize(VectorKind::Svg, bytes, path),
        "pdf" => rasterize(VectorKind::Pdf, bytes, path),
        _ => decode_image(bytes, path),
    }
}

/// Compares a rendered file (`bytes` of `format`: `png`, `svg` or `pdf`) with the golden
/// `<name>.<format>`: vector goldens as [`check`] does images, on their pixels.
///
/// Identical bytes pass at once, and so does a PDF identical once its dates and IDs are
/// normalised away; otherwise both files are drawn (SVG by resvg, PDF by `pdftoppm`) and
/// compared under `tolerance`. Updates follow [`check`]: `UPDATE_GOLDEN=1` writes the file
/// in place, `UPDATE_GOLDEN=new` writes `<name>.<format>.new` for `splinefig golden
/// review|accept|reject`; a mismatch writes the pixels of both into the failure folders.
///
/// ```
/// use splinefig::golden::{GoldenTolerance, check_file};
/// // An SVG or PDF golden is compared on its pixels when the bytes differ.
/// let svg = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?;
/// let r = check_file("docs/no_such_vector_golden", &svg, "svg", GoldenTolerance::Exact);
/// if let Err(splinefig::Error::Golden { failure: splinefig::golden::GoldenFailure::Written { path }, .. }) = &r {
///     let _ = std::fs::remove_file(path); // an update run wrote it
/// }
/// assert!(check_file("x", &svg, "gif", GoldenTolerance::Exact).is_err()); // png, svg or pdf
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn check_file(
    name: &str,
    bytes: &[u8],
    format: &str,
    tolerance: GoldenTolerance,
) -> Result<()> {
    let format = format.to_ascii_lowercase();
    if !FORMATS.contains(&format.as_str()) {
        return Err(Error::InvalidOption(format!(
            "golden {name}: unknown format {format}: png, svg or pdf"
        )));
    }
    let path = golden_dir().join(format!("{name}.{format}"));
    record_checked(name);
    let mode = update_mode();
    let expected = match std::fs::read(&path) {
        Ok(b) => b,
        Err(_) if mode.is_some() => {
            return Err(write_update(name, &path, bytes, mode, tolerance, "missing"));
        }
        Err(e) => return Err(missing(name, &path, &e)),
    };
    let same = expected == bytes
        || (format == "pdf"
            && crate::diff::vector::normalize_pdf(&expected)
                == crate::diff::vector::normalize_pdf(bytes));
    if same {
        clear_failure(name);
        return Ok(());
    }
    let e_img = as_image(&format, &expected, &path)?;
    let a_img = as_image(&format, bytes, Path::new(&format!("{name}.{format}")))?;
    let (diff, aa) = count_differences(&e_img, &a_img, tolerance);
    if diff <= allowed(tolerance) {
        clear_failure(name);
        return Ok(());
    }
    if mode.is_some() {
        let why = format!("{diff} pixels changed");
        return Err(write_update(name, &path, bytes, mode, tolerance, &why));
    }
    let folder = failure_dir().join(name);
    write_failure(&folder, &e_img, &a_img, diff, aa, tolerance).map_err(|e| {
        differs(
            name,
            diff,
            format!("golden {name}: {diff} pixels differ; writing the report failed: {e}"),
        )
    })?;
    Err(differs(
        name,
        diff,
        format!(
            "golden {name}: {diff} pixels of the drawn {format} differ from {} ({tolerance:?}); expected, actual and diff are in {}; to accept the change: rerun with UPDATE_GOLDEN=new, then splinefig golden accept {name}",
            path.display(),
            folder.display()
        ),
    ))
}

/// [`check_file`], panicking on a mismatch: for `#[test]`s of SVG and PDF figures.
///
/// ```
/// use splinefig::golden::{GoldenTolerance, assert_file_matches};
/// let svg = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?;
/// // Panics with the report's message unless golden/docs/x.svg matches (or UPDATE_GOLDEN writes it).
/// let r = std::panic::catch_unwind(|| assert_file_matches("docs/no_such_svg", &svg, "svg", GoldenTolerance::Exact));
/// let _ = std::fs::remove_file(splinefig::golden::golden_dir().join("docs/no_such_svg.svg.new"));
/// let _ = std::fs::remove_file(splinefig::golden::golden_dir().join("docs/no_such_svg.svg"));
/// assert!(r.is_err() || std::env::var_os("UPDATE_GOLDEN").is_some());
/// # Ok::<(), splinefig::Error>(())
/// ```
#[track_caller]
pub fn assert_file_matches(name: &str, bytes: &[u8], format: &str, tolerance: GoldenTolerance) {
    if let Err(message) = check_file(name, bytes, format, tolerance) {
        panic!("{message}");
    }
}

/// [`check`], panicking on a mismatch: for `#[test]`s.
///
/// ```
/// use splinefig::golden::{GoldenTolerance, assert_matches};
/// let image = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_image()?;
/// let r = std::panic::catch_unwind(|| assert_matches("docs/no_such_png", &image, GoldenTolerance::Exact));
/// let _ = std::fs::remove_file(splinefig::golden::golden_dir().join("docs/no_such_png.png.new"));
/// let _ = std::fs::remove_file(splinefig::golden::golden_dir().join("docs/no_such_png.png"));
/// assert!(r.is_err() || std::env::var_os("UPDATE_GOLDEN").is_some());
/// # Ok::<(), splinefig::Error>(())
/// ```
#[track_caller]
pub fn assert_matches(name: &str, image: &Image, tolerance: GoldenTolerance) {
    if let Err(message) = check(name, image, tolerance) {
        panic!("{message}");
    }
}

fn write_failure(
    folder: &Path,
    expected: &Image,
    actual: &Image,
    diff: u64,
    aa: u64,
    tolerance: GoldenTolerance,
) -> Result<PathBuf> {
    std::fs::create_dir_all(folder).map_err(|source| Error::Output {
        path: folder.to_path_buf(),
        source,
    })?;
    let save = |file: &str, img: &Image| -> Result<()> {
        write_atomic(
            &folder.join(file),
            &encode_png(img, 96.0, Compression::Fast)?,
        )
    };
    save("expected.png", expected)?;
    save("actual.png", actual)?;
    // The same pair as two mirrored folders, which `splinefig diff` reads as a suite:
    // `splinefig diff target/golden-failures/expected target/golden-failures/actual
    // --junit junit.xml --report report.html` makes a CI artifact of every failure.
    if let Some(root) = folder
        .ancestors()
        .find(|a| a.file_name().is_some_and(|n| n == "golden-failures"))
    {
        let name = folder.strip_prefix(root).unwrap_or(folder);
        for (side, img) in [("expected", expected), ("actual", actual)] {
            let mut file = root.join(side).join(name).into_os_string();
            file.push(".png");
            let file = PathBuf::from(file);
            if let Some(dir) = file.parent() {
                std::fs::create_dir_all(dir).map_err(|source| Error::Output {
                    path: dir.to_path_buf(),
                    source,
                })?;
            }
            write_atomic(&file, &encode_png(img, 96.0, Compression::Fast)?)?;
        }
    }
    let overlay = compare(
        expected,
        actual,
        &DiffOptions {
            want_image: true,
            allow_size_mismatch: true,
            ..DiffOptions::default()
        },
    );
    if let Some(img) = &overlay.image {
        save("diff.png", img)?;
    }
    let report = serde_json::json!({
        "diff_pixels": diff,
        "aa_pixels": aa,
        "tolerance": format!("{tolerance:?}"),
        "expected_size": [expected.width, expected.height],
        "actual_size": [actual.width, actual.height],
        "bbox": overlay.bbox,
        "max_channel_delta": overlay.max_channel_delta,
        "rms": overlay.rms,
    });
    let path = folder.join("report.json");
    write_atomic(&path, format!("{report:#}\n").as_bytes())?;
    Ok(path)
}

/// The file that lists the golden names checked by test runs, one per line (appended by
/// every [`check`]; read by `splinefig golden prune --unused`).
///
/// ```
/// assert!(splinefig::golden::checked_list().starts_with(splinefig::golden::failure_dir().parent().unwrap()));
/// ```
pub fn checked_list() -> PathBuf {
    failure_dir().with_file_name("golden-checked.txt")
}

/// Appends `name` to [`checked_list`] (one short append: whole lines even when tests run
/// in parallel). Best effort: a read-only target folder costs nothing but the record.
fn record_checked(name: &str) {
    use std::io::Write;
    let path = checked_list();
    if let Some(dir) = path.parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    if let Ok(mut f) = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
    {
        let _ = f.write_all(format!("{name}\n").as_bytes());
    }
}

/// Removes the failure files of `name` (its folder and its mirrored expected and actual
/// images), if any.
fn clear_failure(name: &str) {
    let root = failure_dir();
    let _ = std::fs::remove_dir_all(root.join(name));
    for side in ["expected", "actual"] {
        let _ = std::fs::remove_file(root.join(side).join(format!("{name}.png")));
    }
}
