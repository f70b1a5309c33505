//! Numeric fields: what a field of a point file holds.
//!
//! Floats are parsed from bytes by `fast-float2` (Lemire's algorithm: correctly rounded,
//! no UTF-8 check or allocation needed), which reads exactly what Rust's `str::parse::<f64>`
//! reads (a property test checks this).

/// Largest accepted magnitude of an input value. Squares of differences of such values
/// (chord lengths) stay far inside the range of `f64`.
pub const MAX_ABS_VALUE: f64 = 1e150;

/// What one field holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Value {
    /// A finite number within [`MAX_ABS_VALUE`].
    Number(f64),
    /// Empty, `?` or a `--missing` marker.
    Missing,
    /// `NaN` (any case): treated as missing, with a warning.
    NaN,
    /// `inf`, `-Infinity`, or a number whose magnitude overflows `f64`.
    Infinite,
    /// A finite number beyond [`MAX_ABS_VALUE`].
    TooLarge,
    /// Not a number of any kind: a name, a typo, a unit...
    Text,
}

impl Value {
    /// True for numbers of any kind, allowed or not (a header has none of these in the
    /// columns it names).
    pub(crate) fn is_numeric(self) -> bool {
        !matches!(self, Value::Missing | Value::Text)
    }
}

/// How numbers are written in a file.
#[derive(Clone, Debug, Default)]
pub(crate) struct NumberFormat {
    /// `1,5` means 1.5 (`--decimal-comma`).
    pub decimal_comma: bool,
    /// Fields that mean "no value" besides the empty field and `?`.
    pub missing: Vec<Vec<u8>>,
}

/// Trims ASCII spaces and tabs (and a stray CR) from both ends.
pub(crate) fn trim(b: &[u8]) -> &[u8] {
    let start = b
        .iter()
        .position(|c| !matches!(c, b' ' | b'\t' | b'\r'))
        .unwrap_or(b.len());
    let end = b
        .iter()
        .rposition(|c| !matches!(c, b' ' | b'\t' | b'\r'))
        .map_or(start, |e| e + 1);
    &b[start..end]
}

/// Classifies a field (already unquoted).
pub(crate) fn classify(field: &[u8], format: &NumberFormat) -> Value {
    let f = trim(field);
    if f.is_empty() || f == b"?" || format.missing.iter().any(|m| m.as_slice() == f) {
        return Value::Missing;
    }
    let parsed = if format.decimal_comma && f.contains(&b',') {
        // Short fields only: a number is never longer than this in practice.
        let mut buf = [0u8; 64];
        if f.len() > buf.len() || f.contains(&b'.') {
            return Value::Text;
        }
        for (d, s) in buf.iter_mut().zip(f) {
            *d = if *s == b',' { b'.' } else { *s };
        }
        parse_f64(&buf[..f.len()])
    } else {
        parse_f64(f)
    };
    match parsed {
        None => Value::Text,
        Some(v) if v.is_nan() => Value::NaN,
        Some(v) if v.is_infinite() => Value::Infinite,
        Some(v) if v.abs() > MAX_ABS_VALUE => Value::TooLarge,
        Some(v) => Value::Number(v),
    }
}

/// Powers of ten that are exact in `f64`.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The number that starts at `b[i]`, if it is one the exact fast path reads, and where it
/// ends: `[+-]digits[.digits][(e|E)[+-]digits]` (`point` is the decimal separator) whose
/// digits make an integer `w <= 2^53` and whose decimal exponent `q` has `|q| <= 22`. Then
/// `w * 10^q` is one correctly rounded operation on two exact doubles (Clinger 1990), so
/// the result is the correctly rounded value; most fields of real files are such numbers.
/// `None` sends the field to the general path (fast-float2), which reads everything else.
#[inline]
pub(crate) fn scan_number(b: &[u8], mut i: usize, point: u8) -> Option<(f64, usize)> {
    let negative = match b.get(i) {
        Some(b'-') => {
            i += 1;
            true
        }
        Some(b'+') => {
            i += 1;
            false
        }
        _ => false,
    };
    let (mut w, mut digits) = (0u64, 0u32);
    i = digit_runs(b, i, &mut w, &mut digits)?;
    let mut decimals = 0i32;
    if b.get(i) == Some(&point) {
        let after = i + 1;
        i = digit_runs(b, after, &mut w, &mut digits)?;
        decimals = (i - after) as i32;
    }
    if digits == 0 {
        return None;
    }
    let mut exponent = 0i32;
    if let Some(b'e' | b'E') = b.get(i) {
        i += 1;
        let negative_exponent = match b.get(i) {
            Some(b'-') => {
                i += 1;
                true
            }
            Some(b'+') => {
                i += 1;
                false
            }
            _ => false,
        };
        let exp_start = i;
        while let Some(&c) = b.get(i) {
            let d = c.wrapping_sub(b'0');
            if d >= 10 || exponent > 1000 {
                break;
            }
            exponent = exponent * 10 + i32::from(d);
            i += 1;
        }
        if i == exp_start {
            return None;
        }
        if negative_exponent {
            exponent = -exponent;
        }
    }
    let q = exponent - decimals;
    if w > (1u64 << 53) || !(-22..=22).contains(&q) {
        return None;
    }
    let v = if q >= 0 {
        w as f64 * POW10[q as usize]
    } else {
        w as f64 / POW10[(-q) as usize]
    };
    Some((if negative { -v } else { v }, i))
}

