//! The README's "The CLI by example" block, run as a new user would: every command line of
//! it, in order, with `sh`, from a scratch folder that holds the repository's `examples/`
//! and `tests/` (linked) and a copy of `golden/` (which `golden accept` may write), with
//! this build's `splinefig` first on PATH. Each must exit 0, or 1 where its comment says
//! `exit 1`.

use crate::common::root;

use std::process::Command;

/// The command lines of the block (indented, not comments), with the exit status each
/// expects.
fn commands() -> Vec<(String, i32)> {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = readme
        .find("## The CLI by example\n")
        .expect("the README has its CLI block");
    let rest = &readme[start..];
    let end = rest[3..].find("\n#").map_or(rest.len(), |e| e + 3);
    rest[..end]
        .lines()
        .filter(|l| l.starts_with("    ") && !l.trim_start().starts_with('#'))
        .map(|l| {
            let code = if l.contains("# exit 1") { 1 } else { 0 };
            (l.trim().to_string(), code)
        })
        .collect()
}

fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

#[test]
fn every_command_of_the_readme_block_runs_as_written() {
    let cmds = commands();
    assert!(cmds.len() >= 50, "only {} commands found", cmds.len());
    let dir = tempfile::tempdir().unwrap();
    for name in ["examples", "tests"] {
        std::os::unix::fs::symlink(root().join(name), dir.path().join(name)).unwrap();
    }
    copy_dir(&root().join("golden"), &dir.path().join("golden"));
    let exe = std::path::PathBuf::from(env!("CARGO_BIN_EXE_splinefig"));
    let path = format!(
        "{}:{}",
        exe.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut failures = Vec::new();
    for (cmd, want) in &cmds {
        let o = Command::new("sh")
            .args(["-c", cmd])
            .current_dir(dir.path())
            .env("PATH", &path)
            .env_remove("UPDATE_GOLDEN")
            .output()
            .unwrap();
        let got = o.status.code().unwrap_or(-1);
        if got != *want {
            let err = String::from_utf8_lossy(&o.stderr);
            failures.push(format!(
                "{cmd}\n  exit {got}, wanted {want}: {}",
                err.lines().last().unwrap_or("")
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} commands failed:\n{}",
        failures.len(),
        cmds.len(),
        failures.join("\n")
    );
    // What they made is there: the figures, the batch's mirror, the merged manifest.
    for made in [
        "seed.png",
        "fig.png",
        "fig.svg",
        "fig.pdf",
        "report.toml",
        "calc.md",
        "reg.json",
        "junit.xml",
        "report.html",
        "figures/manifest.json",
        "figures/more/decay.png",
        "out/manifest.json",
        "splinefig.bash",
        "splinefig.1",
    ] {
        assert!(dir.path().join(made).is_file(), "{made} was not made");
    }
}

/// The README's Rust block, as `examples/readme.rs` holds it between its markers (CI runs
/// that program): the README cannot show code that does not compile or run.
#[test]
fn the_readme_rust_block_is_the_readme_example_program() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let start = readme
        .find("```rust\n")
        .expect("the README has a Rust block")
        + 8;
    let block = &readme[start..start + readme[start..].find("```\n").unwrap()];
    let program = std::fs::read_to_string(root().join("examples/readme.rs")).unwrap();
    let begin = program.find("// README begin\n").unwrap() + "// README begin\n".len();
    let end = program.find("    // README end").unwrap();
    let unindented: String = program[begin..end]
        .lines()
        .map(|l| format!("{}\n", l.strip_prefix("    ").unwrap_or(l)))
        .collect();
    assert_eq!(
        unindented, block,
        "README.md's Rust block and examples/readme.rs differ"
    );
}

/// The `splinefig` commands written anywhere in a page: in code lines (indented or fenced,
/// with `\` continuations joined) and in inline code, each as its words up to a pipe, a
/// redirection or a comment.
fn commands_in(text: &str) -> Vec<Vec<String>> {
    let mut pieces = Vec::new();
    let mut fenced = false;
    let mut carried = String::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced || line.starts_with("    ") {
            carried.push_str(line.trim());
            if carried.ends_with('\\') {
                carried.pop();
                carried.push(' ');
                continue;
            }
            pieces.push(std::mem::take(&mut carried));
        } else {
            // Inline code spans of prose lines.
            pieces.extend(line.split('`').skip(1).step_by(2).map(str::to_string));
        }
    }
    let mut found = Vec::new();
    for piece in pieces {
        let mut rest = piece.as_str();
        while let Some(at) = rest.find("splinefig ") {
            let before = &rest[..at];
            rest = &rest[at + "splinefig ".len()..];
            // `python -m splinefig`, `pip install splinefig` and paths are not the command.
            if before.ends_with(['/', '.', '-', '_']) || before.trim_end().ends_with("install") {
                continue;
            }
            let words = shell_words(rest);
            if !words.is_empty() {
                found.push(words);
            }
        }
    }
    found
}

/// Words of a command line, quotes removed, up to `|`, `>`, `;`, `&&` or `#`.
fn shell_words(line: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut word = String::new();
    let mut quote = None;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => word.push(c),
            (None, '\'' | '"') => quote = Some(c),
            (None, '|' | '>' | ';' | '#' | '&' | '<') => break,
            (None, c) if c.is_whitespace() => {
                if !word.is_empty() {
                    words.push(std::mem::take(&mut word));
                }
            }
            (None, c) => word.push(c),
        }
        let _ = chars.peek();
    }
    if !word.is_empty() && quote.is_none() {
        words.push(word);
    }
    words
}

