//! The PDF backend: a [`DisplayList`] as a one-page PDF (pdf-writer), fonts embedded.
//!
//! The page is the figure's size in points at the list's dpi, or exactly the physical size
//! asked (`--size 8cmx6cm` is a 226.77 x 170.08 pt page, not the 945 x 709 whole pixels of it
//! at 300 dpi); the content stream maps pixels (y down) to points once (`cm`), so every
//! coordinate is written as the display list has it. Curves are one stroked path per run of one colour (a translucent series
//! has no darker overlaps); markers are one form XObject per marker kind, placed by `cm`;
//! translucent colours go through ExtGState alphas. Text is real text in a Type 0 font
//! with an embedded TrueType subset (subsetter) and a ToUnicode map, so it is selectable
//! and searchable; glyphs are placed one by one where the shaping put them. Streams are
//! deflated. Nothing depends on the clock or randomness: the same list gives the same
//! bytes.

use std::collections::{BTreeMap, BTreeSet};

use pdf_writer::types::{
    CidFontType, FontFlags, LineCapStyle, LineJoinStyle, SystemInfo, UnicodeCmap,
};
use pdf_writer::{Content, Filter, Name, Pdf, Rect, Ref, Str, TextStr};

use crate::display::{
    DisplayList, Item, LineCap, LineJoin, MarkerItem, PathOp, StrokeItem, TextItem,
};
use crate::error::{Error, Result};
use crate::paint::Color;
use crate::text::{self, FontId};

/// The PDF of `list`; `info` entries go into the document information dictionary (batch
/// records its source hash there).
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// let doc = splinefig::render::pdf::pdf(&list, &[("Title", "run 7")])?;
/// assert!(doc.starts_with(b"%PDF-"));
/// assert!(doc.windows(5).any(|w| w == b"run 7"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn pdf(list: &DisplayList, info: &[(&str, &str)]) -> Result<Vec<u8>> {
    // The page is the size asked when it was asked in units (8 cm, not the 945 whole pixels
    // of 8 cm at 300 dpi); the pixels are scaled onto it, by less than half a pixel.
    let k = 72.0 / list.dpi;
    let (w_pt, h_pt) = match list.page {
        Some([w, h]) => (w * 72.0, h * 72.0),
        None => (f64::from(list.width) * k, f64::from(list.height) * k),
    };
    let (kx, ky) = (w_pt / f64::from(list.width), h_pt / f64::from(list.height));
    let mut next = Ref::new(1);
    let mut alloc = || next.bump();
    let catalog = alloc();
    let pages = alloc();
    let page = alloc();
    let content_id = alloc();
    let info_id = alloc();

    // Resources named in the content: alphas, marker symbols, fonts.
    let mut alphas: BTreeMap<(u8, u8), String> = BTreeMap::new();
    let mut symbols: Vec<(&MarkerItem, String, Ref)> = Vec::new();
    let mut fonts = Fonts::default();
    for item in &list.items {
        match item {
            Item::Markers(m) if !symbols.iter().any(|(s, _, _)| same_symbol(s, m)) => {
                let name = format!("M{}", symbols.len());
                symbols.push((m, name, alloc()));
            }
            Item::Text(t) => fonts.collect(t),
            _ => {}
        }
    }
    let content = page_content(list, &symbols, &mut fonts, &mut alphas, (kx, ky, h_pt));

    let mut pdf = Pdf::new();
    pdf.catalog(catalog).pages(pages);
    pdf.pages(pages).kids([page]).count(1);
    // Marker symbols: their own small content streams, drawn around the origin.
    let symbol_streams: Vec<_> = symbols
        .iter()
        .map(|(m, _, id)| {
            let (data, local) = symbol_content(m);
            (*id, m.size, data, local)
        })
        .collect();
    let alpha_ids: Vec<(String, (u8, u8), Ref)> = {
        let mut all: BTreeMap<(u8, u8), String> = alphas.clone();
        for (_, _, _, local) in &symbol_streams {
            for key in local.keys() {
                let n = all.len();
                all.entry(*key).or_insert_with(|| format!("A{n}"));
            }
        }
        all.into_iter()
            .map(|(key, name)| (name, key, alloc()))
            .collect()
    };
    let font_refs = fonts.write(&mut pdf, &mut alloc)?;

    {
        let mut p = pdf.page(page);
        p.media_box(Rect::new(0.0, 0.0, w_pt as f32, h_pt as f32));
        p.parent(pages);
        p.contents(content_id);
        let mut res = p.resources();
        if !alpha_ids.is_empty() {
            let mut g = res.ext_g_states();
            for (name, key, id) in &alpha_ids {
                if alphas.contains_key(key) {
                    g.pair(Name(name.as_bytes()), *id);
                }
            }
        }
        if !symbols.is_empty() {
            let mut x = res.x_objects();
            for (_, name, id) in &symbols {
                x.pair(Name(name.as_bytes()), *id);
            }
        }
        if !font_refs.is_empty() {
            let mut f = res.fonts();
            for (name, id) in &font_refs {
                f.pair(Name(name.as_bytes()), *id);
            }
        }
    }
    pdf.stream(content_id, &deflate(&content))
        .filter(Filter::FlateDecode);
    write_symbols(&mut pdf, &symbol_streams, &alpha_ids);
    for (_, (fill, stroke), id) in &alpha_ids {
        pdf.ext_graphics(*id)
            .non_stroking_alpha(f32::from(*fill) / 255.0)
            .stroking_alpha(f32::from(*stroke) / 255.0);
    }
    let mut d = pdf.document_info(info_id);
    let producer = format!("splinefig {}", env!("CARGO_PKG_VERSION"));
    d.producer(TextStr(&producer));
    for (key, value) in info {
        d.pair(Name(key.as_bytes()), TextStr(value));
    }
    drop(d);
    Ok(pdf.finish())
}

