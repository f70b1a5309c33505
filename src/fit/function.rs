//! Curves y(x): knots at the x values (`--param x`), the end condition on y (and z) only.
//!
//! With `t_i = x_i` the x coordinate is the identity: its spline is fitted through the
//! constant 0 (whose second derivatives are 0 under every end condition) and its values are
//! then set to the knots, so `x(t) = t` exactly and y(t) is the function spline y(x) that
//! `scipy.interpolate.CubicSpline(x, y, bc_type=...)` builds:
//!
//! - natural and not-a-knot: on y (and z) as for any curve;
//! - clamped: a tangent `X,Y[,Z]` gives the slopes `dy/dx = Y / X` (and `dz/dx = Z / X`),
//!   so `1,SLOPE` (or `SLOPE` alone on the command line) is the usual way to write it;
//! - periodic: y (and z) must end where they start (x cannot: it increases); no closing
//!   segment is added, the period is `x_N - x_0`.

use crate::error::{Error, Result};
use crate::input::Curve;
use crate::spline::{CubicSpline, EndCondition, FitOptions, try_vec};

/// The spline y(x) (and z(x)) of `curve`, its knots the x values; with the source line of
/// every knot (all points are kept).
pub(super) fn fit_function(
    curve: &Curve,
    source_name: &str,
    options: FitOptions,
) -> Result<CubicSpline> {
    function_spline(&curve.points, &curve.lines, curve.dim, source_name, options)
}

