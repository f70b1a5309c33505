//! `fit --format csv` and `--format json` written straight into byte buffers: Żmij's and
//! itoa's digits copied in at a cursor (no `write!` machinery per field), the segments of a big
//! curve formatted in chunks on all cores and written in order, so the bytes are the same
//! whatever the thread count. The JSON is byte for byte what `serde_json` makes of the
//! shape documented at [`super::write_fit`] (a test compares them).

use std::io::{self, Write};

use rayon::prelude::*;

use super::AXES;
use super::floats::Floats;
use crate::fit::{FittedCurve, FittedFile};

/// Segments per chunk formatted by one task.
const CHUNK: usize = 16_384;

/// A byte buffer with the number formats of the fit's CSV and JSON: bytes `..pos` written,
/// the rest zeroed room. A field's digits are a few to 24 bytes, too short for a `memcpy`
/// call to pay (those calls were a sixth of the JSON's time, growing the length field by
/// field another tenth): up to 32 bytes go as two overlapping copies of a fixed size (16, 8
/// or 4 bytes, moved in registers) into room kept ahead of `pos`.
struct Out {
    buf: Vec<u8>,
    pos: usize,
    floats: Floats,
    itoa: itoa::Buffer,
}

/// Room kept ahead of the written bytes for one short field.
const SHORT: usize = 32;

impl Out {
    fn with_capacity(n: usize) -> Out {
        Out {
            // Zeroed by the allocator (fresh pages are zero already).
            buf: vec![0; n + SHORT],
            pos: 0,
            floats: Floats::new(),
            itoa: itoa::Buffer::new(),
        }
    }

    /// The bytes written.
    fn bytes(&self) -> &[u8] {
        &self.buf[..self.pos]
    }

    /// The bytes written, as a vector.
    fn into_bytes(mut self) -> Vec<u8> {
        self.buf.truncate(self.pos);
        self.buf
    }

    /// Room for `n` more bytes past `pos`.
    #[inline(always)]
    fn room(&mut self, n: usize) {
        if self.pos + n > self.buf.len() {
            self.grow(n);
        }
    }

    #[cold]
    fn grow(&mut self, n: usize) {
        let len = (2 * self.buf.len()).max(self.pos + n + SHORT);
        self.buf.resize(len, 0);
    }

    #[inline(always)]
    fn raw(&mut self, s: &[u8]) {
        let n = s.len();
        if n > SHORT {
            self.room(n);
            self.buf[self.pos..self.pos + n].copy_from_slice(s);
            self.pos += n;
            return;
        }
        self.room(SHORT);
        put_short(&mut self.buf, &mut self.pos, s);
    }

    #[inline]
    fn int(&mut self, v: usize) {
        self.room(SHORT);
        // At most 20 digits.
        put_short(&mut self.buf, &mut self.pos, self.itoa.format(v).as_bytes());
    }

    /// As the CSV writes floats: ryu's shortest round-trip form (`NaN`, `inf` as ryu
    /// prints them).
    #[inline]
    fn csv_f64(&mut self, v: f64) {
        self.room(SHORT);
        put_short(&mut self.buf, &mut self.pos, self.floats.csv(v));
    }

    /// As serde_json writes floats: its form for finite values, `null` otherwise.
    #[inline]
    fn json_f64(&mut self, v: f64) {
        if v.is_finite() {
            self.room(SHORT);
            put_short(&mut self.buf, &mut self.pos, self.floats.json_finite(v));
        } else {
            self.raw(b"null");
        }
    }

    /// Writes again the `len` (at most [`SHORT`]) bytes written at `at`.
    #[inline]
    fn repeat(&mut self, at: usize, len: usize) {
        self.room(SHORT);
        // The fixed-size copy may carry bytes past the field; they lie past `pos` and are
        // overwritten by what follows.
        self.buf.copy_within(at..at + SHORT, self.pos);
        self.pos += len.min(SHORT);
    }

    /// `[v0,v1,...]` of the first `dim` values.
    #[inline]
    fn json_coords(&mut self, v: &[f64; 3], dim: usize) {
        self.raw(b"[");
        for (k, x) in v[..dim].iter().enumerate() {
            if k > 0 {
                self.raw(b",");
            }
            self.json_f64(*x);
        }
        self.raw(b"]");
    }

    /// A JSON string, escaped exactly as serde_json escapes it.
    fn json_str(&mut self, s: &str) {
        let mut text = Vec::new();
        // Writing into a Vec cannot fail.
        let _ = serde_json::to_writer(&mut text, s);
        self.raw(&text);
    }
}

