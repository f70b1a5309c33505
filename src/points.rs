//! Reading point files into [`Curve`]s.
//!
//! The format is what people actually have on disk: CSV, TSV or whitespace-separated
//! columns (the delimiter is detected from the first data row), an optional header row
//! of names, `#` comments (whole lines, or after the numbers as in gnuplot), UTF-8 with
//! or without a byte-order mark, LF or CRLF line ends. Blocks of rows separated by one
//! or more blank lines (a line of only spaces or tabs is blank) are separate curves,
//! which is gnuplot's convention. A comment line `# name: Coastline` names the next block.
//!
//! Every row is either used or rejected with an [`Error::Parse`] naming the line and
//! column; no row is dropped silently. Values must be finite and at most
//! [`MAX_ABS_VALUE`] in magnitude, so that the fitting arithmetic cannot overflow.

use std::io::Read;
use std::path::Path;

use crate::error::{Error, Result};

/// Largest accepted magnitude of an input value. Squares of differences of such values
/// (chord lengths) stay far inside the range of `f64`.
pub const MAX_ABS_VALUE: f64 = 1e150;

/// One curve read from a point file: a block of rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// A name from a `# name: ...` comment line before the block, if any.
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
}

impl Curve {
    /// True when the curve is a lone point: one point, or points that all coincide.
    /// It has no segments; the renderer draws only its marker.
    pub fn is_lone_point(&self) -> bool {
        self.points.len() < 2 || self.points.iter().all(|p| *p == self.points[0])
    }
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

/// How to read a point file.
#[derive(Clone, Debug, Default)]
pub struct ReadOptions {
    /// Columns to use for x, y and optionally z; `None` picks them as documented on [`read_points`].
    pub columns: Option<Vec<ColumnRef>>,
    /// Read parameter values from the column named `t`.
    pub t_column: bool,
    /// Keep the text of this column (header name or 1-based number) as point labels.
    pub label_column: Option<ColumnRef>,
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
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.source_name, self.line, self.message)
    }
}

/// The contents of a point file.
#[derive(Clone, Debug)]
pub struct PointFile {
    /// File name, or `<stdin>` for standard input.
    pub source_name: String,
    /// The header names, if the file has a header row.
    pub header: Option<Vec<String>>,
    /// The curves (blocks), in file order; lone points included.
    pub curves: Vec<Curve>,
    /// Things that did not stop reading (lone-point blocks...).
    pub warnings: Vec<Warning>,
}

/// Reads a point file; `-` reads standard input.
///
/// Column choice: `--columns` when given (header names or 1-based numbers); otherwise the
/// columns named `x`, `y` and `z` (any case) when the header has `x` and `y`; otherwise the
/// first two or three columns (three when the first data row has three or more), leaving
/// out a column named `t`.
pub fn read_points(path: &Path, options: &ReadOptions) -> Result<PointFile> {
    let (bytes, name) = if path.as_os_str() == "-" {
        let mut buf = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut buf)
            .map_err(|source| Error::Io {
                path: path.to_path_buf(),
                source,
            })?;
        (buf, "<stdin>".to_string())
    } else {
        let buf = std::fs::read(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        (buf, path.display().to_string())
    };
    parse_points(&bytes, &name, options)
}

/// The field separator of a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Delimiter {
    Comma,
    Tab,
    Whitespace,
}

impl Delimiter {
    fn detect(line: &str) -> Delimiter {
        if line.contains(',') {
            Delimiter::Comma
        } else if line.contains('\t') {
            Delimiter::Tab
        } else {
            Delimiter::Whitespace
        }
    }

    /// Splits a line (comment already removed) into trimmed fields, without allocating.
    fn fields(self, line: &str) -> Fields<'_> {
        match self {
            Delimiter::Comma => Fields::Split(line.split(',')),
            Delimiter::Tab => Fields::Split(line.split('\t')),
            Delimiter::Whitespace => Fields::Whitespace(line.split_ascii_whitespace()),
        }
    }
}

/// The fields of one row.
enum Fields<'a> {
    Split(std::str::Split<'a, char>),
    Whitespace(std::str::SplitAsciiWhitespace<'a>),
}

impl<'a> Iterator for Fields<'a> {
    type Item = &'a str;
    fn next(&mut self) -> Option<&'a str> {
        match self {
            Fields::Split(s) => s.next().map(clean_field),
            Fields::Whitespace(w) => w.next(),
        }
    }
}

