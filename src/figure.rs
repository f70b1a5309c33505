//! [`Figure`]: the figure as a user builds it, from points in memory, splines or a point
//! file, with the options of `splinefig render`, rendered to PNG, SVG or PDF. The CLI's
//! `render` goes through it, so the two cannot drift.

use std::path::Path;
use std::time::Instant;

use crate::error::{Error, Result};
use crate::fit::{FittedCurve, FittedFile, curve_of};
use crate::image::Image;
use crate::input::{Curve, Delimiter, FileKind, PointFile, Series};
use crate::options::{self, Context, Setting, StyleFile};
use crate::point::IntoPoint;
use crate::render::OutputFormat;
use crate::spline::{CubicSpline, FitOptions, POINTS_SOURCE, Spline};
use crate::style::{Color, Style};
use crate::util::timing::Timings;

/// How one curve added with [`Figure::curve`] looks, where it differs from the figure's
/// style: its legend name and its colour (else the palette's colour for its place).
///
/// ```
/// use splinefig::{Color, CurveStyle};
/// let look = CurveStyle { name: Some("measured".into()), color: Some(Color::hex(0x0072b2)) };
/// assert_eq!(look, CurveStyle::named("measured").color(Color::hex(0x0072b2)));
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CurveStyle {
    /// The legend name (else "curve N").
    pub name: Option<String>,
    /// The stroke colour (else the palette's, or `stroke-color`'s, for its place).
    pub color: Option<Color>,
}

impl CurveStyle {
    /// A curve named `name`.
    ///
    /// ```
    /// let s = splinefig::CurveStyle::named("measured");
    /// assert_eq!(s.name.as_deref(), Some("measured"));
    /// ```
    pub fn named(name: &str) -> CurveStyle {
        CurveStyle {
            name: Some(name.to_string()),
            color: None,
        }
    }

    /// This style in colour `color`.
    pub fn color(mut self, color: Color) -> CurveStyle {
        self.color = Some(color);
        self
    }
}

/// What [`Figure::curve`] takes: points (any iterable of [`IntoPoint`]s: `&[[f64; 2]]`,
/// `Vec<(f64, f64)>`, `&[Point3]`...), fitted when the figure is drawn with its fit
/// options and in its axes' space; or a [`Spline`] already fitted, drawn as it is.
///
/// ```
/// use splinefig::{CurveStyle, Figure, FitOptions, Point3, Spline};
///
/// let spline = Spline::fit(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], FitOptions::default())?;
/// let f = Figure::new()
///     .curve(&spline, CurveStyle::default()) // a fitted spline, drawn as it is
///     .curve(vec![(0.0, 1.0), (2.0, 1.0)], CurveStyle::default()); // points, fitted when drawn
/// let helix = Figure::new().curve(&[Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0)], CurveStyle::default());
/// assert!(f.render_png().is_ok() && helix.render_png().is_ok());
/// # Ok::<(), splinefig::Error>(())
/// ```
pub trait CurveData {
    /// The curve as the figure keeps it.
    fn into_source(self) -> CurveSource;
}

impl<I> CurveData for I
where
    I: IntoIterator,
    I::Item: IntoPoint,
{
    fn into_source(self) -> CurveSource {
        CurveSource(Source::Points(curve_of(self)))
    }
}

impl<P: crate::point::Coords> CurveData for Spline<P> {
    fn into_source(self) -> CurveSource {
        CurveSource(Source::Spline(self.into_inner()))
    }
}

impl<P: crate::point::Coords> CurveData for &Spline<P> {
    fn into_source(self) -> CurveSource {
        CurveSource(Source::Spline(self.as_inner().clone()))
    }
}

/// A curve of a [`Figure`]: points to fit or a fitted spline (see [`CurveData`]).
///
/// ```
/// use splinefig::CurveData;
/// let source = [[0.0, 0.0], [1.0, 1.0]].into_source(); // what Figure::curve keeps
/// let _ = format!("{source:?}");
/// ```
#[derive(Clone, Debug)]
pub struct CurveSource(Source);

