//! Folder suites and the files a run reads, under hostile layouts: nothing a user owns is
//! overwritten, deleted, read through a link that leaves its folder, or lost silently.
//! Each test is a case that once misbehaved.

use crate::common::*;

use std::path::Path;

fn code(o: &std::process::Output) -> i32 {
    o.status
        .code()
        .unwrap_or_else(|| panic!("killed by a signal: {}", stderr(o)))
}

/// Two PNGs of the same size that differ in a few hundred pixels, and a third of another
/// size.
fn images(dir: &Path) -> (Vec<u8>, Vec<u8>) {
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy().into_owned();
    for (name, extra) in [("one.png", "circle"), ("two.png", "none")] {
        let o = run_in(
            dir,
            &[
                "render", &seed, "-o", name, "--size", "120x90", "--marker", extra,
            ],
            None,
        );
        ok(&o);
    }
    let a = std::fs::read(dir.join("one.png")).unwrap();
    let b = std::fs::read(dir.join("two.png")).unwrap();
    std::fs::remove_file(dir.join("one.png")).unwrap();
    std::fs::remove_file(dir.join("two.png")).unwrap();
    (a, b)
}

fn put(path: &Path, bytes: &[u8]) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn diff_images_never_land_in_the_folders_compared() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    // ./a is ACTUAL; both folders hold a/x.png; --diff-dir . would write ./a/x.png.
    put(&d.path().join("e/a/x.png"), &a);
    put(&d.path().join("a/a/x.png"), &b);
    let o = run_in(d.path(), &["diff", "e", "a", "--diff-dir", "."], None);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("--diff-dir"), "{}", stderr(&o));
    assert!(
        !d.path().join("a/x.png").exists(),
        "nothing written into ACTUAL"
    );
    assert_eq!(std::fs::read(d.path().join("a/a/x.png")).unwrap(), b);
    // A diff folder inside EXPECTED that holds compared images is refused; one named
    // inside it that holds none is allowed.
    let o = run_in(d.path(), &["diff", "e", "a", "--diff-dir", "e/a"], None);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert_eq!(std::fs::read(d.path().join("e/a/x.png")).unwrap(), a);
    let o = run_in(d.path(), &["diff", "e", "a", "--diff-dir", "e/diffs"], None);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert!(d.path().join("e/diffs/a/x.png").exists());
    // Reports and JSON inside a compared folder: refused.
    for flag in ["--json", "--junit", "--report"] {
        let o = run_in(d.path(), &["diff", "e", "a", flag, "a/out"], None);
        assert_eq!(code(&o), 2, "{flag}: {}", stderr(&o));
    }
}

#[test]
fn nested_folders_are_refused_before_anything_is_touched() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    put(&d.path().join("e/x.png"), &a);
    put(&d.path().join("e/gone.png"), &a);
    put(&d.path().join("e/a/x.png"), &b);
    for args in [
        vec!["diff", "e", "e/a", "--update", "--prune"],
        vec!["diff", "e/a", "e", "--update"],
        vec!["diff", "e", "e/a/."],
    ] {
        let o = run_in(d.path(), &args, None);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("nested"), "{}", stderr(&o));
    }
    assert_eq!(std::fs::read(d.path().join("e/a/x.png")).unwrap(), b);
    assert_eq!(std::fs::read(d.path().join("e/x.png")).unwrap(), a);
    assert!(d.path().join("e/gone.png").exists());
    assert!(!d.path().join("e/a/e").exists(), "no e/a/e/a/... growth");
}

