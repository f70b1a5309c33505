//! PDF files for comparing them: their run-to-run entries normalised away (parsed, not
//! searched for), and their first page drawn by poppler's `pdftoppm` under hard limits.
//!
//! `pdftoppm` runs with the page's size checked first (at most [`MAX_SIDE`] pixels a side and
//! [`MAX_PIXELS`] in all at 96 dpi, and cropped to that size in any case), an address-space
//! limit of [`HELPER_MEMORY_KB`], and a time limit of [`HELPER_SECONDS`] (or
//! `SPLINEFIG_PDF_TIMEOUT` seconds); past either it is killed and the error names the input
//! PDF. Its temporary folder is removed on every path, and [`stop_helpers`] (which the
//! command calls on SIGINT and SIGTERM) kills it and removes that folder. Poppler rather
//! than an in-process rasteriser: it is the reference the vector goldens were made against,
//! and a PDF renderer is a large attack surface better kept in a process of its own.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use super::vector::bad;
use crate::error::{Error, Result};
use crate::image::Image;
use crate::util::limits::{MAX_PIXELS, MAX_SIDE};

/// Seconds `pdftoppm` may take to draw one page before it is killed.
pub const HELPER_SECONDS: u64 = 60;
/// Address space `pdftoppm` may take, KiB (4 GiB).
pub const HELPER_MEMORY_KB: u64 = 4 << 20;

/// A running helper and the temporary folder it works in.
struct Helper {
    id: u64,
    child: std::process::Child,
    dir: PathBuf,
}

/// The helpers running now (one per PDF being drawn).
static HELPERS: Mutex<Vec<Helper>> = Mutex::new(Vec::new());
static NEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Kills every `pdftoppm` this process started that is still running and removes its
/// temporary folder: for a signal handler before the process exits.
pub fn stop_helpers() {
    let mut helpers = HELPERS.lock().unwrap_or_else(|e| e.into_inner());
    for h in helpers.iter_mut() {
        let _ = h.child.kill();
        let _ = h.child.wait();
        let _ = std::fs::remove_dir_all(&h.dir);
    }
    helpers.clear();
}

/// Whitespace and comments skipped from `i`.
fn skip_ws(b: &[u8], mut i: usize) -> usize {
    while i < b.len() {
        match b[i] {
            b' ' | b'\t' | b'\r' | b'\n' | b'\x0c' | b'\0' => i += 1,
            b'%' => {
                while i < b.len() && b[i] != b'\n' && b[i] != b'\r' {
                    i += 1;
                }
            }
            _ => break,
        }
    }
    i
}

fn is_delimiter(c: u8) -> bool {
    matches!(
        c,
        b' ' | b'\t'
            | b'\r'
            | b'\n'
            | b'\x0c'
            | b'\0'
            | b'('
            | b')'
            | b'<'
            | b'>'
            | b'['
            | b']'
            | b'{'
            | b'}'
            | b'/'
            | b'%'
    )
}

/// The end of the object that starts at `i` (a string, hex string, dictionary, array, name,
/// number or keyword), or `None` when the file ends first. Nesting is bounded by `depth`.
fn object_end(b: &[u8], i: usize, depth: u32) -> Option<usize> {
    if depth > 64 {
        return None;
    }
    match *b.get(i)? {
        b'(' => {
            let (mut j, mut level) = (i + 1, 1u32);
            while j < b.len() {
                match b[j] {
                    b'\\' => j += 1,
                    b'(' => level += 1,
                    b')' => {
                        level -= 1;
                        if level == 0 {
                            return Some(j + 1);
                        }
                    }
                    _ => {}
                }
                j += 1;
            }
            None
        }
        b'<' if b.get(i + 1) == Some(&b'<') => dict_entries(b, i, depth).map(|(end, _)| end),
        b'<' => Some(i + 1 + b[i + 1..].iter().position(|&c| c == b'>')? + 1),
        b'[' => {
            let mut j = skip_ws(b, i + 1);
            while *b.get(j)? != b']' {
                j = skip_ws(b, object_end(b, j, depth + 1)?);
            }
            Some(j + 1)
        }
        b'/' => {
            let mut j = i + 1;
            while j < b.len() && !is_delimiter(b[j]) {
                j += 1;
            }
            Some(j)
        }
        c if is_delimiter(c) => None,
        _ => {
            let mut j = i;
            while j < b.len() && !is_delimiter(b[j]) {
                j += 1;
            }
            Some(j)
        }
    }
}

