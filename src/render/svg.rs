//! The SVG backend: a [`DisplayList`] as an SVG 1.1 document.
//!
//! User units are the display list's pixels (`viewBox="0 0 W H"`); `width` and `height`
//! give the physical size in points: the size asked when it was given in units (`--size
//! 8.5cmx6cm` is `240.9449pt` wide, not whole pixels at the dpi), else the pixels at the
//! list's dpi. Curves are `<path>`s with round
//! joins and caps (the pieces of one series in one path, so a translucent series has no
//! darker overlaps, as in the PNG); markers are `<use>`s of one `<symbol>` per marker
//! kind; text is glyph outlines by default (each glyph defined once, placed by a
//! transform: the figure looks the same everywhere), or `<text>` for editing. Coordinates
//! are written to 0.01 px. The output is deterministic: the same list gives the same bytes.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::display::{
    CurveItem, DisplayList, Item, LineCap, LineJoin, MarkerItem, PathOp, TextItem,
};
use crate::paint::{Color, SvgText};
use crate::text::{self, FontId};
use crate::util::xml::escape;

/// The physical width and height in points, to 0.0001 pt: the size asked (8.5cm stays
/// 240.9449pt), else the pixels at the dpi.
fn physical_pt(list: &DisplayList) -> [String; 2] {
    let pt = |v: f64| {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    match list.page {
        Some([w, h]) => [pt(w * 72.0), pt(h * 72.0)],
        None => [
            pt(f64::from(list.width) * 72.0 / list.dpi),
            pt(f64::from(list.height) * 72.0 / list.dpi),
        ],
    }
}

/// The SVG document of `list`, text written as `text_mode` says; `comment`, if any, goes
/// into an XML comment at the top (batch records its source hash there).
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::style::SvgText;
/// let doc = splinefig::render::svg::svg(&list, SvgText::Paths, Some("made by a test"));
/// assert!(doc.contains("<svg") && doc.contains("<!-- made by a test -->"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn svg(list: &DisplayList, text_mode: SvgText, comment: Option<&str>) -> String {
    let mut w = Writer::default();
    let [wpt, hpt] = physical_pt(list);
    let _ = writeln!(w.out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    if let Some(c) = comment {
        // "--" may not appear in a comment.
        let _ = writeln!(w.out, "<!-- {} -->", c.replace("--", "- -"));
    }
    let _ = writeln!(
        w.out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" version="1.1" width="{}pt" height="{}pt" viewBox="0 0 {} {}">"#,
        wpt, hpt, list.width, list.height
    );

    // Definitions first: the clip, the marker symbols, the glyphs.
    let mut symbols: Vec<(String, &MarkerItem)> = Vec::new();
    // Glyphs with an outline (a space has none, so it is neither defined nor placed).
    let mut glyphs: BTreeMap<(FontId, u16), String> = BTreeMap::new();
    // For `<text>`: the characters set in each font, for its @font-face subset.
    let mut chars: BTreeMap<FontId, std::collections::BTreeSet<char>> = BTreeMap::new();
    for item in &list.items {
        match item {
            Item::Markers(m) if !symbols.iter().any(|(_, s)| same_symbol(s, m)) => {
                symbols.push((format!("m{}", symbols.len()), m));
            }
            Item::Text(t) if text_mode == SvgText::Paths => {
                for g in &t.text.glyphs {
                    let key = (g.font, g.id);
                    if !glyphs.contains_key(&key)
                        && !text::glyph_outline_units(g.font, g.id).0.is_empty()
                    {
                        glyphs.insert(key, format!("g{}-{}", g.font.0, g.id));
                    }
                }
            }
            Item::Text(t) if text_mode == SvgText::Text => {
                for g in &t.text.glyphs {
                    chars.entry(g.font).or_default().extend(g.chars.chars());
                }
            }
            _ => {}
        }
    }
    let font_faces = font_face_rules(&chars);
    let needs_clip = list.clip.is_some()
        && list.items.iter().any(|i| match i {
            Item::Stroke(s) => s.clipped,
            Item::Fill(f) => f.clipped,
            Item::Curve(c) => c.clipped,
            Item::Markers(m) => m.clipped,
            Item::Text(_) => false,
        });
    defs(&mut w.out, list, needs_clip, &symbols, &glyphs, &font_faces);

    if list.background.a > 0 {
        let _ = writeln!(
            w.out,
            r#"<rect width="{}" height="{}" {}/>"#,
            list.width,
            list.height,
            paint_attrs("fill", list.background)
        );
    }

    let items = &list.items;
    let mut i = 0;
    // The named groups (a panel figure's panels), in order; a curve run stops at a group's end.
    let mut groups = list.groups.iter().peekable();
    let mut open: Option<usize> = None;
    while i < items.len() {
        group_at(&mut w, &mut groups, &mut open, i);
        w.clip(clipped(&items[i]) && open.is_none());
        match &items[i] {
            Item::Curve(_) => {
                let limit = open.unwrap_or(items.len()).min(items.len());
                i = curve_run(&mut w.out, &items[..limit], i);
                continue;
            }
            Item::Stroke(s) => stroke_element(&mut w.out, s),
            Item::Fill(f) => {
                let _ = writeln!(
                    w.out,
                    r#"<path d="{}" {}/>"#,
                    path_data(&f.path),
                    paint_attrs("fill", f.color)
                );
            }
            Item::Markers(m) => {
                let id = symbols
                    .iter()
                    .find(|(_, s)| same_symbol(s, m))
                    .map_or("m0", |(id, _)| id.as_str());
                for c in &m.centres {
                    let _ = writeln!(
                        w.out,
                        "<use xlink:href=\"#{id}\" x=\"{}\" y=\"{}\"/>",
                        num(c[0]),
                        num(c[1])
                    );
                }
            }
            Item::Text(t) => match text_mode {
                SvgText::Paths => glyph_uses(&mut w.out, t, &glyphs),
                SvgText::Text => text_element(&mut w.out, t),
            },
        }
        i += 1;
    }
    group_at(&mut w, &mut groups, &mut open, usize::MAX);
    w.clip(false);
    w.out.push_str("</svg>\n");
    w.out
}

/// At item `i`: closes the open group when `i` is past its end, and opens the next group
/// when it starts here (groups are never clipped).
fn group_at<'a>(
    w: &mut Writer,
    groups: &mut std::iter::Peekable<impl Iterator<Item = &'a (String, std::ops::Range<usize>)>>,
    open: &mut Option<usize>,
    i: usize,
) {
    if open.is_some_and(|end| i >= end) {
        w.out.push_str("</g>\n");
        *open = None;
    }
    if open.is_none()
        && i != usize::MAX
        && let Some((id, range)) = groups.next_if(|(_, r)| r.start <= i)
    {
        w.clip(false);
        let _ = writeln!(w.out, "<g id=\"{}\">", escape(id));
        *open = Some(range.end);
    }
}