/// Powers of ten as integers, up to 10^8.
const POW10_U64: [u64; 9] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
];

/// Appends the digits at `b[i..]` to `w` (`digits` counts them, at most 19 so that `w`
/// cannot overflow); returns where they end.
#[inline]
fn digit_runs(b: &[u8], mut i: usize, w: &mut u64, digits: &mut u32) -> Option<usize> {
    loop {
        let (v, n) = digit_run(b, i);
        if n == 0 {
            return Some(i);
        }
        *digits += n as u32;
        if *digits > 19 {
            return None;
        }
        *w = *w * POW10_U64[n] + v;
        i += n;
        if n < 8 {
            return Some(i);
        }
    }
}

/// The value and count of the run of ASCII digits at `b[i..]`, at most 8 of them: eight
/// bytes at once (SWAR, as in Lemire's fast_float), one digit at a time near the end.
#[inline]
fn digit_run(b: &[u8], i: usize) -> (u64, usize) {
    let Some(Ok(bytes)) = b.get(i..i + 8).map(<[u8; 8]>::try_from) else {
        let (mut v, mut n) = (0u64, 0usize);
        while let Some(&c) = b.get(i + n) {
            let d = c.wrapping_sub(b'0');
            if d >= 10 || n == 8 {
                break;
            }
            v = v * 10 + u64::from(d);
            n += 1;
        }
        return (v, n);
    };
    // Byte k is a digit when its value minus '0' is below 10. Borrows and carries only move
    // towards later bytes, so every byte before the first non-digit is judged right.
    let sub = u64::from_le_bytes(bytes).wrapping_sub(0x3030_3030_3030_3030);
    let bad = (sub | sub.wrapping_add(0x7676_7676_7676_7676)) & 0x8080_8080_8080_8080;
    let n = (bad.trailing_zeros() / 8) as usize;
    if n == 0 {
        return (0, 0);
    }
    // The n digits as the last n of eight (leading zeros), then pairs, fours, eight.
    let d = sub << (8 * (8 - n));
    let d = d.wrapping_mul(10).wrapping_add(d >> 8);
    let d = ((d & 0x0000_00ff_0000_00ff).wrapping_mul(100 + (1_000_000 << 32)))
        .wrapping_add(((d >> 16) & 0x0000_00ff_0000_00ff).wrapping_mul(1 + (10_000 << 32)))
        >> 32;
    (d & 0xffff_ffff, n)
}

/// The whole field as an `f64`, or `None` when it is not one number.
#[inline]
pub(crate) fn parse_f64(b: &[u8]) -> Option<f64> {
    if let Some((v, end)) = scan_number(b, 0, b'.')
        && end == b.len()
    {
        return Some(v);
    }
    match fast_float2::parse_partial::<f64, _>(b) {
        Ok((v, n)) if n == b.len() => Some(v),
        _ => None,
    }
}

