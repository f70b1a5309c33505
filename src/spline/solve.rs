//! Tridiagonal solvers: the Thomas algorithm and its cyclic (Sherman-Morrison) variant.
//!
//! The matrix of a spline fit depends only on the knots, so it is factored once and the
//! factors are applied to the right-hand side of every coordinate (x, y, z). Both solvers
//! are O(n) in time and memory and solve in place; they do not pivot, which is safe for the
//! strictly or weakly diagonally dominant systems every end condition here produces.

/// A tridiagonal matrix factored by forward elimination (the Thomas algorithm).
///
/// Row `i` of the matrix is `sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1]`. Elimination
/// is the article's Gaussian forward elimination specialised to three diagonals:
/// `u[i] = sub[i] / d[i-1]`, `d[i] = diag[i] - u[i] sup[i-1]`, and the right side
/// `r[i] -= u[i] r[i-1]`; back substitution then gives
/// `x[n-1] = r[n-1] / d[n-1]`, `x[i] = (r[i] - sup[i] x[i+1]) / d[i]`.
#[derive(Clone, Debug)]
pub struct Thomas {
    /// Elimination factors `u[i]` (`u[0] = 0`).
    pub u: Vec<f64>,
    /// The diagonal after elimination.
    pub d: Vec<f64>,
    /// The superdiagonal (unchanged by elimination).
    pub sup: Vec<f64>,
}

impl Thomas {
    /// Factors the matrix with diagonals `sub`, `diag`, `sup` (all of length n; `sub[0]`
    /// and `sup[n-1]` are ignored). Returns `None` when a pivot is zero or not finite.
    pub fn new(sub: &[f64], diag: &[f64], sup: &[f64]) -> Option<Thomas> {
        Thomas::from_rows(diag.len(), |i| [sub[i], diag[i], sup[i]])
    }

    /// Factors the n x n matrix whose row `i` is `row(i) = [sub, diag, sup]`, without
    /// materialising the matrix first. `None` when a pivot is zero or not finite.
    pub fn from_rows(n: usize, row: impl Fn(usize) -> [f64; 3]) -> Option<Thomas> {
        let mut u = Vec::with_capacity(n);
        let mut d = Vec::with_capacity(n);
        let mut sup = Vec::with_capacity(n);
        if n == 0 {
            return Some(Thomas { u, d, sup });
        }
        let [_, d0, s0] = row(0);
        u.push(0.0);
        d.push(d0);
        sup.push(s0);
        for i in 1..n {
            let prev = d[i - 1];
            if prev == 0.0 || !prev.is_finite() {
                return None;
            }
            let [sb, dg, sp] = row(i);
            let ui = sb / prev;
            u.push(ui);
            d.push(dg - ui * sup[i - 1]);
            sup.push(sp);
        }
        if d[n - 1] == 0.0 || !d[n - 1].is_finite() {
            return None;
        }
        sup[n - 1] = 0.0;
        Some(Thomas { u, d, sup })
    }

    /// The size of the system.
    pub fn len(&self) -> usize {
        self.d.len()
    }

    /// True for an empty system.
    pub fn is_empty(&self) -> bool {
        self.d.is_empty()
    }

    /// Forward elimination on a right-hand side, in place.
    pub fn forward(&self, r: &mut [f64]) {
        self.forward_strided(r, 1);
    }

    /// Back substitution on an eliminated right-hand side, in place: it becomes the solution.
    pub fn back(&self, r: &mut [f64]) {
        self.back_strided(r, 1);
    }

    /// Solves `A x = r` in place.
    pub fn solve(&self, r: &mut [f64]) {
        self.solve_strided(r, 1);
    }

    /// Solves `stride` systems at once, in place: `r[i * stride + k]` is row `i` of right
    /// side `k` (x, y, z interleaved as the points are). One pass over the factors serves
    /// every coordinate.
    pub fn solve_strided(&self, r: &mut [f64], stride: usize) {
        self.forward_strided(r, stride);
        self.back_strided(r, stride);
    }

    fn forward_strided(&self, r: &mut [f64], stride: usize) {
        let n = self.len().min(r.len() / stride);
        for i in 1..n {
            let u = self.u[i];
            let (done, rest) = r.split_at_mut(i * stride);
            let prev = &done[(i - 1) * stride..];
            for (x, p) in rest[..stride].iter_mut().zip(prev) {
                *x -= u * p;
            }
        }
    }

    fn back_strided(&self, r: &mut [f64], stride: usize) {
        let n = self.len().min(r.len() / stride);
        if n == 0 {
            return;
        }
        for x in &mut r[(n - 1) * stride..n * stride] {
            *x /= self.d[n - 1];
        }
        for i in (0..n - 1).rev() {
            let (s, d) = (self.sup[i], self.d[i]);
            let (head, next) = r.split_at_mut((i + 1) * stride);
            for (x, q) in head[i * stride..].iter_mut().zip(&next[..stride]) {
                *x = (*x - s * q) / d;
            }
        }
    }
}

