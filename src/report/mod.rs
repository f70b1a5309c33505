//! Text output of `fit` and `sample`: readable tables, JSON and CSV.
//!
//! JSON and CSV numbers are printed in the shortest form that reads back to the same
//! `f64` (round-trip exact); tables round to 10 significant digits for reading.

use std::io::{self, Write};

use serde::Serialize;

use crate::error::{Error, Result};
use crate::fit::FittedCurve;
use crate::fit::FittedFile;
use crate::flatten::{
    Affine, FlattenStats, MAX_VERTICES, Sample, SampleMode, sample_curve, vertex_bound,
};
use crate::util::numfmt::fmt_sig;

mod fitout;
mod floats;

/// Output format of `fit`.
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::report::{TableFormat, write_fit};
/// let mut json = Vec::new();
/// write_fit(&mut json, &file, TableFormat::Json)?;
/// let v: serde_json::Value = serde_json::from_slice(&json)?;
/// assert_eq!(v["curves"][0]["segments"].as_array().map(Vec::len), Some(2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TableFormat {
    /// One readable table per curve and coordinate, like the article's.
    #[default]
    #[cfg_attr(
        feature = "cli",
        value(help = "Readable tables, one per curve and coordinate")
    )]
    Table,
    /// `{"curves":[...]}`, see [`write_fit`].
    #[cfg_attr(
        feature = "cli",
        value(help = "One JSON object with every curve's knots, S'' and segment coefficients")
    )]
    Json,
    /// `curve,segment,coordinate,t0,t1,a,b,c,d`.
    #[cfg_attr(feature = "cli", value(help = "One row per segment and coordinate"))]
    Csv,
}

/// Output format of `sample`.
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::{flatten::sample_per_segment, report::{SampleFormat, write_samples}};
/// let samples = vec![sample_per_segment(&file.curves[0].spline, 2)?];
/// let mut csv = Vec::new();
/// write_samples(&mut csv, &file, &samples, false, SampleFormat::Csv)?;
/// let text = String::from_utf8(csv)?;
/// assert_eq!(text.lines().next(), Some("curve,segment,t,x,y,dataset,block"));
/// assert_eq!(text.lines().count(), 1 + 5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SampleFormat {
    /// `curve,segment,t,x,y[,z][,dx,dy[,dz]],dataset,block`.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "curve,segment,t,x,y[,z][,dx,dy[,dz]]"))]
    Csv,
    /// `{"curves":[{"curve":0,"dataset":0,"block":0,"samples":[{"segment":0,"t":0.0,"point":[..],"derivative":[..]}]}]}`.
    #[cfg_attr(
        feature = "cli",
        value(help = "{\"curves\":[{\"curve\":0,\"samples\":[...]}]}")
    )]
    Json,
}

const AXES: [&str; 3] = ["x", "y", "z"];

#[cfg(test)]
#[derive(Serialize)]
struct FitJson<'a> {
    curves: Vec<CurveJson<'a>>,
    /// The first line when it was not data: `{"line", "text", "kind": "name"|"header"}`.
    #[serde(skip_serializing_if = "Option::is_none")]
    name_line: Option<NameLineJson<'a>>,
    /// The coordinates read from dates or times (`["x"]`): their values are seconds since
    /// 1970-01-01 UTC.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    time_axes: Vec<&'static str>,
    /// The coordinates fitted in a log axis' space (`["y"]`): on these, `points`, `bbox`,
    /// `second_derivatives`, the segments' `a b c d` and `arc_length` are in log10 of data
    /// units (the spline is y = 10^(a + b u + c u^2 + d u^3)).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    log10_axes: Vec<&'static str>,
}

#[cfg(test)]
#[derive(Serialize)]
struct NameLineJson<'a> {
    line: usize,
    text: &'a str,
    kind: &'static str,
}

