//! Batch rendering: many point files to PNGs in parallel, one failure never costing the rest.
//!
//! [`plan`] turns files, folders and glob patterns into jobs whose outputs mirror the
//! inputs' paths below the folder given (`data/a/x.csv` -> `OUT/a/x.png`) and refuses two
//! inputs that would write the same output. [`run`] renders the jobs on a thread pool; each
//! job reads, fits, renders and writes its PNG atomically, and only its [`Entry`] (a few
//! strings) is kept, so memory does not grow with the number of files.

pub mod manifest;
mod outputs;
pub mod sheets;

pub use outputs::{SOURCE_KEY, remove_stale_temporaries};
use outputs::{modified, readable_output, recorded_source, refuse_special_output};

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::display::display_list;
use crate::error::{Error, Result};
use crate::fit::fit_point_file;
use crate::input::{ReadOptions, parse_points, read_points, read_source};
use crate::render::{OutputFormat, encode};
use crate::scene::build_figure;
use crate::spline::FitOptions;
use crate::style::Style;
use crate::util::output;
use crate::view::Projection;
use crate::view::View;

/// Extensions of point files taken from folders.
pub const POINT_EXTENSIONS: [&str; 4] = ["csv", "tsv", "txt", "dat"];

/// One file to render.
///
/// ```
/// use splinefig::batch::plan;
/// let dir = tempfile::tempdir()?;
/// std::fs::create_dir(dir.path().join("runs"))?;
/// std::fs::write(dir.path().join("runs/a.csv"), "0 0\n1 1\n2 0\n")?;
/// let jobs = plan(&[dir.path().to_path_buf()], true, std::path::Path::new("figs"))?;
/// assert_eq!(jobs[0].relative, "runs/a.csv");
/// assert_eq!(jobs[0].output, std::path::Path::new("figs/runs/a.png"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Job {
    /// The point file.
    pub input: PathBuf,
    /// Its path relative to the folder (or glob base) it was found under, `/`-separated.
    pub relative: String,
    /// The PNG to write.
    pub output: PathBuf,
}

/// What happened to a job.
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// use splinefig::batch::Status;
/// // a.csv and b.csv in one folder, rendered into out/.
/// assert!(entries.iter().all(|e| e.status == Status::Rendered));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Rendered and written.
    Rendered,
    /// Skipped: the output is newer than the input.
    UpToDate,
    /// Not rendered; see the error.
    Failed,
}

/// The record of one job (an entry of the manifest).
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// // a.csv and b.csv in one folder, rendered into out/.
/// let e = &entries[0];
/// assert_eq!((e.relative.as_str(), e.error.as_deref()), ("a.csv", None));
/// assert_eq!(e.sha256.as_ref().map(String::len), Some(64));
/// assert!(out.join("a.png").is_file());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Entry {
    /// The point file.
    pub input: String,
    /// Its path relative to the folder (or glob base) it was found under, `/`-separated:
    /// what its shard is computed from ([`shard_of`]).
    #[serde(default)]
    pub relative: String,
    /// The PNG.
    pub output: String,
    /// What happened.
    pub status: Status,
    /// Why it failed.
    #[serde(default)]
    pub error: Option<String>,
    /// SHA-256 of the PNG written (or found up to date), hex.
    #[serde(default)]
    pub sha256: Option<String>,
    /// SHA-256 of what the PNG is made from (this version, the effective options and the
    /// input's bytes), hex; recorded in the PNG as the tEXt entry `splinefig-source`.
    #[serde(default)]
    pub source_sha256: Option<String>,
    /// Time spent on this file, milliseconds.
    #[serde(default)]
    pub ms: f64,
    /// What the reader, the fit and the figure said of this file: warnings, and notes
    /// (`note: ...`, what a line was taken for), as `render` prints them.
    #[serde(default)]
    pub warnings: Vec<String>,
}

impl Entry {
    /// The entry of a job that failed (or has not run yet) for `why`.
    fn failed(input: &Path, relative: &str, output: &Path, why: Option<String>) -> Entry {
        Entry {
            input: input.display().to_string(),
            relative: relative.to_string(),
            output: output.display().to_string(),
            status: Status::Failed,
            error: why,
            sha256: None,
            source_sha256: None,
            ms: 0.0,
            warnings: Vec::new(),
        }
    }

