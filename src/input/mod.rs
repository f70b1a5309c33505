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
mod lexer;
mod number;
pub(crate) mod time;

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

pub use lexer::Delimiter;
pub use number::MAX_ABS_VALUE;

use crate::error::{Error, Result};
use lexer::{Field, Kind, Lexer};
use number::{NumberFormat, Value, classify};

/// Largest number of points read from one file (about 1.2 GB of coordinates); a bigger
/// file is refused before its memory is taken.
pub const MAX_POINTS: usize = 50_000_000;

/// One curve read from a point file: a piece of a series (a block, or the part of a block
/// between missing values).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Curve {
    /// The name of its series, if the file names it.
    pub name: Option<String>,
    /// The points in file order, in data units; `z` is 0 for 2D curves.
    pub points: Vec<[f64; 3]>,
    /// 2 or 3.
    pub dim: usize,
    /// Parameter values from the file's `t` column, when asked for.
    pub t: Option<Vec<f64>>,
    /// The text of the label column for every point, when asked for (`--labels COLUMN`).
    pub labels: Option<Vec<String>>,
    /// The 1-based source line of every point.
    pub lines: Vec<usize>,
    /// Index of its series in [`PointFile::series`].
    pub series: usize,
    /// Its data set (0-based, as gnuplot's `index` counts).
    pub dataset: usize,
    /// Its block within the data set (0-based).
    pub block: usize,
}

impl Curve {
    /// A 2D or 3D curve of `points` on lines 1, 2, ..., in series 0.
    pub fn new(points: Vec<[f64; 3]>, dim: usize) -> Curve {
        Curve {
            lines: (1..=points.len()).collect(),
            points,
            dim,
            ..Curve::default()
        }
    }

    /// True when the curve is a lone point: one point, or points that all coincide.
    /// It has no segments; the renderer draws only its marker.
    pub fn is_lone_point(&self) -> bool {
        self.points.len() < 2 || self.points.iter().all(|p| *p == self.points[0])
    }
}

/// A series: what gets one colour and one legend entry.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Series {
    /// From a `# name:` line, a header row opening a block, or the file's name line.
    pub name: Option<String>,
    /// The data set it starts in.
    pub dataset: usize,
}

/// A column of the point file, as given to `--columns`.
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
}

/// Something in the input worth telling the user that did not stop the work.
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
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.source_name, self.line, self.message)
    }
}

/// What kind of file it was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// Rows of numbers, with or without a header.
    Plain,
    /// A name line, then rows (Selig airfoil files, titled data).
    Titled,
    /// A Lednicer airfoil file: name line, count line, upper and lower surface.
    Lednicer,
}

/// The contents of a point file.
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
}

/// A first line that was not read as data.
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
pub fn read_points(path: &Path, options: &ReadOptions) -> Result<PointFile> {
    let (bytes, name) = read_source(path)?;
    parse_points(&bytes, &name, options)
}

/// The bytes of a point file (`-`: standard input) and its name for messages, read with
/// fallible allocation (a file too big for memory is an error, not an abort).
pub fn read_source(path: &Path) -> Result<(Vec<u8>, String)> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let (bytes, name) = if path.as_os_str() == "-" {
        (
            read_bounded(std::io::stdin().lock(), 0).map_err(io)?,
            "<stdin>".to_string(),
        )
    } else {
        let file = std::fs::File::open(path).map_err(io)?;
        let len = file.metadata().map(|m| m.len()).unwrap_or(0);
        (
            read_bounded(file, len).map_err(io)?,
            path.display().to_string(),
        )
    };
    Ok((bytes, name))
}