/// A dictionary's entries: `(key, value start, value end)`, the key without its slash, and
/// the end of the dictionary. A value `N G R` (a reference) is one value.
type Entries<'a> = Vec<(&'a [u8], usize, usize)>;

fn dict_entries(b: &[u8], i: usize, depth: u32) -> Option<(usize, Entries<'_>)> {
    let mut out = Vec::new();
    let mut j = skip_ws(b, i + 2);
    loop {
        if b.get(j..j + 2)? == b">>" {
            return Some((j + 2, out));
        }
        if b[j] != b'/' {
            return None;
        }
        let key_end = object_end(b, j, depth + 1)?;
        let key = &b[j + 1..key_end];
        let start = skip_ws(b, key_end);
        let mut end = object_end(b, start, depth + 1)?;
        // `N G R`: two integers and R make one value.
        if b[start].is_ascii_digit() {
            let g = skip_ws(b, end);
            if let Some(g_end) = object_end(b, g, depth + 1)
                && b.get(g).is_some_and(u8::is_ascii_digit)
            {
                let r = skip_ws(b, g_end);
                if b.get(r) == Some(&b'R') && b.get(r + 1).is_none_or(|&c| is_delimiter(c)) {
                    end = r + 1;
                }
            }
        }
        out.push((key, start, end));
        j = skip_ws(b, end);
    }
}

/// The trailer dictionaries of `b` (after each `trailer` keyword, and the dictionaries of
/// cross-reference streams), as `(start, entries)`.
fn trailers(b: &[u8]) -> Vec<Entries<'_>> {
    let mut out = Vec::new();
    for at in memchr::memmem::find_iter(b, b"trailer") {
        let d = skip_ws(b, at + b"trailer".len());
        if b.get(d..d + 2) == Some(b"<<")
            && let Some((_, e)) = dict_entries(b, d, 0)
        {
            out.push(e);
        }
    }
    for (_, d) in objects(b) {
        if let Some((_, e)) = dict_entries(b, d, 0)
            && e.iter()
                .any(|(k, s, end)| *k == b"Type" && &b[*s..*end] == b"/XRef")
        {
            out.push(e);
        }
    }
    out
}

/// `(object number, start of its dictionary)` of every `N G obj <<` in `b`.
fn objects(b: &[u8]) -> Vec<(u64, usize)> {
    let mut out = Vec::new();
    for at in memchr::memmem::find_iter(b, b"obj") {
        if b.get(at + 3).is_some_and(|&c| !is_delimiter(c)) {
            continue;
        }
        // Back over "N G " before the keyword.
        let mut k = at;
        let mut numbers = Vec::with_capacity(2);
        for _ in 0..2 {
            while k > 0 && b[k - 1].is_ascii_whitespace() {
                k -= 1;
            }
            let end = k;
            while k > 0 && b[k - 1].is_ascii_digit() {
                k -= 1;
            }
            if k == end {
                break;
            }
            numbers.push(&b[k..end]);
        }
        if numbers.len() != 2 {
            continue;
        }
        let d = skip_ws(b, at + 3);
        if b.get(d..d + 2) == Some(b"<<")
            && let Some(n) = std::str::from_utf8(numbers[1])
                .ok()
                .and_then(|n| n.parse().ok())
        {
            out.push((n, d));
        }
    }
    out
}

