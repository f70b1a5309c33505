//! The `diff` command on pairs rendered by splinefig itself (tests/data/diff, 960x540:
//! the seed figure, the same re-encoded, moved by 2 px, every point moved by 0.3 px, a
//! different size, a transparent background), and `golden review|accept|reject`.

use crate::common::*;

const BASE: &str = "tests/data/diff/base.png";

fn pair(other: &str, extra: &[&str]) -> (i32, String, String) {
    let path = format!("tests/data/diff/{other}.png");
    let mut args = vec!["diff", BASE, path.as_str()];
    args.extend_from_slice(extra);
    let o = run(&args);
    (o.status.code().unwrap(), stdout(&o), stderr(&o))
}

fn json(other: &str, extra: &[&str]) -> (i32, serde_json::Value) {
    let mut args = vec!["--format", "json"];
    args.extend_from_slice(extra);
    let (code, out, err) = pair(other, &args);
    // Only a failing pair's verdict, repeated on stderr for callers that capture only it.
    assert!(err.lines().all(|l| l.starts_with("diff: ")), "{err}");
    assert_eq!(err.is_empty(), code == 0, "{err}");
    let mut v: serde_json::Value = serde_json::from_str(&out).unwrap();
    v["timing_ms"] = serde_json::Value::Null; // the only non-deterministic part
    (code, v)
}

#[test]
fn identical_files_answer_without_decoding() {
    let (code, v) = json("base_copy", &[]);
    assert_eq!(code, 0);
    assert_eq!(v["reason"], "identical-bytes");
    assert_eq!(v["diff_pixels"], 0);
    insta::assert_snapshot!("diff_identical", format!("{v:#}"));
}

#[test]
fn a_reencoded_figure_is_pixel_identical() {
    assert_ne!(
        std::fs::read(BASE).unwrap(),
        std::fs::read(root().join("tests/data/diff/base_reencoded.png")).unwrap()
    );
    let (code, v) = json("base_reencoded", &[]);
    assert_eq!(code, 0);
    assert_eq!(v["reason"], "identical-pixels");
    insta::assert_snapshot!("diff_reencoded", format!("{v:#}"));
}

#[test]
fn a_sub_pixel_shift_is_mostly_anti_aliasing() {
    let (code, v) = json("moved_0.3px", &[]);
    assert_eq!(code, 1);
    let (diff, aa) = (
        v["diff_pixels"].as_u64().unwrap(),
        v["aa_pixels"].as_u64().unwrap(),
    );
    assert!(diff <= 100, "{diff}");
    assert!(aa > 10 * diff.max(1), "{aa}");
    let (_, with_aa) = json("moved_0.3px", &["--include-aa"]);
    assert!(with_aa["diff_pixels"].as_u64().unwrap() >= 1000);
    assert_eq!(with_aa["aa_pixels"], 0);
    insta::assert_snapshot!("diff_moved_0_3px", format!("{v:#}"));
    // A budget lets it pass.
    assert_eq!(pair("moved_0.3px", &["--max-diff-pixels", "100"]).0, 0);
    assert_eq!(pair("moved_0.3px", &["--max-diff-ratio", "0.001"]).0, 0);
}

#[test]
fn a_two_pixel_move_differs_and_draws_a_diff_image() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("diff.png");
    let (code, v) = json("moved_2px", &["-o", out.to_str().unwrap()]);
    assert_eq!(code, 1);
    // 10 000 at 3840x2160 scaled by area to 960x540.
    assert!(v["diff_pixels"].as_u64().unwrap() >= 625, "{v}");
    assert_eq!(v["reason"], "pixels-differ");
    let img = image::open(&out).unwrap();
    assert_eq!((img.width(), img.height()), (960, 540));
    for (style, width) in [("mask", 960), ("side-by-side", 3 * 960)] {
        let p = dir.path().join(format!("{style}.png"));
        assert_eq!(
            pair(
                "moved_2px",
                &["-o", p.to_str().unwrap(), "--diff-style", style, "-q"]
            )
            .0,
            1
        );
        assert_eq!(image::open(&p).unwrap().width(), width);
    }
    let mut shown = v.clone();
    shown["diff_image"] = serde_json::Value::Null;
    insta::assert_snapshot!("diff_moved_2px", format!("{shown:#}"));
    // Ignoring the changed area passes.
    let b = v["bbox"].as_array().unwrap();
    let rect = format!("{}:{}-{}:{}", b[0], b[1], b[2], b[3]);
    assert_eq!(pair("moved_2px", &["--ignore", &rect]).0, 0);
}

