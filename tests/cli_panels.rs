//! Multi-panel figures: `render A B C D --panels 2x2`, frames aligned in rows and columns,
//! shared axes, panel letters, errors; golden images in golden/panels/.

use crate::common::*;

use splinefig::golden::{GoldenTolerance, assert_matches};
use splinefig::panels::{Panel, PanelGrid, Share};

const FOUR: [&str; 4] = ["strain", "stress", "temperature", "load"];

fn data(name: &str) -> String {
    format!("tests/data/panels/{name}.csv")
}

/// The library's layout of `names` at 16 x 12 cm, 150 dpi, with axes.
fn library_layout(names: &[&str], grid: &PanelGrid) -> splinefig::panels::PanelFigure {
    let page = splinefig::Figure::new()
        .size("16cmx12cm")
        .dpi(150.0)
        .axes(true)
        .resolved_style()
        .unwrap();
    let panels: Vec<Panel> = names
        .iter()
        .map(|n| {
            let points = splinefig::read_points(root().join(data(n)), &Default::default()).unwrap();
            let figure = splinefig::Figure::from_points_file(points)
                .size("16cmx12cm")
                .dpi(150.0)
                .axes(true)
                .fitted()
                .unwrap();
            Panel { figure }
        })
        .collect();
    splinefig::panels::layout(&panels, grid, &page).unwrap()
}

#[test]
fn a_2x2_of_four_files_aligns_its_frames_to_the_pixel() {
    let mut grid = PanelGrid::new(2, 2);
    grid.share_x = Share::Column;
    let fig = library_layout(&FOUR, &grid);
    let f = &fig.frames;
    // Columns share their left and right edges, rows their top and bottom edges, although
    // the y tick labels run from 0.001 to 25000.
    for (a, b) in [(0, 2), (1, 3)] {
        assert_eq!(
            (f[a][0], f[a][2]),
            (f[b][0], f[b][2]),
            "column of {a} and {b}"
        );
    }
    for (a, b) in [(0, 1), (2, 3)] {
        assert_eq!((f[a][1], f[a][3]), (f[b][1], f[b][3]), "row of {a} and {b}");
    }
    assert!(f.iter().flatten().all(|v| v.fract() == 0.0), "{f:?}");
    // --share-x column: only the bottom row keeps its x tick labels.
    assert_eq!(
        fig.tick_labels,
        [[false, true], [false, true], [true, true], [true, true]]
    );
    // Unshared, every panel keeps them.
    let fig = library_layout(&FOUR, &PanelGrid::new(2, 2));
    assert!(fig.tick_labels.iter().all(|k| *k == [true, true]));
}

#[test]
fn the_letters_are_in_the_pdfs_text_in_reading_order() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig.pdf");
    let files: Vec<String> = FOUR.iter().map(|n| data(n)).collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend([
        "--panels",
        "2x2",
        "--share-x",
        "column",
        "--axes",
        "--size",
        "16cmx12cm",
        "--dpi",
        "150",
        "--title",
        "Four quantities",
        "-o",
    ]);
    args.push(out.to_str().unwrap());
    let o = run(&args);
    ok(&o);
    if !std::process::Command::new("pdftotext")
        .arg("-v")
        .output()
        .is_ok_and(|o| o.status.success() || !o.stderr.is_empty())
    {
        skip("pdftotext is not installed (apt-get install poppler-utils)");
        return;
    }
    let text = std::process::Command::new("pdftotext")
        .args([out.to_str().unwrap(), "-"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&text.stdout).to_string();
    let at: Vec<usize> = ["(a)", "(b)", "(c)", "(d)"]
        .iter()
        .map(|l| {
            text.find(l)
                .unwrap_or_else(|| panic!("{l} is not in the PDF's text:\n{text}"))
        })
        .collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "{at:?}\n{text}");
    assert!(
        text.contains("Four quantities") && text.contains("strain"),
        "{text}"
    );
}

