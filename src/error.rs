//! The one error type of the library.

use std::path::PathBuf;

/// Every failure a user of the library can cause.
///
/// Input errors carry the source (file name, or `<stdin>`), the 1-based line and,
/// where one field is at fault, the 1-based column, so a message can point at the
/// exact place. The CLI reports every error with exit code 2.
///
/// ```
/// use splinefig::{Error, ReadOptions, parse_points};
///
/// let e = parse_points(b"x,y\n0,0\n1,oops\n", "data.csv", &ReadOptions::default()).unwrap_err();
/// match &e {
///     Error::Parse { source_name, line, column, .. } => {
///         assert_eq!((source_name.as_str(), *line, *column), ("data.csv", 3, Some(3)));
///     }
///     other => panic!("{other}"),
/// }
/// assert!(e.to_string().starts_with("data.csv:3:3:"));
/// ```
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A golden image check failed: the image differs, the golden is missing, or an update
    /// wrote it ([`crate::golden::check`]). The message names the files and the next step.
    #[error("{message}")]
    Golden {
        /// The golden's name (its path under the golden folder, without extension).
        name: String,
        /// What happened.
        failure: GoldenFailure,
        /// The whole message.
        message: String,
    },

    /// A low-level fit ([`crate::CubicSpline::fit`]) failed: points and knots given
    /// directly, so there is no file or line to name.
    #[error("{0}")]
    Fit(#[from] FitFailure),

    /// An input file could not be read. From a bare [`std::io::Error`] (`?` on `std::fs`
    /// in a function returning this error) the path is empty and the message the
    /// operating system's alone.
    #[error("{}{source}", path_prefix(path))]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },

    /// An output file could not be written (nothing is left behind; an existing file is untouched).
    #[error("{}: {source}", path.display())]
    Output {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        #[source]
        source: std::io::Error,
    },

    /// A point file is malformed at one place (bad number, ragged row, binary data...).
    #[error("{source_name}:{line}{}: {message}", column.map(|c| format!(":{c}")).unwrap_or_default())]
    Parse {
        /// File name or `<stdin>`.
        source_name: String,
        /// 1-based line.
        line: usize,
        /// 1-based column (character) where the field at fault starts, when one is.
        column: Option<usize>,
        /// What was expected and what was found.
        message: String,
    },

    /// A point file holds no data rows at all (empty, comments only, or header only).
    #[error("{source_name}: {message}")]
    NoData {
        /// File name or `<stdin>`.
        source_name: String,
        /// What the file held instead.
        message: String,
    },

    /// No curve of a file has two distinct points, so there is nothing to fit.
    #[error("{source_name}:{line}: a curve needs at least 2 distinct points, found {found}{note}")]
    TooFewPoints {
        /// File name or `<stdin>`.
        source_name: String,
        /// First line of the (first) curve.
        line: usize,
        /// Number of distinct points found in that curve.
        found: usize,
        /// Why, when the file says more (missing values that broke the curve), else empty.
        note: String,
    },

    /// A periodic (closed) curve needs at least 3 distinct points.
    #[error(
        "{source_name}:{line}: a closed (periodic) curve needs at least 3 distinct points, found {found}"
    )]
    TooFewPointsForClosed {
        /// File name or `<stdin>`.
        source_name: String,
        /// First line of the curve.
        line: usize,
        /// Number of distinct points found.
        found: usize,
    },

    /// `--columns` or `--param column` names a column the file does not have.
    #[error("{source_name}: {message}")]
    Column {
        /// File name or `<stdin>`.
        source_name: String,
        /// Which column was asked for and which exist.
        message: String,
    },

    /// An option value is out of its domain (tolerance, tangent dimension, conflicting options...).
    #[error("{0}")]
    InvalidOption(String),

    /// The arithmetic of a fit or a sampling left the range of `f64` (inputs too extreme).
    #[error("{source_name}:{line}: {message}")]
    Numeric {
        /// File name or `<stdin>`.
        source_name: String,
        /// First line of the curve concerned.
        line: usize,
        /// What overflowed.
        message: String,
    },

    /// A computation would exceed a documented safety limit (e.g. vertices per curve).
    #[error("{0}")]
    LimitExceeded(String),

    /// Manifests of a batch's shards that do not fit together, every reason listed.
    #[error("the shards do not fit together: {}", problems.join("; "))]
    ShardsDoNotFit {
        /// One line per problem (a manifest, a shard or an input named in each).
        problems: Vec<String>,
    },
}

