//! Turning splines into points: fixed sampling per segment (the article's tables),
//! flattening into polylines within a guaranteed tolerance, and arc length.

use crate::cubic::cubic_range;
use crate::error::{Error, Result};
use crate::spline::{CubicSpline, Segment};

mod arc;
mod piece;
mod runs;
mod sample;

pub use arc::*;
use piece::{Piece, Scratch};
pub(crate) use runs::flatten_fast_runs;
pub use sample::*;

/// Default flattening tolerance for rendering: 0.1 device pixel.
pub const DEFAULT_TOLERANCE: f64 = 0.1;

/// Safety cap on the vertices and samples of one run (every curve of a figure or of a
/// `sample` together). A tolerance or sampling that would need more is refused with
/// [`Error::LimitExceeded`] before the memory is taken (10 million vertices are about 360 MB
/// while flattening).
pub const MAX_VERTICES: usize = 10_000_000;

/// One point sampled on a spline.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::sample_per_segment};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let mid = sample_per_segment(s.as_inner(), 2)?[1]; // t = 0.5 in segment 0
/// assert_eq!((mid.segment, mid.t), (0, 0.5));
/// let (p, d) = (s.eval(0.5), s.deriv(0.5));
/// assert_eq!((mid.point, mid.deriv), ([p.x, p.y, 0.0], [d.x, d.y, 0.0]));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// 0-based segment index (the last knot belongs to the last segment).
    pub segment: usize,
    /// Parameter value.
    pub t: f64,
    /// Position (z = 0 for 2D), data units.
    pub point: [f64; 3],
    /// `dP/dt`, data units per unit of t.
    pub deriv: [f64; 3],
}

/// An affine map from data coordinates to output coordinates: `p' = L p + T` with a 3x3
/// linear part (row-major) and a translation. For rendering, the output is device pixels
/// and the third row is zero (a projection onto the image plane).
///
/// ```
/// use splinefig::flatten::Affine;
/// // Data to pixels: 100 px per unit, y down, origin at (10, 210).
/// let to_px = Affine { linear: [[100.0, 0.0, 0.0], [0.0, -100.0, 0.0], [0.0, 0.0, 0.0]], translation: [10.0, 210.0, 0.0] };
/// assert_eq!(to_px.apply([1.0, 1.0, 0.0]), [110.0, 110.0, 0.0]);
/// assert_eq!(Affine::IDENTITY.apply([1.0, 2.0, 3.0]), [1.0, 2.0, 3.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine {
    /// Linear part, `linear[row][column]`.
    pub linear: [[f64; 3]; 3],
    /// Translation.
    pub translation: [f64; 3],
}

impl Affine {
    /// The identity: output units are data units.
    pub const IDENTITY: Affine = Affine {
        linear: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        translation: [0.0; 3],
    };

    /// Applies the linear part only (to a direction or a polynomial coefficient).
    #[inline]
    pub fn apply_linear(&self, v: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|r| {
            self.linear[r][0] * v[0] + self.linear[r][1] * v[1] + self.linear[r][2] * v[2]
        })
    }

    /// Applies the map to a point.
    #[inline]
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let l = self.apply_linear(p);
        std::array::from_fn(|r| l[r] + self.translation[r])
    }
}

/// A flattened curve: vertices in output units with the spline parameter of each.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{Affine, flatten}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let (line, _) = flatten(s.as_inner(), &Affine::IDENTITY, 1e-3)?;
/// assert_eq!((line.points.len(), line.t.len(), line.segment.len()), (line.len(), line.len(), line.len()));
/// assert_eq!((line.t[0], *line.t.last().unwrap()), (0.0, 2.0));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Polyline {
    /// Vertices in output units (for rendering: device pixels; z is 0 after projection).
    pub points: Vec<[f64; 3]>,
    /// The spline parameter t of each vertex.
    pub t: Vec<f64>,
    /// The 0-based segment of each vertex (a segment's end vertex belongs to it).
    pub segment: Vec<u32>,
}

impl Polyline {
    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    fn push(&mut self, p: [f64; 3], t: f64, segment: usize) {
        self.points.push(p);
        self.t.push(t);
        self.segment.push(segment as u32);
    }
}

