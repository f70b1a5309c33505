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

/// One step of the xorshift64 generator (Marsaglia's 13, 7, 17): the same sequence on
/// every machine. `state` must not be 0.
pub(crate) fn xorshift(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

/// Numbers uniform in [0, 1) from [`xorshift`] seeded with `seed` (0 is taken as 1): the
/// top 53 bits of each step.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed.max(1);
    move || (xorshift(&mut state) >> 11) as f64 / (1u64 << 53) as f64
}

/// `n` points of a random walk in the plane (z = 0): steps uniform in [-0.5, 0.5) on each
/// axis from [`uniform`] seeded with `seed`, the same on every machine.
pub(crate) fn random_walk(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut unit = uniform(seed);
    let mut rnd = move || unit() - 0.5;
    let (mut x, mut y) = (0.0, 0.0);
    (0..n)
        .map(|_| {
            x += rnd();
            y += rnd();
            [x, y, 0.0]
        })
        .collect()
}

/// The reference article's six points (its worked example), z = 0.
pub(crate) const SEED: [[f64; 3]; 6] = [
    [2041.68, 1575.59, 0.0],
    [2830.84, 2298.99, 0.0],
    [3685.07, 1900.71, 0.0],
    [4191.15, 1353.67, 0.0],
    [4889.14, 1648.74, 0.0],
    [5403.39, 2536.84, 0.0],
];
