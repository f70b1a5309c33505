//! `render` (its arguments and its run) and the arguments of `batch` and `merge-manifests`.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;

use super::UsageError;
use super::run::refuse_closed_stdout;
use crate::OutputFormat;
use crate::util::escape::escape_controls;

use super::fit::{FitOpts, InputArgs};
use super::style::StyleArgs;

/// `splinefig render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// Output file: .png, .svg or .pdf (any case) picks the format; `-` writes PNG to
    /// standard output (or the --format given).
    #[arg(
        short = 'o',
        long = "output",
        value_name = "OUT.png|svg|pdf",
        help_heading = "Output",
        display_order = 0
    )]
    pub output: PathBuf,

    /// Output format, over the output's extension.
    #[arg(long, value_enum, help_heading = "Output")]
    pub format: Option<OutputFormat>,

    /// Print where the time went (parse, fit, view, flatten, canvas, stroke, markers, text,
    /// encode, write) to stderr; the variable SPLINEFIG_TIMING=1 does the same.
    #[arg(long, help_heading = "Output")]
    pub stats: bool,

    /// No notes (what lines were taken for, the choices made); warnings, which say what
    /// was dropped, skipped or cannot be drawn as asked, and errors still print.
    #[arg(short, long, help_heading = "Output")]
    pub quiet: bool,

    #[command(flatten)]
    pub style: StyleArgs,

    #[command(flatten)]
    pub input: InputArgs,

    /// More point files: with the first, one panel each of one figure (see --panels).
    #[arg(value_name = "MORE")]
    pub more: Vec<PathBuf>,

    #[command(flatten)]
    pub panel: super::panels::PanelArgs,
}

/// `splinefig batch`. The panel flags make contact sheets here: their help says so.
#[derive(Debug, Args)]
#[command(mut_arg("panels", |a| a.help(
    "Contact sheets of ROWSxCOLS panels: each folder's point files as one figure, in pages of \
     ROWSxCOLS files (runs-1.png, runs-2.png...); implies --panel-by file")))]
#[command(mut_arg("panel_by", |a| a.help(
    "file: each folder's point files as the panels of one figure (a contact sheet, \
     OUT/FOLDER.png; up to 36 a sheet without --panels)")))]
#[command(mut_arg("panel_titles", |a| a.hide(true)))]
pub struct BatchArgs {
    /// Point files, folders (their .csv .tsv .txt .dat files) or glob patterns.
    #[arg(required = true, value_name = "INPUT")]
    pub inputs: Vec<PathBuf>,

    /// Where the figures go, mirroring the inputs' paths below the folder given.
    #[arg(long, value_name = "DIR")]
    pub out_dir: PathBuf,

    /// The figures' format: png (the default), svg or pdf; the outputs' extension follows.
    #[arg(long, value_enum, default_value_t = OutputFormat::Png)]
    pub format: OutputFormat,

    /// Worker threads (default: all cores).
    #[arg(short = 'j', long = "jobs", value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub jobs: Option<u32>,

    /// Also take point files from subfolders of folder inputs.
    #[arg(long)]
    pub recursive: bool,

    /// Skip inputs whose output is newer than the input (like make).
    #[arg(long)]
    pub skip_up_to_date: bool,

    /// Render only shard K of N (a stable hash of each input's relative path).
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<(u32, u32)>,

    /// Write a manifest: input, output, status, error, SHA-256 and time per file. Written as
    /// it goes as JSON Lines (FILE.jsonl beside FILE.json), then as one JSON file at the end
    /// unless FILE ends in .jsonl.
    #[arg(long, value_name = "FILE.json")]
    pub manifest: Option<PathBuf>,

    /// One data window for every figure (computed from all inputs first).
    #[arg(long)]
    pub shared_axes: bool,

    /// No progress and no summary; only errors and the exit code.
    #[arg(short, long)]
    pub quiet: bool,

    #[command(flatten)]
    pub fit: FitOpts,

    #[command(flatten)]
    pub style: StyleArgs,

    /// Contact sheets (`--panel-by file`): the files of each folder as the panels of one
    /// figure.
    #[command(flatten)]
    pub panel: super::panels::PanelArgs,
}

/// `merge-manifests`: the manifests of `batch --shard K/N` joined into one.
#[derive(Debug, clap::Args)]
pub struct MergeManifestsArgs {
    /// The shards' manifests (their .json or .jsonl files), one per shard.
    #[arg(required = true, value_name = "MANIFEST")]
    pub manifests: Vec<PathBuf>,

