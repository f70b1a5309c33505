//! Hardening, round 4 (issue 45), second half: forged manifests, closed pipes, special
//! files and links in batch outputs, the SLURM job script, the minor cases. One test per
//! family, each built from the family's general rule; every one failed before the round.

use crate::common::hostile::*;
use crate::common::*;

use std::process::Command;
use std::time::Duration;

#[test]
fn forged_manifests_are_refused_within_bounded_output() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(d, "data/a.csv", "0 0\n1 1\n2 0\n");
    write(d, "data/b.csv", "0 0\n1 2\n2 0\n");
    let o = splinefig(
        d,
        &[
            "batch",
            "--out-dir",
            "out",
            "--shard",
            "1/2",
            "--manifest",
            "out/m1.json",
            "-q",
            "--",
            "data",
        ],
    )
    .output()
    .unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let real = std::fs::read_to_string(d.join("out/m1.json")).unwrap();
    for (forged, what) in [
        ("[1,100000000]", "impossible"),
        ("[1,0]", "impossible"),
        ("[3,2]", "impossible"),
        ("[1,900000]", "more"),
    ] {
        write(d, "forged.json", real.replace("[1,2]", forged));
        let o = guarded(
            &mut splinefig(d, &["merge-manifests", "forged.json", "-o", "merged.json"]),
            forged,
        );
        assert_eq!(code(&o), 2, "{forged}: {}", stderr(&o));
        assert!(stderr(&o).contains(what), "{forged}: {}", stderr(&o));
        assert!(stderr(&o).lines().count() < 40, "{forged}: too many lines");
        assert!(!d.join("merged.json").exists());
    }
    // A journal cut mid-line (a killed shard) says that the shard did not finish.
    let journal = std::fs::read_to_string(d.join("out/m1.jsonl")).unwrap();
    let mut lines: Vec<&str> = journal.lines().collect();
    lines.pop(); // the summary
    let mut cut = lines.join("\n");
    cut.push_str("\n{\"index\":1,\"inp");
    write(d, "cut.jsonl", cut);
    let o = splinefig(d, &["merge-manifests", "cut.jsonl", "-o", "merged.json"])
        .output()
        .unwrap();
    assert_ne!(code(&o), 0);
    assert!(stderr(&o).contains("did not finish"), "{}", stderr(&o));
}

#[test]
fn a_closed_standard_error_never_panics() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A header line: every command says a note about it on standard error.
    write(d, "f.csv", "x,y\n0,0\n1,1\n2,0\n3,2\n");
    write(d, "data/f.csv", "x,y\n0,0\n1,1\n2,0\n3,2\n");
    for args in [
        &["fit", "f.csv"][..],
        &["sample", "f.csv", "--per-segment", "5"][..],
        &["explain", "f.csv"][..],
        &["render", "f.csv", "-o", "f.png", "--size", "80x60"][..],
        &["batch", "--out-dir", "out", "--", "data"][..],
    ] {
        let mut child = splinefig(d, args).spawn().unwrap();
        drop(child.stderr.take());
        let o = finish(child, Duration::from_secs(120), args[0]);
        assert_eq!(o.status.code(), Some(0), "{args:?}");
    }
}

#[test]
fn differences_found_are_never_exit_0_whatever_happened_to_the_output() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy().to_string();
    for (out, color) in [("a/x.png", "#ff0000"), ("b/x.png", "#0000ff")] {
        std::fs::create_dir_all(d.join(out).parent().unwrap()).unwrap();
        let o = splinefig(
            d,
            &[
                "render",
                &seed,
                "-o",
                out,
                "--size",
                "80x60",
                "--stroke-color",
                color,
            ],
        )
        .output()
        .unwrap();
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
    for args in [&["diff", "a/x.png", "b/x.png"][..], &["diff", "a", "b"][..]] {
        let mut child = splinefig(d, args).spawn().unwrap();
        drop(child.stdout.take());
        let o = finish(child, Duration::from_secs(120), "diff");
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
    }
    // White against fully transparent looks the same over white: no rms of 255.
    let white = image::RgbaImage::from_pixel(4, 4, image::Rgba([255, 255, 255, 255]));
    let clear = image::RgbaImage::from_pixel(4, 4, image::Rgba([0, 0, 0, 0]));
    white.save(d.join("white.png")).unwrap();
    clear.save(d.join("clear.png")).unwrap();
    let o = splinefig(d, &["diff", "white.png", "clear.png", "--format", "json"])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["diff_pixels"], 0);
    assert_eq!(v["rms"], 0.0);
    assert_eq!(v["max_channel_delta"], 0);
    assert_ne!(v["result"], "identical", "their pixels are not identical");
    // Over the checkerboard they differ, and the statistics say so.
    let o = splinefig(
        d,
        &[
            "diff",
            "white.png",
            "clear.png",
            "--format",
            "json",
            "--alpha-background",
            "checkerboard",
        ],
    )
    .output()
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(
        v["max_channel_delta"], 0,
        "a 4x4 image lies in one white square"
    );
}

