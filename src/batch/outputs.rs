//! What a batch's outputs may be: read back when up to date (only regular files, inside
//! the output folder, intact for their format), never special files, and the temporary
//! files an earlier run left next to them.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::error::{Error, Result};
use crate::image::png;
use crate::render::OutputFormat;
use crate::util::output;

pub(super) fn modified(p: &Path) -> Option<SystemTime> {
    std::fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// The PNG tEXt keyword that records what a batch output was made from.
pub const SOURCE_KEY: &str = "splinefig-source";

/// The source hash an earlier output recorded (PNG tEXt, SVG comment, PDF document
/// information), if it is intact and has one.
pub(super) fn recorded_source(bytes: &[u8], format: OutputFormat) -> Option<String> {
    match format {
        OutputFormat::Png => {
            let info = png::walk_png(bytes).ok()?;
            info.texts
                .into_iter()
                .find(|(k, _)| k == SOURCE_KEY)
                .map(|(_, v)| v)
        }
        OutputFormat::Svg => {
            // Complete: an XML declaration or `<svg` first, the closing tag last.
            let text = std::str::from_utf8(bytes).ok()?;
            let start = text.trim_start();
            if !(start.starts_with("<?xml") || start.starts_with("<svg"))
                || !text.trim_end().ends_with("</svg>")
            {
                return None;
            }
            let key = format!("<!-- {SOURCE_KEY}: ");
            let at = text.find(&key)? + key.len();
            let hash = &text[at..];
            Some(hash[..hash.find(' ')?].to_string())
        }
        OutputFormat::Pdf => {
            if !pdf_is_complete(bytes) {
                return None;
            }
            let key = format!("/{SOURCE_KEY} (");
            let at = bytes.windows(key.len()).position(|w| w == key.as_bytes())? + key.len();
            let end = bytes[at..].iter().position(|&b| b == b')')?;
            String::from_utf8(bytes[at..at + end].to_vec()).ok()
        }
    }
}

/// A PDF that was written to its end: `%PDF-` first, `%%EOF` last, and the `startxref`
/// before it pointing at the cross-reference table (`xref`) inside the file.
fn pdf_is_complete(bytes: &[u8]) -> bool {
    let body = bytes.trim_ascii_end();
    let Some(body) = body.strip_suffix(b"%%EOF") else {
        return false;
    };
    if !bytes.starts_with(b"%PDF-") {
        return false;
    }
    let key = b"startxref";
    let Some(at) = body.windows(key.len()).rposition(|w| w == key) else {
        return false;
    };
    let offset = std::str::from_utf8(&body[at + key.len()..])
        .ok()
        .and_then(|t| t.trim().parse::<usize>().ok());
    offset.is_some_and(|o| o < at && bytes[o..].starts_with(b"xref"))
}

/// The largest output read back to see whether it is up to date; a larger one is
/// rendered again (no figure of ours comes near it).
const MAX_READ_BACK: u64 = 1 << 30;

/// An error when `output` exists and is not a regular file (nor a link to one): a FIFO,
/// a device, a socket or a folder. Opening a FIFO blocks until someone opens its other end
/// and a device can be endless, so a batch neither reads nor writes such an output; it
/// fails that one file and goes on.
pub(super) fn refuse_special_output(output: &Path) -> Result<()> {
    let Ok(meta) = std::fs::metadata(output) else {
        return Ok(());
    };
    if meta.is_file() {
        return Ok(());
    }
    let kind = special_kind(&meta.file_type());
    Err(Error::Output {
        path: output.to_path_buf(),
        source: std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "is {kind}, not a regular file: a batch writes its figures only as regular files (remove it, or choose another --out-dir)"
            ),
        ),
    })
}

/// What a file that is not a regular file is, in words.
fn special_kind(t: &std::fs::FileType) -> &'static str {
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "a socket";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
    }
    "not a regular file"
}

