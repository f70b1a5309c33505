//! Command-line definitions (clap) and their conversion into the library's typed options.
//! No logic beyond checking that options fit together.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use splinefig::{
    Aspect, Color, ColumnRef, Compression, Delimiter, EndCondition, FitOptions, IndexSelection,
    Length, MarkerShape, OutputFormat, Parameterization, ReadOptions, Style, SvgText, View,
};

/// Smooth parametric cubic splines through points, as tables, samples and figures.
#[derive(Debug, Parser)]
#[command(name = "splinefig", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Fit splines and print their coefficients (t, value, S'', a, b, c, d per coordinate).
    Fit(FitArgs),
    /// Fit splines and print points sampled on them.
    Sample(SampleArgs),
    /// Fit splines and draw them, with markers at the points, into a PNG, SVG or PDF figure.
    Render(RenderArgs),
    /// Render many point files to PNGs in parallel (exit 1 if any failed).
    Batch(BatchArgs),
    /// Show the article's worked calculation for a point file, step by step.
    Explain(ExplainArgs),
    /// Compare two images perceptually (exit 0 same, 1 different, 2 error).
    Diff(DiffArgs),
    /// Review, accept or reject pending golden images (`*.png.new`).
    Golden(GoldenArgs),
    /// Print the default style as a TOML style file to start from.
    Style(StyleCmdArgs),
}

/// `splinefig style`.
#[derive(Debug, Args)]
pub struct StyleCmdArgs {
    /// Print the default style (every key of a style file).
    #[arg(long, required = true)]
    pub default: bool,
}

/// `splinefig diff`.
#[derive(Debug, Args)]
pub struct DiffArgs {
    /// The approved image.
    pub expected: PathBuf,

    /// The image to check.
    pub actual: PathBuf,

    /// Write a diff image here when the images differ.
    #[arg(short = 'o', long = "output", value_name = "DIFF.png")]
    pub output: Option<PathBuf>,

    /// YIQ colour-distance threshold, 0 (exact) to 1.
    #[arg(long, default_value_t = 0.1)]
    pub threshold: f64,

    /// Count anti-aliased pixels as differences.
    #[arg(long)]
    pub include_aa: bool,

    /// Pass with at most N differing pixels.
    #[arg(long, value_name = "N")]
    pub max_diff_pixels: Option<u64>,

    /// Pass with at most this fraction (0-1) of differing pixels.
    #[arg(long, value_name = "R")]
    pub max_diff_ratio: Option<f64>,

    /// Rectangles to ignore, x1:y1-x2:y2 (pixels, inclusive), comma-separated.
    #[arg(long, value_name = "x1:y1-x2:y2,...", value_delimiter = ',', value_parser = splinefig::parse_rect)]
    pub ignore: Vec<[u32; 4]>,

    /// Ignore the pixels where this image is light and opaque (same size as the images).
    #[arg(long, value_name = "MASK.png")]
    pub ignore_mask: Option<PathBuf>,

    /// Compare images of different sizes on their overlap; the rest counts as different.
    #[arg(long)]
    pub allow_size_mismatch: bool,

    /// How the diff image shows the differences.
    #[arg(long, value_enum, default_value_t = DiffStyleArg::Overlay)]
    pub diff_style: DiffStyleArg,

    /// Report format.
    #[arg(long, value_enum, default_value_t = DiffFormatArg::Text)]
    pub format: DiffFormatArg,

    /// Print nothing; only the exit code tells.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `diff --diff-style`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DiffStyleArg {
    /// Faded image with differences in red/green, anti-aliasing in yellow.
    Overlay,
    /// Differences only, transparent elsewhere.
    Mask,
    /// Expected | overlay | actual.
    SideBySide,
}

/// `diff --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DiffFormatArg {
    /// One line.
    Text,
    /// One JSON object with stable keys.
    Json,
}

/// `splinefig golden`.
#[derive(Debug, Args)]
pub struct GoldenArgs {
    /// What to do.
    #[command(subcommand)]
    pub action: GoldenAction,

    /// The golden folder.
    #[arg(long, global = true, default_value = "golden")]
    pub dir: PathBuf,
}

