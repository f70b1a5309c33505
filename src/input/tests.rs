use super::*;

fn parse(s: &str) -> Result<PointFile> {
    parse_points(s.as_bytes(), "test.csv", &ReadOptions::default())
}

fn parse_with(s: &str, o: ReadOptions) -> Result<PointFile> {
    parse_points(s.as_bytes(), "test.csv", &o)
}

fn pts(c: &Curve) -> Vec<[f64; 2]> {
    c.points.iter().map(|p| [p[0], p[1]]).collect()
}

#[test]
fn reads_csv_with_header() {
    let f = parse("x,y\n1,2\n3,4\n").unwrap();
    assert_eq!(f.curves.len(), 1);
    assert_eq!(f.curves[0].points, vec![[1.0, 2.0, 0.0], [3.0, 4.0, 0.0]]);
    assert_eq!(f.curves[0].lines, vec![2, 3]);
    assert_eq!(f.curves[0].dim, 2);
    assert_eq!(f.delimiter, Delimiter::Comma);
}

#[test]
fn whitespace_files_split_on_any_run_of_spaces_and_tabs() {
    // Leading tabs, two tabs, trailing tabs, spaces after tabs: gnuplot's `using 1:2`.
    let f = parse("\t1\t\t10 \t\n2\t20   7\t\n  3    30\n").unwrap();
    assert_eq!(pts(&f.curves[0]), [[1.0, 10.0], [2.0, 20.0], [3.0, 30.0]]);
    let f = parse("\u{feff}1  2   3\r\n4 5 6\r\n").unwrap();
    assert_eq!(f.curves[0].dim, 2, "2D unless asked for 3D");
}

