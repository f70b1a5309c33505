//! Batch manifests: the record of a batch, written as it goes, and merged across shards.
//!
//! A manifest is written in two forms. The *journal* (JSON Lines, `NAME.jsonl`) grows while
//! the batch runs: a header line (version, shard, options hash), one line per finished file
//! in the order files finish, flushed as each is written, and a summary line when the run
//! ends. A run that was killed leaves a journal without a summary line, which says how far
//! it got. When the manifest's name ends in anything but `.jsonl`, the final JSON is written
//! at the end too (atomically, entries in job order), copied line by line from the journal,
//! so neither form ever holds the batch's results in memory.
//!
//! [`merge`] joins the manifests of the shards of one batch (`batch --shard K/N`) into
//! one, after checking that they fit together: one N, one options hash, every shard once,
//! every input once and in the shard its path hashes to, every run finished, and, given the
//! input tree, every input covered.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::{Entry, Status};
use crate::error::{Error, Result};
use crate::util::output;

mod merge;
pub use merge::*;

/// What a manifest says of the run that made it.
///
/// ```
/// use splinefig::batch::manifest::{Header, Summary, read, write};
/// let dir = tempfile::tempdir()?;
/// let header = Header { splinefig: "0.1.0".into(), shard: Some([1, 2]), shards: None,
///     options_sha256: "ab".repeat(32), format: "png".into(), files: 0 };
/// write(&dir.path().join("m.json"), &header, &Summary::default(), &[])?;
/// assert_eq!(read(&dir.path().join("m.json"))?.header, Some(header));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Header {
    /// The splinefig version.
    pub splinefig: String,
    /// `[K, N]` for `--shard K/N`, `null` for a whole batch.
    pub shard: Option<[u32; 2]>,
    /// For a merged manifest: how many shards it joins.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shards: Option<u32>,
    /// SHA-256 of the version and every option that shapes a figure ([`super::options_hash`]).
    pub options_sha256: String,
    /// The figures' format: `png`, `svg` or `pdf`.
    pub format: String,
    /// How many files the run was given (this shard's share of the batch).
    pub files: usize,
}

/// The counts of the summary line.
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
/// use splinefig::batch::manifest::Summary;
/// let mut s = Summary::default();
/// entries.iter().for_each(|e| s.add(e));
/// assert_eq!((s.rendered, s.failed), (2, 0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Summary {
    /// Files rendered and written.
    pub rendered: usize,
    /// Files whose figure was up to date.
    pub up_to_date: usize,
    /// Files that failed (interrupted ones included).
    pub failed: usize,
    /// Warnings said of the files.
    pub warnings: usize,
    /// Notes said of the files.
    pub notes: usize,
}

impl Summary {
    /// Counts `entry`.
    pub fn add(&mut self, entry: &Entry) {
        match entry.status {
            Status::Rendered => self.rendered += 1,
            Status::UpToDate => self.up_to_date += 1,
            Status::Failed => self.failed += 1,
        }
        for w in &entry.warnings {
            if w.starts_with("note:") {
                self.notes += 1;
            } else {
                self.warnings += 1;
            }
        }
    }
}

/// A manifest read back: its header, its summary (absent when the run did not finish) and
/// its entries.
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
/// use splinefig::batch::manifest::{Header, Summary, read, write};
/// let header = Header { splinefig: "0.1.0".into(), shard: None, shards: None,
///     options_sha256: "ab".repeat(32), format: "png".into(), files: 2 };
/// let mut summary = Summary::default();
/// entries.iter().for_each(|e| summary.add(e));
/// write(&dir.path().join("m.json"), &header, &summary, &entries)?;
/// let m = read(&dir.path().join("m.json"))?;
/// assert_eq!((m.entries, m.summary), (entries, Some(summary)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Manifest {
    /// What made it; absent in manifests of splinefig before 0.2.
    pub header: Option<Header>,
    /// The counts; absent when the run was killed before it ended.
    pub summary: Option<Summary>,
    /// One per file.
    pub entries: Vec<Entry>,
}

