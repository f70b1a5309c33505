//! The data window, aspect, margins and 3D projection: the affine map from data units to
//! device pixels.

use crate::error::{Error, Result};
use crate::flatten::Affine;
use crate::spline::CubicSpline;

/// How an axis maps data to the page.
///
/// ```
/// use splinefig::view::Scale;
/// assert_eq!(Scale::default(), Scale::Linear);
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Scale {
    /// Equal steps of data are equal steps on the page.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "Linear"))]
    Linear,
    /// Base-10 logarithmic: equal ratios are equal steps; data must be positive.
    #[cfg_attr(feature = "cli", value(help = "Base-10 logarithmic"))]
    Log,
}

/// How the data is projected onto the image plane.
///
/// ```
/// use splinefig::view::{View, flat_axes};
/// assert_eq!(flat_axes(View::Xz), Some((0, 2)));
/// assert_eq!(flat_axes(View::Iso), None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum View {
    /// x right, y up (the default for 2D data).
    Xy,
    /// x right, z up.
    Xz,
    /// y right, z up.
    Yz,
    /// Isometric: azimuth 45 degrees, elevation atan(1/sqrt 2) = 35.26 degrees (the
    /// default for 3D data).
    Iso,
    /// Orthographic from azimuth and elevation in degrees (azimuth from +x towards +y,
    /// elevation above the xy plane).
    Angles {
        /// Degrees.
        azimuth: f64,
        /// Degrees.
        elevation: f64,
    },
}

/// How the data window maps to the plot area.
///
/// ```
/// use splinefig::Style;
/// use splinefig::view::Aspect;
/// assert_eq!(Style::default().view.aspect, Aspect::Auto);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aspect {
    /// [`Aspect::Equal`] when the equal-scale plot fills at least half of the plot area's
    /// width and height, else [`Aspect::Fill`] (the default; 3D projections are always
    /// equal).
    Auto,
    /// One data unit is as long on both axes: circles stay round.
    Equal,
    /// Each axis stretched to fill the plot area.
    Fill,
}

/// An orthographic projection: the image's right and up directions in data space.
///
/// ```
/// use splinefig::view::{Projection, View};
/// let p = Projection::of(View::Xy);
/// assert_eq!((p.right, p.up), ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]));
/// ```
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
        let [sx, sy] = self.scales();
        let (tx, ty) = (self.transform.translation[0], self.transform.translation[1]);
        (
            [(rect[0] - tx) / sx, (rect[2] - tx) / sx],
            [(ty - rect[3]) / sy, (ty - rect[1]) / sy],
        )
    }

    /// Pixel column of data value `v` along the right axis.
    pub fn x_px(&self, v: f64) -> f64 {
        self.transform.translation[0] + self.scales()[0] * v
    }

    /// Pixel row of data value `v` along the up axis.
    pub fn y_px(&self, v: f64) -> f64 {
        self.transform.translation[1] - self.scales()[1] * v
    }

    /// Pixels per axis unit along the right and up axes, negative on a reversed axis.
    fn scales(&self) -> [f64; 2] {
        let sign = |r: bool| if r { -1.0 } else { 1.0 };
        [
            sign(self.reversed[0]) * norm(self.transform.linear[0]),
            sign(self.reversed[1]) * norm(self.transform.linear[1]),
        ]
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
///
/// ```
/// use splinefig::{Style, prelude::*};
/// use splinefig::view::viewport;
/// let s = Spline::fit([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let v = viewport(&[s.as_inner()], 2, &Style::default().view)?;
/// let [left, top, right, bottom] = v.plot;
/// assert!(left < right && top < bottom);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    /// Axis coordinates -> device pixels (x right, y down; the third row is zero). On
    /// linear axes the axis coordinates are the data themselves, so this maps data units to
    /// pixels; on a log axis the coordinate is log10 of the value (see [`Viewport::map`]).
    pub transform: Affine,
    /// The plot area `[left, top, right, bottom]` in pixels (inside the margins).
    pub plot: [f64; 4],
    /// True when `--xlim`/`--ylim` fixed the window: what falls outside is clipped.
    pub clipped: bool,
    /// Log scale on the horizontal and the vertical axis.
    pub log: [bool; 2],
    /// The splines' values on a log axis are log10 of the data already
    /// ([`ViewOptions::fitted_log`]): nothing more is taken of them.
    pub prelogged: [bool; 2],
    /// The projection (the image's right and up directions in data space).
    pub projection: Projection,
    /// One data unit is as long on both axes (`--aspect equal`, or `auto` where equal
    /// scales fill the plot well enough).
    pub equal_scales: bool,
    /// A 3D view's scale of x, y and z before the projection ([`ViewOptions::box_aspect`]):
    /// the data point `p` is drawn where `[p.x * s.x, p.y * s.y, p.z * s.z]` projects. All 1
    /// for flat views and for `--aspect equal`.
    pub box_scale: [f64; 3],
    /// The horizontal and vertical axis run reversed: values fall to the right or upwards
    /// ([`ViewOptions::reversed`]). [`Viewport::window`] then gives the larger bound first.
    pub reversed: [bool; 2],
}

