//! Point files, round 4 (tests/data/reader4/): the files instruments, R, pandas and
//! spreadsheets write, each written from its format's documentation, read from the command
//! line with the flags a user would pass.

use crate::common::*;

/// `fit --format json` of a reader4 file: the points of every curve and stderr.
fn read(file: &str, extra: &[&str]) -> (Vec<Vec<[f64; 2]>>, String) {
    let path = format!("tests/data/reader4/{file}");
    // -v: the notes of an ordinary reading (the header row) are part of what is tested.
    let mut args = vec!["fit", path.as_str(), "--format", "json", "-v"];
    args.extend_from_slice(extra);
    let o = run(&args);
    let out = ok(&o);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let curves = v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            c["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
                .collect()
        })
        .collect();
    (curves, stderr(&o))
}

/// Exit code 2 and stderr of a refused file.
fn refused(file: &str, extra: &[&str]) -> String {
    let path = format!("tests/data/reader4/{file}");
    let mut args = vec!["fit", path.as_str()];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2), "{file}: {}", stderr(&o));
    stderr(&o)
}

/// Seconds since 1970 of a UTC date.
fn day(y: i16, m: i8, d: i8) -> f64 {
    jiff::civil::date(y, m, d)
        .to_zoned(jiff::tz::TimeZone::UTC)
        .unwrap()
        .timestamp()
        .as_second() as f64
}

#[test]
fn year_month_dates_are_the_first_of_the_month() {
    let (c, _) = read("monthly_year_month.csv", &["--columns", "Date,Mean"]);
    assert_eq!(c[0][0], [day(2016, 12, 1), 0.7895]);
    assert_eq!(c[0][4], [day(2016, 8, 1), 0.8998]);
    // A --timefmt without a day reads the same; one of digits alone reads x as dates.
    let (f, _) = read(
        "monthly_year_month.csv",
        &["--columns", "Date,Mean", "--timefmt", "%Y-%m"],
    );
    assert_eq!(f, c);
}

#[test]
fn dates_that_need_a_format_name_the_flag_that_reads_them() {
    let e = refused("unpadded_dates.csv", &[]);
    assert!(e.contains("unpadded_dates.csv:2:1: column 1 \"date\": expected a number, found \"2014-7-1\" (it looks like a date: --timefmt '%Y-%m-%d' reads it)"), "{e}");
    let (c, _) = read("unpadded_dates.csv", &["--timefmt", "%Y-%m-%d"]);
    assert_eq!(c[0][2][0], day(2014, 7, 13));
    // Day and month either way round in the first rows: both layouts are named.
    let e = refused("us_dates.csv", &[]);
    assert!(
        e.contains("--timefmt '%m/%d/%Y' reads it month first, --timefmt '%d/%m/%Y' day first"),
        "{e}"
    );
    let (c, _) = read("us_dates.csv", &["--timefmt", "%m/%d/%Y"]);
    assert_eq!(c[0][1], [day(1948, 2, 1), 3.8]);
    // A later row (6/13) settles the order, and the 12-hour clock is read.
    let e = refused("logger_ampm.csv", &[]);
    let flag = "--timefmt '%m/%d/%Y %I:%M:%S %p' reads it)";
    assert!(e.contains(flag), "{e}");
    let (c, _) = read("logger_ampm.csv", &["--timefmt", "%m/%d/%Y %I:%M:%S %p"]);
    assert_eq!(c[0][2][0], day(2001, 6, 11) + 13.0 * 3600.0);
}

#[test]
fn a_header_one_name_short_is_over_r_row_names() {
    let (c, e) = read("r_write_table.txt", &[]);
    assert_eq!(
        c[0],
        [
            [4.0, 2.0],
            [4.0, 10.0],
            [7.0, 4.0],
            [7.0, 22.0],
            [8.0, 16.0]
        ]
    );
    assert!(e.contains("r_write_table.txt:1: line 1 names 2 columns and the rows have 3 fields: the first field of each row is its row name"), "{e}");
    let (c, _) = read("r_write_table_names.csv", &["--columns", "wt,mpg"]);
    assert_eq!(c[0][0], [2.62, 21.0]);
    assert_eq!(c[0].len(), 4);
}

