//! Smoothing splines: the cubic spline with knots at every `t_i` that minimises
//!
//! ```text
//! sum_i w_i |P_i - f(t_i)|^2  +  lambda * integral |f''(t)|^2 dt
//! ```
//!
//! (the penalty and the unsquared weights of scipy's `make_smoothing_spline`; R's
//! `smooth.spline` and MATLAB's `csaps` scale lambda differently). For a curve every
//! coordinate shares one lambda, so the result turns with the points. The minimiser is a
//! natural cubic spline (Reinsch 1967): with `h_i = t_{i+1} - t_i`, the `n - 2` interior
//! second derivatives `gamma` solve the pentadiagonal system
//!
//! ```text
//! (R + lambda Q^T W^-1 Q) gamma = Q^T y,      g = y - lambda W^-1 Q gamma
//! ```
//!
//! where `Q` (n x (n-2)) takes second divided differences (`1/h_{j-1}`, `-1/h_{j-1} - 1/h_j`,
//! `1/h_j` down column j), `R` is tridiagonal (`(h_{j-1} + h_j)/3` on the diagonal, `h_j/6`
//! beside it) and `g` are the smoothed values at the knots. `lambda = 0` gives the
//! interpolating spline, `lambda -> infinity` the weighted least-squares line.
//!
//! The influence matrix `A(lambda)` (`g = A y`) has trace
//! `df = n - lambda tr(M^-1 Q^T W^-1 Q)`, `M = R + lambda Q^T W^-1 Q`; the band of `M^-1`
//! that trace needs comes from the `L D L^T` factors by the recurrence of Hutchinson and de
//! Hoog (1985). Generalised cross-validation is `GCV = (RSS / n) / (1 - df / n)^2` with
//! `RSS = sum_i w_i |P_i - g_i|^2` (scipy's with unit weights). Every evaluation is O(n) in
//! time and memory: one factorisation, one solve per coordinate, one pass for the trace. No
//! dense matrix is formed.

use crate::error::{Error, Result};

/// How a spline is smoothed (`--smooth`).
///
/// ```
/// use splinefig::Smoothing;
/// assert_eq!(Smoothing::default(), Smoothing::Interpolate);
/// assert_eq!("df=7.5".parse::<Smoothing>(), Ok(Smoothing::Df(7.5)));
/// assert_eq!("auto".parse::<Smoothing>(), Ok(Smoothing::Gcv));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Smoothing {
    /// No smoothing: the spline goes through every point.
    #[default]
    Interpolate,
    /// The given lambda (>= 0; 0 interpolates), in data units squared times t cubed.
    Lambda(f64),
    /// The lambda whose effective degrees of freedom (the trace of the influence matrix)
    /// are this (2 < df <= n), as R's `smooth.spline(df = )`.
    Df(f64),
    /// The lambda whose root-mean-square residual `sqrt(sum |P_i - f(t_i)|^2 / n)` is
    /// this (a known noise level, data units).
    Rms(f64),
    /// The lambda that minimises generalised cross-validation.
    Gcv,
}

impl Smoothing {
    /// The method's name in JSON and messages: `none`, `lambda`, `df`, `rms`, `gcv`.
    pub fn name(self) -> &'static str {
        match self {
            Smoothing::Interpolate => "none",
            Smoothing::Lambda(_) => "lambda",
            Smoothing::Df(_) => "df",
            Smoothing::Rms(_) => "rms",
            Smoothing::Gcv => "gcv",
        }
    }
}

impl std::str::FromStr for Smoothing {
    type Err = String;

