//! [`Spline`]: the fitted curve as a user names it, typed by its points.

use std::marker::PhantomData;

use super::{CubicSpline, FitOptions, Segment, fit_curve};
use crate::error::Result;
use crate::input::Curve;
use crate::point::{Coords, IntoPoint, Point2, collect_xyz};

/// The name errors give points that came from memory, not from a file: their "line" is the
/// point's 1-based position.
pub const POINTS_SOURCE: &str = "points";

/// A parametric cubic spline through points of type `P` ([`Point2`] or [`crate::Point3`]): every
/// coordinate is a cubic spline in one common parameter t, C2 at the interior knots.
///
/// On segment n (`t` in `[t_n, t_{n+1}]`, `u = t - t_n`) each coordinate is
/// `a_n u^3 + b_n u^2 + c_n u + d_n` ([`Segment`]). Positions are in data units,
/// derivatives in data units per unit of t. The knots follow the
/// [`crate::Parameterization`] of the [`FitOptions`]: `0, 1, ..., N` for uniform knots (the
/// reference article's), cumulative chord lengths, or their square roots (centripetal).
///
/// ```
/// use splinefig::{FitOptions, Point2, Spline};
///
/// // The reference article's example: uniform knots, natural ends.
/// let pts = [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 1.0], [6.0, 0.0]];
/// let s = Spline::fit(&pts, FitOptions::default())?;
/// assert_eq!(s.knots(), &[0.0, 1.0, 2.0, 3.0, 4.0]);
/// assert_eq!(s.eval(2.0), Point2::new(3.0, 3.0)); // through every point
/// let v = s.deriv(1.5); // dP/dt between the second and third point
/// assert!(v.x > 0.0 && v.y > 0.0);
/// assert!(s.second_deriv(0.0).x.abs() < 1e-12); // natural: no bending at the ends
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Spline<P: Coords = Point2> {
    inner: CubicSpline,
    point: PhantomData<P>,
}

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
    /// [`crate::Error::Numeric`] for a point that is not finite, too few points for the end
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
        if curve.points.len() < 2 {
            return Err(crate::Error::Numeric {
                source_name: POINTS_SOURCE.into(),
                line: curve.points.len(),
                message: format!("{} point(s): a spline needs at least 2", curve.points.len()),
            });
        }
        for (i, p) in curve.points.iter().enumerate() {
            if let Some(k) = (0..curve.dim).find(|&k| !p[k].is_finite()) {
                return Err(crate::Error::Numeric {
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
        let fitted = fit_curve(&curve, POINTS_SOURCE, options)?;
        Ok(Spline {
            inner: fitted.spline,
            point: PhantomData,
        })
    }

    /// The spline of `inner`, when its dimension is that of `P`.
    ///
    /// ```
    /// use splinefig::{CubicSpline, FitOptions, Point2, Point3, Spline};
    ///
    /// let s = Spline::<Point2>::fit(&[[0.0, 0.0], [1.0, 1.0]], FitOptions::default())?;
    /// let inner: CubicSpline = s.clone().into_inner();
    /// assert!(Spline::<Point3>::from_inner(inner.clone()).is_none());
    /// assert_eq!(Spline::<Point2>::from_inner(inner), Some(s));
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn from_inner(inner: CubicSpline) -> Option<Spline<P>> {
        (inner.dim() == P::DIM).then_some(Spline {
            inner,
            point: PhantomData,
        })
    }

    /// The untyped spline the rest of the library works on ([`crate::flatten::flatten`] and friends).
    pub fn as_inner(&self) -> &CubicSpline {
        &self.inner
    }

    /// [`Self::as_inner`], by value.
    pub fn into_inner(self) -> CubicSpline {
        self.inner
    }

    /// The point at parameter `t`, data units. `t` outside the knots extends the end
    /// segments' cubics.
    pub fn eval(&self, t: f64) -> P {
        P::from_xyz(self.inner.eval(t))
    }

    /// The first derivative `dP/dt` at `t`, data units per unit of t.
    pub fn deriv(&self, t: f64) -> P {
        P::from_xyz(self.inner.deriv(t))
    }

    /// The second derivative `d2P/dt2` at `t`.
    pub fn second_deriv(&self, t: f64) -> P {
        P::from_xyz(self.inner.deriv2(t))
    }

    /// The knots `t_0 < t_1 < ... < t_N`, one per point (a closed curve's last knot is its
    /// first point again).
    pub fn knots(&self) -> &[f64] {
        self.inner.knots()
    }

    /// The parameter range `(t_0, t_N)`.
    pub fn domain(&self) -> (f64, f64) {
        let k = self.inner.knots();
        (k[0], k[k.len() - 1])
    }

    /// The point at knot `i`: the `i`-th point fitted.
    pub fn point(&self, i: usize) -> P {
        P::from_xyz(self.inner.point(i))
    }

    /// The number of segments, one less than the knots.
    pub fn segment_count(&self) -> usize {
        self.inner.segment_count()
    }

    /// The segments in power basis, in order (arrays of x, y, z; z is 0 for a 2D spline).
    pub fn segments(&self) -> impl ExactSizeIterator<Item = Segment> + '_ {
        self.inner.segments()
    }

    /// Every segment as a cubic Bezier `[start, control, control, end]`: the same curve
    /// exactly (the conversion is linear), for drawing APIs that take Beziers.
    ///
    /// ```
    /// use splinefig::{FitOptions, Spline};
    ///
    /// let s = Spline::fit(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], FitOptions::default())?;
    /// let b = s.to_beziers();
    /// assert_eq!(b.len(), 2);
    /// assert_eq!(b[0][3], b[1][0]); // joined
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn to_beziers(&self) -> Vec<[P; 4]> {
        (0..self.inner.segment_count())
            .map(|i| self.inner.bezier(i).map(P::from_xyz))
            .collect()
    }
}

#[cfg(feature = "kurbo")]
impl Spline<Point2> {
    /// The curve as a kurbo path of cubic Beziers (feature `kurbo`).
    ///
    /// ```
    /// use kurbo::{ParamCurve, Shape};
    /// use splinefig::{FitOptions, Spline};
    ///
    /// let s = Spline::fit(&[kurbo::Point::new(0.0, 0.0), kurbo::Point::new(1.0, 1.0), kurbo::Point::new(2.0, 0.0)], FitOptions::default())?;
    /// let beziers = s.to_kurbo();
    /// assert_eq!(beziers[1].eval(1.0), kurbo::Point::new(2.0, 0.0));
    /// assert_eq!(s.to_bez_path().segments().count(), 2);
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn to_kurbo(&self) -> Vec<kurbo::CubicBez> {
        self.to_beziers()
            .into_iter()
            .map(|[p0, p1, p2, p3]| kurbo::CubicBez::new(p0, p1, p2, p3))
            .collect()
    }

    /// [`Self::to_kurbo`] as one `kurbo::BezPath`.
    pub fn to_bez_path(&self) -> kurbo::BezPath {
        let mut path = kurbo::BezPath::new();
        for (i, c) in self.to_kurbo().into_iter().enumerate() {
            if i == 0 {
                path.move_to(c.p0);
            }
            path.curve_to(c.p1, c.p2, c.p3);
        }
        path
    }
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
    use crate::point::Point3;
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
    fn beziers_are_the_same_curve() {
        let pts = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 2.0, 1.0),
            Point3::new(2.0, 0.0, 3.0),
        ];
        let s = Spline::fit(&pts, FitOptions::default()).unwrap();
        for (i, b) in s.to_beziers().iter().enumerate() {
            let (t0, t1) = (s.knots()[i], s.knots()[i + 1]);
            let u = 0.3;
            let m = 1.0 - u;
            let bz = |k: fn(&Point3) -> f64| {
                m * m * m * k(&b[0])
                    + 3.0 * m * m * u * k(&b[1])
                    + 3.0 * m * u * u * k(&b[2])
                    + u * u * u * k(&b[3])
            };
            let p = s.eval(t0 + u * (t1 - t0));
            assert!((bz(|p| p.x) - p.x).abs() < 1e-12);
            assert!((bz(|p| p.z) - p.z).abs() < 1e-12);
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
