//! The suite's machine-readable reports: reg-cli's reg.json and JUnit XML.

use crate::suite::{ItemStatus, METRIC, Strictness, SuiteItem, SuiteReport};

/// reg-cli's `reg.json`: `failedItems` (changed and unreadable images), `newItems`,
/// `deletedItems`, `passedItems`, `expectedItems`, `actualItems`, `diffItems` (the changed
/// images that have a diff image), the three folders; our details under `splinefig`.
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
/// use splinefig::suite::reg_json;
/// let v = reg_json(&report);
/// assert_eq!(v["failedItems"], serde_json::json!(["moved.png"]));
/// assert_eq!(v["newItems"], serde_json::json!(["added.png"]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn reg_json(r: &SuiteReport) -> serde_json::Value {
    let names = |f: &dyn Fn(&SuiteItem) -> bool| -> Vec<&str> {
        r.items
            .iter()
            .filter(|i| f(i))
            .map(|i| i.path.as_str())
            .collect()
    };
    let details: Vec<serde_json::Value> = r
        .items
        .iter()
        .map(|i| {
            serde_json::json!({
                "path": i.path,
                "status": i.status.name(),
                "reason": i.reason,
                "diff_pixels": i.diff_pixels,
                "total_pixels": i.total_pixels,
                "diff_ratio": i.diff_ratio,
                "bbox": i.bbox,
                "expected_size": i.expected_size,
                "actual_size": i.actual_size,
                "diff_image": i.diff_image.as_ref().map(|p| p.display().to_string()),
                "time_ms": (i.time_ms * 1000.0).round() / 1000.0,
                "write_error": i.write_error,
            })
        })
        .collect();
    let counts: serde_json::Map<String, serde_json::Value> = ItemStatus::ALL
        .iter()
        .map(|s| (s.name().to_string(), serde_json::json!(r.count(*s))))
        .collect();
    serde_json::json!({
        "failedItems": names(&|i| matches!(i.status, ItemStatus::Changed | ItemStatus::Failed)),
        "newItems": names(&|i| i.status == ItemStatus::New),
        "deletedItems": names(&|i| i.status == ItemStatus::Deleted),
        "passedItems": names(&|i| i.status == ItemStatus::Passed),
        "expectedItems": names(&|i| i.expected_file.is_some()),
        "actualItems": names(&|i| i.actual_file.is_some()),
        "diffItems": names(&|i| i.diff_image.is_some()),
        "actualDir": r.actual_dir.display().to_string(),
        "expectedDir": r.expected_dir.display().to_string(),
        "diffDir": r.diff_dir.as_ref().map(|d| d.display().to_string()).unwrap_or_default(),
        "splinefig": {
            "schema": 1,
            "metric": METRIC,
            "summary": r.summary(),
            "counts": counts,
            "time_ms": (r.time_ms * 1000.0).round() / 1000.0,
            "items": details,
        },
    })
}

/// `s` escaped for XML and HTML text and attribute values (the five special characters;
/// characters XML 1.0 cannot hold dropped): the SVG writer's rule.
pub use crate::util::xml::escape as escape_xml;

/// The suite as JUnit XML: one `testsuite`, one `testcase` per image (classname the
/// image's folder, name its path); a changed image is a `failure` with the count, ratio,
/// box and diff image; an unreadable one an `error`; a new or deleted one a `failure` with
/// `strict`, else `skipped`.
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
/// use splinefig::suite::junit_xml;
/// let xml = junit_xml(&report, false);
/// assert!(xml.contains("<testsuite") && xml.contains("<failure") && xml.contains("<skipped"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn junit_xml(r: &SuiteReport, strict: bool) -> String {
    junit_xml_under(r, Strictness::both(strict))
}

