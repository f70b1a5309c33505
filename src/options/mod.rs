//! The one table of figure options.
//!
//! Every visual option is defined once, in [`OPTIONS`]: its name (the command-line flag
//! `--NAME` and the style-file key `NAME`), the value it takes, its default written as a
//! user would write it (`2.25pt`, `white`), its help, and the one parser that checks a
//! value and sets it on a [`Style`]. The CLI builds its flags from the table, style files
//! are read through it, and `splinefig style --default` prints it, so a flag and a key
//! can never accept different things.
//!
//! Values are text in flag syntax. A style file's TOML values are turned into the same
//! text first: numbers and booleans as written, strings as they are, arrays joined with
//! commas (`xlim = [0, 10]` is `--xlim 0,10`).
//!
//! Lengths (`--margin`, `--stroke-width`, `--marker-size`) are converted to pixels at the
//! figure's final resolution: [`resolve`] reads `dpi` first, wherever it is given.

use std::path::Path;

use crate::error::{Error, Result};
use crate::input::{ColumnRef, shown};
use crate::style::{Color, Length, MarkerShape, Style};
use crate::util::limits::{MAX_SIDE, MAX_TEXT};
use crate::view::View;

/// What an option's parser is given besides the value.
///
/// ```
/// use splinefig::options::Context;
/// let at_300 = Context { dpi: 300.0 };
/// assert_eq!(at_300.dpi, 300.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Context {
    /// The figure's resolution, dots per inch: lengths with units are converted at it.
    pub dpi: f64,
}

/// One option: flag, style-file key, default, help and parser.
///
/// ```
/// use splinefig::options::OPTIONS;
/// let names: Vec<&str> = OPTIONS.iter().map(|o| o.name).collect();
/// assert!(names.contains(&"size") && names.contains(&"marker"));
/// assert!(OPTIONS.iter().all(|o| !o.help.is_empty()));
/// ```
#[derive(Clone, Copy)]
pub struct OptionDef {
    /// The flag without `--`, and the style-file key.
    pub name: &'static str,
    /// The value's name in help (`LENGTH`, `COLOR`); `None` for a switch (a flag without a
    /// value, `true`/`false` in a style file).
    pub value_name: Option<&'static str>,
    /// The default in flag syntax; `None` when unset by default (then `example` shows a
    /// value in `style --default`).
    pub default: Option<&'static str>,
    /// An example value for an option unset by default.
    pub example: &'static str,
    /// One line of help (the default is appended by the CLI).
    pub help: &'static str,
    /// The accepted words with their help, for options that take one of a few.
    pub choices: &'static [(&'static str, &'static str)],
    /// Options that cannot be given together with this one (in one place).
    pub conflicts: &'static [&'static str],
    /// The value may start with `-` (`--xlim -0.02,0.1`).
    pub hyphen_values: bool,
    /// Checks `value` and sets it.
    pub apply: fn(&mut Style, &str, Context) -> std::result::Result<(), String>,
}

impl OptionDef {
    /// Checks a value without a figure to set it on (lengths checked at 96 dpi).
    pub fn check(&self, value: &str) -> std::result::Result<(), String> {
        let mut s = Style::default();
        (self.apply)(&mut s, value, Context { dpi: 96.0 })
    }

    /// True for a switch (no value on the command line).
    pub fn is_switch(&self) -> bool {
        self.value_name.is_none()
    }
}

/// The option named `name`.
///
/// ```
/// let size = splinefig::options::option("size").unwrap();
/// assert_eq!(size.example, "16cmx12cm");
/// assert!(size.check("16cmx12cm").is_ok() && size.check("16x12cm").is_err());
/// assert!(splinefig::options::option("colour").is_none());
/// ```
pub fn option(name: &str) -> Option<&'static OptionDef> {
    every_key().find(|o| o.name == name)
}

/// Every key a style file may set: the figure options, then the fit keys.
pub(crate) fn every_key() -> impl Iterator<Item = &'static OptionDef> {
    OPTIONS.iter().chain(FIT_KEYS.iter())
}