/// The page's content stream: the display list in paint order, scaled by `kx`, `ky` onto a
/// page `h_pt` points high; the alpha states it uses are added to `alphas`.
fn page_content(
    list: &DisplayList,
    symbols: &[(&MarkerItem, String, Ref)],
    fonts: &mut Fonts,
    alphas: &mut BTreeMap<(u8, u8), String>,
    (kx, ky, h_pt): (f64, f64, f64),
) -> Vec<u8> {
    let mut alpha = alpha_name;

    let mut c = Content::new();
    // Pixels, y down, to points, y up.
    c.transform([kx as f32, 0.0, 0.0, -ky as f32, 0.0, h_pt as f32]);
    if list.background.a > 0 {
        c.save_state();
        set_fill(&mut c, list.background, alphas, &mut alpha);
        c.rect(0.0, 0.0, list.width as f32, list.height as f32);
        c.fill_nonzero();
        c.restore_state();
    }
    let mut in_clip = false;
    let items = &list.items;
    let mut i = 0;
    while i < items.len() {
        let clipped = match &items[i] {
            Item::Stroke(s) => s.clipped,
            Item::Fill(f) => f.clipped,
            Item::Curve(c) => c.clipped,
            Item::Markers(m) => m.clipped,
            Item::Text(_) => false,
        } && list.clip.is_some();
        if clipped != in_clip {
            if clipped {
                let [l, t, r, b] = list.clip.unwrap_or([0.0; 4]);
                c.save_state();
                c.rect(l as f32, t as f32, (r - l) as f32, (b - t) as f32);
                c.clip_nonzero();
                c.end_path();
            } else {
                c.restore_state();
            }
            in_clip = clipped;
        }
        match &items[i] {
            Item::Curve(_) => {
                i = curve_run(&mut c, items, i, alphas);
                continue;
            }
            Item::Stroke(s) => stroke(&mut c, s, alphas, &mut alpha),
            Item::Fill(f) => {
                c.save_state();
                set_fill(&mut c, f.color, alphas, &mut alpha);
                path(&mut c, &f.path);
                c.fill_nonzero();
                c.restore_state();
            }
            Item::Markers(m) => {
                let name = symbols
                    .iter()
                    .find(|(s, _, _)| same_symbol(s, m))
                    .map_or("M0", |(_, n, _)| n.as_str());
                for p in &m.centres {
                    c.save_state();
                    c.transform([1.0, 0.0, 0.0, 1.0, p[0] as f32, p[1] as f32]);
                    c.x_object(Name(name.as_bytes()));
                    c.restore_state();
                }
            }
            Item::Text(t) => {
                c.save_state();
                set_fill(&mut c, t.color, alphas, &mut alpha);
                fonts.show(&mut c, t);
                c.restore_state();
            }
        }
        i += 1;
    }
    if in_clip {
        c.restore_state();
    }
    c.finish().to_vec()
}