    /// The entry once its job is done: rendered or up to date, with the figure's and its
    /// source's hashes (`result`: and whether it was drawn), or failed with the error; what
    /// the job said and the time since `start`.
    fn finished(
        mut self,
        result: Result<(String, String, bool)>,
        said: Vec<String>,
        start: Instant,
    ) -> Entry {
        match result {
            Ok((sha, source, rendered)) => {
                self.status = if rendered {
                    Status::Rendered
                } else {
                    Status::UpToDate
                };
                self.sha256 = Some(sha);
                self.source_sha256 = Some(source);
            }
            Err(e) => self.error = Some(e.to_string()),
        }
        self.warnings = said;
        self.ms = start.elapsed().as_secs_f64() * 1e3;
        self
    }
}

/// How to run a batch.
///
/// ```
/// use splinefig::batch::BatchOptions;
/// let opts = BatchOptions { jobs: Some(2), skip_up_to_date: true, ..Default::default() };
/// assert_eq!(opts.format, splinefig::OutputFormat::Png);
/// ```
#[derive(Clone, Debug)]
pub struct BatchOptions {
    /// Worker threads; `None` for all cores.
    pub jobs: Option<usize>,
    /// Skip inputs whose output is not older than the input (like make).
    pub skip_up_to_date: bool,
    /// One data window for all figures, from a first pass over every input.
    pub shared_axes: bool,
    /// How to read the files.
    pub read: ReadOptions,
    /// How to fit.
    pub fit: FitOptions,
    /// How to draw.
    pub style: Style,
    /// The style file the style came from: with `skip_up_to_date`, an output older than it
    /// is re-rendered too.
    pub style_file: Option<PathBuf>,
    /// The figures' format (the outputs' extension follows it).
    pub format: OutputFormat,
    /// Every file the batch reads (all inputs, the style file, the font): a job whose
    /// output would replace one fails.
    pub inputs: output::Inputs,
    /// The folder the outputs belong in (`batch --out-dir`). When set, nothing is read or
    /// written outside it: an output that is a link to a file outside is replaced by the
    /// figure (a note says so; the linked file is untouched), a link to an outside file is
    /// never read back for `skip_up_to_date`, and an output whose folder is a link leading
    /// outside fails.
    pub out_dir: Option<PathBuf>,
    /// Keep the routine notes (a header row read, the aspect chosen) in what each file
    /// said (`batch -v`); without it they are left out of the counts and the manifest.
    pub verbose: bool,
}

impl Default for BatchOptions {
    /// Every core, every file rendered, each figure its own window, the default reader, fit
    /// and style, PNG, no output folder enforced.
    fn default() -> BatchOptions {
        BatchOptions {
            jobs: None,
            skip_up_to_date: false,
            shared_axes: false,
            read: ReadOptions::default(),
            fit: FitOptions::default(),
            style: Style::default(),
            style_file: None,
            format: OutputFormat::Png,
            inputs: output::Inputs::new(),
            out_dir: None,
            verbose: false,
        }
    }
}

/// True when `s` holds a glob pattern's characters (`*`, `?`, `[`).
pub(crate) fn has_glob(s: &str) -> bool {
    s.contains(['*', '?', '['])
}

fn is_point_file(p: &Path) -> bool {
    p.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| POINT_EXTENSIONS.iter().any(|x| x.eq_ignore_ascii_case(e)))
}

fn relative(path: &Path, base: &Path) -> String {
    let rel = path.strip_prefix(base).unwrap_or(path);
    rel.components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join("/")
}

