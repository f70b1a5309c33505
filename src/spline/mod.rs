//! Parametric cubic splines: fitting, evaluation, segments and Bezier conversion.
//!
//! Every coordinate v (x, y and for 3D curves z) is an interpolating cubic spline in one
//! common parameter t. On segment n, `t` in `[t_n, t_{n+1}]`, with `u = t - t_n` and
//! `h_n = t_{n+1} - t_n`, each coordinate is (the reference article's convention)
//!
//! ```text
//! v(t) = a_n u^3 + b_n u^2 + c_n u + d_n
//! a_n = (S''_{n+1} - S''_n) / (6 h_n)     b_n = S''_n / 2
//! c_n = (v_{n+1} - v_n) / h_n - h_n (2 S''_n + S''_{n+1}) / 6     d_n = v_n
//! ```
//!
//! where the second derivatives `S''` at the knots solve the tridiagonal system
//! `h_{n-1} S''_{n-1} + 2 (h_{n-1} + h_n) S''_n + h_n S''_{n+1} = k_n`,
//! `k_n = 6 ((v_{n+1} - v_n) / h_n - (v_n - v_{n-1}) / h_{n-1})`, with first and last rows
//! set by the [`EndCondition`]. The curve is C2 at interior knots (and across the seam of a
//! periodic curve). Fitting is O(N) in time and memory.
//!
//! Precision: the system is built from differences of neighbouring points and `d_n` is the
//! input value itself, so survey-scale coordinates (1e6 with millimetre detail) lose nothing
//! to a large common offset.

mod params;
pub(crate) mod solve;
pub(crate) mod typed;

pub use params::{EndCondition, Parameterization};
pub(crate) use solve::{Cyclic, Thomas};
pub use typed::{POINTS_SOURCE, Spline};

use std::borrow::Cow;

use crate::error::{Error, Result};
use crate::input::{Curve, Warning};

/// How to fit a spline.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FitOptions {
    /// How the knots are chosen.
    pub parameterization: Parameterization,
    /// What happens at the ends.
    pub end_condition: EndCondition,
}

/// One segment of a spline in power basis: `v(t) = a u^3 + b u^2 + c u + d`, `u = t - t0`.
///
/// Arrays hold x, y, z; for 2D splines z is 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Parameter at the start.
    pub t0: f64,
    /// Parameter at the end.
    pub t1: f64,
    /// Cubic coefficients.
    pub a: [f64; 3],
    /// Quadratic coefficients (`S''_n / 2`).
    pub b: [f64; 3],
    /// Linear coefficients (`dP/dt` at `t0`).
    pub c: [f64; 3],
    /// Constant coefficients (the point at `t0`).
    pub d: [f64; 3],
}

impl Segment {
    /// The parameter length `h = t1 - t0`.
    pub fn h(&self) -> f64 {
        self.t1 - self.t0
    }

    /// Position at local parameter `u = t - t0`.
    #[inline]
    pub fn eval_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| ((self.a[k] * u + self.b[k]) * u + self.c[k]) * u + self.d[k])
    }

    /// First derivative `dP/dt` at local parameter `u`.
    #[inline]
    pub fn deriv_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| (3.0 * self.a[k] * u + 2.0 * self.b[k]) * u + self.c[k])
    }

    /// Second derivative `d2P/dt2` at local parameter `u`.
    #[inline]
    pub fn deriv2_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| 6.0 * self.a[k] * u + 2.0 * self.b[k])
    }

    /// The smallest and largest value of `dir . P(t)` on the segment, exact (from the ends
    /// and the roots of the derivative, a quadratic).
    pub fn range_along(&self, dir: [f64; 3]) -> (f64, f64) {
        let dot = |v: [f64; 3]| v[0] * dir[0] + v[1] * dir[1] + v[2] * dir[2];
        crate::poly::cubic_range(dot(self.a), dot(self.b), dot(self.c), dot(self.d), self.h())
    }

    /// The same cubic as Bezier control points `[P0, P1, P2, P3]` over `s = u / h` in [0, 1]:
    /// `P0 = d`, `P1 = d + c h / 3`, `P2 = d + (2 c h + b h^2) / 3`, `P3 = d + c h + b h^2 + a h^3`.
    /// Exact up to floating-point rounding.
    pub fn to_bezier(&self) -> [[f64; 3]; 4] {
        let h = self.h();
        let a = self.a.map(|a| a * h * h * h);
        let b = self.b.map(|b| b * h * h);
        let c = self.c.map(|c| c * h);
        let d = self.d;
        [
            d,
            std::array::from_fn(|k| d[k] + c[k] / 3.0),
            std::array::from_fn(|k| d[k] + (2.0 * c[k] + b[k]) / 3.0),
            std::array::from_fn(|k| d[k] + c[k] + b[k] + a[k]),
        ]
    }
}

/// A fitted parametric cubic spline through N+1 points (N segments), or a lone point
/// (one knot, no segments).
#[derive(Clone, Debug, PartialEq)]
pub struct CubicSpline {
    dim: usize,
    options: FitOptions,
    knots: Vec<f64>,
    /// The points at the knots, `dim` values each, interleaved.
    values: Vec<f64>,
    /// `S''` at the knots, `dim` values each, interleaved. The coefficients of a segment
    /// follow from these three arrays in a few operations, so they are not stored: a fit
    /// touches less memory, and every consumer sees the same numbers.
    second: Vec<f64>,
}

/// Why a low-level fit failed; [`fit_curve`] turns it into an [`Error`] with line numbers.
/// It is a [`std::error::Error`], so `?` takes it into `Box<dyn Error>` or `anyhow`.
///
/// ```
/// use splinefig::spline::FitFailure;
/// use splinefig::{CubicSpline, FitOptions};
/// let points = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
/// let err = CubicSpline::fit(&points, 2, vec![0.0, 0.0], FitOptions::default()).unwrap_err();
/// assert_eq!(err, FitFailure::KnotsNotIncreasing(1));
/// assert_eq!(err.to_string(), "knot 1 is not greater than knot 0");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FitFailure {
    /// Fewer points than the end condition needs.
    #[error("too few points for the end condition")]
    TooFewPoints,
    /// Knot `i` is not greater than knot `i - 1`.
    #[error("knot {0} is not greater than knot {prev}", prev = .0.saturating_sub(1))]
    KnotsNotIncreasing(usize),
    /// The arithmetic left the range of f64.
    #[error("the fit left the range of f64 (values too large)")]
    NonFinite,
    /// The memory for the fit could not be had.
    #[error("no memory for the fit")]
    OutOfMemory,
    /// `dim` is not 2 or 3, or there is not one knot per point.
    #[error("the fit needs dim 2 or 3 and one knot per point")]
    BadShape,
}

