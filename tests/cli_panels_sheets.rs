//! Contact sheets (`batch DIR --panel-by file`), shared date and log axes, and the panel
//! letters' weight.

use crate::common::*;

use splinefig::golden::{GoldenTolerance, assert_matches};

const FOUR: [&str; 4] = ["load", "strain", "stress", "temperature"];

/// A folder `runs/` of the four panel files, with `runs/day2/` of two more.
fn runs(dir: &std::path::Path) -> std::path::PathBuf {
    let runs = dir.join("runs");
    std::fs::create_dir_all(runs.join("day2")).unwrap();
    for n in FOUR {
        let from = root().join(format!("tests/data/panels/{n}.csv"));
        std::fs::copy(from, runs.join(format!("{n}.csv"))).unwrap();
    }
    for n in ["run1", "run2"] {
        let from = root().join(format!("tests/data/panels/{n}.csv"));
        std::fs::copy(from, runs.join("day2").join(format!("{n}.csv"))).unwrap();
    }
    runs
}

fn pixels(path: &std::path::Path) -> image::RgbaImage {
    image::open(path).unwrap().to_rgba8()
}

const LOOK: [&str; 6] = ["--axes", "--size", "16cmx12cm", "--dpi", "60", "--share-y"];

#[test]
fn a_contact_sheet_per_folder_draws_what_render_panels_draws() {
    let dir = tempfile::tempdir().unwrap();
    runs(dir.path());
    let mut args = vec![
        "batch",
        "runs",
        "--recursive",
        "--out-dir",
        "sheets",
        "--panel-by",
        "file",
        "--manifest",
        "m.json",
    ];
    args.extend(LOOK);
    args.push("all");
    let o = run_in(dir.path(), &args, None);
    ok(&o);
    assert!(stderr(&o).contains("2 rendered"), "{}", stderr(&o));
    // One sheet per folder, named after it.
    let sheet = dir.path().join("sheets/runs.png");
    assert!(sheet.is_file() && dir.path().join("sheets/day2.png").is_file());
    assert!(!dir.path().join("sheets/load.png").exists());
    // The sheet is the figure render draws of the folder's files (in the batch's order,
    // titled with the folder's name), pixel for pixel.
    let mut render = vec!["render"];
    let files: Vec<String> = FOUR.iter().map(|n| format!("runs/{n}.csv")).collect();
    render.extend(files.iter().map(String::as_str));
    render.extend(LOOK);
    render.extend(["all", "--title", "runs", "-o", "render.png"]);
    ok(&run_in(dir.path(), &render, None));
    assert!(pixels(&sheet) == pixels(&dir.path().join("render.png")));
    // The manifest lists the sheets: the folder as the input.
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("m.json")).unwrap()).unwrap();
    let entries = m["entries"].as_array().unwrap();
    assert_eq!(entries.len(), 2);
    let runs_entry = entries
        .iter()
        .find(|e| e["relative"] == "runs.png")
        .unwrap();
    assert_eq!(runs_entry["input"], "runs");
    assert_eq!(runs_entry["status"], "rendered");
    // Again with --skip-up-to-date: nothing changed, nothing drawn; a changed file
    // redraws its folder's sheet only.
    let mut again = args.clone();
    again.push("--skip-up-to-date");
    let o = run_in(dir.path(), &again, None);
    assert!(
        stderr(&o).contains("0 rendered, 2 up to date"),
        "{}",
        stderr(&o)
    );
    std::thread::sleep(std::time::Duration::from_millis(20));
    let day2 = dir.path().join("runs/day2/run1.csv");
    let text = std::fs::read_to_string(&day2).unwrap();
    std::fs::write(&day2, text + "12 0\n").unwrap();
    let o = run_in(dir.path(), &again, None);
    assert!(
        stderr(&o).contains("1 rendered, 1 up to date"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_fixed_grid_fills_pages_that_go_on_with_the_letters() {
    let dir = tempfile::tempdir().unwrap();
    runs(dir.path());
    let o = run_in(
        dir.path(),
        &[
            "batch",
            "runs",
            "--out-dir",
            "pages",
            "--panels",
            "1x3",
            "--format",
            "svg",
            "--svg-text",
            "text",
        ],
        None,
    );
    ok(&o);
    let first = std::fs::read_to_string(dir.path().join("pages/runs-1.svg")).unwrap();
    let second = std::fs::read_to_string(dir.path().join("pages/runs-2.svg")).unwrap();
    for l in ["(a)", "(b)", "(c)"] {
        assert!(first.contains(&format!(">{l}<")), "{l}");
    }
    // The fourth file is (d) on the second sheet, which says which sheet it is.
    assert!(second.contains(">(d)<") && second.contains("<g id=\"panel-d\">"));
    assert!(!second.contains(">(a)<"));
    assert!(second.contains(">runs, sheet 2 of 2<"), "the sheet's title");
    assert!(first.contains(">temperature<") || second.contains(">temperature<"));
}

#[test]
fn contact_sheet_errors_name_what_is_wrong() {
    let dir = tempfile::tempdir().unwrap();
    runs(dir.path());
    let cases: [(&[&str], &str); 5] = [
        (
            &["--panel-by", "series"],
            "batch --panel-by series is not built",
        ),
        (&["--share-y", "all"], "need --panel-by file"),
        (&["--legend", "figure"], "need --panel-by file"),
        (
            &["--panel-by", "file", "--shard", "1/2"],
            "--shard does not go with --panel-by file",
        ),
        (
            &["--panel-by", "file", "--panel-titles", "a,b"],
            "--panel-titles does not go with batch",
        ),
    ];
    for (flags, says) in cases {
        let mut args = vec!["batch", "runs", "--out-dir", "out"];
        args.extend_from_slice(flags);
        let o = run_in(dir.path(), &args, None);
        assert_eq!(o.status.code(), Some(2), "{flags:?}");
        assert!(stderr(&o).contains(says), "{flags:?}: {}", stderr(&o));
        assert!(!dir.path().join("out").exists(), "{flags:?}");
    }
    // Two folders of one name would write one sheet.
    std::fs::create_dir_all(dir.path().join("b/runs")).unwrap();
    std::fs::copy(
        root().join("examples/seed.csv"),
        dir.path().join("b/runs/x.csv"),
    )
    .unwrap();
    let o = run_in(
        dir.path(),
        &[
            "batch",
            "runs",
            "b/runs",
            "--out-dir",
            "out",
            "--panels",
            "2x2",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("would both write the contact sheet"),
        "{}",
        stderr(&o)
    );
    // A file that cannot be read fails its folder's sheet, naming the file; the other
    // sheet is drawn.
    std::fs::write(dir.path().join("runs/day2/bad.csv"), "0 0\n1 one\n2 0\n").unwrap();
    let o = run_in(
        dir.path(),
        &[
            "batch",
            "runs",
            "--recursive",
            "--out-dir",
            "out2",
            "--panel-by",
            "file",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.csv"), "{}", stderr(&o));
    assert!(dir.path().join("out2/runs.png").is_file());
    assert!(!dir.path().join("out2/day2.png").exists());
}

#[test]
fn golden_contact_sheet() {
    let dir = tempfile::tempdir().unwrap();
    runs(dir.path());
    let o = run_in(
        dir.path(),
        &[
            "batch",
            "runs",
            "--out-dir",
            "sheets",
            "--panel-by",
            "file",
            "--axes",
            "--size",
            "16cmx10cm",
            "--dpi",
            "80",
            "--share-x",
            "all",
        ],
        None,
    );
    ok(&o);
    let path = dir.path().join("sheets/runs.png");
    let image = splinefig::diff::decode_image(&std::fs::read(&path).unwrap(), &path).unwrap();
    assert_matches("panels/contact_sheet", &image, GoldenTolerance::Exact);
}

/// The text of each `<text>` inside the SVG group `<g id="panel-ID">`.
fn texts_of(svg: &str, id: &str) -> Vec<String> {
    let open = format!("<g id=\"panel-{id}\">");
    let start = svg.find(&open).unwrap_or_else(|| panic!("no {open}"));
    let group = &svg[start..start + svg[start..].find("</g>").unwrap()];
    group
        .split("</tspan>")
        .filter_map(|t| t.rsplit_once('>').map(|(_, s)| s.to_string()))
        .filter(|s| !s.is_empty())
        .collect()
}

#[test]
fn date_and_log_axes_are_shared_too() {
    let dir = tempfile::tempdir().unwrap();
    // Ten days in January, and six weeks from mid-January; values of 1 to 1000.
    let mut a = String::from("date,value\n");
    for d in 1..=10 {
        a.push_str(&format!("2024-01-{d:02},{}\n", 1 + d));
    }
    let mut b = String::from("date,value\n");
    for w in 0..7 {
        let (m, d) = if w < 3 {
            (1, 15 + 7 * w)
        } else {
            (2, 7 * w - 16)
        };
        b.push_str(&format!(
            "2024-{m:02}-{d:02},{}\n",
            10_i32.pow(w as u32 % 4)
        ));
    }
    std::fs::write(dir.path().join("a.csv"), a).unwrap();
    std::fs::write(dir.path().join("b.csv"), b).unwrap();
    let draw = |share: &str| {
        let o = run_in(
            dir.path(),
            &[
                "render",
                "a.csv",
                "b.csv",
                "--panels",
                "1x2",
                "--axes",
                "--yscale",
                "log",
                "--share-x",
                share,
                "--share-y",
                share,
                "--panel-labels",
                "none",
                "--panel-titles",
                ",",
                "--svg-text",
                "text",
                "-o",
                "f.svg",
            ],
            None,
        );
        ok(&o);
        std::fs::read_to_string(dir.path().join("f.svg")).unwrap()
    };
    // Shared: one window, so the right panel has no y tick labels and the left panel's
    // date labels run into February (b's dates) on the same ticks as the right one's.
    let shared = draw("all");
    let (left, right) = (texts_of(&shared, "1"), texts_of(&shared, "2"));
    assert!(
        left.iter()
            .any(|t| t.starts_with("Feb") || t.contains("-02-")),
        "{left:?}"
    );
    let decade = |t: &String| t.starts_with("10") && t.chars().any(|c| "⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c));
    assert!(
        left.iter().any(|t| t == "10³"),
        "log decades on the left: {left:?}"
    );
    assert!(!right.iter().any(decade), "{right:?}");
    let dates = |ts: &[String]| -> Vec<String> {
        ts.iter()
            .filter(|t| !decade(t) && !t.trim().is_empty())
            .cloned()
            .collect()
    };
    assert_eq!(dates(&left), dates(&right));
    // Unshared: each panel its own dates, the left one January only.
    let own = draw("none");
    let left = texts_of(&own, "1");
    assert!(
        !left
            .iter()
            .any(|t| t.starts_with("Feb") || t.contains("-02-")),
        "{left:?}"
    );
}

#[test]
fn the_letters_are_bold_unless_asked() {
    let dir = tempfile::tempdir().unwrap();
    let draw = |weight: &[&str]| {
        let mut args = vec![
            "render",
            "tests/data/panels/run1.csv",
            "tests/data/panels/run2.csv",
            "--svg-text",
            "text",
            "-o",
        ];
        let out = dir.path().join("f.svg");
        args.push(out.to_str().unwrap());
        args.extend_from_slice(weight);
        ok(&run(&args));
        std::fs::read_to_string(&out).unwrap()
    };
    let bold = draw(&[]);
    assert!(bold.contains("font-weight=\"700\">(a)<"), "bold by default");
    let normal = draw(&["--panel-label-weight", "normal"]);
    assert!(normal.contains(">(a)<") && !normal.contains("font-weight=\"700\">(a)<"));
    // The PDF embeds the bold face for them, and its text still reads (a), (b).
    let pdf = dir.path().join("f.pdf");
    ok(&run(&[
        "render",
        "tests/data/panels/run1.csv",
        "tests/data/panels/run2.csv",
        "-o",
        pdf.to_str().unwrap(),
    ]));
    let bytes = std::fs::read(&pdf).unwrap();
    assert!(bytes.windows(15).any(|w| w == b"DejaVuSans-Bold"));
}

#[test]
fn the_librarys_style_file_sections_set_panels_and_warn_for_one_plot() {
    use splinefig::{CurveStyle, Figure, Notice};
    let dir = tempfile::tempdir().unwrap();
    let style = dir.path().join("panels.toml");
    std::fs::write(
        &style,
        "axes = true\n\n[panel.2]\nstroke-color = \"C3\"\nmarker = \"square\"\n",
    )
    .unwrap();
    let points = [[0.0, 0.0], [1.0, 2.0], [2.0, 1.0], [3.0, 3.0]];
    let page = Figure::new()
        .size("400x200")
        .set("svg-text", "text")
        .unwrap();
    let grid = |page: Figure| {
        page.panels(1, 2)
            .panel(|p| p.curve(points, CurveStyle::default()))
            .panel(|p| p.curve(points, CurveStyle::default()))
            .render_svg()
            .unwrap()
    };
    let with_file = grid(page.clone().style_file(&style).unwrap());
    let text = String::from_utf8(with_file).unwrap();
    // Panel 2 in C3 (#d62728); panel 1 in the palette's first colour.
    let (a, b) = text.split_at(text.find("<g id=\"panel-b\">").unwrap());
    // (The markers' symbols are defined once, at the top.)
    let red = "stroke=\"#d62728\"";
    assert!(b.contains(red) && !a.contains(red), "{text}");
    // The CLI draws the same figure from the same file.
    let out = dir.path().join("cli.svg");
    let csv = dir.path().join("p.csv");
    std::fs::write(&csv, "0 0\n1 2\n2 1\n3 3\n").unwrap();
    let c = csv.to_str().unwrap();
    ok(&run(&[
        "render",
        c,
        c,
        "--panels",
        "1x2",
        "--size",
        "400x200",
        "--svg-text",
        "text",
        "--panel-titles",
        ",",
        "--style",
        style.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]));
    let cli = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        cli.matches("#d62728").count(),
        text.matches("#d62728").count()
    );
    // One plot draws without the sections, and says so with the file and line.
    let one = page
        .style_file(&style)
        .unwrap()
        .curve(points, CurveStyle::default())
        .fitted()
        .unwrap();
    let mut said = Vec::new();
    one.fit_notices(|n| {
        if let Notice::Warning(w) = n {
            said.push(w.to_string())
        }
    });
    assert!(
        said.iter()
            .any(|w| w.contains("panels.toml:4:") && w.contains("not to one plot")),
        "{said:?}"
    );
}

#[test]
fn render_takes_a_folder_or_a_pattern_as_its_files() {
    let dir = tempfile::tempdir().unwrap();
    runs(dir.path());
    let draw = |inputs: &[&str], out: &str| {
        let mut args = vec!["render"];
        args.extend_from_slice(inputs);
        args.extend(["--axes", "--size", "400x300", "-o", out]);
        let o = run_in(dir.path(), &args, None);
        ok(&o);
        (std::fs::read(dir.path().join(out)).unwrap(), stderr(&o))
    };
    // A folder: its point files (not its subfolders'), in the order of their names.
    let (folder, said) = draw(&["runs"], "a.png");
    assert!(said.contains("runs: 4 point files as panels"), "{said}");
    let files: Vec<String> = FOUR.iter().map(|n| format!("runs/{n}.csv")).collect();
    let listed: Vec<&str> = files.iter().map(String::as_str).collect();
    assert!(folder == draw(&listed, "b.png").0);
    // A pattern the shell did not expand, beside a file.
    let (pattern, said) = draw(&["runs/s*.csv", "runs/temperature.csv"], "c.png");
    assert!(said.contains("runs/s*.csv: 2 point files"), "{said}");
    assert!(pattern == draw(&listed[1..], "d.png").0);
    // A folder without point files is an error that says so.
    std::fs::create_dir(dir.path().join("empty")).unwrap();
    let o = run_in(dir.path(), &["render", "empty", "-o", "e.png"], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no point files"), "{}", stderr(&o));
    assert!(!dir.path().join("e.png").exists());
}

/// Each `<tspan x="x1 x2 ..." y="y">text</tspan>` of the SVG group `<g id="panel-ID">`:
/// the first and last glyph's x, the baseline and the text.
fn spans_of(svg: &str, id: &str) -> Vec<(f64, f64, f64, String)> {
    let open = format!("<g id=\"panel-{id}\">");
    let start = svg.find(&open).unwrap_or_else(|| panic!("no {open}"));
    let group = &svg[start..start + svg[start..].find("</g>").unwrap()];
    let attr = |t: &str, name: &str| -> String {
        let at = t.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
        t[at..at + t[at..].find('"').unwrap()].to_string()
    };
    group
        .split("<tspan")
        .skip(1)
        .map(|t| {
            let xs: Vec<f64> = attr(t, "x")
                .split(' ')
                .map(|v| v.parse().unwrap())
                .collect();
            let y: f64 = attr(t, "y").parse().unwrap();
            let text = t[t.find('>').unwrap() + 1..t.find("</tspan>").unwrap()].to_string();
            (xs[0], *xs.last().unwrap(), y, text)
        })
        .collect()
}

#[test]
fn long_titles_keep_clear_of_the_letters_which_share_a_line_per_row() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.svg");
    let files: Vec<String> = ["run1", "run2", "run3"]
        .iter()
        .map(|n| format!("tests/data/panels/{n}.csv"))
        .collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend([
        "--panels",
        "1x3",
        "--axes",
        "--size",
        "14cmx6cm",
        "--dpi",
        "100",
        "--svg-text",
        "text",
        "--panel-titles",
        "the first run of the morning in the long tunnel,short,third run in the tunnel",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&run(&args));
    let svg = std::fs::read_to_string(&out).unwrap();
    let mut letter_lines = Vec::new();
    for (id, letter) in [("a", "(a)"), ("b", "(b)"), ("c", "(c)")] {
        let spans = spans_of(&svg, id);
        let l = spans.iter().find(|s| s.3 == letter).unwrap().clone();
        letter_lines.push(l.2);
        // A title line on the letter's line starts right of the letter's last glyph (a
        // glyph is under 1 em = 16 px wide).
        let words = ["first", "run", "short", "third", "tunnel", "morning", "the"];
        for t in spans
            .iter()
            .filter(|s| words.iter().any(|w| s.3.contains(w)))
        {
            if (t.2 - l.2).abs() < 12.0 {
                assert!(t.0 > l.1 + 12.0, "panel {id}: {t:?} runs into {l:?}");
            }
        }
    }
    // One line for the row's letters.
    assert!(
        letter_lines
            .iter()
            .all(|y| (y - letter_lines[0]).abs() < 0.01),
        "{letter_lines:?}"
    );
}

#[test]
fn every_panel_sets_its_tick_labels_at_one_size() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.svg");
    let files: Vec<String> = (1..=6)
        .map(|k| format!("tests/data/panels/run{k}.csv"))
        .collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    // Small cells: some panels' short axes would shrink their labels on their own.
    args.extend([
        "--panels",
        "2x3",
        "--axes",
        "--size",
        "12cmx9cm",
        "--dpi",
        "100",
        "--svg-text",
        "text",
        "-o",
    ]);
    args.push(out.to_str().unwrap());
    ok(&run(&args));
    let svg = std::fs::read_to_string(&out).unwrap();
    let mut sizes = std::collections::BTreeSet::new();
    for t in svg.split("<tspan").skip(1) {
        let text = &t[t.find('>').unwrap() + 1..t.find("</tspan>").unwrap()];
        // Tick labels: numbers (with the minus sign).
        if text
            .chars()
            .all(|c| c.is_ascii_digit() || c == '.' || c == '\u{2212}')
        {
            let at = t.find("font-size=\"").unwrap() + 11;
            sizes.insert(t[at..at + t[at..].find('"').unwrap()].to_string());
        }
    }
    assert_eq!(sizes.len(), 1, "tick label sizes {sizes:?}");
}

#[test]
fn names_name_the_series_that_make_the_panels() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f.svg");
    let draw = |names: &str| {
        run(&[
            "render",
            "tests/data/panels/six_groups.csv",
            "--group",
            "run",
            "--panel-by",
            "group",
            "--legend",
            "figure",
            "--names",
            names,
            "--svg-text",
            "text",
            "-o",
            out.to_str().unwrap(),
        ])
    };
    let o = draw("north,south,east,west,up,down");
    ok(&o);
    assert!(!stderr(&o).contains("not used"), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&out).unwrap();
    // Each name twice: its panel's title and its entry in the one legend.
    for n in ["north", "south", "east", "west", "up", "down"] {
        assert_eq!(svg.matches(&format!(">{n}<")).count(), 2, "{n}");
    }
    assert!(!svg.contains(">run1<"));
    // A name too many is said once, for the file.
    let o = draw("north,south,east,west,up,down,sideways");
    ok(&o);
    assert_eq!(
        stderr(&o).matches("\"sideways\" not used").count(),
        1,
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_librarys_panels_say_what_fitting_each_panel_said() {
    use splinefig::{CurveStyle, Figure};
    // Panel (b) smooths points free of noise: the fit says the curve all but interpolates.
    let sine: Vec<[f64; 2]> = (0..12)
        .map(|i| [f64::from(i), (f64::from(i) / 2.0).sin()])
        .collect();
    let laid = Figure::new()
        .size("400x200")
        .panels(1, 2)
        .panel(|p| p.curve(sine.clone(), CurveStyle::default()))
        .panel(|p| {
            p.set("param", "x")
                .and_then(|p| p.set("smooth", "auto"))
                .unwrap()
                .curve(sine.clone(), CurveStyle::default())
        })
        .layout()
        .unwrap();
    let said: Vec<&String> = laid.list.warnings.iter().chain(&laid.list.notes).collect();
    assert!(
        said.iter().any(|m| m.starts_with("panel (b): ")),
        "{said:?}"
    );
    assert!(
        !said.iter().any(|m| m.starts_with("panel (a): ")),
        "{said:?}"
    );
}
