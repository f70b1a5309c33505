//! `diff EXPECTED_DIR ACTUAL_DIR` and `golden review --report`: run the suite, print it, and
//! write its reg.json, JUnit XML and HTML page.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;
use splinefig::suite::{self, ItemStatus, SuiteOptions, SuiteReport, html};

use super::{DiffArgs, UsageError};

/// The flags that only mean something for folders, when given.
pub fn folder_flags(args: &DiffArgs) -> Vec<&'static str> {
    let mut v = Vec::new();
    for (given, flag) in [
        (args.jobs.is_some(), "--jobs"),
        (args.diff_dir.is_some(), "--diff-dir"),
        (args.strict, "--strict"),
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

/// True when `inner` is `outer` or inside it (both made absolute).
fn inside(inner: &Path, outer: &Path) -> bool {
    let abs = |p: &Path| {
        std::fs::canonicalize(p)
            .or_else(|_| std::path::absolute(p))
            .unwrap_or_else(|_| p.to_path_buf())
    };
    // The output may not exist yet: its nearest existing ancestor decides.
    let mut probe = inner.to_path_buf();
    let mut rest = Vec::new();
    while !probe.exists() {
        match (probe.parent(), probe.file_name()) {
            (Some(p), Some(n)) => {
                rest.push(n.to_os_string());
                probe = p.to_path_buf();
            }
            _ => break,
        }
    }
    let mut full = abs(if probe.as_os_str().is_empty() {
        Path::new(".")
    } else {
        &probe
    });
    for n in rest.into_iter().rev() {
        full.push(n);
    }
    full.starts_with(abs(outer))
}

/// Runs a folder comparison; returns whether the run fails (exit 1).
pub fn diff_dirs(args: &DiffArgs, options: splinefig::DiffOptions) -> anyhow::Result<bool> {
    for (out, flag) in [
        (args.diff_dir.as_deref(), "--diff-dir"),
        (args.json.as_deref(), "--json"),
        (args.junit.as_deref(), "--junit"),
        (args.report.as_deref(), "--report"),
    ] {
        if let Some(o) = out {
            for dir in [&args.expected, &args.actual] {
                if inside(o, dir) {
                    return Err(UsageError(format!(
                        "{flag} {} is inside {}: outputs must not go into the folders compared",
                        o.display(),
                        dir.display()
                    ))
                    .into());
                }
            }
        }
    }
    // Diff images for the page: next to it, unless a folder is given; in a temporary
    // folder when the page holds them.
    let mut _temp = None;
    let diff_dir: Option<PathBuf> = match (&args.diff_dir, &args.report) {
        (Some(d), _) => Some(d.clone()),
        (None, Some(page)) if args.report_embed => {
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
    let opts = SuiteOptions {
        diff: options,
        budget: splinefig::DiffBudget {
            max_diff_pixels: args.max_diff_pixels,
            max_diff_ratio: args.max_diff_ratio,
        },
        jobs: args.jobs.map(|j| j as usize),
        diff_dir,
    };
    let report = suite::compare_dirs(&args.expected, &args.actual, &opts)?;
    write_outputs(
        &report,
        args.json.as_deref(),
        args.junit.as_deref(),
        args.strict,
    )?;
    if let Some(page) = &args.report {
        write_page(&report, page, args.report_embed, "Visual regression")?;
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
    let fails = report.fails(args.strict);
    if args.update {
        for line in suite::update(&report, args.prune)? {
            if !quiet {
                writeln!(out, "{line}")?;
            }
        }
        out.flush()?;
        // Accepted changes pass; only unreadable images still fail.
        return Ok(report.count(ItemStatus::Failed) > 0);
    }
    out.flush()?;
    Ok(fails)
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
        ItemStatus::Failed => format!("{status:<8} {}  {}", i.path, i.reason),
        _ => format!("{status:<8} {}", i.path),
    }
}

/// Writes reg.json and JUnit XML when asked for (atomically).
pub fn write_outputs(
    report: &SuiteReport,
    json: Option<&Path>,
    junit: Option<&Path>,
    strict: bool,
) -> anyhow::Result<()> {
    if let Some(path) = json {
        let text = serde_json::to_string_pretty(&suite::reg_json(report))? + "\n";
        splinefig::write_atomic(path, text.as_bytes())?;
    }
    if let Some(path) = junit {
        splinefig::write_atomic(path, suite::junit_xml(report, strict).as_bytes())?;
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
    splinefig::write_atomic(page, text.as_bytes())?;
    Ok(())
}

/// `golden review --report`: the page for the pending `.png.new` goldens against the
/// current ones.
pub fn golden_page(dir: &Path, pending: &[String], page: &Path, embed: bool) -> anyhow::Result<()> {
    let pairs: Vec<suite::Pair> = pending
        .iter()
        .map(|name| {
            let golden = dir.join(format!("{name}.png"));
            suite::Pair {
                path: format!("{name}.png"),
                expected: golden.exists().then_some(golden),
                actual: Some(dir.join(format!("{name}.png.new"))),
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
        diff: splinefig::DiffOptions::default(),
        diff_dir: Some(diff_dir),
        ..SuiteOptions::default()
    };
    let report = suite::compare_pairs(&pairs, dir, dir, &opts)?;
    write_page(&report, page, embed, "Pending goldens")
}