/// The tridiagonal system of one fit: its rows (one matrix, shared by all coordinates) and
/// one right-hand side per coordinate, computed from the knots and points on demand so
/// that fitting never stores the matrix. `explain` prints exactly these rows.
#[derive(Clone, Debug)]
pub struct SplineSystem<'a> {
    shape: SystemShape,
    knots: &'a [f64],
    values: &'a [[f64; 3]],
    dim: usize,
    end: EndCondition,
}

/// The unknowns of a [`SplineSystem`] and how `S''` at all knots follows from them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SystemShape {
    /// No system: a straight segment (`S'' = 0`).
    Line,
    /// Natural ends: the unknowns are `S''_1 .. S''_{N-1}`; `S''_0 = S''_N = 0`.
    Interior,
    /// Not-a-knot with 3 points: one unknown, the parabola's constant `S''`.
    Parabola,
    /// Not-a-knot: unknowns `S''_1 .. S''_{N-1}` with first and last rows changed by
    /// eliminating `S''_0 = ((h_0 + h_1) S''_1 - h_0 S''_2) / h_1` and its mirror image at
    /// the end (the third-derivative conditions at `t_1` and `t_{N-1}`).
    NotAKnot,
    /// Clamped: unknowns `S''_0 .. S''_N`, first and last rows from the end tangents:
    /// `2 h_0 S''_0 + h_0 S''_1 = 6 ((v_1 - v_0) / h_0 - v'_0)` and its mirror image.
    Full,
    /// Periodic: unknowns `S''_0 .. S''_{N-1}` in a cyclic system (indices modulo N),
    /// `S''_N = S''_0`.
    Cyclic,
}