/// `bytes` of a PDF without what changes from run to run in other writers: the value of
/// `/ID` in the trailer (and in cross-reference streams), and the values of `/CreationDate`
/// and `/ModDate` in the document information dictionary the trailer names. Only those
/// entries, parsed: the same words anywhere else (a page's text, a content stream) are
/// compared as they are.
///
/// ```
/// use splinefig::diff::vector::normalize_pdf;
/// let a = normalize_pdf(b"%PDF-1.7\n1 0 obj << /CreationDate (D:20260101) >> endobj\ntrailer << /Info 1 0 R /ID [<01><02>] >>");
/// let b = normalize_pdf(b"%PDF-1.7\n1 0 obj << /CreationDate (D:20261218) >> endobj\ntrailer << /Info 1 0 R /ID [<03><04>] >>");
/// assert_eq!(a, b);
/// // Text on a page is content, whatever it says.
/// assert_ne!(normalize_pdf(b"BT (/ID \\(HELLO) Tj ET"), normalize_pdf(b"BT (/ID \\(WORLD) Tj ET"));
/// ```
pub fn normalize_pdf(bytes: &[u8]) -> Vec<u8> {
    let b = bytes;
    let mut cut: Vec<(usize, usize)> = Vec::new();
    let mut info: Vec<u64> = Vec::new();
    for entries in trailers(b) {
        for (key, s, e) in entries {
            match key {
                b"ID" => cut.push((s, e)),
                b"Info" => {
                    let n: Option<u64> = b[s..e]
                        .split(|c| c.is_ascii_whitespace())
                        .next()
                        .and_then(|t| std::str::from_utf8(t).ok())
                        .and_then(|t| t.parse().ok());
                    info.extend(n);
                }
                _ => {}
            }
        }
    }
    if !info.is_empty() {
        for (n, d) in objects(b) {
            if info.contains(&n)
                && let Some((_, entries)) = dict_entries(b, d, 0)
            {
                cut.extend(
                    entries
                        .iter()
                        .filter(|(k, _, _)| *k == b"CreationDate" || *k == b"ModDate")
                        .map(|&(_, s, e)| (s, e)),
                );
            }
        }
    }
    cut.sort_unstable();
    let mut out = Vec::with_capacity(b.len());
    let mut at = 0;
    for (s, e) in cut {
        if s >= at {
            out.extend_from_slice(&b[at..s]);
            at = e;
        }
    }
    out.extend_from_slice(&b[at..]);
    out
}

/// The size in points of the first page's `/MediaBox` (the first one in the file), if one
/// is written plainly (not inside a compressed object stream).
pub fn page_size(bytes: &[u8]) -> Option<(f64, f64)> {
    let at = memchr::memmem::find(bytes, b"/MediaBox")? + b"/MediaBox".len();
    let start = skip_ws(bytes, at);
    if bytes.get(start) != Some(&b'[') {
        return None;
    }
    let end = object_end(bytes, start, 0)?;
    let text = std::str::from_utf8(&bytes[start + 1..end - 1]).ok()?;
    let n: Vec<f64> = text
        .split_whitespace()
        .filter_map(|t| t.parse().ok())
        .collect();
    match n[..] {
        [x0, y0, x1, y1] if [x0, y0, x1, y1].iter().all(|v| v.is_finite()) => {
            Some(((x1 - x0).abs(), (y1 - y0).abs()))
        }
        _ => None,
    }
}

/// The pixel size of a page of `points` at 96 dpi, refused beyond the image limits.
fn page_pixels((w, h): (f64, f64), path: &Path) -> Result<(u32, u32)> {
    let px = |v: f64| (v * 96.0 / 72.0).round();
    let (pw, ph) = (px(w), px(h));
    if pw < 1.0
        || ph < 1.0
        || pw > f64::from(MAX_SIDE)
        || ph > f64::from(MAX_SIDE)
        || pw * ph > MAX_PIXELS as f64
    {
        return Err(Error::LimitExceeded(format!(
            "{}: a page of {w} x {h} pt is {pw} x {ph} pixels at 96 dpi, beyond the limits ({MAX_SIDE} a side, {MAX_PIXELS} in all)",
            path.display()
        )));
    }
    Ok((pw as u32, ph as u32))
}

