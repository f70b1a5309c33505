//! Batches split into shards: manifests written as the batch runs, `merge-manifests`, shared
//! axes across shards, and a batch stopped by the scheduler's SIGTERM.

use crate::common::*;

use std::path::Path;
use std::process::Output;

fn code(o: &Output) -> i32 {
    o.status.code().unwrap_or(-1)
}

/// data/ with `n` small point files in two subfolders.
fn tree(dir: &Path, n: usize) {
    for i in 0..n {
        let sub = dir.join(format!("data/s{}", i % 2));
        std::fs::create_dir_all(&sub).unwrap();
        let text: String = (0..6)
            .map(|j| format!("{j},{}\n", ((i * 7 + j * 3) % 11) as f64 / 3.0))
            .collect();
        std::fs::write(sub.join(format!("f{i:03}.csv")), text).unwrap();
    }
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap()
}

const SMALL: [&str; 4] = ["--width", "160", "--height", "120"];

fn shard(dir: &Path, k: u32, n: u32, extra: &[&str]) -> Output {
    let s = format!("{k}/{n}");
    let m = format!("out/manifest-{k}.json");
    let mut args = vec![
        "batch",
        "data",
        "--recursive",
        "--out-dir",
        "out",
        "--shard",
        &s,
        "--manifest",
        &m,
        "-q",
    ];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(extra);
    run_in(dir, &args, None)
}

#[test]
fn the_manifest_is_journalled_as_json_lines_and_then_written_as_json() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    tree(d, 12);
    assert_eq!(code(&shard(d, 1, 1, &[])), 0);
    let journal = std::fs::read_to_string(d.join("out/manifest-1.jsonl")).unwrap();
    let lines: Vec<serde_json::Value> = journal
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 14, "header, 12 entries, summary");
    assert_eq!(lines[0]["shard"], serde_json::json!([1, 1]));
    assert_eq!(lines[0]["files"], 12);
    assert_eq!(lines[0]["options_sha256"].as_str().unwrap().len(), 64);
    assert_eq!(lines[13]["summary"]["rendered"], 12);
    let m = json(&d.join("out/manifest-1.json"));
    let entries = m["entries"].as_array().unwrap();
    assert_eq!(entries.len(), 12);
    // The final JSON is in job order (sorted paths), whatever order the workers finished in.
    let rel: Vec<&str> = entries
        .iter()
        .map(|e| e["relative"].as_str().unwrap())
        .collect();
    let mut sorted = rel.clone();
    sorted.sort();
    assert_eq!(rel, sorted);
    assert_eq!(m["summary"]["rendered"], 12);
    assert_eq!(m["options_sha256"], lines[0]["options_sha256"]);

    // A .jsonl manifest is its own journal: no JSON beside it.
    let o = run_in(
        d,
        &[
            "batch",
            "data",
            "--recursive",
            "--out-dir",
            "o2",
            "--manifest",
            "m.jsonl",
            "-q",
        ],
        None,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(d.join("m.jsonl").exists() && !d.join("m.json").exists());
}

#[test]
fn merged_shards_cover_the_tree_once_and_equal_one_batch() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    tree(d, 30);
    for k in 1..=3 {
        assert_eq!(code(&shard(d, k, 3, &[])), 0);
    }
    let mut args = vec!["batch", "data", "--recursive", "--out-dir", "ref", "-q"];
    args.extend_from_slice(&SMALL);
    assert_eq!(code(&run_in(d, &args, None)), 0);
    for e in std::fs::read_dir(d.join("ref/s0")).unwrap().flatten() {
        let name = e.file_name();
        assert_eq!(
            std::fs::read(e.path()).unwrap(),
            std::fs::read(d.join("out/s0").join(&name)).unwrap()
        );
    }
    let merge = |extra: &[&str]| {
        let mut args = vec![
            "merge-manifests",
            "out/manifest-1.json",
            "out/manifest-2.json",
            "out/manifest-3.json",
        ];
        args.extend_from_slice(extra);
        run_in(d, &args, None)
    };
    let o = merge(&["--inputs", "data", "--recursive", "-o", "all.json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("3 shards, 30 files: 30 rendered, 0 up to date, 0 failed"),
        "{}",
        stderr(&o)
    );
    let m = json(&d.join("all.json"));
    assert_eq!(m["shards"], 3);
    assert_eq!(m["shard"], serde_json::Value::Null);
    assert_eq!(m["entries"].as_array().unwrap().len(), 30);
    // Standard output when no -o is given; the journals merge as well as the JSON files.
    let o = run_in(
        d,
        &[
            "merge-manifests",
            "out/manifest-1.jsonl",
            "out/manifest-2.jsonl",
            "out/manifest-3.jsonl",
        ],
        None,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["entries"], m["entries"]);

    // A file the shards never saw is listed as not covered: exit 2, nothing written.
    std::fs::write(d.join("data/s1/late.csv"), "0,0\n1,1\n2,0\n").unwrap();
    let o = merge(&["--inputs", "data", "--recursive", "-o", "late.json"]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("not covered: s1/late.csv"),
        "{}",
        stderr(&o)
    );
    assert!(!d.join("late.json").exists());
    // A missing shard.
    let o = run_in(d, &["merge-manifests", "out/manifest-1.json"], None);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("missing shards: 2/3, 3/3"),
        "{}",
        stderr(&o)
    );
}