impl<'a> SplineSystem<'a> {
    /// The system for knots `t` and values `v` (`dim` coordinates per point,
    /// `v[N] == v[0]` for periodic). Checks that the knots increase strictly.
    pub fn new(
        t: &'a [f64],
        v: &'a [[f64; 3]],
        dim: usize,
        end: EndCondition,
    ) -> Result<SplineSystem<'a>, FitFailure> {
        let n = t.len().saturating_sub(1);
        if n == 0 || v.len() != t.len() {
            return Err(FitFailure::TooFewPoints);
        }
        for i in 0..n {
            let step = t[i + 1] - t[i];
            if !(step > 0.0 && step.is_finite()) {
                return Err(FitFailure::KnotsNotIncreasing(i + 1));
            }
        }
        let shape = match end {
            EndCondition::Natural | EndCondition::NotAKnot if n == 1 => SystemShape::Line,
            EndCondition::Natural => SystemShape::Interior,
            EndCondition::NotAKnot if n == 2 => SystemShape::Parabola,
            EndCondition::NotAKnot => SystemShape::NotAKnot,
            EndCondition::Clamped { .. } => SystemShape::Full,
            EndCondition::Periodic if n < 3 => return Err(FitFailure::TooFewPoints),
            EndCondition::Periodic => SystemShape::Cyclic,
        };
        Ok(SplineSystem {
            shape,
            knots: t,
            values: v,
            dim,
            end,
        })
    }

    /// Which unknowns the rows stand for.
    pub fn shape(&self) -> SystemShape {
        self.shape
    }

    /// Number of segments N.
    pub fn segments(&self) -> usize {
        self.knots.len() - 1
    }

    /// The parameter step `h_i = t_{i+1} - t_i`.
    #[inline]
    pub fn h(&self, i: usize) -> f64 {
        self.knots[i + 1] - self.knots[i]
    }

    /// `(v_{i+1} - v_i) / h_i` for coordinate `k`.
    #[inline]
    pub fn slope(&self, k: usize, i: usize) -> f64 {
        (self.values[i + 1][k] - self.values[i][k]) / self.h(i)
    }

    /// `k_i = 6 ((v_{i+1} - v_i) / h_i - (v_i - v_{i-1}) / h_{i-1})`, the right side of the
    /// equation at interior knot `i` (the article's `k_n`).
    #[inline]
    pub fn k(&self, k: usize, i: usize) -> f64 {
        6.0 * (self.slope(k, i) - self.slope(k, i - 1))
    }

    /// Number of rows (unknowns).
    pub fn len(&self) -> usize {
        let n = self.segments();
        match self.shape {
            SystemShape::Line => 0,
            SystemShape::Parabola => 1,
            SystemShape::Interior | SystemShape::NotAKnot => n - 1,
            SystemShape::Full => n + 1,
            SystemShape::Cyclic => n,
        }
    }

    /// True when there is nothing to solve (a straight segment).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The knot whose `S''` row `j` solves for (for [`SystemShape::Parabola`], all of them).
    pub fn unknown_knot(&self, j: usize) -> usize {
        match self.shape {
            SystemShape::Interior | SystemShape::NotAKnot | SystemShape::Parabola => j + 1,
            _ => j,
        }
    }

    /// Row `j` of the matrix as `[sub, diag, sup]`. In a cyclic system `sub` of row 0 and
    /// `sup` of the last row are the corner entries; otherwise they are 0.
    #[inline(always)]
    pub fn row(&self, j: usize) -> [f64; 3] {
        let n = self.segments();
        let last = self.len().saturating_sub(1);
        let h = |i: usize| self.h(i);
        match self.shape {
            SystemShape::Line => [0.0; 3],
            SystemShape::Parabola => [0.0, 3.0 * (h(0) + h(1)), 0.0],
            SystemShape::Interior | SystemShape::NotAKnot => {
                let i = j + 1;
                let mut r = [h(i - 1), 2.0 * (h(i - 1) + h(i)), h(i)];
                if self.shape == SystemShape::NotAKnot && j == 0 {
                    let (h0, h1) = (h(0), h(1));
                    r[1] = (h0 + h1) * (h0 + 2.0 * h1) / h1;
                    r[2] = (h1 * h1 - h0 * h0) / h1;
                }
                if self.shape == SystemShape::NotAKnot && j == last {
                    let (a, b) = (h(n - 2), h(n - 1));
                    r[0] = (a * a - b * b) / a;
                    r[1] = (a + b) * (2.0 * a + b) / a;
                }
                if j == 0 {
                    r[0] = 0.0;
                }
                if j == last {
                    r[2] = 0.0;
                }
                r
            }
            SystemShape::Full if j == 0 => [0.0, 2.0 * h(0), h(0)],
            SystemShape::Full if j == n => [h(n - 1), 2.0 * h(n - 1), 0.0],
            SystemShape::Full => [h(j - 1), 2.0 * (h(j - 1) + h(j)), h(j)],
            SystemShape::Cyclic => {
                let prev = if j == 0 { n - 1 } else { j - 1 };
                [h(prev), 2.0 * (h(prev) + h(j)), h(j)]
            }
        }
    }

    /// The right-hand side of row `j` for coordinate `k`.
    #[inline]
    pub fn rhs(&self, j: usize, k: usize) -> f64 {
        let n = self.segments();
        match (self.shape, &self.end) {
            (SystemShape::Line, _) => 0.0,
            (SystemShape::Parabola, _) => self.k(k, 1),
            (SystemShape::Interior | SystemShape::NotAKnot, _) => self.k(k, j + 1),
            (SystemShape::Full, EndCondition::Clamped { start, .. }) if j == 0 => {
                6.0 * (self.slope(k, 0) - start[k])
            }
            (SystemShape::Full, EndCondition::Clamped { end, .. }) if j == n => {
                6.0 * (end[k] - self.slope(k, n - 1))
            }
            (SystemShape::Full, _) => self.k(k, j),
            (SystemShape::Cyclic, _) => {
                let prev = if j == 0 { n - 1 } else { j - 1 };
                6.0 * (self.slope(k, j) - self.slope(k, prev))
            }
        }
    }

    /// Solves the system and returns `S''` at every knot: `N + 1` rows of `dim` values,
    /// interleaved (`m[i * dim + k]`). O(N).
    pub fn solve(&self) -> Result<Vec<f64>, FitFailure> {
        let n = self.segments();
        let dim = self.dim;
        let rows = self.len();
        if rows == 0 {
            return Ok(vec![0.0; (n + 1) * dim]);
        }
        // Filled in one pass by pushing (a zeroed allocation would be a fresh mapping whose
        // every page faults on first touch, and then be written twice).
        let first = self.unknown_knot(0);
        let mut m = try_vec((n + 1) * dim)?;
        m.resize(first * dim, 0.0);
        for j in 0..rows {
            for k in 0..dim {
                m.push(self.rhs(j, k));
            }
        }
        m.resize((n + 1) * dim, 0.0);
        let unknowns = &mut m[first * dim..(first + rows) * dim];
        let row = |j: usize| self.row(j);
        let failure = |f| match f {
            solve::SolveFailure::Singular => FitFailure::NonFinite,
            solve::SolveFailure::OutOfMemory => FitFailure::OutOfMemory,
        };
        if self.shape == SystemShape::Cyclic {
            Cyclic::try_factor(rows, row)
                .map_err(failure)?
                .solve(row, unknowns, dim);
        } else {
            Thomas::try_eliminate(rows, row, unknowns, dim)
                .map_err(failure)?
                .back(row, unknowns, dim);
        }
        for k in 0..dim {
            let at = |m: &[f64], i: usize| m[i * dim + k];
            match self.shape {
                SystemShape::Parabola => {
                    let c = at(&m, 1);
                    m[k] = c;
                    m[2 * dim + k] = c;
                }
                SystemShape::NotAKnot => {
                    let (h0, h1) = (self.h(0), self.h(1));
                    m[k] = ((h0 + h1) * at(&m, 1) - h0 * at(&m, 2)) / h1;
                    let (a, b) = (self.h(n - 2), self.h(n - 1));
                    m[n * dim + k] = ((a + b) * at(&m, n - 1) - b * at(&m, n - 2)) / a;
                }
                SystemShape::Cyclic => m[n * dim + k] = at(&m, 0),
                _ => {}
            }
        }
        if m.iter().all(|x| x.is_finite()) {
            Ok(m)
        } else {
            Err(FitFailure::NonFinite)
        }
    }
}

impl CubicSpline {
    /// Fits a spline through `points` (first `dim` coordinates used) at parameter values
    /// `knots` (one per point, strictly increasing). For [`EndCondition::Periodic`] the last
    /// point must equal the first (the closing segment is part of the input).
    ///
    /// Use [`fit_curve`] for curves from a point file: it computes the knots, merges
    /// duplicates and closes periodic curves.
    ///
    /// The spline records `options.parameterization` when `knots` are what that rule gives
    /// for `points` (up to a shift and to 1e-9 of their span), else
    /// [`Parameterization::Column`]: knots of the caller's own.
    ///
    /// # Errors
    ///
    /// [`FitFailure::BadShape`] unless `dim` is 2 or 3 with one knot per point; the others
    /// as the variants say.
    pub fn fit(
        points: &[[f64; 3]],
        dim: usize,
        knots: Vec<f64>,
        options: FitOptions,
    ) -> Result<CubicSpline, FitFailure> {
        if !(2..=3).contains(&dim) || points.len() != knots.len() {
            return Err(FitFailure::BadShape);
        }
        let mut options = options;
        if !params::knots_follow(options.parameterization, points, &knots) {
            // Knots the named rule would not give are the caller's own: say so.
            options.parameterization = Parameterization::Column;
        }
        let system = SplineSystem::new(&knots, points, dim, options.end_condition)?;
        let second = system.solve()?;
        let mut values = try_vec(points.len() * dim)?;
        for p in points {
            values.extend_from_slice(&p[..dim]);
        }
        let spline = CubicSpline {
            dim,
            options,
            knots,
            values,
            second,
        };
        if spline.coefficients_are_finite() {
            Ok(spline)
        } else {
            Err(FitFailure::NonFinite)
        }
    }

