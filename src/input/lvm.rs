//! LabVIEW measurement files (`.lvm`, National Instruments' text format).
//!
//! A file starts with `LabVIEW Measurement`, then a file header of `key<sep>value` lines
//! (`Separator Tab|Comma`, `Decimal_Separator .|,`, `X_Columns No|One|Multi`) ending with
//! `***End_of_Header***`. Each segment that follows has its own header (`Channels`,
//! `Samples`, `X0`, `Delta_X`, ... one value per channel) ending the same way, then a line
//! of column names (`X_Value`, the channels, `Comment`) and the data rows. When the
//! `X_Value` field is empty (`X_Columns No`), x is `X0 + k * Delta_X` of the first channel.
//!
//! The file is read as a table: the header lines become comments (the file header) or
//! blank lines (a segment header: two or more, so each segment is a data set), keeping
//! every line where it was, so messages name the file's own lines.

/// The table a LabVIEW measurement file holds, ready for the column reader.
pub(super) struct LvmTable {
    /// The file with its header lines made comments or blank, the empty `X_Value` fields
    /// filled, the same number of lines.
    pub text: Vec<u8>,
    /// Its field separator.
    pub delimiter: crate::input::Delimiter,
    /// Numbers use a decimal comma (`Decimal_Separator ,`).
    pub decimal_comma: bool,
    /// How many segments (data sets) it has, and how many header lines were skipped.
    pub segments: usize,
    pub header_lines: usize,
    /// Whether x was computed from `X0` and `Delta_X`.
    pub computed_x: bool,
}

use crate::error::Result;
use crate::input::{PointFile, ReadOptions, Reader, Warning, read_weights};

const END: &str = "***End_of_Header***";

/// The file header's field separator and whether numbers use a decimal comma.
fn settings(text: &str) -> (u8, bool) {
    // `key<sep>value`: the value after the key and one separator character.
    let value_of = |l: &str, key: &str| -> Option<String> {
        let rest = l.strip_prefix(key)?;
        Some(rest.get(1..).unwrap_or("").trim().to_string())
    };
    let mut sep = b'\t';
    let mut decimal_comma = false;
    for l in text.lines() {
        if l.trim_end().starts_with(END) {
            break;
        }
        if let Some(v) = value_of(l, "Separator") {
            sep = if v.eq_ignore_ascii_case("comma") {
                b','
            } else {
                b'\t'
            };
        } else if let Some(v) = value_of(l, "Decimal_Separator") {
            decimal_comma = v.starts_with(',') && sep == b'\t';
        }
    }
    (sep, decimal_comma)
}

/// The file as a table, or `None` when it is not a LabVIEW measurement file.
pub(super) fn lvm_table(bytes: &[u8]) -> Option<LvmTable> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    if !bytes.starts_with(b"LabVIEW Measurement") {
        return None;
    }
    let text = String::from_utf8_lossy(bytes);
    let (sep, decimal_comma) = settings(&text);
    #[derive(PartialEq)]
    enum State {
        FileHeader,
        SegmentHeader,
        Columns,
        Data,
    }
    let number = |s: &str| -> Option<f64> {
        let s = s.trim();
        let s = if decimal_comma {
            s.replace(',', ".")
        } else {
            s.to_string()
        };
        s.parse::<f64>().ok()
    };
    let split = |l: &str| -> Vec<String> { l.split(sep as char).map(|f| f.to_string()).collect() };
    let mut out = String::with_capacity(text.len() + 64);
    let mut state = State::FileHeader;
    let (mut segments, mut header_lines, mut computed_x) = (0usize, 0usize, false);
    let (mut x0, mut dx, mut k) = (0.0f64, 1.0f64, 0usize);
    let mut first_columns = true;
    for l in text.split_inclusive('\n') {
        let body = l.trim_end_matches(['\n', '\r']);
        let line_end = &l[body.len()..];
        let trimmed = body.trim();
        let mut replaced: Option<String> = None;
        match state {
            State::FileHeader => {
                header_lines += 1;
                replaced = Some(format!("# {body}"));
                if trimmed.starts_with(END) {
                    state = State::SegmentHeader;
                }
            }
            State::SegmentHeader => {
                header_lines += 1;
                let fields = split(body);
                match fields.first().map(|f| f.trim()) {
                    Some("X0") => x0 = fields.get(1).and_then(|f| number(f)).unwrap_or(0.0),
                    Some("Delta_X") => dx = fields.get(1).and_then(|f| number(f)).unwrap_or(1.0),
                    _ => {}
                }
                replaced = Some(String::new());
                if trimmed.starts_with(END) {
                    state = State::Columns;
                }
            }
            State::Columns if trimmed.is_empty() => {}
            State::Columns => {
                segments += 1;
                k = 0;
                state = State::Data;
                if first_columns {
                    first_columns = false;
                    // A trailing `Comment` name over no field is dropped.
                    let names = split(body);
                    if names.last().is_some_and(|n| n.trim() == "Comment") {
                        replaced = Some(names[..names.len() - 1].join(&(sep as char).to_string()));
                    }
                } else {
                    header_lines += 1;
                    replaced = Some(String::new());
                }
            }
            State::Data if trimmed.starts_with("Channels") || trimmed.starts_with(END) => {
                header_lines += 1;
                state = State::SegmentHeader;
                (x0, dx) = (0.0, 1.0);
                replaced = Some(String::new());
            }
            State::Data if trimmed.is_empty() => {}
            State::Data => {
                let mut fields = split(body);
                if fields.first().is_some_and(|f| f.trim().is_empty()) {
                    fields[0] = format!("{}", x0 + k as f64 * dx);
                    if decimal_comma {
                        fields[0] = fields[0].replace('.', ",");
                    }
                    computed_x = true;
                    replaced = Some(fields.join(&(sep as char).to_string()));
                }
                k += 1;
            }
        }
        match replaced {
            Some(r) => {
                out.push_str(&r);
                out.push_str(line_end);
            }
            None => out.push_str(l),
        }
    }
    Some(LvmTable {
        text: out.into_bytes(),
        delimiter: if sep == b',' {
            crate::input::Delimiter::Comma
        } else {
            crate::input::Delimiter::Tab
        },
        decimal_comma,
        segments,
        header_lines,
        computed_x,
    })
}

/// A LabVIEW measurement file read as the table it holds, with a note saying so.
pub(super) fn read_lvm(
    table: &LvmTable,
    source_name: &str,
    options: &ReadOptions,
) -> Result<PointFile> {
    let options = ReadOptions {
        delimiter: Some(options.delimiter.unwrap_or(table.delimiter)),
        decimal_comma: options.decimal_comma || table.decimal_comma,
        ..options.clone()
    };
    let mut file = Reader::new(&table.text, source_name, &options)?.read()?;
    if let Some(column) = &options.weights {
        file.weights = Some(read_weights(
            &table.text,
            source_name,
            &options,
            column,
            &file,
        )?);
    }
    file.warnings.insert(
        0,
        Warning {
            source_name: source_name.to_string(),
            line: 1,
            message: format!(
                "a LabVIEW measurement file: {} segment{} ({} separated{}), its {} header lines skipped{}",
                table.segments,
                if table.segments == 1 { "" } else { "s" },
                table.delimiter.name(),
                if table.decimal_comma { ", decimal comma" } else { "" },
                table.header_lines,
                if table.computed_x { "; x is X0 + k * Delta_X where X_Value is empty" } else { "" }
            ),
            note: true,
            routine: false,
        },
    );
    Ok(file)
}
