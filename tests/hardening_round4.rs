//! Hardening, round 4 (issue 45): vector goldens that read other files or never finish,
//! golden commands that leave their folder, forged manifests, closed pipes, special files
//! and links in batch outputs, the SLURM job script. One test per family, each built from
//! the family's general rule; every one failed before the round.

use crate::common::hostile::*;
use crate::common::*;

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// A PDF of the given objects (object i+1 is `objects[i]`; object 1 the catalog), with a
/// correct cross-reference table.
fn pdf(objects: &[String]) -> Vec<u8> {
    let mut out = b"%PDF-1.4\n".to_vec();
    let mut offsets = Vec::new();
    for (i, body) in objects.iter().enumerate() {
        offsets.push(out.len());
        out.extend_from_slice(format!("{} 0 obj\n{body}\nendobj\n", i + 1).as_bytes());
    }
    let xref = out.len();
    out.extend_from_slice(
        format!("xref\n0 {}\n0000000000 65535 f \n", objects.len() + 1).as_bytes(),
    );
    for o in offsets {
        out.extend_from_slice(format!("{o:010} 00000 n \n").as_bytes());
    }
    out.extend_from_slice(
        format!(
            "trailer\n<< /Size {} /Root 1 0 R /Info 6 0 R /ID [<00aa> <00bb>] >>\nstartxref\n{xref}\n%%EOF\n",
            objects.len() + 1
        )
        .as_bytes(),
    );
    out
}

fn stream(dict: &str, data: &str) -> String {
    format!(
        "<< {dict} /Length {} >>\nstream\n{data}\nendstream",
        data.len()
    )
}

/// A one-page PDF of `media` (`0 0 W H`) showing `content`, with extra objects from 7 on.
fn page_pdf(media: &str, content: &str, created: &str, extra: &[String]) -> Vec<u8> {
    let mut xobjects = String::new();
    if !extra.is_empty() {
        xobjects = "/XObject << /X0 7 0 R >>".into();
    }
    let mut objects = vec![
        "<< /Type /Catalog /Pages 2 0 R >>".to_string(),
        "<< /Type /Pages /Kids [3 0 R] /Count 1 >>".to_string(),
        format!(
            "<< /Type /Page /Parent 2 0 R /MediaBox [{media}] /Resources << /Font << /F1 5 0 R >> {xobjects} >> /Contents 4 0 R >>"
        ),
        stream("", content),
        "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica >>".to_string(),
        format!("<< /Producer (round4) /CreationDate (D:{created}) >>"),
    ];
    objects.extend_from_slice(extra);
    pdf(&objects)
}

/// Eight form XObjects, each drawing the next ten times: 10^8 rectangles from 2 KB.
fn nested_forms() -> Vec<String> {
    (0..8)
        .map(|k| {
            let body = if k == 7 {
                "0 0 1 1 re f".to_string()
            } else {
                "q 0.9 0 0 0.9 1 1 cm /X Do Q\n".repeat(10)
            };
            let res = if k == 7 {
                String::new()
            } else {
                format!("/Resources << /XObject << /X {} 0 R >> >>", 8 + k)
            };
            stream(
                &format!("/Type /XObject /Subtype /Form /BBox [0 0 100 100] {res}"),
                &body,
            )
        })
        .collect()
}

/// The processes whose command line mentions `needle`.
fn processes_mentioning(needle: &str) -> Vec<String> {
    let mut found = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        if let Ok(cmd) = std::fs::read(e.path().join("cmdline")) {
            let cmd = String::from_utf8_lossy(&cmd).replace('\0', " ");
            if cmd.contains(needle) && !cmd.contains("hardening_round4") {
                found.push(cmd);
            }
        }
    }
    found
}

fn need_pdftoppm() -> bool {
    let present = Command::new("pdftoppm")
        .arg("-v")
        .output()
        .is_ok_and(|o| o.status.success() || !o.stderr.is_empty());
    if !present {
        crate::common::skip("pdftoppm is not installed (apt-get install poppler-utils)");
    }
    present
}

fn svg(w: u32, h: u32, body: &str) -> String {
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="{w}" height="{h}">{body}</svg>"#
    )
}

/// `golden review --report page.html --report-embed` of the golden folder `d/g`.
fn review_page(d: &Path) -> Output {
    splinefig(
        d,
        &[
            "golden",
            "--dir",
            "g",
            "review",
            "--report",
            "page.html",
            "--report-embed",
        ],
    )
    .output()
    .unwrap()
}

