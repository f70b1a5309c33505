//! A style file's panel sections: `[panel.2]` with the keys of the option table, the
//! options of one panel of a panel figure (`render --panels`).

use super::{Setting, check_conflicts, check_kind, every_key, option, toml_value};
use crate::error::{Error, Result};
use crate::input::shown;

/// The `[panel.N]` sections of a style file (`value` is its `panel` table): each panel's
/// number (1-based, in the panels' order) and its keys, checked as the file's own are.
pub(super) fn sections(
    text: &str,
    name: &str,
    value: &toml::Value,
) -> Result<Vec<(usize, Vec<Setting>)>> {
    let err = |line: usize, message: String| Error::Parse {
        source_name: name.to_string(),
        line,
        column: None,
        message: format!("style file: {message}"),
    };
    let Some(table) = value.as_table() else {
        return Err(err(
            header_line(text, None),
            "`panel` is the panels' sections: [panel.1], [panel.2], ... each with the keys of the option table".into(),
        ));
    };
    let mut out = Vec::new();
    for (n, keys) in table {
        let header = header_line(text, Some(n));
        let number = n.parse::<usize>().ok().filter(|&k| k >= 1).ok_or_else(|| {
            err(
                header,
                format!("[panel.{}] is not a panel: they are numbered from 1 ([panel.1], [panel.2], ...)", shown(n.as_bytes())),
            )
        })?;
        let Some(keys) = keys.as_table() else {
            return Err(err(
                header,
                format!("panel.{n} must be a section: [panel.{n}]"),
            ));
        };
        let lines = key_lines(text, header);
        let mut settings = Vec::new();
        let mut ordered: Vec<(usize, &String, &toml::Value)> = keys
            .iter()
            .map(|(k, v)| (lines.get(k.as_str()).copied().unwrap_or(header), k, v))
            .collect();
        ordered.sort_by_key(|(line, _, _)| *line);
        for (line, key, v) in ordered {
            let Some(def) =
                option(key).filter(|d| !matches!(d.name, "size" | "width" | "height" | "dpi"))
            else {
                let why = if option(key).is_some() {
                    " (a panel's size is the grid's: --size and --dpi are the whole figure's)"
                        .to_string()
                } else {
                    crate::util::suggest::hint(key, every_key().map(|d| d.name))
                };
                return Err(err(
                    line,
                    format!(
                        "[panel.{number}]: unknown key `{}`{why}",
                        shown(key.as_bytes())
                    ),
                ));
            };
            let value = toml_value(v, def.is_switch())
                .and_then(|s| check_kind(def, v).map(|()| s))
                .map_err(|m| err(line, format!("[panel.{number}] key {key}: {m}")))?;
            def.check(&value)
                .map_err(|m| err(line, format!("[panel.{number}] key {key}: {m}")))?;
            settings.push(Setting {
                name: def.name,
                value,
                origin: format!("{name}:{line}: [panel.{number}] key {key}"),
            });
        }
        check_conflicts(&settings)?;
        out.push((number, settings));
    }
    out.sort_by_key(|(n, _)| *n);
    Ok(out)
}

/// The line of the section header `[panel.N]` (or of the first `panel` header), 1-based.
fn header_line(text: &str, n: Option<&str>) -> usize {
    text.lines()
        .position(|l| {
            let l = l.trim();
            let Some(inner) = l.strip_prefix('[').and_then(|l| l.strip_suffix(']')) else {
                return false;
            };
            let inner: String = inner.chars().filter(|c| !c.is_whitespace()).collect();
            match n {
                Some(n) => inner == format!("panel.{n}") || inner == format!("panel.\"{n}\""),
                None => inner.starts_with("panel"),
            }
        })
        .map_or(1, |i| i + 1)
}

/// The lines of the keys of the section whose header is on line `header` (0: the keys
/// above every section), to the next header: one pass, keys bare or quoted before the
/// first `=`.
pub(super) fn key_lines(text: &str, header: usize) -> std::collections::HashMap<&str, usize> {
    let mut lines = std::collections::HashMap::new();
    for (i, l) in text.lines().enumerate().skip(header) {
        if l.trim_start().starts_with('[') {
            break;
        }
        if let Some((k, _)) = l.split_once('=') {
            let k = k.trim();
            let k = k
                .strip_prefix('"')
                .and_then(|k| k.strip_suffix('"'))
                .unwrap_or(k);
            lines.entry(k).or_insert(i + 1);
        }
    }
    lines
}
