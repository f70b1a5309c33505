//! Integration tests, `render` binary: figures (golden images, geometry, quality against
//! supersampling, vector output, text, layout, threads).
//!
//! One binary links the library once for all of these modules (`autotests = false` in
//! Cargo.toml); tests/README.md says where a new test goes.

mod common;

#[path = "airfoils.rs"]
mod airfoils;
#[path = "figure_layout.rs"]
mod figure_layout;
#[path = "figure_layout_axes.rs"]
mod figure_layout_axes;
#[path = "figure_round4.rs"]
mod figure_round4;
#[path = "figure_round4_axes.rs"]
mod figure_round4_axes;
#[path = "golden_render.rs"]
mod golden_render;
#[path = "render_geometry.rs"]
mod render_geometry;
#[path = "render_quality.rs"]
mod render_quality;
#[path = "text.rs"]
mod text;
#[path = "threads.rs"]
mod threads;
#[path = "vector_output.rs"]
mod vector_output;
