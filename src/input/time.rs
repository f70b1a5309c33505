//! Dates and times in point files, read as seconds since 1970-01-01 00:00:00 UTC.
//!
//! Without a format, a field is a time when it is an ISO 8601 date or date and time:
//! `2012-01-01`, `2012-01-01T06:30:00`, `2012-01-01 06:30` (seconds optional, fractional
//! seconds allowed), with an optional `Z` or `+hh:mm` offset; without one it is UTC. A
//! year and month (`1962-01`, ISO 8601's reduced precision, as monthly series write them) is
//! the first of the month. With `--timefmt` (strftime, as gnuplot's `set timefmt`) every
//! value of a time column must match that format; a format without a day reads the first
//! of the month, one without a month January (`%Y-%m`, `%Y`). Parsing is jiff's (a well-kept crate, no time zone database needed
//! for UTC and fixed offsets).

/// The seconds since the Unix epoch of an ISO 8601 date or date-time, or `None` when
/// `text` is not one. A cheap check first: four digits and a `-`.
pub(crate) fn parse_iso(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    if b.len() < 7 || !b[..4].iter().all(u8::is_ascii_digit) || b[4] != b'-' {
        return None;
    }
    if b.len() == 7 {
        return year_month(b);
    }
    if b.len() < 10 {
        return None;
    }
    if let Ok(ts) = text.parse::<jiff::Timestamp>() {
        return Some(seconds(ts));
    }
    let dt = text.parse::<jiff::civil::DateTime>().ok().or_else(|| {
        text.parse::<jiff::civil::Date>()
            .ok()
            .map(|d| d.to_datetime(jiff::civil::Time::midnight()))
    })?;
    dt.to_zoned(jiff::tz::TimeZone::UTC)
        .ok()
        .map(|z| seconds(z.timestamp()))
}

/// `YYYY-MM` (month 01 to 12): the first of the month, midnight UTC.
fn year_month(b: &[u8]) -> Option<f64> {
    if !b[5..7].iter().all(u8::is_ascii_digit) {
        return None;
    }
    let year = i16::try_from(std::str::from_utf8(&b[..4]).ok()?.parse::<i32>().ok()?).ok()?;
    let month = (b[5] - b'0') * 10 + (b[6] - b'0');
    let date = jiff::civil::Date::new(year, i8::try_from(month).ok()?, 1).ok()?;
    date.to_datetime(jiff::civil::Time::midnight())
        .to_zoned(jiff::tz::TimeZone::UTC)
        .ok()
        .map(|z| seconds(z.timestamp()))
}

/// The seconds since the Unix epoch of `text` read with the strftime `format`; UTC unless
/// the format reads an offset (`%z`). A format with a year but no day reads the first of
/// the month (no month: January), as a monthly or yearly series means.
pub(crate) fn parse_with(format: &str, text: &str) -> Result<f64, String> {
    let mut tm = jiff::fmt::strtime::parse(format, text).map_err(|e| e.to_string())?;
    if tm.year().is_some() && tm.day().is_none() && tm.day_of_year().is_none() {
        if tm.month().is_none() {
            tm.set_month(Some(1)).map_err(|e| e.to_string())?;
        }
        tm.set_day(Some(1)).map_err(|e| e.to_string())?;
    }
    if let Ok(ts) = tm.to_timestamp() {
        return Ok(seconds(ts));
    }
    let dt = match tm.to_datetime() {
        Ok(dt) => dt,
        Err(_) => tm
            .to_date()
            .map_err(|e| e.to_string())?
            .to_datetime(jiff::civil::Time::midnight()),
    };
    dt.to_zoned(jiff::tz::TimeZone::UTC)
        .map(|z| seconds(z.timestamp()))
        .map_err(|e| e.to_string())
}

/// The first instant a time column can hold (jiff's [`jiff::Timestamp::MIN`]).
pub(crate) const FIRST: &str = "-009999-01-02T01:59:59Z";
/// The last instant a time column can hold (jiff's [`jiff::Timestamp::MAX`]).
pub(crate) const LAST: &str = "9999-12-30T22:00:00Z";

/// True when `text` is a valid ISO 8601 date or date-time whose instant lies outside
/// [`FIRST`]..=[`LAST`] (`9999-12-31`): so that the error says "out of range", not
/// "expected a number".
pub(crate) fn iso_out_of_range(text: &str) -> bool {
    let b = text.as_bytes();
    if b.len() < 10 || !b[..4].iter().all(u8::is_ascii_digit) || b[4] != b'-' {
        return false;
    }
    parse_iso(text).is_none()
        && (text.parse::<jiff::civil::DateTime>().is_ok()
            || text.parse::<jiff::civil::Date>().is_ok()
            || jiff::fmt::temporal::DateTimeParser::new()
                .parse_pieces(text)
                .is_ok())
}