#[test]
fn trailing_empty_and_short_headers_read_by_position() {
    let (c, e) = read("trailing_comma_header.csv", &["--columns", "y,x"]);
    assert_eq!(c[0], [[1.0, 0.0], [3.0, 1.0], [2.0, 2.0], [5.0, 3.0]]);
    assert!(e.contains("line 1 is a header: x, y"), "{e}");
    let (c, e) = read("short_header.csv", &["--columns", "time,ch1"]);
    assert_eq!(c[0], [[0.0, 1.0], [0.1, 2.0], [0.2, 1.5]]);
    assert!(e.contains("line 1 names 2 columns but the first data row has 4 fields: the names go with the columns by position (time = column 1, ch1 = column 2); columns 3 to 4 have no name"), "{e}");
}

#[test]
fn a_units_row_is_skipped_and_names_the_axes() {
    let (c, e) = read("scope_units_row.csv", &[]);
    assert_eq!(c[0][0], [-1.2e-3, 0.04]);
    assert_eq!(c[0].len(), 4);
    assert!(
        e.contains("scope_units_row.csv:2: line 2 is a units row (Second, Volt, Volt): skipped"),
        "{e}"
    );
    let (c, _) = read("bracket_units_row.csv", &["--columns", "time,current"]);
    assert_eq!(c[0][1], [0.5, 0.3]);
    // The units go to the axis labels: `time (s)` is drawn, as --xlabel would draw it.
    let dir = tempfile::tempdir().unwrap();
    let png = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec![
            "render",
            "tests/data/reader4/bracket_units_row.csv",
            "--axes",
            "-o",
        ];
        args.push(out.to_str().unwrap());
        args.extend_from_slice(extra);
        ok(&run(&args));
        std::fs::read(out).unwrap()
    };
    let labelled = png(
        "a.png",
        &["--xlabel", "time (s)", "--ylabel", "voltage (V)"],
    );
    assert!(png("b.png", &[]) == labelled);
    assert!(
        png("c.png", &["--xlabel", "t"]) != labelled,
        "a flag's label wins"
    );
}

#[test]
fn a_numbered_header_over_an_index_is_a_header() {
    let (c, e) = read("pandas_matrix.csv", &[]);
    assert_eq!(c[0][0], [10.0, 1.0]);
    assert_eq!(c[0][3], [14.0, 4.0]);
    assert!(e.contains("is an index column"), "{e}");
}

#[test]
fn skip_rows_skips_what_a_user_names() {
    let (c, e) = read("settings_then_data.csv", &["--skip-rows", "3"]);
    assert_eq!(c[0], [[0.0, 0.5], [1.0, 0.7], [2.0, 0.4]]);
    assert!(
        e.contains("settings_then_data.csv:1: --skip-rows 3: lines 1 to 3 skipped"),
        "{e}"
    );
    assert!(
        e.contains("settings_then_data.csv:4: line 4 is a header: t, v"),
        "{e}"
    );
    let e = refused("settings_then_data.csv", &["--skip-rows", "7"]);
    assert!(e.contains("--skip-rows 7 skips the whole of"), "{e}");
}

#[test]
fn digits_grouped_by_three_read_with_their_separator() {
    // Quoted in a comma-separated file (a spreadsheet's export), without a final newline.
    let (c, e) = read("quoted_thousands.csv", &[]);
    assert_eq!(c[0][0], [1990.0, 248_709_873.0]);
    assert_eq!(c[0][3], [2020.0, 331_449_281.0]);
    assert!(
        e.contains("\"248,709,873\" has its digits grouped by three with commas"),
        "{e}"
    );
    // Elsewhere --thousands names the separator, and the refusal names the flag.
    let e = refused("european_grouped.csv", &["--decimal-comma"]);
    assert!(
        e.contains(
            "found \"1.234.567,5\" (digits grouped by three: --thousands '.' reads it as 1234567.5)"
        ),
        "{e}"
    );
    let (c, _) = read(
        "european_grouped.csv",
        &["--decimal-comma", "--thousands", "."],
    );
    assert_eq!(
        c[0].iter().map(|p| p[1]).collect::<Vec<_>>(),
        [1_234_567.5, 2_345_678.25, 3000.5, 2500.0]
    );
    let (c, _) = read("swiss_grouped.tsv", &["--thousands", "'"]);
    assert_eq!(c[0][0], [1.0, 1234.5]);
    assert_eq!(c[0][2], [3.0, 1500.25]);
}