/// The journal written beside a manifest: `NAME.jsonl` for `NAME.json` (or `NAME.X.jsonl`
/// for another extension); a `.jsonl` manifest is its own journal.
///
/// ```
/// use splinefig::batch::manifest::journal_path;
/// use std::path::Path;
/// assert_eq!(journal_path(Path::new("out/manifest.json")), Path::new("out/manifest.jsonl"));
/// assert_eq!(journal_path(Path::new("m.jsonl")), Path::new("m.jsonl"));
/// ```
pub fn journal_path(manifest: &Path) -> PathBuf {
    match manifest.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("jsonl") => manifest.to_path_buf(),
        Some(e) if e.eq_ignore_ascii_case("json") => manifest.with_extension("jsonl"),
        _ => {
            let mut name = manifest.as_os_str().to_os_string();
            name.push(".jsonl");
            PathBuf::from(name)
        }
    }
}

/// Writes a manifest as the batch runs (see the module documentation).
///
/// Writing never stops the batch: the first error is kept and returned by
/// [`ManifestWriter::finish`], and nothing more is written after it.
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
/// use splinefig::batch::manifest::{Header, ManifestWriter, Summary, journal_path, read};
/// let path = dir.path().join("m.json");
/// let header = Header { splinefig: "0.1.0".into(), shard: None, shards: None,
///     options_sha256: "ab".repeat(32), format: "png".into(), files: 2 };
/// let mut w = ManifestWriter::create(&path, header);
/// let mut summary = Summary::default();
/// for (i, e) in entries.iter().enumerate() { w.record(i, e); summary.add(e); }
/// w.finish(summary)?;
/// assert_eq!(read(&path)?.entries.len(), 2);
/// assert_eq!(read(&journal_path(&path))?.entries.len(), 2); // the journal, line by line, as well
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct ManifestWriter {
    path: PathBuf,
    journal: PathBuf,
    header: Header,
    file: Option<BufWriter<File>>,
    offset: u64,
    /// Where each job's line lies in the journal (offset, length); length 0 until written.
    spans: Vec<(u64, u32)>,
    error: Option<String>,
}

impl ManifestWriter {
    /// Starts the manifest `path` (its journal is [`journal_path`]) for `header.files` jobs
    /// and writes the header line.
    pub fn create(path: &Path, header: Header) -> ManifestWriter {
        let journal = journal_path(path);
        let mut w = ManifestWriter {
            path: path.to_path_buf(),
            journal: journal.clone(),
            spans: vec![(0, 0); header.files],
            header,
            file: None,
            offset: 0,
            error: None,
        };
        if let Some(dir) = journal.parent().filter(|d| !d.as_os_str().is_empty()) {
            // The manifest usually goes into the output folder, which the batch creates.
            let _ = std::fs::create_dir_all(dir);
        }
        match File::create(&journal) {
            Ok(f) => {
                w.file = Some(BufWriter::new(f));
                let line = serde_json::to_vec(&w.header).unwrap_or_default();
                w.write_line(&line);
            }
            Err(e) => w.error = Some(format!("{}: {e}", journal.display())),
        }
        w
    }

    fn write_line(&mut self, line: &[u8]) -> Option<u64> {
        let file = self.file.as_mut()?;
        let at = self.offset;
        // One line per write, flushed: a killed run leaves whole lines.
        let result = file
            .write_all(line)
            .and_then(|()| file.write_all(b"\n"))
            .and_then(|()| file.flush());
        match result {
            Ok(()) => {
                self.offset += line.len() as u64 + 1;
                Some(at)
            }
            Err(e) => {
                self.error = Some(format!("{}: {e}", self.journal.display()));
                self.file = None;
                None
            }
        }
    }

    /// Records job `index`'s entry.
    pub fn record(&mut self, index: usize, entry: &Entry) {
        let line = serde_json::to_vec(entry).unwrap_or_default();
        if let Some(at) = self.write_line(&line)
            && let Some(span) = self.spans.get_mut(index)
        {
            *span = (at, line.len() as u32);
        }
    }