#[derive(Clone, Debug)]
enum Source {
    Points(Curve),
    Spline(CubicSpline),
}

/// A message about the figure: something adjusted or chosen that the user should know.
///
/// ```
/// let n = splinefig::Notice::Warning("the x axis label overflows");
/// assert!(matches!(n, splinefig::Notice::Warning(t) if t.contains("overflows")));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Notice<'a> {
    /// Something was dropped, cut or cannot be shown as asked.
    Warning(&'a str),
    /// A choice the figure made that the user might not expect (a legend moved outside,
    /// a line taken for a count line).
    Note(&'a str),
    /// A default taken in the ordinary way (a first line of names read as the header, the
    /// aspect `auto` chose): the CLI says it under `-v` only.
    Routine(&'a str),
}

/// A style file's path and its `[panel.N]` sections (each a panel number and its keys).
type PanelSections = (std::path::PathBuf, Vec<(usize, Vec<Setting>)>);

/// A figure under construction: curves and options, drawn when it is rendered.
///
/// Options are those of `splinefig render`, by their flag names without `--`
/// ([`Figure::set`]; the same table, defaults and checks: `splinefig style --default`
/// lists them), with shortcuts for the common ones. Lengths with units are converted at
/// the figure's dpi, whatever the order the options were given in.
///
/// ```
/// use splinefig::{CurveStyle, Figure, Point2};
///
/// let sine: Vec<Point2> = (0..8).map(|i| Point2::new(i as f64, (i as f64).sin())).collect();
/// let png = Figure::new()
///     .size("800x600")
///     .axes(true)
///     .title("Two curves")
///     .curve(&sine, CurveStyle::named("sine"))
///     .curve([(0.0, 1.0), (3.5, -1.0), (7.0, 1.0)], CurveStyle::named("parabola"))
///     .render_png()?;
/// assert_eq!(&png[1..4], b"PNG");
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, Default)]
pub struct Figure {
    style: Option<Style>,
    file_settings: Vec<Setting>,
    /// The style file's `[panel.N]` sections and the file's path: each applies to one
    /// panel of [`Figure::panels`]; a figure of one plot warns that they are unused.
    panel_sections: Option<PanelSections>,
    settings: Vec<Setting>,
    fit: FitOptions,
    file: Option<PointFile>,
    curves: Vec<(Source, CurveStyle)>,
}

impl Figure {
    /// An empty figure with every option at its default (as `splinefig render` with no
    /// flags).
    pub fn new() -> Figure {
        Figure::default()
    }

    /// A figure of every curve of a point file read with [`crate::read_points`]; more
    /// curves may be added after them.
    ///
    /// ```
    /// use splinefig::{Figure, ReadOptions, parse_points};
    ///
    /// let file = parse_points(b"x,y\n0,0\n1,2\n3,3\n", "data.csv", &ReadOptions::default())?;
    /// let svg = Figure::from_points_file(file).axes(true).render_svg()?;
    /// assert!(svg.starts_with(b"<?xml") || svg.starts_with(b"<svg"));
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn from_points_file(file: PointFile) -> Figure {
        Figure {
            file: Some(file),
            ..Figure::default()
        }
    }

    /// Adds a curve: points to fit, or a fitted [`Spline`], with its look.
    pub fn curve(mut self, curve: impl CurveData, style: CurveStyle) -> Figure {
        self.curves.push((curve.into_source().0, style));
        self
    }

    /// How the curves given as points are fitted (default: uniform knots, natural ends).
    pub fn fit(mut self, options: FitOptions) -> Figure {
        self.fit = options;
        self
    }

    /// Starts from a resolved style instead of the defaults (options set with
    /// [`Figure::set`] still apply on top of it, at its dpi).
    pub fn with_style(mut self, style: Style) -> Figure {
        self.style = Some(style);
        self
    }

