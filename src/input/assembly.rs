//! Curves assembled from rows (blocks, data sets, series), and the fast row reader.

use crate::error::{Error, Result};
use crate::input::{
    Delimiter, HashMap, Layout, MAX_ABS_VALUE, MAX_POINTS, Piece, Series, number, push,
};

/// Curves being assembled from rows: gnuplot's blocks, data sets and series.
pub(super) struct Assembly {
    pub(super) pieces: Vec<Piece>,
    pub(super) current: Option<Piece>,
    pub(super) series: Vec<Series>,
    pub(super) by_name: HashMap<String, usize>,
    pub(super) current_series: Option<usize>,
    /// A name for the next block (`# name:`, a header row, the name line).
    pub(super) pending_name: Option<String>,
    pub(super) dataset: usize,
    pub(super) block: usize,
    /// Blank lines since the last data row.
    pub(super) blank_run: usize,
    /// A data row has been seen (blank lines before it end nothing).
    pub(super) started: bool,
    pub(super) at_block_start: bool,
    pub(super) total: usize,
    pub(super) has_t: bool,
    pub(super) has_labels: bool,
    pub(super) has_groups: bool,
    /// `--group` values by first appearance (rows with a missing value included): value
    /// to rank.
    pub(super) group_order: HashMap<String, usize>,
}

impl Assembly {
    pub(super) fn new(name: Option<String>, layout: &Layout) -> Assembly {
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
            group_order: HashMap::new(),
        }
    }

    /// Notes that a row of group `value` was read (whether or not it made a point).
    pub(super) fn saw_group(&mut self, value: String) {
        let rank = self.group_order.len();
        self.group_order.entry(value).or_insert(rank);
    }

    pub(super) fn end_piece(&mut self) {
        if let Some(p) = self.current.take() {
            self.pieces.push(p);
        }
    }

    pub(super) fn blank(&mut self) {
        self.blank_run += 1;
        self.end_piece();
    }

    /// A data row arrives: the blank lines before it end a block (one) or a data set (two).
    #[inline]
    pub(super) fn row(&mut self) {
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
    pub(super) fn point(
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
pub(super) struct FastRow {
    /// The value slot of each column (x, y, z, t), or `NONE`.
    pub(super) slot: [u8; 32],
    pub(super) whitespace: bool,
    pub(super) delimiter: u8,
    pub(super) point: u8,
    pub(super) needed: usize,
}

impl FastRow {
    const NONE: u8 = u8::MAX;

    pub(super) fn new(
        layout: &Layout,
        delimiter: Delimiter,
        decimal_comma: bool,
    ) -> Option<FastRow> {
        if layout.label.is_some() || layout.group.is_some() || layout.needed > 32 {
            return None;
        }
        // One slot per column: a column read twice (`--columns 3,3`, the weights' second
        // reading) takes the general path, which reads each coordinate on its own.
        let mut used: Vec<usize> = layout
            .coords
            .iter()
            .chain(layout.t.iter())
            .copied()
            .collect();
        used.sort_unstable();
        if used.windows(2).any(|w| w[0] == w[1]) {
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

    /// The point of values read by [`FastRow::read`] (`z` is 0 unless `dim` is 3).
    #[inline]
    pub(super) fn point(values: &[f64; 4], dim: usize) -> [f64; 3] {
        [values[0], values[1], if dim == 3 { values[2] } else { 0.0 }]
    }

    /// The row starting at `b[i]`: its values into `out` by slot, and `(fields, next line)`;
    /// `None` for anything but a plain row (nothing is changed then).
    #[inline]
    pub(super) fn read(
        &self,
        b: &[u8],
        mut i: usize,
        eol: u8,
        out: &mut [f64; 4],
    ) -> Option<(usize, usize)> {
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
