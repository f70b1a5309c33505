//! Golden images of the renderer: `golden/render/<case>.png` for the test `render::<case>`.
//! Small figures (400x300) of the shipped example and of tests/data, through the library's
//! golden helper (`UPDATE_GOLDEN=1` or `=new` to update; see `splinefig::golden`).

use std::path::Path;

use crate::common::root;
use crate::common::{fit_file, render_file};
use splinefig::golden::{GoldenTolerance, assert_matches};
use splinefig::{
    Color, EndCondition, FitOptions, Parameterization, ReadOptions, Style, fit::FittedFile,
    fit::fit_point_file, read_points, style::MarkerShape, view::Aspect, view::View,
};

fn small() -> Style {
    Style {
        view: splinefig::view::ViewOptions {
            width: 400,
            height: 300,
            margin: 20.0,
            ..Default::default()
        },
        ..Style::default()
    }
}

/// Reads and fits `input` as the CLI does for `style` (in a log axis' space).
fn fit_for(input: &str, read: &ReadOptions, fit: FitOptions, style: &Style) -> FittedFile {
    let points = read_points(root().join(input), read).unwrap();
    fit_point_file(&points, style.file_fit(fit, points.dim())).unwrap()
}

fn render_case(case: &str, input: &str, fit: FitOptions, style: Style) {
    let file = fit_for(input, &ReadOptions::default(), fit, &style);
    let image = render_file(&file, &style).unwrap();
    assert_matches(&format!("render/{case}"), &image, GoldenTolerance::Exact);
}

fn natural() -> FitOptions {
    FitOptions::default()
}

mod render {
    use super::*;

    #[test]
    fn seed_default() {
        render_case("seed_default", "examples/seed.csv", natural(), small());
    }

    fn marker(case: &str, shape: MarkerShape) {
        let style = Style {
            marker: shape,
            marker_size: 16.0,
            marker_color: Some(Color::rgb(213, 94, 0)),
            ..small()
        };
        render_case(case, "examples/seed.csv", natural(), style);
    }

    #[test]
    fn marker_circle() {
        marker("marker_circle", MarkerShape::Circle);
    }
    #[test]
    fn marker_square() {
        marker("marker_square", MarkerShape::Square);
    }
    #[test]
    fn marker_diamond() {
        marker("marker_diamond", MarkerShape::Diamond);
    }
    #[test]
    fn marker_triangle() {
        marker("marker_triangle", MarkerShape::Triangle);
    }
    #[test]
    fn marker_cross() {
        marker("marker_cross", MarkerShape::Cross);
    }
    #[test]
    fn marker_plus() {
        marker("marker_plus", MarkerShape::Plus);
    }

    #[test]
    fn mark_start() {
        let style = Style {
            mark_start: Some(MarkerShape::Square),
            marker_size: 14.0,
            ..small()
        };
        render_case("mark_start", "examples/seed.csv", natural(), style);
    }

    #[test]
    fn control_polygon() {
        render_case(
            "control_polygon",
            "examples/seed.csv",
            natural(),
            Style {
                polygon: true,
                ..small()
            },
        );
    }

    #[test]
    fn closed_curve() {
        let fit = FitOptions {
            end_condition: EndCondition::Periodic,
            ..natural()
        };
        render_case(
            "closed_curve",
            "tests/data/pentagon.csv",
            fit,
            Style {
                polygon: true,
                ..small()
            },
        );
    }

    fn param(case: &str, p: Parameterization) {
        let fit = FitOptions {
            parameterization: p,
            ..natural()
        };
        render_case(
            case,
            "tests/data/uneven.csv",
            fit,
            Style {
                // Shapes compared across parameterizations: one scale on both axes.
                polygon: true,
                view: splinefig::view::ViewOptions {
                    aspect: Aspect::Equal,
                    ..small().view
                },
                ..small()
            },
        );
    }

    #[test]
    fn uneven_uniform() {
        param("uneven_uniform", Parameterization::Uniform);
    }
    #[test]
    fn uneven_chord() {
        param("uneven_chord", Parameterization::ChordLength);
    }
    #[test]
    fn uneven_centripetal() {
        param("uneven_centripetal", Parameterization::Centripetal);
    }

