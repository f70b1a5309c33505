//! Every visual option of a figure, with its default in one place.
//!
//! Units: sizes are device pixels unless a field says otherwise.

use crate::encoding::Compression;
use crate::error::{Error, Result};
use crate::flatten::DEFAULT_TOLERANCE;
use crate::util::limits::{MAX_PIXELS, MAX_SIDE, MAX_TEXT};
use crate::view::{Scale, View};

pub use crate::paint::{Color, Dash, MarkerShape, Palette, SvgText};

/// With `--marker auto`, markers are drawn when the mean distance between consecutive
/// control points on the page is at least this many marker widths.
pub const AUTO_MARKER_SPACING: f64 = 1.5;

/// The marker shapes `--series-style auto` cycles through, series by series.
pub const SERIES_MARKERS: [MarkerShape; 6] = [
    MarkerShape::Circle,
    MarkerShape::Square,
    MarkerShape::Triangle,
    MarkerShape::Diamond,
    MarkerShape::Cross,
    MarkerShape::Plus,
];

/// The dash patterns `--series-style auto` cycles through.
pub const SERIES_DASHES: [Dash; 4] = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];

/// How series differ from each other.
///
/// ```
/// use splinefig::{Figure, style::SeriesStyle};
/// let f = Figure::new().set("series-style", "auto")?;
/// assert_eq!(f.resolved_style()?.series_style, SeriesStyle::Auto);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SeriesStyle {
    /// By colour only: every series has the style's dash and marker.
    #[default]
    Color,
    /// Colour, dash pattern and marker shape cycle together, so series stay distinct in
    /// greyscale print.
    Auto,
}

/// Where splines are fitted when an axis is logarithmic.
///
/// ```
/// use splinefig::{Figure, style::FitSpace};
/// assert_eq!(Figure::new().resolved_style()?.fit_space, FitSpace::Axis);
/// assert_eq!(Figure::new().set("fit-space", "data")?.resolved_style()?.fit_space, FitSpace::Data);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FitSpace {
    /// In the axis' own space: through log10 of the data on a log axis (the default), so
    /// the curve never dips across decades between its points nor reaches zero.
    #[default]
    #[cfg_attr(
        feature = "cli",
        value(help = "Through log10 of the data on a log axis")
    )]
    Axis,
    /// In data space, drawn through the log mapping (what splinefig did before 0.2).
    #[cfg_attr(feature = "cli", value(help = "In data space"))]
    Data,
}

/// A length: pixels, or points, millimetres, centimetres or inches (converted at the dpi).
///
/// ```
/// use splinefig::style::Length;
/// assert_eq!(Length::pt(72.0).to_px(300.0), 300.0);
/// assert_eq!(Length::px(5.0).to_px(300.0), 5.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Length {
    /// The number given.
    pub value: f64,
    /// Inches per unit (0 for pixels).
    pub inches: f64,
}

impl Length {
    /// A length in pixels.
    pub const fn px(value: f64) -> Length {
        Length { value, inches: 0.0 }
    }

    /// A length in points (1/72 inch).
    pub const fn pt(value: f64) -> Length {
        Length {
            value,
            inches: 1.0 / 72.0,
        }
    }

    /// In pixels at `dpi`.
    pub fn to_px(self, dpi: f64) -> f64 {
        if self.inches == 0.0 {
            self.value
        } else {
            self.value * self.inches * dpi
        }
    }

    /// Parses `12`, `12px`, `1.5pt`, `2mm`, `0.5cm`, `0.1in`: the same for flags and style
    /// files.
    pub fn parse(s: &str) -> std::result::Result<Length, String> {
        let t = s.trim();
        let units = [
            ("px", 0.0),
            ("pt", 1.0 / 72.0),
            ("mm", 1.0 / 25.4),
            ("cm", 1.0 / 2.54),
            ("in", 1.0),
        ];
        let (number, inches) = units
            .iter()
            .find_map(|(u, i)| t.strip_suffix(u).map(|n| (n, *i)))
            .unwrap_or((t, 0.0));
        let shown = crate::input::shown(s.as_bytes());
        let value: f64 = number.trim().parse().map_err(|_| {
            format!(
                "\"{shown}\" is not a length: expected a number of pixels or a number with pt, mm, cm or in"
            )
        })?;
        if !value.is_finite() {
            return Err(format!("\"{shown}\" is not a finite length"));
        }
        Ok(Length { value, inches })
    }

