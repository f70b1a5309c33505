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
pub mod smooth;
pub(crate) mod solve;
mod system;
pub(crate) mod typed;

pub use params::{EndCondition, NEAR_DUPLICATE, Parameterization};
pub(crate) use params::{curve_size, distance};
pub use smooth::Smoothing;
pub(crate) use solve::{Cyclic, Thomas};
pub use system::*;
pub use typed::{POINTS_SOURCE, Spline};

use crate::error::Result;

/// How to fit a spline.
///
/// ```
/// use splinefig::{EndCondition, FitOptions, Parameterization};
///
/// let closed = FitOptions {
///     parameterization: Parameterization::Centripetal,
///     end_condition: EndCondition::Periodic, // a closed curve
///     ..FitOptions::default()
/// };
/// assert_eq!(FitOptions::default().parameterization, Parameterization::Uniform);
/// assert_eq!(closed.end_condition.name(), "periodic");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FitOptions {
    /// How the knots are chosen.
    pub parameterization: Parameterization,
    /// What happens at the ends.
    pub end_condition: EndCondition,
    /// Interpolate (the default), or smooth with a penalty on the curvature
    /// ([`Smoothing`], module [`smooth`]): natural ends only.
    pub smoothing: Smoothing,
}

/// One segment of a spline in power basis: `v(t) = a u^3 + b u^2 + c u + d`, `u = t - t0`.
///
/// Arrays hold x, y, z; for 2D splines z is 0.
///
/// ```
/// use splinefig::{FitOptions, Spline};
///
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let g = s.segments().next().unwrap();
/// assert_eq!(g.eval_local(0.0), [0.0, 0.0, 0.0]); // d is the first point
/// assert_eq!(g.h(), 1.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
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
        crate::cubic::cubic_range(dot(self.a), dot(self.b), dot(self.c), dot(self.d), self.h())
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
///
/// ```
/// use splinefig::{CubicSpline, FitOptions};
///
/// // Points and knots given directly (z ignored for dim 2).
/// let points = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [3.0, 0.0, 0.0]];
/// let s = CubicSpline::fit(&points, 2, vec![0.0, 1.0, 2.0], FitOptions::default())?;
/// assert_eq!((s.dim(), s.segment_count()), (2, 2));
/// assert_eq!(s.eval(2.0), [3.0, 0.0, 0.0]);
/// assert_eq!(s.deriv2(0.0)[0], 0.0); // natural end
/// # Ok::<(), splinefig::Error>(())
/// ```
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

pub use crate::error::FitFailure;

impl CubicSpline {
    /// Fits a spline through `points` (first `dim` coordinates used) at parameter values
    /// `knots` (one per point, strictly increasing). For [`EndCondition::Periodic`] the last
    /// point must equal the first (the closing segment is part of the input).
    ///
    /// Use [`crate::fit::fit_curve`] for curves from a point file: it computes the knots, merges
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
    /// Fits the spline again, in place and reusing its buffers, through `points` (of the
    /// spline's dimension) with natural ends and `options`' knots: the fused path of
    /// [`CubicSpline::fit`]. `Ok(false)` when the points need the general path (merged
    /// near-duplicates, knots that do not increase); the spline is then unusable.
    pub(crate) fn refit_natural(
        &mut self,
        points: &[[f64; 3]],
        options: FitOptions,
        column_t: Option<&[f64]>,
    ) -> Result<bool, FitFailure> {
        self.options = options;
        self.fit_natural_fused(points, self.dim, options.parameterization, column_t)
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
    pub(crate) fn fit_natural_fused(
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
            for v in [&mut knots, &mut values, &mut second, &mut *inv_pivots] {
                crate::util::parallel::prefault(v);
            }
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
            // The last row's (h_{i-1}, h_i, u), with its 1 / pivot and u_next.
            let mut settled = ((f64::NAN, f64::NAN, f64::NAN), 0.0, 0.0);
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
                    // The pivot, u_next and 1 / pivot are a function of (h_{i-1}, h_i, u)
                    // alone: when those repeat (even steps, once the recurrence has
                    // settled, as uniform knots do within a few dozen rows), so do they,
                    // and the two divisions are not made again.
                    if (h_prev, h, u) != settled.0 {
                        let pivot = 2.0 * (h_prev + h) - u * h_prev;
                        if pivot == 0.0 || !pivot.is_finite() {
                            return Err(FitFailure::NonFinite);
                        }
                        settled = ((h_prev, h, u), 1.0 / pivot, h / pivot);
                    }
                    let mut r = [0.0f64; D];
                    for k in 0..D {
                        r[k] = 6.0 * (slope[k] - slope_prev[k]) - u * r_prev[k];
                    }
                    second.extend_from_slice(&r);
                    r_prev = r;
                    u_next = settled.2;
                    inv_pivots.push(settled.1);
                }
                h_prev = h;
                slope_prev = slope;
            }
            // Close points make hooks with chord-length and centripetal knots: the general
            // path merges them, with warnings. The curve's size is at most the total of its
            // steps, so only a step that small calls for the exact size.
            if distance.is_some()
                && shortest <= NEAR_DUPLICATE * total
                && has_near_duplicates(points)
            {
                return Ok(false);
            }
            second.extend_from_slice(&[0.0; D]);
            let finite = back_substitute::<D>(&knots, &values, &mut second, &inv_pivots);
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

