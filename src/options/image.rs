//! The option table, first part: the image and its curves.

use crate::Color;
use crate::image::png::Compression;
use crate::options::{
    MARKER_CHOICES, MARKERS, OptionDef, SHAPE_CHOICES, angles, box_aspect, choice, color_or_none,
    integer, length, lim, number, positive, side, size_px, switch,
};
use crate::style::{Dash, FitSpace, Length, MarkerShape, Palette, SeriesStyle};
use crate::view::{Aspect, Scale, View};

/// The options of the image and its curves: size, resolution, colours, strokes, markers,
/// view, window and scales, and the PNG's compression (30 options).
pub(super) const OPTIONS: [OptionDef; 34] = [
    OptionDef {
        name: "width",
        value_name: Some("PX"),
        default: Some("1600"),
        example: "",
        help: "Image width, pixels",
        choices: &[],
        conflicts: &["size"],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.width = side(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "height",
        value_name: Some("PX"),
        default: Some("1200"),
        example: "",
        help: "Image height, pixels",
        choices: &[],
        conflicts: &["size"],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.height = side(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "size",
        value_name: Some("WxH"),
        default: None,
        example: "16cmx12cm",
        help: "Image size with units, converted to pixels at --dpi: 16cmx12cm, 6inx4in, 800x600",
        choices: &[],
        conflicts: &["width", "height"],
        hyphen_values: false,
        apply: |s, v, cx| {
            let (w, h) = Length::parse_size(v)?;
            s.view.width = size_px(w, cx)?;
            s.view.height = size_px(h, cx)?;
            s.page = (w.inches > 0.0 && h.inches > 0.0)
                .then_some([w.value * w.inches, h.value * h.inches]);
            Ok(())
        },
    },
    OptionDef {
        name: "dpi",
        value_name: Some("DPI"),
        default: Some("96"),
        example: "",
        help: "Resolution, dots per inch: written into the PNG (pHYs) and used to convert lengths with units",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            let d = positive(v)?;
            if d > 10_000.0 {
                return Err(format!("{d} is more than 10000 dpi"));
            }
            s.dpi = d;
            Ok(())
        },
    },
    OptionDef {
        name: "margin",
        value_name: Some("LENGTH"),
        default: Some("8pt"),
        example: "",
        help: "Empty border around everything drawn (the plot, its labels and titles): pixels, or with a unit (pt, mm, cm, in); the default is at most a twelfth of the shorter side",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, cx| {
            s.view.margin = length(v, cx, true)?;
            Ok(())
        },
    },
    OptionDef {
        name: "background",
        value_name: Some("COLOR"),
        default: Some("white"),
        example: "",
        help: "Background colour (#rgb, #rrggbb, #rrggbbaa, a CSS name) or transparent",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.background = Color::parse(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "stroke-color",
        value_name: Some("COLOR[,COLOR...]"),
        default: None,
        example: "#0072b2,#d55e00",
        help: "Curve colours, taken by the series in turn (default: the --palette)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.stroke_colors = v
                .split(',')
                .map(Color::parse)
                .collect::<std::result::Result<_, _>>()?;
            Ok(())
        },
    },
    OptionDef {
        name: "palette",
        value_name: Some("NAME"),
        default: Some("okabe-ito"),
        example: "",
        help: "The colours series take in turn",
        choices: &[
            ("okabe-ito", "Okabe and Ito's colour-blind-safe eight"),
            ("tableau10", "Tableau 10 (matplotlib's default cycle)"),
            (
                "grey",
                "A ramp of greys from black, spread over the series, for greyscale print",
            ),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.palette = choice(
                v,
                &[
                    ("okabe-ito", Palette::OkabeIto),
                    ("tableau10", Palette::Tableau10),
                    ("grey", Palette::Grey),
                ],
                "a palette",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "stroke-width",
        value_name: Some("LENGTH"),
        default: Some("auto"),
        example: "",
        help: "Curve width: pixels, or with a unit (1.5pt, 0.5mm); auto is 2.25pt on a figure of the default size (42 x 32 cm) and thinner on smaller ones, down to 1.35pt from a diagonal of 19 cm (0.6 times, by the square root of the diagonals' ratio)",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, cx| {
            s.stroke_width = if is_auto(v) {
                super::weights::DEFAULT_STROKE.to_px(cx.dpi)
            } else {
                length(v, cx, false)?
            };
            Ok(())
        },
    },
    OptionDef {
        name: "dash",
        value_name: Some("PATTERN"),
        default: Some("solid"),
        example: "",
        help: "Line pattern of the curves",
        choices: &[
            ("solid", "Continuous"),
            ("dashed", "Dashes"),
            ("dotted", "Round dots"),
            ("dashdot", "Dash, dot"),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.dash = choice(
                v,
                &[
                    ("solid", Dash::Solid),
                    ("dashed", Dash::Dashed),
                    ("dotted", Dash::Dotted),
                    ("dashdot", Dash::DashDot),
                ],
                "a dash pattern",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "series-style",
        value_name: Some("MODE"),
        default: Some("color"),
        example: "",
        help: "How series differ",
        choices: &[
            ("color", "By colour only"),
            (
                "auto",
                "Colours, dash patterns and marker shapes cycle together (distinct in greyscale)",
            ),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.series_style = choice(
                v,
                &[("color", SeriesStyle::Color), ("auto", SeriesStyle::Auto)],
                "a series style",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "tolerance",
        value_name: Some("PX"),
        default: Some("0.1"),
        example: "",
        help: "Flattening tolerance, device pixels",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            s.tolerance = positive(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "per-segment",
        value_name: Some("N"),
        default: None,
        example: "4",
        help: "Draw N equal parameter steps per segment instead (the article's fixed mode)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.per_segment = Some(integer(v, 1, 100_000)? as usize);
            Ok(())
        },
    },
    OptionDef {
        name: "marker",
        value_name: Some("SHAPE"),
        default: Some("auto"),
        example: "",
        help: "Marker at each control point",
        choices: MARKER_CHOICES,
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.marker = choice(v, &MARKERS, "a marker shape")?;
            Ok(())
        },
    },
    OptionDef {
        name: "marker-size",
        value_name: Some("LENGTH"),
        default: Some("auto"),
        example: "",
        help: "Marker full width: pixels, or with a unit (6pt, 2mm); auto is 9pt on a figure of the default size and scales as --stroke-width auto does (5.4pt at 8.5 x 6 cm)",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, cx| {
            s.marker_size = if is_auto(v) {
                super::weights::DEFAULT_MARKER.to_px(cx.dpi)
            } else {
                length(v, cx, false)?
            };
            Ok(())
        },
    },
    OptionDef {
        name: "marker-color",
        value_name: Some("COLOR"),
        default: None,
        example: "#222222",
        help: "Marker fill colour (default: the curve colour)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.marker_color = Some(Color::parse(v)?);
            Ok(())
        },
    },
    OptionDef {
        name: "marker-outline",
        value_name: Some("COLOR|none"),
        default: Some("white"),
        example: "",
        help: "Marker outline colour, or none",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.marker_outline = color_or_none(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "mark-start",
        value_name: Some("SHAPE"),
        default: None,
        example: "square",
        help: "A different marker for the first point of each curve",
        choices: &SHAPE_CHOICES,
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            let shape = choice(v, &MARKERS, "a marker shape")?;
            if shape == MarkerShape::Auto {
                return Err("auto is for --marker; --mark-start takes a shape".into());
            }
            s.mark_start = Some(shape);
            Ok(())
        },
    },
    OptionDef {
        name: "polygon",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Draw the control polygon (thin dashed lines through the points)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.polygon = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "view",
        value_name: Some("VIEW"),
        default: None,
        example: "iso",
        help: "Projection (default: iso for 3D data, xy for 2D)",
        choices: &[
            ("xy", "x right, y up"),
            ("xz", "x right, z up"),
            ("yz", "y right, z up"),
            ("iso", "Isometric"),
        ],
        conflicts: &["azimuth", "elevation"],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.projection = Some(choice(
                v,
                &[
                    ("xy", View::Xy),
                    ("xz", View::Xz),
                    ("yz", View::Yz),
                    ("iso", View::Iso),
                ],
                "a view",
            )?);
            Ok(())
        },
    },
    OptionDef {
        name: "azimuth",
        value_name: Some("DEG"),
        default: None,
        example: "45",
        help: "Orthographic view from this azimuth, degrees from +x towards +y (default 45 with --elevation)",
        choices: &[],
        conflicts: &["view"],
        hyphen_values: true,
        apply: |s, v, _| {
            let (_, elevation) = angles(s);
            s.view.projection = Some(View::Angles {
                azimuth: number(v)?,
                elevation,
            });
            Ok(())
        },
    },
    OptionDef {
        name: "elevation",
        value_name: Some("DEG"),
        default: None,
        example: "35.26",
        help: "Orthographic view from this elevation above the xy plane, degrees (default 35.26 with --azimuth)",
        choices: &[],
        conflicts: &["view"],
        hyphen_values: true,
        apply: |s, v, _| {
            let (azimuth, _) = angles(s);
            s.view.projection = Some(View::Angles {
                azimuth,
                elevation: number(v)?,
            });
            Ok(())
        },
    },
    OptionDef {
        name: "data-margin",
        value_name: Some("FRACTION"),
        default: Some("5%"),
        example: "",
        help: "Empty margin inside the frame around the data when axes are drawn, as a fraction of the data's span on each side (0.05 or 5%; 0 lets curves touch the frame); only on axes without --xlim/--ylim",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            let t = v.trim();
            let f = match t.strip_suffix('%') {
                Some(p) => p.trim().parse::<f64>().map(|p| p / 100.0),
                None => t.parse::<f64>(),
            };
            match f {
                Ok(f) if f.is_finite() && (0.0..=1.0).contains(&f) => {
                    s.view.data_margin = f;
                    Ok(())
                }
                _ => Err(format!(
                    "must be a fraction from 0 to 1 or a percentage (0.05, 5%), got {t}"
                )),
            }
        },
    },
    OptionDef {
        name: "aspect",
        value_name: Some("ASPECT"),
        default: Some("auto"),
        example: "",
        help: "Scales of the two axes: auto (equal unless that leaves most of the plot empty), equal, or fill",
        choices: &[
            (
                "auto",
                "Equal scales when they fill at least half the plot's width and height, else fill (a note says so)",
            ),
            (
                "equal",
                "One data unit is as long on both axes, and in 3D on x, y and z (a window given on one axis only fixes that axis; the other adapts)",
            ),
            ("fill", "Fill the plot area"),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.aspect = choice(
                v,
                &[
                    ("auto", Aspect::Auto),
                    ("equal", Aspect::Equal),
                    ("fill", Aspect::Fill),
                ],
                "an aspect",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "box-aspect",
        value_name: Some("X:Y:Z"),
        default: Some("4:4:3"),
        example: "1:1:1",
        help: "3D views: the proportions of the axis box; each axis is scaled to its edge (--aspect equal keeps one scale for x, y and z)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.box_aspect = box_aspect(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "xlim",
        value_name: Some("A,B"),
        default: None,
        example: "-0.02,0.1",
        help: "Fixed data window along the image's horizontal axis; what is outside is clipped; A > B draws the axis reversed",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            s.view.xlim = lim(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "ylim",
        value_name: Some("C,D"),
        default: None,
        example: "0,1",
        help: "Fixed data window along the image's vertical axis; what is outside is clipped; C > D draws the axis reversed",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            s.view.ylim = lim(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "invert-x",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Draw the horizontal axis reversed, values falling to the right (as --xlim B,A with the larger bound first does)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.reversed[0] = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "invert-y",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Draw the vertical axis reversed, values falling upwards (depth, magnitudes, ranks; as --ylim D,C does)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.reversed[1] = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "xscale",
        value_name: Some("SCALE"),
        default: Some("linear"),
        example: "",
        help: "Scale of the horizontal axis (2D views); log needs positive data",
        choices: &[("linear", "Linear"), ("log", "Base-10 logarithmic")],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.xscale = choice(
                v,
                &[("linear", Scale::Linear), ("log", Scale::Log)],
                "a scale",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "yscale",
        value_name: Some("SCALE"),
        default: Some("linear"),
        example: "",
        help: "Scale of the vertical axis (2D views); log needs positive data",
        choices: &[("linear", "Linear"), ("log", "Base-10 logarithmic")],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.view.yscale = choice(
                v,
                &[("linear", Scale::Linear), ("log", Scale::Log)],
                "a scale",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "fit-space",
        value_name: Some("SPACE"),
        default: Some("axis"),
        example: "",
        help: "Where splines are fitted on a log axis: in the axis' space (through log10 of the data) or in data space",
        choices: &[
            (
                "axis",
                "Through log10 of the data on a log axis: no dips across decades, never below zero",
            ),
            ("data", "In data space, drawn through the log mapping"),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.fit_space = choice(
                v,
                &[("axis", FitSpace::Axis), ("data", FitSpace::Data)],
                "a fit space",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "timezone",
        value_name: Some("ZONE"),
        default: None,
        example: "Europe/Berlin",
        help: "Time zone of date and time axes: an IANA name, UTC or an offset such as +02:00 (default UTC)",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            crate::axes::time::time_zone(v).map_err(|e| e.to_string())?;
            s.timezone = Some(v.trim().to_string());
            Ok(())
        },
    },
    OptionDef {
        name: "compression",
        value_name: Some("LEVEL"),
        default: Some("fast"),
        example: "",
        help: "PNG compression",
        choices: &[
            (
                "fastest",
                "Quickest on one core (fdeflate, RGBA): about 1.4x the figures/s of fast in batch, files about 1.5x fast's",
            ),
            (
                "fast",
                "Fast and small: deflate level 2 in bands on all cores",
            ),
            ("default", "Balanced (about 4x the encode time of fast)"),
            (
                "best",
                "Smallest, slowest: about 35x the encode time of fast (a 16384x16384 figure takes 5-20 s and needs 1-1.4 GB)",
            ),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.compression = choice(
                v,
                &[
                    ("fastest", Compression::Fastest),
                    ("fast", Compression::Fast),
                    ("default", Compression::Default),
                    ("best", Compression::Best),
                ],
                "a compression level",
            )?;
            Ok(())
        },
    },
];

/// `auto`, whatever its case and spaces.
fn is_auto(v: &str) -> bool {
    v.trim().eq_ignore_ascii_case("auto")
}