fn time_limit() -> Duration {
    let secs = std::env::var("SPLINEFIG_PDF_TIMEOUT")
        .ok()
        .and_then(|v| v.trim().parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0)
        .unwrap_or(HELPER_SECONDS as f64);
    Duration::from_secs_f64(secs)
}

/// The first page of the PDF `bytes` drawn at 96 dpi by `pdftoppm` (poppler-utils), under
/// the limits of the module docs.
///
/// # Errors
/// When `pdftoppm` is not installed (the message says so) or cannot read the file; a page
/// beyond the image limits, or a drawing past the time or memory limit, is
/// [`Error::LimitExceeded`] naming `path`.
///
/// ```
/// use splinefig::diff::vector::rasterize_pdf;
/// let pdf = splinefig::Figure::new().size("96x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_pdf()?;
/// // Needs pdftoppm (poppler-utils); without it the error says so.
/// match rasterize_pdf(&pdf, std::path::Path::new("fig.pdf")) {
///     Ok(image) => assert_eq!((image.width, image.height), (96, 48)),
///     Err(e) => assert!(e.to_string().contains("pdftoppm")),
/// }
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize_pdf(bytes: &[u8], path: &Path) -> Result<Image> {
    // Checked before anything runs: a 14 000 pt page is refused at once.
    let crop = match page_size(bytes) {
        Some(size) => page_pixels(size, path)?,
        None => (MAX_SIDE / 2, MAX_SIDE / 2),
    };
    let dir = tempfile::tempdir().map_err(|source| Error::Io {
        path: std::env::temp_dir(),
        source,
    })?;
    let input = dir.path().join("in.pdf");
    std::fs::write(&input, bytes).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let out = dir.path().join("page");
    let mut cmd = if Path::new("/bin/sh").exists() {
        let mut c = std::process::Command::new("/bin/sh");
        c.arg("-c")
            .arg(format!(
                "ulimit -v {HELPER_MEMORY_KB} 2>/dev/null; exec pdftoppm \"$@\""
            ))
            .arg("pdftoppm");
        c
    } else {
        std::process::Command::new("pdftoppm")
    };
    cmd.args([
        "-png",
        "-r",
        "96",
        "-f",
        "1",
        "-l",
        "1",
        "-singlefile",
        "-x",
        "0",
        "-y",
        "0",
    ])
    .args(["-W", &crop.0.to_string(), "-H", &crop.1.to_string()])
    .arg(&input)
    .arg(&out)
    .stdin(std::process::Stdio::null())
    .stdout(std::process::Stdio::null())
    .stderr(std::process::Stdio::null());
    let child = cmd.spawn().map_err(|e| {
        bad(
            path,
            format!("the PDFs differ and comparing their pages needs pdftoppm (poppler-utils), which did not run: {e}"),
        )
    })?;
    let id = NEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    HELPERS
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(Helper {
            id,
            child,
            dir: dir.path().to_path_buf(),
        });
    let status = wait_helper(id, time_limit());
    let png = dir.path().join("page.png");
    let status = match status {
        Some(Some(s)) => s,
        Some(None) => {
            return Err(Error::LimitExceeded(format!(
                "{}: pdftoppm took more than {:.0} s to draw its first page and was stopped",
                path.display(),
                time_limit().as_secs_f64()
            )));
        }
        None => return Err(bad(path, "pdftoppm was stopped".into())),
    };
    if !status.success() || !png.exists() {
        return Err(bad(
            path,
            if status.code() == Some(127) {
                "the PDFs differ and comparing their pages needs pdftoppm (poppler-utils), which is not installed".into()
            } else {
                "pdftoppm could not draw this PDF (or ran out of its memory limit)".into()
            },
        ));
    }
    let data = std::fs::read(&png).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    super::decode_image(&data, path)
}