/// Where flattening puts its vertices: a full [`Polyline`] (points, parameters, segments)
/// or only the 2D points a rasteriser needs (a third of the memory, no copy after).
trait VertexSink {
    fn vertex_count(&self) -> usize;
    fn push_vertex(&mut self, p: [f64; 3], t: f64, segment: usize);
    /// Replaces the last vertex (a segment ends exactly at its knot).
    fn set_last(&mut self, p: [f64; 3], t: f64);
}

impl VertexSink for Polyline {
    fn vertex_count(&self) -> usize {
        self.points.len()
    }
    #[inline]
    fn push_vertex(&mut self, p: [f64; 3], t: f64, segment: usize) {
        self.push(p, t, segment);
    }
    fn set_last(&mut self, p: [f64; 3], t: f64) {
        if let (Some(q), Some(u)) = (self.points.last_mut(), self.t.last_mut()) {
            *q = p;
            *u = t;
        }
    }
}

impl VertexSink for Vec<[f64; 2]> {
    fn vertex_count(&self) -> usize {
        self.len()
    }
    #[inline]
    fn push_vertex(&mut self, p: [f64; 3], _t: f64, _segment: usize) {
        self.push([p[0], p[1]]);
    }
    fn set_last(&mut self, p: [f64; 3], _t: f64) {
        if let Some(q) = self.last_mut() {
            *q = [p[0], p[1]];
        }
    }
}

/// What [`flatten`] achieved, for `sample --stats`.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{Affine, flatten}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let (_, stats) = flatten(s.as_inner(), &Affine::IDENTITY, 1e-3)?;
/// assert_eq!(stats.segments, stats.vertices - 1);
/// assert!(stats.vertices <= stats.wang_count + 1); // never more than Wang's uniform bound
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlattenStats {
    /// Vertices produced.
    pub vertices: usize,
    /// Line segments produced (vertices - 1 per curve with segments).
    pub segments: usize,
    /// The optimal-count estimate: per spline segment
    /// `ceil((8 tol)^-1/2 * integral of sqrt(|C' x C''| / |C'|) dt)`, summed.
    pub optimal_estimate: usize,
    /// Uniform subdivision by Wang's bound, `ceil(sqrt(max|C''| / (8 tol)))` per segment, summed.
    pub wang_count: usize,
    /// The largest deviation bound of an accepted chord, in output units (<= tolerance).
    pub max_deviation: f64,
}

impl FlattenStats {
    /// Adds another curve's numbers.
    pub fn add(&mut self, other: &FlattenStats) {
        self.vertices += other.vertices;
        self.segments += other.segments;
        self.optimal_estimate += other.optimal_estimate;
        self.wang_count += other.wang_count;
        self.max_deviation = self.max_deviation.max(other.max_deviation);
    }
}

/// A cubic in output units over `s` in [0, 1]: `P(s) = a s^3 + b s^2 + c s + d`.
#[derive(Clone, Copy, Debug)]
struct Cubic {
    a: [f64; 3],
    b: [f64; 3],
    c: [f64; 3],
    d: [f64; 3],
}

impl Cubic {
    /// Segment `seg` mapped by `m`, reparameterized to s = u / h. The map is applied to
    /// the coefficients exactly (an affine map of a polynomial curve is the polynomial of
    /// the mapped coefficients), in f64.
    fn from_segment(seg: &Segment, m: &Affine) -> Cubic {
        let h = seg.h();
        let scale = |v: [f64; 3], f: f64| v.map(|x| x * f);
        Cubic {
            a: m.apply_linear(scale(seg.a, h * h * h)),
            b: m.apply_linear(scale(seg.b, h * h)),
            c: m.apply_linear(scale(seg.c, h)),
            d: m.apply(seg.d),
        }
    }

    #[inline]
    fn eval(&self, s: f64) -> [f64; 3] {
        std::array::from_fn(|k| ((self.a[k] * s + self.b[k]) * s + self.c[k]) * s + self.d[k])
    }

    #[inline]
    fn deriv(&self, s: f64) -> [f64; 3] {
        std::array::from_fn(|k| (3.0 * self.a[k] * s + 2.0 * self.b[k]) * s + self.c[k])
    }

    #[inline]
    fn deriv2(&self, s: f64) -> [f64; 3] {
        std::array::from_fn(|k| 6.0 * self.a[k] * s + 2.0 * self.b[k])
    }

