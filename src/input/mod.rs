//! Reading point files into [`Curve`]s, the way people write them.
//!
//! # Fields
//! CSV (RFC 4180 quoting), `;`-separated, TSV, and whitespace columns; see
//! [`lexer`](self) rules in [`Delimiter`]. The delimiter is detected from the data lines
//! (a title line may differ), or given. `#` outside quotes starts a comment (gnuplot).
//! UTF-8 with or without BOM (text that is not UTF-8, in names and labels, is read as
//! Latin-1 with a warning; comments are never decoded), LF, CRLF or CR line ends.
//!
//! # Rows
//! - A **header** is a first row with at least one field that is not a number of any kind
//!   (`nan`, `inf` and `1e999` are numbers, only not allowed ones). A row of numbers is data.
//! - A first row is a **name line** (the curve's title, as airfoil files start) rather than
//!   a header when the data rows do not have its field count, or, in a whitespace file, when
//!   one of its fields starts like a number (`NACA 2412`, `FX 60-126`).
//! - Values: finite and at most [`MAX_ABS_VALUE`] in magnitude. An empty field, `?`, a
//!   `--missing` marker or `NaN` in a used column is a **missing value**: the curve breaks
//!   there (as gnuplot draws it) with a warning naming the line. Infinite or too large
//!   values are errors.
//! - A row without a used column is an error naming the line and column.
//!
//! # Blocks, data sets and series (gnuplot's data model)
//! One blank line ends a block; two end a **data set** (gnuplot's `index`). Each data set is
//! one **series** (one colour, one legend entry) whose blocks are its pieces; a block named
//! by a `# name: ...` comment before it, or by a header row opening it (gnuplot's
//! `columnheader`), starts the series of that name (blocks of the same name are one series).
//!
//! # Columns
//! 2D by default: x and y from the columns named `x` and `y` (any case), else the first two
//! columns (a column named `t` is never a coordinate). A file is 3D only when its header names
//! a `z` column, `--columns` names three, or `--3d` is given.
//!
//! # Airfoils
//! Selig files (a name line, then x y rows over the upper surface and back) need nothing
//! special. Lednicer files (a name line, a count line such as `61. 61.`, then the upper and
//! the lower surface from the leading edge, each after a blank line) are read as one contour
//! from the trailing edge over the upper surface and back, as Selig files are.
//!
//! Every row is used, or reported: no row is dropped silently.

mod airfoil;
mod assembly;
mod bulk;
mod curve;
mod hints;
mod layout;
mod lexer;
mod lvm;
mod number;
mod opening;
mod preamble;
mod reader;
mod select;
mod source;
pub(crate) mod time;
mod xyz;

use std::collections::HashMap;
use std::path::Path;

pub use crate::error::Warning;
pub use curve::{Curve, Series};
pub use lexer::Delimiter;
pub use number::MAX_ABS_VALUE;
pub use source::read_source;

use crate::error::{Error, Result};
use assembly::{Assembly, FastRow};
use lexer::{Field, Kind, Lexer};
use number::{NumberFormat, Value, classify};

/// Largest number of points read from one file (about 1.2 GB of coordinates); a bigger
/// file is refused before its memory is taken.
pub const MAX_POINTS: usize = 50_000_000;

/// A column of the point file, as given to `--columns`.
///
/// ```
/// use splinefig::input::ColumnRef;
/// assert_eq!("3".parse(), Ok(ColumnRef::Index(3)));
/// assert_eq!("north".parse(), Ok(ColumnRef::Name("north".into())));
/// assert!("0".parse::<ColumnRef>().is_err()); // columns count from 1
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ColumnRef {
    /// 1-based column number.
    Index(usize),
    /// A header name, matched case-insensitively.
    Name(String),
}

impl std::str::FromStr for ColumnRef {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let s = s.trim();
        if s.is_empty() {
            return Err("empty column name".into());
        }
        match s.parse::<usize>() {
            Ok(0) => Err("column numbers start at 1".into()),
            Ok(i) => Ok(ColumnRef::Index(i)),
            Err(_) => Ok(ColumnRef::Name(s.to_string())),
        }
    }
}