#[cfg(test)]
#[derive(Serialize)]
struct CurveJson<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    name: Option<&'a str>,
    /// Index of the curve's series (one colour and legend entry).
    series: usize,
    /// Data set (0-based, gnuplot's `index`) and block within it.
    dataset: usize,
    block: usize,
    /// First source line.
    line: usize,
    dimension: usize,
    parameterization: &'static str,
    boundary: &'static str,
    closed: bool,
    knots: &'a [f64],
    /// Total arc length, data units.
    arc_length: f64,
    /// Exact bounding box per coordinate: `[[xmin, xmax], [ymin, ymax](, [zmin, zmax])]`.
    bbox: Vec<[f64; 2]>,
    points: Vec<Vec<f64>>,
    second_derivatives: Vec<Vec<f64>>,
    segments: Vec<SegmentJson>,
    /// The original text of x at each knot, where x was read from a date or time.
    #[serde(skip_serializing_if = "Option::is_none")]
    x_text: Option<Vec<&'a str>>,
}

#[cfg(test)]
#[derive(Serialize)]
struct SegmentJson {
    t0: f64,
    t1: f64,
    a: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
    /// Arc length of the segment, data units.
    arc_length: f64,
}

#[cfg(test)]
fn curve_json<'a>(c: &'a FittedCurve, x_text: &'a [(usize, String)]) -> CurveJson<'a> {
    let texts = (!x_text.is_empty()).then(|| {
        c.lines
            .iter()
            .map(|l| {
                x_text
                    .binary_search_by_key(l, |(line, _)| *line)
                    .map_or("", |i| x_text[i].1.as_str())
            })
            .collect()
    });
    let s = &c.spline;
    let dim = s.dim();
    let cut = |v: [f64; 3]| v[..dim].to_vec();
    let knots = s.knots();
    let lengths = crate::flatten::arc_lengths(s);
    CurveJson {
        name: c.name.as_deref(),
        series: c.series,
        dataset: c.dataset,
        block: c.block,
        line: c.lines.first().copied().unwrap_or(0),
        dimension: dim,
        parameterization: s.options().parameterization.name(),
        boundary: s.options().end_condition.name(),
        closed: s.is_closed(),
        knots,
        arc_length: lengths.iter().sum(),
        bbox: s.bbox()[..dim].to_vec(),
        points: (0..knots.len()).map(|i| cut(s.point(i))).collect(),
        second_derivatives: (0..knots.len())
            .map(|i| cut(s.second_derivative(i)))
            .collect(),
        segments: s
            .segments()
            .zip(&lengths)
            .map(|(g, &arc_length)| SegmentJson {
                t0: g.t0,
                t1: g.t1,
                a: cut(g.a),
                b: cut(g.b),
                c: cut(g.c),
                d: cut(g.d),
                arc_length,
            })
            .collect(),
        x_text: texts,
    }
}

/// Writes the coefficients of every curve of `file` in `format`.
///
/// JSON shape (a contract read by other tools):
/// `{"curves":[{"dimension":2,"parameterization":"uniform","boundary":"natural","closed":false,
/// "knots":[...],"points":[[x,y],...],"second_derivatives":[[sx,sy],...],
/// "segments":[{"t0":0,"t1":1,"a":[ax,ay],"b":[...],"c":[...],"d":[...]}, ...]}]}`,
/// plus `"name"` when the file names the curve, `"series"`, `"dataset"` and `"block"` (where
/// the curve came from: its series, gnuplot data set and block, 0-based) and `"line"` (its
/// first source line), `"arc_length"` (data units) per curve and per segment, and the exact
/// bounding box `"bbox"` per curve, and `"name_line"` (`{"line","text","kind"}`, kind
/// `"name"` or `"header"`) when the file's first line was not data. CSV rows end with the
/// curve's `dataset,block`.
///
/// ```
/// use splinefig::report::{TableFormat, write_fit};
/// use splinefig::{parse_points, fit::fit_point_file};
///
/// let file = fit_point_file(&parse_points(b"0 0\n1 1\n2 0\n", "p", &Default::default())?, splinefig::FitOptions::default())?;
/// let mut csv = Vec::new();
/// write_fit(&mut csv, &file, TableFormat::Csv)?;
/// let text = String::from_utf8(csv).unwrap();
/// assert!(text.starts_with("curve,segment,coordinate,t0,t1,a,b,c,d"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_fit(out: &mut dyn Write, file: &FittedFile, format: TableFormat) -> io::Result<()> {
    match format {
        TableFormat::Json => fitout::write_json(out, file, true),
        TableFormat::Csv => fitout::write_csv(out, file),
        TableFormat::Table => {
            for (k, axis) in AXES.iter().enumerate() {
                if file.log_coords[k] {
                    writeln!(
                        out,
                        "{axis} is fitted on a log axis: its values and coefficients are log10 {axis}\n"
                    )?;
                }
            }
            for (ci, c) in file.curves.iter().enumerate() {
                if ci > 0 {
                    writeln!(out)?;
                }
                write_table(out, ci, c)?;
            }
            Ok(())
        }
    }
}