/// Reads everything, taking memory with `try_reserve` so that a file too big for memory is
/// an error, not an abort.
fn read_bounded(mut r: impl Read, hint: u64) -> std::io::Result<Vec<u8>> {
    let too_big = || {
        std::io::Error::new(
            std::io::ErrorKind::OutOfMemory,
            "the file is too large to read into memory",
        )
    };
    let mut buf: Vec<u8> = Vec::new();
    buf.try_reserve_exact(
        usize::try_from(hint)
            .map_err(|_| too_big())?
            .saturating_add(1),
    )
    .map_err(|_| too_big())?;
    // Into memory already reserved: for a file of known size one `read_to_end` fills it
    // (never growing the buffer, which would abort when memory runs out); otherwise a chunk
    // at a time into capacity reserved fallibly.
    if hint > 0 {
        r.read_to_end(&mut buf)?;
        if buf.len() < buf.capacity() {
            return Ok(buf);
        }
    }
    loop {
        if buf.len() == buf.capacity() {
            buf.try_reserve(buf.len().max(64 * 1024))
                .map_err(|_| too_big())?;
        }
        let room = (buf.capacity() - buf.len()) as u64;
        if (&mut r).take(room).read_to_end(&mut buf)? == 0 {
            return Ok(buf);
        }
    }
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
fn regroup(pieces: Vec<Piece>) -> (Vec<Piece>, Vec<Series>) {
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
    let series = names
        .into_iter()
        .map(|n| Series {
            name: Some(n),
            dataset: 0,
        })
        .collect();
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
    crate::escape::escape_controls(&clip_text(s))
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
pub fn parse_points(bytes: &[u8], source_name: &str, options: &ReadOptions) -> Result<PointFile> {
    Reader::new(bytes, source_name, options)?.read()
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
}

impl<'a> Reader<'a> {
    fn new(bytes: &'a [u8], source_name: &'a str, options: &'a ReadOptions) -> Result<Reader<'a>> {
        if let Some(pos) = memchr::memchr(0, bytes) {
            let line = 1 + memchr::memchr_iter(b'\n', &bytes[..pos]).count();
            return Err(Error::Parse {
                source_name: source_name.to_string(),
                line,
                column: None,
                message: "binary data (a NUL byte): expected a text file of numbers in columns"
                    .into(),
            });
        }
        let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
        let eol = lexer::line_end(bytes);
        let delimiter = match options.delimiter {
            Some(Delimiter::Comma) if options.decimal_comma => {
                return Err(Error::InvalidOption(
                    "--decimal-comma cannot be used with --delimiter comma".into(),
                ));
            }
            Some(d) => d,
            None => lexer::detect(bytes, eol, options.decimal_comma),
        };
        Ok(Reader {
            bytes,
            source_name,
            options,
            eol,
            delimiter,
            format: NumberFormat {
                decimal_comma: options.decimal_comma,
                missing: options
                    .missing
                    .iter()
                    .map(|m| number::trim(m.as_bytes()).to_vec())
                    .filter(|m| !m.is_empty())
                    .collect(),
            },
            warnings: Vec::new(),
            latin1_warned: false,
            x_col: None,
            time_cols: Vec::new(),
            x_text: Vec::new(),
        })
    }

    fn err(&self, line: usize, column: Option<usize>, message: String) -> Error {
        Error::Parse {
            source_name: self.source_name.to_string(),
            line,
            column,
            message,
        }
    }

    fn say(&mut self, line: usize, message: String, note: bool) {
        self.warnings.push(Warning {
            source_name: self.source_name.to_string(),
            line,
            message,
            note,
        });
    }

    fn warn(&mut self, line: usize, message: String) {
        self.say(line, message, false);
    }

    fn note(&mut self, line: usize, message: String) {
        self.say(line, message, true);
    }

    /// Text for names and labels, warning once when it is not UTF-8.
    fn text(&mut self, b: &[u8], line: usize) -> String {
        let (s, utf8) = decode(b);
        if !utf8 && !self.latin1_warned {
            self.latin1_warned = true;
            self.warn(
                line,
                "text that is not UTF-8 was read as Latin-1 (save the file as UTF-8 to avoid this)"
                    .into(),
            );
        }
        s
    }

    fn lexer(&self) -> Lexer<'a> {
        Lexer::new(self.bytes, self.delimiter, self.eol, 1)
    }

    /// The next record, with lexing errors turned into messages.
    fn next(
        &self,
        lx: &mut Lexer<'a>,
        fields: &mut Vec<Field<'a>>,
    ) -> Result<Option<lexer::Record<'a>>> {
        lx.next_record(fields).map_err(|q| {
            let (line, col) = lexer::position(self.bytes, self.eol, 0, 1, q.at);
            self.err(
                line,
                Some(col),
                "a quoted field opens here and never closes: expected a closing \"".into(),
            )
        })
    }

    fn read(mut self) -> Result<PointFile> {
        let opening = self.opening()?;
        let layout = self.layout(&opening)?;
        self.x_col = layout.coords.first().copied();
        if opening.index_column && self.options.columns.is_none() && !layout.coords.contains(&0) {
            let name = opening
                .header
                .as_ref()
                .and_then(|h| h.first())
                .filter(|n| !n.is_empty())
                .map_or("an empty name".to_string(), |n| {
                    format!("\"{}\"", shown(n.as_bytes()))
                });
            self.note(
                opening.first_line,
                format!(
                    "column 1 ({name}, rows numbered 0, 1, 2...) is an index column (as pandas and R write it): it is skipped; --columns chooses others"
                ),
            );
        }
        let names = opening.header.clone();
        let names = names.as_deref();
        let dim = layout.coords.len();
        let mut lx = self.lexer();
        let mut fields: Vec<Field<'a>> = Vec::new();
        let mut asm = Assembly::new(opening.title.clone(), &layout);
        let mut name_line = None;
        if let Some(h) = &opening.header {
            let text = clip_text(&h.join(", "));
            self.note(
                opening.first_line,
                format!(
                    "line {} is a header: {}",
                    opening.first_line,
                    shown_long(&text)
                ),
            );
            name_line = Some(NameLine {
                line: opening.first_line,
                text,
                kind: "header",
            });
        } else if let Some(t) = &opening.title {
            self.note(
                opening.first_line,
                format!(
                    "line {} \"{}\" is the curve's name",
                    opening.first_line,
                    shown_long(t)
                ),
            );
            name_line = Some(NameLine {
                line: opening.first_line,
                text: t.clone(),
                kind: "name",
            });
        }
        if let Some((a, b)) = opening.lednicer {
            self.note(
                opening.count_line,
                format!(
                    "line {} is a Lednicer count line: {a} points on the upper surface, {b} on the lower",
                    opening.count_line
                ),
            );
        }
        // The opening rows that are not data: a header or name line, a Lednicer count line.
        let skip = usize::from(opening.header.is_some() || opening.title.is_some())
            + usize::from(opening.lednicer.is_some())
            + usize::from(opening.box_line.is_some());
        if let Some(l) = opening.box_line {
            self.note(
                l,
                format!("line {l} has more numbers than the rows after it (a plotting box): it is not a point"),
            );
        }
        let titled = opening.title.is_some() && opening.lednicer.is_none();
        let mut text_after_data: Option<usize> = None;
        let mut content = 0usize;
        let mut first_data: Option<(usize, usize)> = None; // (line, field count)
        let mut wide_warned = false;
        let mut missing_warned = 0usize;
        let mut missing_more: Option<(usize, usize)> = None; // (count, last line)
        let fast = FastRow::new(&layout, self.delimiter, self.options.decimal_comma);
        let mut values = [0.0f64; 4];

        loop {
            // Plain rows in one pass; anything else takes the general path below.
            if let (Some(f), Some((_, width))) = (&fast, first_data)
                && content >= skip
                && let Some((n, next)) = f.read(self.bytes, lx.pos(), self.eol, &mut values)
                && n <= width
            {
                let line = lx.line();
                lx.skip_line(next);
                content += 1;
                asm.row();
                asm.started = true;
                let p = [values[0], values[1], if dim == 3 { values[2] } else { 0.0 }];
                asm.point(line, p, values[3], None, None, self.source_name)?;
                continue;
            }
            let Some(rec) = self.next(&mut lx, &mut fields)? else {
                break;
            };
            let line = rec.line;
            match rec.kind {
                Kind::Blank => {
                    asm.blank();
                    continue;
                }
                Kind::Comment(c) => {
                    let c = number::trim(c);
                    if let Some(name) = c.strip_prefix(b"name:") {
                        let name = clip_text(&self.text(number::trim(name), line));
                        if !name.is_empty() {
                            asm.pending_name = Some(name);
                        }
                    }
                    continue;
                }
                Kind::Data => {}
            }
            if is_end_marker(&fields) {
                // gnuplot's end of data.
                let rest = &self.bytes[lx.pos().min(self.bytes.len())..];
                let more = rest.iter().any(|c| !c.is_ascii_whitespace());
                self.note(
                    line,
                    format!(
                        "line {line} \"e\" ends the data (gnuplot's end-of-data line){}",
                        if more {
                            "; the lines after it are not read"
                        } else {
                            ""
                        }
                    ),
                );
                break;
            }
            content += 1;
            if content <= skip {
                continue;
            }
            asm.row();
            // A titled file (an airfoil): text rows before the contour are more title
            // lines, rows of dots are placeholders, and the first text row after it ends
            // the contour (free-text notes follow).
            if titled {
                let numeric = layout.coords.iter().all(|&c| {
                    fields
                        .get(c)
                        .is_some_and(|f| classify(&f.text, &self.format).is_numeric())
                });
                if !numeric {
                    let dots = fields.iter().all(|f| {
                        let t = number::trim(&f.text);
                        !t.is_empty() && t.iter().all(|&c| c == b'.')
                    });
                    let text: Vec<String> = fields
                        .iter()
                        .map(|f| self.text(number::trim(&f.text), line))
                        .collect();
                    let text = shown_long(&text.join(" "));
                    if dots {
                        self.note(
                            line,
                            format!("line {line} \"{text}\" is a placeholder row: skipped"),
                        );
                        continue;
                    }
                    if !asm.started {
                        self.note(
                            line,
                            format!("line {line} \"{text}\" is another title line: skipped"),
                        );
                        continue;
                    }
                    text_after_data = Some(line);
                    break;
                }
            }
            // A block may open with its own header row (gnuplot's `columnheader`): no
            // number of any kind in any field.
            if asm.at_block_start && asm.started {
                let kinds = || fields.iter().map(|f| classify(&f.text, &self.format));
                if kinds().all(|v| !v.is_numeric()) && kinds().any(|v| v == Value::Text) {
                    if asm.pending_name.is_none() {
                        let y = layout.coords.get(1).copied().unwrap_or(0);
                        let f = fields.get(y).or(fields.first());
                        let name = f.map(|f| f.text.to_vec()).unwrap_or_default();
                        let name = clip_text(&self.text(number::trim(&name), line));
                        asm.pending_name = Some(name).filter(|n| !n.is_empty());
                    }
                    continue;
                }
            }
            asm.started = true;
            if fields.len() < layout.needed && asm.total > 0 && self.is_last_row(&lx) {
                // A short last row (a file cut off while written): skipped, as gnuplot
                // does, and said.
                self.note(
                    line,
                    format!(
                        "the last row has {} field{} where {} columns are read: it is skipped",
                        fields.len(),
                        if fields.len() == 1 { "" } else { "s" },
                        layout.needed
                    ),
                );
                continue;
            }
            if fields.len() < layout.needed {
                let name = column_label(names, layout.needed - 1);
                let (l, col) = lexer::position(
                    self.bytes,
                    self.eol,
                    rec.start,
                    line,
                    self.record_end(&fields, rec.start),
                );
                return Err(self.err(
                    l,
                    Some(col),
                    format!(
                        "expected {} columns (up to {name}), found {}",
                        layout.needed,
                        fields.len()
                    ),
                ));
            }
            match first_data {
                None => first_data = Some((line, fields.len())),
                Some((first_line, n))
                    if !wide_warned
                        && fields.len() > n
                        && fields[n..]
                            .iter()
                            .any(|f| !number::trim(&f.text).is_empty()) =>
                {
                    wide_warned = true;
                    self.warn(
                        line,
                        format!(
                            "{} fields where the first data row (line {first_line}) has {n}; the extra fields are not used{}",
                            fields.len(),
                            if dim == 2 && n == 2 {
                                " (--3d or --columns x,y,z reads a third column)"
                            } else {
                                ""
                            }
                        ),
                    );
                }
                _ => {}
            }
            // The values this row gives.
            let mut p = [0.0f64; 3];
            let mut gap: Option<(usize, &'static str)> = None;
            for (k, &col) in layout.coords.iter().enumerate() {
                match self.value(&fields[col], col, names, &rec)? {
                    Some(v) => p[k] = v,
                    None => {
                        gap.get_or_insert((col, self.missing_kind(&fields[col])));
                    }
                }
            }
            let mut t = 0.0;
            if let Some(col) = layout.t {
                match self.value(&fields[col], col, names, &rec)? {
                    Some(v) => t = v,
                    None => {
                        gap.get_or_insert((col, self.missing_kind(&fields[col])));
                    }
                }
            }
            if let Some((col, what)) = gap {
                // A missing value breaks the curve here.
                asm.end_piece();
                if missing_warned < MISSING_WARNINGS {
                    missing_warned += 1;
                    let name = column_label(names, col);
                    self.warn(
                        line,
                        format!("{name} is missing ({what}): the curve is broken here"),
                    );
                } else {
                    let (n, _) = missing_more.unwrap_or((0, line));
                    missing_more = Some((n + 1, line));
                }
                continue;
            }
            let label = layout.label.map(|col| {
                let raw = fields
                    .get(col)
                    .map(|f| number::trim(&f.text).to_vec())
                    .unwrap_or_default();
                clip_text(&self.text(&raw, line))
            });
            let group = layout.group.map(|col| {
                let raw = fields
                    .get(col)
                    .map(|f| number::trim(&f.text).to_vec())
                    .unwrap_or_default();
                clip_text(&self.text(&raw, line))
            });
            asm.point(line, p, t, label, group, self.source_name)?;
        }
        asm.end_piece();
        if let Some(l) = text_after_data {
            // Count what is left unread.
            let rest = memchr::memchr_iter(self.eol, &self.bytes[lx.pos().min(self.bytes.len())..])
                .count();
            self.note(
                l,
                format!(
                    "the contour ends at line {l}, the first text after it: line {l} and the {rest} lines after it (notes) are not read"
                ),
            );
        }
        if let Some((n, last)) = missing_more {
            self.warn(
                last,
                format!("and {n} more rows with missing values (the last on this line)"),
            );
        }
        let started = asm.started;
        let datasets = if started { asm.dataset + 1 } else { 0 };
        let Assembly {
            mut pieces,
            mut series,
            ..
        } = asm;

        if pieces.is_empty() {
            let message = if content > 0 && !started && opening.header.is_some() {
                "a header row but no data rows: expected rows of numbers".to_string()
            } else if content > 0 && !started && opening.title.is_some() {
                "a name line but no data rows: expected rows of numbers".to_string()
            } else if started {
                "every row has a missing value: nothing to draw".to_string()
            } else if memchr::memchr(b'#', self.bytes).is_some() {
                "only comments, no data rows: expected rows of numbers".to_string()
            } else {
                "the file is empty: expected rows of numbers (x y, or x y z)".to_string()
            };
            return Err(Error::NoData {
                source_name: self.source_name.to_string(),
                message,
            });
        }

        if layout.group.is_some() {
            (pieces, series) = regroup(pieces);
        }
        let mut kind = if opening.title.is_some() {
            FileKind::Titled
        } else {
            FileKind::Plain
        };
        if let Some(counts) = opening.lednicer {
            pieces = airfoil::join_lednicer(pieces, counts, opening.count_line, self.source_name)?;
            kind = FileKind::Lednicer;
        }

        let mut curves: Vec<Curve> = pieces
            .into_iter()
            .map(|p| Curve {
                name: series[p.series].name.clone(),
                points: p.points,
                dim,
                t: p.t,
                labels: p.labels,
                lines: p.lines,
                series: p.series,
                dataset: p.dataset,
                block: p.block,
            })
            .collect();

        if let Some(sel) = &self.options.index {
            let keep = |c: &Curve| match sel {
                IndexSelection::Name(n) => c.name.as_deref() == Some(n.as_str()),
                _ => sel.selects(c.dataset),
            };
            curves.retain(keep);
            if curves.is_empty() {
                let names: Vec<String> = series
                    .iter()
                    .filter_map(|s| s.name.as_deref())
                    .take(20)
                    .map(|n| format!("\"{}\"", shown(n.as_bytes())))
                    .collect();
                return Err(Error::InvalidOption(match sel {
                    IndexSelection::Name(n) => format!(
                        "--index: {} has no series named \"{}\"{}",
                        self.source_name,
                        shown(n.as_bytes()),
                        if names.is_empty() {
                            String::new()
                        } else {
                            format!("; it has {}", names.join(", "))
                        }
                    ),
                    _ => format!(
                        "--index selects no data set: {} has {datasets} (0 to {})",
                        self.source_name,
                        datasets.saturating_sub(1)
                    ),
                }));
            }
            // Renumber the series that are left.
            let mut renumber: HashMap<usize, usize> = HashMap::new();
            let mut kept = Vec::new();
            for c in &mut curves {
                let n = *renumber.entry(c.series).or_insert_with(|| {
                    kept.push(series[c.series].clone());
                    kept.len() - 1
                });
                c.series = n;
            }
            series = kept;
        }

        if curves.iter().all(Curve::is_lone_point) {
            let first = &curves[0];
            let broken: Vec<String> = self
                .warnings
                .iter()
                .filter(|w| w.message.contains("is missing"))
                .map(|w| w.line.to_string())
                .collect();
            return Err(Error::TooFewPoints {
                source_name: self.source_name.to_string(),
                line: first.lines[0],
                found: 1,
                note: if broken.is_empty() {
                    String::new()
                } else {
                    format!(
                        " (missing values broke the curve on line {})",
                        broken.join(", ")
                    )
                },
            });
        }
        for curve in curves.iter_mut().filter(|b| b.is_lone_point()) {
            let what = if curve.points.len() == 1 {
                "a block of 1 point".to_string()
            } else {
                format!("a block of {} coincident points", curve.points.len())
            };
            self.warnings.push(Warning {
                source_name: self.source_name.to_string(),
                line: curve.lines[0],
                message: format!("{what} is kept as a lone point (marker only, no curve)"),
                note: false,
            });
            curve.points.truncate(1);
            curve.lines.truncate(1);
            if let Some(t) = curve.t.as_mut() {
                t.truncate(1);
            }
            if let Some(l) = curve.labels.as_mut() {
                l.truncate(1);
            }
        }
        self.warnings.sort_by_key(|w| w.line);
        Ok(PointFile {
            source_name: self.source_name.to_string(),
            header: opening.header,
            title: opening.title,
            name_line,
            time_axes: {
                let mut axes = [false; 3];
                for (k, c) in layout.coords.iter().enumerate() {
                    axes[k] = self.time_cols.contains(c);
                }
                axes
            },
            x_text: std::mem::take(&mut self.x_text),
            kind,
            delimiter: self.delimiter,
            curves,
            series,
            datasets,
            warnings: self.warnings,
        })
    }

    /// True when no data row follows the lexer's position.
    fn is_last_row(&self, lx: &Lexer<'a>) -> bool {
        let mut lx = lx.clone();
        let mut fields = Vec::new();
        loop {
            match lx.next_record(&mut fields) {
                Ok(Some(r)) if r.kind == Kind::Data => return is_end_marker(&fields),
                Ok(Some(_)) => {}
                Ok(None) | Err(_) => return true,
            }
        }
    }

    /// Byte offset just past the last field of a record (for "found N columns" positions).
    fn record_end(&self, fields: &[Field<'_>], start: usize) -> usize {
        fields.last().map_or(start, |f| {
            let mut end = f.at + f.text.len();
            // A quoted field's closing quote.
            if self.bytes.get(f.at) == Some(&b'"') {
                end += 2;
            }
            end
        })
    }

    fn missing_kind(&self, f: &Field<'_>) -> &'static str {
        match classify(&f.text, &self.format) {
            Value::NaN => "NaN",
            _ if number::trim(&f.text).is_empty() => "an empty field",
            _ if number::trim(&f.text) == b"?" => "?",
            _ => "a missing-value marker",
        }
    }

    /// The number in field `f` (column `col`), `None` for a missing value, or the error.
    #[inline]
    fn value(
        &mut self,
        f: &Field<'_>,
        col: usize,
        names: Option<&[String]>,
        rec: &lexer::Record<'_>,
    ) -> Result<Option<f64>> {
        let v = classify(&f.text, &self.format);
        if let Value::Number(x) = v
            && (self.options.timefmt.is_none() || !self.time_cols.contains(&col))
        {
            return Ok(Some(x));
        }
        if matches!(v, Value::Missing | Value::NaN) {
            return Ok(None);
        }
        let (line, c) = lexer::position(self.bytes, self.eol, rec.start, rec.line, f.at);
        let name = column_label(names, col);
        let text = shown(number::trim(&f.text));
        // A date or time: seconds since 1970 UTC.
        if let Ok(raw) = std::str::from_utf8(number::trim(&f.text)) {
            let secs = match &self.options.timefmt {
                Some(fmt) => match time::parse_with(fmt, raw) {
                    Ok(secs) => Some(secs),
                    Err(why) if self.time_cols.contains(&col) || matches!(v, Value::Text) => {
                        return Err(self.err(
                            line,
                            Some(c),
                            format!(
                                "{name}: \"{text}\" does not match --timefmt '{}': {why}",
                                shown(fmt.as_bytes())
                            ),
                        ));
                    }
                    Err(_) => None,
                },
                None => time::parse_iso(raw),
            };
            if let Some(secs) = secs {
                if !self.time_cols.contains(&col) {
                    self.time_cols.push(col);
                }
                if Some(col) == self.x_col {
                    self.x_text.push((rec.line, raw.to_string()));
                }
                return Ok(Some(secs));
            }
        }
        let message = match v {
            Value::Infinite => format!("{name}: expected a finite number, found \"{text}\""),
            Value::TooLarge => {
                format!("{name}: value {text} is too large: expected a magnitude of at most 1e150")
            }
            _ => {
                let hint = if !self.format.decimal_comma
                    && f.text.contains(&b',')
                    && matches!(
                        classify(
                            &f.text,
                            &NumberFormat {
                                decimal_comma: true,
                                missing: Vec::new()
                            }
                        ),
                        Value::Number(_)
                    ) {
                    " (a decimal comma? use --decimal-comma)"
                } else if !self.delimiter.comments_anywhere() && f.text.contains(&b'#') {
                    " (in CSV only a line that starts with # is a comment)"
                } else {
                    ""
                };
                format!("{name}: expected a number, found \"{text}\"{hint}")
            }
        };
        Err(self.err(line, Some(c), message))
    }

    /// Looks at the first content rows: header, name line, Lednicer count line.
    fn opening(&mut self) -> Result<Opening> {
        let mut lx = self.lexer();
        let mut fields = Vec::new();
        // Up to three content records, and whether a blank line followed the second.
        let mut rows: Vec<(usize, Vec<Vec<u8>>)> = Vec::new();
        let mut blank_after_second = false;
        while rows.len() < 3 {
            let Some(rec) = self.next(&mut lx, &mut fields)? else {
                break;
            };
            match rec.kind {
                Kind::Blank if rows.len() == 2 => blank_after_second = true,
                Kind::Data if is_end_marker(&fields) => break,
                Kind::Data => {
                    rows.push((rec.line, fields.iter().map(|f| f.text.to_vec()).collect()))
                }
                _ => {}
            }
        }
        let mut out = Opening::default();
        let Some((line0, first)) = rows.first() else {
            return Ok(out);
        };
        out.first_line = *line0;
        let values: Vec<Value> = first.iter().map(|f| classify(f, &self.format)).collect();
        if !values.contains(&Value::Text) {
            out.first_data = Some((*line0, first.len()));
            return Ok(out);
        }
        let data_count = rows.get(1).map(|r| r.1.len());
        // A first line whose columns being read are numbers, with the data rows' field count,
        // is data, whatever its other fields hold (a label, a hex colour, a date).
        if let Some(selected) = self.selected_columns()
            && data_count.is_none_or(|n| n == first.len())
            && selected
                .iter()
                .all(|&i| first.get(i).is_some_and(|f| self.is_value(f)))
        {
            out.first_data = Some((*line0, first.len()));
            return Ok(out);
        }
        out.first_data = rows.get(1).map(|(l, r)| (*l, r.len()));
        let number_like = |f: &[u8]| {
            let f = number::trim(f);
            let f = f.strip_prefix(b"-").or(f.strip_prefix(b"+")).unwrap_or(f);
            let f = f.strip_prefix(b".").unwrap_or(f);
            f.first().is_some_and(u8::is_ascii_digit)
        };
        // Column names are distinct identifiers (a whitespace file's `A18 (original)` is a
        // name, not two columns).
        let identifiers = {
            let ident = |f: &[u8]| {
                let f = number::trim(f);
                f.first()
                    .is_some_and(|&c| c.is_ascii_alphanumeric() || c == b'_' || c >= 0x80)
                    && !f.contains(&b'(')
                    && !f.contains(&b')')
            };
            let mut seen: Vec<&[u8]> = first.iter().map(|f| number::trim(f)).collect();
            seen.sort_unstable();
            seen.dedup();
            first.iter().all(|f| ident(f)) && seen.len() == first.len()
        };
        let whole = |f: &[u8]| match classify(f, &self.format) {
            Value::Number(v) if v >= 2.0 && v <= MAX_POINTS as f64 && v.fract() == 0.0 => {
                Some(v as usize)
            }
            _ => None,
        };
        // A Lednicer count line after the first line, the surfaces' point counts: the first
        // line is the name, whatever words it has (`DAE-31 AIRFOIL`).
        let counts = match rows.get(1) {
            Some((_, c)) if blank_after_second && c.len() == 2 => {
                match (whole(&c[0]), whole(&c[1])) {
                    (Some(a), Some(b)) => Some((a, b)),
                    _ => None,
                }
            }
            _ => None,
        };
        let named = data_count.is_some_and(|n| n != first.len())
            || (self.delimiter == Delimiter::Whitespace
                && data_count.is_some()
                && (first.iter().any(|f| number_like(f)) || !identifiers));
        // After a line that is plainly a name, the count line is trusted (and checked
        // against the surfaces later); after one that looks like column names, only when
        // the surfaces that follow have those point counts.
        let lednicer = counts.filter(|&c| named || self.block_sizes_after(2) == Some(c));
        let is_name_line = named || lednicer.is_some();
        if !is_name_line {
            let names: Vec<String> = first
                .iter()
                .map(|f| self.text(number::trim(f), *line0))
                .collect();
            // An index column: an empty (or `rownames`, `Unnamed: 0`) first name over rows
            // numbered from 0 or 1.
            let index_name = names
                .first()
                .is_some_and(|n| n.is_empty() || n == "rownames" || n == "Unnamed: 0");
            let numbered = rows[1..]
                .iter()
                .map(|(_, r)| r.first().and_then(|f| whole_or_zero(f, &self.format)))
                .collect::<Option<Vec<usize>>>()
                .is_some_and(|v| {
                    !v.is_empty() && v[0] <= 1 && v.windows(2).all(|w| w[1] == w[0] + 1)
                });
            out.index_column = index_name && numbered && names.len() > 2;
            out.header = Some(names);
            return Ok(out);
        }
        // The name line is the whole line's text (fields joined as written).
        // Cut to the drawn limit as it is read: a megabyte of name line costs no layout.
        let mut title = String::new();
        for f in first {
            if title.chars().count() > MAX_LABEL {
                break;
            }
            if !title.is_empty() {
                title.push(' ');
            }
            let f = number::trim(f);
            let mut cut = f.len().min(4 * (MAX_LABEL + 1));
            while cut < f.len() && cut > 0 && f[cut] & 0xc0 == 0x80 {
                cut -= 1; // not inside a UTF-8 character
            }
            title.push_str(&self.text(&f[..cut], *line0));
        }
        let title = clip_text(&title);
        out.title = Some(title).filter(|t| !t.is_empty());
        // Lednicer: a count line of two whole numbers, a blank line, then the surfaces
        // (with those point counts).
        if let (Some((a, b)), Some((line1, _))) = (lednicer, rows.get(1)) {
            out.lednicer = Some((a, b));
            out.count_line = *line1;
            out.first_data = rows.get(2).map(|(l, r)| (*l, r.len()));
            return Ok(out);
        }
        // A plotting box (UIUC: `-2.0 3.0 -2.5 3.5`): numbers, more of them than the data
        // rows after it have.
        if let (Some((line1, r1)), Some((line2, r2))) = (rows.get(1), rows.get(2))
            && r1.len() > r2.len()
            && r2.len() >= 2
            && r1
                .iter()
                .all(|f| matches!(classify(f, &self.format), Value::Number(_)))
        {
            out.box_line = Some(*line1);
            out.first_data = Some((*line2, r2.len()));
            return Ok(out);
        }
        // More title lines: the first data row is the first whose read columns are numbers.
        if let Some(selected) = self.selected_columns()
            && let Some((l, r)) = rows[1..].iter().find(|(_, r)| {
                selected.iter().all(|&i| {
                    r.get(i)
                        .is_some_and(|f| matches!(classify(f, &self.format), Value::Number(_)))
                })
            })
        {
            out.first_data = Some((*l, r.len()));
        }
        Ok(out)
    }

    /// True for a number, or a date or time (ISO 8601, or matching `--timefmt`).
    fn is_value(&self, f: &[u8]) -> bool {
        if matches!(classify(f, &self.format), Value::Number(_)) {
            return true;
        }
        let Ok(text) = std::str::from_utf8(number::trim(f)) else {
            return false;
        };
        match &self.options.timefmt {
            Some(fmt) => time::parse_with(fmt, text).is_ok(),
            None => time::parse_iso(text).is_some(),
        }
    }

    /// The sizes of the first two blocks of data rows after the first `skip` content rows
    /// (blocks end at blank lines), for telling a Lednicer count line from data.
    fn block_sizes_after(&self, skip: usize) -> Option<(usize, usize)> {
        let mut lx = self.lexer();
        let mut fields = Vec::new();
        let (mut content, mut sizes, mut run) = (0usize, Vec::new(), 0usize);
        while let Ok(Some(rec)) = lx.next_record(&mut fields) {
            match rec.kind {
                Kind::Data => {
                    content += 1;
                    if content > skip {
                        run += 1;
                    }
                }
                Kind::Blank if run > 0 => {
                    sizes.push(run);
                    run = 0;
                    if sizes.len() == 2 {
                        break;
                    }
                }
                _ => {}
            }
        }
        if run > 0 && sizes.len() < 2 {
            sizes.push(run);
        }
        match sizes[..] {
            [a, b, ..] => Some((a, b)),
            _ => None,
        }
    }

    /// The columns that will be read when the file has no header (0-based): the ones
    /// `--columns` numbers, else the first two (three with `--3d`). `None` when a header is
    /// needed to know them (a column named in `--columns` or `--labels`, `--param column`).
    fn selected_columns(&self) -> Option<Vec<usize>> {
        let o = self.options;
        if o.t_column
            || matches!(o.label_column, Some(ColumnRef::Name(_)))
            || matches!(o.group, Some(ColumnRef::Name(_)))
        {
            return None;
        }
        match &o.columns {
            Some(cols) => cols
                .iter()
                .map(|c| match c {
                    ColumnRef::Index(i) => Some(i - 1),
                    ColumnRef::Name(_) => None,
                })
                .collect(),
            None => Some((0..if o.three_d { 3 } else { 2 }).collect()),
        }
    }

    fn layout(&self, opening: &Opening) -> Result<Layout> {
        let options = self.options;
        let header = opening.header.as_deref();
        let source_name = self.source_name;
        let column_err = |message: String| Error::Column {
            source_name: source_name.to_string(),
            message,
        };
        let find = |name: &str| -> Option<usize> {
            header.and_then(|h| h.iter().position(|c| c.eq_ignore_ascii_case(name)))
        };
        let field_count = opening.first_data.map_or(0, |(_, n)| n);
        let available = || match header {
            Some(h) => {
                let mut names: Vec<String> =
                    h.iter().take(20).map(|n| shown(n.as_bytes())).collect();
                if h.len() > 20 {
                    names.push(format!("... ({} in all)", h.len()));
                }
                format!("the header has: {}", names.join(", "))
            }
            None => format!("the file has no header row and {field_count} columns"),
        };
        let t = if options.t_column {
            match find("t") {
                Some(i) => Some(i),
                None => {
                    return Err(column_err(format!(
                        "--param column needs a column named \"t\"; {}",
                        available()
                    )));
                }
            }
        } else {
            None
        };
        let resolve = |c: &ColumnRef, what: &str| -> Result<usize> {
            match c {
                // A header name that is a number (seaborn's seaice.csv has a column `1979`)
                // is matched as a name first.
                ColumnRef::Index(i) if find(&i.to_string()).is_some() => {
                    Ok(find(&i.to_string()).unwrap_or(i - 1))
                }
                ColumnRef::Index(i) => Ok(i - 1),
                ColumnRef::Name(n) => find(n).ok_or_else(|| {
                    column_err(format!(
                        "{what}no column named \"{}\"; {}",
                        shown(n.as_bytes()),
                        available()
                    ))
                }),
            }
        };
        let coords: Vec<usize> = if let Some(cols) = &options.columns {
            if !(2..=3).contains(&cols.len()) {
                return Err(Error::InvalidOption(format!(
                    "--columns takes 2 or 3 columns (x,y or x,y,z), got {}",
                    cols.len()
                )));
            }
            if options.three_d && cols.len() == 2 {
                return Err(Error::InvalidOption(
                    "--3d needs three columns: give --columns X,Y,Z".into(),
                ));
            }
            cols.iter().map(|c| resolve(c, "")).collect::<Result<_>>()?
        } else if let (Some(x), Some(y)) = (find("x"), find("y")) {
            let mut c = vec![x, y];
            match find("z") {
                Some(z) => c.push(z),
                None if options.three_d => {
                    return Err(column_err(format!(
                        "--3d: the header names x and y but no z column; {}",
                        available()
                    )));
                }
                None => {}
            }
            c
        } else {
            let want = if options.three_d { 3 } else { 2 };
            // An index column (pandas, R) is skipped; a column named `t` is the parameter
            // only when enough other columns are left (`t,counts` is two columns of data).
            let first = usize::from(opening.index_column);
            let others = (first..field_count)
                .filter(|&i| find("t") != Some(i))
                .count();
            let skip_t = !options.t_column && others >= want;
            let candidates: Vec<usize> = (first..field_count.max(want))
                .filter(|&i| Some(i) != t && (find("t") != Some(i) || !skip_t))
                .take(want)
                .collect();
            let usable = (0..field_count).filter(|i| candidates.contains(i)).count();
            if usable < want && field_count > 0 {
                return Err(Error::Parse {
                    source_name: source_name.to_string(),
                    line: opening.first_data.map_or(1, |(l, _)| l),
                    column: None,
                    message: if want == 3 {
                        format!("--3d expects at least 3 columns (x y z), found {usable}")
                    } else {
                        format!("expected at least 2 columns (x y), found {usable}")
                    },
                });
            }
            candidates
        };
        let label = match &options.label_column {
            None => None,
            Some(c) => Some(resolve(c, "--labels: ")?),
        };
        let group = match &options.group {
            None => None,
            Some(c) => Some(resolve(c, "--group: ")?),
        };
        let needed = coords
            .iter()
            .chain(t.iter())
            .chain(group.iter())
            .max()
            .map_or(0, |m| m + 1);
        Ok(Layout {
            coords,
            t,
            label,
            group,
            needed,
        })
    }
}

/// Curves being assembled from rows: gnuplot's blocks, data sets and series.
struct Assembly {
    pieces: Vec<Piece>,
    current: Option<Piece>,
    series: Vec<Series>,
    by_name: HashMap<String, usize>,
    current_series: Option<usize>,
    /// A name for the next block (`# name:`, a header row, the name line).
    pending_name: Option<String>,
    dataset: usize,
    block: usize,
    /// Blank lines since the last data row.
    blank_run: usize,
    /// A data row has been seen (blank lines before it end nothing).
    started: bool,
    at_block_start: bool,
    total: usize,
    has_t: bool,
    has_labels: bool,
    has_groups: bool,
}

impl Assembly {
    fn new(name: Option<String>, layout: &Layout) -> Assembly {
        Assembly {
            pieces: Vec::new(),
            current: None,
            series: Vec::new(),
            by_name: HashMap::new(),
            current_series: None,
            pending_name: name,
            dataset: 0,
            block: 0,
            blank_run: 0,
            started: false,
            at_block_start: true,
            total: 0,
            has_t: layout.t.is_some(),
            has_labels: layout.label.is_some(),
            has_groups: layout.group.is_some(),
        }
    }

    fn end_piece(&mut self) {
        if let Some(p) = self.current.take() {
            self.pieces.push(p);
        }
    }

    fn blank(&mut self) {
        self.blank_run += 1;
        self.end_piece();
    }

    /// A data row arrives: the blank lines before it end a block (one) or a data set (two).
    #[inline]
    fn row(&mut self) {
        if self.started && self.blank_run > 0 {
            self.end_piece();
            if self.blank_run >= 2 {
                self.dataset += 1;
                self.block = 0;
                self.current_series = None;
            } else {
                self.block += 1;
            }
            self.at_block_start = true;
        }
        self.blank_run = 0;
    }

    /// A point of the current piece (a new piece starts its block's series).
    #[inline]
    fn point(
        &mut self,
        line: usize,
        p: [f64; 3],
        t: f64,
        label: Option<String>,
        group: Option<String>,
        source_name: &str,
    ) -> Result<()> {
        self.total += 1;
        if self.total > MAX_POINTS {
            return Err(Error::LimitExceeded(format!(
                "{source_name}: more than {MAX_POINTS} points; split the file"
            )));
        }
        if self.current.is_none() {
            let s = match (
                self.at_block_start,
                self.pending_name.take(),
                self.current_series,
            ) {
                (true, Some(name), _) => match self.by_name.get(&name) {
                    Some(&s) => s,
                    None => {
                        self.series.push(Series {
                            name: Some(name.clone()),
                            dataset: self.dataset,
                        });
                        self.by_name.insert(name, self.series.len() - 1);
                        self.series.len() - 1
                    }
                },
                (_, name, Some(s)) => {
                    // Not at a block start: keep the name for the next block.
                    if !self.at_block_start {
                        self.pending_name = name;
                    }
                    s
                }
                (_, name, None) => {
                    if !self.at_block_start {
                        self.pending_name = name;
                    }
                    self.series.push(Series {
                        name: None,
                        dataset: self.dataset,
                    });
                    self.series.len() - 1
                }
            };
            self.current_series = Some(s);
            self.current = Some(Piece {
                points: Vec::new(),
                lines: Vec::new(),
                t: self.has_t.then(Vec::new),
                labels: self.has_labels.then(Vec::new),
                groups: self.has_groups.then(Vec::new),
                series: s,
                dataset: self.dataset,
                block: self.block,
            });
        }
        self.at_block_start = false;
        let Some(piece) = self.current.as_mut() else {
            return Ok(());
        };
        push(&mut piece.points, p, source_name)?;
        push(&mut piece.lines, line, source_name)?;
        if let Some(ts) = piece.t.as_mut() {
            push(ts, t, source_name)?;
        }
        if let (Some(labels), Some(label)) = (piece.labels.as_mut(), label) {
            push(labels, label, source_name)?;
        }
        if let (Some(groups), Some(group)) = (piece.groups.as_mut(), group) {
            push(groups, group, source_name)?;
        }
        Ok(())
    }
}

/// The one-pass reader of plain rows: numbers the exact fast path reads, separated by the
/// delimiter, with no quotes, comments, empty fields or label column. Anything else (and
/// every row it declines) goes through the lexer and [`classify`].
struct FastRow {
    /// The value slot of each column (x, y, z, t), or `NONE`.
    slot: [u8; 32],
    whitespace: bool,
    delimiter: u8,
    point: u8,
    needed: usize,
}

impl FastRow {
    const NONE: u8 = u8::MAX;

    fn new(layout: &Layout, delimiter: Delimiter, decimal_comma: bool) -> Option<FastRow> {
        if layout.label.is_some() || layout.group.is_some() || layout.needed > 32 {
            return None;
        }
        let mut slot = [FastRow::NONE; 32];
        for (k, &c) in layout.coords.iter().enumerate() {
            slot[c] = k as u8;
        }
        if let Some(t) = layout.t {
            slot[t] = 3;
        }
        Some(FastRow {
            slot,
            whitespace: delimiter == Delimiter::Whitespace,
            delimiter: match delimiter {
                Delimiter::Comma => b',',
                Delimiter::Semicolon => b';',
                Delimiter::Tab => b'\t',
                Delimiter::Whitespace => b' ',
            },
            point: if decimal_comma { b',' } else { b'.' },
            needed: layout.needed,
        })
    }

    /// The row starting at `b[i]`: its values into `out` by slot, and `(fields, next line)`;
    /// `None` for anything but a plain row (nothing is changed then).
    #[inline]
    fn read(&self, b: &[u8], mut i: usize, eol: u8, out: &mut [f64; 4]) -> Option<(usize, usize)> {
        let n = b.len();
        let is_blank = |c: u8| c == b' ' || c == b'\t';
        if self.whitespace {
            while i < n && is_blank(b[i]) {
                i += 1;
            }
        }
        let mut field = 0usize;
        loop {
            // An empty line, or an empty (missing) field: the general path decides.
            if i >= n || b[i] == eol || b[i] == b'\r' {
                return None;
            }
            let slot = self.slot.get(field).copied().unwrap_or(FastRow::NONE);
            if slot != FastRow::NONE {
                let (v, j) = match number::scan_number(b, i, self.point) {
                    Some(found) => found,
                    // Long mantissas and big exponents: fast-float2 (finite, allowed values
                    // only; the general path words everything else).
                    None if self.point == b'.' => {
                        let (v, len) = fast_float2::parse_partial::<f64, _>(&b[i..]).ok()?;
                        if !(v.is_finite() && v.abs() <= MAX_ABS_VALUE) || len == 0 {
                            return None;
                        }
                        (v, i + len)
                    }
                    None => return None,
                };
                out[usize::from(slot)] = v;
                i = j;
            } else {
                while i < n {
                    let c = b[i];
                    if c == self.delimiter
                        || c == eol
                        || c == b'\r'
                        || (self.whitespace && c == b'\t')
                    {
                        break;
                    }
                    if c == b'"' || c == b'#' {
                        return None;
                    }
                    i += 1;
                }
            }
            field += 1;
            // What ends the field.
            let end_of_line = |i: usize| -> Option<Option<usize>> {
                if i >= n {
                    return Some(Some(n));
                }
                if b[i] == eol {
                    return Some(Some(i + 1));
                }
                if b[i] == b'\r' && eol == b'\n' {
                    return Some((i + 1 >= n || b[i + 1] == b'\n').then_some((i + 2).min(n)));
                }
                None
            };
            if let Some(next) = end_of_line(i) {
                return next
                    .filter(|_| field >= self.needed)
                    .map(|next| (field, next));
            }
            if self.whitespace {
                if !is_blank(b[i]) {
                    return None;
                }
                while i < n && is_blank(b[i]) {
                    i += 1;
                }
                if let Some(next) = end_of_line(i) {
                    return next
                        .filter(|_| field >= self.needed)
                        .map(|next| (field, next));
                }
            } else if b[i] == self.delimiter {
                i += 1;
            } else {
                return None;
            }
        }
    }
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