    /// Fits a natural spline (`S''_0 = S''_N = 0`) through all of `points` into this
    /// spline's own buffers, in two passes: the first computes each knot step, the row and
    /// right side of the interior equation it completes, and eliminates it at once (the
    /// Thomas algorithm); the second substitutes back. The same arithmetic as
    /// [`SplineSystem::solve`] for [`SystemShape::Interior`], with no matrix, right side or
    /// pivot array of its own (the pivots are kept in a per-thread buffer reused by every fit).
    ///
    /// `Ok(false)`, leaving the spline unusable, when consecutive points are closer than
    /// [`NEAR_DUPLICATE`] of the curve's size for chord-length or centripetal knots, or column
    /// knots do not increase: the general path merges or reports them.
    fn fit_natural_fused(
        &mut self,
        points: &[[f64; 3]],
        dim: usize,
        param: Parameterization,
        column_t: Option<&[f64]>,
    ) -> Result<bool, FitFailure> {
        // The knot step of each parameterization, chosen once (the loop is generic over it).
        if dim == 3 {
            self.fused_dim::<3>(points, param, column_t)
        } else {
            self.fused_dim::<2>(points, param, column_t)
        }
    }

    /// [`CubicSpline::fit_natural_fused`] in `D` dimensions (so the per-point work stays in
    /// registers).
    fn fused_dim<const D: usize>(
        &mut self,
        points: &[[f64; 3]],
        param: Parameterization,
        column_t: Option<&[f64]>,
    ) -> Result<bool, FitFailure> {
        let distance = |i: usize| params::distance(&points[i], &points[i + 1]);
        match (param, column_t) {
            (_, Some(t)) => {
                self.fused::<D>(points, |i| t[i + 1] - t[i], Some(t), None::<fn(f64) -> f64>)
            }
            (Parameterization::Uniform, _) => {
                self.fused::<D>(points, |_| 1.0, None, None::<fn(f64) -> f64>)
            }
            (Parameterization::Centripetal, _) => {
                self.fused::<D>(points, |i| distance(i).sqrt(), None, Some(|s: f64| s * s))
            }
            _ => self.fused::<D>(points, distance, None, Some(|s: f64| s)),
        }
    }

    /// [`CubicSpline::fit_natural_fused`] for knot steps `step(i)`, or the knots of a `t`
    /// column; `distance` (a step's length in data units) asks for the near-duplicate check.
    #[inline]
    fn fused<const D: usize>(
        &mut self,
        points: &[[f64; 3]],
        step: impl Fn(usize) -> f64,
        column: Option<&[f64]>,
        distance: Option<impl Fn(f64) -> f64>,
    ) -> Result<bool, FitFailure> {
        thread_local! {
            static PIVOTS: std::cell::RefCell<Vec<f64>> = const { std::cell::RefCell::new(Vec::new()) };
        }
        let n = points.len() - 1;
        let reserve = |v: &mut Vec<f64>, len: usize| {
            v.clear();
            v.try_reserve_exact(len)
                .map_err(|_| FitFailure::OutOfMemory)
        };
        // Local buffers (taken from the spline, given back): their lengths stay in registers.
        let (mut knots, mut values, mut second) = (
            std::mem::take(&mut self.knots),
            std::mem::take(&mut self.values),
            std::mem::take(&mut self.second),
        );
        let result = PIVOTS.with(|pivots| -> Result<bool, FitFailure> {
            let mut inv_pivots = pivots.borrow_mut();
            reserve(&mut knots, n + 1)?;
            reserve(&mut values, (n + 1) * D)?;
            reserve(&mut second, (n + 1) * D)?;
            reserve(&mut inv_pivots, n + 1)?;
            // Pass 1: knots, values, rows, forward elimination. Row i (interior knot i) is
            // `h_{i-1} S''_{i-1} + 2 (h_{i-1} + h_i) S''_i + h_i S''_{i+1} = k_i`.
            let mut t = column.map_or(0.0, |c| c[0]);
            knots.push(t);
            values.extend_from_slice(&points[0][..D]);
            second.extend_from_slice(&[0.0; D]);
            inv_pivots.push(0.0);
            // The shortest step and the total of the steps, in data units.
            let (mut shortest, mut total) = (f64::INFINITY, 0.0f64);
            let mut h_prev = 0.0;
            let mut slope_prev = [0.0f64; D];
            // `u_next = h_{i-1} / pivot_{i-1}`: one division on the recurrence's chain; the
            // reciprocals for pass 2 are off it.
            let (mut u_next, mut r_prev) = (0.0f64, [0.0f64; D]);
            for i in 0..n {
                let step = step(i);
                if let Some(d) = &distance {
                    let d = d(step);
                    shortest = shortest.min(d);
                    total += d;
                }
                let previous = t;
                t = match column {
                    Some(c) => c[i + 1],
                    None => t + step,
                };
                // The rows use knot differences, as every other consumer of the knots does.
                let h = t - previous;
                if !(h > 0.0 && h.is_finite()) {
                    return Ok(false);
                }
                knots.push(t);
                let (p, q) = (&points[i], &points[i + 1]);
                let inv_h = 1.0 / h;
                let mut slope = [0.0f64; D];
                for k in 0..D {
                    slope[k] = (q[k] - p[k]) * inv_h;
                }
                values.extend_from_slice(&q[..D]);
                if i >= 1 {
                    // Row i, now that h_i is known: eliminate it with row i - 1.
                    let u = u_next;
                    let pivot = 2.0 * (h_prev + h) - u * h_prev;
                    if pivot == 0.0 || !pivot.is_finite() {
                        return Err(FitFailure::NonFinite);
                    }
                    let mut r = [0.0f64; D];
                    for k in 0..D {
                        r[k] = 6.0 * (slope[k] - slope_prev[k]) - u * r_prev[k];
                    }
                    second.extend_from_slice(&r);
                    r_prev = r;
                    u_next = h / pivot;
                    inv_pivots.push(1.0 / pivot);
                }
                h_prev = h;
                slope_prev = slope;
            }
            // Close points make hooks with chord-length and centripetal knots: the general
            // path merges them, with warnings. The curve's size is at most the total of its
            // steps, so only a step that small calls for the exact size.
            if distance.is_some() && shortest <= NEAR_DUPLICATE * total {
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for p in points {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                }
                let size = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
                let tiny = NEAR_DUPLICATE * size;
                if (0..n).any(|i| params::distance(&points[i], &points[i + 1]) <= tiny) {
                    return Ok(false);
                }
            }
            second.extend_from_slice(&[0.0; D]);
            // Pass 2: back substitution (S''_N = 0 already), checking that every coefficient
            // stays finite: with S'' finite, a_n and c_n overflow only when a difference is
            // beyond h_n f64::MAX (checked without dividing, as `coefficients_are_finite`).
            let mut finite = true;
            let mut next = [0.0f64; D];
            for i in (0..n).rev() {
                let h = knots[i + 1] - knots[i];
                let inv = inv_pivots[i];
                let v = &values[i * D..(i + 2) * D];
                let m = &mut second[i * D..(i + 1) * D];
                for k in 0..D {
                    if i > 0 {
                        m[k] = (m[k] - h * next[k]) * inv;
                    }
                    let (m0, m1) = (m[k], next[k]);
                    finite &= m0.is_finite()
                        && (m1 - m0).abs() <= 6.0 * h * f64::MAX
                        && (v[D + k] - v[k]).abs() <= h * f64::MAX
                        && (h * (2.0 * m0 + m1)).is_finite();
                    next[k] = m0;
                }
            }
            if !finite {
                return Err(FitFailure::NonFinite);
            }
            Ok(true)
        });
        self.knots = knots;
        self.values = values;
        self.second = second;
        self.dim = D;
        result
    }

