//! XYZ molecule files: frames of a count line, a comment line and one line per atom,
//! `El x y z` (the element's symbol or atomic number, then Cartesian coordinates; more
//! fields may follow, as extended XYZ writes them).
//!
//! A file is taken for XYZ when its first line is one whole number (the atom count) and
//! its third an atom line (the second is the comment); then every frame must have the
//! atoms its count line says, and an error names the line where one does not. Each frame is one piece, in 3D (x, y, z from fields 2, 3, 4, or
//! those `--columns` names among them), the atoms' symbols kept as point labels.

use crate::error::{Error, Result};
use crate::input::{
    Curve, Delimiter, FileKind, MAX_POINTS, PointFile, ReadOptions, Series, Warning, clip_text,
    number,
};

/// The file read as XYZ, or `None` when it is not one (it is then read as columns).
pub(super) fn read_xyz(
    bytes: &[u8],
    source_name: &str,
    options: &ReadOptions,
) -> Option<Result<PointFile>> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    // Cheap first: a first line of one whole number (most files fail here).
    let first_end = memchr::memchr(b'\n', bytes).unwrap_or(bytes.len());
    atom_count(std::str::from_utf8(&bytes[..first_end]).ok()?)?;
    let text = std::str::from_utf8(bytes).ok()?;
    let lines: Vec<&str> = text.lines().collect();
    atom_count(lines.first()?)?;
    // A count line, a comment, then an atom line: XYZ (read_frames checks every frame).
    atom(lines.get(2)?)?;
    Some(read_frames(&lines, source_name, options))
}

/// The count line's number of atoms: one whole number, 1 to [`MAX_POINTS`].
fn atom_count(line: &str) -> Option<usize> {
    let t = line.trim();
    let n: usize = t.parse().ok()?;
    (1..=MAX_POINTS).contains(&n).then_some(n)
}

/// An atom line's symbol and fields: a symbol (letters, perhaps digits after them, as
/// `C1`) or an atomic number, then at least three numbers.
fn atom(line: &str) -> Option<(&str, Vec<&str>)> {
    let fields: Vec<&str> = line.split_whitespace().collect();
    let symbol = *fields.first()?;
    let letters = symbol.chars().next()?.is_ascii_alphabetic()
        && symbol.len() <= 8
        && symbol
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_');
    let atomic_number = symbol.parse::<u8>().is_ok_and(|z| z >= 1);
    let numbers = fields.len() >= 4
        && fields[1..4]
            .iter()
            .all(|f| number::parse_f64(f.as_bytes()).is_some_and(f64::is_finite));
    ((letters || atomic_number) && numbers).then_some((symbol, fields))
}

/// Which fields of an atom line are x, y (and z): 0-based, from `--columns` (1-based
/// numbers, or the names element, x, y, z) or 1, 2, 3.
fn coordinate_fields(options: &ReadOptions) -> Result<Vec<usize>> {
    use crate::input::ColumnRef;
    let Some(cols) = &options.columns else {
        return Ok(vec![1, 2, 3]);
    };
    cols.iter()
        .map(|c| match c {
            ColumnRef::Index(i) if (2..=4).contains(i) => Ok(i - 1),
            ColumnRef::Name(n) if ["x", "y", "z"].contains(&n.to_ascii_lowercase().as_str()) => {
                Ok(match n.to_ascii_lowercase().as_str() {
                    "x" => 1,
                    "y" => 2,
                    _ => 3,
                })
            }
            other => Err(Error::Column {
                source_name: String::new(),
                message: format!(
                    "an XYZ file's columns are element, x, y, z: --columns takes 2, 3, 4 or x, y, z, not {}",
                    match other {
                        ColumnRef::Index(i) => i.to_string(),
                        ColumnRef::Name(n) => n.clone(),
                    }
                ),
            }),
        })
        .collect()
}