    /// `auto` (or `gcv`), `none`, `lambda=V`, `df=V`, `rms=V`.
    fn from_str(s: &str) -> std::result::Result<Smoothing, String> {
        let s = s.trim();
        match s {
            "auto" | "gcv" => return Ok(Smoothing::Gcv),
            "none" | "off" => return Ok(Smoothing::Interpolate),
            _ => {}
        }
        let Some((key, value)) = s.split_once('=') else {
            return Err(format!(
                "--smooth takes auto, lambda=V, df=V or rms=V, not \"{s}\""
            ));
        };
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("--smooth {key}= needs a number, not \"{}\"", value.trim()))?;
        if !v.is_finite() {
            return Err(format!("--smooth {key}= needs a finite number"));
        }
        match key.trim() {
            "lambda" | "lam" if v >= 0.0 => Ok(Smoothing::Lambda(v)),
            "lambda" | "lam" => Err(format!(
                "--smooth lambda= must be 0 or more (0 interpolates), not {v}"
            )),
            "df" if v > 2.0 => Ok(Smoothing::Df(v)),
            "df" => Err(format!(
                "--smooth df= must be more than 2 (2 is the straight line) and at most the number of points, not {v}"
            )),
            "rms" if v > 0.0 => Ok(Smoothing::Rms(v)),
            "rms" => Err(format!("--smooth rms= must be more than 0, not {v}")),
            other => Err(format!(
                "--smooth takes auto, lambda=V, df=V or rms=V; \"{other}\" is none of them"
            )),
        }
    }
}

/// The fewest points a smoothing spline takes (as scipy's `make_smoothing_spline`).
pub const MIN_SMOOTHING_POINTS: usize = 5;

/// One smoothing spline evaluated at one lambda.
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothEval {
    /// lambda.
    pub lambda: f64,
    /// Effective degrees of freedom, `tr A(lambda)`, from 2 (a line) to n (interpolation).
    pub df: f64,
    /// Weighted residual sum of squares, `sum_i w_i |P_i - g_i|^2`, over all coordinates.
    pub rss: f64,
    /// Root-mean-square residual `sqrt(sum_i |P_i - g_i|^2 / n)` (unweighted).
    pub rms: f64,
    /// Generalised cross-validation, `(rss / n) / (1 - df / n)^2`.
    pub gcv: f64,
}

/// The penalised system of one curve, built once and solved for any lambda.
pub struct Penalised<'a> {
    /// Values at the knots, `dim` per knot, interleaved.
    values: &'a [f64],
    dim: usize,
    /// `h_i`.
    h: Vec<f64>,
    /// `1 / w_i`.
    inv_w: Vec<f64>,
    /// `R`: diagonal and first superdiagonal (interior index a = knot a + 1).
    r0: Vec<f64>,
    r1: Vec<f64>,
    /// `P = Q^T W^-1 Q`: diagonal and the two superdiagonals.
    p0: Vec<f64>,
    p1: Vec<f64>,
    p2: Vec<f64>,
    /// `Q^T y`, `dim` per interior knot.
    qty: Vec<f64>,
}

/// Scratch of one evaluation, reused between lambdas.
#[derive(Default)]
struct Work {
    d: Vec<f64>,
    l1: Vec<f64>,
    l2: Vec<f64>,
    /// Forward-substituted right sides, then gamma, `dim` per interior knot.
    z: Vec<f64>,
}