    /// Takes the options of a style file (TOML, `splinefig style --default` writes one);
    /// options set with [`Figure::set`] win over them. Its `[panel.N]` sections set the
    /// options of panel N of [`Figure::panels`] (over the page's options, under the
    /// panel's own); a figure of one plot draws without them and warns.
    ///
    /// # Errors
    /// [`Error::Io`] or [`Error::Parse`] for a file that cannot be read or a key that is
    /// not an option, naming the line.
    pub fn style_file(mut self, path: impl AsRef<Path>) -> Result<Figure> {
        let file = StyleFile::read(path.as_ref())?;
        self.file_settings = file.settings;
        self.panel_sections =
            (!file.panels.is_empty()).then(|| (path.as_ref().to_path_buf(), file.panels));
        Ok(self)
    }

    /// Sets option `name` (a flag of `splinefig render` without `--`) to `value` in flag
    /// syntax: `set("size", "16cmx12cm")`, `set("grid", "true")`, `set("marker", "none")`.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] for a name that is no option (with the nearest one) or a
    /// value it refuses.
    ///
    /// ```
    /// use splinefig::Figure;
    ///
    /// let f = Figure::new().set("dpi", "300")?.set("size", "8cmx6cm")?;
    /// assert_eq!(f.resolved_style()?.view.width, 945); // 8 cm at 300 dpi
    /// assert!(Figure::new().set("strok-color", "red").is_err()); // did you mean stroke-color?
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn set(mut self, name: &str, value: &str) -> Result<Figure> {
        let def = options::option(name).ok_or_else(|| {
            let known: Vec<&str> = options::OPTIONS
                .iter()
                .chain(options::FIT_KEYS)
                .map(|o| o.name)
                .collect();
            Error::InvalidOption(format!(
                "no option \"{name}\"{}",
                crate::util::suggest::hint(name, known.iter().copied())
            ))
        })?;
        def.check(value)
            .map_err(|m| Error::InvalidOption(format!("{name} {m}")))?;
        self.settings.push(Setting {
            name: def.name,
            value: value.to_string(),
            origin: format!("option {name}"),
        });
        Ok(self)
    }

    /// Pushes an option whose value is checked when the figure is drawn.
    fn setting(mut self, name: &'static str, value: String) -> Figure {
        self.settings.push(Setting {
            name,
            value,
            origin: format!("option {name}"),
        });
        self
    }

    /// The image size: pixels (`"800x600"`) or lengths converted at the dpi
    /// (`"16cmx12cm"`, `"6inx4in"`); also the PDF page size when given in units.
    pub fn size(self, size: &str) -> Figure {
        self.setting("size", size.to_string())
    }

    /// The resolution, dots per inch (default 96).
    pub fn dpi(self, dpi: f64) -> Figure {
        self.setting("dpi", dpi.to_string())
    }

    /// Axes with ticks and labels, and a frame.
    pub fn axes(self, on: bool) -> Figure {
        self.setting("axes", on.to_string())
    }

    /// A grid at the ticks (implies axes).
    pub fn grid(self, on: bool) -> Figure {
        self.setting("grid", on.to_string())
    }

    /// A legend naming every curve.
    pub fn legend(self, on: bool) -> Figure {
        self.setting("legend", on.to_string())
    }

    /// The title above the plot (`$...$` for math, as on the command line).
    pub fn title(self, title: &str) -> Figure {
        self.setting("title", title.to_string())
    }

    /// The x axis label.
    pub fn xlabel(self, label: &str) -> Figure {
        self.setting("xlabel", label.to_string())
    }

    /// The y axis label.
    pub fn ylabel(self, label: &str) -> Figure {
        self.setting("ylabel", label.to_string())
    }

    /// The style the figure will be drawn with: the defaults (or [`Figure::with_style`]),
    /// the style file, then the options set, each length at the resulting dpi.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] for an option value refused, or options that conflict.
    pub fn resolved_style(&self) -> Result<Style> {
        let style = match &self.style {
            None => options::resolve(&self.file_settings, &self.settings)?,
            Some(base) => {
                let mut style = base.clone();
                let cx = Context { dpi: style.dpi };
                options::apply_all(&mut style, &self.file_settings, cx)?;
                options::apply_all(&mut style, &self.settings, cx)?;
                options::weights::settle(&mut style, &self.file_settings, &self.settings, false);
                style.validate()?;
                style
            }
        };
        Ok(style)
    }

