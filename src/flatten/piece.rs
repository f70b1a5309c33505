//! One segment being flattened, and the ways of cutting it.

use crate::error::Result;
use crate::flatten::{
    Cubic, DENSITY_STEPS_MIN, FlattenStats, GL3, MAX_DENSITY_STEPS, PLACEMENT_MARGIN,
    PLACEMENT_RETRIES, VertexSink, place, refine, too_many,
};

/// The buffers the placement reuses from segment to segment.
pub(super) struct Scratch {
    cumulative: [f64; MAX_DENSITY_STEPS + 1],
    params: Vec<f64>,
    devs: Vec<f64>,
    trial: Vec<(f64, f64)>,
    best: Option<Vec<(f64, f64)>>,
}

impl Scratch {
    pub(super) fn new() -> Scratch {
        Scratch {
            cumulative: [0.0; MAX_DENSITY_STEPS + 1],
            params: Vec::new(),
            devs: Vec::new(),
            trial: Vec::new(),
            best: None,
        }
    }
}

/// One segment being flattened: its cubic in output units, its parameter span, Wang's
/// count for it, and the run's tolerance and vertex cap. Each way of cutting it pushes the
/// vertices after its start and returns the largest chord deviation.
pub(super) struct Piece<'a> {
    pub(super) cubic: &'a Cubic,
    pub(super) t0: f64,
    pub(super) h: f64,
    pub(super) segment: usize,
    pub(super) wang: usize,
    pub(super) tolerance: f64,
    pub(super) limit: usize,
}

impl Piece<'_> {
    /// Pushes the point at local parameter `s` (0..1).
    #[inline(always)]
    fn push<S: VertexSink>(&self, out: &mut S, s: f64) {
        out.push_vertex(self.cubic.eval(s), self.t0 + s * self.h, self.segment);
    }

    /// Refuses when `more` vertices would pass the cap.
    #[inline(always)]
    fn room<S: VertexSink>(&self, out: &S, more: usize) -> Result<()> {
        if out.vertex_count() + more > self.limit {
            return Err(too_many(self.tolerance));
        }
        Ok(())
    }

    /// A short, gently curved segment (the many of a dense figure): Wang's uniform cut,
    /// exact by his bound; no placement needed.
    #[inline(always)]
    pub(super) fn uniform<S: VertexSink>(
        &self,
        out: &mut S,
        stats: &mut FlattenStats,
    ) -> Result<f64> {
        self.room(out, self.wang)?;
        stats.optimal_estimate += self.wang;
        for j in 1..=self.wang {
            self.push(out, j as f64 / self.wang as f64);
        }
        // Wang's bound guarantees each chord.
        Ok(self.tolerance)
    }

    /// A segment Wang cuts in at most [`SHORT_WANG`] chords: one chord when it is within
    /// the tolerance, else Wang's uniform few.
    #[inline(always)]
    pub(super) fn few<S: VertexSink>(&self, out: &mut S, stats: &mut FlattenStats) -> Result<f64> {
        self.room(out, self.wang)?;
        let one = self.cubic.chord_deviation(0.0, 1.0);
        let pieces = if one <= self.tolerance { 1 } else { self.wang };
        stats.optimal_estimate += 1;
        let mut max_dev = 0.0f64;
        for j in 1..=pieces {
            let (s0, s1) = ((j - 1) as f64 / pieces as f64, j as f64 / pieces as f64);
            let dev = if pieces == 1 {
                one
            } else {
                self.cubic.chord_deviation(s0, s1).min(self.tolerance)
            };
            max_dev = max_dev.max(dev);
            self.push(out, s1);
        }
        Ok(max_dev)
    }

    /// Vertices placed evenly in the density integral. If chords fail the exact check,
    /// the failures are split in half until they pass, and the placement is also tried
    /// again with that many more vertices (spreading them often beats splitting); the
    /// attempt with the fewest chords wins. Wang's uniform cut when none does better.
    pub(super) fn placed<S: VertexSink>(
        &self,
        out: &mut S,
        stats: &mut FlattenStats,
        sc: &mut Scratch,
        sqrt8tol: f64,
    ) -> Result<f64> {
        let (cubic, wang, tolerance) = (self.cubic, self.wang, self.tolerance);
        // Density integral and the optimal estimate.
        let steps = wang.clamp(DENSITY_STEPS_MIN, MAX_DENSITY_STEPS);
        sc.cumulative[0] = 0.0;
        for j in 0..steps {
            let (s0, w) = (j as f64 / steps as f64, 1.0 / steps as f64);
            let part: f64 = GL3
                .iter()
                .map(|&(x, wt)| wt * cubic.density(s0 + 0.5 * w * (x + 1.0)))
                .sum::<f64>()
                * 0.5
                * w;
            sc.cumulative[j + 1] = sc.cumulative[j] + part;
        }
        let integral = sc.cumulative[steps];
        let optimal = (integral / sqrt8tol).ceil().max(1.0);
        stats.optimal_estimate += optimal as usize;
        let estimate = ((integral / sqrt8tol) * PLACEMENT_MARGIN).ceil().max(1.0);
        // Refuse before generating what the cap would reject anyway.
        if out.vertex_count() as f64 + estimate.min(wang as f64) > self.limit as f64 {
            return Err(too_many(tolerance));
        }
        let mut max_dev = 0.0f64;
        if wang > 1 {
            let mut target = estimate as usize;
            for _ in 0..=PLACEMENT_RETRIES {
                if target >= wang {
                    break;
                }
                place(&sc.cumulative[..=steps], target, &mut sc.params);
                sc.devs.clear();
                sc.devs.extend(
                    sc.params
                        .windows(2)
                        .map(|w| cubic.chord_deviation(w[0], w[1])),
                );
                let failures = sc.devs.iter().filter(|&&d| d > tolerance).count();
                let limit = sc
                    .best
                    .as_ref()
                    .map_or(wang, |b: &Vec<(f64, f64)>| b.len() - 1);
                sc.trial.clear();
                if refine(cubic, &sc.params, &sc.devs, tolerance, limit, &mut sc.trial) {
                    sc.best = Some(std::mem::take(&mut sc.trial));
                }
                if failures == 0 {
                    break;
                }
                target += failures;
            }
            if let Some(chords) = sc.best.take() {
                for &(s, dev) in &chords {
                    max_dev = max_dev.max(dev);
                    self.push(out, s);
                }
                return Ok(max_dev);
            }
        }
        self.room(out, wang)?;
        // Uniform subdivision by Wang's bound (guaranteed).
        for j in 1..=wang {
            let (s0, s1) = ((j - 1) as f64 / wang as f64, j as f64 / wang as f64);
            // Wang's bound guarantees the chord; the frame bound may be looser.
            max_dev = max_dev.max(cubic.chord_deviation(s0, s1).min(tolerance));
            self.push(out, s1);
        }
        Ok(max_dev)
    }
}