/// `golden review|accept|reject`.
#[derive(Debug, Subcommand)]
pub enum GoldenAction {
    /// List pending `.png.new` files with their differences from the current goldens.
    Review,
    /// Replace goldens by their pending `.png.new`.
    Accept {
        /// Golden names (paths under the folder, without `.png`).
        names: Vec<String>,
        /// Every pending golden.
        #[arg(long)]
        all: bool,
    },
    /// Delete pending `.png.new` files.
    Reject {
        /// Golden names (paths under the folder, without `.png`).
        names: Vec<String>,
        /// Every pending golden.
        #[arg(long)]
        all: bool,
    },
}

impl DiffArgs {
    /// The comparison options (the mask is read by the caller).
    pub fn options(&self) -> splinefig::DiffOptions {
        splinefig::DiffOptions {
            threshold: self.threshold,
            include_aa: self.include_aa,
            ignore: self.ignore.clone(),
            ignore_mask: None,
            allow_size_mismatch: self.allow_size_mismatch,
            style: match self.diff_style {
                DiffStyleArg::Overlay => splinefig::DiffStyle::Overlay,
                DiffStyleArg::Mask => splinefig::DiffStyle::Mask,
                DiffStyleArg::SideBySide => splinefig::DiffStyle::SideBySide,
            },
            want_image: self.output.is_some(),
        }
    }
}

/// `splinefig explain`.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    #[command(flatten)]
    pub input: InputArgs,

    /// Samples per segment in the last table (the article uses 4).
    #[arg(long, default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub per_segment: u32,

    /// Which coordinate to explain.
    #[arg(long, value_enum, default_value_t = CoordArg::All)]
    pub coord: CoordArg,

    /// Plain text, or Markdown with LaTeX formulas for reports.
    #[arg(long, value_enum, default_value_t = ExplainFormatArg::Text)]
    pub format: ExplainFormatArg,
}

/// `explain --coord`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CoordArg {
    /// x only.
    X,
    /// y only.
    Y,
    /// z only (3D files).
    Z,
    /// Every coordinate.
    All,
}

/// `explain --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ExplainFormatArg {
    /// Aligned text tables.
    Text,
    /// Markdown tables with LaTeX formulas.
    Markdown,
}

impl ExplainArgs {
    /// The explain options.
    pub fn options(&self) -> splinefig::ExplainOptions {
        splinefig::ExplainOptions {
            per_segment: self.per_segment as usize,
            coord: match self.coord {
                CoordArg::X => Some(0),
                CoordArg::Y => Some(1),
                CoordArg::Z => Some(2),
                CoordArg::All => None,
            },
            format: match self.format {
                ExplainFormatArg::Text => splinefig::ExplainFormat::Text,
                ExplainFormatArg::Markdown => splinefig::ExplainFormat::Markdown,
            },
        }
    }
}

/// Options shared by every command that fits one file: the input and the fit.
#[derive(Debug, Args)]
pub struct InputArgs {
    /// Point file (CSV, TSV or whitespace columns; blank lines separate curves); `-` reads stdin.
    pub file: PathBuf,

    #[command(flatten)]
    pub fit: FitOpts,
}

impl InputArgs {
    /// How to read the file.
    pub fn read_options(&self) -> ReadOptions {
        self.fit.read_options()
    }

    /// The fit options, or a usage error naming the flags that do not fit together.
    pub fn fit_options(&self) -> Result<FitOptions, String> {
        self.fit.fit_options()
    }
}

/// How to read columns and fit: shared by every command that fits.
#[derive(Debug, Args)]
pub struct FitOpts {
    /// Columns for x,y[,z]: header names or 1-based numbers (default: the columns named x and
    /// y, and z when the header names one; else the first two).
    #[arg(long, value_delimiter = ',', num_args = 1, value_name = "A,B[,C]")]
    pub columns: Option<Vec<ColumnRef>>,

    /// 3D data: x, y, z from the columns named so, else the first three (a file is 2D
    /// unless its header names z, --columns names three, or this is given).
    #[arg(long = "3d")]
    pub three_d: bool,

    /// Which data sets to read (blocks after two blank lines start a new one), 0-based as
    /// gnuplot's `index`: N, N:M, N:M:P, or the name of a series.
    #[arg(long, value_name = "N[:M[:P]]|NAME")]
    pub index: Option<IndexSelection>,

    /// Another marker of a missing value, besides an empty field, `?` and NaN (repeatable).
    /// A row with a missing coordinate breaks the curve there.
    #[arg(long, value_name = "STR")]
    pub missing: Vec<String>,