/// A cyclic tridiagonal matrix (periodic splines) factored for repeated solves.
///
/// Row `i` couples `x[i-1]`, `x[i]`, `x[i+1]` with indices taken modulo n, so the matrix
/// has two corner entries: `beta = A[0][n-1] = sub[0]` and `alpha = A[n-1][0] = sup[n-1]`.
/// It is written as a tridiagonal matrix plus the rank-one update `u v^T` with
/// `u = (gamma, 0, ..., 0, alpha)`, `v = (1, 0, ..., 0, beta / gamma)`, `gamma = -diag[0]`, and
/// solved with the Sherman-Morrison formula (Numerical Recipes, section 2.7): two Thomas
/// solves, one of which (`z`) is shared by all right-hand sides. Needs n >= 3.
#[derive(Clone, Debug)]
pub struct Cyclic {
    /// The factored tridiagonal part.
    pub inner: Thomas,
    z: Vec<f64>,
    gamma: f64,
    beta: f64,
    denom: f64,
}

impl Cyclic {
    /// Factors the cyclic matrix; `None` if n < 3 or the system is singular.
    pub fn new(sub: &[f64], diag: &[f64], sup: &[f64]) -> Option<Cyclic> {
        let n = diag.len();
        if n < 3 {
            return None;
        }
        let beta = sub[0];
        let alpha = sup[n - 1];
        let gamma = -diag[0];
        let mut d = diag.to_vec();
        d[0] -= gamma;
        d[n - 1] -= alpha * beta / gamma;
        let inner = Thomas::new(sub, &d, sup)?;
        let mut z = vec![0.0; n];
        z[0] = gamma;
        z[n - 1] = alpha;
        inner.solve(&mut z);
        let denom = 1.0 + z[0] + beta * z[n - 1] / gamma;
        if denom == 0.0 || !denom.is_finite() {
            return None;
        }
        Some(Cyclic {
            inner,
            z,
            gamma,
            beta,
            denom,
        })
    }

    /// Solves `A x = r` in place.
    pub fn solve(&self, r: &mut [f64]) {
        self.solve_strided(r, 1);
    }

    /// Solves `stride` interleaved systems at once, in place (see [`Thomas::solve_strided`]).
    pub fn solve_strided(&self, r: &mut [f64], stride: usize) {
        let n = self.z.len();
        self.inner.solve_strided(r, stride);
        for k in 0..stride {
            let fact = (r[k] + self.beta * r[(n - 1) * stride + k] / self.gamma) / self.denom;
            for (i, z) in self.z.iter().enumerate() {
                r[i * stride + k] -= fact * z;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::assert_close;

    /// The article's 3x3 system for x: elimination and back substitution, figure by figure.
    #[test]
    fn reproduces_the_articles_elimination_for_x() {
        let t = Thomas::new(&[0.0, 1.0, 1.0], &[4.0, 4.0, 4.0], &[1.0, 1.0, 0.0]).unwrap();
        assert_close(t.d[0], 4.0, 1e-12);
        assert_close(t.d[1], 3.75, 1e-12);
        assert_close(t.d[2], 3.733333333, 1e-9);
        assert_close(t.u[1], 0.25, 1e-12);
        assert_close(t.u[2], 0.266666667, 1e-9);
        let mut r = [390.42, -2088.9, 1151.46];
        t.forward(&mut r);
        assert_close(r[0], 390.42, 1e-9);
        assert_close(r[1], -2186.505, 1e-9);
        assert_close(r[2], 1734.528, 1e-9);
        t.back(&mut r);
        assert_close(r[0], 274.3457143, 1e-7);
        assert_close(r[1], -706.9628571, 1e-7);
        assert_close(r[2], 464.6057143, 1e-7);
    }

    #[test]
    fn reproduces_the_articles_elimination_for_y() {
        let t = Thomas::new(&[0.0, 1.0, 1.0], &[4.0, 4.0, 4.0], &[1.0, 1.0, 0.0]).unwrap();
        let mut r = [-6730.08, -892.56, 5052.66];
        t.forward(&mut r);
        assert_close(r[0], -6730.08, 1e-9);
        assert_close(r[1], 789.96, 1e-9);
        assert_close(r[2], 4842.004, 1e-9);
        t.back(&mut r);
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
    fn cyclic_solve_satisfies_the_system() {
        for n in 3..12 {
            let sub: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 0.1).collect();
            let sup: Vec<f64> = (0..n).map(|i| 0.5 + (i % 3) as f64).collect();
            let diag: Vec<f64> = (0..n).map(|i| 2.0 * (sub[i] + sup[i]) + 0.1).collect();
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 1.7).sin() * 10.0).collect();
            let r = dense_mul(&sub, &diag, &sup, &x, true);
            let c = Cyclic::new(&sub, &diag, &sup).unwrap();
            let mut sol = r.clone();
            c.solve(&mut sol);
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
        let t = Thomas::new(&sub, &diag, &sup).unwrap();
        let mut sol = r;
        t.solve(&mut sol);
        for (a, b) in sol.iter().zip(&x) {
            assert_close(*a, *b, 1e-10);
        }
    }

    #[test]
    fn singular_systems_are_refused() {
        assert!(Thomas::new(&[0.0, 1.0], &[0.0, 1.0], &[1.0, 0.0]).is_none());
        assert!(Cyclic::new(&[1.0, 1.0], &[4.0, 4.0], &[1.0, 1.0]).is_none());
    }
}