    /// The length of the control polygon of the Bezier form (an upper bound of the arc).
    fn hull_length(&self) -> f64 {
        // Bezier points over s in [0, 1]: P0 = d, P1 = d + c/3, P2 = d + (2c + b)/3, P3 = ...
        let p1: [f64; 3] = std::array::from_fn(|k| self.c[k] / 3.0);
        let p2: [f64; 3] = std::array::from_fn(|k| (2.0 * self.c[k] + self.b[k]) / 3.0);
        let p3: [f64; 3] = std::array::from_fn(|k| self.a[k] + self.b[k] + self.c[k]);
        let d = |p: [f64; 3], q: [f64; 3]| norm(std::array::from_fn(|k| q[k] - p[k]));
        norm(p1) + d(p1, p2) + d(p2, p3)
    }

    /// Wang's bound: uniform subdivision into `ceil(sqrt(max|P''| / (8 tol)))` pieces keeps
    /// every chord within `tol` of the curve. `P''` is linear in s, so its largest norm is
    /// at an end.
    fn wang_count(&self, tol: f64) -> f64 {
        let m = norm(self.deriv2(0.0)).max(norm(self.deriv2(1.0)));
        (m / (8.0 * tol)).sqrt().ceil().max(1.0)
    }

    /// The optimal-density integrand `sqrt(|P' x P''| / |P'|)` (0 where `P' = 0`).
    #[inline]
    fn density(&self, s: f64) -> f64 {
        let d1 = self.deriv(s);
        let speed = norm(d1);
        if speed == 0.0 {
            return 0.0;
        }
        (norm(cross(d1, self.deriv2(s))) / speed).sqrt()
    }

    /// The deviation bound of the chord from `P(s0)` to `P(s1)`; see [`chord_deviation`].
    fn chord_deviation(&self, s0: f64, s1: f64) -> f64 {
        // Re-expand around s0 over r in [0, 1]: q(r) = P(s0 + w r) - P(s0).
        let w = s1 - s0;
        let alpha = self.a.map(|x| x * w * w * w);
        let beta: [f64; 3] = std::array::from_fn(|k| (3.0 * self.a[k] * s0 + self.b[k]) * w * w);
        let gamma = self.deriv(s0).map(|x| x * w);
        chord_deviation(alpha, beta, gamma)
    }
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// An upper bound on the distance from the cubic piece `q(r) = alpha r^3 + beta r^2 +
/// gamma r` (r in [0, 1], relative to its start) to its chord from `0` to `q(1)`, which is
/// also the two-sided Hausdorff distance between piece and chord.
///
/// In an orthonormal frame `(e, n1, n2)` with `e` along the chord, each coordinate of `q`
/// is a cubic in r whose extremes are exact ([`cubic_range`]). The distance from `q(r)` to
/// the chord segment is at most `sqrt(p1^2 + p2^2 + o^2)`, where `p1`, `p2` are the largest
/// perpendicular coordinates and `o` the largest overshoot of the along-chord coordinate
/// beyond `[0, L]`. For planar curves `n1` lies in the plane, `p2 = 0`, and with no overshoot
/// the bound is the exact maximum distance. The other direction is implied: the along-chord
/// coordinate moves continuously from 0 to L, so every chord point has a curve point at
/// most the bound away.
fn chord_deviation(alpha: [f64; 3], beta: [f64; 3], gamma: [f64; 3]) -> f64 {
    let end: [f64; 3] = std::array::from_fn(|k| alpha[k] + beta[k] + gamma[k]);
    let len = norm(end);
    if len < 1e-300 {
        // A closed or degenerate piece: the convex hull of its Bezier points bounds it.
        let p1 = gamma.map(|x| x / 3.0);
        let p2: [f64; 3] = std::array::from_fn(|k| (2.0 * gamma[k] + beta[k]) / 3.0);
        return norm(p1).max(norm(p2)).max(len);
    }
    let e = end.map(|x| x / len);
    // n1: towards the piece's middle, away from the chord (any perpendicular if on it).
    let mid: [f64; 3] = std::array::from_fn(|k| 0.125 * alpha[k] + 0.25 * beta[k] + 0.5 * gamma[k]);
    let along_mid = dot(mid, e);
    let off: [f64; 3] = std::array::from_fn(|k| mid[k] - along_mid * e[k]);
    let off_len = norm(off);
    let n1 = if off_len > 1e-12 * len {
        off.map(|x| x / off_len)
    } else {
        let guess = if e[2].abs() < 0.9 {
            [0.0, 0.0, 1.0]
        } else {
            [1.0, 0.0, 0.0]
        };
        let v = cross(cross(e, guess), e);
        let l = norm(v);
        v.map(|x| x / l)
    };
    let n2 = cross(e, n1);
    let range = |v: [f64; 3]| cubic_range(dot(alpha, v), dot(beta, v), dot(gamma, v), 0.0, 1.0);
    let (lo1, hi1) = range(n1);
    let (lo2, hi2) = range(n2);
    let (lo, hi) = range(e);
    let p1 = lo1.abs().max(hi1.abs());
    let p2 = lo2.abs().max(hi2.abs());
    let overshoot = (-lo).max(hi - len).max(0.0);
    (p1 * p1 + p2 * p2 + overshoot * overshoot).sqrt()
}

/// Gauss-Legendre nodes and weights on [-1, 1] (5 points).
const GL5: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];