    /// Numbers use a decimal comma (`1,5`), as European spreadsheets export them with `;`.
    #[arg(long)]
    pub decimal_comma: bool,

    /// Field separator (default: detected from the data lines).
    #[arg(long, value_enum, default_value_t = DelimiterArg::Auto)]
    pub delimiter: DelimiterArg,

    /// Parameterization: t_i = i (uniform), cumulative chord length, its square root
    /// (centripetal), or the file's `t` column.
    #[arg(long, value_enum, default_value_t = ParamArg::Uniform)]
    pub param: ParamArg,

    /// End condition ("boundary"): natural (S'' = 0), not-a-knot, clamped (needs
    /// --start-tangent/--end-tangent) or periodic (a closed curve).
    #[arg(long, value_enum)]
    pub bc: Option<BcArg>,

    /// Close the curve: the same as --bc periodic.
    #[arg(long)]
    pub closed: bool,

    /// dP/dt at the first point, for --bc clamped.
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        value_name = "X,Y[,Z]",
        allow_negative_numbers = true
    )]
    pub start_tangent: Option<Vec<f64>>,

    /// dP/dt at the last point, for --bc clamped.
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        value_name = "X,Y[,Z]",
        allow_negative_numbers = true
    )]
    pub end_tangent: Option<Vec<f64>>,
}

/// `--delimiter`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DelimiterArg {
    /// Detect it: `;` or `,` when most data lines have one, else whitespace.
    Auto,
    /// `,` (CSV, RFC 4180 quoting).
    Comma,
    /// `;`.
    Semicolon,
    /// Every tab separates (TSV: two tabs make an empty field).
    Tab,
    /// Any run of spaces and tabs (gnuplot).
    Whitespace,
}

/// `--param`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ParamArg {
    /// t_i = i (the article's choice).
    Uniform,
    /// t_i = t_{i-1} + |P_i - P_{i-1}|.
    Chord,
    /// t_i = t_{i-1} + |P_i - P_{i-1}|^0.5.
    Centripetal,
    /// t from the column named t.
    Column,
}

/// `--bc`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BcArg {
    /// S'' = 0 at both ends.
    Natural,
    /// Third derivative continuous at the second and second-to-last knots.
    NotAKnot,
    /// End tangents given.
    Clamped,
    /// Closed curve, C2 across the seam.
    Periodic,
}

/// `splinefig fit`.
#[derive(Debug, Args)]
pub struct FitArgs {
    #[command(flatten)]
    pub input: InputArgs,

    /// Output format.
    #[arg(long, value_enum, default_value_t = FitFormatArg::Table)]
    pub format: FitFormatArg,
}

/// `fit --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FitFormatArg {
    /// Readable tables, one per curve and coordinate.
    Table,
    /// One JSON object with every curve's knots, S'' and segment coefficients.
    Json,
    /// One row per segment and coordinate.
    Csv,
}

/// `splinefig sample`.
#[derive(Debug, Args)]
pub struct SampleArgs {
    #[command(flatten)]
    pub input: InputArgs,

    /// Equal parameter steps per segment (the article uses 4; the default).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1_000_000),
          conflicts_with_all = ["tolerance", "arc_step", "arc_count"])]
    pub per_segment: Option<u32>,

    /// Flatten instead: the fewest points (near enough) whose polyline stays within T data
    /// units of the curve.
    #[arg(long, value_name = "T", allow_negative_numbers = true, conflicts_with_all = ["arc_step", "arc_count"])]
    pub tolerance: Option<f64>,

    /// With --tolerance: print the vertex count, the optimal estimate and the largest
    /// deviation to stderr.
    #[arg(long, requires = "tolerance")]
    pub stats: bool,

    /// Points every S data units along the curve (by arc length), and the end point.
    #[arg(
        long,
        value_name = "S",
        allow_negative_numbers = true,
        conflicts_with = "arc_count"
    )]
    pub arc_step: Option<f64>,

    /// N points evenly spaced along the curve by arc length, ends included.
    #[arg(long, value_name = "N")]
    pub arc_count: Option<usize>,

    /// Add dP/dt columns.
    #[arg(long)]
    pub derivatives: bool,

    /// Output format.
    #[arg(long, value_enum, default_value_t = SampleFormatArg::Csv)]
    pub format: SampleFormatArg,
}