fn read_frames(lines: &[&str], source_name: &str, options: &ReadOptions) -> Result<PointFile> {
    let err = |line: usize, message: String| Error::Parse {
        source_name: source_name.to_string(),
        line,
        column: None,
        message,
    };
    if options.index.is_some()
        || options.group.is_some()
        || options.t_column
        || options.weights.is_some()
    {
        return Err(Error::InvalidOption(format!(
            "{source_name}: an XYZ molecule file has frames of atoms, not columns for --index, --group, --weights or --param column: each frame is one curve"
        )));
    }
    let cols = coordinate_fields(options).map_err(|e| match e {
        Error::Column { message, .. } => Error::Column {
            source_name: source_name.to_string(),
            message,
        },
        other => other,
    })?;
    let dim = if cols.len() == 2 { 2 } else { 3 };
    let mut curves = Vec::new();
    let mut series = Vec::new();
    let mut i = 0;
    let mut total = 0usize;
    while i < lines.len() {
        if lines[i].trim().is_empty() {
            i += 1;
            continue;
        }
        let Some(n) = atom_count(lines[i]) else {
            return Err(err(
                i + 1,
                format!(
                    "an XYZ file: expected the next frame's atom count (one whole number), found \"{}\"",
                    crate::input::shown(lines[i].trim().as_bytes())
                ),
            ));
        };
        total += n;
        if total > MAX_POINTS {
            return Err(Error::LimitExceeded(format!(
                "{source_name}: more than {MAX_POINTS} atoms"
            )));
        }
        let comment = lines.get(i + 1).map_or("", |c| c.trim());
        let (points, labels, numbers) = frame(lines, i, n, &cols, source_name)?;
        let s = series.len();
        series.push(Series {
            name: Some(clip_text(comment)).filter(|c| !c.is_empty()),
            dataset: s,
        });
        curves.push(Curve {
            name: series[s].name.clone(),
            points,
            dim,
            t: None,
            labels: options.label_column.is_some().then_some(labels),
            lines: numbers,
            series: s,
            dataset: s,
            block: 0,
        });
        i += 2 + n;
    }
    let frames = curves.len();
    let warnings = vec![Warning {
        source_name: source_name.to_string(),
        line: 1,
        message: format!(
            "an XYZ molecule file: {total} atoms in {frames} frame{} (element x y z), read in {dim}D, one curve per frame, drawn with one scale for every axis unless --aspect is given{}",
            if frames == 1 { "" } else { "s" },
            if options.label_column.is_some() {
                ", the elements as labels"
            } else {
                ""
            }
        ),
        note: true,
        routine: false,
    }];
    Ok(PointFile {
        source_name: source_name.to_string(),
        header: None,
        title: None,
        name_line: None,
        time_axes: [false; 3],
        x_text: Vec::new(),
        kind: FileKind::Xyz,
        delimiter: Delimiter::Whitespace,
        curves,
        series,
        datasets: frames,
        warnings,
        weights: None,
        axis_labels: Default::default(),
    })
}

/// The atoms of the frame whose count line is `lines[i]` (`n` of them): their points
/// (the coordinates `cols`), symbols and 1-based lines.
#[allow(clippy::type_complexity)]
fn frame(
    lines: &[&str],
    i: usize,
    n: usize,
    cols: &[usize],
    source_name: &str,
) -> Result<(Vec<[f64; 3]>, Vec<String>, Vec<usize>)> {
    let err = |line: usize, message: String| Error::Parse {
        source_name: source_name.to_string(),
        line,
        column: None,
        message,
    };
    let mut points = Vec::with_capacity(n);
    let mut labels = Vec::with_capacity(n);
    let mut numbers = Vec::with_capacity(n);
    for k in 0..n {
        let at = i + 2 + k;
        let Some((symbol, fields)) = lines.get(at).and_then(|l| atom(l)) else {
            let found = lines
                .get(at)
                .map_or("the end of the file".to_string(), |l| {
                    format!("\"{}\"", crate::input::shown(l.trim().as_bytes()))
                });
            return Err(err(
                (at + 1).min(lines.len()),
                format!(
                    "an XYZ file: line {} says the frame has {n} atoms, but atom {} (element x y z) is {found}",
                    i + 1,
                    k + 1
                ),
            ));
        };
        let mut p = [0.0; 3];
        for (d, &c) in cols.iter().enumerate() {
            p[d] = number::parse_f64(fields[c].as_bytes()).unwrap_or(f64::NAN);
        }
        points.push(p);
        labels.push(symbol.to_string());
        numbers.push(at + 1);
    }
    Ok((points, labels, numbers))
}

#[cfg(test)]
mod tests {
    use super::*;

    const WATER: &str = "3\nwater\nO 0.0 0.0 0.1173\nH 0.0 0.7572 -0.4692\nH 0.0 -0.7572 -0.4692\n";

    #[test]
    fn frames_are_curves_of_atoms() {
        let two = format!("{WATER}{WATER}");
        let f = read_xyz(two.as_bytes(), "w.xyz", &ReadOptions::default())
            .unwrap()
            .unwrap();
        assert_eq!((f.kind, f.curves.len(), f.dim()), (FileKind::Xyz, 2, 3));
        assert_eq!(f.curves[1].points[1], [0.0, 0.7572, -0.4692]);
        assert_eq!(f.curves[1].lines, [8, 9, 10]);
        assert_eq!(f.series[0].name.as_deref(), Some("water"));
    }

    #[test]
    fn only_whole_frames_are_xyz() {
        for not in [
            "3\nwater\nO 0 0\nH 0 1 0\n",
            "1 2\n3 4\n5 6\n",
            "2\n\n1 2 3\n5 6 7 8\n",
        ] {
            assert!(
                read_xyz(not.as_bytes(), "n", &ReadOptions::default()).is_none(),
                "{not}"
            );
        }
        let e = read_xyz(
            format!("{WATER}2\nbroken\nO 0 0 0\n").as_bytes(),
            "b.xyz",
            &ReadOptions::default(),
        )
        .unwrap()
        .unwrap_err()
        .to_string();
        assert!(e.contains("b.xyz:8: an XYZ file: line 6 says the frame has 2 atoms, but atom 2 (element x y z) is the end of the file"), "{e}");
    }
}
