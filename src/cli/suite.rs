//! `diff EXPECTED_DIR ACTUAL_DIR` and `golden review --report`: run the suite, print it, and
//! write its reg.json, JUnit XML and HTML page.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::suite::{self, ItemStatus, SuiteOptions, SuiteReport, html};
use anyhow::Context;

use super::{DiffArgs, UsageError};

/// Which one-sided images fail: both unless relaxed (`--allow-new`, `--allow-deleted`,
/// `--lenient`); `--strict` is the default said outright.
pub fn strictness(args: &DiffArgs) -> suite::Strictness {
    suite::Strictness {
        new_fails: !(args.allow_new || args.lenient),
        deleted_fails: !(args.allow_deleted || args.lenient),
    }
}

/// The flags that only mean something for folders, when given.
pub fn folder_flags(args: &DiffArgs) -> Vec<&'static str> {
    let mut v = Vec::new();
    for (given, flag) in [
        (args.jobs.is_some(), "--jobs"),
        (args.diff_dir.is_some(), "--diff-dir"),
        (args.strict, "--strict"),
        (args.allow_new, "--allow-new"),
        (args.allow_deleted, "--allow-deleted"),
        (args.lenient, "--lenient"),
        (args.json.is_some(), "--json"),
        (args.junit.is_some(), "--junit"),
        (args.report.is_some(), "--report"),
        (args.update, "--update"),
    ] {
        if given {
            v.push(flag);
        }
    }
    v
}

/// Runs a folder comparison; returns whether the run fails (exit 1).
pub fn diff_dirs(args: &DiffArgs, options: crate::DiffOptions) -> anyhow::Result<bool> {
    let (expected, actual) = (&args.expected, &args.actual);
    check_paths(args)?;
    // A page written to a device or pipe gets no folder beside it: its images go inside.
    let page_is_special = args
        .report
        .as_deref()
        .is_some_and(|p| std::fs::metadata(p).is_ok_and(|m| !m.is_file() && !m.is_dir()));
    let embed = args.report_embed || page_is_special;
    // Diff images for the page: next to it, unless a folder is given; in a temporary
    // folder when the page holds them.
    let mut _temp = None;
    let diff_dir: Option<PathBuf> = match (&args.diff_dir, &args.report) {
        (Some(d), _) => Some(d.clone()),
        (None, Some(_)) if embed => {
            let t = tempfile::tempdir().context("creating a temporary folder for diff images")?;
            let d = t.path().to_path_buf();
            _temp = Some(t);
            Some(d)
        }
        (None, Some(page)) => {
            let stem = page
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "report".into());
            Some(page.with_file_name(format!("{stem}-diffs")))
        }
        (None, None) => None,
    };
    if let Some(d) = &diff_dir {
        check_diff_dir(d, args.diff_dir.is_some(), expected, actual)?;
    }
    let opts = SuiteOptions {
        diff: options,
        budget: crate::diff::DiffBudget {
            max_diff_pixels: args.max_diff_pixels,
            max_diff_ratio: args.max_diff_ratio,
        },
        jobs: args.jobs.map(|j| j as usize),
        diff_dir,
    };
    let report = suite::compare_dirs(expected, actual, &opts)?;
    let rules = strictness(args);
    let fails = report.fails_under(rules);
    if fails && !args.update {
        // The verdict stands whatever happens to the output below (a closed pipe).
        super::run::found_differences();
    }
    write_outputs(&report, args.json.as_deref(), args.junit.as_deref(), rules)?;
    if let Some(page) = &args.report {
        write_page(&report, page, embed, "Visual regression")?;
    }
    let quiet = args.quiet;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    if args.format == super::DiffFormatArg::Json {
        if !quiet {
            writeln!(
                out,
                "{}",
                serde_json::to_string_pretty(&suite::reg_json(&report))?
            )?;
        }
    } else if !quiet {
        for i in report
            .items
            .iter()
            .filter(|i| i.status != ItemStatus::Passed)
        {
            writeln!(out, "{}", item_line(i))?;
        }
        writeln!(out, "{}", report.summary())?;
    }
    if fails && !args.update {
        explain_failure(&report, rules);
    }
    let mut lines = Vec::new();
    if args.update {
        lines = suite::update(&report, args.prune)?;
    }
    if !quiet {
        for line in &lines {
            writeln!(out, "{}", crate::util::escape::escape_controls(line))?;
        }
    }
    out.flush()?;
    unwritten_images(&report, opts.diff_dir.as_deref())?;
    if args.update {
        // Accepted changes pass; only unreadable images still fail.
        return Ok(report.count(ItemStatus::Failed) > 0);
    }
    Ok(fails)
}