    /// True when every `a_n` and `c_n` is finite, checked with multiplications only
    /// (`|x / h| <= MAX` as `|x| <= h MAX`); `S''` and the points are finite already.
    fn coefficients_are_finite(&self) -> bool {
        let dim = self.dim;
        (0..self.segment_count()).all(|i| {
            let h = self.knots[i + 1] - self.knots[i];
            let v = &self.values[i * dim..(i + 2) * dim];
            let m = &self.second[i * dim..(i + 2) * dim];
            (0..dim).all(|k| {
                (m[dim + k] - m[k]).abs() <= 6.0 * h * f64::MAX
                    && (v[dim + k] - v[k]).abs() <= h * f64::MAX
                    && (h * (2.0 * m[k] + m[dim + k])).is_finite()
            })
        })
    }

    /// A spline of one knot and no segments: a lone point, drawn as a marker only.
    pub fn lone_point(point: [f64; 3], dim: usize, t: f64, options: FitOptions) -> CubicSpline {
        CubicSpline {
            dim,
            options,
            knots: vec![t],
            values: point[..dim].to_vec(),
            second: vec![0.0; dim],
        }
    }

    /// 2 or 3.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The options it was fitted with.
    pub fn options(&self) -> FitOptions {
        self.options
    }

    /// True for a periodic (closed) curve.
    pub fn is_closed(&self) -> bool {
        self.options.end_condition == EndCondition::Periodic && self.knots.len() > 1
    }

    /// The knots `t_0 .. t_N` (for a closed curve `t_N` closes the loop).
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Number of segments N (0 for a lone point).
    pub fn segment_count(&self) -> usize {
        self.knots.len() - 1
    }

    /// The point at knot `i` (z = 0 for 2D): exactly the input point.
    pub fn point(&self, i: usize) -> [f64; 3] {
        let mut p = [0.0; 3];
        p[..self.dim].copy_from_slice(&self.values[i * self.dim..(i + 1) * self.dim]);
        p
    }

    /// `S''` (second derivative `d2P/dt2`) at knot `i` (z = 0 for 2D).
    pub fn second_derivative(&self, i: usize) -> [f64; 3] {
        let mut p = [0.0; 3];
        p[..self.dim].copy_from_slice(&self.second[i * self.dim..(i + 1) * self.dim]);
        p
    }

    /// Segment `i` (`0 <= i < N`), its coefficients computed from the knots, points and
    /// `S''` by the formulas in the module documentation.
    #[inline]
    pub fn segment(&self, i: usize) -> Segment {
        let (t0, t1) = (self.knots[i], self.knots[i + 1]);
        let h = t1 - t0;
        let dim = self.dim;
        let mut s = Segment {
            t0,
            t1,
            a: [0.0; 3],
            b: [0.0; 3],
            c: [0.0; 3],
            d: [0.0; 3],
        };
        let v = &self.values[i * dim..(i + 2) * dim];
        let m = &self.second[i * dim..(i + 2) * dim];
        for k in 0..dim {
            let (v0, v1, m0, m1) = (v[k], v[dim + k], m[k], m[dim + k]);
            s.a[k] = (m1 - m0) / (6.0 * h);
            s.b[k] = m0 / 2.0;
            s.c[k] = (v1 - v0) / h - h * (2.0 * m0 + m1) / 6.0;
            s.d[k] = v0;
        }
        s
    }

