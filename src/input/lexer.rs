//! Records and fields: the lines of a point file split the way gnuplot reads whitespace
//! columns and RFC 4180 reads CSV.
//!
//! - Whitespace files: any run of spaces and tabs separates fields; leading and trailing
//!   whitespace is ignored (gnuplot's `using 1:2` numbering).
//! - CSV (`,`), semicolon (`;`) and TSV (`--delimiter tab`): every delimiter separates, so
//!   two in a row make an empty field; spaces around a field are trimmed.
//! - In every kind, a field that starts with `"` is quoted (RFC 4180): it may hold the
//!   delimiter, `#`, a doubled quote `""` for `"`, and line breaks. A quote anywhere else in
//!   a field is an ordinary character.
//! - `#` outside quotes starts a comment that runs to the end of the line (gnuplot).
//! - Lines end with LF or CRLF; a file with CR but no LF at all (classic Mac) ends lines with CR.
//!
//! Only the bytes of the fields are looked at; the text of a comment need not be UTF-8.

use std::borrow::Cow;

/// How the fields of a row are separated.
///
/// ```
/// use splinefig::{input::Delimiter, parse_points};
/// let tabs = parse_points(b"x\ty\n0\t0\n1\t1\n", "a.tsv", &Default::default())?;
/// assert_eq!(tabs.delimiter, Delimiter::Whitespace); // single tabs: gnuplot's rule serves
/// let csv = parse_points(b"x;y\n0;0\n1;1\n", "a.csv", &Default::default())?;
/// assert_eq!((csv.delimiter, csv.delimiter.name()), (Delimiter::Semicolon, "semicolon"));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delimiter {
    /// `,`: CSV (RFC 4180).
    Comma,
    /// `;`: CSV as European spreadsheets export it (often with `--decimal-comma`).
    Semicolon,
    /// Every tab separates (TSV, where two tabs make an empty field).
    Tab,
    /// Any run of spaces and tabs separates (gnuplot data files).
    Whitespace,
}

impl Delimiter {
    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Delimiter::Comma => "comma",
            Delimiter::Semicolon => "semicolon",
            Delimiter::Tab => "tab",
            Delimiter::Whitespace => "whitespace",
        }
    }

    /// True when `#` starts a comment anywhere outside quotes (gnuplot's rule, for
    /// whitespace and tab columns); in CSV (comma or semicolon) only a line that starts
    /// with `#` is a comment and `#` inside a field is data (`Doe #80`).
    pub fn comments_anywhere(self) -> bool {
        matches!(self, Delimiter::Whitespace | Delimiter::Tab)
    }

    pub(crate) fn byte(self) -> Option<u8> {
        match self {
            Delimiter::Comma => Some(b','),
            Delimiter::Semicolon => Some(b';'),
            Delimiter::Tab => Some(b'\t'),
            Delimiter::Whitespace => None,
        }
    }
}

/// One field of a row.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Field<'a> {
    /// Byte offset in the file of the field's first character (its opening quote, if quoted).
    pub at: usize,
    /// The text, unquoted; borrowed unless it held `""` or a line break.
    pub text: Cow<'a, [u8]>,
}

/// What a record is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind<'a> {
    /// Nothing but spaces and tabs.
    Blank,
    /// Only a comment: the text after `#`.
    Comment(&'a [u8]),
    /// Fields (in the lexer's field buffer).
    Data,
}

/// One record: a line, or several when a quoted field holds line breaks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Record<'a> {
    /// 1-based line of its first byte.
    pub line: usize,
    /// Byte offset of its first byte.
    pub start: usize,
    /// What it is.
    pub kind: Kind<'a>,
}

/// A quoted field that never closes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct UnclosedQuote {
    /// Byte offset of the opening quote.
    pub at: usize,
}

/// Splits a file into records.
#[derive(Clone, Debug)]
pub(crate) struct Lexer<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
    eol: u8,
    delimiter: Delimiter,
}

/// The line-end byte of a file: LF, or CR for a file that has CR but no LF.
pub(crate) fn line_end(bytes: &[u8]) -> u8 {
    if memchr::memchr(b'\n', bytes).is_none() && memchr::memchr(b'\r', bytes).is_some() {
        b'\r'
    } else {
        b'\n'
    }
}

#[inline]
fn is_space(b: u8) -> bool {
    b == b' ' || b == b'\t' || b == b'\r'
}

