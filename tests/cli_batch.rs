//! The `batch` command: folders of point files to PNGs, nothing lost.

use crate::common::*;

use std::path::Path;

/// data/{a.csv, b.txt, bad.csv (bad number on line 7), empty.dat, sub/a.csv, notes.md}
fn data(dir: &Path) {
    let d = dir.join("data");
    std::fs::create_dir_all(d.join("sub")).unwrap();
    std::fs::copy(root().join("examples/seed.csv"), d.join("a.csv")).unwrap();
    std::fs::copy(root().join("tests/data/blocks.txt"), d.join("b.txt")).unwrap();
    std::fs::copy(root().join("tests/data/uneven.csv"), d.join("sub/a.csv")).unwrap();
    std::fs::write(d.join("bad.csv"), "x,y\n1,2\n3,4\n5,6\n7,8\n9,10\n11,x12\n").unwrap();
    std::fs::write(d.join("empty.dat"), "").unwrap();
    std::fs::write(d.join("notes.md"), "not a point file").unwrap();
}

fn files_under(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    fn walk(root: &Path, d: &Path, out: &mut Vec<String>) {
        for e in std::fs::read_dir(d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                out.push(
                    p.strip_prefix(root)
                        .unwrap()
                        .to_string_lossy()
                        .replace('\\', "/"),
                );
            }
        }
    }
    if dir.exists() {
        walk(dir, dir, &mut out);
    }
    out.sort();
    out
}

const SMALL: [&str; 4] = ["--width", "200", "--height", "150"];

fn batch(dir: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["batch", "data", "--recursive", "--out-dir", "out"];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    run_in(dir, &args, None)
}

#[test]
fn good_files_render_bad_ones_are_reported_and_the_manifest_lists_all() {
    let dir = tempfile::tempdir().unwrap();
    data(dir.path());
    let o = batch(dir.path(), &["--manifest", "manifest.json", "-j", "2"]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("3 rendered, 0 up to date, 2 failed"), "{err}");
    assert!(
        err.contains("failed: data/bad.csv:7:4: column 2 \"y\": expected a number, found \"x12\""),
        "{err}"
    );
    assert!(
        err.contains("failed: data/empty.dat: the file is empty"),
        "{err}"
    );
    // Same names in different folders do not collide; nothing partial is left.
    assert_eq!(
        files_under(&dir.path().join("out")),
        vec!["a.png", "b.png", "sub/a.png"]
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("manifest.json")).unwrap())
            .unwrap();
    let entries = m["entries"].as_array().unwrap();
    assert_eq!(entries.len(), 5);
    for e in entries {
        let keys = ["input", "output", "status", "error", "sha256", "ms"];
        assert!(keys.iter().all(|k| e.get(*k).is_some()), "{e}");
        if e["status"] == "rendered" {
            let bytes = std::fs::read(dir.path().join(e["output"].as_str().unwrap())).unwrap();
            assert_eq!(e["sha256"].as_str().unwrap().len(), 64);
            assert!(image::load_from_memory(&bytes).is_ok());
        } else {
            assert_eq!(e["status"], "failed");
            assert!(
                e["error"]
                    .as_str()
                    .unwrap()
                    .starts_with(e["input"].as_str().unwrap())
            );
        }
    }
}

#[test]
fn one_and_four_workers_give_byte_identical_pngs() {
    let dir = tempfile::tempdir().unwrap();
    data(dir.path());
    let read = |name: &str| -> Vec<(String, Vec<u8>)> {
        files_under(&dir.path().join(name))
            .into_iter()
            .map(|f| {
                let bytes = std::fs::read(dir.path().join(name).join(&f)).unwrap();
                (f, bytes)
            })
            .collect()
    };
    let mut a = vec![
        "batch",
        "data",
        "--recursive",
        "--out-dir",
        "one",
        "-j",
        "1",
    ];
    a.extend_from_slice(&SMALL);
    run_in(dir.path(), &a, None);
    let mut b = vec![
        "batch",
        "data",
        "--recursive",
        "--out-dir",
        "four",
        "-j",
        "4",
    ];
    b.extend_from_slice(&SMALL);
    run_in(dir.path(), &b, None);
    let (one, four) = (read("one"), read("four"));
    assert_eq!(one.len(), 3);
    assert_eq!(one, four);
}