/// Writes `s` (at most [`SHORT`] bytes) at `*pos` of `buf` (which has [`SHORT`] bytes of
/// room there) by two overlapping fixed-size copies, and moves `*pos` past it.
#[inline(always)]
fn put_short(buf: &mut [u8], pos: &mut usize, s: &[u8]) {
    let n = s.len();
    let d = &mut buf[*pos..*pos + SHORT];
    if n >= 16 {
        d[..16].copy_from_slice(&s[..16]);
        d[n - 16..n].copy_from_slice(&s[n - 16..n]);
    } else if n >= 8 {
        d[..8].copy_from_slice(&s[..8]);
        d[n - 8..n].copy_from_slice(&s[n - 8..n]);
    } else if n >= 4 {
        d[..4].copy_from_slice(&s[..4]);
        d[n - 4..n].copy_from_slice(&s[n - 4..n]);
    } else {
        for (d, s) in d.iter_mut().zip(s) {
            *d = *s;
        }
    }
    *pos += n;
}

/// Formats `n` items in chunks of [`CHUNK`] on all cores with `each(range, out)` (about
/// `bytes_per_item` each) and writes the chunks to `w` in order, a few at a time (memory
/// stays bounded), the next few formatted while the last are written.
fn par_write(
    w: &mut dyn Write,
    n: usize,
    bytes_per_item: usize,
    each: &(dyn Fn(std::ops::Range<usize>, &mut Out) + Sync),
) -> io::Result<()> {
    let chunks: Vec<std::ops::Range<usize>> = (0..n)
        .step_by(CHUNK)
        .map(|s| s..(s + CHUNK).min(n))
        .collect();
    let format = |group: &[std::ops::Range<usize>]| -> Vec<Vec<u8>> {
        group
            .par_iter()
            .map(|r| {
                let mut out = Out::with_capacity(r.len() * bytes_per_item + 64);
                each(r.clone(), &mut out);
                out.into_bytes()
            })
            .collect()
    };
    let write = |w: &mut dyn Write, parts: Vec<Vec<u8>>| -> io::Result<()> {
        parts.iter().try_for_each(|p| w.write_all(p))
    };
    let window = 4 * rayon::current_num_threads().max(1);
    let mut pending: Vec<Vec<u8>> = Vec::new();
    for group in chunks.chunks(window) {
        let last = std::mem::take(&mut pending);
        // The writer stays on this thread (it need not be Send); the formatting runs beside.
        let (parts, written) = std::thread::scope(|scope| {
            let next = scope.spawn(|| format(group));
            let written = write(&mut *w, last);
            (next.join(), written)
        });
        written?;
        pending = parts.map_err(|_| io::Error::other("formatting the output failed"))?;
    }
    write(w, pending)
}

/// `curve,segment,coordinate,t0,t1,a,b,c,d,dataset,block` rows.
pub(super) fn write_csv(w: &mut dyn Write, file: &FittedFile) -> io::Result<()> {
    let smoothed = file.curves.iter().any(|c| c.smoothing.is_some());
    w.write_all(b"curve,segment,coordinate,t0,t1,a,b,c,d,dataset,block")?;
    // Smoothing splines: lambda, df, GCV and RSS of the curve, and the measured value and
    // residual of the coordinate at both ends of the segment (so every point has its own).
    w.write_all(if smoothed {
        &b",lambda,df,gcv,rss,measured0,residual0,measured1,residual1\n"[..]
    } else {
        b"\n"
    })?;
    for (ci, c) in file.curves.iter().enumerate() {
        let s = &c.spline;
        // A coordinate fitted in log space is named as such: log10_y.
        let names: Vec<String> = (0..s.dim())
            .map(|k| {
                let log = if file.log_coords[k] { "log10_" } else { "" };
                format!("{log}{}", AXES[k])
            })
            .collect();
        par_write(w, s.segment_count(), 120 * names.len(), &|range, out| {
            // Each knot's digits once: t1 of a segment is t0 of the next, and both are on
            // every coordinate's row.
            let (mut t0, mut t1) = (Vec::with_capacity(32), Vec::with_capacity(32));
            let mut floats = Floats::new();
            for si in range.clone() {
                let g = s.segment(si);
                if si == range.start {
                    t1.clear();
                    t1.extend_from_slice(floats.csv(g.t0));
                }
                std::mem::swap(&mut t0, &mut t1);
                t1.clear();
                t1.extend_from_slice(floats.csv(g.t1));
                for (k, name) in names.iter().enumerate() {
                    out.int(ci);
                    out.raw(b",");
                    out.int(si);
                    out.raw(b",");
                    out.raw(name.as_bytes());
                    out.raw(b",");
                    out.raw(&t0);
                    out.raw(b",");
                    out.raw(&t1);
                    for v in [g.a[k], g.b[k], g.c[k], g.d[k]] {
                        out.raw(b",");
                        out.csv_f64(v);
                    }
                    out.raw(b",");
                    out.int(c.dataset);
                    out.raw(b",");
                    out.int(c.block);
                    if smoothed {
                        smoothing_columns(out, c, si, k);
                    }
                    out.raw(b"\n");
                }
            }
        })?;
    }
    Ok(())
}

