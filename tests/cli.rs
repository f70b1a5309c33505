//! Integration tests, `cli` binary: the command as a user runs it, one module per command
//! or concern (each a file of tests/), its text output pinned by insta snapshots in
//! tests/snapshots/.
//!
//! One binary links the library once for all of these modules (`autotests = false` in
//! Cargo.toml); tests/README.md says where a new test goes.

mod common;

#[path = "cli_batch.rs"]
mod cli_batch;
#[path = "cli_batch_shards.rs"]
mod cli_batch_shards;
#[path = "cli_diff.rs"]
mod cli_diff;
#[path = "cli_doors.rs"]
mod cli_doors;
#[path = "cli_explain.rs"]
mod cli_explain;
#[path = "cli_fit.rs"]
mod cli_fit;
#[path = "cli_hardening.rs"]
mod cli_hardening;
#[path = "cli_hardening_limits.rs"]
mod cli_hardening_limits;
#[path = "cli_hardening_suites.rs"]
mod cli_hardening_suites;
#[path = "cli_layout.rs"]
mod cli_layout;
#[path = "cli_panels.rs"]
mod cli_panels;
#[path = "cli_panels_sheets.rs"]
mod cli_panels_sheets;
#[path = "cli_reader.rs"]
mod cli_reader;
#[path = "cli_reader4.rs"]
mod cli_reader4;
#[path = "cli_render.rs"]
mod cli_render;
#[path = "cli_smoothing.rs"]
mod cli_smoothing;
#[path = "cli_style.rs"]
mod cli_style;
#[path = "cli_suite.rs"]
mod cli_suite;
#[path = "cluster.rs"]
mod cluster;
#[path = "golden_workflow.rs"]
mod golden_workflow;
#[path = "hardening_round4.rs"]
mod hardening_round4;
#[path = "hardening_round4_batch.rs"]
mod hardening_round4_batch;
#[path = "readme_examples.rs"]
mod readme_examples;