#[test]
fn groups_go_in_order_of_first_appearance_even_when_it_is_missing() {
    let path = "tests/data/reader4/group_first_row_missing.csv";
    let o = run(&[
        "fit",
        path,
        "--group",
        "run",
        "--columns",
        "time,value",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    let names: Vec<&str> = v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["B", "A"],
        "B's first row (line 2) comes first, though its value is missing"
    );
    assert_eq!(v["curves"][0]["points"][0][1], 2.0);
}

/// `fit --format json` of a 3D reader4 file: the points of every curve, their labels.
fn read3(file: &str, extra: &[&str]) -> (Vec<Vec<[f64; 3]>>, String) {
    let path = format!("tests/data/reader4/{file}");
    let mut args = vec!["fit", path.as_str(), "--format", "json"];
    args.extend_from_slice(extra);
    let o = run(&args);
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    let curves = v["curves"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            assert_eq!(c["dimension"], 3, "{file}: {c}");
            c["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| [0, 1, 2].map(|k| p[k].as_f64().unwrap()))
                .collect()
        })
        .collect();
    (curves, stderr(&o))
}

#[test]
fn xyz_molecule_files_read_in_3d_one_curve_per_frame() {
    let (c, e) = read3("water.xyz", &[]);
    assert_eq!(
        c,
        [vec![
            [0.0, 0.0, 0.1173],
            [0.0, 0.7572, -0.4692],
            [0.0, -0.7572, -0.4692]
        ]]
    );
    assert!(
        e.contains("water.xyz:1: an XYZ molecule file: 3 atoms in 1 frame"),
        "{e}"
    );
    // Extended XYZ: frames, extra columns after x y z.
    let (c, _) = read3("trajectory.extxyz", &[]);
    assert_eq!(c.len(), 2);
    assert_eq!(c[1][0], [0.0, 0.0, 0.1273]);
    let (c, _) = read3("atomic_numbers.xyz", &[]);
    assert_eq!(c[0][3], [-0.36, -0.51, 0.89]);
    // --columns 2,3,4 as a user passes it reads the same.
    assert_eq!(
        read3("water.xyz", &["--columns", "2,3,4"]).0,
        read3("water.xyz", &[]).0
    );
    let e = refused("truncated_frame.xyz", &[]);
    assert!(e.contains("truncated_frame.xyz:5: an XYZ file: line 1 says the frame has 3 atoms, but atom 3 (element x y z) is \"3\""), "{e}");
}

#[test]
fn xyz_elements_label_the_atoms_and_the_molecule_keeps_its_shape() {
    let dir = tempfile::tempdir().unwrap();
    let png = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec!["render", "tests/data/reader4/water.xyz", "-o"];
        args.push(out.to_str().unwrap());
        args.extend_from_slice(extra);
        ok(&run(&args));
        std::fs::read(out).unwrap()
    };
    assert!(png("a.png", &[]) == png("b.png", &["--aspect", "equal"]));
    assert!(png("c.png", &[]) != png("d.png", &["--aspect", "fill"]));
    let o = run(&["fit", "tests/data/reader4/water.xyz", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&ok(&o)).unwrap();
    assert_eq!(
        v["curves"][0]["name"],
        "water, from the Open Babel XYZ format page layout"
    );
    let o = run(&[
        "render",
        "tests/data/reader4/water.xyz",
        "--labels",
        "1",
        "-o",
        dir.path().join("l.png").to_str().unwrap(),
    ]);
    ok(&o);
    assert!(
        stderr(&o).contains("the elements as labels"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn labview_measurement_files_read_every_segment() {
    let (c, e) = read("scope_one_segment.lvm", &[]);
    assert_eq!(c[0].len(), 5);
    assert_eq!(c[0][2], [0.002, 1.24]);
    assert!(e.contains("scope_one_segment.lvm:1: a LabVIEW measurement file: 1 segment (tab separated), its 22 header lines skipped"), "{e}");
    // Decimal commas, an empty X_Value (x from X0 and Delta_X), two segments.
    let (c, e) = read(
        "logger_decimal_comma.lvm",
        &["--columns", "X_Value,Untitled"],
    );
    assert_eq!(c.len(), 2, "one curve per segment");
    assert_eq!(
        c[0],
        [
            [0.0, 1.5],
            [0.1, 1.75],
            [0.2, 2.5],
            [0.30000000000000004, 3.75]
        ]
    );
    assert_eq!(c[1][0], [0.5, 2.5]);
    assert!(
        e.contains("x is X0 + k * Delta_X where X_Value is empty"),
        "{e}"
    );
    let (c, _) = read("comma_separated.lvm", &[]);
    assert_eq!(c[0], [[0.0, 20.0], [0.5, 20.5], [1.0, 22.0]]);
}

#[test]
fn instrument_settings_above_the_data_are_found_and_skipped() {
    let (c, e) = read("settings_then_data.csv", &[]);
    assert_eq!(c[0], [[0.0, 0.5], [1.0, 0.7], [2.0, 0.4]]);
    assert!(e.contains("settings_then_data.csv:1: lines 1 to 3 are settings above the data (key, value: Model, Serial, Sample rate): skipped"), "{e}");
    let (c, e) = read("logger_settings_semicolon.csv", &["--decimal-comma"]);
    assert_eq!(c[0][3], [180.0, 21.9]);
    assert!(e.contains("lines 1 to 5 are settings above the data (key, value: Gerät, Seriennummer, Intervall, Start)"), "{e}");
    assert!(
        e.contains("logger_settings_semicolon.csv:6: line 6 is a header: Zeit, Temperatur"),
        "{e}"
    );
}

#[test]
fn messages_that_used_to_be_false_say_what_is_there() {
    // A text column read by default: not "a name line but no data rows".
    let e = refused("text_first_column.txt", &[]);
    assert!(e.contains("column 1 holds text (\"SEA\" on line 2), not numbers: --columns 2,3 reads the numeric columns"), "{e}");
    let (c, _) = read("text_first_column.txt", &["--columns", "lon,lat"]);
    assert_eq!(c[0][0], [-122.31, 47.45]);
    // A NIST file's prose: one note for the run of lines, not one per line.
    let (c, e) = read("nist_norris_layout.dat", &[]);
    assert_eq!(c[0].len(), 36);
    assert_eq!(e.matches("title line").count(), 1, "{e}");
    assert!(
        e.contains("nist_norris_layout.dat:2: lines 2 to 61: 29 more title lines"),
        "{e}"
    );
    // Placeholder rows inside an airfoil contour are skipped and the contour goes on.
    let (c, e) = read("airfoil_placeholders.dat", &[]);
    assert_eq!(c[0].len(), 8, "both surfaces: {e}");
    assert_eq!(c[0][7], [1.0, -0.00126]);
    assert!(
        e.contains("line 7 \"0.25000 .......\" is a placeholder row: skipped"),
        "{e}"
    );
    // Every other value missing: lone points with a warning, or a joined curve.
    let (c, e) = read("every_other_day.csv", &[]);
    assert_eq!(c.len(), 4);
    assert!(
        e.contains(
            "missing values leave no two points together (4 lone points, broken on line 3, 5, 7)"
        ),
        "{e}"
    );
    let (c, e) = read("every_other_day.csv", &["--gaps", "join"]);
    assert_eq!(c.len(), 1);
    assert_eq!(c[0].len(), 4);
    assert!(e.contains("every_other_day.csv:3: column 2 \"rain_mm\" is missing (an empty field): the row is left out and the curve joined across it (--gaps join)"), "{e}");
}
