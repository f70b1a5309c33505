//! Visual regression for whole folders: approved images against new ones, in parallel.
//!
//! [`compare_dirs`] pairs the images of two folders by relative path (recursively; PNG,
//! JPEG, WebP, BMP, GIF and TIFF as the `image` crate decodes them), compares each pair with
//! [`crate::diff_files`] (byte-identical files answer without decoding) and sorts each image
//! into one of five states: passed, changed, new (only in the actual folder), deleted (only in
//! the expected folder) or failed (unreadable, with the reason). The report goes out as
//! reg-cli's `reg.json` ([`reg_json`]), as JUnit XML ([`junit_xml`]) and as one
//! self-contained HTML page ([`html::report_page`]).

pub mod html;

use std::path::{Path, PathBuf};
use std::time::Instant;

use rayon::prelude::*;
use serde::Serialize;

use crate::diff::{DiffBudget, DiffOptions, METRIC, diff_files_writing};
use crate::error::{Error, Result};

mod formats;
pub use formats::*;

/// File extensions (lower case) taken from the folders.
pub const IMAGE_EXTENSIONS: [&str; 10] = [
    "png", "jpg", "jpeg", "webp", "bmp", "gif", "tif", "tiff", "svg", "pdf",
];

/// What became of one image.
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::ItemStatus;
/// // Folders: same.png equal on both sides, moved.png changed, added.png only in actual.
/// let status: Vec<ItemStatus> = report.items.iter().map(|i| i.status).collect();
/// assert_eq!(status, [ItemStatus::New, ItemStatus::Changed, ItemStatus::Passed]);
/// assert_eq!(ItemStatus::Changed.name(), "changed");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ItemStatus {
    /// Identical, or within the tolerance.
    Passed,
    /// Different beyond the tolerance (or of another size).
    Changed,
    /// Only in the actual folder.
    New,
    /// Only in the expected folder.
    Deleted,
    /// Unreadable: the reason says why.
    Failed,
}

impl ItemStatus {
    /// The word used in summaries, reports and filters.
    pub fn name(self) -> &'static str {
        match self {
            ItemStatus::Passed => "passed",
            ItemStatus::Changed => "changed",
            ItemStatus::New => "new",
            ItemStatus::Deleted => "deleted",
            ItemStatus::Failed => "failed",
        }
    }

    /// Every state, in the order of the summary line.
    pub const ALL: [ItemStatus; 5] = [
        ItemStatus::Passed,
        ItemStatus::Changed,
        ItemStatus::New,
        ItemStatus::Deleted,
        ItemStatus::Failed,
    ];
}

/// One image of a suite.
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// // Folders: same.png equal on both sides, moved.png changed, added.png only in actual.
/// let moved = report.items.iter().find(|i| i.path == "moved.png").unwrap();
/// assert_eq!((moved.diff_pixels, moved.total_pixels, moved.reason.as_str()), (4, 4, "pixels-differ"));
/// assert_eq!(moved.bbox, Some([0, 0, 1, 1]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SuiteItem {
    /// The path relative to both folders, `/`-separated.
    pub path: String,
    /// What became of it.
    pub status: ItemStatus,
    /// Why: `identical-bytes`, `identical-pixels`, `within-tolerance`, `pixels-differ`,
    /// `size-mismatch`, `only-in-actual`, `only-in-expected`, or the error of a failed one.
    pub reason: String,
    /// Differing pixels.
    pub diff_pixels: u64,
    /// Pixels compared (the union of both sizes).
    pub total_pixels: u64,
    /// `diff_pixels / total_pixels`.
    pub diff_ratio: f64,
    /// The box of the differing pixels `[x1, y1, x2, y2]`, inclusive.
    pub bbox: Option<[u32; 4]>,
    /// Width and height of the expected image, when read.
    pub expected_size: Option<[u32; 2]>,
    /// Width and height of the actual image, when read.
    pub actual_size: Option<[u32; 2]>,
    /// Where the diff image was written (changed images, with a diff folder).
    pub diff_image: Option<PathBuf>,
    /// The approved file, when there is one.
    pub expected_file: Option<PathBuf>,
    /// The new file, when there is one.
    pub actual_file: Option<PathBuf>,
    /// Time this pair took, milliseconds.
    pub time_ms: f64,
    /// Why the diff image could not be written (the comparison's result stands).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub write_error: Option<String>,
}

