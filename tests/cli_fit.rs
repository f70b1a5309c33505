//! The `fit` and `sample` commands, run as a user would.

use crate::common::*;

#[test]
fn fit_prints_the_article_style_table_for_the_seed_example() {
    let out = ok(&run(&["fit", "examples/seed.csv"]));
    insta::assert_snapshot!("fit_seed_table", out);
}

#[test]
fn fit_json_has_the_documented_shape() {
    let out = ok(&run(&["fit", "examples/seed.csv", "--format", "json"]));
    insta::assert_snapshot!("fit_seed_json", out);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let c = &v["curves"][0];
    assert_eq!(c["dimension"], 2);
    assert_eq!(c["parameterization"], "uniform");
    assert_eq!(c["boundary"], "natural");
    assert_eq!(c["closed"], false);
    assert_eq!(c["knots"].as_array().unwrap().len(), 6);
    assert_eq!(c["segments"].as_array().unwrap().len(), 5);
    let s1 = c["second_derivatives"][1][0].as_f64().unwrap();
    assert!((s1 - 281.843541).abs() < 1e-6, "{s1}");
}

#[test]
fn fit_csv_has_one_row_per_segment_and_coordinate() {
    let out = ok(&run(&["fit", "examples/seed.csv", "--format", "csv"]));
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "curve,segment,coordinate,t0,t1,a,b,c,d,dataset,block"
    );
    assert_eq!(lines.len(), 1 + 5 * 2);
    assert!(lines[1].starts_with("0,0,x,0.0,1.0,"));
    assert!(lines[1].ends_with(",0,0"));
}

#[test]
fn sample_reproduces_the_corrected_values_at_four_per_interval() {
    let out = ok(&run(&["sample", "examples/seed.csv"]));
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "curve,segment,t,x,y,dataset,block");
    assert_eq!(lines.len(), 1 + 5 * 4 + 1);
    let row = |t: &str| -> Vec<f64> {
        let l = lines
            .iter()
            .find(|l| l.split(',').nth(2) == Some(t))
            .unwrap();
        l.split(',').map(|f| f.parse().unwrap()).collect()
    };
    let r = row("0.25");
    assert!((r[3] - 2227.960487).abs() < 1e-6 && (r[4] - 1821.265736).abs() < 1e-6);
    let r = row("4.5");
    assert!((r[3] - 5172.507392).abs() < 1e-6 && (r[4] - 2054.922769).abs() < 1e-6);
    assert_eq!(r[1], 4.0);
    assert_eq!(lines[21], "0,4,5.0,5403.39,2536.84,0,0");
}

#[test]
fn sample_with_derivatives_adds_columns_and_json_works() {
    let out = ok(&run(&[
        "sample",
        "examples/seed.csv",
        "--derivatives",
        "--per-segment",
        "2",
    ]));
    assert!(out.starts_with("curve,segment,t,x,y,dx,dy,dataset,block\n"));
    assert_eq!(out.lines().count(), 1 + 5 * 2 + 1);
    let out = ok(&run(&["sample", "examples/seed.csv", "--format", "json"]));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["curves"][0]["samples"].as_array().unwrap().len(), 21);
}

#[test]
fn reads_standard_input() {
    let dir = tempfile::tempdir().unwrap();
    let o = run_in(
        dir.path(),
        &["fit", "-", "--format", "csv"],
        Some(b"0 0\n1 1\n2 0\n"),
    );
    assert!(ok(&o).lines().count() == 1 + 2 * 2);
}

#[test]
fn every_parameterization_and_end_condition_runs() {
    for param in ["uniform", "chord", "centripetal"] {
        for bc in ["natural", "not-a-knot", "periodic"] {
            let o = run(&[
                "fit",
                "examples/seed.csv",
                "--param",
                param,
                "--bc",
                bc,
                "--format",
                "json",
            ]);
            let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
            assert_eq!(v["curves"][0]["boundary"], bc);
        }
        let o = run(&[
            "fit",
            "examples/seed.csv",
            "--param",
            param,
            "--bc",
            "clamped",
            "--start-tangent",
            "1,-1",
            "--end-tangent",
            "0,1",
        ]);
        ok(&o);
    }
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "fit",
        "examples/seed.csv",
        "--closed",
        "--format",
        "json",
    ])))
    .unwrap();
    assert_eq!(v["curves"][0]["closed"], true);
    assert_eq!(v["curves"][0]["segments"].as_array().unwrap().len(), 6);
}