/// Which data sets to read (`--index`), as gnuplot's `index m:n:p` (0-based, inclusive).
///
/// ```
/// use splinefig::input::IndexSelection;
/// assert_eq!("1:5:2".parse(), Ok(IndexSelection::Range { first: 1, last: Some(5), step: 2 }));
/// assert_eq!("2:".parse(), Ok(IndexSelection::Range { first: 2, last: None, step: 1 }));
/// assert!("5:1".parse::<IndexSelection>().is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum IndexSelection {
    /// Data sets `first`, `first + step`, ... up to `last` (to the end when `None`).
    Range {
        /// First data set.
        first: usize,
        /// Last data set, inclusive.
        last: Option<usize>,
        /// Step, at least 1.
        step: usize,
    },
    /// The series of this name.
    Name(String),
}

impl IndexSelection {
    fn selects(&self, dataset: usize) -> bool {
        match *self {
            IndexSelection::Range { first, last, step } => {
                dataset >= first
                    && last.is_none_or(|l| dataset <= l)
                    && (dataset - first).is_multiple_of(step.max(1))
            }
            IndexSelection::Name(_) => true,
        }
    }
}

impl std::str::FromStr for IndexSelection {
    type Err = String;
    /// `N`, `N:M`, `N:M:P` (gnuplot's `index`), or a series name.
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let s = s.trim();
        if s.is_empty() {
            return Err("empty --index".into());
        }
        if !s.starts_with(|c: char| c.is_ascii_digit()) {
            return Ok(IndexSelection::Name(s.to_string()));
        }
        let parts: Vec<&str> = s.split(':').collect();
        let num = |p: &str| {
            p.trim().parse::<usize>().map_err(|_| {
                format!("\"{s}\" is not an index: expected N, N:M or N:M:P (0-based data sets)")
            })
        };
        match parts.as_slice() {
            [n] => {
                let n = num(n)?;
                Ok(IndexSelection::Range {
                    first: n,
                    last: Some(n),
                    step: 1,
                })
            }
            [a, b] | [a, b, _] => {
                let first = num(a)?;
                let last = if b.trim().is_empty() {
                    None
                } else {
                    Some(num(b)?)
                };
                let step = match parts.get(2) {
                    Some(p) => num(p)?,
                    None => 1,
                };
                if step == 0 || last.is_some_and(|l| l < first) {
                    return Err(format!(
                        "\"{s}\" is not an index: expected N:M with N <= M and a step of at least 1"
                    ));
                }
                Ok(IndexSelection::Range { first, last, step })
            }
            _ => Err(format!(
                "\"{s}\" is not an index: expected N, N:M or N:M:P (0-based data sets)"
            )),
        }
    }
}

/// How to read a point file.
///
/// ```
/// use splinefig::{ReadOptions, input::ColumnRef, parse_points};
///
/// let read = ReadOptions { columns: Some(vec![ColumnRef::Name("east".into()), ColumnRef::Index(3)]), ..Default::default() };
/// let file = parse_points(b"id,east,north\n1,10,20\n2,11,22\n", "s.csv", &read)?;
/// assert_eq!(file.curves[0].points[1][..2], [11.0, 22.0]);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// Columns to use for x, y and optionally z; `None` picks them as the module docs say.
    pub columns: Option<Vec<ColumnRef>>,
    /// Read parameter values from the column named `t`.
    pub t_column: bool,
    /// Keep the text of this column (header name or 1-based number) as point labels.
    pub label_column: Option<ColumnRef>,
    /// Read x, y and z (`--3d`): the columns named so, else the first three.
    pub three_d: bool,
    /// More missing-value markers (`--missing`), besides the empty field, `?` and `NaN`.
    pub missing: Vec<String>,
    /// `1,5` means 1.5 (`--decimal-comma`); the delimiter is then never a comma.
    pub decimal_comma: bool,
    /// The field separator; `None` detects it.
    pub delimiter: Option<Delimiter>,
    /// Read only these data sets (`--index`).
    pub index: Option<IndexSelection>,
    /// One series per distinct value of this column (header name or 1-based number), in
    /// order of first appearance, named by the value (`--group`): tidy tables that keep
    /// several series in one file.
    pub group: Option<ColumnRef>,
    /// Read time columns with this strftime format (`--timefmt '%d/%m/%Y %H:%M'`, as
    /// gnuplot's `set timefmt`); without it ISO 8601 dates and times are recognised.
    pub timefmt: Option<String>,
    /// Read a weight for every point from this column (`--weights`, for smoothing):
    /// positive finite numbers, kept by line in [`PointFile::weights`].
    pub weights: Option<ColumnRef>,
    /// Skip this many lines at the top of the file before reading anything (`--skip-rows`:
    /// an instrument's settings, a preamble), with a note; messages keep the file's line
    /// numbers.
    pub skip_rows: usize,
    /// The thousands separator of numbers written with their digits grouped by three
    /// (`--thousands`: `,` `.` `'` `_` or a space; `1.234.567,5` with `.` and a decimal
    /// comma). Without it, a quoted field of a comma-separated file whose digits are grouped
    /// with commas (`"25,649"`, as spreadsheets export them) is read so, with a note.
    pub thousands: Option<u8>,
    /// What a row with a missing coordinate does to its curve (`--gaps`).
    pub gaps: Gaps,
}

