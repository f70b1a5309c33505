//! The suite as one self-contained HTML page: the counts at the top, filters by state,
//! and for each changed image expected | diff | actual side by side with a swipe and an
//! onion-skin view of expected against actual, the counts and the box. No external
//! scripts, styles, fonts or CDNs: the page works from `file://`.
//!
//! Images are linked by paths relative to the page (so the page, the folders and the diff
//! images can move together), or inlined as `data:` URIs with `embed` (one file to mail or
//! upload as a CI artifact).

use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};

use base64::Engine as _;

use super::{ItemStatus, SuiteItem, SuiteReport, escape_xml};
use crate::error::{Error, Result};

/// Text shown on the page: control and invisible characters escaped as the terminal shows
/// them (`\u{1b}`, never dropped, so two names differing by one stay apart), then XML.
fn esc(s: &str) -> String {
    escape_xml(&crate::util::escape::escape_controls(s))
}

/// How the page refers to images.
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::html::{ImageLinks, report_page};
/// let page = report_page(&report, &e.path().join("report.html"), ImageLinks::Embedded, "suite")?;
/// assert!(page.contains("data:image/png;base64,"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageLinks {
    /// Paths relative to the page.
    Relative,
    /// `data:` URIs: the page holds the images.
    Embedded,
}

fn absolute(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// The URL of `target` relative to the folder `from`: `../` for each folder up, each
/// component percent-encoded (all but letters, digits and `-._~`).
///
/// ```
/// use splinefig::suite::html::relative_url;
/// use std::path::Path;
/// assert_eq!(relative_url(Path::new("/r/a/b c.png"), Path::new("/r/report")), "../a/b%20c.png");
/// ```
pub fn relative_url(target: &Path, from: &Path) -> String {
    let normal = |p: &Path| -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for c in absolute(p).components() {
            match c {
                Component::ParentDir => {
                    out.pop();
                }
                Component::Normal(s) => out.push(s.to_string_lossy().into_owned()),
                Component::CurDir => {}
                Component::RootDir | Component::Prefix(_) => out.clear(),
            }
        }
        out
    };
    let (t, f) = (normal(target), normal(from));
    let common = t.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let mut parts: Vec<String> = vec!["..".to_string(); f.len() - common];
    parts.extend(t[common..].iter().map(|s| percent(s)));
    parts.join("/")
}

fn percent(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~".contains(&b) {
            out.push(b as char);
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}

/// The file's own extension, lowercase: for a pending golden (`fig.svg.new`) the one
/// before `.new`.
fn own_extension(path: &Path) -> Option<String> {
    let name = path.file_name()?.to_str()?;
    let name = name.strip_suffix(".new").unwrap_or(name);
    Some(Path::new(name).extension()?.to_str()?.to_ascii_lowercase())
}

fn mime(path: &Path) -> &'static str {
    match own_extension(path).as_deref() {
        Some("jpg" | "jpeg") => "image/jpeg",
        Some("webp") => "image/webp",
        Some("bmp") => "image/bmp",
        Some("gif") => "image/gif",
        Some("tif" | "tiff") => "image/tiff",
        Some("svg") => "image/svg+xml",
        _ => "image/png",
    }
}

