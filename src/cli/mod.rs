//! The `splinefig` command: its definitions (clap) and their conversion into the library's
//! typed options, one file per group of commands, and [`run_args`], which runs a command
//! line. It lives in the library so that the binary and the Python wheel's `splinefig`
//! command are one program; it is not a library API (hidden from the docs, free to change).

/// `eprintln!` that never panics: a message that cannot be written (standard error closed,
/// or a pipe whose reader left, `2>&1 | head -1`) is dropped, and the command's exit status
/// still says how it went.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

/// `eprint!` that never panics (see `say!`).
macro_rules! say_raw {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stderr(), $($t)*);
    }};
}

pub mod batch;
mod diff;
mod fit;
mod golden;
mod panels;
mod render;
pub mod review;
mod run;
mod style;
pub mod suite;

pub use run::run_args;

use clap::{Parser, Subcommand};

pub use diff::{DiffArgs, DiffFormatArg};
pub use fit::{ExplainArgs, FitArgs, InputArgs, SampleArgs};
pub use golden::{GoldenAction, GoldenArgs};
pub use render::{BatchArgs, MergeManifestsArgs, RenderArgs};
pub use style::StyleCmdArgs;

/// Smooth parametric cubic splines through points, as tables, samples and figures.
#[derive(Debug, Parser)]
#[command(name = "splinefig", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Fit splines and print their coefficients (t, value, S'', a, b, c, d per coordinate).
    Fit(FitArgs),
    /// Fit splines and print points sampled on them.
    Sample(SampleArgs),
    /// Fit splines and draw them, with markers at the points, into a PNG, SVG or PDF figure.
    Render(RenderArgs),
    /// Render many point files to PNGs in parallel (exit 1 if any failed).
    Batch(BatchArgs),
    /// Join the manifests of a batch's shards into one (exit 1 if a shard had failures,
    /// 2 if the shards do not fit together).
    MergeManifests(MergeManifestsArgs),
    /// Show the article's worked calculation for a point file, step by step.
    Explain(ExplainArgs),
    /// Compare two images, or two folders of images, perceptually (exit 0 same, 1 different, 2 error).
    Diff(DiffArgs),
    /// Review, accept or reject pending golden images (`*.png.new`).
    Golden(GoldenArgs),
    /// Print the default style as a TOML style file to start from.
    Style(StyleCmdArgs),
    /// Print a shell completion script: `splinefig completions bash > ~/.local/share/bash-completion/completions/splinefig`.
    Completions(CompletionsArgs),
    /// Print the man page (roff): `splinefig man > splinefig.1`, then `man ./splinefig.1`.
    Man,
}

/// `splinefig completions`.
#[derive(Debug, clap::Args)]
pub struct CompletionsArgs {
    /// The shell.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// A combination of options that does not fit together (exit 2, as clap's usage errors).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);
