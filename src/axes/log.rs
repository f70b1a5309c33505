//! Log axes: a tick on every decade, labels on a regular stride, minor ticks at 2..9, and
//! the multiples 2, 3, 5 labelled on windows under two decades (as matplotlib's
//! `LogLocator` and `LogFormatter` do).

use super::{Tick, ticks};
use crate::util::numfmt::fmt_sig6;

/// The ticks of a log axis. `lo` and `hi` are log10 of the window's ends; every tick value
/// returned is log10 of its data value.
///
/// - With three or more decades inside the window, every decade gets a major tick and the
///   labelled ones follow one regular stride (every decade, or every 2nd, 3rd, 5th, 10th
///   ... counted from 10⁰, as far as their labels need room): 10⁰, 10³, 10⁶, 10⁹, never
///   10⁶ then 10⁹ after 10⁵. The majors of skipped decades carry an empty label.
/// - With fewer (a window under about 1.5 to 2 decades), the multiples 2, 3, 5 (or every
///   integer multiple 1..9, or 2 and 5, or 3) of each decade are labelled too, the densest
///   set whose labels fit, as matplotlib's `LogFormatter` labels minor ticks; a window so
///   short that none gives two labels gets nice linear ticks of the data.
/// - Minor ticks sit at 2..9 times every decade, whatever the stride, where the closest
///   pair (9 and 10 times a decade) stays `gap / 4` pixels apart; on tighter decades at 2
///   and 5 times only, so they never run into a solid bar; the labelled multiples are
///   left out.
///
/// Labels use one notation per axis: `10⁻⁵`, `10⁶` (and `2×10⁶`) when the window spans
/// more than 3 decades or a label would need more than 4 digits, else `0.01` to `1000`.
///
/// ```
/// use splinefig::axes::log_ticks;
/// // log10 of the window 1 .. 1000: decades labelled, 2..9 times each decade as minors.
/// let (major, minor) = log_ticks(0.0, 3.0, 600.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
/// assert_eq!(labels, ["1", "10", "100", "1000"]);
/// assert_eq!(minor.len(), 3 * 8);
/// // 2 .. 30: the multiples 2, 3 and 5 are labelled too.
/// let (major, _) = log_ticks(2f64.log10(), 30f64.log10(), 600.0, 4.0, &|s: &str| 7.0 * s.len() as f64);
/// let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
/// assert!(labels.starts_with(&["2", "3"]) && labels.contains(&"10"));
/// ```
pub fn log_ticks(
    lo: f64,
    hi: f64,
    length: f64,
    gap: f64,
    width: &dyn Fn(&str) -> f64,
) -> (Vec<Tick>, Vec<f64>) {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return (Vec::new(), Vec::new());
    }
    let first = (lo - 1e-9).ceil() as i64;
    let last = (hi + 1e-9).floor() as i64;
    if last - first > 10_000 {
        return (Vec::new(), Vec::new());
    }
    let axis = LogAxis {
        lo,
        hi,
        first,
        last,
        px_per_decade: length / (hi - lo),
        gap,
        powers: hi - lo > 3.0 + 1e-9 || first < -3 || last > 3,
        width,
    };
    if last - first + 1 >= 3 {
        let major = axis.decades();
        let minor = axis.minor(&major);
        return (major, minor);
    }
    if let Some(major) = axis.multiples() {
        let minor = axis.minor(&major);
        return (major, minor);
    }
    (axis.linear(length), Vec::new())
}

/// One log axis being ticked: the window `lo..hi` (log10), the decades `first..=last`
/// inside it, and how labels are measured.
struct LogAxis<'a> {
    lo: f64,
    hi: f64,
    first: i64,
    last: i64,
    px_per_decade: f64,
    gap: f64,
    powers: bool,
    width: &'a dyn Fn(&str) -> f64,
}