/// The resource name of the graphics state with `fill` and `stroke` alpha in `map`,
/// added when new.
fn alpha_name(fill: u8, stroke: u8, map: &mut BTreeMap<(u8, u8), String>) -> String {
    let n = map.len();
    map.entry((fill, stroke))
        .or_insert_with(|| format!("A{n}"))
        .clone()
}

/// Strokes the run of curve items from `items[i]` that share its colour, width and clip
/// as one path (round caps and joins); returns the index after the run.
fn curve_run(
    c: &mut Content,
    items: &[Item],
    i: usize,
    alphas: &mut BTreeMap<(u8, u8), String>,
) -> usize {
    let (run, j) = crate::display::curve_run(items, i);
    let Some(&first) = run.first() else {
        return i + 1;
    };
    c.save_state();
    set_stroke(c, first.color, alphas, &mut alpha_name);
    c.set_line_width(first.width as f32);
    c.set_line_cap(LineCapStyle::RoundCap);
    c.set_line_join(LineJoinStyle::RoundJoin);
    let mut any = false;
    for cv in run {
        for (k, path) in cv.paths.iter().enumerate() {
            let Some(p0) = path.first() else { continue };
            c.move_to(r(p0[0]), r(p0[1]));
            if path.len() == 1 {
                c.line_to(r(p0[0]), r(p0[1]));
            }
            let mut last = (r(p0[0]), r(p0[1]));
            for q in &path[1..] {
                // Vertices that round to the same 0.01 px add nothing.
                let next = (r(q[0]), r(q[1]));
                if next != last {
                    c.line_to(next.0, next.1);
                    last = next;
                }
            }
            if cv.closed && k == 0 {
                c.close_path();
            }
            any = true;
        }
    }
    if any {
        c.stroke();
    }
    c.restore_state();
    j
}

/// A marker symbol's content stream (deflated), drawn around the origin, and the alpha
/// states it names.
fn symbol_content(m: &MarkerItem) -> (Vec<u8>, BTreeMap<(u8, u8), String>) {
    let mut s = Content::new();
    let mut local = BTreeMap::new();
    let a = &mut alpha_name;
    let d = m.symbol_path();
    if m.is_stroked() {
        set_stroke(&mut s, m.fill, &mut local, a);
        s.set_line_width(m.line_width() as f32);
        s.set_line_cap(LineCapStyle::RoundCap);
        path(&mut s, &d);
        s.stroke();
    } else {
        set_fill(&mut s, m.fill, &mut local, a);
        if let Some(o) = m.outline {
            set_stroke(&mut s, o, &mut local, a);
            s.set_line_width(m.outline_width() as f32);
            path(&mut s, &d);
            s.fill_nonzero_and_stroke();
        } else {
            path(&mut s, &d);
            s.fill_nonzero();
        }
    }
    (deflate(&s.finish()), local)
}

/// One marker symbol's data with its id, size and local alpha names.
type SymbolStream = (Ref, f64, Vec<u8>, BTreeMap<(u8, u8), String>);

