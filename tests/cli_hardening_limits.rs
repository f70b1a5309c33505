//! Hostile inputs and options, second half: golden names, style files and flags, echoed
//! text, closed outputs, damaged fonts and vector outputs, huge names and markup, the end
//! conditions' memory, clap's errors. Each test is a case that once misbehaved.

use crate::common::hostile::{code, limited, sh, write};
use crate::common::*;

use std::process::Command;

#[cfg(unix)]
#[test]
fn golden_names_stay_inside_the_golden_folder() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("golden")).unwrap();
    std::fs::create_dir_all(d.join("outside")).unwrap();
    write(d, "outside/victim.png", b"precious");
    std::fs::copy(
        root().join("golden/render/seed_default.png"),
        d.join("outside/victim.png.new"),
    )
    .unwrap();
    std::os::unix::fs::symlink("../outside", d.join("golden/link")).unwrap();
    let o = run_in(d, &["golden", "accept", "link/victim"], None);
    assert_eq!(code(&o), 2);
    assert_eq!(
        std::fs::read(d.join("outside/victim.png")).unwrap(),
        b"precious"
    );
    let o = run_in(d, &["golden", "reject", "--all"], None);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(d.join("outside/victim.png.new").exists());
    for bad in ["/nonexistent", "outside/victim.png"] {
        let o = run_in(d, &["golden", "review", "--dir", bad], None);
        assert_eq!(code(&o), 2, "{bad}");
        assert!(stderr(&o).contains("--dir"), "{}", stderr(&o));
    }
}

#[test]
fn style_files_and_flags_share_their_validation() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    for (text, ok_expected) in [
        ("per-segment = 0\n", false),
        ("per-segment = 5000000\n", false),
        (
            "stroke-width = \"1.5pt\"\nmargin = \"5mm\"\nmarker-size = \"2mm\"\n",
            true,
        ),
        ("stroke-width = \"1.5 furlongs\"\n", false),
    ] {
        write(d, "s.toml", text.as_bytes());
        let o = run_in(
            d,
            &["render", &seed, "--style", "s.toml", "-o", "s.png"],
            None,
        );
        assert_eq!(code(&o) == 0, ok_expected, "{text}: {}", stderr(&o));
    }
    // Lengths in the file convert at the final resolution, a --dpi flag included.
    write(d, "s.toml", b"stroke-width = \"1in\"\n");
    ok(&run_in(
        d,
        &[
            "render", &seed, "--style", "s.toml", "--dpi", "50", "--width", "400", "--height",
            "300", "-o", "w.png",
        ],
        None,
    ));
    let o = run_in(
        d,
        &[
            "render", &seed, "--style", "s.toml", "--dpi", "1000", "--width", "400", "--height",
            "300", "-o", "w.png",
        ],
        None,
    );
    assert_eq!(code(&o), 2, "1in at 1000 dpi is wider than the image");
}

#[test]
fn echoed_text_is_short_and_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let digits = "7".repeat(1_000_000);
    write(d, "long.dat", format!("1 2\n3 {digits}x\n").as_bytes());
    let o = run_in(d, &["fit", "long.dat"], None);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).len() < 200, "{} bytes", stderr(&o).len());
    let o = run(&["sample", "examples/seed.csv", "--tolerance", "1e-300"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).len() < 200, "{}", stderr(&o));
    assert!(stderr(&o).contains("1e-300"), "{}", stderr(&o));
    // Classic Mac line ends are lines, and control characters never reach the terminal raw.
    write(d, "mac.dat", b"0 0\r1 1\r2 0\r");
    ok(&run_in(d, &["fit", "mac.dat"], None));
    write(d, "ctl.dat", b"0 0\n1 a\x1b[2Jb\n");
    let o = run_in(d, &["fit", "ctl.dat"], None);
    assert_eq!(code(&o), 2);
    assert!(!stderr(&o).contains('\x1b'), "{}", stderr(&o));
    assert!(stderr(&o).contains("\\u{1b}"), "{}", stderr(&o));
}

#[test]
fn io_errors_say_their_reason_once() {
    let o = run(&["fit", "no/such/file.csv"]);
    assert_eq!(code(&o), 2);
    let err = stderr(&o);
    assert_eq!(err.matches("No such file or directory").count(), 1, "{err}");
    assert!(err.contains("no/such/file.csv"), "{err}");
}