/// The point files of `inputs` (files, folders and glob patterns), each with its path
/// relative to the folder (or glob base) it was found under, `/`-separated: a folder gives
/// its .csv .tsv .txt .dat files (and its subfolders' with `recursive`), sorted by path.
///
/// ```
/// use splinefig::batch::point_files;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("b.csv"), "0 0\n1 1\n")?;
/// std::fs::write(dir.path().join("a.dat"), "0 0\n1 1\n")?;
/// std::fs::write(dir.path().join("notes.md"), "not points")?;
/// let found = point_files(&[dir.path().to_path_buf()], false)?;
/// assert_eq!(found.iter().map(|(_, rel)| rel.as_str()).collect::<Vec<_>>(), ["a.dat", "b.csv"]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// An input that names nothing, a glob that matches nothing, or no point files at all
/// ([`Error::InvalidOption`]).
pub fn point_files(inputs: &[PathBuf], recursive: bool) -> Result<Vec<(PathBuf, String)>> {
    let mut found: Vec<(PathBuf, String)> = Vec::new();
    for input in inputs {
        let text = input.to_string_lossy();
        if has_glob(&text) {
            let base: PathBuf = input
                .components()
                .take_while(|c| !has_glob(&c.as_os_str().to_string_lossy()))
                .collect();
            let paths = glob::glob(&text)
                .map_err(|e| Error::InvalidOption(format!("bad glob pattern \"{text}\": {e}")))?;
            let mut matched = 0;
            for p in paths.flatten() {
                if p.is_file() {
                    found.push((p.clone(), relative(&p, &base)));
                    matched += 1;
                }
            }
            if matched == 0 {
                return Err(Error::InvalidOption(format!("\"{text}\" matches no files")));
            }
        } else if input.is_dir() {
            let files = crate::util::walk::files(input, recursive, &is_point_file)?;
            found.extend(files.into_iter().map(|p| {
                let rel = relative(&p, input);
                (p, rel)
            }));
        } else if input.is_file() {
            let name = input
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            found.push((input.clone(), name));
        } else {
            return Err(Error::InvalidOption(format!(
                "{}: no such file or folder",
                input.display()
            )));
        }
    }
    if found.is_empty() {
        return Err(Error::InvalidOption(format!(
            "no point files ({}) found in the inputs",
            POINT_EXTENSIONS.map(|e| format!(".{e}")).join(" ")
        )));
    }
    Ok(found)
}

/// The jobs for `inputs` (files, folders, glob patterns), outputs under `out_dir`.
///
/// # Errors
/// An input that names nothing, a glob that matches nothing, no point files at all, or two
/// inputs with the same output ([`Error::InvalidOption`], a usage error).
///
/// ```
/// use splinefig::batch::plan;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n")?;
/// std::fs::write(dir.path().join("notes.md"), "not points")?;
/// let jobs = plan(&[dir.path().to_path_buf()], false, &dir.path().join("out"))?;
/// assert_eq!(jobs.len(), 1); // .csv .tsv .txt .dat are point files
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan(inputs: &[PathBuf], recursive: bool, out_dir: &Path) -> Result<Vec<Job>> {
    plan_as(inputs, recursive, out_dir, OutputFormat::Png)
}

/// [`plan`] for figures of `format`: `data/a/x.csv` -> `OUT/a/x.svg` for SVG.
///
/// ```
/// use splinefig::{OutputFormat, batch::plan_as};
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n")?;
/// let jobs = plan_as(&[dir.path().join("a.csv")], false, std::path::Path::new("out"), OutputFormat::Svg)?;
/// assert_eq!(jobs[0].output, std::path::Path::new("out/a.svg"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn plan_as(
    inputs: &[PathBuf],
    recursive: bool,
    out_dir: &Path,
    format: OutputFormat,
) -> Result<Vec<Job>> {
    let found = point_files(inputs, recursive)?;
    let mut seen: HashMap<PathBuf, PathBuf> = HashMap::new();
    let mut jobs = Vec::with_capacity(found.len());
    for (input, rel) in found {
        let output = out_dir.join(Path::new(&rel).with_extension(format.extension()));
        if let Some(other) = seen.insert(output.clone(), input.clone()) {
            if other == input {
                continue; // the same file named twice
            }
            return Err(Error::InvalidOption(format!(
                "{} and {} would both write {}",
                other.display(),
                input.display(),
                output.display()
            )));
        }
        jobs.push(Job {
            input,
            relative: rel,
            output,
        });
    }
    Ok(jobs)
}

/// The 1-based shard of `relative` among `n`: a stable FNV-1a hash of the relative path,
/// the same on every machine and run, so shards need no coordination.
///
/// ```
/// use splinefig::batch::shard_of;
/// let k = shard_of("runs/a.csv", 4);
/// assert!((1..=4).contains(&k));
/// assert_eq!(k, shard_of("runs/a.csv", 4)); // the same on every machine
/// ```
pub fn shard_of(relative: &str, n: u32) -> u32 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in relative.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    (h % u64::from(n.max(1))) as u32 + 1
}

