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

/// The whole field as an `f64`, or `None` when it is not one number.
#[inline]
pub(crate) fn parse_f64(b: &[u8]) -> Option<f64> {
    match fast_float2::parse_partial::<f64, _>(b) {
        Ok((v, n)) if n == b.len() => Some(v),
        _ => None,
    }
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

        /// fast-float2 reads exactly what the standard library reads.
        #[test]
        fn parsing_agrees_with_the_standard_library(s in "[-+]?[0-9]{0,20}(\\.[0-9]{0,20})?([eE][-+]?[0-9]{1,4})?") {
            let ours = parse_f64(s.as_bytes());
            let std = s.parse::<f64>().ok();
            prop_assert_eq!(ours.map(f64::to_bits), std.map(f64::to_bits), "{}", s);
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
}