#[test]
fn stdout_on_dev_null_read_write_is_open_and_a_closed_pipe_is_quiet() {
    // Python's subprocess.DEVNULL opens /dev/null read-write: that is an open standard
    // output, for every command that prints.
    let dir = tempfile::tempdir().unwrap();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    for args in [
        vec!["fit", &*seed],
        vec!["sample", &*seed],
        vec!["style", "--default"],
        vec!["render", &*seed, "-o", "-"],
        vec!["explain", &*seed],
    ] {
        let o = sh(dir.path(), "exec 1<>/dev/null;", &args);
        assert_eq!(code(&o), 0, "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(
            err.lines().all(|l| l.starts_with("note:")),
            "{args:?}: {err}"
        );
    }
    let png = root().join("tests/data/diff/base.png");
    let p = png.to_string_lossy();
    let o = sh(dir.path(), "exec 1<>/dev/null;", &["diff", &p, &p]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(
        std::fs::read(root().join("examples/seed.csv"))
            .unwrap()
            .len(),
        100,
        "the input is untouched"
    );
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "\"{}\" sample \"{seed}\" --per-segment 1000 | head -1",
            env!("CARGO_BIN_EXE_splinefig")
        ))
        .output()
        .unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.lines().all(|l| l.starts_with("note:")), "{err}");
}

#[test]
fn damaged_or_special_fonts_are_refused_once_for_every_backend() {
    let dir = tempfile::tempdir().unwrap();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    let font = std::fs::read(root().join("src/text/fonts/DejaVuSans.ttf")).unwrap();
    for cut in [font.len() / 2, font.len() * 9 / 10, font.len() - 10] {
        std::fs::write(dir.path().join("cut.ttf"), &font[..cut]).unwrap();
        for ext in ["png", "svg", "pdf"] {
            let out = format!("f.{ext}");
            let o = run_in(
                dir.path(),
                &["render", &seed, "-o", &out, "--axes", "--font", "cut.ttf"],
                None,
            );
            assert_eq!(code(&o), 2, "{cut} {ext}: {}", stderr(&o));
            assert!(stderr(&o).contains("--font cut.ttf"), "{}", stderr(&o));
            assert!(!dir.path().join(&out).exists());
        }
    }
    #[cfg(unix)]
    for special in ["/dev/zero", "/dev/urandom"] {
        let o = limited(
            dir.path(),
            &["render", &seed, "-o", "f.png", "--font", special],
        );
        assert_eq!(code(&o), 2, "{}", stderr(&o));
        assert!(stderr(&o).contains("not a regular file"), "{}", stderr(&o));
        let o = limited(
            dir.path(),
            &["render", &seed, "-o", "f.png", "--style", special],
        );
        assert_eq!(code(&o), 2, "{}", stderr(&o));
        assert!(stderr(&o).contains("regular file"), "{}", stderr(&o));
    }
    #[cfg(unix)]
    {
        // A FIFO would block forever if it were opened.
        let fifo = dir.path().join("fifo");
        assert!(
            Command::new("mkfifo")
                .arg(&fifo)
                .status()
                .unwrap()
                .success()
        );
        for flag in ["--font", "--style"] {
            let o = sh(
                dir.path(),
                "ulimit -t 10;",
                &["render", &seed, "-o", "f.png", flag, "fifo"],
            );
            assert_eq!(code(&o), 2, "{flag}: {}", stderr(&o));
        }
    }
    // A style file over 1 MB is refused before it is read.
    let big = "# padding\n".repeat(120_000);
    write(dir.path(), "big.toml", big.as_bytes());
    let o = run_in(
        dir.path(),
        &["render", &seed, "-o", "f.png", "--style", "big.toml"],
        None,
    );
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("1048576"), "{}", stderr(&o));
}