    #[test]
    fn helix_iso() {
        let style = Style {
            marker_size: 8.0,
            view: splinefig::view::ViewOptions {
                projection: Some(View::Iso),
                ..(small()).view
            },
            ..small()
        };
        render_case("helix_iso", "tests/data/helix.txt", natural(), style);
    }

    #[test]
    fn several_curves() {
        render_case(
            "several_curves",
            "tests/data/blocks.txt",
            natural(),
            small(),
        );
    }

    #[test]
    fn thick_stroke() {
        render_case(
            "thick_stroke",
            "examples/seed.csv",
            natural(),
            Style {
                stroke_width: 14.0,
                ..small()
            },
        );
    }

    #[test]
    fn transparent_background() {
        render_case(
            "transparent_background",
            "examples/seed.csv",
            natural(),
            Style {
                background: Color::TRANSPARENT,
                ..small()
            },
        );
    }

    #[test]
    fn survey_coordinates() {
        render_case(
            "survey_coordinates",
            "tests/data/survey.csv",
            natural(),
            // A map: one scale on both axes.
            Style {
                view: splinefig::view::ViewOptions {
                    aspect: Aspect::Equal,
                    ..(small()).view
                },
                ..small()
            },
        );
    }

    #[test]
    fn fixed_window_clips() {
        let style = Style {
            view: splinefig::view::ViewOptions {
                xlim: Some([2500.0, 4500.0]),
                ylim: Some([1200.0, 2400.0]),
                ..(small()).view
            },
            ..small()
        };
        render_case("fixed_window_clips", "examples/seed.csv", natural(), style);
    }
}

mod axes {
    use super::*;

    fn with_axes() -> Style {
        Style {
            axes: true,
            grid: true,
            marker_size: 8.0,
            stroke_width: 2.0,
            ..small()
        }
    }

    fn case(name: &str, input: &str, style: Style) {
        let file = fit_for(
            input,
            &ReadOptions::default(),
            FitOptions::default(),
            &style,
        );
        let image = render_file(&file, &style).unwrap();
        assert_matches(&format!("axes/{name}"), &image, GoldenTolerance::Exact);
    }

    #[test]
    fn seed_axes_grid_labels() {
        let style = Style {
            title: Some("The article's six points".into()),
            xlabel: Some("x".into()),
            ylabel: Some("y".into()),
            ..with_axes()
        };
        case("seed_axes_grid_labels", "examples/seed.csv", style);
    }

    #[test]
    fn survey_scale() {
        case(
            "survey_scale",
            "tests/data/survey.csv",
            Style {
                xlabel: Some("east (m)".into()),
                view: splinefig::view::ViewOptions {
                    aspect: Aspect::Equal,
                    ..(with_axes()).view
                },
                ..with_axes()
            },
        );
    }

    #[test]
    fn tiny_range() {
        case("tiny_range", "tests/data/tiny_range.csv", with_axes());
    }

    #[test]
    fn negative_range() {
        case("negative_range", "tests/data/negative.csv", with_axes());
    }

    #[test]
    fn style_file() {
        let mut style = Style::default();
        splinefig::options::StyleFile::read(&root().join("tests/data/styles/report.toml"))
            .unwrap()
            .apply(&mut style, "report.toml")
            .unwrap();
        case("style_file", "examples/seed.csv", style);
    }

    #[test]
    fn legend_three_curves() {
        case(
            "legend_three_curves",
            "tests/data/blocks.txt",
            Style {
                legend: true,
                ..with_axes()
            },
        );
    }

    #[test]
    fn point_labels() {
        let style = Style {
            labels: Some(splinefig::style::PointLabels::Index),
            axes: false,
            grid: false,
            ..with_axes()
        };
        case("point_labels", "examples/seed.csv", style);
    }

