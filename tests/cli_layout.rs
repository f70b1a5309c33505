//! The layout and series options from the command line, as a new user types them.

use crate::common::*;

fn png(o: &std::process::Output) -> image::RgbaImage {
    assert!(o.status.success(), "{}", stderr(o));
    image::load_from_memory(&o.stdout).unwrap().to_rgba8()
}

fn render(args: &[&str]) -> std::process::Output {
    let mut all = vec!["render"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["-o", "-"]);
    run(&all)
}

#[test]
fn negative_limits_need_no_equals_sign() {
    let o = render(&[
        "tests/data/negative.csv",
        "--axes",
        "--xlim",
        "-200,-60",
        "--ylim",
        "-160,-40",
    ]);
    png(&o);
    let o = render(&["examples/seed.csv", "--axes", "--xlim", "-0.02,0.1"]);
    png(&o);
    // Still a usage error when wrong.
    let o = render(&["examples/seed.csv", "--xlim", "-1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--xlim"), "{}", stderr(&o));
}

#[test]
fn a_six_by_one_inch_figure_with_axes_renders() {
    let o = render(&[
        "examples/seed.csv",
        "--axes",
        "--size",
        "6inx1in",
        "--dpi",
        "150",
    ]);
    let img = png(&o);
    assert_eq!((img.width(), img.height()), (900, 150));
}

#[test]
fn style_default_gives_the_real_defaults_at_any_dpi() {
    let text = ok(&run(&["style", "--default"]));
    assert!(text.contains("stroke-width = \"auto\""), "{text}");
    assert!(text.contains("marker-size = \"auto\""), "{text}");
    assert!(text.contains("margin = \"8pt\""), "{text}");
    // A comment line for every key.
    let keys = text.lines().filter(|l| l.contains(" = ")).count();
    let comments = text
        .lines()
        .filter(|l| l.starts_with("# ") && !l.contains(" = "))
        .count();
    assert!(comments >= keys / 2, "{keys} keys, {comments} comments");
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("default.toml");
    std::fs::write(&file, &text).unwrap();
    let f = file.to_str().unwrap();
    let flags = png(&render(&["examples/seed.csv", "--dpi", "300", "--axes"]));
    let styled = png(&render(&[
        "examples/seed.csv",
        "--style",
        f,
        "--dpi",
        "300",
        "--axes",
    ]));
    assert!(
        flags == styled,
        "the default style file at 300 dpi is the default at 300 dpi"
    );
    // dpi from the file converts the file's lengths as a flag would.
    let with_dpi = text.replace("dpi = 96", "dpi = 300");
    std::fs::write(&file, with_dpi).unwrap();
    let styled = png(&render(&["examples/seed.csv", "--style", f, "--axes"]));
    assert!(flags == styled);
}

