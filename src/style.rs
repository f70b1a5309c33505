//! Every visual option of a figure, with its default in one place.
//!
//! Units: sizes are device pixels unless a field says otherwise.

use crate::encoding::Compression;
use crate::error::{Error, Result};
use crate::flatten::DEFAULT_TOLERANCE;
use crate::limits::{MAX_PIXELS, MAX_SIDE, MAX_TEXT};
pub use crate::view::{Aspect, Scale, View};

/// An sRGB colour with straight (not premultiplied) alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Color {
    /// Red, 0-255.
    pub r: u8,
    /// Green, 0-255.
    pub g: u8,
    /// Blue, 0-255.
    pub b: u8,
    /// Alpha, 0 (transparent) to 255 (opaque).
    pub a: u8,
}

impl Color {
    /// Fully transparent.
    pub const TRANSPARENT: Color = Color::rgba(0, 0, 0, 0);
    /// Opaque white.
    pub const WHITE: Color = Color::rgb(255, 255, 255);
    /// Opaque black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);

    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b, a: 255 }
    }

    /// A colour with alpha.
    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color {
        Color { r, g, b, a }
    }

    /// An opaque colour from `0xRRGGBB`.
    ///
    /// ```
    /// use splinefig::Color;
    /// assert_eq!(Color::hex(0x0072b2), Color::rgb(0x00, 0x72, 0xb2));
    /// assert_eq!(Color::parse("#0072b2"), Ok(Color::hex(0x0072b2)));
    /// ```
    pub const fn hex(v: u32) -> Color {
        Color::rgb((v >> 16) as u8, (v >> 8) as u8, v as u8)
    }

    /// Parses `#rgb`, `#rrggbb`, `#rrggbbaa`, a CSS named colour (any case) or `transparent`.
    pub fn parse(s: &str) -> std::result::Result<Color, String> {
        let t = s.trim();
        if let Some(hex) = t.strip_prefix('#') {
            let digits: Option<Vec<u8>> = hex
                .chars()
                .map(|c| c.to_digit(16).map(|d| d as u8))
                .collect();
            let bad = || {
                format!(
                    "\"{s}\" is not a colour: expected #rgb, #rrggbb, #rrggbbaa or a CSS colour name"
                )
            };
            let d = digits.ok_or_else(bad)?;
            let pair = |i: usize| d[i] * 16 + d[i + 1];
            return match d.len() {
                3 => Ok(Color::rgb(d[0] * 17, d[1] * 17, d[2] * 17)),
                6 => Ok(Color::rgb(pair(0), pair(2), pair(4))),
                8 => Ok(Color::rgba(pair(0), pair(2), pair(4), pair(6))),
                _ => Err(bad()),
            };
        }
        let lower = t.to_ascii_lowercase();
        if lower == "transparent" {
            return Ok(Color::TRANSPARENT);
        }
        CSS_COLORS
            .binary_search_by(|(name, _)| name.cmp(&lower.as_str()))
            .map(|i| Color::hex(CSS_COLORS[i].1))
            .map_err(|_| {
                format!("\"{s}\" is not a colour: expected #rgb, #rrggbb, #rrggbbaa or a CSS colour name")
            })
    }

    /// `#rrggbb` or `#rrggbbaa`.
    pub fn to_hex(self) -> String {
        if self.a == 255 {
            format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
        } else {
            format!("#{:02x}{:02x}{:02x}{:02x}", self.r, self.g, self.b, self.a)
        }
    }
}

impl std::str::FromStr for Color {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Color, String> {
        Color::parse(s)
    }
}

/// The Okabe-Ito colour-blind-safe palette (Okabe and Ito 2008), in the order curves get
/// it: blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow, black.
pub const PALETTE: [Color; 8] = [
    Color::hex(0x0072b2),
    Color::hex(0xd55e00),
    Color::hex(0x009e73),
    Color::hex(0xe69f00),
    Color::hex(0xcc79a7),
    Color::hex(0x56b4e9),
    Color::hex(0xf0e442),
    Color::hex(0x000000),
];

