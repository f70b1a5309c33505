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

pub use params::{EndCondition, Parameterization};
pub use solve::{Cyclic, Thomas};

use crate::error::{Error, Result};
use crate::points::{Curve, Warning};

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
    pub fn eval_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| ((self.a[k] * u + self.b[k]) * u + self.c[k]) * u + self.d[k])
    }

    /// First derivative `dP/dt` at local parameter `u`.
    pub fn deriv_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| (3.0 * self.a[k] * u + 2.0 * self.b[k]) * u + self.c[k])
    }

    /// Second derivative `d2P/dt2` at local parameter `u`.
    pub fn deriv2_local(&self, u: f64) -> [f64; 3] {
        std::array::from_fn(|k| 6.0 * self.a[k] * u + 2.0 * self.b[k])
    }

    /// The same cubic as Bezier control points `[P0, P1, P2, P3]` over `s = u / h` in [0, 1]:
    /// `P0 = d`, `P1 = d + c h / 3`, `P2 = d + (2 c h + b h^2) / 3`, `P3 = d + c h + b h^2 + a h^3`.
    /// Exact up to floating-point rounding.
    pub fn to_bezier(&self) -> [[f64; 3]; 4] {
        let h = self.h();
        let mut p = [[0.0; 3]; 4];
        for k in 0..3 {
            let (a, b, c, d) = (self.a[k] * h * h * h, self.b[k] * h * h, self.c[k] * h, self.d[k]);
            p[0][k] = d;
            p[1][k] = d + c / 3.0;
            p[2][k] = d + (2.0 * c + b) / 3.0;
            p[3][k] = d + c + b + a;
        }
        p
    }
}

/// A fitted parametric cubic spline through N+1 points (N segments), or a lone point
/// (one knot, no segments).
#[derive(Clone, Debug, PartialEq)]
pub struct CubicSpline {
    dim: usize,
    options: FitOptions,
    knots: Vec<f64>,
    /// `S''` at every knot, `dim` values each.
    second: Vec<f64>,
    /// Per segment and coordinate: `[a, b, c, d]`.
    coeffs: Vec<[f64; 4]>,
    /// Values at the knots, `dim` each (the last one for the end of the last segment).
    values: Vec<f64>,
}

/// Why a low-level fit failed; [`fit_curve`] turns it into an [`Error`] with line numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitFailure {
    /// Fewer points than the end condition needs.
    TooFewPoints,
    /// Knot `i` is not greater than knot `i - 1`.
    KnotsNotIncreasing(usize),
    /// The arithmetic left the range of f64.
    NonFinite,
}

/// The tridiagonal system of one fit: its matrix (shared by all coordinates) and one
/// right-hand side per coordinate. `explain` prints exactly this.
#[derive(Clone, Debug)]
pub struct SplineSystem {
    /// Which unknowns the rows stand for.
    pub shape: SystemShape,
    /// The parameter steps `h_n`.
    pub h: Vec<f64>,
    /// Sub-diagonal (`sub[0]` is the corner entry of a cyclic system, else unused).
    pub sub: Vec<f64>,
    /// Diagonal.
    pub diag: Vec<f64>,
    /// Super-diagonal (`sup[last]` is the corner entry of a cyclic system, else unused).
    pub sup: Vec<f64>,
    /// Right-hand sides, one per coordinate.
    pub rhs: Vec<Vec<f64>>,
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
    /// eliminating `S''_0` and `S''_N`, which are recovered from the third-derivative conditions.
    NotAKnot,
    /// Clamped: unknowns `S''_0 .. S''_N`, first and last rows from the end tangents.
    Full,
    /// Periodic: unknowns `S''_0 .. S''_{N-1}` in a cyclic system, `S''_N = S''_0`.
    Cyclic,
}

