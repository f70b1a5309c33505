//! Arc length: in the plane, Gauss-Legendre of an order chosen from a proven error bound
//! (where the speed's square root is analytic: `arc/bounded.rs`); in 3D, Gauss-Legendre between
//! the speed's extrema to 1e-11 (fixed 16- or 32-point rules where they agree with the next
//! coarser, else adaptive); and samples evenly spaced along the curve.

use crate::error::{Error, Result};
use crate::flatten::{GL5, MAX_VERTICES, Sample, last_sample, norm, out_of_memory};
use crate::{CubicSpline, Segment};

mod bounded;

/// Relative accuracy of arc lengths: each segment's length (and every point placed by
/// arc length) is within this fraction of the segment's length.
pub const ARC_LENGTH_TOLERANCE: f64 = 1e-11;

/// Sub-intervals of one segment's arc-length table, at most: the work budget that keeps
/// any request bounded (a segment of a curve with absurd end tangents included).
pub(super) const ARC_MAX_PIECES: usize = 256;

/// One segment's arc length tabulated over its local parameter `u` in `[0, h]`: breakpoints
/// `u` and the length `s` from the segment's start to each.
#[derive(Debug, Default)]
pub(super) struct ArcTable {
    u: Vec<f64>,
    s: Vec<f64>,
}

/// 5-point Gauss-Legendre estimate of the length of `seg` between local parameters `a`, `b`.
#[inline]
pub(super) fn gl5(seg: &Segment, a: f64, b: f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    GL5.iter()
        .map(|&(x, w)| w * norm(seg.deriv_local(mid + half * x)))
        .sum::<f64>()
        * half
}

/// The roots in `(0, h)` of `c[3] u^3 + c[2] u^2 + c[1] u + c[0]`: on each of the cubic's
/// monotone pieces (split at the roots of its derivative) whose ends differ in sign,
/// Newton's method kept inside the shrinking bracket. Scale-free and never fails; roots are
/// found to a few units in the last place.
pub(super) fn cubic_roots_in(c: [f64; 4], h: f64, out: &mut Vec<f64>) {
    let f = |u: f64| ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
    let mut cuts = [0.0, h, h, h];
    let (qa, qb, qc) = (3.0 * c[3], 2.0 * c[2], c[1]);
    let mut n = 1;
    let mut add = |u: f64| {
        if u > 0.0 && u < h && n < 3 {
            cuts[n] = u;
            n += 1;
        }
    };
    if qa == 0.0 {
        if qb != 0.0 {
            add(-qc / qb);
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let q = -0.5 * (qb + qb.signum() * disc.sqrt());
            if q != 0.0 {
                add(q / qa);
                add(qc / q);
            }
        }
    }
    cuts[n] = h;
    cuts[..=n].sort_by(f64::total_cmp);
    for w in cuts[..=n].windows(2) {
        let (mut a, mut b) = (w[0], w[1]);
        let (fa, fb) = (f(a), f(b));
        if fa == 0.0 && a > 0.0 {
            out.push(a);
            continue;
        }
        if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() || fb == 0.0 {
            continue;
        }
        // Newton's method from the secant point, kept inside the bracket (a bisection
        // where a step would leave it): a handful of steps where bisection took 50.
        let df = |u: f64| (qa * u + qb) * u + qc;
        let mut u = a - fa * (b - a) / (fb - fa);
        if !(u > a && u < b) {
            u = 0.5 * (a + b);
        }
        for _ in 0..100 {
            let fu = f(u);
            if fu == 0.0 {
                break;
            }
            if fu.signum() == fa.signum() {
                a = u;
            } else {
                b = u;
            }
            let mut next = u - fu / df(u);
            if !(next > a && next < b) {
                next = 0.5 * (a + b);
            }
            // Newton converges quadratically: a step this small leaves the next far smaller.
            let done = (next - u).abs() <= 1e-9 * h || next <= a || next >= b;
            u = next;
            if done {
                break;
            }
        }
        out.push(u);
    }
}

