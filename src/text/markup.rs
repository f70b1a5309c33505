//! The label markup: superscripts, subscripts, Greek letters and a few symbols.
//!
//! - `^{...}` and `_{...}` set what is between the braces as a superscript or subscript
//!   (one level; inside, the markup is read again, so `x^{\alpha}` works); `^c` and `_c`
//!   for one character;
//! - `\alpha` ... `\omega`, `\Gamma` ... `\Omega` and the var- forms (`\varepsilon
//!   \vartheta \varpi \varrho \varsigma \varphi`) for the Greek letters; `\pm \mp \times
//!   \cdot \div \deg \degree \ell \hbar \AA \infty \approx \sim \simeq \propto \le \leq
//!   \ge \geq \ne \neq \sqrt \partial \nabla \circ \to \rightarrow \leftarrow \Rightarrow
//!   \Leftarrow \leftrightarrow \langle \rangle \prime \ldots \perp \parallel \sum \prod
//!   \int`;
//! - `$...$` for math: Latin letters and lowercase Greek in italic (DejaVu Sans Oblique),
//!   digits, operators and the other names upright, spaces not drawn (as in TeX: `$\Delta
//!   T$` is "ΔT"), scripts as outside; a `$` without a partner is a dollar sign;
//! - `\mathrm{...}` (also `\text`, `\operatorname`) upright, `\mathit{...}` italic,
//!   `\mathbf{...}` bold (DejaVu Sans Bold); `\frac{a}{b}` set inline as `a/b` and
//!   `\sqrt{x}` as `√x`, each part in brackets when it is more than one term (`(a+b)/2`,
//!   `√(x+1)`): a label has one line;
//! - `\$ \^ \_ \\ \{ \}` for the characters themselves.
//!
//! A name ends at the first character that is not a letter, and spaces are kept: `5 \mu
//! s` is "5 μ s"; `{}` ends a name before letters: `5 \mu{}s` is "5 μs".
//!
//! Anything else stays as written: an unknown `\name` (named in a warning:
//! [`unknown_commands`]), a `^` or `_` at the end, an unclosed `{`.

/// Where a span sits.
///
/// ```
/// use splinefig::text::markup::{Level, parse_pieces};
/// let levels: Vec<Level> = parse_pieces("m^{2}_{0}").iter().map(|p| p.level).collect();
/// assert_eq!(levels, [Level::Base, Level::Super, Level::Sub]);
/// ```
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

/// A span of the markup: characters set alike.
///
/// ```
/// use splinefig::text::markup::parse_pieces;
/// let p = parse_pieces("$x$ in \\mu m");
/// assert!(p[0].italic && p[0].text == "x");
/// assert!(p.iter().any(|q| q.text.contains('μ')));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Piece {
    /// The characters (names replaced).
    pub text: String,
    /// Where they sit.
    pub level: Level,
    /// Italic (the Latin letters of `$...$`, and what `\mathit{...}` holds).
    pub italic: bool,
    /// Bold (what `\mathbf{...}` holds).
    pub bold: bool,
}

/// The spans of `text`: its characters (names replaced) and their level, neighbours of
/// one level merged, italic or not lost (see [`parse_pieces`]).
#[cfg(test)]
pub fn parse(text: &str) -> Vec<(String, Level)> {
    let mut out: Vec<(String, Level)> = Vec::new();
    for p in parse_pieces(text) {
        match out.last_mut() {
            Some((t, l)) if *l == p.level => t.push_str(&p.text),
            _ => out.push((p.text, p.level)),
        }
    }
    out
}

/// The pieces of `text`: its characters (names replaced), their level and whether they
/// are italic, neighbours set alike merged. Linear in the length of `text`: the groups and
/// the `$` pairs are matched in one pass each.
///
/// ```
/// use splinefig::text::markup::{Level, parse_pieces};
/// let p = parse_pieces("E = mc^{2}");
/// assert_eq!((p[0].text.as_str(), p[1].text.as_str(), p[1].level), ("E = mc", "2", Level::Super));
/// ```
pub fn parse_pieces(text: &str) -> Vec<Piece> {
    parse_with_unknown(text).0
}