impl SplineSystem {
    /// Builds the system for knots `t` and values `v` (`dim` coordinates per point,
    /// `v[n] == v[0]` for periodic).
    pub fn build(
        t: &[f64],
        v: &[[f64; 3]],
        dim: usize,
        end: &EndCondition,
    ) -> Result<SplineSystem, FitFailure> {
        let n = t.len().saturating_sub(1);
        if n == 0 {
            return Err(FitFailure::TooFewPoints);
        }
        let mut h = Vec::with_capacity(n);
        for i in 0..n {
            let step = t[i + 1] - t[i];
            if !(step > 0.0) || !step.is_finite() {
                return Err(FitFailure::KnotsNotIncreasing(i + 1));
            }
            h.push(step);
        }
        let slope = |k: usize, i: usize| (v[i + 1][k] - v[i][k]) / h[i];
        let interior_rhs = |k: usize, i: usize| 6.0 * (slope(k, i) - slope(k, i - 1));

        let (shape, rows) = match end {
            EndCondition::Natural if n == 1 => (SystemShape::Line, 0),
            EndCondition::NotAKnot if n == 1 => (SystemShape::Line, 0),
            EndCondition::Natural => (SystemShape::Interior, n - 1),
            EndCondition::NotAKnot if n == 2 => (SystemShape::Parabola, 1),
            EndCondition::NotAKnot => (SystemShape::NotAKnot, n - 1),
            EndCondition::Clamped { .. } => (SystemShape::Full, n + 1),
            EndCondition::Periodic if n < 3 => return Err(FitFailure::TooFewPoints),
            EndCondition::Periodic => (SystemShape::Cyclic, n),
        };
        let mut sub = vec![0.0; rows];
        let mut diag = vec![0.0; rows];
        let mut sup = vec![0.0; rows];
        let mut rhs = vec![vec![0.0; rows]; dim];
        match shape {
            SystemShape::Line => {}
            SystemShape::Parabola => {
                diag[0] = 3.0 * (h[0] + h[1]);
                for (k, r) in rhs.iter_mut().enumerate() {
                    r[0] = interior_rhs(k, 1);
                }
            }
            SystemShape::Interior | SystemShape::NotAKnot => {
                for j in 0..rows {
                    let i = j + 1;
                    sub[j] = h[i - 1];
                    diag[j] = 2.0 * (h[i - 1] + h[i]);
                    sup[j] = h[i];
                }
                for (k, r) in rhs.iter_mut().enumerate() {
                    for (j, rj) in r.iter_mut().enumerate() {
                        *rj = interior_rhs(k, j + 1);
                    }
                }
                if shape == SystemShape::NotAKnot {
                    let (h0, h1) = (h[0], h[1]);
                    diag[0] = (h0 + h1) * (h0 + 2.0 * h1) / h1;
                    sup[0] = (h1 * h1 - h0 * h0) / h1;
                    let (a, b) = (h[n - 2], h[n - 1]);
                    let last = rows - 1;
                    sub[last] = (a * a - b * b) / a;
                    diag[last] = (a + b) * (2.0 * a + b) / a;
                }
                sub[0] = 0.0;
                sup[rows - 1] = 0.0;
            }
            SystemShape::Full => {
                let (start, end_tangent) = match end {
                    EndCondition::Clamped { start, end } => (start, end),
                    _ => unreachable!("Full is only built for clamped ends"),
                };
                diag[0] = 2.0 * h[0];
                sup[0] = h[0];
                for i in 1..n {
                    sub[i] = h[i - 1];
                    diag[i] = 2.0 * (h[i - 1] + h[i]);
                    sup[i] = h[i];
                }
                sub[n] = h[n - 1];
                diag[n] = 2.0 * h[n - 1];
                for (k, r) in rhs.iter_mut().enumerate() {
                    r[0] = 6.0 * (slope(k, 0) - start[k]);
                    for (i, ri) in r.iter_mut().enumerate().take(n).skip(1) {
                        *ri = interior_rhs(k, i);
                    }
                    r[n] = 6.0 * (end_tangent[k] - slope(k, n - 1));
                }
            }
            SystemShape::Cyclic => {
                for i in 0..n {
                    let prev = if i == 0 { n - 1 } else { i - 1 };
                    sub[i] = h[prev];
                    diag[i] = 2.0 * (h[prev] + h[i]);
                    sup[i] = h[i];
                }
                for (k, r) in rhs.iter_mut().enumerate() {
                    for (i, ri) in r.iter_mut().enumerate() {
                        let prev = if i == 0 { n - 1 } else { i - 1 };
                        *ri = 6.0 * (slope(k, i) - slope(k, prev));
                    }
                }
            }
        }
        Ok(SplineSystem {
            shape,
            h,
            sub,
            diag,
            sup,
            rhs,
        })
    }