fn switch(v: &str) -> std::result::Result<bool, String> {
    match v.trim() {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(format!("\"{}\" is not true or false", shown(v.as_bytes()))),
    }
}

fn number(v: &str) -> std::result::Result<f64, String> {
    let x: f64 = v
        .trim()
        .parse()
        .map_err(|_| format!("\"{}\" is not a number", shown(v.as_bytes())))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!(
            "\"{}\" is not a finite number",
            shown(v.as_bytes())
        ))
    }
}

fn positive(v: &str) -> std::result::Result<f64, String> {
    let x = number(v)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("must be a positive number, got {}", v.trim()))
    }
}

fn integer(v: &str, lo: u64, hi: u64) -> std::result::Result<u64, String> {
    let n: u64 = v.trim().parse().map_err(|_| {
        format!(
            "\"{}\" is not a whole number from {lo} to {hi}",
            shown(v.as_bytes())
        )
    })?;
    if (lo..=hi).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{n} is not in {lo}..={hi}"))
    }
}

fn length(v: &str, cx: Context, zero_ok: bool) -> std::result::Result<f64, String> {
    let l = Length::parse(v)?;
    let px = l.to_px(cx.dpi);
    if px > 0.0 || (zero_ok && px == 0.0) {
        Ok(px)
    } else if zero_ok {
        Err(format!("must be 0 or more, got {}", v.trim()))
    } else {
        Err(format!("must be a positive length, got {}", v.trim()))
    }
}

fn color_or_none(v: &str) -> std::result::Result<Option<Color>, String> {
    if v.trim().eq_ignore_ascii_case("none") {
        Ok(None)
    } else {
        Color::parse(v).map(Some)
    }
}

fn text(v: &str) -> std::result::Result<Option<String>, String> {
    if v.chars().count() > MAX_TEXT {
        Err(format!(
            "is {} characters long, more than {MAX_TEXT}",
            v.chars().count()
        ))
    } else {
        Ok(Some(v.to_string()))
    }
}

fn choice<T: Copy>(v: &str, table: &[(&str, T)], what: &str) -> std::result::Result<T, String> {
    let t = v.trim();
    table
        .iter()
        .find(|(n, _)| *n == t)
        .map(|(_, x)| *x)
        .ok_or_else(|| {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            format!(
                "\"{}\" is not {what}: expected {}",
                shown(v.as_bytes()),
                names.join(", ")
            )
        })
}

const MARKERS: [(&str, MarkerShape); 8] = [
    ("auto", MarkerShape::Auto),
    ("circle", MarkerShape::Circle),
    ("square", MarkerShape::Square),
    ("diamond", MarkerShape::Diamond),
    ("triangle", MarkerShape::Triangle),
    ("cross", MarkerShape::Cross),
    ("plus", MarkerShape::Plus),
    ("none", MarkerShape::None),
];

const MARKER_CHOICES: &[(&str, &str)] = &[
    (
        "auto",
        "Circles while the points are at least 1.5 marker widths apart on average, else none",
    ),
    SHAPE_CHOICES[0],
    SHAPE_CHOICES[1],
    SHAPE_CHOICES[2],
    SHAPE_CHOICES[3],
    SHAPE_CHOICES[4],
    SHAPE_CHOICES[5],
    SHAPE_CHOICES[6],
];

const SHAPE_CHOICES: [(&str, &str); 7] = [
    ("circle", "Filled disc"),
    ("square", "Filled square"),
    ("diamond", "Filled square on its corner"),
    ("triangle", "Filled triangle"),
    ("cross", "Diagonal cross"),
    ("plus", "Plus sign"),
    ("none", "No markers"),
];

/// `X:Y:Z`: three positive numbers, the proportions of a 3D axis box.
pub(super) fn box_aspect(v: &str) -> std::result::Result<[f64; 3], String> {
    let parts: Vec<&str> = v.split(':').collect();
    let bad = || {
        format!(
            "takes three positive numbers X:Y:Z (as 4:4:3), got \"{}\"",
            shown(v.as_bytes())
        )
    };
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut out = [0.0; 3];
    for (o, p) in out.iter_mut().zip(&parts) {
        let x = number(p).map_err(|_| bad())?;
        if !(x > 0.0 && x.is_finite() && x < 1e6) {
            return Err(bad());
        }
        *o = x;
    }
    Ok(out)
}

