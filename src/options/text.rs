//! The option table, second part: axes, text, overlays, the legend and fonts.

use crate::options::{ColumnRef, OptionDef, choice, positive, switch, text};
use crate::style::{PointLabels, SvgText};

/// The options of the axes and the text on the figure, the overlays, the legend and the
/// SVG text and fonts (17 options).
pub(super) const OPTIONS: [OptionDef; 19] = [
    OptionDef {
        name: "axes",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Draw a frame with ticks and tick labels (xy, xz, yz views), or an axis box (iso and angled views)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.axes = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "grid",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Light grid lines at the ticks (implies --axes)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.grid = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "minor-ticks",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Short unlabelled ticks between the labelled ones (log axes always have them)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.minor_ticks = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "title",
        value_name: Some("TEXT"),
        default: None,
        example: "Airfoil NACA 2412",
        help: "Title above the plot",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.title = text(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "xlabel",
        value_name: Some("TEXT"),
        default: None,
        example: "x/c",
        help: "Label of the horizontal axis",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.xlabel = text(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "ylabel",
        value_name: Some("TEXT"),
        default: None,
        example: "y/c",
        help: "Label of the vertical axis",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.ylabel = text(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "font-size",
        value_name: Some("PT"),
        default: Some("10"),
        example: "",
        help: "Text size in points (1/72 inch, scaled by --dpi)",
        choices: &[],
        conflicts: &[],
        hyphen_values: true,
        apply: |s, v, _| {
            s.font_size = positive(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "tangents",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Short arrows of dP/dt at the knots",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.tangents = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "curvature-comb",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Normals scaled by curvature along the curve, with their envelope",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.curvature_comb = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "knots",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Small ticks across the curve at the knots",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.knots = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "residuals",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "With --smooth: each point's residual as a short segment from the measured point to its fitted point on the curve",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.residuals = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "interpolant",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "With --smooth: the interpolating spline through the measured points too, thin and grey, to compare with the smoothing spline",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.interpolant = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "labels",
        value_name: Some("index|coords|COLUMN"),
        default: None,
        example: "index",
        help: "A label next to each control point: index (P0, P1, ...), coords, or the text of a column of the point file (header name or 1-based number); labels that would overlap other text are left out, with a warning",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.labels = Some(match v.trim() {
                "index" => PointLabels::Index,
                "coords" => PointLabels::Coords,
                other => PointLabels::Column(other.parse::<ColumnRef>()?),
            });
            Ok(())
        },
    },
    OptionDef {
        name: "legend",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "A legend of the curves (names from --name/--names or `# name:` lines, else \"curve N\"; none for a lone unnamed series); in a panel figure `--legend figure` draws one legend below the panels and `--legend panel` one per panel",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.legend = switch(v)?;
            Ok(())
        },
    },
    OptionDef {
        name: "name",
        value_name: Some("TEXT"),
        default: None,
        example: "Run A",
        help: "The name of the (first) series, for the legend: replaces the file's",
        choices: &[],
        conflicts: &["names"],
        hyphen_values: false,
        apply: |s, v, _| {
            s.names = vec![crate::input::clip_text(v)];
            Ok(())
        },
    },
    OptionDef {
        name: "names",
        value_name: Some("A,B,..."),
        default: None,
        example: "Run A,Run B",
        help: "Names of the series in order, comma-separated, for the legend: replace the file's",
        choices: &[],
        conflicts: &["name"],
        hyphen_values: false,
        apply: |s, v, _| {
            s.names = v
                .split(',')
                .map(|n| crate::input::clip_text(n.trim()))
                .collect();
            if s.names.iter().any(String::is_empty) {
                return Err(format!("\"{v}\" has an empty name: expected A,B,... names"));
            }
            Ok(())
        },
    },
    OptionDef {
        name: "svg-text",
        value_name: Some("MODE"),
        default: Some("paths"),
        example: "",
        help: "SVG output: how text is written",
        choices: &[
            ("paths", "Glyph outlines: looks the same everywhere"),
            ("text", "<text> elements: editable, needs the font"),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.svg_text = choice(
                v,
                &[("paths", SvgText::Paths), ("text", SvgText::Text)],
                "an SVG text mode",
            )?;
            Ok(())
        },
    },
    OptionDef {
        name: "font",
        value_name: Some("FILE.ttf|otf"),
        default: None,
        example: "fonts/Report.ttf",
        help: "A TrueType or OpenType font file for all text; DejaVu Sans (embedded) fills in the glyphs it lacks (in a style file, relative to the file's folder)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            if v.is_empty() {
                return Err("is empty: expected a font file".into());
            }
            s.font = Some(std::path::PathBuf::from(v));
            Ok(())
        },
    },
    OptionDef {
        name: "ascii-minus",
        value_name: None,
        default: Some("false"),
        example: "",
        help: "Tick labels and raised or lowered numbers (^{-2}) with the ASCII hyphen-minus instead of the minus sign",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.ascii_minus = switch(v)?;
            Ok(())
        },
    },
];
