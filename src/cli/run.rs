//! The commands: arguments parsed by clap into the typed options of this module's
//! siblings, the library called, errors mapped to exit statuses.

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use anyhow::Context;

use super::{Cli, Command, FitFormatArg, InputArgs, SampleFormatArg};
use crate::{report::SampleFormat, report::TableFormat, spline::FittedFile};

/// Exit code of every error: bad input, a bad option, a refused limit, a failed write (as
/// clap uses for usage errors). 1 means only "the images differ" (`diff`) or "some files
/// failed" (`batch`).
const EXIT_ERROR: u8 = 2;

/// True when standard output was closed at start (`>&-`): commands that print refuse to
/// run instead of losing their output. (Rust's runtime holds the descriptor with /dev/null,
/// so no file opened later takes it.)
static STDOUT_CLOSED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();

/// Set once a comparison (`diff` of two files or two folders) has found differences, before
/// anything is printed: the exit status is 1 then, even when printing fails on a closed pipe.
static FOUND_DIFFERENCES: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Records that the comparison found differences (see [`FOUND_DIFFERENCES`]).
pub(super) fn found_differences() {
    FOUND_DIFFERENCES.store(true, std::sync::atomic::Ordering::Relaxed);
}

/// Runs the `splinefig` command on `args` (the program name first, as `std::env::args_os`
/// gives them) and returns its exit status: 0, 1 (`diff`: the images differ; `batch`: some
/// files failed) or 2 (an error, said on standard error). The binary and the Python wheel's
/// `splinefig` command both call this.
pub fn run_args<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let args: Vec<std::ffi::OsString> = args.into_iter().map(Into::into).collect();
    let _ = STDOUT_CLOSED.set(crate::output::check_stdout_open().is_err());
    let cli = match <Cli as clap::Parser>::try_parse_from(&args) {
        Ok(cli) => cli,
        Err(e) => return usage_error(&e, &args),
    };
    match run(cli) {
        Ok(()) => 0,
        Err(err) => {
            if is_broken_pipe(&err) {
                // A reader that left early changes nothing of the verdict: a comparison
                // that found differences still exits 1.
                return if FOUND_DIFFERENCES.load(std::sync::atomic::Ordering::Relaxed) {
                    EXIT_DIFFERENT
                } else {
                    0
                };
            }
            if err.downcast_ref::<ExitOne>().is_some() {
                return EXIT_DIFFERENT;
            }
            if err.downcast_ref::<Quiet>().is_some() {
                return EXIT_ERROR;
            }
            say!("error: {}", message(&err));
            EXIT_ERROR
        }
    }
}

/// clap's own errors, printed as ours are: values echoed at most 40 characters long and
/// with control characters escaped (a 100 KB argument or an ESC sequence is not repeated
/// raw). Help and version go out as clap prints them.
fn usage_error(e: &clap::Error, args: &[std::ffi::OsString]) -> u8 {
    use clap::error::ErrorKind;
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        // Help and version as clap prints them (stdout), with clap's status.
        let _ = e.print();
        return u8::try_from(e.exit_code()).unwrap_or(EXIT_ERROR);
    }
    let mut text = e.to_string();
    // The arguments as given, and the values of `--flag=value` ones, longest first.
    let mut given: Vec<String> = Vec::new();
    for a in args.iter().skip(1) {
        let a = a.to_string_lossy().into_owned();
        if let Some((_, v)) = a.split_once('=') {
            given.push(v.to_string());
        }
        given.push(a);
    }
    given.sort_by_key(|g| std::cmp::Reverse(g.len()));
    // clap prints values with escape sequences removed (`'a\x1b[31mb'` as `'ab'`): put the
    // value as given back where clap quoted it, so that it is escaped below, not hidden.
    for g in &given {
        let stripped: String = anstream::adapter::strip_str(g).collect();
        if stripped != *g {
            text = text.replace(
                &format!("'{stripped}'"),
                &format!("'{}'", crate::escape::shorten(g, 40)),
            );
        }
    }
    for g in given {
        let short = crate::escape::shorten(&g, 40);
        if short != g && !g.is_empty() {
            text = text.replace(&g, &short);
        }
    }
    // Anything else clap echoed: controls escaped, its own line breaks kept.
    let text: Vec<String> = text.split('\n').map(escape_controls).collect();
    say_raw!("{}", text.join("\n"));
    EXIT_ERROR
}