    /// This spline, fitted with x held at 0, as the function of x its knots are: the x
    /// values become the knots (so `x(t) = t` exactly, with `S''_x = 0`) and the options
    /// record `options` (with [`Parameterization::X`]).
    pub(crate) fn into_function_of_x(mut self, options: FitOptions) -> CubicSpline {
        let dim = self.dim;
        for (i, &t) in self.knots.iter().enumerate() {
            self.values[i * dim] = t;
            self.second[i * dim] = 0.0;
        }
        self.options = FitOptions {
            parameterization: Parameterization::X,
            ..options
        };
        self
    }

    /// The same spline recording `options` (a smoothing spline's request, which a fit
    /// through the smoothed values cannot tell).
    pub(crate) fn with_options(mut self, options: FitOptions) -> CubicSpline {
        self.options = options;
        self
    }

    /// The polyline through `points` (one per knot) at this spline's knots: straight
    /// segments (`S'' = 0`), so its extent is the points' own. A smoothing spline's measured
    /// points, for the data window.
    pub(crate) fn polyline_at_knots(&self, points: &[[f64; 3]]) -> CubicSpline {
        let dim = self.dim;
        CubicSpline {
            dim,
            options: self.options,
            knots: self.knots.clone(),
            values: points.iter().flat_map(|p| p[..dim].to_vec()).collect(),
            second: vec![0.0; self.second.len()],
        }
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

    /// The inner control points `[P1, P2]` of a planar spline's segment `i`, as
    /// [`CubicSpline::bezier`] gives them (the same operations, so the same values).
    #[inline(always)]
    pub(crate) fn inner_controls_2d(&self, i: usize) -> [[f64; 2]; 2] {
        let h = self.knots[i + 1] - self.knots[i];
        let h2 = h * h / 18.0;
        let (v, m) = (
            &self.values[2 * i..2 * i + 4],
            &self.second[2 * i..2 * i + 4],
        );
        let (mut p1, mut p2) = ([0.0; 2], [0.0; 2]);
        for k in 0..2 {
            let (v0, v1, m0, m1) = (v[k], v[2 + k], m[k], m[2 + k]);
            let third = (v1 - v0) / 3.0;
            p1[k] = v0 + third - h2 * (2.0 * m0 + m1);
            p2[k] = v1 - third - h2 * (m0 + 2.0 * m1);
        }
        [p1, p2]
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

    /// [`CubicSpline::range_along`] for two directions in one pass over the segments (in
    /// pieces of 2 048 knots and segments, on several threads for a long curve, folded in
    /// order: the same values on any number of threads).
    pub fn ranges_along(&self, dirs: [[f64; 3]; 2]) -> [(f64, f64); 2] {
        const PIECE: usize = 2048;
        let dot = |v: [f64; 3], d: [f64; 3]| v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
        let empty = [(f64::INFINITY, f64::NEG_INFINITY); 2];
        let fold = |parts: Vec<[(f64, f64); 2]>| {
            parts.into_iter().fold(empty, |acc, p| {
                std::array::from_fn(|j| (acc[j].0.min(p[j].0), acc[j].1.max(p[j].1)))
            })
        };
        let knot_ranges = fold(crate::util::parallel::pieces(
            self.knots.len(),
            PIECE,
            |r| {
                let mut out = empty;
                for i in r {
                    let p = self.point(i);
                    for (o, d) in out.iter_mut().zip(dirs) {
                        let v = dot(p, d);
                        *o = (o.0.min(v), o.1.max(v));
                    }
                }
                out
            },
        ));
        let segments = crate::util::parallel::pieces(self.segment_count(), PIECE, |r| {
            let mut out = empty;
            for i in r {
                if self.dim == 2 {
                    // The test below without z (0 in every point, so its terms add only
                    // a signed zero, which compares equal).
                    let [p1, p2] = self.inner_controls_2d(i);
                    let dot2 = |v: [f64; 2], d: [f64; 3]| v[0] * d[0] + v[1] * d[1];
                    let inside = |v: f64, (lo, hi): (f64, f64)| v >= lo && v <= hi;
                    if (0..2).all(|j| {
                        inside(dot2(p1, dirs[j]), knot_ranges[j])
                            && inside(dot2(p2, dirs[j]), knot_ranges[j])
                    }) {
                        continue;
                    }
                }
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
        });
        let mut parts = vec![knot_ranges];
        parts.extend(segments);
        fold(parts)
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

/// True when two consecutive points lie within [`NEAR_DUPLICATE`] of the curve's size.
fn has_near_duplicates(points: &[[f64; 3]]) -> bool {
    let tiny = NEAR_DUPLICATE * curve_size(points);
    points
        .windows(2)
        .any(|w| params::distance(&w[0], &w[1]) <= tiny)
}

/// Pass 2 of the fused natural fit: back substitution (`S''_N = 0` already), checking
/// that every coefficient stays finite: with S'' finite, a_n and c_n overflow only when a
/// difference is beyond h_n f64::MAX (checked without dividing, as
/// `coefficients_are_finite`). False when one does not.
#[inline]
fn back_substitute<const D: usize>(
    knots: &[f64],
    values: &[f64],
    second: &mut [f64],
    inv_pivots: &[f64],
) -> bool {
    let n = knots.len() - 1;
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
    finite
}

/// An empty vector with room for `len` items, or [`FitFailure::OutOfMemory`].
pub(crate) fn try_vec<T>(len: usize) -> Result<Vec<T>, FitFailure> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| FitFailure::OutOfMemory)?;
    Ok(v)
}

#[cfg(test)]
mod tests;
