//! Airfoil coordinate files (the UIUC database's two formats).
//!
//! - Selig: a name line, then x y rows from the trailing edge over the upper surface to the
//!   leading edge and back along the lower surface. Read as any titled file.
//! - Lednicer: a name line, a count line (`61. 61.`: points on the upper and the lower
//!   surface), then each surface from the leading edge to the trailing edge, each after a
//!   blank line. [`join_lednicer`] turns the two surfaces into one contour in Selig order,
//!   so that the spline runs smoothly through the leading edge, where curvature is highest.

use super::Piece;
use crate::error::{Error, Result};

/// Joins the upper and lower surface of a Lednicer file into one contour: the upper surface
/// reversed (trailing edge to leading edge), then the lower one, its first point left out
/// when it repeats the leading edge. The surfaces must have the point counts of the count
/// line (on line `count_line`).
pub(super) fn join_lednicer(
    pieces: Vec<Piece>,
    (upper_n, lower_n): (usize, usize),
    count_line: usize,
    source_name: &str,
) -> Result<Vec<Piece>> {
    let found: Vec<usize> = pieces.iter().map(|p| p.points.len()).collect();
    let bad = |why: String| Error::Parse {
        source_name: source_name.to_string(),
        line: count_line,
        column: None,
        message: format!(
            "a Lednicer airfoil file: the count line says {upper_n} and {lower_n} points; {why}"
        ),
    };
    if found.len() != 2 {
        return Err(bad(format!(
            "expected two surfaces (upper and lower, each after a blank line), found {} blocks",
            found.len()
        )));
    }
    if found != [upper_n, lower_n] {
        return Err(bad(format!(
            "the surfaces have {} (from line {}) and {} (from line {})",
            found[0], pieces[0].lines[0], found[1], pieces[1].lines[0]
        )));
    }
    let mut it = pieces.into_iter();
    let (Some(mut upper), Some(lower)) = (it.next(), it.next()) else {
        return Err(bad("expected two surfaces".into()));
    };
    upper.points.reverse();
    upper.lines.reverse();
    if let Some(t) = upper.t.as_mut() {
        t.reverse();
    }
    if let Some(l) = upper.labels.as_mut() {
        l.reverse();
    }
    let skip = usize::from(upper.points.last() == lower.points.first());
    upper.points.extend_from_slice(&lower.points[skip..]);
    upper.lines.extend_from_slice(&lower.lines[skip..]);
    if let (Some(t), Some(lt)) = (upper.t.as_mut(), lower.t.as_ref()) {
        t.extend_from_slice(&lt[skip..]);
    }
    if let (Some(l), Some(ll)) = (upper.labels.as_mut(), lower.labels.as_ref()) {
        l.extend_from_slice(&ll[skip..]);
    }
    Ok(vec![upper])
}