/// The error and its causes on one line, each reason once (an I/O error's text is often in
/// its context already), control characters escaped.
fn message(err: &anyhow::Error) -> String {
    let mut text = err.to_string();
    for cause in err.chain().skip(1) {
        let c = cause.to_string();
        if !text.contains(&c) {
            text.push_str(": ");
            text.push_str(&c);
        }
    }
    escape_controls(&text)
}

use crate::escape::escape_controls;

use super::UsageError;

fn is_broken_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.downcast_ref::<io::Error>()
            .is_some_and(|e| e.kind() == io::ErrorKind::BrokenPipe)
    })
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Fit(args) => {
            let format = match args.format {
                FitFormatArg::Table => TableFormat::Table,
                FitFormatArg::Json => TableFormat::Json,
                FitFormatArg::Csv => TableFormat::Csv,
            };
            if args.no_arc_length && format != TableFormat::Json {
                return Err(UsageError(
                    "--no-arc-length goes with --format json (the table and the CSV have no arc lengths)".into(),
                )
                .into());
            }
            let file = fit(&args.input, args.scales.log_coords())?;
            if args.no_arc_length {
                return write_stdout(|out| {
                    crate::report::write_fit_json_without_arc_lengths(out, &file)
                });
            }
            write_stdout(|out| crate::report::write_fit(out, &file, format))
        }
        Command::Render(args) => render(&args),
        Command::Batch(args) => super::batch::batch(&args),
        Command::MergeManifests(args) => merge_manifests(&args),
        Command::Style(_) => {
            let text = crate::options::default_style_toml();
            write_stdout(|out| out.write_all(text.as_bytes()))
        }
        Command::Completions(args) => {
            let mut cmd = <Cli as clap::CommandFactory>::command();
            write_stdout(|out| {
                clap_complete::generate(args.shell, &mut cmd, "splinefig", out);
                Ok(())
            })
        }
        Command::Man => {
            let cmd = <Cli as clap::CommandFactory>::command();
            write_stdout(|out| clap_mangen::Man::new(cmd).render(out))
        }
        Command::Diff(args) => diff(&args),
        Command::Golden(args) => golden(&args),
        Command::Explain(args) => {
            let file = fit_at_most(
                &args.input,
                &args.input.read_options(),
                crate::explain::MAX_EXPLAIN_POINTS,
                [false; 3],
            )?;
            let options = args.options();
            if options.coord == Some(2) && file.curves.iter().any(|c| c.spline.dim() < 3) {
                return Err(
                    UsageError("--coord z needs a 3D point file (x y z columns)".into()).into(),
                );
            }
            let text = crate::explain::explain(&file.curves, &file.source_name, &options)?;
            write_stdout(|out| out.write_all(text.as_bytes()))
        }
        Command::Sample(args) => {
            let file = fit(&args.input, args.scales.log_coords())?;
            let format = match args.format {
                SampleFormatArg::Csv => SampleFormat::Csv,
                SampleFormatArg::Json => SampleFormat::Json,
            };
            refuse_closed_stdout()?;
            let stdout = io::stdout();
            let mut out = io::BufWriter::new(stdout.lock());
            let stats = crate::report::write_sampled_file(
                &mut out,
                &file,
                args.mode(),
                args.derivatives,
                format,
            )?;
            out.flush().context("writing to standard output")?;
            if args.stats {
                let tol = args.tolerance.unwrap_or_default();
                say!(
                    "vertices: {}, segments: {}, optimal estimate: {} ({:.3}x), Wang uniform: {}, largest deviation: {:.6e} (tolerance {tol})",
                    stats.vertices,
                    stats.segments,
                    stats.optimal_estimate,
                    stats.segments as f64 / stats.optimal_estimate.max(1) as f64,
                    stats.wang_count,
                    stats.max_deviation,
                );
            }
            Ok(())
        }
    }
}

