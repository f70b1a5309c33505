//! `splinefig diff EXPECTED_DIR ACTUAL_DIR`: folder suites with reg.json, JUnit, --update
//! and the HTML page, the page checked in headless Chromium.

use crate::common::*;

use std::path::{Path, PathBuf};

/// The article's six points rendered to `out` at `width` x `height` with `extra` flags.
fn seed_png(out: &Path, width: &str, height: &str, extra: &[&str]) {
    let mut args = vec![
        "render",
        "examples/seed.csv",
        "-o",
        out.to_str().unwrap(),
        "--width",
        width,
        "--height",
        height,
    ];
    args.extend_from_slice(extra);
    ok(&run(&args));
}

/// A suite: one identical pair, one changed (in a subfolder), one JPEG changed, one new,
/// one deleted, one unreadable.
fn suite() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let (e, a) = (dir.path().join("expected"), dir.path().join("actual"));
    for d in [&e, &a] {
        std::fs::create_dir_all(d.join("sub")).unwrap();
    }
    let render = |out: &Path, extra: &[&str]| seed_png(out, "320", "240", extra);
    render(&e.join("same.png"), &[]);
    std::fs::copy(e.join("same.png"), a.join("same.png")).unwrap();
    render(&e.join("sub/changed.png"), &["--axes"]);
    render(
        &a.join("sub/changed.png"),
        &["--axes", "--stroke-color", "#d55e00"],
    );
    render(&e.join("gone.png"), &["--marker", "square"]);
    render(&a.join("added.png"), &["--marker", "diamond"]);
    // A JPEG pair: decoded by the image crate, changed.
    let img = image::open(e.join("same.png")).unwrap().to_rgb8();
    img.save(e.join("photo.jpg")).unwrap();
    let mut other = img.clone();
    for p in other.pixels_mut().take(5000) {
        *p = image::Rgb([0, 0, 0]);
    }
    other.save(a.join("photo.jpg")).unwrap();
    std::fs::write(e.join("broken.png"), b"not a png").unwrap();
    std::fs::write(a.join("broken.png"), b"not a png either").unwrap();
    // Not an image: ignored.
    std::fs::write(e.join("notes.txt"), b"hello").unwrap();
    dir
}