#[test]
fn shards_partition_the_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("data");
    std::fs::create_dir_all(&d).unwrap();
    for i in 0..24 {
        std::fs::copy(
            root().join("examples/seed.csv"),
            d.join(format!("f{i}.csv")),
        )
        .unwrap();
    }
    let mut all: Vec<String> = Vec::new();
    for k in 1..=3 {
        let out = format!("shard{k}");
        let shard = format!("{k}/3");
        let mut args = vec![
            "batch",
            "data",
            "--out-dir",
            out.as_str(),
            "--shard",
            shard.as_str(),
            "-q",
        ];
        args.extend_from_slice(&SMALL);
        assert!(run_in(dir.path(), &args, None).status.success());
        let files = files_under(&dir.path().join(&out));
        assert!(
            !files.is_empty() && files.len() < 24,
            "shard {k}: {files:?}"
        );
        all.extend(files);
    }
    let n = all.len();
    all.sort();
    all.dedup();
    assert_eq!(n, 24, "no file in two shards");
    assert_eq!(all.len(), 24, "every file in some shard");
    assert_eq!(
        run_in(
            dir.path(),
            &["batch", "data", "--out-dir", "x", "--shard", "4/3"],
            None
        )
        .status
        .code(),
        Some(2)
    );
}

#[test]
fn skip_up_to_date_renders_only_what_changed() {
    let dir = tempfile::tempdir().unwrap();
    data(dir.path());
    std::fs::remove_file(dir.path().join("data/bad.csv")).unwrap();
    std::fs::remove_file(dir.path().join("data/empty.dat")).unwrap();
    assert!(batch(dir.path(), &[]).status.success());
    let o = batch(dir.path(), &["--skip-up-to-date"]);
    assert!(
        stderr(&o).contains("0 rendered, 3 up to date, 0 failed"),
        "{}",
        stderr(&o)
    );
    // Touch one input: it is newer than its output now.
    std::thread::sleep(std::time::Duration::from_millis(20));
    let f = std::fs::OpenOptions::new()
        .append(true)
        .open(dir.path().join("data/b.txt"))
        .unwrap();
    f.set_modified(std::time::SystemTime::now() + std::time::Duration::from_secs(5))
        .unwrap();
    let o = batch(dir.path(), &["--skip-up-to-date"]);
    assert!(
        stderr(&o).contains("1 rendered, 2 up to date, 0 failed"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn two_inputs_with_one_output_are_refused_before_rendering() {
    let dir = tempfile::tempdir().unwrap();
    data(dir.path());
    let o = run_in(
        dir.path(),
        &["batch", "data/a.csv", "data/sub/a.csv", "--out-dir", "out"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("would both write"), "{}", stderr(&o));
    assert!(!dir.path().join("out").exists());
    let o = run_in(
        dir.path(),
        &["batch", "nothing/here", "--out-dir", "out"],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn globs_select_files_relative_to_their_base() {
    let dir = tempfile::tempdir().unwrap();
    data(dir.path());
    let mut args = vec!["batch", "data/*.csv", "--out-dir", "out", "-q"];
    args.extend_from_slice(&SMALL);
    let o = run_in(dir.path(), &args, None);
    assert_eq!(o.status.code(), Some(1)); // bad.csv
    assert_eq!(files_under(&dir.path().join("out")), vec!["a.png"]);
}

#[test]
fn shared_axes_put_every_figure_in_one_window() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("data");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("small.csv"), "x,y\n0,0\n1,1\n2,0\n").unwrap();
    std::fs::write(d.join("large.csv"), "x,y\n0,0\n10,10\n20,0\n").unwrap();
    let mut args = vec![
        "batch",
        "data",
        "--out-dir",
        "out",
        "--shared-axes",
        "--marker",
        "none",
    ];
    args.extend_from_slice(&SMALL);
    assert!(run_in(dir.path(), &args, None).status.success());
    let inked_columns = |name: &str| {
        let img = image::open(dir.path().join("out").join(name))
            .unwrap()
            .to_rgba8();
        (0..img.width())
            .filter(|&x| (0..img.height()).any(|y| img.get_pixel(x, y).0 != [255, 255, 255, 255]))
            .count()
    };
    let (small, large) = (inked_columns("small.png"), inked_columns("large.png"));
    assert!(small * 5 < large, "small {small} vs large {large} columns");
}