/// `merge-manifests`: check that the shards fit together, write one manifest, summarise.
fn merge_manifests(args: &super::MergeManifestsArgs) -> anyhow::Result<()> {
    use crate::batch::{self, manifest};
    let output = args.output.clone().unwrap_or_else(|| PathBuf::from("-"));
    let mut inputs = crate::output::Inputs::new();
    for m in &args.manifests {
        inputs.add(m);
    }
    inputs.check(&output)?;
    let tree = if args.inputs.is_empty() {
        None
    } else {
        // The relative paths `batch` gave the same inputs (the folder does not matter).
        let jobs = batch::plan(&args.inputs, args.recursive, Path::new("."))?;
        Some(jobs.into_iter().map(|j| j.relative).collect::<Vec<_>>())
    };
    let merged = match manifest::merge(&args.manifests, tree.as_deref()) {
        Err(crate::Error::ShardsDoNotFit { problems }) => {
            // One problem per line, each escaped on its own.
            say!("error: the shards do not fit together:");
            for p in &problems {
                say!("  {}", escape_controls(p));
            }
            return Err(Quiet.into());
        }
        other => other?,
    };
    manifest::write(&output, &merged.header, &merged.summary, &merged.entries)?;
    let s = merged.summary;
    if !args.quiet {
        say!(
            "{} shards, {} files: {} rendered, {} up to date, {} failed",
            merged.header.shards.unwrap_or(1),
            merged.entries.len(),
            s.rendered,
            s.up_to_date,
            s.failed
        );
        for shard in &merged.failed_shards {
            say!("shard {shard} had failures");
        }
    }
    if s.failed > 0 {
        return Err(ExitOne.into());
    }
    Ok(())
}

/// Exit code of `diff` when the images differ.
const EXIT_DIFFERENT: u8 = 1;

/// Refuses `diff` arguments that do not fit together (a folder and a file, folder flags for
/// two files, values out of range); returns whether folders are compared.
fn check_diff_args(args: &super::DiffArgs) -> anyhow::Result<bool> {
    let (e_dir, a_dir) = (args.expected.is_dir(), args.actual.is_dir());
    if e_dir != a_dir {
        let (dir, file) = if e_dir {
            (&args.expected, &args.actual)
        } else {
            (&args.actual, &args.expected)
        };
        let what = if file.exists() {
            "is not"
        } else {
            "does not exist"
        };
        return Err(UsageError(format!(
            "diff compares two images or two folders: {} is a folder but {} {what}",
            dir.display(),
            file.display()
        ))
        .into());
    }
    if !e_dir {
        let flags = super::suite::folder_flags(args);
        let missing: Vec<String> = [&args.expected, &args.actual]
            .into_iter()
            .filter(|p| !p.exists() && p.as_os_str() != "-")
            .map(|p| p.display().to_string())
            .collect();
        if !flags.is_empty() && !missing.is_empty() {
            return Err(UsageError(format!(
                "{} compare folders, but {} {}",
                flags.join(", "),
                missing.join(" and "),
                if missing.len() == 1 {
                    "does not exist"
                } else {
                    "do not exist"
                }
            ))
            .into());
        }
        if !flags.is_empty() {
            return Err(UsageError(format!(
                "{} compare folders; {} and {} are files",
                flags.join(", "),
                args.expected.display(),
                args.actual.display()
            ))
            .into());
        }
    } else if args.output.is_some() {
        return Err(UsageError(
            "-o writes the diff image of one pair; for folders use --diff-dir".into(),
        )
        .into());
    }
    if !(0.0..=1.0).contains(&args.threshold) {
        return Err(UsageError(format!(
            "--threshold must be between 0 and 1, got {}",
            args.threshold
        ))
        .into());
    }
    if !(0.0..=1.0).contains(&args.alpha) {
        return Err(UsageError(format!(
            "--alpha must be between 0 and 1, got {}",
            args.alpha
        ))
        .into());
    }
    if let Some(r) = args.max_diff_ratio
        && !(0.0..=1.0).contains(&r)
    {
        return Err(
            UsageError(format!("--max-diff-ratio must be between 0 and 1, got {r}")).into(),
        );
    }
    Ok(e_dir)
}

/// Seconds a batch has, after SIGINT or SIGTERM, to finish the files it is writing and its
/// manifest; then it exits whatever it is doing (a file read that blocks, a huge figure).
const GRACE_SECONDS: u64 = 10;

/// Exit status after SIGINT or SIGTERM.
const EXIT_INTERRUPTED: i32 = 130;

