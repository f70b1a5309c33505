//! Airfoil coordinate files (tests/data/airfoils, written by naca.py from the NACA 4-digit
//! formula) read with no flags, in both UIUC formats, and drawn within 1 % of chord of the
//! formula's contour.

use crate::common::*;

use splinefig::{
    FitOptions, Parameterization, ReadOptions, Style, fit::fit_point_file, input::FileKind,
    read_points, scene::build_figure, scene::file_viewport, style::MarkerShape,
};

/// The NACA 4-digit section `code` (closed trailing edge): upper and lower surface from
/// the leading edge, `n` cosine-spaced stations each. An implementation independent of
/// naca.py, from the same published formulas.
fn naca4(code: &str, n: usize) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let d = |i: usize| f64::from(code.as_bytes()[i] - b'0');
    let (m, p, t) = (d(0) / 100.0, d(1) / 10.0, (10.0 * d(2) + d(3)) / 100.0);
    let mut upper = Vec::with_capacity(n);
    let mut lower = Vec::with_capacity(n);
    for i in 0..n {
        let x = (1.0 - (std::f64::consts::PI * i as f64 / (n - 1) as f64).cos()) / 2.0;
        let yt = 5.0
            * t
            * (0.2969 * x.sqrt() - 0.1260 * x - 0.3516 * x * x + 0.2843 * x.powi(3)
                - 0.1036 * x.powi(4));
        let (yc, dyc) = if m == 0.0 {
            (0.0, 0.0)
        } else if x < p {
            (
                m / (p * p) * (2.0 * p * x - x * x),
                2.0 * m / (p * p) * (p - x),
            )
        } else {
            let q = (1.0 - p) * (1.0 - p);
            (
                m / q * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x),
                2.0 * m / q * (p - x),
            )
        };
        let th = dyc.atan();
        upper.push([x - yt * th.sin(), yc + yt * th.cos()]);
        lower.push([x + yt * th.sin(), yc - yt * th.cos()]);
    }
    (upper, lower)
}

/// The formula's contour, densely: trailing edge, upper surface, leading edge, lower surface.
fn exact_contour(code: &str) -> Vec<[f64; 2]> {
    let (upper, lower) = naca4(code, 3001);
    upper.iter().rev().chain(&lower[1..]).copied().collect()
}

