//! The reader (and the fit after it) never panics, whatever the bytes.
//! Longer runs: the cargo-fuzz target in tests/fuzz (see README).

use proptest::prelude::*;
use splinefig::{FitOptions, ReadOptions, fit::fit_point_file, input::Delimiter, parse_points};

const VALID: &str =
    "x,y\n2041.68,1575.59\n2830.84,2298.99 # c\n\n3685.07,1900.71\n4191.15,1353.67\n";

fn exercise(bytes: &[u8]) {
    for (t_column, three_d, delimiter) in [
        (false, false, None),
        (true, false, None),
        (false, true, Some(Delimiter::Comma)),
        (false, false, Some(Delimiter::Tab)),
    ] {
        let opts = ReadOptions {
            t_column,
            three_d,
            delimiter,
            label_column: Some(splinefig::input::ColumnRef::Index(1)),
            missing: vec!["NA".into()],
            ..ReadOptions::default()
        };
        if let Ok(file) = parse_points(bytes, "fuzz", &opts) {
            for curve in &file.curves {
                assert_eq!(curve.points.len(), curve.lines.len());
            }
            let _ = fit_point_file(&file, FitOptions::default());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        exercise(&bytes);
    }

    #[test]
    fn mutated_valid_files_never_panic(
        edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..3), 1..12)
    ) {
        let mut bytes = VALID.as_bytes().to_vec();
        for (at, byte, kind) in edits {
            if bytes.is_empty() { bytes.push(byte); continue; }
            let i = at.index(bytes.len());
            match kind {
                0 => bytes[i] = byte,
                1 => bytes.insert(i, byte),
                _ => { bytes.remove(i); }
            }
        }
        exercise(&bytes);
    }

    #[test]
    fn mutated_text_from_the_format_alphabet_never_panics(
        s in "[0-9eE+\\-., \t#\nxyzt\r\";?]{0,300}"
    ) {
        exercise(s.as_bytes());
    }
}