/// SIGINT and SIGTERM (Ctrl-C, `scancel`, a time limit): helpers this run started
/// (`pdftoppm`) are killed and their temporary folders removed. With `cancel` (a batch),
/// the flag is set so that no more work starts, and the process exits anyway after
/// [`GRACE_SECONDS`] or at a second signal; without it the process exits at once.
pub(super) fn install_signal_handler(
    cancel: Option<std::sync::Arc<std::sync::atomic::AtomicBool>>,
) {
    use std::sync::atomic::Ordering;
    let _ = ctrlc::set_handler(move || {
        crate::diff::vector::stop_helpers();
        let Some(cancel) = &cancel else {
            say!("interrupted");
            std::process::exit(EXIT_INTERRUPTED);
        };
        if cancel.swap(true, Ordering::Relaxed) {
            say!("interrupted again: stopping now");
            std::process::exit(EXIT_INTERRUPTED);
        }
        std::thread::spawn(|| {
            std::thread::sleep(std::time::Duration::from_secs(GRACE_SECONDS));
            crate::diff::vector::stop_helpers();
            say!(
                "interrupted: not finished after {GRACE_SECONDS} s, stopping now (rerun with --skip-up-to-date)"
            );
            std::process::exit(EXIT_INTERRUPTED);
        });
    });
}

/// `diff`: the exit code says the result; errors still map to 2.
fn diff(args: &super::DiffArgs) -> anyhow::Result<()> {
    install_signal_handler(None);
    let e_dir = check_diff_args(args)?;
    if let Some(out) = &args.output {
        let inputs = [
            Some(args.expected.as_path()),
            Some(args.actual.as_path()),
            args.ignore_mask.as_deref(),
        ];
        crate::output::refuse_overwriting_inputs(out, inputs.into_iter().flatten())?;
    }
    let mut options = args.options();
    if let Some(mask) = &args.ignore_mask {
        options.ignore_mask = Some(crate::diff::read_mask(mask)?);
    }
    if e_dir {
        return if super::suite::diff_dirs(args, options)? {
            Err(ExitOne.into())
        } else {
            Ok(())
        };
    }
    let budget = crate::diff::DiffBudget {
        max_diff_pixels: args.max_diff_pixels,
        max_diff_ratio: args.max_diff_ratio,
    };
    let report = crate::diff_files(
        &args.expected,
        &args.actual,
        &options,
        budget,
        args.output.as_deref(),
    )?;
    if report.result == crate::DiffResult::Fail {
        found_differences();
    }
    for n in &report.notes {
        say!("note: {}", escape_controls(n));
    }
    if !args.quiet {
        match args.format {
            super::DiffFormatArg::Json => {
                let json = serde_json::to_string_pretty(&report)?;
                write_stdout(|out| writeln!(out, "{json}"))?;
            }
            super::DiffFormatArg::Text => {
                let text = crate::diff::report_text(&report);
                write_stdout(|out| writeln!(out, "{text}"))?;
            }
        }
    }
    if report.result == crate::DiffResult::Fail {
        // The verdict on stderr too, for callers that capture only stderr.
        if !args.quiet {
            say!(
                "diff: {} and {} differ: {} of {} pixels ({})",
                args.expected.display(),
                args.actual.display(),
                report.diff_pixels,
                report.total_pixels,
                report.reason
            );
        }
        return Err(ExitOne.into());
    }
    Ok(())
}

/// Exit 1 without an error message: `diff` found a difference, or a `batch` file failed.
#[derive(Debug, thiserror::Error)]
#[error("exit 1")]
pub(super) struct ExitOne;

/// Exit 2 without a further message: the error was printed already.
#[derive(Debug, thiserror::Error)]
#[error("exit 2")]
struct Quiet;

