//! Dates and times in point files, read as seconds since 1970-01-01 00:00:00 UTC.
//!
//! Without a format, a field is a time when it is an ISO 8601 date or date and time:
//! `2012-01-01`, `2012-01-01T06:30:00`, `2012-01-01 06:30` (seconds optional, fractional
//! seconds allowed), with an optional `Z` or `+hh:mm` offset; without one it is UTC. With
//! `--timefmt` (strftime, as gnuplot's `set timefmt`) every value of a time column must
//! match that format. Parsing is jiff's (a well-kept crate, no time zone database needed
//! for UTC and fixed offsets).

/// The seconds since the Unix epoch of an ISO 8601 date or date-time, or `None` when
/// `text` is not one. A cheap check first: four digits and a `-`.
pub(crate) fn parse_iso(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    if b.len() < 10 || !b[..4].iter().all(u8::is_ascii_digit) || b[4] != b'-' {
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

/// The seconds since the Unix epoch of `text` read with the strftime `format`; UTC unless
/// the format reads an offset (`%z`).
pub(crate) fn parse_with(format: &str, text: &str) -> Result<f64, String> {
    let tm = jiff::fmt::strtime::parse(format, text).map_err(|e| e.to_string())?;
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
    fn strftime_formats_read_other_layouts() {
        assert_eq!(
            parse_with("%d/%m/%Y %H:%M", "01/01/2012 06:30"),
            Ok(1_325_399_400.0)
        );
        assert_eq!(parse_with("%m/%d/%Y", "1/3/2000"), Ok(946_857_600.0));
        assert!(parse_with("%d/%m/%Y", "2012-01-01").is_err());
    }
}
