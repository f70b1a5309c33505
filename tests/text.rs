//! Text: kerning from the font, another font with DejaVu Sans as fallback, the missing-glyph
//! box and its one warning, the minus sign, the label markup and long titles.
//!
//! The font tests use fonts-droid-fallback (CJK) and fonts-liberation from Debian (.ci/run
//! installs them); without them they fail under CI and are skipped elsewhere.

use crate::common::*;

use std::path::{Path, PathBuf};

use crate::common::fit_file;
use splinefig::{
    FitOptions, ReadOptions, Style, scene::build_figure, text::DEFAULT_FONT, text::TextStyle,
};

const DROID: &str = "/usr/share/fonts/truetype/droid/DroidSansFallbackFull.ttf";
const LIBERATION: &str = "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf";

fn font_file(path: &str) -> Option<PathBuf> {
    let p = PathBuf::from(path);
    if p.exists() {
        return Some(p);
    }
    crate::common::skip(&format!(
        "{path} is not installed (apt-get install fonts-droid-fallback fonts-liberation)"
    ));
    None
}

/// The kerning of a string in DejaVu Sans from its `kern` table, in font units.
fn kern_table_sum(s: &str) -> f64 {
    let data = std::fs::read(root().join("src/text/fonts/DejaVuSans.ttf")).unwrap();
    let face = ttf_parser::Face::parse(&data, 0).unwrap();
    let kern = face.tables().kern.expect("DejaVu Sans has a kern table");
    let ids: Vec<_> = s.chars().map(|c| face.glyph_index(c).unwrap()).collect();
    ids.windows(2)
        .map(|w| {
            kern.subtables
                .into_iter()
                .filter(|t| t.horizontal && !t.variable)
                .find_map(|t| t.glyphs_kerning(w[0], w[1]))
                .map_or(0.0, f64::from)
        })
        .sum()
}

#[test]
fn kerning_makes_avav_narrower_by_the_fonts_pairs() {
    let ts = TextStyle::dejavu();
    let size = 2048.0; // DejaVu Sans has 2048 units per em: pixels are font units.
    let avav = ts.width_plain("AVAVAVAVAVAV", size);
    let blocks = ts.width_plain("AAAAAAVVVVVV", size);
    let expected = kern_table_sum("AAAAAAVVVVVV") - kern_table_sum("AVAVAVAVAVAV");
    assert!(expected > 100.0, "the font kerns A and V: {expected}");
    assert!(avav < blocks, "{avav} should be narrower than {blocks}");
    assert!(
        ((blocks - avav) - expected).abs() < 0.5,
        "narrower by {} font units, the kern table says {expected}",
        blocks - avav
    );
}

#[test]
fn scripts_are_smaller_and_raised_or_lowered() {
    let ts = TextStyle::dejavu();
    let t = ts.shape("x^2_i", 20.0);
    assert_eq!(t.glyphs.len(), 3);
    let (x, two, i) = (&t.glyphs[0], &t.glyphs[1], &t.glyphs[2]);
    assert_eq!(x.size, 20.0);
    assert!(two.size < 20.0 && two.rise > 0.0, "{two:?}");
    assert!(i.size < 20.0 && i.rise < 0.0, "{i:?}");
    assert_eq!(t.plain(), "x2i");
    // Greek letters and symbols are characters of the font, not "?".
    let g = ts.shape("\\alpha \\pm \\Delta", 20.0);
    assert_eq!(g.plain(), "α ± Δ");
    assert!(g.glyphs.iter().all(|g| g.id != 0));
}

#[test]
fn another_font_sets_the_text_and_dejavu_fills_in() {
    let (Some(droid), Some(liberation)) = (font_file(DROID), font_file(LIBERATION)) else {
        return;
    };
    let style = Style {
        font: Some(droid.clone()),
        ..Style::default()
    };
    let ts = TextStyle::from_style(&style).unwrap();
    let cjk = ts.shape("中文", 20.0);
    assert!(
        cjk.glyphs
            .iter()
            .all(|g| g.id != 0 && g.font != DEFAULT_FONT)
    );
    assert!(ts.warnings().is_empty());
    // A character neither font has: the box, and one warning however often it is used.
    let emoji = ts.shape("\u{1F642}\u{1F642}", 20.0);
    assert!(emoji.glyphs.iter().all(|g| g.id == 0));
    ts.shape("\u{1F642}", 20.0);
    assert_eq!(ts.warnings().len(), 1, "{:?}", ts.warnings());
    // Liberation Sans lacks the nabla; DejaVu Sans has it and fills in.
    let style = Style {
        font: Some(liberation),
        ..Style::default()
    };
    let ts = TextStyle::from_style(&style).unwrap();
    let t = ts.shape("a\\nabla", 20.0);
    assert!(t.glyphs[0].font != DEFAULT_FONT, "a from Liberation");
    assert!(t.glyphs[1].font == DEFAULT_FONT, "the nabla from DejaVu");
    assert!(t.glyphs.iter().all(|g| g.id != 0));
}

