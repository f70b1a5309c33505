//! SVG and PDF output: the same figure as the PNG (rasterised by rsvg-convert and pdftoppm
//! and compared with our own diff), valid and compact SVG, deterministic files, searchable
//! PDF text, and the format chosen by extension or `--format`.
//!
//! The external tools come from librsvg2-bin and poppler-utils (.ci/run installs them).
//! Without them these tests fail under CI and are skipped (with a message) elsewhere.

use crate::common::*;

use std::path::{Path, PathBuf};
use std::process::Command;

use splinefig::{DiffOptions, compare, diff::decode_image};

/// True when `tool` runs; under CI a missing tool is a failure.
fn have(tool: &str) -> bool {
    let found = Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success() || !o.stderr.is_empty() || !o.stdout.is_empty());
    if !found {
        crate::common::skip(&format!(
            "{tool} is not installed (apt-get install librsvg2-bin poppler-utils)"
        ));
    }
    found
}

/// Renders `args` into `dir/name.{png,svg,pdf}`.
fn render_all(dir: &Path, name: &str, args: &[&str]) -> [PathBuf; 3] {
    ["png", "svg", "pdf"].map(|ext| {
        let out = dir.join(format!("{name}.{ext}"));
        let mut a = vec!["render"];
        a.extend_from_slice(args);
        let out_s = out.to_str().unwrap().to_string();
        a.push("-o");
        a.push(&out_s);
        ok(&run(&a));
        out
    })
}

fn decode(path: &Path) -> splinefig::Image {
    decode_image(&std::fs::read(path).unwrap(), path).unwrap()
}

/// The share of pixels that differ (yiq-aa-v1 at threshold 0.1).
fn differing(expected: &Path, actual: &Path) -> f64 {
    let c = compare(&decode(expected), &decode(actual), &DiffOptions::default());
    assert!(!c.size_mismatch, "{} has another size", actual.display());
    c.diff_pixels as f64 / c.total_pixels as f64
}

/// The cases: figures with axes, labels, a legend, overlays, clipping and every marker.
const CASES: &[(&str, &[&str])] = &[
    (
        "series_styles",
        &[
            "tests/data/layout/five_runs.dat",
            "--axes",
            "--legend",
            "--series-style",
            "auto",
            "--palette",
            "tableau10",
        ],
    ),
    (
        "log_minor_ticks",
        &[
            "tests/data/layout/decay.csv",
            "--axes",
            "--grid",
            "--yscale",
            "log",
            "--minor-ticks",
        ],
    ),
    (
        "box_and_halos",
        &[
            "tests/data/layout/trefoil.txt",
            "--3d",
            "--closed",
            "--axes",
            "--azimuth",
            "30",
            "--elevation",
            "70",
            "--marker",
            "none",
        ],
    ),
    (
        "axes_grid_labels",
        &[
            "examples/seed.csv",
            "--axes",
            "--grid",
            "--title",
            "The article's six points",
            "--xlabel",
            "x",
            "--ylabel",
            "y",
        ],
    ),
    (
        "legend",
        &["tests/data/reader/datasets.dat", "--legend", "--axes"],
    ),
    (
        "overlays",
        &[
            "examples/seed.csv",
            "--tangents",
            "--curvature-comb",
            "--knots",
            "--axes",
        ],
    ),
    (
        "point_labels",
        &["examples/seed.csv", "--labels", "index", "--polygon"],
    ),
    (
        "clipped_window",
        &[
            "examples/seed.csv",
            "--xlim",
            "2500,5000",
            "--ylim",
            "1500,2500",
            "--axes",
            "--polygon",
        ],
    ),
    (
        "markers_translucent",
        &[
            "tests/data/pentagon.csv",
            "--closed",
            "--marker",
            "diamond",
            "--mark-start",
            "cross",
            "--stroke-color",
            "#0072b280",
            "--marker-outline",
            "black",
        ],
    ),
];

fn small<'a>(args: &[&'a str]) -> Vec<&'a str> {
    let mut v = args.to_vec();
    v.extend_from_slice(&["--width", "600", "--height", "450"]);
    v
}

