//! Integration tests, `library` binary: the library as a program uses it, property tests,
//! the reader's robustness, and the house rules (tests/house.rs).
//!
//! One binary links the library once for all of these modules (`autotests = false` in
//! Cargo.toml); tests/README.md says where a new test goes.

mod common;

#[path = "flatten_properties.rs"]
mod flatten_properties;
#[path = "house.rs"]
mod house;
#[path = "library_api.rs"]
mod library_api;
#[path = "properties.rs"]
mod properties;
#[path = "reader_robustness.rs"]
mod reader_robustness;
#[path = "smoothing.rs"]
mod smoothing;