fn merge_two(d: &Path) -> Output {
    run_in(
        d,
        &[
            "merge-manifests",
            "out/manifest-1.json",
            "out/manifest-2.json",
        ],
        None,
    )
}

#[test]
fn shards_made_with_other_options_or_n_do_not_fit_and_failures_exit_1() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    tree(d, 10);
    assert_eq!(code(&shard(d, 1, 2, &[])), 0);
    assert_eq!(code(&shard(d, 2, 2, &["--stroke-width", "5"])), 0);
    let o = merge_two(d);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("different options"), "{}", stderr(&o));
    // Different N.
    assert_eq!(code(&shard(d, 2, 3, &[])), 0);
    let o = merge_two(d);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("different N"), "{}", stderr(&o));
    // A failing file: the shards merge, the merged manifest is written, exit 1.
    assert_eq!(code(&shard(d, 2, 2, &[])), 0);
    let bad = (0..50)
        .map(|i| format!("s0/bad{i}.csv"))
        .find(|r| splinefig::batch::shard_of(r, 2) == 1)
        .unwrap();
    std::fs::write(d.join("data").join(&bad), "0,0\n1,x\n").unwrap();
    assert_eq!(code(&shard(d, 1, 2, &[])), 1);
    let o = run_in(
        d,
        &[
            "merge-manifests",
            "out/manifest-1.json",
            "out/manifest-2.json",
            "--inputs",
            "data",
            "--recursive",
            "-o",
            "all.json",
        ],
        None,
    );
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("shard 1/2 had failures"),
        "{}",
        stderr(&o)
    );
    assert_eq!(json(&d.join("all.json"))["summary"]["failed"], 1);
}

#[test]
fn shards_with_shared_axes_draw_the_window_of_the_whole_batch() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    tree(d, 8);
    // One file far away: a shard without it would draw a smaller window.
    std::fs::write(d.join("data/s0/far.csv"), "100,100\n101,102\n103,100\n").unwrap();
    for k in 1..=2 {
        assert_eq!(code(&shard(d, k, 2, &["--shared-axes", "--axes"])), 0);
    }
    let mut args = vec!["batch", "data", "--recursive", "--out-dir", "ref", "-q"];
    args.extend_from_slice(&SMALL);
    args.extend_from_slice(&["--shared-axes", "--axes"]);
    assert_eq!(code(&run_in(d, &args, None)), 0);
    for sub in ["s0", "s1"] {
        for e in std::fs::read_dir(d.join("ref").join(sub))
            .unwrap()
            .flatten()
        {
            assert_eq!(
                std::fs::read(e.path()).unwrap(),
                std::fs::read(d.join("out").join(sub).join(e.file_name())).unwrap(),
                "{}",
                e.path().display()
            );
        }
    }
}

#[cfg(unix)]
#[test]
fn sigterm_stops_a_batch_cleanly_and_skip_up_to_date_resumes_it() {
    use std::process::{Command, Stdio};
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    tree(d, 120);
    // Big figures on one worker: long enough to be stopped after its first figures.
    let args = [
        "batch",
        "data",
        "--recursive",
        "--out-dir",
        "out",
        "--manifest",
        "out/m.json",
        "-j",
        "1",
        "--width",
        "2000",
        "--height",
        "2000",
    ];
    let child = Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .args(args)
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let journal = d.join("out/m.jsonl");
    let start = std::time::Instant::now();
    while std::fs::read_to_string(&journal)
        .map(|t| t.matches("\"status\":\"rendered\"").count())
        .unwrap_or(0)
        < 3
    {
        assert!(start.elapsed().as_secs() < 60, "nothing rendered in 60 s");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(code(&o), 1);
    assert!(
        stderr(&o).contains("interrupted: finished files were kept"),
        "{}",
        stderr(&o)
    );
    let m = json(&d.join("out/m.json"));
    let done = m["summary"]["rendered"].as_u64().unwrap();
    assert!((3..120).contains(&done), "{done}");
    assert_eq!(m["summary"]["failed"].as_u64().unwrap(), 120 - done);
    let mut tmp = Vec::new();
    for sub in ["s0", "s1"] {
        let Ok(files) = std::fs::read_dir(d.join("out").join(sub)) else {
            continue;
        };
        for e in files.flatten() {
            if e.path().extension().is_some_and(|x| x == "tmp") {
                tmp.push(e.path());
            }
        }
    }
    assert!(tmp.is_empty(), "temporary files left: {tmp:?}");
    let mut again = args.to_vec();
    again.push("--skip-up-to-date");
    let o = run_in(d, &again, None);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let m = json(&d.join("out/m.json"));
    assert_eq!(m["summary"]["up_to_date"].as_u64().unwrap(), done);
    assert_eq!(m["summary"]["rendered"].as_u64().unwrap(), 120 - done);
}
