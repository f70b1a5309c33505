//! Clipping polylines and segments to the plot rectangle.

pub(super) fn inside(p: [f64; 2], r: [f64; 4]) -> bool {
    p[0] >= r[0] && p[0] <= r[2] && p[1] >= r[1] && p[1] <= r[3]
}

/// Cuts a polyline to the rectangle `[left, top, right, bottom]` (Liang-Barsky on each
/// chord), starting a new path wherever the curve leaves and re-enters.
/// [`clip_polyline`] appending to `paths`, and taking `pts` as it is (no copy) when every
/// vertex is inside: the common case.
pub(super) fn clip_into(pts: Vec<[f64; 2]>, r: [f64; 4], paths: &mut Vec<Vec<[f64; 2]>>) {
    if pts.is_empty() {
        return;
    }
    if pts.iter().all(|&p| inside(p, r)) {
        paths.push(pts);
    } else {
        paths.extend(clip_polyline(&pts, r));
    }
}

pub(super) fn clip_polyline(pts: &[[f64; 2]], r: [f64; 4]) -> Vec<Vec<[f64; 2]>> {
    let mut paths: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    if pts.len() == 1 {
        return vec![pts.to_vec()];
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        if inside(a, r) && inside(b, r) {
            if current.is_empty() {
                current.push(a);
            }
            current.push(b);
            continue;
        }
        match clip_segment(a, b, r) {
            Some((p, q)) => {
                if current.last() != Some(&p) {
                    if current.len() > 1 {
                        paths.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(p);
                }
                current.push(q);
                if q != b {
                    paths.push(std::mem::take(&mut current));
                }
            }
            None => {
                if current.len() > 1 {
                    paths.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        paths.push(current);
    }
    paths
}

/// Liang-Barsky: the part of the segment `a`-`b` inside the rectangle, if any.
pub(super) fn clip_segment(a: [f64; 2], b: [f64; 2], r: [f64; 4]) -> Option<([f64; 2], [f64; 2])> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a[0] - r[0]),
        (dx, r[2] - a[0]),
        (-dy, a[1] - r[1]),
        (dy, r[3] - a[1]),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| [a[0] + t * dx, a[1] + t * dy];
    Some((
        if t0 > 0.0 { at(t0) } else { a },
        if t1 < 1.0 { at(t1) } else { b },
    ))
}
