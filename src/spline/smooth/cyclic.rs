//! Closed smoothing splines: the penalised system of a periodic curve.
//!
//! Around a closed curve every knot is interior: with `n` distinct points and the closing
//! step `h_{n-1} = t_n - t_{n-1}`, indices run mod n, `Q` (n x n) and `R` are cyclic and
//! `M = R + lambda Q^T W^-1 Q` is cyclic pentadiagonal. Its `L D L^T` factors keep the
//! band in the first n - 2 columns plus two border rows (n - 2 and n - 1, filled in by the
//! corners); the band of `M^-1` that the trace needs, and its border, come from the same
//! pattern by Takahashi's recurrence (Hutchinson and de Hoog's, with the border). O(n) per
//! lambda, as for an open curve. `lambda -> infinity` gives the weighted mean point (the
//! constants are all that a cyclic second difference leaves unpenalised).

use super::{Penalised, SmoothEval};
use crate::error::{Error, Result};

impl<'a> Penalised<'a> {
    /// The system of a closed curve: `knots` the `n + 1` parameter values with the closing
    /// one last, `values` the `n` distinct points (`dim` per knot), `weights` one per
    /// point. Needs at least [`super::MIN_SMOOTHING_POINTS`] distinct points.
    ///
    /// # Errors
    /// As [`Penalised::new`].
    pub fn new_closed(
        knots: &'a [f64],
        values: &'a [f64],
        dim: usize,
        weights: Option<&[f64]>,
    ) -> Result<Penalised<'a>> {
        let n = knots.len().saturating_sub(1);
        super::check_shape(n, values, dim, weights)?;
        let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
        let inv_h: Vec<f64> = h.iter().map(|h| 1.0 / h).collect();
        let inv_w: Vec<f64> =
            weights.map_or_else(|| vec![1.0; n], |w| w.iter().map(|w| 1.0 / w).collect());
        let at = |j: usize| j % n;
        let prev = |j: usize| (j + n - 1) % n;
        // Column j of Q: rows j-1, j, j+1 (mod n).
        let q = |j: usize| {
            let (a, b) = (inv_h[prev(j)], inv_h[j]);
            [a, -a - b, b]
        };
        let mut s = Penalised {
            knots,
            values,
            dim,
            inv_h: Vec::new(),
            inv_w: Vec::new(),
            r0: Vec::with_capacity(n),
            r1: Vec::with_capacity(n),
            p0: Vec::with_capacity(n),
            p1: Vec::with_capacity(n),
            p2: Vec::with_capacity(n),
            qty: Vec::with_capacity(n * dim),
            closed: true,
        };
        for j in 0..n {
            let (qa, qb, qc) = (q(j), q(at(j + 1)), q(at(j + 2)));
            let iw = [inv_w[prev(j)], inv_w[j], inv_w[at(j + 1)], inv_w[at(j + 2)]];
            s.r0.push((h[prev(j)] + h[j]) / 3.0);
            s.r1.push(h[j] / 6.0);
            s.p0.push(qa[0] * qa[0] * iw[0] + qa[1] * qa[1] * iw[1] + qa[2] * qa[2] * iw[2]);
            s.p1.push(qa[1] * qb[0] * iw[1] + qa[2] * qb[1] * iw[2]);
            s.p2.push(qa[2] * qc[0] * iw[2]);
            for k in 0..dim {
                let y = |i: usize| values[at(i) * dim + k];
                s.qty
                    .push((y(j + 1) - y(j)) * inv_h[j] - (y(j) - y(j + n - 1)) * inv_h[prev(j)]);
            }
        }
        s.inv_h = inv_h;
        s.inv_w = inv_w;
        Ok(s)
    }

    /// The closed curve's fit at `lambda`: df, RSS, rms and GCV; the smoothed values into
    /// `out` when given.
    pub(super) fn eval_cyclic(
        &self,
        lambda: f64,
        out: Option<&mut Vec<f64>>,
    ) -> Result<SmoothEval> {
        let n = self.inv_w.len();
        let dim = self.dim;
        let f = Factors::new(self, lambda)?;
        // Solve M gamma = Q^T y, every coordinate.
        let mut gamma = vec![0.0; n * dim];
        let mut z = vec![0.0; n];
        for k in 0..dim {
            for i in 0..n {
                let mut v = self.qty[i * dim + k];
                for kk in f.left(i) {
                    v -= f.l(i, kk) * z[kk];
                }
                z[i] = v;
            }
            for i in (0..n).rev() {
                let mut g = z[i] / f.d[i];
                let (rows, count) = f.below(i);
                for &r in &rows[..count] {
                    g -= f.l(r, i) * gamma[r * dim + k];
                }
                gamma[i * dim + k] = g;
            }
        }
        let tr = f.trace_with(self);
        let (mut rss, mut sq) = (0.0f64, 0.0f64);
        let mut out = out;
        if let Some(o) = out.as_deref_mut() {
            o.clear();
        }
        for i in 0..n {
            let (p, q) = ((i + n - 1) % n, (i + 1) % n);
            let (a, b) = (self.inv_h[p], self.inv_h[i]);
            let mut r2 = 0.0;
            for k in 0..dim {
                let g = |j: usize| gamma[j * dim + k];
                let r = lambda * self.inv_w[i] * (g(p) * a - g(i) * (a + b) + g(q) * b);
                r2 += r * r;
                if let Some(o) = out.as_deref_mut() {
                    o.push(self.values[i * dim + k] - r);
                }
            }
            rss += r2 / self.inv_w[i];
            sq += r2;
        }
        let n_f = n as f64;
        let df = n_f - lambda * tr;
        Ok(SmoothEval {
            lambda,
            df,
            rss,
            rms: (sq / n_f).sqrt(),
            gcv: (rss / n_f) / (1.0 - df / n_f).powi(2),
        })
    }

    /// The rms residual of the weighted mean point, the closed curve's `lambda -> infinity`.
    pub(super) fn mean_rms(&self) -> f64 {
        let n = self.inv_w.len();
        let sw: f64 = self.inv_w.iter().map(|iw| 1.0 / iw).sum();
        let mut sq = 0.0;
        for k in 0..self.dim {
            let y = |i: usize| self.values[i * self.dim + k];
            let mean = (0..n).map(|i| y(i) / self.inv_w[i]).sum::<f64>() / sw;
            sq += (0..n).map(|i| (y(i) - mean).powi(2)).sum::<f64>();
        }
        (sq / n as f64).sqrt()
    }
}

