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
use crate::output::write_atomic;
use crate::png_out::Compression;
use crate::png_out::encode_png;
use crate::raster::Image;

pub use crate::error::GoldenFailure;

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

/// The golden folder for the `splinefig golden` command run in `cwd`: `golden/` beside the
/// nearest `Cargo.toml` above it (the package root, as the library's `CARGO_MANIFEST_DIR`),
/// else `./golden`.
///
/// ```
/// use splinefig::golden::find_golden_dir;
/// let root = tempfile::tempdir()?;
/// std::fs::write(root.path().join("Cargo.toml"), "")?;
/// std::fs::create_dir_all(root.path().join("src/deep"))?;
/// assert_eq!(find_golden_dir(&root.path().join("src/deep")), root.path().join("golden"));
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn find_golden_dir(cwd: &Path) -> PathBuf {
    cwd.ancestors()
        .find(|d| d.join("Cargo.toml").is_file())
        .map_or_else(|| cwd.join("golden"), |d| d.join("golden"))
}

/// The goldens (names without `.png`) under `dir` that are not in the `checked` names.
///
/// # Errors
/// When `dir` cannot be walked.
///
/// ```
/// use splinefig::{Image, golden::unused};
/// let dir = tempfile::tempdir()?;
/// Image::new(1, 1).unwrap().save(dir.path().join("a.png"))?;
/// Image::new(1, 1).unwrap().save(dir.path().join("b.png"))?;
/// let checked = ["a".to_string()].into_iter().collect();
/// assert_eq!(unused(dir.path(), &checked)?, ["b"]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn unused(dir: &Path, checked: &std::collections::HashSet<String>) -> Result<Vec<String>> {
    let files = crate::walk::files(dir, true, &|p| p.extension().is_some_and(|e| e == "png"))?;
    let mut out: Vec<String> = files
        .iter()
        .filter_map(|p| {
            p.strip_prefix(dir)
                .ok()?
                .to_str()?
                .strip_suffix(".png")
                .map(|n| n.replace('\\', "/"))
        })
        .filter(|n| !checked.contains(n))
        .collect();
    out.sort();
    Ok(out)
}

/// Names (paths under `dir` without `.png`) of the pending `.png.new` goldens, sorted.
///
/// # Errors
/// When `dir` is not a folder (missing, or a file).
///
/// ```
/// use splinefig::{Image, golden::pending};
/// let dir = tempfile::tempdir()?;
/// Image::new(1, 1).unwrap().save(dir.path().join("new_case.png"))?;
/// std::fs::rename(dir.path().join("new_case.png"), dir.path().join("new_case.png.new"))?;
/// assert_eq!(pending(dir.path())?, ["new_case"]);
/// assert!(pending(&dir.path().join("missing")).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn pending(dir: &Path) -> Result<Vec<String>> {
    if !dir.is_dir() {
        return Err(Error::Io {
            path: dir.to_path_buf(),
            source: std::io::Error::new(
                std::io::ErrorKind::NotFound,
                if dir.exists() {
                    "not a folder: --dir names the golden folder"
                } else {
                    "no such folder: --dir names the golden folder"
                },
            ),
        });
    }
    let files = crate::walk::files(dir, true, &|p| {
        p.to_str()
            .is_some_and(|s| FORMATS.iter().any(|f| s.ends_with(&format!(".{f}.new"))))
    })?;
    let mut out: Vec<String> = files
        .iter()
        .filter_map(|p| {
            let rel = p.strip_prefix(dir).ok()?.to_str()?;
            FORMATS
                .iter()
                .find_map(|f| rel.strip_suffix(&format!(".{f}.new")))
                .map(|n| n.replace('\\', "/"))
        })
        .collect();
    out.sort();
    out.dedup();
    Ok(out)
}