impl Error {
    /// True for errors caused by the input data, the input files or the options (exit
    /// code 2 in the CLI), false for limits and output failures.
    pub fn is_input_error(&self) -> bool {
        !matches!(self, Error::LimitExceeded(_) | Error::Output { .. })
    }
}

/// The library's result type.
///
/// ```
/// fn first_point(text: &[u8]) -> splinefig::Result<[f64; 3]> {
///     let file = splinefig::parse_points(text, "memory", &Default::default())?;
///     Ok(file.curves[0].points[0])
/// }
/// assert_eq!(first_point(b"1 2\n3 4\n")?, [1.0, 2.0, 0.0]);
/// assert!(first_point(b"1 x\n").is_err());
/// # Ok::<(), splinefig::Error>(())
/// ```
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Why a low-level fit failed; [`crate::fit::fit_curve`] turns it into an [`Error`] with line numbers.
/// It is a [`std::error::Error`], so `?` takes it into `Box<dyn Error>` or `anyhow`.
///
/// ```
/// use splinefig::spline::FitFailure;
/// use splinefig::{CubicSpline, FitOptions};
/// let points = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
/// let err = CubicSpline::fit(&points, 2, vec![0.0, 0.0], FitOptions::default()).unwrap_err();
/// assert_eq!(err, FitFailure::KnotsNotIncreasing(1));
/// assert_eq!(err.to_string(), "knot 1 is not greater than knot 0");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FitFailure {
    /// Fewer points than the end condition needs.
    #[error("too few points for the end condition")]
    TooFewPoints,
    /// Knot `i` is not greater than knot `i - 1`.
    #[error("knot {0} is not greater than knot {prev}", prev = .0.saturating_sub(1))]
    KnotsNotIncreasing(usize),
    /// The arithmetic left the range of f64.
    #[error("the fit left the range of f64 (values too large)")]
    NonFinite,
    /// The memory for the fit could not be had.
    #[error("no memory for the fit")]
    OutOfMemory,
    /// `dim` is not 2 or 3, or there is not one knot per point.
    #[error("the fit needs dim 2 or 3 and one knot per point")]
    BadShape,
}

/// Why a golden check failed ([`Error::Golden`]).
///
/// ```
/// use splinefig::golden::GoldenFailure;
/// let f = GoldenFailure::Differs { pixels: 12 };
/// assert!(matches!(f, GoldenFailure::Differs { pixels } if pixels == 12));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum GoldenFailure {
    /// There is no golden of that name (and updates are off).
    Missing,
    /// The image differs from its golden in this many pixels, more than allowed.
    Differs {
        /// Pixels beyond the tolerance.
        pixels: u64,
    },
    /// An update (`UPDATE_GOLDEN=1` or `=new`) wrote the golden, or the image pending review,
    /// here; the check still fails, so that the run says so.
    Written {
        /// The file written.
        path: PathBuf,
    },
}

/// Something in the input or the fit worth telling the user that did not stop the work.
///
/// ```
/// use splinefig::parse_points;
/// let file = parse_points(b"0 0\n1 1\n2 NaN\n3 3\n4 4\n", "gaps.dat", &Default::default())?;
/// let w = &file.warnings[0]; // column 2 is missing (NaN): the curve is broken here
/// assert_eq!((w.source_name.as_str(), w.line, w.note), ("gaps.dat", 3, false));
/// assert!(w.to_string().starts_with("gaps.dat:3: "));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// File name or `<stdin>`.
    pub source_name: String,
    /// The 1-based line the warning is about.
    pub line: usize,
    /// What happened.
    pub message: String,
    /// A note rather than a warning: what the reader took a line for (a name line, a
    /// header, a count line, the end of the data), said so that nothing disappears
    /// without a word.
    pub note: bool,
    /// A routine note: a reading that is the ordinary one (a header row of names, a
    /// name line), said only when asked (the CLI's `-v`). Always a note.
    pub routine: bool,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.source_name, self.line, self.message)
    }
}

/// `path: ` before a message, or nothing for an empty path.
fn path_prefix(path: &std::path::Path) -> String {
    if path.as_os_str().is_empty() {
        String::new()
    } else {
        format!("{}: ", path.display())
    }
}

/// `?` on `std::fs` and `std::io` in a function that returns [`Error`].
///
/// ```
/// fn size(path: &str) -> splinefig::Result<u64> {
///     Ok(std::fs::metadata(path)?.len())
/// }
/// let e = size("no/such/file.csv").unwrap_err();
/// assert!(matches!(e, splinefig::Error::Io { .. }));
/// ```
impl From<std::io::Error> for Error {
    fn from(source: std::io::Error) -> Error {
        Error::Io {
            path: PathBuf::new(),
            source,
        }
    }
}