/// `0`, the local parameters in `(0, h)` where the speed `|P'|` has an extremum (the roots
/// of `P' . P''`, a cubic in `u`), and `h`, into `cuts` (cleared first).
fn speed_cuts(seg: &Segment, cuts: &mut Vec<f64>) {
    let mut c = [0.0f64; 4];
    for k in 0..3 {
        let (d2, d1, d0) = (3.0 * seg.a[k], 2.0 * seg.b[k], seg.c[k]);
        let (e1, e0) = (6.0 * seg.a[k], 2.0 * seg.b[k]);
        c[3] += d2 * e1;
        c[2] += d2 * e0 + d1 * e1;
        c[1] += d1 * e0 + d0 * e1;
        c[0] += d0 * e0;
    }
    cuts.clear();
    cuts.push(0.0);
    cubic_roots_in(c, seg.h(), cuts);
    cuts.push(seg.h());
}

/// The nodes and weights of the `n`-point Gauss-Legendre rule on `[-1, 1]`: Newton's method
/// on the Legendre polynomial from the usual Chebyshev-like guesses, to the last bit.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut rule = vec![(0.0, 0.0); n];
    for i in 0..n.div_ceil(2) {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for j in 2..=n {
                let j = j as f64;
                (p0, p1) = (p1, ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j);
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let step = p1 / dp;
            x -= step;
            if step.abs() <= 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        rule[i] = (x, w);
        rule[n - 1 - i] = (-x, w);
    }
    rule
}

/// A Gauss-Legendre rule as separate node and weight arrays (the sums vectorize).
struct Rule {
    x: Vec<f64>,
    w: Vec<f64>,
}

impl Rule {
    fn new(n: usize) -> Rule {
        let (x, w) = gauss_legendre(n).into_iter().unzip();
        Rule { x, w }
    }
}

/// The 8-, 16- and 32-point Gauss-Legendre rules.
fn gauss_rules() -> &'static [Rule; 3] {
    static RULES: std::sync::OnceLock<[Rule; 3]> = std::sync::OnceLock::new();
    RULES.get_or_init(|| [Rule::new(8), Rule::new(16), Rule::new(32)])
}

/// The squared speed `|P'(u)|^2` of `seg` as a quartic in `u`, lowest power first:
/// `P'_k = A_k u^2 + B_k u + C_k` squared and summed. Expanding costs a little accuracy where
/// the speed nearly vanishes (an absolute error of about `eps |P'|max^2` in the square), which
/// moves a length by far less than the tolerance: the region is that small.
fn speed_squared(seg: &Segment) -> [f64; 5] {
    let mut q = [0.0; 5];
    for k in 0..3 {
        let (a, b, c) = (3.0 * seg.a[k], 2.0 * seg.b[k], seg.c[k]);
        q[4] += a * a;
        q[3] += 2.0 * a * b;
        q[2] += b * b + 2.0 * a * c;
        q[1] += 2.0 * b * c;
        q[0] += c * c;
    }
    q
}

/// The estimate of `rule` for the length between local parameters `a`, `b` of the segment
/// whose squared speed is `q` ([`speed_squared`]).
#[inline]
fn gauss(q: &[f64; 5], rule: &Rule, a: f64, b: f64) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    // Two partial sums, so that the additions of neighbouring nodes do not wait on each
    // other and pairs of square roots can share an instruction.
    let mut acc = [0.0f64; 2];
    for (xs, ws) in rule.x.chunks_exact(2).zip(rule.w.chunks_exact(2)) {
        for k in 0..2 {
            let u = mid + half * xs[k];
            let v = (((q[4] * u + q[3]) * u + q[2]) * u + q[1]) * u + q[0];
            acc[k] += ws[k] * v.max(0.0).sqrt();
        }
    }
    (acc[0] + acc[1]) * half
}