    /// Parses `WxH` with [`Length::parse`] on each side: `16cmx12cm`, `6inx4in`, `800x600`.
    pub fn parse_size(s: &str) -> std::result::Result<(Length, Length), String> {
        let (w, h) = s
            .split_once('x')
            .filter(|(w, _)| !w.is_empty())
            .ok_or_else(|| {
                format!(
                    "\"{}\" is not a size: expected WxH, e.g. 16cmx12cm, 6inx4in or 800x600",
                    crate::input::shown(s.as_bytes())
                )
            })?;
        let (lw, lh) = (Length::parse(w)?, Length::parse(h)?);
        // `16x12cm` reads as 16 pixels by 12 cm: almost always a unit left off one side.
        let bare = |side: &str| {
            side.trim()
                .ends_with(|c: char| c.is_ascii_digit() || c == '.')
        };
        if (bare(w) && lh.inches != 0.0) || (bare(h) && lw.inches != 0.0) {
            let (with, without) = if lw.inches != 0.0 { (w, h) } else { (h, w) };
            return Err(format!(
                "\"{}\" gives a unit on one side only ({}; {} would be pixels): give it on both \
                 sides, as in 16cmx12cm, or on neither for pixels",
                crate::input::shown(s.as_bytes()),
                with.trim(),
                without.trim()
            ));
        }
        Ok((lw, lh))
    }
}

impl serde::Serialize for Length {
    /// Pixels as a number, other units as text (`"1.5pt"`).
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let unit = [
            (1.0 / 72.0, "pt"),
            (1.0 / 25.4, "mm"),
            (1.0 / 2.54, "cm"),
            (1.0, "in"),
        ]
        .iter()
        .find(|(i, _)| *i == self.inches)
        .map(|(_, u)| *u);
        match unit {
            Some(u) => s.serialize_str(&format!("{}{u}", self.value)),
            None => s.serialize_f64(self.value),
        }
    }
}

impl<'de> serde::Deserialize<'de> for Length {
    /// A number of pixels, or a string with a unit, read as the flags read it.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Length, D::Error> {
        #[derive(serde::Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Number(f64),
            Text(String),
        }
        match Raw::deserialize(d)? {
            Raw::Number(v) if v.is_finite() => Ok(Length::px(v)),
            Raw::Number(_) => Err(serde::de::Error::custom("not a finite length")),
            Raw::Text(t) => Length::parse(&t).map_err(serde::de::Error::custom),
        }
    }
}