/// What the geometry of a figure depends on: its size, margins, projection, aspect,
/// window and scales, in pixels and data units: the geometric part of a figure's style
/// ([`Style::view`](crate::Style::view)), which the view stage takes alone.
///
/// ```
/// use splinefig::{Style, view::ViewOptions};
/// let style = Style { view: ViewOptions { width: 800, height: 600, ..Default::default() }, ..Default::default() };
/// assert_eq!((style.view.width, style.view.height), (800, 600));
/// assert_eq!(ViewOptions::default(), Style::default().view); // one set of defaults
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewOptions {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Empty border, pixels.
    pub margin: f64,
    /// Projection; `None` for xy (2D data) or iso (3D data).
    pub projection: Option<View>,
    /// Axis scales.
    pub aspect: Aspect,
    /// Fixed window along the horizontal axis, data units.
    pub xlim: Option<[f64; 2]>,
    /// Fixed window along the vertical axis, data units.
    pub ylim: Option<[f64; 2]>,
    /// Scale of the horizontal axis.
    pub xscale: Scale,
    /// Scale of the vertical axis.
    pub yscale: Scale,
    /// The splines' values along the horizontal and vertical axis are log10 of the data
    /// already (fitted in a log axis' space): they are drawn linearly in axis coordinates.
    pub fitted_log: [bool; 2],
    /// The proportions of a 3D view's axis box, x : y : z (`--box-aspect`, 4:4:3 by
    /// default, matplotlib's): each axis is scaled so that the data's extent along it is
    /// this long, unless [`Aspect::Equal`] keeps one scale for x, y and z.
    pub box_aspect: [f64; 3],
    /// The empty margin inside the frame around the data, as a fraction of the data's span
    /// on each side (`--data-margin`, 5 % by default as matplotlib's `axes.xmargin`; in
    /// log10 on a log axis). Only on an axis whose window is automatic; the layout applies
    /// it when it draws axes on a flat view, so curves and markers never touch the frame.
    pub data_margin: f64,
    /// Draw the horizontal and vertical axis reversed (`--invert-x`, `--invert-y`): on an
    /// automatic window, and on a given one whose bounds are increasing. A window given
    /// with its larger bound first (`--xlim 0,-60`) is drawn reversed without it (both
    /// reverse it twice). Flat views only.
    pub reversed: [bool; 2],
    /// The plot area `[left, top, right, bottom]`, pixels, when it is fixed: the frame
    /// goes there instead of where the labels around it leave room (the panels of a
    /// figure, whose frames line up in rows and columns). `None`: the layout fits it.
    pub plot: Option<[f64; 4]>,
    /// The largest tick-label size, pixels per em, when it is capped: the layout starts
    /// from the smaller of this and the style's size (and may still go smaller on a short
    /// axis). The panels of a figure share one size this way. `None`: the style's size.
    pub tick_font_max: Option<f64>,
    /// Room kept clear on each side of the title, pixels: the title wraps (or shrinks)
    /// within the width less twice this (a panel's letter sits at its top left). 0 by
    /// default.
    pub title_inset: f64,
}