/// What a row with a missing coordinate does to its curve.
///
/// ```
/// use splinefig::{ReadOptions, input::Gaps, parse_points};
/// let text = b"x,y\n0,0\n1,\n2,1\n3,3\n";
/// let broken = parse_points(text, "gap.csv", &ReadOptions::default())?;
/// assert_eq!(broken.curves.len(), 2); // a lone point, then a curve of two
/// let joined = parse_points(text, "gap.csv", &ReadOptions { gaps: Gaps::Join, ..Default::default() })?;
/// assert_eq!(joined.curves[0].points.len(), 3);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Gaps {
    /// The curve breaks at the row: the points before and after it are separate pieces.
    #[default]
    Break,
    /// The row is left out and the curve goes on across it.
    Join,
}

/// What kind of file it was.
///
/// ```
/// use splinefig::{input::FileKind, parse_points};
/// let selig = parse_points(b"NACA 0012\n1.0 0.0\n0.5 0.06\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n", "n0012.dat", &Default::default())?;
/// assert_eq!(selig.kind, FileKind::Titled);
/// assert_eq!(selig.title.as_deref(), Some("NACA 0012"));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// Rows of numbers, with or without a header.
    Plain,
    /// A name line, then rows (Selig airfoil files, titled data).
    Titled,
    /// A Lednicer airfoil file: name line, count line, upper and lower surface.
    Lednicer,
    /// An XYZ molecule file: frames of an atom count, a comment and `El x y z` lines.
    Xyz,
}

/// The contents of a point file.
///
/// ```
/// use splinefig::{input::Delimiter, parse_points};
/// let file = parse_points(b"t;x;y\n0;1,5;2\n1;2,5;3\n", "export.csv",
///     &splinefig::ReadOptions { decimal_comma: true, ..Default::default() })?;
/// assert_eq!(file.delimiter, Delimiter::Semicolon);
/// assert_eq!(file.header.as_deref(), Some(&["t".to_string(), "x".into(), "y".into()][..]));
/// assert_eq!(file.curves[0].points[0][..2], [1.5, 2.0]); // x and y by name; t not plotted
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct PointFile {
    /// File name, or `<stdin>` for standard input.
    pub source_name: String,
    /// The header names, if the file has a header row.
    pub header: Option<Vec<String>>,
    /// The file's name line, if it has one (a default title).
    pub title: Option<String>,
    /// The first line when it was not data: its line, its text and what it was taken for.
    pub name_line: Option<NameLine>,
    /// Which coordinates (x, y, z) were read from dates or times (seconds since
    /// 1970-01-01 UTC): the figure's time axes.
    pub time_axes: [bool; 3],
    /// The original text of each x value read from a date or time, by source line.
    pub x_text: Vec<(usize, String)>,
    /// What kind of file it was.
    pub kind: FileKind,
    /// The delimiter used.
    pub delimiter: Delimiter,
    /// The curves (pieces of series), in file order; lone points included.
    pub curves: Vec<Curve>,
    /// The series, in order of appearance.
    pub series: Vec<Series>,
    /// Number of data sets in the file (before any `--index` selection).
    pub datasets: usize,
    /// Things that did not stop reading (missing values, lone points...).
    pub warnings: Vec<Warning>,
    /// The weight of every point by source line, in line order, when
    /// [`ReadOptions::weights`] names a column.
    pub weights: Option<Vec<(usize, f64)>>,
    /// Default axis labels of x, y and z: a coordinate's header name with its unit, from
    /// a units row under the header (`time (s)`); `None` without one.
    pub axis_labels: [Option<String>; 3],
}

