//! The tridiagonal system of a fit: its rows and right-hand sides for every end condition, and its solution.

use super::solve;
use crate::EndCondition;
use crate::spline::{Cyclic, FitFailure, Thomas, try_vec};

/// The tridiagonal system of one fit: its rows (one matrix, shared by all coordinates) and
/// one right-hand side per coordinate, computed from the knots and points on demand so
/// that fitting never stores the matrix. `explain` prints exactly these rows.
///
/// ```
/// use splinefig::{EndCondition, spline::{SplineSystem, SystemShape}};
/// // The article's example, natural ends: the unknowns are S'' at the interior knots.
/// let t = [0.0, 1.0, 2.0, 3.0];
/// let v = [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [2.0, 0.0, 0.0], [3.0, 2.0, 0.0]];
/// let system = SplineSystem::new(&t, &v, 2, EndCondition::Natural)?;
/// assert_eq!(system.shape(), SystemShape::Interior);
/// assert_eq!(system.row(0), [0.0, 4.0, 1.0]); // 4 S''_1 + S''_2 = k_1 (uniform steps)
/// assert_eq!(system.rhs(0, 1), 6.0 * ((0.0 - 2.0) - (2.0 - 0.0)));
/// let m = system.solve()?; // S'' at every knot, x and y interleaved
/// assert_eq!((m[0], m[6]), (0.0, 0.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct SplineSystem<'a> {
    shape: SystemShape,
    knots: &'a [f64],
    values: &'a [[f64; 3]],
    dim: usize,
    end: EndCondition,
}

/// The unknowns of a [`SplineSystem`] and how `S''` at all knots follows from them.
///
/// ```
/// use splinefig::{EndCondition, spline::{SplineSystem, SystemShape}};
/// let t = [0.0, 1.0, 2.0];
/// let v = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]];
/// let shape = |end| SplineSystem::new(&t, &v, 2, end).map(|s| s.shape());
/// assert_eq!(shape(EndCondition::NotAKnot), Ok(SystemShape::Parabola));
/// assert_eq!(shape(EndCondition::Clamped { start: [1.0, 0.0, 0.0], end: [1.0, 0.0, 0.0] }), Ok(SystemShape::Full));
/// assert!(shape(EndCondition::Periodic).is_err()); // a closed curve needs 3 segments
/// ```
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
