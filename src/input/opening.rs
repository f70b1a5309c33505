//! The first rows of a file: header, name line, Lednicer count line.

use crate::error::Result;
use crate::input::{
    Delimiter, Kind, MAX_LABEL, MAX_POINTS, Opening, Reader, Value, classify, clip_text,
    is_end_marker, number, time, whole_or_zero,
};

impl<'a> Reader<'a> {
    /// Looks at the first content rows: header, name line, Lednicer count line.
    pub(super) fn opening(&mut self) -> Result<Opening> {
        let (rows, blank_after_second) = self.first_rows()?;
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

    /// Up to three content records of the file, and whether a blank line followed the
    /// second.
    #[allow(clippy::type_complexity)]
    fn first_rows(&mut self) -> Result<(Vec<(usize, Vec<Vec<u8>>)>, bool)> {
        let mut lx = self.lexer();
        let mut fields = Vec::new();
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
        Ok((rows, blank_after_second))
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
}

/// True when the fields are distinct identifiers (column names), none with parentheses.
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