/// `golden review|accept|reject`.
fn golden(args: &super::GoldenArgs) -> anyhow::Result<()> {
    install_signal_handler(None);
    use super::GoldenAction;
    let dir = args.golden_dir();
    if let GoldenAction::Prune { dry_run, .. } = &args.action {
        return golden_prune(&dir, *dry_run);
    }
    let pending = crate::golden::pending(&dir)?;
    let select = |names: &[String], all: bool| -> anyhow::Result<Vec<String>> {
        if all {
            return Ok(pending.clone());
        }
        if names.is_empty() {
            return Err(UsageError("name the goldens to act on, or pass --all".into()).into());
        }
        for n in names {
            if !pending.contains(n) {
                return Err(UsageError(format!(
                    "no pending golden {n} in {}{}",
                    dir.display(),
                    crate::golden::not_pending_hint(&dir, n, &pending)
                ))
                .into());
            }
        }
        Ok(names.to_vec())
    };
    match &args.action {
        GoldenAction::Review {
            report,
            report_embed,
        } => {
            if let Some(page) = report {
                super::suite::golden_page(&dir, &pending, page, *report_embed)?;
            }
            if report.is_none() && !pending.is_empty() && super::review::interactive() {
                return super::review::run(&dir, &pending);
            }
            let mut lines = Vec::new();
            for name in &pending {
                // A golden that leaves the folder is listed as refused; nothing of it is read.
                lines.push(escape_controls(
                    &crate::golden::review_line(&dir, name).unwrap_or_else(|e| e.to_string()),
                ));
            }
            if lines.is_empty() {
                lines.push(format!("no pending goldens in {}", dir.display()));
            }
            write_stdout(|out| lines.iter().try_for_each(|l| writeln!(out, "{l}")))
        }
        GoldenAction::Accept { names, all } => {
            for name in select(names, *all)? {
                crate::golden::accept(&dir, &name)?;
                say!("accepted {}", escape_controls(&name));
            }
            Ok(())
        }
        GoldenAction::Reject { names, all } => {
            for name in select(names, *all)? {
                crate::golden::reject(&dir, &name)?;
                say!("rejected {}", escape_controls(&name));
            }
            Ok(())
        }
        GoldenAction::Prune { .. } => Ok(()),
    }
}

/// `golden prune --unused`: the goldens no recorded test run checked, listed and (unless
/// `dry_run`) deleted.
fn golden_prune(dir: &std::path::Path, dry_run: bool) -> anyhow::Result<()> {
    // The record lives in the package's target folder, beside the failure folders.
    let list = match std::env::var_os("CARGO_TARGET_DIR") {
        Some(t) => std::path::PathBuf::from(t).join("golden-checked.txt"),
        None => dir
            .parent()
            .unwrap_or(std::path::Path::new("."))
            .join("target/golden-checked.txt"),
    };
    let text = std::fs::read_to_string(&list).map_err(|e| {
        UsageError(format!(
            "{}: {e}: no record of the goldens tests checked; run the tests first (every golden check appends its name there)",
            list.display()
        ))
    })?;
    let checked: std::collections::HashSet<String> = text
        .lines()
        .map(|l| l.trim().to_string())
        .filter(|l| !l.is_empty())
        .collect();
    if checked.is_empty() {
        return Err(UsageError(format!(
            "{} names no golden: no recorded test run checked any, so every golden would be removed; run the tests first (every golden check appends its name there)",
            list.display()
        ))
        .into());
    }
    let unused = crate::golden::unused(dir, &checked)?;
    let mut lines = Vec::new();
    for name in &unused {
        // Only files inside the golden folder are removed: a folder link to elsewhere is
        // walked for the listing, never deleted from.
        let path = match crate::golden::golden_file(dir, name) {
            Ok(p) => p,
            Err(e) => {
                lines.push(format!("skipped: {}", escape_controls(&e.to_string())));
                continue;
            }
        };
        if !dry_run {
            std::fs::remove_file(&path).with_context(|| format!("removing {}", path.display()))?;
        }
        lines.push(format!(
            "{} {}",
            if dry_run { "unused" } else { "removed" },
            escape_controls(name)
        ));
    }
    if lines.is_empty() {
        lines.push(format!(
            "every golden in {} was checked by a recorded test run",
            dir.display()
        ));
    }
    write_stdout(|out| lines.iter().try_for_each(|l| writeln!(out, "{l}")))
}