/// SHA-256 of this version, the effective options and the input's bytes: equal hashes make
/// equal figures.
fn source_hash(bytes: &[u8], opts: &BatchOptions, style: &Style) -> String {
    let mut h = Sha256::new();
    h.update(format!(
        "splinefig {}\n{style:?}\n{:?}\n{:?}\n",
        env!("CARGO_PKG_VERSION"),
        opts.fit,
        opts.read
    ));
    h.update(bytes);
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of this version and every option that shapes a figure (style, fit, reading,
/// format, shared axes), hex: shards of one batch record the same hash, which is how
/// [`manifest::merge`] knows they belong together.
///
/// ```
/// use splinefig::batch::{BatchOptions, options_hash};
/// let a = BatchOptions::default();
/// let b = BatchOptions { jobs: Some(1), ..Default::default() }; // threads do not shape figures
/// let c = BatchOptions { shared_axes: true, ..Default::default() };
/// assert_eq!(options_hash(&a), options_hash(&b));
/// assert_ne!(options_hash(&a), options_hash(&c));
/// ```
pub fn options_hash(opts: &BatchOptions) -> String {
    let text = format!(
        "splinefig {}\n{:?}\n{:?}\n{:?}\n{:?}\nshared axes {}\n",
        env!("CARGO_PKG_VERSION"),
        opts.style,
        opts.fit,
        opts.read,
        opts.format,
        opts.shared_axes
    );
    sha256_hex(text.as_bytes())
}

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn render_job(job: &Job, opts: &BatchOptions, style: &Style) -> Entry {
    let start = Instant::now();
    let entry = Entry::failed(&job.input, &job.relative, &job.output, None);
    let mut said: Vec<String> = Vec::new();
    // Make's rule first (an output older than its input or style file is out of date; file
    // times are coarse, so one written in the same tick counts as newer), then what the
    // output records: made from these bytes with these options, and intact.
    let style_time = opts.style_file.as_deref().and_then(modified);
    let newer = opts.skip_up_to_date
        && matches!((modified(&job.input), modified(&job.output)), (Some(i), Some(o)) if o >= i && style_time.is_none_or(|s| o >= s));
    let result = (|| -> Result<(String, String, bool)> {
        let inputs = [Some(job.input.as_path()), opts.style_file.as_deref()];
        output::refuse_overwriting_inputs(&job.output, inputs.into_iter().flatten())?;
        opts.inputs.check(&job.output)?;
        let (bytes, name) = read_source(&job.input)?;
        let source = source_hash(&bytes, opts, style);
        refuse_special_output(&job.output)?;
        if newer
            && readable_output(&job.output, opts.out_dir.as_deref())
            && let Ok(old) = std::fs::read(&job.output)
            && recorded_source(&old, opts.format).as_deref() == Some(source.as_str())
        {
            return Ok((sha256_hex(&old), source, false));
        }
        let file = parse_points(&bytes, &name, &opts.read)?;
        let fitted = fit_point_file(&file, style.file_fit(opts.fit, file.dim()))?;
        said.extend(
            // Routine notes (a header row read) are left out unless asked (`-v`).
            fitted
                .warnings
                .iter()
                .filter(|w| opts.verbose || !w.routine)
                .map(|w| format!("{}: {w}", if w.note { "note" } else { "warning" })),
        );
        let figure = build_figure(&fitted, style, None)?;
        let list = display_list(&figure, style)?;
        said.extend(list.warnings.iter().map(|w| format!("warning: {w}")));
        said.extend(list.notes.iter().map(|n| format!("note: {n}")));
        if opts.verbose {
            said.extend(list.routine.iter().map(|n| format!("note: {n}")));
        }
        let png = encode(&list, opts.format, &[(SOURCE_KEY, &source)], None)?;
        write_figure(&job.output, &png, opts, &mut said)?;
        Ok((sha256_hex(&png), source, true))
    })();
    entry.finished(result, said, start)
}

/// Writes a figure to `output` atomically, inside [`BatchOptions::out_dir`] when one is set:
/// a folder link leading outside is refused, and a link to a file outside is replaced by
/// the figure (said in `said`; the linked file is untouched).
fn write_figure(
    output: &Path,
    png: &[u8],
    opts: &BatchOptions,
    said: &mut Vec<String>,
) -> Result<()> {
    if let Some(dir) = output.parent() {
        if let Some(root) = &opts.out_dir
            && !output::is_inside(dir, root)
        {
            return Err(Error::Output {
                path: output.to_path_buf(),
                source: std::io::Error::new(
                    std::io::ErrorKind::PermissionDenied,
                    format!(
                        "a folder link leads outside {}: refusing to write through it",
                        root.display()
                    ),
                ),
            });
        }
        std::fs::create_dir_all(dir).map_err(|source| Error::Output {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    match &opts.out_dir {
        Some(root) => {
            if output::write_within(root, output, png)? {
                said.push(format!(
                        "note: {} was a link to a file outside {}: the link was replaced by the figure, the file it led to is untouched",
                        output.display(),
                        root.display()
                    ));
            }
        }
        None => output::write_atomic(output, png)?,
    }
    Ok(())
}

/// The data window shared by all inputs: the union of every curve's exact extent along
/// the projection's axes. Files that fail here fail again, with their reason, when rendered.
fn shared_window(jobs: &[Job], opts: &BatchOptions) -> Option<([f64; 2], [f64; 2])> {
    let extent = |job: &Job| -> Option<([f64; 2], [f64; 2])> {
        let file = read_points(&job.input, &opts.read).ok()?;
        let fitted = fit_point_file(&file, opts.style.file_fit(opts.fit, file.dim())).ok()?;
        let dim = fitted.curves.first()?.spline.dim();
        let view =
            opts.style
                .view
                .projection
                .unwrap_or(if dim == 3 { View::Iso } else { View::Xy });
        let proj = Projection::of(view);
        let mut x = [f64::INFINITY, f64::NEG_INFINITY];
        let mut y = x;
        // In data units: a range fitted in log space is 10^ of the spline's.
        let data = |dir: [f64; 3], (lo, hi): (f64, f64)| {
            let k = dir.iter().position(|&d| d != 0.0);
            match k {
                Some(k) if fitted.log_coords[k] && dir[k] == 1.0 => {
                    let mut a = [0.0; 3];
                    let mut b = [0.0; 3];
                    a[k] = lo;
                    b[k] = hi;
                    (fitted.to_data(a)[k], fitted.to_data(b)[k])
                }
                _ => (lo, hi),
            }
        };
        for c in &fitted.curves {
            let (a, b) = data(proj.right, c.spline.range_along(proj.right));
            let (p, q) = data(proj.up, c.spline.range_along(proj.up));
            x = [x[0].min(a), x[1].max(b)];
            y = [y[0].min(p), y[1].max(q)];
        }
        Some((x, y))
    };
    jobs.par_iter()
        .filter_map(extent)
        .reduce_with(|(a, b), (c, d)| {
            (
                [a[0].min(c[0]), a[1].max(c[1])],
                [b[0].min(d[0]), b[1].max(d[1])],
            )
        })
}

/// Renders `jobs` in parallel. `progress` is called once per finished job (from worker
/// threads); a set `cancel` stops starting new jobs (they are reported as failed,
/// "interrupted"), while finished outputs stay. Entries come back in job order.
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// // a.csv and b.csv in one folder, rendered into out/ in parallel, entries in job order.
/// assert_eq!(entries.len(), 2);
/// assert_eq!(entries[1].relative, "b.csv");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run(
    jobs: &[Job],
    opts: &BatchOptions,
    progress: &(dyn Fn(&Entry) + Sync),
    cancel: &AtomicBool,
) -> Result<Vec<Entry>> {
    let entries: Vec<std::sync::OnceLock<Entry>> = (0..jobs.len())
        .map(|_| std::sync::OnceLock::new())
        .collect();
    run_each(
        jobs,
        opts,
        &|index, entry| {
            progress(&entry);
            let _ = entries[index].set(entry);
        },
        cancel,
    )?;
    Ok(entries.into_iter().filter_map(|e| e.into_inner()).collect())
}

/// [`run`] that keeps nothing: `each` gets every job's index and entry as it finishes (from
/// worker threads, in no fixed order), so a batch of any size holds only the jobs in
/// memory. A [`manifest::ManifestWriter`] records them as they come.
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// use splinefig::batch::run_each;
/// let done = std::sync::Mutex::new(Vec::new());
/// run_each(&jobs, &opts, &|i, e| done.lock().unwrap().push((i, e.relative)), &Default::default())?;
/// let mut done = done.into_inner().unwrap();
/// done.sort();
/// assert_eq!(done, [(0, "a.csv".to_string()), (1, "b.csv".to_string())]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn run_each(
    jobs: &[Job],
    opts: &BatchOptions,
    each: &(dyn Fn(usize, Entry) + Sync),
    cancel: &AtomicBool,
) -> Result<()> {
    opts.style.validate()?;
    pool(opts)?.install(|| {
        let mut style = opts.style.clone();
        if opts.shared_axes
            && let Some((x, y)) = shared_limits(jobs, opts)
        {
            style.view.xlim = Some(x);
            style.view.ylim = Some(y);
        }
        jobs.par_iter().enumerate().for_each(|(index, job)| {
            let entry = if cancel.load(Ordering::Relaxed) {
                Entry::failed(
                    &job.input,
                    &job.relative,
                    &job.output,
                    Some("interrupted before rendering".into()),
                )
            } else {
                render_job(job, opts, &style)
            };
            each(index, entry);
        });
        Ok(())
    })
}

/// The batch's thread pool: `opts.jobs` threads, or one per core.
fn pool(opts: &BatchOptions) -> Result<rayon::ThreadPool> {
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = opts.jobs {
        builder = builder.num_threads(n);
    }
    builder.build().map_err(|e| {
        Error::InvalidOption(format!("cannot start {:?} worker threads: {e}", opts.jobs))
    })
}

/// The data window shared by all `jobs` (unless the style fixes either limit): the union of
/// every curve's exact extent, x and y.
fn shared_limits(jobs: &[Job], opts: &BatchOptions) -> Option<([f64; 2], [f64; 2])> {
    if opts.style.view.xlim.is_some() || opts.style.view.ylim.is_some() {
        return None;
    }
    shared_window(jobs, opts).filter(|(x, y)| x[0] < x[1] && y[0] < y[1])
}

/// Turns `--shared-axes` into the fixed window it stands for, computed from `jobs`: called
/// with every job of a batch before it is split into shards, it gives each shard the window
/// of the whole batch (and the same options hash).
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// use splinefig::batch::fix_shared_axes;
/// let mut shared = BatchOptions { shared_axes: true, ..Default::default() };
/// fix_shared_axes(&jobs, &mut shared);
/// // a.csv spans x 0..2, b.csv 0..3: both figures get the window of the whole batch.
/// assert_eq!(shared.style.view.xlim.map(|x| x[1] >= 3.0), Some(true));
/// assert!(!shared.shared_axes);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn fix_shared_axes(jobs: &[Job], opts: &mut BatchOptions) {
    if opts.shared_axes {
        if let Some((x, y)) = shared_limits(jobs, opts) {
            opts.style.view.xlim = Some(x);
            opts.style.view.ylim = Some(y);
        }
        opts.shared_axes = false;
    }
}

/// The manifest of entries held in memory: `{"entries":[{"input","relative","output","status",
/// "error","sha256","source_sha256","ms","warnings"}, ...]}` (the CLI streams a fuller one
/// with [`manifest::ManifestWriter`]).
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// use splinefig::batch::manifest_json;
/// let v: serde_json::Value = serde_json::from_str(&manifest_json(&entries))?;
/// assert_eq!(v["entries"][0]["status"], "rendered");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn manifest_json(entries: &[Entry]) -> String {
    #[derive(Serialize)]
    struct Manifest<'a> {
        entries: &'a [Entry],
    }
    serde_json::to_string_pretty(&Manifest { entries }).unwrap_or_default() + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_are_stable_and_cover_everything() {
        assert_eq!(shard_of("a/x.csv", 3), shard_of("a/x.csv", 3));
        let names: Vec<String> = (0..300)
            .map(|i| format!("dir{}/file{i}.csv", i % 7))
            .collect();
        let mut counts = [0; 3];
        for n in &names {
            counts[shard_of(n, 3) as usize - 1] += 1;
        }
        assert!(counts.iter().all(|&c| c > 60), "{counts:?}");
        assert_eq!(counts.iter().sum::<i32>(), 300);
    }
}