/// A segment's length by the quick rule: between the speed's extrema the speed is smooth
/// (the square root of a positive quartic) and Gauss-Legendre rules converge
/// geometrically, so where the 8- and 16-point estimates of a piece agree to its share of
/// [`ARC_LENGTH_TOLERANCE`] the 16-point one, far closer than their difference, is taken;
/// else the 16- and 32-point ones are compared; else the piece is halved (a near-cusp,
/// where the speed almost vanishes, needs pieces that shrink towards it). `None` past
/// [`ARC_MAX_PIECES`] pieces: then the adaptive table decides.
fn quick_length(
    seg: &Segment,
    cuts: &mut Vec<f64>,
    stack: &mut Vec<(f64, f64, f64)>,
) -> Option<f64> {
    let [g8, g16, g32] = gauss_rules();
    let h = seg.h();
    let q = speed_squared(seg);
    speed_cuts(seg, cuts);
    stack.clear();
    let mut total = 0.0;
    for w in cuts.windows(2).rev() {
        let fine = gauss(&q, g16, w[0], w[1]);
        total += fine;
        stack.push((w[0], w[1], fine));
    }
    if !(total > 0.0 && total.is_finite()) {
        return None;
    }
    let tol = ARC_LENGTH_TOLERANCE * total / h;
    let (mut sum, mut pieces) = (0.0, stack.len());
    while let Some((a, b, fine)) = stack.pop() {
        let allowed = tol * (b - a);
        if (fine - gauss(&q, g8, a, b)).abs() <= allowed {
            sum += fine;
            continue;
        }
        let finer = gauss(&q, g32, a, b);
        if (finer - fine).abs() <= allowed {
            sum += finer;
            continue;
        }
        let m = 0.5 * (a + b);
        pieces += 1;
        if pieces > ARC_MAX_PIECES || m <= a || m >= b {
            return None;
        }
        stack.push((m, b, gauss(&q, g16, m, b)));
        stack.push((a, m, gauss(&q, g16, a, m)));
    }
    Some(sum)
}

impl ArcTable {
    /// Tabulates `seg`: breakpoints where the speed `|P'|` has its extrema (the roots of
    /// `P' . P''`, so a near-cusp sits at an interval's end, where quadrature converges
    /// fast), then each interval halved until two 5-point Gauss-Legendre estimates of its
    /// halves agree with the whole, and with its 16-point estimate, to
    /// [`ARC_LENGTH_TOLERANCE`] of the segment's length (shared out by parameter width), or
    /// [`ARC_MAX_PIECES`] is reached.
    pub(super) fn build(&mut self, seg: &Segment) {
        let h = seg.h();
        self.u.clear();
        self.s.clear();
        self.u.push(0.0);
        self.s.push(0.0);
        let mut cuts = Vec::with_capacity(5);
        speed_cuts(seg, &mut cuts);
        let (q, g16) = (speed_squared(seg), &gauss_rules()[1]);
        let estimate: f64 = cuts.windows(2).map(|w| gl5(seg, w[0], w[1])).sum();
        if !(estimate > 0.0 && estimate.is_finite()) {
            self.u.push(h);
            self.s.push(if estimate.is_finite() {
                estimate.max(0.0)
            } else {
                f64::MAX
            });
            return;
        }
        let tol = ARC_LENGTH_TOLERANCE * estimate / h;
        let mut pieces = cuts.len() - 1;
        let mut total = 0.0;
        let mut stack: Vec<(f64, f64, f64)> = Vec::new();
        for w in cuts.windows(2).rev() {
            stack.push((w[0], w[1], gl5(seg, w[0], w[1])));
        }
        while let Some((a, b, whole)) = stack.pop() {
            let m = 0.5 * (a + b);
            let (l, r) = (gl5(seg, a, m), gl5(seg, m, b));
            // Two 5-point estimates can agree while both are off (by 3e-9 on some
            // segments of a random walk): the 16-point rule must agree as well.
            if ((l + r - whole).abs() <= tol * (b - a)
                && (gauss(&q, g16, a, b) - (l + r)).abs() <= tol * (b - a))
                || pieces >= ARC_MAX_PIECES
                || m <= a
                || m >= b
            {
                total += l + r;
                self.u.push(b);
                self.s.push(total);
            } else {
                pieces += 1;
                stack.push((m, b, r));
                stack.push((a, m, l));
            }
        }
    }

