//! # splinefig
//!
//! Smooth curves through points: read point files, fit parametric cubic splines
//! (x(t), y(t) and for 3D z(t) in one common parameter t), sample or flatten them, and
//! draw them into PNG figures.
//!
//! The method is that of the reference article "How to make a cubic spline curve
//! (parametric version)": knots t = 0..N, natural end conditions, a tridiagonal solve for
//! the second derivatives and per-segment coefficients a, b, c, d; done for the full
//! system (the article's worked example drops one equation) and extended with chord-length
//! and centripetal parameters, clamped, not-a-knot and periodic ends, closed curves and 3D.
//!
//! ```
//! use splinefig::{parse_points, fit_curve, FitOptions, ReadOptions};
//!
//! let file = parse_points(b"x,y\n0,0\n1,1\n2,0\n", "example.csv", &ReadOptions::default())?;
//! let fitted = fit_curve(&file.curves[0], &file.source_name, FitOptions::default())?;
//! let p = fitted.spline.eval(1.0); // the middle point: t = 0, 1, 2
//! assert!((p[0] - 1.0).abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12);
//! # Ok::<(), splinefig::Error>(())
//! ```

mod axes;
pub mod batch;
mod diff;
mod encoding;
mod error;
pub mod escape;
mod explain;
mod figure;
mod flatten;
pub mod golden;
mod input;
pub mod limits;
mod memory;
mod numfmt;
mod options;
mod output;
mod path;
mod pipeline;
mod png_out;
mod poly;
mod raster;
mod render;
mod report;
mod spline;
mod style;
mod suggest;
pub mod suite;
#[cfg(test)]
mod test_util;
mod text;
mod time_axis;
mod timing;
mod view;
pub mod walk;
mod xml;

pub use axes::{AxisTicks, Tick, nice_number, ticks};
pub use diff::{
    AlphaBackground, Comparison, DiffBudget, DiffOptions, DiffReport, DiffResult, DiffStyle,
    DiffTiming, ImageInfo, METRIC, color_delta, color_delta_on, compare, decode_image, diff_files,
    parse_rect, read_mask, report_text,
};
pub use error::{Error, Result};
pub use explain::{
    ExplainFormat, ExplainOptions, MAX_EXPLAIN_POINTS, MAX_EXPLAIN_SAMPLES, explain,
};
pub use figure::display::{
    COMB_COLOR, COMB_ENVELOPE_COLOR, CurveItem, DisplayList, FillItem, GRID, INK, Item, LineCap,
    LineJoin, MarkerItem, PathOp, StrokeItem, TANGENT_COLOR, TextItem, display_list,
};
pub use figure::{
    Box3d, Figure, FigureAxes, FigureCurve, Halo, LegendEntry, LegendOverlay, Overlay, OverlayKind,
    build_figure, build_figure_timed, file_viewport,
};
pub use flatten::{
    ARC_LENGTH_TOLERANCE, Affine, ArcSpacing, DEFAULT_TOLERANCE, FlattenStats, MAX_VERTICES,
    Polyline, SHORT_SEGMENT, Sample, SampleMode, arc_lengths, flatten, flatten_fast,
    flatten_fast_points, flatten_limited, flatten_per_segment, flatten_per_segment_limited,
    sample_by_arc_length, sample_by_arc_length_limited, sample_by_tolerance,
    sample_by_tolerance_limited, sample_curve, sample_per_segment, sample_per_segment_limited,
    segment_arc_length, vertex_bound,
};
pub use input::{
    ColumnRef, Curve, Delimiter, FileKind, IndexSelection, MAX_ABS_VALUE, MAX_POINTS, NameLine,
    PointFile, ReadOptions, Series, Warning, parse_points, read_points, read_source,
};
pub use limits::{MAX_PIXELS, MAX_SIDE, MAX_TEXT};
pub use options::{
    Context, OPTIONS, OptionDef, Setting, StyleFile, default_style_toml, option, resolve,
};
pub use output::{
    Inputs, check_stdout_open, full_path, is_inside, refuse_overwriting_inputs, same_file,
    write_atomic, write_within,
};
pub use pipeline::{
    fit_file, fit_point_file, fit_point_file_for, fit_point_file_in, log_fit_coords, render_file,
    render_file_timed,
};
pub use png_out::Compression;
pub use png_out::{encode_png, encode_png_with_text};
pub use raster::{Image, Pixels};
pub use render::{OutputFormat, encode, render, render_display};
pub use report::{SampleFormat, TableFormat, write_fit, write_sampled_file, write_samples};
pub use spline::{
    CubicSpline, Cyclic, EndCondition, FitFailure, FitOptions, FittedCurve, FittedFile,
    Parameterization, Segment, SplineSystem, SystemShape, Thomas, fit_curve, refit_curve, rows_of,
};
pub use style::{
    AUTO_MARKER_SPACING, Aspect, Color, Dash, FitSpace, GREYS, Length, MarkerShape, PALETTE,
    Palette, PointLabels, SERIES_DASHES, SERIES_MARKERS, Scale, SeriesStyle, Style, SvgText,
    TABLEAU10, View,
};
pub use text::{DEFAULT_FONT, FontId, Glyph, MATH_ITALIC_FONT, ShapedText, Span, TextStyle};
pub use time_axis::{time_ticks, time_zone};
pub use timing::Timings;
pub use view::{Projection, ViewOptions, Viewport, viewport};
