//! Smoothing splines of a point file's curves (`--smooth`): knots, weights and the
//! checks that name a file and line, around the penalised system of
//! [`crate::spline::smooth`].
//!
//! The knots are the parameterization's (`uniform`, `chord`, `centripetal`, the `t`
//! column, or `x` for y(x), where only y and z are smoothed and x stays the parameter).
//! The result is the natural cubic spline through the smoothed values, with knots where
//! the points are; the measured points and their residuals are kept beside it.

use crate::error::{Error, Result};
use crate::input::Curve;
use crate::spline::smooth::{MIN_SMOOTHING_POINTS, Penalised, SmoothEval};
use crate::spline::{CubicSpline, EndCondition, FitOptions, Parameterization, try_vec};

/// What a smoothing fit chose and how well it fits.
///
/// ```
/// use splinefig::{FitOptions, Parameterization, Smoothing, parse_points, fit::fit_point_file};
/// let text: String = (0..40).map(|i| format!("{i} {}\n", (i as f64 * 0.3).sin() + if i % 2 == 0 { 0.1 } else { -0.1 })).collect();
/// let file = parse_points(text.as_bytes(), "noisy.dat", &Default::default())?;
/// let options = FitOptions { parameterization: Parameterization::X, smoothing: Smoothing::Df(8.0), ..Default::default() };
/// let fitted = fit_point_file(&file, options)?;
/// let s = fitted.curves[0].smoothing.as_ref().expect("smoothed");
/// assert!((s.df - 8.0).abs() < 1e-6 && s.lambda > 0.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SmoothingReport {
    /// The method asked for: `lambda`, `df`, `rms` or `gcv`.
    pub method: &'static str,
    /// lambda, the penalty's weight (data units squared per t cubed).
    pub lambda: f64,
    /// Effective degrees of freedom (trace of the influence matrix).
    pub df: f64,
    /// Generalised cross-validation at lambda.
    pub gcv: f64,
    /// Weighted residual sum of squares.
    pub rss: f64,
    /// Root-mean-square residual (unweighted), data units.
    pub rms: f64,
    /// The measured points at the knots (the spline goes near them, not through them).
    pub measured: Vec<[f64; 3]>,
    /// The GCV table of `--smooth auto` (lambda, df, GCV at every lambda tried), by lambda.
    pub table: Vec<SmoothEval>,
}

impl SmoothingReport {
    /// The residual of point `i`: measured minus fitted, `P_i - f(t_i)`.
    pub fn residual(&self, spline: &CubicSpline, i: usize) -> [f64; 3] {
        let f = spline.point(i);
        std::array::from_fn(|k| self.measured[i][k] - f[k])
    }
}

/// The smoothing spline of `curve`, and its report. `weights` are the file's, by line.
pub(super) fn fit_smoothed(
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
    weights: Option<&[(usize, f64)]>,
) -> Result<(CubicSpline, SmoothingReport, Vec<usize>)> {
    let first_line = curve.lines.first().copied().unwrap_or(0);
    let at = |line: usize, message: String| Error::Numeric {
        source_name: source_name.to_string(),
        line,
        message,
    };
    let closed = match options.end_condition {
        EndCondition::Natural => false,
        EndCondition::Periodic => true,
        other => {
            return Err(Error::InvalidOption(format!(
                "{source_name}:{first_line}: --smooth makes natural ends (S'' = 0: the penalty leaves nothing else to choose), so --bc {} cannot apply (--closed smooths a closed curve)",
                other.name()
            )));
        }
    };
    let n = curve.points.len();
    let function = options.parameterization == Parameterization::X;
    let oom = |_| super::curve::out_of_memory(source_name, first_line, n);
    let mut knots = smoothing_knots(curve, options.parameterization, source_name)?;
    // A closed curve's distinct points: the last is dropped when it repeats the first (its
    // knot closes the period), else the closing step is added.
    let m = if closed {
        closed_count(curve, &mut knots, options, source_name)?
    } else {
        n
    };
    if m < MIN_SMOOTHING_POINTS {
        return Err(at(
            first_line,
            format!(
                "a smoothing spline needs at least {MIN_SMOOTHING_POINTS} points, this curve has {m}{}",
                if closed { " distinct ones" } else { "" }
            ),
        ));
    }
    let w: Option<Vec<f64>> = match weights {
        None => None,
        Some(all) => {
            let mut w = try_vec(m).map_err(oom)?;
            for &line in &curve.lines[..m] {
                match all.binary_search_by_key(&line, |p| p.0) {
                    Ok(i) => w.push(all[i].1),
                    Err(_) => {
                        return Err(at(line, "--weights: this point has no weight".into()));
                    }
                }
            }
            Some(w)
        }
    };
    // y(x) smooths y (and z); a parametric curve every coordinate.
    let first = usize::from(function);
    let coords = curve.dim - first;
    let mut values = try_vec(m * coords).map_err(oom)?;
    for p in &curve.points[..m] {
        values.extend_from_slice(&p[first..curve.dim]);
    }
    let system = if closed {
        Penalised::new_closed(&knots, &values, coords, w.as_deref())?
    } else {
        Penalised::new(&knots, &values, coords, w.as_deref())?
    };
    let (smoothed, fit, table) = system.fit(options.smoothing)?;
    drop(system);
    let mut points = try_vec(m + 1).map_err(oom)?;
    for (i, p) in curve.points[..m].iter().enumerate() {
        let mut q = *p;
        q[first..curve.dim].copy_from_slice(&smoothed[i * coords..(i + 1) * coords]);
        points.push(q);
    }
    let mut lines = curve.lines[..m].to_vec();
    let mut measured = curve.points[..m].to_vec();
    if closed {
        // The closing knot: the first point again (at x_N for y(x)).
        let mut q = points[0];
        if function {
            q[0] = knots[m];
        }
        points.push(q);
        lines.push(lines[0]);
        measured.push(if function {
            curve.points[m]
        } else {
            curve.points[0]
        });
    }
    let ends = FitOptions {
        end_condition: if closed {
            EndCondition::Periodic
        } else {
            EndCondition::Natural
        },
        ..options
    };
    let spline = if function {
        super::function::function_spline(&points, &lines, curve.dim, source_name, ends)?
    } else {
        CubicSpline::fit(&points, curve.dim, knots, ends)
            .map_err(|f| super::curve::fit_error(f, source_name, first_line, n))?
    }
    .with_options(options);
    let report = SmoothingReport {
        method: options.smoothing.name(),
        lambda: fit.lambda,
        df: fit.df,
        gcv: fit.gcv,
        rss: fit.rss,
        rms: fit.rms,
        measured,
        table,
    };
    Ok((spline, report, lines))
}

