//! Helpers of the hardening suites: the binary under a hang guard, special files.

use std::path::Path;
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use super::stderr;

/// The exit code; a run killed by a signal fails the test.
pub fn code(o: &Output) -> i32 {
    o.status
        .code()
        .unwrap_or_else(|| panic!("killed by a signal: {}", stderr(o)))
}

/// The binary in `dir`, its output piped, no input.
pub fn splinefig(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_splinefig"));
    c.args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    c
}

/// Waits for `child`; one still running after `limit` is killed and the test fails. A
/// guard against hangs (the failures of this round block forever), not a speed target:
/// the limits are many times what the commands take.
pub fn finish(mut child: Child, limit: Duration, what: &str) -> Output {
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let o = child.wait_with_output().unwrap();
            panic!("{what} did not finish: {}", stderr(&o));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Runs `cmd` under the hang guard.
pub fn guarded(cmd: &mut Command, what: &str) -> Output {
    finish(cmd.spawn().unwrap(), Duration::from_secs(120), what)
}

/// Writes `bytes` to `dir/name` (folders made as needed) and returns `name`.
pub fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> String {
    let path = dir.join(name);
    if let Some(p) = path.parent() {
        std::fs::create_dir_all(p).unwrap();
    }
    std::fs::write(path, bytes).unwrap();
    name.to_string()
}

/// Makes a FIFO (named pipe) at `path`.
pub fn mkfifo(path: &Path) {
    let ok = Command::new("mkfifo").arg(path).status().unwrap();
    assert!(ok.success(), "mkfifo {}", path.display());
}

/// Runs the binary in `dir` through `sh` with a prefix (`ulimit -v ...`, a redirection).
pub fn sh(dir: &Path, prefix: &str, args: &[&str]) -> Output {
    let script = format!("{prefix} exec \"$0\" \"$@\"");
    Command::new("sh")
        .arg("-c")
        .arg(script)
        .arg(env!("CARGO_BIN_EXE_splinefig"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .unwrap()
}

/// Under a 2 GB address-space limit: never an abort, always a clean exit.
pub fn limited(dir: &Path, args: &[&str]) -> Output {
    sh(dir, "ulimit -v 2000000;", args)
}