fn lim(v: &str) -> std::result::Result<Option<[f64; 2]>, String> {
    let parts: Vec<&str> = v.split(',').collect();
    if parts.len() != 2 {
        return Err(format!(
            "takes two numbers A,B, got \"{}\"",
            shown(v.as_bytes())
        ));
    }
    let (a, b) = (number(parts[0])?, number(parts[1])?);
    // A first bound above the second draws the axis reversed (as matplotlib's
    // set_xlim(0, -60) and gnuplot's [0:-60] do).
    let (lo, hi) = (a.min(b), a.max(b));
    let span = hi - lo;
    if a != b && !span.is_finite() {
        Err(format!(
            "the window {a:e},{b:e} is wider than the largest number (its span is not finite): give a narrower one"
        ))
    } else if a != b && (span / 1000.0 < f64::MIN_POSITIVE || span < 1e-12 * lo.abs().max(hi.abs()))
    {
        Err(format!(
            "the window {a:e},{b:e} is too narrow for ticks: its span {span:e} is below the smallest tick step the numbers can represent"
        ))
    } else if a != b {
        Ok(Some([a, b]))
    } else {
        Err(format!(
            "needs two different bounds A,B (A > B draws the axis reversed), got {},{}",
            parts[0].trim(),
            parts[1].trim()
        ))
    }
}

fn angles(s: &Style) -> (f64, f64) {
    match s.view.projection {
        Some(View::Angles { azimuth, elevation }) => (azimuth, elevation),
        _ => (45.0, (1.0 / 2f64.sqrt()).atan().to_degrees()),
    }
}

fn side(v: &str) -> std::result::Result<u32, String> {
    Ok(integer(v, 1, u64::from(MAX_SIDE))? as u32)
}

fn size_px(l: Length, cx: Context) -> std::result::Result<u32, String> {
    let px = l.to_px(cx.dpi).round();
    if px >= 1.0 && px <= f64::from(MAX_SIDE) {
        Ok(px as u32)
    } else {
        Err(format!(
            "is {px} pixels at {} dpi, not between 1 and {MAX_SIDE}",
            cx.dpi
        ))
    }
}

/// Every figure option, in the order of `--help` and `style --default`.
pub static OPTIONS: &[OptionDef] = &ALL;

/// The fit keys of a style file (`param`, `smooth`, `weights`): their flags are the fit
/// flags of every fitting command, not figure flags; they set [`Style::param`],
/// [`Style::smooth`] and [`Style::weights`].
pub static FIT_KEYS: &[OptionDef] = &fit::OPTIONS;

mod fit;
mod image;
mod panel;
mod text;
pub(crate) mod weights;
pub use weights::weight_scale;

/// The two parts of the table, in order.
const ALL: [OptionDef; image::OPTIONS.len() + text::OPTIONS.len()] =
    concat(image::OPTIONS, text::OPTIONS);

/// `a` then `b` (`N` = `A + B`), at compile time.
const fn concat<const A: usize, const B: usize, const N: usize>(
    a: [OptionDef; A],
    b: [OptionDef; B],
) -> [OptionDef; N] {
    let mut out = [a[0]; N];
    let mut i = 0;
    while i < A {
        out[i] = a[i];
        i += 1;
    }
    while i < N {
        out[i] = b[i - A];
        i += 1;
    }
    out
}

/// One option given a value: by a flag or a style-file key.
///
/// ```
/// use splinefig::options::{Setting, resolve};
/// let flag = Setting { name: "dpi", value: "150".into(), origin: "--dpi".into() };
/// assert_eq!(resolve(&[], &[flag])?.dpi, 150.0);
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Setting {
    /// The option's name.
    pub name: &'static str,
    /// The value in flag syntax.
    pub value: String,
    /// Where it was given, for messages: `--name` or `FILE:LINE: key name`.
    pub origin: String,
}