/// `L D L^T` of a cyclic pentadiagonal matrix: the band of the first n - 2 columns
/// (`l1[j] = L[j+1][j]`, `l2[j] = L[j+2][j]`), the two border rows (`b2[j] = L[n-2][j]`,
/// `b1[j] = L[n-1][j]`, where those rows are not already j + 1 or j + 2), and the pivots.
struct Factors {
    n: usize,
    d: Vec<f64>,
    l1: Vec<f64>,
    l2: Vec<f64>,
    b2: Vec<f64>,
    b1: Vec<f64>,
}

impl Factors {
    fn new(s: &Penalised<'_>, lambda: f64) -> Result<Factors> {
        let n = s.inv_w.len();
        let m0 = |j: usize| s.r0[j] + lambda * s.p0[j];
        let m1 = |j: usize| s.r1[j] + lambda * s.p1[j];
        let m2 = |j: usize| lambda * s.p2[j];
        // M[i][j], i > j.
        let m = |i: usize, j: usize| match i - j {
            0 => m0(j),
            1 => m1(j),
            2 => m2(j),
            d if d == n - 1 => m1(i),
            d if d == n - 2 => m2(i),
            _ => 0.0,
        };
        let mut f = Factors {
            n,
            d: vec![0.0; n],
            l1: vec![0.0; n],
            l2: vec![0.0; n],
            b2: vec![0.0; n],
            b1: vec![0.0; n],
        };
        let lost = || Error::Fit(crate::error::FitFailure::NonFinite);
        for j in 0..n - 2 {
            let left = f.left(j);
            let mut d = m0(j);
            for k in left.clone() {
                d -= f.l(j, k).powi(2) * f.d[k];
            }
            if !(d > 0.0 && d.is_finite()) {
                return Err(lost());
            }
            f.d[j] = d;
            let (rows, count) = f.below(j);
            for &r in &rows[..count] {
                let mut v = m(r, j);
                for k in left.clone() {
                    v -= f.l(r, k) * f.l(j, k) * f.d[k];
                }
                f.set(r, j, v / d);
            }
        }
        // The last two rows: their pivots, and L[n-1][n-2], over every column before.
        for j in [n - 2, n - 1] {
            let mut d = m0(j);
            for k in 0..j {
                d -= f.l(j, k).powi(2) * f.d[k];
            }
            if !(d > 0.0 && d.is_finite()) {
                return Err(lost());
            }
            f.d[j] = d;
            if j == n - 2 {
                let mut v = m(n - 1, n - 2);
                for k in 0..n - 2 {
                    v -= f.l(n - 1, k) * f.l(n - 2, k) * f.d[k];
                }
                f.l1[n - 2] = v / d;
            }
        }
        Ok(f)
    }

