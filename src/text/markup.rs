//! The label markup: superscripts, subscripts, Greek letters and a few symbols.
//!
//! - `^{...}` and `_{...}` set what is between the braces as a superscript or subscript
//!   (one level; inside, the markup is read again, so `x^{\alpha}` works); `^c` and `_c`
//!   for one character;
//! - `\alpha` ... `\omega` and `\Gamma` ... `\Omega` for the Greek letters, `\mu \Delta \pm
//!   \times \cdot \deg` and `\infty \approx \leq \geq \neq \sqrt \partial \nabla \circ`;
//! - `\$ \^ \_ \\ \{ \}` for the characters themselves.
//!
//! A name ends at the first character that is not a letter, and spaces are kept: `5 \mu
//! s` is "5 μ s"; `{}` ends a name before letters: `5 \mu{}s` is "5 μs".
//!
//! Anything else stays as written: an unknown `\name`, a `^` or `_` at the end, an
//! unclosed `{`.

/// Where a span sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// On the baseline.
    Base,
    /// Raised and smaller.
    Super,
    /// Lowered and smaller.
    Sub,
}

/// Deepest nesting of `{...}` groups read as markup; a text nested deeper is drawn
/// literally, as written.
pub const MAX_NESTING: usize = 16;

/// The spans of `text`: its characters (names replaced) and their level, neighbours of
/// one level merged. Linear in the length of `text`: the groups are matched in one pass.
pub fn parse(text: &str) -> Vec<(String, Level)> {
    let Some(closes) = match_braces(text) else {
        return vec![(text.to_string(), Level::Base)];
    };
    let mut out: Vec<(String, Level)> = Vec::new();
    parse_into(text, 0, Level::Base, &closes, &mut out);
    out.retain(|(s, _)| !s.is_empty());
    if out.is_empty() {
        out.push((String::new(), Level::Base));
    }
    out
}

/// For each `{` of `text` (byte offset) the offset of the `}` that closes it (escapes
/// skipped), or `None` when groups nest deeper than [`MAX_NESTING`].
fn match_braces(text: &str) -> Option<std::collections::HashMap<usize, usize>> {
    let mut closes = std::collections::HashMap::new();
    let mut open: Vec<usize> = Vec::new();
    let mut escaped = false;
    for (i, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '{' => {
                open.push(i);
                if open.len() > MAX_NESTING {
                    return None;
                }
            }
            '}' => {
                if let Some(o) = open.pop() {
                    closes.insert(o, i);
                }
            }
            _ => {}
        }
    }
    Some(closes)
}

fn push(out: &mut Vec<(String, Level)>, s: &str, level: Level) {
    match out.last_mut() {
        Some((t, l)) if *l == level => t.push_str(s),
        _ => out.push((s.to_string(), level)),
    }
}

/// Parses `text`, which starts at byte `base` of the whole text that `closes` describes.
fn parse_into(
    text: &str,
    base: usize,
    level: Level,
    closes: &std::collections::HashMap<usize, usize>,
    out: &mut Vec<(String, Level)>,
) {
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        let after = &rest[c.len_utf8()..];
        match c {
            '\\' => {
                let name: String = after
                    .chars()
                    .take_while(char::is_ascii_alphabetic)
                    .collect();
                if name.is_empty() {
                    // An escaped character.
                    match after.chars().next() {
                        Some(e @ ('$' | '^' | '_' | '\\' | '{' | '}')) => {
                            push(out, &e.to_string(), level);
                            rest = &after[e.len_utf8()..];
                        }
                        _ => {
                            push(out, "\\", level);
                            rest = after;
                        }
                    }
                } else if let Some(symbol) = symbol(&name) {
                    push(out, symbol, level);
                    rest = &after[name.len()..];
                    // `{}` ends a name before letters: `\mu{}m`.
                    rest = rest.strip_prefix("{}").unwrap_or(rest);
                } else {
                    push(out, "\\", level);
                    rest = after;
                }
            }
            '^' | '_' if level == Level::Base => {
                let to = if c == '^' { Level::Super } else { Level::Sub };
                if let Some(inner) = after.strip_prefix('{') {
                    let brace = base + text.len() - after.len();
                    match closes.get(&brace) {
                        Some(&close) => {
                            let end = close - (brace + 1);
                            parse_into(&inner[..end], brace + 1, to, closes, out);
                            rest = &inner[end + 1..];
                        }
                        None => {
                            push(out, &c.to_string(), level);
                            rest = after;
                        }
                    }
                } else if let Some(n) = after.chars().next() {
                    if n == '\\' {
                        // `^\alpha`: the one symbol.
                        let name: String = after[1..]
                            .chars()
                            .take_while(char::is_ascii_alphabetic)
                            .collect();
                        if let Some(symbol) = symbol(&name) {
                            push(out, symbol, to);
                            rest = &after[1 + name.len()..];
                            continue;
                        }
                    }
                    push(out, &n.to_string(), to);
                    rest = &after[n.len_utf8()..];
                } else {
                    push(out, &c.to_string(), level);
                    rest = after;
                }
            }
            c => {
                push(out, &c.to_string(), level);
                rest = after;
            }
        }
    }
}

