//! Axis ticks and their labels: Heckbert's nice numbers, labels without float noise, a
//! common exponent for very large or very small values, and no overlapping labels.
//!
//! Heckbert, "Nice numbers for graph labels", Graphics Gems (1990): a step is 1, 2 or 5
//! times a power of ten; ticks are the multiples of the step inside the window. Labels are
//! printed with exactly the decimals the step needs, so 0.1 + 0.2 prints as 0.3.

/// A tick: its value in data units and its label.
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    /// Data value.
    pub value: f64,
    /// Label text (already divided by the axis exponent, if any).
    pub label: String,
}

/// The ticks of one axis.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisTicks {
    /// Ticks inside the window, increasing.
    pub ticks: Vec<Tick>,
    /// The step between ticks, data units.
    pub step: f64,
    /// Labels are `value / 10^exponent` when this is not 0 (shown once on the axis).
    pub exponent: i32,
}

/// Heckbert's nice number near `x`: 1, 2, 5 or 10 times a power of ten; rounded to the
/// nearest when `round`, else the smallest not below `x`.
pub fn nice_number(x: f64, round: bool) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let exp = x.log10().floor();
    let p = 10f64.powf(exp);
    let f = x / p;
    let nf = if round {
        if f < 1.5 {
            1.0
        } else if f < 3.0 {
            2.0
        } else if f < 7.0 {
            5.0
        } else {
            10.0
        }
    } else if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nf * p
}

/// The next nice step above `step` (1 -> 2 -> 5 -> 10 ...).
fn next_step(step: f64) -> f64 {
    let p = 10f64.powf(step.log10().floor());
    let f = (step / p).round();
    p * if f < 2.0 {
        2.0
    } else if f < 5.0 {
        5.0
    } else {
        10.0
    }
}

/// Formats `v` with `decimals` digits after the point, never "-0".
fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Ticks for the window `[lo, hi]` with about `target` ticks, using a common exponent when
/// the values are 1e7 or more, or all below 1e-3 in magnitude. The label width function
/// `width(label)` (pixels) and `length` (pixels of the axis) keep labels from overlapping:
/// the step grows until every label fits with `gap` pixels between.
pub fn ticks(
    lo: f64,
    hi: f64,
    target: usize,
    length: f64,
    gap: f64,
    width: &dyn Fn(&str) -> f64,
) -> AxisTicks {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return AxisTicks {
            ticks: Vec::new(),
            step: 1.0,
            exponent: 0,
        };
    }
    let mut step = nice_number((hi - lo) / (target.max(2) - 1) as f64, true);
    let biggest = lo.abs().max(hi.abs());
    let exponent = if !(1e-3..1e7).contains(&biggest) {
        biggest.log10().floor() as i32
    } else {
        0
    };
    let scale = 10f64.powi(exponent);
    for _ in 0..40 {
        // A tick on an end must not be lost to rounding (0.6 / 0.1 = 5.999...).
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        let decimals = (-(step / scale).log10().floor()).max(0.0) as usize;
        let ticks: Vec<Tick> = (first..=last)
            .map(|k| {
                let value = k as f64 * step;
                Tick {
                    value,
                    label: fixed(value / scale, decimals),
                }
            })
            .collect();
        // Spacing in pixels between neighbours vs. their half-widths.
        let px_per_step = length / (hi - lo) * step;
        let fits = ticks
            .windows(2)
            .all(|w| (width(&w[0].label) + width(&w[1].label)) / 2.0 + gap <= px_per_step);
        if fits || ticks.len() <= 2 {
            return AxisTicks {
                ticks,
                step,
                exponent,
            };
        }
        step = next_step(step);
    }
    AxisTicks {
        ticks: Vec::new(),
        step,
        exponent,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn narrow(s: &str) -> f64 {
        s.len() as f64 * 6.0
    }

    fn is_nice(step: f64) -> bool {
        let p = 10f64.powf(step.log10().floor());
        let f = (step / p * 1e6).round() / 1e6;
        [1.0, 2.0, 5.0].contains(&f)
    }

    #[test]
    fn ticks_cover_the_range_with_nice_steps() {
        for (lo, hi) in [
            (0.0, 1.0),
            (-3.7, 12.2),
            (2041.68, 5403.39),
            (1e-6, 3e-6),
            (-1e9, 4e9),
            (0.1, 0.3),
        ] {
            let t = ticks(lo, hi, 6, 1000.0, 10.0, &narrow);
            assert!(t.ticks.len() >= 2, "{lo} {hi}: {t:?}");
            assert!(is_nice(t.step), "{lo} {hi}: step {}", t.step);
            assert!(t.ticks.first().unwrap().value >= lo - 1e-12 * hi.abs());
            assert!(t.ticks.last().unwrap().value <= hi + 1e-12 * hi.abs());
            // Within one step of both ends: the ticks cover the range.
            assert!(t.ticks.first().unwrap().value - lo < t.step + 1e-12);
            assert!(hi - t.ticks.last().unwrap().value < t.step + 1e-12);
        }
    }

    #[test]
    fn labels_have_no_float_noise_and_do_not_overlap() {
        let t = ticks(0.0, 0.6, 7, 1000.0, 10.0, &narrow);
        let labels: Vec<&str> = t.ticks.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["0.0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6"]);
        // 200 px cannot hold seven 7-digit labels: the step grows.
        let t = ticks(3512301.0, 3512601.0, 7, 200.0, 10.0, &narrow);
        let widths: f64 = t.ticks.iter().map(|t| narrow(&t.label)).sum();
        assert!(widths < 200.0, "{t:?}");
    }

    #[test]
    fn label_table() {
        let mut out = String::new();
        for (lo, hi) in [
            (0.0, 1.0),
            (2041.68, 5403.39),
            (3512301.125, 3512601.25),
            (-250.0, -40.0),
            (1.2e-6, 4.7e-6),
            (0.0, 3.5e8),
            (-1.0, 1.0),
            (99.5, 100.5),
        ] {
            let t = ticks(lo, hi, 6, 800.0, 10.0, &narrow);
            let labels: Vec<&str> = t.ticks.iter().map(|t| t.label.as_str()).collect();
            out.push_str(&format!(
                "[{lo}, {hi}] step {} exp {}: {}\n",
                t.step,
                t.exponent,
                labels.join(" ")
            ));
        }
        insta::assert_snapshot!(out);
    }
}