/// The JSON of [`write_fit`] without its `arc_length` fields (per curve and per segment):
/// what `fit --format json --no-arc-length` writes, for big fits where the lengths'
/// quadrature would be a third of the time.
///
/// ```
/// use splinefig::report::write_fit_json_without_arc_lengths;
/// use splinefig::{parse_points, fit::fit_point_file};
///
/// let file = fit_point_file(&parse_points(b"0 0\n1 1\n2 0\n", "p", &Default::default())?, splinefig::FitOptions::default())?;
/// let mut json = Vec::new();
/// write_fit_json_without_arc_lengths(&mut json, &file)?;
/// let v: serde_json::Value = serde_json::from_slice(&json)?;
/// assert!(v["curves"][0].get("arc_length").is_none() && v["curves"][0]["segments"][0].get("t0").is_some());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_fit_json_without_arc_lengths(
    out: &mut dyn Write,
    file: &FittedFile,
) -> io::Result<()> {
    fitout::write_json(out, file, false)
}

/// The JSON of [`write_fit`] as serde_json makes it from the documented shape: the oracle the
/// byte writer of `fitout` is checked against.
#[cfg(test)]
pub(crate) fn fit_json_by_serde(file: &FittedFile) -> Vec<u8> {
    let json = FitJson {
        curves: file
            .curves
            .iter()
            .map(|c| curve_json(c, &file.x_text))
            .collect(),
        time_axes: AXES
            .iter()
            .zip(file.time_axes)
            .filter_map(|(a, t)| t.then_some(*a))
            .collect(),
        log10_axes: AXES
            .iter()
            .zip(file.log_coords)
            .filter_map(|(a, t)| t.then_some(*a))
            .collect(),
        name_line: file.name_line.as_ref().map(|n| NameLineJson {
            line: n.line,
            text: &n.text,
            kind: n.kind,
        }),
    };
    let mut out = serde_json::to_vec(&json).unwrap();
    out.push(b'\n');
    out
}

fn write_table(out: &mut dyn Write, index: usize, c: &FittedCurve) -> io::Result<()> {
    let s = &c.spline;
    let n = s.segment_count();
    let name = c
        .name
        .as_deref()
        .map(|n| format!(" \"{}\"", crate::util::escape::escape_controls(n)))
        .unwrap_or_default();
    writeln!(
        out,
        "curve {}{name}: {} points, {} segments, {}D, parameterization {}, boundary {}{} (data set {}, block {}, line {})",
        index + 1,
        s.knots().len(),
        n,
        s.dim(),
        s.options().parameterization.name(),
        s.options().end_condition.name(),
        if s.is_closed() { ", closed" } else { "" },
        c.dataset,
        c.block,
        c.lines.first().copied().unwrap_or(0),
    )?;
    if let Some(sm) = &c.smoothing {
        writeln!(
            out,
            "  smoothing spline ({}): lambda = {}, df = {}, GCV = {}, RSS = {}, rms residual = {}; the spline passes near the measured points, not through them",
            sm.method,
            fmt_sig(sm.lambda),
            fmt_sig(sm.df),
            fmt_sig(sm.gcv),
            fmt_sig(sm.rss),
            fmt_sig(sm.rms)
        )?;
    }
    if n == 0 {
        let p = s.point(0);
        let coords: Vec<String> = p[..s.dim()].iter().map(|&v| fmt_sig(v)).collect();
        return writeln!(out, "  lone point ({}): no segments", coords.join(", "));
    }
    for (k, axis) in AXES.iter().enumerate().take(s.dim()) {
        writeln!(out)?;
        writeln!(
            out,
            "{:>4} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16} {:>16}",
            "n", "t", axis, "S''", "a", "b", "c", "d"
        )?;
        for i in 0..=n {
            write!(
                out,
                "{i:>4} {:>16} {:>16} {:>16}",
                fmt_sig(s.knots()[i]),
                fmt_sig(s.point(i)[k]),
                fmt_sig(s.second_derivative(i)[k])
            )?;
            if i < n {
                let g = s.segment(i);
                write!(
                    out,
                    " {:>16} {:>16} {:>16} {:>16}",
                    fmt_sig(g.a[k]),
                    fmt_sig(g.b[k]),
                    fmt_sig(g.c[k]),
                    fmt_sig(g.d[k])
                )?;
            }
            writeln!(out)?;
        }
    }
    Ok(())
}