#[test]
fn svg_draws_the_same_panels_with_their_letters() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig.svg");
    let files: Vec<String> = FOUR.iter().map(|n| data(n)).collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--panels", "2x2", "--axes", "--svg-text", "text", "-o"]);
    args.push(out.to_str().unwrap());
    ok(&run(&args));
    let svg = std::fs::read_to_string(&out).unwrap();
    let at: Vec<usize> = [">(a)<", ">(b)<", ">(c)<", ">(d)<"]
        .iter()
        .map(|l| {
            svg.find(l)
                .unwrap_or_else(|| panic!("{l} is not in the SVG"))
        })
        .collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "{at:?}");
    assert!(
        svg.contains(">temperature<"),
        "the panel titles are the files' names"
    );
    // Each panel is a group of its own, holding its letter and its title.
    for (id, inside) in [
        ("a", ">strain<"),
        ("b", ">stress<"),
        ("c", ">temperature<"),
        ("d", ">load<"),
    ] {
        let open = format!("<g id=\"panel-{id}\">");
        let start = svg.find(&open).unwrap_or_else(|| panic!("no {open}"));
        let group = &svg[start..start + svg[start..].find("</g>").unwrap()];
        assert!(
            group.contains(&format!(">({id})<")) && group.contains(inside),
            "{open}"
        );
    }
    assert_eq!(
        svg.matches("<g").count(),
        svg.matches("</g>").count(),
        "groups close"
    );
}

#[test]
fn panel_errors_name_what_is_wrong_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig.png");
    let o = out.to_str().unwrap();
    let five: Vec<String> = (1..=5).map(|k| data(&format!("run{k}"))).collect();
    let mut too_many: Vec<&str> = vec!["render"];
    too_many.extend(five.iter().map(String::as_str));
    too_many.extend(["--panels", "2x2", "-o", o]);
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            too_many,
            "5 point files for --panels 2x2, which has 4 cells",
        ),
        (
            vec!["render", "examples/seed.csv", "--panels", "2by2", "-o", o],
            "\"2by2\" is not a grid: expected ROWSxCOLS",
        ),
        (
            vec!["render", "examples/seed.csv", "--panels", "0x3", "-o", o],
            "is not a grid",
        ),
        (
            vec!["render", "examples/seed.csv", "--share-x", "all", "-o", o],
            "need --panels ROWSxCOLS or more than one point file",
        ),
        (
            vec![
                "render",
                "examples/seed.csv",
                "examples/data.csv",
                "--panel-titles",
                "a,b,c",
                "-o",
                o,
            ],
            "--panel-titles gives 3 titles for 2 panels",
        ),
        (
            vec![
                "render",
                "examples/seed.csv",
                "--panels",
                "2x2",
                "--share-x",
                "diagonal",
                "-o",
                o,
            ],
            "invalid value 'diagonal' for '--share-x",
        ),
    ];
    for (args, want) in cases {
        let r = run(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {}", stderr(&r));
        assert!(stderr(&r).contains(want), "{args:?}: {}", stderr(&r));
        assert!(!out.exists(), "{args:?} left an output");
    }
    // Cells too small to draw in are an error too.
    let r = run(&[
        "render",
        "examples/seed.csv",
        "--panels",
        "20x20",
        "--size",
        "400x300",
        "-o",
        o,
    ]);
    assert_eq!(r.status.code(), Some(2), "{}", stderr(&r));
    assert!(
        stderr(&r).contains("leaves cells of 20x15 pixels"),
        "{}",
        stderr(&r)
    );
    assert!(!out.exists());
}

#[test]
fn several_files_without_a_grid_get_one_and_say_so() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig.png");
    let files: Vec<String> = (1..=5).map(|k| data(&format!("run{k}"))).collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend(["--size", "800x600", "-o", out.to_str().unwrap()]);
    let o = run(&args);
    ok(&o);
    assert!(
        stderr(&o).contains("note: 5 point files: a 2x3 grid of panels"),
        "{}",
        stderr(&o)
    );
    assert!(out.is_file());
}

