//! The first rows of a file: header, name line, Lednicer count line.

use crate::error::Result;
use crate::input::{
    Delimiter, HeaderFit, Kind, Layout, MAX_LABEL, MAX_POINTS, NameLine, Opening, Reader, Value,
    classify, clip_text, is_end_marker, number, shown, shown_long, time, whole_or_zero,
};

impl<'a> Reader<'a> {
    /// Looks at the first content rows: header, name line, Lednicer count line.
    pub(super) fn opening(&mut self) -> Result<Opening> {
        let (rows, blank_after_second, first_quoted) = self.first_rows()?;
        let mut out = Opening::default();
        let Some((line0, first)) = rows.first() else {
            return Ok(out);
        };
        out.first_line = *line0;
        let values: Vec<Value> = first.iter().map(|f| classify(f, &self.format)).collect();
        let data_count = rows.get(1).map(|r| r.1.len());
        if self.header_of_odd_rows(&rows, first_quoted, &mut out) {
            return Ok(out);
        }
        if !values.contains(&Value::Text) {
            out.first_data = Some((*line0, first.len()));
            return Ok(out);
        }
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
        let identifiers = distinct_identifiers(first);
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
            out.index_column = self.is_index_column(&names, &rows);
            out.units = self.units_row(&rows, &names);
            if out.units.is_some() {
                out.first_data = rows.get(2).map(|(l, r)| (*l, r.len()));
            }
            out.header = Some(names);
            return Ok(out);
        }
        let title = self.name_line_text(first, *line0);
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

    /// A header the usual rules miss: pandas' numbered column names over an index, or a
    /// header whose field count is not the data rows'. True when `out` holds it.
    fn header_of_odd_rows(
        &mut self,
        rows: &[(usize, Vec<Vec<u8>>)],
        first_quoted: bool,
        out: &mut Opening,
    ) -> bool {
        let (line0, first) = (&rows[0].0, &rows[0].1);
        let data_count = rows.get(1).map(|r| r.1.len());
        // pandas' `to_csv()` of a matrix: an empty name over the index, then the columns
        // numbered 0, 1, 2... (or 1, 2, 3...).
        if data_count == Some(first.len()) && numbered_names(first, &self.format) {
            let names: Vec<String> = first
                .iter()
                .map(|f| self.text(number::trim(f), *line0))
                .collect();
            if self.is_index_column(&names, rows) {
                out.index_column = true;
                out.header = Some(names);
                out.first_data = rows.get(1).map(|(l, r)| (*l, r.len()));
                return true;
            }
        }
        if let Some(n) = data_count
            && let Some((names, fit)) = self.header_of_other_length(first, n, first_quoted)
        {
            let names: Vec<String> = names
                .iter()
                .map(|f| self.text(number::trim(f), *line0))
                .collect();
            out.index_column = fit == HeaderFit::RowNames;
            out.header_fit = Some(fit);
            out.header = Some(names);
            out.first_data = rows.get(1).map(|(l, r)| (*l, r.len()));
            return true;
        }
        false
    }

    /// A first row that names the columns but has a field count other than the data
    /// rows' `n`: the names as they go with the rows' fields (an empty first name for R's
    /// row names), and how they fit; `None` when it does not look like names (a title).
    fn header_of_other_length(
        &self,
        first: &[Vec<u8>],
        n: usize,
        quoted: bool,
    ) -> Option<(Vec<Vec<u8>>, HeaderFit)> {
        let k = first.len();
        if k == n {
            return None;
        }
        // Names, apart from trailing empty fields (a spreadsheet's trailing comma).
        let named = first.iter().rposition(|f| !number::trim(f).is_empty())? + 1;
        let names = &first[..named];
        if named < 2
            || !distinct_identifiers(names)
            || names
                .iter()
                .any(|f| !matches!(classify(f, &self.format), Value::Text))
        {
            return None;
        }
        // A whitespace file's title line can be words too: there only R's quoted names.
        let whitespace = self.delimiter == Delimiter::Whitespace;
        if named + 1 == n && (!whitespace || quoted) {
            let mut with_row_names = vec![Vec::new()];
            with_row_names.extend_from_slice(names);
            return Some((with_row_names, HeaderFit::RowNames));
        }
        if named == n {
            return Some((names.to_vec(), HeaderFit::TrailingEmpty));
        }
        if whitespace {
            return None;
        }
        Some((
            names.to_vec(),
            HeaderFit::ByPosition {
                names: named,
                fields: n,
            },
        ))
    }

    /// A units row: the row after the header when none of its fields is a number, each
    /// looks like a unit (`s`, `[V]`, `deg C`) or is empty, and a data row follows with
    /// a number in the columns read.
    fn units_row(
        &self,
        rows: &[(usize, Vec<Vec<u8>>)],
        names: &[String],
    ) -> Option<(usize, Vec<String>)> {
        let ((line, units), (_, data)) = (rows.get(1)?, rows.get(2)?);
        if units.len() != names.len() && units.len() != data.len() {
            return None;
        }
        let texts: Vec<String> = units
            .iter()
            .map(|f| String::from_utf8_lossy(number::trim(f)).into_owned())
            .collect();
        let unit_or_empty = |t: &String| t.is_empty() || super::preamble::looks_like_unit(t);
        if !texts.iter().all(unit_or_empty) || texts.iter().all(String::is_empty) {
            return None;
        }
        let numbers = |r: &[Vec<u8>]| {
            r.iter()
                .filter(|f| matches!(classify(f, &self.format), Value::Number(_)))
                .count()
        };
        if numbers(units) > 0 || numbers(data) < 2.min(data.len()) {
            return None;
        }
        Some((*line, texts))
    }