impl PointFile {
    /// The curves' dimension: 2 or 3 (2 for a file without curves).
    pub fn dim(&self) -> usize {
        self.curves.first().map_or(2, |c| c.dim)
    }
}

/// A first line that was not read as data.
///
/// ```
/// use splinefig::parse_points;
/// let file = parse_points(b"x,y\n0,0\n1,1\n", "a.csv", &Default::default())?;
/// let first = file.name_line.expect("the header is not data");
/// assert_eq!((first.line, first.kind), (1, "header"));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NameLine {
    /// Its 1-based line.
    pub line: usize,
    /// Its text (fields joined by one space, cut to 100 characters, `MAX_LABEL`).
    pub text: String,
    /// `"name"` (the curve's name, a default title) or `"header"` (column names).
    pub kind: &'static str,
}

/// Reads a point file; `-` reads standard input.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("p.csv");
/// std::fs::write(&path, "x,y\n0,0\n1,1\n")?;
/// let file = splinefig::read_points(&path, &Default::default())?;
/// assert_eq!(file.curves[0].points.len(), 2);
/// assert!(splinefig::read_points(&dir.path().join("none.csv"), &Default::default()).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_points(path: impl AsRef<Path>, options: &ReadOptions) -> Result<PointFile> {
    let (bytes, name) = read_source(path.as_ref())?;
    parse_points(&bytes, &name, options)
}

/// Which fields of a row hold x, y, (z), t and the label.
#[derive(Debug)]
struct Layout {
    coords: Vec<usize>,
    t: Option<usize>,
    label: Option<usize>,
    group: Option<usize>,
    /// Columns a row must have.
    needed: usize,
}

/// A text from the file for people to read: UTF-8, else Latin-1.
fn decode(b: &[u8]) -> (String, bool) {
    match std::str::from_utf8(b) {
        Ok(s) => (s.to_string(), true),
        Err(_) => (b.iter().map(|&c| char::from(c)).collect(), false),
    }
}

/// `--group`: one piece and one series per distinct group value, in order of first
/// appearance, each series named by its value and holding that value's points in file
/// order.
fn regroup(pieces: Vec<Piece>, order: &HashMap<String, usize>) -> (Vec<Piece>, Vec<Series>) {
    let mut out: Vec<Piece> = Vec::new();
    let mut by_value: HashMap<String, usize> = HashMap::new();
    let mut names: Vec<String> = Vec::new();
    for p in pieces {
        let groups = p.groups.unwrap_or_default();
        for (i, g) in groups.into_iter().enumerate() {
            let k = *by_value.entry(g.clone()).or_insert_with(|| {
                names.push(g.clone());
                out.push(Piece {
                    points: Vec::new(),
                    lines: Vec::new(),
                    t: p.t.as_ref().map(|_| Vec::new()),
                    labels: p.labels.as_ref().map(|_| Vec::new()),
                    groups: None,
                    series: out.len(),
                    dataset: 0,
                    block: 0,
                });
                out.len() - 1
            });
            let q = &mut out[k];
            q.points.push(p.points[i]);
            q.lines.push(p.lines[i]);
            if let (Some(t), Some(src)) = (q.t.as_mut(), p.t.as_ref()) {
                t.push(src[i]);
            }
            if let (Some(l), Some(src)) = (q.labels.as_mut(), p.labels.as_ref()) {
                l.push(src[i].clone());
            }
        }
    }
    // In order of first appearance in the file, not of first point.
    let mut ranked: Vec<(usize, String, Piece)> = names
        .into_iter()
        .zip(out)
        .map(|(n, p)| (order.get(&n).copied().unwrap_or(usize::MAX), n, p))
        .collect();
    ranked.sort_by_key(|(rank, _, _)| *rank);
    let mut out = Vec::with_capacity(ranked.len());
    let mut series = Vec::with_capacity(ranked.len());
    for (k, (_, n, mut p)) in ranked.into_iter().enumerate() {
        p.series = k;
        out.push(p);
        series.push(Series {
            name: Some(n),
            dataset: 0,
        });
    }
    (out, series)
}

