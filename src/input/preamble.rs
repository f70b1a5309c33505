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

/// How many lines at the top of a file [`settings_block`] looks through.
const SETTINGS_LINES: usize = 200;

/// A block of instrument settings above the data (`Model,DSO1022`, `Sample rate,1e6`,
/// as scopes and loggers write them): the byte offset and line count to skip, and the
/// settings' keys. Found when the first run of three numeric rows (at least two numbers
/// each) has a header of names right above it and at least two lines of
/// `key,value...` above that, each key text; `None` otherwise, for whitespace columns (a
/// title line there is a name, not a setting), and when a quoted field spans lines.
pub(super) fn settings_block(
    bytes: &[u8],
    eol: u8,
    delimiter: crate::input::Delimiter,
    format: &crate::input::NumberFormat,
) -> Option<(usize, usize, Vec<String>)> {
    use crate::input::{Value, classify};
    let sep = delimiter.byte()?;
    // Each of the first lines: its start, its fields (quotes trimmed), blank or comment.
    let mut lines: Vec<(usize, Vec<&[u8]>)> = Vec::new();
    let mut at = 0;
    for raw in bytes.split(|&b| b == eol).take(SETTINGS_LINES) {
        // A quoted field across lines cannot be judged line by line: no settings block.
        if raw.iter().filter(|&&b| b == b'"').count() % 2 == 1 {
            return None;
        }
        let fields = raw
            .split(|&b| b == sep)
            .map(|f| {
                let f = crate::input::number::trim(f);
                let f = f.strip_prefix(b"\"").unwrap_or(f);
                f.strip_suffix(b"\"").unwrap_or(f)
            })
            .collect();
        lines.push((at, fields));
        at += raw.len() + 1;
    }
    let blank = |f: &[&[u8]]| f.iter().all(|x| x.is_empty());
    let numeric = |f: &[&[u8]]| {
        let numbers = f
            .iter()
            .filter(|x| matches!(classify(x, format), Value::Number(_)))
            .count();
        let texts = f
            .iter()
            .filter(|x| matches!(classify(x, format), Value::Text))
            .count();
        numbers >= 2 && texts == 0
    };
    let data =
        (0..lines.len().saturating_sub(2)).find(|&d| (d..d + 3).all(|k| numeric(&lines[k].1)))?;
    // The data's header: names only, right above the data.
    let names_only = |f: &[&[u8]]| {
        f.iter().filter(|x| !x.is_empty()).count() >= 2
            && f.iter()
                .all(|x| !matches!(classify(x, format), Value::Number(_)))
    };
    let header = data.checked_sub(1).filter(|&h| names_only(&lines[h].1))?;
    let above: Vec<&(usize, Vec<&[u8]>)> = lines[..header]
        .iter()
        .filter(|(_, f)| !blank(f) && !f[0].starts_with(b"#"))
        .collect();
    // A setting is a text key and a value.
    let setting = |f: &[&[u8]]| {
        f.len() >= 2 && matches!(classify(f[0], format), Value::Text) && f[0].len() <= 64
    };
    if above.len() < 2 || !above.iter().all(|(_, f)| setting(f)) {
        return None;
    }
    let keys = above
        .iter()
        .map(|(_, f)| String::from_utf8_lossy(f[0]).into_owned())
        .collect();
    Some((lines[header].0, header, keys))
}

impl crate::input::Reader<'_> {
    /// The note on the title lines skipped before a titled file's data: one per line for
    /// a few, one for the whole run of them when there are more (a NIST file's prose).
    pub(super) fn announce_titles_skipped(&mut self) {
        let titles = std::mem::take(&mut self.titles_skipped);
        match titles.as_slice() {
            [] => {}
            few if few.len() <= 3 => {
                for (line, text) in few {
                    self.note(
                        *line,
                        format!("line {line} \"{text}\" is another title line: skipped"),
                    );
                }
            }
            [(first, from), .., (last, to)] => {
                self.note(
                    *first,
                    format!(
                        "lines {first} to {last}: {} more title lines (text before the data, from \"{from}\" to \"{to}\") skipped",
                        titles.len()
                    ),
                );
            }
            _ => {}
        }
    }

    /// The notes on what was skipped before the data: `--skip-rows` and a units row.
    pub(super) fn announce_preamble(&mut self, units: Option<&(usize, Vec<String>)>) {
        let (_, skipped) = self.skip;
        if !self.settings.is_empty() {
            let mut keys: Vec<&str> = self.settings.iter().take(4).map(String::as_str).collect();
            if self.settings.len() > 4 {
                keys.push("...");
            }
            self.note(
                1,
                format!(
                    "lines 1 to {skipped} are settings above the data (key, value: {}): skipped; --skip-rows N says where the data starts",
                    crate::input::shown(keys.join(", ").as_bytes())
                ),
            );
        } else if skipped > 0 {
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

    #[test]
    fn settings_are_found_above_a_header_only() {
        use crate::input::{Delimiter, NumberFormat};
        let f = NumberFormat::default();
        let scope = b"Model,DSO1022\nSample rate,1e6\nt,v\n0,1\n1,2\n2,3\n";
        let (at, lines, keys) = settings_block(scope, b'\n', Delimiter::Comma, &f).unwrap();
        assert_eq!(
            (at, lines, keys),
            (30, 2, vec!["Model".to_string(), "Sample rate".into()])
        );
        // Labelled data rows are no settings (found by a property test against the csv crate).
        let labelled = b"label,x,y\na,0,0\na,0,0\n0,0,0\n,0,0\n0,0,0\n";
        assert!(settings_block(labelled, b'\n', Delimiter::Comma, &f).is_none());
        // Nor a quoted label across lines (`",<LF>"`), which a scan of lines cuts in two.
        let quoted = b"label,x,y\na,0,0\n\",\n\",0,0\n0,0,0\n0,0,0\n";
        assert!(settings_block(quoted, b'\n', Delimiter::Comma, &f).is_none());
        // One line above a header is a title or a name, not a block of settings.
        assert!(
            settings_block(
                b"Run 4,ok\nt,v\n0,1\n1,2\n2,3\n",
                b'\n',
                Delimiter::Comma,
                &f
            )
            .is_none()
        );
        assert!(settings_block(scope, b'\n', Delimiter::Whitespace, &f).is_none());
    }
}