    #[test]
    fn overlay_tangents() {
        case(
            "overlay_tangents",
            "examples/seed.csv",
            Style {
                tangents: true,
                axes: false,
                grid: false,
                view: splinefig::view::ViewOptions {
                    aspect: Aspect::Equal,
                    ..(with_axes()).view
                },
                ..with_axes()
            },
        );
    }

    #[test]
    fn overlay_curvature_comb() {
        case(
            "overlay_curvature_comb",
            "examples/seed.csv",
            Style {
                curvature_comb: true,
                axes: false,
                grid: false,
                ..with_axes()
            },
        );
    }

    #[test]
    fn overlay_knots() {
        case(
            "overlay_knots",
            "tests/data/uneven.csv",
            Style {
                knots: true,
                marker: MarkerShape::None,
                axes: false,
                grid: false,
                view: splinefig::view::ViewOptions {
                    aspect: Aspect::Equal,
                    ..(with_axes()).view
                },
                ..with_axes()
            },
        );
    }

    #[test]
    fn dpi_100() {
        case(
            "dpi_100",
            "examples/seed.csv",
            Style {
                dpi: 100.0,
                title: Some("100 dpi".into()),
                ..with_axes()
            },
        );
    }

    #[test]
    fn dpi_300() {
        let style = Style {
            dpi: 300.0,
            stroke_width: 6.0,
            marker_size: 24.0,
            title: Some("300 dpi".into()),
            view: splinefig::view::ViewOptions {
                width: 1200,
                height: 900,
                margin: 60.0,
                ..(with_axes()).view
            },
            ..with_axes()
        };
        case("dpi_300", "examples/seed.csv", style);
    }
}

/// Figures whose layout needs no fixing by hand: labels, overlays, legends, log axes, 3D
/// axes, dense data and series styles.
mod layout {
    use super::*;
    use splinefig::{
        style::Dash, style::Palette, style::PointLabels, style::SeriesStyle, view::Scale,
    };

    fn case_with(name: &str, input: &str, read: ReadOptions, fit: FitOptions, style: Style) {
        let file = fit_for(input, &read, fit, &style);
        let image = render_file(&file, &style).unwrap();
        assert_matches(&format!("layout/{name}"), &image, GoldenTolerance::Exact);
    }

    fn case(name: &str, input: &str, style: Style) {
        case_with(name, input, ReadOptions::default(), natural(), style);
    }

    fn sized(width: u32, height: u32) -> Style {
        Style {
            view: splinefig::view::ViewOptions {
                width,
                height,
                ..Default::default()
            },
            ..Style::default()
        }
    }

    fn three_d() -> ReadOptions {
        ReadOptions {
            three_d: true,
            ..ReadOptions::default()
        }
    }

    /// The README's figure: coordinate labels, all three overlays and a legend.
    #[test]
    fn labels_overlays_legend() {
        case(
            "labels_overlays_legend",
            "examples/seed.csv",
            Style {
                axes: true,
                grid: true,
                labels: Some(PointLabels::Coords),
                tangents: true,
                curvature_comb: true,
                knots: true,
                legend: true,
                title: Some("The article's six points".into()),
                // A lone series has a legend only when it has a name.
                names: vec!["natural spline".into()],
                ..sized(800, 560)
            },
        );
    }

    /// The README's 3D figure: an axis box with ticks and labels.
    #[test]
    fn helix_axes_box() {
        case_with(
            "helix_axes_box",
            "tests/data/helix.txt",
            three_d(),
            natural(),
            Style {
                axes: true,
                title: Some("Helix, isometric view".into()),
                ..sized(600, 600)
            },
        );
    }

    #[test]
    fn trefoil_halo() {
        case_with(
            "trefoil_halo",
            "tests/data/layout/trefoil.txt",
            three_d(),
            FitOptions {
                end_condition: EndCondition::Periodic,
                ..natural()
            },
            Style {
                marker: MarkerShape::None,
                stroke_width: 4.0,
                axes: true,
                view: splinefig::view::ViewOptions {
                    projection: Some(View::Angles {
                        azimuth: 30.0,
                        elevation: 70.0,
                    }),
                    ..(sized(500, 500)).view
                },
                ..sized(500, 500)
            },
        );
    }