/// Gauss-Legendre nodes and weights on [-1, 1] (3 points), for the density integral: it
/// only places vertices (the exact check guarantees the result), so 3 points suffice.
const GL3: [(f64, f64); 3] = [
    (0.0, 8.0 / 9.0),
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

/// Segments whose Wang count is at most this are cut uniformly (or left as one chord when
/// it is within the tolerance): for so few chords, careful placement gains nothing.
const SHORT_WANG: usize = 2;

/// Sub-intervals of the running density integral per spline segment, at most.
const MAX_DENSITY_STEPS: usize = 64;

/// Sub-intervals of the running density integral per spline segment, at least.
const DENSITY_STEPS_MIN: usize = 4;

/// Vertices per segment are placed for this fraction of the tolerance, so that few chords
/// need a split after the exact check (measured: fewest vertices in total on spline data).
const PLACEMENT_MARGIN: f64 = 1.02;

/// Re-placements of a segment's vertices before failing chords are split.
const PLACEMENT_RETRIES: usize = 2;

/// Fills `params` with `target + 1` parameters (0 and 1 included) at equal steps of the
/// tabulated running integral `cumulative` (linear between its nodes).
fn place(cumulative: &[f64], target: usize, params: &mut Vec<f64>) {
    let steps = cumulative.len() - 1;
    let integral = cumulative[steps];
    params.clear();
    params.push(0.0);
    let mut j = 0;
    for v in 1..target {
        let y = integral * v as f64 / target as f64;
        while j + 1 < steps && cumulative[j + 1] < y {
            j += 1;
        }
        let (c0, c1) = (cumulative[j], cumulative[j + 1]);
        let frac = if c1 > c0 { (y - c0) / (c1 - c0) } else { 0.5 };
        params.push((j as f64 + frac.clamp(0.0, 1.0)) / steps as f64);
    }
    params.push(1.0);
}

/// Flattens every segment of `spline`, mapped by `transform`, into one polyline whose
/// two-sided Hausdorff distance from the mapped curve is at most `tolerance` (output units:
/// pixels when `transform` maps to the device).
///
/// # Algorithm
///
/// Per segment (a cubic `C(s)`, s in [0, 1], after the map):
/// 1. Wang's bound `n_w = ceil(sqrt(max|C''| / (8 tol)))` (Wang 1984; see also Levien,
///    "Flattening quadratic Beziers", 2019) is computed; `n_w = 1` means the chord is
///    already within tolerance.
/// 2. Otherwise the running integral of the optimal density `sqrt(|C' x C''| / |C'|)`
///    (Levien: chord error ~ kappa ds^2 / 8, so `integral sqrt(kappa) ds / sqrt(8 tol)`
///    chords are needed) is tabulated with 3-point Gauss-Legendre on `n_w` (4 to 64)
///    sub-intervals,
///    and `n = ceil(integral / sqrt(8 tol))` vertices are placed at equal steps of it.
/// 3. Every chord is then checked exactly (see the deviation bound in the source: the
///    coordinates of the cubic in the chord's frame are cubics whose extremes come from a
///    quadratic's roots). Failing chords are split in half until they pass; if `f`
///    failed, the placement is also tried with `n + f` vertices (twice at most) and the
///    attempt with the fewest chords is kept.
/// 4. If that gives more chords than `n_w`, the segment is divided uniformly into `n_w`
///    chords instead, which Wang's bound guarantees.
///
/// # Guarantee and cost
///
/// Every accepted chord is within `tolerance` (up to floating-point rounding of the
/// check), for cusps, loops, inflections, degenerate and huge-offset segments alike; the
/// count is near `n_opt` on smooth data (it tends to scale as the inverse square root of the
/// tolerance) and never more than `n_w`. Cost: O(segments + vertices).
///
/// # Errors
///
/// [`Error::InvalidOption`] for a tolerance that is not a positive finite number;
/// [`Error::LimitExceeded`] when the curve would need more than [`MAX_VERTICES`].
///
/// ```
/// use splinefig::flatten::{Affine, flatten};
/// use splinefig::{FitOptions, Spline};
///
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let (line, stats) = flatten(s.as_inner(), &Affine::IDENTITY, 1e-4)?;
/// assert!(stats.max_deviation <= 1e-4); // the guarantee, checked exactly
/// assert_eq!(line.points.len(), stats.vertices);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn flatten(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
) -> Result<(Polyline, FlattenStats)> {
    flatten_limited(spline, transform, tolerance, MAX_VERTICES)
}