/// How to compare a suite.
///
/// ```
/// use splinefig::suite::SuiteOptions;
/// use splinefig::{DiffOptions, diff::DiffBudget};
/// let lenient = SuiteOptions {
///     diff: DiffOptions { threshold: 0.2, ..Default::default() },
///     budget: DiffBudget { max_diff_pixels: Some(10), max_diff_ratio: None },
///     jobs: Some(1),
///     diff_dir: None,
/// };
/// assert_eq!(lenient.jobs, Some(1));
/// ```
#[derive(Clone, Debug, Default)]
pub struct SuiteOptions {
    /// The per-pair comparison (threshold, anti-aliasing, ignored regions, diff style...).
    pub diff: DiffOptions,
    /// When a pair passes.
    pub budget: DiffBudget,
    /// Worker threads (`None`: every core).
    pub jobs: Option<usize>,
    /// Where the diff images of changed pairs go, mirroring their paths.
    pub diff_dir: Option<PathBuf>,
}

/// The outcome of a suite.
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// // Folders: same.png equal on both sides, moved.png changed, added.png only in actual.
/// assert_eq!(report.summary(), "1 passed, 1 changed, 1 new, 0 deleted, 0 failed");
/// assert!(report.fails(false)); // a changed image always fails
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SuiteReport {
    /// The approved images.
    pub expected_dir: PathBuf,
    /// The new images.
    pub actual_dir: PathBuf,
    /// Where diff images went.
    pub diff_dir: Option<PathBuf>,
    /// Every image, sorted by path.
    pub items: Vec<SuiteItem>,
    /// Wall time of the whole comparison, milliseconds.
    pub time_ms: f64,
}

impl SuiteReport {
    /// How many images are in `status`.
    pub fn count(&self, status: ItemStatus) -> usize {
        self.items.iter().filter(|i| i.status == status).count()
    }

