//! Point files as people write them (tests/data/reader/), read from the command line.

use crate::common::*;

/// `fit --format json` on a file with extra arguments; the parsed JSON and stderr.
fn fit_json(file: &str, extra: &[&str]) -> (serde_json::Value, String) {
    let path = format!("tests/data/reader/{file}");
    let mut args = vec!["fit", path.as_str(), "--format", "json"];
    args.extend_from_slice(extra);
    let o = run(&args);
    let out = ok(&o);
    (serde_json::from_str(&out).unwrap(), stderr(&o))
}

/// The points of every curve.
fn points(v: &serde_json::Value) -> Vec<Vec<Vec<f64>>> {
    v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            c["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| {
                    p.as_array()
                        .unwrap()
                        .iter()
                        .map(|x| x.as_f64().unwrap())
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// Exit code and stderr of a failing `fit`.
fn fit_err(file: &str, extra: &[&str]) -> (i32, String) {
    let path = format!("tests/data/reader/{file}");
    let mut args = vec!["fit", path.as_str()];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.stdout.is_empty(), "no output on error");
    (o.status.code().unwrap(), stderr(&o))
}

#[test]
fn leading_and_doubled_tabs_number_columns_as_gnuplot() {
    let (v, _) = fit_json("leading_tabs.dat", &[]);
    assert_eq!(
        points(&v)[0],
        [[0.0, 0.0], [1.0, 1.0], [2.0, 4.0], [3.0, 9.0]]
    );
}

#[test]
fn tabs_and_runs_of_spaces_both_separate() {
    let (v, _) = fit_json("tabs_and_spaces.dat", &["--columns", "1,3"]);
    assert_eq!(
        points(&v)[0],
        [[0.0, 100.0], [1.0, 101.0], [2.0, 102.0], [3.0, 103.0]]
    );
}

#[test]
fn quoted_commas_do_not_shift_the_columns_of_a_weather_export() {
    let (v, _) = fit_json("weather.csv", &["--columns", "TMIN,TOBS"]);
    assert_eq!(
        points(&v)[0],
        [[35.0, 40.0], [36.0, 41.0], [33.0, 39.0], [38.0, 44.0]]
    );
    // Quotes, doubled quotes, a line break and a hash inside fields.
    let (v, _) = fit_json("quoted_notes.csv", &[]);
    assert_eq!(
        points(&v)[0],
        [[0.0, 0.0], [1.0, 2.0], [2.0, 3.0], [3.0, 1.0]]
    );
    assert_eq!(v["curves"][0]["line"], 2);
    // Labels keep the text of the quoted field.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("n.png");
    ok(&run(&[
        "render",
        "tests/data/reader/quoted_notes.csv",
        "--labels",
        "note",
        "-o",
        out.to_str().unwrap(),
    ]));
}

#[test]
fn semicolons_with_decimal_commas() {
    let (v, _) = fit_json("semicolon_decimal_comma.csv", &["--decimal-comma"]);
    assert_eq!(
        points(&v)[0],
        [[0.0, 1.5], [0.5, 2.25], [1.0, 1.75], [1.5, 3.0]]
    );
    let (code, err) = fit_err("semicolon_decimal_comma.csv", &[]);
    assert_eq!(code, 2);
    assert!(err.contains("use --decimal-comma"), "{err}");
}

#[test]
fn a_first_row_of_nan_inf_or_huge_numbers_is_never_a_header() {
    let (v, err) = fit_json("nan_first_row.csv", &[]);
    assert_eq!(points(&v)[0], [[1.0, 2.0], [2.0, 3.0], [3.0, 5.0]]);
    assert!(
        err.contains("nan_first_row.csv:1: column 1 is missing (NaN): the curve is broken here"),
        "{err}"
    );
    let (code, err) = fit_err("inf_first_row.dat", &[]);
    assert_eq!(code, 2);
    assert!(
        err.contains("inf_first_row.dat:1:1: column 1: expected a finite number, found \"inf\""),
        "{err}"
    );
    let (code, err) = fit_err("huge_first_row.csv", &[]);
    assert_eq!(code, 2);
    assert!(
        err.contains("huge_first_row.csv:1:1: column 1: value 1e200 is too large"),
        "{err}"
    );
}

#[test]
fn extra_values_are_never_silently_ignored() {
    // A third column from line 3 on: 2D, with a warning naming the line.
    let (v, err) = fit_json("ragged_third_column.dat", &[]);
    assert_eq!(v["curves"][0]["dimension"], 2);
    assert!(
        err.contains("ragged_third_column.dat:3: 3 fields where the first data row (line 1) has 2"),
        "{err}"
    );
    // A used column missing on one row is an error naming it.
    let (code, err) = fit_err("ragged_3d.dat", &["--3d"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("ragged_3d.dat:3:4: expected 3 columns (up to column 3), found 2"),
        "{err}"
    );
    // A tangent with more (or fewer) components than the data.
    let o = run(&[
        "fit",
        "examples/seed.csv",
        "--bc",
        "clamped",
        "--start-tangent",
        "1,0,1",
        "--end-tangent",
        "1,0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--start-tangent has a z component but the data is 2D"));
    let o = run(&[
        "fit",
        "tests/data/helix.txt",
        "--bc",
        "clamped",
        "--start-tangent",
        "1,0",
        "--end-tangent",
        "1,0,0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--start-tangent needs three components"),
        "{}",
        stderr(&o)
    );
    ok(&run(&[
        "fit",
        "tests/data/helix.txt",
        "--bc",
        "clamped",
        "--start-tangent",
        "1,0,0",
        "--end-tangent",
        "1,0,0",
    ]));
}

#[test]
fn comments_that_are_not_utf8_do_not_reject_the_file() {
    let (v, err) = fit_json("latin1_comment.dat", &[]);
    assert_eq!(points(&v)[0].len(), 4);
    assert!(err.is_empty(), "{err}");
}

#[test]
fn near_duplicate_points_are_merged_with_a_warning() {
    for param in ["chord", "centripetal"] {
        let (v, err) = fit_json("near_duplicate.csv", &["--param", param]);
        assert_eq!(
            v["curves"][0]["points"].as_array().unwrap().len(),
            4,
            "{param}"
        );
        assert!(
            err.contains("near_duplicate.csv:6: is 8.9e-16 from the point (closer than 1e-9 of the curve's size) of line 5: coincident points merged"),
            "{err}"
        );
        // No hook: the curve stays within its points' box plus a little overshoot.
        let bbox = &v["curves"][0]["bbox"];
        assert!(bbox[0][1].as_f64().unwrap() < 3.0 + 1e-6, "{bbox}");
    }
    // Uniform knots keep both points (steps of 1 are fine).
    let (v, err) = fit_json("near_duplicate.csv", &[]);
    assert_eq!(v["curves"][0]["points"].as_array().unwrap().len(), 5);
    assert!(err.lines().all(|l| l.starts_with("note:")), "{err}");
}

#[test]
fn errors_point_at_the_character_column_and_name_the_field() {
    let (code, err) = fit_err("bad_field.csv", &[]);
    assert_eq!(code, 2);
    assert_eq!(
        err,
        "error: tests/data/reader/bad_field.csv:3:6: column 2 \"y\": expected a number, found \"abc\"\n"
    );
}

#[test]
fn data_sets_are_series_and_index_selects_them() {
    let (v, _) = fit_json("datasets.dat", &[]);
    let origin: Vec<(u64, u64, u64)> = v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["series"].as_u64().unwrap(),
                c["dataset"].as_u64().unwrap(),
                c["block"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(origin, [(0, 0, 0), (0, 0, 1), (1, 1, 0), (1, 1, 1)]);
    let (v, _) = fit_json("datasets.dat", &["--index", "1"]);
    assert_eq!(v["curves"].as_array().unwrap().len(), 2);
    assert_eq!(v["curves"][0]["dataset"], 1);
    assert_eq!(points(&v)[0][0], [0.0, 5.0]);
    let (code, err) = fit_err("datasets.dat", &["--index", "2"]);
    assert_eq!(code, 2);
    assert!(err.contains("--index selects no data set"), "{err}");
    // sample says where each curve came from, too.
    let out = ok(&run(&[
        "sample",
        "tests/data/reader/datasets.dat",
        "--index",
        "1",
    ]));
    assert!(
        out.starts_with("curve,segment,t,x,y,dataset,block\n"),
        "{out}"
    );
    assert!(out.lines().nth(1).unwrap().ends_with(",1,0"), "{out}");
    // The fit table too.
    let out = ok(&run(&["fit", "tests/data/reader/datasets.dat"]));
    assert!(out.contains("(data set 1, block 1, line 14)"), "{out}");
}

#[test]
fn missing_values_break_the_curve_and_every_one_is_named() {
    let (v, err) = fit_json("missing.csv", &["--missing", "NA"]);
    let lens: Vec<usize> = points(&v).iter().map(Vec::len).collect();
    assert_eq!(lens, [1, 2, 2, 2, 2]);
    for (line, what) in [
        (3, "(?)"),
        (6, "(an empty field)"),
        (9, "(NaN)"),
        (12, "(a missing-value marker)"),
    ] {
        assert!(
            err.contains(&format!(
                "missing.csv:{line}: column 2 \"y\" is missing {what}"
            )),
            "{err}"
        );
    }
    // Without --missing NA, "NA" is not a number.
    let (code, err) = fit_err("missing.csv", &[]);
    assert_eq!(code, 2);
    assert!(
        err.contains("missing.csv:12:4: column 2 \"y\": expected a number, found \"NA\""),
        "{err}"
    );
}

#[test]
fn a_coastline_file_is_one_series_of_many_pieces() {
    let (v, _) = fit_json("../world.dat", &[]);
    let curves = v["curves"].as_array().unwrap();
    assert!(curves.len() > 100);
    assert!(curves.iter().all(|c| c["series"] == 0 && c["dataset"] == 0));
    let blocks: Vec<u64> = curves
        .iter()
        .map(|c| c["block"].as_u64().unwrap())
        .collect();
    assert!(blocks.windows(2).all(|w| w[1] == w[0] + 1));
}

#[test]
fn two_d_by_default_and_3d_when_named_or_asked() {
    let (v, _) = fit_json("../hull.dat", &[]);
    assert_eq!(v["curves"][0]["dimension"], 2);
    let (v, _) = fit_json("../hull.dat", &["--3d"]);
    assert_eq!(v["curves"][0]["dimension"], 3);
    let (v, _) = fit_json("../hull.dat", &["--columns", "1,2,3"]);
    assert_eq!(v["curves"][0]["dimension"], 3);
    let (v, _) = fit_json("../helix.txt", &[]);
    assert_eq!(v["curves"][0]["dimension"], 3);
}

#[test]
fn a_first_row_whose_read_columns_are_numbers_is_data() {
    // gnuplot's rgb_variable.dat layout: x y z and a hex colour in the first row.
    let (v, err) = fit_json("hex_colour_first_row.dat", &[]);
    assert_eq!(points(&v)[0].len(), 4, "the first row is a point: {err}");
    assert_eq!(points(&v)[0][0], vec![0.0, 0.0]);
    assert!(v.get("name_line").is_none(), "{v}");
    // A date in a column not read: --columns 2,5 reads open and close.
    let (v, _) = fit_json("date_first_column.dat", &["--columns", "2,5"]);
    assert_eq!(points(&v)[0].len(), 4);
    assert_eq!(points(&v)[0][0], vec![10.5, 11.0]);
    // A name line is still a name line, and said so, in JSON too.
    let (v, err) = fit_json("../airfoils/naca0012_selig.dat", &["-v"]);
    assert_eq!(v["name_line"]["kind"], "name", "{err}");
    assert!(err.contains("is the curve's name"), "{err}");
}

#[test]
fn name_lines_and_headers_are_reported_in_a_note_and_in_json() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("naca.dat"),
        b"NACA 0012\n1 0\n0.5 0.06\n0 0\n0.5 -0.06\n1 0\n",
    )
    .unwrap();
    let o = run_in(
        dir.path(),
        &["fit", "naca.dat", "--format", "json", "-v"],
        None,
    );
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    assert!(
        stderr(&o).contains("note: naca.dat:1: line 1 \"NACA 0012\" is the curve's name"),
        "{}",
        stderr(&o)
    );
    assert_eq!(v["name_line"]["line"], 1);
    assert_eq!(v["name_line"]["text"], "NACA 0012");
    assert_eq!(v["name_line"]["kind"], "name");
    let (v, err) = fit_json("hash_in_field.csv", &["-v"]);
    assert!(err.contains("line 1 is a header: incident, x, y"), "{err}");
    assert_eq!(v["name_line"]["kind"], "header");
}

#[test]
fn gnuplots_end_of_data_line_ends_the_data() {
    let (v, err) = fit_json("end_marker.dat", &[]);
    assert_eq!(points(&v)[0].len(), 4);
    assert!(err.contains("\"e\" ends the data"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("more.dat"), b"0 0\n1 1\n2 0\ne\n5 5\n6 6\n").unwrap();
    let o = run_in(dir.path(), &["fit", "more.dat", "--format", "json"], None);
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    assert_eq!(points(&v)[0].len(), 3);
    assert!(
        stderr(&o).contains("the lines after it are not read"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_hash_inside_a_csv_field_is_data() {
    // vega's la-riots.csv has names such as "Doe #80".
    let (v, err) = fit_json("hash_in_field.csv", &[]);
    assert_eq!(points(&v)[0].len(), 4, "{err}");
    assert_eq!(points(&v)[0][3], vec![4.0, 2.5]);
}

#[test]
fn a_short_last_row_is_skipped_with_a_note() {
    let (v, err) = fit_json("short_last_row.csv", &[]);
    assert_eq!(points(&v)[0].len(), 4);
    assert!(
        err.contains(
            "short_last_row.csv:6: the last row has 1 field where 2 columns are read: it is skipped"
        ),
        "{err}"
    );
    // A short row that is not the last is still an error naming it.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("mid.csv"), b"x,y\n0,0\n1\n2,1\n").unwrap();
    let o = run_in(dir.path(), &["fit", "mid.csv"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("mid.csv:3"), "{}", stderr(&o));
}

#[test]
fn index_columns_of_pandas_and_r_are_skipped_with_a_note() {
    for file in ["pandas_index.csv", "r_rownames.csv"] {
        let (v, err) = fit_json(file, &[]);
        assert_eq!(points(&v)[0][0], vec![0.0, 1.0], "{file}");
        assert_eq!(points(&v)[0][3], vec![3.0, 4.0], "{file}");
        assert!(err.contains("is an index column"), "{file}: {err}");
    }
}

#[test]
fn numbers_as_header_names_and_t_as_data() {
    // seaborn's seaice.csv names a column 1979: a name first, a column number otherwise.
    let (v, _) = fit_json("numeric_header.csv", &["--columns", "Day,1979"]);
    assert_eq!(points(&v)[0][0], vec![1.0, 5.0]);
    let (v, _) = fit_json("numeric_header.csv", &["--columns", "1,3"]);
    assert_eq!(points(&v)[0][0], vec![1.0, 6.0]);
    // With two columns, one named t is data.
    let (v, err) = fit_json("t_counts.csv", &[]);
    assert_eq!(points(&v)[0][1], vec![1.0, 7.0], "{err}");
}

#[test]
fn a_group_column_makes_one_named_series_per_value() {
    // seaborn's anscombe.csv layout: dataset,x,y.
    for group in ["dataset", "1"] {
        let (v, _) = fit_json("anscombe_tidy.csv", &["--group", group]);
        let curves = v["curves"].as_array().unwrap();
        let names: Vec<&str> = curves.iter().map(|c| c["name"].as_str().unwrap()).collect();
        assert_eq!(names, ["I", "II", "III", "IV"], "--group {group}");
        let series: Vec<u64> = curves
            .iter()
            .map(|c| c["series"].as_u64().unwrap())
            .collect();
        assert_eq!(series, [0, 1, 2, 3]);
        assert!(
            curves
                .iter()
                .all(|c| c["points"].as_array().unwrap().len() == 11)
        );
        // The series' points in file order.
        assert_eq!(points(&v)[3][7], vec![19.0, 12.5]);
    }
    let (code, err) = fit_err("anscombe_tidy.csv", &["--group", "species"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--group: no column named \"species\""),
        "{err}"
    );
    // Batch and render take it too.
    let dir = tempfile::tempdir().unwrap();
    let file = root().join("tests/data/reader/anscombe_tidy.csv");
    let o = run_in(
        dir.path(),
        &[
            "render",
            &file.to_string_lossy(),
            "-o",
            "a.svg",
            "--group",
            "dataset",
            "--legend",
        ],
        None,
    );
    ok(&o);
    assert!(dir.path().join("a.svg").exists());
    let o = run_in(
        dir.path(),
        &[
            "batch",
            &file.to_string_lossy(),
            "--out-dir",
            "o",
            "--group",
            "dataset",
            "--manifest",
            "m.json",
            "-v",
        ],
        None,
    );
    ok(&o);
    let m = std::fs::read_to_string(dir.path().join("m.json")).unwrap();
    assert!(
        m.contains("line 1 is a header: dataset, x, y"),
        "the notes are kept: {m}"
    );
    assert!(stderr(&o).contains("1 note"), "{}", stderr(&o));
}

#[test]
fn iso_dates_and_timefmt_layouts_read_as_seconds_since_1970() {
    // vega's seattle-weather.csv layout: an ISO date column.
    let (v, err) = fit_json("dates_iso.csv", &["--columns", "date,temp_max"]);
    assert_eq!(v["time_axes"], serde_json::json!(["x"]), "{err}");
    let c = &v["curves"][0];
    assert_eq!(points(&v)[0][0][0], 1_325_376_000.0, "2012-01-01 UTC");
    assert_eq!(points(&v)[0][1][0], 1_325_462_400.0, "one day later");
    assert_eq!(c["x_text"][0], "2012-01-01");
    assert_eq!(c["x_text"][13], "2012-01-14");
    // Other layouts with --timefmt (strftime).
    let (v, _) = fit_json("dates_timefmt.csv", &["--timefmt", "%d/%m/%Y %H:%M"]);
    assert_eq!(points(&v)[0][0], vec![1_325_399_400.0, 2.0]);
    assert_eq!(v["curves"][0]["x_text"][1], "02/01/2012 06:31");
    // A value that does not match is an error naming file, line and column.
    let (code, err) = fit_err("dates_timefmt.csv", &["--timefmt", "%Y-%m-%d"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("dates_timefmt.csv:2:1: column 1 \"time\": \"01/01/2012 06:30\" does not match --timefmt"),
        "{err}"
    );
    // Numbers stay numbers: no time axis.
    let (v, _) = fit_json("hash_in_field.csv", &[]);
    assert!(v.get("time_axes").is_none());
}