/// The shape drawn at each control point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MarkerShape {
    /// A filled disc.
    Circle,
    /// A filled axis-aligned square.
    Square,
    /// A filled square on its corner.
    Diamond,
    /// A filled triangle, point up.
    Triangle,
    /// Two diagonal strokes.
    Cross,
    /// A horizontal and a vertical stroke.
    Plus,
    /// Nothing (lone points still get a dot).
    None,
    /// Decided by density: the style's shape where consecutive points are on average at
    /// least [`AUTO_MARKER_SPACING`] marker widths apart on the page, else none. A figure
    /// resolves it before drawing; a backend never sees it.
    Auto,
}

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

/// The line pattern of a curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Dash {
    /// A continuous line.
    #[default]
    Solid,
    /// Dashes 3.7 line widths long with gaps of 1.6 (matplotlib's proportions).
    Dashed,
    /// Round dots one line width across, 2 line widths apart.
    Dotted,
    /// Dash, dot, dash, dot.
    DashDot,
}

impl Dash {
    /// The on/off pattern in multiples of the line width (on lengths are measured without
    /// the round caps, which add half a width at each end), `None` for solid.
    pub fn pattern(self) -> Option<&'static [f64]> {
        match self {
            Dash::Solid => None,
            Dash::Dashed => Some(&[3.0, 2.6]),
            Dash::Dotted => Some(&[0.0, 2.2]),
            Dash::DashDot => Some(&[3.0, 2.2, 0.0, 2.2]),
        }
    }
}

/// The dash patterns `--series-style auto` cycles through.
pub const SERIES_DASHES: [Dash; 4] = [Dash::Solid, Dash::Dashed, Dash::Dotted, Dash::DashDot];

/// How series differ from each other.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SeriesStyle {
    /// By colour only: every series has the style's dash and marker.
    #[default]
    Color,
    /// Colour, dash pattern and marker shape cycle together, so series stay distinct in
    /// greyscale print.
    Auto,
}

/// The colours series take in turn (unless `--stroke-color` names them).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Palette {
    /// Okabe and Ito's eight colour-blind-safe colours.
    #[default]
    OkabeIto,
    /// Tableau 10 (matplotlib's default cycle).
    Tableau10,
    /// Five greys from black to light grey, for greyscale print.
    Grey,
}

impl Palette {
    /// The colours, in the order series take them.
    pub fn colors(self) -> &'static [Color] {
        match self {
            Palette::OkabeIto => &PALETTE,
            Palette::Tableau10 => &TABLEAU10,
            Palette::Grey => &GREYS,
        }
    }
}

/// Tableau 10, as matplotlib's `tab10`.
pub const TABLEAU10: [Color; 10] = [
    Color::hex(0x1f77b4),
    Color::hex(0xff7f0e),
    Color::hex(0x2ca02c),
    Color::hex(0xd62728),
    Color::hex(0x9467bd),
    Color::hex(0x8c564b),
    Color::hex(0xe377c2),
    Color::hex(0x7f7f7f),
    Color::hex(0xbcbd22),
    Color::hex(0x17becf),
];

/// Greys for print, darkest first.
pub const GREYS: [Color; 5] = [
    Color::hex(0x000000),
    Color::hex(0x555555),
    Color::hex(0x888888),
    Color::hex(0x333333),
    Color::hex(0xaaaaaa),
];

/// Where splines are fitted when an axis is logarithmic.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FitSpace {
    /// In the axis' own space: through log10 of the data on a log axis (the default), so
    /// the curve never dips across decades between its points nor reaches zero.
    #[default]
    Axis,
    /// In data space, drawn through the log mapping (what splinefig did before 0.2).
    Data,
}

/// How SVG output writes text.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SvgText {
    /// Glyph outlines: the figure looks the same everywhere, with or without the font.
    #[default]
    Paths,
    /// `<text>` elements, for editing the words (Inkscape, Illustrator); the viewer needs
    /// the font.
    Text,
}

