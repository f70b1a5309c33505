//! What a field that is not a number looks like: the hint of "expected a number".

use crate::input::{
    Delimiter, HeaderFit, NumberFormat, Reader, Value, classify, number, shown, time,
};

/// How many lines below a refused field are looked at to guess a date's layout.
const DATE_SAMPLE_LINES: usize = 20;

impl Reader<'_> {
    /// The hint after "expected a number, found ...": the flag that reads the field when it
    /// looks like a date (its layout guessed from the column's next values), a decimal
    /// comma or a `#` comment; empty when nothing fits. `start` is the byte offset of the
    /// field's row.
    pub(super) fn not_a_number_hint(&self, text: &[u8], col: usize, start: usize) -> String {
        if self.options.timefmt.is_none()
            && let Ok(first) = std::str::from_utf8(number::trim(text))
        {
            let mut samples = vec![first.to_string()];
            samples.extend(self.fields_below(start, col));
            let samples: Vec<&str> = samples.iter().map(String::as_str).collect();
            match time::guess_formats(&samples).as_slice() {
                [] => {}
                [one] => {
                    return format!(" (it looks like a date: --timefmt '{one}' reads it)");
                }
                [month_first, day_first, ..] => {
                    return format!(
                        " (it looks like a date, day and month either way round: --timefmt '{month_first}' reads it month first, --timefmt '{day_first}' day first)"
                    );
                }
            }
        }
        if let Some(hint) = self.text_column_hint() {
            return format!(" ({hint})");
        }
        let with_comma = NumberFormat {
            decimal_comma: true,
            missing: Vec::new(),
        };
        let point = if self.format.decimal_comma {
            b','
        } else {
            b'.'
        };
        if let Some(sep) = [b',', b'.', b'\'', b' ', b'_']
            .into_iter()
            .filter(|&s| s != point)
            .find(|&s| number::ungrouped(text, s, self.format.decimal_comma).is_some())
        {
            let read = number::ungrouped(text, sep, self.format.decimal_comma).unwrap_or_default();
            let mut hint = format!(
                " (digits grouped by three: --thousands '{}' reads it as {read}",
                sep as char,
            );
            if sep == b',' && matches!(classify(text, &with_comma), Value::Number(_)) {
                hint.push_str(
                    "; if the comma is a decimal comma, --decimal-comma reads it as a fraction",
                );
            }
            hint.push(')');
            hint
        } else if !self.format.decimal_comma
            && text.contains(&b',')
            && matches!(classify(text, &with_comma), Value::Number(_))
        {
            " (a decimal comma? use --decimal-comma)".into()
        } else if !self.delimiter.comments_anywhere() && text.contains(&b'#') {
            " (in CSV only a line that starts with # is a comment)".into()
        } else {
            String::new()
        }
    }

    /// When the columns read by default hold text on rows whose other columns are numbers
    /// (`alpha 1 2`, a station name before its coordinates): what to say, naming the text
    /// column and the `--columns` that reads the numeric ones. `None` when `--columns` is
    /// given or no such column is found in the first rows.
    pub(super) fn text_column_hint(&self) -> Option<String> {
        if self.options.columns.is_some() {
            return None;
        }
        let mut lx = self.lexer();
        let mut fields = Vec::new();
        // Per column: all numbers so far, and the first text with its line.
        let mut numeric: Vec<bool> = Vec::new();
        let mut text: Vec<Option<(usize, String)>> = Vec::new();
        // Per column: text on every row so far (a column of names, not one typo).
        let mut all_text: Vec<bool> = Vec::new();
        let mut rows = 0;
        while rows < 20 {
            let Ok(Some(rec)) = lx.next_record(&mut fields) else {
                break;
            };
            if rec.kind != crate::input::Kind::Data {
                continue;
            }
            // A row without a number is a header or a title, not data.
            if !fields
                .iter()
                .any(|f| classify(&f.text, &self.format).is_numeric())
            {
                continue;
            }
            rows += 1;
            for (i, f) in fields.iter().enumerate() {
                if numeric.len() <= i {
                    numeric.push(true);
                    all_text.push(rows == 1);
                    text.push(None);
                }
                if classify(&f.text, &self.format).is_numeric() {
                    all_text[i] = false;
                } else {
                    numeric[i] = false;
                    text[i].get_or_insert_with(|| {
                        (
                            rec.line,
                            String::from_utf8_lossy(number::trim(&f.text)).into_owned(),
                        )
                    });
                }
            }
        }
        let numbers: Vec<usize> = (0..numeric.len()).filter(|&i| numeric[i]).collect();
        let (i, (line, first)) = text
            .iter()
            .enumerate()
            .filter(|&(i, _)| all_text[i])
            .find_map(|(i, t)| t.clone().map(|t| (i, t)))?;
        let wanted = if self.options.three_d { 3 } else { 2 };
        if numbers.len() < wanted || numeric[..wanted].iter().all(|&n| n) {
            return None;
        }
        let pick: Vec<String> = numbers
            .iter()
            .take(wanted)
            .map(|c| (c + 1).to_string())
            .collect();
        Some(format!(
            "column {} holds text (\"{}\" on line {line}), not numbers: --columns {} reads the numeric columns (render's --labels {} writes the text at the points)",
            i + 1,
            shown(first.as_bytes()),
            pick.join(","),
            i + 1
        ))
    }

    /// The number in a field written with its digits grouped by three: with the
    /// `--thousands` separator, or a comma inside a quoted field of a comma-separated file
    /// (noted once). `at` is the field's first byte, `line` its line.
    pub(super) fn grouped(&mut self, text: &[u8], at: usize, line: usize) -> Option<f64> {
        let quoted = self.bytes.get(at) == Some(&b'"');
        let auto = quoted && self.delimiter == Delimiter::Comma && !self.format.decimal_comma;
        let sep = self.options.thousands.or(auto.then_some(b','))?;
        let x = number::ungrouped(text, sep, self.format.decimal_comma)?;
        if self.options.thousands.is_none() && !self.grouped_noted {
            self.grouped_noted = true;
            self.note(
                line,
                format!(
                    "\"{}\" has its digits grouped by three with commas (a thousands separator): read as {x}, and so is every such quoted field",
                    shown(number::trim(text)),
                ),
            );
        }
        Some(x)
    }

    /// The note on a header whose field count is not the data rows': how its names go
    /// with their fields (`names` as the reader takes them).
    pub(super) fn header_fit_note(&mut self, line: usize, fit: HeaderFit, names: &[String]) {
        let message = match fit {
            HeaderFit::RowNames => format!(
                "line {line} names {} columns and the rows have {} fields: the first field of each row is its row name (as R's write.table writes them), skipped; the names go with the fields after it",
                names.len() - 1,
                names.len()
            ),
            HeaderFit::TrailingEmpty => return,
            HeaderFit::ByPosition { names: k, fields } => {
                let pairs: Vec<String> = names
                    .iter()
                    .take(fields)
                    .enumerate()
                    .map(|(i, n)| format!("{} = column {}", shown(n.as_bytes()), i + 1))
                    .collect();
                let rest = if k < fields {
                    format!("; columns {} to {fields} have no name", k + 1)
                } else {
                    format!("; {} of the names have no column", k - fields)
                };
                format!(
                    "line {line} names {k} columns but the first data row has {fields} fields: the names go with the columns by position ({}){rest}",
                    pairs.join(", ")
                )
            }
        };
        self.note(line, message);
    }

    /// Field `col` of the rows below the one at byte `start` (split at the delimiter
    /// byte, quotes removed; none for whitespace columns, where a date's own spaces
    /// would split it), up to [`DATE_SAMPLE_LINES`], the empty ones left out.
    fn fields_below(&self, start: usize, col: usize) -> Vec<String> {
        let Some(sep) = self.delimiter.byte() else {
            return Vec::new();
        };
        let rest = &self.bytes[start.min(self.bytes.len())..];
        rest.split(|&b| b == b'\n')
            .skip(1)
            .take(DATE_SAMPLE_LINES)
            .filter_map(|line| line.split(|&b| b == sep).nth(col))
            .map(|f| {
                String::from_utf8_lossy(number::trim(f))
                    .trim_matches('"')
                    .trim()
                    .to_string()
            })
            .filter(|f| !f.is_empty())
            .collect()
    }
}