impl Default for ViewOptions {
    /// 1600 x 1200 pixels, a margin of 32/3 pixels (8 pt at 96 dpi), the data's own
    /// projection and window, linear scales.
    fn default() -> ViewOptions {
        ViewOptions {
            width: 1600,
            height: 1200,
            margin: 32.0 / 3.0,
            projection: None,
            aspect: Aspect::Auto,
            xlim: None,
            ylim: None,
            xscale: Scale::Linear,
            yscale: Scale::Linear,
            fitted_log: [false, false],
            box_aspect: DEFAULT_BOX_ASPECT,
            data_margin: DEFAULT_DATA_MARGIN,
            reversed: [false, false],
            plot: None,
            tick_font_max: None,
            title_inset: 0.0,
        }
    }
}

/// The default data margin inside the frame: 5 % of the span on each side.
pub const DEFAULT_DATA_MARGIN: f64 = 0.05;

/// The default proportions of a 3D axis box, x : y : z (matplotlib's).
pub const DEFAULT_BOX_ASPECT: [f64; 3] = [4.0, 4.0, 3.0];

impl Viewport {
    /// Pixels of data point `p`: the projection, the log of a log axis, the transform.
    /// `None` where a log axis meets a value that is not positive.
    pub fn map(&self, p: [f64; 3]) -> Option<[f64; 2]> {
        if self.is_linear() {
            let q = self.transform.apply(p);
            return Some([q[0], q[1]]);
        }
        let a = self.axis_coords(p)?;
        let q = self.transform.apply([a[0], a[1], 0.0]);
        Some([q[0], q[1]])
    }

    /// The axis coordinates of `p` (log10 on a log axis).
    fn axis_coords(&self, p: [f64; 3]) -> Option<[f64; 2]> {
        let dot = |v: [f64; 3]| v[0] * p[0] + v[1] * p[1] + v[2] * p[2];
        let f = |v: f64, log: bool| {
            if !log {
                Some(v)
            } else if v > 0.0 {
                Some(v.log10())
            } else {
                None
            }
        };
        Some([
            f(
                dot(self.projection.right),
                self.log[0] && !self.prelogged[0],
            )?,
            f(dot(self.projection.up), self.log[1] && !self.prelogged[1])?,
        ])
    }

    /// True when [`Viewport::transform`] maps the splines' values to pixels: both axes are
    /// linear, or a log axis' splines were fitted in its space (their values are its
    /// coordinates already).
    pub fn is_linear(&self) -> bool {
        (0..2).all(|k| !self.log[k] || self.prelogged[k])
    }
}

/// The coordinates (0 x, 1 y, 2 z) shown along the horizontal and vertical axis of a flat
/// view; `None` for a projected 3D view.
///
/// ```
/// use splinefig::view::{View, flat_axes};
/// assert_eq!(flat_axes(View::Yz), Some((1, 2)));
/// ```
pub fn flat_axes(view: View) -> Option<(usize, usize)> {
    match view {
        View::Xy => Some((0, 1)),
        View::Xz => Some((0, 2)),
        View::Yz => Some((1, 2)),
        _ => None,
    }
}