/// Every visual option of a figure.
///
/// ```
/// let style = splinefig::Style { axes: true, view: splinefig::view::ViewOptions { width: 800, height: 600, ..Default::default() }, ..Default::default() };
/// assert!(style.validate().is_ok());
/// assert!(splinefig::Style { view: splinefig::view::ViewOptions { width: 0, ..Default::default() }, ..Default::default() }.validate().is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Style {
    /// The geometry: image size (pixels), margin, projection, aspect, data window and axis
    /// scales. The view stage takes this part alone.
    pub view: crate::view::ViewOptions,
    /// Resolution written into the PNG (pHYs), dots per inch.
    pub dpi: f64,
    /// The size asked in physical units (`--size 8cmx6cm`), inches, width and height: the
    /// PDF page is exactly this size, where the pixels are whole (945x709 at 300 dpi).
    /// `None` for sizes in pixels.
    pub page: Option<[f64; 2]>,
    /// Background; [`Color::TRANSPARENT`] for none.
    pub background: Color,
    /// Curve colours, taken by the series in turn (cycling); empty takes the palette's.
    pub stroke_colors: Vec<Color>,
    /// Line pattern of the curves.
    pub dash: Dash,
    /// How series differ: colours only, or colours, dashes and markers.
    pub series_style: SeriesStyle,
    /// The colours series take when `stroke_colors` is empty.
    pub palette: Palette,
    /// Curve width, pixels.
    pub stroke_width: f64,
    /// Flattening tolerance, device pixels.
    pub tolerance: f64,
    /// Fixed mode: this many equal parameter steps per segment instead of a tolerance.
    pub per_segment: Option<usize>,
    /// Marker at every control point.
    pub marker: MarkerShape,
    /// Marker full width, pixels.
    pub marker_size: f64,
    /// Marker fill; `None` takes the curve colour.
    pub marker_color: Option<Color>,
    /// Marker outline (1 px); `None` for no outline.
    pub marker_outline: Option<Color>,
    /// A different marker for the first point of each curve.
    pub mark_start: Option<MarkerShape>,
    /// Draw the control polygon (thin dashed lines through the points).
    pub polygon: bool,
    /// Minor ticks between the labelled ones (with axes).
    pub minor_ticks: bool,
    /// PNG compression.
    pub compression: Compression,
    /// Draw a frame with ticks and tick labels (views xy, xz, yz; none for iso or angles).
    pub axes: bool,
    /// Light grid lines at the ticks (implies `axes`).
    pub grid: bool,
    /// Title above the plot.
    pub title: Option<String>,
    /// Label of the horizontal axis.
    pub xlabel: Option<String>,
    /// Label of the vertical axis.
    pub ylabel: Option<String>,
    /// Text size in points (1/72 inch), scaled by `dpi`.
    pub font_size: f64,
    /// Short arrows of dP/dt at the knots.
    pub tangents: bool,
    /// Normals scaled by curvature along the curve, with their envelope.
    pub curvature_comb: bool,
    /// Small ticks across the curve at the knots.
    pub knots: bool,
    /// Each smoothed point's residual drawn as a short segment from the measured point to
    /// the curve (`--residuals`; only smoothing splines have residuals).
    pub residuals: bool,
    /// The interpolating spline through a smoothed curve's measured points, drawn thin and
    /// grey for comparison (`--interpolant`).
    pub interpolant: bool,
    /// A label next to each control point.
    pub labels: Option<PointLabels>,
    /// A legend of the curves (names from `# name:` lines, else "curve N").
    pub legend: bool,
    /// Series names from the command line (`--name`, `--names`), in series order: they
    /// replace the file's names for the first series; the rest keep theirs.
    pub names: Vec<String>,
    /// Where splines are fitted when an axis is logarithmic (`--fit-space`).
    pub fit_space: FitSpace,
    /// The time zone of date and time axes (`--timezone`: an IANA name or an offset);
    /// `None` for UTC.
    pub timezone: Option<String>,
    /// How SVG output writes text.
    pub svg_text: SvgText,
    /// A font file (TrueType or OpenType) for all text, the embedded DejaVu Sans filling in
    /// the glyphs it lacks; `None` for DejaVu Sans alone.
    pub font: Option<std::path::PathBuf>,
    /// Tick labels and raised or lowered numbers (`^{-2}`) with the ASCII hyphen-minus
    /// instead of the minus sign U+2212.
    pub ascii_minus: bool,
    /// The style file's `param` key: the parameterization of the fit, where the fit
    /// options do not set one (`--param` on the command line); `None` leaves them as they are.
    pub param: Option<crate::spline::Parameterization>,
    /// The style file's `smooth` key: a smoothing spline, where the fit options do not ask
    /// for one (`--smooth`); `None` leaves them as they are.
    pub smooth: Option<crate::spline::Smoothing>,
    /// The style file's `weights` key: the column of a smoothing spline's weights, read
    /// with the file (`--weights`); it needs a smoothing spline.
    pub weights: Option<crate::input::ColumnRef>,
}

/// What `--labels` writes next to each control point.
///
/// ```
/// use splinefig::{input::ColumnRef, style::PointLabels};
/// assert_eq!(PointLabels::Column(ColumnRef::Name("site".into())).column(), Some(ColumnRef::Name("site".into())));
/// assert_eq!(PointLabels::Index.column(), None);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PointLabels {
    /// P0, P1, ... in file order.
    Index,
    /// The point's coordinates.
    Coords,
    /// The text of a column of the point file (read with `ReadOptions::label_column`).
    Column(crate::input::ColumnRef),
}

impl PointLabels {
    /// The column the reader must keep, if any.
    pub fn column(&self) -> Option<crate::input::ColumnRef> {
        match self {
            PointLabels::Column(c) => Some(c.clone()),
            _ => None,
        }
    }
}

