//! Style files: every render option in TOML, by the same names as the flags.
//!
//! ```toml
//! width = 800
//! height = 600
//! stroke-color = "#d55e00"
//! marker = "diamond"
//! axes = true
//! xlim = [0.0, 10.0]
//! ```
//!
//! An unknown key or a value of the wrong type is an error naming the key and the file.
//! On the command line, flags given explicitly override the file.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::style::{
    Aspect, Color, Compression, Length, MarkerShape, PointLabels, Style, SvgText, View,
};

/// The keys of a style file; every one optional.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
#[allow(missing_docs)]
pub struct StyleFile {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub dpi: Option<f64>,
    pub margin: Option<Length>,
    pub background: Option<String>,
    pub stroke_color: Option<String>,
    pub stroke_width: Option<Length>,
    pub tolerance: Option<f64>,
    pub per_segment: Option<usize>,
    pub marker: Option<String>,
    pub marker_size: Option<Length>,
    pub marker_color: Option<String>,
    pub marker_outline: Option<String>,
    pub mark_start: Option<String>,
    pub polygon: Option<bool>,
    pub view: Option<String>,
    pub azimuth: Option<f64>,
    pub elevation: Option<f64>,
    pub aspect: Option<String>,
    pub xlim: Option<[f64; 2]>,
    pub ylim: Option<[f64; 2]>,
    pub compression: Option<String>,
    pub axes: Option<bool>,
    pub grid: Option<bool>,
    pub title: Option<String>,
    pub xlabel: Option<String>,
    pub ylabel: Option<String>,
    pub font_size: Option<f64>,
    pub tangents: Option<bool>,
    pub curvature_comb: Option<bool>,
    pub knots: Option<bool>,
    pub labels: Option<String>,
    pub legend: Option<bool>,
    pub svg_text: Option<String>,
    pub font: Option<std::path::PathBuf>,
    pub ascii_minus: Option<bool>,
}

fn marker_name(m: MarkerShape) -> &'static str {
    match m {
        MarkerShape::Circle => "circle",
        MarkerShape::Square => "square",
        MarkerShape::Diamond => "diamond",
        MarkerShape::Triangle => "triangle",
        MarkerShape::Cross => "cross",
        MarkerShape::Plus => "plus",
        MarkerShape::None => "none",
    }
}

fn parse_marker(s: &str) -> Option<MarkerShape> {
    [
        MarkerShape::Circle,
        MarkerShape::Square,
        MarkerShape::Diamond,
        MarkerShape::Triangle,
        MarkerShape::Cross,
        MarkerShape::Plus,
        MarkerShape::None,
    ]
    .into_iter()
    .find(|m| marker_name(*m) == s)
}

