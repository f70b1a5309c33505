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
    knots: &'a [f64],
    /// Values at the knots, `dim` per knot, interleaved.
    values: &'a [f64],
    dim: usize,
    /// `1 / h_i`.
    inv_h: Vec<f64>,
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
    /// A closed curve: the arrays are cyclic, n long ([`Penalised::new_closed`]).
    closed: bool,
}

/// Scratch of one evaluation, reused between lambdas.
#[derive(Default)]
struct Work {
    /// `1 / D[a]`.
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
    ///
    /// # Errors
    /// [`Error::InvalidOption`] for fewer knots than that, values or weights that are not
    /// one per knot, or a `dim` other than 1 to 3.
    pub fn new(
        knots: &'a [f64],
        values: &'a [f64],
        dim: usize,
        weights: Option<&[f64]>,
    ) -> Result<Penalised<'a>> {
        let n = knots.len();
        check_shape(n, values, dim, weights)?;
        let m = n - 2;
        let h: Vec<f64> = knots.windows(2).map(|w| w[1] - w[0]).collect();
        let inv_h: Vec<f64> = h.iter().map(|h| 1.0 / h).collect();
        let inv_w: Vec<f64> = match weights {
            Some(w) => w.iter().map(|w| 1.0 / w).collect(),
            None => vec![1.0; n],
        };
        // Column a of Q: 1/h_a, -(1/h_a + 1/h_{a+1}), 1/h_{a+1} at rows a, a+1, a+2.
        let q = |a: usize| [inv_h[a], -inv_h[a] - inv_h[a + 1], inv_h[a + 1]];
        let band = |a: usize| -> [f64; 5] {
            let qa = q(a);
            let iw = [inv_w[a], inv_w[a + 1], inv_w[a + 2]];
            let p0 = qa[0] * qa[0] * iw[0] + qa[1] * qa[1] * iw[1] + qa[2] * qa[2] * iw[2];
            let (r1, p1) = if a + 1 < m {
                let qb = q(a + 1);
                (
                    h[a + 1] / 6.0,
                    qa[1] * qb[0] * iw[1] + qa[2] * qb[1] * iw[2],
                )
            } else {
                (0.0, 0.0)
            };
            let p2 = if a + 2 < m {
                qa[2] * inv_h[a + 2] * iw[2]
            } else {
                0.0
            };
            [(h[a] + h[a + 1]) / 3.0, r1, p0, p1, p2]
        };
        let mut s = Penalised {
            knots,
            values,
            dim,
            r0: vec![0.0; m],
            r1: vec![0.0; m],
            p0: vec![0.0; m],
            p1: vec![0.0; m],
            p2: vec![0.0; m],
            qty: Vec::with_capacity(m * dim),
            inv_h: Vec::new(),
            inv_w: Vec::new(),
            closed: false,
        };
        for a in 0..m {
            [s.r0[a], s.r1[a], s.p0[a], s.p1[a], s.p2[a]] = band(a);
        }
        for a in 0..m {
            for k in 0..dim {
                let (y0, y1, y2) = (
                    values[a * dim + k],
                    values[(a + 1) * dim + k],
                    values[(a + 2) * dim + k],
                );
                s.qty.push((y2 - y1) * inv_h[a + 1] - (y1 - y0) * inv_h[a]);
            }
        }
        s.inv_h = inv_h;
        s.inv_w = inv_w;
        Ok(s)
    }

    /// Number of knots.
    pub fn knot_count(&self) -> usize {
        self.inv_w.len()
    }

    /// The lambda where the roughness and the fit weigh alike (`tr R / tr P`): the scale
    /// that searches start from.
    pub fn scale(&self) -> f64 {
        let r: f64 = self.r0.iter().sum();
        let p: f64 = self.p0.iter().sum();
        if p > 0.0 { r / p } else { 1.0 }
    }

    /// The fit at `lambda`: df, RSS, rms and GCV; the smoothed values into `out` when
    /// given (`dim` per knot).
    fn eval_into(
        &self,
        lambda: f64,
        w: &mut Work,
        out: Option<&mut Vec<f64>>,
    ) -> Result<SmoothEval> {
        if self.closed {
            return self.eval_cyclic(lambda, out);
        }
        match self.dim {
            1 => self.eval_dim::<1>(lambda, w, out),
            2 => self.eval_dim::<2>(lambda, w, out),
            _ => self.eval_dim::<3>(lambda, w, out),
        }
    }

    /// [`Penalised::eval_into`] for `D` coordinates, in three passes over the knots:
    ///
    /// 1. factorise `M = R + lambda P = L D L^T` (`L` unit lower triangular with two
    ///    subdiagonals `l1`, `l2`) and forward-substitute every coordinate's `Q^T y`;
    /// 2. back-substitute for gamma and, in the same pass, run the Hutchinson-de Hoog
    ///    recurrence for the band of `S = M^-1` from the bottom up
    ///    (`S[a][b] = delta_ab / D[a] - L1[a] S[a+1][b] - L2[a] S[a+2][b]`), summing
    ///    `tr(S P)`;
    /// 3. the residuals `lambda W^-1 Q gamma`, their sums, and the smoothed values.
    fn eval_dim<const D: usize>(
        &self,
        lambda: f64,
        w: &mut Work,
        out: Option<&mut Vec<f64>>,
    ) -> Result<SmoothEval> {
        let m = self.r0.len();
        let n = m + 2;
        w.d.resize(m, 0.0);
        w.l1.resize(m, 0.0);
        w.l2.resize(m, 0.0);
        w.z.resize(m * D, 0.0);
        let (d, l1, l2) = (&mut w.d[..], &mut w.l1[..], &mut w.l2[..]);
        let z = &mut w.z[..];
        // Pass 1, carrying the two rows above: D[a-1], D[a-2], L[a][a-1], L[a][a-2] and
        // L[a+1][a-1] (the row above's second subdiagonal, needed by this row's L1).
        let (mut d1, mut d2) = (0.0f64, 0.0f64);
        let (mut l1p, mut l2p, mut l2_above) = (0.0f64, 0.0f64, 0.0f64);
        let (mut z1, mut z2) = ([0.0f64; D], [0.0f64; D]);
        for a in 0..m {
            let da = self.r0[a] + lambda * self.p0[a] - d1 * l1p * l1p - d2 * l2p * l2p;
            if !(da > 0.0 && da.is_finite()) {
                return Err(Error::Fit(crate::error::FitFailure::NonFinite));
            }
            let inv = 1.0 / da;
            let la1 = (self.r1[a] + lambda * self.p1[a] - l2_above * d1 * l1p) * inv;
            let la2 = lambda * self.p2[a] * inv;
            let mut za = [0.0f64; D];
            for k in 0..D {
                za[k] = self.qty[a * D + k] - l1p * z1[k] - l2p * z2[k];
            }
            z[a * D..(a + 1) * D].copy_from_slice(&za);
            (d[a], l1[a], l2[a]) = (inv, la1, la2);
            // Row a + 1: L[a+1][a] = la1, L[a+1][a-1] = the row above's l2 (l2_above);
            // and row a + 2's L[a+2][a] = la2.
            l2p = l2_above;
            l2_above = la2;
            l1p = la1;
            (d2, d1) = (d1, da);
            (z2, z1) = (z1, za);
        }
        // Pass 2.
        let (mut g1, mut g2) = ([0.0f64; D], [0.0f64; D]);
        let (mut s11, mut s12, mut s22) = (0.0f64, 0.0f64, 0.0f64);
        let mut tr = 0.0;
        for a in (0..m).rev() {
            let (la1, la2, inv_d) = (l1[a], l2[a], d[a]);
            let mut ga = [0.0f64; D];
            for k in 0..D {
                ga[k] = z[a * D + k] * inv_d - la1 * g1[k] - la2 * g2[k];
            }
            z[a * D..(a + 1) * D].copy_from_slice(&ga);
            (g2, g1) = (g1, ga);
            let s02 = -la1 * s12 - la2 * s22;
            let s01 = -la1 * s11 - la2 * s12;
            let s00 = inv_d - la1 * s01 - la2 * s02;
            tr += s00 * self.p0[a] + 2.0 * (s01 * self.p1[a] + s02 * self.p2[a]);
            (s22, s11, s12) = (s11, s00, s01);
        }
        // Pass 3: r_i = lambda / w_i (g_{i-1} / h_{i-1} - g_i (1/h_{i-1} + 1/h_i) +
        // g_{i+1} / h_i), gamma zero at both ends.
        let gamma = |i: usize| -> [f64; D] {
            let mut g = [0.0; D];
            if i >= 1 && i + 1 < n {
                g.copy_from_slice(&z[(i - 1) * D..i * D]);
            }
            g
        };
        let (mut rss, mut sq) = (0.0f64, 0.0f64);
        let mut out = out;
        if let Some(o) = out.as_deref_mut() {
            o.clear();
        }
        let (mut before, mut here) = ([0.0f64; D], [0.0f64; D]);
        let mut inv_h_before = 0.0;
        for i in 0..n {
            let after = gamma(i + 1);
            let inv_h = if i + 1 < n { self.inv_h[i] } else { 0.0 };
            let scale = lambda * self.inv_w[i];
            let mut r2 = 0.0;
            for k in 0..D {
                let r = scale
                    * (before[k] * inv_h_before - here[k] * (inv_h_before + inv_h)
                        + after[k] * inv_h);
                r2 += r * r;
                if let Some(o) = out.as_deref_mut() {
                    o.push(self.values[i * D + k] - r);
                }
            }
            rss += r2 / self.inv_w[i];
            sq += r2;
            (before, here, inv_h_before) = (here, after, inv_h);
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
        self.choose_with(target, &mut Work::default())
    }

    /// The smoothed values (`dim` per knot) of the lambda `target` asks for, its figures,
    /// and the GCV table of `--smooth auto`: [`Penalised::choose`] and
    /// [`Penalised::smoothed`] in one, sharing their scratch memory.
    pub fn fit(&self, target: Smoothing) -> Result<(Vec<f64>, SmoothEval, Vec<SmoothEval>)> {
        let mut w = Work::default();
        let (lambda, table) = match target {
            Smoothing::Interpolate => (0.0, Vec::new()),
            Smoothing::Lambda(l) => (l, Vec::new()),
            _ => {
                let (e, table) = self.choose_with(target, &mut w)?;
                (e.lambda, table)
            }
        };
        let mut out = Vec::with_capacity(self.values.len());
        let e = self.eval_into(lambda, &mut w, Some(&mut out))?;
        Ok((out, e, table))
    }

    fn choose_with(
        &self,
        target: Smoothing,
        w: &mut Work,
    ) -> Result<(SmoothEval, Vec<SmoothEval>)> {
        let n = self.knot_count();
        let scale = self.scale();
        // log10 lambda from scale 1e-6 (df near n) to where df is near the line's 2 (the
        // band of interest grows as n^4: a long series needs a large lambda to bend).
        let lo = scale.log10() - 6.0;
        let hi = scale.log10() + 4.0 * (n as f64).log10() + 6.0;
        let mut at = |x: f64| self.eval_into(10f64.powf(x), w, None);
        let beyond = |what: String, e: &SmoothEval| {
            Error::InvalidOption(format!(
                "--smooth {what} asks for a smoother curve than double precision can solve for these {n} points: the smoothest it reaches has df = {}, rms residual {} (lambda = {}); give a larger df or smaller rms, or fewer points",
                crate::util::numfmt::fmt_sig6(e.df),
                crate::util::numfmt::fmt_sig6(e.rms),
                crate::util::numfmt::fmt_sig6(e.lambda)
            ))
        };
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
                // df falls from n to 2 as lambda grows; a df near n needs a smaller lambda
                // than the usual lower end.
                let (top, smoothest) = reachable(&mut at, lo, hi)?;
                if v < smoothest.df {
                    return Err(beyond(format!("df={v}"), &smoothest));
                }
                let mut low = lo;
                while at(low)?.df < v && low > lo - 60.0 {
                    low -= 6.0;
                }
                Ok((root(&mut at, low, top, |e| e.df - v, -1.0)?, Vec::new()))
            }
            Smoothing::Rms(v) => {
                let line = if self.closed {
                    self.mean_rms()
                } else {
                    self.line_rms()
                };
                if v >= line {
                    return Err(Error::InvalidOption(format!(
                        "--smooth rms={v} is at least the straight line's rms residual ({}): no curve is that rough",
                        crate::util::numfmt::fmt_sig6(line)
                    )));
                }
                let (top, smoothest) = reachable(&mut at, lo, hi + 6.0)?;
                if v > smoothest.rms {
                    return Err(beyond(format!("rms={v}"), &smoothest));
                }
                let e = root(&mut at, lo, top, |e| (e.rms / v).ln(), 1.0)?;
                Ok((e, Vec::new()))
            }
            // Below scale 1e-3 df is within a few per cent of n: no minimum lies there
            // that the grid's first point does not stand for.
            Smoothing::Gcv => {
                gcv_search(&mut at, lo + 3.0, hi, if self.closed { 1.0 } else { 2.0 })
            }
        }
    }

    /// The rms residual of the weighted least-squares line of every coordinate, the limit
    /// of `lambda -> infinity`.
    fn line_rms(&self) -> f64 {
        let n = self.knot_count();
        let t = self.knots;
        let sw: f64 = self.inv_w.iter().map(|iw| 1.0 / iw).sum();
        let mean = |f: &dyn Fn(usize) -> f64| -> f64 {
            (0..n).map(|i| f(i) / self.inv_w[i]).sum::<f64>() / sw
        };
        let mt = mean(&|i| t[i]);
        let stt: f64 = (0..n).map(|i| (t[i] - mt).powi(2) / self.inv_w[i]).sum();
        let mut sq = 0.0;
        for k in 0..self.dim {
            let y = |i: usize| self.values[i * self.dim + k];
            let my = mean(&|i| y(i));
            let sty: f64 = (0..n)
                .map(|i| (t[i] - mt) * (y(i) - my) / self.inv_w[i])
                .sum();
            let slope = sty / stt;
            sq += (0..n)
                .map(|i| (y(i) - my - slope * (t[i] - mt)).powi(2))
                .sum::<f64>();
        }
        (sq / n as f64).sqrt()
    }
}