fn paths(d: &tempfile::TempDir) -> (PathBuf, PathBuf) {
    (d.path().join("expected"), d.path().join("actual"))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn a_folder_suite_sorts_every_image_and_says_so() {
    let d = suite();
    let (e, a) = paths(&d);
    let diffs = d.path().join("diffs");
    let o = run(&["diff", s(&e), s(&a), "--diff-dir", s(&diffs), "-j", "2"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.lines().last() == Some("1 passed, 2 changed, 1 new, 1 deleted, 1 failed"),
        "{out}"
    );
    assert!(out.contains("changed  sub/changed.png"), "{out}");
    assert!(out.contains("new      added.png"), "{out}");
    assert!(out.contains("deleted  gone.png"), "{out}");
    assert!(out.contains("failed   broken.png"), "{out}");
    // Diff images mirror the paths; a JPEG's diff is a PNG beside its name.
    assert!(diffs.join("sub/changed.png").is_file());
    assert!(diffs.join("photo.jpg.png").is_file());
    assert!(!diffs.join("same.png").exists());
    // Identical folders pass; new and deleted images fail by default (a missing baseline is
    // a failure), pass with --allow-new / --allow-deleted / --lenient; --strict is the default.
    let only_new = d.path().join("only_new");
    std::fs::create_dir_all(&only_new).unwrap();
    std::fs::copy(e.join("same.png"), only_new.join("same.png")).unwrap();
    std::fs::copy(e.join("gone.png"), only_new.join("extra.png")).unwrap();
    let base = d.path().join("base");
    std::fs::create_dir_all(&base).unwrap();
    std::fs::copy(e.join("same.png"), base.join("same.png")).unwrap();
    let code = |extra: &[&str], e: &Path, a: &Path| {
        let mut args = vec!["diff", s(e), s(a)];
        args.extend_from_slice(extra);
        run(&args).status.code()
    };
    let copy = d.path().join("copy");
    std::fs::create_dir_all(&copy).unwrap();
    std::fs::copy(e.join("same.png"), copy.join("same.png")).unwrap();
    assert_eq!(code(&[], &base, &copy), Some(0));
    assert_eq!(code(&[], &base, &only_new), Some(1), "new fails by default");
    assert_eq!(code(&["--strict"], &base, &only_new), Some(1));
    assert_eq!(code(&["--allow-new"], &base, &only_new), Some(0));
    assert_eq!(code(&["--allow-deleted"], &base, &only_new), Some(1));
    assert_eq!(code(&["--lenient"], &base, &only_new), Some(0));
    assert_eq!(
        code(&[], &only_new, &base),
        Some(1),
        "deleted fails by default"
    );
    assert_eq!(code(&["--allow-deleted"], &only_new, &base), Some(0));
    assert_eq!(code(&["--allow-new"], &only_new, &base), Some(1));
    assert_eq!(code(&["--strict", "--lenient"], &base, &only_new), Some(2));
    // A failing run says why and how to accept it on stderr, for callers that capture only
    // stderr.
    let o = run(&["diff", s(&base), s(&only_new)]);
    let err = stderr(&o);
    assert!(
        err.contains("diff: 1 passed, 0 changed, 1 new, 0 deleted, 0 failed"),
        "{err}"
    );
    assert!(err.contains("1 new (--allow-new lets them pass)"), "{err}");
    assert!(
        err.contains(&format!(
            "to accept these changes: splinefig diff {} {} --update",
            s(&base),
            s(&only_new)
        )),
        "{err}"
    );
    // A folder and a file is a usage error; so are folder flags on files.
    let o = run(&["diff", s(&e), s(&e.join("same.png"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("is a folder but"), "{}", stderr(&o));
    let f = e.join("same.png");
    let o = run(&["diff", s(&f), s(&f), "--junit", "x.xml"]);
    assert_eq!(o.status.code(), Some(2));
    // Outputs never go into the folders compared: a diff folder inside ACTUAL is refused
    // when it holds images that are not this suite's diff images...
    std::fs::create_dir_all(a.join("d")).unwrap();
    std::fs::copy(a.join("same.png"), a.join("d/kept.png")).unwrap();
    let o = run(&["diff", s(&e), s(&a), "--diff-dir", s(&a.join("d"))]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    // ...and, named and holding none, it is left out of the comparison, run after run.
    std::fs::remove_file(a.join("d/kept.png")).unwrap();
    for _ in 0..2 {
        let o = run(&["diff", s(&e), s(&a), "--diff-dir", s(&a.join("d"))]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let listed_diffs = stdout(&o).lines().any(|l| {
            l.split_whitespace()
                .nth(1)
                .is_some_and(|p| p.starts_with("d/"))
        });
        assert!(!listed_diffs, "{}", stdout(&o));
    }
    std::fs::remove_dir_all(a.join("d")).unwrap();
}

#[test]
fn reg_json_has_reg_clis_shape_and_our_details() {
    let d = suite();
    let (e, a) = paths(&d);
    let json = d.path().join("reg.json");
    run(&["diff", s(&e), s(&a), "--json", s(&json)]);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    for key in [
        "failedItems",
        "newItems",
        "deletedItems",
        "passedItems",
        "expectedItems",
        "actualItems",
        "diffItems",
        "actualDir",
        "expectedDir",
        "diffDir",
    ] {
        assert!(v.get(key).is_some(), "{key}");
    }
    let list = |k: &str| -> Vec<String> {
        v[k].as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap().to_string())
            .collect()
    };
    assert_eq!(list("newItems"), ["added.png"]);
    assert_eq!(list("deletedItems"), ["gone.png"]);
    assert_eq!(list("passedItems"), ["same.png"]);
    assert_eq!(
        list("failedItems"),
        ["broken.png", "photo.jpg", "sub/changed.png"]
    );
    assert!(list("expectedItems").contains(&"gone.png".to_string()));
    assert!(!list("expectedItems").contains(&"added.png".to_string()));
    let items = v["splinefig"]["items"].as_array().unwrap();
    let changed = items
        .iter()
        .find(|i| i["path"] == "sub/changed.png")
        .unwrap();
    assert_eq!(changed["status"], "changed");
    assert!(changed["diff_pixels"].as_u64().unwrap() > 100);
    assert_eq!(changed["bbox"].as_array().unwrap().len(), 4);
    assert_eq!(v["splinefig"]["counts"]["failed"], 1);
}

/// Python with junitparser, which CI installs: the JUnit file must read as JUnit.
fn junitparser() -> bool {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import junitparser"])
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        crate::common::skip("python3 has no junitparser (pip install junitparser)");
    }
    ok
}

#[test]
fn junit_reads_as_junit_one_case_per_image() {
    let d = suite();
    let (e, a) = paths(&d);
    let xml = d.path().join("junit.xml");
    run(&[
        "diff",
        s(&e),
        s(&a),
        "--junit",
        s(&xml),
        "--diff-dir",
        s(&d.path().join("diffs")),
        "--lenient",
    ]);
    let text = std::fs::read_to_string(&xml).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let cases: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("testcase"))
        .collect();
    assert_eq!(cases.len(), 6);
    let changed = cases
        .iter()
        .find(|c| c.attribute("name") == Some("sub/changed.png"))
        .unwrap();
    let failure = changed
        .children()
        .find(|n| n.has_tag_name("failure"))
        .unwrap();
    assert!(
        failure
            .attribute("message")
            .unwrap()
            .contains("pixels differ")
    );
    assert!(failure.text().unwrap().contains("diff image:"));
    assert!(
        failure
            .text()
            .unwrap()
            .contains("to accept: splinefig diff"),
        "the failure says how to accept it"
    );
    assert!(
        cases
            .iter()
            .any(|c| c.children().any(|n| n.has_tag_name("error")))
    );
    assert!(
        cases
            .iter()
            .any(|c| c.children().any(|n| n.has_tag_name("skipped")))
    );
    if !junitparser() {
        return;
    }
    let script = format!(
        "import junitparser, sys\n\
         x = junitparser.JUnitXml.fromfile({:?})\n\
         cases = [c for s in x for c in s]\n\
         assert len(cases) == 6, len(cases)\n\
         bad = [c.name for c in cases if c.result and any(isinstance(r, junitparser.Failure) for r in c.result)]\n\
         assert sorted(bad) == ['photo.jpg', 'sub/changed.png'], bad\n\
         err = [c.name for c in cases if c.result and any(isinstance(r, junitparser.Error) for r in c.result)]\n\
         assert err == ['broken.png'], err\n\
         print('ok')\n",
        xml.to_str().unwrap()
    );
    let o = std::process::Command::new("python3")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn update_accepts_changes_and_prune_removes_deleted_images() {
    let d = suite();
    let (e, a) = paths(&d);
    std::fs::remove_file(e.join("broken.png")).unwrap();
    std::fs::remove_file(a.join("broken.png")).unwrap();
    let o = run(&["diff", s(&e), s(&a), "--update"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("updated sub/changed.png"), "{out}");
    assert!(out.contains("added added.png"), "{out}");
    assert!(e.join("gone.png").exists(), "kept without --prune");
    assert_eq!(
        std::fs::read(e.join("sub/changed.png")).unwrap(),
        std::fs::read(a.join("sub/changed.png")).unwrap()
    );
    let o = run(&["diff", s(&e), s(&a), "--update", "--prune"]);
    assert!(stdout(&o).contains("removed gone.png"));
    assert!(!e.join("gone.png").exists());
    let o = run(&["diff", s(&e), s(&a)]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert_eq!(
        run(&["diff", s(&e), s(&a), "--prune"]).status.code(),
        Some(2)
    );
}

/// The `src` and `href` values of a page.
fn links(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attr in ["src=\"", "href=\""] {
        let mut rest = html;
        while let Some(i) = rest.find(attr) {
            rest = &rest[i + attr.len()..];
            let end = rest.find('"').unwrap();
            out.push(rest[..end].replace("&amp;", "&"));
            rest = &rest[end..];
        }
    }
    out
}

fn unpercent(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() + 1 {
            out.push(u8::from_str_radix(&s[i + 1..i + 3], 16).unwrap());
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

#[test]
fn the_page_is_self_contained_and_every_image_link_resolves() {
    let d = suite();
    let (e, a) = paths(&d);
    let page = d.path().join("out/report.html");
    run(&["diff", s(&e), s(&a), "--report", s(&page)]);
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("1 passed") && html.contains("2 changed") && html.contains("1 failed"));
    for name in [
        "sub/changed.png",
        "photo.jpg",
        "added.png",
        "gone.png",
        "broken.png",
        "same.png",
    ] {
        assert!(html.contains(name), "{name}");
    }
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "no external resources"
    );
    let l = links(&html);
    assert!(l.len() >= 8);
    for link in &l {
        let target = page.parent().unwrap().join(unpercent(link));
        assert!(target.is_file(), "{link} does not resolve");
    }
    // The diff images went next to the page.
    assert!(d.path().join("out/report-diffs/sub/changed.png").is_file());
    // Embedded: one file, data URIs only.
    let one = d.path().join("one.html");
    run(&["diff", s(&e), s(&a), "--report", s(&one), "--report-embed"]);
    let html = std::fs::read_to_string(&one).unwrap();
    let l = links(&html);
    assert!(
        !l.is_empty() && l.iter().all(|x| x.starts_with("data:image/")),
        "{:?}",
        &l[..1]
    );
}

#[test]
fn the_page_works_in_a_real_browser() {
    let Some(browser) = chromium() else {
        return;
    };
    let d = suite();
    let (e, a) = paths(&d);
    let page = d.path().join("report.html");
    run(&["diff", s(&e), s(&a), "--report", s(&page)]);
    // The DOM after the scripts ran: the counts, the changed items, their images.
    let o = headless(
        &browser,
        &["--dump-dom", "--virtual-time-budget=3000"],
        &page,
    );
    let dom = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(
        dom.contains("data-count=\"2\">2 changed"),
        "{}",
        &dom[..dom.len().min(2000)]
    );
    for name in ["sub/changed.png", "photo.jpg"] {
        assert!(dom.contains(&format!("data-path=\"{name}\"")), "{name}");
    }
    // The swipe script ran: the top image of each stage is clipped.
    assert!(
        dom.contains("clip-path: inset(0px 0px 0px 50%)"),
        "the page's script did not run"
    );
    for link in links(&dom) {
        if !link.starts_with("data:") {
            assert!(
                d.path().join(unpercent(&link)).is_file(),
                "{link} does not resolve"
            );
        }
    }
    // A screenshot: the expected size, and not blank.
    let shot = d.path().join("shot.png");
    let arg = format!("--screenshot={}", shot.display());
    headless(
        &browser,
        &[&arg, "--window-size=1280,900", "--virtual-time-budget=3000"],
        &page,
    );
    let img = image::open(&shot).unwrap().to_rgba8();
    assert_eq!((img.width(), img.height()), (1280, 900));
    let mut colours = std::collections::HashSet::new();
    for p in img.pixels().step_by(7) {
        colours.insert(p.0);
    }
    assert!(
        colours.len() > 50,
        "a blank page: {} colours",
        colours.len()
    );
    // Somewhere the curve's blue and the changed badge's red show.
    let has = |c: [u8; 3]| {
        img.pixels()
            .any(|p| (0..3).all(|k| p[k].abs_diff(c[k]) < 20))
    };
    assert!(has([0, 114, 178]) && has([192, 57, 43]));
}

#[test]
fn golden_review_writes_the_same_page_for_pending_goldens() {
    let d = tempfile::tempdir().unwrap();
    let g = d.path().join("golden/render");
    std::fs::create_dir_all(&g).unwrap();
    let png = |out: &Path, extra: &[&str]| seed_png(out, "200", "150", extra);
    png(&g.join("seed.png"), &[]);
    png(&d.path().join("new.png"), &["--stroke-color", "red"]);
    std::fs::rename(d.path().join("new.png"), g.join("seed.png.new")).unwrap();
    let page = d.path().join("pending.html");
    let o = run(&[
        "golden",
        "review",
        "--dir",
        s(&d.path().join("golden")),
        "--report",
        s(&page),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        html.contains("render/seed.png") && html.contains("1 changed"),
        "{html}"
    );
    for link in links(&html) {
        assert!(
            page.parent().unwrap().join(unpercent(&link)).is_file(),
            "{link}"
        );
    }
}

#[test]
fn new_and_deleted_images_fail_in_junit_and_the_page_says_how_to_accept() {
    let d = suite();
    let (e, a) = paths(&d);
    let xml = d.path().join("junit.xml");
    let page = d.path().join("r.html");
    let o = run(&[
        "diff",
        s(&e),
        s(&a),
        "--junit",
        s(&xml),
        "--report",
        s(&page),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let text = std::fs::read_to_string(&xml).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    for name in ["added.png", "gone.png"] {
        let case = doc
            .descendants()
            .find(|n| n.has_tag_name("testcase") && n.attribute("name") == Some(name))
            .unwrap();
        let failure = case.children().find(|n| n.has_tag_name("failure"));
        let failure = failure.unwrap_or_else(|| panic!("{name} is a failure: {text}"));
        assert!(
            failure.text().unwrap().contains("--update --prune"),
            "{text}"
        );
    }
    assert!(!text.contains("<skipped"), "{text}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(
        html.contains("To accept these changes: <code>splinefig diff "),
        "the page"
    );
}

#[test]
fn svg_and_pdf_files_are_compared_as_pixels_alone_and_in_suites() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path();
    let render = |out: &str, extra: &[&str]| {
        let mut args = vec!["render", "examples/seed.csv", "-o"];
        let out = p.join(out);
        args.push(out.to_str().unwrap());
        args.extend_from_slice(&["--size", "320x240", "--axes"]);
        args.extend_from_slice(extra);
        ok(&run(&args));
    };
    std::fs::create_dir_all(p.join("e")).unwrap();
    std::fs::create_dir_all(p.join("a")).unwrap();
    render("e/same.svg", &[]);
    render("a/same.svg", &[]);
    render("e/moved.svg", &[]);
    render("a/moved.svg", &["--stroke-color", "#d55e00"]);
    render("e/doc.pdf", &[]);
    render("a/doc.pdf", &["--stroke-color", "#d55e00"]);
    // Text as text in one SVG and as paths in the other: the same picture, within tolerance.
    render("e/text.svg", &[]);
    render("a/text.svg", &["--svg-text", "text"]);
    let code = |a: &str, b: &str| run(&["diff", s(&p.join(a)), s(&p.join(b))]).status.code();
    assert_eq!(code("e/same.svg", "a/same.svg"), Some(0));
    assert_eq!(code("e/moved.svg", "a/moved.svg"), Some(1));
    assert_eq!(
        code("e/doc.pdf", "a/doc.pdf"),
        Some(1),
        "pdftoppm draws the pages"
    );
    assert_eq!(code("e/doc.pdf", "e/doc.pdf"), Some(0));
    // A diff image of two SVGs is a PNG of their pixels.
    let out = p.join("d.png");
    let o = run(&[
        "diff",
        s(&p.join("e/moved.svg")),
        s(&p.join("a/moved.svg")),
        "-o",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(image::open(&out).unwrap().width(), 320);
    // In a folder suite.
    let o = run(&[
        "diff",
        s(&p.join("e")),
        s(&p.join("a")),
        "--json",
        s(&p.join("r.json")),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("changed  moved.svg"), "{out}");
    assert!(out.contains("changed  doc.pdf"), "{out}");
    assert!(!out.contains("same.svg"), "{out}");
    assert!(out.contains("2 passed, 2 changed"), "{out}");
    // The page shows SVGs as they are and a PDF's first page as a PNG.
    let page = p.join("r.html");
    run(&[
        "diff",
        s(&p.join("e")),
        s(&p.join("a")),
        "--report",
        s(&page),
    ]);
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("moved.svg\""), "SVGs linked as images");
    assert!(
        html.contains("data:image/png;base64,"),
        "the PDF drawn into the page"
    );
}
