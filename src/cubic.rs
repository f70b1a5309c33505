//! Small polynomial helpers shared by the geometry modules.

/// The smallest and largest value of `f(u) = a u^3 + b u^2 + c u + d` over `u` in `[0, w]`:
/// the ends and the roots of `f'(u) = 3a u^2 + 2b u + c` inside, the quadratic solved in
/// the cancellation-free form `q = -(B + sign(B) sqrt(B^2 - 4AC)) / 2`, roots `q / A`, `C / q`.
pub(crate) fn cubic_range(a: f64, b: f64, c: f64, d: f64, w: f64) -> (f64, f64) {
    let f = |u: f64| ((a * u + b) * u + c) * u + d;
    let end = f(w);
    let (mut lo, mut hi) = (d.min(end), d.max(end));
    let mut visit = |u: f64| {
        if u > 0.0 && u < w {
            let v = f(u);
            lo = lo.min(v);
            hi = hi.max(v);
        }
    };
    let (qa, qb, qc) = (3.0 * a, 2.0 * b, c);
    if qa == 0.0 {
        if qb != 0.0 {
            visit(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let q = -0.5 * (qb + qb.signum() * disc.sqrt());
            if q != 0.0 {
                visit(q / qa);
                visit(qc / q);
            }
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::cubic_range;

    #[test]
    fn finds_interior_extremes() {
        // f(u) = u^3 - 3u on [0, 2]: minimum -2 at u = 1, maximum 2 at u = 2.
        assert_eq!(cubic_range(1.0, 0.0, -3.0, 0.0, 2.0), (-2.0, 2.0));
        // A parabola -(u - 1)^2 + 1 on [0, 3]: max 1 at u = 1, min -3 at u = 3.
        let (lo, hi) = cubic_range(0.0, -1.0, 2.0, 0.0, 3.0);
        assert_eq!((lo, hi), (-3.0, 1.0));
        // Constant.
        assert_eq!(cubic_range(0.0, 0.0, 0.0, 5.0, 1.0), (5.0, 5.0));
    }
}
