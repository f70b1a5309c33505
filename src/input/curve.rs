//! What the reader gives: curves (pieces of series) and the series they belong to.

use crate::error::{Error, Result};
use crate::point::Point2;

/// One curve read from a point file: a piece of a series (a block, or the part of a block
/// between missing values).
///
/// ```
/// use splinefig::input::Curve;
/// let c = Curve::new(vec![[0.0, 0.0, 0.0], [1.0, 2.0, 0.0]], 2);
/// assert_eq!((c.lines.clone(), c.series), (vec![1, 2], 0));
/// assert!(!c.is_lone_point());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Curve {
    /// The name of its series, if the file names it.
    pub name: Option<String>,
    /// The points in file order, in data units; `z` is 0 for 2D curves (fitted as they
    /// are, they give a `Spline<Point3>`; [`Curve::points_2d`] gives the plane's points).
    pub points: Vec<[f64; 3]>,
    /// 2 or 3.
    pub dim: usize,
    /// Parameter values from the file's `t` column, when asked for.
    pub t: Option<Vec<f64>>,
    /// The text of the label column for every point, when asked for (`--labels COLUMN`).
    pub labels: Option<Vec<String>>,
    /// The 1-based source line of every point.
    pub lines: Vec<usize>,
    /// Index of its series in [`PointFile::series`](super::PointFile::series).
    pub series: usize,
    /// Its data set (0-based, as gnuplot's `index` counts).
    pub dataset: usize,
    /// Its block within the data set (0-based).
    pub block: usize,
}

impl Curve {
    /// A 2D or 3D curve of `points` on lines 1, 2, ..., in series 0.
    pub fn new(points: Vec<[f64; 3]>, dim: usize) -> Curve {
        Curve {
            lines: (1..=points.len()).collect(),
            points,
            dim,
            ..Curve::default()
        }
    }

    /// The points in the plane, for a 2D spline: `Spline::fit(&curve.points_2d()?, ..)`
    /// gives a `Spline<Point2>` (fitting [`Curve::points`], which are `[f64; 3]`, gives a
    /// `Spline<Point3>` with z = 0).
    ///
    /// ```
    /// use splinefig::{FitOptions, Point2, Spline};
    /// let file = splinefig::parse_points(b"x,y\n0,0\n1,1\n2,0\n", "arch.csv", &Default::default())?;
    /// let spline: Spline<Point2> = Spline::fit(&file.curves[0].points_2d()?, FitOptions::default())?;
    /// assert_eq!(spline.eval(1.0), Point2::new(1.0, 1.0));
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidOption`] for a 3D curve, whose z would
    /// be dropped: fit [`Curve::points`] for a 3D spline.
    pub fn points_2d(&self) -> Result<Vec<Point2>> {
        if self.dim == 3 {
            return Err(Error::InvalidOption(format!(
                "the curve{} on lines {}-{} is 3D: points_2d() would drop its z; fit curve.points for a 3D spline (Spline<Point3>)",
                self.name
                    .as_ref()
                    .map_or(String::new(), |n| format!(" \"{n}\"")),
                self.lines.first().copied().unwrap_or(0),
                self.lines.last().copied().unwrap_or(0),
            )));
        }
        Ok(self
            .points
            .iter()
            .map(|p| Point2::new(p[0], p[1]))
            .collect())
    }

    /// True when the curve is a lone point: one point, or points that all coincide.
    /// It has no segments; the renderer draws only its marker.
    pub fn is_lone_point(&self) -> bool {
        self.points.len() < 2 || self.points.iter().all(|p| *p == self.points[0])
    }
}

/// A series: what gets one colour and one legend entry.
///
/// ```
/// use splinefig::parse_points;
/// let file = parse_points(b"# name: left\n0 0\n1 1\n\n\n# name: right\n0 1\n1 0\n", "two.dat", &Default::default())?;
/// let names: Vec<_> = file.series.iter().map(|s| s.name.as_deref()).collect();
/// assert_eq!(names, [Some("left"), Some("right")]);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Series {
    /// From a `# name:` line, a header row opening a block, or the file's name line.
    pub name: Option<String>,
    /// The data set it starts in.
    pub dataset: usize,
}
