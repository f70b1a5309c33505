//! `batch` at the command line: plan, render with progress, the summary, the manifest.

use crate::util::escape::escape_controls;

use super::UsageError;
use std::path::{Path, PathBuf};

use super::run::{ExitOne, Quiet, install_signal_handler};

/// Every file the batch reads (`files`), as an input that no output (a figure, the
/// manifest) may replace; a manifest named like one of the batch's figures (`jobs`) is
/// refused.
pub fn batch_inputs(
    args: &super::BatchArgs,
    files: &[crate::batch::Job],
    jobs: &[crate::batch::Job],
    options: &crate::batch::BatchOptions,
) -> anyhow::Result<crate::util::output::Inputs> {
    // Every file the batch reads is an input that no output (a figure, the manifest) may
    // replace; `jobs` are the figures (a file each, or a contact sheet each).
    let mut inputs = crate::util::output::Inputs::new();
    for j in files {
        inputs.add(&j.input);
    }
    for f in [
        args.style.style_file.as_deref(),
        options.style.font.as_deref(),
    ]
    .into_iter()
    .flatten()
    {
        inputs.add(f);
    }
    if let Some(manifest) = &args.manifest {
        let journal = crate::batch::manifest::journal_path(manifest);
        inputs.check(manifest)?;
        inputs.check(&journal)?;
        let out_dir = crate::util::output::full_path(&args.out_dir);
        for path in [manifest, &journal] {
            let full = crate::util::output::full_path(path);
            if let Ok(rel) = full.strip_prefix(&out_dir)
                && let Some(j) = jobs
                    .iter()
                    .find(|j| j.output.strip_prefix(&args.out_dir).is_ok_and(|r| r == rel))
            {
                return Err(UsageError(format!(
                    "--manifest {} is the figure of {}: give the manifest another name",
                    path.display(),
                    j.input.display()
                ))
                .into());
            }
        }
    }
    Ok(inputs)
}

