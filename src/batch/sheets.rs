//! Contact sheets: `batch runs/ --panel-by file`, the point files of each folder drawn as
//! the panels of one figure (an overview of a run), as `render A B C --panels` draws them.
//!
//! [`plan_sheets`] groups a batch's [`Job`]s by the folder their files are in. A folder's
//! sheet is named after the folder, mirrored below the output folder: the files of
//! `runs/` make `OUT/runs.png`, and with `--recursive` those of `runs/day1/` make
//! `OUT/day1.png` (`OUT/day1/b.png` for `runs/day1/b/`). A fixed grid (`--panels 3x4`)
//! takes 12 files per sheet and a folder of more fills several sheets, `runs-1.png`,
//! `runs-2.png`, ... (as ImageMagick's `montage -tile` does); without one, a sheet holds up
//! to [`MAX_SHEET_PANELS`] files in a grid as square as it can be. [`render_sheet`] draws
//! one sheet: each panel titled with its file's name, the figure's options on every panel.
//! A file that cannot be read or fitted fails its sheet, naming the file.

use std::path::{Path, PathBuf};
use std::time::Instant;

use super::{
    BatchOptions, Entry, Job, modified, readable_output, recorded_source, refuse_special_output,
    sha256_hex, source_hash, write_figure,
};
use crate::error::{Error, Result};
use crate::panels::{Panel, PanelGrid};
use crate::render::OutputFormat;
use crate::util::output;

/// The most panels a sheet takes when no grid is given (6 x 6): a folder of more files
/// fills several sheets.
pub const MAX_SHEET_PANELS: usize = 36;

/// One contact sheet: some point files of one folder, drawn as one figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Sheet {
    /// The folder the files are in, as found.
    pub folder: PathBuf,
    /// The point files, in the batch's order.
    pub jobs: Vec<Job>,
    /// The sheet's path relative to the output folder, `/`-separated (`runs.png`,
    /// `day1/b-2.png`): what its shard is computed from.
    pub relative: String,
    /// The figure to write.
    pub output: PathBuf,
    /// The sheet's grid, rows and columns.
    pub rows: usize,
    /// Columns of the grid.
    pub cols: usize,
    /// The sheet's number among its folder's sheets (1-based), and how many there are.
    pub page: (usize, usize),
    /// Its title when the figure has none of its own: the folder's name (`runs`, `runs,
    /// sheet 2 of 3`).
    pub title: String,
}

