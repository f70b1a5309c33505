//! Helpers shared by the unit tests.

/// Asserts `|actual - expected| <= tol`, printing both values on failure.
#[track_caller]
pub(crate) fn assert_close(actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "expected {expected}, got {actual} (difference {:e}, tolerance {tol:e})",
        actual - expected
    );
}