    /// Where to write the merged manifest (JSON; `-` or nothing for standard output).
    #[arg(short, long, value_name = "FILE.json")]
    pub output: Option<PathBuf>,

    /// The batch's inputs (as given to `batch`): every point file they hold must be covered
    /// by a shard; those that are not are listed.
    #[arg(long, value_name = "INPUT", num_args = 1..)]
    pub inputs: Vec<PathBuf>,

    /// Take the inputs' subfolders too, as `batch --recursive` did.
    #[arg(long)]
    pub recursive: bool,

    /// No summary line; only errors and the exit code.
    #[arg(short, long)]
    pub quiet: bool,
}

fn parse_shard(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("\"{s}\" is not a shard: expected K/N with 1 <= K <= N");
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (u32, u32) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if k == 0 && n > 0 {
        return Err(format!(
            "\"{s}\" is not a shard: shards count from 1 (K/N with 1 <= K <= N); for a 0-based array (sbatch --array=0-{}) pass $((SLURM_ARRAY_TASK_ID + 1))/{n}",
            n - 1
        ));
    }
    if k == 0 || n == 0 || k > n {
        return Err(bad());
    }
    if n > crate::batch::manifest::MAX_SHARDS {
        return Err(format!(
            "\"{s}\" is not a shard: at most {} shards",
            crate::batch::manifest::MAX_SHARDS
        ));
    }
    Ok((k, n))
}

/// Prints what a figure said: warnings always, notes unless `quiet`, routine notes only
/// when `verbose` (and not `quiet`).
pub(super) fn say_notice(n: crate::Notice<'_>, quiet: bool, verbose: bool) {
    match n {
        crate::Notice::Warning(t) => say!("warning: {}", escape_controls(t)),
        crate::Notice::Note(_) | crate::Notice::Routine(_) if quiet => {}
        crate::Notice::Routine(_) if !verbose => {}
        crate::Notice::Note(t) | crate::Notice::Routine(t) => {
            say!("note: {}", escape_controls(t))
        }
    }
}

/// `render`: fit, draw, encode, write atomically.
pub(super) fn run(args: &RenderArgs) -> anyhow::Result<()> {
    if args.output.as_os_str() == "-" {
        refuse_closed_stdout()?;
    }
    // Every file the run reads is an input the figure may not replace.
    let mut inputs = crate::util::output::Inputs::new();
    for f in [
        Some(args.input.file.as_path()),
        args.style.style_file.as_deref(),
    ]
    .into_iter()
    .flatten()
    .chain(args.more.iter().map(PathBuf::as_path))
    {
        inputs.add(f);
    }
    inputs.check(&args.output)?;
    let format = crate::OutputFormat::choose(args.format, &args.output)
        .map_err(|e| UsageError(e.to_string()))?;
    if super::panels::wanted(args) {
        return super::panels::run(args, format);
    }
    super::panels::refuse_lone_flags(args)?;
    super::panels::warn_unused_sections(args.style.style_file.as_deref(), "one plot");
    let mut style = args.style.style().map_err(UsageError)?;
    style.validate()?;
    let mut fit_args = args.input.fit.clone();
    fit_args.take_style_keys(&mut style);
    if let Some(font) = &style.font {
        inputs.add(font);
        inputs.check(&args.output)?;
    }
    let mut read = fit_args.read_options();
    read.label_column = style.labels.as_ref().and_then(|l| l.column());
    let mut timings = crate::util::timing::Timings::default();
    let mut clock = std::time::Instant::now();
    let options = fit_args.fit_options().map_err(UsageError)?;
    let points = crate::read_points(&args.input.file, &read)?;
    timings.parse = crate::util::timing::Timings::lap(&mut clock);
    // The library's own Figure: the CLI draws exactly what a program using it draws. On a
    // log axis the splines go through log10 of the data (unless --fit-space data).
    let fitted = crate::Figure::from_points_file(points)
        .with_style(style)
        .fit(options)
        .into_fitted(Some(&mut timings))?;
    let print = |n: crate::Notice<'_>| say_notice(n, args.quiet, fit_args.verbose);
    fitted.fit_notices(print);
    let bytes = fitted
        .render_with(format, Some(&mut timings), print)
        .with_context(|| format!("rendering {}", fitted.file().source_name))?;
    clock = std::time::Instant::now();
    crate::util::output::write_atomic(&args.output, &bytes)?;
    timings.write = crate::util::timing::Timings::lap(&mut clock);
    if args.stats || std::env::var_os("SPLINEFIG_TIMING").is_some() {
        say!("timing: {}", timings.report());
    }
    Ok(())
}