/// The path of golden `name` with `suffix` (`.png`, `.png.new`) under `dir`, refused when
/// it resolves outside the folder (a symlink to elsewhere, `..`).
fn inside(dir: &Path, name: &str, suffix: &str) -> Result<PathBuf> {
    let path = dir.join(format!("{name}{suffix}"));
    let outside = |why: &str| {
        Error::InvalidOption(format!(
            "golden {name}: {} {why}; refusing to touch it",
            path.display()
        ))
    };
    let root = std::fs::canonicalize(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    // The folder holding the file must resolve inside the golden folder, and so must the
    // file itself when it exists (it may be a symlink).
    let parent = path.parent().unwrap_or(dir);
    let real_parent = std::fs::canonicalize(parent)
        .map_err(|_| outside("is in no folder under the golden folder"))?;
    if !real_parent.starts_with(&root) {
        return Err(outside("resolves outside the golden folder"));
    }
    if let Ok(real) = std::fs::canonicalize(&path)
        && !real.starts_with(&root)
    {
        return Err(outside("resolves outside the golden folder"));
    }
    Ok(path)
}

/// One line about a pending golden: new, or how many pixels changed.
///
/// ```
/// use splinefig::{Image, golden::review_line};
/// let dir = tempfile::tempdir()?;
/// Image::new(4, 3).unwrap().save(dir.path().join("c.png"))?;
/// std::fs::rename(dir.path().join("c.png"), dir.path().join("c.png.new"))?;
/// assert_eq!(review_line(dir.path(), "c")?, "c: new golden, 4x3");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn review_line(dir: &Path, name: &str) -> Result<String> {
    let f = pending_format(dir, name);
    let new_path = dir.join(format!("{name}.{f}.new"));
    let old_path = dir.join(format!("{name}.{f}"));
    let read = |p: &Path| -> Result<Image> {
        let bytes = std::fs::read(p).map_err(|source| Error::Io {
            path: p.to_path_buf(),
            source,
        })?;
        as_image(f, &bytes, p)
    };
    let new = read(&new_path)?;
    if !old_path.exists() {
        return Ok(format!("{name}: new golden, {}x{}", new.width, new.height));
    }
    let old = read(&old_path)?;
    if (old.width, old.height) != (new.width, new.height) {
        return Ok(format!(
            "{name}: size {}x{} -> {}x{}",
            old.width, old.height, new.width, new.height
        ));
    }
    let c = compare(&old, &new, &DiffOptions::default());
    let exact = exact_differences(&old, &new);
    let bbox = c.bbox.map_or_else(
        || "none".into(),
        |b| format!("{}:{}-{}:{}", b[0], b[1], b[2], b[3]),
    );
    // The metric the test checks with first, the other beside it, labelled.
    Ok(match pending_metric(dir, name) {
        GoldenTolerance::Exact => format!(
            "{name}: {exact} pixels differ by more than 1, {} perceptually ({} anti-aliased), bbox {bbox}",
            c.diff_pixels, c.aa_pixels
        ),
        GoldenTolerance::Perceptual { threshold, .. } => {
            let t = compare(
                &old,
                &new,
                &DiffOptions {
                    threshold,
                    ..DiffOptions::default()
                },
            );
            format!(
                "{name}: {} pixels differ perceptually (threshold {threshold}, as the test checks; {} anti-aliased), {exact} by more than 1, bbox {bbox}",
                t.diff_pixels, t.aa_pixels
            )
        }
    })
}

/// Beside a pending golden, the metric its test checks with (`<file>.json`:
/// `{"metric": "exact"}` or `{"metric": "perceptual", "threshold": t, "max_diff_pixels": n}`),
/// so that `golden review` counts the pixels as the test did.
fn write_metric(pending: &Path, tolerance: GoldenTolerance) {
    let json = match tolerance {
        GoldenTolerance::Exact => serde_json::json!({"metric": "exact"}),
        GoldenTolerance::Perceptual {
            threshold,
            max_diff_pixels,
        } => serde_json::json!({
            "metric": "perceptual",
            "threshold": threshold,
            "max_diff_pixels": max_diff_pixels,
        }),
    };
    let _ = write_atomic(&metric_file(pending), format!("{json}\n").as_bytes());
}

fn metric_file(pending: &Path) -> PathBuf {
    let mut s = pending.as_os_str().to_os_string();
    s.push(".json");
    PathBuf::from(s)
}