/// A smoothing spline's CSV columns on the row of segment `si`, coordinate `k` (empty
/// fields for an interpolating curve of a file that has smoothed ones).
fn smoothing_columns(out: &mut Out, c: &crate::fit::FittedCurve, si: usize, k: usize) {
    let Some(sm) = &c.smoothing else {
        out.raw(b",,,,,,,,");
        return;
    };
    for v in [sm.lambda, sm.df, sm.gcv, sm.rss] {
        out.raw(b",");
        out.csv_f64(v);
    }
    for i in [si, si + 1] {
        out.raw(b",");
        out.csv_f64(sm.measured[i][k]);
        out.raw(b",");
        out.csv_f64(sm.residual(&c.spline, i)[k]);
    }
}

/// `[v,...]` of `n` coordinate triples given by `at(i)`.
fn json_rows(
    w: &mut dyn Write,
    n: usize,
    dim: usize,
    at: &(dyn Fn(usize) -> [f64; 3] + Sync),
) -> io::Result<()> {
    w.write_all(b"[")?;
    par_write(w, n, 24 * dim + 4, &|range, out| {
        for i in range {
            if i > 0 {
                out.raw(b",");
            }
            out.json_coords(&at(i), dim);
        }
    })?;
    w.write_all(b"]")
}

fn write_curve(
    w: &mut dyn Write,
    c: &FittedCurve,
    x_text: &[(usize, String)],
    with_lengths: bool,
) -> io::Result<()> {
    let s = &c.spline;
    let dim = s.dim();
    let knots = s.knots();
    let lengths = if with_lengths {
        crate::flatten::arc_lengths(s)
    } else {
        Vec::new()
    };
    let mut head = Out::with_capacity(256);
    head.raw(b"{");
    if let Some(name) = c.name.as_deref() {
        head.raw(b"\"name\":");
        head.json_str(name);
        head.raw(b",");
    }
    for (key, v) in [
        ("series", c.series),
        ("dataset", c.dataset),
        ("block", c.block),
        ("line", c.lines.first().copied().unwrap_or(0)),
        ("dimension", dim),
    ] {
        head.raw(b"\"");
        head.raw(key.as_bytes());
        head.raw(b"\":");
        head.int(v);
        head.raw(b",");
    }
    head.raw(b"\"parameterization\":");
    head.json_str(s.options().parameterization.name());
    head.raw(b",\"boundary\":");
    head.json_str(s.options().end_condition.name());
    head.raw(if s.is_closed() {
        b",\"closed\":true,\"knots\":"
    } else {
        b",\"closed\":false,\"knots\":"
    });
    w.write_all(head.bytes())?;
    w.write_all(b"[")?;
    par_write(w, knots.len(), 24, &|range, out| {
        for i in range {
            if i > 0 {
                out.raw(b",");
            }
            out.json_f64(knots[i]);
        }
    })?;
    let mut mid = Out::with_capacity(256);
    mid.raw(b"]");
    if with_lengths {
        mid.raw(b",\"arc_length\":");
        mid.json_f64(lengths.iter().sum());
    }
    mid.raw(b",\"bbox\":[");
    for (k, r) in s.bbox()[..dim].iter().enumerate() {
        if k > 0 {
            mid.raw(b",");
        }
        mid.json_coords(&[r[0], r[1], 0.0], 2);
    }
    mid.raw(b"],\"points\":");
    w.write_all(mid.bytes())?;
    json_rows(w, knots.len(), dim, &|i| s.point(i))?;
    w.write_all(b",\"second_derivatives\":")?;
    json_rows(w, knots.len(), dim, &|i| s.second_derivative(i))?;
    w.write_all(b",\"segments\":[")?;
    par_write(w, s.segment_count(), 100 + 96 * dim, &|range, out| {
        let mut last_t1: Option<(u64, usize, usize)> = None;
        for i in range {
            let g = s.segment(i);
            out.raw(if i > 0 { b",{\"t0\":" } else { b"{\"t0\":" });
            // A segment's t0 is the last one's t1: its digits are copied, not made again.
            match last_t1 {
                Some((v, at, len)) if v == g.t0.to_bits() => out.repeat(at, len),
                _ => out.json_f64(g.t0),
            }
            out.raw(b",\"t1\":");
            let at = out.pos;
            out.json_f64(g.t1);
            last_t1 = Some((g.t1.to_bits(), at, out.pos - at));
            for (key, v) in [
                (&b",\"a\":"[..], g.a),
                (b",\"b\":", g.b),
                (b",\"c\":", g.c),
                (b",\"d\":", g.d),
            ] {
                out.raw(key);
                out.json_coords(&v, dim);
            }
            if with_lengths {
                out.raw(b",\"arc_length\":");
                out.json_f64(lengths[i]);
            }
            out.raw(b"}");
        }
    })?;
    w.write_all(b"]")?;
    write_extras(w, c, x_text)?;
    w.write_all(b"}")
}