/// Refuses a system of fewer than [`MIN_SMOOTHING_POINTS`] points, values or weights that
/// are not one per point, or a `dim` outside 1..=3.
fn check_shape(n: usize, values: &[f64], dim: usize, weights: Option<&[f64]>) -> Result<()> {
    if n < MIN_SMOOTHING_POINTS
        || !(1..=3).contains(&dim)
        || values.len() != n * dim
        || weights.is_some_and(|w| w.len() != n)
    {
        return Err(Error::InvalidOption(format!(
            "a smoothing spline needs at least {MIN_SMOOTHING_POINTS} points, 1 to 3 values and one weight per point ({n} points, {} values, dim {dim})",
            values.len()
        )));
    }
    Ok(())
}

/// The largest log10 lambda up to `hi` whose system double precision still solves, and
/// its fit: `hi` itself, or the boundary found by bisection from `lo` (to 0.01 decade).
/// Past it the penalty's rows swamp the fit's in the factorisation (the system's condition
/// grows as lambda n^4), and a pivot is lost.
fn reachable(
    at: &mut dyn FnMut(f64) -> Result<SmoothEval>,
    lo: f64,
    hi: f64,
) -> Result<(f64, SmoothEval)> {
    let lost = |e: &Error| matches!(e, Error::Fit(crate::error::FitFailure::NonFinite));
    match at(hi) {
        Ok(e) => return Ok((hi, e)),
        Err(e) if !lost(&e) => return Err(e),
        Err(_) => {}
    }
    let (mut good, mut bad) = (lo, hi);
    let mut best = at(lo)?;
    while bad - good > 0.01 {
        let mid = 0.5 * (good + bad);
        match at(mid) {
            Ok(e) => (good, best) = (mid, e),
            Err(e) if lost(&e) => bad = mid,
            Err(e) => return Err(e),
        }
    }
    Ok((good, best))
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

/// The GCV minimum: GCV at every decade of lambda from `lo` up, until df is within 0.01
/// of `floor` (the straight line's 2, a closed curve's mean point's 1; or `hi`, or the last lambda double precision solves), then golden-section search between the neighbours
/// of the least, to 1e-4 in log10 lambda (GCV is flat there: its value is then within
/// about 1e-8 of the minimum's). The table is every lambda tried, by lambda.
fn gcv_search(
    at: &mut dyn FnMut(f64) -> Result<SmoothEval>,
    lo: f64,
    hi: f64,
    floor: f64,
) -> Result<(SmoothEval, Vec<SmoothEval>)> {
    let mut grid: Vec<(f64, SmoothEval)> = Vec::new();
    let mut x = lo;
    loop {
        let e = match at(x) {
            Ok(e) => e,
            // Past what double precision solves: the search ends at the last it did.
            Err(Error::Fit(crate::error::FitFailure::NonFinite)) if !grid.is_empty() => break,
            Err(e) => return Err(e),
        };
        let last = e.df < floor + 0.01 || x >= hi;
        grid.push((x, e));
        if last {
            break;
        }
        x += 1.0;
    }
    let least = (0..grid.len())
        .min_by(|&i, &j| grid[i].1.gcv.total_cmp(&grid[j].1.gcv))
        .unwrap_or(0);
    let (a, b) = (
        grid[least.saturating_sub(1)].0,
        grid[(least + 1).min(grid.len() - 1)].0,
    );
    let mut table: Vec<SmoothEval> = grid.iter().map(|g| g.1.clone()).collect();
    let best = brent(at, a, b, grid[least].clone(), &mut table)?;
    table.sort_by(|p, q| p.lambda.total_cmp(&q.lambda));
    Ok((best, table))
}

/// Brent's minimisation of GCV over log10 lambda in `[a, b]`, from the best point so far
/// (`x0`, evaluated), to 1e-4; every evaluation is added to `table`.
fn brent(
    at: &mut dyn FnMut(f64) -> Result<SmoothEval>,
    a: f64,
    b: f64,
    x0: (f64, SmoothEval),
    table: &mut Vec<SmoothEval>,
) -> Result<SmoothEval> {
    const CGOLD: f64 = 0.381_966_011_250_105;
    const TOL: f64 = 1e-4;
    let (mut a, mut b) = (a, b);
    let (mut x, mut best) = x0;
    let (mut w, mut v) = (x, x);
    let (mut fx, mut fw, mut fv) = (best.gcv, best.gcv, best.gcv);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let xm = 0.5 * (a + b);
        if (x - xm).abs() <= 2.0 * TOL - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > TOL {
            let r = (x - w) * (fx - fv);
            let q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let e_before = e;
            e = d;
            if p.abs() < (0.5 * q * e_before).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * TOL || b - u < 2.0 * TOL {
                    d = TOL.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= TOL {
            x + d
        } else {
            x + TOL.copysign(d)
        };
        let eu = at(u)?;
        let fu = eu.gcv;
        table.push(eu.clone());
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw) = (w, fw, x, fx);
            (x, fx, best) = (u, fu, eu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok(best)
}

mod cyclic;

#[cfg(test)]
mod tests;
