//! `--smooth`, `--weights`, `--residuals` and `--param x` from the command line: outputs,
//! the figure's markers and legend, and every refusal with its file and line.

use crate::common::*;

/// A noisy sine, 40 points with weights, written into a temporary folder.
fn noisy(dir: &std::path::Path) -> std::path::PathBuf {
    let mut s = String::from("x,y,w\n");
    for i in 0..40 {
        let x = f64::from(i) * 0.25;
        let e = if i % 3 == 0 { 0.2 } else { -0.1 };
        s += &format!("{x},{},{}\n", x.sin() + e, 1.0 + f64::from(i % 4));
    }
    let path = dir.join("noisy.csv");
    std::fs::write(&path, s).unwrap();
    path
}

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("splinefig-smooth-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// fit JSON carries the smoothing object, the measured points and the residuals (measured
/// minus fitted), and the weights change the fit.
#[test]
fn fit_json_reports_the_smoothing_and_each_residual() {
    let dir = temp("json");
    let f = noisy(&dir);
    let f = f.to_str().unwrap();
    let json = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["fit", f, "--param", "x", "--format", "json"];
        args.extend_from_slice(extra);
        serde_json::from_str(&ok(&run(&args))).unwrap()
    };
    let v = json(&["--smooth", "df=6"]);
    let c = &v["curves"][0];
    assert_eq!(c["parameterization"], "x");
    assert_eq!(c["smoothing"]["method"], "df");
    let df = c["smoothing"]["df"].as_f64().unwrap();
    assert!((df - 6.0).abs() < 1e-6, "{df}");
    for key in ["lambda", "gcv", "rss", "rms"] {
        assert!(c["smoothing"][key].as_f64().unwrap() > 0.0, "{key}");
    }
    let (points, measured, residuals) = (&c["points"], &c["measured"], &c["residuals"]);
    assert_eq!(residuals.as_array().unwrap().len(), 40);
    for i in 0..40 {
        let (p, m, r) = (&points[i], &measured[i], &residuals[i]);
        let y = |v: &serde_json::Value| v[1].as_f64().unwrap();
        assert!((y(m) - y(p) - y(r)).abs() < 1e-12, "point {i}");
        assert_eq!(
            r[0].as_f64().unwrap(),
            0.0,
            "x is the parameter: no residual"
        );
    }
    let weighted = json(&["--smooth", "lambda=0.5", "--weights", "w"]);
    let plain = json(&["--smooth", "lambda=0.5"]);
    assert_ne!(
        weighted["curves"][0]["points"],
        plain["curves"][0]["points"]
    );
    // CSV: the smoothing columns, only when a curve is smoothed.
    let csv = ok(&run(&[
        "fit", f, "--param", "x", "--smooth", "auto", "--format", "csv",
    ]));
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with(",dataset,block,lambda,df,gcv,rss,measured0,residual0,measured1,residual1"),
        "{csv}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// Bad input: exit 2 with the file and line where there is one.
#[test]
fn smoothing_refusals_name_the_file_and_line() {
    let dir = temp("bad");
    let f = noisy(&dir);
    let f = f.to_str().unwrap();
    let fails = |args: &[&str], want: &str| {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
    };
    let four = dir.join("four.csv");
    std::fs::write(&four, "x,y\n0,0\n1,1\n2,0\n3,1\n").unwrap();
    fails(
        &["fit", four.to_str().unwrap(), "--smooth", "auto"],
        "four.csv:2: a smoothing spline needs at least 5 points, this curve has 4",
    );
    fails(&["fit", f, "--smooth", "lambda=-1"], "must be 0 or more");
    fails(&["fit", f, "--smooth", "df=2"], "must be more than 2");
    fails(&["fit", f, "--smooth", "df=41"], "more than the 40 points");
    fails(
        &["fit", f, "--smooth", "rms=100"],
        "straight line's rms residual",
    );
    fails(&["fit", f, "--smooth", "wobbly"], "--smooth takes auto");
    fails(
        &["fit", f, "--smooth", "auto", "--bc", "not-a-knot"],
        "--smooth makes natural ends",
    );
    fails(&["fit", f, "--weights", "w"], "give --smooth too");
    let zero = dir.join("zero.csv");
    std::fs::write(&zero, "x,y,w\n0,0,1\n1,1,1\n2,0,0\n3,1,1\n4,0,1\n5,1,1\n").unwrap();
    fails(
        &[
            "fit",
            zero.to_str().unwrap(),
            "--smooth",
            "auto",
            "--weights",
            "w",
        ],
        "zero.csv:4: --weights needs positive finite weights, but this point's is 0",
    );
    fails(
        &["fit", f, "--smooth", "auto", "--weights", "sigma"],
        "--weights: no column named \"sigma\"",
    );
    let back = dir.join("back.csv");
    std::fs::write(&back, "x,y\n0,0\n1,1\n2,0\n1.5,1\n3,0\n4,1\n").unwrap();
    fails(
        &["fit", back.to_str().unwrap(), "--param", "x"],
        "back.csv:5: --param x needs x to increase strictly, but x = 1.5 follows x = 2 (line 4)",
    );
    fails(
        &[
            "fit",
            back.to_str().unwrap(),
            "--param",
            "x",
            "--smooth",
            "auto",
        ],
        "back.csv:5: --smooth needs x to increase strictly",
    );
    let _ = std::fs::remove_dir_all(dir);
}

/// `--param x` with clamped ends takes one number, the slope dy/dx; a render of a file
/// whose x increases says that --param x exists.
#[test]
fn y_of_x_takes_slopes_and_the_render_mentions_it() {
    let dir = temp("yx");
    let f = noisy(&dir);
    let f = f.to_str().unwrap();
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "fit",
        f,
        "--param",
        "x",
        "--bc",
        "clamped",
        "--start-tangent",
        "2",
        "--end-tangent",
        "-0.5",
        "--format",
        "json",
    ])))
    .unwrap();
    let seg = &v["curves"][0]["segments"];
    let last = seg.as_array().unwrap().len() - 1;
    let slope = |s: &serde_json::Value, u: f64| {
        let (a, b, c) = (
            s["a"][1].as_f64().unwrap(),
            s["b"][1].as_f64().unwrap(),
            s["c"][1].as_f64().unwrap(),
        );
        (3.0 * a * u + 2.0 * b) * u + c
    };
    assert!((slope(&seg[0], 0.0) - 2.0).abs() < 1e-12);
    let h = seg[last]["t1"].as_f64().unwrap() - seg[last]["t0"].as_f64().unwrap();
    assert!((slope(&seg[last], h) + 0.5).abs() < 1e-10);
    let png = dir.join("a.png");
    let o = run(&["render", f, "--axes", "-v", "-o", png.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(
        stderr(&o).contains("--param x draws y as a function of x"),
        "{}",
        stderr(&o)
    );
    let o = run(&[
        "render",
        f,
        "--axes",
        "--param",
        "x",
        "-o",
        png.to_str().unwrap(),
    ]);
    assert!(!stderr(&o).contains("--param x draws"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(dir);
}

/// A column read twice (`--columns 3,3`) reads the same value twice on every row (the
/// fast row path used to keep one slot per column and left x at 0 after the first row).
#[test]
fn a_column_read_twice_reads_on_every_row() {
    let dir = temp("twice");
    let f = noisy(&dir);
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "fit",
        f.to_str().unwrap(),
        "--columns",
        "3,3",
        "--format",
        "json",
    ])))
    .unwrap();
    for p in v["curves"][0]["points"].as_array().unwrap() {
        assert_eq!(p[0], p[1], "{p}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// `explain --smooth auto` shows the penalised system, the chosen lambda and the GCV table
/// whose least is marked.
#[test]
fn explain_shows_the_penalised_system_and_the_gcv_table() {
    let out = ok(&run(&[
        "explain",
        "examples/nile.csv",
        "--param",
        "x",
        "--smooth",
        "auto",
    ]));
    assert!(
        out.contains("(R + lambda Q^T W^{-1} Q) gamma = Q^T y"),
        "{out}"
    );
    assert!(out.contains("method   lambda"), "{out}");
    let marked: Vec<&str> = out.lines().filter(|l| l.ends_with(" <")).collect();
    assert_eq!(marked.len(), 1, "{out}");
    let out = ok(&run(&[
        "explain",
        "examples/nile.csv",
        "--param",
        "x",
        "--smooth",
        "df=5",
        "--format",
        "markdown",
    ]));
    assert!(
        out.contains("## Smoothing") || out.contains("### Smoothing"),
        "{out}"
    );
}

/// `--closed --smooth`: a closed smoothing spline, C2 across the seam, with df met and a
/// residual per point; y(x) with periodic ends needs y to end where it starts.
#[test]
fn closed_curves_are_smoothed_around_their_seam() {
    let dir = temp("closed");
    let mut s = String::from("x,y\n");
    for i in 0..30 {
        let a = std::f64::consts::TAU * f64::from(i) / 30.0;
        let e = if i % 2 == 0 { 0.03 } else { -0.03 };
        s += &format!("{},{}\n", a.cos() + e, a.sin() - e);
    }
    let ring = dir.join("ring.csv");
    std::fs::write(&ring, s).unwrap();
    let v: serde_json::Value = serde_json::from_str(&ok(&run(&[
        "fit",
        ring.to_str().unwrap(),
        "--closed",
        "--param",
        "chord",
        "--smooth",
        "df=6",
        "--format",
        "json",
    ])))
    .unwrap();
    let c = &v["curves"][0];
    assert_eq!(c["closed"], true);
    assert!((c["smoothing"]["df"].as_f64().unwrap() - 6.0).abs() < 1e-6);
    assert_eq!(
        c["knots"].as_array().unwrap().len(),
        31,
        "30 points and the closing knot"
    );
    assert_eq!(c["residuals"].as_array().unwrap().len(), 31);
    // C1 and C2 across the seam: the last segment's end matches the first's start.
    let seg = c["segments"].as_array().unwrap();
    let (first, last) = (&seg[0], &seg[seg.len() - 1]);
    let h = last["t1"].as_f64().unwrap() - last["t0"].as_f64().unwrap();
    for k in 0..2 {
        let f = |s: &serde_json::Value, key: &str| s[key][k].as_f64().unwrap();
        let d1 = 3.0 * f(last, "a") * h * h + 2.0 * f(last, "b") * h + f(last, "c");
        let d2 = 6.0 * f(last, "a") * h + 2.0 * f(last, "b");
        assert!((d1 - f(first, "c")).abs() < 1e-9, "dP/dt at the seam");
        assert!(
            (d2 - 2.0 * f(first, "b")).abs() < 1e-8,
            "d2P/dt2 at the seam"
        );
    }
    let o = run(&[
        "fit",
        ring.to_str().unwrap(),
        "--closed",
        "--param",
        "x",
        "--smooth",
        "auto",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(dir);
}

/// A style file's fit keys (`param`, `smooth`, `weights`) draw what the flags draw, in
/// `render` and `batch`; a flag given overrides its key; a bad key names its line.
#[test]
fn style_files_set_the_fit_keys_and_flags_override_them() {
    let dir = temp("style");
    let f = noisy(&dir);
    let f = f.to_str().unwrap();
    let style = dir.join("fit.toml");
    std::fs::write(
        &style,
        "axes = true\nparam = \"x\"\nsmooth = \"df=6\"\nweights = \"w\"\n",
    )
    .unwrap();
    let style = style.to_str().unwrap();
    let png = |name: &str, extra: &[&str]| -> Vec<u8> {
        let out = dir.join(name);
        let mut args = vec!["render", f, "-o", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        ok(&run(&args));
        std::fs::read(&out).unwrap()
    };
    let flags = [
        "--axes",
        "--param",
        "x",
        "--smooth",
        "df=6",
        "--weights",
        "w",
    ];
    let by_flags = png("flags.png", &flags);
    assert!(png("style.png", &["--style", style]) == by_flags);
    assert!(
        png("plain.png", &["--axes"]) != by_flags,
        "the keys change the fit"
    );
    let overridden = ["--style", style, "--smooth", "lambda=0.5"];
    let mut expected = flags.to_vec();
    expected[4] = "lambda=0.5";
    assert!(png("over.png", &overridden) == png("over-flags.png", &expected));
    // batch reads the same keys (its PNGs name their batch, so batch is compared with batch).
    let batch = |name: &str, extra: &[&str]| -> Vec<u8> {
        let out = dir.join(name);
        let mut args = vec!["batch", f, "--out-dir", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        ok(&run(&args));
        std::fs::read(out.join("noisy.png")).unwrap()
    };
    assert!(batch("b-style", &["--style", style]) == batch("b-flags", &flags));
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "grid = true\nsmooth = \"df=1\"\n").unwrap();
    let o = run(&["render", f, "--style", bad.to_str().unwrap(), "-o", "-"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("bad.toml:2: style file: key smooth: --smooth df= must be more than 2"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--smooth auto` on points without noise says so: cross-validation then chooses the
/// smallest lambda it searched, and the curve all but interpolates. Noisy data say nothing.
#[test]
fn auto_smoothing_of_noise_free_points_warns() {
    let dir = temp("clean");
    let clean = dir.join("clean.csv");
    let mut s = String::from("x,y\n");
    for i in 0..31 {
        s += &format!("{i},{}\n", i * i);
    }
    std::fs::write(&clean, s).unwrap();
    // The same parabola with pseudo-random noise (a linear congruential generator).
    let noisy = dir.join("noisy.csv");
    let (mut s, mut state) = (String::from("x,y\n"), 12345u64);
    for i in 0..31 {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        s += &format!("{i},{}\n", f64::from(i * i) + 40.0 * noise);
    }
    std::fs::write(&noisy, s).unwrap();
    let warned = |f: &std::path::Path| {
        let o = run(&[
            "fit",
            f.to_str().unwrap(),
            "--param",
            "x",
            "--smooth",
            "auto",
        ]);
        ok(&o);
        stderr(&o).contains("cross-validation is least at the smallest lambda it searched")
    };
    assert!(warned(&clean));
    assert!(!warned(&noisy));
    std::fs::remove_dir_all(&dir).unwrap();
}