/// A whole number of 0 or more (an index column's value).
fn whole_or_zero(f: &[u8], format: &NumberFormat) -> Option<usize> {
    match classify(f, format) {
        Value::Number(v) if (0.0..=MAX_POINTS as f64).contains(&v) && v.fract() == 0.0 => {
            Some(v as usize)
        }
        _ => None,
    }
}

/// A line holding only `e`: gnuplot's end of data.
fn is_end_marker(fields: &[Field<'_>]) -> bool {
    fields.len() == 1 && number::trim(&fields[0].text) == b"e"
}

/// Text for a note: control characters escaped, at most [`MAX_LABEL`] characters.
fn shown_long(s: &str) -> String {
    crate::util::escape::escape_controls(&clip_text(s))
}

/// Longest name or label drawn from a file, characters; longer ones end in an ellipsis.
pub const MAX_LABEL: usize = 100;

/// Text from a file cut to [`MAX_LABEL`] characters, an ellipsis marking the cut: names,
/// titles and labels are cut as they are read, before any layout or shaping.
pub(crate) fn clip_text(s: &str) -> String {
    if s.chars().nth(MAX_LABEL).is_none() {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(MAX_LABEL - 1).collect();
        t.push('\u{2026}');
        t
    }
}

/// A field as shown in a message: at most 40 characters, control characters escaped.
/// Bytes that are not UTF-8 show as `\xNN`.
pub(crate) fn shown(b: &[u8]) -> String {
    let mut out = String::new();
    let mut n = 0;
    for chunk in b.utf8_chunks() {
        for c in chunk.valid().chars() {
            if n == 40 {
                out.push_str("...");
                return out;
            }
            n += 1;
            if c.is_control() {
                out.extend(c.escape_default());
            } else {
                out.push(c);
            }
        }
        for byte in chunk.invalid() {
            if n == 40 {
                out.push_str("...");
                return out;
            }
            n += 1;
            out.push_str(&format!("\\x{byte:02x}"));
        }
    }
    out
}

/// A point being collected.
struct Piece {
    points: Vec<[f64; 3]>,
    lines: Vec<usize>,
    t: Option<Vec<f64>>,
    labels: Option<Vec<String>>,
    /// The `--group` value of each point.
    groups: Option<Vec<String>>,
    series: usize,
    dataset: usize,
    block: usize,
}

/// How many missing-value warnings are given one by one; the rest are counted.
const MISSING_WARNINGS: usize = 10;

/// Parses the bytes of a point file. `source_name` is used in messages.
///
/// ```
/// use splinefig::{ReadOptions, parse_points};
///
/// let file = parse_points(b"# name: run 7\nx y\n0 0\n1 2\n\n5 5\n6 4\n", "runs.dat", &ReadOptions::default())?;
/// assert_eq!(file.curves.len(), 2); // a blank line starts a new block
/// assert_eq!(file.curves[0].lines, [3, 4]); // every point knows its line
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn parse_points(bytes: &[u8], source_name: &str, options: &ReadOptions) -> Result<PointFile> {
    if options.skip_rows == 0
        && let Some(file) = xyz::read_xyz(bytes, source_name, options)
    {
        return file;
    }
    if options.skip_rows == 0
        && let Some(table) = lvm::lvm_table(bytes)
    {
        return lvm::read_lvm(&table, source_name, options);
    }
    let mut file = Reader::new(bytes, source_name, options)?.read()?;
    if let Some(column) = &options.weights {
        file.weights = Some(read_weights(bytes, source_name, options, column, &file)?);
    }
    Ok(file)
}

/// The weight column's value on every line that gave a point: the file read again with
/// the weight column as its only coordinate, so quoting, missing values and data sets are
/// read exactly as for the points. A point without a weight, or a weight that is not a
/// positive finite number, is an error naming its line.
fn read_weights(
    bytes: &[u8],
    source_name: &str,
    options: &ReadOptions,
    column: &ColumnRef,
    file: &PointFile,
) -> Result<Vec<(usize, f64)>> {
    let again = ReadOptions {
        columns: Some(vec![column.clone(), column.clone()]),
        t_column: false,
        label_column: None,
        three_d: false,
        group: None,
        weights: None,
        ..options.clone()
    };
    let read = Reader::new(bytes, source_name, &again)?
        .read()
        .map_err(|e| match e {
            Error::Column {
                source_name,
                message,
            } => Error::Column {
                source_name,
                message: format!("--weights: {message}"),
            },
            other => other,
        })?;
    let mut weights: Vec<(usize, f64)> = read
        .curves
        .iter()
        .flat_map(|c| c.lines.iter().copied().zip(c.points.iter().map(|p| p[0])))
        .collect();
    weights.sort_by_key(|w| w.0);
    for c in &file.curves {
        for &line in &c.lines {
            match weights.binary_search_by_key(&line, |w| w.0) {
                Ok(i) if weights[i].1 > 0.0 && weights[i].1.is_finite() => {}
                found => {
                    return Err(Error::Parse {
                        source_name: source_name.to_string(),
                        line,
                        column: None,
                        message: match found {
                            Ok(i) => format!(
                                "--weights needs positive finite weights, but this point's is {}",
                                crate::util::numfmt::fmt_sig6(weights[i].1)
                            ),
                            Err(_) => "--weights: this point has no weight (the field is missing or not a number)".to_string(),
                        },
                    });
                }
            }
        }
    }
    Ok(weights)
}

struct Reader<'a> {
    bytes: &'a [u8],
    source_name: &'a str,
    options: &'a ReadOptions,
    eol: u8,
    delimiter: Delimiter,
    format: NumberFormat,
    warnings: Vec<Warning>,
    latin1_warned: bool,
    /// The column of x, once known, and which columns held times.
    x_col: Option<usize>,
    time_cols: Vec<usize>,
    x_text: Vec<(usize, String)>,
    /// Where reading starts: the byte offset and the count of lines skipped before it
    /// (`--skip-rows`).
    skip: (usize, usize),
    /// The keys of the instrument settings found above the data and skipped (empty when
    /// none were).
    settings: Vec<String>,
    /// More title lines of a titled file, skipped before its data: line and text.
    titles_skipped: Vec<(usize, String)>,
    /// Whether the note on a number with grouped digits was given.
    grouped_noted: bool,
    /// Plain rows in bulk, when they may be read on several threads.
    bulk: Option<bulk::Bulk>,
}

