//! Turning splines into points: fixed sampling per segment (the article's tables).

use crate::spline::CubicSpline;

/// One point sampled on a spline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// 0-based segment index (the last knot belongs to the last segment).
    pub segment: usize,
    /// Parameter value.
    pub t: f64,
    /// Position (z = 0 for 2D), data units.
    pub point: [f64; 3],
    /// `dP/dt`, data units per unit of t.
    pub deriv: [f64; 3],
}

/// Samples `per_segment` equal parameter steps on every segment, as the article's table:
/// `t_n + j h_n / per_segment` for `j = 0 .. per_segment - 1`, then the last knot.
/// A lone point gives one sample. `per_segment` must be at least 1.
pub fn sample_per_segment(spline: &CubicSpline, per_segment: usize) -> Vec<Sample> {
    let per_segment = per_segment.max(1);
    let n = spline.segment_count();
    let mut out = Vec::with_capacity(n * per_segment + 1);
    for (i, seg) in spline.segments().enumerate() {
        let h = seg.h();
        for j in 0..per_segment {
            let u = h * j as f64 / per_segment as f64;
            out.push(Sample {
                segment: i,
                t: seg.t0 + u,
                point: seg.eval_local(u),
                deriv: seg.deriv_local(u),
            });
        }
    }
    match n {
        0 => out.push(Sample {
            segment: 0,
            t: spline.knots()[0],
            point: spline.point(0),
            deriv: [0.0; 3],
        }),
        _ => {
            let last = spline.segment(n - 1);
            out.push(Sample {
                segment: n - 1,
                t: last.t1,
                point: spline.point(n),
                deriv: last.deriv_local(last.h()),
            });
        }
    }
    out
}
