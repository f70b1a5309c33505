//! Parameterizations (points -> knots) and end conditions (the first and last rows of the system).

/// How the parameter values `t_i` of the points are chosen.
///
/// None is normalised to [0, 1]: `t_0 = 0` and the knots keep their natural scale
/// (point index, data units of length, or the file's own values).
///
/// ```
/// use splinefig::{FitOptions, Parameterization, Spline};
///
/// let pts = [[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]];
/// let chord = FitOptions { parameterization: Parameterization::ChordLength, ..Default::default() };
/// assert_eq!(Spline::fit(&pts, chord)?.knots(), &[0.0, 5.0, 6.0]);
/// let centripetal = FitOptions { parameterization: Parameterization::Centripetal, ..Default::default() };
/// assert_eq!(Spline::fit(&pts, centripetal)?.knots()[2], 5f64.sqrt() + 1.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Parameterization {
    /// `t_i = i`, the reference article's choice. Every `h_i = 1`.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "t_i = i (the article's choice)"))]
    Uniform,
    /// `t_i = t_{i-1} + |P_i - P_{i-1}|`: parameter proportional to chord length, so the
    /// parametric speed is close to constant on evenly curved data.
    #[cfg_attr(
        feature = "cli",
        value(name = "chord", help = "t_i = t_{i-1} + |P_i - P_{i-1}|")
    )]
    ChordLength,
    /// `t_i = t_{i-1} + |P_i - P_{i-1}|^(1/2)` (Lee 1989): avoids cusps, self-intersections
    /// and overshoot on unevenly spaced points (Yuksel, Schaefer and Keyser 2011).
    #[cfg_attr(feature = "cli", value(help = "t_i = t_{i-1} + |P_i - P_{i-1}|^0.5"))]
    Centripetal,
    /// `t_i` from the point file's `t` column; must increase strictly.
    #[cfg_attr(feature = "cli", value(help = "t from the column named t"))]
    Column,
    /// `t_i = x_i`: y (and z) as a function of x, the curve `CubicSpline(x, y)` of scipy
    /// draws. The x values must increase strictly; then `x(t) = t` exactly and the end
    /// condition applies to y (and z) only ([`crate::fit::fit_curve`] does this).
    #[cfg_attr(
        feature = "cli",
        value(help = "t_i = x_i: y as a function of x (x must increase strictly)")
    )]
    X,
}

/// The names of the command line and Python (`uniform`, `chord`, `centripetal`, `column`,
/// `x`), any case, and `chord-length` / `chord_length` / `chordlength` as the Rust name
/// reads.
///
/// ```
/// use splinefig::Parameterization;
/// assert_eq!("chord".parse(), Ok(Parameterization::ChordLength));
/// assert_eq!("ChordLength".parse(), Ok(Parameterization::ChordLength));
/// assert_eq!("centripetal".parse(), Ok(Parameterization::Centripetal));
/// assert!("chordal".parse::<Parameterization>().unwrap_err().contains("uniform, chord"));
/// ```
impl std::str::FromStr for Parameterization {
    type Err = String;

    fn from_str(s: &str) -> Result<Parameterization, String> {
        let key: String = s
            .trim()
            .chars()
            .filter(|c| !matches!(c, '-' | '_' | ' '))
            .map(|c| c.to_ascii_lowercase())
            .collect();
        match key.as_str() {
            "uniform" => Ok(Parameterization::Uniform),
            "chord" | "chordlength" => Ok(Parameterization::ChordLength),
            "centripetal" => Ok(Parameterization::Centripetal),
            "column" => Ok(Parameterization::Column),
            "x" => Ok(Parameterization::X),
            _ => Err(format!(
                "\"{}\" is not a parameterization: expected uniform, chord, centripetal, column or x",
                s.trim()
            )),
        }
    }
}

impl Parameterization {
    /// The name used on the command line and in JSON (`uniform`, `chord`, `centripetal`,
    /// `column`, `x`).
    pub fn name(self) -> &'static str {
        match self {
            Parameterization::Uniform => "uniform",
            Parameterization::ChordLength => "chord",
            Parameterization::Centripetal => "centripetal",
            Parameterization::Column => "column",
            Parameterization::X => "x",
        }
    }

    /// True when coincident consecutive points would give a zero-length parameter step.
    pub fn needs_distinct_points(self) -> bool {
        matches!(
            self,
            Parameterization::ChordLength | Parameterization::Centripetal
        )
    }

    /// The parameter step between two consecutive points.
    pub(crate) fn step(self, p: &[f64; 3], q: &[f64; 3]) -> f64 {
        match self {
            Parameterization::Uniform | Parameterization::Column | Parameterization::X => 1.0,
            Parameterization::ChordLength => distance(p, q),
            Parameterization::Centripetal => distance(p, q).sqrt(),
        }
    }
}