#[test]
fn column_parameter_uses_the_t_column() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.csv"), "t,x,y\n0,0,0\n0.5,1,1\n3,2,0\n").unwrap();
    let out = ok(&run_in(
        dir.path(),
        &["fit", "t.csv", "--param", "column", "--format", "json"],
        None,
    ));
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["curves"][0]["knots"], serde_json::json!([0.0, 0.5, 3.0]));
}

#[test]
fn three_columns_fit_three_coordinates_only_with_3d() {
    let json =
        |args: &[&str]| -> serde_json::Value { serde_json::from_str(&ok(&run(args))).unwrap() };
    // A third column of weights or error bars must not make a 3D curve.
    let v = json(&["fit", "tests/data/hull.dat", "--format", "json"]);
    assert_eq!(v["curves"][0]["dimension"], 2);
    let v = json(&["fit", "tests/data/hull.dat", "--3d", "--format", "json"]);
    assert_eq!(v["curves"][0]["dimension"], 3);
    assert_eq!(v["curves"][0]["points"][0].as_array().unwrap().len(), 3);
    // A header naming z makes a file 3D by itself.
    let v = json(&["fit", "tests/data/helix.txt", "--format", "json"]);
    assert_eq!(v["curves"][0]["dimension"], 3);
}

#[test]
fn the_gnuplot_world_file_fits_with_lone_point_warnings() {
    let o = run(&["fit", "tests/data/world.dat", "--format", "json"]);
    let out = ok(&o);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let curves = v["curves"].as_array().unwrap();
    // Every block is kept: no row is dropped.
    let blocks = std::fs::read_to_string(root().join("tests/data/world.dat"))
        .unwrap()
        .split('\n')
        .collect::<Vec<_>>()
        .split(|l| l.trim().is_empty())
        .filter(|b| b.iter().any(|l| !l.trim().starts_with('#')))
        .count();
    assert_eq!(curves.len(), blocks);
    assert!(stderr(&o).contains("world.dat:182: a block of 1 point is kept as a lone point"));
    for param in ["chord", "centripetal"] {
        ok(&run(&["fit", "tests/data/world.dat", "--param", param]));
    }
}

#[test]
fn the_gnuplot_hull_file_fits_with_every_parameterization() {
    for param in ["uniform", "chord", "centripetal"] {
        ok(&run(&["fit", "tests/data/hull.dat", "--param", param]));
    }
}

/// Runs `fit` on `content` saved as `name` and returns (exit code, stderr).
fn fit_bad(name: &str, content: &[u8], extra: &[&str]) -> (i32, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join(name), content).unwrap();
    let mut args = vec!["fit", name];
    args.extend_from_slice(extra);
    let o = run_in(dir.path(), &args, None);
    assert!(o.stdout.is_empty(), "no partial output on error");
    (o.status.code().unwrap(), stderr(&o))
}

