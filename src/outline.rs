//! Path operations: the outlines that glyphs, markers and fills are made of, in pixels
//! (y down). Geometry only: the display list, the text shaper and every backend use them.

/// One path operation in pixels (y down).
///
/// ```
/// use splinefig::display::PathOp;
/// let triangle = [PathOp::Move([0.0, 0.0]), PathOp::Line([4.0, 0.0]), PathOp::Line([0.0, 3.0]), PathOp::Close];
/// assert!(matches!(triangle[3], PathOp::Close));
/// ```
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