    /// A copy with the options alone: no curves, no point file, no title (the page's
    /// options a panel of [`Figure::panels`] starts from).
    /// The start of panel `number` (1-based) of this page: its options without its title
    /// or curves, with the style file's `[panel.N]` section of that panel after them.
    pub(crate) fn panel_base(&self, number: usize) -> Figure {
        let mut base = Figure {
            file: None,
            curves: Vec::new(),
            ..self.clone()
        };
        base.settings.retain(|s| s.name != "title");
        base.panel_section(number)
    }

    /// This figure as panel `number` (1-based) of a panel figure: the style file's
    /// `[panel.N]` section of that panel applies after the options set so far, and the
    /// other sections are forgotten (no warning that they are unused).
    /// [`FigureGrid::panel`](crate::panels::FigureGrid::panel) does this for each panel.
    pub fn panel_section(mut self, number: usize) -> Figure {
        if let Some((_, sections)) = self.panel_sections.take()
            && let Some((_, keys)) = sections.into_iter().find(|(n, _)| *n == number)
        {
            self.settings.extend(keys);
        }
        self
    }

    /// The warning of a figure of one plot whose style file has `[panel.N]` sections.
    fn unused_sections(&self) -> Option<crate::error::Warning> {
        let (path, sections) = self.panel_sections.as_ref()?;
        // The origin of a section's key: `FILE:LINE: [panel.N] key K`.
        let line = sections
            .iter()
            .flat_map(|(_, keys)| keys.first())
            .filter_map(|k| {
                let (at, _) = k.origin.split_once(": [panel.")?;
                at.rsplit_once(':')?.1.parse::<usize>().ok()
            })
            .min()
            .unwrap_or(1);
        Some(crate::error::Warning {
            source_name: path.display().to_string(),
            line,
            message: "its [panel.N] sections apply to the panels of a panel figure (Figure::panels), not to one plot: not used".into(),
            note: false,
            routine: false,
        })
    }

    /// Fits every curve given as points (in the space of the axes: through log10 of the
    /// data on a log axis unless `fit-space` is `data`), ready to render.
    ///
    /// # Errors
    /// As [`Figure::resolved_style`], and [`Error::Numeric`] for points that cannot be
    /// fitted (naming the file and line, or the point's position for points in memory).
    pub fn fitted(&self) -> Result<FittedFigure> {
        self.clone().into_fitted(None)
    }

    /// [`Figure::fitted`], consuming the figure (no copy of its points is made), adding the
    /// time of the fit to `timings` when given.
    pub fn into_fitted(mut self, timings: Option<&mut Timings>) -> Result<FittedFigure> {
        let mut style = self.resolved_style()?;
        let mut clock = Instant::now();
        let file = self.file.take();
        let (points, plan) = self.point_file(file);
        self.curve_colors(&mut style, points.series.len());
        if style.weights.is_some() && points.weights.is_none() {
            return Err(Error::InvalidOption(
                "the weights key names a column of the point file, read with it: read the points with ReadOptions { weights: Some(..), .. }".into(),
            ));
        }
        // A molecule keeps its shape: one scale for x, y and z unless --aspect says.
        if points.kind == FileKind::Xyz && style.view.aspect == crate::view::Aspect::Auto {
            style.view.aspect = crate::view::Aspect::Equal;
        }
        // A units row under the header names the axes (`time (s)`) unless labels are given.
        if let Some((h, v)) =
            crate::view::flat_axes(crate::view::projection(style.view.projection, points.dim()).0)
        {
            if style.xlabel.is_none() {
                style.xlabel = points.axis_labels[h].clone();
            }
            if style.ylabel.is_none() {
                style.ylabel = points.axis_labels[v].clone();
            }
        }
        let options = style.fit_options(self.fit);
        let fitted = crate::fit::fit_point_file(&points, style.file_fit(options, points.dim()))?;
        drop(points);
        let mut file = self.assemble(fitted, plan)?;
        file.warnings.extend(self.unused_sections());
        if let Some(t) = timings {
            t.fit += Timings::lap(&mut clock);
        }
        Ok(FittedFigure { style, file })
    }

