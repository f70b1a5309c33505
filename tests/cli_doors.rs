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
    let (_, said) = render("loud.png", &["-v", "--legend"]);
    assert!(said.contains("note:"), "{said}");
    let (_, quiet) = render("quiet.png", &["-q", "-v", "--legend"]);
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

#[test]
fn an_ordinary_reading_is_silent_unless_asked() {
    // A header of names, the aspect auto chose, a hint that --param x exists: routine.
    let (plain, said) = render("plain.png", &["--axes"]);
    assert!(said.is_empty(), "an ordinary render said: {said}");
    let (told, verbose) = render("verbose.png", &["--axes", "-v"]);
    assert!(plain == told, "-v changes what is drawn");
    for routine in [
        "note: examples/seed.csv:1: line 1 is a header: x, y",
        "note: x increases along every curve: --param x draws y as a function of x",
    ] {
        assert!(verbose.contains(routine), "{verbose}");
    }
    // fit and sample say the same under -v only.
    for cmd in ["fit", "sample"] {
        let o = run(&[cmd, "examples/seed.csv"]);
        ok(&o);
        assert!(stderr(&o).is_empty(), "{cmd}: {}", stderr(&o));
        let o = run(&[cmd, "examples/seed.csv", "-v"]);
        assert!(
            stderr(&o).contains("line 1 is a header"),
            "{cmd} -v: {}",
            stderr(&o)
        );
    }
    // What the reader skipped or guessed stays loud: a units row, R's row names.
    let dir = tempfile::tempdir().unwrap();
    let units = dir.path().join("units.csv");
    std::fs::write(&units, "t,v\ns,V\n0,1\n1,2\n2,1\n").unwrap();
    let png = dir.path().join("units.png");
    let o = run(&[
        "render",
        units.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
    ]);
    ok(&o);
    assert!(
        stderr(&o).contains("is a units row (s, V): skipped"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains("is a header"), "{}", stderr(&o));
}

/// The README's table of defaults: its CLI column is what the CLI lists and parses, and
/// its Rust column what the library's defaults are.
#[test]
fn the_readme_defaults_table_is_what_the_cli_and_rust_do() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let row = |what: &str| -> Vec<String> {
        readme
            .lines()
            .find(|l| l.starts_with(&format!("| {what} |")))
            .unwrap_or_else(|| panic!("the README's defaults table has no row {what}"))
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().trim_matches('`').to_string())
            .collect()
    };
    let fit = splinefig::FitOptions::default();
    let style = splinefig::Style::default();
    assert_eq!(
        row("knots")[2],
        format!("Parameterization::{:?}", fit.parameterization)
    );
    assert_eq!(
        row("ends")[2],
        format!("EndCondition::{:?}", fit.end_condition)
    );
    assert_eq!(
        row("smoothing")[2],
        format!("Smoothing::{:?}", fit.smoothing)
    );
    assert_eq!(
        row("markers")[2],
        format!("MarkerShape::{:?}", style.marker)
    );
    assert_eq!(row("aspect")[2], format!("Aspect::{:?}", style.view.aspect));
    assert_eq!(
        row("tolerance")[2],
        format!("tolerance: {}", style.tolerance)
    );
    // The CLI: `style --default` lists the figure's, the help the fit's.
    let listed = ok(&run(&["style", "--default"]));
    for what in ["markers", "aspect", "tolerance"] {
        let cell = &row(what)[1];
        let (flag, value) = cell.trim_start_matches("--").split_once(' ').unwrap();
        assert!(
            listed
                .lines()
                .any(|l| l == format!("{flag} = \"{value}\"") || l == format!("{flag} = {value}")),
            "{cell} is not in style --default"
        );
    }
    let size = row("size")[1].clone();
    for pair in size.split("--").filter(|p| !p.trim().is_empty()) {
        let (flag, value) = pair.trim().split_once(' ').unwrap();
        assert!(
            listed.lines().any(|l| l == format!("{flag} = {value}")),
            "{pair}"
        );
    }
    // A fit with no flags is the fit with the table's flags.
    let plain = ok(&run(&["fit", "examples/seed.csv", "--format", "json"]));
    let mut args = vec!["fit", "examples/seed.csv", "--format", "json"];
    let (knots, ends) = (row("knots")[1].clone(), row("ends")[1].clone());
    args.extend(knots.split(' '));
    args.extend(ends.split(' '));
    assert_eq!(plain, ok(&run(&args)));
}
