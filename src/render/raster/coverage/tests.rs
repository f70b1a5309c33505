use super::*;

/// Exact-union reference: the fraction of `n x n` regular sub-samples of pixel `(x, y)`
/// within `r` of the polyline (distance to every chord).
pub(crate) fn reference(path: &[[f64; 2]], r: f64, x: usize, y: usize, n: usize) -> f64 {
    let mut inside = 0;
    for j in 0..n {
        for i in 0..n {
            let p = [
                x as f64 + (i as f64 + 0.5) / n as f64,
                y as f64 + (j as f64 + 0.5) / n as f64,
            ];
            let near = if path.len() == 1 {
                (p[0] - path[0][0]).hypot(p[1] - path[0][1]) <= r
            } else {
                path.windows(2)
                    .any(|w| segment_distance(p, w[0], w[1]) <= r)
            };
            inside += usize::from(near);
        }
    }
    inside as f64 / (n * n) as f64
}

pub(crate) fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let s = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - s * dx).hypot(p[1] - a[1] - s * dy)
}

/// Mean and largest error over the pixels within 2 px of the stroke.
fn errors(path: &[[f64; 2]], r: f64, w: usize, h: usize) -> (f64, f64) {
    let mut canvas = MaskCanvas::new(w as u32, h as u32);
    canvas.stroke(path, r, false);
    let (mut sum, mut max, mut count) = (0.0f64, 0.0f64, 0usize);
    for y in 0..h {
        for x in 0..w {
            let c = [x as f64 + 0.5, y as f64 + 0.5];
            let d = if path.len() == 1 {
                (c[0] - path[0][0]).hypot(c[1] - path[0][1])
            } else {
                path.windows(2)
                    .map(|s| segment_distance(c, s[0], s[1]))
                    .fold(f64::INFINITY, f64::min)
            };
            if d > r + 2.0 {
                continue;
            }
            let ours = f64::from(canvas.samples(x, y)) / 64.0;
            let exact = reference(path, r, x, y, 16);
            let e = (ours - exact).abs();
            sum += e;
            max = max.max(e);
            count += 1;
        }
    }
    (sum / count as f64, max)
}

/// The table's mask for offset `d` (as `fill_convex` indexes it).
fn half_plane(t: &'static [u64], row: usize, d: f64) -> u64 {
    let room = (d * 65536.0) as i64 + (DMAX * 65536.0) as i64;
    row_slice(t, row)[((room >> 9) + 1).clamp(0, ROW as i64 - 1) as usize]
}

#[test]
fn the_table_has_the_samples_on_the_inner_side() {
    let t = table();
    assert_eq!(t.len(), ANGLES * ROW);
    // A vertical line through the centre, inside to the left (u = +x): half the samples.
    assert_eq!(half_plane(t, row_of(1.0, 0.0), 0.0).count_ones(), 32);
    assert_eq!(half_plane(t, row_of(1.0, 0.0), 0.25).count_ones(), 48);
    assert_eq!(half_plane(t, row_of(0.0, 1.0), -0.25).count_ones(), 16);
    assert_eq!(half_plane(t, row_of(1.0, 1.0), 0.8), FULL);
    assert_eq!(half_plane(t, row_of(1.0, 1.0), -0.8), 0);
}

#[test]
fn coverage_is_near_the_exact_union_on_hard_cases() {
    let cases: Vec<(&str, Vec<[f64; 2]>, f64)> = vec![
        ("diagonal", vec![[3.3, 4.1], [40.7, 27.9]], 1.5),
        ("thin", vec![[3.3, 4.1], [40.7, 20.2]], 0.5),
        (
            "sharp bend",
            vec![[5.2, 30.3], [25.1, 6.4], [44.8, 29.7]],
            1.5,
        ),
        ("cusp", vec![[5.0, 20.0], [40.0, 20.5], [6.0, 21.5]], 1.5),
        (
            "two passes 2 px apart",
            vec![[4.0, 10.0], [44.0, 10.0], [44.0, 13.5], [4.0, 13.5]],
            1.0,
        ),
        ("dot", vec![[20.3, 20.6]], 2.0),
        // Discs across the tiles' edges (32 px) and off the image's four sides.
        (
            "off the edges",
            vec![[-1.2, 10.3], [31.6, -0.8], [32.4, 33.1], [50.6, 47.4]],
            1.5,
        ),
        ("thick", vec![[8.0, 8.0], [40.0, 30.0], [12.0, 40.0]], 5.0),
    ];
    for (name, path, r) in cases {
        let (mean, max) = errors(&path, r, 50, 48);
        eprintln!("{name}: mean {mean:.4}, max {max:.4}");
        assert!(
            mean <= 0.02 && max <= 0.2,
            "{name}: mean {mean:.4}, max {max:.4}"
        );
    }
}

/// A chord's rectangle walked within its box widened by [`CHORD_REACH`] sets the same
/// samples as walked within the box widened by [`DMAX`]: the rows and columns left out
/// held none. Random chords of every direction, 0.05 to 12 px long, half-widths 0.3 to 16
/// px, at every sub-pixel position, some of them off the image's edges. (The narrower walk
/// visits some of the wider one's pixels with the same rooms, so its masks are subsets of
/// the wider one's: equal counts are equal masks. A reach of -0.02 px fails.)
#[test]
fn chords_walked_within_their_reach_set_every_sample() {
    let (w, h) = (48usize, 40usize);
    let table = table();
    let mut next = crate::test_util::uniform(0x9e37_79b9_7f4a_7c15);
    for _ in 0..3000 {
        let a = [next() * 56.0 - 4.0, next() * 48.0 - 4.0];
        let (angle, len) = (next() * std::f64::consts::TAU, 0.05 + next() * 12.0);
        let b = [a[0] + len * angle.cos(), a[1] + len * angle.sin()];
        let r = 0.3 + next() * next() * 15.7;
        let mut near = MaskCanvas::new(w as u32, h as u32);
        let mut wide = MaskCanvas::new(w as u32, h as u32);
        near.chord_reaching(table, a, b, r, CHORD_REACH);
        wide.chord_reaching(table, a, b, r, DMAX);
        for y in 0..h {
            for x in 0..w {
                assert_eq!(
                    near.samples(x, y),
                    wide.samples(x, y),
                    "chord {a:?} {b:?} r {r} at ({x}, {y})"
                );
            }
        }
    }
}
