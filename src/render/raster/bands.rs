//! One figure on several threads: the image's rows dealt out in bands.
//!
//! Rows are grouped in bands of [`BAND_ROWS`] (two rows of the tiles of the coverage canvas
//! and of the marker layer), and with `n` workers, worker `k` owns bands `k, k + n, k + 2n, ...`
//! (interleaved, so that a curve wandering over part of the figure still gives every
//! worker a share). Each worker draws everything, but only into the rows it owns; every
//! pixel is made by one worker from the same items in the same order as a single thread
//! makes it, so the image is byte-identical whatever the number of workers.

/// Rows per band. Taller bands leave fewer markers and stamps across two bands (drawn by
/// both workers, each into its own rows); shorter ones share out a curve that stays in a
/// few rows better. 64 rows: a 17-pixel marker sprite crosses a band's edge a quarter of
/// the time; a 1600x1200 figure has 19 bands.
pub(super) const BAND_ROWS: usize = 64;

/// Most workers for one figure: each walks the whole display list, so more only add that
/// walk where there is little left to share.
const MAX_WORKERS: usize = 8;

/// Which rows a worker owns: bands `index, index + workers, ...`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Share {
    workers: usize,
    index: usize,
    /// `floor(2^64 / workers) + 1`: the band's worker by two multiplications instead of a
    /// division (Lemire, Kaser and Kurz 2019, "Faster remainder by direct computation"),
    /// which is asked for every row a sprite or a piece touches.
    magic: u64,
}

impl Share {
    /// The whole image (one worker).
    pub const ALL: Share = Share {
        workers: 1,
        index: 0,
        magic: 0,
    };

    /// Worker `index` of `workers` (at least 1).
    pub fn new(workers: usize, index: usize) -> Share {
        let workers = workers.max(1);
        Share {
            workers,
            index: index % workers,
            magic: (u64::MAX / workers as u64).wrapping_add(1),
        }
    }

    /// Whether row `y` is this worker's.
    #[inline(always)]
    pub fn owns(self, y: usize) -> bool {
        if self.workers == 1 {
            return true;
        }
        let band = (y / BAND_ROWS) as u64;
        let owner = if band < 1 << 32 {
            ((u128::from(self.magic.wrapping_mul(band)) * self.workers as u128) >> 64) as usize
        } else {
            (band % self.workers as u64) as usize
        };
        owner == self.index
    }

    /// The rows of `y0..y0 + n` that are this worker's, as one range (rows above 0 left
    /// out), when they make one: always for `n` up to [`BAND_ROWS`] (at most two bands,
    /// and neighbouring bands have different owners), else `None` (ask row by row).
    #[inline(always)]
    pub fn owned_rows(self, y0: i64, n: i64) -> Option<std::ops::Range<i64>> {
        let (lo, hi) = (y0.max(0), y0.saturating_add(n.max(0)));
        if lo >= hi {
            return Some(lo..lo);
        }
        if self.workers == 1 {
            return Some(lo..hi);
        }
        if n > BAND_ROWS as i64 {
            return None;
        }
        let band = BAND_ROWS as i64;
        let split = (lo / band + 1) * band;
        if split >= hi {
            return Some(if self.owns(lo as usize) {
                lo..hi
            } else {
                lo..lo
            });
        }
        Some(if self.owns(lo as usize) {
            lo..split
        } else if self.owns(split as usize) {
            split..hi
        } else {
            lo..lo
        })
    }

    /// Whether any row of `lo..=hi` (pixels, any values; `hi < lo` is none) is this
    /// worker's.
    #[inline(always)]
    pub fn owns_any(self, lo: f64, hi: f64) -> bool {
        if self.workers == 1 {
            return true;
        }
        if hi.is_nan() || lo.is_nan() || hi < lo || hi < 0.0 {
            return false;
        }
        let first = lo.max(0.0) as usize / BAND_ROWS;
        let last = (hi.min(1e15) as usize) / BAND_ROWS;
        if last - first + 1 >= self.workers {
            return true;
        }
        // Fewer bands than workers (at most workers - 1 of them): each by the quick remainder.
        (first..=last).any(|b| self.owns(b * BAND_ROWS))
    }
}