impl SampleArgs {
    /// The sampling mode from the (mutually exclusive) flags.
    pub fn mode(&self) -> splinefig::SampleMode {
        use splinefig::SampleMode;
        if let Some(t) = self.tolerance {
            SampleMode::Tolerance(t)
        } else if let Some(s) = self.arc_step {
            SampleMode::Arc(splinefig::ArcSpacing::Step(s))
        } else if let Some(n) = self.arc_count {
            SampleMode::Arc(splinefig::ArcSpacing::Count(n))
        } else {
            SampleMode::PerSegment(self.per_segment.unwrap_or(4) as usize)
        }
    }
}

/// `sample --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SampleFormatArg {
    /// curve,segment,t,x,y[,z][,dx,dy[,dz]]
    Csv,
    /// {"curves":[{"curve":0,"samples":[...]}]}
    Json,
}

impl FitOpts {
    /// How to read the files.
    pub fn read_options(&self) -> ReadOptions {
        ReadOptions {
            columns: self.columns.clone(),
            t_column: self.param == ParamArg::Column,
            label_column: None,
            three_d: self.three_d,
            missing: self.missing.clone(),
            decimal_comma: self.decimal_comma,
            delimiter: match self.delimiter {
                DelimiterArg::Auto => None,
                DelimiterArg::Comma => Some(Delimiter::Comma),
                DelimiterArg::Semicolon => Some(Delimiter::Semicolon),
                DelimiterArg::Tab => Some(Delimiter::Tab),
                DelimiterArg::Whitespace => Some(Delimiter::Whitespace),
            },
            index: self.index.clone(),
        }
    }

    /// The fit options, or a usage error naming the flags that do not fit together.
    pub fn fit_options(&self) -> Result<FitOptions, String> {
        let parameterization = match self.param {
            ParamArg::Uniform => Parameterization::Uniform,
            ParamArg::Chord => Parameterization::ChordLength,
            ParamArg::Centripetal => Parameterization::Centripetal,
            ParamArg::Column => Parameterization::Column,
        };
        let bc = match (self.bc, self.closed) {
            (None, true) | (Some(BcArg::Periodic), _) => BcArg::Periodic,
            (Some(other), true) => {
                return Err(format!(
                    "--closed means --bc periodic; it cannot be combined with --bc {}",
                    other
                        .to_possible_value()
                        .map(|v| v.get_name().to_string())
                        .unwrap_or_default()
                ));
            }
            (Some(b), false) => b,
            (None, false) => BcArg::Natural,
        };
        let tangent = |flag: &str, v: &Option<Vec<f64>>| -> Result<[f64; 3], String> {
            match v {
                None => Err(format!("--bc clamped needs {flag} X,Y[,Z]")),
                Some(v) if !(2..=3).contains(&v.len()) => Err(format!(
                    "{flag} takes 2 or 3 numbers (X,Y[,Z]), got {}",
                    v.len()
                )),
                Some(v) if v.iter().any(|x| !x.is_finite()) => {
                    Err(format!("{flag} must be finite numbers"))
                }
                // A z not given is NaN: the fit refuses it for 3D data.
                Some(v) => Ok([v[0], v[1], v.get(2).copied().unwrap_or(f64::NAN)]),
            }
        };
        let end_condition = match bc {
            BcArg::Natural => EndCondition::Natural,
            BcArg::NotAKnot => EndCondition::NotAKnot,
            BcArg::Periodic => EndCondition::Periodic,
            BcArg::Clamped => EndCondition::Clamped {
                start: tangent("--start-tangent", &self.start_tangent)?,
                end: tangent("--end-tangent", &self.end_tangent)?,
            },
        };
        if bc != BcArg::Clamped && (self.start_tangent.is_some() || self.end_tangent.is_some()) {
            return Err("--start-tangent and --end-tangent need --bc clamped".into());
        }
        Ok(FitOptions {
            parameterization,
            end_condition,
        })
    }
}

/// `splinefig render`.
#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub input: InputArgs,

    /// Output file: .png, .svg or .pdf (any case) picks the format; `-` writes PNG to
    /// standard output (or the --format given).
    #[arg(short = 'o', long = "output", value_name = "OUT.png|svg|pdf")]
    pub output: PathBuf,

    /// Output format, over the output's extension.
    #[arg(long, value_enum)]
    pub format: Option<FormatArg>,

    /// Print where the time went (parse, fit, view, flatten, canvas, stroke, markers, text,
    /// encode, write) to stderr; the variable SPLINEFIG_TIMING=1 does the same.
    #[arg(long)]
    pub stats: bool,

    #[command(flatten)]
    pub style: StyleArgs,
}