    /// Up to three content records of the file, whether a blank line followed the second,
    /// and whether every field of the first was quoted.
    #[allow(clippy::type_complexity)]
    fn first_rows(&mut self) -> Result<(Vec<(usize, Vec<Vec<u8>>)>, bool, bool)> {
        let mut lx = self.lexer();
        let mut fields = Vec::new();
        let mut rows: Vec<(usize, Vec<Vec<u8>>)> = Vec::new();
        let mut blank_after_second = false;
        let mut first_quoted = false;
        while rows.len() < 3 {
            let Some(rec) = self.next(&mut lx, &mut fields)? else {
                break;
            };
            match rec.kind {
                Kind::Blank if rows.len() == 2 => blank_after_second = true,
                Kind::Data if is_end_marker(&fields) => break,
                Kind::Data => {
                    if rows.is_empty() {
                        first_quoted = fields.iter().all(|f| self.bytes.get(f.at) == Some(&b'"'));
                    }
                    rows.push((rec.line, fields.iter().map(|f| f.text.to_vec()).collect()))
                }
                _ => {}
            }
        }
        Ok((rows, blank_after_second, first_quoted))
    }

    /// An index column: an empty (or `rownames`, `Unnamed: 0`) first name over rows
    /// numbered from 0 or 1.
    fn is_index_column(&self, names: &[String], rows: &[(usize, Vec<Vec<u8>>)]) -> bool {
        let index_name = names
            .first()
            .is_some_and(|n| n.is_empty() || n == "rownames" || n == "Unnamed: 0");
        let numbered = rows[1..]
            .iter()
            .map(|(_, r)| r.first().and_then(|f| whole_or_zero(f, &self.format)))
            .collect::<Option<Vec<usize>>>()
            .is_some_and(|v| !v.is_empty() && v[0] <= 1 && v.windows(2).all(|w| w[1] == w[0] + 1));
        index_name && numbered && names.len() > 2
    }

    /// The name line's text: the fields joined as written, cut to the drawn limit as it is
    /// read (a megabyte of name line costs no layout).
    fn name_line_text(&mut self, first: &[Vec<u8>], line: usize) -> String {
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
            title.push_str(&self.text(&f[..cut], line));
        }
        title
    }

    /// True for a number, or a date or time (ISO 8601, or matching `--timefmt`).
    pub(super) fn is_value(&self, f: &[u8]) -> bool {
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
    pub(super) fn block_sizes_after(&self, skip: usize) -> Option<(usize, usize)> {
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

    /// Says what the opening rows were taken for (an index column, a header, a name line,
    /// a Lednicer count line, a plotting box), and returns the name line.
    pub(super) fn announce_opening(
        &mut self,
        opening: &Opening,
        layout: &Layout,
    ) -> Option<NameLine> {
        let first = opening.first_line;
        self.announce_preamble(opening.units.as_ref());
        if let Some(fit) = opening.header_fit {
            self.header_fit_note(first, fit, opening.header.as_deref().unwrap_or_default());
        }
        if opening.index_column
            && opening.header_fit.is_none()
            && self.options.columns.is_none()
            && !layout.coords.contains(&0)
        {
            let name = opening
                .header
                .as_ref()
                .and_then(|h| h.first())
                .filter(|n| !n.is_empty())
                .map_or("an empty name".to_string(), |n| {
                    format!("\"{}\"", shown(n.as_bytes()))
                });
            self.note(
                first,
                format!(
                    "column 1 ({name}, rows numbered 0, 1, 2...) is an index column (as pandas and R write it): it is skipped; --columns chooses others"
                ),
            );
        }
        let mut name_line = None;
        if let Some(h) = &opening.header {
            let text = clip_text(&h.join(", "));
            self.routine_note(
                first,
                format!("line {first} is a header: {}", shown_long(&text)),
            );
            name_line = Some(NameLine {
                line: first,
                text,
                kind: "header",
            });
        } else if let Some(t) = &opening.title {
            self.routine_note(
                first,
                format!("line {first} \"{}\" is the curve's name", shown_long(t)),
            );
            name_line = Some(NameLine {
                line: first,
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
        if let Some(l) = opening.box_line {
            self.note(
                l,
                format!("line {l} has more numbers than the rows after it (a plotting box): it is not a point"),
            );
        }
        name_line
    }
}

/// True when the fields are distinct identifiers (column names), none with parentheses.
/// An empty first field, then whole numbers counting up by one from 0 or 1.
fn numbered_names(first: &[Vec<u8>], format: &crate::input::NumberFormat) -> bool {
    if first.len() < 3 || !number::trim(&first[0]).is_empty() {
        return false;
    }
    let numbers: Option<Vec<usize>> = first[1..]
        .iter()
        .map(|f| whole_or_zero(f, format))
        .collect();
    numbers.is_some_and(|v| v[0] <= 1 && v.windows(2).all(|w| w[1] == w[0] + 1))
}

fn distinct_identifiers(first: &[Vec<u8>]) -> bool {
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
}

impl Opening {
    /// The opening rows that are not data: a header or name line, a units row, a Lednicer
    /// count line, a plotting box.
    pub(super) fn rows_before_data(&self) -> usize {
        usize::from(self.header.is_some() || self.title.is_some())
            + usize::from(self.lednicer.is_some())
            + usize::from(self.box_line.is_some())
            + usize::from(self.units.is_some())
    }
}