    /// Solves the system and returns `S''` at every knot (`N + 1` rows of `dim` values).
    pub fn solve(&self) -> Result<Vec<f64>, FitFailure> {
        let n = self.h.len();
        let dim = self.rhs.len();
        let mut m = vec![0.0; (n + 1) * dim];
        let mut work = vec![0.0; self.diag.len()];
        let thomas = match self.shape {
            SystemShape::Line | SystemShape::Cyclic => None,
            _ => Some(Thomas::new(&self.sub, &self.diag, &self.sup).ok_or(FitFailure::NonFinite)?),
        };
        let cyclic = match self.shape {
            SystemShape::Cyclic => {
                Some(Cyclic::new(&self.sub, &self.diag, &self.sup).ok_or(FitFailure::NonFinite)?)
            }
            _ => None,
        };
        for k in 0..dim {
            work.copy_from_slice(&self.rhs[k]);
            if let Some(t) = &thomas {
                t.solve(&mut work);
            }
            if let Some(c) = &cyclic {
                c.solve(&mut work);
            }
            let mut set = |i: usize, value: f64| m[i * dim + k] = value;
            match self.shape {
                SystemShape::Line => {}
                SystemShape::Parabola => (0..=n).for_each(|i| set(i, work[0])),
                SystemShape::Interior => {
                    for (j, &w) in work.iter().enumerate() {
                        set(j + 1, w);
                    }
                }
                SystemShape::NotAKnot => {
                    for (j, &w) in work.iter().enumerate() {
                        set(j + 1, w);
                    }
                    let h = &self.h;
                    let first = ((h[0] + h[1]) * work[0] - h[0] * work[1]) / h[1];
                    let last =
                        ((h[n - 1] + h[n - 2]) * work[n - 2] - h[n - 1] * work[n - 3]) / h[n - 2];
                    set(0, first);
                    set(n, last);
                }
                SystemShape::Full => {
                    for (i, &w) in work.iter().enumerate() {
                        set(i, w);
                    }
                }
                SystemShape::Cyclic => {
                    for (i, &w) in work.iter().enumerate() {
                        set(i, w);
                    }
                    set(n, work[0]);
                }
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
    pub fn fit(
        points: &[[f64; 3]],
        dim: usize,
        knots: &[f64],
        options: FitOptions,
    ) -> Result<CubicSpline, FitFailure> {
        assert!(
            (2..=3).contains(&dim) && points.len() == knots.len(),
            "CubicSpline::fit: dim must be 2 or 3 and there must be one knot per point"
        );
        let n = points.len().saturating_sub(1);
        let system = SplineSystem::build(knots, points, dim, &options.end_condition)?;
        let second = system.solve()?;
        let h = &system.h;
        let mut coeffs = Vec::with_capacity(n * dim);
        for i in 0..n {
            for k in 0..dim {
                let (m0, m1) = (second[i * dim + k], second[(i + 1) * dim + k]);
                let (v0, v1) = (points[i][k], points[i + 1][k]);
                let a = (m1 - m0) / (6.0 * h[i]);
                let b = m0 / 2.0;
                let c = (v1 - v0) / h[i] - h[i] * (2.0 * m0 + m1) / 6.0;
                if !(a.is_finite() && c.is_finite()) {
                    return Err(FitFailure::NonFinite);
                }
                coeffs.push([a, b, c, v0]);
            }
        }
        let values = points.iter().flat_map(|p| p[..dim].iter().copied()).collect();
        Ok(CubicSpline {
            dim,
            options,
            knots: knots.to_vec(),
            second,
            coeffs,
            values,
        })
    }

    /// A spline of one knot and no segments: a lone point, drawn as a marker only.
    pub fn lone_point(point: [f64; 3], dim: usize, t: f64, options: FitOptions) -> CubicSpline {
        CubicSpline {
            dim,
            options,
            knots: vec![t],
            second: vec![0.0; dim],
            coeffs: Vec::new(),
            values: point[..dim].to_vec(),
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
        self.options.end_condition == EndCondition::Periodic && !self.coeffs.is_empty()
    }

    /// The knots `t_0 .. t_N` (for a closed curve `t_N` closes the loop).
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Number of segments N (0 for a lone point).
    pub fn segment_count(&self) -> usize {
        self.knots.len() - 1
    }

    /// The point at knot `i` (z = 0 for 2D).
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

    /// Segment `i` (`0 <= i < N`).
    pub fn segment(&self, i: usize) -> Segment {
        let mut s = Segment {
            t0: self.knots[i],
            t1: self.knots[i + 1],
            a: [0.0; 3],
            b: [0.0; 3],
            c: [0.0; 3],
            d: [0.0; 3],
        };
        for k in 0..self.dim {
            let [a, b, c, d] = self.coeffs[i * self.dim + k];
            s.a[k] = a;
            s.b[k] = b;
            s.c[k] = c;
            s.d[k] = d;
        }
        s
    }

    /// All segments in order.
    pub fn segments(&self) -> impl ExactSizeIterator<Item = Segment> + '_ {
        (0..self.segment_count()).map(|i| self.segment(i))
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
    /// The curve's name from the file, if any.
    pub name: Option<String>,
    /// What was adjusted (merged duplicates...).
    pub warnings: Vec<Warning>,
}

/// Fits one curve of a point file: computes the knots for the parameterization, merges
/// consecutive coincident points where chord-length or centripetal knots would coincide
/// (with a warning naming the lines), closes periodic curves (not doubling a last point
/// that repeats the first), and maps failures to errors that name the file and line.
pub fn fit_curve(curve: &Curve, source_name: &str, options: FitOptions) -> Result<FittedCurve> {
    let mut warnings = Vec::new();
    let warn = |warnings: &mut Vec<Warning>, line: usize, message: String| {
        warnings.push(Warning {
            source_name: source_name.to_string(),
            line,
            message,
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

    if curve.is_lone_point() {
        return Ok(FittedCurve {
            spline: CubicSpline::lone_point(curve.points[0], curve.dim, t_at(0), options),
            lines: vec![first_line],
            name: curve.name.clone(),
            warnings,
        });
    }

    // Keep indices of the points that make knots.
    let mut keep: Vec<usize> = Vec::with_capacity(curve.points.len() + 1);
    for (i, p) in curve.points.iter().enumerate() {
        if let Some(&last) = keep.last() {
            if param.needs_distinct_points() && curve.points[last] == *p {
                warn(
                    &mut warnings,
                    curve.lines[i],
                    format!(
                        "repeats the point of line {}: coincident points merged ({} parameter steps must be positive)",
                        curve.lines[last],
                        param.name()
                    ),
                );
                continue;
            }
        }
        keep.push(i);
    }
    let mut period_t = None;
    if closed {
        let (first, last) = (keep[0], keep[keep.len() - 1]);
        if keep.len() > 1 && curve.points[first] == curve.points[last] {
            period_t = column_t.map(|t| t[last]);
            keep.pop();
        } else if column_t.is_some() {
            return Err(Error::InvalidOption(format!(
                "{source_name}:{first_line}: a closed curve with --param column needs its last row to repeat the first point (its t closes the period)"
            )));
        }
        let distinct = {
            let mut d: Vec<[f64; 3]> = keep.iter().map(|&i| curve.points[i]).collect();
            d.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
            d.dedup();
            d.len()
        };
        if distinct < 3 {
            return Err(Error::TooFewPointsForClosed {
                source_name: source_name.to_string(),
                line: first_line,
                found: distinct,
            });
        }
    }

    let mut points: Vec<[f64; 3]> = keep.iter().map(|&i| curve.points[i]).collect();
    let mut lines: Vec<usize> = keep.iter().map(|&i| curve.lines[i]).collect();
    let mut knots: Vec<f64> = Vec::with_capacity(points.len() + 1);
    match column_t {
        Some(t) => knots.extend(keep.iter().map(|&i| t[i])),
        None => {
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
        points.push(first);
        lines.push(lines[0]);
    }

    let spline = CubicSpline::fit(&points, curve.dim, &knots, options).map_err(|f| match f {
        FitFailure::TooFewPoints => Error::TooFewPoints {
            source_name: source_name.to_string(),
            line: first_line,
            found: points.len(),
        },
        FitFailure::KnotsNotIncreasing(i) => Error::Parse {
            source_name: source_name.to_string(),
            line: lines[i.min(lines.len() - 1)],
            column: None,
            message: format!(
                "parameter t must increase strictly: {} follows {}",
                knots[i],
                knots[i - 1]
            ),
        },
        FitFailure::NonFinite => Error::Numeric {
            source_name: source_name.to_string(),
            line: first_line,
            message: "the fit overflowed the range of f64 (parameter steps too small for these values?)".into(),
        },
    })?;
    Ok(FittedCurve {
        spline,
        lines,
        name: curve.name.clone(),
        warnings,
    })
}

#[cfg(test)]
mod tests;