/// An upper bound on the vertices [`flatten`] makes: one plus Wang's count of every
/// segment (flattening never exceeds it). Cheap: a few operations per segment.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{Affine, flatten, vertex_bound}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let (line, _) = flatten(s.as_inner(), &Affine::IDENTITY, 1e-3)?;
/// assert!(line.len() as f64 <= vertex_bound(s.as_inner(), &Affine::IDENTITY, 1e-3));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn vertex_bound(spline: &CubicSpline, transform: &Affine, tolerance: f64) -> f64 {
    1.0 + spline
        .segments()
        .map(|seg| Cubic::from_segment(&seg, transform).wang_count(tolerance))
        .sum::<f64>()
}

/// [`flatten`] with at most `limit` vertices (what is left of a run's budget).
pub(crate) fn flatten_limited(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
) -> Result<(Polyline, FlattenStats)> {
    let mut out = Polyline::default();
    let stats = flatten_with(
        spline,
        transform,
        tolerance,
        limit,
        0.0,
        0..usize::MAX,
        &mut out,
    )?;
    Ok((out, stats))
}

/// Segments whose control polygon is shorter than this (output units) are cut by Wang's
/// uniform subdivision in [`flatten_fast_points`].
pub(crate) const SHORT_SEGMENT: f64 = 16.0;

/// [`flatten_limited`] for drawing: the same guarantee (within `tolerance`), but a
/// segment whose control polygon is shorter than [`SHORT_SEGMENT`] is cut uniformly by
/// Wang's bound without placing vertices by the density integral: a few more vertices
/// there (up to Wang's count), several times faster, which is what a rasteriser wants of
/// the dense curves whose segments are a few pixels long. Of the segments `range` only (one polyline from the start of the first
/// to the end of the last: a visible run of a curve partly hidden under markers), keeping
/// only the points' x and y, appended to `out`: what the renderer strokes (device
/// pixels), without the parameters and segment numbers it would never read. Returns the
/// number of vertices appended.
pub(crate) fn flatten_fast_points(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
    range: std::ops::Range<usize>,
    out: &mut Vec<[f64; 2]>,
) -> Result<usize> {
    let before = out.len();
    flatten_with(
        spline,
        transform,
        tolerance,
        limit.saturating_add(before),
        SHORT_SEGMENT,
        range,
        out,
    )?;
    Ok(out.len() - before)
}