/// The batch's progress bar at a terminal.
pub fn progress_bar(total: usize, unit: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {unit}, {{per_sec}}, ETA {{eta}} {{msg}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

/// The batch's summary line and its failures, to standard error.
pub fn print_batch_summary(
    args: &super::BatchArgs,
    summary: &crate::batch::manifest::Summary,
    failed: usize,
    failures: &[(usize, String, String)],
    manifest_error: Option<&str>,
) {
    let (rendered, up_to_date) = (summary.rendered, summary.up_to_date);
    if !args.quiet {
        // What the files' readers and figures said: counted here, listed in the manifest.
        let (warnings, notes) = (summary.warnings, summary.notes);
        let extra = if warnings + notes == 0 {
            String::new()
        } else {
            format!(
                ", {warnings} warning{}, {notes} note{}{}",
                if warnings == 1 { "" } else { "s" },
                if notes == 1 { "" } else { "s" },
                if args.manifest.is_some() {
                    " (listed in the manifest)"
                } else {
                    " (--manifest lists them)"
                }
            )
        };
        say!("{rendered} rendered, {up_to_date} up to date, {failed} failed{extra}");
    }
    for (_, input, why) in failures {
        let why = escape_controls(why);
        if why.starts_with(input.as_str()) {
            say!("failed: {why}");
        } else {
            say!("failed: {}: {why}", escape_controls(input));
        }
    }
    if let Some(e) = manifest_error {
        say!("failed: manifest: {e}");
    }
}

/// `batch`: plan, render in parallel with progress, summarise, write the manifest.
pub fn batch(args: &super::BatchArgs) -> anyhow::Result<()> {
    use crate::batch::{self, Status};
    use std::io::IsTerminal;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

    let mut style = args.style.style().map_err(UsageError)?;
    super::panels::warn_unused_sections(args.style.style_file.as_deref(), "batch");
    style.validate()?;
    let mut fit_args = args.fit.clone();
    fit_args.take_style_keys(&mut style);
    let fit = fit_args.fit_options().map_err(UsageError)?;
    let mut jobs = batch::plan_as(&args.inputs, args.recursive, &args.out_dir, args.format)?;
    let mut options = batch::BatchOptions {
        jobs: args.jobs.map(|n| n as usize),
        skip_up_to_date: args.skip_up_to_date,
        shared_axes: args.shared_axes,
        read: crate::ReadOptions {
            label_column: style.labels.as_ref().and_then(|l| l.column()),
            ..fit_args.read_options()
        },
        fit,
        style,
        style_file: args.style.style_file.clone(),
        format: args.format,
        inputs: crate::util::output::Inputs::new(),
        out_dir: Some(args.out_dir.clone()),
        verbose: fit_args.verbose,
    };
    // The window of the whole batch, before it is split: every shard draws the same axes as
    // a batch run on one machine.
    batch::fix_shared_axes(&jobs, &mut options);
    if let Some((k, n)) = args.shard {
        jobs.retain(|j| batch::shard_of(&j.relative, n) == k);
    }
    let (sheets, figures) = contact_sheets(args, &jobs, &options)?;
    options.inputs = batch_inputs(args, &jobs, &figures, &options)?;
    remove_stale_temporaries(args, &figures);
    let unit = if sheets.is_some() { "sheets" } else { "files" };
    let cancel = Arc::new(AtomicBool::new(false));
    // Ctrl-C, and the SIGTERM a scheduler sends (scancel, a time limit): finish the files
    // being written (atomically), start no more, write the manifest.
    install_signal_handler(Some(Arc::clone(&cancel)));
    let total = figures.len();
    let done = AtomicUsize::new(0);
    let bar = (!args.quiet && std::io::stderr().is_terminal()).then(|| progress_bar(total, unit));
    let step = (total / 10).max(1);
    let progress = || {
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        match &bar {
            Some(bar) => bar.inc(1),
            // Plain lines for logs: every tenth of the batch.
            None if !args.quiet && (n.is_multiple_of(step) || n == total) => {
                say!("batch: {n}/{total} {unit}");
            }
            None => {}
        }
    };
    // Nothing of a finished file is kept but its counts, its failure and its manifest line.
    struct Tally {
        summary: batch::manifest::Summary,
        failures: Vec<(usize, String, String)>,
        writer: Option<batch::manifest::ManifestWriter>,
    }
    let tally = std::sync::Mutex::new(Tally {
        summary: batch::manifest::Summary::default(),
        failures: Vec::new(),
        writer: args.manifest.as_ref().map(|path| {
            batch::manifest::ManifestWriter::create(
                path,
                batch::manifest::Header {
                    splinefig: env!("CARGO_PKG_VERSION").into(),
                    shard: args.shard.map(|(k, n)| [k, n]),
                    shards: None,
                    options_sha256: batch::options_hash(&options),
                    format: options.format.extension().into(),
                    files: total,
                },
            )
        }),
    });
    let each = |index: usize, entry: batch::Entry| {
        progress();
        let mut t = tally.lock().unwrap_or_else(|e| e.into_inner());
        t.summary.add(&entry);
        if let Some(w) = t.writer.as_mut() {
            w.record(index, &entry);
        }
        if entry.status == Status::Failed {
            let why = entry.error.unwrap_or_else(|| "unknown error".into());
            t.failures.push((index, entry.input, why));
        }
    };
    match &sheets {
        Some((sheets, grid)) => batch::sheets::run_sheets(sheets, grid, &options, &each, &cancel)?,
        None => batch::run_each(&jobs, &options, &each, &cancel)?,
    }
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let Tally {
        summary,
        mut failures,
        writer,
    } = tally.into_inner().unwrap_or_else(|e| e.into_inner());
    failures.sort_by_key(|f| f.0);
    // The manifest is finished last; its failure is one more failure, never a lost summary.
    let manifest_error = writer
        .and_then(|w| w.finish(summary).err())
        .map(|e| escape_controls(&e));
    let failed = summary.failed + usize::from(manifest_error.is_some());
    print_batch_summary(args, &summary, failed, &failures, manifest_error.as_deref());
    if cancel.load(Ordering::Relaxed) {
        say!("interrupted: finished files were kept");
    }
    if failed > 0 {
        return Err(ExitOne.into());
    }
    Ok(())
}

/// The contact sheets of `batch --panel-by file` (a figure per folder, or per page of
/// one) with the grid they take, and the batch's figures as jobs: one per file, or one per
/// sheet whose input is the folder.
#[allow(clippy::type_complexity)]
fn contact_sheets(
    args: &super::BatchArgs,
    jobs: &[crate::batch::Job],
    options: &crate::batch::BatchOptions,
) -> anyhow::Result<(
    Option<(Vec<crate::batch::sheets::Sheet>, crate::panels::PanelGrid)>,
    Vec<crate::batch::Job>,
)> {
    use crate::batch;
    let sheets = match super::panels::contact_sheets(
        &args.panel,
        args.shard.is_some(),
        options.style.dpi,
    )? {
        Some((fixed, grid)) => {
            let sheets = batch::sheets::plan_sheets(jobs, fixed, &args.out_dir, args.format)?;
            Some((sheets, grid))
        }
        None => None,
    };
    let figures: Vec<batch::Job> = match &sheets {
        Some((sheets, _)) => sheets
            .iter()
            .map(|s| batch::Job {
                input: s.folder.clone(),
                relative: s.relative.clone(),
                output: s.output.clone(),
            })
            .collect(),
        None => jobs.to_vec(),
    };
    Ok((sheets, figures))
}

/// Removes what a run killed with SIGKILL left behind: temporary files of this run's own
/// outputs (and its manifest), which no later run would otherwise see; says how many.
fn remove_stale_temporaries(args: &super::BatchArgs, jobs: &[crate::batch::Job]) {
    use crate::batch;
    let manifest_paths: Vec<std::path::PathBuf> = args
        .manifest
        .iter()
        .flat_map(|m| [m.clone(), batch::manifest::journal_path(m)])
        .collect();
    let stale = batch::remove_stale_temporaries(
        jobs.iter()
            .map(|j| j.output.as_path())
            .chain(manifest_paths.iter().map(|p| p.as_path())),
    );
    if let Some(first) = stale.first() {
        say!(
            "note: removed {} temporary file{} left by an earlier run that did not finish ({}{})",
            stale.len(),
            if stale.len() == 1 { "" } else { "s" },
            crate::util::escape::escape_os(first.as_os_str()),
            if stale.len() > 1 { ", ..." } else { "" }
        );
    }
}

/// `merge-manifests`: check that the shards fit together, write one manifest, summarise.
pub fn merge_manifests(args: &super::MergeManifestsArgs) -> anyhow::Result<()> {
    use crate::batch::{self, manifest};
    let output = args.output.clone().unwrap_or_else(|| PathBuf::from("-"));
    let mut inputs = crate::util::output::Inputs::new();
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