/// The fields a curve has only sometimes: the text of date x values, and a smoothing
/// spline's figures, measured points and residuals.
fn write_extras(w: &mut dyn Write, c: &FittedCurve, x_text: &[(usize, String)]) -> io::Result<()> {
    let s = &c.spline;
    let (n, dim) = (s.knots().len(), s.dim());
    if !x_text.is_empty() {
        let mut t = Out::with_capacity(64 * c.lines.len());
        t.raw(b",\"x_text\":[");
        for (j, l) in c.lines.iter().enumerate() {
            if j > 0 {
                t.raw(b",");
            }
            let text = x_text
                .binary_search_by_key(l, |(line, _)| *line)
                .map_or("", |i| x_text[i].1.as_str());
            t.json_str(text);
        }
        t.raw(b"]");
        w.write_all(t.bytes())?;
    }
    if let Some(sm) = &c.smoothing {
        let mut t = Out::with_capacity(256);
        t.raw(b",\"smoothing\":{\"method\":");
        t.json_str(sm.method);
        for (key, v) in [
            (&b",\"lambda\":"[..], sm.lambda),
            (b",\"df\":", sm.df),
            (b",\"gcv\":", sm.gcv),
            (b",\"rss\":", sm.rss),
            (b",\"rms\":", sm.rms),
        ] {
            t.raw(key);
            t.json_f64(v);
        }
        t.raw(b"},\"measured\":");
        w.write_all(t.bytes())?;
        json_rows(w, n, dim, &|i| sm.measured[i])?;
        w.write_all(b",\"residuals\":")?;
        json_rows(w, n, dim, &|i| sm.residual(s, i))?;
    }
    Ok(())
}