#[test]
fn style_files_stop_at_the_first_error_and_check_types() {
    let dir = tempfile::tempdir().unwrap();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    let many: String = (0..10_000).map(|i| format!("key{i} = 1\n")).collect();
    write(dir.path(), "many.toml", many.as_bytes());
    let start = std::time::Instant::now();
    let o = run_in(
        dir.path(),
        &["render", &seed, "-o", "f.png", "--style", "many.toml"],
        None,
    );
    assert!(start.elapsed().as_secs() < 20, "bounded work");
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("many.toml:1: style file: unknown key `key0`"),
        "{}",
        stderr(&o)
    );
    for (text, want) in [
        (
            "title = [\"a\"]\n",
            "s.toml:1: style file: key title: expected a string",
        ),
        (
            "\ntitle = 5\n",
            "s.toml:2: style file: key title: expected a string",
        ),
        ("xlabel = 1.5\n", "s.toml:1: style file: key xlabel:"),
        ("font = \"missing.ttf\"\n", "s.toml:1: key font:"),
        ("size = \"1x1\"\n", "(set by s.toml:1: key size)"),
    ] {
        write(dir.path(), "s.toml", text.as_bytes());
        let o = run_in(
            dir.path(),
            &["render", &seed, "-o", "f.png", "--style", "s.toml"],
            None,
        );
        assert_eq!(code(&o), 2, "{text}");
        assert!(stderr(&o).contains(want), "{text}: {}", stderr(&o));
    }
    // Arrays stay accepted where the value is a list.
    write(dir.path(), "s.toml", b"xlim = [0, 5000]\ntitle = \"t\"\n");
    let o = run_in(
        dir.path(),
        &["render", &seed, "-o", "f.png", "--style", "s.toml"],
        None,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn huge_names_and_deep_markup_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let mut big = "N".repeat(1 << 20);
    big.push_str("\n0 0\n1 1\n2 0\n3 1\n");
    write(dir.path(), "big.dat", big.as_bytes());
    let mut deep = "^{".repeat(100_000);
    deep.push_str("\n0 0\n1 1\n2 0\n3 1\n");
    write(dir.path(), "deep.dat", deep.as_bytes());
    let mut groups = "a^{b}".repeat(20_000);
    groups.push_str("\n0 0\n1 1\n2 0\n3 1\n");
    write(dir.path(), "groups.dat", groups.as_bytes());
    for f in ["big.dat", "deep.dat", "groups.dat"] {
        let start = std::time::Instant::now();
        let o = limited(
            dir.path(),
            &["render", f, "-o", "f.png", "--axes", "--legend"],
        );
        assert_eq!(code(&o), 0, "{f}: {}", stderr(&o));
        assert!(start.elapsed().as_secs() < 20, "{f}: bounded work");
    }
    let o = run_in(dir.path(), &["fit", "big.dat", "--format", "json"], None);
    let json: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    let title = json["title"]
        .as_str()
        .or(json["curves"][0]["name"].as_str());
    if let Some(t) = title {
        assert!(t.chars().count() <= 100, "{}", t.len());
    }
}

#[test]
fn overlays_and_labels_on_huge_curves_are_thinned_with_a_note() {
    let dir = tempfile::tempdir().unwrap();
    // A random walk of 300 000 steps: more knots than pixels along it.
    let mut s = String::new();
    let (mut v, mut y) = (11u64, 0i64);
    for i in 0..300_000 {
        v = v
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        y += if (v >> 40) & 1 == 0 { 1 } else { -1 };
        s.push_str(&format!("{i} {y}\n"));
    }
    write(dir.path(), "walk.dat", s.as_bytes());
    for flags in [
        vec!["--curvature-comb"],
        vec!["--tangents", "--knots"],
        vec!["--labels", "index", "--marker", "circle"],
    ] {
        let mut args = vec!["render", "walk.dat", "-o", "f.png", "--aspect", "fill"];
        args.extend(&flags);
        let start = std::time::Instant::now();
        let o = limited(dir.path(), &args);
        assert_eq!(code(&o), 0, "{flags:?}: {}", stderr(&o));
        assert!(start.elapsed().as_secs() < 30, "{flags:?}: bounded work");
        let err = stderr(&o);
        if flags[0] == "--labels" {
            assert!(err.contains("point labels left out"), "{err}");
        } else {
            assert!(err.contains("overlays are drawn at every"), "{err}");
        }
    }
}

#[test]
fn every_end_condition_reserves_its_memory_fallibly() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::with_capacity(40 << 20);
    let mut v = 5u64;
    for _ in 0..3_000_000 {
        v = v
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s.push_str(&format!("{} {}\n", (v >> 40) % 1000, (v >> 20) % 1000));
    }
    write(dir.path(), "big.dat", s.as_bytes());
    for bc in [
        vec!["--bc", "periodic"],
        vec!["--bc", "not-a-knot"],
        vec![
            "--bc",
            "clamped",
            "--start-tangent",
            "1,0",
            "--end-tangent",
            "1,0",
        ],
    ] {
        for limit in [200_000, 250_000] {
            let mut args = vec!["fit", "big.dat", "--format", "csv"];
            args.extend(&bc);
            let o = sh(
                dir.path(),
                &format!("ulimit -v {limit}; exec >/dev/null;"),
                &args,
            );
            let c = code(&o);
            assert!(c == 0 || c == 2, "{bc:?} at {limit} KB: {c} {}", stderr(&o));
            if c == 2 {
                assert!(stderr(&o).contains("memory"), "{}", stderr(&o));
            }
        }
    }
}