    /// The point file of every curve to fit (the file's, then those added as points), and
    /// for each added curve whether it was given as a spline.
    fn point_file(&self, file: Option<PointFile>) -> (PointFile, Vec<bool>) {
        let mut file = file.unwrap_or_else(|| PointFile {
            source_name: POINTS_SOURCE.to_string(),
            header: None,
            title: None,
            name_line: None,
            time_axes: [false; 3],
            x_text: Vec::new(),
            kind: FileKind::Plain,
            delimiter: Delimiter::Comma,
            curves: Vec::new(),
            series: Vec::new(),
            datasets: 0,
            warnings: Vec::new(),
            weights: None,
            axis_labels: Default::default(),
        });
        let mut plan = Vec::with_capacity(self.curves.len());
        for (source, look) in &self.curves {
            let series = file.series.len();
            let dataset = file.datasets;
            file.series.push(Series {
                name: look.name.clone(),
                dataset,
            });
            file.datasets += 1;
            match source {
                Source::Points(c) => {
                    let mut c = c.clone();
                    c.series = series;
                    c.dataset = dataset;
                    file.curves.push(c);
                    plan.push(false);
                }
                Source::Spline(_) => plan.push(true),
            }
        }
        (file, plan)
    }

    /// Gives the curves added with a colour that colour, and every other series the colour
    /// it would have had (`stroke-color`'s, cycling, or the palette's), when any added
    /// curve names one.
    fn curve_colors(&self, style: &mut Style, series: usize) {
        if self.curves.iter().all(|(_, look)| look.color.is_none()) {
            return;
        }
        let first_added = series - self.curves.len();
        let colors: Vec<Color> = (0..series)
            .map(|s| {
                s.checked_sub(first_added)
                    .and_then(|k| self.curves[k].1.color)
                    .unwrap_or_else(|| crate::scene::series_color(style, s, series))
            })
            .collect();
        style.stroke_colors = colors;
    }

    /// The fitted file with the splines given as splines in their places.
    fn assemble(&self, mut fitted: FittedFile, plan: Vec<bool>) -> Result<FittedFile> {
        let given = plan.iter().filter(|&&s| !s).count();
        let from_file = fitted.curves.len() - given;
        let mut points = fitted.curves.split_off(from_file).into_iter();
        let base_series = fitted.series.len() - self.curves.len();
        for (k, ((source, look), is_spline)) in self.curves.iter().zip(plan).enumerate() {
            let series = base_series + k;
            if !is_spline {
                if let Some(c) = points.next() {
                    fitted.curves.push(c);
                }
                continue;
            }
            let Source::Spline(spline) = source else {
                continue;
            };
            if fitted.log_coords != [false; 3] {
                return Err(Error::InvalidOption(format!(
                    "curve {}: a fitted Spline cannot be drawn on a log axis fitted in log space; add its points instead, or set fit-space data",
                    series + 1
                )));
            }
            fitted.curves.push(FittedCurve {
                spline: spline.clone(),
                lines: (1..=spline.knots().len()).collect(),
                name: look.name.clone(),
                labels: None,
                warnings: Vec::new(),
                smoothing: None,
                series,
                dataset: fitted.series[series].dataset,
                block: 0,
            });
        }
        Ok(fitted)
    }

    /// The figure as bytes of `format`.
    ///
    /// # Errors
    /// As [`Figure::fitted`] and [`FittedFigure::render`].
    pub fn render(&self, format: OutputFormat) -> Result<Vec<u8>> {
        self.fitted()?.render(format)
    }

