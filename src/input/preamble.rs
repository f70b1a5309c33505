//! What comes before the data: lines a user skips (`--skip-rows`) and a units row under
//! the header.

use crate::error::{Error, Result};
use crate::input::Layout;

/// The byte offset after the first `n` lines of `bytes` and `n`; an error when the file
/// has fewer lines than that (nothing would be left to read).
pub(super) fn skip_lines(
    bytes: &[u8],
    eol: u8,
    n: usize,
    source_name: &str,
) -> Result<(usize, usize)> {
    if n == 0 {
        return Ok((0, 0));
    }
    match memchr::memchr_iter(eol, bytes).nth(n - 1) {
        Some(end) if end + 1 < bytes.len() => Ok((end + 1, n)),
        _ => {
            let lines = memchr::memchr_iter(eol, bytes).count()
                + usize::from(bytes.last().is_some_and(|&b| b != eol));
            Err(Error::InvalidOption(format!(
                "--skip-rows {n} skips the whole of {source_name}: it has {lines} line{}",
                if lines == 1 { "" } else { "s" }
            )))
        }
    }
}

/// A unit as written in a units row, without its brackets: `[s]`, `(s)` and `s` give `s`.
pub(super) fn bare_unit(text: &str) -> &str {
    let t = text.trim();
    t.strip_prefix('[')
        .and_then(|u| u.strip_suffix(']'))
        .or_else(|| t.strip_prefix('(').and_then(|u| u.strip_suffix(')')))
        .unwrap_or(t)
        .trim()
}

/// True when `text` can be a unit: short, not a number, no sentence.
pub(super) fn looks_like_unit(text: &str) -> bool {
    let t = text.trim();
    !t.is_empty()
        && t.chars().count() <= 16
        && t.split_whitespace().count() <= 2
        && t.parse::<f64>().is_err()
}

/// The axis labels of the coordinates read, from a units row: `name (unit)`, or the
/// name alone when its unit is empty.
pub(super) fn axis_labels(
    units: Option<&(usize, Vec<String>)>,
    layout: &Layout,
    header: Option<&[String]>,
) -> [Option<String>; 3] {
    let mut out: [Option<String>; 3] = Default::default();
    let (Some((_, units)), Some(header)) = (units, header) else {
        return out;
    };
    for (k, &c) in layout.coords.iter().enumerate().take(3) {
        let name = header.get(c).map(|n| n.trim()).filter(|n| !n.is_empty());
        let unit = units.get(c).map(|u| bare_unit(u)).filter(|u| !u.is_empty());
        out[k] = match (name, unit) {
            (Some(n), Some(u)) => Some(format!("{n} ({u})")),
            (Some(n), None) => Some(n.to_string()),
            (None, Some(u)) => Some(format!("({u})")),
            (None, None) => None,
        };
    }
    out
}

impl crate::input::Reader<'_> {
    /// The notes on what was skipped before the data: `--skip-rows` and a units row.
    pub(super) fn announce_preamble(&mut self, units: Option<&(usize, Vec<String>)>) {
        let (_, skipped) = self.skip;
        if skipped > 0 {
            let lines = if skipped == 1 {
                "line 1".to_string()
            } else {
                format!("lines 1 to {skipped}")
            };
            self.note(1, format!("--skip-rows {skipped}: {lines} skipped"));
        }
        if let Some((line, units)) = units {
            let shown: Vec<&str> = units
                .iter()
                .map(|u| u.as_str())
                .filter(|u| !u.is_empty())
                .collect();
            self.note(
                *line,
                format!(
                    "line {line} is a units row ({}): skipped, its units kept for the axis labels",
                    crate::input::shown(shown.join(", ").as_bytes())
                ),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skipped_lines_end_where_the_next_begins() {
        assert_eq!(skip_lines(b"a\nb\n1 2\n", b'\n', 2, "f").unwrap(), (4, 2));
        assert_eq!(skip_lines(b"a\n1 2\n", b'\n', 0, "f").unwrap(), (0, 0));
        let e = skip_lines(b"a\nb\n", b'\n', 2, "f")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("--skip-rows 2 skips the whole of f: it has 2 lines"),
            "{e}"
        );
    }

    #[test]
    fn units_lose_their_brackets() {
        assert_eq!(bare_unit("[s]"), "s");
        assert_eq!(bare_unit(" (V) "), "V");
        assert_eq!(bare_unit("Volt"), "Volt");
        assert!(looks_like_unit("m/s^2") && looks_like_unit("deg C"));
        assert!(
            !looks_like_unit("12")
                && !looks_like_unit("")
                && !looks_like_unit("the value measured here")
        );
    }
}
