//! The library's front door used as a program would: `Figure` draws exactly what the CLI
//! draws, from a file or from points in memory; `Spline` fits what `fit` fits.

use crate::common::{ok, root, run_in};
use splinefig::{
    Color, CurveStyle, EndCondition, Error, Figure, FitOptions, Parameterization, Point2,
    ReadOptions, Spline, read_points,
};

const POINTS: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [1.0, 2.0],
    [2.5, 3.0],
    [4.0, 1.5],
    [5.0, 3.5],
    [7.0, 0.5],
];

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = root().join("target/library_api").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn csv() -> String {
    POINTS
        .iter()
        .map(|p| format!("{},{}\n", p[0], p[1]))
        .collect()
}

#[test]
fn a_figure_of_a_file_is_the_cli_render_byte_for_byte() {
    let dir = scratch("file");
    std::fs::write(dir.join("p.csv"), csv()).unwrap();
    let flags = [
        "--axes",
        "--grid",
        "--title",
        "Seed $x^2$",
        "--size",
        "8cmx6cm",
        "--dpi",
        "150",
        "--bc",
        "not-a-knot",
        "--param",
        "centripetal",
    ];
    for ext in ["png", "svg", "pdf"] {
        let out = format!("cli.{ext}");
        let mut args = vec!["render", "p.csv", "-o", &out];
        args.extend(flags);
        ok(&run_in(&dir, &args, None));
        let file = read_points(dir.join("p.csv"), &ReadOptions::default()).unwrap();
        let mut figure = Figure::from_points_file(file).fit(FitOptions {
            parameterization: Parameterization::Centripetal,
            end_condition: EndCondition::NotAKnot,
            ..FitOptions::default()
        });
        for (name, value) in [
            ("axes", "true"),
            ("grid", "true"),
            ("title", "Seed $x^2$"),
            ("size", "8cmx6cm"),
            ("dpi", "150"),
        ] {
            figure = figure.set(name, value).unwrap();
        }
        let lib = dir.join(format!("lib.{ext}"));
        figure.save(&lib).unwrap();
        let (a, b) = (
            std::fs::read(dir.join(&out)).unwrap(),
            std::fs::read(&lib).unwrap(),
        );
        assert!(a == b, "{ext}: the library's figure differs from the CLI's");
    }
}

#[test]
fn points_in_memory_and_a_fitted_spline_draw_what_the_file_draws() {
    let dir = scratch("memory");
    std::fs::write(dir.join("p.csv"), csv()).unwrap();
    ok(&run_in(
        &dir,
        &[
            "render", "p.csv", "-o", "cli.png", "--axes", "--size", "600x400",
        ],
        None,
    ));
    let cli = std::fs::read(dir.join("cli.png")).unwrap();
    let base = || Figure::new().axes(true).size("600x400");
    let tuples: Vec<(f64, f64)> = POINTS.iter().map(|p| (p[0], p[1])).collect();
    let from_points = base()
        .curve(&tuples, CurveStyle::default())
        .render_png()
        .unwrap();
    assert!(from_points == cli, "points in memory draw another figure");
    let spline = Spline::fit(&POINTS, FitOptions::default()).unwrap();
    let from_spline = base()
        .curve(&spline, CurveStyle::default())
        .render_png()
        .unwrap();
    assert!(from_spline == cli, "a fitted spline draws another figure");
}

#[test]
fn curve_styles_name_and_colour_their_curves() {
    let red = Color::hex(0xff0000);
    let image = Figure::new()
        .size("300x200")
        .set("marker", "none")
        .unwrap()
        .curve(POINTS, CurveStyle::named("a").color(red))
        .render_image()
        .unwrap();
    let reds = image
        .data
        .chunks_exact(4)
        .filter(|p| p[0] > 200 && p[1] < 40 && p[2] < 40)
        .count();
    assert!(reds > 100, "the curve is drawn red: {reds} red pixels");
    // The second curve, without a colour, keeps the palette's second colour.
    let two = Figure::new()
        .size("300x200")
        .curve(POINTS, CurveStyle::named("a").color(red))
        .curve([(0.0, 3.0), (7.0, 3.0)], CurveStyle::named("b"));
    let svg = String::from_utf8(two.render_svg().unwrap()).unwrap();
    assert!(svg.contains("#ff0000"), "first curve red");
    assert!(
        svg.contains("#d55e00"),
        "second curve the palette's second colour"
    );
}

#[test]
fn mistakes_are_errors_that_say_what_and_where() {
    let e = Figure::new().set("strok-color", "red").unwrap_err();
    assert!(e.to_string().contains("did you mean `stroke-color`"), "{e}");
    let e = Figure::new().set("dpi", "-3").unwrap_err();
    assert!(matches!(e, Error::InvalidOption(_)), "{e}");
    let e = Figure::new()
        .curve(POINTS, CurveStyle::default())
        .save("figure")
        .unwrap_err();
    assert!(e.to_string().contains("no output format"), "{e}");
    // A fitted spline cannot follow the log-space fit of a log axis: said, not drawn wrong.
    let spline = Spline::fit(&[[1.0, 1.0], [10.0, 100.0]], FitOptions::default()).unwrap();
    let e = Figure::new()
        .set("yscale", "log")
        .unwrap()
        .curve(&spline, CurveStyle::default())
        .render_png()
        .unwrap_err();
    assert!(e.to_string().contains("log axis"), "{e}");
    // A point that is not a number names its position.
    let e = Spline::fit(
        &[Point2::new(0.0, 0.0), Point2::new(1.0, f64::INFINITY)],
        FitOptions::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("points:2"), "{e}");
}
