//! Hostile inputs and options: bounded time and memory, outputs that never clobber what
//! they should not, one exit-code rule. Each test is a case that once misbehaved.

use crate::common::hostile::{code, limited, sh, write};
use crate::common::*;

use std::path::Path;

/// 40 small curves of 4 points each.
fn forty_curves() -> String {
    let mut s = String::new();
    let mut v = 7u64;
    for _ in 0..40 {
        for _ in 0..4 {
            v = v
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let (x, y) = ((v >> 40) % 100, (v >> 20) % 100);
            s.push_str(&format!("0.{x:02} 0.{y:02}\n"));
        }
        s.push('\n');
    }
    s
}

#[test]
fn arc_length_requests_with_absurd_tangents_finish_and_are_right() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "two.dat", b"0 0\n1 0\n");
    write(dir.path(), "five.dat", b"0 0\n1 1\n2 0\n3 1\n4 0\n");
    let o = run_in(
        dir.path(),
        &[
            "sample",
            "two.dat",
            "--bc",
            "clamped",
            "--start-tangent",
            "1e6,0",
            "--end-tangent",
            "1,1",
            "--arc-count",
            "3",
        ],
        None,
    );
    let out = ok(&o);
    assert_eq!(out.lines().count(), 4);
    let o = run_in(
        dir.path(),
        &[
            "sample",
            "five.dat",
            "--bc",
            "clamped",
            "--start-tangent",
            "1e4,0",
            "--end-tangent",
            "1e4,1e4",
            "--arc-count",
            "10",
        ],
        None,
    );
    assert_eq!(ok(&o).lines().count(), 11);
}

#[test]
fn a_tiny_tolerance_on_many_curves_is_refused_for_the_run_with_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "forty.dat", forty_curves().as_bytes());
    let o = limited(dir.path(), &["sample", "forty.dat", "--tolerance", "1e-13"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "no partial output");
    assert!(
        stderr(&o)
            .contains("more than 10000000 vertices (the limit of a run, all curves together)"),
        "{}",
        stderr(&o)
    );
    // The same for figures.
    let o = limited(
        dir.path(),
        &["render", "forty.dat", "--tolerance", "1e-9", "-o", "f.png"],
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(!dir.path().join("f.png").exists());
}

#[test]
fn explain_refuses_files_too_big_to_read() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = String::with_capacity(12_000_000);
    for i in 0..1_000_000u32 {
        text.push_str(&format!("{i} {}\n", i % 7));
    }
    write(dir.path(), "million.dat", text.as_bytes());
    let o = limited(dir.path(), &["explain", "million.dat"]);
    assert_eq!(code(&o), 2);
    assert!(o.stdout.is_empty());
    assert!(
        stderr(&o).contains("at most 10000 points"),
        "{}",
        stderr(&o)
    );
    let o = run(&["explain", "examples/seed.csv", "--per-segment", "10000"]);
    assert_eq!(code(&o), 0, "50 001 rows are allowed: {}", stderr(&o));
}

