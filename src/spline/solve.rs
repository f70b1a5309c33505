//! Tridiagonal solvers: the Thomas algorithm and its cyclic (Sherman-Morrison) variant.
//!
//! The matrix of a spline fit depends only on the knots, so it is factored once and the
//! factors are applied to the right-hand side of every coordinate (x, y, z). Both solvers
//! are O(n) in time and memory and solve in place; they do not pivot, which is safe for the
//! strictly or weakly diagonally dominant systems every end condition here produces.

/// Why a tridiagonal system was not solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolveFailure {
    /// A pivot was zero or not finite.
    Singular,
    /// The factor's memory could not be reserved.
    OutOfMemory,
}

/// A tridiagonal matrix factored by forward elimination (the Thomas algorithm).
///
/// Row `i` of the matrix is `sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1]`, given by a row
/// function `row(i) = [sub, diag, sup]` so that the matrix is never stored: a spline's rows
/// are cheap functions of its knots. Elimination is the article's Gaussian forward
/// elimination specialised to three diagonals: `u[i] = sub[i] / d[i-1]`,
/// `d[i] = diag[i] - u[i] sup[i-1]`, and the right side `r[i] -= u[i] r[i-1]`; back
/// substitution then gives `x[n-1] = r[n-1] / d[n-1]`, `x[i] = (r[i] - sup[i] x[i+1]) / d[i]`.
/// Only the eliminated diagonal `d` is kept; every method takes the same row function.
#[derive(Clone, Debug)]
pub struct Thomas {
    /// The diagonal after elimination.
    pub d: Vec<f64>,
}

impl Thomas {
    /// Factors the n x n matrix whose row `i` is `row(i)` and, in the same pass, runs the
    /// forward elimination on `stride` interleaved right-hand sides in `r`
    /// (`r[i * stride + k]` is row `i` of right side `k`; `stride` may be 0 to factor only).
    /// `None` when a pivot is zero or not finite.
    pub fn eliminate(
        n: usize,
        row: impl Fn(usize) -> [f64; 3],
        r: &mut [f64],
        stride: usize,
    ) -> Option<Thomas> {
        Thomas::try_eliminate(n, row, r, stride).ok()
    }

    /// [`Thomas::eliminate`], telling a singular matrix from memory that could not be had
    /// (the factor's memory is reserved fallibly: a system too big aborts nothing).
    pub fn try_eliminate(
        n: usize,
        row: impl Fn(usize) -> [f64; 3],
        r: &mut [f64],
        stride: usize,
    ) -> Result<Thomas, SolveFailure> {
        let mut d: Vec<f64> = Vec::new();
        d.try_reserve_exact(n)
            .map_err(|_| SolveFailure::OutOfMemory)?;
        let mut prev_sup = 0.0;
        for i in 0..n {
            let [sub, diag, sup] = row(i);
            let pivot = if i == 0 {
                diag
            } else {
                let u = sub / d[i - 1];
                let (done, rest) = r.split_at_mut(i * stride);
                let prev = &done[(i - 1) * stride..];
                for (x, p) in rest[..stride].iter_mut().zip(prev) {
                    *x -= u * p;
                }
                diag - u * prev_sup
            };
            if pivot == 0.0 || !pivot.is_finite() {
                return Err(SolveFailure::Singular);
            }
            d.push(pivot);
            prev_sup = sup;
        }
        Ok(Thomas { d })
    }

    /// Factors the matrix only (see [`Thomas::eliminate`]).
    #[cfg(test)]
    pub fn factor(n: usize, row: impl Fn(usize) -> [f64; 3]) -> Option<Thomas> {
        Thomas::eliminate(n, row, &mut [], 0)
    }

    /// The size of the system.
    pub fn len(&self) -> usize {
        self.d.len()
    }

    /// The elimination factor `u[i] = sub[i] / d[i-1]` (0 for row 0).
    pub fn u(&self, row: impl Fn(usize) -> [f64; 3], i: usize) -> f64 {
        if i == 0 {
            0.0
        } else {
            row(i)[0] / self.d[i - 1]
        }
    }