/// A style file read through the option table.
///
/// ```
/// use splinefig::options::StyleFile;
/// let file = StyleFile::parse("grid = true\nmarker = \"square\"\n", "report.toml")?;
/// assert_eq!(file.settings.len(), 2);
/// assert!(StyleFile::parse("colour = \"red\"\n", "bad.toml").is_err()); // not an option
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StyleFile {
    /// The keys in file order.
    pub settings: Vec<Setting>,
    /// The `[panel.N]` sections, by panel number (1-based): the options of one panel of a
    /// panel figure, over the file's own keys.
    pub panels: Vec<(usize, Vec<Setting>)>,
}

impl StyleFile {
    /// Reads and checks a style file. A relative `font` is taken relative to the file's
    /// folder.
    pub fn read(path: &Path) -> Result<StyleFile> {
        let io = |source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        // Checked before reading: a device or pipe could be endless or block forever.
        let meta = std::fs::metadata(path).map_err(io)?;
        if !meta.is_file() {
            return Err(io(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "a style file must be a regular file, not a device, pipe or folder",
            )));
        }
        if meta.len() > MAX_STYLE_BYTES {
            return Err(Error::LimitExceeded(format!(
                "{}: {} bytes is more than the {MAX_STYLE_BYTES} a style file may have",
                path.display(),
                meta.len()
            )));
        }
        let text = std::fs::read_to_string(path).map_err(io)?;
        let mut file = StyleFile::parse(&text, &path.display().to_string())?;
        if let Some(dir) = path.parent() {
            for s in file.settings.iter_mut().filter(|s| s.name == "font") {
                if Path::new(&s.value).is_relative() {
                    s.value = dir.join(&s.value).to_string_lossy().into_owned();
                }
            }
        }
        // The font is loaded and checked here, so that its refusal names this file's line.
        for s in file.settings.iter().filter(|s| s.name == "font") {
            crate::text::check_font(Path::new(&s.value))
                .map_err(|e| Error::InvalidOption(format!("{}: {e}", s.origin)))?;
        }
        Ok(file)
    }

    /// Parses style-file text; `name` is used in messages. Every key is checked: an
    /// unknown key, a value of the wrong kind and a value the flag would refuse are errors
    /// naming the file, the line and the key.
    pub fn parse(text: &str, name: &str) -> Result<StyleFile> {
        let err = |line: usize, message: String| Error::Parse {
            source_name: name.to_string(),
            line,
            column: None,
            message: format!("style file: {message}"),
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| 1 + text[..s.start.min(text.len())].matches('\n').count())
                .unwrap_or(1);
            err(line, e.message().trim().to_string())
        })?;
        // The line of each key above the first section, from one pass over the text.
        let lines = panel::key_lines(text, 0);
        let line_of = |key: &str| lines.get(key).copied().unwrap_or(1);
        let panels = match table.remove("panel") {
            Some(v) => panel::sections(text, name, &v)?,
            None => Vec::new(),
        };
        let mut settings = Vec::new();
        // In file order: the keys sorted by their line; the first error stops the reading.
        let mut keys: Vec<(usize, &String, &toml::Value)> =
            table.iter().map(|(k, v)| (line_of(k), k, v)).collect();
        keys.sort_by_key(|(line, _, _)| *line);
        for (line, key, value) in keys {
            let Some(def) = option(key) else {
                return Err(err(
                    line,
                    format!(
                        "unknown key `{}`{} (the keys are the flags' names; `splinefig style --default` lists them)",
                        shown(key.as_bytes()),
                        crate::util::suggest::hint(key, every_key().map(|d| d.name))
                    ),
                ));
            };
            let value = toml_value(value, def.is_switch())
                .and_then(|v| check_kind(def, value).map(|()| v))
                .map_err(|m| err(line, format!("key {key}: {m}")))?;
            def.check(&value)
                .map_err(|m| err(line, format!("key {key}: {m}")))?;
            settings.push(Setting {
                name: def.name,
                value,
                origin: format!("{name}:{line}: key {key}"),
            });
        }
        check_conflicts(&settings)?;
        Ok(StyleFile { settings, panels })
    }

    /// Applies the file's keys over `style`, lengths at `style.dpi` (or the file's own
    /// `dpi`, when it sets one). For the CLI's order (defaults, file, flags, all at the final
    /// dpi) use [`resolve`].
    pub fn apply(&self, style: &mut Style, _name: &str) -> Result<()> {
        let dpi = self
            .settings
            .iter()
            .rev()
            .find(|s| s.name == "dpi")
            .and_then(|s| s.value.trim().parse().ok())
            .unwrap_or(style.dpi);
        apply_all(style, &self.settings, Context { dpi })
    }
}

