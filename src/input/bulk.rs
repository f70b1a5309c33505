//! Plain rows in bulk: the long runs of rows that [`FastRow`] takes, read on all cores.
//!
//! Once a run of rows that [`FastRow`] takes is long, the bytes ahead (a window as long as
//! the run so far) are cut into pieces at line ends. Each piece is read from its first line
//! to the first line [`FastRow`] declines, or to its end, straight into its own stretch of
//! the current curve's arrays (one slot per line). Only the unbroken run from the window's
//! start is kept: every piece before the first declined line, and that piece up to it. The
//! reader then goes on from the declined line as before. So the points, their lines and the
//! notes are exactly those of reading row by row (`tests` compares the two on files of every
//! kind of row), whatever the number of threads.
//!
//! The rows read past a declined line are read again later, so the work is bounded: no
//! piece is started once an earlier one has stopped short, and a window is never longer
//! than the run before it, so at most as many rows are read twice as were read once. So is
//! memory: room for a window's lines is taken only after a run as long, and a file of many
//! short blocks (a run per block) never gets a window.

use crate::input::FastRow;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How rows are read in bulk (see the module docs).
#[derive(Clone, Copy, Debug)]
pub(super) struct Bulk {
    /// The shortest run (bytes) after which the rows ahead are read in bulk.
    min: usize,
    /// On rayon's threads (else in turn, with the same pieces and results).
    shared: bool,
}

/// A piece to read: its number, its byte range, and the slots of its lines' points and
/// `t` values.
type Job<'s> = (
    usize,
    (usize, usize),
    &'s mut [[f64; 3]],
    Option<&'s mut [f64]>,
);

/// What a bulk read kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Stretch {
    /// Rows read, one line each.
    pub(super) rows: usize,
    /// Where the next row starts.
    pub(super) end: usize,
}

impl Bulk {
    /// Windows are cut into about this many pieces, each of at least [`Bulk::MIN_PIECE`]
    /// bytes (or the run's minimum, when smaller: tests).
    const PIECES: usize = 16;
    /// The smallest piece, bytes.
    const MIN_PIECE: usize = 32 << 10;

    /// The shortest run before a bulk read, bytes.
    const MIN_RUN: usize = 64 << 10;

    /// Bulk reads of a file of `len` bytes on rayon's pool when one figure may use it
    /// ([`crate::util::parallel::may_share`]), else none (the row-by-row reader is as quick on one
    /// thread). A file too short for a run and a window ahead gets none, and does not start
    /// the pool.
    pub(super) fn for_file(len: usize) -> Option<Bulk> {
        (len >= 2 * Bulk::MIN_RUN && crate::util::parallel::may_share()).then_some(Bulk {
            min: Bulk::MIN_RUN,
            shared: true,
        })
    }

    /// Bulk reads after runs of `min` bytes: small ones let tests cut small files into many
    /// pieces.
    #[cfg(test)]
    pub(super) fn sized(min: usize, shared: bool) -> Bulk {
        Bulk { min, shared }
    }

    /// Whether a run of `run` bytes with `left` bytes after it is worth a bulk read.
    pub(super) fn wants(&self, run: usize, left: usize) -> bool {
        run >= self.min && left >= self.min
    }