    /// The rows below `j` where column j of L may be non-zero (j + 1, j + 2, n - 2, n - 1,
    /// each once, in order), and how many there are.
    fn below(&self, j: usize) -> ([usize; 4], usize) {
        let n = self.n;
        let mut rows = [0usize; 4];
        let mut count = 0;
        for r in [j + 1, j + 2, n - 2, n - 1] {
            if r > j && r < n && (count == 0 || rows[count - 1] < r) {
                rows[count] = r;
                count += 1;
            }
        }
        (rows, count)
    }

    /// The columns left of row `i` where it may be non-zero: i - 2 and i - 1 for a band
    /// row, every column for the two border rows.
    fn left(&self, i: usize) -> std::ops::Range<usize> {
        if i + 2 >= self.n {
            0..i
        } else {
            i.saturating_sub(2)..i
        }
    }

    /// `L[r][k]`, r > k.
    fn l(&self, r: usize, k: usize) -> f64 {
        if r == k + 1 {
            self.l1[k]
        } else if r == k + 2 {
            self.l2[k]
        } else if r == self.n - 2 {
            self.b2[k]
        } else if r == self.n - 1 {
            self.b1[k]
        } else {
            0.0
        }
    }

    fn set(&mut self, r: usize, k: usize, v: f64) {
        if r == k + 1 {
            self.l1[k] = v;
        } else if r == k + 2 {
            self.l2[k] = v;
        } else if r == self.n - 2 {
            self.b2[k] = v;
        } else if r == self.n - 1 {
            self.b1[k] = v;
        }
    }

    /// `tr(M^-1 P)`: the entries of `S = M^-1` on L's pattern, from the bottom row up
    /// (`S[i][c] = delta_ic / D[i] - sum_r L[r][i] S[r][c]` over the rows r below i in
    /// column i), then `sum S[i][j] P[i][j]` over P's cyclic band.
    fn trace_with(&self, s: &Penalised<'_>) -> f64 {
        let n = self.n;
        // S[i][c], c >= i: diagonal, +1, +2, and the border columns n-2 and n-1.
        let (mut s0, mut s1, mut s2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut sb2, mut sb1) = (vec![0.0; n], vec![0.0; n]);
        let get =
            |s0: &[f64], s1: &[f64], s2: &[f64], sb2: &[f64], sb1: &[f64], a: usize, b: usize| {
                let (r, c) = if a <= b { (a, b) } else { (b, a) };
                if r == c {
                    s0[r]
                } else if c == r + 1 {
                    s1[r]
                } else if c == r + 2 {
                    s2[r]
                } else if c == n - 2 {
                    sb2[r]
                } else if c == n - 1 {
                    sb1[r]
                } else {
                    0.0
                }
            };
        for i in (0..n).rev() {
            let (all, count) = self.below(i);
            let rows = &all[..count];
            let mut off = [0.0f64; 4];
            for (slot, &c) in rows.iter().enumerate() {
                let mut v = 0.0;
                for &r in rows {
                    v -= self.l(r, i) * get(&s0, &s1, &s2, &sb2, &sb1, r, c);
                }
                off[slot] = v;
            }
            let mut diag = 1.0 / self.d[i];
            for (slot, &r) in rows.iter().enumerate() {
                diag -= self.l(r, i) * off[slot];
            }
            s0[i] = diag;
            for (slot, &c) in rows.iter().enumerate() {
                if c == i + 1 {
                    s1[i] = off[slot];
                } else if c == i + 2 {
                    s2[i] = off[slot];
                } else if c == n - 2 {
                    sb2[i] = off[slot];
                } else if c == n - 1 {
                    sb1[i] = off[slot];
                }
            }
        }
        let mut tr = 0.0;
        for j in 0..n {
            let sj = |c: usize| get(&s0, &s1, &s2, &sb2, &sb1, j, c % n);
            tr += sj(j) * s.p0[j] + 2.0 * (sj(j + 1) * s.p1[j] + sj(j + 2) * s.p2[j]);
        }
        tr
    }
}