/// The `\names` of `text` that the markup does not know, in order, each once: they are
/// drawn as written (a backslash and the name), and worth a warning.
///
/// ```
/// use splinefig::text::markup::unknown_commands;
/// assert_eq!(unknown_commands(r"$\varepsilon$ and $\alpha$"), Vec::<String>::new());
/// assert_eq!(unknown_commands(r"$\mathcal{L}$, \foo"), ["mathcal", "foo"]);
/// ```
pub fn unknown_commands(text: &str) -> Vec<String> {
    parse_with_unknown(text).1
}

fn parse_with_unknown(text: &str) -> (Vec<Piece>, Vec<String>) {
    let Some(closes) = match_braces(text) else {
        let piece = Piece {
            text: text.to_string(),
            level: Level::Base,
            italic: false,
            bold: false,
        };
        return (vec![piece], Vec::new());
    };
    let mut state = State {
        closes,
        dollars: math_dollars(text),
        math: false,
        out: Vec::new(),
        unknown: Vec::new(),
        math_len: 0,
        face: Face::Default,
    };
    parse_into(text, 0, Level::Base, &mut state);
    let unknown = std::mem::take(&mut state.unknown);
    let mut out = state.out;
    out.retain(|p| !p.text.is_empty());
    if out.is_empty() {
        out.push(Piece {
            text: String::new(),
            level: Level::Base,
            italic: false,
            bold: false,
        });
    }
    (out, unknown)
}

/// What the parse carries along: the groups, the `$` that open or close math, whether it
/// is in math now, the pieces so far and the names it did not know.
struct State {
    closes: std::collections::HashMap<usize, usize>,
    dollars: std::collections::HashSet<usize>,
    math: bool,
    out: Vec<Piece>,
    unknown: Vec<String>,
    /// The characters set before the current math began.
    math_len: usize,
    /// The face `\mathrm`, `\mathit` or `\mathbf` asked for the group being read.
    face: Face,
}

/// The face of a `\mathrm{...}`, `\mathit{...}` or `\mathbf{...}` group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Face {
    /// Math's own: Latin letters and lowercase Greek italic in `$...$`, upright outside.
    Default,
    /// Upright, in math too (`\mathrm{max}`).
    Roman,
    /// Italic letters and digits (`\mathit{eff}`).
    Italic,
    /// Bold, upright (`\mathbf{F}`).
    Bold,
}

/// The byte offsets of the unescaped `$` that pair up (first with second, third with
/// fourth...); a last one without a partner is left out, and stays a dollar sign.
fn math_dollars(text: &str) -> std::collections::HashSet<usize> {
    let mut all = Vec::new();
    let mut escaped = false;
    for (i, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' => escaped = true,
            '$' => all.push(i),
            _ => {}
        }
    }
    if all.len() % 2 == 1 {
        all.pop();
    }
    all.into_iter().collect()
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

/// Adds `text` at `level` to `out`, merged into the last piece when it is set alike.
fn add(out: &mut Vec<Piece>, text: &str, level: Level, italic: bool, bold: bool) {
    match out.last_mut() {
        Some(p) if p.level == level && p.italic == italic && p.bold == bold => {
            p.text.push_str(text)
        }
        _ => out.push(Piece {
            text: text.to_string(),
            level,
            italic,
            bold,
        }),
    }
}