#[test]
fn no_diff_image_is_written_for_equal_images() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("diff.png");
    assert_eq!(pair("base_reencoded", &["-o", out.to_str().unwrap()]).0, 0);
    assert!(!out.exists());
}

#[test]
fn sizes_must_match_unless_allowed() {
    let (code, v) = json("other_size", &[]);
    assert_eq!(code, 1);
    assert_eq!(v["reason"], "size-mismatch");
    let (code, v) = json("other_size", &["--allow-size-mismatch"]);
    assert_eq!(code, 1);
    // The extra column, and the few pixels the wider plot area moved.
    let n = v["diff_pixels"].as_u64().unwrap();
    assert!((540..1000).contains(&n), "{n}");
    let budget = n.to_string();
    assert_eq!(
        pair(
            "other_size",
            &["--allow-size-mismatch", "--max-diff-pixels", &budget]
        )
        .0,
        0
    );
    insta::assert_snapshot!("diff_size_mismatch", format!("{v:#}"));
}

#[test]
fn a_transparent_background_differs_from_white_over_the_checkerboard() {
    // pixelmatch's rule (the default): transparent is white.
    let (code, _) = json("transparent", &[]);
    assert_eq!(code, 0);
    let (code, v) = json("transparent", &["--alpha-background", "checkerboard"]);
    assert_eq!(code, 1);
    // Transparent over the checkerboard equals white on the light squares only.
    let ratio = v["diff_ratio"].as_f64().unwrap();
    assert!(ratio > 0.4 && ratio < 0.6, "{ratio}");
}