/// `splinefig batch`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// Point files, folders (their .csv .tsv .txt .dat files) or glob patterns.
    #[arg(required = true, value_name = "INPUT")]
    pub inputs: Vec<PathBuf>,

    /// Where the figures go, mirroring the inputs' paths below the folder given.
    #[arg(long, value_name = "DIR")]
    pub out_dir: PathBuf,

    /// The figures' format: png (the default), svg or pdf; the outputs' extension follows.
    #[arg(long, value_enum, default_value_t = FormatArg::Png)]
    pub format: FormatArg,

    /// Worker threads (default: all cores).
    #[arg(short = 'j', long = "jobs", value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub jobs: Option<u32>,

    /// Also take point files from subfolders of folder inputs.
    #[arg(long)]
    pub recursive: bool,

    /// Skip inputs whose output is newer than the input (like make).
    #[arg(long)]
    pub skip_up_to_date: bool,

    /// Render only shard K of N (a stable hash of each input's relative path).
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<(u32, u32)>,

    /// Write a JSON manifest: input, output, status, error, SHA-256 and time per file.
    #[arg(long, value_name = "FILE.json")]
    pub manifest: Option<PathBuf>,

    /// One data window for every figure (computed from all inputs first).
    #[arg(long)]
    pub shared_axes: bool,

    /// No progress and no summary; only errors and the exit code.
    #[arg(short, long)]
    pub quiet: bool,

    #[command(flatten)]
    pub fit: FitOpts,

    #[command(flatten)]
    pub style: StyleArgs,
}