    pub(super) fn length(&self) -> f64 {
        self.s.last().copied().unwrap_or(0.0)
    }

    /// The length from the segment's start to local parameter `u`.
    #[cfg(test)]
    fn length_to(&self, seg: &Segment, u: f64) -> f64 {
        let i = self.u.partition_point(|&x| x <= u).clamp(1, self.u.len()) - 1;
        if i + 1 >= self.u.len() {
            return self.length();
        }
        self.s[i] + gl5(seg, self.u[i], u)
    }

    /// The local parameter where the length from the start is `want` (clamped to the
    /// segment): Newton's method inside the table's interval, safeguarded by bisection.
    fn invert(&self, seg: &Segment, want: f64) -> f64 {
        let length = self.length();
        if length == 0.0 || want <= 0.0 {
            return 0.0;
        }
        if want >= length {
            return seg.h();
        }
        let i = self
            .s
            .partition_point(|&x| x <= want)
            .clamp(1, self.s.len() - 1)
            - 1;
        let (mut lo, mut hi) = (self.u[i], self.u[i + 1]);
        let (s0, s1) = (self.s[i], self.s[i + 1]);
        let mut u = if s1 > s0 {
            lo + (hi - lo) * (want - s0) / (s1 - s0)
        } else {
            lo
        };
        for _ in 0..60 {
            let f = s0 + gl5(seg, self.u[i], u) - want;
            if f.abs() <= 1e-12 * length {
                break;
            }
            if f > 0.0 {
                hi = u;
            } else {
                lo = u;
            }
            let speed = norm(seg.deriv_local(u));
            let newton = u - f / speed;
            u = if speed > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if hi - lo <= 1e-15 * seg.h() {
                break;
            }
        }
        u
    }
}

/// The arc length of a segment, `integral over [t0, t1] of |P'(t)| dt`, in data units,
/// within [`ARC_LENGTH_TOLERANCE`] of it (relative), with a bounded amount of work per
/// segment. In the plane: one Gauss-Legendre rule per piece, its order chosen from the
/// distance of the speed's complex zeros to the piece, where the error is proven below the
/// tolerance. In 3D (or on an exact cusp): Gauss-Legendre between the speed's extrema, 8, 16
/// and 32 points compared on pieces halved until two agree, else adaptive 5-point pieces.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::segment_arc_length};
/// let s = Spline::fit(&[[0.0, 0.0], [3.0, 4.0]], FitOptions::default())?;
/// let seg = s.segments().next().unwrap();
/// assert!((segment_arc_length(&seg) - 5.0).abs() < 1e-12);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn segment_arc_length(seg: &Segment) -> f64 {
    LengthScratch::default().length(seg)
}

/// The memory one thread's arc lengths reuse from segment to segment: the quick rule's
/// cuts and pieces, and the adaptive table it falls back to.
#[derive(Default)]
struct LengthScratch {
    /// The bounded rule's pieces.
    pieces: Vec<(f64, f64)>,
    cuts: Vec<f64>,
    stack: Vec<(f64, f64, f64)>,
    table: ArcTable,
}

impl LengthScratch {
    /// The length of `seg`: the bounded rule in the plane, else the quick rule, else the
    /// adaptive table.
    fn length(&mut self, seg: &Segment) -> f64 {
        if let Some(length) = bounded::bounded_length(seg, &mut self.pieces) {
            return length;
        }
        quick_length(seg, &mut self.cuts, &mut self.stack).unwrap_or_else(|| {
            self.table.build(seg);
            self.table.length()
        })
    }
}

/// Segments from which [`arc_lengths`] works on all cores (each segment's own quadrature:
/// the same values whatever the thread count).
const PARALLEL_SEGMENTS: usize = 32_768;

