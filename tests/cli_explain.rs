//! The `explain` command: the article's worked calculation for any point file.

use crate::common::*;

#[test]
fn explains_the_article_example_in_text() {
    let out = ok(&run(&["explain", "examples/seed.csv"]));
    // The article's figures, exactly as printed there.
    for figure in [
        "390.42",
        "-2088.9",
        "1151.46",
        "-1102.44",
        "-6730.08",
        "-892.56",
        "5052.66",
        "3558.18",
        "3.75",
        "3.733333333",
        "-2186.505",
        "1734.528",
        "789.96",
        "4842.004",
    ] {
        assert!(out.contains(figure), "missing the article's {figure}");
    }
    assert!(out.contains("solves only the first"));
    insta::assert_snapshot!("explain_seed_text", out);
}

#[test]
fn explains_the_article_example_in_markdown() {
    let out = ok(&run(&[
        "explain",
        "examples/seed.csv",
        "--format",
        "markdown",
        "--coord",
        "x",
    ]));
    assert!(out.contains("| row | S''_1 | S''_2 | S''_3 | S''_4 | right side |"));
    assert!(out.contains("$$"));
    insta::assert_snapshot!("explain_seed_markdown", out);
}

#[test]
fn explains_chord_length_and_periodic_fits() {
    let chord = ok(&run(&[
        "explain",
        "tests/data/uneven.csv",
        "--param",
        "chord",
        "--coord",
        "y",
    ]));
    assert!(!chord.contains("solves only the first"));
    insta::assert_snapshot!("explain_uneven_chord", chord);
    let periodic = ok(&run(&[
        "explain",
        "tests/data/pentagon.csv",
        "--closed",
        "--per-segment",
        "2",
    ]));
    assert!(periodic.contains("Sherman-Morrison"));
    insta::assert_snapshot!("explain_pentagon_periodic", periodic);
}

/// Every S'' the explanation prints after back substitution equals the fit's JSON value
/// (to the 10 significant digits printed).
#[test]
fn printed_second_derivatives_equal_the_fit() {
    for args in [
        vec!["examples/seed.csv"],
        vec![
            "tests/data/uneven.csv",
            "--param",
            "centripetal",
            "--bc",
            "not-a-knot",
        ],
        vec!["tests/data/pentagon.csv", "--closed", "--param", "chord"],
        vec![
            "tests/data/uneven.csv",
            "--bc",
            "clamped",
            "--start-tangent",
            "1,0",
            "--end-tangent",
            "0,1",
        ],
    ] {
        let mut e = vec!["explain"];
        e.extend(&args);
        e.extend(["--coord", "x"]);
        let text = ok(&run(&e));
        let mut f = vec!["fit"];
        f.extend(&args);
        f.extend(["--format", "json"]);
        let json: serde_json::Value = serde_json::from_str(&ok(&run(&f))).unwrap();
        let second: Vec<f64> = json["curves"][0]["second_derivatives"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v[0].as_f64().unwrap())
            .collect();
        let mut checked = 0;
        for line in text.lines() {
            let cells: Vec<&str> = line.split_whitespace().collect();
            // Back-substitution rows: "S''_n value" (periodic: "S''_n y z value").
            let index = cells
                .first()
                .and_then(|c| c.strip_prefix("S''_"))
                .and_then(|n| n.parse::<usize>().ok());
            if let (Some(n), true) = (index, cells.len() >= 2) {
                let v: f64 = cells.last().unwrap().parse().unwrap();
                let want = second[n];
                assert!(
                    (v - want).abs() <= 1e-9 * want.abs().max(1e-12),
                    "{args:?}: S''_{n} {v} vs {want}"
                );
                checked += 1;
            }
        }
        assert!(checked >= 3, "{args:?}: only {checked} values checked");
    }
}

#[test]
fn large_systems_print_their_first_and_last_rows() {
    let dir = tempfile::tempdir().unwrap();
    let pts: String = (0..40)
        .map(|i| format!("{} {}\n", i, (i as f64 * 0.7).sin()))
        .collect();
    std::fs::write(dir.path().join("many.txt"), pts).unwrap();
    let out = ok(&run_in(
        dir.path(),
        &["explain", "many.txt", "--coord", "y"],
        None,
    ));
    assert!(out.contains("a 38 x 38 system: its first and last three rows"));
    assert!(out.contains("..."));
}