impl StyleFile {
    /// Reads and checks a style file.
    pub fn read(path: &Path) -> Result<StyleFile> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        StyleFile::parse(&text, &path.display().to_string())
    }

    /// Parses style-file text; `name` is used in messages.
    pub fn parse(text: &str, name: &str) -> Result<StyleFile> {
        toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| 1 + text[..s.start.min(text.len())].matches('\n').count())
                .unwrap_or(1);
            let message = e.message().trim();
            // Name the key when the message does not (wrong types).
            let key = text
                .lines()
                .nth(line - 1)
                .and_then(|l| l.split_once('='))
                .map(|(k, _)| k.trim().to_string())
                .filter(|k| !k.is_empty() && !message.contains(&format!("`{k}`")));
            Error::Parse {
                source_name: name.to_string(),
                line,
                column: None,
                message: match key {
                    Some(k) => format!("style file: key {k}: {message}"),
                    None => format!("style file: {message}"),
                },
            }
        })
    }

    /// The file for a style: every key with its value (unset colours and labels left out).
    pub fn from_style(s: &Style) -> StyleFile {
        let view = s.view.map(|v| match v {
            View::Xy => "xy",
            View::Xz => "xz",
            View::Yz => "yz",
            View::Iso | View::Angles { .. } => "iso",
        });
        let (azimuth, elevation) = match s.view {
            Some(View::Angles { azimuth, elevation }) => (Some(azimuth), Some(elevation)),
            _ => (None, None),
        };
        StyleFile {
            width: Some(s.width),
            height: Some(s.height),
            dpi: Some(s.dpi),
            margin: Some(Length::px(s.margin)),
            background: Some(s.background.to_hex()),
            stroke_color: s.stroke_color.map(Color::to_hex),
            stroke_width: Some(Length::px(s.stroke_width)),
            tolerance: Some(s.tolerance),
            per_segment: s.per_segment,
            marker: Some(marker_name(s.marker).into()),
            marker_size: Some(Length::px(s.marker_size)),
            marker_color: s.marker_color.map(Color::to_hex),
            marker_outline: Some(
                s.marker_outline
                    .map_or_else(|| "none".into(), Color::to_hex),
            ),
            mark_start: s.mark_start.map(|m| marker_name(m).into()),
            polygon: Some(s.polygon),
            view: if azimuth.is_some() {
                None
            } else {
                view.map(String::from)
            },
            azimuth,
            elevation,
            aspect: Some(match s.aspect {
                Aspect::Equal => "equal".into(),
                Aspect::Fill => "fill".into(),
            }),
            xlim: s.xlim,
            ylim: s.ylim,
            compression: Some(
                match s.compression {
                    Compression::Fast => "fast",
                    Compression::Default => "default",
                    Compression::Best => "best",
                }
                .into(),
            ),
            axes: Some(s.axes),
            grid: Some(s.grid),
            title: s.title.clone(),
            xlabel: s.xlabel.clone(),
            ylabel: s.ylabel.clone(),
            font_size: Some(s.font_size),
            tangents: Some(s.tangents),
            curvature_comb: Some(s.curvature_comb),
            knots: Some(s.knots),
            labels: s.labels.as_ref().map(|l| match l {
                PointLabels::Index => "index".into(),
                PointLabels::Coords => "coords".into(),
                PointLabels::Column(crate::input::ColumnRef::Name(n)) => n.clone(),
                PointLabels::Column(crate::input::ColumnRef::Index(i)) => i.to_string(),
            }),
            legend: Some(s.legend),
            svg_text: Some(
                match s.svg_text {
                    SvgText::Paths => "paths",
                    SvgText::Text => "text",
                }
                .into(),
            ),
            font: s.font.clone(),
            ascii_minus: Some(s.ascii_minus),
        }
    }

    /// TOML text of this file.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Applies every key that is set onto `style`; `name` is the file, for messages.
    pub fn apply(&self, style: &mut Style, name: &str) -> Result<()> {
        let bad = |key: &str, value: &str, expected: &str| {
            Error::InvalidOption(format!("{name}: key {key}: \"{value}\" is not {expected}"))
        };
        let color = |key: &str, v: &str| {
            Color::parse(v).map_err(|e| Error::InvalidOption(format!("{name}: key {key}: {e}")))
        };
        macro_rules! copy {
            ($($field:ident),*) => { $( if let Some(v) = self.$field.clone() { style.$field = v; } )* };
        }
        copy!(
            width,
            height,
            dpi,
            tolerance,
            polygon,
            axes,
            grid,
            font_size,
            ascii_minus
        );
        if let Some(v) = &self.font {
            style.font = Some(v.clone());
        }
        if let Some(v) = &self.svg_text {
            style.svg_text = match v.as_str() {
                "paths" => SvgText::Paths,
                "text" => SvgText::Text,
                _ => return Err(bad("svg-text", v, "paths or text")),
            };
        }
        // Lengths with units at the file's resolution (the CLI converts again at the final one).
        for (field, value) in [
            (&mut style.margin, self.margin),
            (&mut style.stroke_width, self.stroke_width),
            (&mut style.marker_size, self.marker_size),
        ] {
            if let Some(l) = value {
                *field = l.to_px(style.dpi);
            }
        }
        if let Some(v) = self.per_segment {
            style.per_segment = Some(v);
        }
        if let Some(v) = &self.background {
            style.background = color("background", v)?;
        }
        if let Some(v) = &self.stroke_color {
            style.stroke_color = Some(color("stroke-color", v)?);
        }
        if let Some(v) = &self.marker_color {
            style.marker_color = Some(color("marker-color", v)?);
        }
        if let Some(v) = &self.marker_outline {
            style.marker_outline = if v.eq_ignore_ascii_case("none") {
                None
            } else {
                Some(color("marker-outline", v)?)
            };
        }
        if let Some(v) = &self.marker {
            style.marker = parse_marker(v).ok_or_else(|| {
                bad(
                    "marker",
                    v,
                    "a marker shape (circle, square, diamond, triangle, cross, plus, none)",
                )
            })?;
        }
        if let Some(v) = &self.mark_start {
            style.mark_start =
                Some(parse_marker(v).ok_or_else(|| bad("mark-start", v, "a marker shape"))?);
        }
        if let Some(v) = &self.view {
            style.view = Some(match v.as_str() {
                "xy" => View::Xy,
                "xz" => View::Xz,
                "yz" => View::Yz,
                "iso" => View::Iso,
                _ => return Err(bad("view", v, "a view (xy, xz, yz, iso)")),
            });
        }
        if self.azimuth.is_some() || self.elevation.is_some() {
            style.view = Some(View::Angles {
                azimuth: self.azimuth.unwrap_or(45.0),
                elevation: self
                    .elevation
                    .unwrap_or((1.0 / 2f64.sqrt()).atan().to_degrees()),
            });
        }
        if let Some(v) = &self.aspect {
            style.aspect = match v.as_str() {
                "equal" => Aspect::Equal,
                "fill" => Aspect::Fill,
                _ => return Err(bad("aspect", v, "equal or fill")),
            };
        }
        if let Some(v) = &self.compression {
            style.compression = match v.as_str() {
                "fast" => Compression::Fast,
                "default" => Compression::Default,
                "best" => Compression::Best,
                _ => return Err(bad("compression", v, "fast, default or best")),
            };
        }
        if let Some(v) = self.xlim {
            style.xlim = Some(v);
        }
        if let Some(v) = self.ylim {
            style.ylim = Some(v);
        }
        for (field, value) in [
            (&mut style.title, &self.title),
            (&mut style.xlabel, &self.xlabel),
            (&mut style.ylabel, &self.ylabel),
        ] {
            if let Some(v) = value {
                *field = Some(v.clone());
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_style_round_trips_through_toml() {
        let text = StyleFile::from_style(&Style::default()).to_toml();
        let back = StyleFile::parse(&text, "default.toml").unwrap();
        let mut s = Style::default();
        back.apply(&mut s, "default.toml").unwrap();
        assert_eq!(s, Style::default());
    }

    #[test]
    fn keys_set_the_style_and_bad_ones_are_named() {
        let f = StyleFile::parse(
            "width = 800\nstroke-color = \"tomato\"\nmarker = \"plus\"\nxlim = [0.0, 2.0]\n",
            "s.toml",
        )
        .unwrap();
        let mut s = Style::default();
        f.apply(&mut s, "s.toml").unwrap();
        assert_eq!(
            (s.width, s.marker, s.xlim),
            (800, MarkerShape::Plus, Some([0.0, 2.0]))
        );
        assert_eq!(s.stroke_color, Some(Color::rgb(255, 99, 71)));
        let e = StyleFile::parse("widht = 3\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.toml:1: style file: unknown field `widht`"),
            "{e}"
        );
        let e = StyleFile::parse("\nwidth = \"big\"\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("s.toml:2: style file: "), "{e}");
        let mut s = Style::default();
        let e = StyleFile::parse("marker = \"star\"\n", "s.toml")
            .unwrap()
            .apply(&mut s, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("key marker"), "{e}");
    }
}