/// Writes the marker symbols as form XObjects with their alpha states.
fn write_symbols(pdf: &mut Pdf, streams: &[SymbolStream], alpha_ids: &[(String, (u8, u8), Ref)]) {
    for (id, size, data, local) in streams {
        let r = (size / 2.0 + 2.0) as f32;
        let mut x = pdf.form_xobject(*id, data);
        x.filter(Filter::FlateDecode);
        x.bbox(Rect::new(-r, -r, r, r));
        if !local.is_empty() {
            let mut res = x.resources();
            let mut g = res.ext_g_states();
            for (_, key, id) in alpha_ids {
                if let Some(local_name) = local.get(key) {
                    g.pair(Name(local_name.as_bytes()), *id);
                }
            }
        }
    }
}

type AlphaFn<'a> = dyn FnMut(u8, u8, &mut BTreeMap<(u8, u8), String>) -> String + 'a;

fn set_fill(
    c: &mut Content,
    color: Color,
    alphas: &mut BTreeMap<(u8, u8), String>,
    alpha: &mut AlphaFn<'_>,
) {
    c.set_fill_rgb(unit(color.r), unit(color.g), unit(color.b));
    if color.a < 255 {
        let name = alpha(color.a, 255, alphas);
        c.set_parameters(Name(name.as_bytes()));
    }
}

fn set_stroke(
    c: &mut Content,
    color: Color,
    alphas: &mut BTreeMap<(u8, u8), String>,
    alpha: &mut AlphaFn<'_>,
) {
    c.set_stroke_rgb(unit(color.r), unit(color.g), unit(color.b));
    if color.a < 255 {
        let name = alpha(255, color.a, alphas);
        c.set_parameters(Name(name.as_bytes()));
    }
}

fn unit(v: u8) -> f32 {
    f32::from(v) / 255.0
}

fn stroke(
    c: &mut Content,
    s: &StrokeItem,
    alphas: &mut BTreeMap<(u8, u8), String>,
    alpha: &mut AlphaFn<'_>,
) {
    c.save_state();
    set_stroke(c, s.color, alphas, alpha);
    c.set_line_width(s.width as f32);
    c.set_line_cap(match s.cap {
        LineCap::Butt => LineCapStyle::ButtCap,
        LineCap::Round => LineCapStyle::RoundCap,
    });
    c.set_line_join(match s.join {
        LineJoin::Miter => LineJoinStyle::MiterJoin,
        LineJoin::Round => LineJoinStyle::RoundJoin,
    });
    if let Some(d) = &s.dash {
        c.set_dash_pattern(d.iter().map(|&v| v as f32), 0.0);
    }
    path(c, &s.path);
    c.stroke();
    c.restore_state();
}

fn path(c: &mut Content, ops: &[PathOp]) {
    let mut at = [0.0f64; 2];
    for op in ops {
        match *op {
            PathOp::Move(p) => {
                c.move_to(r(p[0]), r(p[1]));
                at = p;
            }
            PathOp::Line(p) => {
                c.line_to(r(p[0]), r(p[1]));
                at = p;
            }
            PathOp::Quad(q, p) => {
                // A quadratic is the cubic with controls 2/3 of the way to its control.
                let c1 = [
                    at[0] + 2.0 / 3.0 * (q[0] - at[0]),
                    at[1] + 2.0 / 3.0 * (q[1] - at[1]),
                ];
                let c2 = [
                    p[0] + 2.0 / 3.0 * (q[0] - p[0]),
                    p[1] + 2.0 / 3.0 * (q[1] - p[1]),
                ];
                c.cubic_to(r(c1[0]), r(c1[1]), r(c2[0]), r(c2[1]), r(p[0]), r(p[1]));
                at = p;
            }
            PathOp::Cubic(c1, c2, p) => {
                c.cubic_to(r(c1[0]), r(c1[1]), r(c2[0]), r(c2[1]), r(p[0]), r(p[1]));
                at = p;
            }
            PathOp::Close => {
                c.close_path();
            }
        }
    }
}