/// A closed curve's count of distinct points, its knots made `count + 1` long: a last
/// point that repeats the first keeps its knot as the closing one (y(x) needs it: x cannot
/// close, and y must end where it starts); else the closing step is added.
fn closed_count(
    curve: &Curve,
    knots: &mut Vec<f64>,
    options: FitOptions,
    source_name: &str,
) -> Result<usize> {
    let n = curve.points.len();
    let (p0, pl) = (curve.points[0], curve.points[n - 1]);
    let size = crate::spline::curve_size(&curve.points).max(f64::MIN_POSITIVE);
    let function = options.parameterization == Parameterization::X;
    let from = usize::from(function);
    let repeats = (from..curve.dim).all(|k| (pl[k] - p0[k]).abs() <= 1e-12 * size);
    if repeats {
        return Ok(n - 1);
    }
    let last_line = curve.lines[n - 1];
    let refuse = |why: &str| Error::InvalidOption(format!("{source_name}:{last_line}: {why}"));
    match options.parameterization {
        Parameterization::X => Err(refuse(
            "--param x with --closed needs y to end where it starts (the period is x's range)",
        )),
        Parameterization::Column => Err(refuse(
            "a closed curve with --param column needs its last row to repeat the first point (its t closes the period)",
        )),
        param => {
            knots.push(knots[n - 1] + param.step(&pl, &p0));
            Ok(n)
        }
    }
}

/// The knots of a curve to smooth: its parameterization's, which must increase strictly
/// (a repeated point has no step of its own under chord or centripetal knots).
fn smoothing_knots(curve: &Curve, param: Parameterization, source_name: &str) -> Result<Vec<f64>> {
    let column = super::curve::column_knots(curve, param)?;
    let knots: Vec<f64> = match (param, column) {
        (Parameterization::X, _) => curve.points.iter().map(|p| p[0]).collect(),
        (_, Some(t)) => t.to_vec(),
        _ => {
            let mut acc = 0.0;
            std::iter::once(0.0)
                .chain(curve.points.windows(2).map(|w| {
                    acc += param.step(&w[0], &w[1]);
                    acc
                }))
                .collect()
        }
    };
    if let Some(i) = super::curve::first_not_increasing(&knots) {
        let what = match param {
            Parameterization::X => "x",
            Parameterization::Column => "t",
            _ => "the parameter (a point repeats the one before it)",
        };
        return Err(Error::Parse {
            source_name: source_name.to_string(),
            line: curve.lines[i],
            column: None,
            message: format!(
                "--smooth needs {what} to increase strictly, but here it does not (line {} before it); {}",
                curve.lines[i - 1],
                if param == Parameterization::X {
                    "a curve that turns back is smoothed with a parametric --param"
                } else {
                    "remove the repeated point, or average repeated measurements first"
                }
            ),
        });
    }
    Ok(knots)
}