#[test]
fn style_files_take_lengths_with_units_as_the_flags_do() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(
        &file,
        "stroke-width = \"1.5pt\"\nmarker-size = \"3mm\"\nmargin = \"0.2in\"\n",
    )
    .unwrap();
    let a = png(&render(&[
        "examples/seed.csv",
        "--style",
        file.to_str().unwrap(),
        "--dpi",
        "200",
    ]));
    let b = png(&render(&[
        "examples/seed.csv",
        "--stroke-width",
        "1.5pt",
        "--marker-size",
        "3mm",
        "--margin",
        "0.2in",
        "--dpi",
        "200",
    ]));
    assert!(a == b);
    // What the flag refuses, the file refuses, naming the key and line.
    std::fs::write(&file, "width = 10\nstroke-width = \"-2pt\"\n").unwrap();
    let o = render(&["examples/seed.csv", "--style", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("s.toml:2: style file: key stroke-width"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn log_scales_minor_ticks_and_their_errors() {
    let lin = png(&render(&["tests/data/layout/decay.csv", "--axes"]));
    let log = png(&render(&[
        "tests/data/layout/decay.csv",
        "--axes",
        "--yscale",
        "log",
    ]));
    assert!(lin != log);
    let both = render(&[
        "tests/data/layout/decay.csv",
        "--axes",
        "--xscale",
        "log",
        "--yscale",
        "log",
        "--minor-ticks",
    ]);
    png(&both);
    let o = render(&["tests/data/negative.csv", "--yscale", "log"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--yscale log needs positive y values"),
        "{}",
        stderr(&o)
    );
    assert!(o.stdout.is_empty());
    let o = render(&["tests/data/helix.txt", "--3d", "--xscale", "log"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("flat view"), "{}", stderr(&o));
    let o = render(&["examples/seed.csv", "--xscale", "ln"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn series_options_change_the_figure() {
    let base = png(&render(&[
        "tests/data/layout/five_runs.dat",
        "--axes",
        "--legend",
    ]));
    for extra in [
        &["--series-style", "auto"][..],
        &["--palette", "tableau10"],
        &["--palette", "grey"],
        &["--dash", "dotted"],
        &["--dash", "dashdot"],
        &["--stroke-color", "red,#0072b2,black"],
        &["--marker", "none"],
    ] {
        let mut args = vec!["tests/data/layout/five_runs.dat", "--axes", "--legend"];
        args.extend_from_slice(extra);
        let img = png(&render(&args));
        assert!(img != base, "{extra:?} changes nothing");
    }
    let o = render(&["tests/data/layout/five_runs.dat", "--dash", "wavy"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn three_d_axes_draw_a_box() {
    let plain = png(&render(&["tests/data/helix.txt", "--3d"]));
    let boxed = png(&render(&["tests/data/helix.txt", "--3d", "--axes"]));
    assert!(plain != boxed, "--axes is not ignored on a 3D view");
    // Dark box pixels far from the helix: the bottom-left corner region of the box.
    let dark = boxed
        .pixels()
        .filter(|p| p[0] < 80 && p[1] < 80 && p[2] < 80)
        .count();
    let dark_plain = plain
        .pixels()
        .filter(|p| p[0] < 80 && p[1] < 80 && p[2] < 80)
        .count();
    assert!(dark > dark_plain + 500, "{dark} vs {dark_plain}");
}

#[test]
fn dropped_labels_are_counted_in_a_warning() {
    let o = render(&[
        "tests/data/layout/lissajous_9612.csv",
        "--labels",
        "index",
        "--width",
        "300",
        "--height",
        "300",
    ]);
    png(&o);
    assert!(
        stderr(&o).contains("point labels left out"),
        "{}",
        stderr(&o)
    );
}

/// The PDF's MediaBox, points.
fn media_box(pdf: &[u8]) -> [f64; 4] {
    let text = String::from_utf8_lossy(pdf);
    let at = text.find("/MediaBox [").expect("a MediaBox") + "/MediaBox [".len();
    let end = text[at..].find(']').unwrap() + at;
    let v: Vec<f64> = text[at..end]
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    [v[0], v[1], v[2], v[3]]
}

#[test]
fn a_pdf_page_is_the_physical_size_asked_exactly() {
    // 8 cm x 6 cm at 300 dpi is 945 x 709 whole pixels, but the page is 8 cm x 6 cm.
    let o = render(&[
        "examples/seed.csv",
        "--axes",
        "--size",
        "8cmx6cm",
        "--dpi",
        "300",
        "--format",
        "pdf",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let [x0, y0, w, h] = media_box(&o.stdout);
    assert_eq!((x0, y0), (0.0, 0.0));
    assert!((w - 8.0 / 2.54 * 72.0).abs() < 1e-3, "{w}");
    assert!((h - 6.0 / 2.54 * 72.0).abs() < 1e-3, "{h}");
    // Inches too; sizes in pixels keep the page of their pixels at the dpi.
    let o = render(&["examples/seed.csv", "--size", "6inx1in", "--format", "pdf"]);
    let [_, _, w, h] = media_box(&o.stdout);
    assert!(
        (w - 432.0).abs() < 1e-3 && (h - 72.0).abs() < 1e-3,
        "{w} {h}"
    );
    let o = render(&["examples/seed.csv", "--size", "800x600", "--format", "pdf"]);
    let [_, _, w, h] = media_box(&o.stdout);
    assert_eq!((w, h), (600.0, 450.0));
}

#[test]
fn a_lone_unnamed_series_gets_no_legend_and_a_note() {
    let plain = render(&["examples/seed.csv", "--width", "400", "--height", "300"]);
    let legend = render(&[
        "examples/seed.csv",
        "--width",
        "400",
        "--height",
        "300",
        "--legend",
    ]);
    assert_eq!(png(&plain), png(&legend), "no \"curve 1\" box");
    assert!(
        stderr(&legend).contains("note: --legend: one series and no name for it"),
        "{}",
        stderr(&legend)
    );
    // Named on the command line, it gets its legend.
    let named = render(&[
        "examples/seed.csv",
        "--width",
        "400",
        "--height",
        "300",
        "--legend",
        "--name",
        "Run A",
    ]);
    assert_ne!(png(&plain), png(&named));
    assert!(!stderr(&named).contains("no legend"), "{}", stderr(&named));
}

#[test]
fn names_from_the_command_line_replace_the_file_s_in_order() {
    let args = |names: &str| {
        render(&[
            "tests/data/blocks.txt",
            "--width",
            "500",
            "--height",
            "300",
            "--legend",
            "--names",
            names,
        ])
    };
    // blocks.txt names its series first, second, third: renaming two changes the figure,
    // naming them as the file does changes nothing.
    let file = render(&[
        "tests/data/blocks.txt",
        "--width",
        "500",
        "--height",
        "300",
        "--legend",
    ]);
    assert_eq!(png(&args("first,second,third")), png(&file));
    assert_ne!(png(&args("Left,Right")), png(&file));
    let o = args("A,B,C,D");
    png(&o);
    assert!(
        stderr(&o).contains("--names gives 4 names for 3 series: \"D\" not used"),
        "{}",
        stderr(&o)
    );
    let o = args("A,,B");
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("has an empty name"), "{}", stderr(&o));
    let o = render(&["examples/seed.csv", "--name", "a", "--names", "b"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn a_legend_name_cut_to_fit_is_named_in_a_warning() {
    let o = render(&[
        "examples/seed.csv",
        "--width",
        "400",
        "--height",
        "300",
        "--legend",
        "--name",
        "A very long series name that goes on and on and on",
    ]);
    png(&o);
    assert!(
        stderr(&o).contains("warning: legend: the name of series 1 (\"A very long series name"),
        "{}",
        stderr(&o)
    );
    let o = render(&["examples/seed.csv", "--legend", "--name", "Short"]);
    png(&o);
    assert!(!stderr(&o).contains("is cut"), "{}", stderr(&o));
}

#[test]
fn marker_auto_keeps_room_only_for_markers_it_draws() {
    // 2 000 random-walk points at 400x300: too close for markers, so `auto` draws none and
    // the figure is exactly the one `--marker none` gives (no half-marker border).
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("x,y\n");
    let (mut x, mut y, mut seed) = (0.0f64, 0.0f64, 12345u64);
    for _ in 0..2000 {
        for v in [&mut x, &mut y] {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *v += ((seed >> 33) as f64 / (1u64 << 31) as f64) * 2.0 - 1.0;
        }
        csv.push_str(&format!("{x:.4},{y:.4}\n"));
    }
    let walk = dir.path().join("walk.csv");
    std::fs::write(&walk, csv).unwrap();
    let walk = walk.to_str().unwrap();
    let size = ["--width", "400", "--height", "300"];
    let with = |m: &[&str]| {
        let mut a = vec![walk];
        a.extend_from_slice(&size);
        a.extend_from_slice(m);
        png(&render(&a))
    };
    assert_eq!(with(&[]), with(&["--marker", "none"]));
    assert_eq!(with(&["--axes"]), with(&["--axes", "--marker", "none"]));
    // Sparse points: `auto` draws circles, with their room.
    let seed = |m: &[&str]| {
        let mut a = vec!["examples/seed.csv"];
        a.extend_from_slice(&size);
        a.extend_from_slice(m);
        png(&render(&a))
    };
    assert_eq!(seed(&[]), seed(&["--marker", "circle"]));
    assert_ne!(seed(&[]), seed(&["--marker", "none"]));
}

#[test]
fn aspect_auto_fills_when_equal_scales_would_leave_most_of_the_plot_empty() {
    let dir = tempfile::tempdir().unwrap();
    // A damped oscillation over 30 units of x with y within +-1: equal scales at 6 in x 3 in
    // would use about a sixth of the plot's height.
    let series = dir.path().join("series.csv");
    let text: String = std::iter::once("x,y\n".to_string())
        .chain((0..300).map(|i| {
            let t = f64::from(i) * 0.1;
            format!("{t:.2},{:.5}\n", t.sin() * (-0.005 * f64::from(i)).exp())
        }))
        .collect();
    std::fs::write(&series, text).unwrap();
    let s = series.to_str().unwrap();
    let auto = render(&[s, "--size", "6inx3in", "--axes", "-v"]);
    let fill = render(&[s, "--size", "6inx3in", "--axes", "--aspect", "fill"]);
    let equal = render(&[s, "--size", "6inx3in", "--axes", "--aspect", "equal"]);
    assert!(png(&auto) == png(&fill), "auto chose fill");
    assert!(png(&auto) != png(&equal), "fill differs from equal");
    assert!(
        stderr(&auto).contains("note: --aspect auto: equal scales would leave more than half"),
        "{}",
        stderr(&auto)
    );
    assert!(
        !stderr(&fill).contains("--aspect auto"),
        "{}",
        stderr(&fill)
    );
    assert!(
        !stderr(&equal).contains("--aspect auto"),
        "{}",
        stderr(&equal)
    );
    // A circle fills a 4:3 figure's height with one scale: auto keeps it, silently.
    let circle = dir.path().join("circle.csv");
    let text: String = (0..=24)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::PI / 12.0;
            format!("{:.6},{:.6}\n", a.cos(), a.sin())
        })
        .collect();
    std::fs::write(&circle, text).unwrap();
    let c = circle.to_str().unwrap();
    let auto = render(&[c, "--width", "400", "--height", "300", "--axes"]);
    let forced = render(&[
        c, "--width", "400", "--height", "300", "--axes", "--aspect", "equal",
    ]);
    assert!(png(&auto) == png(&forced), "auto kept equal scales");
    assert!(
        !stderr(&auto).contains("--aspect auto"),
        "{}",
        stderr(&auto)
    );
}

#[test]
fn the_readme_figure_pictures_are_what_their_commands_make() {
    let dir = tempfile::tempdir().unwrap();
    let mut updated = Vec::new();
    let cases: [(&str, &[&str]); 10] = [
        (
            "examples/journal_8x6cm.png",
            &[
                "examples/response.dat",
                "--size",
                "8.5cmx6cm",
                "--dpi",
                "300",
                "--axes",
                "--legend",
                "--title",
                "Damped response, $\\zeta = 0.15$",
                "--xlabel",
                "$t$ (s)",
                "--ylabel",
                "$u/u_{0}$",
            ],
        ),
        (
            "examples/survey_3d.png",
            &[
                "examples/survey3d.csv",
                "--3d",
                "--axes",
                "--xlabel",
                "easting (m)",
                "--ylabel",
                "northing (m)",
                "--size",
                "12cmx9cm",
                "--dpi",
                "150",
            ],
        ),
        (
            "examples/power_loglog.png",
            &[
                "examples/power.csv",
                "--axes",
                "--grid",
                "--xscale",
                "log",
                "--yscale",
                "log",
                "--xlabel",
                "frequency (Hz)",
                "--ylabel",
                "power (W)",
                "--size",
                "12cmx9cm",
                "--dpi",
                "150",
            ],
        ),
        (
            "examples/hourly_3days.png",
            &[
                "examples/hourly.csv",
                "--axes",
                "--grid",
                "--ylabel",
                "temperature (°C)",
                "--size",
                "16cmx6cm",
                "--dpi",
                "150",
            ],
        ),
        (
            "examples/nile_smooth.png",
            &[
                "examples/nile.csv",
                "--param",
                "x",
                "--smooth",
                "auto",
                "--interpolant",
                "--axes",
                "--legend",
                "--xlabel",
                "year",
                "--ylabel",
                "flow ($10^8$ m$^3$)",
                "--title",
                "Nile at Aswan, smoothed by GCV",
                "--size",
                "16cmx8cm",
                "--dpi",
                "150",
            ],
        ),
        (
            "examples/airfoil_8x6cm.png",
            &[
                "tests/data/airfoils/naca2412_selig.dat",
                "--param",
                "chord",
                "--axes",
                "--aspect",
                "equal",
                "--size",
                "8cmx6cm",
                "--dpi",
                "300",
            ],
        ),
        (
            "examples/log_decay.png",
            &[
                "tests/data/layout/decay.csv",
                "--axes",
                "--grid",
                "--yscale",
                "log",
                "--xlabel",
                "time (s)",
                "--ylabel",
                "counts",
                "--width",
                "600",
                "--height",
                "400",
            ],
        ),
        (
            "examples/dates.png",
            &[
                "examples/seasonal.csv",
                "--axes",
                "--grid",
                "--ylabel",
                "level (ppm)",
                "--width",
                "800",
                "--height",
                "360",
            ],
        ),
        (
            "examples/panels_2x2.png",
            &[
                "tests/data/panels/strain.csv",
                "tests/data/panels/stress.csv",
                "tests/data/panels/temperature.csv",
                "tests/data/panels/load.csv",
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
        ),
        (
            "examples/strip.png",
            &[
                "examples/signal.csv",
                "--axes",
                "--size",
                "6inx1in",
                "--dpi",
                "150",
            ],
        ),
    ];
    for (picture, args) in cases {
        let out = dir.path().join("p.png");
        let mut all = vec!["render"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["-o", out.to_str().unwrap()]);
        let o = run(&all);
        assert!(o.status.success(), "{}", stderr(&o));
        let made = image::open(&out).unwrap().to_rgba8();
        if std::env::var_os("UPDATE_GOLDEN").is_some() {
            // Regenerate the README's pictures, as the goldens are (look at each after).
            std::fs::copy(&out, root().join(picture)).unwrap();
            updated.push(picture);
            continue;
        }
        let shown = image::open(root().join(picture)).unwrap().to_rgba8();
        assert!(
            made == shown,
            "{picture} is not what its command makes (UPDATE_GOLDEN=1 rewrites it)"
        );
    }
    assert!(
        updated.is_empty(),
        "UPDATE_GOLDEN: rewrote {updated:?}; look at them, then run again without it"
    );
}

/// The issue's figure: the article's points with axes and grid at 1600x1200. matplotlib 3.11
/// writes 59 964 bytes for the same figure (benches/peers/png_size.py); the default PNG may be
/// at most 1.3x that.
#[test]
fn the_default_png_is_rgb_and_within_1_3x_matplotlib() {
    let args = [
        "examples/seed.csv",
        "--axes",
        "--grid",
        "--width",
        "1600",
        "--height",
        "1200",
    ];
    let fast = render(&args);
    let bytes = &fast.stdout;
    assert!(fast.status.success(), "{}", stderr(&fast));
    assert!(bytes.len() <= 78_000, "{} bytes", bytes.len());
    // Colour type (IHDR byte 25): 2 = RGB, 6 = RGBA.
    assert_eq!(bytes[25], 2);
    let mut fastest_args = args.to_vec();
    fastest_args.extend_from_slice(&["--compression", "fastest"]);
    let fastest = render(&fastest_args);
    assert!(fastest.status.success(), "{}", stderr(&fastest));
    assert_eq!(fastest.stdout[25], 6);
    assert!(fastest.stdout.len() > bytes.len());
    assert!(
        png(&fast) == png(&fastest),
        "the levels draw different pixels"
    );
    // A transparent background keeps its alpha at the default level.
    let mut clear = args.to_vec();
    clear.extend_from_slice(&["--background", "transparent"]);
    let o = render(&clear);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(o.stdout[25], 6);
    assert_eq!(png(&o).get_pixel(0, 0)[3], 0);
}

/// `$...$` in a label: its Latin letters italic (DejaVu Sans Oblique), the rest upright; `\$`
/// a dollar sign.
#[test]
fn math_in_labels_sets_letters_in_italic() {
    let d = tempfile::tempdir().unwrap();
    let svg = d.path().join("m.svg");
    let o = run(&[
        "render",
        "examples/seed.csv",
        "--axes",
        "--xlabel",
        "$t$ (s)",
        "--ylabel",
        "cost (\\$)",
        "--svg-text",
        "text",
        "-o",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains(r#"font-style="italic">t</tspan>"#),
        "no italic t"
    );
    assert!(text.contains(">cost ($)</tspan>"), "the dollar sign");
    assert!(text.contains(">(s)</tspan>") || text.contains("> (s)</tspan>"));
    // The PNG draws other pixels for $t$ than for a plain t.
    let math = render(&["examples/seed.csv", "--axes", "--xlabel", "$t$ (s)"]);
    let plain = render(&["examples/seed.csv", "--axes", "--xlabel", "t (s)"]);
    assert!(png(&math) != png(&plain));
}
