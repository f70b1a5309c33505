//! The `render` command, run as a user would.

use crate::common::*;

fn decode(bytes: &[u8]) -> image::RgbaImage {
    image::load_from_memory(bytes).expect("a PNG").to_rgba8()
}

#[test]
fn renders_the_seed_example_to_a_png_with_the_requested_size_and_dpi() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("seed.png");
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        out.to_str().unwrap(),
        "--dpi",
        "300",
    ]);
    ok(&o);
    let bytes = std::fs::read(&out).unwrap();
    let img = decode(&bytes);
    assert_eq!(img.dimensions(), (1600, 1200));
    let reader = png::Decoder::new(std::io::Cursor::new(&bytes))
        .read_info()
        .unwrap();
    let dims = reader.info().pixel_dims.unwrap();
    assert_eq!(dims.xppu, 11811); // 300 dpi in pixels per metre
    assert!(
        reader
            .info()
            .uncompressed_latin1_text
            .iter()
            .any(|t| t.keyword == "Software")
    );
    // Nothing else is left in the folder (no temporary files).
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn the_same_input_gives_byte_identical_pngs_and_stdout_matches() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
    for p in [&a, &b] {
        ok(&run(&[
            "render",
            "tests/data/blocks.txt",
            "-o",
            p.to_str().unwrap(),
            "--polygon",
        ]));
    }
    let bytes = std::fs::read(&a).unwrap();
    assert_eq!(bytes, std::fs::read(&b).unwrap());
    let o = run(&["render", "tests/data/blocks.txt", "-o", "-", "--polygon"]);
    assert!(o.status.success());
    assert_eq!(o.stdout, bytes);
}

#[test]
fn real_gnuplot_files_render() {
    let dir = tempfile::tempdir().unwrap();
    for (input, extra) in [
        ("tests/data/world.dat", vec![]),
        ("tests/data/hull.dat", vec![]),
        ("tests/data/hull.dat", vec!["--3d", "--view", "iso"]),
        (
            "tests/data/hull.dat",
            vec!["--3d", "--azimuth", "30", "--elevation", "-20"],
        ),
    ] {
        let out = dir.path().join("x.png");
        let mut args = vec!["render", input, "-o", out.to_str().unwrap()];
        args.extend(extra);
        ok(&run(&args));
        assert_eq!(
            decode(&std::fs::read(&out).unwrap()).dimensions(),
            (1600, 1200)
        );
    }
}

#[test]
fn transparent_backgrounds_are_kept() {
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--background",
        "transparent",
        "--width",
        "200",
        "--height",
        "150",
    ]);
    let img = decode(&o.stdout);
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0, 0]);
}

#[test]
fn a_failed_render_leaves_no_file_and_keeps_an_existing_one() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "x,y\n1,2\n3,oops\n").unwrap();
    let out = dir.path().join("out.png");
    let o = run(&["render", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!out.exists());
    std::fs::write(&out, b"previous").unwrap();
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        out.to_str().unwrap(),
        "--tolerance",
        "1e-12",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read(&out).unwrap(), b"previous");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        dir.path().join("no/such/dir/x.png").to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "a write error is an error like any other"
    );
    // The reason is printed once.
    let err = stderr(&o);
    assert_eq!(err.matches("does not exist").count(), 1, "{err}");
}

#[test]
fn render_help_is_stable() {
    insta::assert_snapshot!("render_help", ok(&run(&["render", "--help"])));
}

#[test]
fn bad_render_options_are_usage_errors_naming_the_flag() {
    let cases: &[(&str, &[&str])] = &[
        ("bad_colour", &["--stroke-color", "blurple"]),
        ("bad_hex_colour", &["--background", "#12345"]),
        ("bad_marker", &["--marker", "star"]),
        ("too_wide", &["--width", "40000"]),
        (
            "too_many_pixels",
            &["--width", "20000", "--height", "20000"],
        ),
        ("zero_height", &["--height", "0"]),
        ("negative_stroke", &["--stroke-width", "-1"]),
        ("huge_margin", &["--margin", "700"]),
        ("bad_xlim", &["--xlim", "5,5"]),
        ("xlim_one_number", &["--xlim", "5"]),
        ("bad_tolerance", &["--tolerance", "0"]),
        ("view_and_azimuth", &["--view", "xy", "--azimuth", "10"]),
    ];
    let mut report = String::new();
    for (case, extra) in cases {
        let mut args = vec!["render", "examples/seed.csv", "-o", "-"];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{case}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{case}: no partial output");
        let err = stderr(&o);
        let first = err.lines().next().unwrap_or_default();
        report.push_str(&format!("{case}: {first}\n"));
    }
    insta::assert_snapshot!("render_option_errors", report);
}

