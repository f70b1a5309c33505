//! The data window, aspect, margins and 3D projection: the affine map from data units to
//! device pixels.

use crate::error::{Error, Result};
use crate::flatten::Affine;
use crate::spline::CubicSpline;
use crate::style::{Aspect, Style, View};

/// An orthographic projection: the image's right and up directions in data space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// Unit vector that points right on the image.
    pub right: [f64; 3],
    /// Unit vector that points up on the image.
    pub up: [f64; 3],
}

impl Viewport {
    /// The data window along the projection's right and up axes that the plot area shows:
    /// `([left, right], [bottom, top])` in data units.
    pub fn window(&self) -> ([f64; 2], [f64; 2]) {
        self.window_of(self.plot)
    }

    /// The data window shown by the pixel rectangle `[left, top, right, bottom]`.
    pub fn window_of(&self, rect: [f64; 4]) -> ([f64; 2], [f64; 2]) {
        let sx = norm(self.transform.linear[0]);
        let sy = norm(self.transform.linear[1]);
        let (tx, ty) = (self.transform.translation[0], self.transform.translation[1]);
        (
            [(rect[0] - tx) / sx, (rect[2] - tx) / sx],
            [(ty - rect[3]) / sy, (ty - rect[1]) / sy],
        )
    }

    /// Pixel column of data value `v` along the right axis.
    pub fn x_px(&self, v: f64) -> f64 {
        self.transform.translation[0] + norm(self.transform.linear[0]) * v
    }