#[derive(Serialize)]
struct CurveSamplesJson {
    curve: usize,
    series: usize,
    dataset: usize,
    block: usize,
    samples: Vec<SampleJson>,
}

#[derive(Serialize)]
struct SampleJson {
    segment: usize,
    t: f64,
    point: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    derivative: Option<Vec<f64>>,
}

/// Writes sampled points of every curve: `samples[i]` belongs to curve `i` of `file`.
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::{flatten::sample_per_segment, report::{SampleFormat, write_samples}};
/// let samples = vec![sample_per_segment(&file.curves[0].spline, 1)?];
/// let mut json = Vec::new();
/// write_samples(&mut json, &file, &samples, true, SampleFormat::Json)?;
/// let v: serde_json::Value = serde_json::from_slice(&json)?;
/// assert_eq!(v["curves"][0]["samples"][2]["point"], serde_json::json!([3.0, 3.0]));
/// assert!(v["curves"][0]["samples"][0]["derivative"].is_array());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_samples(
    out: &mut dyn Write,
    file: &FittedFile,
    samples: &[Vec<Sample>],
    derivatives: bool,
    format: SampleFormat,
) -> io::Result<()> {
    let mut w = SampleWriter::begin(out, file, derivatives, format)?;
    for (ci, curve) in samples.iter().enumerate() {
        w.curve(ci, curve)?;
    }
    w.finish()
}

/// Samples every curve of `file` in `mode` and writes them as they come (one curve in
/// memory at a time), with one budget of [`MAX_VERTICES`] samples for the whole run,
/// checked before anything is written: an error leaves no partial output. Returns the
/// flattening statistics (for `--stats`).
///
/// ```
/// # use splinefig::{FitOptions, parse_points, fit::fit_point_file};
/// # let file = fit_point_file(&parse_points(b"0 0\n1 2\n3 3\n", "p.dat", &Default::default())?, FitOptions::default())?;
/// use splinefig::{flatten::SampleMode, report::{SampleFormat, write_sampled_file}};
/// let mut csv = Vec::new();
/// let stats = write_sampled_file(&mut csv, &file, SampleMode::Tolerance(1e-3), false, SampleFormat::Csv)?;
/// assert_eq!(String::from_utf8(csv)?.lines().count(), 1 + stats.vertices);
/// assert!(stats.max_deviation <= 1e-3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_sampled_file(
    out: &mut dyn Write,
    file: &FittedFile,
    mode: SampleMode,
    derivatives: bool,
    format: SampleFormat,
) -> Result<FlattenStats> {
    // A cheap upper bound first; past the budget, an exact count (nothing kept).
    let bound: f64 = file
        .curves
        .iter()
        .map(|c| match mode {
            SampleMode::PerSegment(n) => (c.spline.segment_count() * n.max(1) + 1) as f64,
            SampleMode::Tolerance(t) => vertex_bound(&c.spline, &Affine::IDENTITY, t),
            SampleMode::Arc(_) => f64::INFINITY,
        })
        .sum();
    if bound > MAX_VERTICES as f64 {
        let mut budget = MAX_VERTICES;
        for c in &file.curves {
            let (s, _) = sample_curve(&c.spline, mode, budget)?;
            budget -= s.len().min(budget);
        }
    }
    let io = |source| Error::Output {
        path: "<standard output>".into(),
        source,
    };
    let mut w = SampleWriter::begin(out, file, derivatives, format).map_err(io)?;
    let mut stats = FlattenStats::default();
    let mut budget = MAX_VERTICES;
    for (ci, c) in file.curves.iter().enumerate() {
        let (s, st) = sample_curve(&c.spline, mode, budget)?;
        budget -= s.len().min(budget);
        stats.add(&st);
        w.curve(ci, &s).map_err(io)?;
    }
    w.finish().map_err(io)?;
    Ok(stats)
}