/// A length: pixels, or points, millimetres, centimetres or inches (converted at the dpi).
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
#[derive(Clone, Debug, PartialEq)]
pub struct Style {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Resolution written into the PNG (pHYs), dots per inch.
    pub dpi: f64,
    /// The size asked in physical units (`--size 8cmx6cm`), inches, width and height: the
    /// PDF page is exactly this size, where the pixels are whole (945x709 at 300 dpi).
    /// `None` for sizes in pixels.
    pub page: Option<[f64; 2]>,
    /// Space left empty around the plot area on every side, pixels.
    pub margin: f64,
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
    /// Projection; `None` for xy (2D data) or iso (3D data).
    pub view: Option<View>,
    /// Axis scales.
    pub aspect: Aspect,
    /// Fixed data window along the image's horizontal axis (projected units).
    pub xlim: Option<[f64; 2]>,
    /// Fixed data window along the image's vertical axis (projected units).
    pub ylim: Option<[f64; 2]>,
    /// Scale of the horizontal axis (2D views).
    pub xscale: Scale,
    /// Scale of the vertical axis (2D views).
    pub yscale: Scale,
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
}

/// What `--labels` writes next to each control point.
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
    /// The geometric part of the style: size, margin, view, aspect, window, scales.
    pub fn view_options(&self) -> crate::view::ViewOptions {
        crate::view::ViewOptions {
            width: self.width,
            height: self.height,
            margin: self.margin,
            view: self.view,
            aspect: self.aspect,
            xlim: self.xlim,
            ylim: self.ylim,
            xscale: self.xscale,
            yscale: self.yscale,
            fitted_log: [false, false],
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
            width: 1600,
            page: None,
            names: Vec::new(),
            fit_space: FitSpace::Axis,
            timezone: None,
            height: 1200,
            dpi: 96.0,
            margin: 32.0 / 3.0,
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
            view: None,
            aspect: Aspect::Auto,
            xlim: None,
            ylim: None,
            xscale: Scale::Linear,
            yscale: Scale::Linear,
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
            labels: None,
            legend: false,
            svg_text: SvgText::Paths,
            font: None,
            ascii_minus: false,
        }
    }
}