/// An error (what is wrong, for the option `--timefmt`) when `format` is not a strftime
/// layout: an unknown directive (`%q`), a lone `%` at the end. Checked before any file is
/// read, so that the option is blamed, not a data line.
pub(crate) fn check_format(format: &str) -> Result<(), String> {
    // A layout that reads dates reads what it writes: 1970-01-01 UTC written with it and
    // read back fails only on a directive that cannot be read (`%q`, `%Z`) or a broken one.
    let probe = jiff::Timestamp::UNIX_EPOCH.to_zoned(jiff::tz::TimeZone::UTC);
    jiff::fmt::strtime::format(format, &probe)
        .map_err(|e| e.to_string())
        .and_then(|text| {
            jiff::fmt::strtime::parse(format, &text)
                .map(|_| ())
                .map_err(|e| e.to_string())
        })
        .map_err(|e| {
            let e = e
                .trim_start_matches("strftime formatting failed: ")
                .trim_start_matches("strptime parsing failed: ");
            format!(
                "--timefmt '{}' is not a layout dates can be read with: {e}",
                crate::util::escape::escape_controls(format)
            )
        })
}

/// The `--timefmt` layouts that read every one of `samples` (a column's first values)
/// when they look like dates: day, month and year as numbers with `/`, `-` or `.` between
/// them, then perhaps a time (`11:00`, `11:00:00`, with `AM`/`PM`). Two layouts when day and
/// month could be either way round (`1/1/1948`), month first; none when a sample is not
/// such a date or no layout reads them all.
pub(crate) fn guess_formats(samples: &[&str]) -> Vec<String> {
    let Some(first) = samples.first() else {
        return Vec::new();
    };
    let Some(shape) = DateShape::of(first) else {
        return Vec::new();
    };
    let mut candidates: Vec<String> = Vec::new();
    let time = match (shape.time_fields, shape.meridiem) {
        (0, _) => String::new(),
        (2, false) => " %H:%M".into(),
        (2, true) => " %I:%M %p".into(),
        (_, false) => " %H:%M:%S".into(),
        (_, true) => " %I:%M:%S %p".into(),
    };
    let sep = shape.separator;
    if shape.year_first {
        candidates.push(format!("%Y{sep}%m{sep}%d{time}"));
    } else {
        candidates.push(format!("%m{sep}%d{sep}%Y{time}"));
        candidates.push(format!("%d{sep}%m{sep}%Y{time}"));
    }
    candidates.retain(|f| samples.iter().all(|s| parse_with(f, s).is_ok()));
    candidates
}

/// What a date written with numbers looks like.
struct DateShape {
    separator: char,
    year_first: bool,
    /// 0 (no time), 2 (`H:M`) or 3 (`H:M:S`).
    time_fields: usize,
    meridiem: bool,
}

impl DateShape {
    fn of(text: &str) -> Option<DateShape> {
        let text = text.trim();
        let (date, rest) = match text.find([' ', 'T']) {
            Some(i) => (&text[..i], text[i + 1..].trim()),
            None => (text, ""),
        };
        let separator = date.chars().find(|c| matches!(c, '/' | '-' | '.'))?;
        let parts: Vec<&str> = date.split(separator).collect();
        let digits =
            |p: &str| !p.is_empty() && p.len() <= 4 && p.bytes().all(|b| b.is_ascii_digit());
        if parts.len() != 3 || !parts.iter().all(|p| digits(p)) {
            return None;
        }
        let year_first = parts[0].len() == 4;
        if !year_first && parts[2].len() != 4 {
            return None;
        }
        let (clock, meridiem) = match rest.rsplit_once(' ') {
            Some((clock, m)) if m.eq_ignore_ascii_case("AM") || m.eq_ignore_ascii_case("PM") => {
                (clock.trim(), true)
            }
            _ => (rest, false),
        };
        let time_fields = if clock.is_empty() {
            0
        } else {
            let fields: Vec<&str> = clock.split(':').collect();
            if !(2..=3).contains(&fields.len())
                || !fields
                    .iter()
                    .all(|f| !f.is_empty() && f.bytes().all(|b| b.is_ascii_digit() || b == b'.'))
            {
                return None;
            }
            fields.len()
        };
        Some(DateShape {
            separator,
            year_first,
            time_fields,
            meridiem,
        })
    }
}

