//! Placing text and boxes so that nothing collides: point labels (candidate positions
//! around each point, dropped when none is free) and the legend (a free spot inside the
//! plot, else the spot that covers the least).

use super::clip_segment;

/// An axis-aligned box `[left, top, right, bottom]`, pixels.
pub(super) type Rect = [f64; 4];

fn overlaps(a: Rect, b: Rect) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

fn within(a: Rect, region: Rect) -> bool {
    a[0] >= region[0] && a[1] >= region[1] && a[2] <= region[2] && a[3] <= region[3]
}

/// A uniform grid of boxes and segments for overlap queries.
pub(super) struct Obstacles {
    cell: f64,
    cols: usize,
    rows: usize,
    cells: Vec<Vec<u32>>,
    boxes: Vec<Rect>,
    seg_cells: Vec<Vec<u32>>,
    segments: Vec<([f64; 2], [f64; 2])>,
}

impl Obstacles {
    /// An empty index over an image of `width` x `height` pixels.
    pub fn new(width: f64, height: f64, cell: f64) -> Obstacles {
        let cols = ((width / cell).ceil() as usize).clamp(1, 4096);
        let rows = ((height / cell).ceil() as usize).clamp(1, 4096);
        Obstacles {
            cell,
            cols,
            rows,
            cells: vec![Vec::new(); cols * rows],
            boxes: Vec::new(),
            seg_cells: vec![Vec::new(); cols * rows],
            segments: Vec::new(),
        }
    }

    fn span(&self, r: Rect) -> Option<(usize, usize, usize, usize)> {
        if !r.iter().all(|v| v.is_finite()) {
            return None;
        }
        let c = |v: f64, n: usize| ((v / self.cell).floor().max(0.0) as usize).min(n - 1);
        Some((
            c(r[0], self.cols),
            c(r[2], self.cols),
            c(r[1], self.rows),
            c(r[3], self.rows),
        ))
    }

    /// Adds a box.
    pub fn add_box(&mut self, r: Rect) {
        let Some((x0, x1, y0, y1)) = self.span(r) else {
            return;
        };
        let id = self.boxes.len() as u32;
        self.boxes.push(r);
        for y in y0..=y1 {
            for x in x0..=x1 {
                self.cells[y * self.cols + x].push(id);
            }
        }
    }

    /// Adds every segment of a polyline.
    pub fn add_polyline(&mut self, pts: &[[f64; 2]]) {
        for w in pts.windows(2) {
            let r = [
                w[0][0].min(w[1][0]),
                w[0][1].min(w[1][1]),
                w[0][0].max(w[1][0]),
                w[0][1].max(w[1][1]),
            ];
            let Some((x0, x1, y0, y1)) = self.span(r) else {
                continue;
            };
            // A very long segment is split by the cells it crosses only roughly: its box.
            if (x1 - x0 + 1) * (y1 - y0 + 1) > 4096 {
                continue;
            }
            let id = self.segments.len() as u32;
            self.segments.push((w[0], w[1]));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    self.seg_cells[y * self.cols + x].push(id);
                }
            }
        }
    }

    /// True when `r` overlaps a box.
    pub fn hits_box(&self, r: Rect) -> bool {
        let Some((x0, x1, y0, y1)) = self.span(r) else {
            return true;
        };
        (y0..=y1).any(|y| {
            (x0..=x1).any(|x| {
                self.cells[y * self.cols + x]
                    .iter()
                    .any(|&i| overlaps(self.boxes[i as usize], r))
            })
        })
    }

    /// How much of the data `r` covers, pixels: the length of the segments inside it,
    /// and the side of every box (marker) it overlaps.
    pub fn coverage(&self, r: Rect) -> f64 {
        let Some((x0, x1, y0, y1)) = self.span(r) else {
            return f64::INFINITY;
        };
        let mut seen_seg = vec![false; self.segments.len()];
        let mut seen_box = vec![false; self.boxes.len()];
        let mut total = 0.0;
        for y in y0..=y1 {
            for x in x0..=x1 {
                for &i in &self.seg_cells[y * self.cols + x] {
                    if !std::mem::replace(&mut seen_seg[i as usize], true) {
                        let (a, b) = self.segments[i as usize];
                        if let Some((p, q)) = clip_segment(a, b, r) {
                            total += (q[0] - p[0]).hypot(q[1] - p[1]);
                        }
                    }
                }
                for &i in &self.cells[y * self.cols + x] {
                    let bx = self.boxes[i as usize];
                    if !std::mem::replace(&mut seen_box[i as usize], true) && overlaps(bx, r) {
                        total += (bx[2] - bx[0]).max(bx[3] - bx[1]);
                    }
                }
            }
        }
        total
    }

    /// True when a segment crosses `r`.
    pub fn hits_segment(&self, r: Rect) -> bool {
        let Some((x0, x1, y0, y1)) = self.span(r) else {
            return true;
        };
        (y0..=y1).any(|y| {
            (x0..=x1).any(|x| {
                self.seg_cells[y * self.cols + x].iter().any(|&i| {
                    let (a, b) = self.segments[i as usize];
                    clip_segment(a, b, r).is_some()
                })
            })
        })
    }
}