/// The viewport for `splines`: their exact extent along the projection's axes (extrema
/// of every cubic, so overshoot between control points is inside), or the fixed window
/// of the options, mapped into the plot area, centred, with equal scales unless
/// [`Aspect::Fill`] or a log axis, and y up.
///
/// ```
/// use splinefig::{Style, prelude::*};
/// use splinefig::view::viewport;
/// let s = Spline::fit([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let v = viewport(&[s.as_inner()], 2, &Style::default().view)?;
/// // The data's left end maps to the plot area's left edge or inside it.
/// let p = v.map([0.0, 0.0, 0.0]).expect("a linear view maps every point");
/// assert!(p[0] >= v.plot[0] - 1e-9);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn viewport(splines: &[&CubicSpline], dim: usize, opts: &ViewOptions) -> Result<Viewport> {
    let m = opts.margin;
    let plot = [m, m, f64::from(opts.width) - m, f64::from(opts.height) - m];
    viewport_in(splines, dim, opts, plot, &[])
}

/// The view and projection selected for data of dimension `dim`.
///
/// ```
/// use splinefig::view::{View, projection};
/// assert_eq!(projection(None, 3).0, View::Iso);
/// assert_eq!(projection(None, 2).0, View::Xy);
/// ```
pub fn projection(view: Option<View>, dim: usize) -> (View, Projection) {
    let view = view.unwrap_or(if dim == 3 { View::Iso } else { View::Xy });
    (view, Projection::of(view))
}

/// [`viewport`] into a given plot area `[left, top, right, bottom]` (pixels), the extent
/// also holding the data points `extra` (a 3D axis box, say).
///
/// ```
/// use splinefig::{Style, prelude::*};
/// use splinefig::view::viewport_in;
/// let s = Spline::fit([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let plot = [10.0, 10.0, 210.0, 110.0];
/// let v = viewport_in(&[s.as_inner()], 2, &Style::default().view, plot, &[])?;
/// assert_eq!(v.plot, plot);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn viewport_in(
    splines: &[&CubicSpline],
    dim: usize,
    opts: &ViewOptions,
    plot: [f64; 4],
    extra: &[[f64; 3]],
) -> Result<Viewport> {
    viewport_in_cached(splines, dim, opts, plot, extra, &mut None)
}