    /// Forward elimination on `stride` interleaved right-hand sides of an already
    /// factored matrix, in place (the same arithmetic as [`Thomas::eliminate`]).
    pub fn forward(&self, row: impl Fn(usize) -> [f64; 3], r: &mut [f64], stride: usize) {
        for i in 1..self.len() {
            let u = row(i)[0] / self.d[i - 1];
            let (done, rest) = r.split_at_mut(i * stride);
            let prev = &done[(i - 1) * stride..];
            for (x, p) in rest[..stride].iter_mut().zip(prev) {
                *x -= u * p;
            }
        }
    }

    /// Back substitution on eliminated right-hand sides, in place: they become the solutions.
    pub fn back(&self, row: impl Fn(usize) -> [f64; 3], r: &mut [f64], stride: usize) {
        let n = self.len();
        if n == 0 {
            return;
        }
        for x in &mut r[(n - 1) * stride..n * stride] {
            *x /= self.d[n - 1];
        }
        for i in (0..n - 1).rev() {
            // The reciprocal does not depend on the previous row, so the divisions overlap
            // and only a multiply-add stays on the dependency chain.
            let (s, inv) = (row(i)[2], 1.0 / self.d[i]);
            let (head, next) = r.split_at_mut((i + 1) * stride);
            for (x, q) in head[i * stride..].iter_mut().zip(&next[..stride]) {
                *x = (*x - s * q) * inv;
            }
        }
    }

    /// Solves `A x = r` for `stride` interleaved right-hand sides of a factored matrix.
    pub fn solve(&self, row: impl Fn(usize) -> [f64; 3], r: &mut [f64], stride: usize) {
        self.forward(&row, r, stride);
        self.back(&row, r, stride);
    }
}

/// A cyclic tridiagonal matrix (periodic splines) factored for repeated solves.
///
/// Row `i` couples `x[i-1]`, `x[i]`, `x[i+1]` with indices taken modulo n, so the matrix
/// has two corner entries: `beta = A[0][n-1]` (the `sub` of row 0) and
/// `alpha = A[n-1][0]` (the `sup` of row n-1). It is written as a tridiagonal matrix `A'`
/// plus the rank-one update `u v^T` with `u = (gamma, 0, ..., 0, alpha)`,
/// `v = (1, 0, ..., 0, beta / gamma)`, `gamma = -diag[0]`, and solved with the
/// Sherman-Morrison formula (Numerical Recipes, section 2.7): one Thomas solve per right
/// side plus one shared solve `A' z = u`. Needs n >= 3.
#[derive(Clone, Debug)]
pub struct Cyclic {
    /// The factored tridiagonal part `A'`.
    pub inner: Thomas,
    z: Vec<f64>,
    alpha: f64,
    beta: f64,
    gamma: f64,
    denom: f64,
}

impl Cyclic {
    /// The rows of `A'`: the cyclic rows without corners, with `diag[0] - gamma` and
    /// `diag[n-1] - alpha beta / gamma`.
    /// Row `i` of the tridiagonal part `A'` (n rows), from the cyclic rows `row`.
    pub fn inner_row(&self, row: impl Fn(usize) -> [f64; 3], n: usize, i: usize) -> [f64; 3] {
        modified_row(&row, n, i, self.alpha, self.beta, self.gamma)
    }

    /// The shared solution `z` of `A' z = u`.
    pub fn z(&self) -> &[f64] {
        &self.z
    }

    /// `gamma = -diag[0]`, the rank-one update's scale.
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// The Sherman-Morrison correction factor for a right side whose `A' y = r` solution is
    /// `y` (`stride` interleaved, component `k`): `(y_0 + beta y_{n-1} / gamma) /
    /// (1 + z_0 + beta z_{n-1} / gamma)`; the solution is `y - factor z`.
    pub fn correction(&self, y: &[f64], stride: usize, k: usize) -> f64 {
        let n = self.z.len();
        (y[k] + self.beta * y[(n - 1) * stride + k] / self.gamma) / self.denom
    }

    /// Factors the cyclic matrix with rows `row(i)`; `None` if n < 3 or it is singular.
    pub fn factor(n: usize, row: impl Fn(usize) -> [f64; 3]) -> Option<Cyclic> {
        Cyclic::try_factor(n, row).ok()
    }

