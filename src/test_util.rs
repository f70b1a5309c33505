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

/// `n` points of a random walk in the plane (z = 0): steps uniform in [-0.5, 0.5) on each
/// axis from an xorshift generator seeded with `seed`, the same on every machine.
pub(crate) fn random_walk(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut state = seed.max(1);
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut x, mut y) = (0.0, 0.0);
    (0..n)
        .map(|_| {
            x += rnd();
            y += rnd();
            [x, y, 0.0]
        })
        .collect()
}
