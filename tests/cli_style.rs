//! Style files: `--style FILE.toml`, flags overriding it, and `splinefig style --default`.

use crate::common::*;

#[test]
fn the_default_style_prints_as_toml_that_reads_back() {
    let out = ok(&run(&["style", "--default"]));
    insta::assert_snapshot!("style_default", out);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("default.toml");
    std::fs::write(&path, &out).unwrap();
    // The default style file gives the same figure as no style file.
    let with = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--style",
        path.to_str().unwrap(),
    ]);
    let without = run(&["render", "examples/seed.csv", "-o", "-"]);
    assert!(with.status.success() && without.status.success());
    assert_eq!(with.stdout, without.stdout);
}

#[test]
fn a_style_file_sets_options_and_flags_override_it() {
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--style",
        "tests/data/styles/report.toml",
    ]);
    let img = image::load_from_memory(&ok_bytes(&o)).unwrap();
    assert_eq!((img.width(), img.height()), (400, 300));
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--style",
        "tests/data/styles/report.toml",
        "--width",
        "500",
    ]);
    let img = image::load_from_memory(&ok_bytes(&o)).unwrap();
    assert_eq!((img.width(), img.height()), (500, 300));
}

fn ok_bytes(o: &std::process::Output) -> Vec<u8> {
    assert!(o.status.success(), "{}", stderr(o));
    o.stdout.clone()
}

#[test]
fn bad_style_files_name_the_key_and_the_file() {
    let mut report = String::new();
    for name in ["unknown_key", "wrong_type"] {
        let path = format!("tests/data/styles/{name}.toml");
        let o = run(&["render", "examples/seed.csv", "-o", "-", "--style", &path]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        assert!(o.stdout.is_empty());
        report.push_str(&format!("{name}: {}", stderr(&o)));
    }
    assert!(report.contains("unknown key `colour`"));
    insta::assert_snapshot!("style_file_errors", report);
    let o = run(&[
        "render",
        "examples/seed.csv",
        "-o",
        "-",
        "--style",
        "no/such.toml",
    ]);
    assert_eq!(o.status.code(), Some(2));
}