/// A coordinate to 0.01 px (what the file needs, in a third fewer digits).
fn r(v: f64) -> f32 {
    ((v * 100.0).round() / 100.0) as f32
}

fn same_symbol(a: &MarkerItem, b: &MarkerItem) -> bool {
    a.shape == b.shape
        && a.size.to_bits() == b.size.to_bits()
        && a.fill == b.fill
        && a.outline == b.outline
}

/// zlib-deflated bytes (FlateDecode): level 6 for ordinary streams, level 1 for the
/// megabytes of a dense figure (four times faster, files a quarter larger).
fn deflate(data: &[u8]) -> Vec<u8> {
    let level = if data.len() > 4 << 20 { 1 } else { 6 };
    miniz_oxide::deflate::compress_to_vec_zlib(data, level)
}

/// The fonts of the text items: which glyphs of each are used (and what characters they
/// show), remapped to the dense ids of the subset that is embedded.
#[derive(Default)]
struct Fonts {
    used: BTreeMap<FontId, Used>,
}

#[derive(Default)]
struct Used {
    glyphs: BTreeMap<u16, String>,
    remapper: Option<subsetter::GlyphRemapper>,
}

impl Fonts {
    fn collect(&mut self, t: &TextItem) {
        for g in &t.text.glyphs {
            let used = self.used.entry(g.font).or_default();
            used.glyphs.entry(g.id).or_insert_with(|| g.chars.clone());
        }
    }

    fn name(font: FontId) -> String {
        format!("F{}", font.0)
    }

    /// The subset's glyph id of `gid` (made on first use, in id order: deterministic).
    fn cid(&mut self, font: FontId, gid: u16) -> u16 {
        let used = self.used.entry(font).or_default();
        let remapper = used.remapper.get_or_insert_with(|| {
            let mut r = subsetter::GlyphRemapper::new();
            r.remap(0);
            let ids: BTreeSet<u16> = used.glyphs.keys().copied().collect();
            for id in ids {
                r.remap(id);
            }
            r
        });
        remapper.remap(gid)
    }

    /// Shows `t`: each glyph at its position, in the text space of its font and size.
    fn show(&mut self, c: &mut Content, t: &TextItem) {
        let (sin, cos) = t.angle.to_radians().sin_cos();
        c.begin_text();
        let mut current: Option<(FontId, u64)> = None;
        for g in &t.text.glyphs {
            if current != Some((g.font, g.size.to_bits())) {
                c.set_font(Name(Self::name(g.font).as_bytes()), g.size as f32);
                current = Some((g.font, g.size.to_bits()));
            }
            let (u, v) = (g.x, g.rise);
            let (x, y) = (
                t.origin[0] + u * cos + v * sin,
                t.origin[1] + u * sin - v * cos,
            );
            // The page's y runs down: text space flips it back up.
            c.set_text_matrix([
                cos as f32,
                sin as f32,
                sin as f32,
                -cos as f32,
                x as f32,
                y as f32,
            ]);
            let cid = self.cid(g.font, g.id);
            c.show(Str(&cid.to_be_bytes()));
        }
        c.end_text();
    }

