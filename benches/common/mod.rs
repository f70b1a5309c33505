//! Data shared by the benches.

use splinefig::input::Curve;

/// A deterministic 2D random walk of `n` points (steps uniform in [-0.5, 0.5] per axis).
pub fn random_walk(n: usize) -> Curve {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut p = [0.0f64; 3];
    let points = (0..n)
        .map(|_| {
            p[0] += next();
            p[1] += next();
            p
        })
        .collect();
    Curve {
        name: None,
        points,
        dim: 2,
        t: None,
        labels: None,
        lines: (1..=n).collect(),
        ..Curve::default()
    }
}

/// The points of [`random_walk`]'s `n`-point walk, as `[x, y]`.
#[allow(dead_code)]
pub fn random_walk_points(n: usize) -> Vec<[f64; 2]> {
    random_walk(n).points.iter().map(|p| [p[0], p[1]]).collect()
}

/// The random walk of [`random_walk`] as CSV text (`x,y` header, six decimals, as
/// instruments and spreadsheets write them).
/// With `full`, every number in its shortest round-trip form (up to 17 digits).
#[allow(dead_code)]
pub fn random_walk_csv(n: usize, full: bool) -> Vec<u8> {
    use std::io::Write;
    let curve = random_walk(n);
    let mut out = Vec::with_capacity(n * 40);
    out.extend_from_slice(b"x,y\n");
    for p in &curve.points {
        let (x, y) = (p[0] * 1000.0, p[1] * 1000.0);
        if full {
            writeln!(out, "{x:?},{y:?}").unwrap();
        } else {
            writeln!(out, "{x:.6},{y:.6}").unwrap();
        }
    }
    out
}

/// `n` noisy measurements of sin(x), x evenly spaced on [0, 10]: y = sin x + 0.3 u with u
/// from the xorshift64 generator of [`random_walk`] (uniform in [-0.5, 0.5]), the data of
/// the smoothing benches; benches/peers/smoothing.py makes the same numbers for scipy.
#[allow(dead_code)]
pub fn noisy_sine(n: usize) -> Curve {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let points = (0..n)
        .map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let u = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            let x = 10.0 * i as f64 / (n - 1) as f64;
            [x, x.sin() + 0.3 * u, 0.0]
        })
        .collect();
    Curve {
        points,
        dim: 2,
        lines: (1..=n).collect(),
        ..Curve::default()
    }
}