    #[test]
    fn log_decay() {
        case(
            "log_decay",
            "tests/data/layout/decay.csv",
            Style {
                axes: true,
                grid: true,
                xlabel: Some("time (s)".into()),
                ylabel: Some("counts".into()),
                view: splinefig::view::ViewOptions {
                    yscale: Scale::Log,
                    ..(sized(500, 360)).view
                },
                ..sized(500, 360)
            },
        );
    }

    #[test]
    fn series_auto_grey() {
        case(
            "series_auto_grey",
            "tests/data/layout/five_runs.dat",
            Style {
                axes: true,
                legend: true,
                series_style: SeriesStyle::Auto,
                palette: Palette::Grey,
                ..sized(500, 360)
            },
        );
    }

    #[test]
    fn dashed_minor_ticks_colours() {
        case(
            "dashed_minor_ticks_colours",
            "tests/data/layout/five_runs.dat",
            Style {
                axes: true,
                minor_ticks: true,
                dash: Dash::DashDot,
                stroke_colors: vec![Color::rgb(213, 94, 0), Color::rgb(0, 114, 178)],
                ..sized(500, 360)
            },
        );
    }

    #[test]
    fn dense_auto_markers() {
        case(
            "dense_auto_markers",
            "tests/data/layout/lissajous_9612.csv",
            sized(400, 400),
        );
    }

    #[test]
    fn wide_short() {
        case(
            "wide_short",
            "tests/data/negative.csv",
            Style {
                axes: true,
                view: splinefig::view::ViewOptions {
                    aspect: splinefig::view::Aspect::Fill,
                    ..(sized(576, 96)).view
                },
                ..sized(576, 96)
            },
        );
    }

    #[test]
    fn legend_many_series() {
        case(
            "legend_many_series",
            "tests/data/layout/many_series.dat",
            Style {
                axes: true,
                legend: true,
                ..sized(500, 300)
            },
        );
    }

    #[test]
    fn one_axis_window() {
        case(
            "one_axis_window",
            "examples/seed.csv",
            Style {
                axes: true,
                grid: true,
                view: splinefig::view::ViewOptions {
                    xlim: Some([2500.0, 4500.0]),
                    ..(sized(500, 360)).view
                },
                ..sized(500, 360)
            },
        );
    }
}

#[test]
fn every_golden_has_a_test() {
    let src = std::fs::read_to_string(root().join("tests/golden_render.rs")).unwrap();
    let entries = ["golden/render", "golden/axes", "golden/layout"]
        .iter()
        .flat_map(|d| {
            std::fs::read_dir(root().join(d))
                .into_iter()
                .flatten()
                .flatten()
        });
    for entry in entries {
        let name = entry.file_name().to_string_lossy().into_owned();
        if let Some(case) = name.strip_suffix(".png") {
            assert!(
                src.contains(&format!("\"{case}\"")),
                "golden {} has no test",
                Path::new(&name).display()
            );
        }
    }
}

/// Vector goldens: `golden/vector/<case>.svg` and `.pdf`, compared by the library's
/// `check_file` (identical bytes at once, else on their drawn pixels).
mod vector {
    use super::*;
    use splinefig::golden::assert_file_matches;
    use splinefig::{OutputFormat, display::display_list, render::encode, scene::build_figure};

    fn figure_bytes(format: OutputFormat) -> Vec<u8> {
        let file = fit_file(
            &root().join("examples/seed.csv"),
            &ReadOptions::default(),
            natural(),
        )
        .unwrap();
        let style = Style {
            axes: true,
            ..small()
        };
        let figure = build_figure(&file, &style, None).unwrap();
        let list = display_list(&figure, &style).unwrap();
        encode(&list, format, &[], None).unwrap()
    }

    #[test]
    fn seed_axes_svg() {
        let svg = figure_bytes(OutputFormat::Svg);
        assert_file_matches("vector/seed_axes", &svg, "svg", GoldenTolerance::Exact);
    }

