//! Fitting the curves of a point file: knots, merged duplicates, closed curves, errors with file and line.

use crate::error::{Error, Result};
use std::borrow::Cow;

use crate::error::{FitFailure, Warning};
use crate::input::Curve;
use crate::spline::{
    CubicSpline, EndCondition, FitOptions, NEAR_DUPLICATE, Parameterization, Smoothing, curve_size,
    distance, try_vec,
};

/// A spline fitted to one [`Curve`] of a point file, with the source line of every knot.
///
/// ```
/// use splinefig::{FitOptions, Parameterization, input::Curve, fit::fit_curve};
/// // Two equal points in a row are merged (chord-length knots need distinct points), said in a warning.
/// let curve = Curve::new(vec![[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]], 2);
/// let chord = FitOptions { parameterization: Parameterization::ChordLength, ..Default::default() };
/// let fitted = fit_curve(&curve, "dup.csv", chord)?;
/// assert_eq!(fitted.lines, [1, 2, 4]); // the source line of every knot
/// assert_eq!(fitted.warnings.len(), 1);
/// # Ok::<(), splinefig::Error>(())
/// ```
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
    /// What a smoothing fit (`--smooth`) chose, with the measured points; `None` for an
    /// interpolating spline (which goes through its points).
    pub smoothing: Option<Box<super::SmoothingReport>>,
    /// Index of its series in the file ([`crate::PointFile::series`]).
    pub series: usize,
    /// The data set it came from (0-based, gnuplot's `index`).
    pub dataset: usize,
    /// The block of the data set it came from (0-based).
    pub block: usize,
}

/// Fits one curve of a point file: computes the knots for the parameterization, merges
/// consecutive points that coincide or lie closer than 1e-9 (`NEAR_DUPLICATE`) of the curve's
/// size where chord-length or centripetal knots need distinct points (with a warning naming
/// the lines), closes periodic curves (not doubling a last point that repeats the first),
/// and maps failures to errors that name the file and line.
///
/// ```
/// use splinefig::{EndCondition, FitOptions, input::Curve, fit::fit_curve};
/// let square = Curve::new(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]], 2);
/// let closed = FitOptions { end_condition: EndCondition::Periodic, ..Default::default() };
/// let fitted = fit_curve(&square, "square.csv", closed)?;
/// assert_eq!(fitted.spline.segments().count(), 4); // the closing segment is added
/// assert_eq!(fitted.spline.point(4), fitted.spline.point(0));
/// // Failures name the file and line.
/// let two = Curve::new(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], 2);
/// assert!(fit_curve(&two, "two.csv", closed).unwrap_err().to_string().starts_with("two.csv:1: "));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn fit_curve(curve: &Curve, source_name: &str, options: FitOptions) -> Result<FittedCurve> {
    if options.smoothing != Smoothing::Interpolate {
        return smoothed_curve(curve, source_name, options, None);
    }
    if options.parameterization == Parameterization::X && !curve.is_lone_point() {
        let first_line = curve.lines.first().copied().unwrap_or(0);
        check_tangents(curve, options, source_name, first_line)?;
        let spline = super::function::fit_function(curve, source_name, options)?;
        let (lines, labels) = (curve.lines.clone(), curve.labels.clone());
        return Ok(fitted(curve, spline, lines, labels, Vec::new()));
    }
    interpolating_curve(curve, source_name, options)
}

/// A curve's fit, with its name, series, data set and block.
fn fitted(
    curve: &Curve,
    spline: CubicSpline,
    lines: Vec<usize>,
    labels: Option<Vec<String>>,
    warnings: Vec<Warning>,
) -> FittedCurve {
    FittedCurve {
        spline,
        lines,
        name: curve.name.clone(),
        labels,
        warnings,
        smoothing: None,
        series: curve.series,
        dataset: curve.dataset,
        block: curve.block,
    }
}

