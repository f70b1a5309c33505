//! `golden`: review, accept, reject and prune the golden images of a folder.

use std::path::PathBuf;

use anyhow::Context;
use clap::{Args, Subcommand};

use super::UsageError;
use super::run::{install_signal_handler, write_stdout};
use crate::util::escape::escape_controls;

/// `splinefig golden`.
#[derive(Debug, Args)]
pub struct GoldenArgs {
    /// What to do.
    #[command(subcommand)]
    pub action: GoldenAction,

    /// The golden folder (default: `golden/` beside the nearest Cargo.toml above the
    /// current folder, as the library finds it; else ./golden).
    #[arg(long, global = true)]
    pub dir: Option<PathBuf>,
}

impl GoldenArgs {
    /// The golden folder: `--dir`, else the package's (see the flag).
    pub fn golden_dir(&self) -> PathBuf {
        self.dir.clone().unwrap_or_else(|| {
            let cwd = std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
            crate::golden::find_golden_dir(&cwd)
        })
    }
}

/// `golden review|accept|reject`.
#[derive(Debug, Subcommand)]
pub enum GoldenAction {
    /// List pending `.png.new` files with their differences from the current goldens.
    Review {
        /// Also write the HTML page of `diff --report` for the pending goldens.
        #[arg(long, value_name = "FILE.html")]
        report: Option<PathBuf>,
        /// With --report: put the images into the page as data URIs.
        #[arg(long, requires = "report")]
        report_embed: bool,
    },
    /// Replace goldens by their pending `.png.new`.
    Accept {
        /// Golden names (paths under the folder, without `.png`).
        names: Vec<String>,
        /// Every pending golden.
        #[arg(long)]
        all: bool,
    },
    /// With --unused: list and delete the goldens no test checked (as `cargo insta test
    /// --unreferenced`), from the names test runs recorded in target/golden-checked.txt.
    Prune {
        /// Delete the goldens that no recorded test run checked.
        #[arg(long, required = true)]
        unused: bool,
        /// Only list them.
        #[arg(long)]
        dry_run: bool,
    },
    /// Delete pending `.png.new` files.
    Reject {
        /// Golden names (paths under the folder, without `.png`).
        names: Vec<String>,
        /// Every pending golden.
        #[arg(long)]
        all: bool,
    },
}

/// `golden review|accept|reject`.
pub(super) fn run(args: &GoldenArgs) -> anyhow::Result<()> {
    install_signal_handler(None);
    use GoldenAction;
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
            let chosen = select(names, *all)?;
            if chosen.is_empty() {
                say!("nothing to accept: no pending goldens in {}", dir.display());
            }
            for name in chosen {
                crate::golden::accept(&dir, &name)?;
                say!("accepted {}", escape_controls(&name));
            }
            Ok(())
        }
        GoldenAction::Reject { names, all } => {
            let chosen = select(names, *all)?;
            if chosen.is_empty() {
                say!("nothing to reject: no pending goldens in {}", dir.display());
            }
            for name in chosen {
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