#[test]
fn svg_and_pdf_rasterise_to_the_png() {
    let (rsvg, poppler) = (have("rsvg-convert"), have("pdftoppm"));
    let dir = tempfile::tempdir().unwrap();
    let mut report = String::new();
    for (name, args) in CASES {
        let [png, svg, pdf] = render_all(dir.path(), name, &small(args));
        if rsvg {
            let out = dir.path().join(format!("{name}_svg.png"));
            let st = Command::new("rsvg-convert")
                .args(["--width", "600", "--height", "450", "-o"])
                .arg(&out)
                .arg(&svg)
                .status()
                .unwrap();
            assert!(st.success(), "rsvg-convert failed on {name}");
            let share = differing(&png, &out);
            report.push_str(&format!("{name} svg {:.4} %\n", share * 100.0));
            assert!(
                share <= 0.005,
                "{name}: SVG differs on {:.3} %",
                share * 100.0
            );
        }
        if poppler {
            // 600 px at 96 dpi is 450 pt: pdftoppm at 96 dpi gives the PNG's size.
            let stem = dir.path().join(format!("{name}_pdf"));
            let st = Command::new("pdftoppm")
                .args(["-png", "-r", "96", "-singlefile"])
                .arg(&pdf)
                .arg(&stem)
                .status()
                .unwrap();
            assert!(st.success(), "pdftoppm failed on {name}");
            let share = differing(&png, &stem.with_extension("png"));
            report.push_str(&format!("{name} pdf {:.4} %\n", share * 100.0));
            assert!(
                share <= 0.005,
                "{name}: PDF differs on {:.3} %",
                share * 100.0
            );
        }
    }
    println!("{report}");
}

#[test]
fn svg_is_valid_compact_and_uses_one_symbol_per_marker_kind() {
    let dir = tempfile::tempdir().unwrap();
    let [_, svg, _] = render_all(
        dir.path(),
        "seed",
        &[
            "examples/seed.csv",
            "--axes",
            "--title",
            "A & B <C>",
            "--mark-start",
            "square",
        ],
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("the SVG is well-formed XML");
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(root.attribute("viewBox"), Some("0 0 1600 1200"));
    assert_eq!(root.attribute("width"), Some("1200pt"));
    assert_eq!(root.attribute("version"), Some("1.1"));
    let symbols = doc
        .descendants()
        .filter(|n| n.has_tag_name("symbol"))
        .count();
    assert_eq!(symbols, 2, "a circle and the square of the start");
    let marker_uses = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("use")
                && n.attribute(("http://www.w3.org/1999/xlink", "href"))
                    .is_some_and(|h| h.starts_with("#m"))
        })
        .count();
    assert_eq!(marker_uses, 6, "one use per point");
    // Coordinates to 0.01 px at most.
    let numbers = text
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter(|s| s.contains('.'));
    for n in numbers {
        let decimals = n.rsplit('.').next().unwrap().len();
        assert!(
            decimals <= 6,
            "{n}: too many decimals (matrix coefficients have 6, coordinates 2)"
        );
    }
    // 10 000 markers: one symbol, 10 000 short uses, no repeated path bodies.
    let mut csv = String::from("x,y\n");
    for i in 0..10_000 {
        let t = f64::from(i) * 0.01;
        csv.push_str(&format!("{},{}\n", t.cos() * t, t.sin() * t));
    }
    std::fs::write(dir.path().join("spiral.csv"), csv).unwrap();
    let out = dir.path().join("spiral.svg");
    ok(&run_in(
        dir.path(),
        &[
            "render",
            "spiral.csv",
            "-o",
            "spiral.svg",
            "--marker",
            "circle",
        ],
        None,
    ));
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.matches("<symbol").count(), 1);
    assert_eq!(text.matches("<use xlink:href=\"#m0\"").count(), 10_000);
    assert!(
        text.len() < 2_000_000,
        "10 000 markers in {} bytes",
        text.len()
    );
}