/// Trims a field and removes one pair of surrounding double quotes (CSV quoting).
fn clean_field(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
        .map(str::trim)
        .unwrap_or(s)
}

/// Which fields of a row hold x, y, (z) and t.
#[derive(Debug)]
struct Layout {
    delimiter: Delimiter,
    coords: Vec<usize>,
    t: Option<usize>,
    label: Option<usize>,
    /// Columns a row must have.
    needed: usize,
}

/// Parses the bytes of a point file. `source_name` is used in messages.
pub fn parse_points(bytes: &[u8], source_name: &str, options: &ReadOptions) -> Result<PointFile> {
    let parse_err = |line: usize, column: Option<usize>, message: String| Error::Parse {
        source_name: source_name.to_string(),
        line,
        column,
        message,
    };
    if let Some(pos) = bytes.iter().position(|&b| b == 0) {
        let line = 1 + bytes[..pos].iter().filter(|&&b| b == b'\n').count();
        return Err(parse_err(
            line,
            None,
            "binary data (a NUL byte): expected a text file of numbers in columns".into(),
        ));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let good = e.valid_up_to();
        let line = 1 + bytes[..good].iter().filter(|&&b| b == b'\n').count();
        parse_err(
            line,
            None,
            "not valid UTF-8 text: expected a text file of numbers in columns".into(),
        )
    })?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);

    let mut layout: Option<Layout> = None;
    let mut header: Option<Vec<String>> = None;
    let mut blocks: Vec<Curve> = Vec::new();
    let mut current: Option<Curve> = None;
    let mut pending_name: Option<String> = None;
    let mut saw_comment = false;

    for (index, raw) in text.split('\n').enumerate() {
        let line_no = index + 1;
        let raw = raw.strip_suffix('\r').unwrap_or(raw);
        if raw.trim().is_empty() {
            if let Some(block) = current.take() {
                blocks.push(block);
            }
            continue;
        }
        let (content, comment) = match raw.find('#') {
            Some(i) => (&raw[..i], Some(&raw[i + 1..])),
            None => (raw, None),
        };
        if content.trim().is_empty() {
            saw_comment = true;
            if let Some(name) = comment
                .map(str::trim)
                .and_then(|c| c.strip_prefix("name:"))
                .map(str::trim)
                .filter(|n| !n.is_empty())
            {
                pending_name = Some(name.to_string());
            }
            continue;
        }

        let layout = match &layout {
            Some(l) => l,
            None => {
                let delimiter = Delimiter::detect(content);
                let fields: Vec<&str> = delimiter.fields(content).collect();
                let is_header = fields.iter().all(|f| parse_number(f).is_err());
                let names = is_header.then(|| fields.iter().map(|f| f.to_string()).collect());
                let l = make_layout(
                    delimiter,
                    names.as_deref(),
                    fields.len(),
                    options,
                    source_name,
                    line_no,
                )?;
                layout = Some(l);
                if let Some(names) = names {
                    header = Some(names);
                    continue;
                }
                layout.as_ref().expect("just set")
            }
        };

        // A block may open with its own header row, as gnuplot's `columnheader` reads it:
        // a row with no number in it names the block (its y column, else its first field).
        if current.is_none() {
            let fields: Vec<&str> = layout.delimiter.fields(content).collect();
            if !fields.is_empty() && fields.iter().all(|f| parse_number(f).is_err()) {
                if pending_name.is_none() {
                    let y = layout.coords.get(1).copied().unwrap_or(0);
                    let name = fields
                        .get(y)
                        .or(fields.first())
                        .copied()
                        .unwrap_or_default();
                    pending_name = Some(name.to_string()).filter(|n| !n.is_empty());
                }
                continue;
            }
        }

        let mut coords = [0.0f64; 3];
        let mut t = None;
        let mut label: Option<&str> = None;
        let mut found = 0usize;
        // Walk the fields once; pick out the ones the layout wants.
        let mut values = [f64::NAN; 4];
        let wanted: [Option<usize>; 4] = [
            layout.coords.first().copied(),
            layout.coords.get(1).copied(),
            layout.coords.get(2).copied(),
            layout.t,
        ];
        for (col, field) in layout.delimiter.fields(content).enumerate() {
            found = col + 1;
            if layout.label == Some(col) {
                label = Some(field);
            }
            for (slot, want) in wanted.iter().enumerate() {
                if *want == Some(col) {
                    let v = parse_number(field)
                        .map_err(|what| parse_err(line_no, Some(col + 1), what))?;
                    values[slot] = v;
                }
            }
        }
        if found < layout.needed {
            let name = column_label(header.as_deref(), layout.needed - 1);
            return Err(parse_err(
                line_no,
                Some(found + 1),
                format!(
                    "expected {} columns (up to {name}), found {found}",
                    layout.needed
                ),
            ));
        }
        for (k, c) in coords.iter_mut().enumerate().take(layout.coords.len()) {
            *c = values[k];
        }
        if layout.t.is_some() {
            t = Some(values[3]);
        }

        let block = current.get_or_insert_with(|| Curve {
            name: pending_name.take(),
            points: Vec::new(),
            dim: layout.coords.len(),
            t: layout.t.map(|_| Vec::new()),
            labels: layout.label.map(|_| Vec::new()),
            lines: Vec::new(),
        });
        block.points.push(coords);
        block.lines.push(line_no);
        if let Some(labels) = block.labels.as_mut() {
            labels.push(label.unwrap_or_default().to_string());
        }
        if let (Some(ts), Some(tv)) = (block.t.as_mut(), t) {
            ts.push(tv);
        }
    }
    if let Some(block) = current.take() {
        blocks.push(block);
    }

    if blocks.is_empty() {
        let message = if header.is_some() {
            "a header row but no data rows: expected rows of numbers".to_string()
        } else if saw_comment {
            "only comments, no data rows: expected rows of numbers".to_string()
        } else {
            "the file is empty: expected rows of numbers (x y, or x y z)".to_string()
        };
        return Err(Error::NoData {
            source_name: source_name.to_string(),
            message,
        });
    }

    let mut warnings = Vec::new();
    if blocks.iter().all(Curve::is_lone_point) {
        let first = &blocks[0];
        return Err(Error::TooFewPoints {
            source_name: source_name.to_string(),
            line: first.lines[0],
            found: 1,
        });
    }
    for block in blocks.iter_mut().filter(|b| b.is_lone_point()) {
        let what = if block.points.len() == 1 {
            "a block of 1 point".to_string()
        } else {
            format!("a block of {} coincident points", block.points.len())
        };
        warnings.push(Warning {
            source_name: source_name.to_string(),
            line: block.lines[0],
            message: format!("{what} is kept as a lone point (marker only, no curve)"),
        });
        block.points.truncate(1);
        block.lines.truncate(1);
        if let Some(t) = block.t.as_mut() {
            t.truncate(1);
        }
        if let Some(l) = block.labels.as_mut() {
            l.truncate(1);
        }
    }

    Ok(PointFile {
        source_name: source_name.to_string(),
        header,
        curves: blocks,
        warnings,
    })
}

