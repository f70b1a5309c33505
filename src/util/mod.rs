//! The small utilities the stages share, out of the root so that it lists the stages only.
//! Not part of the library's documented surface (hidden): the command, the Python crate and
//! the tests use them.
//!
//! - [`escape`]: the one escape for names and values shown to people;
//! - [`limits`]: the size limits every stage checks;
//! - [`output`]: atomic writes, the input check, writes that stay inside a folder;
//! - [`timing`]: the phases of a render;
//! - [`walk`]: safe folder walks;
//! - `memory` (huge-page maps for big buffers), `numfmt` (numbers in messages), `parallel`
//!   (one figure's passes on rayon's threads), `suggest` ("did you mean"), `xml` (XML text).

pub mod escape;
pub mod limits;
pub(crate) mod memory;
pub(crate) mod numfmt;
pub mod output;
pub(crate) mod parallel;
pub(crate) mod suggest;
pub mod timing;
pub mod walk;
pub(crate) mod xml;
