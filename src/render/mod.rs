//! Backends: each draws a [`DisplayList`] and knows nothing of figures.
//!
//! - [`raster`]: an RGBA image (tiny-skia, our curve rasteriser, marker sprites), for PNG;
//! - [`svg`]: an SVG 1.1 document;
//! - [`pdf`]: a one-page PDF with the fonts embedded.
//!
//! [`encode`] turns a display list into the bytes of a file of any of the formats.

pub mod pdf;
pub mod raster;
pub mod svg;
mod webfont;

use std::path::Path;

use crate::display::DisplayList;
use crate::error::{Error, Result};
use crate::image::Image;
use crate::util::timing::Timings;

/// Draws a display list into an image (pixels), adding the time of strokes, markers and
/// text to `timings` when given. [`encode`] gives the bytes of a file instead.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// use splinefig::{display::display_list, render::render, util::timing::Timings};
/// let list = display_list(&scene, &style)?;
/// let mut timings = Timings::default();
/// let image = render(&list, Some(&mut timings))?;
/// assert_eq!((image.width, image.height), (style.view.width, style.view.height));
/// assert_eq!(image.pixel(0, 0), [255, 255, 255, 255]); // the white background
/// assert_eq!(image, render(&list, None)?); // timing changes nothing
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn render(list: &DisplayList, timings: Option<&mut Timings>) -> Result<Image> {
    match timings {
        Some(t) => raster::draw(list, t),
        None => raster::draw(list, &mut Timings::default()),
    }
}

/// A figure file's format.
///
/// ```
/// use splinefig::OutputFormat;
/// use std::path::Path;
/// assert_eq!(OutputFormat::choose(None, Path::new("fig.svg"))?, OutputFormat::Svg);
/// assert_eq!(OutputFormat::choose(Some(OutputFormat::Pdf), Path::new("fig.png"))?, OutputFormat::Pdf);
/// assert!(OutputFormat::choose(None, Path::new("figure")).is_err()); // never guessed
/// # Ok::<(), splinefig::Error>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputFormat {
    /// PNG (the raster backend).
    #[cfg_attr(feature = "cli", value(help = "PNG image"))]
    Png,
    /// SVG 1.1.
    #[cfg_attr(feature = "cli", value(help = "SVG 1.1 vector image"))]
    Svg,
    /// PDF.
    #[cfg_attr(feature = "cli", value(help = "PDF document"))]
    Pdf,
}

impl OutputFormat {
    /// Every format, in the order messages list them.
    pub const ALL: [OutputFormat; 3] = [OutputFormat::Png, OutputFormat::Svg, OutputFormat::Pdf];

    /// The file extension (lower case, no dot).
    pub fn extension(self) -> &'static str {
        match self {
            OutputFormat::Png => "png",
            OutputFormat::Svg => "svg",
            OutputFormat::Pdf => "pdf",
        }
    }

    /// The format named `name` (`png`, `svg`, `pdf`, any case).
    pub fn from_name(name: &str) -> Option<OutputFormat> {
        OutputFormat::ALL
            .into_iter()
            .find(|f| f.extension().eq_ignore_ascii_case(name))
    }

    /// The format of an output path, by its extension (any case). A path without one (a
    /// device, `-`) is `None`: PNG unless a format is given. Any other extension is an
    /// error naming the supported ones.
    pub fn of_path(path: &Path) -> Result<Option<OutputFormat>> {
        let Some(ext) = path.extension() else {
            return Ok(None);
        };
        let ext = ext.to_string_lossy();
        OutputFormat::from_name(&ext).map(Some).ok_or_else(|| {
            Error::InvalidOption(format!(
                "{}: unsupported output extension .{ext}: use .png, .svg or .pdf (or --format png|svg|pdf)",
                path.display()
            ))
        })
    }

    /// The format to write `path` in: `given` (a `--format`) wins over the extension; `-`
    /// (standard output) and devices or pipes (`/dev/stdout`) are PNG unless given. A file
    /// name without a recognised extension (`out`, `.svg`) is an error with a hint: the
    /// format is never guessed for a file.
    pub fn choose(given: Option<OutputFormat>, path: &Path) -> Result<OutputFormat> {
        if let Some(f) = given {
            return Ok(f);
        }
        if path.as_os_str() == "-" {
            return Ok(OutputFormat::Png);
        }
        if let Some(f) = OutputFormat::of_path(path)? {
            return Ok(f);
        }
        let special = std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir());
        if special {
            return Ok(OutputFormat::Png);
        }
        let name = path
            .file_name()
            .map(crate::util::escape::escape_os)
            .unwrap_or_default();
        let hint = match name.strip_prefix('.') {
            Some(ext) if OutputFormat::from_name(ext).is_some() => format!(
                "\"{name}\" is a hidden file's name, not an extension: name the file, as in figure.{ext}"
            ),
            _ => "add .png, .svg or .pdf to the name, or give --format png|svg|pdf".to_string(),
        };
        Err(Error::InvalidOption(format!(
            "{}: no output format: the name has no .png, .svg or .pdf extension; {hint}",
            crate::util::escape::escape_os(path.as_os_str())
        )))
    }
}

/// The bytes of `list` as a file of `format`, with the list's PNG compression and SVG text
/// mode, adding the time of each phase to `timings` when given; `texts` are recorded in the file (PNG tEXt chunks, an SVG comment, PDF document
/// information).
///
/// ```
/// use splinefig::display::display_list;
/// use splinefig::scene::build_figure;
/// use splinefig::render::{OutputFormat, encode};
/// use splinefig::{Style, fit::fit_point_file, parse_points};
///
/// // The steps the Figure builder takes, for tools that want the display list itself.
/// let file = parse_points(b"0 0\n1 1\n2 0\n", "p.txt", &Default::default())?;
/// let fitted = fit_point_file(&file, splinefig::FitOptions::default())?;
/// let style = Style::default();
/// let list = display_list(&build_figure(&fitted, &style, None)?, &style)?;
/// let pdf = encode(&list, OutputFormat::Pdf, &[], None)?;
/// assert!(pdf.starts_with(b"%PDF"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn encode(
    list: &DisplayList,
    format: OutputFormat,
    texts: &[(&str, &str)],
    timings: Option<&mut Timings>,
) -> Result<Vec<u8>> {
    let mut own = Timings::default();
    let timings = timings.unwrap_or(&mut own);
    match format {
        OutputFormat::Png => {
            let image = raster::draw(list, timings)?;
            let mut clock = std::time::Instant::now();
            let png =
                crate::image::png::encode_png_with_text(&image, list.dpi, list.compression, texts)?;
            timings.encode += Timings::lap(&mut clock);
            Ok(png)
        }
        OutputFormat::Svg => {
            let mut clock = std::time::Instant::now();
            let comment: Vec<String> = texts.iter().map(|(k, v)| format!("{k}: {v}")).collect();
            let comment = comment.join("; ");
            let svg = svg::svg(
                list,
                list.svg_text,
                (!comment.is_empty()).then_some(comment.as_str()),
            );
            timings.encode += Timings::lap(&mut clock);
            Ok(svg.into_bytes())
        }
        OutputFormat::Pdf => {
            let mut clock = std::time::Instant::now();
            let pdf = pdf::pdf(list, texts)?;
            timings.encode += Timings::lap(&mut clock);
            Ok(pdf)
        }
    }
}
