//! Row spans of a convex piece: where on a row every edge leaves room, so that the fill walks
//! only those pixels instead of the piece's whole bounding box.

/// The pixels `[lo, hi)` of a row, within `[x0, x1)`, where every edge's room
/// `start[k] - dx[k] (x - x0)` is not negative (fixed point; elsewhere some edge's mask is
/// the empty one, so the pixel would OR in nothing). An edge with `dx[k] == 0` constrains
/// nothing unless its room is negative everywhere. Empty spans are `(x0, x0)`.
#[inline]
pub(super) fn span(start: &[i64; 4], dx: &[i64; 4], x0: usize, x1: usize) -> (usize, usize) {
    let (mut lo, mut hi) = (x0, x1);
    let at = |steps: i64| x0.saturating_add(usize::try_from(steps).unwrap_or(usize::MAX));
    for k in 0..4 {
        let (s, d) = (start[k], dx[k]);
        if d > 0 {
            // Room falls along the row: x - x0 <= s / d.
            if s < 0 {
                return (x0, x0);
            }
            hi = hi.min(at(s / d).saturating_add(1));
        } else if d < 0 {
            // Room rises: x - x0 >= ceil(-s / -d) while it is negative.
            if s < 0 {
                lo = lo.max(at((-s + (-d) - 1) / (-d)));
            }
        } else if s < 0 {
            return (x0, x0);
        }
    }
    if lo >= hi { (x0, x0) } else { (lo, hi) }
}

#[cfg(test)]
mod tests {
    use super::span;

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
        let mut next = move |m: i64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % (2 * m as u64 + 1)) as i64 - m
        };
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
}