fn src(path: &Path, page_dir: &Path, links: ImageLinks) -> Result<String> {
    use crate::diff::vector::{VectorKind, rasterize};
    // A browser shows no PDF in an <img>: its first page goes in as a PNG.
    if own_extension(path).as_deref() == Some("pdf") {
        let bytes = std::fs::read(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let image = rasterize(VectorKind::Pdf, &bytes, path)?;
        let png =
            crate::image::png::encode_png(&image, 96.0, crate::image::png::Compression::Fast)?;
        return Ok(format!(
            "data:image/png;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(png)
        ));
    }
    Ok(match links {
        ImageLinks::Relative => relative_url(path, page_dir),
        ImageLinks::Embedded => {
            let bytes = std::fs::read(path).map_err(|source| Error::Io {
                path: path.to_path_buf(),
                source,
            })?;
            format!(
                "data:{};base64,{}",
                mime(path),
                base64::engine::general_purpose::STANDARD.encode(bytes)
            )
        }
    })
}

const STYLE: &str = r#"
:root { --ink: #222; --muted: #666; --line: #ddd; --changed: #c0392b; --new: #1f77b4;
  --deleted: #8e44ad; --failed: #e67e22; --passed: #2e7d32; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--ink);
  margin: 0; background: #fafafa; }
header { position: sticky; top: 0; background: #fff; border-bottom: 1px solid var(--line);
  padding: 12px 20px; z-index: 2; }
h1 { font-size: 18px; margin: 0 0 4px; }
.dirs { color: var(--muted); margin: 0 0 8px; font-size: 12px; word-break: break-all; }
.counts span { margin-right: 14px; font-weight: 600; }
nav button { font: inherit; border: 1px solid var(--line); background: #fff; border-radius: 14px;
  padding: 3px 12px; margin: 4px 6px 0 0; cursor: pointer; }
nav button.on { background: var(--ink); color: #fff; border-color: var(--ink); }
main { padding: 12px 20px 40px; }
.item { background: #fff; border: 1px solid var(--line); border-radius: 6px; margin: 12px 0;
  padding: 10px 14px; }
.item h2 { font-size: 15px; margin: 0 0 4px; word-break: break-all; }
.badge { display: inline-block; font-size: 11px; text-transform: uppercase; color: #fff;
  border-radius: 3px; padding: 1px 6px; margin-right: 6px; vertical-align: 2px; }
.changed .badge { background: var(--changed); } .new .badge { background: var(--new); }
.deleted .badge { background: var(--deleted); } .failed .badge { background: var(--failed); }
.passed .badge { background: var(--passed); }
.stats { color: var(--muted); margin: 0 0 8px; }
.panels { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 10px; }
.panels.one { grid-template-columns: minmax(0, 1fr); max-width: 480px; }
figure { margin: 0; }
figcaption { font-size: 12px; color: var(--muted); }
img { max-width: 100%; height: auto; display: block; border: 1px solid var(--line);
  background: repeating-conic-gradient(#eee 0% 25%, #fff 0% 50%) 0 0 / 16px 16px; }
.compare { margin-top: 10px; }
.compare label { margin-right: 12px; font-size: 13px; }
.hint { color: var(--muted); font-size: 12px; margin-left: 10px; }
.stage { position: relative; display: inline-block; max-width: 100%; margin-top: 6px; }
.stage .top { position: absolute; left: 0; top: 0; }
.stage img { max-width: min(100%, 900px); }
.passed-list { columns: 3 260px; font-size: 13px; padding-left: 18px; }
.hidden { display: none !important; }
"#;

const SCRIPT: &str = r#"
(function () {
  var buttons = document.querySelectorAll('nav button');
  buttons.forEach(function (b) {
    b.addEventListener('click', function () {
      buttons.forEach(function (x) { x.classList.toggle('on', x === b); });
      var f = b.getAttribute('data-filter');
      document.querySelectorAll('[data-status]').forEach(function (el) {
        el.classList.toggle('hidden', f !== 'all' && el.getAttribute('data-status') !== f);
      });
    });
  });
  document.querySelectorAll('.compare').forEach(function (c) {
    var top = c.querySelector('.top'), range = c.querySelector('input[type=range]');
    function apply() {
      var v = range.value, mode = c.querySelector('input[type=radio]:checked').value;
      if (mode === 'swipe') { top.style.opacity = 1; top.style.clipPath = 'inset(0 0 0 ' + v + '%)'; }
      else { top.style.clipPath = 'none'; top.style.opacity = v / 100; }
    }
    c.querySelectorAll('input').forEach(function (i) { i.addEventListener('input', apply); });
    apply();
  });
})();
"#;

/// The page for `report`, to be written at `page` (relative links are made from its
/// folder).
///
/// ```
/// # use splinefig::{Image, suite::{SuiteOptions, compare_dirs}};
/// # let (e, a) = (tempfile::tempdir()?, tempfile::tempdir()?);
/// # let black = Image::from_rgba8(2, 2, [0, 0, 0, 255].repeat(4)).unwrap();
/// # let white = Image::from_rgba8(2, 2, vec![255; 16]).unwrap();
/// # black.save(e.path().join("same.png"))?; black.save(a.path().join("same.png"))?;
/// # black.save(e.path().join("moved.png"))?; white.save(a.path().join("moved.png"))?;
/// # black.save(a.path().join("added.png"))?;
/// # let report = compare_dirs(e.path(), a.path(), &SuiteOptions::default())?;
/// use splinefig::suite::html::{ImageLinks, report_page};
/// let page = report_page(&report, &e.path().join("report.html"), ImageLinks::Relative, "nightly")?;
/// assert!(page.starts_with("<!DOCTYPE html>") && page.contains("nightly") && page.contains("moved.png"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn report_page(
    report: &SuiteReport,
    page: &Path,
    links: ImageLinks,
    title: &str,
) -> Result<String> {
    report_page_accepting(report, page, links, title, None)
}

/// [`report_page`] with the command that accepts the changes given: the folders compared
/// may be copies (the pytest plugin's report compares copies of the goldens, and its
/// changes are accepted into the tests' own golden folder).
pub fn report_page_accepting(
    report: &SuiteReport,
    page: &Path,
    links: ImageLinks,
    title: &str,
    accept: Option<&str>,
) -> Result<String> {
    let page_dir = page
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{} · {}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<header>\n",
        esc(title),
        esc(&report.summary())
    );
    let _ = writeln!(h, "<h1>{}</h1>", esc(title));
    if report
        .items
        .iter()
        .any(|i| i.status != super::ItemStatus::Passed)
    {
        // The command that accepts what is shown (pending goldens sit beside their goldens).
        let accept = if let Some(given) = accept {
            given.to_string()
        } else if report.expected_dir == report.actual_dir {
            format!(
                "splinefig golden accept --all   (or name them: splinefig golden accept NAME; --dir {})",
                super::shell_quote(&report.expected_dir.display().to_string())
            )
        } else {
            report.accept_command()
        };
        let _ = writeln!(
            h,
            "<p class=\"dirs accept\">To accept these changes: <code>{}</code></p>",
            esc(&accept)
        );
    }
    let _ = writeln!(
        h,
        "<p class=\"dirs\">expected: {} · actual: {}{}</p>",
        esc(&report.expected_dir.display().to_string()),
        esc(&report.actual_dir.display().to_string()),
        report
            .diff_dir
            .as_ref()
            .map(|d| format!(" · diffs: {}", esc(&d.display().to_string())))
            .unwrap_or_default()
    );
    let _ = write!(h, "<p class=\"counts\" id=\"summary\">");
    for s in ItemStatus::ALL {
        let _ = write!(
            h,
            "<span class=\"count-{0}\" data-count=\"{1}\">{1} {0}</span>",
            s.name(),
            report.count(s)
        );
    }
    let _ = writeln!(h, "</p>");
    let _ = write!(
        h,
        "<nav id=\"filters\"><button class=\"on\" data-filter=\"all\">all ({})</button>",
        report.items.len()
    );
    for s in ItemStatus::ALL {
        let _ = write!(
            h,
            "<button data-filter=\"{0}\">{0} ({1})</button>",
            s.name(),
            report.count(s)
        );
    }
    let _ = writeln!(h, "</nav>\n</header>\n<main>");
    // Changed first, then failed, new, deleted; passed as a list at the end.
    let order = [
        ItemStatus::Changed,
        ItemStatus::Failed,
        ItemStatus::New,
        ItemStatus::Deleted,
    ];
    let mut n = 0usize;
    for status in order {
        for item in report.items.iter().filter(|i| i.status == status) {
            section(&mut h, item, n, page_dir, links)?;
            n += 1;
        }
    }
    let passed: Vec<&SuiteItem> = report
        .items
        .iter()
        .filter(|i| i.status == ItemStatus::Passed)
        .collect();
    if !passed.is_empty() {
        let _ = writeln!(
            h,
            "<section class=\"item passed\" data-status=\"passed\"><h2><span class=\"badge\">passed</span>{} images</h2><ul class=\"passed-list\">",
            passed.len()
        );
        for p in passed {
            let _ = writeln!(
                h,
                "<li class=\"passed-item\" title=\"{}\">{}</li>",
                esc(&p.reason),
                esc(&p.path)
            );
        }
        let _ = writeln!(h, "</ul></section>");
    }
    let _ = writeln!(h, "</main>\n<script>{SCRIPT}</script>\n</body>\n</html>");
    Ok(h)
}

fn size_text(s: Option<[u32; 2]>) -> String {
    s.map_or_else(|| "?".into(), |[w, h]| format!("{w}×{h}"))
}

fn figure(h: &mut String, caption: &str, url: &str, alt: &str) {
    let _ = writeln!(
        h,
        "<figure><figcaption>{caption}</figcaption><a href=\"{u}\"><img src=\"{u}\" alt=\"{a}\" loading=\"lazy\"></a></figure>",
        u = escape_xml(url),
        a = esc(alt)
    );
}

fn section(
    h: &mut String,
    item: &SuiteItem,
    n: usize,
    page_dir: &Path,
    links: ImageLinks,
) -> Result<()> {
    let status = item.status.name();
    let _ = writeln!(
        h,
        "<section class=\"item {status}\" data-status=\"{status}\" id=\"item-{n}\" data-path=\"{p}\">\n<h2><span class=\"badge\">{status}</span>{p}</h2>",
        p = esc(&item.path)
    );
    let stats = match item.status {
        ItemStatus::Changed if item.reason == "size-mismatch" => format!(
            "size mismatch: expected {}, actual {}",
            size_text(item.expected_size),
            size_text(item.actual_size)
        ),
        ItemStatus::Changed => {
            let mut s = format!(
                "{} of {} pixels differ ({:.4} %), {}",
                item.diff_pixels,
                item.total_pixels,
                100.0 * item.diff_ratio,
                size_text(item.actual_size)
            );
            if let Some(b) = item.bbox {
                let _ = write!(s, "; box {},{} – {},{}", b[0], b[1], b[2], b[3]);
            }
            // The metric, when it is not the suite's default (pending exact goldens).
            if let Some(m) = item.reason.strip_prefix("pixels-differ (") {
                let _ = write!(s, " ({}", m);
            }
            s
        }
        ItemStatus::New => format!("only in the actual folder, {}", size_text(item.actual_size)),
        ItemStatus::Deleted => format!(
            "only in the expected folder, {}",
            size_text(item.expected_size)
        ),
        ItemStatus::Failed => format!("unreadable: {}", item.reason),
        ItemStatus::Passed => item.reason.clone(),
    };
    let _ = writeln!(h, "<p class=\"stats\">{}</p>", esc(&stats));
    let e = item
        .expected_file
        .as_deref()
        .map(|p| src(p, page_dir, links))
        .transpose()?;
    let a = item
        .actual_file
        .as_deref()
        .map(|p| src(p, page_dir, links))
        .transpose()?;
    let d = item
        .diff_image
        .as_deref()
        .filter(|p| p.exists())
        .map(|p| src(p, page_dir, links))
        .transpose()?;
    match item.status {
        ItemStatus::Changed => {
            let _ = writeln!(h, "<div class=\"panels\">");
            if let Some(e) = &e {
                figure(h, "expected", e, &format!("expected {}", item.path));
            }
            match &d {
                Some(d) => figure(h, "diff", d, &format!("diff {}", item.path)),
                None => {
                    let _ = writeln!(
                        h,
                        "<figure><figcaption>diff</figcaption><p class=\"stats\">no diff image ({})</p></figure>",
                        esc(&item.reason)
                    );
                }
            }
            if let Some(a) = &a {
                figure(h, "actual", a, &format!("actual {}", item.path));
            }
            let _ = writeln!(h, "</div>");
            if let (Some(e), Some(a)) = (&e, &a) {
                let _ = writeln!(
                    h,
                    "<div class=\"compare\"><label><input type=\"radio\" name=\"mode-{n}\" value=\"swipe\" checked> swipe</label>\
                     <label><input type=\"radio\" name=\"mode-{n}\" value=\"onion\"> onion skin</label>\
                     <input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"expected against actual\">\
                     <span class=\"hint\">swipe: expected left of the line, actual right; onion skin: actual over expected</span>\
                     <br><div class=\"stage\"><img src=\"{}\" alt=\"expected {p}\" loading=\"lazy\"><img class=\"top\" src=\"{}\" alt=\"actual {p}\" loading=\"lazy\"></div></div>",
                    esc(e),
                    esc(a),
                    p = esc(&item.path)
                );
            }
        }
        ItemStatus::New => {
            if let Some(a) = &a {
                let _ = writeln!(h, "<div class=\"panels one\">");
                figure(h, "actual", a, &format!("actual {}", item.path));
                let _ = writeln!(h, "</div>");
            }
        }
        ItemStatus::Deleted => {
            if let Some(e) = &e {
                let _ = writeln!(h, "<div class=\"panels one\">");
                figure(h, "expected", e, &format!("expected {}", item.path));
                let _ = writeln!(h, "</div>");
            }
        }
        _ => {}
    }
    let _ = writeln!(h, "</section>");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_urls_walk_up_and_encode() {
        assert_eq!(
            relative_url(Path::new("/a/b/c d.png"), Path::new("/a/x")),
            "../b/c%20d.png"
        );
        assert_eq!(
            relative_url(Path::new("/a/b.png"), Path::new("/a")),
            "b.png"
        );
        assert_eq!(
            relative_url(Path::new("/a/#1.png"), Path::new("/a/./r/..")),
            "%231.png"
        );
    }
}
