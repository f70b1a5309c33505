//! Flattening the runs of a long curve on several threads.

use super::{Affine, flatten_fast_points, refuse_absurd_counts};
use crate::error::Result;
use crate::spline::CubicSpline;

/// Curves with fewer segments to flatten than this are flattened on one thread.
pub(crate) const PARALLEL_SEGMENTS: usize = 2048;

/// A vertex of a flattened curve, device pixels.
type Vertex = [f64; 2];

/// Segments per piece handed to a thread.
const PIECE_SEGMENTS: usize = 512;

/// [`flatten_fast_points`] of each of `runs` (ranges of segments, in order; each run one
/// polyline), sharing `limit` vertices: the same points and the same errors as one call per
/// run in turn, each with what the runs before it left of the limit.
///
/// With [`PARALLEL_SEGMENTS`] segments or more, outside a rayon pool's worker, the runs are
/// cut into pieces of [`PIECE_SEGMENTS`] flattened on rayon's threads and joined (a piece
/// after the first of its run drops its first vertex, the last of the piece before). Every
/// segment's vertices depend on that segment alone, so the join is what one thread makes;
/// a figure that comes near the limit, or any error, is flattened again in turn, so that
/// where the limit refuses stays as it was.
pub(crate) fn flatten_fast_runs(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
    runs: &[std::ops::Range<usize>],
) -> Result<Vec<Vec<[f64; 2]>>> {
    let n = spline.segment_count();
    let runs: Vec<std::ops::Range<usize>> =
        runs.iter().map(|r| r.start.min(n)..r.end.min(n)).collect();
    let total: usize = runs.iter().map(|r| r.len()).sum();
    let parallel = total >= PARALLEL_SEGMENTS && crate::util::parallel::may_share();
    if parallel && let Some(joined) = in_parallel(spline, transform, tolerance, limit, &runs) {
        return Ok(joined);
    }
    let mut out = Vec::with_capacity(runs.len());
    let mut used = 0usize;
    for r in &runs {
        let mut pts = Vec::new();
        let left = limit.saturating_sub(used);
        used +=
            flatten_fast_points(spline, transform, tolerance, left, r.clone(), &mut pts)?.min(left);
        out.push(pts);
    }
    Ok(out)
}

/// The parallel half of [`flatten_fast_runs`]: `None` when it must be done in turn (an
/// error, or more than half the limit used).
fn in_parallel(
    spline: &CubicSpline,
    transform: &Affine,
    tolerance: f64,
    limit: usize,
    runs: &[std::ops::Range<usize>],
) -> Option<Vec<Vec<Vertex>>> {
    use rayon::prelude::*;
    // A tolerance that would make absurd counts is refused before any piece is flattened.
    refuse_absurd_counts(spline, transform, tolerance, limit).ok()?;
    let pieces: Vec<(usize, std::ops::Range<usize>)> = runs
        .iter()
        .enumerate()
        .flat_map(|(k, r)| {
            (r.start..r.end)
                .step_by(PIECE_SEGMENTS)
                .map(move |s| (k, s..(s + PIECE_SEGMENTS).min(r.end)))
        })
        .collect();
    let made: Vec<Result<Vec<Vertex>>> = pieces
        .par_iter()
        .map(|(_, r)| {
            let mut pts = Vec::new();
            flatten_fast_points(spline, transform, tolerance, limit, r.clone(), &mut pts)
                .map(|_| pts)
        })
        .collect();
    // Each piece's share of its run's polyline: all of the first piece of a run, the rest
    // without their first vertex.
    let made: Vec<Vec<Vertex>> = made.into_iter().collect::<Result<_>>().ok()?;
    let shares: Vec<(usize, &[Vertex])> = pieces
        .iter()
        .zip(&made)
        .map(|((k, r), pts)| Some((*k, pts.get(usize::from(r.start != runs[*k].start)..)?)))
        .collect::<Option<_>>()?;
    let mut lengths = vec![0usize; runs.len()];
    for &(k, add) in &shares {
        lengths[k] += add.len();
    }
    if lengths.iter().sum::<usize>() > limit / 2 {
        return None;
    }
    // The runs' polylines, zeroed by the system (no pass over them here), filled on rayon's
    // threads a piece each: the page faults of first touching them are shared out too.
    let mut out: Vec<Vec<Vertex>> = lengths.iter().map(|&n| vec![[0.0; 2]; n]).collect();
    let mut rest: Vec<&mut [Vertex]> = out.iter_mut().map(|v| &mut v[..]).collect();
    let mut slots: Vec<(&mut [Vertex], &[Vertex])> = Vec::with_capacity(shares.len());
    for (k, add) in shares {
        let (slot, after) = std::mem::take(&mut rest[k]).split_at_mut(add.len());
        rest[k] = after;
        slots.push((slot, add));
    }
    slots
        .into_par_iter()
        .for_each(|(slot, add)| slot.copy_from_slice(add));
    Some(out)
}

#[cfg(test)]
#[allow(clippy::single_range_in_vec_init)]
mod tests {
    use super::*;
    use crate::FitOptions;
    use crate::test_util::random_walk;

    fn walk(n: usize, seed: u64) -> CubicSpline {
        let pts = random_walk(n, seed);
        let knots = (0..n).map(|i| i as f64).collect();
        CubicSpline::fit(&pts, 2, knots, FitOptions::default()).unwrap()
    }

    fn scale(k: f64) -> Affine {
        Affine {
            linear: [[k, 0.0, 0.0], [0.0, -k, 0.0], [0.0, 0.0, 0.0]],
            translation: [800.0, 600.0, 0.0],
        }
    }

    /// One thread, run by run, as the renderer did before.
    fn in_turn(s: &CubicSpline, t: &Affine, runs: &[std::ops::Range<usize>]) -> Vec<Vec<[f64; 2]>> {
        runs.iter()
            .map(|r| {
                let mut pts = Vec::new();
                flatten_fast_points(s, t, 0.1, usize::MAX, r.clone(), &mut pts).unwrap();
                pts
            })
            .collect()
    }

    #[test]
    fn pieces_on_threads_join_into_what_one_thread_makes() {
        let s = walk(6000, 7);
        let t = scale(40.0);
        let n = s.segment_count();
        for runs in [
            vec![0..usize::MAX],
            vec![0..700, 703..2900, 2901..n],
            vec![5..6, 10..n],
        ] {
            let clipped: Vec<_> = runs.iter().map(|r| r.start.min(n)..r.end.min(n)).collect();
            let parallel = in_parallel(&s, &t, 0.1, crate::flatten::MAX_VERTICES, &clipped)
                .expect("well under the limit");
            let clipped: Vec<_> = runs.iter().map(|r| r.start.min(n)..r.end.min(n)).collect();
            assert_eq!(parallel, in_turn(&s, &t, &clipped), "{runs:?}");
            assert!(parallel.iter().all(|p| !p.is_empty()));
        }
    }

    #[test]
    fn near_the_limit_it_is_done_in_turn() {
        let s = walk(3000, 3);
        let t = scale(40.0);
        let whole = in_turn(&s, &t, &[0..s.segment_count()]);
        let count = whole[0].len();
        assert!(in_parallel(&s, &t, 0.1, count, &[0..s.segment_count()]).is_none());
        // The same limit in turn: just enough, and one less is refused.
        let runs = [0..s.segment_count()];
        assert_eq!(flatten_fast_runs(&s, &t, 0.1, count, &runs).unwrap(), whole);
        assert!(flatten_fast_runs(&s, &t, 0.1, count - 1, &runs).is_err());
    }
}
