//! The golden workflow from a user's package: `splinefig golden` finds the package's
//! golden folder from any folder inside it, and `golden prune --unused` removes the goldens
//! no test run checked.

use crate::common::*;

use std::process::Command;

fn golden_cmd(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .arg("golden")
        .args(args)
        .current_dir(dir)
        .env_remove("CARGO_TARGET_DIR")
        .output()
        .unwrap()
}

#[test]
fn golden_commands_find_the_package_and_prune_unused_goldens() {
    let d = tempfile::tempdir().unwrap();
    let pkg = d.path();
    std::fs::write(pkg.join("Cargo.toml"), b"[package]\nname = \"user\"\n").unwrap();
    std::fs::create_dir_all(pkg.join("golden/sub")).unwrap();
    std::fs::create_dir_all(pkg.join("tests/deep")).unwrap();
    std::fs::create_dir_all(pkg.join("target")).unwrap();
    let png = std::fs::read(root().join("tests/data/diff/base.png")).unwrap();
    for name in ["a", "b", "sub/c"] {
        std::fs::write(pkg.join(format!("golden/{name}.png")), &png).unwrap();
    }
    std::fs::write(pkg.join("golden/b.png.new"), &png).unwrap();
    // From a folder inside the package, without --dir.
    let o = golden_cmd(&pkg.join("tests/deep"), &["review"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("b: "), "{}", stdout(&o));
    // No record yet: a clear error.
    let o = golden_cmd(&pkg.join("tests"), &["prune", "--unused"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("run the tests first"), "{}", stderr(&o));
    std::fs::write(pkg.join("target/golden-checked.txt"), b"a\nsub/c\na\n").unwrap();
    let o = golden_cmd(&pkg.join("tests"), &["prune", "--unused", "--dry-run"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "unused b\n");
    assert!(
        pkg.join("golden/b.png").exists(),
        "a dry run deletes nothing"
    );
    let o = golden_cmd(&pkg.join("tests"), &["prune", "--unused"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "removed b\n");
    assert!(!pkg.join("golden/b.png").exists());
    assert!(pkg.join("golden/a.png").exists() && pkg.join("golden/sub/c.png").exists());
    let o = golden_cmd(&pkg.join("tests"), &["prune", "--unused"]);
    assert!(stdout(&o).contains("every golden"), "{}", stdout(&o));
    // --dir still names a folder outright.
    let o = golden_cmd(d.path(), &["review", "--dir", "golden"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Runs `splinefig golden review` in a terminal (`script` gives it a pseudo-terminal) with
/// `keys` typed, and returns what the terminal showed.
fn review_at_a_terminal(dir: &std::path::Path, keys: &str, term: &str) -> String {
    let cmd = format!(
        "{} golden review --dir golden",
        env!("CARGO_BIN_EXE_splinefig")
    );
    let mut child = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .current_dir(dir)
        .env("TERM", term)
        .env_remove("TERM_PROGRAM")
        .env_remove("KITTY_WINDOW_ID")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("script (util-linux) runs");
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        stdin.write_all(keys.as_bytes()).unwrap();
    }
    let o = child.wait_with_output().unwrap();
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn review_at_a_terminal_takes_one_key_per_pending_golden() {
    let d = tempfile::tempdir().unwrap();
    let g = d.path().join("golden");
    std::fs::create_dir_all(&g).unwrap();
    let base = root().join("tests/data/diff/base.png");
    let moved = root().join("tests/data/diff/moved_2px.png");
    std::fs::copy(&base, g.join("a.png")).unwrap();
    std::fs::copy(&moved, g.join("a.png.new")).unwrap();
    std::fs::copy(&base, g.join("b.png.new")).unwrap();
    std::fs::copy(&base, g.join("c.png")).unwrap();
    std::fs::copy(&moved, g.join("c.png.new")).unwrap();
    // Other keys are ignored; a accept, s skip, r reject.
    let shown = review_at_a_terminal(d.path(), "xasr", "xterm");
    assert!(
        shown.contains("[1/3] a: 5552 pixels differ by more than 1"),
        "{shown}"
    );
    assert!(
        shown.contains("a accept, r reject, s skip, q quit"),
        "{shown}"
    );
    assert!(
        shown.contains("accepted a") && shown.contains("skipped b") && shown.contains("rejected c"),
        "{shown}"
    );
    assert!(
        shown.contains("1 accepted, 1 rejected, 1 skipped, 1 still pending"),
        "{shown}"
    );
    assert_eq!(
        std::fs::read(g.join("a.png")).unwrap(),
        std::fs::read(&moved).unwrap()
    );
    assert!(g.join("b.png.new").exists() && !g.join("b.png").exists());
    assert_eq!(
        std::fs::read(g.join("c.png")).unwrap(),
        std::fs::read(&base).unwrap()
    );
    assert!(!g.join("c.png.new").exists());
    assert!(
        !shown.contains("\u{1b}_G"),
        "no image protocol on a plain xterm"
    );
    // A kitty terminal is shown the images inline; q quits at once.
    let shown = review_at_a_terminal(d.path(), "q", "xterm-kitty");
    assert!(
        shown.contains("\u{1b}_Ga=T,f=100,"),
        "kitty's graphics protocol"
    );
    assert!(shown.contains("quit") && g.join("b.png.new").exists());
    // Without a terminal, the listing as before.
    let o = Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .args(["golden", "review", "--dir", "golden"])
        .current_dir(d.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert!(stdout(&o).starts_with("b: new golden"), "{}", stdout(&o));
}

#[test]
fn review_counts_pixels_with_the_metric_the_test_checks() {
    let d = tempfile::tempdir().unwrap();
    let g = d.path().join("golden");
    std::fs::create_dir_all(&g).unwrap();
    let base = root().join("tests/data/diff/base.png");
    let moved = root().join("tests/data/diff/moved_2px.png");
    for n in ["exact", "loose"] {
        std::fs::copy(&base, g.join(format!("{n}.png"))).unwrap();
        std::fs::copy(&moved, g.join(format!("{n}.png.new"))).unwrap();
    }
    std::fs::write(g.join("exact.png.new.json"), b"{\"metric\": \"exact\"}\n").unwrap();
    std::fs::write(
        g.join("loose.png.new.json"),
        b"{\"metric\": \"perceptual\", \"threshold\": 0.1, \"max_diff_pixels\": 0}\n",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .args(["golden", "review", "--dir", "golden", "--report", "p.html"])
        .current_dir(d.path())
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let out = stdout(&o);
    assert!(
        out.contains("exact: 5552 pixels differ by more than 1, 1143 perceptually"),
        "{out}"
    );
    assert!(
        out.contains("loose: 1143 pixels differ perceptually (threshold 0.1, as the test checks"),
        "{out}"
    );
    let page = std::fs::read_to_string(d.path().join("p.html")).unwrap();
    assert!(
        page.contains("5552 of 518400 pixels differ"),
        "the exact count on the page"
    );
    assert!(page.contains("(exact, as the test checks"), "labelled");
    assert!(
        page.contains("1143 of 518400 pixels differ"),
        "the perceptual one for the other"
    );
    // Accepting removes the metric beside the pending file.
    let o = golden_cmd(d.path(), &["accept", "exact", "--dir", "golden"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!g.join("exact.png.new.json").exists());
}