#[test]
fn bad_inputs_get_clear_errors_and_exit_code_2() {
    let cases: &[(&str, &str, &[u8], &[&str])] = &[
        ("empty_file", "empty.csv", b"", &[]),
        ("header_only", "header.csv", b"x,y\n", &[]),
        ("comments_only", "comments.csv", b"# nothing\n# here\n", &[]),
        ("non_numeric_field", "bad.csv", b"x,y\n1,2\n3,abc\n", &[]),
        ("nan_value", "nan.csv", b"x,y\n1,2\nNaN,3\n", &[]),
        ("inf_value", "inf.csv", b"1 2\n3 inf\n", &[]),
        ("ragged_row", "ragged.csv", b"x,y\n1,2\n3\n4,5\n", &[]),
        ("one_point", "one.csv", b"x,y\n1,2\n", &[]),
        ("coincident_points", "same.csv", b"1 2\n1 2\n", &[]),
        (
            "unknown_column",
            "cols.csv",
            b"a,b\n1,2\n3,4\n",
            &["--columns", "a,q"],
        ),
        (
            "binary_file",
            "binary.dat",
            b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR",
            &[],
        ),
        (
            "invalid_utf8_in_a_number",
            "latin1.csv",
            b"x,y\n1,2\n3,4\xe9\n",
            &[],
        ),
        ("huge_value", "huge.csv", b"1 2\n1e200 3\n", &[]),
        (
            "overflow_in_fit",
            "tiny_t.csv",
            b"t,x,y\n0,0,0\n1e-300,1e100,1\n1,0,2\n",
            &["--param", "column"],
        ),
        (
            "t_not_increasing",
            "t.csv",
            b"t,x,y\n0,0,0\n2,1,1\n1,2,0\n",
            &["--param", "column"],
        ),
        (
            "no_t_column",
            "not.csv",
            b"x,y\n0,0\n1,1\n",
            &["--param", "column"],
        ),
        (
            "closed_needs_three_points",
            "two.csv",
            b"0 0\n1 1\n",
            &["--closed"],
        ),
        (
            "clamped_without_tangents",
            "c.csv",
            b"0 0\n1 1\n2 0\n",
            &["--bc", "clamped"],
        ),
        (
            "closed_conflicts_with_bc",
            "c.csv",
            b"0 0\n1 1\n2 0\n",
            &["--closed", "--bc", "natural"],
        ),
        (
            "tangent_of_wrong_size",
            "c.csv",
            b"0 0\n1 1\n2 0\n",
            &[
                "--bc",
                "clamped",
                "--start-tangent",
                "1",
                "--end-tangent",
                "1,2",
            ],
        ),
        ("one_column", "col.txt", b"1\n2\n3\n", &[]),
    ];
    let mut report = String::new();
    for (case, name, content, extra) in cases {
        let (code, err) = fit_bad(name, content, extra);
        assert_eq!(code, 2, "{case}: {err}");
        assert!(!err.contains("panicked"), "{case}: {err}");
        report.push_str(&format!("{case}: {err}"));
    }
    insta::assert_snapshot!("bad_input_errors", report);
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let (code, err) = {
        let o = run(&["fit", "no/such/file.csv"]);
        (o.status.code().unwrap(), stderr(&o))
    };
    assert_eq!(code, 2);
    assert!(err.contains("no/such/file.csv"), "{err}");
}

#[test]
fn unknown_options_are_usage_errors() {
    let o = run(&["fit", "examples/seed.csv", "--param", "bogus"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("invalid value 'bogus'"));
}

#[test]
fn sample_with_a_tolerance_flattens_and_reports_stats() {
    let o = run(&[
        "sample",
        "examples/seed.csv",
        "--tolerance",
        "0.5",
        "--stats",
    ]);
    let out = ok(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "curve,segment,t,x,y,dataset,block");
    assert_eq!(lines[1], "0,0,0.0,2041.68,1575.59,0,0");
    assert_eq!(*lines.last().unwrap(), "0,4,5.0,5403.39,2536.84,0,0");
    let err = stderr(&o);
    let count: usize = err
        .split("segments: ")
        .nth(1)
        .and_then(|s| s.split(',').next())
        .and_then(|s| s.parse().ok())
        .expect("stats name the segment count");
    assert_eq!(count, lines.len() - 2);
    assert!(
        err.contains("optimal estimate: ") && err.contains("largest deviation: "),
        "{err}"
    );
    // A tighter tolerance needs more points; JSON works too.
    let fine = ok(&run(&[
        "sample",
        "examples/seed.csv",
        "--tolerance",
        "0.05",
    ]));
    assert!(fine.lines().count() > lines.len());
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "sample",
        "examples/seed.csv",
        "--tolerance",
        "0.5",
        "--format",
        "json",
    ])))
    .unwrap();
    assert_eq!(
        v["curves"][0]["samples"].as_array().unwrap().len(),
        lines.len() - 1
    );
}