/// Trims spaces, tabs and CRs from both ends, as byte offsets `(start, end)` into `b`.
#[inline]
fn trimmed(b: &[u8], mut start: usize, mut end: usize) -> (usize, usize) {
    while start < end && is_space(b[start]) {
        start += 1;
    }
    while end > start && is_space(b[end - 1]) {
        end -= 1;
    }
    (start, end)
}

impl<'a> Lexer<'a> {
    /// A lexer over `bytes` (BOM already removed), whose first byte is on line `first_line`.
    pub fn new(bytes: &'a [u8], delimiter: Delimiter, eol: u8, first_line: usize) -> Lexer<'a> {
        Lexer {
            bytes,
            pos: 0,
            line: first_line,
            eol,
            delimiter,
        }
    }

    /// Byte offset of the next record.
    pub fn pos(&self) -> usize {
        self.pos
    }

    /// Line of the next record.
    pub fn line(&self) -> usize {
        self.line
    }

    /// Skips one line that the caller read itself, ending before byte `next`.
    pub fn skip_line(&mut self, next: usize) {
        self.pos = next;
        self.line += 1;
    }

    /// Skips `lines` lines that the caller read itself, the last ending before byte `next`.
    pub fn skip_lines(&mut self, lines: usize, next: usize) {
        self.pos = next;
        self.line += lines;
    }

    /// The next record, its fields in `fields` (cleared first) when it is data.
    pub fn next_record(
        &mut self,
        fields: &mut Vec<Field<'a>>,
    ) -> Result<Option<Record<'a>>, UnclosedQuote> {
        fields.clear();
        let b = self.bytes;
        if self.pos >= b.len() {
            return Ok(None);
        }
        let start = self.pos;
        let line = self.line;
        let end = memchr::memchr(self.eol, &b[start..]).map_or(b.len(), |i| start + i);
        let text = &b[start..end];
        let record = |kind| Record { line, start, kind };
        if memchr::memchr(b'"', text).is_none() {
            // Fast path: no quotes, one line.
            self.pos = end + 1;
            self.line += 1;
            let hash = if self.delimiter.comments_anywhere() {
                memchr::memchr(b'#', text)
            } else {
                // CSV: a comment is a line that starts with `#`; elsewhere `#` is data.
                text.iter()
                    .position(|&c| !is_space(c))
                    .filter(|&i| text[i] == b'#')
            };
            let (content_end, comment) = match hash {
                Some(i) => (start + i, Some(&b[start + i + 1..end])),
                None => (end, None),
            };
            let (cs, ce) = trimmed(b, start, content_end);
            if cs == ce {
                return Ok(Some(record(match comment {
                    Some(c) => Kind::Comment(c),
                    None => Kind::Blank,
                })));
            }
            self.split_plain(cs, ce, fields);
            return Ok(Some(record(Kind::Data)));
        }
        self.split_quoted(start, fields).map(|comment_only| {
            Some(record(match comment_only {
                Some(c) => Kind::Comment(c),
                None if fields.is_empty() => Kind::Blank,
                None => Kind::Data,
            }))
        })
    }

    /// Splits the trimmed content `b[cs..ce]` (no quotes, no comment) into fields.
    #[inline]
    fn split_plain(&self, cs: usize, ce: usize, fields: &mut Vec<Field<'a>>) {
        let b = self.bytes;
        match self.delimiter.byte() {
            None => {
                let mut i = cs;
                while i < ce {
                    let s = i;
                    while i < ce && !is_space(b[i]) {
                        i += 1;
                    }
                    fields.push(Field {
                        at: s,
                        text: Cow::Borrowed(&b[s..i]),
                    });
                    while i < ce && is_space(b[i]) {
                        i += 1;
                    }
                }
            }
            Some(d) => {
                let mut s = cs;
                loop {
                    let e = memchr::memchr(d, &b[s..ce]).map_or(ce, |i| s + i);
                    let (fs, fe) = trimmed(b, s, e);
                    fields.push(Field {
                        at: fs,
                        text: Cow::Borrowed(&b[fs..fe]),
                    });
                    if e >= ce {
                        break;
                    }
                    s = e + 1;
                }
            }
        }
    }

