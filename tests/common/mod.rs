//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod hostile;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the built `splinefig` binary in `dir` with `args` and optional stdin.
pub fn run_in(dir: &Path, args: &[&str], stdin: Option<&[u8]>) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_splinefig"))
        .args(args)
        .current_dir(dir)
        // Help is wrapped to the terminal: the tests read it at the default width.
        .env_remove("COLUMNS")
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the splinefig binary runs");
    if let Some(bytes) = stdin {
        child.stdin.take().unwrap().write_all(bytes).unwrap();
    }
    child.wait_with_output().unwrap()
}

/// Runs the binary in the repository root.
pub fn run(args: &[&str]) -> Output {
    run_in(&root(), args, None)
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("stderr is UTF-8")
}

/// Asserts success and returns stdout.
#[track_caller]
pub fn ok(o: &Output) -> String {
    assert!(o.status.success(), "command failed: {}", stderr(o));
    stdout(o)
}

/// Says that the running test skips and why, where `cargo test` shows it: a line
/// `SKIPPED <test>: <why>` written to the standard error itself, which the test runner does
/// not capture (it captures `eprintln!`, and would show an `ok` alone). Under CI a skip is
/// a failure: CI installs every tool.
pub fn skip(why: &str) {
    use std::io::Write;
    assert!(
        std::env::var_os("CI").is_none(),
        "under CI this test may not skip: {why}"
    );
    let name = std::thread::current()
        .name()
        .unwrap_or("a test")
        .to_string();
    let _ = writeln!(std::io::stderr(), "SKIPPED {name}: {why}");
}

/// A headless browser: chromium (CI installs it); `None` (the test skips) outside CI.
pub fn chromium() -> Option<String> {
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        if std::process::Command::new(name)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
        {
            return Some(name.to_string());
        }
    }
    skip("no chromium for the browser check (apt-get install chromium)");
    None
}

/// Runs the headless browser on `page` with `extra` flags and a fresh profile.
pub fn headless(browser: &str, extra: &[&str], page: &Path) -> std::process::Output {
    let profile = tempfile::tempdir().unwrap();
    let url = format!("file://{}", std::path::absolute(page).unwrap().display());
    let mut args = vec![
        "--headless".to_string(),
        "--no-sandbox".to_string(),
        "--disable-gpu".to_string(),
        "--hide-scrollbars".to_string(),
        "--allow-file-access-from-files".to_string(),
        format!("--user-data-dir={}", profile.path().display()),
    ];
    args.extend(extra.iter().map(|s| s.to_string()));
    args.push(url);
    std::process::Command::new(browser)
        .args(&args)
        .output()
        .unwrap()
}

/// Reads a point file and fits every curve of it in data space (the library's two steps).
pub fn fit_file(
    path: &Path,
    read: &splinefig::ReadOptions,
    options: splinefig::FitOptions,
) -> splinefig::Result<splinefig::fit::FittedFile> {
    splinefig::fit::fit_point_file(&splinefig::read_points(path, read)?, options)
}

/// Draws a fitted file into pixels: the scene, its display list, the raster backend.
pub fn render_file(
    file: &splinefig::fit::FittedFile,
    style: &splinefig::Style,
) -> splinefig::Result<splinefig::Image> {
    let scene = splinefig::scene::build_figure(file, style, None)?;
    splinefig::render::render(&splinefig::display::display_list(&scene, style)?, None)
}

/// Draws a scene into pixels.
pub fn render_file_scene(
    scene: &splinefig::scene::Scene,
    style: &splinefig::Style,
) -> splinefig::Result<splinefig::Image> {
    splinefig::render::render(&splinefig::display::display_list(scene, style)?, None)
}