#[test]
fn damaged_vector_outputs_are_not_up_to_date() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("d")).unwrap();
    std::fs::copy(root().join("examples/seed.csv"), dir.path().join("d/a.csv")).unwrap();
    for ext in ["svg", "pdf", "png"] {
        let o = run_in(
            dir.path(),
            &["batch", "d", "--out-dir", "o", "--format", ext, "-q"],
            None,
        );
        ok(&o);
        let out = dir.path().join(format!("o/a.{ext}"));
        let good = std::fs::read(&out).unwrap();
        // Intact: up to date.
        let o = run_in(
            dir.path(),
            &[
                "batch",
                "d",
                "--out-dir",
                "o",
                "--format",
                ext,
                "--skip-up-to-date",
            ],
            None,
        );
        assert!(
            stderr(&o).contains("0 rendered, 1 up to date"),
            "{}",
            stderr(&o)
        );
        for cut in [good.len() / 2, good.len() - 8, good.len() - 1] {
            let mut bad = good[..cut].to_vec();
            if ext == "pdf" {
                // A stretch lost from the middle: the end (with the source hash and %%EOF)
                // is intact, but the cross-reference table is not where the end says.
                let n = good.len();
                bad = [&good[..n / 3], &good[n * 2 / 3..]].concat();
            }
            if ext == "svg" && cut == good.len() - 1 {
                bad = [&b"<!-- x -->"[..], &good[good.len() / 2..]].concat();
            }
            std::fs::write(&out, &bad).unwrap();
            let o = run_in(
                dir.path(),
                &[
                    "batch",
                    "d",
                    "--out-dir",
                    "o",
                    "--format",
                    ext,
                    "--skip-up-to-date",
                ],
                None,
            );
            assert!(
                stderr(&o).contains("1 rendered, 0 up to date"),
                "{ext} cut at {cut}: {}",
                stderr(&o)
            );
            assert_eq!(std::fs::read(&out).unwrap(), good);
        }
    }
}

#[test]
fn windows_without_representable_ticks_and_outputs_without_a_format_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    for lim in [
        "--xlim=-1e308,1e308",
        "--xlim=0,5e-324",
        "--ylim=1,1.0000000000000002",
    ] {
        let o = run_in(
            dir.path(),
            &["render", &seed, "-o", "f.png", "--axes", lim],
            None,
        );
        assert_eq!(code(&o), 2, "{lim}: {}", stderr(&o));
        assert!(stderr(&o).contains("the window"), "{}", stderr(&o));
    }
    for name in ["noext", ".svg"] {
        let o = run_in(dir.path(), &["render", &seed, "-o", name], None);
        assert_eq!(code(&o), 2, "{name}: {}", stderr(&o));
        assert!(stderr(&o).contains("no output format"), "{}", stderr(&o));
        assert!(!dir.path().join(name).exists());
    }
    let o = run_in(
        dir.path(),
        &["render", &seed, "-o", "noext", "--format", "svg"],
        None,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = run_in(dir.path(), &["render", &seed, "-o", "/dev/null"], None);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}

#[test]
fn clap_errors_echo_short_escaped_values() {
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    let long = "^{".repeat(50_000);
    let o = run(&["render", &seed, "-o", "f.png", "--title", &long]);
    assert_eq!(code(&o), 2);
    let err = stderr(&o);
    assert!(err.len() < 1000, "{} bytes", err.len());
    assert!(err.contains("..."), "{err}");
    let o = run(&[
        "render",
        &seed,
        "-o",
        "f.png",
        "--dpi",
        "9\u{1b}]0;pwned\u{7}",
    ]);
    assert_eq!(code(&o), 2);
    assert!(
        !o.stderr.contains(&0x1b) && !o.stderr.contains(&0x07),
        "{}",
        stderr(&o)
    );
    // Help still prints as clap formats it.
    let o = run(&["render", "--help"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("--compression"));
    assert!(
        stdout(&o).contains("16384x16384"),
        "the cost of best is stated"
    );
}