/// The long flags (and visible aliases) of `splinefig WORDS... --help`, or `None` when the
/// words name no subcommand.
fn flags_of(exe: &std::path::Path, words: &[&str]) -> Option<Vec<String>> {
    let o = Command::new(exe)
        .args(words)
        .arg("--help")
        .output()
        .unwrap();
    if !o.status.success() {
        return None;
    }
    let help = String::from_utf8_lossy(&o.stdout).to_string();
    Some(
        help.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
            .filter(|w| w.starts_with("--") && w.len() > 2)
            .map(str::to_string)
            .collect(),
    )
}

/// Every `splinefig` command in the README, the guide pages and the Python README names
/// flags the command has (`diff --html` once stood where the flag is `--report`), and the
/// README's commands name input files that exist (`naca4415.dat` once stood at the root)
/// or that a command before them writes.
#[test]
fn every_command_in_the_docs_names_real_flags_and_the_readmes_real_files() {
    let exe = std::path::PathBuf::from(env!("CARGO_BIN_EXE_splinefig"));
    let mut pages = vec![root().join("README.md"), root().join("python/README.md")];
    let mut docs: Vec<_> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    let mut help: std::collections::HashMap<String, Option<Vec<String>>> = Default::default();
    let mut problems = Vec::new();
    let mut checked = 0;
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        let name = page.strip_prefix(root()).unwrap().display().to_string();
        let is_readme = name == "README.md";
        // What the page's commands write: after an output flag (below) or a redirection.
        let mut written: Vec<String> = text
            .split('>')
            .skip(1)
            .filter_map(|r| r.split_whitespace().next())
            .map(|w| w.trim_end_matches(['/', '`']).to_string())
            .collect();
        for words in commands_in(&text) {
            let mut sub: Vec<&str> = vec![words[0].as_str()];
            if matches!(words[0].as_str(), "golden") && words.len() > 1 {
                sub.push(&words[1]);
            }
            let key = sub.join(" ");
            let flags = help
                .entry(key.clone())
                .or_insert_with(|| flags_of(&exe, &sub))
                .clone();
            let Some(flags) = flags else { continue };
            checked += 1;
            let mut after_output = false;
            for w in &words[sub.len()..] {
                if let Some(flag) = w.strip_prefix("--").map(|f| f.split('=').next().unwrap()) {
                    if !flag.is_empty() && !flags.contains(&format!("--{flag}")) {
                        problems.push(format!("{name}: `splinefig {key}` has no --{flag}"));
                    }
                    after_output = matches!(
                        flag,
                        "output" | "out-dir" | "manifest" | "json" | "junit" | "report"
                    );
                    continue;
                }
                if w == "-o" {
                    after_output = true;
                    continue;
                }
                let pathlike = w.chars().any(|c| c.is_ascii_alphabetic()) && w.contains('/')
                    || [
                        ".csv", ".dat", ".txt", ".toml", ".lvm", ".xyz", ".ttf", ".png",
                    ]
                    .iter()
                    .any(|e| w.ends_with(e));
                if after_output {
                    written.push(w.trim_end_matches('/').to_string());
                } else if is_readme
                    && pathlike
                    && !w.contains(['*', '$', '{'])
                    && !w.starts_with('-')
                    && !root().join(w).exists()
                    && !written.iter().any(|o| o == w.trim_end_matches('/'))
                {
                    problems.push(format!(
                        "{name}: `splinefig {key}` reads {w}, which is not in the repository"
                    ));
                }
                after_output = false;
            }
        }
    }
    assert!(checked >= 100, "only {checked} commands found in the pages");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The README's install lines are the ones its Install section times: `--locked` (the
/// versions CI tests) and `pip -v` (cargo's progress, not "still running...").
#[test]
fn the_readme_installs_locked_and_verbose() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let install =
        &readme[readme.find("## Install\n").unwrap()..readme.find("## Two commands").unwrap()];
    assert!(
        install.contains("    cargo install --locked --path ."),
        "{install}"
    );
    assert!(install.contains("    pip install -v ./python"), "{install}");
    assert!(
        !readme.contains("cargo install --path"),
        "an install line without --locked"
    );
    let flat = install.replace('\n', " ");
    for timed in ["about 5 minutes", "about 4.5 minutes", "about 6 minutes"] {
        assert!(flat.contains(timed), "{timed} is not said");
    }
}