#[cfg(unix)]
#[test]
fn links_leading_outside_a_folder_are_never_written_through_nor_read() {
    use std::os::unix::fs::symlink;
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    put(&d.path().join("outside/o.png"), &a);
    put(&d.path().join("e/x.png"), &a);
    put(&d.path().join("a/x.png"), &b);
    put(&d.path().join("a/o.png"), &b);
    put(&d.path().join("a/new.png"), &b);
    symlink(d.path().join("outside/o.png"), d.path().join("e/o.png")).unwrap();
    // A dangling link in EXPECTED where a new image goes.
    symlink(
        d.path().join("outside/made.png"),
        d.path().join("e/new.png"),
    )
    .unwrap();
    // A link in ACTUAL to a file outside that is no image.
    put(&d.path().join("secret/passwd"), b"root:x:0:0:secret\n");
    symlink(
        d.path().join("secret/passwd"),
        d.path().join("a/passwd.png"),
    )
    .unwrap();
    let o = run_in(
        d.path(),
        &[
            "diff",
            "e",
            "a",
            "--update",
            "--report",
            "r.html",
            "--report-embed",
            "--json",
            "r.json",
        ],
        None,
    );
    let out = stdout(&o);
    assert_eq!(code(&o), 1, "{out}{}", stderr(&o));
    assert_eq!(std::fs::read(d.path().join("outside/o.png")).unwrap(), a);
    assert!(!d.path().join("outside/made.png").exists());
    assert!(
        out.contains("failed   o.png  a link leading outside the expected folder"),
        "{out}"
    );
    assert!(
        out.contains("failed   passwd.png  a link leading outside the actual folder"),
        "{out}"
    );
    assert!(out.contains("added new.png (it was a link"), "{out}");
    // The new image replaced the link; the folder outside got nothing.
    let m = std::fs::symlink_metadata(d.path().join("e/new.png")).unwrap();
    assert!(m.file_type().is_file());
    assert!(!d.path().join("e/passwd.png").exists());
    let page = std::fs::read_to_string(d.path().join("r.html")).unwrap();
    assert!(
        !page.contains("cm9vdDp4OjA6MD"),
        "the secret is not in the page"
    );
    let json = std::fs::read_to_string(d.path().join("r.json")).unwrap();
    assert!(!json.contains("root:x"));
    // A link inside --diff-dir leading outside: the diff image replaces the link.
    put(&d.path().join("e2/x.png"), &a);
    put(&d.path().join("a2/x.png"), &b);
    std::fs::create_dir(d.path().join("dd")).unwrap();
    symlink(d.path().join("outside/o.png"), d.path().join("dd/x.png")).unwrap();
    let o = run_in(d.path(), &["diff", "e2", "a2", "--diff-dir", "dd"], None);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert_eq!(std::fs::read(d.path().join("outside/o.png")).unwrap(), a);
    assert!(
        std::fs::symlink_metadata(d.path().join("dd/x.png"))
            .unwrap()
            .file_type()
            .is_file()
    );
}

#[test]
fn two_outputs_on_one_path_and_reports_on_devices() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    put(&d.path().join("e/x.png"), &a);
    put(&d.path().join("a/x.png"), &b);
    for args in [
        vec!["diff", "e", "a", "--json", "f", "--junit", "f"],
        vec!["diff", "e", "a", "--json", "f", "--report", "./f"],
    ] {
        let o = run_in(d.path(), &args, None);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("the same file"), "{}", stderr(&o));
        assert!(!d.path().join("f").exists());
    }
    #[cfg(unix)]
    {
        let o = run_in(d.path(), &["diff", "e", "a", "--report", "/dev/null"], None);
        assert_eq!(code(&o), 1, "{}", stderr(&o));
        assert!(!Path::new("/dev/null-diffs").exists());
    }
}

