//! y(x) curves (`--param x`) and smoothing splines (`--smooth`) against scipy 1.17:
//! reference values made by tests/data/scipy/make_reference.py from seeded random data
//! and the public-domain series of tests/data/real.

use splinefig::fit::fit_point_file;
use splinefig::input::ColumnRef;
use splinefig::{EndCondition, FitOptions, Parameterization, ReadOptions, Smoothing, read_points};
use std::path::Path;

fn reference() -> serde_json::Value {
    let text = std::fs::read_to_string("tests/data/scipy/reference.json").unwrap();
    serde_json::from_str(&text).unwrap()
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn fit(path: &str, read: &ReadOptions, options: FitOptions) -> splinefig::fit::FittedFile {
    let file = read_points(Path::new(path), read).unwrap();
    fit_point_file(&file, options).unwrap()
}

fn range(v: &[f64]) -> f64 {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    hi - lo
}

/// `--param x` is `CubicSpline(x, y, bc_type)` for every end condition, to 1e-12 of y's
/// range, on random points and on the Nile series; x(t) = t.
#[test]
fn y_of_x_is_scipys_cubic_spline_for_every_end_condition() {
    let r = reference();
    let cases = [
        ("natural", "random40.csv", EndCondition::Natural),
        ("not-a-knot", "random40.csv", EndCondition::NotAKnot),
        (
            "clamped",
            "random40.csv",
            EndCondition::Clamped {
                start: [1.0, 0.7, f64::NAN],
                end: [1.0, -1.3, f64::NAN],
            },
        ),
        ("periodic", "random40_periodic.csv", EndCondition::Periodic),
    ];
    let mut all = cases
        .iter()
        .map(|(k, f, bc)| (k.to_string(), format!("tests/data/scipy/{f}"), *bc))
        .collect::<Vec<_>>();
    all.push((
        "nile-not-a-knot".into(),
        "tests/data/real/nile.csv".into(),
        EndCondition::NotAKnot,
    ));
    for (key, path, bc) in all {
        let options = FitOptions {
            parameterization: Parameterization::X,
            end_condition: bc,
            ..FitOptions::default()
        };
        let fitted = fit(&path, &ReadOptions::default(), options);
        let s = &fitted.curves[0].spline;
        let t = floats(&r["cubic"][&key]["t"]);
        let want = floats(&r["cubic"][&key]["y"]);
        let tol = 1e-12 * range(&want);
        for (t, want) in t.iter().zip(&want) {
            let p = s.eval(*t);
            assert!(
                (p[0] - t).abs() <= 1e-12 * t.abs().max(1.0),
                "{key}: x({t}) = {}",
                p[0]
            );
            assert!(
                (p[1] - want).abs() <= tol,
                "{key}: y({t}) = {} against scipy's {want}",
                p[1]
            );
        }
    }
}

/// For a given lambda the smoothed values at the points are
/// `make_smoothing_spline(x, y, w, lam)`'s to 1e-9 of the data's range, with weights.
#[test]
fn smoothing_at_a_lambda_is_scipys_make_smoothing_spline() {
    let r = reference();
    for case in r["smoothing"].as_array().unwrap() {
        let lambda = case["lambda"].as_f64().unwrap();
        let (path, read) = if case["file"] == "nile" {
            (
                "tests/data/real/nile.csv".to_string(),
                ReadOptions::default(),
            )
        } else {
            (
                format!("tests/data/scipy/{}", case["file"].as_str().unwrap()),
                ReadOptions {
                    weights: Some(ColumnRef::Name("w".into())),
                    ..ReadOptions::default()
                },
            )
        };
        let options = FitOptions {
            parameterization: Parameterization::X,
            smoothing: Smoothing::Lambda(lambda),
            ..FitOptions::default()
        };
        let fitted = fit(&path, &read, options);
        let c = &fitted.curves[0];
        let want = floats(&case["values"]);
        let measured: Vec<f64> = c
            .smoothing
            .as_ref()
            .unwrap()
            .measured
            .iter()
            .map(|p| p[1])
            .collect();
        let tol = 1e-9 * range(&measured);
        for (i, want) in want.iter().enumerate() {
            let got = c.spline.point(i)[1];
            assert!(
                (got - want).abs() <= tol,
                "{path} lambda {lambda}, point {i}: {got} against scipy's {want}"
            );
        }
    }
}

/// The GCV curve is scipy's (rebuilt from scipy's own fits) to 1e-6, and df is the trace
/// of scipy's influence matrix.
#[test]
fn the_gcv_curve_is_scipys() {
    let r = reference();
    for row in r["gcv"].as_array().unwrap() {
        let lambda = row["lambda"].as_f64().unwrap();
        let options = FitOptions {
            parameterization: Parameterization::X,
            smoothing: Smoothing::Lambda(lambda),
            ..FitOptions::default()
        };
        // scipy's GCV numerator is unweighted: this reference has no weights.
        let fitted = fit(
            "tests/data/scipy/random60w.csv",
            &ReadOptions::default(),
            options,
        );
        let sm = fitted.curves[0].smoothing.as_ref().unwrap();
        let (gcv, df) = (row["gcv"].as_f64().unwrap(), row["df"].as_f64().unwrap());
        assert!(
            (sm.gcv / gcv - 1.0).abs() < 1e-6,
            "lambda {lambda}: GCV {} against {gcv}",
            sm.gcv
        );
        assert!(
            (sm.df - df).abs() < 1e-6 * df,
            "lambda {lambda}: df {} against {df}",
            sm.df
        );
    }
}

/// `--smooth auto` on the Nile series: GCV's lambda is a minimum of the curve, and df and
/// rms targets are met to 1e-6 relative; a parametric curve is smoothed too.
#[test]
fn auto_df_and_rms_on_a_real_series() {
    let read = ReadOptions::default();
    let at = |smoothing| {
        let options = FitOptions {
            parameterization: Parameterization::X,
            smoothing,
            ..FitOptions::default()
        };
        let f = fit("tests/data/real/nile.csv", &read, options);
        *f.curves[0].smoothing.clone().unwrap()
    };
    let auto = at(Smoothing::Gcv);
    for f in [0.8, 1.25] {
        let near = at(Smoothing::Lambda(auto.lambda * f));
        assert!(
            near.gcv >= auto.gcv,
            "GCV at {} is {} < {}",
            near.lambda,
            near.gcv,
            auto.gcv
        );
    }
    assert!(auto.df > 2.0 && auto.df < 30.0, "{}", auto.df);
    assert!(!auto.table.is_empty());
    let df = at(Smoothing::Df(6.5));
    assert!((df.df / 6.5 - 1.0).abs() < 1e-6, "{}", df.df);
    let rms = at(Smoothing::Rms(120.0));
    assert!((rms.rms / 120.0 - 1.0).abs() < 1e-6, "{}", rms.rms);
    // Sunspots as a parametric curve in t = 0, 1, 2, ...: smoothed in x and y together.
    let f = fit(
        "tests/data/real/sunspots.csv",
        &read,
        FitOptions {
            smoothing: Smoothing::Df(40.0),
            ..FitOptions::default()
        },
    );
    let sm = f.curves[0].smoothing.as_ref().unwrap();
    assert!((sm.df - 40.0).abs() < 1e-6 * 40.0);
    assert_eq!(sm.measured.len(), 309);
}

/// A smoothed curve is drawn with its markers at the measured points (not on the curve),
/// named in the legend with its df, and with `--residuals` a segment from each measured
/// point to its fitted point; the window shows the outlying points too.
#[test]
fn the_figure_marks_the_measured_points_and_their_residuals() {
    let options = FitOptions {
        parameterization: Parameterization::X,
        smoothing: Smoothing::Df(5.0),
        ..FitOptions::default()
    };
    let fitted = fit("tests/data/real/nile.csv", &ReadOptions::default(), options);
    let style = splinefig::Style {
        axes: true,
        legend: true,
        residuals: true,
        marker: splinefig::style::MarkerShape::Circle,
        ..Default::default()
    };
    let scene = splinefig::scene::build_figure(&fitted, &style, None).unwrap();
    let vp = splinefig::scene::file_viewport(&fitted, &style).unwrap();
    let c = &scene.curves[0];
    let sm = fitted.curves[0].smoothing.as_ref().unwrap();
    assert_eq!(c.points.len(), 100);
    for (p, m) in c.points.iter().zip(&sm.measured) {
        let q = vp.map(*m).unwrap();
        assert!((p[0] - q[0]).abs() < 1e-9 && (p[1] - q[1]).abs() < 1e-9);
        let plot = scene.plot;
        assert!(
            q[1] >= plot[1] - 1e-9 && q[1] <= plot[3] + 1e-9,
            "{q:?} outside {plot:?}"
        );
    }
    let residuals: Vec<_> = c
        .overlays
        .iter()
        .filter(|o| o.kind == splinefig::scene::OverlayKind::Residual)
        .collect();
    assert_eq!(residuals.len(), 100);
    for (o, (k, m)) in residuals.iter().zip(sm.measured.iter().enumerate()) {
        let (a, b) = (
            vp.map(*m).unwrap(),
            vp.map(fitted.curves[0].spline.point(k)).unwrap(),
        );
        assert!((o.points[0][1] - a[1]).abs() < 1e-6 && (o.points[1][1] - b[1]).abs() < 1e-6);
    }
    let names: Vec<&str> = scene
        .legend_entries
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    assert_eq!(names, ["smoothing spline, df = 5.0"]);
}

/// `--interpolant`: the interpolating spline through the measured points is drawn beside
/// the smoothing spline (through every measured point), and listed in the legend.
#[test]
fn the_interpolant_goes_through_the_measured_points() {
    let options = FitOptions {
        parameterization: Parameterization::X,
        smoothing: Smoothing::Gcv,
        ..FitOptions::default()
    };
    let fitted = fit("tests/data/real/nile.csv", &ReadOptions::default(), options);
    let style = splinefig::Style {
        axes: true,
        legend: true,
        interpolant: true,
        ..Default::default()
    };
    let scene = splinefig::scene::build_figure(&fitted, &style, None).unwrap();
    let vp = splinefig::scene::file_viewport(&fitted, &style).unwrap();
    let paths: Vec<&Vec<[f64; 2]>> = scene.curves[0]
        .overlays
        .iter()
        .filter(|o| o.kind == splinefig::scene::OverlayKind::Interpolant)
        .map(|o| &o.points)
        .collect();
    assert!(!paths.is_empty());
    let sm = fitted.curves[0].smoothing.as_ref().unwrap();
    for m in &sm.measured {
        let q = vp.map(*m).unwrap();
        let near = paths
            .iter()
            .flat_map(|p| p.iter())
            .map(|p| (p[0] - q[0]).hypot(p[1] - q[1]))
            .fold(f64::INFINITY, f64::min);
        assert!(near < 0.5, "{m:?} is {near} px from the interpolant");
    }
    let names: Vec<&str> = scene
        .legend_entries
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    assert!(names.contains(&"interpolating spline"), "{names:?}");
}