    /// `N passed, M changed, K new, L deleted, F failed`.
    pub fn summary(&self) -> String {
        ItemStatus::ALL
            .iter()
            .map(|s| format!("{} {}", self.count(*s), s.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// True when the suite fails: a changed or failed image, or (with `strict`) a new or
    /// deleted one.
    pub fn fails(&self, strict: bool) -> bool {
        self.fails_under(Strictness::both(strict))
    }

    /// True when the suite fails under `rules`: a changed or failed image always, a new or
    /// deleted one as `rules` say.
    pub fn fails_under(&self, rules: Strictness) -> bool {
        self.items.iter().any(|i| rules.fails(i.status))
    }
}

/// Which images only on one side fail a suite. The CLI's default fails both (a missing
/// baseline is a failure, as in pytest-mpl, insta and Playwright).
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::{ItemStatus, Strictness};
/// let only_deleted = Strictness { new_fails: false, deleted_fails: true };
/// assert!(!only_deleted.fails(ItemStatus::New));
/// assert!(Strictness::both(true).fails(ItemStatus::Deleted));
/// assert!(report.fails_under(only_deleted)); // moved.png changed
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Strictness {
    /// Images only in the actual folder fail.
    pub new_fails: bool,
    /// Images only in the expected folder fail.
    pub deleted_fails: bool,
}

impl Strictness {
    /// Both kinds fail (`true`) or pass (`false`).
    pub fn both(fail: bool) -> Strictness {
        Strictness {
            new_fails: fail,
            deleted_fails: fail,
        }
    }

    /// True when an image of `status` fails the suite.
    pub fn fails(self, status: ItemStatus) -> bool {
        match status {
            ItemStatus::Changed | ItemStatus::Failed => true,
            ItemStatus::New => self.new_fails,
            ItemStatus::Deleted => self.deleted_fails,
            ItemStatus::Passed => false,
        }
    }
}

impl SuiteReport {
    /// The command that accepts this suite's changes (`splinefig diff E A --update`, with
    /// `--prune` when images were deleted), quoted for a POSIX shell.
    pub fn accept_command(&self) -> String {
        let q = |p: &Path| shell_quote(&crate::util::escape::escape_os(p.as_os_str()));
        let prune = if self.count(ItemStatus::Deleted) > 0 {
            " --prune"
        } else {
            ""
        };
        format!(
            "splinefig diff {} {} --update{prune}",
            q(&self.expected_dir),
            q(&self.actual_dir)
        )
    }
}

/// `s` as one word for a POSIX shell: as it is when it holds only safe characters, else in
/// single quotes.
///
/// ```
/// use splinefig::suite::shell_quote;
/// assert_eq!(shell_quote("golden/a.png"), "golden/a.png");
/// assert_eq!(shell_quote("it's here"), "'it'\\''s here'");
/// ```
pub fn shell_quote(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./:@%+=,".contains(c))
    {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// True for a file name with one of [`IMAGE_EXTENSIONS`] (any case).
///
/// ```
/// use splinefig::suite::is_image;
/// use std::path::Path;
/// assert!(is_image(Path::new("a/b.PNG")) && !is_image(Path::new("notes.txt")));
/// ```
pub fn is_image(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| IMAGE_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
}

/// The images under `dir`, as sorted `/`-separated paths relative to it (shown as
/// [`display_name`] gives them).
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::images_in;
/// assert_eq!(images_in(a.path())?, ["added.png", "moved.png", "same.png"]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn images_in(dir: &Path) -> Result<Vec<String>> {
    Ok(image_files(dir)?.iter().map(|p| display_name(p)).collect())
}

/// The images under `dir` as relative paths, sorted by their bytes: the real names, so
/// that two files whose names are not UTF-8 stay two files.
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::image_files;
/// assert_eq!(image_files(e.path())?, [std::path::Path::new("moved.png"), std::path::Path::new("same.png")]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn image_files(dir: &Path) -> Result<Vec<PathBuf>> {
    if !dir.is_dir() {
        return Err(Error::Io {
            path: dir.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "not a folder"),
        });
    }
    let files = crate::util::walk::files(dir, true, &|p| is_image(p))?;
    let mut out: Vec<PathBuf> = files
        .iter()
        .filter_map(|p| Some(p.strip_prefix(dir).ok()?.to_path_buf()))
        .collect();
    out.sort();
    out.dedup();
    Ok(out)
}

/// A relative path as shown in summaries, reports and JSON: `/`-separated, bytes that are
/// not UTF-8 as `\xNN` and control characters as escapes (`\u{1b}`), so that no two
/// files share a name and no name acts on a terminal.
///
/// ```
/// use splinefig::suite::display_name;
/// assert_eq!(display_name(std::path::Path::new("plots/a\u{1b}.png")), "plots/a\\u{1b}.png");
/// ```
pub fn display_name(rel: &Path) -> String {
    let parts: Vec<String> = rel
        .components()
        .map(|c| crate::util::escape::escape_os(c.as_os_str()))
        .collect();
    parts.join("/")
}

/// The diff image's path for item `rel` below `dir`: the same path, with `.png` added
/// when the image is not a PNG (`a/b.jpg` -> `a/b.jpg.png`).
///
/// ```
/// use splinefig::suite::diff_path;
/// use std::path::Path;
/// assert_eq!(diff_path(Path::new("diffs"), "a/b.jpg"), Path::new("diffs/a/b.jpg.png"));
/// assert_eq!(diff_path(Path::new("diffs"), "a/b.png"), Path::new("diffs/a/b.png"));
/// ```
pub fn diff_path(dir: &Path, rel: &str) -> PathBuf {
    let p = dir.join(rel);
    let png = Path::new(rel)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if png {
        p
    } else {
        let mut s = p.into_os_string();
        s.push(".png");
        PathBuf::from(s)
    }
}

/// One pair to compare: the relative path and the two files (either may be missing).
///
/// ```
/// use splinefig::suite::{ItemStatus, Pair, SuiteOptions, compare_pairs};
/// let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// splinefig::Image::new(2, 2).unwrap().save(e.path().join("old.png"))?;
/// let pair = Pair { path: "old.png".into(), expected: Some(e.path().join("old.png")), actual: None, refused: None };
/// let report = compare_pairs(&[pair], e.path(), a.path(), &SuiteOptions::default())?;
/// assert_eq!(report.items[0].status, ItemStatus::Deleted);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct Pair {
    /// The item's name.
    pub path: String,
    /// The approved file, if any.
    pub expected: Option<PathBuf>,
    /// The new file, if any.
    pub actual: Option<PathBuf>,
    /// Why neither file may be read (a link that leads outside its folder).
    pub refused: Option<String>,
}

/// The reason a file found in `root` may not be read: it is a link leading outside the
/// folder.
fn leaves(root_full: &Path, file: &Path, which: &str) -> Option<String> {
    let target = crate::util::output::full_path(file);
    (!target.starts_with(root_full)).then(|| {
        format!(
            "a link leading outside the {which} folder (to {}): not read",
            crate::util::escape::escape_os(target.as_os_str())
        )
    })
}

/// Compares the images of two folders (see the module docs). An image that is a link
/// leading outside its folder is reported as failed, and nothing of it is read.
///
/// A diff folder inside one of the folders is not part of the comparison: its images are
/// left out of both walks.
///
/// ```
/// use splinefig::Image;
/// use splinefig::suite::{SuiteOptions, compare_dirs};
///
/// let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// let img = Image::from_rgba8(1, 1, vec![0, 0, 0, 255]).unwrap();
/// img.save(e.path().join("fig.png"))?;
/// img.save(a.path().join("fig.png"))?;
/// img.save(a.path().join("extra.png"))?; // new in actual
/// let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// assert_eq!(report.items.len(), 2);
/// println!("{}", report.summary());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn compare_dirs(expected: &Path, actual: &Path, opts: &SuiteOptions) -> Result<SuiteReport> {
    let (e_root, a_root) = (
        crate::util::output::full_path(expected),
        crate::util::output::full_path(actual),
    );
    let diff_full = opts.diff_dir.as_deref().map(crate::util::output::full_path);
    let outside_diffs = |root: &Path, files: Vec<PathBuf>| -> Vec<PathBuf> {
        match &diff_full {
            Some(d) if d.starts_with(root) => files
                .into_iter()
                .filter(|rel| !root.join(rel).starts_with(d))
                .collect(),
            _ => files,
        }
    };
    let e = outside_diffs(&e_root, image_files(expected)?);
    let a = outside_diffs(&a_root, image_files(actual)?);
    let mut names: Vec<&PathBuf> = e.iter().chain(&a).collect();
    names.sort();
    names.dedup();
    let pairs: Vec<Pair> = names
        .into_iter()
        .map(|n| {
            let ef = e.binary_search(n).is_ok().then(|| expected.join(n));
            let af = a.binary_search(n).is_ok().then(|| actual.join(n));
            let refused = ef
                .as_deref()
                .and_then(|f| leaves(&e_root, f, "expected"))
                .or_else(|| af.as_deref().and_then(|f| leaves(&a_root, f, "actual")));
            Pair {
                path: display_name(n),
                expected: ef,
                actual: af,
                refused,
            }
        })
        .collect();
    compare_pairs(&pairs, expected, actual, opts)
}

