//! Axis ticks and their labels: Heckbert's nice numbers, labels without float noise, a
//! common exponent for very large or very small values, and no overlapping labels.
//!
//! Heckbert, "Nice numbers for graph labels", Graphics Gems (1990): a step is 1, 2 or 5
//! times a power of ten; ticks are the multiples of the step inside the window. Labels are
//! printed with exactly the decimals the step needs, so 0.1 + 0.2 prints as 0.3.

/// Date and time axes: calendar ticks and concise labels (`--timezone`).
pub mod time;

mod log;
pub use log::{decade_label, log_ticks};

/// A tick: its value in data units and its label.
///
/// ```
/// use splinefig::axes::ticks;
/// let t = ticks(0.0, 1.0, 5, 400.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// let first = &t.ticks[0];
/// assert_eq!((first.value, first.label.as_str()), (0.0, "0.0"));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    /// Data value.
    pub value: f64,
    /// Label text (already divided by the axis exponent, if any).
    pub label: String,
}

/// The ticks of one axis.
///
/// ```
/// use splinefig::axes::ticks;
/// let t = ticks(0.0, 1e8, 5, 400.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// assert_eq!(t.exponent, 8); // labels in units of 10^8: 0.0, 0.2, ... 1.0
/// assert!(t.ticks.windows(2).all(|w| w[0].value < w[1].value));
/// ```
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
///
/// ```
/// use splinefig::axes::nice_number;
/// assert_eq!(nice_number(0.37, true), 0.5);
/// assert_eq!(nice_number(7.0, false), 10.0);
/// ```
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
///
/// ```
/// use splinefig::axes::ticks;
/// let t = ticks(0.0, 1.0, 5, 400.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// assert_eq!(t.step, 0.2);
/// let labels: Vec<&str> = t.ticks.iter().map(|k| k.label.as_str()).collect();
/// assert_eq!(labels, ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
/// ```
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
        let ticks = step_ticks(first, last, step, scale, decimals);
        let fits = labels_fit(&ticks, length / (hi - lo) * step, gap, width);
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

/// How many labelled ticks an axis should carry: about `target`, never fewer than `min`
/// nor more than `max` when labels that do not overlap allow it.
///
/// ```
/// use splinefig::axes::TickCount;
/// // An 8 cm axis at 300 dpi: at least 3 labelled ticks, at most 9.
/// let c = TickCount::for_axis(8.0 * 300.0 / 2.54, 300.0, 6);
/// assert_eq!((c.min, c.target, c.max), (3, 6, 9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TickCount {
    /// The preferred count (from the axis' length in ems).
    pub target: usize,
    /// The fewest labelled ticks (3 on an axis of 2 cm or more, else 2).
    pub min: usize,
    /// The most (about one per centimetre).
    pub max: usize,
}

impl TickCount {
    /// The count for an axis `length` pixels long at `dpi`, preferring `target`: at least 3
    /// labelled ticks from 2 cm on (2 below), at most about one per centimetre.
    pub fn for_axis(length: f64, dpi: f64, target: usize) -> TickCount {
        let cm = length / (dpi / 2.54);
        let min = if cm >= 2.0 { 3 } else { 2 };
        let max = ((cm.floor() as usize) + 1).max(min);
        TickCount {
            target: target.clamp(min, max),
            min,
            max,
        }
    }
}

/// The ticks `first * step ..= last * step`, labelled in units of `scale` with `decimals`.
fn step_ticks(first: i64, last: i64, step: f64, scale: f64, decimals: usize) -> Vec<Tick> {
    (first..=last)
        .map(|k| {
            let value = k as f64 * step;
            Tick {
                value,
                label: fixed(value / scale, decimals),
            }
        })
        .collect()
}

/// True when neighbouring labels, `px_per_step` pixels apart, keep `gap` between their
/// half-widths.
fn labels_fit(ticks: &[Tick], px_per_step: f64, gap: f64, width: &dyn Fn(&str) -> f64) -> bool {
    ticks
        .windows(2)
        .all(|w| (width(&w[0].label) + width(&w[1].label)) / 2.0 + gap <= px_per_step)
}

/// The decimals that print every multiple of `step` exactly (0 to 12).
fn step_decimals(step: f64) -> usize {
    (0..12)
        .find(|&d| {
            let x = step * 10f64.powi(d as i32);
            (x - x.round()).abs() < 1e-6 * x.abs().max(1.0)
        })
        .unwrap_or(12)
}