    /// The figure as a PNG file's bytes (with its dpi in pHYs; deterministic).
    pub fn render_png(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Png)
    }

    /// The figure as an SVG document.
    pub fn render_svg(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Svg)
    }

    /// The figure as a one-page PDF.
    pub fn render_pdf(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Pdf)
    }

    /// The figure as pixels.
    pub fn render_image(&self) -> Result<Image> {
        self.fitted()?.render_image()
    }

    /// Writes the figure to `path` atomically, in the format its extension names
    /// (`.png`, `.svg`, `.pdf`).
    ///
    /// # Errors
    /// [`Error::InvalidOption`] for a name without one of those extensions; [`Error::Io`]
    /// when it cannot be written (the file is then untouched).
    ///
    /// ```no_run
    /// splinefig::Figure::new()
    ///     .curve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], Default::default())
    ///     .save("figure.pdf")?;
    /// # Ok::<(), splinefig::Error>(())
    /// ```
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let format = OutputFormat::choose(None, path)?;
        crate::util::output::write_atomic(path, &self.render(format)?)
    }
}

/// A [`Figure`] whose curves are fitted: render it once or in several formats.
///
/// ```
/// use splinefig::{Figure, Notice, OutputFormat};
///
/// // Fit once, draw in two formats, and hear what the figure chose.
/// let fitted = Figure::new().legend(true).curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).fitted()?;
/// let mut notes = Vec::new();
/// let png = fitted.render_with(OutputFormat::Png, None, |n| {
///     if let Notice::Note(t) = n { notes.push(t.to_string()) }
/// })?;
/// let svg = fitted.render(OutputFormat::Svg)?;
/// assert!(!png.is_empty() && !svg.is_empty());
/// assert!(notes.iter().any(|n| n.contains("no legend is drawn"))); // one unnamed series
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct FittedFigure {
    style: Style,
    file: FittedFile,
}

impl FittedFigure {
    /// The style it is drawn with.
    pub fn style(&self) -> &Style {
        &self.style
    }

    /// The fitted curves.
    pub fn file(&self) -> &FittedFile {
        &self.file
    }

    /// What fitting adjusted (merged duplicate points...), as warnings and notes.
    pub fn fit_notices(&self, mut report: impl FnMut(Notice<'_>)) {
        for w in &self.file.warnings {
            let text = w.to_string();
            report(if w.routine {
                Notice::Routine(&text)
            } else if w.note {
                Notice::Note(&text)
            } else {
                Notice::Warning(&text)
            });
        }
    }

    /// The figure as bytes of `format`.
    ///
    /// # Errors
    /// [`Error::LimitExceeded`] for a figure beyond the limits, [`Error::InvalidOption`]
    /// for options that cannot apply to these curves (a log axis over data that is not
    /// positive...).
    pub fn render(&self, format: OutputFormat) -> Result<Vec<u8>> {
        self.render_with(format, None, |_| {})
    }

    /// [`FittedFigure::render`], adding each phase's time to `timings` when given, and giving what the
    /// figure chose or dropped to `report` (what the CLI prints as `warning:` and `note:`).
    pub fn render_with(
        &self,
        format: OutputFormat,
        timings: Option<&mut Timings>,
        mut report: impl FnMut(Notice<'_>),
    ) -> Result<Vec<u8>> {
        let mut own = Timings::default();
        let timings = timings.unwrap_or(&mut own);
        let list = self.display_list(timings, &mut report)?;
        crate::render::encode(&list, format, &[], Some(timings))
    }

    /// The figure as pixels.
    pub fn render_image(&self) -> Result<Image> {
        let mut timings = Timings::default();
        let list = self.display_list(&mut timings, &mut |_| {})?;
        crate::render::render(&list, None)
    }

    fn display_list(
        &self,
        timings: &mut Timings,
        report: &mut impl FnMut(Notice<'_>),
    ) -> Result<crate::display::DisplayList> {
        let scene = crate::scene::build_figure(&self.file, &self.style, Some(timings))?;
        let list = crate::display::display_list(&scene, &self.style)?;
        for w in &list.warnings {
            report(Notice::Warning(w));
        }
        for n in &list.notes {
            report(Notice::Note(n));
        }
        for n in &list.routine {
            report(Notice::Routine(n));
        }
        Ok(list)
    }
}