impl Style {
    /// The coordinates (x, y, z) this style fits in log space: those shown on a log axis of
    /// a flat view (`--xscale log` is the view's horizontal coordinate: x for xy and xz, y
    /// for yz), unless `--fit-space data`.
    ///
    /// ```
    /// use splinefig::{Style, style::FitSpace, view::Scale};
    /// let log_y = Style { view: splinefig::view::ViewOptions { yscale: Scale::Log, ..Default::default() }, ..Default::default() };
    /// assert_eq!(log_y.log_fit_coords(2), [false, true, false]); // fitted through log10 y
    /// let linear_fit = Style { fit_space: FitSpace::Data, ..log_y };
    /// assert_eq!(linear_fit.log_fit_coords(2), [false; 3]);
    /// ```
    pub fn log_fit_coords(&self, dim: usize) -> [bool; 3] {
        let mut coords = [false; 3];
        if self.fit_space != FitSpace::Axis {
            return coords;
        }
        let (view, _) = crate::view::projection(self.view.projection, dim);
        // Log axes need a flat view; the figure says so.
        let Some((h, v)) = crate::view::flat_axes(view) else {
            return coords;
        };
        coords[h] = self.view.xscale == Scale::Log;
        coords[v] = self.view.yscale == Scale::Log;
        coords
    }

    /// How a file of `dim`-dimensional curves is fitted for this style: `options`, in the
    /// space of the axes ([`Style::log_fit_coords`]), an error about a value that is not
    /// positive naming the flag that made its axis logarithmic.
    ///
    /// ```
    /// use splinefig::{FitOptions, Style, fit::fit_point_file, parse_points, view::Scale};
    /// let file = parse_points(b"1 1\n2 100\n3 10000\n", "decades.dat", &Default::default())?;
    /// let style = Style { view: splinefig::view::ViewOptions { yscale: Scale::Log, ..Default::default() }, ..Default::default() };
    /// let fitted = fit_point_file(&file, style.file_fit(FitOptions::default(), file.dim()))?;
    /// assert_eq!(fitted.log_coords, [false, true, false]);
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn file_fit(&self, options: crate::spline::FitOptions, dim: usize) -> crate::fit::FileFit {
        let mut log_flags = ["a log axis"; 3];
        if let Some((h, v)) =
            crate::view::flat_axes(crate::view::projection(self.view.projection, dim).0)
        {
            log_flags[h] = "--xscale log";
            log_flags[v] = "--yscale log";
        }
        crate::fit::FileFit {
            spline: options,
            log_coords: self.log_fit_coords(dim),
            log_flags,
        }
    }

    /// The style's fit keys over `options`: `param` sets the parameterization and `smooth`
    /// the smoothing, where they are set; `weights` is read with the file
    /// ([`crate::ReadOptions::weights`]), so it does not change the options.
    ///
    /// ```
    /// use splinefig::{FitOptions, Parameterization, Smoothing, Style};
    /// let style = Style { smooth: Some(Smoothing::Gcv), ..Default::default() };
    /// let options = style.fit_options(FitOptions { parameterization: Parameterization::X, ..Default::default() });
    /// assert_eq!((options.parameterization, options.smoothing), (Parameterization::X, Smoothing::Gcv));
    /// ```
    pub fn fit_options(&self, options: crate::spline::FitOptions) -> crate::spline::FitOptions {
        crate::spline::FitOptions {
            parameterization: self.param.unwrap_or(options.parameterization),
            smoothing: self.smooth.unwrap_or(options.smoothing),
            ..options
        }
    }

    /// Points to pixels at this style's resolution.
    pub fn pt(&self, points: f64) -> f64 {
        points * self.dpi / 72.0
    }
}

impl Default for Style {
    fn default() -> Style {
        Style {
            view: crate::view::ViewOptions::default(),
            page: None,
            names: Vec::new(),
            fit_space: FitSpace::Axis,
            timezone: None,
            dpi: 96.0,
            background: Color::WHITE,
            stroke_colors: Vec::new(),
            dash: Dash::Solid,
            series_style: SeriesStyle::Color,
            palette: Palette::OkabeIto,
            stroke_width: 3.0,
            tolerance: DEFAULT_TOLERANCE,
            per_segment: None,
            marker: MarkerShape::Auto,
            marker_size: 12.0,
            marker_color: None,
            marker_outline: Some(Color::WHITE),
            mark_start: None,
            polygon: false,
            minor_ticks: false,
            compression: Compression::Fast,
            axes: false,
            grid: false,
            title: None,
            xlabel: None,
            ylabel: None,
            font_size: 10.0,
            tangents: false,
            curvature_comb: false,
            knots: false,
            residuals: false,
            interpolant: false,
            labels: None,
            legend: false,
            svg_text: SvgText::Paths,
            font: None,
            ascii_minus: false,
            param: None,
            smooth: None,
            weights: None,
        }
    }
}