    /// Pixel row of data value `v` along the up axis.
    pub fn y_px(&self, v: f64) -> f64 {
        self.transform.translation[1] - norm(self.transform.linear[1]) * v
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

impl Projection {
    /// The projection of a view. For [`View::Angles`], the camera looks from direction
    /// `(cos E cos A, cos E sin A, sin E)` at the origin: right is `(-sin A, cos A, 0)` and
    /// up is `(-sin E cos A, -sin E sin A, cos E)`.
    pub fn of(view: View) -> Projection {
        match view {
            View::Xy => Projection {
                right: [1.0, 0.0, 0.0],
                up: [0.0, 1.0, 0.0],
            },
            View::Xz => Projection {
                right: [1.0, 0.0, 0.0],
                up: [0.0, 0.0, 1.0],
            },
            View::Yz => Projection {
                right: [0.0, 1.0, 0.0],
                up: [0.0, 0.0, 1.0],
            },
            View::Iso => Projection::of(View::Angles {
                azimuth: 45.0,
                elevation: (1.0 / 2f64.sqrt()).atan().to_degrees(),
            }),
            View::Angles { azimuth, elevation } => {
                let (sa, ca) = azimuth.to_radians().sin_cos();
                let (se, ce) = elevation.to_radians().sin_cos();
                Projection {
                    right: [-sa, ca, 0.0],
                    up: [-se * ca, -se * sa, ce],
                }
            }
        }
    }
}

/// Where the data goes in the image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// Data units -> device pixels (x right, y down; the third row is zero).
    pub transform: Affine,
    /// The plot area `[left, top, right, bottom]` in pixels (inside the margins).
    pub plot: [f64; 4],
    /// True when `--xlim`/`--ylim` fixed the window: what falls outside is clipped.
    pub clipped: bool,
}

/// The viewport for `splines`: their exact extent along the projection's axes (extrema
/// of every cubic, so overshoot between control points is inside), or the fixed window
/// of the style, mapped into the plot area, centred, with equal scales unless
/// [`Aspect::Fill`], and y up.
pub fn viewport(splines: &[&CubicSpline], dim: usize, style: &Style) -> Result<Viewport> {
    let m = style.margin;
    let plot = [
        m,
        m,
        f64::from(style.width) - m,
        f64::from(style.height) - m,
    ];
    viewport_in(splines, dim, style, plot)
}

/// The projection the style selects for data of dimension `dim`.
pub fn projection(style: &Style, dim: usize) -> (View, Projection) {
    let view = style
        .view
        .unwrap_or(if dim == 3 { View::Iso } else { View::Xy });
    (view, Projection::of(view))
}

/// [`viewport`] into a given plot area `[left, top, right, bottom]` (pixels).
pub fn viewport_in(
    splines: &[&CubicSpline],
    dim: usize,
    style: &Style,
    plot: [f64; 4],
) -> Result<Viewport> {
    let view = style
        .view
        .unwrap_or(if dim == 3 { View::Iso } else { View::Xy });
    let proj = Projection::of(view);
    // Both axes' exact extents in one pass over each spline's segments.
    let (x, y) = match (style.xlim, style.ylim) {
        (Some([a, b]), Some([c, d])) => ((a, b), (c, d)),
        (xlim, ylim) => {
            let mut e = [(f64::INFINITY, f64::NEG_INFINITY); 2];
            for s in splines {
                let r = s.ranges_along([proj.right, proj.up]);
                for k in 0..2 {
                    e[k] = (e[k].0.min(r[k].0), e[k].1.max(r[k].1));
                }
            }
            (
                xlim.map_or(e[0], |[a, b]| (a, b)),
                ylim.map_or(e[1], |[c, d]| (c, d)),
            )
        }
    };
    if !(x.0.is_finite() && x.1.is_finite() && y.0.is_finite() && y.1.is_finite()) {
        return Err(Error::InvalidOption(
            "nothing to draw: no curve has a point".into(),
        ));
    }
    let (pw, ph) = (plot[2] - plot[0], plot[3] - plot[1]);
    if !(pw > 1.0 && ph > 1.0) {
        return Err(Error::InvalidOption(format!(
            "no room left for the plot in a {}x{} image (margins and labels take it all)",
            style.width, style.height
        )));
    }
    let (mut w, mut h) = (x.1 - x.0, y.1 - y.0);
    // A degenerate extent (all points on a vertical or horizontal line, or one point) is
    // given the other's span, or 1 data unit.
    if w <= 0.0 && h <= 0.0 {
        w = 1.0;
        h = 1.0;
    } else if w <= 0.0 {
        w = h;
    } else if h <= 0.0 {
        h = w;
    }
    let (sx, sy) = match style.aspect {
        Aspect::Equal => {
            let s = (pw / w).min(ph / h);
            (s, s)
        }
        Aspect::Fill => (pw / w, ph / h),
    };
    let (xc, yc) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
    let (cx, cy) = (plot[0] + 0.5 * pw, plot[1] + 0.5 * ph);
    let transform = Affine {
        linear: [
            proj.right.map(|v| v * sx),
            proj.up.map(|v| -v * sy),
            [0.0; 3],
        ],
        translation: [cx - xc * sx, cy + yc * sy, 0.0],
    };
    Ok(Viewport {
        transform,
        plot,
        clipped: style.xlim.is_some() || style.ylim.is_some(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spline::FitOptions;

    #[test]
    fn iso_view_is_the_classic_isometric_projection() {
        let p = Projection::of(View::Iso);
        let s = 1.0 / 2f64.sqrt();
        for (a, b) in p.right.iter().zip([-s, s, 0.0]) {
            assert!((a - b).abs() < 1e-12);
        }
        // The three axes project to equal lengths.
        let len = |k: usize| p.right[k].hypot(p.up[k]);
        assert!((len(0) - len(1)).abs() < 1e-12 && (len(1) - len(2)).abs() < 1e-12);
    }

    #[test]
    fn the_whole_curve_fits_inside_the_margins_centred() {
        let pts = [[0.0, 0.0, 0.0], [10.0, 5.0, 0.0], [20.0, 0.0, 0.0]];
        let s = CubicSpline::fit(&pts, 2, vec![0.0, 1.0, 2.0], FitOptions::default()).unwrap();
        let style = Style {
            width: 400,
            height: 300,
            margin: 20.0,
            ..Style::default()
        };
        let v = viewport(&[&s], 2, &style).unwrap();
        let (lo, hi) = (
            v.transform.apply([0.0, 0.0, 0.0]),
            v.transform.apply([20.0, 0.0, 0.0]),
        );
        assert!((lo[0] - 20.0).abs() < 1e-9 && (hi[0] - 380.0).abs() < 1e-9);
        // y up: the top of the curve is above its bottom, and the box is centred vertically.
        let top = s.range_along([0.0, 1.0, 0.0]).1;
        let (ytop, ybot) = (v.transform.apply([10.0, top, 0.0])[1], lo[1]);
        assert!(ytop < ybot);
        assert!(((ytop + ybot) / 2.0 - 150.0).abs() < 1e-9);
    }
}
