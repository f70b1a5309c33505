//! Row spans of a convex piece: where on a row every edge leaves room, so that the fill walks
//! only those pixels instead of the piece's whole bounding box.

/// The pixels `[lo, hi)` of a row, within `[x0, x1)`, where every edge's room
/// `start[k] - dx[k] (x - x0)` is not negative (fixed point; elsewhere some edge's mask is
/// the empty one, so the pixel would OR in nothing). An edge with `dx[k] == 0` constrains
/// nothing unless its room is negative everywhere. Empty spans are `(x0, x0)`.
///
/// `inv[k]` is `1 / dx[k]` (any value where `dx[k] == 0`): the quotients are taken in floating
/// point and corrected to the exact integer ones, with no integer division (42-95 cycles
/// each on some x86-64 cores, and asked for up to four times a row).
#[inline]
pub(super) fn span(
    start: &[i64; 4],
    dx: &[i64; 4],
    inv: &[f64; 4],
    x0: usize,
    x1: usize,
) -> (usize, usize) {
    // Offsets from x0; a row is far shorter than i64's range.
    let n = i64::try_from(x1.saturating_sub(x0)).unwrap_or(i64::MAX);
    let (mut lo, mut hi) = (0i64, n);
    for k in 0..4 {
        let (s, d) = (start[k], dx[k]);
        if d > 0 {
            // Room falls along the row: x - x0 <= s / d.
            if s < 0 {
                return (x0, x0);
            }
            hi = hi.min(floor_div(s, d, inv[k]).saturating_add(1));
        } else if d < 0 {
            // Room rises: x - x0 >= ceil(-s / -d) while it is negative.
            if s < 0 {
                lo = lo.max(ceil_div(-s, -d, -inv[k]));
            }
        } else if s < 0 {
            return (x0, x0);
        }
    }
    if lo >= hi {
        (x0, x0)
    } else {
        (x0 + lo as usize, x0 + hi as usize)
    }
}

/// `floor(a / b)` for `a >= 0`, `b > 0`, given `inv ~ 1 / b`. Below 2^52 the float
/// quotient is within a part in 2^50 of `a / b`, so its truncation is the floor or one off
/// either way, and one remainder sets it right. Larger rooms (not met in a figure) divide.
#[inline(always)]
fn floor_div(a: i64, b: i64, inv: f64) -> i64 {
    if a >= 1 << 52 {
        return a / b;
    }
    let q = (a as f64 * inv) as i64;
    let r = a - q * b;
    q - i64::from(r < 0) + i64::from(r >= b)
}

/// `ceil(a / b)` for `a >= 0`, `b > 0`, given `inv ~ 1 / b`.
#[inline(always)]
fn ceil_div(a: i64, b: i64, inv: f64) -> i64 {
    floor_div(a + (b - 1), b, inv)
}

#[cfg(test)]
mod tests {
    use super::span as span_with;
    use crate::test_util::xorshift;

    /// The span with the reciprocals made here.
    fn span(start: &[i64; 4], dx: &[i64; 4], x0: usize, x1: usize) -> (usize, usize) {
        span_with(start, dx, &dx.map(|d| 1.0 / d as f64), x0, x1)
    }

    #[test]
    fn spans_are_where_every_edge_has_room() {
        // Unused edges (no slope, endless room) constrain nothing.
        let free = i64::MAX / 4;
        assert_eq!(span(&[free; 4], &[0; 4], 3, 10), (3, 10));
        // Room 5 falling by 2 a pixel: x - 3 <= 2.5, so pixels 3, 4, 5.
        assert_eq!(span(&[5, free, free, free], &[2, 0, 0, 0], 3, 10), (3, 6));
        // Room -5 rising by 2 a pixel: x - 3 >= 2.5, so from pixel 6.
        assert_eq!(
            span(&[-5, free, free, free], &[-2, 0, 0, 0], 3, 10),
            (6, 10)
        );
        // Both at once leave nothing.
        assert_eq!(span(&[5, -5, free, free], &[2, -2, 0, 0], 3, 10), (3, 3));
        // A flat edge with no room empties the row.
        assert_eq!(span(&[-1, free, free, free], &[0; 4], 3, 10), (3, 3));
        // Exactly zero room is inside; the span stops at the row's end.
        assert_eq!(span(&[4, free, free, free], &[2, 0, 0, 0], 0, 10), (0, 3));
        assert_eq!(
            span(&[400, free, free, free], &[2, 0, 0, 0], 0, 10),
            (0, 10)
        );
    }

    /// Brute force: the span is exactly the pixels where every room is not negative.
    #[test]
    fn spans_match_brute_force() {
        let mut state: u64 = 99;
        let mut next = move |m: i64| (xorshift(&mut state) % (2 * m as u64 + 1)) as i64 - m;
        for _ in 0..20_000 {
            let start = [next(300), next(300), next(300), next(300)];
            let dx = [next(40), next(40), next(40), next(40)];
            let (x0, x1) = (5, 5 + next(20).unsigned_abs() as usize);
            let inside: Vec<usize> = (x0..x1)
                .filter(|&x| (0..4).all(|k| start[k] - dx[k] * (x - x0) as i64 >= 0))
                .collect();
            let (lo, hi) = span(&start, &dx, x0, x1);
            assert_eq!((lo..hi).collect::<Vec<_>>(), inside, "{start:?} {dx:?}");
        }
    }

    /// The rule by integer division (as it was computed before the reciprocals).
    fn span_by_division(start: &[i64; 4], dx: &[i64; 4], x0: usize, x1: usize) -> (usize, usize) {
        let (mut lo, mut hi) = (x0, x1);
        let at = |steps: i64| x0.saturating_add(usize::try_from(steps).unwrap_or(usize::MAX));
        for k in 0..4 {
            let (s, d) = (start[k], dx[k]);
            if d > 0 {
                if s < 0 {
                    return (x0, x0);
                }
                hi = hi.min(at(s / d).saturating_add(1));
            } else if d < 0 {
                if s < 0 {
                    lo = lo.max(at((-s + (-d) - 1) / (-d)));
                }
            } else if s < 0 {
                return (x0, x0);
            }
        }
        if lo >= hi { (x0, x0) } else { (lo, hi) }
    }

    /// Fixed-point rooms and slopes as pieces make them (rooms of thousands of pixels times
    /// 65 536, slopes up to 65 536), exact multiples included: the same spans as division.
    #[test]
    fn spans_match_division_at_full_scale() {
        let mut state: u64 = 7;
        let mut next = move |m: u64| xorshift(&mut state) % m;
        for i in 0..200_000 {
            let mut start = [i64::MAX / 4; 4];
            let mut dx = [0i64; 4];
            for k in 0..(1 + next(4) as usize) {
                dx[k] = next(131_073) as i64 - 65_536;
                start[k] = match i % 3 {
                    // An exact multiple of the slope: a room of exactly zero on some pixel.
                    0 => dx[k] * (next(4000) as i64 - 2000),
                    1 => next(2_000_000_000) as i64 - 1_000_000_000,
                    _ => next(2_000_000) as i64 - 1_000_000,
                };
            }
            let x0 = next(3000) as usize;
            let x1 = x0 + next(4000) as usize;
            assert_eq!(
                span(&start, &dx, x0, x1),
                span_by_division(&start, &dx, x0, x1),
                "{start:?} {dx:?} {x0} {x1}"
            );
        }
    }
}