    /// The general path: a record with quotes, which may span lines. Returns the comment
    /// text when the record holds only a comment.
    fn split_quoted(
        &mut self,
        start: usize,
        fields: &mut Vec<Field<'a>>,
    ) -> Result<Option<&'a [u8]>, UnclosedQuote> {
        let b = self.bytes;
        let eol = self.eol;
        let delim = self.delimiter.byte();
        let at_end = |i: usize| i >= b.len() || b[i] == eol;
        let anywhere = self.delimiter.comments_anywhere();
        // `#` that starts a comment at `i` (in CSV only as the line's first character).
        let hash_at = |i: usize, first: bool| b[i] == b'#' && (anywhere || first);
        let mut i = start;
        let mut comment: Option<&'a [u8]> = None;
        // After a delimiter a field always follows (possibly empty).
        let mut need_field = false;
        loop {
            while i < b.len() && b[i] != eol && is_space(b[i]) && Some(b[i]) != delim {
                i += 1;
            }
            if at_end(i) || hash_at(i, fields.is_empty() && !need_field) {
                if need_field {
                    fields.push(Field {
                        at: i,
                        text: Cow::Borrowed(&[]),
                    });
                }
                if !at_end(i) {
                    let e = memchr::memchr(eol, &b[i..]).map_or(b.len(), |k| i + k);
                    comment = Some(&b[i + 1..e]);
                    i = e;
                }
                break;
            }
            let field_start = i;
            if b[i] == b'"' {
                // Quoted: up to the closing quote; "" is a quote; line breaks are kept.
                let mut owned: Option<Vec<u8>> = None;
                let mut seg = i + 1;
                let mut j = i + 1;
                loop {
                    let Some(k) = memchr::memchr(b'"', &b[j..]).map(|k| j + k) else {
                        return Err(UnclosedQuote { at: field_start });
                    };
                    self.line += b[j..k].iter().filter(|&&c| c == eol).count();
                    if b.get(k + 1) == Some(&b'"') {
                        owned
                            .get_or_insert_with(Vec::new)
                            .extend_from_slice(&b[seg..=k]);
                        seg = k + 2;
                        j = k + 2;
                        continue;
                    }
                    let text = match owned {
                        Some(mut o) => {
                            o.extend_from_slice(&b[seg..k]);
                            Cow::Owned(o)
                        }
                        None if b[seg..k].contains(&eol) => Cow::Owned(b[seg..k].to_vec()),
                        None => Cow::Borrowed(&b[seg..k]),
                    };
                    i = k + 1;
                    // Anything after the closing quote up to the separator is kept (leniently).
                    let tail_start = i;
                    while !at_end(i) && Some(b[i]) != delim && !(anywhere && b[i] == b'#') {
                        if delim.is_none() && is_space(b[i]) {
                            break;
                        }
                        i += 1;
                    }
                    let (ts, te) = trimmed(b, tail_start, i);
                    let text = if ts < te {
                        let mut o = text.into_owned();
                        o.extend_from_slice(&b[ts..te]);
                        Cow::Owned(o)
                    } else {
                        text
                    };
                    fields.push(Field {
                        at: field_start,
                        text,
                    });
                    break;
                }
            } else {
                while !at_end(i) && Some(b[i]) != delim && !(anywhere && b[i] == b'#') {
                    if delim.is_none() && is_space(b[i]) {
                        break;
                    }
                    i += 1;
                }
                let (fs, fe) = trimmed(b, field_start, i);
                fields.push(Field {
                    at: fs,
                    text: Cow::Borrowed(&b[fs..fe]),
                });
            }
            need_field = false;
            if i < b.len() && Some(b[i]) == delim {
                i += 1;
                need_field = true;
            }
        }
        self.pos = i + 1;
        self.line += 1;
        Ok(if fields.is_empty() { comment } else { None })
    }
}

/// The 1-based line and character column of byte offset `at`, for a record that starts at
/// byte `start` on line `line`.
pub(crate) fn position(
    bytes: &[u8],
    eol: u8,
    start: usize,
    line: usize,
    at: usize,
) -> (usize, usize) {
    let at = at.min(bytes.len());
    let before = &bytes[start.min(at)..at];
    let breaks = memchr::memchr_iter(eol, before).count();
    let line_start = memchr::memrchr(eol, before).map_or(start, |i| start + i + 1);
    // Characters, not bytes: count the bytes that start a UTF-8 sequence.
    let col = 1 + bytes[line_start..at]
        .iter()
        .filter(|&&c| (c & 0xc0) != 0x80)
        .count();
    (line + breaks, col)
}