    /// Writes each font (Type 0, CIDFontType2, descriptor, subset, ToUnicode); returns
    /// their resource names and ids.
    fn write(
        &mut self,
        pdf: &mut Pdf,
        alloc: &mut dyn FnMut() -> Ref,
    ) -> Result<Vec<(String, Ref)>> {
        let mut out = Vec::new();
        let ids: Vec<FontId> = self.used.keys().copied().collect();
        for font_id in ids {
            // Every glyph gets its subset id (in order) before the subset is made.
            let gids: Vec<u16> = self.used[&font_id].glyphs.keys().copied().collect();
            for gid in &gids {
                self.cid(font_id, *gid);
            }
            let used = &self.used[&font_id];
            let Some(remapper) = &used.remapper else {
                continue;
            };
            let data = text::font(font_id);
            let face = data.face().ok_or_else(|| {
                Error::InvalidOption(format!("font {} stopped parsing", data.postscript_name))
            })?;
            let subset = subsetter::subset(data.data, data.index, remapper).map_err(|e| {
                Error::InvalidOption(format!(
                    "cannot embed font {} in the PDF: {e:?}",
                    data.postscript_name
                ))
            })?;
            let upem = f64::from(face.units_per_em());
            let per_mille = |v: f64| (v * 1000.0 / upem) as f32;
            let (type0, cid_font, descriptor, file, cmap) =
                (alloc(), alloc(), alloc(), alloc(), alloc());
            // A subset tag from the glyphs kept: the same subset, the same name.
            let mut h: u32 = 0x811c_9dc5;
            for gid in &gids {
                for b in gid.to_be_bytes() {
                    h = (h ^ u32::from(b)).wrapping_mul(0x0100_0193);
                }
            }
            let tag: String = (0..6)
                .map(|i| char::from(b'A' + ((h >> (i * 5)) % 26) as u8))
                .collect();
            let base = format!("{tag}+{}", data.postscript_name);
            out.push((Self::name(font_id), type0));

            pdf.type0_font(type0)
                .base_font(Name(base.as_bytes()))
                .encoding_predefined(Name(b"Identity-H"))
                .descendant_font(cid_font)
                .to_unicode(cmap);
            let system = SystemInfo {
                registry: Str(b"Adobe"),
                ordering: Str(b"Identity"),
                supplement: 0,
            };
            // Widths by subset id.
            let mut widths: BTreeMap<u16, f32> = BTreeMap::new();
            for gid in remapper.remapped_gids() {
                let cid = remapper.get(gid).unwrap_or(0);
                let adv = face
                    .glyph_hor_advance(ttf_parser::GlyphId(gid))
                    .map_or(0.0, f64::from);
                widths.insert(cid, per_mille(adv));
            }
            {
                let mut cf = pdf.cid_font(cid_font);
                cf.subtype(CidFontType::Type2)
                    .base_font(Name(base.as_bytes()))
                    .system_info(system)
                    .font_descriptor(descriptor)
                    .default_width(0.0)
                    .cid_to_gid_map_predefined(Name(b"Identity"));
                let mut w = cf.widths();
                for (cid, width) in &widths {
                    w.consecutive(*cid, [*width]);
                }
            }
            let bbox = face.global_bounding_box();
            pdf.font_descriptor(descriptor)
                .name(Name(base.as_bytes()))
                .flags(FontFlags::SYMBOLIC)
                .bbox(Rect::new(
                    per_mille(f64::from(bbox.x_min)),
                    per_mille(f64::from(bbox.y_min)),
                    per_mille(f64::from(bbox.x_max)),
                    per_mille(f64::from(bbox.y_max)),
                ))
                .italic_angle(0.0)
                .ascent(per_mille(f64::from(face.ascender())))
                .descent(per_mille(f64::from(face.descender())))
                .cap_height(per_mille(f64::from(
                    face.capital_height().unwrap_or(face.ascender()),
                )))
                .stem_v(80.0)
                .font_file2(file);
            pdf.stream(file, &deflate(&subset))
                .filter(Filter::FlateDecode)
                .pair(Name(b"Length1"), subset.len() as i32);
            let mut unicode = UnicodeCmap::new(Name(b"Custom"), system);
            for (gid, chars) in &used.glyphs {
                if let Some(cid) = remapper.get(*gid)
                    && !chars.is_empty()
                {
                    unicode.pair_with_multiple(cid, chars.chars());
                }
            }
            let cmap_data = unicode.finish();
            pdf.cmap(cmap, &cmap_data);
        }
        Ok(out)
    }
}