fn parse_shard(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("\"{s}\" is not a shard: expected K/N with 1 <= K <= N");
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (u32, u32) = (
        k.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if k == 0 || n == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// Every visual option of a figure (shared by `render` and `batch`).
#[derive(Debug, Args)]
pub struct StyleArgs {
    /// Take options from a TOML style file (keys named as these flags); flags given here
    /// override it. `splinefig style --default` prints every key.
    #[arg(long = "style", value_name = "FILE.toml")]
    pub style_file: Option<PathBuf>,

    /// Image width, pixels.
    #[arg(long, default_value_t = 1600)]
    pub width: u32,

    /// Image height, pixels.
    #[arg(long, default_value_t = 1200)]
    pub height: u32,

    /// Image size with units, converted to pixels at --dpi: 16cmx12cm, 6inx4in, 800x600.
    #[arg(long, value_name = "WxH", value_parser = parse_size, conflicts_with_all = ["width", "height"])]
    pub size: Option<(Length, Length)>,

    /// Resolution written into the PNG (pHYs), dots per inch.
    #[arg(long, default_value_t = 96.0, allow_negative_numbers = true)]
    pub dpi: f64,

    /// Empty space around the plot area: pixels, or with a unit (pt, mm, cm, in) at --dpi
    /// [default: 30pt, 40 pixels at 96 dpi].
    #[arg(long, default_value = "30pt", hide_default_value = true, value_parser = parse_length, allow_negative_numbers = true)]
    pub margin: Length,

    /// Background colour (#rgb, #rrggbb, #rrggbbaa, a CSS name) or `transparent`.
    #[arg(long, value_name = "COLOR", value_parser = Color::parse, default_value = "white")]
    pub background: Color,

    /// Curve colour (default: a colour-blind-safe palette, one colour per curve).
    #[arg(long, value_name = "COLOR", value_parser = Color::parse)]
    pub stroke_color: Option<Color>,

    /// Curve width: pixels, or with a unit (1.5pt, 0.5mm) at --dpi [default: 2.25pt, 3 pixels
    /// at 96 dpi].
    #[arg(long, default_value = "2.25pt", hide_default_value = true, value_parser = parse_length, allow_negative_numbers = true)]
    pub stroke_width: Length,

    /// Flattening tolerance, device pixels.
    #[arg(long, default_value_t = splinefig::DEFAULT_TOLERANCE, allow_negative_numbers = true)]
    pub tolerance: f64,

    /// Draw N equal parameter steps per segment instead (the article's fixed mode).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    pub per_segment: Option<u32>,

    /// Marker at each control point.
    #[arg(long, value_enum, default_value_t = MarkerArg::Circle)]
    pub marker: MarkerArg,

    /// Marker full width: pixels, or with a unit (6pt, 2mm) at --dpi [default: 9pt, 12 pixels
    /// at 96 dpi].
    #[arg(long, default_value = "9pt", hide_default_value = true, value_parser = parse_length, allow_negative_numbers = true)]
    pub marker_size: Length,

    /// Marker fill colour (default: the curve colour).
    #[arg(long, value_name = "COLOR", value_parser = Color::parse)]
    pub marker_color: Option<Color>,

    /// Marker outline colour, or `none`.
    #[arg(long, value_name = "COLOR|none", value_parser = parse_optional_color, default_value = "white")]
    pub marker_outline: OptionalColor,

    /// A different marker for the first point of each curve.
    #[arg(long, value_enum, value_name = "SHAPE")]
    pub mark_start: Option<MarkerArg>,

    /// Draw the control polygon (thin dashed lines through the points).
    #[arg(long)]
    pub polygon: bool,

    /// Projection of 3D data (default: iso for 3D, xy for 2D).
    #[arg(long, value_enum, conflicts_with_all = ["azimuth", "elevation"])]
    pub view: Option<ViewArg>,

    /// Orthographic view from this azimuth, degrees from +x towards +y (default 45).
    #[arg(long, allow_negative_numbers = true)]
    pub azimuth: Option<f64>,

    /// Orthographic view from this elevation above the xy plane, degrees (default 35.26).
    #[arg(long, allow_negative_numbers = true)]
    pub elevation: Option<f64>,

    /// Equal scales on both axes, or stretch to fill the plot area.
    #[arg(long, value_enum, default_value_t = AspectArg::Equal)]
    pub aspect: AspectArg,

    /// Fixed data window along the image's horizontal axis; what is outside is clipped.
    #[arg(
        long,
        value_name = "A,B",
        value_delimiter = ',',
        num_args = 1,
        allow_negative_numbers = true
    )]
    pub xlim: Option<Vec<f64>>,

    /// Fixed data window along the image's vertical axis; what is outside is clipped.
    #[arg(
        long,
        value_name = "C,D",
        value_delimiter = ',',
        num_args = 1,
        allow_negative_numbers = true
    )]
    pub ylim: Option<Vec<f64>>,

    /// PNG compression: fast (default), default or best.
    #[arg(long, value_enum, default_value_t = CompressionArg::Fast)]
    pub compression: CompressionArg,

    /// Draw a frame with ticks and tick labels (xy, xz, yz views).
    #[arg(long)]
    pub axes: bool,

    /// Light grid lines at the ticks (implies --axes).
    #[arg(long)]
    pub grid: bool,

    /// Title above the plot.
    #[arg(long)]
    pub title: Option<String>,

    /// Label of the horizontal axis.
    #[arg(long)]
    pub xlabel: Option<String>,

    /// Label of the vertical axis.
    #[arg(long)]
    pub ylabel: Option<String>,

    /// Text size in points (1/72 inch, scaled by --dpi).
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub font_size: f64,

    /// Short arrows of dP/dt at the knots.
    #[arg(long)]
    pub tangents: bool,

    /// Normals scaled by curvature along the curve, with their envelope.
    #[arg(long)]
    pub curvature_comb: bool,

    /// Small ticks across the curve at the knots.
    #[arg(long)]
    pub knots: bool,

    /// A label next to each control point: `index` (P0, P1, ...), `coords`, or the text of
    /// a column of the point file (header name or 1-based number).
    #[arg(long, value_name = "index|coords|COLUMN", value_parser = parse_labels)]
    pub labels: Option<splinefig::PointLabels>,

    /// A legend of the curves (names from `# name:` lines, else "curve N").
    #[arg(long)]
    pub legend: bool,

    /// SVG output: text as glyph outlines (`paths`, the default: looks the same everywhere)
    /// or as `<text>` elements (`text`: editable, needs the font).
    #[arg(long, value_enum, default_value_t = SvgTextArg::Paths)]
    pub svg_text: SvgTextArg,

    /// A TrueType or OpenType font file for all text; DejaVu Sans (embedded) fills in the
    /// glyphs it lacks.
    #[arg(long, value_name = "FILE.ttf|otf")]
    pub font: Option<PathBuf>,

    /// Tick labels with the ASCII hyphen-minus instead of the minus sign.
    #[arg(long)]
    pub ascii_minus: bool,
}