    /// [`Cyclic::factor`], telling a singular matrix from memory that could not be had.
    pub fn try_factor(n: usize, row: impl Fn(usize) -> [f64; 3]) -> Result<Cyclic, SolveFailure> {
        if n < 3 {
            return Err(SolveFailure::Singular);
        }
        let beta = row(0)[0];
        let alpha = row(n - 1)[2];
        let gamma = -row(0)[1];
        let inner_row = |i: usize| modified_row(&row, n, i, alpha, beta, gamma);
        let inner = Thomas::try_eliminate(n, inner_row, &mut [], 0)?;
        let mut z: Vec<f64> = Vec::new();
        z.try_reserve_exact(n)
            .map_err(|_| SolveFailure::OutOfMemory)?;
        z.resize(n, 0.0);
        z[0] = gamma;
        z[n - 1] = alpha;
        inner.solve(inner_row, &mut z, 1);
        let denom = 1.0 + z[0] + beta * z[n - 1] / gamma;
        if denom == 0.0 || !denom.is_finite() {
            return Err(SolveFailure::Singular);
        }
        Ok(Cyclic {
            inner,
            z,
            alpha,
            beta,
            gamma,
            denom,
        })
    }

    /// Solves `A x = r` for `stride` interleaved right-hand sides, in place.
    pub fn solve(&self, row: impl Fn(usize) -> [f64; 3], r: &mut [f64], stride: usize) {
        let n = self.z.len();
        self.inner.solve(|i| self.inner_row(&row, n, i), r, stride);
        for k in 0..stride {
            let fact = self.correction(r, stride, k);
            for (i, z) in self.z.iter().enumerate() {
                r[i * stride + k] -= fact * z;
            }
        }
    }
}

#[inline]
fn modified_row(
    row: &impl Fn(usize) -> [f64; 3],
    n: usize,
    i: usize,
    alpha: f64,
    beta: f64,
    gamma: f64,
) -> [f64; 3] {
    let mut r = row(i);
    if i == 0 {
        r[0] = 0.0;
        r[1] -= gamma;
    }
    if i == n - 1 {
        r[2] = 0.0;
        r[1] -= alpha * beta / gamma;
    }
    r
}