/// How many workers to draw a figure with when `threads` is `None` (the default): every
/// thread of rayon's global pool (`RAYON_NUM_THREADS` sets it), or one inside a pool's
/// worker (a batch's `-j N` already keeps every core busy with whole figures).
pub(super) fn workers(threads: Option<usize>) -> usize {
    let n = match threads {
        Some(n) => n,
        None if rayon::current_thread_index().is_some() => 1,
        None => rayon::current_num_threads(),
    };
    n.clamp(1, MAX_WORKERS)
}

/// A worker's rows of a premultiplied RGBA image, `width` pixels wide.
pub(super) struct Bands<'a> {
    width: usize,
    share: Share,
    /// Per band of the image, its bytes when this worker owns it.
    slots: Vec<Option<&'a mut [u8]>>,
}

impl<'a> Bands<'a> {
    /// Deals the rows of `data` (RGBA, `width` pixels wide) out to `workers` workers.
    pub fn split(data: &'a mut [u8], width: usize, workers: usize) -> Vec<Bands<'a>> {
        let workers = workers.max(1);
        let band_bytes = (4 * width * BAND_ROWS).max(1);
        let count = data.len().div_ceil(band_bytes);
        let mut out: Vec<Bands<'a>> = (0..workers)
            .map(|index| Bands {
                width,
                share: Share::new(workers, index),
                slots: (0..count).map(|_| None).collect(),
            })
            .collect();
        for (b, chunk) in data.chunks_mut(band_bytes).enumerate() {
            out[b % workers].slots[b] = Some(chunk);
        }
        out
    }

    /// The rows this worker owns.
    pub fn share(&self) -> Share {
        self.share
    }

    /// Row `y` (`4 * width` bytes) when this worker owns it.
    #[inline(always)]
    pub fn row_mut(&mut self, y: usize) -> Option<&mut [u8]> {
        let w = 4 * self.width;
        let at = (y % BAND_ROWS) * w;
        self.slots
            .get_mut(y / BAND_ROWS)?
            .as_deref_mut()?
            .get_mut(at..at + w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_has_exactly_one_owner() {
        for workers in 1..=4 {
            let (w, h) = (3, 100);
            let mut data = vec![0u8; 4 * w * h];
            let mut bands = Bands::split(&mut data, w, workers);
            for y in 0..h {
                let owners: Vec<usize> = (0..workers)
                    .filter(|&k| bands[k].row_mut(y).is_some())
                    .collect();
                assert_eq!(owners.len(), 1, "row {y}, {workers} workers");
                assert!(bands[owners[0]].share().owns(y));
                for (k, band) in bands.iter().enumerate() {
                    let share = band.share();
                    assert_eq!(share.owns(y), k == owners[0]);
                    assert_eq!(share.owns_any(y as f64, y as f64 + 0.5), share.owns(y));
                }
            }
            for band in &mut bands {
                assert!(band.row_mut(h).is_none());
            }
        }
    }

    #[test]
    fn the_quick_remainder_is_the_remainder() {
        for workers in 1..=8 {
            for index in 0..workers {
                let s = Share::new(workers, index);
                for y in (0..200_000).chain([
                    u32::MAX as usize * BAND_ROWS,
                    (u32::MAX as usize + 1) * BAND_ROWS,
                    1 << 40,
                ]) {
                    assert_eq!(
                        s.owns(y),
                        (y / BAND_ROWS) % workers == index,
                        "{workers} {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn owned_rows_are_the_rows_owned() {
        for workers in 1..=4 {
            for index in 0..workers {
                let s = Share::new(workers, index);
                for y0 in -70..300i64 {
                    for n in [0, 1, 17, 63, 64, 65, 130] {
                        let want: Vec<i64> = (y0.max(0)..y0 + n)
                            .filter(|&y| s.owns(y as usize))
                            .collect();
                        match s.owned_rows(y0, n) {
                            Some(r) => assert_eq!(r.collect::<Vec<_>>(), want, "{y0} {n}"),
                            None => assert!(n > BAND_ROWS as i64 && workers > 1),
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn owns_any_sees_a_range_that_spans_bands() {
        let s = Share::new(2, 1);
        assert!(!s.owns_any(0.0, 63.9));
        assert!(s.owns_any(63.0, 64.0));
        assert!(s.owns_any(0.0, 1000.0));
        assert!(!s.owns_any(-10.0, -1.0));
        assert!(!s.owns_any(f64::NAN, 3.0));
        assert!(s.owns_any(40.0, f64::INFINITY));
    }
}
