//! Backends: each draws a [`DisplayList`] and knows nothing of figures.
//!
//! - [`raster`]: an RGBA image (tiny-skia, our curve rasteriser, marker sprites), for PNG;
//! - [`svg`]: an SVG 1.1 document;
//! - [`pdf`]: a one-page PDF with the fonts embedded.

pub mod raster;

use crate::error::Result;
use crate::figure::Figure;
use crate::figure::display::{DisplayList, display_list};
use crate::raster::Image;
use crate::style::Style;
use crate::timing::Timings;

/// Draws the figure into an image: background, control polygons (dashed), curves (round
/// caps and joins), overlays, markers, then axes, labels and the legend.
pub fn render(figure: &Figure, style: &Style) -> Result<Image> {
    render_timed(figure, style, &mut Timings::default())
}

/// [`render`], adding the time of strokes, markers and text to `timings`.
pub fn render_timed(figure: &Figure, style: &Style, timings: &mut Timings) -> Result<Image> {
    let list = display_list(figure, style)?;
    raster::draw(&list, timings)
}

/// Draws a display list into an image.
pub fn render_display(list: &DisplayList) -> Result<Image> {
    raster::draw(list, &mut Timings::default())
}