/// The PNG `args` render, checked against golden/panels/`case`.png.
fn golden_case(case: &str, files: &[String], flags: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join(format!("{case}.png"));
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend_from_slice(flags);
    args.extend(["-o", out.to_str().unwrap()]);
    let o = run(&args);
    ok(&o);
    let bytes = std::fs::read(&out).unwrap();
    let image = splinefig::diff::decode_image(&bytes, &out).unwrap();
    assert_matches(&format!("panels/{case}"), &image, GoldenTolerance::Exact);
}

#[test]
fn golden_two_by_two_shared() {
    let files: Vec<String> = FOUR.iter().map(|n| data(n)).collect();
    golden_case(
        "two_by_two_shared",
        &files,
        &[
            "--panels",
            "2x2",
            "--share-x",
            "column",
            "--axes",
            "--grid",
            "--size",
            "16cmx12cm",
            "--dpi",
            "100",
            "--title",
            "Four quantities of one test",
            "--xlabel",
            "time (s)",
        ],
    );
}

#[test]
fn golden_strip_of_a_3d_and_two_2d_panels() {
    let files = [
        "examples/helix.txt",
        "examples/seed.csv",
        "examples/data.csv",
    ]
    .map(String::from);
    golden_case(
        "strip_3d_and_2d",
        &files,
        &[
            "--panels",
            "1x3",
            "--axes",
            "--size",
            "24cmx8cm",
            "--dpi",
            "100",
            "--panel-titles",
            "helix,seed,data",
        ],
    );
}

#[test]
fn golden_small_multiples() {
    let files: Vec<String> = (1..=6).map(|k| data(&format!("run{k}"))).collect();
    golden_case(
        "small_multiples",
        &files,
        &[
            "--panels",
            "3x2",
            "--share-x",
            "all",
            "--share-y",
            "all",
            "--axes",
            "--size",
            "12cmx15cm",
            "--dpi",
            "100",
            "--title",
            "Six runs",
            "--panel-labels",
            "A",
        ],
    );
}