impl Style {
    /// Checks every value for its domain, naming the flag of the first that is not.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::InvalidOption(m));
        if self.width == 0 || self.height == 0 || self.width > MAX_SIDE || self.height > MAX_SIDE {
            return bad(format!(
                "--width and --height must be between 1 and {MAX_SIDE} pixels, got {}x{}",
                self.width, self.height
            ));
        }
        if u64::from(self.width) * u64::from(self.height) > MAX_PIXELS {
            return bad(format!(
                "{}x{} is {} pixels, more than the limit of {MAX_PIXELS} (16384x16384)",
                self.width,
                self.height,
                u64::from(self.width) * u64::from(self.height)
            ));
        }
        let positive = |v: f64, flag: &str| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::InvalidOption(format!(
                    "{flag} must be a positive number, got {}",
                    crate::numfmt::fmt_num(v)
                )))
            }
        };
        positive(self.dpi, "--dpi")?;
        positive(self.stroke_width, "--stroke-width")?;
        positive(self.marker_size, "--marker-size")?;
        positive(self.tolerance, "--tolerance")?;
        positive(self.font_size, "--font-size")?;
        // Lengths are bounded by the image: nothing drawn may be bigger than the figure.
        let side = f64::from(self.width.min(self.height));
        for (v, flag) in [
            (self.stroke_width, "--stroke-width"),
            (self.marker_size, "--marker-size"),
        ] {
            if v > side {
                return bad(format!(
                    "{flag} {} px is larger than the {}x{} image",
                    crate::numfmt::fmt_num(v),
                    self.width,
                    self.height
                ));
            }
        }
        if self.pt(self.font_size) > side / 2.0 {
            return bad(format!(
                "--font-size {}pt is {} px at {} dpi, too large for a {}x{} image (at most half its smaller side)",
                crate::numfmt::fmt_num(self.font_size),
                crate::numfmt::fmt_num(self.pt(self.font_size)),
                crate::numfmt::fmt_num(self.dpi),
                self.width,
                self.height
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
        if !(self.margin.is_finite() && self.margin >= 0.0) {
            return bad(format!(
                "--margin must be 0 or more, got {}",
                crate::numfmt::fmt_num(self.margin)
            ));
        }
        if 2.0 * self.margin >= f64::from(self.width.min(self.height)) {
            return bad(format!(
                "--margin {} leaves no room for the plot in a {}x{} image",
                crate::numfmt::fmt_num(self.margin),
                self.width,
                self.height
            ));
        }
        for (lim, flag) in [(self.xlim, "--xlim"), (self.ylim, "--ylim")] {
            if let Some([a, b]) = lim
                && !(a.is_finite() && b.is_finite() && a < b)
            {
                return bad(format!(
                    "{flag} needs two finite numbers A,B with A < B, got {},{}",
                    crate::numfmt::fmt_num(a),
                    crate::numfmt::fmt_num(b)
                ));
            }
        }
        if let Some(View::Angles { azimuth, elevation }) = self.view
            && !(azimuth.is_finite() && elevation.is_finite())
        {
            return bad("--azimuth and --elevation must be finite numbers".into());
        }
        Ok(())
    }
}

/// CSS Color Module Level 4 named colours, sorted by name.
const CSS_COLORS: [(&str, u32); 148] = [
    ("aliceblue", 0xf0f8ff),
    ("antiquewhite", 0xfaebd7),
    ("aqua", 0x00ffff),
    ("aquamarine", 0x7fffd4),
    ("azure", 0xf0ffff),
    ("beige", 0xf5f5dc),
    ("bisque", 0xffe4c4),
    ("black", 0x000000),
    ("blanchedalmond", 0xffebcd),
    ("blue", 0x0000ff),
    ("blueviolet", 0x8a2be2),
    ("brown", 0xa52a2a),
    ("burlywood", 0xdeb887),
    ("cadetblue", 0x5f9ea0),
    ("chartreuse", 0x7fff00),
    ("chocolate", 0xd2691e),
    ("coral", 0xff7f50),
    ("cornflowerblue", 0x6495ed),
    ("cornsilk", 0xfff8dc),
    ("crimson", 0xdc143c),
    ("cyan", 0x00ffff),
    ("darkblue", 0x00008b),
    ("darkcyan", 0x008b8b),
    ("darkgoldenrod", 0xb8860b),
    ("darkgray", 0xa9a9a9),
    ("darkgreen", 0x006400),
    ("darkgrey", 0xa9a9a9),
    ("darkkhaki", 0xbdb76b),
    ("darkmagenta", 0x8b008b),
    ("darkolivegreen", 0x556b2f),
    ("darkorange", 0xff8c00),
    ("darkorchid", 0x9932cc),
    ("darkred", 0x8b0000),
    ("darksalmon", 0xe9967a),
    ("darkseagreen", 0x8fbc8f),
    ("darkslateblue", 0x483d8b),
    ("darkslategray", 0x2f4f4f),
    ("darkslategrey", 0x2f4f4f),
    ("darkturquoise", 0x00ced1),
    ("darkviolet", 0x9400d3),
    ("deeppink", 0xff1493),
    ("deepskyblue", 0x00bfff),
    ("dimgray", 0x696969),
    ("dimgrey", 0x696969),
    ("dodgerblue", 0x1e90ff),
    ("firebrick", 0xb22222),
    ("floralwhite", 0xfffaf0),
    ("forestgreen", 0x228b22),
    ("fuchsia", 0xff00ff),
    ("gainsboro", 0xdcdcdc),
    ("ghostwhite", 0xf8f8ff),
    ("gold", 0xffd700),
    ("goldenrod", 0xdaa520),
    ("gray", 0x808080),
    ("green", 0x008000),
    ("greenyellow", 0xadff2f),
    ("grey", 0x808080),
    ("honeydew", 0xf0fff0),
    ("hotpink", 0xff69b4),
    ("indianred", 0xcd5c5c),
    ("indigo", 0x4b0082),
    ("ivory", 0xfffff0),
    ("khaki", 0xf0e68c),
    ("lavender", 0xe6e6fa),
    ("lavenderblush", 0xfff0f5),
    ("lawngreen", 0x7cfc00),
    ("lemonchiffon", 0xfffacd),
    ("lightblue", 0xadd8e6),
    ("lightcoral", 0xf08080),
    ("lightcyan", 0xe0ffff),
    ("lightgoldenrodyellow", 0xfafad2),
    ("lightgray", 0xd3d3d3),
    ("lightgreen", 0x90ee90),
    ("lightgrey", 0xd3d3d3),
    ("lightpink", 0xffb6c1),
    ("lightsalmon", 0xffa07a),
    ("lightseagreen", 0x20b2aa),
    ("lightskyblue", 0x87cefa),
    ("lightslategray", 0x778899),
    ("lightslategrey", 0x778899),
    ("lightsteelblue", 0xb0c4de),
    ("lightyellow", 0xffffe0),
    ("lime", 0x00ff00),
    ("limegreen", 0x32cd32),
    ("linen", 0xfaf0e6),
    ("magenta", 0xff00ff),
    ("maroon", 0x800000),
    ("mediumaquamarine", 0x66cdaa),
    ("mediumblue", 0x0000cd),
    ("mediumorchid", 0xba55d3),
    ("mediumpurple", 0x9370db),
    ("mediumseagreen", 0x3cb371),
    ("mediumslateblue", 0x7b68ee),
    ("mediumspringgreen", 0x00fa9a),
    ("mediumturquoise", 0x48d1cc),
    ("mediumvioletred", 0xc71585),
    ("midnightblue", 0x191970),
    ("mintcream", 0xf5fffa),
    ("mistyrose", 0xffe4e1),
    ("moccasin", 0xffe4b5),
    ("navajowhite", 0xffdead),
    ("navy", 0x000080),
    ("oldlace", 0xfdf5e6),
    ("olive", 0x808000),
    ("olivedrab", 0x6b8e23),
    ("orange", 0xffa500),
    ("orangered", 0xff4500),
    ("orchid", 0xda70d6),
    ("palegoldenrod", 0xeee8aa),
    ("palegreen", 0x98fb98),
    ("paleturquoise", 0xafeeee),
    ("palevioletred", 0xdb7093),
    ("papayawhip", 0xffefd5),
    ("peachpuff", 0xffdab9),
    ("peru", 0xcd853f),
    ("pink", 0xffc0cb),
    ("plum", 0xdda0dd),
    ("powderblue", 0xb0e0e6),
    ("purple", 0x800080),
    ("rebeccapurple", 0x663399),
    ("red", 0xff0000),
    ("rosybrown", 0xbc8f8f),
    ("royalblue", 0x4169e1),
    ("saddlebrown", 0x8b4513),
    ("salmon", 0xfa8072),
    ("sandybrown", 0xf4a460),
    ("seagreen", 0x2e8b57),
    ("seashell", 0xfff5ee),
    ("sienna", 0xa0522d),
    ("silver", 0xc0c0c0),
    ("skyblue", 0x87ceeb),
    ("slateblue", 0x6a5acd),
    ("slategray", 0x708090),
    ("slategrey", 0x708090),
    ("snow", 0xfffafa),
    ("springgreen", 0x00ff7f),
    ("steelblue", 0x4682b4),
    ("tan", 0xd2b48c),
    ("teal", 0x008080),
    ("thistle", 0xd8bfd8),
    ("tomato", 0xff6347),
    ("turquoise", 0x40e0d0),
    ("violet", 0xee82ee),
    ("wheat", 0xf5deb3),
    ("white", 0xffffff),
    ("whitesmoke", 0xf5f5f5),
    ("yellow", 0xffff00),
    ("yellowgreen", 0x9acd32),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_hex_and_named_colours() {
        assert_eq!(Color::parse("#fff"), Ok(Color::WHITE));
        assert_eq!(Color::parse("#0072B2"), Ok(Color::rgb(0, 0x72, 0xb2)));
        assert_eq!(
            Color::parse("#11223344"),
            Ok(Color::rgba(0x11, 0x22, 0x33, 0x44))
        );
        assert_eq!(
            Color::parse("RebeccaPurple"),
            Ok(Color::rgb(0x66, 0x33, 0x99))
        );
        assert_eq!(Color::parse("transparent"), Ok(Color::TRANSPARENT));
        assert!(Color::parse("#12").is_err());
        assert!(Color::parse("#ggg").is_err());
        assert!(Color::parse("blurple").is_err());
    }

    #[test]
    fn the_colour_table_is_sorted_for_binary_search() {
        assert!(CSS_COLORS.windows(2).all(|w| w[0].0 < w[1].0));
    }

    #[test]
    fn absurd_sizes_are_refused() {
        let s = Style {
            width: 40_000,
            ..Style::default()
        };
        assert!(s.validate().is_err());
        let s = Style {
            width: 20_000,
            height: 20_000,
            ..Style::default()
        };
        assert!(
            s.validate()
                .unwrap_err()
                .to_string()
                .contains("more than the limit")
        );
        assert!(Style::default().validate().is_ok());
    }
}