/// Refuses folders and outputs that would act on one another: the same or nested folders,
/// one path for two outputs, an output inside a folder compared.
fn check_paths(args: &DiffArgs) -> anyhow::Result<()> {
    let (expected, actual) = (&args.expected, &args.actual);
    let shown = |p: &Path| crate::util::escape::escape_os(p.as_os_str());
    // Nested folders: an update or prune of one would act on the other.
    if crate::util::output::full_path(actual) == crate::util::output::full_path(expected) {
        return Err(UsageError(format!(
            "{} and {} are the same folder: nothing to compare",
            shown(expected),
            shown(actual)
        ))
        .into());
    }
    if crate::util::output::is_inside(actual, expected)
        || crate::util::output::is_inside(expected, actual)
    {
        return Err(UsageError(format!(
            "{} and {} are nested (one is inside the other): compare folders side by side",
            shown(expected),
            shown(actual)
        ))
        .into());
    }
    // One path for two outputs: one of them would be lost.
    let files = [
        (args.json.as_deref(), "--json"),
        (args.junit.as_deref(), "--junit"),
        (args.report.as_deref(), "--report"),
    ];
    for (k, (a, fa)) in files.iter().enumerate() {
        for (b, fb) in &files[k + 1..] {
            if let (Some(a), Some(b)) = (a, b)
                && (crate::util::output::full_path(a) == crate::util::output::full_path(b)
                    || crate::util::output::same_file(a, b))
            {
                return Err(UsageError(format!(
                    "{fa} and {fb} name the same file {}: give each its own",
                    shown(a)
                ))
                .into());
            }
        }
    }
    for (out, flag) in files {
        if let Some(o) = out {
            for dir in [expected, actual] {
                if crate::util::output::is_inside(o, dir) {
                    return Err(UsageError(format!(
                        "{flag} {} is inside {}: outputs must not go into the folders compared",
                        shown(o),
                        shown(dir)
                    ))
                    .into());
                }
            }
        }
    }
    Ok(())
}

/// The verdict on stderr too (a caller that captures only stderr sees why), with the
/// command that accepts the changes.
fn explain_failure(report: &suite::SuiteReport, rules: suite::Strictness) {
    // The verdict on stderr too (a caller that captures only stderr sees why), with
    // the command that accepts the changes.
    say!("diff: {}", report.summary());
    let hidden = [
        (rules.new_fails, ItemStatus::New, "--allow-new"),
        (rules.deleted_fails, ItemStatus::Deleted, "--allow-deleted"),
    ]
    .iter()
    .filter(|(f, s, _)| *f && report.count(*s) > 0)
    .map(|(_, s, flag)| format!("{} {} ({flag} lets them pass)", report.count(*s), s.name()))
    .collect::<Vec<_>>();
    if !hidden.is_empty() {
        say!("diff: fails on {}", hidden.join(" and "));
    }
    say!("diff: to accept these changes: {}", report.accept_command());
}

/// Diff images that could not be written: a write error (exit 2), the reason once.
fn unwritten_images(report: &suite::SuiteReport, diff_dir: Option<&Path>) -> anyhow::Result<()> {
    let shown = |p: &Path| crate::util::escape::escape_os(p.as_os_str());
    let mut reasons: Vec<&str> = report
        .items
        .iter()
        .filter_map(|i| i.write_error.as_deref())
        .collect();
    let unwritten = reasons.len();
    reasons.sort_unstable();
    reasons.dedup();
    if unwritten > 0 {
        let dir = diff_dir.map(shown).unwrap_or_default();
        anyhow::bail!(
            "{unwritten} diff image{} could not be written in {dir}: {}",
            if unwritten == 1 { "" } else { "s" },
            reasons.join("; ")
        );
    }
    Ok(())
}

/// The diff images' folder may not put an image into the folders compared: refused when a
/// diff image's path lies inside EXPECTED or ACTUAL, unless the folder was named (`named`)
/// inside one of them and holds none of the compared images.
fn check_diff_dir(dir: &Path, named: bool, expected: &Path, actual: &Path) -> anyhow::Result<()> {
    let shown = |p: &Path| crate::util::escape::escape_os(p.as_os_str());
    let dir_full = crate::util::output::full_path(dir);
    for root in [expected, actual] {
        let root_full = crate::util::output::full_path(root);
        if dir_full.starts_with(&root_full) {
            // The folder may hold only this suite's own diff images (from an earlier run):
            // anything else in it could be an approved image.
            let mut ours = std::collections::HashSet::new();
            for other in [expected, actual] {
                let other_full = crate::util::output::full_path(other);
                for rel in suite::image_files(other)? {
                    if !other_full.join(&rel).starts_with(&dir_full) {
                        ours.insert(suite::diff_path(&dir_full, &suite::display_name(&rel)));
                    }
                }
            }
            let holds_images = suite::image_files(root)?.iter().any(|rel| {
                let f = root_full.join(rel);
                f.starts_with(&dir_full) && !ours.contains(&f)
            });
            if !named || holds_images || dir_full == root_full {
                return Err(UsageError(format!(
                    "--diff-dir {} is inside {} and holds images compared: outputs must not go into the folders compared",
                    shown(dir),
                    shown(root)
                ))
                .into());
            }
        } else if root_full.starts_with(&dir_full) {
            // The folder holds EXPECTED or ACTUAL: no diff image may land on a compared image.
            for other in [expected, actual] {
                for rel in suite::image_files(other)? {
                    let name = suite::display_name(&rel);
                    let target = suite::diff_path(&dir_full, &name);
                    if target.starts_with(&root_full) {
                        return Err(UsageError(format!(
                            "--diff-dir {}: the diff image of {} would be written at {} inside {}; choose a folder outside the folders compared",
                            shown(dir),
                            name,
                            shown(&target),
                            shown(root)
                        ))
                        .into());
                    }
                }
            }
        }
    }
    Ok(())
}