/// A label to place: the point, the preferred direction (unit), the label's size.
pub(super) struct LabelRequest {
    pub point: [f64; 2],
    pub normal: [f64; 2],
    pub width: f64,
    pub height: f64,
    /// Distance from the point to the nearest edge of the label box, pixels.
    pub clearance: f64,
}

/// Places labels in order: for each, the first candidate position (the preferred
/// direction, then the eight compass directions nearest it first) whose box stays inside
/// `region` and overlaps no obstacle box and no label placed before; a position that also
/// crosses no curve is preferred. Returns the box centres, `None` for a label dropped.
#[cfg(test)]
fn place_labels(
    requests: &[LabelRequest],
    obstacles: &mut Obstacles,
    region: Rect,
) -> Vec<Option<[f64; 2]>> {
    requests
        .iter()
        .map(|q| place_one(q, obstacles, region))
        .collect()
}

/// Places one label (see [`place_labels`]): its centre, or `None` when no candidate is
/// free. The label's box is added to `obstacles`.
pub(super) fn place_one(
    q: &LabelRequest,
    obstacles: &mut Obstacles,
    region: Rect,
) -> Option<[f64; 2]> {
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let compass = [
        [1.0, 0.0],
        [s, -s],
        [0.0, -1.0],
        [-s, -s],
        [-1.0, 0.0],
        [-s, s],
        [0.0, 1.0],
        [s, s],
    ];
    {
        let mut dirs: Vec<[f64; 2]> = vec![q.normal];
        let mut rest = compass.to_vec();
        rest.sort_by(|a, b| {
            let da = a[0] * q.normal[0] + a[1] * q.normal[1];
            let db = b[0] * q.normal[0] + b[1] * q.normal[1];
            db.total_cmp(&da)
        });
        dirs.extend(rest);
        let boxes: Vec<Rect> = dirs
            .iter()
            .map(|n| {
                let half = (n[0].abs() * q.width + n[1].abs() * q.height) / 2.0;
                let d = q.clearance + half;
                let c = [q.point[0] + n[0] * d, q.point[1] + n[1] * d];
                [
                    c[0] - q.width / 2.0,
                    c[1] - q.height / 2.0,
                    c[0] + q.width / 2.0,
                    c[1] + q.height / 2.0,
                ]
            })
            .collect();
        let free = |r: &Rect| within(*r, region) && !obstacles.hits_box(*r);
        let chosen = boxes
            .iter()
            .find(|r| free(r) && !obstacles.hits_segment(**r))
            .or_else(|| boxes.iter().find(|r| free(r)))
            .copied();
        match chosen {
            Some(r) => {
                obstacles.add_box(r);
                Some([(r[0] + r[2]) / 2.0, (r[1] + r[3]) / 2.0])
            }
            None => None,
        }
    }
}