/// `--format` of figures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    /// PNG image.
    Png,
    /// SVG 1.1 vector image.
    Svg,
    /// PDF document.
    Pdf,
}

impl FormatArg {
    /// The library's format.
    pub fn format(self) -> OutputFormat {
        match self {
            FormatArg::Png => OutputFormat::Png,
            FormatArg::Svg => OutputFormat::Svg,
            FormatArg::Pdf => OutputFormat::Pdf,
        }
    }
}

/// `--svg-text`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SvgTextArg {
    /// Glyph outlines.
    Paths,
    /// `<text>` elements.
    Text,
}

fn parse_labels(s: &str) -> Result<splinefig::PointLabels, String> {
    Ok(match s.trim() {
        "index" => splinefig::PointLabels::Index,
        "coords" => splinefig::PointLabels::Coords,
        other => splinefig::PointLabels::Column(other.parse::<ColumnRef>()?),
    })
}

fn parse_length(s: &str) -> Result<Length, String> {
    Length::parse(s)
}

fn parse_size(s: &str) -> Result<(Length, Length), String> {
    Length::parse_size(s)
}

/// A colour or `none`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OptionalColor(pub Option<Color>);

fn parse_optional_color(s: &str) -> Result<OptionalColor, String> {
    if s.trim().eq_ignore_ascii_case("none") {
        Ok(OptionalColor(None))
    } else {
        Color::parse(s).map(|c| OptionalColor(Some(c)))
    }
}

/// `--marker`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MarkerArg {
    /// Filled disc.
    Circle,
    /// Filled square.
    Square,
    /// Filled square on its corner.
    Diamond,
    /// Filled triangle.
    Triangle,
    /// Diagonal cross.
    Cross,
    /// Plus sign.
    Plus,
    /// No markers.
    None,
}

/// `--view`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ViewArg {
    /// x right, y up.
    Xy,
    /// x right, z up.
    Xz,
    /// y right, z up.
    Yz,
    /// Isometric.
    Iso,
}

/// `--aspect`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AspectArg {
    /// One data unit is as long on both axes.
    Equal,
    /// Fill the plot area.
    Fill,
}

/// `--compression`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CompressionArg {
    /// Fastest, larger files.
    Fast,
    /// Balanced.
    Default,
    /// Smallest, slowest.
    Best,
}

impl MarkerArg {
    fn shape(self) -> MarkerShape {
        match self {
            MarkerArg::Circle => MarkerShape::Circle,
            MarkerArg::Square => MarkerShape::Square,
            MarkerArg::Diamond => MarkerShape::Diamond,
            MarkerArg::Triangle => MarkerShape::Triangle,
            MarkerArg::Cross => MarkerShape::Cross,
            MarkerArg::Plus => MarkerShape::Plus,
            MarkerArg::None => MarkerShape::None,
        }
    }
}

impl StyleArgs {
    /// The style: defaults, then the style file, then the flags given on the command line
    /// (`matches` tells which were given); a usage error names the flag or the key.
    pub fn style(&self, matches: &clap::ArgMatches) -> Result<Style, String> {
        let flags = self.flags()?;
        let Some(path) = &self.style_file else {
            return Ok(flags);
        };
        let mut style = Style::default();
        let file = splinefig::StyleFile::read(path).map_err(|e| e.to_string())?;
        file.apply(&mut style, &path.display().to_string())
            .map_err(|e| e.to_string())?;
        let given = |id: &str| {
            matches!(
                matches.value_source(id),
                Some(clap::parser::ValueSource::CommandLine)
            )
        };
        macro_rules! flag {
            ($($id:literal => $field:ident),* $(,)?) => {
                $( if given($id) { style.$field = flags.$field.clone(); } )*
            };
        }
        flag!(
            "width" => width, "height" => height, "size" => width, "size" => height,
            "dpi" => dpi, "margin" => margin,
            "background" => background, "stroke_color" => stroke_color,
            "stroke_width" => stroke_width, "tolerance" => tolerance,
            "per_segment" => per_segment, "marker" => marker, "marker_size" => marker_size,
            "marker_color" => marker_color, "marker_outline" => marker_outline,
            "mark_start" => mark_start, "polygon" => polygon, "aspect" => aspect,
            "xlim" => xlim, "ylim" => ylim, "compression" => compression, "axes" => axes,
            "grid" => grid, "title" => title, "xlabel" => xlabel, "ylabel" => ylabel,
            "font_size" => font_size, "tangents" => tangents,
            "curvature_comb" => curvature_comb, "knots" => knots, "labels" => labels,
            "legend" => legend, "svg_text" => svg_text, "font" => font,
            "ascii_minus" => ascii_minus,
        );
        // A font named in a style file is relative to the file's folder.
        if !given("font")
            && let (Some(f), Some(dir)) = (&style.font, path.parent())
            && f.is_relative()
        {
            style.font = Some(dir.join(f));
        }
        if given("view") || given("azimuth") || given("elevation") {
            style.view = flags.view;
        }
        // Lengths (from a flag, else the file, else the default in points) are converted at
        // the final resolution, so a 300 dpi figure looks like the 96 dpi one.
        let pick = |id: &str, flag: Length, from_file: Option<Length>| {
            match from_file {
                Some(l) if !given(id) => l,
                _ => flag,
            }
            .to_px(style.dpi)
        };
        style.margin = pick("margin", self.margin, file.margin);
        style.stroke_width = pick("stroke_width", self.stroke_width, file.stroke_width);
        style.marker_size = pick("marker_size", self.marker_size, file.marker_size);
        Ok(style)
    }