/// Adds `s` at `level`; in math, each Latin letter is italic.
fn push(state: &mut State, s: &str, level: Level) {
    let bold = state.face == Face::Bold;
    if !state.math {
        for (i, c) in s.char_indices() {
            let one = &s[i..i + c.len_utf8()];
            let italic = state.face == Face::Italic && c.is_alphanumeric();
            add(&mut state.out, one, level, italic, bold);
        }
        return;
    }
    let letters_italic = matches!(state.face, Face::Default | Face::Italic);
    // In math, as in TeX, the spaces typed are not drawn (`$\Delta T$` is "ΔT"); binary
    // operators and relations get a space on either side instead, but for a sign at the
    // start or after an operator or an opening bracket (`$-x$`, `$a = -b$`).
    for (i, c) in s.char_indices().filter(|(_, c)| *c != ' ') {
        let one = &s[i..i + c.len_utf8()];
        if math_operator(c) && state.after_operand(level) {
            add(&mut state.out, " ", level, false, bold);
            add(&mut state.out, one, level, false, bold);
            add(&mut state.out, " ", level, false, bold);
        } else {
            let italic = (letters_italic && c.is_ascii_alphabetic())
                || (state.face == Face::Italic && c.is_alphanumeric());
            add(&mut state.out, one, level, italic, bold);
        }
    }
}

/// The binary operators and relations that math spaces on either side.
fn math_operator(c: char) -> bool {
    "+-=<>±∓×·÷≤≥≈≠∼≃∝→←⇒⇐↔\u{2212}".contains(c)
}

impl State {
    /// True when the last thing set in this math, at this `level`, is an operand (a letter,
    /// digit, closing bracket...), so that an operator after it is binary, not a sign (a
    /// script's first character is a sign: `x^{-2}`).
    fn after_operand(&self, level: Level) -> bool {
        let Some(p) = self.out.iter().rev().find(|p| !p.text.trim().is_empty()) else {
            return false;
        };
        let last = p.text.chars().rev().find(|c| *c != ' ');
        let operand = last.is_some_and(|c| !math_operator(c) && !"([{⟨".contains(c));
        self.math_started()
            && match (p.level, level) {
                // A script just ended: it belongs to the operand before the operator.
                (Level::Super | Level::Sub, Level::Base) => true,
                (a, b) if a == b => operand,
                // A script's first character.
                _ => false,
            }
    }

    /// True once something was set inside the current math (`$` opened it).
    fn math_started(&self) -> bool {
        self.math_len
            < self
                .out
                .iter()
                .map(|p| p.text.chars().count())
                .sum::<usize>()
    }
}

/// True for the lowercase Greek letters (TeX sets them italic in math).
fn lowercase_greek(c: char) -> bool {
    ('\u{3b1}'..='\u{3c9}').contains(&c) || matches!(c, 'ϑ' | 'ϖ' | 'ϱ' | 'ϕ' | 'ϵ')
}

/// Adds a name's symbol: upright, in math too, but for the lowercase Greek letters, which
/// math sets italic as TeX does.
fn push_symbol(state: &mut State, s: &str, level: Level) {
    let italic_face = match state.face {
        Face::Default => state.math,
        Face::Italic => true,
        Face::Roman | Face::Bold => false,
    };
    if italic_face && s.chars().all(lowercase_greek) {
        add(&mut state.out, s, level, true, false);
        return;
    }
    let math = std::mem::replace(&mut state.math, false);
    push(state, s, level);
    state.math = math;
}