#[test]
fn a_cjk_title_renders_in_every_format_and_the_missing_glyph_is_warned_once() {
    let Some(droid) = font_file(DROID) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    for ext in ["png", "svg", "pdf"] {
        let out = dir.path().join(format!("t.{ext}"));
        let o = run(&[
            "render",
            "examples/seed.csv",
            "--axes",
            "--title",
            "样条曲线 \u{1F642} AV",
            "--xlabel",
            "x \u{1F642}",
            "--font",
            droid.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        let e = stderr(&o);
        assert!(o.status.success(), "{e}");
        assert_eq!(
            e.matches("no font has a glyph for").count(),
            1,
            "one warning for the emoji: {e}"
        );
        assert!(out.exists());
    }
    if Path::new("/usr/bin/pdftotext").exists() {
        let o = std::process::Command::new("pdftotext")
            .arg(dir.path().join("t.pdf"))
            .arg("-")
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(text.contains("样条曲线"), "{text}");
    }
}

#[test]
fn a_bad_font_file_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.ttf");
    std::fs::write(&bad, b"not a font").unwrap();
    let out = dir.path().join("x.png");
    let o = run(&[
        "render",
        "examples/seed.csv",
        "--axes",
        "--font",
        bad.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("not a TrueType or OpenType font"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    let o = run(&[
        "render",
        "examples/seed.csv",
        "--font",
        "/no/such/font.ttf",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot read it"), "{}", stderr(&o));
}

fn ticks(style: &Style) -> Vec<String> {
    let file = fit_file(
        &root().join("tests/data/negative.csv"),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap();
    let f = build_figure(&file, style, None).unwrap();
    let a = f.axes.unwrap();
    a.x_ticks
        .into_iter()
        .chain(a.y_ticks)
        .map(|(_, l)| l)
        .collect()
}

#[test]
fn tick_labels_use_the_minus_sign_unless_ascii_is_asked_for() {
    let style = Style {
        axes: true,
        ..Style::default()
    };
    let labels = ticks(&style);
    assert!(
        labels.iter().any(|l| l.starts_with('\u{2212}')),
        "{labels:?}"
    );
    assert!(!labels.iter().any(|l| l.contains('-')), "{labels:?}");
    let labels = ticks(&Style {
        ascii_minus: true,
        ..style
    });
    assert!(labels.iter().any(|l| l.starts_with('-')), "{labels:?}");
    assert!(!labels.iter().any(|l| l.contains('\u{2212}')), "{labels:?}");
}

#[test]
fn a_long_title_wraps_or_shrinks_and_is_never_cut_off() {
    let file = fit_file(
        &root().join("examples/seed.csv"),
        &ReadOptions::default(),
        FitOptions::default(),
    )
    .unwrap();
    let ts = TextStyle::dejavu();
    for (title, lines) in [
        ("Six points", 1),
        (
            "A title that is much too long for a figure only four hundred pixels wide",
            2,
        ),
        (
            "Averyveryverylongtitlewithoutanyspaceswhatsoeveratallhere",
            1,
        ),
    ] {
        let style = Style {
            axes: true,
            title: Some(title.into()),
            view: splinefig::view::ViewOptions {
                width: 400,
                height: 300,
                ..Default::default()
            },
            ..Style::default()
        };
        let f = build_figure(&file, &style, None).unwrap();
        let a = f.axes.unwrap();
        assert_eq!(a.title_lines.len(), lines, "{title}");
        for line in &a.title_lines {
            let w = ts.width(line, a.title_px);
            assert!(
                w <= 400.0 - 2.0 * style.view.margin + 1e-6,
                "{line}: {w} px"
            );
        }
        let joined = a.title_lines.join(" ");
        assert_eq!(joined, title, "nothing is dropped");
    }
}