    /// All segments in order.
    pub fn segments(&self) -> impl ExactSizeIterator<Item = Segment> + '_ {
        (0..self.segment_count()).map(|i| self.segment(i))
    }

    /// The Bezier control points of segment `i` (as [`Segment::to_bezier`]), straight from
    /// the knots, points and `S''` with no division:
    /// `P1 = v0 + (v1 - v0) / 3 - h^2 (2 m0 + m1) / 18`, `P2 = v1 - (v1 - v0) / 3 - h^2 (m0 + 2 m1) / 18`.
    #[inline]
    pub fn bezier(&self, i: usize) -> [[f64; 3]; 4] {
        let dim = self.dim;
        let h = self.knots[i + 1] - self.knots[i];
        let h2 = h * h / 18.0;
        let (mut p0, mut p1, mut p2, mut p3) = ([0.0; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
        for k in 0..dim {
            let (v0, v1) = (self.values[i * dim + k], self.values[(i + 1) * dim + k]);
            let (m0, m1) = (self.second[i * dim + k], self.second[(i + 1) * dim + k]);
            let third = (v1 - v0) / 3.0;
            p0[k] = v0;
            p1[k] = v0 + third - h2 * (2.0 * m0 + m1);
            p2[k] = v1 - third - h2 * (m0 + 2.0 * m1);
            p3[k] = v1;
        }
        [p0, p1, p2, p3]
    }

    /// The smallest and largest value of `dir . P(t)` over the whole curve (the points
    /// for a lone point), exact: the curve's extent in any direction, including its
    /// overshoot beyond the control points.
    ///
    /// The knots' own range comes first; only the segments whose Bezier control points reach
    /// past it (a cubic lies in its control points' hull) need their extrema solved.
    pub fn range_along(&self, dir: [f64; 3]) -> (f64, f64) {
        self.ranges_along([dir, dir])[0]
    }

    /// [`CubicSpline::range_along`] for two directions in one pass over the segments.
    pub fn ranges_along(&self, dirs: [[f64; 3]; 2]) -> [(f64, f64); 2] {
        let dot = |v: [f64; 3], d: [f64; 3]| v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
        let knots = self.knots.len();
        let mut out = [(f64::INFINITY, f64::NEG_INFINITY); 2];
        for i in 0..knots {
            let p = self.point(i);
            for (o, d) in out.iter_mut().zip(dirs) {
                let v = dot(p, d);
                *o = (o.0.min(v), o.1.max(v));
            }
        }
        let knot_ranges = out;
        for i in 0..self.segment_count() {
            let b = self.bezier(i);
            for (j, d) in dirs.iter().enumerate() {
                let (lo, hi) = knot_ranges[j];
                let (p1, p2) = (dot(b[1], *d), dot(b[2], *d));
                if p1 >= lo && p1 <= hi && p2 >= lo && p2 <= hi {
                    continue;
                }
                let (a, z) = self.segment(i).range_along(*d);
                out[j] = (out[j].0.min(a), out[j].1.max(z));
            }
        }
        out
    }

    /// The exact bounding box, `[[xmin, xmax], [ymin, ymax], [zmin, zmax]]` (z only
    /// meaningful for 3D), from the extrema of every segment's cubics.
    pub fn bbox(&self) -> [[f64; 2]; 3] {
        std::array::from_fn(|k| {
            let mut dir = [0.0; 3];
            dir[k] = 1.0;
            let (lo, hi) = self.range_along(dir);
            [lo, hi]
        })
    }

    /// The segment containing `t` and `t`'s local offset in it. Outside `[t_0, t_N]` an open
    /// curve extends its end segments (extrapolation); a closed curve wraps `t` by its period.
    /// Binary search: O(log N).
    pub fn locate(&self, t: f64) -> Option<(usize, f64)> {
        let n = self.segment_count();
        if n == 0 {
            return None;
        }
        let (t0, tn) = (self.knots[0], self.knots[n]);
        let t = if self.is_closed() && (t < t0 || t > tn) {
            t0 + (t - t0).rem_euclid(tn - t0)
        } else {
            t
        };
        let i = self.knots.partition_point(|&k| k <= t).clamp(1, n) - 1;
        Some((i, t - self.knots[i]))
    }

    /// Position at parameter `t`.
    pub fn eval(&self, t: f64) -> [f64; 3] {
        match self.locate(t) {
            Some((i, u)) => self.segment(i).eval_local(u),
            None => self.point(0),
        }
    }

    /// First derivative `dP/dt` at `t`.
    pub fn deriv(&self, t: f64) -> [f64; 3] {
        match self.locate(t) {
            Some((i, u)) => self.segment(i).deriv_local(u),
            None => [0.0; 3],
        }
    }

    /// Second derivative `d2P/dt2` at `t`.
    pub fn deriv2(&self, t: f64) -> [f64; 3] {
        match self.locate(t) {
            Some((i, u)) => self.segment(i).deriv2_local(u),
            None => [0.0; 3],
        }
    }
}

/// A spline fitted to one [`Curve`] of a point file, with the source line of every knot.
#[derive(Clone, Debug)]
pub struct FittedCurve {
    /// The spline.
    pub spline: CubicSpline,
    /// The 1-based source line of the point at each knot (a closed curve's last knot
    /// names the first point's line).
    pub lines: Vec<usize>,
    /// The curve's (series') name from the file, if any.
    pub name: Option<String>,
    /// The label-column text of the point at each knot, when the file was read with one.
    pub labels: Option<Vec<String>>,
    /// What was adjusted (merged duplicates...).
    pub warnings: Vec<Warning>,
    /// Index of its series in the file ([`crate::PointFile::series`]).
    pub series: usize,
    /// The data set it came from (0-based, gnuplot's `index`).
    pub dataset: usize,
    /// The block of the data set it came from (0-based).
    pub block: usize,
}

/// Consecutive points closer than this fraction of the curve's size (the largest side of
/// its bounding box) are merged for chord-length and centripetal knots: a step that short
/// is rounding noise, and its direction would bend the curve into a hook.
pub const NEAR_DUPLICATE: f64 = 1e-9;

/// Fits one curve of a point file: computes the knots for the parameterization, merges
/// consecutive points that coincide or lie closer than 1e-9 (`NEAR_DUPLICATE`) of the curve's
/// size where chord-length or centripetal knots need distinct points (with a warning naming
/// the lines), closes periodic curves (not doubling a last point that repeats the first),
/// and maps failures to errors that name the file and line.
pub fn fit_curve(curve: &Curve, source_name: &str, options: FitOptions) -> Result<FittedCurve> {
    let mut warnings = Vec::new();
    let warn = |warnings: &mut Vec<Warning>, line: usize, message: String| {
        warnings.push(Warning {
            source_name: source_name.to_string(),
            line,
            message,
            note: false,
        })
    };
    let param = options.parameterization;
    let closed = options.end_condition == EndCondition::Periodic;
    let first_line = curve.lines.first().copied().unwrap_or(0);
    let column_t = match (param, &curve.t) {
        (Parameterization::Column, Some(t)) => Some(t.as_slice()),
        (Parameterization::Column, None) => {
            return Err(Error::InvalidOption(
                "--param column needs parameter values from a column named t".into(),
            ));
        }
        _ => None,
    };
    let t_at = |i: usize| column_t.map_or(0.0, |t| t[i]);
    if let EndCondition::Clamped { start, end } = options.end_condition {
        for (flag, v) in [("--start-tangent", start), ("--end-tangent", end)] {
            if curve.dim == 3 && v[2].is_nan() {
                return Err(Error::InvalidOption(format!(
                    "{source_name}:{first_line}: the data is 3D (x y z): {flag} needs three components X,Y,Z"
                )));
            }
            if curve.dim == 2 && !v[2].is_nan() && v[2] != 0.0 {
                return Err(Error::InvalidOption(format!(
                    "{source_name}:{first_line}: {flag} has a z component but the data is 2D (x y); give X,Y, or read three columns with --3d"
                )));
            }
        }
    }
    let done = |spline: CubicSpline, lines: Vec<usize>, labels, warnings| FittedCurve {
        spline,
        lines,
        name: curve.name.clone(),
        labels,
        warnings,
        series: curve.series,
        dataset: curve.dataset,
        block: curve.block,
    };

    if curve.is_lone_point() {
        return Ok(done(
            CubicSpline::lone_point(curve.points[0], curve.dim, t_at(0), options),
            vec![first_line],
            curve.labels.as_ref().map(|l| l[..1].to_vec()),
            warnings,
        ));
    }

    // Natural ends, the common case: two passes over the points, no merging needed.
    if options.end_condition == EndCondition::Natural {
        let mut spline = CubicSpline::lone_point([0.0; 3], curve.dim, 0.0, options);
        match spline.fit_natural_fused(&curve.points, curve.dim, param, column_t) {
            Ok(true) => {
                let mut lines = Vec::new();
                lines
                    .try_reserve_exact(curve.lines.len())
                    .map_err(|_| out_of_memory(source_name, first_line, curve.points.len()))?;
                lines.extend_from_slice(&curve.lines);
                return Ok(done(spline, lines, curve.labels.clone(), warnings));
            }
            Ok(false) => {} // close points, or knots to check: the general path says which
            Err(FitFailure::OutOfMemory) => {
                return Err(out_of_memory(source_name, first_line, curve.points.len()));
            }
            Err(_) => {} // the general path names the failure
        }
    }

    // Points closer than this are one point.
    let size = {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &curve.points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max)
    };
    let eps = NEAR_DUPLICATE * size;
    let close = |p: &[f64; 3], q: &[f64; 3]| p == q || params::distance(p, q) <= eps;

    // The points that make knots: all of them unless close neighbours must merge.
    let merge =
        param.needs_distinct_points() && curve.points.windows(2).any(|w| close(&w[0], &w[1]));
    // The indices of the kept points, when some are merged away.
    let kept: Option<Vec<usize>> = merge.then(|| {
        let mut kept: Vec<usize> = Vec::with_capacity(curve.points.len());
        for (i, p) in curve.points.iter().enumerate() {
            if let Some(&last) = kept.last() {
                let q = &curve.points[last];
                if close(q, p) {
                    let what = if q == p {
                        "repeats the point".to_string()
                    } else {
                        format!(
                            "is {:.1e} from the point (closer than {NEAR_DUPLICATE:e} of the curve's size)",
                            params::distance(q, p)
                        )
                    };
                    warn(
                        &mut warnings,
                        curve.lines[i],
                        format!(
                            "{what} of line {}: coincident points merged ({} parameter steps must be positive)",
                            curve.lines[last],
                            param.name()
                        ),
                    );
                    continue;
                }
            }
            kept.push(i);
        }
        kept
    });
    let idx = |j: usize| kept.as_ref().map_or(j, |k| k[j]);
    let point = |j: usize| &curve.points[idx(j)];
    let mut count = kept.as_ref().map_or(curve.points.len(), Vec::len);
    let mut period_t = None;
    if closed {
        if count > 1 && close(point(0), point(count - 1)) {
            period_t = column_t.map(|t| t[idx(count - 1)]);
            count -= 1;
        } else if column_t.is_some() {
            return Err(Error::InvalidOption(format!(
                "{source_name}:{first_line}: a closed curve with --param column needs its last row to repeat the first point (its t closes the period)"
            )));
        }
        // At least 3 distinct points: p0, a point q != p0, and a third point off both.
        let p0 = *point(0);
        let distinct = match (0..count).map(point).find(|&&q| q != p0) {
            None => 1,
            Some(&q) if (0..count).map(point).any(|&r| r != p0 && r != q) => 3,
            Some(_) => 2,
        };
        if distinct < 3 {
            return Err(Error::TooFewPointsForClosed {
                source_name: source_name.to_string(),
                line: first_line,
                found: distinct,
            });
        }
    }

    // Memory reserved fallibly, as the natural path does: a fit too big is exit 2, never
    // an abort.
    let oom = |_| out_of_memory(source_name, first_line, count);
    let mut points: Cow<'_, [[f64; 3]]> = match &kept {
        None => Cow::Borrowed(&curve.points[..count]),
        Some(k) => {
            let mut v = try_vec(count + 1).map_err(oom)?;
            v.extend(k[..count].iter().map(|&i| curve.points[i]));
            Cow::Owned(v)
        }
    };
    let mut lines: Vec<usize> = try_vec(count + 1).map_err(oom)?;
    match &kept {
        None => lines.extend_from_slice(&curve.lines[..count]),
        Some(k) => lines.extend(k[..count].iter().map(|&i| curve.lines[i])),
    }
    let mut knots: Vec<f64> = try_vec(count + 1).map_err(oom)?;
    match (column_t, &kept) {
        (Some(t), None) => knots.extend_from_slice(&t[..count]),
        (Some(t), Some(k)) => knots.extend(k[..count].iter().map(|&i| t[i])),
        (None, _) => {
            let mut acc = 0.0;
            knots.push(0.0);
            for w in points.windows(2) {
                acc += param.step(&w[0], &w[1]);
                knots.push(acc);
            }
        }
    }
    if closed {
        let first = points[0];
        let closing = match period_t {
            Some(t) => t,
            None => knots[knots.len() - 1] + param.step(&points[points.len() - 1], &first),
        };
        knots.push(closing);
        if let Cow::Borrowed(b) = points {
            let mut v = try_vec(b.len() + 1).map_err(oom)?;
            v.extend_from_slice(b);
            points = Cow::Owned(v);
        }
        points.to_mut().push(first);
        lines.push(lines[0]);
    }

    if let Some(i) = (1..knots.len())
        .find(|&i| knots[i].partial_cmp(&knots[i - 1]) != Some(std::cmp::Ordering::Greater))
    {
        return Err(Error::Parse {
            source_name: source_name.to_string(),
            line: lines[i],
            column: None,
            message: format!(
                "parameter t must increase strictly: {} follows {}",
                knots[i],
                knots[i - 1]
            ),
        });
    }
    let spline = CubicSpline::fit(&points, curve.dim, knots, options).map_err(|f| match f {
        FitFailure::TooFewPoints => Error::TooFewPoints {
            source_name: source_name.to_string(),
            line: first_line,
            found: points.len(),
            note: String::new(),
        },
        FitFailure::OutOfMemory => out_of_memory(source_name, first_line, points.len()),
        FitFailure::KnotsNotIncreasing(_) | FitFailure::NonFinite | FitFailure::BadShape => Error::Numeric {
            source_name: source_name.to_string(),
            line: first_line,
            message:
                "the fit overflowed the range of f64 (parameter steps too small for these values?)"
                    .into(),
        },
    })?;
    // Labels follow the knots (a closed curve's last knot is its first point).
    let labels = curve.labels.as_ref().map(|all| {
        (0..lines.len())
            .map(|j| all[idx(if j < count { j } else { 0 })].clone())
            .collect()
    });
    Ok(done(spline, lines, labels, warnings))
}