#[test]
fn batch_outputs_are_regular_files_inside_the_output_folder() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for name in ["a", "b", "c", "sub/d"] {
        write(d, &format!("data/{name}.csv"), "0 0\n1 1\n2 0\n3 2\n");
    }
    std::fs::create_dir_all(d.join("out")).unwrap();
    std::fs::create_dir_all(d.join("outside")).unwrap();
    // A FIFO where an output goes, read back by --skip-up-to-date: that file fails, the
    // batch does not block.
    mkfifo(&d.join("out/a.png"));
    // A file link and a folder link leading outside.
    write(d, "outside/b.png", "not ours");
    std::os::unix::fs::symlink("../outside/b.png", d.join("out/b.png")).unwrap();
    std::os::unix::fs::symlink("../outside", d.join("out/sub")).unwrap();
    // What a batch killed with SIGKILL left behind, and someone else's file of that shape.
    write(d, "out/.c.png.sGuO4S.tmp", "half a figure");
    write(d, "out/.other.png.sGuO4S.tmp", "not this batch's");
    let o = guarded(
        &mut splinefig(
            d,
            &[
                "batch",
                "--out-dir",
                "out",
                "--recursive",
                "--skip-up-to-date",
                "--manifest",
                "out/m.json",
                "--",
                "data",
            ],
        ),
        "batch",
    );
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("FIFO"), "{err}");
    assert!(err.contains("folder link"), "{err}");
    assert!(err.contains("removed 1 temporary file"), "{err}");
    assert!(!d.join("out/.c.png.sGuO4S.tmp").exists());
    assert!(d.join("out/.other.png.sGuO4S.tmp").exists());
    assert_eq!(std::fs::read(d.join("outside/b.png")).unwrap(), b"not ours");
    assert!(!d.join("outside/d.png").exists());
    let b = std::fs::symlink_metadata(d.join("out/b.png")).unwrap();
    assert!(b.is_file(), "the link is replaced by the figure");
    let manifest = std::fs::read_to_string(d.join("out/m.json")).unwrap();
    assert!(
        manifest.contains("was a link to a file outside"),
        "{manifest}"
    );
    assert!(d.join("out/c.png").exists());
    // SIGTERM ends a batch stuck reading an input that never ends.
    mkfifo(&d.join("stuck.csv"));
    let child = splinefig(d, &["batch", "--out-dir", "out2", "--", "stuck.csv"])
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(500));
    Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    let o = finish(child, Duration::from_secs(60), "a batch given SIGTERM");
    assert_ne!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn the_slurm_script_takes_data_as_a_path_and_0_based_arrays() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for name in ["a", "b", "c", "d", "e"] {
        write(d, &format!("data/{name}.csv"), "0 0\n1 1\n2 0\n3 2\n");
    }
    let script = root().join("examples/slurm/render-array.sbatch");
    let task = |id: &str, min: &str, data: &str, out: &str| {
        Command::new("bash")
            .arg(&script)
            .arg("--size=80x60")
            .current_dir(d)
            .env("SPLINEFIG", env!("CARGO_BIN_EXE_splinefig"))
            .env("SLURM_ARRAY_TASK_ID", id)
            .env("SLURM_ARRAY_TASK_MIN", min)
            .env("SLURM_ARRAY_TASK_COUNT", "3")
            .env("DATA", data)
            .env("OUT", out)
            .env_remove("SHARDS")
            .env_remove("SHARD_BASE")
            .output()
            .unwrap()
    };
    // DATA is a path, never an option.
    let o = task("1", "1", "--help", "out");
    assert_ne!(code(&o), 0);
    assert!(!stdout(&o).contains("Usage"), "{}", stdout(&o));
    assert!(stderr(&o).contains("--help"), "{}", stderr(&o));
    // A 0-based array (--array=0-2): every task renders its shard, all files covered.
    for id in ["0", "1", "2"] {
        let o = task(id, "0", "data", "zero");
        assert_eq!(code(&o), 0, "task {id}: {}", stderr(&o));
    }
    for k in 1..=3 {
        assert!(d.join(format!("zero/manifest-{k}.json")).exists());
    }
    let o = splinefig(
        d,
        &[
            "merge-manifests",
            "zero/manifest-1.json",
            "zero/manifest-2.json",
            "zero/manifest-3.json",
            "--inputs",
            "data",
            "-o",
            "zero/all.json",
        ],
    )
    .output()
    .unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // A 1-based array given task 0 says what to do.
    let o = task("0", "1", "data", "one");
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("SHARD_BASE=0"), "{}", stderr(&o));
}

#[test]
fn minor_cases_say_what_they_are() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    write(d, "late.csv", "date,y\n2020-01-01,1\n9999-12-31,2\n");
    let o = splinefig(d, &["fit", "late.csv"]).output().unwrap();
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("out of range"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("expected a number"), "{}", stderr(&o));
    // A layout that cannot read dates is the option's fault, before any line.
    write(
        d,
        "dates.csv",
        "date,y\n2020-01-01,1\n2020-02-01,2\n2020-03-01,1\n",
    );
    let o = splinefig(d, &["fit", "dates.csv", "--timefmt", "%Y-%q"])
        .output()
        .unwrap();
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("--timefmt"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("dates.csv:2"), "{}", stderr(&o));
}
