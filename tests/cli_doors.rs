//! The command as a new user tries it (#46): the flag names people type first, a quiet
//! render, and commands that say when there is nothing to do.

use crate::common::*;

/// `render` of the seed example with `extra` flags; the PNG and stderr.
fn render(name: &str, extra: &[&str]) -> (Vec<u8>, String) {
    let dir = std::env::temp_dir().join(format!("splinefig-doors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(name);
    let mut args = vec!["render", "examples/seed.csv", "-o", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    let o = run(&args);
    ok(&o);
    (std::fs::read(&out).unwrap(), stderr(&o))
}

#[test]
fn the_flags_people_type_first_are_aliases() {
    for (alias, flag, value) in [
        ("--color", "--stroke-color", "#d55e00"),
        ("--colour", "--stroke-color", "#d55e00"),
        ("--linewidth", "--stroke-width", "1.5pt"),
        ("--label", "--name", "seed"),
    ] {
        let (by_alias, _) = render("a.png", &[alias, value, "--legend"]);
        let (by_flag, _) = render("f.png", &[flag, value, "--legend"]);
        assert!(by_alias == by_flag, "{alias} draws what {flag} draws");
    }
    // A mistyped flag is met by the alias it is near.
    let o = run(&["render", "examples/seed.csv", "--colr", "red", "-o", "-"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("a similar argument exists: '--color'"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_quiet_render_keeps_its_warnings() {
    let (_, said) = render("loud.png", &[]);
    assert!(said.contains("note:"), "{said}");
    let (_, quiet) = render("quiet.png", &["-q"]);
    assert!(quiet.is_empty(), "{quiet}");
    // What is dropped stays loud.
    let dir = tempfile::tempdir().unwrap();
    let dup = dir.path().join("dup.csv");
    std::fs::write(&dup, "x,y\n0,0\n1,1\n1,1\n2,0\n").unwrap();
    let out = dir.path().join("dup.png");
    let o = run(&[
        "render",
        dup.to_str().unwrap(),
        "--param",
        "chord",
        "--quiet",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    assert!(stderr(&o).contains("warning: "), "{}", stderr(&o));
    assert!(!stderr(&o).contains("note: "), "{}", stderr(&o));
}

#[test]
fn golden_accept_and_reject_say_when_nothing_is_pending() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    for (action, word) in [
        ("accept", "nothing to accept"),
        ("reject", "nothing to reject"),
    ] {
        let o = run(&["golden", action, "--all", "--dir", d]);
        ok(&o);
        let said = format!("{}{}", stdout(&o), stderr(&o));
        assert!(
            said.contains(&format!("{word}: no pending goldens in {d}")),
            "{said}"
        );
    }
}

#[test]
fn help_is_wrapped_to_the_terminal() {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .args(["render", "--help"])
        .env("COLUMNS", "80")
        .output()
        .unwrap();
    let help = stdout(&o);
    let widest = help.lines().map(|l| l.chars().count()).max().unwrap();
    assert!(widest <= 80, "a line of {widest} columns at COLUMNS=80");
    // Without a terminal and COLUMNS: clap's 100.
    let widest = ok(&run(&["render", "--help"]))
        .lines()
        .map(|l| l.chars().count())
        .max()
        .unwrap();
    assert!(widest <= 100, "{widest}");
}