fn distance_to_polyline(p: [f64; 2], poly: &[[f64; 2]]) -> f64 {
    poly.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len2 = dx * dx + dy * dy;
            let s = if len2 == 0.0 {
                0.0
            } else {
                (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
            };
            (p[0] - a[0] - s * dx).hypot(p[1] - a[1] - s * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The two-sided distance (chord = 1) between the rendered contour of `file` and the
/// formula's contour of `code`.
fn rendered_deviation(file: &str, code: &str, param: Parameterization) -> f64 {
    let points = read_points(root().join(file), &ReadOptions::default()).unwrap();
    let fitted = fit_point_file(
        &points,
        FitOptions {
            parameterization: param,
            ..FitOptions::default()
        },
    )
    .unwrap();
    // No markers: the figure leaves out segments wholly hidden under opaque markers,
    // and this measures the whole drawn curve.
    // One scale on both axes: pixels map back to data units by one factor.
    let style = Style {
        marker: MarkerShape::None,
        view: splinefig::view::ViewOptions {
            aspect: splinefig::view::Aspect::Equal,
            ..Default::default()
        },
        ..Style::default()
    };
    let figure = build_figure(&fitted, &style, None).unwrap();
    let vp = file_viewport(&fitted, &style).unwrap();
    // Pixels back to data units (the xy view: a scale and a flip).
    let (s, t) = (vp.transform.linear[0][0], vp.transform.translation);
    let to_data = |p: &[f64; 2]| [(p[0] - t[0]) / s, (t[1] - p[1]) / s];
    let drawn: Vec<[f64; 2]> = figure.curves[0]
        .paths
        .concat()
        .iter()
        .map(to_data)
        .collect();
    let exact = exact_contour(code);
    let one_way = drawn
        .iter()
        .map(|&p| distance_to_polyline(p, &exact))
        .fold(0.0, f64::max);
    let other_way = exact
        .iter()
        .step_by(3)
        .map(|&p| distance_to_polyline(p, &drawn))
        .fold(0.0, f64::max);
    one_way.max(other_way)
}

const SECTIONS: [&str; 3] = ["0012", "2412", "4415"];

#[test]
fn both_formats_read_with_no_flags_as_one_closed_contour() {
    for code in SECTIONS {
        for (format, kind) in [
            ("selig", FileKind::Titled),
            ("lednicer", FileKind::Lednicer),
        ] {
            let path = root().join(format!("tests/data/airfoils/naca{code}_{format}.dat"));
            let f = read_points(&path, &ReadOptions::default()).unwrap();
            assert_eq!(f.kind, kind, "{code} {format}");
            assert_eq!(f.curves.len(), 1, "{code} {format}");
            let c = &f.curves[0];
            // 61 stations per surface, the leading edge shared.
            assert_eq!(c.points.len(), 121, "{code} {format}");
            assert_eq!(c.points[0], c.points[120], "closed at the trailing edge");
            assert_eq!(c.points[0], [1.0, 0.0, 0.0]);
            assert_eq!(
                c.points[60],
                [0.0, 0.0, 0.0],
                "the leading edge in the middle"
            );
            assert!(
                c.points[30][1] > 0.0 && c.points[90][1] < 0.0,
                "upper, then lower"
            );
            let warnings: Vec<_> = f.warnings.iter().filter(|w| !w.note).collect();
            assert!(warnings.is_empty(), "{code} {format}: {warnings:?}");
            // The name line (and a Lednicer count line) are said in notes.
            assert!(
                f.warnings.iter().any(|w| w.note && w.line == 1),
                "{code} {format}"
            );
            let name = if format == "selig" {
                format!("NACA {code}")
            } else {
                format!("NACA {code} (Lednicer format)")
            };
            assert_eq!(c.name.as_deref(), Some(name.as_str()));
        }
    }
}

#[test]
fn the_rendered_contour_stays_within_one_percent_of_chord() {
    let mut table = String::new();
    for code in SECTIONS {
        for format in ["selig", "lednicer"] {
            let file = format!("tests/data/airfoils/naca{code}_{format}.dat");
            for (name, param) in [
                ("chord", Parameterization::ChordLength),
                ("centripetal", Parameterization::Centripetal),
                ("uniform", Parameterization::Uniform),
            ] {
                let d = rendered_deviation(&file, code, param);
                table.push_str(&format!("NACA {code} {format:8} {name:11} {d:.5}\n"));
                if param != Parameterization::Uniform {
                    assert!(d < 0.01, "NACA {code} {format} {name}: {d}");
                }
            }
        }
    }
    println!("{table}");
}

#[test]
fn the_name_line_titles_a_figure_with_axes_and_names_the_legend_entry() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("a.png");
    let o = run(&[
        "render",
        "tests/data/airfoils/naca2412_lednicer.dat",
        "--axes",
        "--param",
        "centripetal",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let points = read_points(
        root().join("tests/data/airfoils/naca2412_selig.dat"),
        &ReadOptions::default(),
    )
    .unwrap();
    let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
    assert_eq!(fitted.title.as_deref(), Some("NACA 2412"));
    let style = Style {
        axes: true,
        ..Style::default()
    };
    let fig = build_figure(&fitted, &style, None).unwrap();
    assert_eq!(
        fig.axes.as_ref().and_then(|a| a.title.as_deref()),
        Some("NACA 2412")
    );
    assert_eq!(fig.legend_entries[0].name, "NACA 2412");
}

/// The spline's own distance from the formula's contour (data units, chord 1), sampled
/// finely, for an airfoil written with `n` stations per surface at `spacing`.
fn fit_deviation(
    code: &str,
    n: usize,
    spacing: &dyn Fn(f64) -> f64,
    param: Parameterization,
) -> f64 {
    let (upper, lower) = naca4(code, 4001);
    // Stations at x = spacing(s), s in [0, 1], taken from the dense formula by nearest x.
    let pick = |surface: &[[f64; 2]], s: f64| {
        let x = spacing(s);
        *surface
            .iter()
            .min_by(|a, b| (a[0] - x).abs().total_cmp(&(b[0] - x).abs()))
            .unwrap()
    };
    let mut text = format!("NACA {code}\n");
    let stations: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    for &s in stations.iter().rev() {
        let p = pick(&upper, s);
        text.push_str(&format!("{:.6} {:.6}\n", p[0], p[1]));
    }
    for &s in &stations[1..] {
        let p = pick(&lower, s);
        text.push_str(&format!("{:.6} {:.6}\n", p[0], p[1]));
    }
    let points =
        splinefig::parse_points(text.as_bytes(), "gen.dat", &ReadOptions::default()).unwrap();
    let fitted = fit_point_file(
        &points,
        FitOptions {
            parameterization: param,
            ..FitOptions::default()
        },
    )
    .unwrap();
    let exact = exact_contour(code);
    splinefig::flatten::sample_per_segment(&fitted.curves[0].spline, 40)
        .unwrap()
        .iter()
        .map(|s| distance_to_polyline([s.point[0], s.point[1]], &exact))
        .fold(0.0, f64::max)
}

#[test]
fn chord_and_centripetal_knots_follow_airfoils_however_their_points_are_spaced() {
    let cosine = |s: f64| (1.0 - (std::f64::consts::PI * s).cos()) / 2.0;
    let even = |s: f64| s;
    let half_cosine = |s: f64| 1.0 - (std::f64::consts::FRAC_PI_2 * s).cos();
    let mut table = String::new();
    for code in SECTIONS {
        for (spacing_name, spacing) in [
            ("cosine", &cosine as &dyn Fn(f64) -> f64),
            ("half-cosine", &half_cosine),
            ("even in x", &even),
        ] {
            let mut row = format!("| NACA {code} | {spacing_name} |");
            for param in [
                Parameterization::Uniform,
                Parameterization::ChordLength,
                Parameterization::Centripetal,
            ] {
                let d = fit_deviation(code, 41, spacing, param);
                row.push_str(&format!(" {:.2e} |", d));
                if param != Parameterization::Uniform {
                    assert!(d < 0.01, "NACA {code} {spacing_name} {param:?}: {d}");
                }
            }
            table.push_str(&row);
            table.push('\n');
        }
    }
    println!("{table}");
}

/// `fit --format json -v` of a file in tests/data/airfoils, and stderr (with the notes of
/// an ordinary reading: the name line).
fn airfoil(file: &str) -> (serde_json::Value, String) {
    let o = run(&[
        "fit",
        &format!("tests/data/airfoils/{file}"),
        "--format",
        "json",
        "-v",
    ]);
    let out = ok(&o);
    (serde_json::from_str(&out).unwrap(), stderr(&o))
}

#[test]
fn airfoil_files_as_contributors_write_them_read_as_one_contour() {
    for (file, note) in [
        (
            "variant_plot_box.dat",
            "(a plotting box): it is not a point",
        ),
        ("variant_two_titles.dat", "is another title line: skipped"),
        ("variant_trailing_notes.dat", "(notes) are not read"),
        ("variant_dots.dat", "is a placeholder row: skipped"),
        (
            "variant_parenthesised_name.dat",
            "\"A18 (original)\" is the curve's name",
        ),
        ("variant_lednicer_two_words.dat", "is a Lednicer count line"),
    ] {
        let (v, err) = airfoil(file);
        let curves = v["curves"].as_array().unwrap();
        assert_eq!(curves.len(), 1, "{file}: one contour: {err}");
        let pts = curves[0]["points"].as_array().unwrap();
        assert_eq!(pts.len(), 61, "{file}: {err}");
        // From the trailing edge over the upper surface and back.
        let p = |i: usize| pts[i].as_array().unwrap()[0].as_f64().unwrap();
        assert!(
            (p(0) - 1.0).abs() < 1e-9 && (p(60) - 1.0).abs() < 1e-9,
            "{file}"
        );
        assert!(p(30).abs() < 1e-9, "{file}: the leading edge in the middle");
        assert!(err.contains(note), "{file}: {err}");
        assert_eq!(v["name_line"]["kind"], "name", "{file}");
    }
}
