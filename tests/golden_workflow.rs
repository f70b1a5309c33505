//! The golden workflow from a user's package: `splinefig golden` finds the package's
//! golden folder from any folder inside it, and `golden prune --unused` removes the goldens
//! no test run checked.

mod common;
use common::*;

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