/// Compares given pairs in parallel (the folders are only recorded in the report).
///
/// ```
/// use splinefig::suite::{ItemStatus, Pair, SuiteOptions, compare_pairs};
/// let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// splinefig::Image::new(2, 2).unwrap().save(e.path().join("x.png"))?;
/// splinefig::Image::new(2, 2).unwrap().save(a.path().join("y.png"))?;
/// // Any two files, named as one item: here x.png approved, y.png drawn.
/// let pair = Pair { path: "x.png".into(), expected: Some(e.path().join("x.png")), actual: Some(a.path().join("y.png")), refused: None };
/// let report = compare_pairs(&[pair], e.path(), a.path(), &SuiteOptions::default())?;
/// assert_eq!(report.items[0].status, ItemStatus::Passed);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn compare_pairs(
    pairs: &[Pair],
    expected_dir: &Path,
    actual_dir: &Path,
    opts: &SuiteOptions,
) -> Result<SuiteReport> {
    let start = Instant::now();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs.unwrap_or(0))
        .build()
        .map_err(|e| Error::InvalidOption(format!("cannot start worker threads: {e}")))?;
    let items: Vec<SuiteItem> =
        pool.install(|| pairs.par_iter().map(|p| compare_one(p, opts)).collect());
    Ok(SuiteReport {
        expected_dir: expected_dir.to_path_buf(),
        actual_dir: actual_dir.to_path_buf(),
        diff_dir: opts.diff_dir.clone(),
        items,
        time_ms: start.elapsed().as_secs_f64() * 1e3,
    })
}