#[test]
fn panel_by_group_draws_what_one_file_per_group_draws() {
    let dir = tempfile::tempdir().unwrap();
    let (by_group, by_file) = (dir.path().join("g.png"), dir.path().join("f.png"));
    let common = [
        "--share-x",
        "all",
        "--share-y",
        "all",
        "--axes",
        "--size",
        "12cmx15cm",
        "--dpi",
        "80",
        "--stroke-color",
        "#0072b2",
        "--panels",
        "3x2",
    ];
    let mut args = vec![
        "render",
        "tests/data/panels/six_groups.csv",
        "--group",
        "run",
    ];
    args.extend(["--panel-by", "group"]);
    args.extend(common);
    args.extend(["-o", by_group.to_str().unwrap()]);
    ok(&run(&args));
    let files: Vec<String> = (1..=6).map(|k| data(&format!("run{k}"))).collect();
    let mut args: Vec<&str> = vec!["render"];
    args.extend(files.iter().map(String::as_str));
    args.extend(common);
    args.extend(["-o", by_file.to_str().unwrap()]);
    ok(&run(&args));
    assert!(
        std::fs::read(&by_group).unwrap() == std::fs::read(&by_file).unwrap(),
        "--panel-by group and one file per group differ"
    );
    // Without --panels the grid is chosen and said; each group keeps its colour.
    let out = dir.path().join("chosen.png");
    let o = run(&[
        "render",
        "tests/data/panels/six_groups.csv",
        "--group",
        "run",
        "--panel-by",
        "group",
        "--share-y",
        "all",
        "--axes",
        "--size",
        "800x600",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    assert!(
        stderr(&o).contains("note: 6 groups: a 2x3 grid of panels"),
        "{}",
        stderr(&o)
    );
    // The errors: no --group, or several files.
    for (args, want) in [
        (
            vec![
                "render",
                "tests/data/panels/six_groups.csv",
                "--panel-by",
                "group",
            ],
            "--panel-by group needs --group COLUMN",
        ),
        (
            vec![
                "render",
                "examples/seed.csv",
                "examples/data.csv",
                "--panel-by",
                "series",
            ],
            "--panel-by series makes the panels of one point file, and 2 were given",
        ),
    ] {
        let mut args = args.clone();
        args.extend(["-o", out.to_str().unwrap()]);
        let r = run(&args);
        assert_eq!(r.status.code(), Some(2), "{args:?}");
        assert!(stderr(&r).contains(want), "{}", stderr(&r));
    }
}

#[test]
fn a_style_files_panel_sections_set_one_panels_options() {
    let dir = tempfile::tempdir().unwrap();
    let style = dir.path().join("panels.toml");
    let out = dir.path().join("fig.svg");
    let files: Vec<String> = FOUR.iter().map(|n| data(n)).collect();
    let render = |extra: &[&str]| {
        let mut args: Vec<&str> = vec!["render"];
        args.extend(files.iter().map(String::as_str));
        args.extend(["--panels", "2x2", "--axes", "--svg-text", "text", "--style"]);
        args.push(style.to_str().unwrap());
        args.extend_from_slice(extra);
        args.extend(["-o", out.to_str().unwrap()]);
        run(&args)
    };
    std::fs::write(
        &style,
        "grid = true\n\n[panel.2]\ntitle = \"stress (MPa)\"\nmarker = \"square\"\nstroke-color = \"C3\"\n",
    )
    .unwrap();
    ok(&render(&[]));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains(">stress (MPa)<") && svg.contains(">strain<"),
        "panel 2's title"
    );
    assert!(svg.contains("#d62728"), "panel 2's colour, C3");
    // The errors name the file, the line and the section.
    for (text, want) in [
        (
            "[panel.2]\ncolour = \"red\"\n",
            "panels.toml:2: style file: [panel.2]: unknown key `colour`",
        ),
        (
            "[panel.5]\ngrid = true\n",
            "[panel.5], but the figure has 4 panels",
        ),
        (
            "[panel.x]\ngrid = true\n",
            "panels.toml:1: style file: [panel.x] is not a panel",
        ),
        (
            "[panel.1]\n\ndpi = 300\n",
            "panels.toml:3: style file: [panel.1]: unknown key `dpi` (a panel's size is the grid's",
        ),
        (
            "[panel.1]\nmarker = \"blob\"\n",
            "panels.toml:2: style file: [panel.1] key marker",
        ),
    ] {
        std::fs::write(&style, text).unwrap();
        let _ = std::fs::remove_file(&out);
        let r = render(&[]);
        assert_eq!(r.status.code(), Some(2), "{text}: {}", stderr(&r));
        assert!(stderr(&r).contains(want), "{text}: {}", stderr(&r));
        assert!(!out.exists());
    }
    // One plot does not use them, and says so.
    std::fs::write(&style, "[panel.1]\ngrid = true\n").unwrap();
    let png = dir.path().join("one.png");
    let r = run(&[
        "render",
        "examples/seed.csv",
        "--style",
        style.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
    ]);
    ok(&r);
    assert!(
        stderr(&r).contains("its [panel.N] sections apply to the panels"),
        "{}",
        stderr(&r)
    );
}

#[test]
fn golden_six_groups_one_legend() {
    golden_case(
        "six_groups_one_legend",
        &["tests/data/panels/six_groups.csv".to_string()],
        &[
            "--group",
            "run",
            "--panel-by",
            "group",
            "--share-y",
            "all",
            "--panel-legend",
            "figure",
            "--axes",
            "--size",
            "16cmx11cm",
            "--dpi",
            "80",
        ],
    );
}

#[test]
fn one_figure_legend_names_each_series_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fig.svg");
    let o = run(&[
        "render",
        "tests/data/panels/six_groups.csv",
        "--group",
        "run",
        "--panel-by",
        "group",
        "--share-y",
        "all",
        "--panel-legend",
        "figure",
        "--legend",
        "--axes",
        "--svg-text",
        "text",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let svg = std::fs::read_to_string(&out).unwrap();
    // Each run's name: once as its panel's title, once in the one legend (the panels draw
    // none of their own, --legend or not).
    for k in 1..=6 {
        assert_eq!(svg.matches(&format!(">run{k}<")).count(), 2, "run{k}");
    }
    // Files whose series have no names: no legend, and a note says why.
    let o = run(&[
        "render",
        "examples/seed.csv",
        "examples/data.csv",
        "--panel-legend",
        "figure",
        "-o",
        dir.path().join("f.png").to_str().unwrap(),
    ]);
    ok(&o);
    assert!(
        stderr(&o).contains("no panel names a series"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_librarys_panels_builder_draws_what_the_cli_draws() {
    use splinefig::{CurveStyle, Figure};
    let points = |n: &str| {
        let f = splinefig::read_points(root().join(data(n)), &Default::default()).unwrap();
        f.curves[0].points_2d().unwrap()
    };
    let mut grid = Figure::new()
        .size("16cmx12cm")
        .dpi(100.0)
        .axes(true)
        .grid(true)
        .title("Four quantities of one test")
        .xlabel("time (s)")
        .panels(2, 2)
        .share_x(Share::Column);
    for name in FOUR {
        let pts = points(name);
        grid = grid.panel(|p| p.title(name).curve(&pts, CurveStyle::default()));
    }
    let png = grid.render_png().unwrap();
    let shown = std::fs::read(root().join("examples/panels_2x2.png")).unwrap();
    assert!(
        png == shown,
        "Figure::panels and the README's render --panels differ"
    );
    let layout = grid.layout().unwrap();
    assert_eq!(layout.frames[0][0], layout.frames[2][0]);
}

#[test]
fn legend_figure_and_legend_panel_are_the_legends_place() {
    let dir = tempfile::tempdir().unwrap();
    let draw = |name: &str, legend: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec![
            "render",
            "tests/data/panels/six_groups.csv",
            "--group",
            "run",
            "--panel-by",
            "group",
            "--svg-text",
            "text",
        ];
        args.extend_from_slice(legend);
        args.extend_from_slice(&["-o", out.to_str().unwrap()]);
        ok(&run(&args));
        std::fs::read_to_string(&out).unwrap()
    };
    // The spelling, with a space or an `=`, draws what --panel-legend draws.
    let spelled = draw("a.svg", &["--legend", "figure"]);
    assert_eq!(spelled, draw("b.svg", &["--legend=figure"]));
    assert_eq!(
        spelled,
        draw("c.svg", &["--legend", "--panel-legend", "figure"])
    );
    assert_eq!(spelled.matches(">run3<").count(), 2, "title and one legend");
    // --legend panel: a legend in each panel, the switch as it always was.
    let per_panel = draw("d.svg", &["--legend", "panel"]);
    assert_eq!(per_panel, draw("e.svg", &["--legend"]));
    assert_ne!(per_panel, spelled);
    // A point file after --legend is still a point file.
    let o = run(&[
        "render",
        "--legend",
        "examples/seed.csv",
        "-o",
        dir.path().join("one.png").to_str().unwrap(),
    ]);
    ok(&o);
    // One plot has no figure legend: the panel flags' error, naming the spelling.
    let o = run(&[
        "render",
        "examples/seed.csv",
        "--legend",
        "figure",
        "-o",
        dir.path().join("two.png").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--legend figure"), "{}", stderr(&o));
    // A point file named `figure` beside the word: the word wins, and a note says how to
    // name the file.
    std::fs::copy(root().join("examples/seed.csv"), dir.path().join("figure")).unwrap();
    std::fs::copy(root().join("examples/data.csv"), dir.path().join("b.csv")).unwrap();
    let o = run_in(
        dir.path(),
        &[
            "render", "b.csv", "b.csv", "--legend", "figure", "-o", "f.png",
        ],
        None,
    );
    ok(&o);
    assert!(stderr(&o).contains("write ./figure"), "{}", stderr(&o));
}