/// An empty vector with room for `len` items, or [`FitFailure::OutOfMemory`].
fn try_vec<T>(len: usize) -> Result<Vec<T>, FitFailure> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| FitFailure::OutOfMemory)?;
    Ok(v)
}

/// Fits `curve` again into `fitted`, reusing its memory (no page is touched for the first
/// time when the curve is no bigger than the last one): for callers that fit many curves.
/// The result is the one [`fit_curve`] gives.
pub fn refit_curve(
    fitted: &mut FittedCurve,
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
) -> Result<()> {
    let column_t = match (options.parameterization, &curve.t) {
        (Parameterization::Column, Some(t)) => Some(t.as_slice()),
        _ => None,
    };
    let column_ok = options.parameterization != Parameterization::Column || column_t.is_some();
    if options.end_condition == EndCondition::Natural
        && column_ok
        && !curve.is_lone_point()
        && fitted.spline.dim == curve.dim
    {
        fitted.spline.options = options;
        if let Ok(true) = fitted.spline.fit_natural_fused(
            &curve.points,
            curve.dim,
            options.parameterization,
            column_t,
        ) {
            fitted.lines.clear();
            fitted
                .lines
                .try_reserve(curve.lines.len())
                .map_err(|_| out_of_memory(source_name, curve.lines[0], curve.points.len()))?;
            fitted.lines.extend_from_slice(&curve.lines);
            fitted.labels.clone_from(&curve.labels);
            fitted.name.clone_from(&curve.name);
            fitted.warnings.clear();
            fitted.series = curve.series;
            fitted.dataset = curve.dataset;
            fitted.block = curve.block;
            return Ok(());
        }
    }
    *fitted = fit_curve(curve, source_name, options)?;
    Ok(())
}