/// Parses `text`, which starts at byte `base` of the whole text that `state` describes.
fn parse_into(text: &str, base: usize, level: Level, state: &mut State) {
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        let after = &rest[c.len_utf8()..];
        let at = base + text.len() - rest.len();
        match c {
            '$' if state.dollars.contains(&at) => {
                state.math = !state.math;
                state.math_len = state.out.iter().map(|p| p.text.chars().count()).sum();
                rest = after;
            }
            '\\' => {
                let name: String = after
                    .chars()
                    .take_while(char::is_ascii_alphabetic)
                    .collect();
                if name.is_empty() {
                    // An escaped character.
                    match after.chars().next() {
                        Some(e @ ('$' | '^' | '_' | '\\' | '{' | '}')) => {
                            push_symbol(state, &e.to_string(), level);
                            rest = &after[e.len_utf8()..];
                        }
                        _ => {
                            push(state, "\\", level);
                            rest = after;
                        }
                    }
                } else if let Some(used) =
                    construction(&name, after, base + text.len() - after.len(), level, state)
                {
                    rest = &after[used..];
                } else if let Some(symbol) = symbol(&name) {
                    push_symbol(state, symbol, level);
                    rest = &after[name.len()..];
                    // `{}` ends a name before letters: `\mu{}m`.
                    rest = rest.strip_prefix("{}").unwrap_or(rest);
                } else {
                    if !state.unknown.contains(&name) {
                        state.unknown.push(name.clone());
                    }
                    push(state, "\\", level);
                    rest = after;
                }
            }
            '^' | '_' if level == Level::Base => {
                let to = if c == '^' { Level::Super } else { Level::Sub };
                if let Some(inner) = after.strip_prefix('{') {
                    let brace = base + text.len() - after.len();
                    match state.closes.get(&brace).copied() {
                        Some(close) => {
                            let end = close - (brace + 1);
                            parse_into(&inner[..end], brace + 1, to, state);
                            rest = &inner[end + 1..];
                        }
                        None => {
                            push(state, &c.to_string(), level);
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
                            push_symbol(state, symbol, to);
                            rest = &after[1 + name.len()..];
                            continue;
                        }
                    }
                    if n == '$' && state.dollars.contains(&(at + 1)) {
                        // `^$`: the `$` is math's, not a script.
                        push(state, &c.to_string(), level);
                        rest = after;
                        continue;
                    }
                    push(state, &n.to_string(), to);
                    rest = &after[n.len_utf8()..];
                } else {
                    push(state, &c.to_string(), level);
                    rest = after;
                }
            }
            c => {
                push(state, &c.to_string(), level);
                rest = after;
            }
        }
    }
}

/// The group `{...}` that starts `text` (at byte `at` of the whole text): its inside and
/// the bytes it takes, braces included.
fn group<'t>(text: &'t str, at: usize, state: &State) -> Option<(&'t str, usize, usize)> {
    text.strip_prefix('{')?;
    let close = *state.closes.get(&at)?;
    let end = close - at;
    Some((&text[1..end], at + 1, end + 1))
}

/// True when a group's text is more than one term: it gets brackets in `a/b` and `√(...)`.
fn compound(inner: &str) -> bool {
    let plain = inner.trim();
    plain.chars().count() > 1
        && plain
            .chars()
            .any(|c| c == ' ' || c == '\\' || math_operator(c) || "+-/*^_".contains(c))
}