/// The contact sheets of `jobs`: one per folder, or several when a folder has more files
/// than a sheet takes (`grid`: a fixed `rows x cols`; `None`: a grid chosen per folder).
///
/// ```
/// use splinefig::batch::{plan, sheets::plan_sheets};
/// let dir = tempfile::tempdir()?;
/// let runs = dir.path().join("runs");
/// std::fs::create_dir(&runs)?;
/// for k in 0..5 {
///     std::fs::write(runs.join(format!("{k}.csv")), "0 0\n1 1\n2 0\n")?;
/// }
/// let out = dir.path().join("sheets");
/// let jobs = plan(&[runs.clone()], false, &out)?;
/// let one = plan_sheets(&jobs, None, &out, splinefig::OutputFormat::Png)?;
/// assert_eq!((one.len(), one[0].rows, one[0].cols), (1, 2, 3));
/// assert_eq!(one[0].output, out.join("runs.png"));
/// let pages = plan_sheets(&jobs, Some((2, 2)), &out, splinefig::OutputFormat::Png)?;
/// assert_eq!(pages.iter().map(|s| s.jobs.len()).collect::<Vec<_>>(), [4, 1]);
/// assert_eq!(pages[1].output, out.join("runs-2.png"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`Error::InvalidOption`] when two folders would write the same sheet.
pub fn plan_sheets(
    jobs: &[Job],
    grid: Option<(usize, usize)>,
    out_dir: &Path,
    format: OutputFormat,
) -> Result<Vec<Sheet>> {
    // The folders in the order their first file comes.
    let mut folders: Vec<(PathBuf, String, Vec<Job>)> = Vec::new();
    for job in jobs {
        let folder = job
            .input
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        let below = job
            .relative
            .rsplit_once('/')
            .map_or(String::new(), |(dir, _)| dir.to_string());
        match folders.iter_mut().find(|(f, _, _)| *f == folder) {
            Some((_, _, js)) => js.push(job.clone()),
            None => folders.push((folder, below, vec![job.clone()])),
        }
    }
    let per_sheet = grid.map_or(MAX_SHEET_PANELS, |(r, c)| r * c).max(1);
    let mut sheets: Vec<Sheet> = Vec::new();
    for (folder, below, jobs) in folders {
        let name = if below.is_empty() {
            folder_name(&folder)
        } else {
            below
        };
        let pages = jobs.len().div_ceil(per_sheet);
        for (k, chunk) in jobs.chunks(per_sheet).enumerate() {
            let (rows, cols) = grid.unwrap_or_else(|| {
                let g = PanelGrid::for_count(chunk.len());
                (g.rows, g.cols)
            });
            let (stem, title) = if pages > 1 {
                (
                    format!("{name}-{}", k + 1),
                    format!("{name}, sheet {} of {pages}", k + 1),
                )
            } else {
                (name.clone(), name.clone())
            };
            let relative = format!("{stem}.{}", format.extension());
            let output = out_dir.join(&relative);
            if let Some(other) = sheets.iter().find(|s| s.output == output) {
                return Err(Error::InvalidOption(format!(
                    "the folders {} and {} would both write the contact sheet {}",
                    other.folder.display(),
                    folder.display(),
                    output.display()
                )));
            }
            sheets.push(Sheet {
                folder: folder.clone(),
                jobs: chunk.to_vec(),
                relative,
                output,
                rows,
                cols,
                page: (k + 1, pages),
                title,
            });
        }
    }
    Ok(sheets)
}

/// A folder's own name: its last component, or that of the folder it stands for (`.`,
/// `..`, the empty path of a file given without one), else `sheet`.
fn folder_name(folder: &Path) -> String {
    let named = |p: &Path| {
        p.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| !n.is_empty())
    };
    let here = if folder.as_os_str().is_empty() {
        Path::new(".")
    } else {
        folder
    };
    named(folder)
        .filter(|n| n != "." && n != "..")
        .or_else(|| here.canonicalize().ok().as_deref().and_then(named))
        .unwrap_or_else(|| "sheet".into())
}

/// Draws and writes one sheet with `template`'s sharing, letters, order, legend and gap
/// (its rows and columns are the sheet's), each panel titled with its file's name and drawn
/// with the batch's options; the figure's title is the style's, else the template's, else
/// the sheet's own ([`Sheet::title`]). The entry's input is the folder.
pub fn render_sheet(sheet: &Sheet, template: &PanelGrid, opts: &BatchOptions) -> Entry {
    let start = Instant::now();
    let entry = Entry::failed(&sheet.folder, &sheet.relative, &sheet.output, None);
    let mut said = Vec::new();
    let mut grid = template.clone();
    (grid.rows, grid.cols) = (sheet.rows, sheet.cols);
    // A folder's later sheets go on with its letters.
    grid.first_label = (sheet.page.0 - 1) * sheet.rows * sheet.cols;
    if grid.title.is_none() {
        grid.title = Some(sheet.title.clone());
    }
    let result = draw(sheet, &grid, opts, &mut said);
    entry.finished(result, said, start)
}