/// Arc length of a segment between local parameters `u0 <= u1`.
#[cfg(test)]
pub(super) fn arc_length_between(seg: &Segment, u0: f64, u1: f64) -> f64 {
    let mut t = ArcTable::default();
    t.build(seg);
    t.length_to(seg, u1) - t.length_to(seg, u0)
}

/// Arc length of every segment of a spline, data units (on all cores from
/// 32 768 segments on, with the same values).
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::arc_lengths};
/// // A quarter of the unit circle by 5 points: each of 4 pieces about pi/8 (natural ends
/// // flatten the ends a little: 0.14 % short in all).
/// let q: Vec<[f64; 2]> = (0..5).map(|i| { let a = i as f64 * std::f64::consts::FRAC_PI_8; [a.cos(), a.sin()] }).collect();
/// let s = Spline::fit(&q, FitOptions::default())?;
/// let l = arc_lengths(s.as_inner());
/// assert_eq!(l.len(), 4);
/// assert!((l.iter().sum::<f64>() - std::f64::consts::FRAC_PI_2).abs() < 3e-3);
/// assert!((l[1] - l[2]).abs() < 1e-15 && l[0] < l[1]); // symmetric
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn arc_lengths(spline: &CubicSpline) -> Vec<f64> {
    let n = spline.segment_count();
    if n < PARALLEL_SEGMENTS {
        let mut scratch = LengthScratch::default();
        return spline.segments().map(|s| scratch.length(&s)).collect();
    }
    use rayon::prelude::*;
    (0..n)
        .into_par_iter()
        .with_min_len(4096)
        .map_init(LengthScratch::default, |scratch, i| {
            scratch.length(&spline.segment(i))
        })
        .collect()
}

/// How to space samples along the curve by arc length.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{ArcSpacing, sample_by_arc_length}};
/// let s = Spline::fit(&[[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]], FitOptions::default())?;
/// let every_3 = sample_by_arc_length(s.as_inner(), ArcSpacing::Step(3.0))?;
/// let xs: Vec<f64> = every_3.iter().map(|p| (p.point[0] * 1e9).round() / 1e9).collect();
/// assert_eq!(xs, [0.0, 3.0, 6.0, 9.0, 10.0]); // and the end point
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ArcSpacing {
    /// A sample every `step` data units from the start, and the end point.
    Step(f64),
    /// `count` samples (at least 2) evenly spaced from start to end.
    Count(usize),
}

/// Samples the curve at points evenly spaced by arc length (data units), each placed
/// within [`ARC_LENGTH_TOLERANCE`] of the segment's length, at most [`MAX_VERTICES`] samples.
///
/// ```
/// use splinefig::flatten::{ArcSpacing, arc_lengths, sample_by_arc_length};
/// use splinefig::{FitOptions, Spline};
///
/// // A straight line: arc length is chord length.
/// let s = Spline::fit(&[[0.0, 0.0], [3.0, 4.0], [6.0, 8.0]], FitOptions::default())?;
/// assert!((arc_lengths(s.as_inner()).iter().sum::<f64>() - 10.0).abs() < 1e-9);
/// let even = sample_by_arc_length(s.as_inner(), ArcSpacing::Count(5))?;
/// assert!((even[1].point[0] - 1.5).abs() < 1e-9); // 2.5 units along
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn sample_by_arc_length(spline: &CubicSpline, spacing: ArcSpacing) -> Result<Vec<Sample>> {
    sample_by_arc_length_limited(spline, spacing, MAX_VERTICES)
}

