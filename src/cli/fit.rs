//! `fit`, `sample`, `explain`, and the input and fit options every fitting command shares.

use std::path::PathBuf;

use crate::report::{SampleFormat, TableFormat};
use crate::style::FitSpace;
use crate::view::Scale;
use crate::{
    EndCondition, FitOptions, Parameterization, ReadOptions, input::ColumnRef, input::Delimiter,
    input::IndexSelection,
};
use clap::{Args, ValueEnum};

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
    #[arg(long, value_enum, default_value_t = crate::explain::ExplainFormat::Text)]
    pub format: crate::explain::ExplainFormat,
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

impl ExplainArgs {
    /// The explain options.
    pub fn options(&self) -> crate::explain::ExplainOptions {
        crate::explain::ExplainOptions {
            per_segment: self.per_segment as usize,
            coord: match self.coord {
                CoordArg::X => Some(0),
                CoordArg::Y => Some(1),
                CoordArg::Z => Some(2),
                CoordArg::All => None,
            },
            format: self.format,
        }
    }
}

/// Options shared by every command that fits one file: the input and the fit.
#[derive(Debug, Args)]
pub struct InputArgs {
    /// Point file (CSV, TSV or whitespace columns; blank lines separate curves); `-` reads stdin.
    pub file: PathBuf,

    #[command(flatten, next_help_heading = "Reading and fitting")]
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
#[derive(Clone, Debug, Args)]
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

    /// One series per distinct value of this column (header name or 1-based number), in
    /// order of first appearance, named by the value: tidy tables with a group column
    /// (seaborn's anscombe.csv `dataset`, penguins.csv `species`).
    #[arg(long, value_name = "COLUMN")]
    pub group: Option<ColumnRef>,

    /// Read dates and times in this strftime layout (`'%d/%m/%Y %H:%M'`, as gnuplot's
    /// `set timefmt`); without it ISO 8601 dates and times (`2012-01-01`,
    /// `2012-01-01T06:30:00`) are recognised. Times are seconds since 1970-01-01 UTC.
    #[arg(long, value_name = "FORMAT")]
    pub timefmt: Option<String>,

    /// Another marker of a missing value, besides an empty field, `?` and NaN (repeatable).
    /// A row with a missing coordinate breaks the curve there.
    #[arg(long, value_name = "STR")]
    pub missing: Vec<String>,

    /// What a row with a missing coordinate does to its curve: break it there (the
    /// default), or join the curve across it (the row is left out).
    #[arg(long, value_enum, default_value_t = crate::input::Gaps::Break)]
    pub gaps: crate::input::Gaps,

    /// Numbers use a decimal comma (`1,5`), as European spreadsheets export them with `;`.
    #[arg(long)]
    pub decimal_comma: bool,

    /// Skip this many lines at the top of the file before reading (an instrument's
    /// settings, a preamble); messages keep the file's line numbers.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub skip_rows: usize,

    /// The thousands separator of numbers whose digits are grouped by three: `,` `.` `'`
    /// `_` or ' ' (`1.234.567,5` with `.` and --decimal-comma). Without it, quoted fields
    /// of a comma-separated file with grouping commas (`"25,649"`) are read so, with a note.
    #[arg(long, value_name = "SEP", value_parser = parse_thousands)]
    pub thousands: Option<u8>,

    /// Also print the routine notes: the line read as the header, the aspect chosen, a
    /// hint that `--param x` exists. What was dropped, skipped or guessed prints always.
    #[arg(short, long, help_heading = "Output")]
    pub verbose: bool,

    /// Field separator (default: detected from the data lines).
    #[arg(long, value_enum, default_value_t = DelimiterArg::Auto)]
    pub delimiter: DelimiterArg,

    /// Parameterization: t_i = i (uniform), cumulative chord length, its square root
    /// (centripetal), the file's `t` column, or x (y as a function of x) [default: uniform]
    #[arg(long, value_enum)]
    pub param: Option<Parameterization>,

    /// End condition ("boundary"): natural (S'' = 0), not-a-knot, clamped (needs
    /// --start-tangent/--end-tangent) or periodic (a closed curve) [default: natural;
    /// periodic with --closed]
    #[arg(long, value_enum)]
    pub bc: Option<BcArg>,

    /// Close the curve: the same as --bc periodic.
    #[arg(long)]
    pub closed: bool,

    /// Smooth instead of interpolating: auto (lambda by generalised cross-validation),
    /// lambda=V (the penalty's weight, >= 0), df=V (effective degrees of freedom, 2 < V <= n,
    /// as R's smooth.spline) or rms=V (the root-mean-square residual, a known noise level).
    /// Minimises sum w_i |P_i - f(t_i)|^2 + lambda * integral |f''|^2 dt, as scipy's
    /// make_smoothing_spline; natural ends.
    #[arg(long, value_name = "auto|lambda=V|df=V|rms=V", value_parser = parse_smoothing)]
    pub smooth: Option<crate::Smoothing>,

    /// Weights of the points for --smooth, from this column (header name or 1-based
    /// number): positive finite numbers (1 / variance for measurements of known error).
    #[arg(long, value_name = "COLUMN")]
    pub weights: Option<ColumnRef>,