/// [`viewport_in`] keeping the data's extents in `cache` for the next call with the same
/// splines, options and `extra` (a layout tries several plot areas; the extents of a long
/// curve are a pass over all its segments).
pub(crate) fn viewport_in_cached(
    splines: &[&CubicSpline],
    dim: usize,
    opts: &ViewOptions,
    plot: [f64; 4],
    extra: &[[f64; 3]],
    cache: &mut Option<ViewCache>,
) -> Result<Viewport> {
    let (view, proj) = projection(opts.projection, dim);
    let plane = matches!(view, View::Xy | View::Xz | View::Yz);
    let boxed = !plane && opts.aspect != Aspect::Equal;
    let log = [opts.xscale == Scale::Log, opts.yscale == Scale::Log];
    if log != [false, false] && !plane {
        return Err(Error::InvalidOption(
            "--xscale log and --yscale log need a flat view (xy, xz or yz), not a 3D projection"
                .into(),
        ));
    }
    let axis_names = match view {
        View::Xz => ["x", "z"],
        View::Yz => ["y", "z"],
        _ => ["x", "y"],
    };
    // Both axes' exact extents in one pass over each spline's segments.
    let need_extent = boxed || opts.xlim.is_none() || opts.ylim.is_none() || log != [false, false];
    let (e, box_scale) = if need_extent {
        *cache.get_or_insert_with(|| {
            let scale = if boxed {
                box_scale(splines, extra, opts.box_aspect)
            } else {
                [1.0; 3]
            };
            (extents(splines, extra, scaled(proj, scale)), scale)
        })
    } else {
        ([(f64::INFINITY, f64::NEG_INFINITY); 2], [1.0; 3])
    };
    let proj_scaled = scaled(proj, box_scale);
    let pre = [log[0] && opts.fitted_log[0], log[1] && opts.fitted_log[1]];
    let window = windows(opts, log, pre, e, axis_names)?;
    let [x, y] = window;
    if !(x.0.is_finite() && x.1.is_finite() && y.0.is_finite() && y.1.is_finite()) {
        return Err(Error::InvalidOption(
            "nothing to draw: no curve has a point".into(),
        ));
    }
    let (pw, ph) = (plot[2] - plot[0], plot[3] - plot[1]);
    if !(pw > 1.0 && ph > 1.0) {
        return Err(Error::InvalidOption(format!(
            "no room left for the plot in a {}x{} image (margins and labels take it all)",
            opts.width, opts.height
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
    // A window given on one axis only is shown exactly; the other axis adapts.
    let s = match (opts.xlim, opts.ylim) {
        (Some(_), None) => pw / w,
        (None, Some(_)) => ph / h,
        _ => (pw / w).min(ph / h),
    };
    let equal = log == [false, false]
        && match opts.aspect {
            Aspect::Equal => true,
            Aspect::Fill => false,
            // Equal unless that leaves more than half of the plot's width or height empty;
            // a projected 3D view keeps its one scale.
            Aspect::Auto => !plane || (w * s >= 0.5 * pw - 1e-9 && h * s >= 0.5 * ph - 1e-9),
        };
    let (sx, sy) = if equal { (s, s) } else { (pw / w, ph / h) };
    // A reversed axis: the same scale, negative (flat views only).
    let reversed = reversed_axes(opts, plane);
    let sign = |r: bool| if r { -1.0 } else { 1.0 };
    let (sx, sy) = (sx * sign(reversed[0]), sy * sign(reversed[1]));
    let (xc, yc) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
    let (cx, cy) = (plot[0] + 0.5 * pw, plot[1] + 0.5 * ph);
    let linear = (0..2).all(|k| !log[k] || pre[k]);
    let (right, up) = if linear {
        (proj_scaled.right, proj_scaled.up)
    } else {
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    };
    let transform = Affine {
        linear: [right.map(|v| v * sx), up.map(|v| -v * sy), [0.0; 3]],
        translation: [cx - xc * sx, cy + yc * sy, 0.0],
    };
    Ok(Viewport {
        transform,
        plot,
        // A window on one axis with equal scales can leave data outside the other: clip.
        clipped: opts.xlim.is_some() || opts.ylim.is_some(),
        log,
        prelogged: pre,
        projection: proj,
        equal_scales: equal,
        box_scale,
        reversed,
    })
}

/// Which axes of a flat view run reversed: a window given with its larger bound first,
/// or `reversed` asked, not both.
fn reversed_axes(opts: &ViewOptions, plane: bool) -> [bool; 2] {
    let given = |lim: Option<[f64; 2]>| lim.is_some_and(|[a, b]| a > b);
    [
        plane && (given(opts.xlim) != opts.reversed[0]),
        plane && (given(opts.ylim) != opts.reversed[1]),
    ]
}

/// What a layout's passes share: the data's extents along the (scaled) projection and the
/// 3D box scale, both fixed by the splines and the options.
pub(crate) type ViewCache = ([(f64, f64); 2], [f64; 3]);

/// `proj` with its directions scaled by `s` per data axis (the composite of the box scale
/// and the projection).
fn scaled(proj: Projection, s: [f64; 3]) -> Projection {
    Projection {
        right: [0, 1, 2].map(|k| proj.right[k] * s[k]),
        up: [0, 1, 2].map(|k| proj.up[k] * s[k]),
    }
}

/// The scale of x, y and z that gives the data's extents the proportions `aspect`: axis k
/// scaled by `aspect[k] / extent_k`, in units of the largest extent (an axis the data does
/// not extend along keeps the scale of that largest extent).
fn box_scale(splines: &[&CubicSpline], extra: &[[f64; 3]], aspect: [f64; 3]) -> [f64; 3] {
    let mut span = [0.0f64; 3];
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for s in splines {
        let [a, b] = s.ranges_along([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
        let c = s.range_along([0.0, 0.0, 1.0]);
        for (k, r) in [a, b, c].into_iter().enumerate() {
            lo[k] = lo[k].min(r.0);
            hi[k] = hi[k].max(r.1);
        }
    }
    for p in extra {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    for k in 0..3 {
        span[k] = hi[k] - lo[k];
    }
    let largest = span
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    if largest <= 0.0 {
        return [1.0; 3];
    }
    let top = aspect.iter().copied().fold(0.0, f64::max);
    [0, 1, 2].map(|k| {
        let unit = aspect[k] / top;
        if span[k] > 0.0 && span[k].is_finite() {
            unit * largest / span[k]
        } else {
            1.0
        }
    })
}

/// The extents of the splines (and the `extra` points) along the projection's right and
/// up directions, data units.
fn extents(splines: &[&CubicSpline], extra: &[[f64; 3]], proj: Projection) -> [(f64, f64); 2] {
    let mut e = [(f64::INFINITY, f64::NEG_INFINITY); 2];
    for s in splines {
        let r = s.ranges_along([proj.right, proj.up]);
        for k in 0..2 {
            e[k] = (e[k].0.min(r[k].0), e[k].1.max(r[k].1));
        }
    }
    for p in extra {
        for (k, dir) in [proj.right, proj.up].iter().enumerate() {
            let v = dir[0] * p[0] + dir[1] * p[1] + dir[2] * p[2];
            e[k] = (e[k].0.min(v), e[k].1.max(v));
        }
    }
    e
}

/// The data window of each axis in the axis' own coordinates (log10 on a log axis): the
/// given window, else the extent `e`; `pre` marks axes whose extent is in log10 already.
fn windows(
    opts: &ViewOptions,
    log: [bool; 2],
    pre: [bool; 2],
    e: [(f64, f64); 2],
    axis_names: [&str; 2],
) -> Result<[(f64, f64); 2]> {
    let lims = [opts.xlim, opts.ylim];
    let flags = ["--xscale", "--yscale"];
    let mut window = [(0.0, 0.0); 2];
    for k in 0..2 {
        if pre[k] {
            // The extent is in the axis' coordinates already; a window is in data units.
            window[k] = match lims[k] {
                Some([a, b]) if a > 0.0 && b > 0.0 => (a.min(b).log10(), a.max(b).log10()),
                Some([a, b]) => {
                    return Err(Error::InvalidOption(format!(
                        "{} log needs a window of positive values, got {}",
                        flags[k],
                        crate::util::numfmt::fmt_sig6(a.min(b))
                    )));
                }
                None => e[k],
            };
            continue;
        }
        if log[k] && lims[k].is_none() && e[k].0.is_finite() && e[k].0 <= 0.0 {
            return Err(Error::InvalidOption(format!(
                "{} log needs positive {} values, but the curve fitted in data space reaches {} = {} between its points (--fit-space axis, the default, fits through log10 of the data; or give a window)",
                flags[k],
                axis_names[k],
                axis_names[k],
                crate::util::numfmt::fmt_sig6(e[k].0)
            )));
        }
        let (lo, hi) = lims[k].map_or(e[k], |[a, b]| (a.min(b), a.max(b)));
        window[k] = if log[k] {
            if lo <= 0.0 {
                return Err(Error::InvalidOption(format!(
                    "{} log needs a window of positive values, got {}",
                    flags[k],
                    crate::util::numfmt::fmt_sig6(lo)
                )));
            }
            (lo.log10(), hi.log10())
        } else {
            (lo, hi)
        };
    }
    // An automatic window keeps `data_margin` of its span free on each side.
    for k in 0..2 {
        let (lo, hi) = window[k];
        let span = hi - lo;
        if lims[k].is_none() && span.is_finite() && span > 0.0 {
            window[k] = (lo - opts.data_margin * span, hi + opts.data_margin * span);
        }
    }
    Ok(window)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spline::FitOptions;
    use crate::style::Style;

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
            view: crate::view::ViewOptions {
                width: 400,
                height: 300,
                margin: 20.0,
                data_margin: 0.0,
                ..Default::default()
            },
            ..Style::default()
        };
        let v = viewport(&[&s], 2, &style.view).unwrap();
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