impl LogAxis<'_> {
    fn inside(&self, v: f64) -> bool {
        v >= self.lo - 1e-9 && v <= self.hi + 1e-9
    }

    /// True when neighbouring labels keep `gap` pixels between them.
    fn fits(&self, ticks: &[Tick]) -> bool {
        ticks.windows(2).all(|w| {
            ((self.width)(&w[0].label) + (self.width)(&w[1].label)) / 2.0 + self.gap
                <= self.px_per_decade * (w[1].value - w[0].value)
        })
    }

    fn decade(&self, k: i64) -> Tick {
        Tick {
            value: k as f64,
            label: decade_label(k, self.powers),
        }
    }

    /// A tick on every decade; labels on the smallest regular stride (from 10⁰) that fits.
    fn decades(&self) -> Vec<Tick> {
        let mut every = 1i64;
        let labelled = loop {
            let ticks: Vec<Tick> = (self.first..=self.last)
                .filter(|k| k.rem_euclid(every) == 0)
                .map(|k| self.decade(k))
                .collect();
            // A stride that leaves one label or none is as far as regular strides go.
            if ticks.len() < 2 {
                break vec![self.decade(self.first), self.decade(self.last)];
            }
            if self.fits(&ticks) {
                break ticks;
            }
            every = match every {
                1 => 2,
                2 => 3,
                3 => 5,
                5 => 10,
                e => e * 2,
            };
        };
        // The unlabelled decades keep their tick where decades are a gap apart.
        (self.first..=self.last)
            .filter_map(|k| match labelled.iter().find(|t| t.value == k as f64) {
                Some(t) => Some(t.clone()),
                None => (self.px_per_decade >= self.gap).then(|| Tick {
                    value: k as f64,
                    label: String::new(),
                }),
            })
            .collect()
    }

    /// Under three decades: the decades and their multiples (all of 2..9, or 2, 3, 5, or
    /// 2, 5, or 3), the densest set whose labels fit; `None` when none gives two labels.
    fn multiples(&self) -> Option<Vec<Tick>> {
        let label_of = |k: i64, m: u8| -> String {
            if m == 1 {
                decade_label(k, self.powers)
            } else if self.powers {
                format!("{m}×{}", decade_label(k, true))
            } else {
                fmt_sig6(f64::from(m) * 10f64.powi(k as i32))
            }
        };
        let sets: [&[u8]; 5] = [
            &[1, 2, 3, 4, 5, 6, 7, 8, 9],
            &[1, 2, 3, 5],
            &[1, 2, 5],
            &[1, 3],
            &[1],
        ];
        sets.iter().find_map(|set| {
            let ticks: Vec<Tick> = (self.first - 1..=self.last)
                .flat_map(|k| set.iter().map(move |&m| (k, m)))
                .map(|(k, m)| (k, m, k as f64 + f64::from(m).log10()))
                .filter(|&(_, _, v)| self.inside(v))
                .map(|(k, m, v)| Tick {
                    value: v,
                    label: label_of(k, m),
                })
                .collect();
            (ticks.len() >= 2 && self.fits(&ticks)).then_some(ticks)
        })
    }

    /// Minor ticks at m * 10^k, leaving out the majors: m = 2..9 where the closest pair (9
    /// and 10) stays a quarter gap apart, else 2 and 5 where those stay half a gap apart,
    /// else none.
    fn minor(&self, major: &[Tick]) -> Vec<f64> {
        let subs: &[u8] = if self.px_per_decade * (10f64 / 9.0).log10() >= 0.25 * self.gap {
            &[2, 3, 4, 5, 6, 7, 8, 9]
        } else if self.px_per_decade * (5f64 / 2.0).log10() >= 0.5 * self.gap {
            &[2, 5]
        } else {
            &[]
        };
        (self.first - 1..=self.last)
            .flat_map(|k| subs.iter().map(move |&m| k as f64 + f64::from(m).log10()))
            .filter(|&v| self.inside(v) && !major.iter().any(|t| (t.value - v).abs() < 1e-9))
            .collect()
    }

    /// Less than one multiple apart: nice linear ticks of the data values, those whose
    /// labels fit after the last kept one (labels crowd at the top of a log axis).
    fn linear(&self, length: f64) -> Vec<Tick> {
        let (a, b) = (10f64.powf(self.lo), 10f64.powf(self.hi));
        let t = ticks(a, b, 5, length, self.gap, &|_| 0.0);
        let px = |v: f64| (v - self.lo) * self.px_per_decade;
        let mut kept: Vec<Tick> = Vec::new();
        for k in t.ticks.iter().filter(|k| k.value > 0.0) {
            let k = Tick {
                value: k.value.log10(),
                label: fmt_sig6(k.value),
            };
            if kept.last().is_none_or(|l| {
                px(k.value) - px(l.value)
                    >= ((self.width)(&l.label) + (self.width)(&k.label)) / 2.0 + self.gap
            }) {
                kept.push(k);
            }
        }
        kept
    }
}