fn size_of(path: &Path) -> Option<[u32; 2]> {
    image::ImageReader::open(path)
        .ok()?
        .with_guessed_format()
        .ok()?
        .into_dimensions()
        .ok()
        .map(|(w, h)| [w, h])
}

fn compare_one(p: &Pair, opts: &SuiteOptions) -> SuiteItem {
    let start = Instant::now();
    let mut item = SuiteItem {
        path: p.path.clone(),
        status: ItemStatus::Passed,
        reason: String::new(),
        diff_pixels: 0,
        total_pixels: 0,
        diff_ratio: 0.0,
        bbox: None,
        expected_size: None,
        actual_size: None,
        diff_image: None,
        expected_file: p.expected.clone(),
        actual_file: p.actual.clone(),
        time_ms: 0.0,
        write_error: None,
    };
    if let Some(why) = &p.refused {
        item.status = ItemStatus::Failed;
        item.reason = why.clone();
        item.time_ms = start.elapsed().as_secs_f64() * 1e3;
        return item;
    }
    match (&p.expected, &p.actual) {
        (Some(e), Some(a)) => {
            let out = opts.diff_dir.as_ref().map(|d| diff_path(d, &p.path));
            let write = |path: &Path, png: &[u8]| -> Result<()> {
                let Some(root) = &opts.diff_dir else {
                    return crate::util::output::write_atomic(path, png);
                };
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent).map_err(|source| Error::Output {
                        path: parent.to_path_buf(),
                        source,
                    })?;
                }
                crate::util::output::write_within(root, path, png).map(|_| ())
            };
            match diff_files_writing(e, a, &opts.diff, opts.budget, out.as_deref(), &write) {
                Ok((r, write_error)) => {
                    item.status = if r.result == crate::diff::DiffResult::Fail {
                        ItemStatus::Changed
                    } else {
                        ItemStatus::Passed
                    };
                    item.reason = r.reason.to_string();
                    item.diff_pixels = r.diff_pixels;
                    item.total_pixels = r.total_pixels;
                    item.diff_ratio = r.diff_ratio;
                    item.bbox = r.bbox;
                    item.expected_size = Some([r.expected.width, r.expected.height]);
                    item.actual_size = Some([r.actual.width, r.actual.height]);
                    item.diff_image = r.diff_image.map(PathBuf::from);
                    item.write_error = write_error.map(|e| write_reason(&e));
                }
                Err(err) => {
                    item.status = ItemStatus::Failed;
                    item.reason = err.to_string();
                }
            }
        }
        (None, Some(a)) => {
            item.status = ItemStatus::New;
            item.reason = "only-in-actual".into();
            item.actual_size = size_of(a);
        }
        (Some(e), None) => {
            item.status = ItemStatus::Deleted;
            item.reason = "only-in-expected".into();
            item.expected_size = size_of(e);
        }
        (None, None) => {
            item.status = ItemStatus::Failed;
            item.reason = "in neither folder".into();
        }
    }
    item.time_ms = start.elapsed().as_secs_f64() * 1e3;
    item
}