    /// dP/dt at the first point, for --bc clamped (with --param x, one number: dy/dx).
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        value_name = "X,Y[,Z]",
        allow_negative_numbers = true
    )]
    pub start_tangent: Option<Vec<f64>>,

    /// dP/dt at the last point, for --bc clamped (with --param x, one number: dy/dx).
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        value_name = "X,Y[,Z]",
        allow_negative_numbers = true
    )]
    pub end_tangent: Option<Vec<f64>>,
}

/// `--thousands`' value: one separator character.
fn parse_thousands(s: &str) -> Result<u8, String> {
    match s {
        "," | "." | "'" | "_" | " " => Ok(s.as_bytes()[0]),
        "comma" => Ok(b','),
        "dot" | "point" => Ok(b'.'),
        "apostrophe" => Ok(b'\''),
        "space" => Ok(b' '),
        _ => Err(format!(
            "expected one of , . ' _ or a space (or comma, dot, apostrophe, space), not \"{s}\""
        )),
    }
}

/// `--smooth`'s value.
fn parse_smoothing(s: &str) -> Result<crate::Smoothing, String> {
    s.parse()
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

    #[command(flatten)]
    pub scales: ScaleArgs,

    /// Output format.
    #[arg(long, value_enum, default_value_t = TableFormat::Table)]
    pub format: TableFormat,

    /// With --format json: leave out the arc_length fields (per curve and segment), a third
    /// of the time of a big fit.
    #[arg(long)]
    pub no_arc_length: bool,
}

/// The axis scales a fit is meant for: on a log axis the spline goes through log10 of the
/// data, as `render` fits it.
#[derive(Debug, Args)]
pub struct ScaleArgs {
    /// Fit x as a log axis shows it: through log10 x (fit and sample write it as log10_x /
    /// `log10_axes`; sample writes data units).
    #[arg(long, value_enum, default_value_t = Scale::Linear)]
    pub xscale: Scale,

    /// Fit y as a log axis shows it: through log10 y.
    #[arg(long, value_enum, default_value_t = Scale::Linear)]
    pub yscale: Scale,

    /// Where splines are fitted on a log axis: axis (through log10 of the data) or data.
    #[arg(long, value_enum, default_value_t = FitSpace::Axis)]
    pub fit_space: FitSpace,
}

impl ScaleArgs {
    /// The coordinates fitted in log space.
    pub fn log_coords(&self) -> [bool; 3] {
        let axis = self.fit_space == FitSpace::Axis;
        [
            axis && self.xscale == Scale::Log,
            axis && self.yscale == Scale::Log,
            false,
        ]
    }
}

/// `splinefig sample`.
#[derive(Debug, Args)]
pub struct SampleArgs {
    #[command(flatten)]
    pub input: InputArgs,

    #[command(flatten)]
    pub scales: ScaleArgs,

    /// Equal parameter steps per segment (the article uses 4) [default: 4, unless
    /// --tolerance, --arc-step or --arc-count is given]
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
    #[arg(long, value_enum, default_value_t = SampleFormat::Csv)]
    pub format: SampleFormat,
}

impl SampleArgs {
    /// The sampling mode from the (mutually exclusive) flags.
    pub fn mode(&self) -> crate::flatten::SampleMode {
        use crate::flatten::SampleMode;
        if let Some(t) = self.tolerance {
            SampleMode::Tolerance(t)
        } else if let Some(s) = self.arc_step {
            SampleMode::Arc(crate::flatten::ArcSpacing::Step(s))
        } else if let Some(n) = self.arc_count {
            SampleMode::Arc(crate::flatten::ArcSpacing::Count(n))
        } else {
            SampleMode::PerSegment(self.per_segment.unwrap_or(4) as usize)
        }
    }
}

impl FitOpts {
    /// Takes the style file's fit keys (`param`, `smooth`, `weights`) for the flags not
    /// given, and clears them from `style`: a flag overrides its key, and the fit options
    /// then say everything about the fit.
    pub fn take_style_keys(&mut self, style: &mut crate::Style) {
        if self.param.is_none() {
            self.param = style.param;
        }
        if self.smooth.is_none() {
            self.smooth = style.smooth;
        }
        if self.weights.is_none() {
            self.weights = style.weights.clone();
        }
        (style.param, style.smooth, style.weights) = (None, None, None);
    }

    /// How to read the files.
    pub fn read_options(&self) -> ReadOptions {
        ReadOptions {
            columns: self.columns.clone(),
            t_column: self.param == Some(Parameterization::Column),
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
            group: self.group.clone(),
            timefmt: self.timefmt.clone(),
            weights: self.weights.clone(),
            skip_rows: self.skip_rows,
            thousands: self.thousands,
            gaps: self.gaps,
        }
    }

    /// The fit options, or a usage error naming the flags that do not fit together.
    pub fn fit_options(&self) -> Result<FitOptions, String> {
        let parameterization = self.param.unwrap_or_default();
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
                // y(x): one number is the slope dy/dx.
                Some(v) if v.len() == 1 && parameterization == Parameterization::X => {
                    if v[0].is_finite() {
                        Ok([1.0, v[0], f64::NAN])
                    } else {
                        Err(format!("{flag} must be a finite number"))
                    }
                }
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
        if self.weights.is_some() && self.smooth.is_none() {
            return Err(
                "--weights weights the points of a smoothing spline: give --smooth too (an interpolating spline goes through every point whatever its weight)"
                    .into(),
            );
        }
        Ok(FitOptions {
            parameterization,
            end_condition,
            smoothing: self.smooth.unwrap_or_default(),
        })
    }
}