    /// Writes the summary line (`summary`: the counts of the entries recorded, which the
    /// caller keeps) and, unless the manifest is the journal, the final JSON.
    ///
    /// # Errors
    /// The first write error of the run, naming the file.
    pub fn finish(mut self, summary: Summary) -> std::result::Result<(), String> {
        #[derive(Serialize)]
        struct Line {
            summary: Summary,
        }
        let line = serde_json::to_vec(&Line { summary }).unwrap_or_default();
        self.write_line(&line);
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        drop(self.file.take());
        if self.journal == self.path {
            return Ok(());
        }
        let mut journal =
            File::open(&self.journal).map_err(|e| format!("{}: {e}", self.journal.display()))?;
        let spans = std::mem::take(&mut self.spans);
        let mut buf = Vec::new();
        let mut copy = |w: &mut dyn Write| -> std::io::Result<()> {
            write_head(w, &self.header, &summary)?;
            let mut first = true;
            for &(at, len) in spans.iter().filter(|s| s.1 > 0) {
                buf.resize(len as usize, 0);
                journal.seek(SeekFrom::Start(at))?;
                journal.read_exact(&mut buf)?;
                w.write_all(if first { b"\n    " } else { b",\n    " })?;
                w.write_all(&buf)?;
                first = false;
            }
            w.write_all(if first { b"]\n}\n" } else { b"\n  ]\n}\n" })
        };
        output::write_atomic_with(&self.path, &mut copy).map_err(|e| e.to_string())
    }
}

/// The final JSON up to the opening bracket of `entries`.
fn write_head(w: &mut dyn Write, header: &Header, summary: &Summary) -> std::io::Result<()> {
    writeln!(w, "{{")?;
    writeln!(w, "  \"splinefig\": {},", json(&header.splinefig))?;
    writeln!(w, "  \"shard\": {},", json(&header.shard))?;
    if let Some(n) = header.shards {
        writeln!(w, "  \"shards\": {n},")?;
    }
    writeln!(w, "  \"options_sha256\": {},", json(&header.options_sha256))?;
    writeln!(w, "  \"format\": {},", json(&header.format))?;
    writeln!(w, "  \"files\": {},", header.files)?;
    writeln!(w, "  \"summary\": {},", json(summary))?;
    write!(w, "  \"entries\": [")
}

/// `value` as compact JSON.
fn json<T: Serialize + ?Sized>(value: &T) -> String {
    serde_json::to_string(value).unwrap_or_else(|_| "null".into())
}

/// Writes a whole manifest held in memory (as [`ManifestWriter`] writes its final JSON).
///
/// # Errors
/// [`Error::Output`] naming the file.
///
/// ```
/// use splinefig::batch::manifest::{Header, Summary, write};
/// let dir = tempfile::tempdir()?;
/// let header = Header { splinefig: "0.1.0".into(), shard: None, shards: None,
///     options_sha256: "ab".repeat(32), format: "svg".into(), files: 0 };
/// write(&dir.path().join("m.json"), &header, &Summary::default(), &[])?;
/// assert!(std::fs::read_to_string(dir.path().join("m.json"))?.contains("\"svg\""));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write(path: &Path, header: &Header, summary: &Summary, entries: &[Entry]) -> Result<()> {
    output::write_atomic_with(path, &mut |w| {
        write_head(w, header, summary)?;
        for (i, e) in entries.iter().enumerate() {
            w.write_all(if i == 0 { b"\n    " } else { b",\n    " })?;
            serde_json::to_writer(&mut *w, e)?;
        }
        w.write_all(if entries.is_empty() {
            b"]\n}\n"
        } else {
            b"\n  ]\n}\n"
        })
    })
}

/// The final JSON form, as read back.
#[derive(Deserialize)]
struct JsonForm {
    splinefig: Option<String>,
    #[serde(default)]
    shard: Option<[u32; 2]>,
    #[serde(default)]
    shards: Option<u32>,
    options_sha256: Option<String>,
    format: Option<String>,
    files: Option<usize>,
    summary: Option<Summary>,
    entries: Vec<Entry>,
}