    /// Reads rows in bulk from `bytes[start..]` (`start` at a line's start, after a run of
    /// `run` bytes of plain rows) into `points` (and `ts`, the `t` column's values, when
    /// given): at most `limit` rows, each of at most `width` fields, 3D when `dim` is 3.
    /// `None`, with nothing added, when the window holds more lines than `limit`: the
    /// row-by-row reader then says where the limit is reached (and reads no more in bulk,
    /// which would count a growing window's lines again at every row).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn read(
        &self,
        fast: &FastRow,
        bytes: &[u8],
        (start, run): (usize, usize),
        eol: u8,
        (width, dim, limit): (usize, usize, usize),
        points: &mut Vec<[f64; 3]>,
        mut ts: Option<&mut Vec<f64>>,
    ) -> std::result::Result<Option<Stretch>, std::collections::TryReserveError> {
        let none = Stretch {
            rows: 0,
            end: start,
        };
        let pieces = self.pieces(bytes, start, run.max(self.min), eol);
        if pieces.is_empty() {
            return Ok(Some(none));
        }
        let counts = self.map(&pieces, |&(p, q)| {
            let slice = &bytes[p..q];
            memchr::memchr_iter(eol, slice).count() + usize::from(slice.last() != Some(&eol))
        });
        let lines: usize = counts.iter().sum();
        if lines > limit {
            return Ok(None);
        }
        let base = points.len();
        points.try_reserve(lines)?;
        if let Some(ts) = ts.as_deref_mut() {
            ts.try_reserve(lines)?;
        }
        self.zeros(points, lines, [0.0; 3]);
        if let Some(ts) = ts.as_deref_mut() {
            self.zeros(ts, lines, 0.0);
        }
        // Each piece's slots: its lines' stretch of the new tail.
        let mut jobs = Vec::with_capacity(pieces.len());
        let mut rest = &mut points[base..];
        let mut t_rest = ts.as_deref_mut().map(|t| &mut t[base..]);
        for (k, (&piece, &count)) in pieces.iter().zip(&counts).enumerate() {
            let (slots, tail) = rest.split_at_mut(count);
            rest = tail;
            let t_slots = match t_rest.take() {
                Some(t) => {
                    let (slots, tail) = t.split_at_mut(count);
                    t_rest = Some(tail);
                    Some(slots)
                }
                None => None,
            };
            jobs.push((k, piece, slots, t_slots));
        }
        let stopped = AtomicUsize::new(usize::MAX);
        let read_piece = |(k, (p, q), slots, mut t_slots): Job<'_>| {
            // A piece after one that stopped short is never kept.
            if stopped.load(Ordering::Relaxed) < k {
                return (0, p);
            }
            let (mut at, mut rows) = (p, 0);
            let mut values = [0.0f64; 4];
            while at < q && rows < slots.len() {
                match fast.read(bytes, at, eol, &mut values) {
                    Some((n, next)) if n <= width => {
                        slots[rows] = FastRow::point(&values, dim);
                        if let Some(t) = t_slots.as_deref_mut() {
                            t[rows] = values[3];
                        }
                        rows += 1;
                        at = next;
                    }
                    _ => break,
                }
            }
            if at != q {
                stopped.fetch_min(k, Ordering::Relaxed);
            }
            (rows, at)
        };
        let got = if self.shared {
            use rayon::prelude::*;
            jobs.into_par_iter().map(read_piece).collect::<Vec<_>>()
        } else {
            jobs.into_iter().map(read_piece).collect::<Vec<_>>()
        };
        // The unbroken run from the start.
        let mut kept = none;
        for (&(_, q), &(rows, at)) in pieces.iter().zip(&got) {
            kept.rows += rows;
            kept.end = at;
            if at != q {
                break;
            }
        }
        points.truncate(base + kept.rows);
        if let Some(ts) = ts {
            ts.truncate(base + kept.rows);
        }
        Ok(Some(kept))
    }

    /// The window of `window` bytes from `start`, cut at line ends into pieces: `(from, to)`
    /// byte ranges, each ending just after an end of line (or at the end of the bytes).
    fn pieces(&self, bytes: &[u8], start: usize, window: usize, eol: u8) -> Vec<(usize, usize)> {
        let n = bytes.len();
        let mut stop = start.saturating_add(window).min(n);
        if stop < n {
            stop = match memchr::memrchr(eol, &bytes[start..stop]) {
                Some(i) => start + i + 1,
                None => return Vec::new(),
            };
        }
        let size = ((stop - start) / Bulk::PIECES).max(Bulk::MIN_PIECE.min(self.min));
        let mut pieces = Vec::new();
        let mut p = start;
        while p < stop {
            let mut q = p.saturating_add(size.max(1)).min(stop);
            if q < stop {
                q = memchr::memchr(eol, &bytes[q - 1..stop]).map_or(stop, |i| q + i);
            }
            pieces.push((p, q));
            p = q;
        }
        pieces
    }

    /// `f` of each piece, in order.
    fn map<T: Send>(
        &self,
        pieces: &[(usize, usize)],
        f: impl Fn(&(usize, usize)) -> T + Sync + Send,
    ) -> Vec<T> {
        if self.shared {
            use rayon::prelude::*;
            pieces.par_iter().map(f).collect()
        } else {
            pieces.iter().map(f).collect()
        }
    }

    /// `v` grown by `n` copies of `zero` (room reserved): on the pool, the new pages are
    /// first touched on every thread (a page fault costs microseconds on some machines).
    fn zeros<T: Copy + Send + Sync>(&self, v: &mut Vec<T>, n: usize, zero: T) {
        if self.shared {
            use rayon::prelude::*;
            v.par_extend(rayon::iter::repeat_n(zero, n));
        } else {
            v.resize(v.len() + n, zero);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ReadOptions;
    use crate::input::{Delimiter, Layout, Reader};
    use proptest::prelude::*;

    /// `bytes` read with `bulk` (`None`: row by row), as text to compare.
    fn read_with(bytes: &[u8], options: &ReadOptions, bulk: Option<Bulk>) -> String {
        let got = Reader::new(bytes, "t.csv", options).and_then(|mut r| {
            r.bulk = bulk;
            r.read()
        });
        format!("{got:?}")
    }

    fn fast_row() -> FastRow {
        let layout = Layout {
            coords: vec![0, 1],
            t: None,
            label: None,
            group: None,
            needed: 2,
        };
        FastRow::new(&layout, Delimiter::Comma, false).expect("a plain layout")
    }

    #[test]
    fn a_window_stops_at_the_first_row_it_declines() {
        let mut text = String::new();
        for i in 0..1000 {
            text.push_str(&format!("{i},{}.5\n", i * 2));
        }
        let blank_at = text.len();
        text.push('\n');
        text.push_str("7,8\n");
        let bytes = text.as_bytes();
        let all = (2, 2, usize::MAX);
        for shared in [false, true] {
            let fast = fast_row();
            let bulk = Bulk::sized(1, shared);
            let mut points = vec![[9.0; 3]];
            let whole = (0, 1 << 20);
            let got = bulk.read(&fast, bytes, whole, b'\n', all, &mut points, None);
            let kept = Stretch {
                rows: 1000,
                end: blank_at,
            };
            assert_eq!(got.ok().flatten(), Some(kept));
            assert_eq!(points.len(), 1001);
            assert_eq!(points[0], [9.0; 3], "what was there stays");
            assert_eq!(points[1000], [999.0, 1998.5, 0.0]);
            // The limit: nothing when the window has more lines than it.
            let got = bulk.read(&fast, bytes, whole, b'\n', (2, 2, 10), &mut points, None);
            assert_eq!(got.ok(), Some(None));
            assert_eq!(points.len(), 1001);
            // The window is as long as the run before it, cut back to a line's end.
            let got = bulk.read(&fast, bytes, (0, 64), b'\n', all, &mut points, None);
            let got = got.ok().flatten().expect("a stretch");
            assert!(got.rows > 0 && got.end <= 64 && bytes[got.end - 1] == b'\n');
            // Wider rows than the first data row's width go to the reader.
            let wide = b"1,2,3\n4,5\n";
            let got = bulk.read(&fast, wide, whole, b'\n', all, &mut points, None);
            assert_eq!(got.ok().flatten().map(|g| g.rows), Some(0));
        }
    }

    /// A line of a generated file: mostly plain rows, and every kind of row the bulk
    /// reader must leave to the row-by-row one.
    fn line(cols: usize) -> impl Strategy<Value = String> {
        let plain = (-1000i32..1000, 0u32..1000).prop_map(move |(a, b)| {
            let row = format!("{a}.{b:03},{b},{}", b % 7);
            row.splitn(cols + 1, ',')
                .take(cols)
                .collect::<Vec<_>>()
                .join(",")
        });
        prop_oneof![
            12 => plain,
            2 => Just(String::new()),
            1 => Just("# note".to_string()),
            1 => Just("# name: run".to_string()),
            1 => Just("1,,2".to_string()),
            1 => Just("NaN,3".to_string()),
            1 => Just("4,5,6".to_string()),
            1 => Just("\"7\",8".to_string()),
            1 => Just("\"9\n10\",11".to_string()),
            1 => Just("0.12345678901234567890123,1e300".to_string()),
            1 => Just("1e999,2".to_string()),
            1 => Just("1,2 ".to_string()),
            1 => Just("word,3".to_string()),
            1 => Just("e".to_string()),
            1 => Just("5\t6".to_string()),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]
        /// Bulk reads (in turn and on the pool, after runs of a few bytes, in pieces of a
        /// few bytes) give
        /// exactly what the row-by-row reader gives: points, lines, notes, errors.
        #[test]
        fn bulk_reads_are_row_by_row_reads(
            (_cols, lines) in (2usize..4).prop_flat_map(|cols| {
                (Just(cols), proptest::collection::vec(line(cols), 1..200))
            }),
            header in 0usize..3,
            crlf in any::<bool>(),
            last_eol in any::<bool>(),
            three_d in any::<bool>(),
            min in 1usize..200,
        ) {
            let eol = if crlf { "\r\n" } else { "\n" };
            let header = ["", "x,y", "t,x,y"][header];
            let mut text = if header.is_empty() { String::new() } else { format!("{header}{eol}") };
            text.push_str(&lines.join(eol));
            if last_eol {
                text.push_str(eol);
            }
            let options = ReadOptions {
                three_d: three_d && header != "t,x,y",
                t_column: header == "t,x,y",
                ..Default::default()
            };
            let bytes = text.as_bytes();
            let want = read_with(bytes, &options, None);
            for shared in [false, true] {
                let got = read_with(bytes, &options, Some(Bulk::sized(min, shared)));
                prop_assert_eq!(&got, &want);
            }
        }
    }
}
