//! The minus sign U+2212 where a hyphen is a minus: in numbers and tick labels, and
//! before a digit in a raised or lowered group.

/// A number's or a tick label's text with the minus sign U+2212 for every hyphen that is a
/// minus: at the start or after a character that is not a digit (`-0.5`, `1e-6`, `(3, -2)`),
/// before a digit or a decimal point. A hyphen between digits is a date's separator
/// (`2026-06-01`, ISO 8601) and stays ASCII, so a PDF or SVG search for the date finds it.
///
/// ```
/// use splinefig::text::minus_signs;
/// assert_eq!(minus_signs("-0.5"), "\u{2212}0.5");
/// assert_eq!(minus_signs("×1e-6"), "×1e\u{2212}6");
/// assert_eq!(minus_signs("2026-06-01"), "2026-06-01");
/// assert_eq!(minus_signs("(3, -2)"), "(3, \u{2212}2)");
/// ```
pub fn minus_signs(text: &str) -> String {
    replace_minus(text, true)
}

/// `text` with each hyphen that stands before a digit or a decimal point as U+2212 (a
/// script's text: `m s^{-2}`).
pub(super) fn script_minus(text: &str) -> String {
    replace_minus(text, false)
}

/// The hyphens before a digit or a decimal point as U+2212; with `keep_dates`, not those
/// right after a digit (a date's separators).
fn replace_minus(text: &str, keep_dates: bool) -> String {
    let chars: Vec<char> = text.chars().collect();
    chars
        .iter()
        .enumerate()
        .map(|(i, &c)| {
            let next = chars.get(i + 1).copied().unwrap_or(' ');
            let after_digit = keep_dates && i > 0 && chars[i - 1].is_ascii_digit();
            if c == '-' && !after_digit && (next.is_ascii_digit() || next == '.') {
                '\u{2212}'
            } else {
                c
            }
        })
        .collect()
}