#[test]
fn vector_files_are_byte_identical_on_every_run() {
    let dir = tempfile::tempdir().unwrap();
    let args = small(CASES[0].1);
    let first = render_all(dir.path(), "a", &args);
    let second = render_all(dir.path(), "b", &args);
    for (a, b) in first.iter().zip(&second) {
        assert_eq!(
            std::fs::read(a).unwrap(),
            std::fs::read(b).unwrap(),
            "{}",
            a.display()
        );
    }
}

#[test]
fn pdf_text_is_selectable_and_searchable() {
    if !have("pdftotext") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let axes = CASES.iter().find(|c| c.0 == "axes_grid_labels").unwrap().1;
    let [_, _, pdf] = render_all(dir.path(), "t", axes);
    let o = Command::new("pdftotext")
        .arg(&pdf)
        .arg("-")
        .output()
        .unwrap();
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for word in ["The article's six points", "3000", "2500", "5000"] {
        assert!(
            text.contains(word),
            "pdftotext did not find {word:?} in:\n{text}"
        );
    }
    let bytes = std::fs::read(&pdf).unwrap();
    assert!(bytes.starts_with(b"%PDF-"));
    assert!(
        bytes.windows(9).any(|w| w == b"FontFile2"),
        "the font is embedded"
    );
    assert!(
        !bytes.windows(12).any(|w| w == b"CreationDate"),
        "no timestamp"
    );
}

#[test]
fn the_format_comes_from_the_extension_or_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_str().unwrap();
    for (out, magic) in [
        ("a.PNG", &b"\x89PNG"[..]),
        ("a.Svg", &b"<?xml"[..]),
        ("a.pdf", &b"%PDF"[..]),
    ] {
        ok(&run_in(d, &["render", seed, "-o", out], None));
        assert!(
            std::fs::read(d.join(out)).unwrap().starts_with(magic),
            "{out}"
        );
    }
    // --format wins over the extension.
    ok(&run_in(
        d,
        &["render", seed, "-o", "fig.png", "--format", "svg"],
        None,
    ));
    assert!(
        std::fs::read(d.join("fig.png"))
            .unwrap()
            .starts_with(b"<?xml")
    );
    // Standard output: PNG unless a format is given.
    let o = run_in(d, &["render", seed, "-o", "-", "--format", "pdf"], None);
    assert!(o.status.success() && o.stdout.starts_with(b"%PDF"));
    let o = run_in(d, &["render", seed, "-o", "-"], None);
    assert!(o.status.success() && o.stdout.starts_with(b"\x89PNG"));
    // Another extension is a usage error that names the supported ones, and writes nothing.
    let o = run_in(d, &["render", seed, "-o", "fig.jpg"], None);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains(".jpg") && e.contains(".png, .svg or .pdf"),
        "{e}"
    );
    assert!(!d.join("fig.jpg").exists());
}

#[test]
fn batch_writes_svg_and_pdf_and_skips_what_is_up_to_date() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("in")).unwrap();
    for n in ["a", "b"] {
        std::fs::copy(
            root().join("examples/seed.csv"),
            d.join(format!("in/{n}.csv")),
        )
        .unwrap();
    }
    for (format, magic) in [("svg", &b"<?xml"[..]), ("pdf", &b"%PDF"[..])] {
        let out = format!("out_{format}");
        ok(&run_in(
            d,
            &[
                "batch",
                "in",
                "--out-dir",
                &out,
                "--format",
                format,
                "--quiet",
            ],
            None,
        ));
        for n in ["a", "b"] {
            let p = d.join(format!("{out}/{n}.{format}"));
            assert!(
                std::fs::read(&p).unwrap().starts_with(magic),
                "{}",
                p.display()
            );
        }
        let o = run_in(
            d,
            &[
                "batch",
                "in",
                "--out-dir",
                &out,
                "--format",
                format,
                "--skip-up-to-date",
            ],
            None,
        );
        let text = format!("{}{}", stdout(&o), stderr(&o));
        assert!(o.status.success(), "{text}");
        assert!(
            text.contains("0 rendered, 2 up to date"),
            "{format}: {text}"
        );
    }
}