/// [`junit_xml`] under `rules`: a new or deleted image is a `failure` when it fails the
/// suite, else `skipped`. Every failure's text ends with the command that accepts it.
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
/// use splinefig::suite::{Strictness, junit_xml_under};
/// let xml = junit_xml_under(&report, Strictness::both(true));
/// assert_eq!(xml.matches("<failure").count(), 2); // moved.png, and added.png as new
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn junit_xml_under(r: &SuiteReport, rules: Strictness) -> String {
    let failures = r
        .items
        .iter()
        .filter(|i| i.status != ItemStatus::Failed && rules.fails(i.status))
        .count();
    let errors = r.count(ItemStatus::Failed);
    let skipped = r
        .items
        .iter()
        .filter(|i| {
            matches!(i.status, ItemStatus::New | ItemStatus::Deleted) && !rules.fails(i.status)
        })
        .count();
    let accept = format!("\nto accept: {}", r.accept_command());
    let secs = |ms: f64| format!("{:.3}", ms / 1000.0);
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<testsuites name=\"splinefig diff\" tests=\"{}\" failures=\"{failures}\" errors=\"{errors}\" skipped=\"{skipped}\" time=\"{}\">\n",
        r.items.len(),
        secs(r.time_ms)
    ));
    x.push_str(&format!(
        "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{failures}\" errors=\"{errors}\" skipped=\"{skipped}\" time=\"{}\">\n",
        escape_xml(&format!(
            "{} vs {}",
            r.expected_dir.display(),
            r.actual_dir.display()
        )),
        r.items.len(),
        secs(r.time_ms)
    ));
    for i in &r.items {
        let class = match i.path.rsplit_once('/') {
            Some((dir, _)) => format!("splinefig.diff.{}", dir.replace('/', ".")),
            None => "splinefig.diff".to_string(),
        };
        x.push_str(&format!(
            "    <testcase classname=\"{}\" name=\"{}\" time=\"{}\"",
            escape_xml(&class),
            escape_xml(&crate::util::escape::escape_controls(&i.path)),
            secs(i.time_ms)
        ));
        let body = match i.status {
            ItemStatus::Passed => None,
            ItemStatus::Changed => {
                let msg = if i.reason == "size-mismatch" {
                    format!(
                        "size mismatch: expected {} actual {}",
                        size_text(i.expected_size),
                        size_text(i.actual_size)
                    )
                } else {
                    format!(
                        "{} pixels differ ({:.4} %)",
                        i.diff_pixels,
                        100.0 * i.diff_ratio
                    )
                };
                let mut text = msg.clone();
                if let Some(b) = i.bbox {
                    text.push_str(&format!("\nbox: {},{} - {},{}", b[0], b[1], b[2], b[3]));
                }
                if let Some(d) = &i.diff_image {
                    text.push_str(&format!("\ndiff image: {}", d.display()));
                }
                text.push_str(&accept);
                Some(format!(
                    "<failure type=\"changed\" message=\"{}\">{}</failure>",
                    escape_xml(&msg),
                    escape_xml(&text)
                ))
            }
            ItemStatus::New | ItemStatus::Deleted => {
                let msg = if i.status == ItemStatus::New {
                    "new: only in the actual folder"
                } else {
                    "deleted: only in the expected folder"
                };
                Some(if rules.fails(i.status) {
                    format!(
                        "<failure type=\"{}\" message=\"{msg}\">{}</failure>",
                        i.status.name(),
                        escape_xml(&format!("{msg}{accept}"))
                    )
                } else {
                    format!("<skipped message=\"{msg}\"/>")
                })
            }
            ItemStatus::Failed => Some(format!(
                "<error type=\"unreadable\" message=\"{}\"/>",
                escape_xml(&i.reason)
            )),
        };
        match body {
            None => x.push_str("/>\n"),
            Some(b) => x.push_str(&format!(">\n      {b}\n    </testcase>\n")),
        }
    }
    x.push_str("  </testsuite>\n</testsuites>\n");
    x
}

fn size_text(s: Option<[u32; 2]>) -> String {
    s.map_or_else(|| "?".into(), |[w, h]| format!("{w}x{h}"))
}