/// The character of `\name`.
fn symbol(name: &str) -> Option<&'static str> {
    Some(match name {
        "alpha" => "α",
        "beta" => "β",
        "gamma" => "γ",
        "delta" => "δ",
        "epsilon" => "ε",
        "zeta" => "ζ",
        "eta" => "η",
        "theta" => "θ",
        "iota" => "ι",
        "kappa" => "κ",
        "lambda" => "λ",
        "mu" => "μ",
        "nu" => "ν",
        "xi" => "ξ",
        "omicron" => "ο",
        "pi" => "π",
        "rho" => "ρ",
        "sigma" => "σ",
        "tau" => "τ",
        "upsilon" => "υ",
        "phi" => "φ",
        "chi" => "χ",
        "psi" => "ψ",
        "omega" => "ω",
        "Gamma" => "Γ",
        "Delta" => "Δ",
        "Theta" => "Θ",
        "Lambda" => "Λ",
        "Xi" => "Ξ",
        "Pi" => "Π",
        "Sigma" => "Σ",
        "Upsilon" => "Υ",
        "Phi" => "Φ",
        "Psi" => "Ψ",
        "Omega" => "Ω",
        "pm" => "±",
        "times" => "×",
        "cdot" => "·",
        "deg" => "°",
        "infty" => "∞",
        "approx" => "≈",
        "leq" => "≤",
        "geq" => "≥",
        "neq" => "≠",
        "sqrt" => "√",
        "partial" => "∂",
        "nabla" => "∇",
        "circ" => "∘",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use Level::*;

    fn spans(s: &str) -> Vec<(String, Level)> {
        parse(s)
    }

    fn v(items: &[(&str, Level)]) -> Vec<(String, Level)> {
        items.iter().map(|(s, l)| (s.to_string(), *l)).collect()
    }

    #[test]
    fn scripts_groups_and_single_characters() {
        assert_eq!(spans("x^2"), v(&[("x", Base), ("2", Super)]));
        assert_eq!(
            spans("x_i + 1"),
            v(&[("x", Base), ("i", Sub), (" + 1", Base)])
        );
        assert_eq!(spans("e^{-t/2}"), v(&[("e", Base), ("-t/2", Super)]));
        assert_eq!(spans("v_{max}"), v(&[("v", Base), ("max", Sub)]));
        assert_eq!(spans("m s^{-2}"), v(&[("m s", Base), ("-2", Super)]));
        assert_eq!(spans("x^\\alpha"), v(&[("x", Base), ("α", Super)]));
        assert_eq!(spans("x^{\\alpha}"), v(&[("x", Base), ("α", Super)]));
    }

    #[test]
    fn deep_nesting_is_literal_and_long_markup_is_linear() {
        let deep = format!(
            "x{}1{}",
            "^{".repeat(MAX_NESTING + 1),
            "}".repeat(MAX_NESTING + 1)
        );
        assert_eq!(spans(&deep), v(&[(deep.as_str(), Level::Base)]));
        let ok = format!("x^{{{}1{}}}", "{".repeat(3), "}".repeat(3));
        assert_eq!(
            spans(&ok),
            v(&[("x", Level::Base), ("{{{1}}}", Level::Super)])
        );
        // 100 000 unclosed groups: one pass, not one scan per group.
        let start = std::time::Instant::now();
        let many = "^{".repeat(100_000);
        assert_eq!(spans(&many).len(), 1);
        let groups = "^{a}b".repeat(100_000);
        assert_eq!(spans(&groups).len(), 200_000);
        assert!(start.elapsed().as_secs() < 5);
        let unclosed = "a^{b^{c".to_string();
        assert_eq!(spans(&unclosed), v(&[("a^{b^{c", Level::Base)]));
    }

    #[test]
    fn names_become_characters_and_the_rest_stays() {
        assert_eq!(spans("\\Delta t = 5 \\mu{}s"), v(&[("Δ t = 5 μs", Base)]));
        assert_eq!(spans("20 \\pm 1 \\deg{}C"), v(&[("20 ± 1 °C", Base)]));
        assert_eq!(spans("a \\times b \\cdot c"), v(&[("a × b · c", Base)]));
        assert_eq!(spans("\\$5 \\^ \\_"), v(&[("$5 ^ _", Base)]));
        assert_eq!(spans("\\foo"), v(&[("\\foo", Base)]));
        assert_eq!(spans("x^"), v(&[("x^", Base)]));
        assert_eq!(spans("x^{open"), v(&[("x^{open", Base)]));
        assert_eq!(spans("C:\\data"), v(&[("C:\\data", Base)]));
        assert_eq!(spans(""), v(&[("", Base)]));
    }
}
