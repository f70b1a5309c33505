//! Number formatting shared by tables, labels and messages: significant digits without
//! trailing zeros, and shortest round-trip text for option values.

/// Formats a number to 10 significant digits without trailing zeros, switching to
/// exponent form outside 1e-4 ..= 1e15.
pub(crate) fn fmt_sig(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-4..1e15).contains(&a) {
        let s = format!("{v:.9e}");
        let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = trim_zeros(mantissa);
        return format!("{mantissa}e{exp}");
    }
    let digits = 10 - 1 - a.log10().floor() as i32;
    let s = format!("{v:.*}", digits.max(0) as usize);
    let s = trim_zeros(&s);
    if s == "-0" { "0".into() } else { s }
}

/// A number as a message shows it: plain for ordinary sizes, else in exponent form (never
/// the 300 zeros of `1e-300` written out), at most 17 significant digits.
pub(crate) fn fmt_num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Like [`fmt_sig`] with 6 significant digits (labels on figures).
pub(crate) fn fmt_sig6(v: f64) -> String {
    let s = fmt_sig(v);
    match s.parse::<f64>() {
        Ok(x) if x != 0.0 && (1e-4..1e15).contains(&x.abs()) => {
            let digits = (6 - 1 - x.abs().log10().floor() as i32).max(0) as usize;
            trim_zeros(&format!("{x:.digits$}"))
        }
        _ => s,
    }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_tables_have_ten_significant_digits() {
        assert_eq!(fmt_sig(274.34571428571), "274.3457143");
        assert_eq!(fmt_sig(2041.68), "2041.68");
        assert_eq!(fmt_sig(0.0), "0");
        assert_eq!(fmt_sig(-1e-9), "-1e-9");
        assert_eq!(fmt_sig(1234567.891234), "1234567.891");
        assert_eq!(fmt_sig(2.5e20), "2.5e20");
        assert_eq!(fmt_sig(-0.00012), "-0.00012");
    }
}