/// `svg` with its `@font-face { ... }` rules taken out.
fn without_font_faces(svg: &str) -> String {
    let mut out = String::new();
    let mut rest = svg;
    while let Some(at) = rest.find("@font-face{") {
        out.push_str(&rest[..at]);
        rest = &rest[at + rest[at..].find('}').unwrap() + 1..];
    }
    out.push_str(rest);
    out
}

/// `--svg-text text` embeds the subset of the font it names (@font-face, a data URI with a
/// cmap), so a browser draws the PNG's glyphs at the PNG's positions. The font in
/// tests/data/fonts is installed nowhere: without the rule the browser falls back to
/// another family, which the same comparison catches.
#[test]
fn svg_text_embeds_its_font_and_a_browser_draws_the_png() {
    let Some(browser) = chromium() else {
        return;
    };
    let d = tempfile::tempdir().unwrap();
    let font = root().join("tests/data/fonts/SplinefigTestSerif.ttf");
    let font = font.to_str().unwrap();
    let args = [
        "examples/seed.csv",
        "--axes",
        "--grid",
        "--title",
        "Seed curve (m s^{-2})",
        "--legend",
        "--name",
        "Run A",
        "--font",
        font,
        "--svg-text",
        "text",
    ];
    let [png, svg, _] = render_all(d.path(), "font", &args);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains(r#"@font-face{font-family:"Splinefig Test Serif";"#),
        "no @font-face for the font"
    );
    assert!(text.contains("src:url(data:font/ttf;base64,"));
    // The same document without its @font-face rules.
    let bare = d.path().join("bare.svg");
    std::fs::write(&bare, without_font_faces(&text)).unwrap();
    let shot = |page: &Path, name: &str| {
        let out = d.path().join(name);
        let arg = format!("--screenshot={}", out.display());
        headless(
            &browser,
            &[
                &arg,
                "--window-size=1600,1200",
                "--force-device-scale-factor=1",
            ],
            page,
        );
        out
    };
    let with_font = differing(&png, &shot(&svg, "with.png"));
    let without = differing(&png, &shot(&bare, "without.png"));
    // Measured: 0.026 % with the font, 0.096 % falling back to DejaVu Sans.
    assert!(with_font < 0.0006, "{:.4} % differ", 100.0 * with_font);
    assert!(
        without > 2.0 * with_font,
        "the fallback looks the same: {:.4} % against {:.4} %",
        100.0 * without,
        100.0 * with_font
    );
}

/// Our own SVG comparison (resvg) reads the `@font-face` rules too: a `--svg-text text`
/// figure in a font installed nowhere, with `$...$` italics, draws as its PNG does.
#[test]
fn svg_comparison_draws_text_in_the_fonts_the_svg_embeds() {
    let d = tempfile::tempdir().unwrap();
    let font = root().join("tests/data/fonts/SplinefigTestSerif.ttf");
    let args = [
        "examples/seed.csv",
        "--axes",
        "--title",
        "Seed of $f(t)$",
        "--font",
        font.to_str().unwrap(),
        "--svg-text",
        "text",
    ];
    let [png, svg, _] = render_all(d.path(), "fonts", &args);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("font-style:italic"),
        "no italic face for $f(t)$"
    );
    let bare = d.path().join("bare.svg");
    std::fs::write(&bare, without_font_faces(&text)).unwrap();
    let count = |other: &Path| -> u64 {
        let o = run(&["diff", png.to_str().unwrap(), other.to_str().unwrap()]);
        let err = stderr(&o);
        if o.status.code() == Some(0) {
            return 0;
        }
        assert_eq!(o.status.code(), Some(1), "{err}");
        let n = err.split(" differ: ").nth(1).unwrap();
        n.split(' ').next().unwrap().parse().unwrap()
    };
    let with_faces = count(&svg);
    let without = count(&bare);
    // Measured: 6 pixels with the faces (the glyph-path SVG gives the same 6), 477 with
    // DejaVu Sans in their place.
    assert!(with_faces <= 60, "{with_faces} pixels differ");
    assert!(
        without > 4 * with_faces.max(10),
        "{without} against {with_faces}"
    );
}