/// [`sample_by_arc_length`] with at most `limit` samples (what is left of a run's budget).
pub(crate) fn sample_by_arc_length_limited(
    spline: &CubicSpline,
    spacing: ArcSpacing,
    limit: usize,
) -> Result<Vec<Sample>> {
    let lengths = arc_lengths(spline);
    let total: f64 = lengths.iter().sum();
    let count = match spacing {
        ArcSpacing::Step(step) => {
            if !(step.is_finite() && step > 0.0) {
                return Err(Error::InvalidOption(format!(
                    "--arc-step must be a positive number, got {}",
                    crate::util::numfmt::fmt_num(step)
                )));
            }
            let n = (total / step).floor();
            if n >= limit as f64 {
                return Err(Error::LimitExceeded(format!(
                    "--arc-step {} would give more than {limit} samples for a curve of length {}",
                    crate::util::numfmt::fmt_num(step),
                    crate::util::numfmt::fmt_num(total)
                )));
            }
            n as usize + 1
        }
        ArcSpacing::Count(n) => {
            if !(2..=MAX_VERTICES).contains(&n) {
                return Err(Error::InvalidOption(format!(
                    "--arc-count must be between 2 and {MAX_VERTICES}, got {n}"
                )));
            }
            if n > limit {
                return Err(Error::LimitExceeded(format!(
                    "--arc-count {n} would take the run past its limit of {MAX_VERTICES} samples"
                )));
            }
            n
        }
    };
    if spline.segment_count() == 0 || total == 0.0 {
        return Ok(vec![last_sample(spline)]);
    }
    let at = |j: usize| match spacing {
        ArcSpacing::Step(step) => j as f64 * step,
        ArcSpacing::Count(n) => total * j as f64 / (n - 1) as f64,
    };
    let mut out = Vec::new();
    out.try_reserve(count + 1)
        .map_err(|_| out_of_memory(count))?;
    let mut seg_index = 0;
    let mut before = 0.0; // arc length before segment `seg_index`
    let mut table = ArcTable::default();
    let mut table_of = usize::MAX;
    for j in 0..count {
        let target = at(j);
        while seg_index + 1 < lengths.len() && before + lengths[seg_index] < target {
            before += lengths[seg_index];
            seg_index += 1;
        }
        let seg = spline.segment(seg_index);
        if table_of != seg_index {
            table.build(&seg);
            table_of = seg_index;
        }
        let want = (target - before).clamp(0.0, lengths[seg_index]);
        let u = table.invert(&seg, want);
        out.push(Sample {
            segment: seg_index,
            t: seg.t0 + u,
            point: seg.eval_local(u),
            deriv: seg.deriv_local(u),
        });
    }
    // The end point closes a --arc-step sampling unless the last step landed on it.
    let end = last_sample(spline);
    if matches!(spacing, ArcSpacing::Step(_)) && total - at(count - 1) > 1e-12 * total {
        out.push(end);
    } else if let Some(last) = out.last_mut() {
        *last = end;
    }
    Ok(out)
}

/// Measuring and flattening a typed [`crate::Spline`] (here, beside the code that does it for
/// every spline).
impl<P: crate::point::Coords> crate::spline::Spline<P> {
    /// The arc length of the whole curve, data units, within 1e-11 of it (relative):
    /// [`crate::flatten::arc_lengths`] summed.
    pub fn arc_length(&self) -> f64 {
        arc_lengths(self.as_inner()).iter().sum()
    }

    /// Vertices of a polyline that stays within `tolerance` (data units) of the curve, with
    /// the knots among them: [`crate::flatten::flatten`] in data space.
    ///
    /// # Errors
    /// [`crate::Error::LimitExceeded`] when that would be more than
    /// [`crate::flatten::MAX_VERTICES`] vertices; [`crate::Error::Numeric`] for a tolerance that is
    /// not positive.
    ///
    /// ```
    /// use splinefig::{FitOptions, Spline};
    ///
    /// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
    /// let line = s.flatten(1e-3)?;
    /// assert!(line.len() > 3 && line[0] == s.point(0) && line[line.len() - 1] == s.point(2));
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn flatten(&self, tolerance: f64) -> Result<Vec<P>> {
        let (samples, _) = super::sample_by_tolerance(self.as_inner(), tolerance)?;
        Ok(samples.iter().map(|s| P::from_xyz(s.point)).collect())
    }
}