/// The number in `text` written with digits grouped by three and `sep` between the
/// groups (`25,649`, `1.234.567,5` with a decimal comma, `1'234.5`): the first group has 1
/// to 3 digits, every other exactly 3, then perhaps a fraction after the decimal mark and
/// an exponent; a sign may lead. `None` when `text` is not written so (one group alone is
/// not grouped: that is a plain number).
pub(crate) fn ungrouped(text: &[u8], sep: u8, decimal_comma: bool) -> Option<f64> {
    let t = trim(text);
    let (sign, digits) = match t.first() {
        Some(b'-') => (b"-".as_slice(), &t[1..]),
        Some(b'+') => (b"".as_slice(), &t[1..]),
        _ => (b"".as_slice(), t),
    };
    let point = if decimal_comma { b',' } else { b'.' };
    if sep == point {
        return None;
    }
    let int_end = digits
        .iter()
        .position(|&b| b != sep && !b.is_ascii_digit())
        .unwrap_or(digits.len());
    let (int, rest) = digits.split_at(int_end);
    let groups: Vec<&[u8]> = int.split(|&b| b == sep).collect();
    if groups.len() < 2
        || !(1..=3).contains(&groups[0].len())
        || groups[1..].iter().any(|g| g.len() != 3)
        || !groups.iter().all(|g| g.iter().all(u8::is_ascii_digit))
    {
        return None;
    }
    let mut plain: Vec<u8> = sign.to_vec();
    for g in &groups {
        plain.extend_from_slice(g);
    }
    match rest.first() {
        None => {}
        Some(&b) if b == point => {
            plain.push(b'.');
            plain.extend_from_slice(&rest[1..]);
        }
        Some(b'e' | b'E') => plain.extend_from_slice(rest),
        Some(_) => return None,
    }
    parse_f64(&plain).filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn c(s: &str) -> Value {
        classify(s.as_bytes(), &NumberFormat::default())
    }

    #[test]
    fn kinds_of_fields() {
        assert_eq!(c(" 1.5 "), Value::Number(1.5));
        assert_eq!(c("-2e3"), Value::Number(-2000.0));
        assert_eq!(c("+4"), Value::Number(4.0));
        assert_eq!(c(".5"), Value::Number(0.5));
        assert_eq!(c("5."), Value::Number(5.0));
        assert_eq!(c(""), Value::Missing);
        assert_eq!(c("?"), Value::Missing);
        assert_eq!(c("NaN"), Value::NaN);
        assert_eq!(c("nan"), Value::NaN);
        assert_eq!(c("inf"), Value::Infinite);
        assert_eq!(c("-Infinity"), Value::Infinite);
        assert_eq!(c("1e999"), Value::Infinite);
        assert_eq!(c("1e200"), Value::TooLarge);
        assert_eq!(c("1e150"), Value::Number(1e150));
        assert_eq!(c("x"), Value::Text);
        assert_eq!(c("1.2.3"), Value::Text);
        assert_eq!(c("1,5"), Value::Text);
        assert_eq!(c("++1"), Value::Text);
        assert_eq!(c("+-1"), Value::Text);
        assert_eq!(c("0x10"), Value::Text);
        let eu = NumberFormat {
            decimal_comma: true,
            missing: vec![b"NA".to_vec()],
        };
        assert_eq!(classify(b"1,5", &eu), Value::Number(1.5));
        assert_eq!(classify(b"-0,25e1", &eu), Value::Number(-2.5));
        assert_eq!(classify(b"1.234,5", &eu), Value::Text);
        assert_eq!(classify(b"NA", &eu), Value::Missing);
        assert!(Value::NaN.is_numeric() && Value::TooLarge.is_numeric());
        assert!(!Value::Text.is_numeric() && !Value::Missing.is_numeric());
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

        /// The fast path and fast-float2 read exactly what the standard library reads.
        #[test]
        fn parsing_agrees_with_the_standard_library(s in "[-+]?[0-9]{0,20}(\\.[0-9]{0,20})?([eE][-+]?[0-9]{1,3})?") {
            let ours = parse_f64(s.as_bytes());
            let std = s.parse::<f64>().ok();
            prop_assert_eq!(ours.map(f64::to_bits), std.map(f64::to_bits), "{}", s);
        }

        #[test]
        fn short_decimals_agree_with_the_standard_library(s in "-?[0-9]{1,8}\\.[0-9]{1,8}(e-?[0-9]{1,2})?") {
            prop_assert_eq!(parse_f64(s.as_bytes()).map(f64::to_bits), s.parse::<f64>().ok().map(f64::to_bits), "{}", s);
            let (v, end) = scan_number(s.as_bytes(), 0, b'.').unwrap_or((f64::NAN, 0));
            if end == s.len() {
                prop_assert_eq!(v.to_bits(), s.parse::<f64>().unwrap().to_bits(), "{}", s);
            }
        }

        #[test]
        fn shortest_round_trip_forms_read_back_exactly(v in any::<f64>().prop_filter("finite", |v| v.is_finite())) {
            let s = ryu::Buffer::new().format(v).to_string();
            prop_assert_eq!(parse_f64(s.as_bytes()).map(f64::to_bits), Some(v.to_bits()));
        }
    }

    #[test]
    fn special_words_agree_with_the_standard_library() {
        for s in [
            "inf", "Inf", "INFINITY", "-inf", "+inf", "nan", "NaN", "-nan", "infin", "na",
        ] {
            assert_eq!(
                parse_f64(s.as_bytes()).map(|v| (
                    v.is_nan(),
                    v.is_infinite(),
                    v.is_sign_negative() && !v.is_nan()
                )),
                s.parse::<f64>().ok().map(|v| (
                    v.is_nan(),
                    v.is_infinite(),
                    v.is_sign_negative() && !v.is_nan()
                )),
                "{s}"
            );
        }
    }

    #[test]
    fn digits_grouped_by_three_read_as_numbers() {
        assert_eq!(ungrouped(b"25,649", b',', false), Some(25649.0));
        assert_eq!(
            ungrouped(b"-1,234,567.25", b',', false),
            Some(-1_234_567.25)
        );
        assert_eq!(ungrouped(b"1.234.567,5", b'.', true), Some(1_234_567.5));
        assert_eq!(ungrouped(b"1'234.5", b'\'', false), Some(1234.5));
        assert_eq!(ungrouped(b"12 345", b' ', false), Some(12345.0));
        assert_eq!(ungrouped(b"1,234e3", b',', false), Some(1.234e6));
        for not in [
            &b"25,64"[..],
            b"1234",
            b"1,2345",
            b",123",
            b"1,,234",
            b"12,345x",
            b"1,234.5.6",
        ] {
            assert_eq!(
                ungrouped(not, b',', false),
                None,
                "{}",
                String::from_utf8_lossy(not)
            );
        }
        assert_eq!(
            ungrouped(b"1,234", b',', true),
            None,
            "the decimal mark is no separator"
        );
    }
}
