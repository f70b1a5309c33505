//! Calendar ticks for axes of dates and times (values in seconds since 1970-01-01 UTC).
//!
//! The step is a calendar unit chosen for the span: years (1, 2, 5, 10, 20, 50, 100),
//! months (1, 2, 3, 6), days (1, 2; weekly on the 1st, 8th, 15th and 22nd; half-monthly on
//! the 1st and 15th), hours (1, 2, 3, 6, 12), minutes (1, 2, 5, 10,
//! 15, 30) or seconds (1, 2, 5, 10, 15, 30), in the time zone asked (UTC unless
//! `--timezone`). Ticks fall on the unit's boundaries in that zone (midnight, the first of a
//! month, 1 January), so months of different lengths and daylight-saving days are spaced as
//! the calendar has them. The count rule is the linear axes' ([`crate::axes::TickCount`]).
//!
//! Labels are concise, as matplotlib's ConciseDateFormatter writes them: each tick says only
//! what changes at its level (`Feb`, `Mar`; `2`, `3`; `06:00`), a tick where the next level up
//! changes says that instead (`2013` on 1 January of month ticks, `Mar` on the 1st of day
//! ticks, `Mar 2` at midnight of hour ticks). The first tick of month ticks carries the year
//! (`Feb 2012`) and that of day ticks its month (`Feb 27`); what the labels still leave out
//! is the axis' **offset**, written once at the end of the axis (the year `2012` for days,
//! the date `2012-02-27` for hours, minutes and seconds), so the first label is no wider
//! than the others and does not thin the ticks. Dates use the ASCII hyphen.

use jiff::civil::DateTime;
use jiff::tz::TimeZone;
use jiff::{Timestamp, ToSpan};

use crate::axes::{Tick, TickCount};
use crate::error::{Error, Result};