/// [`fit_function`] of `points` (`dim` coordinates, on source `lines`).
pub(super) fn function_spline(
    points: &[[f64; 3]],
    lines: &[usize],
    dim: usize,
    source_name: &str,
    options: FitOptions,
) -> Result<CubicSpline> {
    let first_line = lines.first().copied().unwrap_or(0);
    let oom = |_| super::curve::out_of_memory(source_name, first_line, points.len());
    let mut knots: Vec<f64> = try_vec(points.len()).map_err(oom)?;
    knots.extend(points.iter().map(|p| p[0]));
    if let Some(i) = super::curve::first_not_increasing(&knots) {
        return Err(Error::Parse {
            source_name: source_name.to_string(),
            line: lines[i],
            column: None,
            message: format!(
                "--param x needs x to increase strictly, but x = {} follows x = {} (line {}); \
                 a curve that turns back is drawn with a parametric --param (uniform, chord, centripetal)",
                crate::util::numfmt::fmt_sig6(knots[i]),
                crate::util::numfmt::fmt_sig6(knots[i - 1]),
                lines[i - 1]
            ),
        });
    }
    let mut end_condition = options.end_condition;
    match &mut end_condition {
        EndCondition::Clamped { start, end } => {
            for (flag, v) in [("--start-tangent", start), ("--end-tangent", end)] {
                if v[0] == 0.0 {
                    return Err(Error::InvalidOption(format!(
                        "{source_name}:{first_line}: with --param x, {flag} X,Y gives the slope dy/dx = Y/X, so X cannot be 0 (give 1,SLOPE)"
                    )));
                }
                *v = [0.0, v[1] / v[0], v[2] / v[0]];
            }
        }
        EndCondition::Periodic => {
            let (first, last) = (points[0], points[points.len() - 1]);
            let size = crate::spline::curve_size(points).max(f64::MIN_POSITIVE);
            if let Some(k) = (1..dim).find(|&k| (last[k] - first[k]).abs() > 1e-12 * size) {
                return Err(Error::Numeric {
                    source_name: source_name.to_string(),
                    line: lines[lines.len() - 1],
                    message: format!(
                        "--param x with --bc periodic needs {n} to end where it starts ({n} = {} on line {first_line}, {} here): the period is x's range",
                        crate::util::numfmt::fmt_sig6(first[k]),
                        crate::util::numfmt::fmt_sig6(last[k]),
                        n = ["x", "y", "z"][k],
                    ),
                });
            }
        }
        EndCondition::Natural | EndCondition::NotAKnot => {}
    }
    let mut flat = try_vec(points.len()).map_err(oom)?;
    flat.extend(points.iter().map(|p| [0.0, p[1], p[2]]));
    if end_condition == EndCondition::Periodic {
        // The last point repeats the first exactly, as the periodic system takes it.
        let n = flat.len() - 1;
        flat[n] = flat[0];
    }
    let fit_error = |f| super::curve::fit_error(f, source_name, first_line, flat.len());
    let options_used = FitOptions {
        end_condition,
        ..options
    };
    if end_condition == EndCondition::Natural {
        // The fused two-pass path, with the x values as the knots.
        let mut s = CubicSpline::lone_point([0.0; 3], dim, 0.0, options_used);
        if s.fit_natural_fused(
            &flat,
            dim,
            crate::spline::Parameterization::Column,
            Some(&knots),
        )
        .map_err(fit_error)?
        {
            return Ok(s.into_function_of_x(options));
        }
    }
    let fitted = CubicSpline::fit(&flat, dim, knots, options_used).map_err(fit_error)?;
    Ok(fitted.into_function_of_x(options))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spline::Parameterization;

    fn curve(points: &[[f64; 2]]) -> Curve {
        Curve::new(points.iter().map(|p| [p[0], p[1], 0.0]).collect(), 2)
    }

    fn opts(end_condition: EndCondition) -> FitOptions {
        FitOptions {
            parameterization: Parameterization::X,
            end_condition,
            ..FitOptions::default()
        }
    }

    /// y = x^3 on uneven x: a clamped spline with the exact end slopes, and a not-a-knot
    /// one, reproduce a cubic exactly (both conditions hold for it); x(t) = t everywhere.
    #[test]
    fn cubics_are_reproduced_and_x_is_the_parameter() {
        let xs = [-1.0, -0.3, 0.2, 0.9, 1.5, 2.0];
        let c = curve(&xs.map(|x| [x, x * x * x]));
        let clamped = EndCondition::Clamped {
            start: [1.0, 3.0, f64::NAN],
            end: [2.0, 24.0, f64::NAN], // X = 2: the slope is 24 / 2 = 12 = 3 * 2^2
        };
        for bc in [clamped, EndCondition::NotAKnot] {
            let s = fit_function(&c, "cubic.dat", opts(bc)).unwrap();
            assert_eq!(s.options().parameterization, Parameterization::X);
            for i in 0..=100 {
                let t = -1.0 + 3.0 * f64::from(i) / 100.0;
                let p = s.eval(t);
                assert!((p[0] - t).abs() < 1e-14, "x({t}) = {}", p[0]);
                assert!(
                    (p[1] - t * t * t).abs() < 1e-12,
                    "{bc:?}: y({t}) = {}",
                    p[1]
                );
            }
        }
    }

    /// Periodic: y(x) is C2 across the seam; y's ends must agree; x must increase.
    #[test]
    fn periodic_and_refusals() {
        let xs: Vec<f64> = (0..=8)
            .map(|i| f64::from(i) * 0.25 * std::f64::consts::PI)
            .collect();
        let c = curve(&xs.iter().map(|&x| [x, x.sin()]).collect::<Vec<_>>());
        let s = fit_function(&c, "sin.dat", opts(EndCondition::Periodic)).unwrap();
        let (a, b) = (xs[0], xs[8]);
        let (d0, d1) = (s.deriv(a), s.deriv(b));
        assert!((d0[1] - d1[1]).abs() < 1e-12 && (s.deriv2(a)[1] - s.deriv2(b)[1]).abs() < 1e-12);
        assert_eq!(s.segment_count(), 8);
        let bad = curve(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]]);
        let e = fit_function(&bad, "bad.dat", opts(EndCondition::Periodic)).unwrap_err();
        assert!(
            e.to_string().contains("needs y to end where it starts"),
            "{e}"
        );
        let back = curve(&[[0.0, 0.0], [1.0, 1.0], [0.5, 0.0]]);
        let e = fit_function(&back, "back.dat", opts(EndCondition::Natural)).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("back.dat:3: --param x needs x to increase strictly"),
            "{e}"
        );
    }
}