/// What the spline does at its two ends.
///
/// ```
/// use splinefig::{EndCondition, FitOptions, Spline};
///
/// let clamped = FitOptions {
///     end_condition: EndCondition::Clamped { start: [1.0, 0.0, f64::NAN], end: [1.0, 0.0, f64::NAN] },
///     ..Default::default()
/// };
/// let s = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], clamped)?;
/// assert!((s.deriv(0.0).x - 1.0).abs() < 1e-12 && s.deriv(0.0).y.abs() < 1e-12);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum EndCondition {
    /// `S''(t_0) = S''(t_N) = 0` (the article's choice): the curve leaves its ends straight.
    #[default]
    Natural,
    /// The third derivative is continuous at `t_1` and `t_{N-1}`: the first two and the last
    /// two segments are one cubic each. With 3 points the result is the one parabola through them.
    NotAKnot,
    /// Given end tangents `dP/dt` at `t_0` and `t_N` (in data units per unit of t).
    ///
    /// A z component of NaN means "not given": [`crate::fit::fit_curve`] refuses it for a 3D
    /// curve, and refuses a non-zero z for a 2D one, so that no component is silently ignored.
    Clamped {
        /// `dP/dt` at the first point.
        start: [f64; 3],
        /// `dP/dt` at the last point.
        end: [f64; 3],
    },
    /// A closed curve, C2 everywhere including where it joins itself. The closing segment
    /// from the last point back to the first is added unless the last point repeats the first.
    Periodic,
}

impl EndCondition {
    /// The name used on the command line and in JSON (`natural`, `not-a-knot`, `clamped`, `periodic`).
    pub fn name(&self) -> &'static str {
        match self {
            EndCondition::Natural => "natural",
            EndCondition::NotAKnot => "not-a-knot",
            EndCondition::Clamped { .. } => "clamped",
            EndCondition::Periodic => "periodic",
        }
    }
}

/// Euclidean distance, computed on differences (no loss for survey-scale coordinates).
/// Inputs are bounded by [`crate::input::MAX_ABS_VALUE`], so the squares cannot overflow.
pub(crate) fn distance(p: &[f64; 3], q: &[f64; 3]) -> f64 {
    let dx = q[0] - p[0];
    let dy = q[1] - p[1];
    let dz = q[2] - p[2];
    (dx * dx + dy * dy + dz * dz).sqrt()
}

/// True when `knots` are what `param` gives for `points` (any first knot, steps within
/// 1e-9 of the knots' span); `Column` accepts any knots.
pub(crate) fn knots_follow(param: Parameterization, points: &[[f64; 3]], knots: &[f64]) -> bool {
    let (Some(first), Some(last)) = (knots.first(), knots.last()) else {
        return true;
    };
    let span = (last - first).abs().max(f64::MIN_POSITIVE);
    let step = |i: usize| -> Option<f64> {
        match param {
            Parameterization::Uniform => Some(1.0),
            Parameterization::ChordLength => Some(distance(&points[i], &points[i + 1])),
            Parameterization::Centripetal => Some(distance(&points[i], &points[i + 1]).sqrt()),
            Parameterization::Column => None,
            Parameterization::X => Some(points[i + 1][0] - points[i][0]),
        }
    };
    let mut t = *first;
    for i in 0..knots.len().saturating_sub(1) {
        let Some(h) = step(i) else { return true };
        t += h;
        if ((t - knots[i + 1]) / span).abs() > 1e-9 {
            return false;
        }
    }
    true
}

/// Consecutive points closer than this fraction of the curve's size (the largest side of
/// its bounding box) are merged for chord-length and centripetal knots: a step that short
/// is rounding noise, and its direction would bend the curve into a hook.
pub const NEAR_DUPLICATE: f64 = 1e-9;

/// The largest side of the points' bounding box.
pub(crate) fn curve_size(points: &[[f64; 3]]) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max)
}