/// The reason of a failed write without its path (one reason for many images).
fn write_reason(e: &Error) -> String {
    match e {
        Error::Output { source, .. } | Error::Io { source, .. } => source.to_string(),
        other => other.to_string(),
    }
}

/// `--update`: copies each changed and new image from ACTUAL over EXPECTED (atomically, one
/// file at a time) and, with `prune`, deletes the deleted ones; returns the lines to print
/// (`updated PATH`, `added PATH`, `removed PATH`).
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::update;
/// let lines = update(&report, false)?;
/// assert_eq!(lines.len(), 2); // moved.png updated, added.png added
/// assert!(e.path().join("added.png").is_file());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn update(r: &SuiteReport, prune: bool) -> Result<Vec<String>> {
    let mut lines = Vec::new();
    for i in &r.items {
        let (Some(e), Some(a)) = (
            i.expected_file
                .clone()
                .or_else(|| i.actual_file.as_ref().and_then(|a| mirror(a, r))),
            i.actual_file.clone(),
        ) else {
            if i.status == ItemStatus::Deleted
                && prune
                && let Some(e) = &i.expected_file
            {
                // Removing a link removes the link, never what it points to.
                std::fs::remove_file(e).map_err(|source| Error::Output {
                    path: e.clone(),
                    source,
                })?;
                lines.push(format!("removed {}", i.path));
            }
            continue;
        };
        if !matches!(i.status, ItemStatus::Changed | ItemStatus::New) {
            continue;
        }
        let bytes = std::fs::read(&a).map_err(|source| Error::Io {
            path: a.clone(),
            source,
        })?;
        if let Some(parent) = e.parent() {
            std::fs::create_dir_all(parent).map_err(|source| Error::Output {
                path: parent.to_path_buf(),
                source,
            })?;
        }
        let replaced = crate::util::output::write_within(&r.expected_dir, &e, &bytes)?;
        lines.push(format!(
            "{} {}{}",
            if i.status == ItemStatus::New {
                "added"
            } else {
                "updated"
            },
            i.path,
            if replaced {
                " (it was a link leading outside the expected folder: the link was replaced, its target left as it was)"
            } else {
                ""
            }
        ));
    }
    Ok(lines)
}

/// Where the actual file `a` goes below the expected folder: the same relative path.
fn mirror(a: &Path, r: &SuiteReport) -> Option<PathBuf> {
    a.strip_prefix(&r.actual_dir)
        .ok()
        .map(|rel| r.expected_dir.join(rel))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diff_images_mirror_the_path_and_stay_png() {
        let d = Path::new("out");
        assert_eq!(diff_path(d, "a/b.png"), Path::new("out/a/b.png"));
        assert_eq!(diff_path(d, "a/b.JPG"), Path::new("out/a/b.JPG.png"));
        assert!(is_image(Path::new("x.TIFF")) && is_image(Path::new("x.svg")));
        assert!(!is_image(Path::new("notes.txt")));
    }

    #[test]
    fn xml_escapes_markup_and_drops_controls() {
        assert_eq!(escape_xml("a<b>&\"'\u{1}c"), "a&lt;b&gt;&amp;&quot;&apos;c");
    }
}
