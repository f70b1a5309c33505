//! The legend as display items: a sample of each curve and overlay, names cut to fit.

use crate::display::{
    Anchor, COMB_COLOR, COMB_ENVELOPE_COLOR, CurveItem, FillItem, GRID, Item, LineCap, LineJoin,
    MarkerItem, POLYGON_COLOR, StrokeItem, TANGENT_COLOR, polyline_path, text_at,
};
use crate::outline::PathOp;
use crate::scene::Scene;
use crate::style::MarkerShape;
use crate::text::TextStyle;
use crate::{Color, Style, text};

/// The legend box: a line sample and the name per series.
pub(super) fn legend(
    items: &mut Vec<Item>,
    figure: &Scene,
    style: &Style,
    rect: [f64; 4],
    ts: &TextStyle,
) {
    let font = figure.font_px;
    let line_h = text::ascent(font) + text::descent(font);
    let layout = figure.legend_layout;
    let (pad, sample) = (layout.pad, layout.sample);
    let [x0, y0, x1, y1] = rect;
    if x1 > x0 && y1 > y0 {
        let path = vec![
            PathOp::Move([x0, y0]),
            PathOp::Line([x1, y0]),
            PathOp::Line([x1, y1]),
            PathOp::Line([x0, y1]),
            PathOp::Close,
        ];
        items.push(Item::Fill(FillItem {
            path: path.clone(),
            color: Color::rgba(255, 255, 255, 230),
            clipped: false,
        }));
        items.push(Item::Stroke(StrokeItem {
            path,
            width: figure.overlay_width,
            color: GRID,
            cap: LineCap::Butt,
            join: LineJoin::Miter,
            dash: None,
            clipped: false,
        }));
    }
    for (i, e) in figure.legend_entries.iter().enumerate() {
        let [ex, cy] = layout.entry_at([x0, y0], i, font);
        if let Some(kind) = e.overlay {
            overlay_sample(items, kind, [ex, cy], sample, line_h, figure.overlay_width);
        } else if e.color.a > 0 {
            let (a, b) = ([ex, cy], [ex + sample, cy]);
            let paths = match e.dash.pattern() {
                Some(p) => crate::scene::marks::dash_paths(&[vec![a, b]], p, style.stroke_width),
                None => vec![vec![a, b]],
            };
            items.push(Item::Curve(CurveItem {
                paths,
                closed: false,
                width: style.stroke_width,
                color: e.color,
                clipped: false,
            }));
            if !matches!(e.marker, MarkerShape::None | MarkerShape::Auto) {
                items.push(Item::Markers(MarkerItem {
                    shape: e.marker,
                    size: style.marker_size.min(line_h),
                    fill: style.marker_color.unwrap_or(e.color),
                    outline: style.marker_outline,
                    centres: vec![[ex + sample / 2.0, cy]],
                    clipped: false,
                }));
            }
        }
        let name_x = ex + sample + pad;
        let room = if layout.columns > 1 {
            (ex + layout.cell - name_x).min(x1 - pad - name_x)
        } else {
            x1 - pad - name_x
        };
        let name = fit_width(ts, &e.name, font, room);
        items.push(text_at(
            ts.shape(&name, font),
            [name_x, cy],
            Anchor::MiddleLeft,
            false,
        ));
    }
}

/// The legend's sample of an overlay, `len` pixels long from `at` (its left end, on the
/// line's middle), in the overlay's own colours.
pub(super) fn overlay_sample(
    items: &mut Vec<Item>,
    kind: crate::scene::LegendOverlay,
    at: [f64; 2],
    len: f64,
    line_h: f64,
    width: f64,
) {
    use crate::scene::LegendOverlay as O;
    let [x, y] = at;
    let stroke = |path: Vec<PathOp>, color: Color, width: f64, dash: Option<Vec<f64>>| {
        Item::Stroke(StrokeItem {
            path,
            width,
            color,
            cap: LineCap::Butt,
            join: LineJoin::Miter,
            dash,
            clipped: false,
        })
    };
    let h = 0.35 * line_h;
    match kind {
        O::Polygon => items.push(stroke(
            polyline_path(&[[x, y], [x + len, y]]),
            POLYGON_COLOR,
            1.0,
            Some(vec![6.0, 4.0]),
        )),
        O::Tangents => {
            let tip = [x + len, y];
            items.push(stroke(
                polyline_path(&[[x, y], tip]),
                TANGENT_COLOR,
                width,
                None,
            ));
            items.push(stroke(
                polyline_path(&[[tip[0] - h, y - 0.6 * h], tip, [tip[0] - h, y + 0.6 * h]]),
                TANGENT_COLOR,
                width,
                None,
            ));
        }
        O::CurvatureComb => {
            // Teeth from a baseline, their tips joined by the envelope.
            let base = y + h;
            let tips: Vec<[f64; 2]> = (0..6)
                .map(|k| {
                    let f = f64::from(k) / 5.0;
                    [x + f * len, base - h * (0.6 + 1.4 * f * (1.0 - f) * 2.0)]
                })
                .collect();
            for t in &tips {
                items.push(stroke(
                    polyline_path(&[[t[0], base], *t]),
                    COMB_COLOR,
                    width,
                    None,
                ));
            }
            items.push(stroke(
                polyline_path(&tips),
                COMB_ENVELOPE_COLOR,
                width,
                None,
            ));
        }
        O::Knots => {
            items.push(stroke(
                polyline_path(&[[x, y], [x + len, y]]),
                GRID,
                width,
                None,
            ));
            for f in [0.25, 0.75] {
                let cx = x + f * len;
                items.push(stroke(
                    polyline_path(&[[cx, y - h], [cx, y + h]]),
                    TANGENT_COLOR,
                    width,
                    None,
                ));
            }
        }
        O::Interpolant => items.push(stroke(
            polyline_path(&[[x, y], [x + len, y]]),
            super::INTERPOLANT_COLOR,
            width,
            None,
        )),
    }
}

/// `text` cut with an ellipsis to at most `avail` pixels.
pub(super) fn fit_width(ts: &TextStyle, text: &str, size: f64, avail: f64) -> String {
    if ts.width(text, size) <= avail + 1.0 {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut n = chars.len();
    while n > 1 {
        n -= 1;
        let t: String = chars[..n].iter().collect::<String>() + "\u{2026}";
        if ts.width(&t, size) <= avail {
            return t;
        }
    }
    "\u{2026}".into()
}