impl Style {
    /// Checks every value for its domain, naming the flag of the first that is not.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::InvalidOption(m));
        if self.view.width == 0
            || self.view.height == 0
            || self.view.width > MAX_SIDE
            || self.view.height > MAX_SIDE
        {
            return bad(format!(
                "--width and --height must be between 1 and {MAX_SIDE} pixels, got {}x{}",
                self.view.width, self.view.height
            ));
        }
        if u64::from(self.view.width) * u64::from(self.view.height) > MAX_PIXELS {
            return bad(format!(
                "{}x{} is {} pixels, more than the limit of {MAX_PIXELS} (16384x16384)",
                self.view.width,
                self.view.height,
                u64::from(self.view.width) * u64::from(self.view.height)
            ));
        }
        let positive = |v: f64, flag: &str| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::InvalidOption(format!(
                    "{flag} must be a positive number, got {}",
                    crate::util::numfmt::fmt_num(v)
                )))
            }
        };
        positive(self.dpi, "--dpi")?;
        positive(self.stroke_width, "--stroke-width")?;
        positive(self.marker_size, "--marker-size")?;
        positive(self.tolerance, "--tolerance")?;
        positive(self.font_size, "--font-size")?;
        // Lengths are bounded by the image: nothing drawn may be bigger than the figure.
        let side = f64::from(self.view.width.min(self.view.height));
        for (v, flag) in [
            (self.stroke_width, "--stroke-width"),
            (self.marker_size, "--marker-size"),
        ] {
            if v > side {
                return bad(format!(
                    "{flag} {} px is larger than the {}x{} image",
                    crate::util::numfmt::fmt_num(v),
                    self.view.width,
                    self.view.height
                ));
            }
        }
        if self.pt(self.font_size) > side / 2.0 {
            return bad(format!(
                "--font-size {}pt is {} px at {} dpi, too large for a {}x{} image (at most half its smaller side)",
                crate::util::numfmt::fmt_num(self.font_size),
                crate::util::numfmt::fmt_num(self.pt(self.font_size)),
                crate::util::numfmt::fmt_num(self.dpi),
                self.view.width,
                self.view.height
            ));
        }
        if let Some(n) = self.per_segment
            && !(1..=100_000).contains(&n)
        {
            return bad(format!(
                "--per-segment must be between 1 and 100000, got {n}"
            ));
        }
        for (text, flag) in [
            (&self.title, "--title"),
            (&self.xlabel, "--xlabel"),
            (&self.ylabel, "--ylabel"),
        ] {
            if let Some(t) = text
                && t.chars().count() > MAX_TEXT
            {
                return bad(format!(
                    "{flag} is {} characters long, more than {MAX_TEXT}",
                    t.chars().count()
                ));
            }
        }
        if !(self.view.margin.is_finite() && self.view.margin >= 0.0) {
            return bad(format!(
                "--margin must be 0 or more, got {}",
                crate::util::numfmt::fmt_num(self.view.margin)
            ));
        }
        if 2.0 * self.view.margin >= f64::from(self.view.width.min(self.view.height)) {
            return bad(format!(
                "--margin {} leaves no room for the plot in a {}x{} image",
                crate::util::numfmt::fmt_num(self.view.margin),
                self.view.width,
                self.view.height
            ));
        }
        for (lim, flag) in [(self.view.xlim, "--xlim"), (self.view.ylim, "--ylim")] {
            if let Some([a, b]) = lim
                && !(a.is_finite() && b.is_finite() && a != b)
            {
                return bad(format!(
                    "{flag} needs two different finite numbers A,B (A > B draws the axis reversed), got {},{}",
                    crate::util::numfmt::fmt_num(a),
                    crate::util::numfmt::fmt_num(b)
                ));
            }
        }
        if let Some(View::Angles { azimuth, elevation }) = self.view.projection
            && !(azimuth.is_finite() && elevation.is_finite())
        {
            return bad("--azimuth and --elevation must be finite numbers".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