/// Largest style file read, bytes.
pub const MAX_STYLE_BYTES: u64 = 1 << 20;

/// The TOML type a key's value must have: text options take strings only (`title = 5` and
/// `title = ["a"]` are errors), list options (a default or example with a comma) also take
/// arrays, the rest a string or a number.
fn check_kind(def: &OptionDef, v: &toml::Value) -> std::result::Result<(), String> {
    use toml::Value;
    if def.is_switch() {
        return Ok(());
    }
    let text = matches!(def.value_name, Some("TEXT" | "NAME" | "FILE.ttf|otf"));
    let list = def.default.unwrap_or(def.example).contains(',');
    match v {
        Value::String(_) => Ok(()),
        Value::Array(_) if list => Ok(()),
        Value::Array(_) => Err(format!(
            "expected {}, not an array",
            if text { "a string" } else { "one value" }
        )),
        Value::Integer(_) | Value::Float(_) if text => {
            Err("expected a string in quotes, not a number".into())
        }
        _ => Ok(()),
    }
}

fn toml_value(v: &toml::Value, switch: bool) -> std::result::Result<String, String> {
    use toml::Value;
    Ok(match v {
        Value::Boolean(b) if switch => b.to_string(),
        Value::Boolean(_) => return Err("expected a value, not true or false".into()),
        _ if switch => return Err("expected true or false".into()),
        Value::String(s) => s.clone(),
        Value::Integer(i) => i.to_string(),
        Value::Float(f) => f.to_string(),
        Value::Array(a) => a
            .iter()
            .map(|x| toml_value(x, false))
            .collect::<std::result::Result<Vec<_>, _>>()?
            .join(","),
        Value::Datetime(_) | Value::Table(_) => {
            return Err("expected a number, a string or an array".into());
        }
    })
}

fn check_conflicts(settings: &[Setting]) -> Result<()> {
    for s in settings {
        let Some(def) = option(s.name) else { continue };
        if let Some(other) = settings.iter().find(|o| def.conflicts.contains(&o.name)) {
            return Err(Error::InvalidOption(format!(
                "{} cannot be used with {}",
                s.origin, other.origin
            )));
        }
    }
    Ok(())
}

pub(crate) fn apply_all(style: &mut Style, settings: &[Setting], cx: Context) -> Result<()> {
    for s in settings {
        let def = option(s.name)
            .ok_or_else(|| Error::InvalidOption(format!("{}: no such option", s.origin)))?;
        (def.apply)(style, &s.value, cx)
            .map_err(|m| Error::InvalidOption(format!("{} {m}", s.origin)))?;
    }
    Ok(())
}