/// The constructions `\mathrm{..}`, `\mathit{..}`, `\mathbf{..}`, `\frac{a}{b}` and
/// `\sqrt{x}`, their name just read and `after` the text that follows it (at byte `at`):
/// the bytes of `after` they took, or `None` when `name` is none of them or its groups are
/// missing (then it is an unknown name, or `\sqrt`'s symbol). A fraction is set inline as
/// `a/b`, and a root as `√x`, each part in brackets when it is more than one term
/// (`(a+b)/c`, `√(x+1)`): labels have one line.
fn construction(
    name: &str,
    after: &str,
    at: usize,
    level: Level,
    state: &mut State,
) -> Option<usize> {
    let rest = &after[name.len()..];
    let at = at + name.len();
    let face = match name {
        "mathrm" | "text" | "textrm" | "operatorname" => Some(Face::Roman),
        "mathit" | "textit" => Some(Face::Italic),
        "mathbf" | "textbf" | "boldsymbol" => Some(Face::Bold),
        _ => None,
    };
    if let Some(face) = face {
        let (inner, start, used) = group(rest, at, state)?;
        let outer = std::mem::replace(&mut state.face, face);
        parse_into(inner, start, level, state);
        state.face = outer;
        return Some(name.len() + used);
    }
    let bracketed = |state: &mut State, inner: &str, start: usize| {
        let wrap = compound(inner);
        if wrap {
            push_symbol(state, "(", level);
        }
        parse_into(inner, start, level, state);
        if wrap {
            push_symbol(state, ")", level);
        }
    };
    match name {
        "frac" | "tfrac" | "dfrac" => {
            let (num, nstart, nused) = group(rest, at, state)?;
            let (den, dstart, dused) = group(&rest[nused..], at + nused, state)?;
            bracketed(state, num, nstart);
            push_symbol(state, "/", level);
            bracketed(state, den, dstart);
            Some(name.len() + nused + dused)
        }
        "sqrt" => {
            let (inner, start, used) = group(rest, at, state)?;
            push_symbol(state, "√", level);
            bracketed(state, inner, start);
            Some(name.len() + used)
        }
        _ => None,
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
        "varepsilon" => "ε",
        "vartheta" => "ϑ",
        "varpi" => "ϖ",
        "varrho" => "ϱ",
        "varsigma" => "ς",
        "varphi" => "ϕ",
        "ell" => "ℓ",
        "hbar" => "ℏ",
        "AA" => "Å",
        "degree" => "°",
        "mp" => "∓",
        "div" => "÷",
        "le" => "≤",
        "ge" => "≥",
        "ne" => "≠",
        "sim" => "∼",
        "simeq" => "≃",
        "propto" => "∝",
        "to" => "→",
        "rightarrow" => "→",
        "leftarrow" => "←",
        "Rightarrow" => "⇒",
        "Leftarrow" => "⇐",
        "leftrightarrow" => "↔",
        "langle" => "⟨",
        "rangle" => "⟩",
        "prime" => "′",
        "ldots" => "…",
        "perp" => "⊥",
        "parallel" => "∥",
        "sum" => "∑",
        "prod" => "∏",
        "int" => "∫",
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

    fn math(s: &str) -> Vec<(String, Level, bool)> {
        parse_pieces(s)
            .into_iter()
            .map(|p| (p.text, p.level, p.italic))
            .collect()
    }

    #[test]
    fn math_sets_latin_letters_italic_and_the_rest_upright() {
        let m = |items: &[(&str, Level, bool)]| -> Vec<(String, Level, bool)> {
            items
                .iter()
                .map(|(s, l, i)| (s.to_string(), *l, *i))
                .collect()
        };
        assert_eq!(
            math("$x$ (m)"),
            m(&[("x", Base, true), (" (m)", Base, false)])
        );
        assert_eq!(
            math("$2x + y_i^2$"),
            m(&[
                ("2", Base, false),
                ("x", Base, true),
                (" + ", Base, false),
                ("y", Base, true),
                ("i", Sub, true),
                ("2", Super, false),
            ])
        );
        assert_eq!(
            math("$x_{max}$"),
            m(&[("x", Base, true), ("max", Sub, true)])
        );
        // Names stay upright, in math too; outside math nothing is italic.
        // Lowercase Greek is italic, as in TeX, and the spaces typed are not drawn.
        assert_eq!(math("$\\alpha t$"), m(&[("αt", Base, true)]));
        assert_eq!(
            math("$\\Delta T$"),
            m(&[("Δ", Base, false), ("T", Base, true)])
        );
        assert_eq!(
            math("$a = -b$"),
            m(&[("a", Base, true), (" = -", Base, false), ("b", Base, true)])
        );
        assert_eq!(math("x y"), m(&[("x y", Base, false)]));
        // `\$` is a dollar, and so is a `$` without a partner.
        assert_eq!(math("\\$5"), m(&[("$5", Base, false)]));
        assert_eq!(math("costs $5"), m(&[("costs $5", Base, false)]));
        assert_eq!(
            math("$a$ and $5"),
            m(&[("a", Base, true), (" and $5", Base, false)])
        );
        assert_eq!(math("$$"), m(&[("", Base, false)]));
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
