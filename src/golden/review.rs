//! The `splinefig golden` command's work on a golden folder: unused and pending goldens, review lines, accept and reject.

use crate::error::{Error, Result};
use crate::golden::{GoldenTolerance, Path, PathBuf, as_image, exact_differences};
use crate::util::output::write_atomic;
use crate::{DiffOptions, Image, compare};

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
    let files =
        crate::util::walk::files(dir, true, &|p| p.extension().is_some_and(|e| e == "png"))?;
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
    let files = crate::util::walk::files(dir, true, &|p| {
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

/// The approved and the pending file of `name` (`<name>.<format>` and `<name>.<format>.new`,
/// the format of its pending file), both checked to resolve inside `dir`: every golden
/// command reads, writes and removes only through this (and [`accept`], [`reject`]).
///
/// # Errors
/// [`Error::InvalidOption`] when either leaves the folder (a link to elsewhere, `..`).
///
/// ```
/// use splinefig::golden::pending_files;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("c.png.new"), b"")?;
/// let (golden, new) = pending_files(dir.path(), "c")?;
/// assert!(golden.ends_with("c.png") && new.ends_with("c.png.new"));
/// assert!(pending_files(dir.path(), "../c").is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn pending_files(dir: &Path, name: &str) -> Result<(PathBuf, PathBuf)> {
    let f = pending_format(dir, name);
    Ok((
        inside(dir, name, &format!(".{f}"))?,
        inside(dir, name, &format!(".{f}.new"))?,
    ))
}

/// The approved golden `name` (`<name>.png`) when it resolves inside `dir` (see
/// [`pending_files`]).
///
/// # Errors
/// As [`pending_files`].
pub fn golden_file(dir: &Path, name: &str) -> Result<PathBuf> {
    inside(dir, name, ".png")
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
    let (old_path, new_path) = pending_files(dir, name)?;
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
pub(super) fn write_metric(pending: &Path, tolerance: GoldenTolerance) {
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
    crate::util::suggest::hint(name, pending.iter().map(String::as_str))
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
///
/// ```
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("fig.svg.new"), "<svg/>")?;
/// assert_eq!(splinefig::golden::pending_format(dir.path(), "fig"), "svg");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn pending_format(dir: &Path, name: &str) -> &'static str {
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