/// Rows from explicit diagonals (tests and small systems).
#[cfg(test)]
pub fn rows_of<'a>(
    sub: &'a [f64],
    diag: &'a [f64],
    sup: &'a [f64],
) -> impl Fn(usize) -> [f64; 3] + 'a {
    move |i| [sub[i], diag[i], sup[i]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::assert_close;

    /// The article's 3x3 system for x: elimination and back substitution, figure by figure.
    #[test]
    fn reproduces_the_articles_elimination_for_x() {
        let row = rows_of(&[0.0, 1.0, 1.0], &[4.0, 4.0, 4.0], &[1.0, 1.0, 0.0]);
        let t = Thomas::factor(3, &row).unwrap();
        assert_close(t.d[0], 4.0, 1e-12);
        assert_close(t.d[1], 3.75, 1e-12);
        assert_close(t.d[2], 3.733333333, 1e-9);
        assert_close(t.u(&row, 1), 0.25, 1e-12);
        assert_close(t.u(&row, 2), 0.266666667, 1e-9);
        let mut r = [390.42, -2088.9, 1151.46];
        t.forward(&row, &mut r, 1);
        assert_close(r[0], 390.42, 1e-9);
        assert_close(r[1], -2186.505, 1e-9);
        assert_close(r[2], 1734.528, 1e-9);
        t.back(&row, &mut r, 1);
        assert_close(r[0], 274.3457143, 1e-7);
        assert_close(r[1], -706.9628571, 1e-7);
        assert_close(r[2], 464.6057143, 1e-7);
    }

    #[test]
    fn reproduces_the_articles_elimination_for_y() {
        let row = rows_of(&[0.0, 1.0, 1.0], &[4.0, 4.0, 4.0], &[1.0, 1.0, 0.0]);
        let t = Thomas::factor(3, &row).unwrap();
        let mut r = [-6730.08, -892.56, 5052.66];
        t.forward(&row, &mut r, 1);
        assert_close(r[0], -6730.08, 1e-9);
        assert_close(r[1], 789.96, 1e-9);
        assert_close(r[2], 4842.004, 1e-9);
        t.back(&row, &mut r, 1);
        assert_close(r[0], -1648.719643, 1e-6);
        assert_close(r[1], -135.2014286, 1e-7);
        assert_close(r[2], 1296.965357, 1e-6);
    }

    fn dense_mul(sub: &[f64], diag: &[f64], sup: &[f64], x: &[f64], cyclic: bool) -> Vec<f64> {
        let n = x.len();
        (0..n)
            .map(|i| {
                let prev = if i > 0 {
                    x[i - 1]
                } else if cyclic {
                    x[n - 1]
                } else {
                    0.0
                };
                let next = if i + 1 < n {
                    x[i + 1]
                } else if cyclic {
                    x[0]
                } else {
                    0.0
                };
                sub[i] * prev + diag[i] * x[i] + sup[i] * next
            })
            .collect()
    }

    #[test]
    fn strided_solves_equal_separate_solves() {
        let (sub, diag, sup) = (
            [0.0, 1.0, 2.0, 1.0],
            [5.0, 6.0, 7.0, 5.0],
            [1.0, 2.0, 1.0, 0.0],
        );
        let row = rows_of(&sub, &diag, &sup);
        let t = Thomas::factor(4, &row).unwrap();
        let (mut a, mut b) = ([1.0, 2.0, 3.0, 4.0], [-1.0, 0.5, 7.0, 2.0]);
        let mut both = [1.0, -1.0, 2.0, 0.5, 3.0, 7.0, 4.0, 2.0];
        t.solve(&row, &mut a, 1);
        t.solve(&row, &mut b, 1);
        t.solve(&row, &mut both, 2);
        for i in 0..4 {
            assert_eq!(both[2 * i], a[i]);
            assert_eq!(both[2 * i + 1], b[i]);
        }
    }

    #[test]
    fn cyclic_solve_satisfies_the_system() {
        for n in 3..12 {
            let sub: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 0.1).collect();
            let sup: Vec<f64> = (0..n).map(|i| 0.5 + (i % 3) as f64).collect();
            let diag: Vec<f64> = (0..n).map(|i| 2.0 * (sub[i] + sup[i]) + 0.1).collect();
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 1.7).sin() * 10.0).collect();
            let r = dense_mul(&sub, &diag, &sup, &x, true);
            let row = rows_of(&sub, &diag, &sup);
            let c = Cyclic::factor(n, &row).unwrap();
            let mut sol = r.clone();
            c.solve(&row, &mut sol, 1);
            for (a, b) in sol.iter().zip(&x) {
                assert_close(*a, *b, 1e-9);
            }
        }
    }

    #[test]
    fn thomas_solve_satisfies_the_system() {
        let n = 50;
        let sub: Vec<f64> = (0..n).map(|i| 0.3 + (i % 5) as f64).collect();
        let sup: Vec<f64> = (0..n).map(|i| 1.0 + (i % 7) as f64 * 0.5).collect();
        let diag: Vec<f64> = (0..n).map(|i| 2.0 * (sub[i] + sup[i])).collect();
        let x: Vec<f64> = (0..n).map(|i| (i as f64).cos() * 3.0).collect();
        let r = dense_mul(&sub, &diag, &sup, &x, false);
        let row = rows_of(&sub, &diag, &sup);
        let t = Thomas::factor(n, &row).unwrap();
        let mut sol = r;
        t.solve(&row, &mut sol, 1);
        for (a, b) in sol.iter().zip(&x) {
            assert_close(*a, *b, 1e-10);
        }
    }

    #[test]
    fn singular_systems_are_refused() {
        assert!(Thomas::factor(2, rows_of(&[0.0, 1.0], &[0.0, 1.0], &[1.0, 0.0])).is_none());
        assert!(Cyclic::factor(2, rows_of(&[1.0, 1.0], &[4.0, 4.0], &[1.0, 1.0])).is_none());
    }
}