/// True when `format` writes digits alone (`%Y`, `%Y%m%d`, `%s`): its dates look like
/// numbers, so the column it reads cannot be told from the text.
pub(crate) fn digits_only(format: &str) -> bool {
    let probe = jiff::Timestamp::UNIX_EPOCH.to_zoned(jiff::tz::TimeZone::UTC);
    jiff::fmt::strtime::format(format, &probe)
        .is_ok_and(|t| !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()))
}

fn seconds(ts: jiff::Timestamp) -> f64 {
    ts.as_second() as f64 + f64::from(ts.subsec_nanosecond()) * 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iso_dates_and_times_are_seconds_since_1970_utc() {
        assert_eq!(parse_iso("1970-01-01"), Some(0.0));
        assert_eq!(parse_iso("2012-01-01"), Some(1_325_376_000.0));
        assert_eq!(parse_iso("2012-01-01T06:30:00"), Some(1_325_399_400.0));
        assert_eq!(parse_iso("2012-01-01 06:30"), Some(1_325_399_400.0));
        assert_eq!(parse_iso("2012-01-01T06:30:00Z"), Some(1_325_399_400.0));
        assert_eq!(
            parse_iso("2012-01-01T07:30:00+01:00"),
            Some(1_325_399_400.0)
        );
        let frac = parse_iso("2012-01-01T06:30:00.25").unwrap();
        assert!((frac - 1_325_399_400.25).abs() < 1e-6);
        assert!(iso_out_of_range("9999-12-31"));
        assert!(iso_out_of_range("9999-12-31T12:00"));
        assert!(!iso_out_of_range("9999-12-30"));
        assert!(!iso_out_of_range("2012-13-01"));
        assert!(check_format("%d/%m/%Y %H:%M %z").is_ok());
        assert!(check_format("%Y-%q").unwrap_err().contains("%Y-%q"));
        assert!(check_format("%").is_err());
        assert!(check_format("%Y-%m-%d %Z").is_err());
        assert!(check_format("%b %Y").is_ok());
        for not in ["12", "abc", "2012", "2012-13-01", "1/3/2000", "0x000000"] {
            assert_eq!(parse_iso(not), None, "{not}");
        }
    }

    #[test]
    fn reduced_precision_dates_are_the_first_of_the_month() {
        assert_eq!(parse_iso("1970-02"), Some(31.0 * 86400.0));
        assert_eq!(parse_iso("1962-01"), parse_iso("1962-01-01"));
        for not in ["1962-13", "1962-1", "1962-0a", "196-01"] {
            assert_eq!(parse_iso(not), None, "{not}");
        }
        assert_eq!(parse_with("%Y-%m", "1970-02"), Ok(31.0 * 86400.0));
        assert_eq!(parse_with("%Y", "1971"), Ok(365.0 * 86400.0));
        assert_eq!(parse_with("%b %Y", "Feb 1970"), Ok(31.0 * 86400.0));
    }

    #[test]
    fn date_layouts_are_guessed_from_the_first_values() {
        assert_eq!(guess_formats(&["2014-7-1", "2014-7-13"]), ["%Y-%m-%d"]);
        assert_eq!(
            guess_formats(&["1/1/1948", "2/1/1948"]),
            ["%m/%d/%Y", "%d/%m/%Y"]
        );
        assert_eq!(guess_formats(&["1/1/1948", "1/13/1948"]), ["%m/%d/%Y"]);
        assert_eq!(guess_formats(&["13.1.1948"]), ["%d.%m.%Y"]);
        assert_eq!(
            guess_formats(&["6/13/2001  11:00:00 AM", "6/13/2001  1:00:00 PM"]),
            ["%m/%d/%Y %I:%M:%S %p"]
        );
        assert_eq!(guess_formats(&["6/13/2001 11:00"]), ["%m/%d/%Y %H:%M"]);
        for not in ["abc", "1/2", "1.5", "12-3-45", "2001/06/13x"] {
            assert!(guess_formats(&[not]).is_empty(), "{not}");
        }
    }

    #[test]
    fn strftime_formats_read_other_layouts() {
        assert_eq!(
            parse_with("%d/%m/%Y %H:%M", "01/01/2012 06:30"),
            Ok(1_325_399_400.0)
        );
        assert_eq!(parse_with("%m/%d/%Y", "1/3/2000"), Ok(946_857_600.0));
        assert!(parse_with("%d/%m/%Y", "2012-01-01").is_err());
    }
}