/// [`fit_curve`] for a curve in a parameter t: knots, merged duplicates, closing.
fn interpolating_curve(
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
) -> Result<FittedCurve> {
    let mut warnings: Vec<Warning> = Vec::new();
    let param = options.parameterization;
    let closed = options.end_condition == EndCondition::Periodic;
    let first_line = curve.lines.first().copied().unwrap_or(0);
    let column_t = column_knots(curve, param)?;
    let t_at = |i: usize| column_t.map_or(0.0, |t| t[i]);
    check_tangents(curve, options, source_name, first_line)?;
    let done = |spline, lines, labels, warnings| fitted(curve, spline, lines, labels, warnings);
    if curve.is_lone_point() {
        return Ok(done(
            CubicSpline::lone_point(curve.points[0], curve.dim, t_at(0), options),
            vec![first_line],
            curve.labels.as_ref().map(|l| l[..1].to_vec()),
            warnings,
        ));
    }

    // Natural ends, the common case: two passes over the points, no merging needed.
    if options.end_condition == EndCondition::Natural
        && let Some(spline) = natural_fast(curve, param, column_t, options, source_name)?
    {
        let mut lines = Vec::new();
        lines
            .try_reserve_exact(curve.lines.len())
            .map_err(|_| out_of_memory(source_name, first_line, curve.points.len()))?;
        lines.extend_from_slice(&curve.lines);
        return Ok(done(spline, lines, curve.labels.clone(), warnings));
    }

    // Points closer than this are one point.
    let eps = NEAR_DUPLICATE * curve_size(&curve.points);
    let close = |p: &[f64; 3], q: &[f64; 3]| p == q || distance(p, q) <= eps;
    let kept = kept_points(curve, param, eps, &mut |line, message| {
        warnings.push(Warning {
            source_name: source_name.to_string(),
            line,
            message,
            note: false,
            routine: false,
        })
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
        let distinct = distinct_up_to_3((0..count).map(point));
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
    let mut knots = knots_of(&points, param, column_t, kept.as_deref(), count).map_err(oom)?;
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

    check_increasing(&knots, &lines, source_name)?;
    let spline = CubicSpline::fit(&points, curve.dim, knots, options)
        .map_err(|f| fit_error(f, source_name, first_line, points.len()))?;
    // Labels follow the knots (a closed curve's last knot is its first point).
    let labels = curve.labels.as_ref().map(|all| {
        (0..lines.len())
            .map(|j| all[idx(if j < count { j } else { 0 })].clone())
            .collect()
    });
    Ok(done(spline, lines, labels, warnings))
}
/// The smoothing spline of `curve` (`options.smoothing` says which lambda) with a weight
/// per point (`None`: all 1), as [`fit_curve`] makes it for unit weights.
///
/// # Errors
/// As [`fit_curve`]; also a weight count other than the points', and a weight that is not
/// a positive finite number.
///
/// ```
/// use splinefig::{FitOptions, Parameterization, Smoothing, input::Curve, fit::smooth_curve};
/// let pts: Vec<[f64; 3]> = (0..20).map(|i| [i as f64, (i % 3) as f64, 0.0]).collect();
/// let curve = Curve::new(pts, 2);
/// let options = FitOptions { parameterization: Parameterization::X, smoothing: Smoothing::Df(4.0), ..Default::default() };
/// let w = vec![1.0; 20];
/// let fitted = smooth_curve(&curve, "pts", options, Some(&w))?;
/// assert!((fitted.smoothing.unwrap().df - 4.0).abs() < 1e-6);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn smooth_curve(
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
    weights: Option<&[f64]>,
) -> Result<FittedCurve> {
    let by_line: Option<Vec<(usize, f64)>> = match weights {
        None => None,
        Some(w) if w.len() != curve.points.len() => {
            return Err(Error::InvalidOption(format!(
                "{source_name}: {} weights for {} points",
                w.len(),
                curve.points.len()
            )));
        }
        Some(w) => {
            if let Some(i) = w.iter().position(|w| !(*w > 0.0 && w.is_finite())) {
                return Err(Error::Numeric {
                    source_name: source_name.to_string(),
                    line: curve.lines.get(i).copied().unwrap_or(i + 1),
                    message: format!("weights must be positive finite numbers, not {}", w[i]),
                });
            }
            let mut v: Vec<(usize, f64)> =
                curve.lines.iter().copied().zip(w.iter().copied()).collect();
            v.sort_by_key(|p| p.0);
            Some(v)
        }
    };
    let options = if options.smoothing == Smoothing::Interpolate {
        FitOptions {
            smoothing: Smoothing::Lambda(0.0),
            ..options
        }
    } else {
        options
    };
    smoothed_curve(curve, source_name, options, by_line.as_deref())
}

/// The smoothing spline of one curve (`--smooth`), with the file's weights by line.
pub(super) fn smoothed_curve(
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
    weights: Option<&[(usize, f64)]>,
) -> Result<FittedCurve> {
    let (spline, report, lines) =
        super::smoothed::fit_smoothed(curve, source_name, options, weights)?;
    // Labels follow the knots (a closed curve's added closing knot is its first point).
    let labels = curve.labels.as_ref().map(|all| {
        (0..lines.len())
            .map(|j| all[if j < all.len() { j } else { 0 }].clone())
            .collect()
    });
    let mut warnings = Vec::new();
    // GCV least at the low end of its search: noise-free points, nothing to smooth away.
    if let (Smoothing::Gcv, Some(low)) = (options.smoothing, report.table.first())
        && report.lambda <= low.lambda * 10f64.powf(1e-3)
    {
        warnings.push(Warning {
            source_name: source_name.to_string(),
            line: curve.lines.first().copied().unwrap_or(0),
            message: format!(
                "--smooth auto: cross-validation is least at the smallest lambda it searched ({}, df = {} of {} points): the points look free of noise, so the curve all but interpolates them (--smooth df=V or rms=V sets how smooth)",
                crate::util::numfmt::fmt_sig6(report.lambda),
                crate::util::numfmt::fmt_sig6(report.df),
                curve.points.len()
            ),
            note: false,
            routine: false,
        });
    }
    Ok(FittedCurve {
        smoothing: Some(Box::new(report)),
        ..fitted(curve, spline, lines, labels, warnings)
    })
}

/// The file's t values when the knots come from them (`--param column`), which needs them.
pub(super) fn column_knots(curve: &Curve, param: Parameterization) -> Result<Option<&[f64]>> {
    match (param, &curve.t) {
        (Parameterization::Column, Some(t)) => Ok(Some(t.as_slice())),
        (Parameterization::Column, None) => Err(Error::InvalidOption(
            "--param column needs parameter values from a column named t".into(),
        )),
        _ => Ok(None),
    }
}

/// The natural fit in two passes over the points, when no point needs merging and the
/// knots need no check; `None` sends the curve down the general path (which names any
/// failure).
fn natural_fast(
    curve: &Curve,
    param: Parameterization,
    column_t: Option<&[f64]>,
    options: FitOptions,
    source_name: &str,
) -> Result<Option<CubicSpline>> {
    let mut spline = CubicSpline::lone_point([0.0; 3], curve.dim, 0.0, options);
    match spline.fit_natural_fused(&curve.points, curve.dim, param, column_t) {
        Ok(true) => Ok(Some(spline)),
        Err(FitFailure::OutOfMemory) => {
            let first_line = curve.lines.first().copied().unwrap_or(0);
            Err(out_of_memory(source_name, first_line, curve.points.len()))
        }
        Ok(false) | Err(_) => Ok(None),
    }
}

/// The knots of the first `count` kept points: the file's t values, or the
/// parameterization's steps from 0.
fn knots_of(
    points: &[[f64; 3]],
    param: Parameterization,
    column_t: Option<&[f64]>,
    kept: Option<&[usize]>,
    count: usize,
) -> std::result::Result<Vec<f64>, FitFailure> {
    let mut knots: Vec<f64> = try_vec(count + 1)?;
    match (column_t, kept) {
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
    Ok(knots)
}

/// The first index whose knot is not greater than the one before it (NaN included).
pub(super) fn first_not_increasing(knots: &[f64]) -> Option<usize> {
    (1..knots.len())
        .find(|&i| knots[i].partial_cmp(&knots[i - 1]) != Some(std::cmp::Ordering::Greater))
}

/// Refuses knots that do not increase strictly, naming the line.
fn check_increasing(knots: &[f64], lines: &[usize], source_name: &str) -> Result<()> {
    if let Some(i) = first_not_increasing(knots) {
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
    Ok(())
}

/// Refuses end tangents that do not match the data's dimension: a 3D curve needs three
/// components, a 2D one no z.
fn check_tangents(
    curve: &Curve,
    options: FitOptions,
    source_name: &str,
    first_line: usize,
) -> Result<()> {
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
    Ok(())
}

/// The indices of the points kept when `param` needs distinct points and some neighbours
/// lie within `eps` of each other (each merge is given to `warn` with its line); `None`
/// when every point is kept.
fn kept_points(
    curve: &Curve,
    param: Parameterization,
    eps: f64,
    warn: &mut dyn FnMut(usize, String),
) -> Option<Vec<usize>> {
    let close = |p: &[f64; 3], q: &[f64; 3]| p == q || distance(p, q) <= eps;
    let merge =
        param.needs_distinct_points() && curve.points.windows(2).any(|w| close(&w[0], &w[1]));
    if !merge {
        return None;
    }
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
                        distance(q, p)
                    )
                };
                warn(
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
    Some(kept)
}

/// How many distinct points there are among `points`, counting to 3 at most.
fn distinct_up_to_3<'p>(points: impl Iterator<Item = &'p [f64; 3]> + Clone) -> usize {
    let mut all = points;
    let Some(p0) = all.clone().next().copied() else {
        return 0;
    };
    match all.clone().find(|&&q| q != p0) {
        None => 1,
        Some(&q) if all.any(|&r| r != p0 && r != q) => 3,
        Some(_) => 2,
    }
}

/// The error of a low-level fit failure, for the curve's file and first line.
pub(super) fn fit_error(
    f: FitFailure,
    source_name: &str,
    first_line: usize,
    points: usize,
) -> Error {
    match f {
        FitFailure::TooFewPoints => Error::TooFewPoints {
            source_name: source_name.to_string(),
            line: first_line,
            found: points,
            note: String::new(),
        },
        FitFailure::OutOfMemory => out_of_memory(source_name, first_line, points),
        FitFailure::KnotsNotIncreasing(_) | FitFailure::NonFinite | FitFailure::BadShape => {
            Error::Numeric {
                source_name: source_name.to_string(),
                line: first_line,
                message:
                    "the fit overflowed the range of f64 (parameter steps too small for these values?)"
                        .into(),
            }
        }
    }
}

/// Fits `curve` again into `fitted`, reusing its memory (no page is touched for the first
/// time when the curve is no bigger than the last one): for callers that fit many curves.
/// The result is the one [`fit_curve`] gives.
///
/// ```
/// use splinefig::{FitOptions, input::Curve, fit::{fit_curve, refit_curve}};
/// let a = Curve::new(vec![[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]], 2);
/// let b = Curve::new(vec![[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [2.0, 1.0, 0.0]], 2);
/// let mut fitted = fit_curve(&a, "a.csv", FitOptions::default())?;
/// refit_curve(&mut fitted, &b, "b.csv", FitOptions::default())?;
/// assert_eq!(fitted.spline.point(0), [0.0, 1.0, 0.0]);
/// # Ok::<(), splinefig::Error>(())
/// ```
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
    let column_ok = match options.parameterization {
        Parameterization::Column => column_t.is_some(),
        Parameterization::X => false, // y(x) has its own path
        _ => true,
    };
    if options.end_condition == EndCondition::Natural
        && options.smoothing == Smoothing::Interpolate
        && column_ok
        && !curve.is_lone_point()
        && fitted.spline.dim() == curve.dim
        && let Ok(true) = fitted
            .spline
            .refit_natural(&curve.points, options, column_t)
    {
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
    *fitted = fit_curve(curve, source_name, options)?;
    Ok(())
}

pub(crate) fn out_of_memory(source_name: &str, line: usize, points: usize) -> Error {
    Error::LimitExceeded(format!(
        "{source_name}:{line}: not enough memory to fit {points} points"
    ))
}