/// Flattens the segments `range` of `spline` into `out` (after what it holds; `limit`
/// counts those too).
fn flatten_with<S: VertexSink>(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
    short: f64,
    range: std::ops::Range<usize>,
    out: &mut S,
) -> Result<FlattenStats> {
    check_tolerance(tolerance)?;
    let refuse = || too_many(tolerance);
    let first = out.vertex_count();
    let mut stats = FlattenStats::default();
    let n = spline.segment_count();
    if n == 0 {
        out.push_vertex(transform.apply(spline.point(0)), spline.knots()[0], 0);
        stats.vertices = 1;
        return Ok(stats);
    }
    let range = range.start.min(n)..range.end.min(n);
    if range.is_empty() {
        return Ok(stats);
    }
    let sqrt8tol = (8.0 * tolerance).sqrt();
    if range.start == 0 && range.end == n {
        refuse_absurd_counts(spline, transform, tolerance, limit)?;
    }
    let mut scratch = Scratch::new();
    for i in range.clone() {
        let seg = spline.segment(i);
        let cubic = Cubic::from_segment(&seg, transform);
        if i == range.start {
            out.push_vertex(cubic.eval(0.0), seg.t0, i);
        }
        let wang = cubic.wang_count(tolerance);
        if !wang.is_finite() || wang > limit as f64 {
            return Err(refuse());
        }
        let wang = wang as usize;
        stats.wang_count += wang;
        let piece = Piece {
            cubic: &cubic,
            t0: seg.t0,
            h: seg.h(),
            segment: i,
            wang,
            tolerance,
            limit,
        };
        let max_dev = if wang > SHORT_WANG && short > 0.0 && cubic.hull_length() < short {
            piece.uniform(out, &mut stats)?
        } else if wang <= SHORT_WANG {
            piece.few(out, &mut stats)?
        } else {
            piece.placed(out, &mut stats, &mut scratch, sqrt8tol)?
        };
        // The segment ends exactly at the knot (closed curves end where they start).
        out.set_last(transform.apply(spline.point(i + 1)), seg.t1);
        stats.max_deviation = stats.max_deviation.max(max_dev);
        if out.vertex_count() > limit {
            return Err(refuse());
        }
    }
    stats.vertices = out.vertex_count() - first;
    stats.segments = stats.vertices.saturating_sub(1);
    Ok(stats)
}

/// Refuses, before any vertex is made, a tolerance whose vertex count would exceed
/// [`MAX_VERTICES`]: when Wang's counts (cheap, an upper bound) sum past the cap, a coarse
/// estimate of the optimal count (4 x 3-point Gauss-Legendre per segment) decides.
fn refuse_absurd_counts(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
) -> Result<()> {
    let cubics = || {
        spline
            .segments()
            .map(|seg| Cubic::from_segment(&seg, transform))
    };
    let wang: f64 = cubics().map(|c| c.wang_count(tolerance)).sum();
    if wang <= limit as f64 {
        return Ok(());
    }
    let estimate: f64 = cubics()
        .map(|c| {
            let integral: f64 = (0..4)
                .flat_map(|j| GL3.iter().map(move |&(x, w)| (j, x, w)))
                .map(|(j, x, w)| w * c.density((j as f64 + 0.5 * (x + 1.0)) / 4.0))
                .sum::<f64>()
                / 8.0;
            (integral / (8.0 * tolerance).sqrt()).ceil()
        })
        .sum();
    if estimate > limit as f64 || !estimate.is_finite() {
        Err(too_many(tolerance))
    } else {
        Ok(())
    }
}

/// Collects into `out` the chord ends `(s, deviation)` between consecutive `params`
/// (whose deviations are `devs`), splitting failures in half until they pass. Returns
/// false as soon as more than `limit` chords would be needed.
fn refine(
    cubic: &Cubic,
    params: &[f64],
    devs: &[f64],
    tol: f64,
    limit: usize,
    out: &mut Vec<(f64, f64)>,
) -> bool {
    let mut stack: Vec<(f64, f64, f64)> = Vec::new();
    for (w, &dev) in params.windows(2).zip(devs) {
        stack.push((w[0], w[1], dev));
        while let Some((s0, s1, dev)) = stack.pop() {
            if dev <= tol || s1 - s0 <= f64::EPSILON * 4.0 {
                if out.len() >= limit {
                    return false;
                }
                out.push((s1, dev));
            } else {
                let mid = 0.5 * (s0 + s1);
                stack.push((mid, s1, cubic.chord_deviation(mid, s1)));
                stack.push((s0, mid, cubic.chord_deviation(s0, mid)));
            }
        }
    }
    true
}

fn check_tolerance(tolerance: f64) -> Result<()> {
    if tolerance.is_finite() && tolerance > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidOption(format!(
            "tolerance must be a positive number, got {}",
            crate::util::numfmt::fmt_num(tolerance)
        )))
    }
}

/// The run as a whole (every curve together) would need more than [`MAX_VERTICES`].
fn too_many(tolerance: f64) -> Error {
    Error::LimitExceeded(format!(
        "tolerance {} would need more than {MAX_VERTICES} vertices (the limit of a run, all curves together); use a larger tolerance",
        crate::util::numfmt::fmt_num(tolerance),
    ))
}

fn out_of_memory(n: usize) -> Error {
    Error::LimitExceeded(format!("out of memory for {n} samples"))
}

#[cfg(test)]
mod tests;