/// Reads a manifest in either form: the final JSON or the JSON Lines journal.
///
/// # Errors
/// [`Error::Io`] when it cannot be read, [`Error::InvalidOption`] naming the file (and the
/// line of a journal) when it is not a manifest.
///
/// ```
/// use splinefig::batch::manifest::read;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("m.json"), "not json")?;
/// let e = read(&dir.path().join("m.json")).unwrap_err();
/// assert!(e.to_string().contains("m.json"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read(path: &Path) -> Result<Manifest> {
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let bad = |what: String| Error::InvalidOption(format!("{}: {what}", path.display()));
    if let Ok(j) = serde_json::from_slice::<JsonForm>(&bytes) {
        let header = match (j.splinefig, j.options_sha256) {
            (Some(splinefig), Some(options_sha256)) => Some(Header {
                splinefig,
                shard: j.shard,
                shards: j.shards,
                options_sha256,
                format: j.format.unwrap_or_default(),
                files: j.files.unwrap_or(j.entries.len()),
            }),
            _ => None,
        };
        return Ok(Manifest {
            header,
            summary: j.summary,
            entries: j.entries,
        });
    }
    let text = std::str::from_utf8(&bytes).map_err(|_| bad("not UTF-8 text".into()))?;
    let mut m = Manifest {
        header: None,
        summary: None,
        entries: Vec::new(),
    };
    // A journal cut mid-line (the run was killed while writing it) ends without a newline:
    // its last line is dropped and the run counts as unfinished (no summary).
    let cut = !text.ends_with('\n');
    let count = text.lines().count();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let at = |e: serde_json::Error| bad(format!("line {}: {e}", i + 1));
        let value: serde_json::Value = match serde_json::from_str(line) {
            Ok(v) => v,
            Err(_) if cut && i + 1 == count => {
                m.summary = None;
                break;
            }
            Err(e) => return Err(at(e)),
        };
        if value.get("input").is_some() {
            m.entries.push(serde_json::from_value(value).map_err(at)?);
        } else if let Some(s) = value.get("summary") {
            m.summary = Some(serde_json::from_value(s.clone()).map_err(at)?);
        } else if value.get("options_sha256").is_some() {
            m.header = Some(serde_json::from_value(value).map_err(at)?);
        } else {
            return Err(bad(format!(
                "line {}: neither a header, an entry nor a summary",
                i + 1
            )));
        }
    }
    if m.header.is_none() && m.entries.is_empty() {
        return Err(bad(
            "not a splinefig manifest (a JSON object with \"entries\", or JSON Lines)".into(),
        ));
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::shard_of;

    fn entry(relative: &str, status: Status) -> Entry {
        Entry {
            input: format!("data/{relative}"),
            relative: relative.into(),
            output: format!("out/{relative}.png"),
            status,
            error: None,
            sha256: None,
            source_sha256: None,
            ms: 1.0,
            warnings: vec!["note: a".into(), "warning: b".into()],
        }
    }

    fn header(shard: Option<[u32; 2]>, files: usize) -> Header {
        Header {
            splinefig: "0".into(),
            shard,
            shards: None,
            options_sha256: "abc".into(),
            format: "png".into(),
            files,
        }
    }

    #[test]
    fn journal_names() {
        assert_eq!(journal_path(Path::new("o/m.json")), Path::new("o/m.jsonl"));
        assert_eq!(journal_path(Path::new("m.jsonl")), Path::new("m.jsonl"));
        assert_eq!(journal_path(Path::new("m")), Path::new("m.jsonl"));
        assert_eq!(journal_path(Path::new("m.txt")), Path::new("m.txt.jsonl"));
    }

    #[test]
    fn the_final_json_is_in_job_order_and_both_forms_read_back_alike() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.json");
        let mut w = ManifestWriter::create(&path, header(Some([1, 1]), 3));
        let e: Vec<Entry> = ["a", "b", "c"]
            .iter()
            .map(|r| entry(r, Status::Rendered))
            .collect();
        // Finished out of order, as worker threads finish them.
        let mut s = Summary::default();
        for i in [2, 0, 1] {
            w.record(i, &e[i]);
            s.add(&e[i]);
        }
        w.finish(s).unwrap();
        assert_eq!((s.rendered, s.notes, s.warnings), (3, 3, 3));
        let json = read(&path).unwrap();
        assert_eq!(json.entries, e);
        assert_eq!(json.summary, Some(s));
        let lines = read(&dir.path().join("m.jsonl")).unwrap();
        let order: Vec<&str> = lines.entries.iter().map(|e| e.relative.as_str()).collect();
        assert_eq!(order, ["c", "a", "b"]);
        assert_eq!(lines.header, json.header);
        // Valid JSON as a whole, too.
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
        assert_eq!(v["entries"].as_array().unwrap().len(), 3);
    }

    #[test]
    fn a_journal_without_summary_is_an_unfinished_shard() {
        let dir = tempfile::tempdir().unwrap();
        let names = ["a.csv", "b.csv", "c.csv", "d.csv", "e.csv", "f.csv"];
        let mut paths = Vec::new();
        for k in 1..=2u32 {
            let path = dir.path().join(format!("m-{k}.jsonl"));
            let mine: Vec<&str> = names
                .iter()
                .copied()
                .filter(|r| shard_of(r, 2) == k)
                .collect();
            let mut w = ManifestWriter::create(&path, header(Some([k, 2]), mine.len()));
            let mut s = Summary::default();
            for (i, r) in mine.iter().enumerate() {
                let e = entry(r, Status::Rendered);
                w.record(i, &e);
                s.add(&e);
            }
            if k == 1 {
                w.finish(s).unwrap();
            } else {
                drop(w); // killed: no summary line
            }
            paths.push(path);
        }
        let err = merge(&paths, None).unwrap_err().to_string();
        assert!(err.contains("did not finish"), "{err}");
        assert!(err.contains("m-2.jsonl"), "{err}");
    }

    #[test]
    fn merge_checks_n_options_shards_and_inputs() {
        let dir = tempfile::tempdir().unwrap();
        let put = |name: &str, h: Header, entries: &[Entry]| {
            let p = dir.path().join(name);
            let mut s = Summary::default();
            entries.iter().for_each(|e| s.add(e));
            write(&p, &h, &s, entries).unwrap();
            p
        };
        let rels: Vec<String> = (0..40).map(|i| format!("d{}/f{i}.csv", i % 3)).collect();
        let of = |k: u32| -> Vec<Entry> {
            rels.iter()
                .filter(|r| shard_of(r, 2) == k)
                .map(|r| entry(r, Status::Rendered))
                .collect()
        };
        let a = put("a.json", header(Some([1, 2]), 0), &of(1));
        let b = put("b.json", header(Some([2, 2]), 0), &of(2));
        let m = merge(&[b.clone(), a.clone()], Some(&rels)).unwrap();
        assert_eq!(m.entries.len(), 40);
        assert_eq!(m.summary.rendered, 40);
        assert_eq!(m.header.shards, Some(2));
        assert!(m.entries.windows(2).all(|w| w[0].relative < w[1].relative));
        // A missing shard, and the inputs it would have covered.
        let err = merge(std::slice::from_ref(&a), Some(&rels))
            .unwrap_err()
            .to_string();
        assert!(err.contains("missing shard: 2/2"), "{err}");
        assert!(err.contains("not covered: "), "{err}");
        // Different N, different options, the same shard twice, an input twice.
        let c = put("c.json", header(Some([2, 3]), 0), &[]);
        let err = merge(&[a.clone(), c], None).unwrap_err().to_string();
        assert!(err.contains("different N"), "{err}");
        let mut h = header(Some([2, 2]), 0);
        h.options_sha256 = "def".into();
        let d = put("d.json", h, &of(2));
        let err = merge(&[a.clone(), d], None).unwrap_err().to_string();
        assert!(err.contains("different options"), "{err}");
        let err = merge(&[a.clone(), a.clone(), b.clone()], None)
            .unwrap_err()
            .to_string();
        assert!(err.contains("shard 1/2 is given twice"), "{err}");
        let mut wrong = of(2);
        wrong.push(of(1)[0].clone());
        let e = put("e.json", header(Some([2, 2]), 0), &wrong);
        let err = merge(&[a, e], None).unwrap_err().to_string();
        assert!(err.contains("belongs to shard 1/2"), "{err}");
        assert!(err.contains("is in two manifests"), "{err}");
        // A shard with failures merges, and is named.
        let mut failing = of(2);
        failing[0].status = Status::Failed;
        let f = put("f.json", header(Some([2, 2]), 0), &failing);
        let m = merge(&[f, put("g.json", header(Some([1, 2]), 0), &of(1))], None).unwrap();
        assert_eq!(m.failed_shards, ["2/2"]);
        assert_eq!(m.summary.failed, 1);
    }
}
