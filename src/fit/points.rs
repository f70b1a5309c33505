//! [`Spline::fit`]: a typed spline through points in memory, fitted as a file's curve is
//! (the same knots, merged duplicates and closing as `splinefig fit`).

use std::marker::PhantomData;

use super::curve::fit_curve;
use crate::error::{Error, Result};
use crate::input::Curve;
use crate::point::{Coords, IntoPoint, collect_xyz};
use crate::spline::{FitOptions, POINTS_SOURCE, Spline};

impl<P: Coords> Spline<P> {
    /// Fits a spline through `points` with `options`, as `splinefig fit` does: the knots
    /// of the options' parameterization, consecutive duplicate points merged where chord
    /// or centripetal knots need distinct points, a periodic curve closed back to its first
    /// point (not doubling a last point that repeats it).
    ///
    /// `points` is any iterable of [`IntoPoint`]s: `&[[f64; 2]]`, `Vec<(f64, f64)>`,
    /// `&[Point3]`, `kurbo::Point`s...
    ///
    /// # Errors
    /// [`Error::Numeric`] for a point that is not finite, too few points for the end
    /// condition, or a system that cannot be solved; the error's line is the point's
    /// 1-based position and its file is [`POINTS_SOURCE`].
    ///
    /// ```
    /// use splinefig::{EndCondition, FitOptions, Parameterization, Point3, Spline};
    ///
    /// let helix: Vec<Point3> = (0..9)
    ///     .map(|i| { let a = i as f64 * 0.8; Point3::new(a.cos(), a.sin(), 0.2 * a) })
    ///     .collect();
    /// let options = FitOptions {
    ///     parameterization: Parameterization::Centripetal,
    ///     end_condition: EndCondition::NotAKnot,
    ///     ..FitOptions::default()
    /// };
    /// let s = Spline::fit(&helix, options)?;
    /// assert_eq!(s.segment_count(), 8);
    /// assert!((s.eval(s.knots()[4]).z - 0.2 * 3.2).abs() < 1e-12);
    ///
    /// // One point is not a curve: a clear error, not a panic.
    /// assert!(Spline::fit(&[[1.0, 2.0, 3.0]], FitOptions::default()).is_err());
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn fit<I>(points: I, options: FitOptions) -> Result<Spline<P>>
    where
        I: IntoIterator,
        I::Item: IntoPoint<Point = P>,
    {
        let curve = curve_of(points);
        check_points(&curve)?;
        let fitted = fit_curve(&curve, POINTS_SOURCE, options)?;
        Ok(Spline {
            inner: fitted.spline,
            point: PhantomData,
        })
    }
}

/// What [`Spline::fit`] asks of points given in memory (the Python package's `fit` asks
/// the same): at least 2, every coordinate finite.
///
/// # Errors
/// [`Error::Numeric`] naming the count or the first point that is not finite (its 1-based
/// position as the line, [`POINTS_SOURCE`] as the file).
pub fn check_points(curve: &Curve) -> Result<()> {
    if curve.points.len() < 2 {
        return Err(Error::Numeric {
            source_name: POINTS_SOURCE.into(),
            line: curve.points.len(),
            message: format!("{} point(s): a spline needs at least 2", curve.points.len()),
        });
    }
    for (i, p) in curve.points.iter().enumerate() {
        if let Some(k) = (0..curve.dim).find(|&k| !p[k].is_finite()) {
            return Err(Error::Numeric {
                source_name: POINTS_SOURCE.into(),
                line: i + 1,
                message: format!(
                    "point {} has {} = {}: every coordinate must be a finite number",
                    i + 1,
                    ["x", "y", "z"][k],
                    p[k]
                ),
            });
        }
    }
    Ok(())
}

/// A curve of `points`, lines 1, 2, ... (their positions).
pub(crate) fn curve_of<I>(points: I) -> Curve
where
    I: IntoIterator,
    I::Item: IntoPoint,
{
    let (xyz, dim) = collect_xyz(points);
    Curve::new(xyz, dim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::Point2;
    use crate::spline::{EndCondition, Parameterization};

    #[test]
    fn typed_spline_agrees_with_the_untyped_fit_and_interpolates() {
        let pts = [(0.0, 0.0), (1.0, 2.0), (3.0, 3.0), (4.0, 1.0), (6.0, 0.0)];
        for param in [
            Parameterization::Uniform,
            Parameterization::ChordLength,
            Parameterization::Centripetal,
        ] {
            for end in [
                EndCondition::Natural,
                EndCondition::NotAKnot,
                EndCondition::Periodic,
            ] {
                let options = FitOptions {
                    parameterization: param,
                    end_condition: end,
                    ..FitOptions::default()
                };
                let s = Spline::fit(pts, options).unwrap();
                let curve = curve_of(pts);
                let direct = fit_curve(&curve, "x", options).unwrap().spline;
                assert_eq!(s.as_inner(), &direct);
                for (i, &(x, y)) in pts.iter().enumerate() {
                    let p = s.eval(s.knots()[i]);
                    assert!((p.x - x).abs() < 1e-12 && (p.y - y).abs() < 1e-12);
                }
                if end == EndCondition::Periodic {
                    assert_eq!(s.segment_count(), pts.len());
                }
            }
        }
    }

    #[test]
    fn bad_points_are_errors_naming_the_point() {
        let e = Spline::fit(&[[0.0, 0.0], [f64::NAN, 1.0]], FitOptions::default()).unwrap_err();
        let text = e.to_string();
        assert!(text.contains(POINTS_SOURCE), "{text}");
        assert!(Spline::<Point2>::fit(Vec::<[f64; 2]>::new(), FitOptions::default()).is_err());
    }
}