#[test]
fn vector_files_read_nothing_but_themselves() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(
        d,
        "secret/x.svg",
        svg(40, 40, r#"<rect width="40" height="40" fill="red"/>"#),
    );
    write(d, "secret/style.css", "rect { fill: blue }");
    mkfifo(&d.join("fifo.svg"));
    let white = r#"<rect width="40" height="40" fill="white"/>"#;
    write(d, "plain.svg", svg(40, 40, white));
    let abs = d.join("secret/x.svg").display().to_string();
    let references = [
        format!(r#"<image href="{abs}" width="40" height="40"/>"#),
        r#"<image xlink:href="secret/x.svg" width="40" height="40"/>"#.to_string(),
        r#"<image href="file:///dev/zero" width="40" height="40"/>"#.to_string(),
        r#"<image href="/dev/zero" width="40" height="40"/>"#.to_string(),
        r#"<image href="fifo.svg" width="40" height="40"/>"#.to_string(),
        r#"<style>@import url("secret/style.css");</style>"#.to_string(),
    ];
    for (i, r) in references.iter().enumerate() {
        let name = format!("ref{i}.svg");
        write(d, &name, svg(40, 40, &format!("{white}{r}")));
        let o = guarded(
            splinefig(d, &["diff", &name, "plain.svg", "--format", "json"]).current_dir(d),
            &name,
        );
        // Nothing outside drawn: the file compares as the plain one, and the note names
        // what was not read.
        assert_eq!(code(&o), 0, "{r}: {}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let notes = v["notes"].to_string();
        assert!(notes.contains("was not read"), "{r}: {notes}");
        assert!(stderr(&o).contains(&name), "{r}: {}", stderr(&o));
    }
    // Both sides are checked: an expected file with a reference is refused the same way.
    let o = guarded(
        &mut splinefig(d, &["diff", "plain.svg", "ref1.svg"]),
        "reversed",
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("secret/x.svg"), "{}", stderr(&o));
}

#[test]
fn vector_rendering_stays_inside_the_budget() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(d, "empty.svg", svg(2000, 2000, ""));
    // A filter region 20 times a 16000 px canvas; 400 large blurred rectangles; one long
    // text.
    write(
        d,
        "region.svg",
        svg(
            16000,
            16000,
            r#"<filter id="f" x="-10" y="-10" width="20" height="20"><feGaussianBlur stdDeviation="5"/></filter><rect width="16000" height="16000" filter="url(#f)"/>"#,
        ),
    );
    let blurs: String = (0..400)
        .map(|i| {
            format!(
                r#"<rect x="{}" y="{}" width="1900" height="1900" filter="url(#f)"/>"#,
                i % 50,
                i % 40
            )
        })
        .collect();
    write(
        d,
        "blurs.svg",
        svg(
            2000,
            2000,
            &format!(r#"<filter id="f"><feGaussianBlur stdDeviation="20"/></filter>{blurs}"#),
        ),
    );
    write(
        d,
        "text.svg",
        svg(
            2000,
            2000,
            &format!(r#"<text y="20">{}</text>"#, "x".repeat(300_000)),
        ),
    );
    for name in ["region.svg", "blurs.svg", "text.svg"] {
        let o = guarded(
            Command::new("sh")
                .arg("-c")
                .arg("ulimit -v 3000000; exec \"$0\" \"$@\"")
                .arg(env!("CARGO_BIN_EXE_splinefig"))
                .args(["diff", name, "empty.svg"])
                .current_dir(d)
                .stdout(Stdio::piped())
                .stderr(Stdio::piped()),
            name,
        );
        assert_eq!(code(&o), 2, "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains(name), "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains("limit"), "{name}: {}", stderr(&o));
    }
}

#[test]
fn pdf_comparisons_normalise_only_metadata_and_stay_bounded() {
    if !need_pdftoppm() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let tmp = d.join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    // Text that holds "/ID (...)": content, not metadata. Only the dates differ otherwise.
    let show = |word: &str| format!("BT /F1 24 Tf 10 40 Td (a /ID ({word}) b) Tj ET");
    write(
        d,
        "hello.pdf",
        page_pdf("0 0 300 100", &show("HELLO"), "20260101000000Z", &[]),
    );
    write(
        d,
        "world.pdf",
        page_pdf("0 0 300 100", &show("WORLD"), "20261224000000Z", &[]),
    );
    write(
        d,
        "hello2.pdf",
        page_pdf("0 0 300 100", &show("HELLO"), "20261224000000Z", &[]),
    );
    let diff = |a: &str, b: &str| guarded(splinefig(d, &["diff", a, b]).env("TMPDIR", &tmp), a);
    let o = diff("hello.pdf", "world.pdf");
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    // The same page made at another time: the same figure.
    let o = diff("hello.pdf", "hello2.pdf");
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    // A 14 000 pt page is refused before anything is drawn, naming the PDF.
    write(
        d,
        "huge.pdf",
        page_pdf("0 0 14000 14000", &show("HELLO"), "20260101000000Z", &[]),
    );
    let o = diff("huge.pdf", "hello.pdf");
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("huge.pdf"), "{}", stderr(&o));
    assert!(!stderr(&o).contains(".png"), "{}", stderr(&o));
    // 10^8 rectangles from 2 KB: the helper is stopped at the time limit, exit 2 naming
    // the file, and neither the helper nor its temporary copy outlives the run.
    write(
        d,
        "forms.pdf",
        page_pdf("0 0 100 100", "/X0 Do", "20260101000000Z", &nested_forms()),
    );
    let o = guarded(
        splinefig(d, &["diff", "forms.pdf", "hello.pdf"])
            .env("TMPDIR", &tmp)
            .env("SPLINEFIG_PDF_TIMEOUT", "2"),
        "forms.pdf",
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("forms.pdf"), "{}", stderr(&o));
    let tmp_text = tmp.display().to_string();
    let settle = Instant::now();
    while !processes_mentioning(&tmp_text).is_empty() && settle.elapsed().as_secs() < 10 {
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(processes_mentioning(&tmp_text), Vec::<String>::new());
    assert_eq!(std::fs::read_dir(&tmp).unwrap().count(), 0);
    // SIGTERM while the helper draws: both end, the temporary copy is removed.
    let child = splinefig(d, &["diff", "forms.pdf", "hello.pdf"])
        .env("TMPDIR", &tmp)
        .spawn()
        .unwrap();
    let start = Instant::now();
    while processes_mentioning(&tmp_text).is_empty() && start.elapsed().as_secs() < 30 {
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(
        !processes_mentioning(&tmp_text).is_empty(),
        "pdftoppm never started"
    );
    Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    let o = finish(child, Duration::from_secs(30), "a diff given SIGTERM");
    assert_ne!(o.status.code(), Some(0), "{}", stderr(&o));
    let settle = Instant::now();
    while !processes_mentioning(&tmp_text).is_empty() && settle.elapsed().as_secs() < 10 {
        std::thread::sleep(Duration::from_millis(100));
    }
    assert_eq!(processes_mentioning(&tmp_text), Vec::<String>::new());
    assert_eq!(std::fs::read_dir(&tmp).unwrap().count(), 0);
}

#[test]
fn names_are_shown_escaped_everywhere() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let red = b"\x1b]0;owned\x07x\xe2\x80\xae";
    // Golden review: pending names with OSC, BEL and a bidi override.
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy().to_string();
    std::fs::create_dir(d.join("g")).unwrap();
    let mut name = b"g/a".to_vec();
    name.extend_from_slice(red);
    let name = String::from_utf8(name).unwrap();
    for ext in [".png", ".png.new"] {
        let o = splinefig(
            d,
            &[
                "render",
                &seed,
                "-o",
                &format!("{name}{ext}"),
                "--format",
                "png",
                "--size",
                "80x60",
            ],
        )
        .output()
        .unwrap();
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
    let o = splinefig(d, &["golden", "--dir", "g", "review"])
        .output()
        .unwrap();
    let all = format!("{}{}", stdout(&o), stderr(&o));
    assert!(!all.contains('\u{1b}') && !all.contains('\u{7}') && !all.contains('\u{202e}'));
    assert!(all.contains("\\u{1b}]0;owned\\u{7}x\\u{202e}"), "{all}");
    // The page shows the name escaped too (not with the characters dropped).
    let o = splinefig(
        d,
        &["golden", "--dir", "g", "review", "--report", "page.html"],
    )
    .output()
    .unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let page = std::fs::read_to_string(d.join("page.html")).unwrap();
    assert!(page.contains("\\u{1b}]0;owned\\u{7}x\\u{202e}"), "page");
    assert!(!page.contains('\u{1b}') && !page.contains('\u{202e}'));
    // fit: group values and `# name:` names.
    let mut csv = b"x,y,g\n".to_vec();
    for i in 0..3 {
        csv.extend_from_slice(format!("{i},{},", i % 2).as_bytes());
        csv.extend_from_slice(red);
        csv.push(b'\n');
    }
    write(d, "group.csv", &csv);
    let mut named = b"# name: ".to_vec();
    named.extend_from_slice(red);
    named.extend_from_slice(b"\n0 0\n1 1\n2 0\n");
    write(d, "named.csv", &named);
    for args in [
        &["fit", "group.csv", "--group", "g", "--delimiter", "comma"][..],
        &["fit", "named.csv"][..],
        &["explain", "named.csv"][..],
    ] {
        let o = splinefig(d, args).output().unwrap();
        assert_eq!(code(&o), 0, "{args:?}: {}", stderr(&o));
        let all = format!("{}{}", stdout(&o), stderr(&o));
        assert!(
            !all.contains('\u{1b}') && !all.contains('\u{202e}'),
            "{args:?}"
        );
        if args[0] == "fit" {
            assert!(all.contains("\\u{202e}"), "{args:?}: {all}");
        }
    }
    // clap's errors: a value with an escape sequence is shown escaped, not stripped.
    let o = splinefig(d, &["fit", "--bc", "a\u{1b}[31mb", "x.csv"])
        .output()
        .unwrap();
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("'a\\u{1b}[31mb'"), "{}", stderr(&o));
}

#[test]
fn golden_commands_never_act_outside_their_folder() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy().to_string();
    let render = |out: &str, format: &str| {
        let o = splinefig(
            d,
            &[
                "render", &seed, "-o", out, "--format", format, "--size", "80x60",
            ],
        )
        .output()
        .unwrap();
        assert_eq!(code(&o), 0, "{out}: {}", stderr(&o));
    };
    std::fs::create_dir_all(d.join("g")).unwrap();
    std::fs::create_dir_all(d.join("outside")).unwrap();
    std::fs::create_dir_all(d.join("target")).unwrap();
    render("g/kept.png", "png");
    render("outside/victim.png", "png");
    std::os::unix::fs::symlink("../outside", d.join("g/sub")).unwrap();
    // An empty record removes nothing: it is refused.
    write(d, "target/golden-checked.txt", "\n");
    let prune = || {
        splinefig(d, &["golden", "--dir", "g", "prune", "--unused"])
            .env("CARGO_TARGET_DIR", d.join("target"))
            .output()
            .unwrap()
    };
    let o = prune();
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(d.join("g/kept.png").exists());
    // With a record, the goldens behind the folder link are not deleted from.
    write(d, "target/golden-checked.txt", "kept\n");
    let o = prune();
    assert!(d.join("outside/victim.png").exists(), "{}", stdout(&o));
    assert!(d.join("g/kept.png").exists());
    assert!(stdout(&o).contains("skipped"), "{}", stdout(&o));
    // A pending .svg.new that links outside is neither shown nor embedded.
    render("g/v.svg", "svg");
    write(
        d,
        "outside/secret.svg",
        svg(80, 60, r##"<rect width="80" height="60" fill="#123456"/>"##),
    );
    std::os::unix::fs::symlink("../outside/secret.svg", d.join("g/v.svg.new")).unwrap();
    let o = review_page(d);
    let page = std::fs::read_to_string(d.join("page.html")).unwrap_or_default();
    assert!(!page.contains("123456"), "{}", stderr(&o));
    use base64::Engine as _;
    let secret = std::fs::read(d.join("outside/secret.svg")).unwrap();
    let encoded = base64::engine::general_purpose::STANDARD.encode(&secret);
    assert!(!page.contains(&encoded[..40]));
    let o = splinefig(d, &["golden", "--dir", "g", "review"])
        .output()
        .unwrap();
    assert!(stdout(&o).contains("outside"), "{}", stdout(&o));
}

#[test]
fn vector_pendings_show_in_the_review() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy().to_string();
    std::fs::create_dir(d.join("g")).unwrap();
    for (out, size) in [
        ("g/v.svg", "80x60"),
        ("g/v.svg.new", "90x60"),
        ("g/p.pdf", "80x60"),
        ("g/p.pdf.new", "90x60"),
    ] {
        let format = if out.contains(".svg") { "svg" } else { "pdf" };
        let o = splinefig(
            d,
            &[
                "render", &seed, "-o", out, "--format", format, "--size", size,
            ],
        )
        .output()
        .unwrap();
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
    let o = review_page(d);
    let page = std::fs::read_to_string(d.join("page.html")).unwrap();
    assert!(page.contains("data:image/svg+xml"), "{}", stderr(&o));
    assert!(
        !page.contains("data:image/png;base64,PHN2Z"),
        "an SVG labelled PNG"
    );
    // The listing names both pendings.
    let o = splinefig(d, &["golden", "--dir", "g", "review"])
        .output()
        .unwrap();
    let listing = stdout(&o);
    assert!(listing.contains("v: size 80x60 -> 90x60"), "{listing}");
    assert!(listing.contains("p: size 80x60 -> 90x60"), "{listing}");
}