/// The `<defs>`: the @font-face rules, the clip, the marker symbols and the glyphs.
fn defs(
    out: &mut String,
    list: &DisplayList,
    needs_clip: bool,
    symbols: &[(String, &MarkerItem)],
    glyphs: &BTreeMap<(FontId, u16), String>,
    font_faces: &str,
) {
    if !(needs_clip || !symbols.is_empty() || !glyphs.is_empty() || !font_faces.is_empty()) {
        return;
    }
    out.push_str("<defs>\n");
    if !font_faces.is_empty() {
        let _ = writeln!(out, "<style>{font_faces}</style>");
    }
    if let (true, Some([l, t, r, b])) = (needs_clip, list.clip) {
        let _ = writeln!(
            out,
            r#"<clipPath id="clip"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
            num(l),
            num(t),
            num(r - l),
            num(b - t)
        );
    }
    for (id, m) in symbols {
        symbol_def(out, id, m);
    }
    for ((font, gid), id) in glyphs {
        let (ops, _) = text::glyph_outline_units(*font, *gid);
        if !ops.is_empty() {
            let _ = writeln!(out, r#"<path id="{id}" d="{}"/>"#, path_data(&ops));
        }
    }
    out.push_str("</defs>\n");
}

/// A marker symbol's `<symbol>` definition, drawn around the origin.
fn symbol_def(out: &mut String, id: &str, m: &MarkerItem) {
    let d = path_data(&m.symbol_path());
    let paint = if m.is_stroked() {
        format!(
            r#"fill="none" {} stroke-width="{}" stroke-linecap="round""#,
            paint_attrs("stroke", m.fill),
            num(m.line_width())
        )
    } else {
        let mut p = paint_attrs("fill", m.fill);
        if let Some(o) = m.outline {
            let _ = write!(
                p,
                r#" {} stroke-width="{}""#,
                paint_attrs("stroke", o),
                num(m.outline_width())
            );
        }
        p
    };
    let _ = writeln!(
        out,
        r#"<symbol id="{id}" overflow="visible"><path d="{d}" {paint}/></symbol>"#
    );
}

/// The run of curve items from `items[i]` of one colour, width and clip as one path (one
/// shape, as in the raster output); returns the index after the run.
fn curve_run(out: &mut String, items: &[Item], i: usize) -> usize {
    let (run, j) = crate::display::curve_run(items, i);
    let Some(&first) = run.first() else {
        return i + 1;
    };
    let mut d = String::new();
    for c in &run {
        curve_data(c, &mut d);
    }
    if !d.is_empty() {
        let _ = writeln!(
            out,
            r#"<path d="{d}" fill="none" {} stroke-width="{}" stroke-linecap="round" stroke-linejoin="round"/>"#,
            paint_attrs("stroke", first.color),
            num(first.width)
        );
    }
    j
}

/// A stroked path with its caps, joins and dashes.
fn stroke_element(out: &mut String, s: &crate::display::StrokeItem) {
    let mut attrs = format!(
        r#"fill="none" {} stroke-width="{}""#,
        paint_attrs("stroke", s.color),
        num(s.width)
    );
    if s.cap == LineCap::Round {
        attrs.push_str(r#" stroke-linecap="round""#);
    }
    if s.join == LineJoin::Round {
        attrs.push_str(r#" stroke-linejoin="round""#);
    }
    if let Some(dash) = &s.dash {
        let list: Vec<String> = dash.iter().map(|&v| num(v)).collect();
        let _ = write!(attrs, r#" stroke-dasharray="{}""#, list.join(" "));
    }
    let _ = writeln!(out, r#"<path d="{}" {attrs}/>"#, path_data(&s.path));
}

/// The output so far, and whether a clip group is open.
#[derive(Default)]
struct Writer {
    out: String,
    in_clip: bool,
}

impl Writer {
    /// Opens or closes the clip group so that what follows is clipped or not.
    fn clip(&mut self, clipped: bool) {
        if clipped && !self.in_clip {
            self.out.push_str("<g clip-path=\"url(#clip)\">\n");
        } else if !clipped && self.in_clip {
            self.out.push_str("</g>\n");
        }
        self.in_clip = clipped;
    }
}

fn clipped(item: &Item) -> bool {
    match item {
        Item::Stroke(s) => s.clipped,
        Item::Fill(f) => f.clipped,
        Item::Curve(c) => c.clipped,
        Item::Markers(m) => m.clipped,
        Item::Text(_) => false,
    }
}

fn same_symbol(a: &MarkerItem, b: &MarkerItem) -> bool {
    a.shape == b.shape
        && a.size.to_bits() == b.size.to_bits()
        && a.fill == b.fill
        && a.outline == b.outline
}

/// A number to 0.01, without trailing zeros (and never `-0`).
pub(super) fn num(v: f64) -> String {
    if !v.is_finite() {
        return "0".into();
    }
    let mut s = format!("{:.2}", v);
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" { "0".into() } else { s }
}

/// `fill="#rrggbb"` (and `fill-opacity` when translucent) for `what` = fill or stroke.
fn paint_attrs(what: &str, c: Color) -> String {
    let mut s = format!(r##"{what}="#{:02x}{:02x}{:02x}""##, c.r, c.g, c.b);
    if c.a < 255 {
        let _ = write!(s, r#" {what}-opacity="{}""#, opacity(c.a));
    }
    s
}

fn opacity(a: u8) -> String {
    let mut s = format!("{:.3}", f64::from(a) / 255.0);
    while s.ends_with('0') {
        s.pop();
    }
    if s.ends_with('.') {
        s.pop();
    }
    s
}

/// Path data: absolute commands, numbers to 0.01.
fn path_data(ops: &[PathOp]) -> String {
    let mut d = String::new();
    let p = |d: &mut String, q: [f64; 2]| {
        let _ = write!(d, "{} {}", num(q[0]), num(q[1]));
    };
    for op in ops {
        if !d.is_empty() {
            d.push(' ');
        }
        match *op {
            PathOp::Move(q) => {
                d.push('M');
                p(&mut d, q);
            }
            PathOp::Line(q) => {
                d.push('L');
                p(&mut d, q);
            }
            PathOp::Quad(c, q) => {
                d.push('Q');
                p(&mut d, c);
                d.push(' ');
                p(&mut d, q);
            }
            PathOp::Cubic(c1, c2, q) => {
                d.push('C');
                p(&mut d, c1);
                d.push(' ');
                p(&mut d, c2);
                d.push(' ');
                p(&mut d, q);
            }
            PathOp::Close => d.push('Z'),
        }
    }
    d
}

/// Appends the polylines of a curve: `M x y L x y x y ...` (implicit line-tos), `Z` for a
/// closed loop; a lone vertex is a zero-length line (drawn as a dot by the round cap).
fn curve_data(c: &CurveItem, d: &mut String) {
    for (k, path) in c.paths.iter().enumerate() {
        let Some(first) = path.first() else { continue };
        if !d.is_empty() {
            d.push(' ');
        }
        let _ = write!(d, "M{} {}", num(first[0]), num(first[1]));
        if path.len() == 1 {
            let _ = write!(d, " L{} {}", num(first[0]), num(first[1]));
            continue;
        }
        d.push_str(" L");
        let mut last = (num(first[0]), num(first[1]));
        let mut wrote = false;
        for q in &path[1..] {
            let next = (num(q[0]), num(q[1]));
            // Vertices that round to the same 0.01 add nothing.
            if next == last {
                continue;
            }
            if wrote {
                d.push(' ');
            }
            let _ = write!(d, "{} {}", next.0, next.1);
            last = next;
            wrote = true;
        }
        if !wrote {
            let _ = write!(d, "{} {}", num(first[0]), num(first[1]));
        }
        if c.closed && k == 0 {
            d.push_str(" Z");
        }
    }
}

/// Text as `<use>`s of glyph outlines, one per glyph, each placed by a matrix from font
/// units (y up) to pixels.
fn glyph_uses(out: &mut String, t: &TextItem, glyphs: &BTreeMap<(FontId, u16), String>) {
    if t.text.glyphs.is_empty() {
        return;
    }
    let _ = writeln!(out, "<g {}>", paint_attrs("fill", t.color));
    let (sin, cos) = t.angle.to_radians().sin_cos();
    for g in &t.text.glyphs {
        let Some(id) = glyphs.get(&(g.font, g.id)) else {
            continue;
        };
        let upem = text::font(g.font)
            .face()
            .map_or(1000.0, |f| f64::from(f.units_per_em()));
        let s = g.size / upem;
        // The glyph's origin on the page, then font units: along (cos, sin), up (sin, -cos).
        let (u, v) = (g.x, g.rise);
        let (x, y) = (
            t.origin[0] + u * cos + v * sin,
            t.origin[1] + u * sin - v * cos,
        );
        let _ = writeln!(
            out,
            "<use xlink:href=\"#{id}\" transform=\"matrix({} {} {} {} {} {})\"/>",
            coef(s * cos),
            coef(s * sin),
            coef(s * sin),
            coef(-s * cos),
            num(x),
            num(y)
        );
    }
    out.push_str("</g>\n");
}

/// A matrix coefficient (a scale of font units): six significant digits.
fn coef(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let mut s = format!("{:.6}", v);
    while s.ends_with('0') {
        s.pop();
    }
    if s.ends_with('.') {
        s.pop();
    }
    if s == "-0" { "0".into() } else { s }
}

/// The CSS family of `font`, its style (`italic` for an italic or oblique face) and weight.
fn face_css(font: FontId) -> (String, &'static str, u16) {
    let data = text::font(font);
    let face = data.face();
    let italic = face
        .as_ref()
        .is_some_and(|f| f.is_italic() || f.is_oblique());
    let weight = face.as_ref().map_or(400, |f| f.weight().to_number());
    (
        data.family.clone(),
        if italic { "italic" } else { "normal" },
        weight,
    )
}

/// `@font-face` rules, one per font used by `<text>`: the font's own family, style and
/// weight, and a subset of the characters set in it as a base64 `data:` URI (with a
/// `cmap`, see [`super::webfont`]), so that a browser draws the figure's own glyphs
/// whatever fonts it has. A font that does not subset gets no rule (its family still
/// names it, then `sans-serif`).
fn font_face_rules(chars: &BTreeMap<FontId, std::collections::BTreeSet<char>>) -> String {
    use base64::Engine as _;
    let mut css = String::new();
    for (&font, set) in chars {
        let printing = set.iter().copied().filter(|c| !c.is_control());
        let Some(bytes) = super::webfont::subset_for_web(text::font(font), printing) else {
            continue;
        };
        let (family, style, weight) = face_css(font);
        let _ = write!(
            css,
            "@font-face{{font-family:\"{}\";font-style:{style};font-weight:{weight};src:url(data:font/ttf;base64,{}) format(\"truetype\");}}",
            css_string(&family),
            base64::engine::general_purpose::STANDARD.encode(bytes)
        );
    }
    css
}

/// `s` for a double-quoted CSS string inside an XML element: quotes and backslashes
/// escaped, markup characters kept out.
fn css_string(s: &str) -> String {
    s.chars()
        .filter(|c| !c.is_control() && !matches!(c, '<' | '>' | '&'))
        .flat_map(|c| match c {
            '"' | '\\' => vec!['\\', c],
            c => vec![c],
        })
        .collect()
}

/// Text as a `<text>` element: a `<tspan>` per run of glyphs of one font, size and rise,
/// with an x position for every character (each glyph's pen position from the shaping; the
/// characters of a multi-character glyph share out its advance), so that the text is as
/// wide as in the PNG whatever the reader's shaping does.
fn text_element(out: &mut String, t: &TextItem) {
    let family = t
        .text
        .glyphs
        .first()
        .map_or("DejaVu Sans", |g| text::font(g.font).family.as_str());
    let transform = if t.angle != 0.0 {
        format!(
            r#" transform="rotate({} {} {})""#,
            num(t.angle),
            num(t.origin[0]),
            num(t.origin[1])
        )
    } else {
        String::new()
    };
    let _ = write!(
        out,
        r#"<text xml:space="preserve" x="{}" y="{}" font-family="{}, sans-serif" font-size="{}" {}{transform}>"#,
        num(t.origin[0]),
        num(t.origin[1]),
        escape(family),
        num(t.text.size),
        paint_attrs("fill", t.color)
    );
    let glyphs = &t.text.glyphs;
    let mut i = 0;
    while i < glyphs.len() {
        let first = &glyphs[i];
        let same = |g: &text::Glyph| {
            g.font == first.font
                && g.size.to_bits() == first.size.to_bits()
                && g.rise.to_bits() == first.rise.to_bits()
        };
        let mut j = i;
        let mut xs: Vec<String> = Vec::new();
        let mut run = String::new();
        while j < glyphs.len() && same(&glyphs[j]) {
            let g = &glyphs[j];
            let n = g.chars.chars().count().max(1);
            for (k, c) in g.chars.chars().enumerate() {
                xs.push(num(t.origin[0] + g.x + g.advance * k as f64 / n as f64));
                run.push(c);
            }
            j += 1;
        }
        if !run.is_empty() {
            let (run_family, style, weight) = face_css(first.font);
            let mut attrs = String::new();
            if run_family != family {
                let _ = write!(
                    attrs,
                    r#" font-family="{}, sans-serif""#,
                    escape(&run_family)
                );
            }
            if style != "normal" {
                let _ = write!(attrs, r#" font-style="{style}""#);
            }
            if weight != 400 {
                let _ = write!(attrs, r#" font-weight="{weight}""#);
            }
            let _ = write!(
                out,
                r#"<tspan x="{}" y="{}" font-size="{}"{attrs}>{}</tspan>"#,
                xs.join(" "),
                num(t.origin[1] - first.rise),
                num(first.size),
                escape(&run)
            );
        }
        i = j;
    }
    out.push_str("</text>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short() {
        assert_eq!(num(1.0), "1");
        assert_eq!(num(1.234), "1.23");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.5), "12.5");
        assert_eq!(num(f64::NAN), "0");
        assert_eq!(escape("a<b & \"c\"\u{1}"), "a&lt;b &amp; &quot;c&quot;");
    }
}
