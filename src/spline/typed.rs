//! [`Spline`]: the fitted curve as a user names it, typed by its points.

use std::marker::PhantomData;

use super::{CubicSpline, Segment};
use crate::point::{Coords, Point2};

/// The name errors give points that came from memory, not from a file: their "line" is the
/// point's 1-based position.
pub const POINTS_SOURCE: &str = "points";

/// A parametric cubic spline through points of type `P` ([`Point2`] or [`crate::Point3`]): every
/// coordinate is a cubic spline in one common parameter t, C2 at the interior knots.
///
/// On segment n (`t` in `[t_n, t_{n+1}]`, `u = t - t_n`) each coordinate is
/// `a_n u^3 + b_n u^2 + c_n u + d_n` ([`Segment`]). Positions are in data units,
/// derivatives in data units per unit of t. The knots follow the
/// [`crate::Parameterization`] of the [`crate::FitOptions`]: `0, 1, ..., N` for uniform knots (the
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
    pub(crate) inner: CubicSpline,
    pub(crate) point: PhantomData<P>,
}

impl<P: Coords> Spline<P> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::Point3;
    use crate::spline::FitOptions;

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
}
