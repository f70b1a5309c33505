//! The `splinefig` command: parse arguments, call the library, map errors to exit codes.

mod cli;

use std::io::{self, Write};
use std::process::ExitCode;

use anyhow::Context;
use clap::Parser;

use cli::{Cli, Command, FitFormatArg, InputArgs, SampleFormatArg, SampleMode};
use splinefig::{FittedFile, SampleFormat, TableFormat};

/// Exit code for bad input or usage (as clap uses).
const EXIT_USAGE: u8 = 2;
/// Exit code for other failures (I/O, limits).
const EXIT_FAILURE: u8 = 1;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            if is_broken_pipe(&err) {
                return ExitCode::SUCCESS;
            }
            eprintln!("error: {err:#}");
            let input = err.chain().any(
                |e| matches!(e.downcast_ref::<splinefig::Error>(), Some(e) if e.is_input_error()),
            ) || err.downcast_ref::<UsageError>().is_some();
            ExitCode::from(if input { EXIT_USAGE } else { EXIT_FAILURE })
        }
    }
}

/// A combination of options that does not fit together.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
struct UsageError(String);

fn is_broken_pipe(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.downcast_ref::<io::Error>()
            .is_some_and(|e| e.kind() == io::ErrorKind::BrokenPipe)
    })
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Fit(args) => {
            let file = fit(&args.input)?;
            let format = match args.format {
                FitFormatArg::Table => TableFormat::Table,
                FitFormatArg::Json => TableFormat::Json,
                FitFormatArg::Csv => TableFormat::Csv,
            };
            write_stdout(|out| splinefig::write_fit(out, &file, format))
        }
        Command::Render(args) => render(&args),
        Command::Explain(args) => {
            let file = fit(&args.input)?;
            let options = args.options();
            if options.coord == Some(2) && file.curves.iter().any(|c| c.spline.dim() < 3) {
                return Err(
                    UsageError("--coord z needs a 3D point file (x y z columns)".into()).into(),
                );
            }
            let text = splinefig::explain(&file.curves, &file.source_name, &options);
            write_stdout(|out| out.write_all(text.as_bytes()))
        }
        Command::Sample(args) => {
            let file = fit(&args.input)?;
            let mut stats = splinefig::FlattenStats::default();
            let mut samples = Vec::with_capacity(file.curves.len());
            for (i, c) in file.curves.iter().enumerate() {
                let curve_context = || format!("{}: curve {}", file.source_name, i + 1);
                samples.push(match args.mode() {
                    SampleMode::PerSegment(n) => splinefig::sample_per_segment(&c.spline, n),
                    SampleMode::Tolerance(tol) => {
                        let (s, st) = splinefig::sample_by_tolerance(&c.spline, tol)
                            .with_context(curve_context)?;
                        stats.add(&st);
                        s
                    }
                    SampleMode::Arc(spacing) => splinefig::sample_by_arc_length(&c.spline, spacing)
                        .with_context(curve_context)?,
                });
            }
            if args.stats {
                let tol = args.tolerance.unwrap_or_default();
                eprintln!(
                    "vertices: {}, segments: {}, optimal estimate: {} ({:.3}x), Wang uniform: {}, largest deviation: {:.6e} (tolerance {tol})",
                    stats.vertices,
                    stats.segments,
                    stats.optimal_estimate,
                    stats.segments as f64 / stats.optimal_estimate.max(1) as f64,
                    stats.wang_count,
                    stats.max_deviation,
                );
            }
            let dim = file.curves.first().map_or(2, |c| c.spline.dim());
            let format = match args.format {
                SampleFormatArg::Csv => SampleFormat::Csv,
                SampleFormatArg::Json => SampleFormat::Json,
            };
            write_stdout(|out| {
                splinefig::write_samples(out, &samples, dim, args.derivatives, format)
            })
        }
    }
}

/// `render`: fit, draw, encode, write atomically.
fn render(args: &cli::RenderArgs) -> anyhow::Result<()> {
    let style = args.style().map_err(UsageError)?;
    style.validate()?;
    let file = fit(&args.input)?;
    let image = splinefig::render_file(&file, &style)
        .with_context(|| format!("rendering {}", file.source_name))?;
    let png = splinefig::encode_png(&image, style.dpi, style.compression)?;
    splinefig::write_atomic(&args.output, &png)?;
    Ok(())
}

/// Reads and fits the input, printing warnings to stderr.
fn fit(input: &InputArgs) -> anyhow::Result<FittedFile> {
    let options = input.fit_options().map_err(UsageError)?;
    let file = splinefig::fit_file(&input.file, &input.read_options(), options)?;
    for w in &file.warnings {
        eprintln!("warning: {w}");
    }
    Ok(file)
}

fn write_stdout(f: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> anyhow::Result<()> {
    let stdout = io::stdout();
    let mut out = io::BufWriter::new(stdout.lock());
    f(&mut out)
        .and_then(|()| out.flush())
        .context("writing to standard output")
}