#[test]
fn three_columns_are_3d_only_when_asked_or_named() {
    let text = "1 2 3\n4 5 6\n7 8 8\n";
    assert_eq!(parse(text).unwrap().curves[0].dim, 2);
    let f = parse_with(
        text,
        ReadOptions {
            three_d: true,
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_eq!(f.curves[0].points[1], [4.0, 5.0, 6.0]);
    assert_eq!(parse("x y z\n1 2 3\n4 5 6\n").unwrap().curves[0].dim, 3);
    assert_eq!(parse("x y err\n1 2 3\n4 5 6\n").unwrap().curves[0].dim, 2);
    let e = parse_with(
        "x,y\n1,2\n3,4\n",
        ReadOptions {
            three_d: true,
            ..ReadOptions::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("--3d") && e.contains("no z column"), "{e}");
}

#[test]
fn header_names_pick_columns_in_any_order() {
    let f = parse("id,Y,X\n1,10,20\n2,11,21\n").unwrap();
    assert_eq!(f.curves[0].points[0], [20.0, 10.0, 0.0]);
}

#[test]
fn columns_option_takes_names_and_indices() {
    let opts = ReadOptions {
        columns: Some(vec![ColumnRef::Index(3), ColumnRef::Name("a".into())]),
        ..ReadOptions::default()
    };
    let f = parse_points(b"a,b,c\n1,2,3\n4,5,6\n", "f", &opts).unwrap();
    assert_eq!(f.curves[0].points[1], [6.0, 4.0, 0.0]);
}

#[test]
fn quoted_csv_fields_keep_their_commas_and_columns() {
    let text = "STATION,NAME,TMIN,TOBS\n\"USW1\",\"SEATTLE, WA US\",35,40\n\"USW1\",\"SEATTLE, WA US\",36,41\n";
    let opts = ReadOptions {
        columns: Some(vec![
            ColumnRef::Name("TMIN".into()),
            ColumnRef::Name("TOBS".into()),
        ]),
        ..ReadOptions::default()
    };
    let f = parse_with(text, opts).unwrap();
    assert_eq!(pts(&f.curves[0]), [[35.0, 40.0], [36.0, 41.0]]);
    // Doubled quotes and a line break inside a field; the line numbers stay right.
    let text = "name,x,y\n\"a \"\"b\"\"\",0,0\n\"two\nlines\",1,1\n\"c\",2,x\n";
    let e = parse(text).unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:5:7: column 3 \"y\": expected a number, found \"x\""
    );
}

#[test]
fn an_unclosed_quote_is_an_error_where_it_opens() {
    let e = parse("x,y\n1,2\n\"3,4\n5,6\n").unwrap_err().to_string();
    assert!(
        e.starts_with("test.csv:3:1: a quoted field opens here"),
        "{e}"
    );
}

#[test]
fn semicolons_and_decimal_commas() {
    let opts = ReadOptions {
        decimal_comma: true,
        ..ReadOptions::default()
    };
    let f = parse_with("x;y\n1,5;2,25\n3;-0,5\n", opts).unwrap();
    assert_eq!(f.delimiter, Delimiter::Semicolon);
    assert_eq!(pts(&f.curves[0]), [[1.5, 2.25], [3.0, -0.5]]);
    let e = parse("x;y\n1,5;2\n3;4\n").unwrap_err().to_string();
    assert!(e.contains("use --decimal-comma"), "{e}");
}

#[test]
fn tsv_with_empty_fields_when_asked() {
    let opts = ReadOptions {
        delimiter: Some(Delimiter::Tab),
        ..ReadOptions::default()
    };
    let f = parse_with("x\tn\ty\n1\t\t2\n3\t7\t4\n", opts).unwrap();
    assert_eq!(pts(&f.curves[0]), [[1.0, 2.0], [3.0, 4.0]]);
}

#[test]
fn a_first_row_of_numbers_that_are_not_allowed_is_not_a_header() {
    // NaN: a missing value, with a warning; the row is never taken as names.
    let f = parse("nan,1\n1,2\n2,3\n3,4\n").unwrap();
    assert!(f.header.is_none());
    assert_eq!(f.curves[0].points.len(), 3);
    assert_eq!(f.warnings[0].line, 1);
    assert!(f.warnings[0].message.contains("NaN"), "{:?}", f.warnings);
    let e = parse("inf,1\n1,2\n2,3\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:1:1: column 1: expected a finite number, found \"inf\""
    );
    let e = parse("1e200 1\n1 2\n2 3\n").unwrap_err().to_string();
    assert!(
        e.starts_with("test.csv:1:1: column 1: value 1e200 is too large"),
        "{e}"
    );
    // The same at the start of a later block.
    let e = parse("1 2\n3 4\n\ninf 1\n2 3\n").unwrap_err().to_string();
    assert!(e.starts_with("test.csv:4:1:"), "{e}");
}

#[test]
fn blank_lines_make_blocks_and_two_make_data_sets() {
    let f = parse(
        "1 2\n3 4 # inline\n# comment\n5 6\n \t \n7 8\n9 10\n\n\n11 12\n13 14\n\n15 16\n17 18\n",
    )
    .unwrap();
    let where_: Vec<(usize, usize, usize)> = f
        .curves
        .iter()
        .map(|c| (c.series, c.dataset, c.block))
        .collect();
    assert_eq!(where_, [(0, 0, 0), (0, 0, 1), (1, 1, 0), (1, 1, 1)]);
    assert_eq!(f.datasets, 2);
    assert_eq!(f.series.len(), 2);
    assert_eq!(f.curves[0].points.len(), 3);
    assert_eq!(f.curves[1].lines, vec![6, 7]);
}

#[test]
fn named_blocks_are_their_own_series_and_names_repeat_into_one() {
    let f =
        parse("# name: A\n0 0\n1 1\n\n2 2\n3 3\n\n# name: B\n4 4\n5 5\n\n# name: A\n6 6\n7 7\n")
            .unwrap();
    let s: Vec<usize> = f.curves.iter().map(|c| c.series).collect();
    assert_eq!(s, [0, 0, 1, 0]);
    assert_eq!(f.series[0].name.as_deref(), Some("A"));
    assert_eq!(f.series[1].name.as_deref(), Some("B"));
    assert_eq!(f.curves[1].name.as_deref(), Some("A"));
}

#[test]
fn a_header_row_opening_a_block_names_it() {
    let f =
        parse("x y\n0 0\n1 1\n\nx Africa\n2 2\n3 3\n\n# name: Asia\nx Europe\n4 4\n5 5\n").unwrap();
    assert_eq!(f.curves.len(), 3);
    assert_eq!(f.curves[0].name, None);
    assert_eq!(f.curves[1].name.as_deref(), Some("Africa"));
    assert_eq!(f.curves[2].name.as_deref(), Some("Asia"), "# name: wins");
    // A row with a number in a used column is data, and a bad one still an error.
    assert!(parse("0 0\n1 1\n\n2 abc\n3 3\n").is_err());
}

#[test]
fn index_selects_data_sets_as_gnuplot_does() {
    let text = "0 0\n1 1\n\n\n2 2\n3 3\n\n\n4 4\n5 5\n\n\n6 6\n7 7\n";
    let sel = |s: &str| {
        parse_with(
            text,
            ReadOptions {
                index: Some(s.parse().unwrap()),
                ..ReadOptions::default()
            },
        )
    };
    let ds = |f: PointFile| f.curves.iter().map(|c| c.dataset).collect::<Vec<_>>();
    assert_eq!(ds(sel("1").unwrap()), [1]);
    assert_eq!(ds(sel("1:2").unwrap()), [1, 2]);
    assert_eq!(ds(sel("0:3:2").unwrap()), [0, 2]);
    assert_eq!(ds(sel("2:").unwrap()), [2, 3]);
    assert_eq!(sel("1:2").unwrap().series.len(), 2, "series renumbered");
    let e = sel("9").unwrap_err().to_string();
    assert!(e.contains("has 4 (0 to 3)"), "{e}");
    assert!("2:1".parse::<IndexSelection>().is_err());
    assert!("1:2:0".parse::<IndexSelection>().is_err());
    let named = parse_with(
        "# name: a\n0 0\n1 1\n\n\n# name: b\n2 2\n3 3\n",
        ReadOptions {
            index: Some("b".parse().unwrap()),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_eq!(named.curves.len(), 1);
    assert_eq!(named.curves[0].points[0][0], 2.0);
}

#[test]
fn missing_values_break_the_curve_with_a_warning() {
    let f = parse("x,y\n0,0\n1,?\n2,1\n3,2\n4,\n5,3\n6,4\n7,NaN\n8,5\n9,6\n").unwrap();
    let lens: Vec<usize> = f.curves.iter().map(|c| c.points.len()).collect();
    assert_eq!(lens, [1, 2, 2, 2]);
    assert!(f.curves.iter().all(|c| c.series == 0 && c.block == 0));
    let lines: Vec<usize> = f
        .warnings
        .iter()
        .filter(|w| w.message.contains("missing"))
        .map(|w| w.line)
        .collect();
    assert_eq!(lines, [3, 6, 9]);
    let warnings: Vec<_> = f.warnings.iter().filter(|w| !w.note).collect();
    assert!(
        warnings[1].message.contains("column 2 \"y\""),
        "{:?}",
        f.warnings
    );
    let more = ReadOptions {
        missing: vec!["NA".into()],
        ..ReadOptions::default()
    };
    let f = parse_with("0 0\n1 NA\n2 1\n3 2\n", more).unwrap();
    assert_eq!(f.curves.len(), 2);
    // Many missing rows: ten warnings one by one, then a count.
    let mut text = String::from("0 0\n1 1\n");
    for i in 0..30 {
        text.push_str(&format!("{i} ?\n"));
    }
    let f = parse(&text).unwrap();
    assert_eq!(f.warnings.len(), 11);
    assert!(
        f.warnings[10].message.contains("20 more"),
        "{:?}",
        f.warnings[10]
    );
}

#[test]
fn extra_fields_on_some_rows_are_reported_and_used_columns_must_be_there() {
    let f = parse("1 2\n3 4\n5 6 7\n8 9\n").unwrap();
    assert_eq!(f.warnings.len(), 1);
    assert_eq!(f.warnings[0].line, 3);
    assert!(f.warnings[0].message.contains("--3d"), "{}", f.warnings[0]);
    let three = ReadOptions {
        three_d: true,
        ..ReadOptions::default()
    };
    // A short row that is not the last one is an error (a short last row is skipped).
    let e = parse_with("1 2 3\n4 5 6\n7 8\n9 10 11\n", three)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "test.csv:3:4: expected 3 columns (up to column 3), found 2"
    );
    let e = parse("x,y\n1,2\n3\n4,5\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:3:2: expected 2 columns (up to column 2 \"y\"), found 1"
    );
}

#[test]
fn comments_need_not_be_utf8_and_names_may_be_latin1() {
    let f = parse_points(
        b"# caf\xe9\n0 0\n1 1 # \xff\xfe\n2 0\n",
        "f",
        &ReadOptions::default(),
    )
    .unwrap();
    assert_eq!(f.curves[0].points.len(), 3);
    assert!(f.warnings.is_empty());
    let f = parse_points(b"# name: Caf\xe9\n0 0\n1 1\n", "f", &ReadOptions::default()).unwrap();
    assert_eq!(f.curves[0].name.as_deref(), Some("Caf\u{e9}"));
    assert!(f.warnings[0].message.contains("Latin-1"));
}

#[test]
fn errors_give_the_character_column_and_the_field() {
    let e = parse("x,y\n1,2\n3,   abc\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:3:6: column 2 \"y\": expected a number, found \"abc\""
    );
    let e = parse("1  \t 2\n3 \t xyz\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:2:5: column 2: expected a number, found \"xyz\""
    );
    // Characters, not bytes.
    let e = parse("n,x,y\né,1,2\nü,3,q\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:3:5: column 3 \"y\": expected a number, found \"q\""
    );
}

#[test]
fn echoed_fields_are_short_and_escape_control_characters() {
    let long = "9".repeat(100_000);
    let e = parse(&format!("1 2\n3 {long}x\n")).unwrap_err().to_string();
    assert!(e.len() < 200, "{} bytes", e.len());
    let e = parse("1 2\n3 a\u{7}b\n").unwrap_err().to_string();
    assert!(e.contains("a\\u{7}b"), "{e}");
}

#[test]
fn classic_mac_line_ends_are_lines() {
    let f = parse("x,y\r0,0\r1,1\r2,0\r").unwrap();
    assert_eq!(f.curves[0].lines, vec![2, 3, 4]);
}

#[test]
fn name_lines_and_headers() {
    // Selig: a name line with a number in it, then x y rows.
    let f = parse("NACA 2412\n1.0 0.0\n0.5 0.1\n0.0 0.0\n0.5 -0.05\n1.0 0.0\n").unwrap();
    assert_eq!(f.kind, FileKind::Titled);
    assert_eq!(f.title.as_deref(), Some("NACA 2412"));
    assert_eq!(f.curves[0].name.as_deref(), Some("NACA 2412"));
    assert_eq!(f.curves[0].points.len(), 5);
    for name in [
        "RG-15",
        "EPPLER 341",
        "FX 60-126",
        "HN-801 BASIC (c) 2004, Hanley Innovations",
    ] {
        let f = parse(&format!("{name}\n1 0\n0 0.1\n0 -0.1\n1 0\n")).unwrap();
        assert_eq!(f.title.as_deref(), Some(name), "{name}");
        assert!(f.header.is_none());
    }
    // Names that fit the data rows are a header.
    let f = parse("lon lat\n1 2\n3 4\n").unwrap();
    assert_eq!(f.header, Some(vec!["lon".into(), "lat".into()]));
    assert!(f.title.is_none());
}

#[test]
fn lednicer_files_become_one_contour_from_the_trailing_edge() {
    let text = "NACA 0012\n3. 3.\n\n0.0 0.0\n0.5 0.06\n1.0 0.0\n\n0.0 0.0\n0.5 -0.06\n1.0 0.0\n";
    let f = parse(text).unwrap();
    assert_eq!(f.kind, FileKind::Lednicer);
    assert_eq!(f.curves.len(), 1);
    assert_eq!(
        pts(&f.curves[0]),
        [
            [1.0, 0.0],
            [0.5, 0.06],
            [0.0, 0.0],
            [0.5, -0.06],
            [1.0, 0.0]
        ]
    );
    assert_eq!(f.curves[0].lines, vec![6, 5, 4, 9, 10]);
    let e = parse("NACA 0012\n3. 4.\n\n0 0\n0.5 0.06\n1 0\n\n0 0\n0.5 -0.06\n1 0\n")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("test.csv:2: a Lednicer airfoil file"), "{e}");
}

#[test]
fn lone_point_blocks_are_kept_with_a_warning() {
    let f = parse("1 2\n3 4\n\n5 6\n\n7 7\n7 7\n").unwrap();
    assert_eq!(f.curves.len(), 3);
    assert!(f.curves[1].is_lone_point());
    assert_eq!(f.curves[2].points.len(), 1);
    assert_eq!(f.warnings.len(), 2);
    assert_eq!(f.warnings[0].line, 4);
    assert_eq!(f.warnings[1].line, 6);
}

#[test]
fn rejects_bad_input_with_line_and_column() {
    let e = parse("x,y\n1,2\n3,abc\n").unwrap_err().to_string();
    assert_eq!(
        e,
        "test.csv:3:3: column 2 \"y\": expected a number, found \"abc\""
    );
    assert!(matches!(parse(""), Err(Error::NoData { .. })));
    assert!(matches!(parse("x,y\n"), Err(Error::NoData { .. })));
    assert!(matches!(parse("1,2\n"), Err(Error::TooFewPoints { .. })));
    assert!(matches!(
        parse("1,2\n\n3,4\n"),
        Err(Error::TooFewPoints { .. })
    ));
    assert!(matches!(
        parse("1,2\n1,2\n"),
        Err(Error::TooFewPoints { .. })
    ));
    let e = parse_points(b"1,2\x00", "b", &ReadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("binary"), "{e}");
}

#[test]
fn t_column_is_read_when_asked() {
    let opts = ReadOptions {
        t_column: true,
        ..ReadOptions::default()
    };
    let f = parse_points(b"t,x,y\n0,1,2\n0.5,3,4\n", "f", &opts).unwrap();
    assert_eq!(f.curves[0].t, Some(vec![0.0, 0.5]));
    assert!(parse_points(b"x,y\n0,1\n1,2\n", "f", &opts).is_err());
}

#[test]
fn a_label_column_is_kept_as_text() {
    let opts = ReadOptions {
        label_column: Some(ColumnRef::Name("Name".into())),
        ..ReadOptions::default()
    };
    let f = parse_points(
        b"x,y,name\n0,0,start\n1,1,\"peak, high\"\n2,0,end\n",
        "f",
        &opts,
    )
    .unwrap();
    assert_eq!(
        f.curves[0].labels,
        Some(vec!["start".into(), "peak, high".into(), "end".into()])
    );
    let bad = ReadOptions {
        label_column: Some(ColumnRef::Name("q".into())),
        ..ReadOptions::default()
    };
    assert!(parse_points(b"x,y\n0,0\n1,1\n", "f", &bad).is_err());
}

#[test]
fn a_t_column_is_not_a_coordinate() {
    let f = parse("t,x,y\n0,1,2\n1,3,4\n").unwrap();
    assert_eq!(f.curves[0].dim, 2);
    assert_eq!(f.curves[0].points[0], [1.0, 2.0, 0.0]);
    let f = parse("t,a,b\n0,1,2\n1,3,4\n").unwrap();
    assert_eq!(f.curves[0].points[0], [1.0, 2.0, 0.0]);
}

mod against_the_csv_crate {
    use super::*;
    use proptest::prelude::*;

    /// A field that needs quoting now and then: delimiters, quotes, line breaks, `#`.
    fn field() -> impl Strategy<Value = String> {
        prop_oneof![
            "[a-z]{1,6}",
            "[a-z ,;\"\n]{0,8}",
            // `#` starts a comment unless quoted: give it a comma, so that it is.
            "[a-z]{0,3}#[a-z]{0,3},",
            "-?[0-9]{1,4}(\\.[0-9]{1,3})?",
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

        /// Records written by the `csv` crate read back as the `csv` crate reads them.
        #[test]
        fn quoted_records_read_back(rows in proptest::collection::vec(
            (field(), -1e6f64..1e6, -1e6f64..1e6), 2..12))
        {
            let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
            w.write_record(["label", "x", "y"]).unwrap();
            for (l, x, y) in &rows {
                w.write_record([l.clone(), x.to_string(), y.to_string()]).unwrap();
            }
            let bytes = w.into_inner().unwrap();
            let opts = ReadOptions {
                label_column: Some(ColumnRef::Name("label".into())),
                delimiter: Some(Delimiter::Comma),
                ..ReadOptions::default()
            };
            let theirs: Vec<csv::StringRecord> = csv::Reader::from_reader(bytes.as_slice())
                .records()
                .map(|r| r.unwrap())
                .collect();
            match parse_points(&bytes, "p.csv", &opts) {
                Ok(f) => {
                    let ours: Vec<(String, [f64; 3])> = f
                        .curves
                        .iter()
                        .flat_map(|c| c.labels.clone().unwrap().into_iter().zip(c.points.clone()))
                        .collect();
                    let want: Vec<(String, [f64; 3])> = theirs
                        .iter()
                        .map(|r| (r[0].trim_matches([' ', '\t', '\r']).to_string(), [r[1].parse().unwrap(), r[2].parse().unwrap(), 0.0]))
                        .collect();
                    if !f.curves.iter().any(Curve::is_lone_point) {
                        prop_assert_eq!(ours, want);
                    }
                }
                Err(Error::TooFewPoints { .. }) => {}
                Err(e) => prop_assert!(false, "{e}\n{}", String::from_utf8_lossy(&bytes)),
            }
        }
    }
}

mod fast_path {
    use super::*;
    use proptest::prelude::*;

    fn number() -> impl Strategy<Value = String> {
        prop_oneof![
            (-1e6f64..1e6).prop_map(|v| format!("{v:.6}")),
            (-1e6f64..1e6).prop_map(|v| format!("{v}")),
            (-1e3f64..1e3).prop_map(|v| format!("{v:e}")),
            "-?[0-9]{1,12}(\\.[0-9]{0,12})?",
            "[0-9]{1,25}",
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

        /// The one-pass reader of plain rows gives exactly what the general path gives (a
        /// label column turns the fast path off).
        #[test]
        fn plain_rows_read_the_same_either_way(
            rows in proptest::collection::vec((number(), number(), number()), 2..40),
            sep in prop_oneof![Just(","), Just(" "), Just("\t"), Just(";"), Just("  \t ")],
            crlf in any::<bool>(),
        ) {
            let eol = if crlf { "\r\n" } else { "\n" };
            let mut text = String::new();
            for (i, (a, b, c)) in rows.iter().enumerate() {
                text.push_str(&format!("{a}{sep}{b}{sep}{c}{sep}{i}{eol}"));
            }
            let fast = parse_points(text.as_bytes(), "f", &ReadOptions::default());
            let general = parse_points(
                text.as_bytes(),
                "f",
                &ReadOptions { label_column: Some(ColumnRef::Index(4)), ..ReadOptions::default() },
            );
            match (fast, general) {
                (Ok(f), Ok(g)) => {
                    let pts = |f: &PointFile| f.curves.iter().map(|c| (c.points.clone(), c.lines.clone())).collect::<Vec<_>>();
                    prop_assert_eq!(pts(&f), pts(&g));
                    prop_assert_eq!(f.warnings, g.warnings);
                }
                (Err(a), Err(b)) => prop_assert_eq!(a.to_string(), b.to_string()),
                (a, b) => prop_assert!(false, "{:?} vs {:?}", a.map(|_| ()), b.map(|_| ())),
            }
        }
    }
}
