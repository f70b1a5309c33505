//! Joining the manifests of the shards of one batch, with every reason they do not fit.

use crate::batch::manifest::{BTreeMap, Header, Summary, read};
use crate::batch::{Entry, shard_of};
use crate::error::{Error, Result};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The shards of one batch joined: the header and summary of the whole, entries sorted by
/// relative path, and what the input tree holds that no shard covered.
///
/// ```
/// # use splinefig::batch::{BatchOptions, plan, run};
/// # let dir = tempfile::tempdir()?;
/// # std::fs::write(dir.path().join("a.csv"), "0 0\n1 1\n2 0\n")?;
/// # std::fs::write(dir.path().join("b.csv"), "0 0\n1 2\n2 0\n3 1\n")?;
/// # let out = dir.path().join("out");
/// # let jobs = plan(&[dir.path().to_path_buf()], false, &out)?;
/// # let opts = BatchOptions { style: splinefig::Style { view: splinefig::view::ViewOptions { width: 64, height: 48, ..Default::default() }, ..Default::default() }, ..Default::default() };
/// # let entries = run(&jobs, &opts, &|_| {}, &std::sync::atomic::AtomicBool::new(false))?;
/// use splinefig::batch::manifest::{Header, Summary, merge, write};
/// let mut paths = Vec::new();
/// for k in 1..=2 {
///     let mine: Vec<_> = entries.iter().filter(|e| splinefig::batch::shard_of(&e.relative, 2) == k).cloned().collect();
///     let mut summary = Summary::default();
///     mine.iter().for_each(|e| summary.add(e));
///     let header = Header { splinefig: env!("CARGO_PKG_VERSION").into(), shard: Some([k, 2]), shards: None,
///         options_sha256: "ab".repeat(32), format: "png".into(), files: mine.len() };
///     let path = dir.path().join(format!("m{k}.json"));
///     write(&path, &header, &summary, &mine)?;
///     paths.push(path);
/// }
/// let merged = merge(&paths, None)?;
/// assert_eq!((merged.header.shards, merged.summary.rendered), (Some(2), 2));
/// assert!(merged.failed_shards.is_empty());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    /// `shard: null`, `shards: N`, the common options hash, every file.
    pub header: Header,
    /// The counts over all shards.
    pub summary: Summary,
    /// Every shard's entries, sorted by relative path.
    pub entries: Vec<Entry>,
    /// Shards that recorded failures, as `K/N`.
    pub failed_shards: Vec<String>,
}

/// At most this many problems are listed in the error of [`merge`].
const MAX_LISTED: usize = 20;

/// Joins the manifests `paths` of the shards of one batch. `tree`, when given, is the
/// relative path of every input of the batch (from [`crate::batch::plan_as`] on the same inputs):
/// each must be covered by a shard.
///
/// # Errors
/// [`Error::ShardsDoNotFit`] listing every reason the shards do not fit together: a manifest
/// without a shard or an options hash, different N, versions, formats or options, a shard
/// given twice or missing, an input twice or in the wrong shard, a run that did not finish
/// (no summary), inputs of the tree that no shard covered. [`Error::Io`] for a manifest
/// that cannot be read.
///
/// ```
/// use splinefig::batch::manifest::merge;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("m1.json"), r#"{"entries": []}"#)?;
/// // A manifest without a header (no shard, no options hash) cannot be merged; the error says why.
/// assert!(merge(&[dir.path().join("m1.json")], None).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn merge(paths: &[PathBuf], tree: Option<&[String]>) -> Result<Merged> {
    let mut problems: Vec<String> = Vec::new();
    let mut shards: BTreeMap<u32, PathBuf> = BTreeMap::new();
    let mut first: Option<(PathBuf, Header)> = None;
    let mut seen: HashMap<String, (PathBuf, u32)> = HashMap::new();
    let mut entries: Vec<Entry> = Vec::new();
    let mut failed_shards = Vec::new();
    for path in paths {
        let m = read(path)?;
        let name = path.display().to_string();
        let Some(header) = m.header else {
            problems.push(format!(
                "{name}: no header (made by a splinefig before 0.2, or not by `batch --manifest`)"
            ));
            continue;
        };
        let Some([k, n]) = header.shard else {
            problems.push(format!("{name}: not a shard (made without --shard K/N)"));
            continue;
        };
        if k == 0 || n == 0 || k > n || n > MAX_SHARDS {
            problems.push(format!(
                "{name}: shard {k}/{n} is impossible (K/N with 1 <= K <= N <= {MAX_SHARDS})"
            ));
            continue;
        }
        if let Some((fname, f)) = &first {
            if let Some(p) = mismatch(&name, &header, fname, f) {
                let fatal = f.shard.unwrap_or_default()[1] != n;
                problems.push(p);
                if fatal {
                    continue;
                }
            }
        } else {
            first = Some((path.clone(), header.clone()));
        }
        if let Some(other) = shards.insert(k, path.clone()) {
            problems.push(format!(
                "shard {k}/{n} is given twice: {} and {name}",
                other.display()
            ));
            continue;
        }
        match m.summary {
            None => problems.push(format!(
                "{name}: shard {k}/{n} did not finish (no summary line): run it again, with --skip-up-to-date"
            )),
            Some(s) if s.failed > 0 => failed_shards.push(format!("{k}/{n}")),
            Some(_) => {}
        }
        for e in m.entries {
            let key = if e.relative.is_empty() {
                e.input.clone()
            } else {
                e.relative.clone()
            };
            let home = shard_of(&key, n);
            if home != k {
                problems.push(format!(
                    "{name}: {key} belongs to shard {home}/{n}, not {k}/{n}"
                ));
            }
            if let Some((other, ok)) = seen.insert(key.clone(), (path.clone(), k)) {
                problems.push(format!(
                    "{key} is in two manifests: {} (shard {ok}) and {name} (shard {k})",
                    other.display()
                ));
                continue;
            }
            entries.push(e);
        }
    }
    let Some((_, mut header)) = first else {
        return Err(fit_error(&problems)
            .unwrap_or_else(|| Error::InvalidOption("no manifests given".into())));
    };
    let n = header.shard.map_or(1, |s| s[1]);
    coverage_problems(n, &shards, &seen, tree, &mut problems);
    if let Some(e) = fit_error(&problems) {
        return Err(e);
    }
    entries.sort_by(|a, b| (&a.relative, &a.input).cmp(&(&b.relative, &b.input)));
    let mut summary = Summary::default();
    for e in &entries {
        summary.add(e);
    }
    header.shard = None;
    header.shards = Some(n);
    header.files = entries.len();
    Ok(Merged {
        header,
        summary,
        entries,
        failed_shards,
    })
}

