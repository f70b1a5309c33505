//! Points in data units: [`Point2`] and [`Point3`], and [`IntoPoint`], the conversions that
//! let every function taking points accept `[f64; 2]`, `(f64, f64)`, `kurbo::Point` (with
//! the `kurbo` feature), their 3D counterparts, and references to any of them.
//!
//! ```
//! use splinefig::{IntoPoint, Point2, Point3};
//!
//! assert_eq!([1.0, 2.0].into_point(), Point2::new(1.0, 2.0));
//! assert_eq!((1.0, 2.0, 3.0).into_point(), Point3::new(1.0, 2.0, 3.0));
//! assert_eq!(Point3::from(Point2::new(1.0, 2.0)), Point3::new(1.0, 2.0, 0.0));
//! ```

/// A point (or a vector: a derivative) in the plane, in data units.
///
/// ```
/// let p = splinefig::Point2 { x: 1.0, y: 2.0 };
/// assert_eq!(p, splinefig::Point2::new(1.0, 2.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point2 {
    /// The horizontal coordinate.
    pub x: f64,
    /// The vertical coordinate.
    pub y: f64,
}

/// A point (or a vector) in space, in data units.
///
/// ```
/// let p = splinefig::Point3::new(1.0, 2.0, 3.0);
/// assert_eq!((p.x, p.y, p.z), (1.0, 2.0, 3.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

impl Point2 {
    /// The point (x, y).
    ///
    /// ```
    /// let p = splinefig::Point2::new(3.0, 4.0);
    /// assert_eq!(p.hypot(), 5.0);
    /// ```
    pub const fn new(x: f64, y: f64) -> Point2 {
        Point2 { x, y }
    }

    /// The length of the vector from the origin, `sqrt(x^2 + y^2)`.
    pub fn hypot(self) -> f64 {
        self.x.hypot(self.y)
    }
}

impl Point3 {
    /// The point (x, y, z).
    ///
    /// ```
    /// let p = splinefig::Point3::new(2.0, 3.0, 6.0);
    /// assert_eq!(p.hypot(), 7.0);
    /// ```
    pub const fn new(x: f64, y: f64, z: f64) -> Point3 {
        Point3 { x, y, z }
    }

    /// The length of the vector from the origin.
    pub fn hypot(self) -> f64 {
        (self.x * self.x + self.y * self.y + self.z * self.z).sqrt()
    }
}

impl From<Point2> for Point3 {
    /// The point in the plane z = 0.
    fn from(p: Point2) -> Point3 {
        Point3::new(p.x, p.y, 0.0)
    }
}

/// The point types a spline is made of: [`Point2`] and [`Point3`]. Sealed: the library
/// stores every point as `[x, y, z]` with a dimension of 2 or 3, and these two are the
/// typed views of that.
///
/// ```
/// use splinefig::{Coords, Point2, Point3};
/// assert_eq!(Point2::DIM + Point3::DIM, 5);
/// assert_eq!(Point2::from_xyz([1.0, 2.0, 9.0]).to_xyz(), [1.0, 2.0, 0.0]);
/// ```
pub trait Coords: Copy + std::fmt::Debug + PartialEq + sealed::Sealed {
    /// 2 or 3.
    const DIM: usize;
    /// The point of the first `DIM` coordinates of `xyz`.
    fn from_xyz(xyz: [f64; 3]) -> Self;
    /// `[x, y, z]`, z = 0 for a point in the plane.
    fn to_xyz(self) -> [f64; 3];
}

impl Coords for Point2 {
    const DIM: usize = 2;
    fn from_xyz(p: [f64; 3]) -> Point2 {
        Point2::new(p[0], p[1])
    }
    fn to_xyz(self) -> [f64; 3] {
        [self.x, self.y, 0.0]
    }
}

impl Coords for Point3 {
    const DIM: usize = 3;
    fn from_xyz(p: [f64; 3]) -> Point3 {
        Point3::new(p[0], p[1], p[2])
    }
    fn to_xyz(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for super::Point2 {}
    impl Sealed for super::Point3 {}
}

/// Anything that names a point: the point types themselves, `[f64; 2]`, `(f64, f64)`,
/// `[f64; 3]`, `(f64, f64, f64)`, `kurbo::Point` (feature `kurbo`), and a reference to any
/// of them, so that slices, vectors and iterators of points all go where points go.
///
/// ```
/// use splinefig::{IntoPoint, Point2};
/// fn first<I: IntoIterator>(points: I) -> Option<Point2>
/// where
///     I::Item: IntoPoint<Point = Point2>,
/// {
///     points.into_iter().next().map(IntoPoint::into_point)
/// }
/// assert_eq!(first(&[[1.0, 2.0]]), Some(Point2::new(1.0, 2.0)));
/// assert_eq!(first(vec![(3.0, 4.0)]), Some(Point2::new(3.0, 4.0)));
/// ```
pub trait IntoPoint {
    /// [`Point2`] or [`Point3`].
    type Point: Coords;
    /// The point.
    fn into_point(self) -> Self::Point;
}

impl IntoPoint for Point2 {
    type Point = Point2;
    fn into_point(self) -> Point2 {
        self
    }
}

impl IntoPoint for Point3 {
    type Point = Point3;
    fn into_point(self) -> Point3 {
        self
    }
}

impl IntoPoint for [f64; 2] {
    type Point = Point2;
    fn into_point(self) -> Point2 {
        Point2::new(self[0], self[1])
    }
}

impl IntoPoint for (f64, f64) {
    type Point = Point2;
    fn into_point(self) -> Point2 {
        Point2::new(self.0, self.1)
    }
}

impl IntoPoint for [f64; 3] {
    type Point = Point3;
    fn into_point(self) -> Point3 {
        Point3::new(self[0], self[1], self[2])
    }
}

impl IntoPoint for (f64, f64, f64) {
    type Point = Point3;
    fn into_point(self) -> Point3 {
        Point3::new(self.0, self.1, self.2)
    }
}

impl<T: IntoPoint + Copy> IntoPoint for &T {
    type Point = T::Point;
    fn into_point(self) -> T::Point {
        (*self).into_point()
    }
}

#[cfg(feature = "kurbo")]
impl IntoPoint for kurbo::Point {
    type Point = Point2;
    fn into_point(self) -> Point2 {
        Point2::new(self.x, self.y)
    }
}

#[cfg(feature = "kurbo")]
impl From<Point2> for kurbo::Point {
    fn from(p: Point2) -> kurbo::Point {
        kurbo::Point::new(p.x, p.y)
    }
}

#[cfg(feature = "kurbo")]
impl From<kurbo::Point> for Point2 {
    fn from(p: kurbo::Point) -> Point2 {
        Point2::new(p.x, p.y)
    }
}

/// The points of `points` as the library stores them, `[x, y, z]`, with their dimension.
pub(crate) fn collect_xyz<I>(points: I) -> (Vec<[f64; 3]>, usize)
where
    I: IntoIterator,
    I::Item: IntoPoint,
{
    let v: Vec<[f64; 3]> = points
        .into_iter()
        .map(|p| p.into_point().to_xyz())
        .collect();
    (v, <<I::Item as IntoPoint>::Point as Coords>::DIM)
}
