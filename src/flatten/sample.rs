//! Samples of a spline: fixed steps per segment (the article's tables), by tolerance, by mode.

use crate::CubicSpline;
use crate::error::{Error, Result};
use crate::flatten::{
    Affine, ArcSpacing, FlattenStats, MAX_VERTICES, Polyline, Sample, flatten_limited,
    out_of_memory, sample_by_arc_length_limited,
};

/// Samples `per_segment` equal parameter steps on every segment, as the article's table:
/// `t_n + j h_n / per_segment` for `j = 0 .. per_segment - 1`, then the last knot.
/// A lone point gives one sample. `per_segment` must be at least 1.
///
/// # Errors
/// [`Error::LimitExceeded`] when that would be more than [`MAX_VERTICES`] samples.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::sample_per_segment};
///
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let samples = sample_per_segment(s.as_inner(), 4)?; // the article's table: 4 per segment
/// assert_eq!(samples.len(), 2 * 4 + 1);
/// assert_eq!(samples[4].t, 1.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn sample_per_segment(spline: &CubicSpline, per_segment: usize) -> Result<Vec<Sample>> {
    sample_per_segment_limited(spline, per_segment, MAX_VERTICES)
}

/// [`sample_per_segment`] with at most `limit` samples (what is left of a run's budget).
pub(crate) fn sample_per_segment_limited(
    spline: &CubicSpline,
    per_segment: usize,
    limit: usize,
) -> Result<Vec<Sample>> {
    let per_segment = per_segment.max(1);
    let n = spline.segment_count();
    let total = n.checked_mul(per_segment).filter(|&t| t < limit);
    let Some(total) = total else {
        return Err(Error::LimitExceeded(format!(
            "{per_segment} samples per segment on {n} segments would take the run past its limit of {MAX_VERTICES} samples"
        )));
    };
    let mut out = Vec::new();
    out.try_reserve(total + 1)
        .map_err(|_| out_of_memory(total))?;
    for (i, seg) in spline.segments().enumerate() {
        let h = seg.h();
        for j in 0..per_segment {
            let u = h * j as f64 / per_segment as f64;
            out.push(Sample {
                segment: i,
                t: seg.t0 + u,
                point: seg.eval_local(u),
                deriv: seg.deriv_local(u),
            });
        }
    }
    out.push(last_sample(spline));
    Ok(out)
}

/// The sample at the last knot (the lone point itself for a spline without segments).
pub(super) fn last_sample(spline: &CubicSpline) -> Sample {
    let n = spline.segment_count();
    if n == 0 {
        return Sample {
            segment: 0,
            t: spline.knots()[0],
            point: spline.point(0),
            deriv: [0.0; 3],
        };
    }
    let last = spline.segment(n - 1);
    Sample {
        segment: n - 1,
        t: last.t1,
        point: spline.point(n),
        deriv: last.deriv_local(last.h()),
    }
}
/// How `sample` places its points on a curve.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{ArcSpacing, SampleMode, sample_curve}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// for mode in [SampleMode::PerSegment(4), SampleMode::Tolerance(1e-3), SampleMode::Arc(ArcSpacing::Count(7))] {
///     let (samples, _) = sample_curve(s.as_inner(), mode, 1000)?;
///     assert_eq!(samples.last().unwrap().point, [2.0, 0.0, 0.0]); // every mode ends at the end
/// }
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SampleMode {
    /// Equal parameter steps per segment (the article's table).
    PerSegment(usize),
    /// Flattening within a tolerance, data units.
    Tolerance(f64),
    /// Even spacing along the curve.
    Arc(ArcSpacing),
}

/// Samples one curve in `mode`, at most `limit` samples (what is left of a run's budget);
/// the flattening statistics for [`SampleMode::Tolerance`].
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{SampleMode, sample_curve}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// assert_eq!(sample_curve(s.as_inner(), SampleMode::PerSegment(4), 100)?.0.len(), 9);
/// assert!(sample_curve(s.as_inner(), SampleMode::PerSegment(4), 5).is_err()); // over the budget
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn sample_curve(
    spline: &CubicSpline,
    mode: SampleMode,
    limit: usize,
) -> Result<(Vec<Sample>, FlattenStats)> {
    match mode {
        SampleMode::PerSegment(n) => Ok((
            sample_per_segment_limited(spline, n, limit)?,
            FlattenStats::default(),
        )),
        SampleMode::Tolerance(t) => sample_by_tolerance_limited(spline, t, limit),
        SampleMode::Arc(a) => Ok((
            sample_by_arc_length_limited(spline, a, limit)?,
            FlattenStats::default(),
        )),
    }
}
/// Flattens in data units (the identity map) and returns the vertices as samples, with
/// `dP/dt` at each: what `sample --tolerance` prints.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::sample_by_tolerance};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let (coarse, _) = sample_by_tolerance(s.as_inner(), 1e-2)?;
/// let (fine, stats) = sample_by_tolerance(s.as_inner(), 1e-5)?;
/// assert!(fine.len() > coarse.len() && stats.max_deviation <= 1e-5);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn sample_by_tolerance(
    spline: &CubicSpline,
    tolerance: f64,
) -> Result<(Vec<Sample>, FlattenStats)> {
    sample_by_tolerance_limited(spline, tolerance, MAX_VERTICES)
}

/// [`sample_by_tolerance`] with at most `limit` samples (what is left of a run's budget).
pub(crate) fn sample_by_tolerance_limited(
    spline: &CubicSpline,
    tolerance: f64,
    limit: usize,
) -> Result<(Vec<Sample>, FlattenStats)> {
    let (line, stats) = flatten_limited(spline, &Affine::IDENTITY, tolerance, limit)?;
    let samples = (0..line.len())
        .map(|j| {
            let segment = line.segment[j] as usize;
            let deriv = if spline.segment_count() == 0 {
                [0.0; 3]
            } else {
                let seg = spline.segment(segment);
                seg.deriv_local(line.t[j] - seg.t0)
            };
            Sample {
                segment,
                t: line.t[j],
                point: line.points[j],
                deriv,
            }
        })
        .collect();
    Ok((samples, stats))
}

/// The fixed mode as a polyline: `per_segment` equal parameter steps per segment (exactly
/// the points of [`sample_per_segment`]), mapped by `transform`.
///
/// ```
/// use splinefig::{FitOptions, Spline, flatten::{Affine, flatten_per_segment}};
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let line = flatten_per_segment(s.as_inner(), &Affine::IDENTITY, 4)?;
/// assert_eq!(line.len(), 9);
/// assert_eq!(line.points[4], [1.0, 1.0, 0.0]); // the knots are vertices
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn flatten_per_segment(
    spline: &CubicSpline,
    transform: &Affine,
    per_segment: usize,
) -> Result<Polyline> {
    flatten_per_segment_limited(spline, transform, per_segment, MAX_VERTICES)
}

/// [`flatten_per_segment`] with at most `limit` vertices.
pub(crate) fn flatten_per_segment_limited(
    spline: &CubicSpline,
    transform: &Affine,
    per_segment: usize,
    limit: usize,
) -> Result<Polyline> {
    let mut out = Polyline::default();
    for s in sample_per_segment_limited(spline, per_segment, limit)? {
        out.push(transform.apply(s.point), s.t, s.segment);
    }
    Ok(out)
}