fn item_line(i: &suite::SuiteItem) -> String {
    let status = i.status.name();
    match i.status {
        ItemStatus::Changed if i.reason == "size-mismatch" => {
            let s = |v: Option<[u32; 2]>| v.map_or("?".into(), |[w, h]| format!("{w}x{h}"));
            format!(
                "{status:<8} {}  size mismatch: {} vs {}",
                i.path,
                s(i.expected_size),
                s(i.actual_size)
            )
        }
        ItemStatus::Changed => format!(
            "{status:<8} {}  {} px ({:.4} %){}",
            i.path,
            i.diff_pixels,
            100.0 * i.diff_ratio,
            i.diff_image
                .as_ref()
                .map(|d| format!("  diff: {}", d.display()))
                .unwrap_or_default()
        ),
        ItemStatus::Failed => format!(
            "{status:<8} {}  {}",
            i.path,
            crate::util::escape::escape_controls(&i.reason)
        ),
        _ => format!("{status:<8} {}", i.path),
    }
}

/// Writes reg.json and JUnit XML when asked for (atomically).
pub fn write_outputs(
    report: &SuiteReport,
    json: Option<&Path>,
    junit: Option<&Path>,
    rules: suite::Strictness,
) -> anyhow::Result<()> {
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&suite::reg_json(report))? + "\n";
        crate::util::output::write_atomic(path, text.as_bytes())?;
    }
    if let Some(path) = junit {
        crate::util::output::write_atomic(path, suite::junit_xml_under(report, rules).as_bytes())?;
    }
    Ok(())
}

/// Writes the HTML page (atomically).
pub fn write_page(
    report: &SuiteReport,
    page: &Path,
    embed: bool,
    title: &str,
) -> anyhow::Result<()> {
    let links = if embed {
        html::ImageLinks::Embedded
    } else {
        html::ImageLinks::Relative
    };
    let text = html::report_page(report, page, links, title)?;
    crate::util::output::write_atomic(page, text.as_bytes())?;
    Ok(())
}

/// `golden review --report`: the page for the pending `.png.new` goldens against the
/// current ones.
pub fn golden_page(dir: &Path, pending: &[String], page: &Path, embed: bool) -> anyhow::Result<()> {
    let pairs: Vec<suite::Pair> = pending
        .iter()
        .map(|name| {
            let f = crate::golden::pending_format(dir, name);
            match crate::golden::pending_files(dir, name) {
                Ok((golden, new)) => suite::Pair {
                    path: format!("{name}.{f}"),
                    expected: golden.exists().then_some(golden),
                    actual: Some(new),
                    refused: None,
                },
                // Leaves the golden folder: nothing of it is read, compared or embedded.
                Err(e) => suite::Pair {
                    path: format!("{name}.{f}"),
                    expected: None,
                    actual: None,
                    refused: Some(e.to_string()),
                },
            }
        })
        .collect();
    let mut _temp = None;
    let diff_dir = if embed {
        let t = tempfile::tempdir().context("creating a temporary folder for diff images")?;
        let d = t.path().to_path_buf();
        _temp = Some(t);
        d
    } else {
        let stem = page
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "report".into());
        page.with_file_name(format!("{stem}-diffs"))
    };
    let opts = SuiteOptions {
        diff: crate::DiffOptions::default(),
        diff_dir: Some(diff_dir),
        ..SuiteOptions::default()
    };
    let mut report = suite::compare_pairs(&pairs, dir, dir, &opts)?;
    // The page counts as the tests check: the exact rule for an exact golden.
    for (item, name) in report.items.iter_mut().zip(pending) {
        if item.status == ItemStatus::Changed
            && crate::golden::pending_metric(dir, name) == crate::golden::GoldenTolerance::Exact
            && let (Some(e), Some(a)) = (&item.expected_file, &item.actual_file)
            && let (Ok(eb), Ok(ab)) = (std::fs::read(e), std::fs::read(a))
            && let (Ok(ei), Ok(ai)) = (
                crate::diff::decode_image(&eb, e),
                crate::diff::decode_image(&ab, a),
            )
            && (ei.width, ei.height) == (ai.width, ai.height)
        {
            let perceptual = item.diff_pixels;
            item.diff_pixels = crate::golden::exact_differences(&ei, &ai);
            item.diff_ratio = item.diff_pixels as f64 / item.total_pixels.max(1) as f64;
            item.reason = format!(
                "pixels-differ (exact, as the test checks: more than 1 in a channel; {perceptual} perceptually)"
            );
        }
    }
    write_page(&report, page, embed, "Pending goldens")
}