/// Why `name` is not among `pending` (the names [`pending`] gives for `dir`), for a message:
/// the closest pending name (" (did you mean `...`?)"), that nothing is pending, or that
/// `name` is an approved golden with no pending image.
///
/// ```
/// use splinefig::golden::not_pending_hint;
/// let dir = tempfile::tempdir()?;
/// let pending = ["axes_log".to_string()];
/// assert!(not_pending_hint(dir.path(), "axes_lgo", &pending).contains("axes_log"));
/// assert_eq!(not_pending_hint(dir.path(), "x", &[]), " (nothing is pending)");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn not_pending_hint(dir: &Path, name: &str, pending: &[String]) -> String {
    if dir.join(format!("{name}.png")).is_file() {
        return format!(" ({name}.png is approved; it has no pending {name}.png.new)");
    }
    if pending.is_empty() {
        return " (nothing is pending)".into();
    }
    crate::suggest::hint(name, pending.iter().map(String::as_str))
}

/// The metric a pending golden's test checks with (as `write_metric` records it); `Exact`, the
/// default of splinefig's goldens, when none was recorded.
///
/// ```
/// use splinefig::golden::{GoldenTolerance, pending_metric};
/// let dir = tempfile::tempdir()?;
/// assert_eq!(pending_metric(dir.path(), "none_recorded"), GoldenTolerance::Exact);
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn pending_metric(dir: &Path, name: &str) -> GoldenTolerance {
    let f = pending_format(dir, name);
    let path = metric_file(&dir.join(format!("{name}.{f}.new")));
    let Ok(text) = std::fs::read_to_string(path) else {
        return GoldenTolerance::Exact;
    };
    let v: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
    match v["metric"].as_str() {
        Some("perceptual") => GoldenTolerance::Perceptual {
            threshold: v["threshold"].as_f64().unwrap_or(0.1),
            max_diff_pixels: v["max_diff_pixels"].as_u64().unwrap_or(0),
        },
        _ => GoldenTolerance::Exact,
    }
}

/// The formats a golden can have, by extension: PNG images, SVG and PDF figures.
pub const FORMATS: [&str; 3] = ["png", "svg", "pdf"];

/// The extension of the pending file of `name` (`png` when there is none).
fn pending_format(dir: &Path, name: &str) -> &'static str {
    FORMATS
        .iter()
        .find(|f| dir.join(format!("{name}.{f}.new")).exists())
        .copied()
        .unwrap_or("png")
}

/// Replaces the golden `name` by its pending `.png.new` (or `.svg.new`, `.pdf.new`; both
/// must be inside `dir`).
///
/// ```
/// use splinefig::{Image, golden::{accept, pending}};
/// let dir = tempfile::tempdir()?;
/// Image::new(1, 1).unwrap().save(dir.path().join("c.png.new.png"))?;
/// std::fs::rename(dir.path().join("c.png.new.png"), dir.path().join("c.png.new"))?;
/// accept(dir.path(), "c")?;
/// assert!(dir.path().join("c.png").is_file() && pending(dir.path())?.is_empty());
/// assert!(accept(dir.path(), "../outside").is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn accept(dir: &Path, name: &str) -> Result<()> {
    let f = pending_format(dir, name);
    let new_path = inside(dir, name, &format!(".{f}.new"))?;
    let old_path = inside(dir, name, &format!(".{f}"))?;
    let _ = std::fs::remove_file(metric_file(&new_path));
    std::fs::rename(&new_path, old_path).map_err(|source| Error::Output {
        path: new_path,
        source,
    })
}

/// Deletes the pending `.png.new` of `name` (which must be inside `dir`).
///
/// ```
/// use splinefig::{Image, golden::{pending, reject}};
/// let dir = tempfile::tempdir()?;
/// Image::new(1, 1).unwrap().save(dir.path().join("c.png.new.png"))?;
/// std::fs::rename(dir.path().join("c.png.new.png"), dir.path().join("c.png.new"))?;
/// reject(dir.path(), "c")?;
/// assert!(pending(dir.path())?.is_empty() && !dir.path().join("c.png").exists());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn reject(dir: &Path, name: &str) -> Result<()> {
    let f = pending_format(dir, name);
    let new_path = inside(dir, name, &format!(".{f}.new"))?;
    let _ = std::fs::remove_file(metric_file(&new_path));
    std::fs::remove_file(&new_path).map_err(|source| Error::Output {
        path: new_path,
        source,
    })
}
