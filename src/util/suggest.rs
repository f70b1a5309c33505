//! "Did you mean": the closest of a few known words to one mistyped, as clap suggests
//! flags.

/// The candidate most like `word` (Jaro-Winkler similarity, at least 0.8: clap's own
/// threshold), or `None` when none is close. Ties go to the first candidate.
pub(crate) fn closest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let mut best: Option<(&'a str, f64)> = None;
    for c in candidates {
        let score = strsim::jaro_winkler(word, c);
        if score >= 0.8 && best.is_none_or(|(_, s)| score > s) {
            best = Some((c, score));
        }
    }
    best.map(|(c, _)| c)
}

/// `" (did you mean `NAME`?)"` for the closest candidate, else nothing.
pub(crate) fn hint<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    closest(word, candidates).map_or_else(String::new, |c| format!(" (did you mean `{c}`?)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_misses_find_their_word_and_strangers_nothing() {
        let keys = ["width", "height", "marker-size", "marker"];
        assert_eq!(closest("widht", keys), Some("width"));
        assert_eq!(closest("marker-szie", keys), Some("marker-size"));
        assert_eq!(closest("hieght", keys), Some("height"));
        assert_eq!(closest("colour", keys), None);
        assert_eq!(hint("widht", keys), " (did you mean `width`?)");
        assert_eq!(hint("zzz", keys), "");
    }
}