/// The style of a figure: every option's default, then the style file's keys, then the
/// flags, each length converted at the resolution that results (so a 300 dpi figure looks
/// like the 96 dpi one, only sharper).
///
/// ```
/// use splinefig::options::{Setting, resolve};
/// let flag = |name, value: &str| Setting { name, value: value.into(), origin: format!("--{name}") };
/// let style = resolve(&[flag("margin", "1cm")], &[flag("dpi", "300")])?;
/// assert_eq!(style.dpi, 300.0);
/// assert!((style.view.margin - 300.0 / 2.54).abs() < 1e-9); // the file's 1 cm at the flags' dpi
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn resolve(file: &[Setting], flags: &[Setting]) -> Result<Style> {
    check_conflicts(flags)?;
    let dpi_of = |s: &[Setting]| {
        s.iter()
            .rev()
            .find(|s| s.name == "dpi")
            .map(|s| {
                positive(&s.value).map_err(|m| Error::InvalidOption(format!("{} {m}", s.origin)))
            })
            .transpose()
    };
    let dpi = match dpi_of(flags)? {
        Some(d) => d,
        None => dpi_of(file)?.unwrap_or(96.0),
    };
    let cx = Context { dpi };
    let mut style = Style::default();
    let defaults: Vec<Setting> = OPTIONS
        .iter()
        .filter_map(|o| {
            o.default.map(|d| Setting {
                name: o.name,
                value: d.to_string(),
                origin: format!("default of {}", o.name),
            })
        })
        .collect();
    apply_all(&mut style, &defaults, cx)?;
    style.dpi = dpi;
    apply_all(&mut style, file, cx)?;
    apply_all(&mut style, flags, cx)?;
    weights::settle(&mut style, file, flags, true);
    if let Err(Error::InvalidOption(m)) = style.validate() {
        // Name the style file's lines that set what the message is about.
        let mentioned = |s: &&Setting| {
            m.contains(&format!("--{}", s.name))
                || (m.contains("image") && matches!(s.name, "size" | "width" | "height" | "dpi"))
        };
        let from_file: Vec<&str> = file
            .iter()
            .filter(mentioned)
            .map(|s| s.origin.as_str())
            .collect();
        return Err(Error::InvalidOption(if from_file.is_empty() {
            m
        } else {
            format!("{m} (set by {})", from_file.join(", "))
        }));
    }
    Ok(style)
}

fn toml_literal(def: &OptionDef, v: &str) -> String {
    if def.is_switch() {
        return v.to_string();
    }
    let is_number = |s: &str| s.trim().parse::<f64>().is_ok_and(f64::is_finite);
    if def.name == "xlim" || def.name == "ylim" {
        return format!("[{}]", v.replace(',', ", "));
    }
    if is_number(v) && def.name != "labels" && def.name != "title" {
        return v.to_string();
    }
    let escaped = v.replace('\\', "\\\\").replace('"', "\\\"");
    format!("\"{escaped}\"")
}

