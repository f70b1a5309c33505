//! Batches on schedulers: a real local SLURM cluster runs examples/slurm/render-array.sbatch
//! (tests/cluster/slurm.sh), and the Kubernetes Indexed Job of examples/kubernetes is checked
//! against the Kubernetes schema (tests/cluster/check-kubernetes.sh). Both scripts skip with
//! their reason outside CI when the tools are missing, and fail under CI.

use std::process::Command;

fn run_script(script: &str, args: &[&str]) {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("bash")
        .arg(format!("{root}/tests/cluster/{script}"))
        .args(args)
        .output()
        .expect("bash runs");
    let err = String::from_utf8_lossy(&out.stderr);
    eprintln!("{err}");
    assert!(out.status.success(), "{script} failed:\n{err}");
    // What it did is said on its last line: passed, or skipped with the reason.
    let last = err.lines().last().unwrap_or_default();
    if last.contains("skipped") {
        crate::common::skip(last);
    } else {
        assert!(last.contains("passed"), "{last}");
    }
}

#[test]
fn a_slurm_array_renders_every_input_once_and_resumes_after_scancel() {
    run_script("slurm.sh", &[env!("CARGO_BIN_EXE_splinefig")]);
}

#[test]
fn the_kubernetes_indexed_job_matches_the_schema() {
    let python = std::env::var("SPLINEFIG_TEST_PYTHON").unwrap_or_else(|_| "python3".into());
    run_script("check-kubernetes.sh", &[&python]);
}