/// The sheet's figure hash, source hash, and whether it was drawn (not up to date).
fn draw(
    sheet: &Sheet,
    grid: &PanelGrid,
    opts: &BatchOptions,
    said: &mut Vec<String>,
) -> Result<(String, String, bool)> {
    let mut files = Vec::with_capacity(sheet.jobs.len());
    let mut bytes = format!("{grid:?}\n").into_bytes();
    for job in &sheet.jobs {
        let inputs = [Some(job.input.as_path()), opts.style_file.as_deref()];
        output::refuse_overwriting_inputs(&sheet.output, inputs.into_iter().flatten())?;
        let (b, name) = crate::input::read_source(&job.input)?;
        bytes.extend_from_slice(format!("{} {}\n", job.relative, b.len()).as_bytes());
        bytes.extend_from_slice(&b);
        files.push((job, b, name));
    }
    opts.inputs.check(&sheet.output)?;
    refuse_special_output(&sheet.output)?;
    let source = source_hash(&bytes, opts, &opts.style);
    // Make's rule over every file of the sheet and the style file, then the hash the
    // figure records.
    let newest = sheet
        .jobs
        .iter()
        .map(|j| modified(&j.input))
        .chain(opts.style_file.as_deref().map(modified))
        .collect::<Option<Vec<_>>>()
        .and_then(|times| times.into_iter().max());
    if opts.skip_up_to_date
        && let (Some(newest), Some(written)) = (newest, modified(&sheet.output))
        && written >= newest
        && readable_output(&sheet.output, opts.out_dir.as_deref())
        && let Ok(old) = std::fs::read(&sheet.output)
        && recorded_source(&old, opts.format).as_deref() == Some(source.as_str())
    {
        return Ok((sha256_hex(&old), source, false));
    }
    let mut panels = Vec::with_capacity(files.len());
    for (job, b, name) in files {
        let points = crate::input::parse_points(&b, &name, &opts.read)?;
        let mut style = opts.style.clone();
        style.title = job
            .input
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned());
        let figure = crate::Figure::from_points_file(points)
            .with_style(style)
            .fit(opts.fit)
            .into_fitted(None)?;
        // (Each names its file and line.)
        figure.fit_notices(|n| match n {
            crate::Notice::Warning(w) => said.push(format!("warning: {w}")),
            crate::Notice::Note(w) => said.push(format!("note: {w}")),
            crate::Notice::Routine(w) if opts.verbose => said.push(format!("note: {w}")),
            crate::Notice::Routine(_) => {}
        });
        panels.push(Panel { figure });
    }
    let figure = crate::panels::layout(&panels, grid, &opts.style)?;
    said.extend(figure.list.warnings.iter().map(|w| format!("warning: {w}")));
    said.extend(figure.list.notes.iter().map(|n| format!("note: {n}")));
    if opts.verbose {
        said.extend(figure.list.routine.iter().map(|n| format!("note: {n}")));
    }
    let png = crate::render::encode(
        &figure.list,
        opts.format,
        &[(super::SOURCE_KEY, &source)],
        None,
    )?;
    write_figure(&sheet.output, &png, opts, said)?;
    Ok((sha256_hex(&png), source, true))
}

/// [`super::run_each`] for sheets: each drawn on the batch's thread pool, `each` given its
/// index and entry as it finishes; a set `cancel` starts no more.
///
/// # Errors
/// Options that cannot apply ([`Error::InvalidOption`]), a thread pool that cannot start.
pub fn run_sheets(
    sheets: &[Sheet],
    template: &PanelGrid,
    opts: &BatchOptions,
    each: &(dyn Fn(usize, Entry) + Sync),
    cancel: &std::sync::atomic::AtomicBool,
) -> Result<()> {
    use rayon::prelude::*;
    use std::sync::atomic::Ordering;
    opts.style.validate()?;
    super::pool(opts)?.install(|| {
        sheets.par_iter().enumerate().for_each(|(index, sheet)| {
            let entry = if cancel.load(Ordering::Relaxed) {
                Entry::failed(
                    &sheet.folder,
                    &sheet.relative,
                    &sheet.output,
                    Some("interrupted before rendering".into()),
                )
            } else {
                render_sheet(sheet, template, opts)
            };
            each(index, entry);
        });
    });
    Ok(())
}
