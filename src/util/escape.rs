//! Text shown to people, made safe to show: one rule for every message, summary and report.
//!
//! - Control characters (a raw CR, ESC starting a terminal sequence, BEL) become Rust-style
//!   escapes (`\r`, `\u{1b}`, `\u{7}`), visible and harmless; so do the invisible
//!   characters that reorder or hide text (bidirectional overrides and isolates such as
//!   U+202E, zero-width spaces and joiners, the byte-order mark), which make a name read as
//!   another.
//! - Bytes of a file name that are not UTF-8 become `\xNN`, so two different names never
//!   look alike (a lossy `U+FFFD` would merge `\xff.png` and `\xfe.png`).
//! - [`shorten`] cuts a value echoed in a message to a given number of characters.

use std::ffi::OsStr;

/// `s` with every control character escaped (`\u{1b}`, `\r`, `\t`...).
///
/// ```
/// use splinefig::util::escape::escape_controls;
/// assert_eq!(escape_controls("a\rb\u{1b}[31m"), "a\\rb\\u{1b}[31m");
/// ```
pub fn escape_controls(s: &str) -> String {
    if !s.chars().any(hidden) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if hidden(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// True for a character shown escaped: a control character, or an invisible one that
/// changes how the text around it reads (bidirectional marks, overrides and isolates,
/// zero-width characters, the byte-order mark).
fn hidden(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061C}' | '\u{200B}'..='\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2060}'..='\u{2069}' | '\u{FEFF}'
        )
}

/// A file name (or path) as text: UTF-8 parts as [`escape_controls`] shows them, other bytes
/// as `\xNN`.
///
/// ```
/// use splinefig::util::escape::escape_os;
/// assert_eq!(escape_os(std::ffi::OsStr::new("plot.png")), "plot.png");
/// ```
pub fn escape_os(name: &OsStr) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let mut out = String::new();
        for chunk in name.as_bytes().utf8_chunks() {
            out.push_str(&escape_controls(chunk.valid()));
            for b in chunk.invalid() {
                out.push_str(&format!("\\x{b:02x}"));
            }
        }
        out
    }
    #[cfg(not(unix))]
    {
        escape_controls(&name.to_string_lossy())
    }
}

/// `s` cut to `max` characters, `...` marking the cut, then escaped: for values echoed in
/// messages (a 100 KB argument is not repeated whole).
///
/// ```
/// use splinefig::util::escape::shorten;
/// assert_eq!(shorten("abcdef", 3), "abc...");
/// ```
pub fn shorten(s: &str, max: usize) -> String {
    let cut = if s.chars().count() > max {
        let mut t: String = s.chars().take(max).collect();
        t.push_str("...");
        t
    } else {
        s.to_string()
    };
    escape_controls(&cut)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controls_and_bad_bytes_are_visible_and_distinct() {
        assert_eq!(escape_controls("a\u{1b}]0;x\u{7}b"), "a\\u{1b}]0;x\\u{7}b");
        assert_eq!(escape_controls("plain é"), "plain é");
        // A right-to-left override makes "gnp.exe" read as "exe.png": shown escaped.
        assert_eq!(escape_controls("a\u{202e}gnp.exe"), "a\\u{202e}gnp.exe");
        assert_eq!(
            escape_controls("x\u{200b}y\u{feff}"),
            "x\\u{200b}y\\u{feff}"
        );
        #[cfg(unix)]
        {
            use std::os::unix::ffi::OsStrExt;
            let a = escape_os(OsStr::from_bytes(b"\xff.png"));
            let b = escape_os(OsStr::from_bytes(b"\xfe.png"));
            assert_eq!(a, "\\xff.png");
            assert_ne!(a, b);
        }
        assert_eq!(shorten("abcdef", 3), "abc...");
        assert_eq!(shorten("a\nb", 10), "a\\nb");
    }
}