/// Ticks for the window `[lo, hi]` on an axis `length` pixels long, as many as `count`
/// asks: the step is 1, 2, 2.5 or 5 times a power of ten, chosen among those whose labels
/// do not overlap (`width(label)` pixels, `gap` between) so that the count is within
/// `count.min ..= count.max` and nearest `count.target`; else the fewest from `count.min` on
/// that fit (a short axis keeps its minimum even where the next step gives one label more
/// than `max`); when no step allows `min` labels that fit, the most that fit. A common exponent as in [`ticks`].
///
/// ```
/// use splinefig::axes::{TickCount, ticks_counted};
/// let count = TickCount { target: 5, min: 3, max: 9 };
/// let t = ticks_counted(0.0, 10.0, count, 800.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// assert!((3..=9).contains(&t.ticks.len()));
/// assert_eq!(t.ticks[0].value, 0.0);
/// ```
pub fn ticks_counted(
    lo: f64,
    hi: f64,
    count: TickCount,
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
    let biggest = lo.abs().max(hi.abs());
    let exponent = if !(1e-3..1e7).contains(&biggest) {
        biggest.log10().floor() as i32
    } else {
        0
    };
    let scale = 10f64.powi(exponent);
    let base = 10f64.powf((hi - lo).log10().floor());
    // (step, ticks, labels fit), smallest step first.
    let mut candidates: Vec<(f64, Vec<Tick>, bool)> = Vec::new();
    for e in -3..=1 {
        for m in [1.0, 2.0, 2.5, 5.0] {
            let step = m * base * 10f64.powi(e);
            let first = (lo / step - 1e-9).ceil() as i64;
            let last = (hi / step + 1e-9).floor() as i64;
            if last < first || last - first > 200 {
                continue;
            }
            let decimals = step_decimals(step / scale);
            let ticks = step_ticks(first, last, step, scale, decimals);
            let fits = labels_fit(&ticks, length / (hi - lo) * step, gap, width);
            candidates.push((step, ticks, fits));
        }
    }
    let n = |c: &(f64, Vec<Tick>, bool)| c.1.len();
    let within = candidates
        .iter()
        .filter(|c| c.2 && (count.min..=count.max).contains(&n(c)))
        // Nearest the target; on a tie the more labels; of equal counts the first step
        // (1, 2 and 5 before 2.5 of the same decade).
        .min_by_key(|c| (n(c).abs_diff(count.target), std::cmp::Reverse(n(c))))
        .or_else(|| {
            // No count in range fits (a short axis whose steps jump past `max`): the
            // fewest labels from `min` on that fit, so the axis keeps its minimum.
            candidates
                .iter()
                .filter(|c| c.2 && n(c) >= count.min)
                .min_by_key(|c| n(c))
        })
        .or_else(|| {
            // Too short for `min` labels that fit: the most that fit, up to `max`.
            candidates
                .iter()
                .filter(|c| c.2 && n(c) <= count.max)
                .max_by_key(|c| n(c))
        });
    match within {
        Some((step, ticks, _)) if ticks.len() >= 2 || count.min < 2 => AxisTicks {
            ticks: ticks.clone(),
            step: *step,
            exponent,
        },
        // Fewer than 2 labels fit on any regular step: the first and last tick of the
        // coarsest grid that has two whose labels fit, so a drawn axis keeps 2 (rule 3).
        _ => end_ticks(&candidates, length / (hi - lo), gap, width, exponent)
            .unwrap_or_else(|| ticks(lo, hi, count.target, length, gap, width)),
    }
}

/// The first and last tick of the coarsest candidate grid with two or more ticks whose two
/// labels fit `px_per_unit * (last - first)` pixels apart.
fn end_ticks(
    candidates: &[(f64, Vec<Tick>, bool)],
    px_per_unit: f64,
    gap: f64,
    width: &dyn Fn(&str) -> f64,
    exponent: i32,
) -> Option<AxisTicks> {
    candidates.iter().rev().find_map(|(step, ticks, _)| {
        let (first, last) = (ticks.first()?, ticks.last()?);
        let ends = vec![first.clone(), last.clone()];
        (ticks.len() >= 2
            && labels_fit(&ends, px_per_unit * (last.value - first.value), gap, width))
        .then_some(AxisTicks {
            ticks: ends,
            step: *step,
            exponent,
        })
    })
}

/// Minor tick values between the ticks of a linear axis with major `step`: fifths of a
/// step of 1 or 5 (times a power of ten), quarters of a step of 2; the majors left out.
///
/// ```
/// use splinefig::axes::minor_ticks;
/// assert_eq!(minor_ticks(0.0, 2.0, 2.0), [0.5, 1.0, 1.5]);
/// ```
pub fn minor_ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo && step > 0.0) {
        return Vec::new();
    }
    let p = 10f64.powf(step.log10().floor());
    let parts = if ((step / p).round() as i64) == 2 {
        4
    } else {
        5
    };
    let minor = step / f64::from(parts);
    let first = (lo / minor - 1e-9).ceil() as i64;
    let last = (hi / minor + 1e-9).floor() as i64;
    if last - first > 10_000 {
        return Vec::new();
    }
    (first..=last)
        .filter(|k| k.rem_euclid(i64::from(parts)) != 0)
        .map(|k| k as f64 * minor)
        .collect()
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

    #[test]
    fn minor_ticks_split_the_step() {
        assert_eq!(
            minor_ticks(0.0, 1.0, 1.0),
            vec![0.2, 0.4, 0.6000000000000001, 0.8]
        );
        assert_eq!(minor_ticks(0.0, 2.0, 2.0).len(), 3);
        assert_eq!(minor_ticks(0.0, 10.0, 5.0).len(), 8);
    }
}