/// Chooses the delimiter of a file from its first content lines: semicolon or comma when
/// most lines after the first have one outside quotes and comments (the first line may be
/// a title such as `HN-801 BASIC (c) 2004, Hanley`), else whitespace. With `decimal_comma`
/// a comma is never a delimiter.
pub(crate) fn detect(bytes: &[u8], eol: u8, decimal_comma: bool) -> Delimiter {
    match detect_with(bytes, eol, decimal_comma, true) {
        // CSV keeps `#` inside fields (`Doe #80,1,2`): when every line has a separator
        // once only a line's leading `#` starts a comment, the file is CSV.
        Delimiter::Whitespace => match detect_with(bytes, eol, decimal_comma, false) {
            d @ (Delimiter::Comma | Delimiter::Semicolon) => d,
            _ => Delimiter::Whitespace,
        },
        d => d,
    }
}

/// [`detect`] with `#` starting a comment anywhere (`hash_anywhere`), or only as a line's
/// first character, when then every line must agree.
fn detect_with(bytes: &[u8], eol: u8, decimal_comma: bool, hash_anywhere: bool) -> Delimiter {
    let mut seen: Vec<(bool, bool)> = Vec::new();
    for line in bytes.split(|&c| c == eol) {
        if seen.len() >= 12 {
            break;
        }
        let mut in_quotes = false;
        let (mut comma, mut semi, mut content) = (false, false, false);
        for &c in line {
            match c {
                b'"' => in_quotes = !in_quotes,
                b'#' if !in_quotes && (hash_anywhere || !content) => break,
                b',' if !in_quotes => comma = true,
                b';' if !in_quotes => semi = true,
                _ => {}
            }
            content |= !is_space(c);
        }
        if content {
            seen.push((comma, semi));
        }
    }
    let considered = if seen.len() > 1 {
        &seen[1..]
    } else {
        &seen[..]
    };
    let most = |f: &dyn Fn(&(bool, bool)) -> bool| {
        let n = considered.iter().filter(|s| f(s)).count();
        n > 0 && (if hash_anywhere { 2 * n } else { n }) >= considered.len()
    };
    if most(&|s| s.1) {
        Delimiter::Semicolon
    } else if !decimal_comma && most(&|s| s.0) {
        Delimiter::Comma
    } else {
        Delimiter::Whitespace
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(text: &str, d: Delimiter) -> Vec<(usize, Vec<String>)> {
        let b = text.as_bytes();
        let mut lx = Lexer::new(b, d, line_end(b), 1);
        let mut fields = Vec::new();
        let mut out = Vec::new();
        while let Some(r) = lx.next_record(&mut fields).unwrap() {
            if r.kind == Kind::Data {
                out.push((
                    r.line,
                    fields
                        .iter()
                        .map(|f| String::from_utf8_lossy(&f.text).into_owned())
                        .collect(),
                ));
            }
        }
        out
    }

    fn v(s: &[&str]) -> Vec<String> {
        s.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn whitespace_runs_separate_as_in_gnuplot() {
        let r = rows("\t1\t\t2   3 \t\n  4 5\t\n", Delimiter::Whitespace);
        assert_eq!(r[0], (1, v(&["1", "2", "3"])));
        assert_eq!(r[1], (2, v(&["4", "5"])));
    }

    #[test]
    fn hash_is_data_inside_csv_fields_and_a_comment_in_whitespace_columns() {
        let r = rows(
            "# note\nDoe #80,1,2\n  # also a note\nRoe,2,3\n",
            Delimiter::Comma,
        );
        assert_eq!(
            r,
            vec![(2, v(&["Doe #80", "1", "2"])), (4, v(&["Roe", "2", "3"]))]
        );
        let r = rows("1 2 # a, b\n", Delimiter::Whitespace);
        assert_eq!(r[0].1, v(&["1", "2"]));
        let csv = b"name,x,y\nDoe #80,1,2\nRoe,2,3\nPoe #1,3,1\n";
        assert_eq!(detect(csv, b'\n', false), Delimiter::Comma);
        let gnuplot = b"1 2\n3 4 # a, b\n5 6\n";
        assert_eq!(detect(gnuplot, b'\n', false), Delimiter::Whitespace);
    }

    #[test]
    fn csv_keeps_empty_fields_and_trims() {
        let r = rows("1,,3\n 4 , 5 ,\n", Delimiter::Comma);
        assert_eq!(r[0].1, v(&["1", "", "3"]));
        assert_eq!(r[1].1, v(&["4", "5", ""]));
        let r = rows("1\t\t3\n", Delimiter::Tab);
        assert_eq!(r[0].1, v(&["1", "", "3"]));
    }

    #[test]
    fn quoted_fields_hold_delimiters_quotes_comments_and_line_breaks() {
        let text =
            "\"Seattle, WA\",1,2\n\"say \"\"hi\"\"\",3,4\n\"two\nlines\",5,6 # c\n\"#1\",7,8\n";
        let r = rows(text, Delimiter::Comma);
        assert_eq!(r[0], (1, v(&["Seattle, WA", "1", "2"])));
        assert_eq!(r[1], (2, v(&["say \"hi\"", "3", "4"])));
        // In CSV only a line's leading `#` starts a comment: inside a field it is data.
        assert_eq!(r[2], (3, v(&["two\nlines", "5", "6 # c"])));
        assert_eq!(
            r[3],
            (5, v(&["#1", "7", "8"])),
            "lines counted through the break"
        );
        let r = rows("\"New York\" 1 2\n5'11\" 3 4\n", Delimiter::Whitespace);
        assert_eq!(r[0].1, v(&["New York", "1", "2"]));
        assert_eq!(r[1].1, v(&["5'11\"", "3", "4"]));
        let r = rows("1,\"\"\n", Delimiter::Comma);
        assert_eq!(r[0].1, v(&["1", ""]));
    }

    #[test]
    fn an_unclosed_quote_is_reported_where_it_opens() {
        let b = b"1,2\n3,\"abc\n4,5\n";
        let mut lx = Lexer::new(b, Delimiter::Comma, b'\n', 1);
        let mut f = Vec::new();
        lx.next_record(&mut f).unwrap();
        assert_eq!(lx.next_record(&mut f), Err(UnclosedQuote { at: 6 }));
        assert_eq!(position(b, b'\n', 4, 2, 6), (2, 3));
    }

    #[test]
    fn comments_blanks_and_cr_line_ends() {
        let b = b"# name: a\r\n \t\r\n1 2 # x\r\n";
        let mut lx = Lexer::new(b, Delimiter::Whitespace, line_end(b), 1);
        let mut f = Vec::new();
        let k: Vec<_> =
            std::iter::from_fn(|| lx.next_record(&mut f).unwrap().map(|r| r.kind)).collect();
        assert_eq!(k[0], Kind::Comment(b" name: a\r"));
        assert_eq!(k[1], Kind::Blank);
        assert_eq!(k[2], Kind::Data);
        let r = rows("1 2\r3 4\r", Delimiter::Whitespace);
        assert_eq!(r, vec![(1, v(&["1", "2"])), (2, v(&["3", "4"]))]);
    }

    #[test]
    fn positions_count_characters() {
        let b = "é,1,x\n".as_bytes();
        assert_eq!(position(b, b'\n', 0, 7, 5), (7, 5));
    }

    #[test]
    fn the_delimiter_comes_from_the_data_lines() {
        let d = |s: &str, dc| detect(s.as_bytes(), b'\n', dc);
        assert_eq!(d("x,y\n1,2\n", false), Delimiter::Comma);
        assert_eq!(d("x;y\n1,5;2\n", true), Delimiter::Semicolon);
        assert_eq!(d("x;y\n1,5;2\n", false), Delimiter::Semicolon);
        assert_eq!(d("1 2\n3 4\n", false), Delimiter::Whitespace);
        assert_eq!(d("1\t2\n", false), Delimiter::Whitespace);
        assert_eq!(
            d("HN-801 (c) 2004, Hanley\n1.0 0.0\n0.5 0.1\n", false),
            Delimiter::Whitespace
        );
        assert_eq!(d("1 2 # a, b\n3 4\n", false), Delimiter::Whitespace);
        assert_eq!(d("\"a,b\" 1\n\"c,d\" 2\n", false), Delimiter::Whitespace);
        assert_eq!(d("1,2\n", false), Delimiter::Comma);
    }
}