#[test]
fn sizes_and_lengths_take_units_at_the_dpi() {
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--size",
        "6inx4in",
        "--dpi",
        "100",
        "--stroke-width",
        "1.5pt",
        "--margin",
        "5mm",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = decode(&o.stdout);
    assert_eq!(img.dimensions(), (600, 400));
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--size",
        "16cmx12cm",
        "--dpi",
        "300",
    ]);
    assert_eq!(decode(&o.stdout).dimensions(), (1890, 1417));
    for bad in [
        vec!["--size", "16cm"],
        vec!["--stroke-width", "3furlongs"],
        vec!["--size", "10x10", "--width", "5"],
    ] {
        let mut args = vec!["render", "examples/seed.csv", "-o", "-"];
        args.extend(bad.iter().copied());
        assert_eq!(run(&args).status.code(), Some(2), "{bad:?}");
    }
}

#[test]
fn axes_titles_labels_overlays_and_legend_render() {
    let o = run(&[
        "render",
        "tests/data/blocks.txt",
        "-o",
        "-",
        "--axes",
        "--grid",
        "--title",
        "T",
        "--xlabel",
        "x",
        "--ylabel",
        "y",
        "--legend",
        "--labels",
        "coords",
        "--tangents",
        "--curvature-comb",
        "--knots",
        "--width",
        "800",
        "--height",
        "600",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(decode(&o.stdout).dimensions(), (800, 600));
}

#[test]
fn labels_can_come_from_a_named_column() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("l.csv"),
        "x,y,name\n0,0,start\n1,2,peak\n2,1,\n3,2.5,end\n",
    )
    .unwrap();
    let with = run_in(
        dir.path(),
        &[
            "render", "l.csv", "-o", "-", "--labels", "name", "--width", "300", "--height", "200",
        ],
        None,
    );
    let without = run_in(
        dir.path(),
        &[
            "render", "l.csv", "-o", "-", "--width", "300", "--height", "200",
        ],
        None,
    );
    assert!(with.status.success(), "{}", stderr(&with));
    assert_ne!(decode(&with.stdout), decode(&without.stdout));
    let o = run_in(
        dir.path(),
        &["render", "l.csv", "-o", "-", "--labels", "nope"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("no column named \"nope\""),
        "{}",
        stderr(&o)
    );
}

#[test]
fn completions_and_the_man_page_come_from_the_cli_itself() {
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let text = ok(&run(&["completions", shell]));
        for word in ["render", "merge-manifests", "output", "compression"] {
            assert!(text.contains(word), "{shell}: no {word}");
        }
    }
    // The bash script is valid bash.
    let script = ok(&run(&["completions", "bash"]));
    let check = std::process::Command::new("bash")
        .args(["-n", "-c", &script])
        .status()
        .unwrap();
    assert!(check.success(), "bash -n refuses the completion script");
    let man = ok(&run(&["man"]));
    assert!(
        man.starts_with(".ie") || man.starts_with(".TH"),
        "{}",
        &man[..80]
    );
    assert!(man.contains(".TH splinefig 1"));
    for sub in ["render", "batch", "diff", "completions"] {
        assert!(man.contains(sub), "the man page lacks {sub}");
    }
    let o = run(&["completions", "tcsh"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "an unknown shell is a usage error"
    );
}

#[test]
fn mistakes_get_messages_that_name_them() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("x.png");
    let out_s = out.to_str().unwrap();
    // A unit on one side only.
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        out_s,
        "--size",
        "16x12cm",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("gives a unit on one side only (12cm; 16 would be pixels)"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    // A missing folder is named, not the temporary file.
    let missing = d.path().join("nodir/x.png");
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        missing.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert!(err.contains("nodir does not exist"), "{err}");
    assert!(
        !err.contains(".x.png."),
        "the temporary file is named: {err}"
    );
    // Style keys and golden names: the closest one.
    let style = d.path().join("s.toml");
    std::fs::write(&style, "widht = 800\n").unwrap();
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        out_s,
        "--style",
        style.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o).contains("(did you mean `width`?)"),
        "{}",
        stderr(&o)
    );
    let golden = d.path().join("golden/render");
    std::fs::create_dir_all(&golden).unwrap();
    std::fs::copy(
        root().join("golden/render/seed_default.png"),
        golden.join("seed_default.png.new"),
    )
    .unwrap();
    let dir = d.path().join("golden");
    let dir = dir.to_str().unwrap();
    let o = run(&["golden", "accept", "render/seed_defalt", "--dir", dir]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("(did you mean `render/seed_default`?)"),
        "{}",
        stderr(&o)
    );
}