    #[test]
    fn seed_axes_pdf() {
        let pdf = figure_bytes(OutputFormat::Pdf);
        assert_file_matches("vector/seed_axes", &pdf, "pdf", GoldenTolerance::Exact);
    }
}

mod vector_mismatch {
    use super::*;
    use splinefig::golden::check_file;

    /// A changed SVG fails on its pixels, and the message says how to accept it.
    #[test]
    fn a_changed_svg_fails_with_the_numbers_and_the_way_to_accept() {
        if std::env::var_os("UPDATE_GOLDEN").is_some() {
            return; // an update run would write the changed file as the golden
        }
        let golden = std::fs::read_to_string(root().join("golden/vector/seed_axes.svg")).unwrap();
        let changed = golden.replace("#0072b2", "#d55e00");
        assert_ne!(golden, changed, "the curve's colour is in the file");
        let e = check_file(
            "vector/seed_axes",
            changed.as_bytes(),
            "svg",
            GoldenTolerance::Exact,
        )
        .unwrap_err();
        let splinefig::Error::Golden {
            name,
            failure: splinefig::golden::GoldenFailure::Differs { pixels },
            ..
        } = &e
        else {
            panic!("not a golden difference: {e:?}");
        };
        assert_eq!(name, "vector/seed_axes");
        assert!(*pixels > 0);
        let e = e.to_string();
        assert!(e.contains("pixels of the drawn svg differ"), "{e}");
        assert!(
            e.contains("splinefig golden accept vector/seed_axes"),
            "{e}"
        );
        // The unchanged PDF passes.
        let pdf = std::fs::read(root().join("golden/vector/seed_axes.pdf")).unwrap();
        assert!(check_file("vector/seed_axes", &pdf, "pdf", GoldenTolerance::Exact).is_ok());
        let failures = splinefig::golden::failure_dir();
        let _ = std::fs::remove_dir_all(failures.join("vector/seed_axes"));
        for side in ["expected", "actual"] {
            let _ = std::fs::remove_file(failures.join(side).join("vector/seed_axes.png"));
        }
    }
}

mod vector_failures {
    use super::*;
    use splinefig::golden::{check_file, checked_list, failure_dir};

    /// A failure is written as mirrored expected/ and actual/ folders that a folder suite
    /// reads, the name is recorded as checked, and a pass clears the failure again.
    #[test]
    fn failures_are_mirrored_for_a_suite_and_cleared_by_a_pass() {
        if std::env::var_os("UPDATE_GOLDEN").is_some() {
            return;
        }
        let golden = std::fs::read(root().join("golden/vector/probe.svg")).unwrap();
        let changed = String::from_utf8(golden.clone())
            .unwrap()
            .replace("#0072b2", "#d55e00");
        assert!(
            check_file(
                "vector/probe",
                changed.as_bytes(),
                "svg",
                GoldenTolerance::Exact
            )
            .is_err()
        );
        let root_dir = failure_dir();
        let (e, a) = (
            root_dir.join("expected/vector/probe.png"),
            root_dir.join("actual/vector/probe.png"),
        );
        assert!(
            e.is_file() && a.is_file(),
            "mirrored under {}",
            root_dir.display()
        );
        assert!(root_dir.join("vector/probe/diff.png").is_file());
        let checked = std::fs::read_to_string(checked_list()).unwrap();
        assert!(checked.lines().any(|l| l == "vector/probe"), "recorded");
        // The folders read as a suite: one changed image.
        let o = crate::common::run(&[
            "diff",
            &root_dir.join("expected").to_string_lossy(),
            &root_dir.join("actual").to_string_lossy(),
            "--lenient",
        ]);
        assert_eq!(o.status.code(), Some(1));
        assert!(
            crate::common::stdout(&o).contains("changed  vector/probe.png"),
            "{}",
            crate::common::stdout(&o)
        );
        // The unchanged file passes and clears the failure.
        assert!(check_file("vector/probe", &golden, "svg", GoldenTolerance::Exact).is_ok());
        assert!(!e.exists() && !a.exists() && !root_dir.join("vector/probe").exists());
    }
}