/// What the first rows say about the file.
#[derive(Debug, Default)]
struct Opening {
    /// The line of the first content row.
    first_line: usize,
    header: Option<Vec<String>>,
    title: Option<String>,
    /// Point counts of the upper and lower surface of a Lednicer file.
    lednicer: Option<(usize, usize)>,
    /// The line of the Lednicer count line.
    count_line: usize,
    /// Line and field count of the first data row.
    first_data: Option<(usize, usize)>,
    /// A plotting-box line after the name line (UIUC files: `-2.0 3.0 -2.5 3.5`).
    box_line: Option<usize>,
    /// The header's first column is an index (pandas' `to_csv`, R's `write.csv`).
    index_column: bool,
    /// How a header of another length than the data rows goes with their fields.
    header_fit: Option<HeaderFit>,
    /// A row of units under the header: its line and its fields.
    units: Option<(usize, Vec<String>)>,
}

/// How a header whose field count is not the data rows' goes with their fields.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum HeaderFit {
    /// One name fewer than the fields: the first field of each row is its row name (R's
    /// `write.table`), skipped.
    RowNames,
    /// Trailing empty names (a spreadsheet's trailing comma) over absent fields.
    TrailingEmpty,
    /// Any other count: the names go with the first columns, by position.
    ByPosition {
        /// How many names the header has.
        names: usize,
        /// How many fields the first data row has.
        fields: usize,
    },
}

/// Pushes with a fallible reservation: running out of memory is an error, not an abort.
#[inline]
fn push<T>(v: &mut Vec<T>, item: T, source_name: &str) -> Result<()> {
    if v.len() == v.capacity() && v.try_reserve(v.len().max(64)).is_err() {
        return Err(Error::LimitExceeded(format!(
            "{source_name}: out of memory after {} points",
            v.len()
        )));
    }
    v.push(item);
    Ok(())
}

fn column_label(header: Option<&[String]>, index: usize) -> String {
    match header.and_then(|h| h.get(index)) {
        Some(name) if !name.is_empty() => {
            format!("column {} \"{}\"", index + 1, shown(name.as_bytes()))
        }
        _ => format!("column {}", index + 1),
    }
}

#[cfg(test)]
mod tests;