/// `splinefig style --default`: every key with a comment line, set to its default (keys
/// unset by default are commented out, with an example value).
///
/// ```
/// use splinefig::options::{StyleFile, default_style_toml};
/// let text = default_style_toml();
/// // Every key at its default: reading it back changes nothing.
/// let file = StyleFile::parse(&text, "default.toml")?;
/// assert_eq!(splinefig::options::resolve(&file.settings, &[])?, splinefig::options::resolve(&[], &[])?);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn default_style_toml() -> String {
    let mut out = String::from(
        "# splinefig style file: every key is optional; flags given on the command line override it.\n\
         # Lengths are pixels, or take a unit: pt (1/72 in), mm, cm or in, converted at the dpi.\n",
    );
    for (i, def) in every_key().enumerate() {
        if i == OPTIONS.len() {
            out.push_str(
                "\n# How the curves are fitted (the flags of the same names override these).\n",
            );
        }
        out.push('\n');
        let mut help = def.help.to_string();
        if !def.choices.is_empty() {
            let names: Vec<&str> = def.choices.iter().map(|(n, _)| *n).collect();
            help.push_str(&format!(" ({})", names.join(", ")));
        }
        out.push_str(&format!("# {help}.\n"));
        match def.default {
            Some(d) => out.push_str(&format!("{} = {}\n", def.name, toml_literal(def, d))),
            None => out.push_str(&format!(
                "# {} = {}\n",
                def.name,
                toml_literal(def, def.example)
            )),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::flatten::DEFAULT_TOLERANCE;

    #[test]
    fn the_table_defaults_are_the_style_defaults() {
        assert_eq!(resolve(&[], &[]).unwrap(), Style::default());
        assert_eq!(Style::default().tolerance, DEFAULT_TOLERANCE);
    }

    #[test]
    fn every_default_and_example_is_accepted_and_names_are_unique() {
        for (i, def) in OPTIONS.iter().enumerate() {
            if let Some(d) = def.default {
                def.check(d).unwrap_or_else(|e| panic!("{}: {e}", def.name));
            } else {
                def.check(def.example)
                    .unwrap_or_else(|e| panic!("{}: {e}", def.name));
            }
            for (n, _) in def.choices {
                def.check(n).unwrap_or_else(|e| panic!("{}: {e}", def.name));
            }
            assert!(
                OPTIONS[..i].iter().all(|o| o.name != def.name),
                "{}",
                def.name
            );
            for c in def.conflicts {
                assert!(
                    option(c).is_some(),
                    "{} conflicts with unknown {c}",
                    def.name
                );
            }
        }
    }

    #[test]
    fn lengths_follow_the_final_dpi_wherever_it_is_given() {
        let set = |name: &'static str, value: &str| Setting {
            name,
            value: value.into(),
            origin: name.into(),
        };
        let at300 = resolve(&[set("dpi", "300")], &[]).unwrap();
        // 1600 x 1200 px at 300 dpi is a 13.5 x 10 cm figure: the auto weights scale down.
        let k = weight_scale(&at300);
        assert!(k < 1.0);
        assert!((at300.stroke_width - 2.25 * 300.0 / 72.0 * k).abs() < 1e-9);
        assert!((at300.marker_size - 9.0 * 300.0 / 72.0 * k).abs() < 1e-9);
        let flag = resolve(&[set("stroke-width", "1.5pt")], &[set("dpi", "144")]).unwrap();
        assert_eq!(flag.stroke_width, 3.0);
        assert_eq!(flag.view.margin, 16.0);
    }

    #[test]
    fn the_default_file_reads_back_to_the_default_style() {
        let text = default_style_toml();
        let file = StyleFile::parse(&text, "default.toml").unwrap();
        assert_eq!(resolve(&file.settings, &[]).unwrap(), Style::default());
        // With every commented example switched on, it still parses.
        let examples = text
            .lines()
            .map(|l| {
                l.strip_prefix("# ")
                    .filter(|r| r.contains(" = "))
                    .unwrap_or(l)
            })
            .collect::<Vec<_>>()
            .join("\n")
            .replace("view = \"iso\"", "")
            .replace("size = \"16cmx12cm\"", "")
            .replace("name = \"Run A\"", "");
        let with = StyleFile::parse(&examples, "examples.toml").unwrap();
        assert!(with.settings.len() > file.settings.len());
    }

    #[test]
    fn style_files_take_units_and_name_bad_keys() {
        let f = StyleFile::parse(
            "width = 800\nstroke-width = \"1.5pt\"\nmarker = \"plus\"\nxlim = [0.0, 2.0]\naxes = true\n",
            "s.toml",
        )
        .unwrap();
        let s = resolve(&f.settings, &[]).unwrap();
        assert_eq!(
            (s.view.width, s.marker, s.view.xlim),
            (800, MarkerShape::Plus, Some([0.0, 2.0]))
        );
        assert_eq!(s.stroke_width, 2.0);
        assert!(s.axes);
        for (text, want) in [
            ("widht = 3\n", "s.toml:1: style file: unknown key `widht`"),
            ("\nwidth = \"big\"\n", "s.toml:2: style file: key width:"),
            ("marker = \"star\"\n", "s.toml:1: style file: key marker:"),
            (
                "axes = 1\n",
                "s.toml:1: style file: key axes: expected true or false",
            ),
            (
                "xlim = [2, 2]\n",
                "s.toml:1: style file: key xlim: needs two different bounds",
            ),
        ] {
            let e = StyleFile::parse(text, "s.toml").unwrap_err().to_string();
            assert!(e.starts_with(want), "{e}");
        }
        let e = StyleFile::parse("width = 3\nsize = \"8x8\"\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("cannot be used with"), "{e}");
    }
}
