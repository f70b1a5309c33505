//! `batch`'s helpers at the command line: the input check, the progress bar, the summary.

use crate::escape::escape_controls;

use super::UsageError;

/// Every file the batch reads, as an input that no output (a figure, the manifest) may
/// replace; a manifest named like one of the batch's figures is refused.
pub fn batch_inputs(
    args: &super::BatchArgs,
    jobs: &[crate::batch::Job],
    options: &crate::batch::BatchOptions,
) -> anyhow::Result<crate::output::Inputs> {
    // Every file the batch reads is an input that no output (a figure, the manifest) may
    // replace.
    let mut inputs = crate::output::Inputs::new();
    for j in jobs {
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
        let out_dir = crate::output::full_path(&args.out_dir);
        for path in [manifest, &journal] {
            let full = crate::output::full_path(path);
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
pub fn progress_bar(total: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} files, {per_sec}, ETA {eta} {msg}",
        )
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