/// `render`: fit, draw, encode, write atomically.
fn render(args: &super::RenderArgs) -> anyhow::Result<()> {
    if args.output.as_os_str() == "-" {
        refuse_closed_stdout()?;
    }
    // Every file the run reads is an input the figure may not replace.
    let mut inputs = crate::output::Inputs::new();
    for f in [
        Some(args.input.file.as_path()),
        args.style.style_file.as_deref(),
    ]
    .into_iter()
    .flatten()
    {
        inputs.add(f);
    }
    inputs.check(&args.output)?;
    let format = crate::OutputFormat::choose(args.format.map(|f| f.format()), &args.output)
        .map_err(|e| UsageError(e.to_string()))?;
    let style = args.style.style().map_err(UsageError)?;
    style.validate()?;
    if let Some(font) = &style.font {
        inputs.add(font);
        inputs.check(&args.output)?;
    }
    let mut read = args.input.read_options();
    read.label_column = style.labels.as_ref().and_then(|l| l.column());
    let mut timings = crate::timing::Timings::default();
    let mut clock = std::time::Instant::now();
    let options = args.input.fit_options().map_err(UsageError)?;
    let points = crate::read_points(&args.input.file, &read)?;
    timings.parse = crate::timing::Timings::lap(&mut clock);
    // The library's own Figure: the CLI draws exactly what a program using it draws. On a
    // log axis the splines go through log10 of the data (unless --fit-space data).
    let fitted = crate::Figure::from_points_file(points)
        .with_style(style)
        .fit(options)
        .into_fitted(&mut timings)?;
    let print = |n: crate::Notice<'_>| match n {
        crate::Notice::Warning(t) => say!("warning: {}", escape_controls(t)),
        crate::Notice::Note(t) => say!("note: {}", escape_controls(t)),
    };
    fitted.fit_notices(print);
    let bytes = fitted
        .render_with(format, &mut timings, print)
        .with_context(|| format!("rendering {}", fitted.file().source_name))?;
    clock = std::time::Instant::now();
    crate::output::write_atomic(&args.output, &bytes)?;
    timings.write = crate::timing::Timings::lap(&mut clock);
    if args.stats || std::env::var_os("SPLINEFIG_TIMING").is_some() {
        say!("timing: {}", timings.report());
    }
    Ok(())
}

/// Reads and fits the input (through log10 of the data on `log_coords`), printing warnings
/// to stderr.
fn fit(input: &InputArgs, log_coords: [bool; 3]) -> anyhow::Result<FittedFile> {
    fit_at_most(input, &input.read_options(), usize::MAX, log_coords)
}

/// [`fit`], refusing a file of more than `max_points` points before fitting it.
fn fit_at_most(
    input: &InputArgs,
    read: &crate::ReadOptions,
    max_points: usize,
    log_coords: [bool; 3],
) -> anyhow::Result<FittedFile> {
    let options = input.fit_options().map_err(UsageError)?;
    let points = crate::read_points(&input.file, read)?;
    let count: usize = points.curves.iter().map(|c| c.points.len()).sum();
    if count > max_points {
        anyhow::bail!(
            "{}: {count} points; explain prints the calculation for people to read, for at most {max_points} points (use fit --format json or csv for the numbers)",
            points.source_name
        );
    }
    let file = crate::pipeline::fit_point_file_in(&points, options, log_coords)?;
    for w in &file.warnings {
        say!(
            "{}: {}",
            if w.note { "note" } else { "warning" },
            escape_controls(&w.to_string())
        );
    }
    Ok(file)
}

/// Everything `f` writes, to standard output in 64 KiB writes. On unix it goes through a
/// duplicate of the descriptor: the standard library's stdout is line-buffered, and looks
/// for the last newline in every write (all of a one-line JSON document of 300 MB, every
/// time).
fn write_stdout(f: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> anyhow::Result<()> {
    refuse_closed_stdout()?;
    let stdout = io::stdout();
    let mut lock = stdout.lock();
    lock.flush().context("writing to standard output")?;
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        if let Ok(fd) = lock.as_fd().try_clone_to_owned() {
            let mut out = io::BufWriter::with_capacity(64 << 10, std::fs::File::from(fd));
            return f(&mut out)
                .and_then(|()| out.flush())
                .context("writing to standard output");
        }
    }
    let mut out = io::BufWriter::new(lock);
    f(&mut out)
        .and_then(|()| out.flush())
        .context("writing to standard output")
}

/// An error when standard output was closed at start.
fn refuse_closed_stdout() -> anyhow::Result<()> {
    if STDOUT_CLOSED.get().copied().unwrap_or(false) {
        anyhow::bail!("standard output is closed: nothing could be printed");
    }
    Ok(())
}