impl<'a> Penalised<'a> {
    /// The system of `values` (`dim` per knot, interleaved) at strictly increasing `knots`
    /// with `weights` (positive, finite; `None`: all 1). Needs at least
    /// [`MIN_SMOOTHING_POINTS`] knots (checked by the caller).
    pub fn new(
        knots: &[f64],
        values: &'a [f64],
        dim: usize,
        weights: Option<&[f64]>,
    ) -> Penalised<'a> {
        let n = knots.len();
        let m = n - 2;
        let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
        let inv_w: Vec<f64> = match weights {
            Some(w) => w.iter().map(|w| 1.0 / w).collect(),
            None => vec![1.0; n],
        };
        let mut s = Penalised {
            values,
            dim,
            r0: Vec::with_capacity(m),
            r1: Vec::with_capacity(m),
            p0: Vec::with_capacity(m),
            p1: Vec::with_capacity(m),
            p2: Vec::with_capacity(m),
            qty: Vec::with_capacity(m * dim),
            h,
            inv_w,
        };
        let q = |h: &[f64], a: usize| [1.0 / h[a], -1.0 / h[a] - 1.0 / h[a + 1], 1.0 / h[a + 1]];
        for a in 0..m {
            let qa = q(&s.h, a);
            let iw = &s.inv_w[a..a + 3];
            s.r0.push((s.h[a] + s.h[a + 1]) / 3.0);
            s.r1.push(if a + 1 < m { s.h[a + 1] / 6.0 } else { 0.0 });
            s.p0.push(qa[0] * qa[0] * iw[0] + qa[1] * qa[1] * iw[1] + qa[2] * qa[2] * iw[2]);
            s.p1.push(if a + 1 < m {
                let qb = q(&s.h, a + 1);
                qa[1] * qb[0] * iw[1] + qa[2] * qb[1] * iw[2]
            } else {
                0.0
            });
            s.p2.push(if a + 2 < m {
                qa[2] * q(&s.h, a + 2)[0] * iw[2]
            } else {
                0.0
            });
            for k in 0..dim {
                let y = |i: usize| values[i * dim + k];
                let slope = |i: usize| (y(i + 1) - y(i)) / s.h[i];
                s.qty.push(slope(a + 1) - slope(a));
            }
        }
        s
    }

    /// Number of knots.
    pub fn knot_count(&self) -> usize {
        self.h.len() + 1
    }

    /// The lambda where the roughness and the fit weigh alike (`tr R / tr P`): the scale
    /// that searches start from.
    pub fn scale(&self) -> f64 {
        let r: f64 = self.r0.iter().sum();
        let p: f64 = self.p0.iter().sum();
        if p > 0.0 { r / p } else { 1.0 }
    }

    /// Factorises `M = R + lambda P = L D L^T` and solves for gamma into `w`.
    fn solve(&self, lambda: f64, w: &mut Work) -> Result<()> {
        let m = self.r0.len();
        let dim = self.dim;
        w.d.clear();
        w.l1.clear();
        w.l2.clear();
        w.z.clear();
        w.z.extend_from_slice(&self.qty);
        for a in 0..m {
            let (d1p, l1p) = if a >= 1 {
                (w.d[a - 1], w.l1[a - 1])
            } else {
                (0.0, 0.0)
            };
            let (d2p, l2p) = if a >= 2 {
                (w.d[a - 2], w.l2[a - 2])
            } else {
                (0.0, 0.0)
            };
            let d = self.r0[a] + lambda * self.p0[a] - d1p * l1p * l1p - d2p * l2p * l2p;
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::Fit(crate::error::FitFailure::NonFinite));
            }
            // L[a+1][a] and L[a+2][a].
            let l2_prev = if a >= 1 { w.l2[a - 1] } else { 0.0 };
            let l1 = (self.r1[a] + lambda * self.p1[a] - l2_prev * d1p * l1p) / d;
            let l2 = lambda * self.p2[a] / d;
            w.d.push(d);
            w.l1.push(l1);
            w.l2.push(l2);
            for k in 0..dim {
                let mut z = w.z[a * dim + k];
                if a >= 1 {
                    z -= l1p * w.z[(a - 1) * dim + k];
                }
                if a >= 2 {
                    z -= w.l2[a - 2] * w.z[(a - 2) * dim + k];
                }
                w.z[a * dim + k] = z;
            }
        }
        for a in (0..m).rev() {
            for k in 0..dim {
                let mut g = w.z[a * dim + k] / w.d[a];
                if a + 1 < m {
                    g -= w.l1[a] * w.z[(a + 1) * dim + k];
                }
                if a + 2 < m {
                    g -= w.l2[a] * w.z[(a + 2) * dim + k];
                }
                w.z[a * dim + k] = g;
            }
        }
        Ok(())
    }

    /// `tr(M^-1 P)` from the factors in `w` (Hutchinson and de Hoog): the band of
    /// `S = M^-1` from the bottom up, `S[a][b] = delta_ab / D[a] - L1[a] S[a+1][b] -
    /// L2[a] S[a+2][b]` for `b = a+2, a+1, a`.
    fn trace(&self, w: &Work) -> f64 {
        let m = self.r0.len();
        // S[a+1][a+1], S[a+1][a+2] and S[a+2][a+2] of the rows below.
        let (mut s11, mut s12, mut s22) = (0.0, 0.0, 0.0);
        let mut tr = 0.0;
        for a in (0..m).rev() {
            let (l1, l2) = (w.l1[a], w.l2[a]);
            let s02 = -l1 * s12 - l2 * s22;
            let s01 = -l1 * s11 - l2 * s12;
            let s00 = 1.0 / w.d[a] - l1 * s01 - l2 * s02;
            tr += s00 * self.p0[a] + 2.0 * (s01 * self.p1[a] + s02 * self.p2[a]);
            (s22, s11, s12) = (s11, s00, s01);
        }
        tr
    }

    /// `(W^-1 Q gamma)_i` for gamma in `w` (zero at the ends), knot i, coordinate k.
    fn q_gamma(&self, w: &Work, i: usize, k: usize) -> f64 {
        let n = self.knot_count();
        let dim = self.dim;
        let g = |j: usize| {
            if j == 0 || j + 1 >= n {
                0.0
            } else {
                w.z[(j - 1) * dim + k]
            }
        };
        let mut v = -g(i)
            * (if i >= 1 { 1.0 / self.h[i - 1] } else { 0.0 }
                + if i + 1 < n { 1.0 / self.h[i] } else { 0.0 });
        if i >= 1 {
            v += g(i - 1) / self.h[i - 1];
        }
        if i + 1 < n {
            v += g(i + 1) / self.h[i];
        }
        v * self.inv_w[i]
    }

    /// The fit at `lambda`: df, RSS, rms and GCV; the smoothed values into `out` when
    /// given (`dim` per knot).
    fn eval_into(
        &self,
        lambda: f64,
        w: &mut Work,
        out: Option<&mut Vec<f64>>,
    ) -> Result<SmoothEval> {
        let n = self.knot_count();
        let dim = self.dim;
        self.solve(lambda, w)?;
        let df = n as f64 - lambda * self.trace(w);
        let (mut rss, mut sq) = (0.0, 0.0);
        let mut out = out;
        if let Some(o) = out.as_deref_mut() {
            o.clear();
        }
        for i in 0..n {
            for k in 0..dim {
                let r = lambda * self.q_gamma(w, i, k);
                rss += r * r / self.inv_w[i];
                sq += r * r;
                if let Some(o) = out.as_deref_mut() {
                    o.push(self.values[i * dim + k] - r);
                }
            }
        }
        let n_f = n as f64;
        let gcv = (rss / n_f) / (1.0 - df / n_f).powi(2);
        Ok(SmoothEval {
            lambda,
            df,
            rss,
            rms: (sq / n_f).sqrt(),
            gcv,
        })
    }

    /// The fit at `lambda` (df, RSS, rms, GCV).
    pub fn eval(&self, lambda: f64) -> Result<SmoothEval> {
        self.eval_into(lambda, &mut Work::default(), None)
    }

    /// The smoothed values at the knots for `lambda` (`dim` per knot), with the fit's
    /// figures.
    pub fn smoothed(&self, lambda: f64) -> Result<(Vec<f64>, SmoothEval)> {
        let mut out = Vec::with_capacity(self.values.len());
        let e = self.eval_into(lambda, &mut Work::default(), Some(&mut out))?;
        Ok((out, e))
    }

    /// The lambda that `target` asks for, with its figures, and the GCV table of the
    /// search (lambda, GCV) for `--smooth auto` (empty otherwise).
    pub fn choose(&self, target: Smoothing) -> Result<(SmoothEval, Vec<SmoothEval>)> {
        let n = self.knot_count();
        let mut w = Work::default();
        let scale = self.scale();
        // log10 lambda from scale 1e-6 (df near n) to where df is within 1e-3 of the line
        // (the band of interest grows as n^4: a long series needs a large lambda to bend).
        let lo = scale.log10() - 6.0;
        let hi = scale.log10() + 4.0 * (n as f64).log10() + 6.0;
        let mut at = |x: f64| self.eval_into(10f64.powf(x), &mut w, None);
        match target {
            Smoothing::Interpolate => Ok((self.eval(0.0)?, Vec::new())),
            Smoothing::Lambda(l) => Ok((self.eval(l)?, Vec::new())),
            Smoothing::Df(v) => {
                if v > n as f64 {
                    return Err(Error::InvalidOption(format!(
                        "--smooth df={v} is more than the {n} points (df = n interpolates)"
                    )));
                }
                if v >= n as f64 - 1e-12 {
                    return Ok((self.eval(0.0)?, Vec::new()));
                }
                // df falls from n to 2 as lambda grows.
                let e = root(&mut at, lo, hi, |e| e.df - v, -1.0)?;
                Ok((e, Vec::new()))
            }
            Smoothing::Rms(v) => {
                let line = at(hi + 6.0)?;
                if v >= line.rms {
                    return Err(Error::InvalidOption(format!(
                        "--smooth rms={v} is at least the straight line's rms residual ({}): no curve is that rough",
                        crate::util::numfmt::fmt_sig6(line.rms)
                    )));
                }
                let e = root(&mut at, lo, hi + 6.0, |e| (e.rms / v).ln(), 1.0)?;
                Ok((e, Vec::new()))
            }
            Smoothing::Gcv => gcv_search(&mut at, lo, hi),
        }
    }
}