/// The time zone of `--timezone`: an IANA name (`Europe/Berlin`, from the system's zone
/// database), `UTC`, or a fixed offset (`+02:00`, `-0530`).
///
/// # Errors
/// [`Error::InvalidOption`] for a name the system does not know or a malformed offset.
///
/// ```
/// use splinefig::axes::time::time_zone;
/// assert!(time_zone("UTC").is_ok());
/// assert!(time_zone("+02:00").is_ok());
/// assert!(time_zone("Nowhere/Atlantis").is_err());
/// ```
pub fn time_zone(name: &str) -> Result<TimeZone> {
    let n = name.trim();
    if n.eq_ignore_ascii_case("utc") || n == "Z" {
        return Ok(TimeZone::UTC);
    }
    if let Some(sign) = n.chars().next().filter(|c| *c == '+' || *c == '-') {
        let digits: String = n[1..].chars().filter(|c| *c != ':').collect();
        let ok = digits.len() == 4 && digits.bytes().all(|b| b.is_ascii_digit());
        let (h, m) = if ok {
            (
                digits[..2].parse::<i32>().unwrap_or(99),
                digits[2..].parse::<i32>().unwrap_or(99),
            )
        } else {
            (99, 99)
        };
        if h > 18 || m > 59 {
            return Err(Error::InvalidOption(format!(
                "--timezone {name}: expected an offset such as +02:00 or -0530"
            )));
        }
        let secs = (h * 3600 + m * 60) * if sign == '-' { -1 } else { 1 };
        let offset = jiff::tz::Offset::from_seconds(secs)
            .map_err(|e| Error::InvalidOption(format!("--timezone {name}: {e}")))?;
        return Ok(TimeZone::fixed(offset));
    }
    TimeZone::get(n).map_err(|e| {
        Error::InvalidOption(format!(
            "--timezone {name}: not a time zone this system knows ({e}); give an IANA name such as Europe/Berlin, UTC or an offset such as +02:00"
        ))
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Unit {
    Year,
    Month,
    Day,
    Hour,
    Minute,
    Second,
}

/// Every candidate step, finest first.
const STEPS: [(Unit, i64); 32] = [
    (Unit::Second, 1),
    (Unit::Second, 2),
    (Unit::Second, 5),
    (Unit::Second, 10),
    (Unit::Second, 15),
    (Unit::Second, 30),
    (Unit::Minute, 1),
    (Unit::Minute, 2),
    (Unit::Minute, 5),
    (Unit::Minute, 10),
    (Unit::Minute, 15),
    (Unit::Minute, 30),
    (Unit::Hour, 1),
    (Unit::Hour, 2),
    (Unit::Hour, 3),
    (Unit::Hour, 6),
    (Unit::Hour, 12),
    (Unit::Day, 1),
    (Unit::Day, 2),
    (Unit::Day, 7),
    (Unit::Day, 14),
    (Unit::Month, 1),
    (Unit::Month, 2),
    (Unit::Month, 3),
    (Unit::Month, 6),
    (Unit::Year, 1),
    (Unit::Year, 2),
    (Unit::Year, 5),
    (Unit::Year, 10),
    (Unit::Year, 20),
    (Unit::Year, 50),
    (Unit::Year, 100),
];

/// Rough length of a step, seconds (to skip steps far too fine or too coarse).
fn approx_seconds(unit: Unit, n: i64) -> f64 {
    n as f64
        * match unit {
            Unit::Second => 1.0,
            Unit::Minute => 60.0,
            Unit::Hour => 3600.0,
            Unit::Day => 86_400.0,
            Unit::Month => 2_629_746.0,
            Unit::Year => 31_556_952.0,
        }
}

/// The civil times of the ticks of one step inside `[lo, hi]` (seconds), at most `limit`.
fn civil_ticks(
    lo: f64,
    hi: f64,
    unit: Unit,
    n: i64,
    tz: &TimeZone,
    limit: usize,
) -> Vec<(f64, DateTime)> {
    let Ok(start) = Timestamp::from_second(lo.floor() as i64) else {
        return Vec::new();
    };
    let d = start.to_zoned(tz.clone()).datetime();
    // The unit boundary at or before lo, aligned to multiples of n.
    let align = |v: i64| v - v.rem_euclid(n);
    let first = match unit {
        Unit::Year => DateTime::new(align(i64::from(d.year())) as i16, 1, 1, 0, 0, 0, 0),
        Unit::Month => DateTime::new(
            d.year(),
            (align(i64::from(d.month()) - 1) + 1) as i8,
            1,
            0,
            0,
            0,
            0,
        ),
        Unit::Day if n == 7 || n == 14 => return month_day_ticks(lo, hi, d, n, tz, limit),
        Unit::Day => DateTime::new(d.year(), d.month(), d.day(), 0, 0, 0, 0),
        Unit::Hour => DateTime::new(
            d.year(),
            d.month(),
            d.day(),
            align(i64::from(d.hour())) as i8,
            0,
            0,
            0,
        ),
        Unit::Minute => DateTime::new(
            d.year(),
            d.month(),
            d.day(),
            d.hour(),
            align(i64::from(d.minute())) as i8,
            0,
            0,
        ),
        Unit::Second => DateTime::new(
            d.year(),
            d.month(),
            d.day(),
            d.hour(),
            d.minute(),
            align(i64::from(d.second())) as i8,
            0,
        ),
    };
    let Ok(first) = first else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for k in 0..(limit as i64 + 2) {
        let step = k * n;
        let t = match unit {
            Unit::Year => first.checked_add(step.years()),
            Unit::Month => first.checked_add(step.months()),
            Unit::Day => first.checked_add(step.days()),
            Unit::Hour => first.checked_add(step.hours()),
            Unit::Minute => first.checked_add(step.minutes()),
            Unit::Second => first.checked_add(step.seconds()),
        };
        let Ok(t) = t else { break };
        let Ok(z) = t.to_zoned(tz.clone()) else { break };
        let s = z.timestamp().as_second() as f64;
        if s > hi + 1e-6 {
            break;
        }
        if s >= lo - 1e-6 {
            out.push((s, t));
        }
        if out.len() > limit {
            break;
        }
    }
    out
}

/// Weekly and half-monthly ticks on fixed days of each month (1, 8, 15, 22 or 1, 15), as
/// matplotlib's `DayLocator(bymonthday=...)`: every month starts with a tick, so the
/// month's name is on the axis.
fn month_day_ticks(
    lo: f64,
    hi: f64,
    d: DateTime,
    n: i64,
    tz: &TimeZone,
    limit: usize,
) -> Vec<(f64, DateTime)> {
    let days: &[i8] = if n == 7 { &[1, 8, 15, 22] } else { &[1, 15] };
    let Ok(mut month) = DateTime::new(d.year(), d.month(), 1, 0, 0, 0, 0) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    while out.len() <= limit {
        for &day in days {
            let Ok(t) = month.checked_add(i64::from(day - 1).days()) else {
                return out;
            };
            let Ok(z) = t.to_zoned(tz.clone()) else {
                return out;
            };
            let s = z.timestamp().as_second() as f64;
            if s > hi + 1e-6 {
                return out;
            }
            if s >= lo - 1e-6 {
                out.push((s, t));
            }
        }
        let Ok(next) = month.checked_add(1.months()) else {
            return out;
        };
        month = next;
    }
    out
}

const MONTHS: [&str; 12] = [
    "Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec",
];

fn month(t: &DateTime) -> &'static str {
    MONTHS[(t.month() - 1) as usize]
}

/// The concise labels of ticks of `unit` (see the module documentation), and the axis'
/// offset: the context the labels leave out (the year for days, the date for hours,
/// minutes and seconds), written once at the end of the axis as matplotlib's
/// `ConciseDateFormatter` does, so the first label is no wider than the others.
fn labels(ticks: &[(f64, DateTime)], unit: Unit) -> (Vec<String>, Option<String>) {
    let texts = ticks
        .iter()
        .enumerate()
        .map(|(i, (_, t))| {
            let first = i == 0;
            let midnight = t.hour() == 0 && t.minute() == 0 && t.second() == 0;
            match unit {
                Unit::Year => t.year().to_string(),
                Unit::Month if t.month() == 1 => t.year().to_string(),
                Unit::Month if first => format!("{} {}", month(t), t.year()),
                Unit::Month => month(t).to_string(),
                Unit::Day if t.day() == 1 && t.month() == 1 => t.year().to_string(),
                Unit::Day if t.day() == 1 => month(t).to_string(),
                Unit::Day if first => format!("{} {}", month(t), t.day()),
                Unit::Day => t.day().to_string(),
                Unit::Hour | Unit::Minute if midnight => format!("{} {}", month(t), t.day()),
                Unit::Hour | Unit::Minute => format!("{:02}:{:02}", t.hour(), t.minute()),
                Unit::Second if midnight => format!("{} {}", month(t), t.day()),
                Unit::Second if t.second() == 0 => format!("{:02}:{:02}", t.hour(), t.minute()),
                Unit::Second => format!("{:02}:{:02}:{:02}", t.hour(), t.minute(), t.second()),
            }
        })
        .collect();
    let offset = ticks.first().and_then(|(_, t)| match unit {
        Unit::Year | Unit::Month => None,
        Unit::Day => Some(t.year().to_string()),
        Unit::Hour | Unit::Minute | Unit::Second => {
            Some(format!("{:04}-{:02}-{:02}", t.year(), t.month(), t.day()))
        }
    });
    (texts, offset)
}

/// The ticks of a date axis and its offset (the year or date the concise labels leave
/// out, `None` when they carry it).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TimeTicks {
    /// Ticks on calendar boundaries, increasing; `value` in seconds since 1970 UTC.
    pub ticks: Vec<Tick>,
    /// The context written once at the end of the axis: `2026` or `2026-03-09`.
    pub offset: Option<String>,
}

/// Calendar ticks for the window `[lo, hi]` (seconds since 1970 UTC) on an axis `length`
/// pixels long: the step whose labels (`width(label)` pixels, `gap` between) do not overlap,
/// with a count within `count.min ..= count.max` nearest `count.target`; when none has
/// `min` that fit, the most that fit. Empty for a window of less than a second.
///
/// ```
/// use splinefig::axes::TickCount;
/// use splinefig::axes::time::{time_ticks, time_zone};
/// // One day from 2026-01-01T00:00Z, an 800 px axis: whole hours.
/// let day = 1_767_225_600.0;
/// let count = TickCount { target: 6, min: 3, max: 12 };
/// let t = time_ticks(day, day + 86_400.0, count, 800.0, 4.0, &|s: &str| 7.0 * s.len() as f64,
///     &time_zone("UTC")?);
/// assert!(t.ticks.len() >= 3);
/// assert!(t.ticks.iter().all(|k| (k.value - day) % 3600.0 == 0.0));
/// assert_eq!(t.offset.as_deref(), Some("2026-01-01")); // the date, once, at the end
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn time_ticks(
    lo: f64,
    hi: f64,
    count: TickCount,
    length: f64,
    gap: f64,
    width: &dyn Fn(&str) -> f64,
    tz: &TimeZone,
) -> TimeTicks {
    if !(lo.is_finite() && hi.is_finite()) || hi - lo < 1.0 {
        return TimeTicks::default();
    }
    let span = hi - lo;
    let mut candidates: Vec<(TimeTicks, bool)> = Vec::new();
    for (unit, n) in STEPS {
        let per = approx_seconds(unit, n);
        if span / per > 200.0 || span / per < 0.5 {
            continue;
        }
        let ticks = civil_ticks(lo, hi, unit, n, tz, 200);
        if ticks.is_empty() {
            continue;
        }
        let (texts, offset) = labels(&ticks, unit);
        let px = |s: f64| (s - lo) / span * length;
        let fits = ticks
            .windows(2)
            .zip(texts.windows(2))
            .all(|(t, l)| (width(&l[0]) + width(&l[1])) / 2.0 + gap <= px(t[1].0) - px(t[0].0));
        let ticks = ticks
            .iter()
            .zip(texts)
            .map(|((s, _), label)| Tick { value: *s, label })
            .collect();
        candidates.push((TimeTicks { ticks, offset }, fits));
    }
    let n = |c: &(TimeTicks, bool)| c.0.ticks.len();
    candidates
        .iter()
        .filter(|c| c.1 && (count.min..=count.max).contains(&n(c)))
        .min_by_key(|c| (n(c).abs_diff(count.target), std::cmp::Reverse(n(c))))
        .or_else(|| {
            candidates
                .iter()
                .filter(|c| c.1 && n(c) <= count.max)
                .max_by_key(|c| n(c))
        })
        .map(|c| c.0.clone())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn secs(s: &str) -> f64 {
        crate::input::time::parse_iso(s).unwrap()
    }

    fn texts(lo: &str, hi: &str, target: usize) -> Vec<String> {
        let count = TickCount {
            target,
            min: 3,
            max: 12,
        };
        time_ticks(
            secs(lo),
            secs(hi),
            count,
            800.0,
            6.0,
            &|l| 7.0 * l.len() as f64,
            &TimeZone::UTC,
        )
        .ticks
        .into_iter()
        .map(|t| t.label)
        .collect()
    }

    #[test]
    fn years_months_days_and_hours_are_chosen_for_the_span() {
        assert_eq!(
            texts("2010-03-01", "2016-02-01", 6),
            ["2011", "2012", "2013", "2014", "2015", "2016"]
        );
        let months = texts("2012-01-15", "2012-07-20", 6);
        assert_eq!(months, ["Feb 2012", "Mar", "Apr", "May", "Jun", "Jul"]);
        let across = texts("2012-10-10", "2013-04-20", 6);
        assert_eq!(across, ["Nov 2012", "Dec", "2013", "Feb", "Mar", "Apr"]);
        let days = texts("2012-02-27", "2012-03-04", 6);
        assert_eq!(days, ["Feb 27", "28", "29", "Mar", "2", "3", "4"]);
        let hours = texts("2012-02-27T18:00", "2012-02-28T06:00", 5);
        assert_eq!(hours, ["18:00", "21:00", "Feb 28", "03:00", "06:00"]);
    }

    #[test]
    fn ticks_fall_on_calendar_boundaries_in_the_zone_asked() {
        // 1 March 2012, 00:00 in Berlin is 23:00 UTC the day before.
        let tz = time_zone("+01:00").unwrap();
        let count = TickCount {
            target: 4,
            min: 3,
            max: 12,
        };
        let t = time_ticks(
            secs("2012-01-10"),
            secs("2012-05-10"),
            count,
            800.0,
            6.0,
            &|l| 7.0 * l.len() as f64,
            &tz,
        );
        let march = t.ticks.iter().find(|t| t.label == "Mar").unwrap();
        assert_eq!(march.value, secs("2012-02-29T23:00:00Z"));
        assert!(time_zone("Mars/Olympus").is_err());
        assert!(time_zone("+25:00").is_err());
        assert_eq!(time_zone("utc").unwrap(), TimeZone::UTC);
    }
}