/// True when `output` may be read back: a regular file (through links only to a file
/// inside `out_dir`, when one is given) of at most [`MAX_READ_BACK`] bytes.
pub(super) fn readable_output(output: &Path, out_dir: Option<&Path>) -> bool {
    let Ok(own) = std::fs::symlink_metadata(output) else {
        return false;
    };
    if own.file_type().is_symlink()
        && let Some(root) = out_dir
        && !output::resolve_symlinks(output).is_ok_and(|t| output::is_inside(&t, root))
    {
        return false;
    }
    std::fs::metadata(output).is_ok_and(|m| m.is_file() && m.len() <= MAX_READ_BACK)
}

/// Removes the temporary files an earlier run left next to `outputs` (a run killed with
/// SIGKILL, or by a power cut, cannot remove its own): files named as
/// [`output::write_atomic`] names them for one of these outputs, `.NAME.XXXXXX.tmp`.
/// Only this run's own outputs count, so shards of one batch writing into the same folder
/// never touch each other's files. Returns the files removed; one that cannot be removed
/// is left and not listed.
///
/// ```
/// use splinefig::batch::remove_stale_temporaries;
/// let dir = tempfile::tempdir()?;
/// let out = dir.path().join("a.png");
/// std::fs::write(dir.path().join(".a.png.sGuO4S.tmp"), b"half a PNG")?;
/// std::fs::write(dir.path().join(".b.png.sGuO4S.tmp"), b"someone else's")?;
/// let removed = remove_stale_temporaries([out.as_path()]);
/// assert_eq!(removed, [dir.path().join(".a.png.sGuO4S.tmp")]);
/// assert!(dir.path().join(".b.png.sGuO4S.tmp").exists());
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn remove_stale_temporaries<'a>(outputs: impl IntoIterator<Item = &'a Path>) -> Vec<PathBuf> {
    use std::collections::HashSet;
    use std::ffi::OsString;
    let mut wanted: HashMap<PathBuf, HashSet<OsString>> = HashMap::new();
    for o in outputs {
        let dir = match o.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        wanted
            .entry(dir)
            .or_default()
            .insert(output::temp_prefix(o));
    }
    let mut removed = Vec::new();
    let mut dirs: Vec<_> = wanted.into_iter().collect();
    dirs.sort_by(|a, b| a.0.cmp(&b.0));
    for (dir, prefixes) in dirs {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut found = Vec::new();
        for e in entries.flatten() {
            let name = e.file_name();
            let Some(prefix) = temporary_prefix(&name) else {
                continue;
            };
            if prefixes.contains(prefix.as_os_str())
                && e.file_type().is_ok_and(|t| t.is_file())
                && std::fs::remove_file(e.path()).is_ok()
            {
                found.push(e.path());
            }
        }
        found.sort();
        removed.extend(found);
    }
    removed
}

/// The `.NAME.` prefix of a temporary file's name `.NAME.XXXXXX.tmp` (six letters or
/// digits, as tempfile makes them), or None for any other name.
fn temporary_prefix(name: &std::ffi::OsStr) -> Option<std::ffi::OsString> {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::{OsStrExt, OsStringExt};
        let b = name.as_bytes();
        let stem = b.strip_suffix(b".tmp")?;
        if stem.len() < 9 || !b.starts_with(b".") {
            return None;
        }
        let (prefix, random) = stem.split_at(stem.len() - 6);
        (random.iter().all(u8::is_ascii_alphanumeric) && prefix.ends_with(b"."))
            .then(|| std::ffi::OsString::from_vec(prefix.to_vec()))
    }
    #[cfg(not(unix))]
    {
        let s = name.to_str()?;
        let stem = s.strip_suffix(".tmp")?;
        if stem.len() < 9 || !s.starts_with('.') || !stem.is_char_boundary(stem.len() - 6) {
            return None;
        }
        let (prefix, random) = stem.split_at(stem.len() - 6);
        (random.bytes().all(|c| c.is_ascii_alphanumeric()) && prefix.ends_with('.'))
            .then(|| prefix.into())
    }
}