/// Waits for helper `id` at most `limit`: `Some(Some(status))` when it ended,
/// `Some(None)` when it was killed at the limit, `None` when it is gone (stopped by
/// [`stop_helpers`]). The helper is taken off the list either way.
fn wait_helper(id: u64, limit: Duration) -> Option<Option<std::process::ExitStatus>> {
    let start = Instant::now();
    let mut pause = Duration::from_millis(1);
    loop {
        {
            let mut helpers = HELPERS.lock().unwrap_or_else(|e| e.into_inner());
            let at = helpers.iter().position(|h| h.id == id)?;
            let h = &mut helpers[at];
            match h.child.try_wait() {
                Ok(Some(status)) => {
                    helpers.swap_remove(at);
                    return Some(Some(status));
                }
                Ok(None) if start.elapsed() < limit => {}
                _ => {
                    let _ = h.child.kill();
                    let _ = h.child.wait();
                    helpers.swap_remove(at);
                    return Some(None);
                }
            }
        }
        std::thread::sleep(pause);
        pause = (pause * 2).min(Duration::from_millis(20));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_trailer_and_info_entries_are_normalised() {
        let doc = |date: &str, id: &str, text: &str| {
            format!(
                "%PDF-1.7\n1 0 obj\n<< /Producer (x) /CreationDate ({date}) /ModDate <{date}> >>\nendobj\n\
                 2 0 obj << /Length 9 >> stream\nBT ({text}) Tj ET\nendstream endobj\n\
                 trailer\n<< /Size 3 /Info 1 0 R /ID [<{id}> <{id}>] >>\n%%EOF\n"
            )
            .into_bytes()
        };
        let a = normalize_pdf(&doc("D:2024", "ab", "/ID (HELLO)"));
        let b = normalize_pdf(&doc("D:2099", "cd", "/ID (HELLO)"));
        assert_eq!(a, b);
        // The same key words in a content stream are content.
        let c = normalize_pdf(&doc("D:2024", "ab", "/ID (WORLD)"));
        assert_ne!(a, c);
        // A date outside the information dictionary is content too.
        let d =
            |v: &str| format!("3 0 obj << /CreationDate ({v}) >> endobj trailer << /Info 1 0 R >>");
        assert_ne!(
            normalize_pdf(d("1").as_bytes()),
            normalize_pdf(d("2").as_bytes())
        );
        // Strings with nested and escaped parentheses end where they end.
        let e = |v: &str| {
            format!(
                "1 0 obj << /ModDate (a(b)\\)c{v}) /Title (T) >> endobj trailer << /Info 1 0 R >>"
            )
        };
        assert_eq!(
            normalize_pdf(e("1").as_bytes()),
            normalize_pdf(e("2").as_bytes())
        );
        assert!(
            String::from_utf8(normalize_pdf(e("1").as_bytes()))
                .unwrap()
                .contains("/Title (T)")
        );
    }

    #[test]
    fn cross_reference_streams_count_as_trailers() {
        let doc = |id: &str| {
            format!(
                "5 0 obj << /Type /XRef /Size 6 /ID [<{id}><{id}>] /Length 0 >> stream\nendstream endobj"
            )
        };
        assert_eq!(
            normalize_pdf(doc("01").as_bytes()),
            normalize_pdf(doc("02").as_bytes())
        );
    }

    #[test]
    fn page_sizes_are_read_and_huge_pages_refused() {
        assert_eq!(
            page_size(b"<< /MediaBox [0 0 612 792] >>"),
            Some((612.0, 792.0))
        );
        assert_eq!(
            page_size(b"<< /MediaBox[ 10 10 20.5 30 ]>>"),
            Some((10.5, 20.0))
        );
        assert_eq!(page_size(b"<< /Type /Page >>"), None);
        let e = page_pixels((14_000.0, 14_000.0), Path::new("in.pdf"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("in.pdf") && e.contains("beyond"), "{e}");
        assert_eq!(
            page_pixels((72.0, 36.0), Path::new("a.pdf")).unwrap(),
            (96, 48)
        );
    }

    #[test]
    fn hostile_bytes_never_panic() {
        for b in [
            &b"trailer <<"[..],
            b"trailer << /ID [",
            b"1 0 obj << /A (",
            b"obj",
            b"0 obj <<",
            b"trailer << /Info 9 0 R >>",
        ] {
            let _ = normalize_pdf(b);
            let _ = page_size(b);
        }
    }
}