/// The label of the decade 10^k: 10 with a raised exponent when `powers`, else plain
/// (`0.001` to `1000`; the axis chooses one notation for all its labels).
///
/// ```
/// use splinefig::axes::decade_label;
/// assert_eq!(decade_label(-2, false), "0.01");
/// assert_eq!(decade_label(3, false), "1000");
/// assert_eq!(decade_label(6, true), "10⁶");
/// ```
pub fn decade_label(k: i64, powers: bool) -> String {
    if !powers {
        if k >= 0 {
            format!("1{}", "0".repeat(k as usize))
        } else {
            format!("0.{}1", "0".repeat((-k - 1) as usize))
        }
    } else {
        const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
        let mut s = String::from("10");
        if k < 0 {
            s.push('⁻');
        }
        for d in k.unsigned_abs().to_string().bytes() {
            s.push(SUP[usize::from(d - b'0')]);
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_axes_have_decades_and_minor_ticks() {
        // Five decades: powers of ten for every label, none in decimals.
        let (major, minor) = log_ticks(-2.0, 3.0, 500.0, 4.0, &|l| 8.0 * l.len() as f64);
        let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["10⁻²", "10⁻¹", "10⁰", "10¹", "10²", "10³"]);
        assert_eq!(minor.len(), 5 * 8);
        assert!((minor[0] - 2f64.log10() + 2.0).abs() < 1e-12);
        // Three decades within 4 digits: decimals for every label.
        let (major, _) = log_ticks(-3.0, 0.0, 500.0, 4.0, &|l| 8.0 * l.len() as f64);
        let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["0.001", "0.01", "0.1", "1"]);
        // Two decades, but 10000 needs five digits: powers for all.
        let (major, _) = log_ticks(2.0, 4.0, 500.0, 4.0, &|l| 8.0 * l.len() as f64);
        let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["10²", "10³", "10⁴"]);
        assert_eq!(decade_label(-7, true), "10⁻⁷");
        assert_eq!(decade_label(12, true), "10¹²");
        // Twelve decades in a short axis: a tick on every decade, the labels on a regular
        // stride counted from 10⁰.
        let (major, minor) = log_ticks(-6.0, 6.0, 150.0, 4.0, &|l| 6.0 * l.chars().count() as f64);
        assert_eq!(major.len(), 13, "{major:?}");
        let labelled: Vec<f64> = major
            .iter()
            .filter(|t| !t.label.is_empty())
            .map(|t| t.value)
            .collect();
        assert!((3..13).contains(&labelled.len()), "{labelled:?}");
        let stride = labelled[1] - labelled[0];
        assert!(labelled.windows(2).all(|w| w[1] - w[0] == stride));
        assert!(labelled.iter().all(|v| v.rem_euclid(stride) == 0.0));
        assert!(!minor.is_empty());
        // Forty decades in 200 px: every 5th or so is labelled, none overlap, and the
        // decades are too close for minor ticks.
        let (major, minor) =
            log_ticks(-20.0, 20.0, 200.0, 4.0, &|l| 6.0 * l.chars().count() as f64);
        let labelled = major.iter().filter(|t| !t.label.is_empty()).count();
        assert!((2..10).contains(&labelled), "{major:?}");
        assert!(minor.is_empty());
        // Under two decades: 2, 3 and 5 times each decade are labelled, the rest minor.
        let (major, minor) = log_ticks(2f64.log10(), 30f64.log10(), 300.0, 4.0, &|_| 10.0);
        let labels: Vec<&str> = major.iter().map(|t| t.label.as_str()).collect();
        assert_eq!(labels, ["2", "3", "5", "10", "20", "30"]);
        assert!(minor.iter().any(|v| (v - 4f64.log10()).abs() < 1e-12));
        // Less than two decades: linear ticks of the values.
        let (major, _) = log_ticks(0.0, 0.5, 300.0, 4.0, &|_| 10.0);
        assert!(major.iter().all(|t| t.value >= 0.0 && t.value <= 0.5));
        assert!(major.len() >= 2);
    }
}