/// The fit as one line of JSON (see [`super::write_fit`]); without the `arc_length` fields
/// unless `with_lengths`.
pub(super) fn write_json(
    w: &mut dyn Write,
    file: &FittedFile,
    with_lengths: bool,
) -> io::Result<()> {
    w.write_all(b"{\"curves\":[")?;
    for (i, c) in file.curves.iter().enumerate() {
        if i > 0 {
            w.write_all(b",")?;
        }
        write_curve(w, c, &file.x_text, with_lengths)?;
    }
    w.write_all(b"]")?;
    let mut tail = Out::with_capacity(256);
    if let Some(n) = &file.name_line {
        tail.raw(b",\"name_line\":{\"line\":");
        tail.int(n.line);
        tail.raw(b",\"text\":");
        tail.json_str(&n.text);
        tail.raw(b",\"kind\":");
        tail.json_str(n.kind);
        tail.raw(b"}");
    }
    for (key, flags) in [
        ("time_axes", file.time_axes),
        ("log10_axes", file.log_coords),
    ] {
        let names: Vec<&str> = AXES
            .iter()
            .zip(flags)
            .filter_map(|(a, t)| t.then_some(*a))
            .collect();
        if !names.is_empty() {
            tail.raw(b",\"");
            tail.raw(key.as_bytes());
            tail.raw(b"\":[");
            for (j, a) in names.iter().enumerate() {
                if j > 0 {
                    tail.raw(b",");
                }
                tail.json_str(a);
            }
            tail.raw(b"]");
        }
    }
    tail.raw(b"}\n");
    w.write_all(tail.bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::{FileFit, fit_point_file};
    use crate::input::{ReadOptions, parse_points};
    use crate::spline::{EndCondition, FitOptions, Parameterization};

    fn walk(n: usize) -> String {
        crate::test_util::random_walk(n, 7)
            .iter()
            .map(|p| format!("{:.6},{:.6}\n", p[0], p[1]))
            .collect()
    }

    /// The CSV as the `write!` loop it replaces printed it.
    fn csv_by_write(file: &FittedFile) -> Vec<u8> {
        let mut out = Vec::new();
        writeln!(out, "curve,segment,coordinate,t0,t1,a,b,c,d,dataset,block").unwrap();
        let mut buf = ryu::Buffer::new();
        for (ci, c) in file.curves.iter().enumerate() {
            for (si, g) in c.spline.segments().enumerate() {
                for (k, axis) in AXES.iter().enumerate().take(c.spline.dim()) {
                    let log = if file.log_coords[k] { "log10_" } else { "" };
                    write!(out, "{ci},{si},{log}{axis}").unwrap();
                    for v in [g.t0, g.t1, g.a[k], g.b[k], g.c[k], g.d[k]] {
                        write!(out, ",{}", buf.format(v)).unwrap();
                    }
                    writeln!(out, ",{},{}", c.dataset, c.block).unwrap();
                }
            }
        }
        out
    }

    fn check(file: &FittedFile) {
        let mut json = Vec::new();
        write_json(&mut json, file, true).unwrap();
        let want = super::super::fit_json_by_serde(file);
        assert!(
            json == want,
            "JSON differs:\n{}\n{}",
            String::from_utf8_lossy(&json[..json.len().min(400)]),
            String::from_utf8_lossy(&want[..want.len().min(400)])
        );
        let mut csv = Vec::new();
        write_csv(&mut csv, file).unwrap();
        assert!(csv == csv_by_write(file), "CSV differs");
    }

    #[test]
    fn the_byte_writers_match_serde_and_the_write_loop() {
        let read =
            |text: &str, opts: &ReadOptions| parse_points(text.as_bytes(), "t.csv", opts).unwrap();
        let plain = ReadOptions::default();
        let cases = [
            // Named series (a name that needs escapes), a lone point, a header line.
            read(
                "x y\n# name: a \"quoted\"\\ name\t!\n0 0\n1 2\n3 3\n\n\n# name: b\n5 5\n\n\n7 7\n8 9\n",
                &plain,
            ),
            read(
                "0 0 0\n1 1 2\n2 0 1\n3 1 0\n",
                &ReadOptions {
                    three_d: true,
                    ..Default::default()
                },
            ),
            read(
                "2026-01-01T00:00:00Z,1\n2026-01-02T00:00:00Z,3\n2026-01-04T12:00:00Z,2\n",
                &plain,
            ),
            read("NACA 0012\n1 0\n0.5 0.06\n0 0\n0.5 -0.06\n1 0\n", &plain),
            read(&walk(3 * CHUNK + 77), &plain),
            // Exponents both ways: serde_json's JSON writes 1e+20, the CSV (ryu's form) 1e20.
            read("1e20 1e-7\n2.5e20 -3e-7\n4e20 2e-7\n7e20 0\n", &plain),
        ];
        let mut checked = 0;
        for file in &cases {
            for fit in [
                FitOptions::default(),
                FitOptions {
                    parameterization: Parameterization::Centripetal,
                    end_condition: EndCondition::NotAKnot,
                    ..FitOptions::default()
                },
                FitOptions {
                    parameterization: Parameterization::ChordLength,
                    end_condition: EndCondition::Periodic,
                    ..FitOptions::default()
                },
            ] {
                // The 3-point-per-block first file cannot close its lone point: skipped.
                if let Ok(fitted) = fit_point_file(file, fit) {
                    check(&fitted);
                    checked += 1;
                }
            }
        }
        assert!(checked >= 13, "only {checked} of 15 cases fitted");
        let decades = read("1 1\n2 100\n3 10000\n4 10\n", &plain);
        check(
            &fit_point_file(
                &decades,
                FileFit::log(FitOptions::default(), [false, true, false]),
            )
            .unwrap(),
        );
    }
}
