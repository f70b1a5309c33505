//! The dispatcher: arguments parsed by clap, each command run by its own module (`fit`,
//! `render`, `batch`, `diff`, `golden`; the small ones here), errors mapped to exit
//! statuses; and what the commands share (writing to standard output, signals, exit 1).

use std::io::{self, Write};

use anyhow::Context;

use super::{Cli, Command, InputArgs};
use crate::{fit::FittedFile, report::TableFormat};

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
    let args = super::panels::legend_words(args);
    let _ = STDOUT_CLOSED.set(crate::util::output::check_stdout_open().is_err());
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
                &format!("'{}'", crate::util::escape::shorten(g, 40)),
            );
        }
    }
    for g in given {
        let short = crate::util::escape::shorten(&g, 40);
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

use crate::util::escape::escape_controls;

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
            let format = args.format;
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
        Command::Render(args) => super::render::run(&args),
        Command::Batch(args) => super::batch::batch(&args),
        Command::MergeManifests(args) => super::batch::merge_manifests(&args),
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
        Command::Diff(args) => super::diff::run(&args),
        Command::Golden(args) => super::golden::run(&args),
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
            let format = args.format;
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

/// Exit code of `diff` when the images differ.
const EXIT_DIFFERENT: u8 = 1;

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

/// Exit 1 without an error message: `diff` found a difference, or a `batch` file failed.
#[derive(Debug, thiserror::Error)]
#[error("exit 1")]
pub(super) struct ExitOne;

/// Exit 2 without a further message: the error was printed already.
#[derive(Debug, thiserror::Error)]
#[error("exit 2")]
pub(super) struct Quiet;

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
    let file = crate::fit::fit_point_file(&points, crate::fit::FileFit::log(options, log_coords))?;
    for w in file
        .warnings
        .iter()
        .filter(|w| input.fit.verbose || !w.routine)
    {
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
pub(super) fn write_stdout(f: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> anyhow::Result<()> {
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
pub(super) fn refuse_closed_stdout() -> anyhow::Result<()> {
    if STDOUT_CLOSED.get().copied().unwrap_or(false) {
        anyhow::bail!("standard output is closed: nothing could be printed");
    }
    Ok(())
}
