//! The article's worked calculation, step by step, for any fitted curve.
//!
//! Every number printed comes from the fitting core's own pieces: the [`SplineSystem`]
//! rows and right-hand sides, the Thomas / cyclic (Sherman-Morrison) elimination, and the fitted
//! [`CubicSpline`]'s coefficients. Nothing is recomputed by a second implementation, and
//! fitting pays nothing for it: the steps are only replayed when asked for.

use std::fmt::Write as _;

use crate::error::{Error, Result};

use crate::fit::FittedCurve;
use crate::flatten::sample_per_segment;
use crate::spline::{
    CubicSpline, Cyclic, EndCondition, Parameterization, SplineSystem, SystemShape, Thomas,
};
use crate::util::numfmt::fmt_sig;

/// Output format of `explain`.
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::explain::{ExplainFormat, ExplainOptions, explain};
/// let text = explain(&file.curves, &file.source_name, &ExplainOptions { per_segment: 2, coord: None, format: ExplainFormat::Text })?;
/// assert!(text.contains("p.dat") && !text.contains("| "));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ExplainFormat {
    /// Aligned plain-text tables.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "Aligned text tables"))]
    Text,
    /// Markdown tables and LaTeX-style formulas, to paste into a report.
    #[cfg_attr(feature = "cli", value(help = "Markdown tables with LaTeX formulas"))]
    Markdown,
}

/// What to explain.
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::explain::{ExplainFormat, ExplainOptions, explain};
/// let only_y = ExplainOptions { per_segment: 4, coord: Some(1), format: ExplainFormat::Markdown };
/// let text = explain(&file.curves, &file.source_name, &only_y)?;
/// assert!(text.contains('y'));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ExplainOptions {
    /// Samples per segment in the last table (the article uses 4).
    pub per_segment: usize,
    /// One coordinate (0 = x, 1 = y, 2 = z) or all of them.
    pub coord: Option<usize>,
    /// Text or Markdown.
    pub format: ExplainFormat,
}

/// Largest system printed whole; bigger ones show their first and last rows.
const FULL_MATRIX_ROWS: usize = 8;

const AXES: [&str; 3] = ["x", "y", "z"];

/// The article's six points: when a curve is exactly these, fitted the article's way, a
/// note says where the article's worked example differs.
const ARTICLE_POINTS: [[f64; 2]; 6] = [
    [2041.68, 1575.59],
    [2830.84, 2298.99],
    [3685.07, 1900.71],
    [4191.15, 1353.67],
    [4889.14, 1648.74],
    [5403.39, 2536.84],
];

struct Out {
    text: String,
    md: bool,
}

impl Out {
    fn heading(&mut self, level: usize, s: &str) {
        if self.md {
            let _ = writeln!(self.text, "\n{} {s}\n", "#".repeat(level + 1));
        } else {
            let bar = if level == 0 { '=' } else { '-' };
            let _ = writeln!(
                self.text,
                "\n{s}\n{}",
                bar.to_string().repeat(s.chars().count())
            );
        }
    }

    fn para(&mut self, text: &str, formula: &str) {
        if self.md {
            let _ = writeln!(self.text, "{text}\n\n$${formula}$$\n");
        } else {
            let _ = writeln!(self.text, "\n{text}\n    {}\n", plain(formula));
        }
    }

    fn note(&mut self, text: &str) {
        if self.md {
            let _ = writeln!(self.text, "> {text}\n");
        } else {
            let _ = writeln!(self.text, "\nNote: {text}");
        }
    }

