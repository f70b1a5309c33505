//! The reader's pass over the rows: records, values, notes and warnings.

use super::bulk;
use super::preamble::{axis_labels, settings_block, skip_lines};
use crate::error::{Error, Result};
use crate::input::{
    Assembly, Curve, Delimiter, FastRow, Field, FileKind, Kind, Layout, Lexer, MAX_POINTS,
    MISSING_WARNINGS, NumberFormat, Opening, Reader, Value, Warning, airfoil, classify, clip_text,
    column_label, decode, is_end_marker, lexer, number, regroup, shown, shown_long, time,
};
use crate::{PointFile, ReadOptions};

/// What the pass over the rows found, beyond the points.
#[derive(Default)]
pub(super) struct Rows {
    /// Content rows seen (data and text, not blank or comment).
    content: usize,
    /// The first text row after the contour of a titled file.
    text_after_data: Option<usize>,
    /// Line and field count of the first data row.
    first_data: Option<(usize, usize)>,
    wide_warned: bool,
    missing_warned: usize,
    /// Rows with missing values past the warned ones: count, last line.
    missing_more: Option<(usize, usize)>,
}

impl<'a> Reader<'a> {
    pub(super) fn new(
        bytes: &'a [u8],
        source_name: &'a str,
        options: &'a ReadOptions,
    ) -> Result<Reader<'a>> {
        if let Some(fmt) = &options.timefmt {
            time::check_format(fmt).map_err(Error::InvalidOption)?;
        }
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
        let skip = skip_lines(bytes, eol, options.skip_rows, source_name)?;
        let delimiter = match options.delimiter {
            Some(Delimiter::Comma) if options.decimal_comma => {
                return Err(Error::InvalidOption(
                    "--decimal-comma cannot be used with --delimiter comma".into(),
                ));
            }
            Some(d) => d,
            None => lexer::detect(&bytes[skip.0..], eol, options.decimal_comma),
        };
        let format = NumberFormat {
            decimal_comma: options.decimal_comma,
            missing: options
                .missing
                .iter()
                .map(|m| number::trim(m.as_bytes()).to_vec())
                .filter(|m| !m.is_empty())
                .collect(),
        };
        // Instrument settings above the data are found when no --skip-rows is given.
        let found = (options.skip_rows == 0)
            .then(|| settings_block(bytes, eol, delimiter, &format))
            .flatten();
        let (skip, settings) = match found {
            Some((at, lines, keys)) => ((at, lines), keys),
            None => (skip, Vec::new()),
        };
        if delimiter == Delimiter::Whitespace && options.thousands == Some(b' ') {
            return Err(Error::InvalidOption(
                "--thousands ' ' needs columns separated by something else than spaces (--delimiter): a space would split the number".into(),
            ));
        }
        Ok(Reader {
            bytes,
            source_name,
            options,
            eol,
            delimiter,
            format,
            warnings: Vec::new(),
            latin1_warned: false,
            x_col: None,
            time_cols: Vec::new(),
            x_text: Vec::new(),
            skip,
            settings,
            titles_skipped: Vec::new(),
            grouped_noted: false,
            bulk: bulk::Bulk::for_file(bytes.len()),
        })
    }

    pub(super) fn err(&self, line: usize, column: Option<usize>, message: String) -> Error {
        Error::Parse {
            source_name: self.source_name.to_string(),
            line,
            column,
            message,
        }
    }

    pub(super) fn say(&mut self, line: usize, message: String, note: bool) {
        self.warnings.push(Warning {
            source_name: self.source_name.to_string(),
            line,
            message,
            note,
            routine: false,
        });
    }

    /// A note of the ordinary reading (a header row of names): said under `-v` only.
    pub(super) fn routine_note(&mut self, line: usize, message: String) {
        self.say(line, message, true);
        if let Some(w) = self.warnings.last_mut() {
            w.routine = true;
        }
    }

    pub(super) fn warn(&mut self, line: usize, message: String) {
        self.say(line, message, false);
    }

    pub(super) fn note(&mut self, line: usize, message: String) {
        self.say(line, message, true);
    }

    /// Text for names and labels, warning once when it is not UTF-8.
    pub(super) fn text(&mut self, b: &[u8], line: usize) -> String {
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

    pub(super) fn lexer(&self) -> Lexer<'a> {
        let mut lx = Lexer::new(self.bytes, self.delimiter, self.eol, 1);
        lx.skip_lines(self.skip.1, self.skip.0);
        lx
    }

    /// The next record, with lexing errors turned into messages.
    pub(super) fn next(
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

    pub(super) fn read(mut self) -> Result<PointFile> {
        let opening = self.opening()?;
        let layout = self.layout(&opening)?;
        self.x_col = layout.coords.first().copied();
        // A --timefmt of digits alone (`%Y`, `%Y%m%d`, `%s`) reads x, whose values look
        // like numbers: x is its time column from the first row.
        if let (Some(fmt), Some(x)) = (&self.options.timefmt, self.x_col)
            && time::digits_only(fmt)
        {
            self.time_cols.push(x);
        }
        let name_line = self.announce_opening(&opening, &layout);
        let dim = layout.coords.len();
        let mut asm = Assembly::new(opening.title.clone(), &layout);
        let rows = self.rows(&opening, &layout, &mut asm)?;
        let started = asm.started;
        let datasets = if started { asm.dataset + 1 } else { 0 };
        let Assembly {
            mut pieces,
            mut series,
            group_order: asm_groups,
            ..
        } = asm;
        if pieces.is_empty() {
            return Err(self.no_data(&opening, rows.content, started));
        }
        if layout.group.is_some() {
            (pieces, series) = regroup(pieces, &asm_groups);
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
            series = self.select_index(sel, &mut curves, series, datasets)?;
        }
        self.keep_lone_points(&mut curves)?;
        self.announce_titles_skipped();
        self.warnings.sort_by_key(|w| w.line);
        let mut time_axes = [false; 3];
        for (k, c) in layout.coords.iter().enumerate() {
            time_axes[k] = self.time_cols.contains(c);
        }
        let axis_labels = axis_labels(opening.units.as_ref(), &layout, opening.header.as_deref());
        Ok(PointFile {
            source_name: self.source_name.to_string(),
            header: opening.header,
            title: opening.title,
            name_line,
            time_axes,
            x_text: std::mem::take(&mut self.x_text),
            kind,
            delimiter: self.delimiter,
            curves,
            series,
            datasets,
            warnings: self.warnings,
            weights: None,
            axis_labels,
        })
    }

    /// Reads every row after the opening into `asm`, with the notes and warnings they call
    /// for.
    fn rows(&mut self, opening: &Opening, layout: &Layout, asm: &mut Assembly) -> Result<Rows> {
        let names = opening.header.clone();
        let names = names.as_deref();
        let dim = layout.coords.len();
        let mut lx = self.lexer();
        let mut fields: Vec<Field<'a>> = Vec::new();
        let skip = opening.rows_before_data();
        let titled = opening.title.is_some() && opening.lednicer.is_none();
        let mut st = Rows::default();
        let fast = FastRow::new(layout, self.delimiter, self.options.decimal_comma)
            .filter(|_| self.time_cols.is_empty() && self.options.thousands.is_none());
        let mut values = [0.0f64; 4];
        // Where the run of plain rows up to here began.
        let mut run: Option<usize> = None;
        loop {
            // Plain rows in one pass; anything else takes the general path below.
            if let (Some(f), Some((_, width))) = (&fast, st.first_data)
                && st.content >= skip
                && let Some((n, next)) = f.read(self.bytes, lx.pos(), self.eol, &mut values)
                && n <= width
            {
                let run_start = *run.get_or_insert(lx.pos());
                let line = lx.line();
                lx.skip_line(next);
                st.content += 1;
                asm.row();
                asm.started = true;
                let p = FastRow::point(&values, dim);
                asm.point(line, p, values[3], None, None, self.source_name)?;
                self.read_bulk(f, &mut lx, (run_start, width, dim), asm, &mut st)?;
                continue;
            }
            run = None;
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
                self.end_marker(line, &lx);
                break;
            }
            st.content += 1;
            if st.content <= skip {
                continue;
            }
            asm.row();
            // A titled file (an airfoil): text rows before the contour are more title
            // lines, rows of dots are placeholders, and the first text row after it ends
            // the contour (free-text notes follow).
            if titled && !self.coords_numeric(&fields, layout) {
                if self.title_row_skipped(&fields, line, asm) {
                    continue;
                }
                st.text_after_data = Some(line);
                break;
            }
            if self.block_header(&fields, line, layout, asm) {
                continue;
            }
            asm.started = true;
            if !self.row_width_ok(&fields, &rec, &lx, layout, names, asm)? {
                continue;
            }
            self.warn_wide(&fields, line, dim, &mut st);
            self.saw_group(&fields, layout, line, asm);
            let Some((p, t)) = self.row_values(&fields, &rec, layout, names, asm, &mut st)? else {
                continue;
            };
            let text_of = |me: &mut Self, col: Option<usize>| {
                col.map(|col| {
                    let raw = fields
                        .get(col)
                        .map(|f| number::trim(&f.text).to_vec())
                        .unwrap_or_default();
                    clip_text(&me.text(&raw, line))
                })
            };
            let label = text_of(self, layout.label);
            let group = text_of(self, layout.group);
            asm.point(line, p, t, label, group, self.source_name)?;
        }
        asm.end_piece();
        if let Some(l) = st.text_after_data {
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
        if let Some((n, last)) = st.missing_more {
            self.warn(
                last,
                format!("and {n} more rows with missing values (the last on this line)"),
            );
        }
        Ok(st)
    }

    /// Groups go in order of first appearance, rows with a missing value included.
    fn saw_group(
        &mut self,
        fields: &[Field<'_>],
        layout: &Layout,
        line: usize,
        asm: &mut Assembly,
    ) {
        if let Some(g) = layout.group.and_then(|c| fields.get(c)) {
            asm.saw_group(clip_text(&self.text(number::trim(&g.text), line)));
        }
    }

    /// After a plain row, in a run of them from byte `run_start`: the plain rows ahead in
    /// bulk when the run is long and the file has enough left (`width` fields at most, `dim`
    /// coordinates), added to the current curve as the row-by-row path adds them.
    fn read_bulk(
        &mut self,
        fast: &FastRow,
        lx: &mut Lexer<'a>,
        (run_start, width, dim): (usize, usize, usize),
        asm: &mut Assembly,
        st: &mut Rows,
    ) -> Result<()> {
        let (start, first_line) = (lx.pos(), lx.line());
        let run = start - run_start;
        let Some(bulk) = self.bulk.filter(|b| b.wants(run, self.bytes.len() - start)) else {
            return Ok(());
        };
        let Some(piece) = asm.current.as_mut() else {
            return Ok(());
        };
        let limit = MAX_POINTS.saturating_sub(asm.total);
        let shape = (width, dim, limit);
        let got = bulk
            .read(
                fast,
                self.bytes,
                (start, run),
                self.eol,
                shape,
                &mut piece.points,
                piece.t.as_mut(),
            )
            .and_then(|got| {
                if let Some(got) = got {
                    piece.lines.try_reserve(got.rows)?;
                    piece.lines.extend(first_line..first_line + got.rows);
                }
                Ok(got)
            })
            .map_err(|_| {
                Error::LimitExceeded(format!(
                    "{}: out of memory after {} points",
                    self.source_name,
                    piece.points.len()
                ))
            })?;
        let Some(got) = got else {
            // The window goes past the file's limit of points: row by row from here.
            self.bulk = None;
            return Ok(());
        };
        lx.skip_lines(got.rows, got.end);
        st.content += got.rows;
        asm.total += got.rows;
        Ok(())
    }

    /// gnuplot's end of data on `line`: said, with whether lines after it are left unread.
    fn end_marker(&mut self, line: usize, lx: &Lexer<'a>) {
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
    }

    /// True when every coordinate column of the row holds a number.
    fn coords_numeric(&self, fields: &[Field<'_>], layout: &Layout) -> bool {
        layout.coords.iter().all(|&c| {
            fields
                .get(c)
                .is_some_and(|f| classify(&f.text, &self.format).is_numeric())
        })
    }

    /// A text row of a titled file: true (and said) when it is skipped, a placeholder of
    /// dots or another title line before the contour; false when it ends the contour.
    fn title_row_skipped(&mut self, fields: &[Field<'_>], line: usize, asm: &Assembly) -> bool {
        // Dots in a field stand for a value not given (`......`, `0.00 .......`).
        let is_dots = |f: &Field<'_>| {
            let t = number::trim(&f.text);
            t.len() >= 2 && t.iter().all(|&c| c == b'.')
        };
        let dots = fields.iter().any(is_dots)
            && fields
                .iter()
                .all(|f| is_dots(f) || classify(&f.text, &self.format).is_numeric());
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
            return true;
        }
        if !asm.started {
            // Said together once the data starts (a NIST file has dozens).
            self.titles_skipped.push((line, text));
            return true;
        }
        false
    }

    /// A block may open with its own header row (gnuplot's `columnheader`): no number of
    /// any kind in any field. True when this row is one (its name is the block's).
    fn block_header(
        &mut self,
        fields: &[Field<'_>],
        line: usize,
        layout: &Layout,
        asm: &mut Assembly,
    ) -> bool {
        if !(asm.at_block_start && asm.started) {
            return false;
        }
        let kinds = || fields.iter().map(|f| classify(&f.text, &self.format));
        if !(kinds().all(|v| !v.is_numeric()) && kinds().any(|v| v == Value::Text)) {
            return false;
        }
        if asm.pending_name.is_none() {
            let y = layout.coords.get(1).copied().unwrap_or(0);
            let f = fields.get(y).or(fields.first());
            let name = f.map(|f| f.text.to_vec()).unwrap_or_default();
            let name = clip_text(&self.text(number::trim(&name), line));
            asm.pending_name = Some(name).filter(|n| !n.is_empty());
        }
        true
    }

    /// Checks the row has the columns read: a short last row (a file cut off while
    /// written) is skipped, as gnuplot does, and said (false); any other is an error.
    fn row_width_ok(
        &mut self,
        fields: &[Field<'_>],
        rec: &lexer::Record<'_>,
        lx: &Lexer<'a>,
        layout: &Layout,
        names: Option<&[String]>,
        asm: &Assembly,
    ) -> Result<bool> {
        if fields.len() >= layout.needed {
            return Ok(true);
        }
        if asm.total > 0 && self.is_last_row(lx) {
            self.note(
                rec.line,
                format!(
                    "the last row has {} field{} where {} columns are read: it is skipped",
                    fields.len(),
                    if fields.len() == 1 { "" } else { "s" },
                    layout.needed
                ),
            );
            return Ok(false);
        }
        let name = column_label(names, layout.needed - 1);
        let (l, col) = lexer::position(
            self.bytes,
            self.eol,
            rec.start,
            rec.line,
            self.record_end(fields, rec.start),
        );
        Err(self.err(
            l,
            Some(col),
            format!(
                "expected {} columns (up to {name}), found {}",
                layout.needed,
                fields.len()
            ),
        ))
    }

    /// Warns once about a row wider than the first data row (the extra fields are unused).
    fn warn_wide(&mut self, fields: &[Field<'_>], line: usize, dim: usize, st: &mut Rows) {
        match st.first_data {
            None => st.first_data = Some((line, fields.len())),
            Some((first_line, n))
                if !st.wide_warned
                    && fields.len() > n
                    && fields[n..]
                        .iter()
                        .any(|f| !number::trim(&f.text).is_empty()) =>
            {
                st.wide_warned = true;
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
    }

    /// The point and t value the row gives; `None` when a value is missing, which breaks
    /// the curve there (warned for the first [`MISSING_WARNINGS`], counted after).
    fn row_values(
        &mut self,
        fields: &[Field<'_>],
        rec: &lexer::Record<'_>,
        layout: &Layout,
        names: Option<&[String]>,
        asm: &mut Assembly,
        st: &mut Rows,
    ) -> Result<Option<([f64; 3], f64)>> {
        let mut p = [0.0f64; 3];
        let mut gap: Option<(usize, &'static str)> = None;
        let cols = layout
            .coords
            .iter()
            .copied()
            .enumerate()
            .chain(layout.t.map(|c| (3, c)));
        let mut t = 0.0;
        for (k, col) in cols {
            match self.value(&fields[col], col, names, rec)? {
                Some(v) if k == 3 => t = v,
                Some(v) => p[k] = v,
                None => {
                    gap.get_or_insert((col, self.missing_kind(&fields[col])));
                }
            }
        }
        let Some((col, what)) = gap else {
            return Ok(Some((p, t)));
        };
        // A missing value breaks the curve here (--gaps join: the row is left out).
        let join = self.options.gaps == crate::input::Gaps::Join;
        if !join {
            asm.end_piece();
        }
        let line = rec.line;
        if st.missing_warned < MISSING_WARNINGS {
            st.missing_warned += 1;
            let name = column_label(names, col);
            let what_then = if join {
                "the row is left out and the curve joined across it (--gaps join)"
            } else {
                "the curve is broken here"
            };
            self.warn(line, format!("{name} is missing ({what}): {what_then}"));
        } else {
            let (n, _) = st.missing_more.unwrap_or((0, line));
            st.missing_more = Some((n + 1, line));
        }
        Ok(None)
    }

    /// The error of a file without a point: what it held instead.
    fn no_data(&self, opening: &Opening, content: usize, started: bool) -> Error {
        let message =
            if let (true, false, Some(hint)) = (content > 0, started, self.text_column_hint()) {
                hint
            } else if content > 0 && !started && opening.header.is_some() {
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
        Error::NoData {
            source_name: self.source_name.to_string(),
            message,
        }
    }

    /// True when no data row follows the lexer's position.
    pub(super) fn is_last_row(&self, lx: &Lexer<'a>) -> bool {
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
    pub(super) fn record_end(&self, fields: &[Field<'_>], start: usize) -> usize {
        fields.last().map_or(start, |f| {
            let mut end = f.at + f.text.len();
            // A quoted field's closing quote.
            if self.bytes.get(f.at) == Some(&b'"') {
                end += 2;
            }
            end
        })
    }

    pub(super) fn missing_kind(&self, f: &Field<'_>) -> &'static str {
        match classify(&f.text, &self.format) {
            Value::NaN => "NaN",
            _ if number::trim(&f.text).is_empty() => "an empty field",
            _ if number::trim(&f.text) == b"?" => "?",
            _ => "a missing-value marker",
        }
    }

    /// The number in field `f` (column `col`), `None` for a missing value, or the error.
    #[inline]
    pub(super) fn value(
        &mut self,
        f: &Field<'_>,
        col: usize,
        names: Option<&[String]>,
        rec: &lexer::Record<'_>,
    ) -> Result<Option<f64>> {
        // --thousands first: `2.500` with `.` is 2500, not 2.5.
        if let Some(sep) = self.options.thousands
            && let Some(x) = number::ungrouped(&f.text, sep, self.format.decimal_comma)
        {
            return Ok(Some(x));
        }
        let v = classify(&f.text, &self.format);
        if let Value::Number(x) = v
            && (self.options.timefmt.is_none() || !self.time_cols.contains(&col))
        {
            return Ok(Some(x));
        }
        if matches!(v, Value::Missing | Value::NaN) {
            return Ok(None);
        }
        if v == Value::Text
            && let Some(x) = self.grouped(&f.text, f.at, rec.line)
        {
            return Ok(Some(x));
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
                None => match time::parse_iso(raw) {
                    None if time::iso_out_of_range(raw) => {
                        return Err(self.err(
                            line,
                            Some(c),
                            format!(
                                "{name}: the date \"{text}\" is out of range: dates and times from {} to {} can be read",
                                time::FIRST, time::LAST
                            ),
                        ));
                    }
                    secs => secs,
                },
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
                let hint = self.not_a_number_hint(&f.text, col, rec.start);
                format!("{name}: expected a number, found \"{text}\"{hint}")
            }
        };
        Err(self.err(line, Some(c), message))
    }
}