/// Writes samples curve by curve.
struct SampleWriter<'a> {
    out: &'a mut dyn Write,
    file: &'a FittedFile,
    dim: usize,
    derivatives: bool,
    format: SampleFormat,
    floats: floats::Floats,
}

impl<'a> SampleWriter<'a> {
    fn begin(
        out: &'a mut dyn Write,
        file: &'a FittedFile,
        derivatives: bool,
        format: SampleFormat,
    ) -> io::Result<SampleWriter<'a>> {
        let dim = file.curves.first().map_or(2, |c| c.spline.dim());
        match format {
            SampleFormat::Csv => {
                write!(out, "curve,segment,t,{}", AXES[..dim].join(","))?;
                if derivatives {
                    for axis in &AXES[..dim] {
                        write!(out, ",d{axis}")?;
                    }
                }
                writeln!(out, ",dataset,block")?;
            }
            SampleFormat::Json => write!(out, "{{\"curves\":[")?,
        }
        Ok(SampleWriter {
            out,
            file,
            dim,
            derivatives,
            format,
            floats: floats::Floats::new(),
        })
    }

    fn curve(&mut self, ci: usize, samples: &[Sample]) -> io::Result<()> {
        let c = &self.file.curves[ci];
        let dim = self.dim;
        // Splines fitted in log space are sampled there and written in data units:
        // y = 10^u, dy/dt = ln 10 * y * du/dt.
        let logged: Vec<Sample>;
        let samples = if self.file.log_coords == [false; 3] {
            samples
        } else {
            logged = samples
                .iter()
                .map(|s| {
                    let point = self.file.to_data(s.point);
                    let mut deriv = s.deriv;
                    for k in (0..3).filter(|&k| self.file.log_coords[k]) {
                        deriv[k] *= std::f64::consts::LN_10 * point[k];
                    }
                    Sample { point, deriv, ..*s }
                })
                .collect();
            &logged
        };
        match self.format {
            SampleFormat::Csv => {
                for s in samples {
                    write!(self.out, "{ci},{},", s.segment)?;
                    self.out.write_all(self.floats.csv(s.t))?;
                    for v in &s.point[..dim] {
                        self.out.write_all(b",")?;
                        self.out.write_all(self.floats.csv(*v))?;
                    }
                    if self.derivatives {
                        for v in &s.deriv[..dim] {
                            self.out.write_all(b",")?;
                            self.out.write_all(self.floats.csv(*v))?;
                        }
                    }
                    writeln!(self.out, ",{},{}", c.dataset, c.block)?;
                }
                Ok(())
            }
            SampleFormat::Json => {
                if ci > 0 {
                    write!(self.out, ",")?;
                }
                let json = CurveSamplesJson {
                    curve: ci,
                    series: c.series,
                    dataset: c.dataset,
                    block: c.block,
                    samples: samples
                        .iter()
                        .map(|s| SampleJson {
                            segment: s.segment,
                            t: s.t,
                            point: s.point[..dim].to_vec(),
                            derivative: self.derivatives.then(|| s.deriv[..dim].to_vec()),
                        })
                        .collect(),
                };
                serde_json::to_writer(&mut *self.out, &json)?;
                Ok(())
            }
        }
    }

    fn finish(self) -> io::Result<()> {
        if self.format == SampleFormat::Json {
            writeln!(self.out, "]}}")?;
        }
        Ok(())
    }
}