    fn table(&mut self, header: &[String], rows: &[Vec<String>]) {
        if self.md {
            let _ = writeln!(self.text, "| {} |", header.join(" | "));
            let _ = writeln!(self.text, "|{}|", vec!["---"; header.len()].join("|"));
            for r in rows {
                let _ = writeln!(self.text, "| {} |", r.join(" | "));
            }
            self.text.push('\n');
            return;
        }
        let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
        for r in rows {
            for (w, c) in width.iter_mut().zip(r) {
                *w = (*w).max(c.chars().count());
            }
        }
        let line = |cells: &[String]| {
            cells
                .iter()
                .zip(&width)
                .map(|(c, w)| format!("{c:>w$}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let _ = writeln!(self.text, "{}", line(header));
        for r in rows {
            let _ = writeln!(self.text, "{}", line(r));
        }
    }
}

/// LaTeX-style formula to plain text: `\frac{a}{b}` becomes `(a)/(b)`, sub- and
/// superscripts keep their braces (`t_{n+1}`), other commands lose their backslash.
fn plain(f: &str) -> String {
    fn group(chars: &[char], mut i: usize) -> (String, usize) {
        // chars[i] == '{': the balanced group's inside and the index after it.
        let mut depth = 0;
        let start = i + 1;
        while i < chars.len() {
            match chars[i] {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        return (chars[start..i].iter().collect(), i + 1);
                    }
                }
                _ => {}
            }
            i += 1;
        }
        (
            chars[start.min(chars.len())..].iter().collect(),
            chars.len(),
        )
    }
    let chars: Vec<char> = f.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < chars.len() {
        let rest: String = chars[i..].iter().take(6).collect();
        if rest.starts_with("\\frac{") {
            let (num, j) = group(&chars, i + 5);
            let (den, j) = if chars.get(j) == Some(&'{') {
                group(&chars, j)
            } else {
                (String::new(), j)
            };
            out.push_str(&format!("({})/({})", plain(&num), plain(&den)));
            i = j;
        } else if chars[i] == '\\' {
            let mut j = i + 1;
            while j < chars.len() && chars[j].is_ascii_alphabetic() {
                j += 1;
            }
            let word: String = chars[i + 1..j].iter().collect();
            out.push_str(match word.as_str() {
                "quad" => "   ",
                "left" | "right" | "text" => "",
                "ldots" => "...",
                "," => " ",
                other => other,
            });
            i = j.max(i + 1);
        } else if (chars[i] == '_' || chars[i] == '^') && chars.get(i + 1) == Some(&'{') {
            let (inner, j) = group(&chars, i + 1);
            out.push(chars[i]);
            out.push_str(&format!("{{{}}}", plain(&inner)));
            i = j;
        } else if chars[i] == '{' {
            let (inner, j) = group(&chars, i);
            out.push_str(&plain(&inner));
            i = j;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

fn h(s: &str) -> String {
    s.to_string()
}

/// Explains the fit of every curve of `curves`, as the article does.
///
/// # Errors
/// [`Error::LimitExceeded`] for more than [`MAX_EXPLAIN_POINTS`] points in all, or more than
/// [`MAX_EXPLAIN_SAMPLES`] rows in the sample tables: explain is for reading.
///
/// ```
/// use splinefig::explain::{ExplainFormat, ExplainOptions, explain};
/// use splinefig::{parse_points, fit::fit_point_file};
///
/// let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n4 1\n", "p", &Default::default())?, splinefig::FitOptions::default())?;
/// let options = ExplainOptions { per_segment: 4, coord: Some(0), format: ExplainFormat::Markdown };
/// let text = explain(&file.curves, &file.source_name, &options)?;
/// assert!(text.contains("|")); // Markdown tables of the system and the coefficients
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn explain(
    curves: &[FittedCurve],
    source_name: &str,
    options: &ExplainOptions,
) -> Result<String> {
    let points: usize = curves.iter().map(|c| c.spline.knots().len()).sum();
    if points > MAX_EXPLAIN_POINTS {
        return Err(Error::LimitExceeded(format!(
            "{source_name}: {points} points; explain prints the calculation for people to read, for at most {MAX_EXPLAIN_POINTS} points (use fit --format json or csv for the numbers)"
        )));
    }
    let samples: usize = curves
        .iter()
        .map(|c| c.spline.segment_count() * options.per_segment + 1)
        .sum();
    if samples > MAX_EXPLAIN_SAMPLES {
        return Err(Error::LimitExceeded(format!(
            "--per-segment {} would print {samples} sample rows, more than {MAX_EXPLAIN_SAMPLES} (use sample for more)",
            options.per_segment
        )));
    }
    let mut out = Out {
        text: String::new(),
        md: options.format == ExplainFormat::Markdown,
    };
    for (ci, c) in curves.iter().enumerate() {
        explain_curve(&mut out, ci, c, source_name, options);
    }
    Ok(out.text.trim_start().to_string())
}

/// Most points `explain` takes (all curves together): its tables are for reading.
pub const MAX_EXPLAIN_POINTS: usize = 10_000;

/// Most rows of `explain`'s sample tables.
pub const MAX_EXPLAIN_SAMPLES: usize = 100_000;

fn explain_curve(out: &mut Out, ci: usize, c: &FittedCurve, source: &str, o: &ExplainOptions) {
    let s = &c.spline;
    let opts = s.options();
    let n = s.segment_count();
    out.heading(
        0,
        &format!(
            "Curve {} of {source}: {} points, {} parameterization, {} ends",
            ci + 1,
            s.knots().len(),
            opts.parameterization.name(),
            opts.end_condition.name()
        ),
    );
    if n == 0 {
        out.note("a lone point: no segments, nothing to solve.");
        return;
    }
    let points: Vec<[f64; 3]> = (0..=n).map(|i| s.point(i)).collect();
    let Ok(system) = SplineSystem::new(s.knots(), &points, s.dim(), opts.end_condition) else {
        out.note("the system could not be rebuilt for these knots.");
        return;
    };
    parameter_note(out, opts.parameterization);
    if let Some(sm) = &c.smoothing {
        smoothing_section(out, sm, s.knots().len());
    }
    if is_article_example(s) {
        out.note(
            "these are the reference article's six points. Its worked example solves only the first \
             three of the four equations (its index range n = 0..N-2 drops the equation at t = 4) and \
             sets S''_4 = 0, so its last segment is a straight line and the curve is not C1 at t = 4. \
             The full 4x4 system is solved below: k_n and the first elimination steps agree with the \
             article; S'' and every coefficient and sample after them differ.",
        );
    }
    let coords: Vec<usize> = match o.coord {
        Some(k) if k < s.dim() => vec![k],
        _ => (0..s.dim()).collect(),
    };
    for k in coords {
        explain_coord(out, s, &system, k, o);
    }
}

fn parameter_note(out: &mut Out, p: Parameterization) {
    let (text, formula) = match p {
        Parameterization::Uniform => (
            "Knots t_n = n, so every h_n = 1 (the article's choice).",
            "t_n = n",
        ),
        Parameterization::ChordLength => (
            "Knots by chord length, so h_n is the distance between neighbouring points.",
            "t_0 = 0, \\quad t_{n+1} = t_n + |P_{n+1} - P_n|",
        ),
        Parameterization::Centripetal => (
            "Centripetal knots: h_n is the square root of the distance between neighbours.",
            "t_0 = 0, \\quad t_{n+1} = t_n + |P_{n+1} - P_n|^{1/2}",
        ),
        Parameterization::Column => ("Knots from the file's t column.", "t_n = t(\\text{row } n)"),
        Parameterization::X => (
            "Knots at the x values: x(t) = t, so the curve is y as a function of x.",
            "t_n = x_n",
        ),
    };
    out.para(text, formula);
}

/// `--smooth`: the penalised problem, its banded system, the chosen lambda and, for
/// `--smooth auto`, the GCV table of the search.
fn smoothing_section(out: &mut Out, sm: &crate::fit::SmoothingReport, n: usize) {
    let f = crate::util::numfmt::fmt_sig6;
    out.heading(1, "Smoothing");
    out.para(
        "A smoothing spline: the cubic spline with knots at every t_n that minimises the weighted \
         squared distance to the points plus lambda times its roughness (scipy's \
         make_smoothing_spline; every coordinate shares one lambda).",
        "\\sum_n w_n |P_n - f(t_n)|^2 + \\lambda \\int |f''(t)|^2 dt",
    );
    out.para(
        "Its second derivatives gamma at the interior knots solve a pentadiagonal system \
         (Reinsch 1967), with Q the second divided differences (1/h_{n-1}, -1/h_{n-1} - 1/h_n, \
         1/h_n down column n), R tridiagonal ((h_{n-1} + h_n)/3 on the diagonal, h_n/6 beside it) \
         and W the weights; the smoothed values are g. df is the trace of the influence matrix, \
         from the band of the inverse (Hutchinson and de Hoog 1985).",
        "(R + \\lambda Q^T W^{-1} Q) \\gamma = Q^T y, \\quad g = y - \\lambda W^{-1} Q \\gamma, \\quad GCV = \\frac{RSS/N}{(1 - df/N)^2}",
    );
    out.table(
        &["method", "lambda", "df", "GCV", "RSS", "rms residual", "N"].map(String::from),
        &[vec![
            sm.method.to_string(),
            f(sm.lambda),
            f(sm.df),
            f(sm.gcv),
            f(sm.rss),
            f(sm.rms),
            n.to_string(),
        ]],
    );
    if !sm.table.is_empty() {
        out.para(
            "GCV over the lambdas the search tried (a decade apart, then Brent's steps around \
             the least); the chosen lambda (<) has the least GCV.",
            "\\lambda^* = \\arg\\min_\\lambda GCV(\\lambda)",
        );
        let rows: Vec<Vec<String>> = sm
            .table
            .iter()
            .map(|e| {
                let mark = if e.lambda == sm.lambda { " <" } else { "" };
                vec![f(e.lambda), f(e.df), format!("{}{mark}", f(e.gcv))]
            })
            .collect();
        out.table(&["lambda", "df", "GCV"].map(String::from), &rows);
    }
    out.note(
        "the system below is the natural interpolating spline through the smoothed values g: \
         the smoothing spline itself.",
    );
}

fn is_article_example(s: &CubicSpline) -> bool {
    s.options().parameterization == Parameterization::Uniform
        && s.options().end_condition == EndCondition::Natural
        && s.dim() == 2
        && s.knots().len() == ARTICLE_POINTS.len()
        && ARTICLE_POINTS
            .iter()
            .enumerate()
            .all(|(i, p)| s.point(i)[..2] == p[..])
}

fn explain_coord(out: &mut Out, s: &CubicSpline, sys: &SplineSystem, k: usize, o: &ExplainOptions) {
    let axis = AXES[k];
    let n = s.segment_count();
    out.heading(1, &format!("Coordinate {axis}"));

    // Knot table.
    let cyclic = sys.shape() == SystemShape::Cyclic;
    out.para(
        &format!("Parameter steps h_n and right-hand sides k_n for {axis}:"),
        &format!(
            "h_n = t_{{n+1}} - t_n, \\quad k_n = 6 \\left( \\frac{{{axis}_{{n+1}} - {axis}_n}}{{h_n}} - \\frac{{{axis}_n - {axis}_{{n-1}}}}{{h_{{n-1}}}} \\right)"
        ),
    );
    let rows: Vec<Vec<String>> = (0..=n)
        .map(|i| {
            let hn = if i < n {
                fmt_sig(sys.h(i))
            } else {
                String::new()
            };
            let kn = if i > 0 && i < n {
                fmt_sig(sys.k(k, i))
            } else if cyclic && i == 0 {
                fmt_sig(sys.rhs(0, k))
            } else {
                String::new()
            };
            vec![
                i.to_string(),
                fmt_sig(s.knots()[i]),
                fmt_sig(s.point(i)[k]),
                hn,
                kn,
            ]
        })
        .collect();
    out.table(
        &[h("n"), h("t_n"), format!("{axis}_n"), h("h_n"), h("k_n")],
        &rows,
    );

    // The system.
    let m = sys.len();
    let shape_text = match sys.shape() {
        SystemShape::Line => {
            "Two points: the segment is straight, S'' = 0 at both knots; nothing to solve."
        }
        SystemShape::Interior => {
            "Natural ends: S''_0 = S''_N = 0, and one equation per interior knot n = 1..N-1:"
        }
        SystemShape::Parabola => {
            "Not-a-knot with three points: both conditions make one parabola, S''_0 = S''_1 = S''_2 = S'', and the one equation 3 (h_0 + h_1) S'' = k_1:"
        }
        SystemShape::NotAKnot => {
            "Not-a-knot: the third derivative is continuous at t_1 and t_{N-1}. Eliminating S''_0 = ((h_0+h_1) S''_1 - h_0 S''_2) / h_1 and its mirror image changes the first and last rows:"
        }
        SystemShape::Full => {
            "Clamped ends: the first and last rows come from the given end tangents v'_0 and v'_N, 2 h_0 S''_0 + h_0 S''_1 = 6 ((v_1 - v_0)/h_0 - v'_0) and its mirror image:"
        }
        SystemShape::Cyclic => {
            "Periodic: the curve closes on itself, indices are taken modulo N, so the system is cyclic (corner entries top-right and bottom-left):"
        }
    };
    out.para(
        shape_text,
        "h_{n-1} S''_{n-1} + 2 (h_{n-1} + h_n) S''_n + h_n S''_{n+1} = k_n",
    );
    if m == 0 {
        coefficient_tables(out, s, k, o);
        return;
    }
    let row = |j: usize| sys.row(j);
    print_matrix(
        out,
        m,
        &row,
        |j| sys.rhs(j, k),
        |j| sys.unknown_knot(j),
        cyclic,
    );

    let mut r: Vec<f64> = (0..m).map(|j| sys.rhs(j, k)).collect();
    if cyclic {
        explain_cyclic(out, sys, &row, &mut r);
    } else {
        let Some(t) = Thomas::eliminate(m, row, &mut r, 1) else {
            out.note("a pivot is zero: the system is singular.");
            return;
        };
        elimination_table(out, &t, &row, &r);
        t.back(row, &mut r, 1);
        back_table(out, sys, &r);
    }
    recovered_ends(out, sys);
    coefficient_tables(out, s, k, o);
}

fn print_matrix(
    out: &mut Out,
    m: usize,
    row: &impl Fn(usize) -> [f64; 3],
    rhs: impl Fn(usize) -> f64,
    knot: impl Fn(usize) -> usize,
    cyclic: bool,
) {
    let entry = |j: usize, col: usize| -> f64 {
        let [a, b, c] = row(j);
        if col == j {
            b
        } else if col + 1 == j || (cyclic && j == 0 && col == m - 1) {
            a
        } else if col == j + 1 || (cyclic && j == m - 1 && col == 0) {
            c
        } else {
            0.0
        }
    };
    let unknown = |j: usize| format!("S''_{}", knot(j));
    if m <= FULL_MATRIX_ROWS {
        let mut header: Vec<String> = (0..m).map(unknown).collect();
        header.insert(0, h("row"));
        header.push(h("right side"));
        let rows: Vec<Vec<String>> = (0..m)
            .map(|j| {
                let mut r = vec![(j + 1).to_string()];
                r.extend((0..m).map(|col| fmt_sig(entry(j, col))));
                r.push(fmt_sig(rhs(j)));
                r
            })
            .collect();
        out.table(&header, &rows);
    } else {
        out.note(&format!(
            "a {m} x {m} system: its first and last three rows, as (column: value) entries."
        ));
        let cols = |j: usize| -> String {
            let mut cells: Vec<usize> = vec![j];
            if j > 0 {
                cells.insert(0, j - 1);
            }
            if j + 1 < m {
                cells.push(j + 1);
            }
            if cyclic && j == 0 {
                cells.push(m - 1);
            }
            if cyclic && j == m - 1 {
                cells.insert(0, 0);
            }
            cells
                .iter()
                .map(|&c| format!("{}: {}", unknown(c), fmt_sig(entry(j, c))))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut rows: Vec<Vec<String>> = (0..3)
            .map(|j| vec![(j + 1).to_string(), cols(j), fmt_sig(rhs(j))])
            .collect();
        rows.push(vec![h("..."), h("..."), h("...")]);
        rows.extend((m - 3..m).map(|j| vec![(j + 1).to_string(), cols(j), fmt_sig(rhs(j))]));
        out.table(&[h("row"), h("entries"), h("right side")], &rows);
    }
}

fn elimination_table(out: &mut Out, t: &Thomas, row: &impl Fn(usize) -> [f64; 3], r: &[f64]) {
    out.para(
        "Gaussian forward elimination (the Thomas algorithm): each row loses its entry left of the diagonal.",
        "u_i = \\frac{a_{i,i-1}}{a'_{i-1,i-1}}, \\quad a'_{ii} = a_{ii} - u_i a_{i-1,i}, \\quad b'_i = b_i - u_i b'_{i-1}",
    );
    let rows: Vec<Vec<String>> = (0..t.len())
        .map(|i| {
            let u = if i == 0 {
                String::new()
            } else {
                fmt_sig(t.u(row, i))
            };
            vec![(i + 1).to_string(), u, fmt_sig(t.d[i]), fmt_sig(r[i])]
        })
        .collect();
    out.table(
        &[
            h("row"),
            h("u_i"),
            h("diagonal a'_ii"),
            h("right side b'_i"),
        ],
        &rows,
    );
}

fn back_table(out: &mut Out, sys: &SplineSystem, x: &[f64]) {
    out.para(
        "Back substitution, from the last row up:",
        "S''_{last} = \\frac{b'_{last}}{a'_{last}}, \\quad S''_i = \\frac{b'_i - a_{i,i+1} S''_{i+1}}{a'_{ii}}",
    );
    let rows: Vec<Vec<String>> = x
        .iter()
        .enumerate()
        .map(|(j, v)| vec![format!("S''_{}", sys.unknown_knot(j)), fmt_sig(*v)])
        .collect();
    out.table(&[h("unknown"), h("value")], &rows);
}

fn explain_cyclic(
    out: &mut Out,
    sys: &SplineSystem,
    row: &impl Fn(usize) -> [f64; 3],
    r: &mut [f64],
) {
    let m = r.len();
    let Some(c) = Cyclic::factor(m, row) else {
        out.note("the cyclic system is singular.");
        return;
    };
    out.para(
        &format!(
            "Sherman-Morrison: A = A' + u v^T with gamma = -a_11 = {}, u = (gamma, 0, ..., 0, a_N1), v = (1, 0, ..., 0, a_1N / gamma). A' is tridiagonal (corners removed, a'_11 = a_11 - gamma, a'_NN = a_NN - a_N1 a_1N / gamma). Solve A' y = b and A' z = u by elimination, then x = y - f z:",
            fmt_sig(c.gamma())
        ),
        "f = \\frac{y_1 + a_{1N} y_N / \\gamma}{1 + z_1 + a_{1N} z_N / \\gamma}",
    );
    let inner = |i: usize| c.inner_row(row, m, i);
    c.inner.forward(inner, r, 1);
    elimination_table(out, &c.inner, &inner, r);
    c.inner.back(inner, r, 1);
    let f = c.correction(r, 1, 0);
    let rows: Vec<Vec<String>> = (0..m)
        .map(|j| {
            let x = r[j] - f * c.z()[j];
            vec![
                format!("S''_{}", sys.unknown_knot(j)),
                fmt_sig(r[j]),
                fmt_sig(c.z()[j]),
                fmt_sig(x),
            ]
        })
        .collect();
    out.note(&format!("correction factor f = {}", fmt_sig(f)));
    out.table(&[h("unknown"), h("y"), h("z"), h("S'' = y - f z")], &rows);
}

fn recovered_ends(out: &mut Out, sys: &SplineSystem) {
    let text = match sys.shape() {
        SystemShape::Interior => "The ends are natural: S''_0 = S''_N = 0.",
        SystemShape::NotAKnot => {
            "The ends follow from not-a-knot: S''_0 = ((h_0 + h_1) S''_1 - h_0 S''_2) / h_1, S''_N = ((h_{N-2} + h_{N-1}) S''_{N-1} - h_{N-1} S''_{N-2}) / h_{N-2}."
        }
        SystemShape::Parabola => "All three knots share the one S''.",
        SystemShape::Cyclic => "The curve is closed: S''_N = S''_0.",
        _ => return,
    };
    out.note(text);
}

fn coefficient_tables(out: &mut Out, s: &CubicSpline, k: usize, o: &ExplainOptions) {
    let axis = AXES[k];
    let n = s.segment_count();
    out.para(
        "Coefficients of each segment, v(t) = a (t - t_n)^3 + b (t - t_n)^2 + c (t - t_n) + d on [t_n, t_{n+1}]:",
        "a_n = \\frac{S''_{n+1} - S''_n}{6 h_n}, \\quad b_n = \\frac{S''_n}{2}, \\quad c_n = \\frac{v_{n+1} - v_n}{h_n} - \\frac{h_n (2 S''_n + S''_{n+1})}{6}, \\quad d_n = v_n",
    );
    let rows: Vec<Vec<String>> = (0..=n)
        .map(|i| {
            let mut r = vec![
                i.to_string(),
                fmt_sig(s.knots()[i]),
                fmt_sig(s.point(i)[k]),
                fmt_sig(s.second_derivative(i)[k]),
            ];
            if i < n {
                let g = s.segment(i);
                r.extend([g.a[k], g.b[k], g.c[k], g.d[k]].map(fmt_sig));
            } else {
                r.extend(std::iter::repeat_n(String::new(), 4));
            }
            r
        })
        .collect();
    out.table(
        &[
            h("n"),
            h("t"),
            h(axis),
            h("S''"),
            h("a"),
            h("b"),
            h("c"),
            h("d"),
        ],
        &rows,
    );
    out.para(
        &format!("Samples at {} equal steps per segment:", o.per_segment),
        "t = t_n + j h_n / N_{steps}, \\quad j = 0 \\ldots N_{steps} - 1",
    );
    match sample_per_segment(s, o.per_segment) {
        Ok(samples) => {
            let rows: Vec<Vec<String>> = samples
                .iter()
                .map(|p| vec![p.segment.to_string(), fmt_sig(p.t), fmt_sig(p.point[k])])
                .collect();
            out.table(&[h("segment"), h("t"), h(axis)], &rows);
        }
        Err(e) => out.note(&e.to_string()),
    }
}