#[test]
fn lengths_and_texts_are_bounded_by_the_image() {
    let dir = tempfile::tempdir().unwrap();
    for size in ["16000", "1e9", "1e300"] {
        let o = limited(
            dir.path(),
            &[
                "render",
                &root().join("examples/seed.csv").to_string_lossy(),
                "--marker-size",
                size,
                "-o",
                "m.png",
            ],
        );
        assert_eq!(code(&o), 2, "{size}: {}", stderr(&o));
        assert!(stderr(&o).contains("--marker-size"), "{}", stderr(&o));
    }
    for (flag, value) in [("--stroke-width", "5000"), ("--font-size", "2000")] {
        let o = run(&["render", "examples/seed.csv", flag, value, "-o", "-"]);
        assert_eq!(code(&o), 2, "{flag}");
        assert!(stderr(&o).contains(flag), "{}", stderr(&o));
    }
    // A 50 MB title in a style file.
    let title = "T".repeat(50_000_000);
    write(
        dir.path(),
        "s.toml",
        format!("title = \"{title}\"\n").as_bytes(),
    );
    let seed = root().join("examples/seed.csv");
    let o = limited(
        dir.path(),
        &[
            "render",
            &seed.to_string_lossy(),
            "--style",
            "s.toml",
            "-o",
            "t.png",
        ],
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    // Refused before it is read: more than a style file may have.
    assert!(
        stderr(&o).contains("bytes is more than the 1048576 a style file may have"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).len() < 500);
    // 9 MB of names, with a legend: bounded, drawn.
    let mut names = String::new();
    for i in 0..25_000 {
        names.push_str(&format!(
            "# name: {}\n{i} 0\n{i} 1\n\n",
            "long name ".repeat(35)
        ));
    }
    write(dir.path(), "names.dat", names.as_bytes());
    let o = limited(
        dir.path(),
        &["render", "names.dat", "--legend", "-o", "n.png"],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // Big markers are drawn, not cached as sprites.
    let o = limited(
        dir.path(),
        &[
            "render",
            &seed.to_string_lossy(),
            "--marker-size",
            "1100",
            "-o",
            "big.png",
        ],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[cfg(unix)]
#[test]
fn symlink_loops_are_walked_once() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("data")).unwrap();
    write(d, "data/a.csv", b"0,0\n1,1\n2,0\n");
    std::os::unix::fs::symlink(".", d.join("data/self1")).unwrap();
    std::os::unix::fs::symlink(".", d.join("data/self2")).unwrap();
    std::os::unix::fs::symlink("..", d.join("data/up")).unwrap();
    let o = limited(
        d,
        &[
            "batch",
            "data",
            "--recursive",
            "--out-dir",
            "out",
            "--width",
            "200",
            "--height",
            "150",
        ],
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("1 rendered, 0 up to date, 0 failed"),
        "{}",
        stderr(&o)
    );
    // golden review: the same walk.
    std::fs::create_dir(d.join("golden")).unwrap();
    std::fs::copy(
        root().join("golden/render/seed_default.png"),
        d.join("golden/x.png.new"),
    )
    .unwrap();
    std::os::unix::fs::symlink(".", d.join("golden/loop")).unwrap();
    let o = limited(d, &["golden", "review", "--dir", "golden"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().count(), 1, "{}", stdout(&o));
}

#[cfg(unix)]
#[test]
fn outputs_go_through_symlinks_and_to_devices_without_replacing_them() {
    use std::os::unix::fs::{FileTypeExt, PermissionsExt};
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    // A symlink: its target is written, the link stays.
    std::fs::create_dir(d.join("real")).unwrap();
    std::os::unix::fs::symlink("real/fig.png", d.join("link.png")).unwrap();
    ok(&run_in(
        d,
        &[
            "render", &seed, "-o", "link.png", "--width", "200", "--height", "150",
        ],
        None,
    ));
    assert!(
        std::fs::symlink_metadata(d.join("link.png"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::read(d.join("real/fig.png"))
            .unwrap()
            .starts_with(b"\x89PNG")
    );
    // A device is written directly, never replaced; a full disk is an error.
    let o = run_in(d, &["render", &seed, "-o", "/dev/null"], None);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // So is standard output sent to /dev/null by the shell.
    let o = sh(d, "exec >/dev/null;", &["fit", &seed]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    if Path::new("/dev/full").exists() {
        let o = run_in(d, &["render", &seed, "-o", "/dev/full"], None);
        assert_eq!(code(&o), 2);
        assert!(stderr(&o).contains("/dev/full"), "{}", stderr(&o));
        assert!(
            std::fs::metadata("/dev/full")
                .unwrap()
                .file_type()
                .is_char_device()
        );
    }
    // Modes: 0666 less the umask for a new file, an existing file keeps its own.
    let o = sh(
        d,
        "umask 022;",
        &[
            "render", &seed, "-o", "new.png", "--width", "200", "--height", "150",
        ],
    );
    assert_eq!(code(&o), 0);
    let mode = |p: &str| std::fs::metadata(d.join(p)).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode("new.png"), 0o644);
    std::fs::set_permissions(d.join("new.png"), std::fs::Permissions::from_mode(0o600)).unwrap();
    let o = sh(d, "umask 022;", &["render", &seed, "-o", "new.png"]);
    assert_eq!(code(&o), 0);
    assert_eq!(mode("new.png"), 0o600);
}

#[test]
fn an_output_that_is_an_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(d, "data.csv", b"0,0\n1,1\n2,0\n");
    let o = run_in(d, &["render", "data.csv", "-o", "data.csv"], None);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("refusing to overwrite it"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        std::fs::read(d.join("data.csv")).unwrap(),
        b"0,0\n1,1\n2,0\n"
    );
    write(d, "s.toml", b"width = 100\n");
    let o = run_in(
        d,
        &["render", "data.csv", "--style", "s.toml", "-o", "./s.toml"],
        None,
    );
    assert_eq!(code(&o), 2);
    assert_eq!(std::fs::read(d.join("s.toml")).unwrap(), b"width = 100\n");
    // In a batch: a point file named x.png whose output is itself.
    write(d, "x.png", b"0 0\n1 1\n2 0\n");
    let o = run_in(d, &["batch", "x.png", "--out-dir", "."], None);
    assert_eq!(code(&o), 1);
    assert!(
        stderr(&o).contains("refusing to overwrite it"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read(d.join("x.png")).unwrap(), b"0 0\n1 1\n2 0\n");
    // diff -o onto one of the images.
    let base = root().join("tests/data/diff/base.png");
    let moved = root().join("tests/data/diff/moved_2px.png");
    std::fs::copy(&base, d.join("a.png")).unwrap();
    let o = run_in(
        d,
        &["diff", "a.png", &moved.to_string_lossy(), "-o", "a.png"],
        None,
    );
    assert_eq!(code(&o), 2);
    assert_eq!(
        std::fs::read(d.join("a.png")).unwrap(),
        std::fs::read(&base).unwrap()
    );
}

#[test]
fn skip_up_to_date_checks_what_the_output_was_made_from() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("data")).unwrap();
    write(d, "data/a.csv", b"0,0\n1,1\n2,0\n");
    let batch = |extra: &[&str]| {
        let mut args = vec!["batch", "data", "--out-dir", "out", "--skip-up-to-date"];
        args.extend_from_slice(extra);
        let o = run_in(d, &args, None);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        stderr(&o)
    };
    assert!(batch(&["--width", "200"]).contains("1 rendered, 0 up to date"));
    assert!(batch(&["--width", "200"]).contains("0 rendered, 1 up to date"));
    // Other options: out of date, although the output is newer than the input.
    assert!(batch(&["--width", "400"]).contains("1 rendered, 0 up to date"));
    let png = std::fs::read(d.join("out/a.png")).unwrap();
    assert_eq!(image::load_from_memory(&png).unwrap().width(), 400);
    // A damaged output newer than its input: re-rendered.
    std::fs::write(d.join("out/a.png"), &png[..png.len() / 2]).unwrap();
    assert!(batch(&["--width", "400"]).contains("1 rendered, 0 up to date"));
    std::fs::write(d.join("out/a.png"), b"garbage").unwrap();
    assert!(batch(&["--width", "400"]).contains("1 rendered, 0 up to date"));
    assert!(batch(&["--width", "400"]).contains("0 rendered, 1 up to date"));
}

#[test]
fn an_unwritable_manifest_is_one_more_failure_and_the_summary_is_printed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir(d.join("data")).unwrap();
    write(d, "data/a.csv", b"0,0\n1,1\n2,0\n");
    write(d, "data/bad.csv", b"0,0\n1,x\n");
    let o = run_in(
        d,
        &["batch", "data", "--out-dir", "out", "--manifest", "data"],
        None,
    );
    assert_eq!(code(&o), 1);
    let err = stderr(&o);
    assert!(err.contains("1 rendered, 0 up to date, 2 failed"), "{err}");
    assert!(err.contains("failed: data/bad.csv:2:3"), "{err}");
    assert!(err.contains("failed: manifest: data: is a folder"), "{err}");
}

#[test]
fn every_error_exits_2_and_only_differences_or_failed_files_exit_1() {
    // Limits refused in render, sample and flattening.
    for args in [
        vec![
            "render",
            "examples/seed.csv",
            "--tolerance",
            "1e-12",
            "-o",
            "-",
        ],
        vec!["sample", "examples/seed.csv", "--tolerance", "1e-12"],
        vec![
            "sample",
            "examples/seed.csv",
            "--per-segment",
            "1000000",
            "--arc-count",
            "2",
        ],
    ] {
        let o = run(&args);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
    let dir = tempfile::tempdir().unwrap();
    let base = root().join("tests/data/diff/base.png");
    let moved = root().join("tests/data/diff/moved_2px.png");
    let (base, moved) = (base.to_string_lossy(), moved.to_string_lossy());
    let o = run_in(
        dir.path(),
        &["diff", &base, &moved, "-o", "/nonexistent/x.png"],
        None,
    );
    assert_eq!(code(&o), 2, "a write error is not a difference");
    let o = run_in(dir.path(), &["diff", &base, &moved, "-o", "."], None);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is a folder"), "{}", stderr(&o));
    let o = run_in(dir.path(), &["diff", &base, &moved], None);
    assert_eq!(code(&o), 1);
}

/// A PNG of one IHDR (any size), one IDAT and an IEND, with valid CRCs.
fn png_with_header(w: u32, h: u32) -> Vec<u8> {
    let chunk = |kind: &[u8], body: &[u8]| {
        let mut c = (body.len() as u32).to_be_bytes().to_vec();
        c.extend_from_slice(kind);
        c.extend_from_slice(body);
        let mut hasher = crc32fast::Hasher::new();
        hasher.update(kind);
        hasher.update(body);
        c.extend_from_slice(&hasher.finalize().to_be_bytes());
        c
    };
    let mut ihdr = w.to_be_bytes().to_vec();
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]);
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(chunk(b"IHDR", &ihdr));
    png.extend(chunk(
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    ));
    png.extend(chunk(b"IEND", &[]));
    png
}

#[test]
fn identical_files_are_checked_before_they_are_called_identical() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let good = std::fs::read(root().join("tests/data/diff/base.png")).unwrap();
    write(d, "cut.png", &good[..good.len() / 2]);
    let o = run_in(d, &["diff", "cut.png", "cut.png"], None);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("truncated"), "{}", stderr(&o));
    write(d, "huge.png", png_with_header(1_000_000, 1_000_000));
    let o = limited(d, &["diff", "huge.png", "huge.png"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("beyond the limits"), "{}", stderr(&o));
    // Decoding refuses the header too (different files).
    write(d, "huge2.png", png_with_header(1_000_000, 999_999));
    let o = limited(d, &["diff", "huge.png", "huge2.png"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let o = run_in(
        d,
        &[
            "diff",
            &root().join("tests/data/diff/base.png").to_string_lossy(),
            &root()
                .join("tests/data/diff/base_copy.png")
                .to_string_lossy(),
        ],
        None,
    );
    assert_eq!(code(&o), 0);
}

#[test]
fn diff_images_obey_the_size_limits() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let img = |v: u8| {
        let mut buf = Vec::new();
        image::RgbaImage::from_pixel(11_000, 8, image::Rgba([v, v, v, 255]))
            .write_to(&mut std::io::Cursor::new(&mut buf), image::ImageFormat::Png)
            .unwrap();
        buf
    };
    write(d, "a.png", img(0));
    write(d, "b.png", img(255));
    let o = run_in(
        d,
        &[
            "diff",
            "a.png",
            "b.png",
            "--diff-style",
            "side-by-side",
            "-o",
            "d.png",
        ],
        None,
    );
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("33000x8"), "{}", stderr(&o));
    assert!(!d.join("d.png").exists());
    let o = run_in(d, &["diff", "a.png", "b.png", "-o", "d.png"], None);
    assert_eq!(code(&o), 1);
    assert!(d.join("d.png").exists());
}