#[test]
fn errors_exit_2() {
    let o = run(&["diff", BASE, "no/such.png"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such.png"));
    let o = run(&["diff", BASE, "examples/seed.csv"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not an image"), "{}", stderr(&o));
    for bad in [
        vec!["--ignore", "1:2"],
        vec!["--threshold", "2"],
        vec!["--max-diff-ratio", "-1"],
    ] {
        let mut args = vec!["diff", BASE, "tests/data/diff/moved_2px.png"];
        args.extend(bad.iter().copied());
        assert_eq!(run(&args).status.code(), Some(2), "{bad:?}");
    }
    let o = run(&[
        "diff",
        BASE,
        "tests/data/diff/moved_2px.png",
        "--ignore-mask",
        "tests/data/diff/other_size.png",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn an_ignore_mask_skips_its_light_pixels() {
    let dir = tempfile::tempdir().unwrap();
    let mask = dir.path().join("mask.png");
    image::RgbaImage::from_pixel(960, 540, image::Rgba([255, 255, 255, 255]))
        .save(&mask)
        .unwrap();
    let (code, v) = json("moved_2px", &["--ignore-mask", mask.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert_eq!(v["ignored_pixels"], 960 * 540);
}

#[test]
fn golden_review_accept_and_reject() {
    let dir = tempfile::tempdir().unwrap();
    let g = dir.path();
    std::fs::create_dir_all(g.join("render")).unwrap();
    std::fs::copy(root().join(BASE), g.join("render/a.png")).unwrap();
    std::fs::copy(
        root().join("tests/data/diff/moved_2px.png"),
        g.join("render/a.png.new"),
    )
    .unwrap();
    std::fs::copy(root().join(BASE), g.join("render/b.png.new")).unwrap();
    let d = g.to_str().unwrap();
    let review = ok(&run(&["golden", "review", "--dir", d]));
    assert!(
        review.contains("render/a: ") && review.contains("perceptually"),
        "{review}"
    );
    assert!(review.contains("render/b: new golden, 960x540"), "{review}");
    ok(&run(&["golden", "accept", "render/a", "--dir", d]));
    assert_eq!(
        std::fs::read(g.join("render/a.png")).unwrap(),
        std::fs::read(root().join("tests/data/diff/moved_2px.png")).unwrap()
    );
    ok(&run(&["golden", "reject", "--all", "--dir", d]));
    assert!(!g.join("render/b.png.new").exists());
    assert!(ok(&run(&["golden", "review", "--dir", d])).contains("no pending goldens"));
    assert_eq!(
        run(&["golden", "accept", "render/zzz", "--dir", d])
            .status
            .code(),
        Some(2)
    );
}

/// pixelmatch 5.3 (node, threshold 0.1) was run once on these pairs; its counts are frozen
/// here so that CI needs no node: 1143 (2 px move), 8 (0.3 px shift), 1297 (0.3 px shift with
/// anti-aliasing included). Ours must stay within 0.5 %.
#[test]
fn counts_match_pixelmatch_measured_once() {
    for (other, extra, pixelmatch) in [
        ("moved_2px", vec![], 1143u64),
        ("moved_0.3px", vec![], 8),
        ("moved_0.3px", vec!["--include-aa"], 1297),
    ] {
        let (_, v) = json(other, &extra);
        let ours = v["diff_pixels"].as_u64().unwrap();
        let tolerance = (pixelmatch as f64 * 0.005).ceil() as u64;
        assert!(
            ours.abs_diff(pixelmatch) <= tolerance,
            "{other} {extra:?}: {ours} vs pixelmatch {pixelmatch}"
        );
    }
}

/// pixelmatch 5 (its Python port, `benches/peers/pixelmatch_fixtures.py`) on translucent
/// images, which it blends over white: its counts exactly, and our checkerboard on request.
#[test]
fn translucent_counts_are_pixelmatchs() {
    for (a, b, extra, pixelmatch) in [
        ("alpha_a", "alpha_b", vec![], 65u64),
        ("alpha_a", "alpha_b", vec!["--include-aa"], 65),
        ("alpha_a", "alpha_b", vec!["--threshold", "0.05"], 621),
        ("transparent_black", "opaque_white", vec![], 0),
        ("half_red", "half_blue", vec![], 3072),
        ("alpha_a", "opaque_white", vec![], 2522),
        ("base", "transparent", vec![], 0),
    ] {
        let ea = format!("tests/data/diff/{a}.png");
        let eb = format!("tests/data/diff/{b}.png");
        let mut args = vec!["diff", ea.as_str(), eb.as_str(), "--format", "json"];
        args.extend_from_slice(&extra);
        let o = run(&args);
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(
            v["diff_pixels"].as_u64(),
            Some(pixelmatch),
            "{a} {b} {extra:?}"
        );
    }
    // The checkerboard tells transparent from white: half its squares are grey.
    let o = run(&[
        "diff",
        "tests/data/diff/transparent_black.png",
        "tests/data/diff/opaque_white.png",
        "--alpha-background",
        "checkerboard",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["diff_pixels"].as_u64(), Some(64 * 48 / 2));
}

/// The diff image pixelmatch draws, pixel for pixel: default colours, its alpha, aaColor
/// and diffColor options, and diffMask.
#[test]
fn diff_images_are_pixelmatchs() {
    let dir = tempfile::tempdir().unwrap();
    for (a, b, extra, fixture) in [
        (
            "alpha_a",
            "alpha_b",
            vec!["--threshold", "0.05"],
            "pixelmatch_alpha_t005",
        ),
        (
            "base",
            "moved_0.3px",
            vec![
                "--alpha",
                "0.5",
                "--aa-color",
                "#00c000",
                "--diff-color",
                "#ff00ff",
            ],
            "pixelmatch_options",
        ),
        ("base", "moved_2px", vec!["--diff-mask"], "pixelmatch_mask"),
    ] {
        let out = dir.path().join(format!("{fixture}.png"));
        let ea = format!("tests/data/diff/{a}.png");
        let eb = format!("tests/data/diff/{b}.png");
        let mut args = vec![
            "diff",
            ea.as_str(),
            eb.as_str(),
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(&extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let ours = image::open(&out).unwrap().to_rgba8();
        let theirs = image::open(format!("tests/data/diff/{fixture}.png"))
            .unwrap()
            .to_rgba8();
        assert_eq!(ours.dimensions(), theirs.dimensions());
        let differ = ours
            .pixels()
            .zip(theirs.pixels())
            .filter(|(p, q)| p != q)
            .count();
        assert_eq!(differ, 0, "{fixture}: {differ} pixels unlike pixelmatch's");
    }
    // Darker pixels in their own colour only with --diff-color-alt (all red by default).
    let out = dir.path().join("alt.png");
    let o = run(&[
        "diff",
        "tests/data/diff/base.png",
        "tests/data/diff/moved_2px.png",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    let img = image::open(&out).unwrap().to_rgba8();
    assert!(!img.pixels().any(|p| p.0 == [0, 200, 0, 255]));
    run(&[
        "diff",
        "tests/data/diff/base.png",
        "tests/data/diff/moved_2px.png",
        "-o",
        out.to_str().unwrap(),
        "--diff-color-alt",
        "#00ff00",
    ]);
    let img = image::open(&out).unwrap().to_rgba8();
    let green = img.pixels().filter(|p| p.0 == [0, 255, 0, 255]).count();
    let red = img.pixels().filter(|p| p.0 == [255, 0, 0, 255]).count();
    assert!(
        green > 0 && red > 0 && green + red == 1143,
        "{green} + {red}"
    );
}

#[test]
fn a_size_mismatch_says_so_and_prints_no_uncomputed_numbers() {
    let o = run(&[
        "diff",
        "tests/data/diff/base.png",
        "tests/data/diff/other_size.png",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let text = stdout(&o);
    assert!(
        text.contains("size-mismatch") && text.contains("960x540") && text.contains("961x540"),
        "{text}"
    );
    assert!(
        !text.contains("rms") && !text.contains("psnr") && !text.contains("max channel"),
        "{text}"
    );
    let o = run(&[
        "diff",
        "tests/data/diff/base.png",
        "tests/data/diff/other_size.png",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["reason"], "size-mismatch");
    assert!(v["rms"].is_null() && v["max_channel_delta"].is_null() && v["psnr_db"].is_null());
}

#[test]
fn a_failing_pair_says_so_on_stderr_too() {
    let (code, _, err) = pair("moved_2px", &[]);
    assert_eq!(code, 1);
    assert!(
        err.contains("diff: tests/data/diff/base.png and tests/data/diff/moved_2px.png differ:"),
        "{err}"
    );
    let (code, _, err) = pair("moved_2px", &["--quiet"]);
    assert_eq!(code, 1);
    assert!(err.is_empty(), "--quiet prints nothing: {err}");
}

/// Folders that do not exist are named as missing, not called files or "not a folder".
#[test]
fn missing_folders_are_said_to_be_missing() {
    let dir = root().join("target/cli_diff_missing");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("approved")).unwrap();
    let o = run_in(
        &dir,
        &["diff", "nothere/", "new/", "--report", "r.html"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("nothere/ and new/ do not exist"), "{e}");
    assert!(!e.contains("are files"), "{e}");
    let o = run_in(&dir, &["diff", "approved", "new"], None);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("approved is a folder but new does not exist"),
        "{e}"
    );
}