/// Parses one numeric field, or says what was wrong with it.
fn parse_number(field: &str) -> std::result::Result<f64, String> {
    if field.is_empty() {
        return Err("expected a number, found an empty field".into());
    }
    match field.parse::<f64>() {
        Ok(v) if !v.is_finite() => Err(format!("expected a finite number, found \"{field}\"")),
        Ok(v) if v.abs() > MAX_ABS_VALUE => Err(format!(
            "value {field} is too large: expected a magnitude of at most 1e150"
        )),
        Ok(v) => Ok(v),
        Err(_) => Err(format!("expected a number, found \"{}\"", shorten(field))),
    }
}

fn shorten(s: &str) -> String {
    let mut out: String = s.chars().take(40).collect();
    if out.len() < s.len() {
        out.push_str("...");
    }
    out
}

fn column_label(header: Option<&[String]>, index: usize) -> String {
    match header.and_then(|h| h.get(index)) {
        Some(name) => format!("column {} \"{name}\"", index + 1),
        None => format!("column {}", index + 1),
    }
}

fn make_layout(
    delimiter: Delimiter,
    header: Option<&[String]>,
    field_count: usize,
    options: &ReadOptions,
    source_name: &str,
    line: usize,
) -> Result<Layout> {
    let column_err = |message: String| Error::Column {
        source_name: source_name.to_string(),
        message,
    };
    let find = |name: &str| -> Option<usize> {
        header.and_then(|h| h.iter().position(|c| c.eq_ignore_ascii_case(name)))
    };
    let available = || match header {
        Some(h) => format!("the header has: {}", h.join(", ")),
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

    let coords: Vec<usize> = if let Some(cols) = &options.columns {
        if !(2..=3).contains(&cols.len()) {
            return Err(Error::InvalidOption(format!(
                "--columns takes 2 or 3 columns (x,y or x,y,z), got {}",
                cols.len()
            )));
        }
        cols.iter()
            .map(|c| match c {
                ColumnRef::Index(i) => Ok(i - 1),
                ColumnRef::Name(n) => find(n)
                    .ok_or_else(|| column_err(format!("no column named \"{n}\"; {}", available()))),
            })
            .collect::<Result<_>>()?
    } else if let (Some(x), Some(y)) = (find("x"), find("y")) {
        let mut c = vec![x, y];
        c.extend(find("z"));
        c
    } else {
        let candidates: Vec<usize> = (0..field_count).filter(|&i| Some(i) != t).collect();
        if candidates.len() < 2 {
            return Err(Error::Parse {
                source_name: source_name.to_string(),
                line,
                column: None,
                message: format!(
                    "expected at least 2 columns (x y), found {}",
                    candidates.len()
                ),
            });
        }
        candidates.into_iter().take(3).collect()
    };
    let label = match &options.label_column {
        None => None,
        Some(ColumnRef::Index(i)) => Some(i - 1),
        Some(ColumnRef::Name(n)) => Some(find(n).ok_or_else(|| {
            column_err(format!(
                "--labels: no column named \"{n}\"; {}",
                available()
            ))
        })?),
    };
    let needed = coords
        .iter()
        .chain(t.iter())
        .chain(label.iter())
        .max()
        .map_or(0, |m| m + 1);
    Ok(Layout {
        delimiter,
        coords,
        t,
        label,
        needed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<PointFile> {
        parse_points(s.as_bytes(), "test.csv", &ReadOptions::default())
    }

    #[test]
    fn reads_csv_with_header() {
        let f = parse("x,y\n1,2\n3,4\n").unwrap();
        assert_eq!(f.curves.len(), 1);
        assert_eq!(f.curves[0].points, vec![[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]]);
        assert_eq!(f.curves[0].lines, vec![2, 3]);
        assert_eq!(f.curves[0].dim, 2);
    }

    #[test]
    fn reads_whitespace_and_tabs_with_bom_and_crlf() {
        // Tabs count as whitespace in a whitespace-separated file.
        let f = parse("\u{feff}1 2 3\r\n4\t5\t6\r\n").unwrap();
        assert_eq!(f.curves[0].points[1], [4.0, 5.0, 6.0]);
        let f = parse("\u{feff}1  2   3\r\n4 5 6\r\n").unwrap();
        assert_eq!(f.curves[0].dim, 3);
        let f = parse("1\t2\n3\t4\n").unwrap();
        assert_eq!(f.curves[0].points[1], [3.0, 4.0, 0.0]);
    }

    #[test]
    fn header_names_pick_columns_in_any_order() {
        let f = parse("id,Y,X\n1,10,20\n2,11,21\n").unwrap();
        assert_eq!(f.curves[0].points[0], [20.0, 10.0, 0.0]);
    }

    #[test]
    fn columns_option_takes_names_and_indices() {
        let opts = ReadOptions {
            columns: Some(vec![ColumnRef::Index(3), ColumnRef::Name("a".into())]),
            t_column: false,
            label_column: None,
        };
        let f = parse_points(b"a,b,c\n1,2,3\n4,5,6\n", "f", &opts).unwrap();
        assert_eq!(f.curves[0].points[1], [6.0, 4.0, 0.0]);
    }

    #[test]
    fn blank_lines_separate_blocks_and_comments_do_not() {
        let f = parse("1 2\n3 4 # inline\n# comment\n5 6\n \t \n\n# name: second\n7 8\n9 10\n")
            .unwrap();
        assert_eq!(f.curves.len(), 2);
        assert_eq!(f.curves[0].points.len(), 3);
        assert_eq!(f.curves[1].name.as_deref(), Some("second"));
        assert_eq!(f.curves[1].lines, vec![8, 9]);
    }

    #[test]
    fn a_header_row_opening_a_block_names_it() {
        let f = parse("x y\n0 0\n1 1\n\nx Africa\n2 2\n3 3\n\n# name: Asia\nx Europe\n4 4\n5 5\n")
            .unwrap();
        assert_eq!(f.curves.len(), 3);
        assert_eq!(f.curves[0].name, None);
        assert_eq!(f.curves[1].name.as_deref(), Some("Africa"));
        assert_eq!(f.curves[2].name.as_deref(), Some("Asia"), "# name: wins");
        // A row with a number in it is data, and a bad one still an error.
        assert!(parse("0 0\n1 1\n\n2 abc\n3 3\n").is_err());
    }

    #[test]
    fn lone_point_blocks_are_kept_with_a_warning() {
        let f = parse("1 2\n3 4\n\n5 6\n\n7 7\n7 7\n").unwrap();
        assert_eq!(f.curves.len(), 3);
        assert!(f.curves[1].is_lone_point());
        assert_eq!(f.curves[2].points.len(), 1);
        assert_eq!(f.warnings.len(), 2);
        assert_eq!(f.warnings[0].line, 4);
        assert_eq!(f.warnings[1].line, 6);
    }

    #[test]
    fn rejects_bad_input_with_line_and_column() {
        let e = parse("x,y\n1,2\n3,abc\n").unwrap_err().to_string();
        assert_eq!(e, "test.csv:3:2: expected a number, found \"abc\"");
        let e = parse("1,2\n3\n").unwrap_err().to_string();
        assert_eq!(
            e,
            "test.csv:2:2: expected 2 columns (up to column 2), found 1"
        );
        let e = parse("1,2\nnan,2\n").unwrap_err().to_string();
        assert_eq!(e, "test.csv:2:1: expected a finite number, found \"nan\"");
        assert!(matches!(parse(""), Err(Error::NoData { .. })));
        assert!(matches!(parse("x,y\n"), Err(Error::NoData { .. })));
        assert!(matches!(parse("1,2\n"), Err(Error::TooFewPoints { .. })));
        assert!(matches!(
            parse("1,2\n\n3,4\n"),
            Err(Error::TooFewPoints { .. })
        ));
        assert!(matches!(
            parse("1,2\n1,2\n"),
            Err(Error::TooFewPoints { .. })
        ));
        let e = parse_points(b"1,2\x00", "b", &ReadOptions::default()).unwrap_err();
        assert!(e.to_string().contains("binary"), "{e}");
        let e = parse_points(b"1,2\n\xff\xfe", "b", &ReadOptions::default()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "b:2: not valid UTF-8 text: expected a text file of numbers in columns"
        );
    }

    #[test]
    fn t_column_is_read_when_asked() {
        let opts = ReadOptions {
            columns: None,
            t_column: true,
            label_column: None,
        };
        let f = parse_points(b"t,x,y\n0,1,2\n0.5,3,4\n", "f", &opts).unwrap();
        assert_eq!(f.curves[0].t, Some(vec![0.0, 0.5]));
        assert!(parse_points(b"x,y\n0,1\n1,2\n", "f", &opts).is_err());
    }

    #[test]
    fn a_label_column_is_kept_as_text() {
        let opts = ReadOptions {
            label_column: Some(ColumnRef::Name("Name".into())),
            ..ReadOptions::default()
        };
        let f = parse_points(b"x,y,name\n0,0,start\n1,1,\"peak\"\n2,0,end\n", "f", &opts).unwrap();
        assert_eq!(
            f.curves[0].labels,
            Some(vec!["start".into(), "peak".into(), "end".into()])
        );
        let bad = ReadOptions {
            label_column: Some(ColumnRef::Name("q".into())),
            ..ReadOptions::default()
        };
        assert!(parse_points(b"x,y\n0,0\n1,1\n", "f", &bad).is_err());
    }

    #[test]
    fn a_t_column_is_not_a_coordinate() {
        let f = parse("t,x,y\n0,1,2\n1,3,4\n").unwrap();
        assert_eq!(f.curves[0].dim, 2);
        assert_eq!(f.curves[0].points[0], [1.0, 2.0, 0.0]);
    }
}