/// The root in log10 lambda of `f(eval)`, increasing (`sign` 1) or decreasing (-1) in
/// lambda, between `lo` and `hi`: bisection with regula falsi steps (Illinois), to 1e-12
/// in log10 lambda or |f| < 1e-10.
fn root(
    at: &mut dyn FnMut(f64) -> Result<SmoothEval>,
    lo: f64,
    hi: f64,
    f: impl Fn(&SmoothEval) -> f64,
    sign: f64,
) -> Result<SmoothEval> {
    let (mut a, mut b) = (lo, hi);
    let (ea, eb) = (at(a)?, at(b)?);
    let (mut fa, mut fb) = (sign * f(&ea), sign * f(&eb));
    if fa >= 0.0 {
        return Ok(ea);
    }
    if fb <= 0.0 {
        return Ok(eb);
    }
    let mut best = if fa.abs() < fb.abs() { ea } else { eb };
    let mut side = 0;
    for _ in 0..200 {
        let mut x = (a * fb - b * fa) / (fb - fa);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        let e = at(x)?;
        let fx = sign * f(&e);
        if fx.abs() < (sign * f(&best)).abs() {
            best = e.clone();
        }
        if fx.abs() < 1e-10 || b - a < 1e-12 {
            return Ok(e);
        }
        if fx < 0.0 {
            a = x;
            fa = fx;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = x;
            fb = fx;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Ok(best)
}

/// The GCV minimum: GCV on a grid of half decades of lambda, then golden-section search
/// between the neighbours of the grid's least, to 1e-6 in log10 lambda. The table is the
/// grid and the search points, by lambda.
fn gcv_search(
    at: &mut dyn FnMut(f64) -> Result<SmoothEval>,
    lo: f64,
    hi: f64,
) -> Result<(SmoothEval, Vec<SmoothEval>)> {
    let steps = ((hi - lo) / 0.5).ceil() as usize;
    let mut table = Vec::with_capacity(steps + 40);
    for s in 0..=steps {
        table.push(at(lo + (hi - lo) * s as f64 / steps as f64)?);
    }
    let least = (0..table.len())
        .min_by(|&i, &j| table[i].gcv.total_cmp(&table[j].gcv))
        .unwrap_or(0);
    let x = |i: usize| lo + (hi - lo) * i as f64 / steps as f64;
    let (mut a, mut b) = (x(least.saturating_sub(1)), x((least + 1).min(steps)));
    const PHI: f64 = 0.618_033_988_749_894_8;
    let mut c = b - PHI * (b - a);
    let mut d = a + PHI * (b - a);
    let (mut ec, mut ed) = (at(c)?, at(d)?);
    while b - a > 1e-6 {
        if ec.gcv <= ed.gcv {
            b = d;
            d = c;
            ed = ec;
            c = b - PHI * (b - a);
            ec = at(c)?;
            table.push(ec.clone());
        } else {
            a = c;
            c = d;
            ec = ed;
            d = a + PHI * (b - a);
            ed = at(d)?;
            table.push(ed.clone());
        }
    }
    let mut best = if ec.gcv <= ed.gcv { ec } else { ed };
    if table[least].gcv < best.gcv {
        best = table[least].clone();
    }
    table.sort_by(|p, q| p.lambda.total_cmp(&q.lambda));
    Ok((best, table))
}

#[cfg(test)]
mod tests;
