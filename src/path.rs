//! Path operations: the outlines that glyphs, markers and fills are made of, in pixels
//! (y down). Geometry only: the display list, the text shaper and every backend use them.

/// One path operation in pixels (y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathOp {
    /// Start a contour.
    Move([f64; 2]),
    /// Straight line.
    Line([f64; 2]),
    /// Quadratic Bezier (control, end).
    Quad([f64; 2], [f64; 2]),
    /// Cubic Bezier (control, control, end).
    Cubic([f64; 2], [f64; 2], [f64; 2]),
    /// Close the contour.
    Close,
}
