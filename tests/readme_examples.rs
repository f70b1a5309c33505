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