/// The first of the candidate positions for a `w` x `h` box inside `plot` (corners, then
/// the middles of the edges) that covers no curve segment and no marker box, `pad` pixels
/// in from the plot's edge; `None` when every one covers something.
pub(super) fn free_spot(
    w: f64,
    h: f64,
    plot: Rect,
    pad: f64,
    obstacles: &Obstacles,
) -> Option<Rect> {
    spots(w, h, plot, pad).into_iter().find(|r| {
        let grown = [r[0] - 2.0, r[1] - 2.0, r[2] + 2.0, r[3] + 2.0];
        !obstacles.hits_box(grown) && !obstacles.hits_segment(grown)
    })
}

/// The spot of [`spots`] that covers the least of the data (matplotlib's `loc="best"`),
/// the first of equals; `None` when the box does not fit the plot at all.
pub(super) fn least_covered_spot(
    w: f64,
    h: f64,
    plot: Rect,
    pad: f64,
    obstacles: &Obstacles,
) -> Option<Rect> {
    let mut best: Option<(f64, Rect)> = None;
    for r in spots(w, h, plot, pad) {
        let c = obstacles.coverage(r);
        if best.is_none_or(|(b, _)| c < b) {
            best = Some((c, r));
        }
    }
    best.map(|(_, r)| r)
}

/// The places a `w` x `h` box may take inside `plot`, `pad` from its edges, in the order
/// they are preferred: the four corners (upper right first), then the four edge centres.
fn spots(w: f64, h: f64, plot: Rect, pad: f64) -> Vec<Rect> {
    let [l, t, r, b] = plot;
    let (xl, xr, xm) = (l + pad, r - pad - w, (l + r - w) / 2.0);
    let (yt, yb, ym) = (t + pad, b - pad - h, (t + b - h) / 2.0);
    let spots = [
        [xr, yt],
        [xl, yt],
        [xr, yb],
        [xl, yb],
        [xm, yt],
        [xm, yb],
        [xr, ym],
        [xl, ym],
    ];
    spots
        .iter()
        .map(|s| [s[0], s[1], s[0] + w, s[1] + h])
        .filter(|r| within(*r, plot))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_avoid_each_other_and_leave_the_region_alone() {
        let mut obs = Obstacles::new(200.0, 100.0, 16.0);
        let req = |x: f64| LabelRequest {
            point: [x, 50.0],
            normal: [0.0, -1.0],
            width: 40.0,
            height: 12.0,
            clearance: 4.0,
        };
        // Three points 10 px apart: the labels go above, below, and the third is dropped or
        // moved aside; never on top of each other.
        let placed = place_labels(
            &[req(100.0), req(110.0), req(120.0)],
            &mut obs,
            [0.0, 0.0, 200.0, 100.0],
        );
        let boxes: Vec<Rect> = placed
            .iter()
            .flatten()
            .map(|c| [c[0] - 20.0, c[1] - 6.0, c[0] + 20.0, c[1] + 6.0])
            .collect();
        for (i, a) in boxes.iter().enumerate() {
            assert!(within(*a, [0.0, 0.0, 200.0, 100.0]));
            for b in &boxes[..i] {
                assert!(!overlaps(*a, *b), "{a:?} {b:?}");
            }
        }
        // At the image's edge the label goes inwards.
        let mut obs = Obstacles::new(200.0, 100.0, 16.0);
        let edge = LabelRequest {
            point: [2.0, 50.0],
            normal: [-1.0, 0.0],
            ..req(0.0)
        };
        let c = place_labels(&[edge], &mut obs, [0.0, 0.0, 200.0, 100.0])[0].unwrap();
        assert!(c[0] - 20.0 >= 0.0);
    }
}
