//! Work of one figure on several threads: when it may, and in pieces whose results do not
//! depend on the number of threads.

use std::ops::Range;

/// Whether work of one figure may go to rayon's global pool: more than one thread, and not
/// from a pool's worker (a batch's `-j N` already keeps every core busy with figures, and
/// a worker waiting on its own pieces would steal other figures meanwhile).
pub(crate) fn may_share() -> bool {
    rayon::current_thread_index().is_none() && rayon::current_num_threads() > 1
}

/// `f` of each piece of `0..n` cut every `piece` (at least 1), in order: on rayon's threads
/// when [`may_share`] and there are several pieces, else on this one. The pieces are the
/// same either way, so a result folded from them in order is the same on any number of
/// threads.
pub(crate) fn pieces<T: Send>(
    n: usize,
    piece: usize,
    f: impl Fn(Range<usize>) -> T + Sync + Send,
) -> Vec<T> {
    use rayon::prelude::*;
    let piece = piece.max(1);
    let count = n.div_ceil(piece);
    let range = |k: usize| k * piece..((k + 1) * piece).min(n);
    if count > 1 && may_share() {
        (0..count).into_par_iter().map(|k| f(range(k))).collect()
    } else {
        (0..count).map(|k| f(range(k))).collect()
    }
}

/// Each piece of `out` (cut every `piece` elements, at least 1) written by `f(start, piece)`,
/// `start` being the piece's first index: on rayon's threads when [`may_share`] and there
/// are several pieces, else in turn. The pieces are written in place (no piece buffers to
/// join), and a fresh buffer's pages are first touched by the threads that fill them.
pub(crate) fn fill<T: Send>(
    out: &mut [T],
    piece: usize,
    f: impl Fn(usize, &mut [T]) + Sync + Send,
) {
    use rayon::prelude::*;
    let piece = piece.max(1);
    if out.len() > piece && may_share() {
        out.par_chunks_mut(piece)
            .enumerate()
            .for_each(|(k, chunk)| f(k * piece, chunk));
    } else {
        out.chunks_mut(piece)
            .enumerate()
            .for_each(|(k, chunk)| f(k * piece, chunk));
    }
}

/// Buffers at least this big (bytes) are first touched on every thread by [`prefault`].
const PREFAULT_BYTES: usize = 4 << 20;

/// The pages of `v`'s reserved room (its capacity) touched on rayon's threads when
/// [`may_share`] and the room is big, leaving `v` empty: a fresh buffer's page faults
/// (one per 4 KiB, several microseconds each on some machines) are then taken by every
/// thread, not by the one that fills it in turn.
pub(crate) fn prefault<T: Copy + Default + Send + Sync>(v: &mut Vec<T>) {
    use rayon::prelude::*;
    let room = v.capacity();
    if room * std::mem::size_of::<T>() >= PREFAULT_BYTES && may_share() {
        v.clear();
        v.par_extend(rayon::iter::repeat_n(T::default(), room));
        v.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pieces_cover_the_range_in_order() {
        for (n, piece) in [(0, 4), (1, 4), (10, 4), (12, 4), (5, 0)] {
            let got = pieces(n, piece, |r| r);
            let flat: Vec<usize> = got.iter().flat_map(|r| r.clone()).collect();
            assert_eq!(flat, (0..n).collect::<Vec<_>>(), "{n} {piece}");
            assert!(got.iter().all(|r| !r.is_empty() && r.len() <= piece.max(1)));
        }
    }

    #[test]
    fn prefault_leaves_the_buffer_empty_with_its_room() {
        for room in [0, 10, PREFAULT_BYTES / 8 + 1] {
            let mut v: Vec<f64> = Vec::with_capacity(room);
            let at = v.as_ptr();
            prefault(&mut v);
            assert!(
                v.is_empty() && v.capacity() >= room && v.as_ptr() == at,
                "{room}"
            );
        }
    }

    #[test]
    fn fill_writes_every_element_from_its_index() {
        for (n, piece) in [(0, 4), (1, 4), (10, 4), (12, 4), (5, 0), (10_000, 333)] {
            let mut out = vec![usize::MAX; n];
            fill(&mut out, piece, |start, chunk| {
                for (i, v) in chunk.iter_mut().enumerate() {
                    *v = start + i;
                }
            });
            assert_eq!(out, (0..n).collect::<Vec<_>>(), "{n} {piece}");
        }
    }
}