fn out_of_memory(source_name: &str, line: usize, points: usize) -> Error {
    Error::LimitExceeded(format!(
        "{source_name}:{line}: not enough memory to fit {points} points"
    ))
}

#[cfg(test)]
mod tests;

/// A point file with every curve fitted.
#[derive(Clone, Debug)]
pub struct FittedFile {
    /// File name or `<stdin>`.
    pub source_name: String,
    /// The file's name line, if any (a default title).
    pub title: Option<String>,
    /// The first line when it was not data (a name line or a header), and what it was.
    pub name_line: Option<crate::input::NameLine>,
    /// Which coordinates were read from dates or times (seconds since 1970 UTC).
    pub time_axes: [bool; 3],
    /// The original text of each x value read from a date or time, by source line.
    pub x_text: Vec<(usize, String)>,
    /// The series of the file (each curve names its own by index).
    pub series: Vec<crate::input::Series>,
    /// One fitted spline per curve (piece of a series) of the file, lone points included.
    pub curves: Vec<FittedCurve>,
    /// Everything worth telling the user, in file order (reader and fit warnings).
    pub warnings: Vec<crate::input::Warning>,
    /// The coordinates (x, y, z) whose splines were fitted through log10 of the data (for a
    /// log axis, `--fit-space axis`): on these the splines' values and coefficients are
    /// log10 of data units. All `false` for a fit in data space.
    pub log_coords: [bool; 3],
}

impl FittedFile {
    /// Point `p` of a spline of this file in data units: 10^v on the coordinates fitted in
    /// log space ([`FittedFile::log_coords`]), rounded to 15 significant digits so that a
    /// data value comes back as it was read (100, not 99.99999999999997).
    pub fn to_data(&self, p: [f64; 3]) -> [f64; 3] {
        let mut q = p;
        for k in (0..3).filter(|&k| self.log_coords[k]) {
            let v = 10f64.powf(p[k]);
            q[k] = format!("{v:.14e}").parse().unwrap_or(v);
        }
        q
    }
}