#[cfg(unix)]
#[test]
fn an_unwritable_diff_folder_is_a_write_error_with_the_results_kept() {
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    for n in ["x", "y", "z"] {
        put(&d.path().join(format!("e/{n}.png")), &a);
        put(&d.path().join(format!("a/{n}.png")), &b);
    }
    // A file where the folder should be: every diff image fails to be written (as a
    // read-only or full disk, also for root).
    std::fs::write(d.path().join("ro"), b"").unwrap();
    let o = run_in(
        d.path(),
        &["diff", "e", "a", "--diff-dir", "ro/sub", "--json", "r.json"],
        None,
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("3 diff images could not be written"), "{err}");
    assert_eq!(
        err.matches("could not be written").count(),
        1,
        "the reason once: {err}"
    );
    assert_eq!(
        err.matches("Not a directory").count(),
        1,
        "the reason once: {err}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("r.json")).unwrap()).unwrap();
    let counts = &json["splinefig"]["counts"];
    assert_eq!(counts["changed"], 3, "{json}");
    assert_eq!(counts["failed"], 0, "{json}");
}

#[cfg(unix)]
#[test]
fn names_that_are_not_utf8_stay_apart_and_names_never_reach_the_terminal_raw() {
    use std::os::unix::ffi::OsStrExt;
    let d = tempfile::tempdir().unwrap();
    let (a, b) = images(d.path());
    let e = d.path().join("e");
    let ac = d.path().join("a");
    std::fs::create_dir_all(&e).unwrap();
    std::fs::create_dir_all(&ac).unwrap();
    let ff = std::ffi::OsStr::from_bytes(b"\xff.png");
    let fe = std::ffi::OsStr::from_bytes(b"\xfe.png");
    std::fs::write(e.join(ff), &a).unwrap();
    std::fs::write(ac.join(ff), &a).unwrap();
    std::fs::write(e.join(fe), &a).unwrap();
    std::fs::write(ac.join(fe), &b).unwrap();
    // Three names with terminal sequences.
    for name in ["t\u{1b}]0;pwned\u{7}.png", "t\u{1b}[2J.png", "t\u{8}.png"] {
        std::fs::write(ac.join(name), &a).unwrap();
    }
    let o = run_in(d.path(), &["diff", "e", "a", "--junit", "j.xml"], None);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(out.contains("changed  \\xfe.png"), "{out}");
    assert!(
        !out.contains("\\xff.png"),
        "the identical one passed: {out}"
    );
    assert!(out.contains("1 passed, 1 changed, 3 new"), "{out}");
    assert!(!o.stdout.contains(&0x1b) && !o.stdout.contains(&0x07) && !o.stdout.contains(&0x08));
    let junit = std::fs::read_to_string(d.path().join("j.xml")).unwrap();
    for shown in [
        "t\\u{1b}]0;pwned\\u{7}.png",
        "t\\u{1b}[2J.png",
        "t\\u{8}.png",
    ] {
        assert!(junit.contains(shown), "{shown} in {junit}");
    }
}

#[test]
fn long_names_get_short_temporary_files() {
    let d = tempfile::tempdir().unwrap();
    let seed = root().join("examples/seed.csv");
    let seed = seed.to_string_lossy();
    for len in [251usize, 255] {
        let name = format!("{}.png", "n".repeat(len - 4));
        let o = run_in(d.path(), &["render", &seed, "-o", &name], None);
        assert_eq!(code(&o), 0, "{len}: {}", stderr(&o));
        assert!(d.path().join(&name).exists());
    }
    assert_eq!(
        std::fs::read_dir(d.path()).unwrap().count(),
        2,
        "no temporary file left"
    );
}

#[test]
fn no_output_replaces_a_file_the_run_reads() {
    let d = tempfile::tempdir().unwrap();
    let seed = std::fs::read(root().join("examples/seed.csv")).unwrap();
    let font = std::fs::read(root().join("src/text/fonts/DejaVuSans.ttf")).unwrap();
    std::fs::write(d.path().join("s.csv"), &seed).unwrap();
    std::fs::write(d.path().join("font.svg"), &font).unwrap();
    std::fs::write(d.path().join("st.toml"), b"title = \"x\"\n").unwrap();
    for args in [
        vec!["render", "s.csv", "-o", "font.svg", "--font", "font.svg"],
        vec![
            "render", "s.csv", "-o", "st.toml", "--style", "st.toml", "--format", "png",
        ],
        vec!["batch", "s.csv", "--out-dir", "o", "--manifest", "s.csv"],
        vec![
            "batch",
            "s.csv",
            "--out-dir",
            "o",
            "--manifest",
            "st.toml",
            "--style",
            "st.toml",
        ],
        vec![
            "batch",
            "s.csv",
            "--out-dir",
            "o",
            "--manifest",
            "font.svg",
            "--font",
            "font.svg",
        ],
        vec!["batch", "s.csv", "--out-dir", "o", "--manifest", "o/s.png"],
    ] {
        let o = run_in(d.path(), &args, None);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
    assert_eq!(std::fs::read(d.path().join("s.csv")).unwrap(), seed);
    assert_eq!(std::fs::read(d.path().join("font.svg")).unwrap(), font);
    assert_eq!(
        std::fs::read(d.path().join("st.toml")).unwrap(),
        b"title = \"x\"\n"
    );
    assert!(
        !d.path().join("o/s.png").exists(),
        "refused before rendering"
    );
}