/// Why shard manifest `name` (its `header`) cannot join the first one, `fname` (its `f`):
/// another N (then it is left out), version, format or options.
fn mismatch(name: &str, header: &Header, fname: &Path, f: &Header) -> Option<String> {
    let f_shard = f.shard.unwrap_or_default();
    let [k, n] = header.shard.unwrap_or_default();
    let fname = fname.display();
    if f_shard[1] != n {
        return Some(format!(
            "{name} is shard {k}/{n} but {fname} is shard {}/{}: the shards were made with different N",
            f_shard[0], f_shard[1]
        ));
    }
    if f.splinefig != header.splinefig {
        Some(format!(
            "{name} was made by splinefig {} but {fname} by {}",
            header.splinefig, f.splinefig
        ))
    } else if f.format != header.format {
        Some(format!(
            "{name} holds {} figures but {fname} {} figures",
            header.format, f.format
        ))
    } else if f.options_sha256 != header.options_sha256 {
        Some(format!(
            "{name} and {fname} were made with different options (options_sha256 {} and {})",
            short(&header.options_sha256),
            short(&f.options_sha256)
        ))
    } else {
        None
    }
}

/// The shards of `n` that are missing, and the inputs of the `tree` no shard covers.
fn coverage_problems(
    n: u32,
    shards: &BTreeMap<u32, PathBuf>,
    seen: &HashMap<String, (PathBuf, u32)>,
    tree: Option<&[String]>,
    problems: &mut Vec<String>,
) {
    // Every shard given is one of 1..=n (checked as read): the rest are missing. Only the
    // first few are named, so that a forged N costs nothing.
    let count = (n as usize).saturating_sub(shards.len());
    if count > 0 {
        let mut named: Vec<String> = (1..=n)
            .filter(|k| !shards.contains_key(k))
            .take(MAX_LISTED)
            .map(|k| format!("{k}/{n}"))
            .collect();
        if count > named.len() {
            named.push(format!("and {} more", count - named.len()));
        }
        problems.push(format!(
            "missing shard{}: {}",
            plural(count),
            named.join(", ")
        ));
    }
    if let Some(tree) = tree {
        let uncovered: Vec<&String> = tree.iter().filter(|r| !seen.contains_key(*r)).collect();
        if !uncovered.is_empty() {
            problems.push(format!(
                "{} input{} of the tree covered by no shard:",
                uncovered.len(),
                plural(uncovered.len())
            ));
            problems.extend(uncovered.into_iter().map(|r| format!("not covered: {r}")));
        }
    }
}

/// The largest shard count a manifest may record: `--shard K/N` takes no more.
pub const MAX_SHARDS: u32 = 1_000_000;

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

fn short(hash: &str) -> &str {
    hash.get(..12).unwrap_or(hash)
}

fn fit_error(problems: &[String]) -> Option<Error> {
    if problems.is_empty() {
        return None;
    }
    let mut listed: Vec<String> = problems.iter().take(MAX_LISTED).cloned().collect();
    if problems.len() > MAX_LISTED {
        listed.push(format!("... and {} more", problems.len() - MAX_LISTED));
    }
    Some(Error::ShardsDoNotFit { problems: listed })
}