    /// The style from the flags alone.
    fn flags(&self) -> Result<Style, String> {
        let lim = |v: &Option<Vec<f64>>, flag: &str| -> Result<Option<[f64; 2]>, String> {
            match v {
                None => Ok(None),
                Some(v) if v.len() == 2 => Ok(Some([v[0], v[1]])),
                Some(v) => Err(format!("{flag} takes two numbers A,B, got {}", v.len())),
            }
        };
        let view = match (self.view, self.azimuth, self.elevation) {
            (Some(ViewArg::Xy), ..) => Some(View::Xy),
            (Some(ViewArg::Xz), ..) => Some(View::Xz),
            (Some(ViewArg::Yz), ..) => Some(View::Yz),
            (Some(ViewArg::Iso), ..) => Some(View::Iso),
            (None, None, None) => None,
            (None, a, e) => Some(View::Angles {
                azimuth: a.unwrap_or(45.0),
                elevation: e.unwrap_or((1.0 / 2f64.sqrt()).atan().to_degrees()),
            }),
        };
        Ok(Style {
            width: match self.size {
                Some((w, _)) => w.to_px(self.dpi).round().max(0.0).min(u32::MAX as f64) as u32,
                None => self.width,
            },
            height: match self.size {
                Some((_, h)) => h.to_px(self.dpi).round().max(0.0).min(u32::MAX as f64) as u32,
                None => self.height,
            },
            dpi: self.dpi,
            margin: self.margin.to_px(self.dpi),
            background: self.background,
            stroke_color: self.stroke_color,
            stroke_width: self.stroke_width.to_px(self.dpi),
            tolerance: self.tolerance,
            per_segment: self.per_segment.map(|n| n as usize),
            marker: self.marker.shape(),
            marker_size: self.marker_size.to_px(self.dpi),
            marker_color: self.marker_color,
            marker_outline: self.marker_outline.0,
            mark_start: self.mark_start.map(MarkerArg::shape),
            polygon: self.polygon,
            view,
            aspect: match self.aspect {
                AspectArg::Equal => Aspect::Equal,
                AspectArg::Fill => Aspect::Fill,
            },
            xlim: lim(&self.xlim, "--xlim")?,
            ylim: lim(&self.ylim, "--ylim")?,
            compression: match self.compression {
                CompressionArg::Fast => Compression::Fast,
                CompressionArg::Default => Compression::Default,
                CompressionArg::Best => Compression::Best,
            },
            axes: self.axes,
            grid: self.grid,
            title: self.title.clone(),
            xlabel: self.xlabel.clone(),
            ylabel: self.ylabel.clone(),
            font_size: self.font_size,
            tangents: self.tangents,
            curvature_comb: self.curvature_comb,
            knots: self.knots,
            labels: self.labels.clone(),
            legend: self.legend,
            svg_text: match self.svg_text {
                SvgTextArg::Paths => SvgText::Paths,
                SvgTextArg::Text => SvgText::Text,
            },
            font: self.font.clone(),
            ascii_minus: self.ascii_minus,
        })
    }
}