#[test]
fn sample_rejects_bad_tolerances_and_conflicting_modes() {
    for tol in ["0", "-1", "nan"] {
        let o = run(&["sample", "examples/seed.csv", "--tolerance", tol]);
        assert_eq!(o.status.code(), Some(2), "{tol}");
        assert!(
            stderr(&o).contains("tolerance must be a positive number"),
            "{}",
            stderr(&o)
        );
    }
    // A refused limit is an input error like any other: exit 2, and nothing on stdout.
    let o = run(&["sample", "examples/seed.csv", "--tolerance", "1e-12"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(
        stderr(&o).contains("more than 10000000 vertices"),
        "{}",
        stderr(&o)
    );
    let o = run(&[
        "sample",
        "examples/seed.csv",
        "--tolerance",
        "1",
        "--per-segment",
        "3",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["sample", "examples/seed.csv", "--stats"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sample_by_arc_length_spaces_points_evenly() {
    let out = ok(&run(&["sample", "examples/seed.csv", "--arc-count", "11"]));
    let pts: Vec<(f64, f64)> = out
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (f[3], f[4])
        })
        .collect();
    assert_eq!(pts.len(), 11);
    let json: serde_json::Value =
        serde_json::from_str(&ok(&run(&["fit", "examples/seed.csv", "--format", "json"]))).unwrap();
    let total = json["curves"][0]["arc_length"].as_f64().unwrap();
    let per_segment: f64 = json["curves"][0]["segments"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["arc_length"].as_f64().unwrap())
        .sum();
    assert!((total - per_segment).abs() < 1e-9 * total);
    // Chords of evenly spaced points are a little shorter than the arc step.
    for w in pts.windows(2) {
        let chord = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
        assert!(
            chord <= total / 10.0 * (1.0 + 1e-9) && chord > total / 10.0 * 0.95,
            "{chord}"
        );
    }
    let out = ok(&run(&["sample", "examples/seed.csv", "--arc-step", "500"]));
    assert_eq!(
        out.lines().count(),
        1 + (total / 500.0).floor() as usize + 2
    );
}

#[test]
fn fit_and_sample_on_a_log_axis_go_through_log10_of_the_data() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("decades.csv");
    let text: String = (0..=12)
        .map(|t| format!("{t},{:e}\n", 10f64.powi(t - 6)))
        .collect();
    std::fs::write(&file, text).unwrap();
    let f = file.to_str().unwrap();
    let rows = |args: &[&str]| -> Vec<Vec<f64>> {
        let mut all = vec!["sample", f, "--per-segment", "4"];
        all.extend_from_slice(args);
        let o = run(&all);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    // log10 y is linear in t: every sample is 10^(t - 6), positive, in data units.
    for r in rows(&["--yscale", "log"]) {
        let (t, y) = (r[2], r[4]);
        let exact = 10f64.powf(t - 6.0);
        assert!((y - exact).abs() <= 1e-12 * exact, "t {t}: {y} vs {exact}");
    }
    // Fitted in data space (the default without a log axis, or --fit-space data) the same
    // points dip below zero between knots.
    assert!(rows(&[]).iter().any(|r| r[4] < 0.0));
    assert!(
        rows(&["--yscale", "log", "--fit-space", "data"])
            .iter()
            .any(|r| r[4] < 0.0)
    );
    // The coefficients' space is written down: log10_axes in JSON, log10_y in CSV.
    let o = run(&["fit", f, "--yscale", "log", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["log10_axes"], serde_json::json!(["y"]));
    assert_eq!(v["curves"][0]["points"][6], serde_json::json!([6.0, 0.0]));
    let o = run(&["fit", f, "--yscale", "log", "--format", "csv"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains(",log10_y,"));
    let o = run(&["fit", f, "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v.get("log10_axes").is_none());
}

/// `--no-arc-length` writes the same JSON less its `arc_length` fields; with another format
/// it is a usage error, said before anything is read.
#[test]
fn fit_json_without_arc_lengths_is_the_json_less_those_fields() {
    fn strip(v: &mut serde_json::Value) -> usize {
        match v {
            serde_json::Value::Object(m) => {
                let here = usize::from(m.remove("arc_length").is_some());
                here + m.values_mut().map(strip).sum::<usize>()
            }
            serde_json::Value::Array(a) => a.iter_mut().map(strip).sum(),
            _ => 0,
        }
    }
    for file in [
        "examples/seed.csv",
        "examples/helix.txt",
        "examples/loop.csv",
    ] {
        let full = ok(&run(&["fit", file, "--format", "json"]));
        let lean = ok(&run(&["fit", file, "--format", "json", "--no-arc-length"]));
        let mut want: serde_json::Value = serde_json::from_str(&full).unwrap();
        assert!(
            strip(&mut want) > 1,
            "{file}: the full JSON has arc lengths"
        );
        let mut got: serde_json::Value = serde_json::from_str(&lean).unwrap();
        assert_eq!(strip(&mut got), 0, "{file}");
        assert_eq!(got, want, "{file}");
    }
    let bad = run(&[
        "fit",
        "examples/seed.csv",
        "--format",
        "csv",
        "--no-arc-length",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(stderr(&bad).contains("--no-arc-length goes with --format json"));
    assert!(stdout(&bad).is_empty());
}
