//! SVG files as pixels (the `vector-diff` feature): drawn by resvg with only the file's own
//! bytes (every external reference refused and noted) and within the drawing budget.

use std::path::Path;

use super::vector::{MAX_SVG_LAYER_PIXELS, MAX_SVG_TEXT, MAX_SVG_TEXT_RUN, bad};
use crate::error::{Error, Result};
use crate::image::Image;
use crate::util::limits::{MAX_PIXELS, MAX_SIDE};

/// The fonts an SVG's text is drawn with: the faces its own `@font-face` rules embed (as
/// base64 `data:` URIs; splinefig's `--svg-text text` writes them), matched by family and
/// italic or not, and the embedded DejaVu Sans and its oblique for everything else. No
/// system fonts: the same pixels on every machine.
struct SvgFonts {
    /// `(family, italic, font file)` of each `@font-face` rule that parsed.
    faces: Vec<(String, bool, std::sync::Arc<Vec<u8>>)>,
}

/// The key of DejaVu Sans; its oblique is 1, the SVG's own faces 2 and on.
const DEJAVU_KEY: u64 = 0;

impl SvgFonts {
    /// The `@font-face` rules of `svg` with a base64 data URI source. Others are skipped (no
    /// file or network is read) with a note in `notes`, and so are style sheets the SVG
    /// names by URL (`@import`, `<?xml-stylesheet?>`).
    fn of(svg: &str, notes: &mut Vec<String>) -> SvgFonts {
        for (key, what) in [
            ("@import", "style sheet"),
            ("<?xml-stylesheet", "style sheet"),
        ] {
            if let Some(at) = svg.find(key) {
                let rest = &svg[at..];
                let line: String = rest
                    .chars()
                    .take_while(|&c| c != ';' && c != '>' && c != '\n')
                    .collect();
                notes.push(format!(
                    "the external {what} of `{}` was not read (only the file's own content is compared)",
                    crate::util::escape::shorten(line.trim(), 100)
                ));
            }
        }
        use base64::Engine as _;
        let mut faces = Vec::new();
        let mut rest = svg;
        while let Some(at) = rest.find("@font-face") {
            rest = &rest[at + "@font-face".len()..];
            let Some(end) = rest.find('}') else { break };
            let rule = &rest[..end];
            rest = &rest[end..];
            let value = |name: &str| -> Option<&str> {
                let v = &rule[rule.find(name)? + name.len()..];
                Some(v[..v.find(';').unwrap_or(v.len())].trim())
            };
            let Some(family) = value("font-family:") else {
                continue;
            };
            let family = family.trim_matches(|c| c == '"' || c == '\'');
            let italic = value("font-style:").is_some_and(|v| v != "normal");
            let Some(data) = rule
                .find("base64,")
                .map(|i| &rule[i + "base64,".len()..])
                .and_then(|d| d.split(')').next())
            else {
                if let Some(url) = value("src:") {
                    notes.push(format!(
                        "the external font `{}` of font family {} was not read (only the file's own content is compared)",
                        crate::util::escape::shorten(url, 100),
                        crate::util::escape::shorten(family, 60)
                    ));
                }
                continue;
            };
            let Ok(bytes) = base64::engine::general_purpose::STANDARD.decode(data.trim()) else {
                continue;
            };
            if ttf_parser::Face::parse(&bytes, 0).is_ok() {
                faces.push((family.to_string(), italic, std::sync::Arc::new(bytes)));
            }
        }
        SvgFonts { faces }
    }
}

impl resvg::usvg::FontResolver for SvgFonts {
    fn select_font(&self, font: &resvg::usvg::Font) -> Option<resvg::usvg::FontKey> {
        let italic = font.style() != resvg::usvg::FontStyle::Normal;
        for family in font.families() {
            if let resvg::usvg::FontFamily::Named(name) = family
                && let Some(i) = self
                    .faces
                    .iter()
                    .position(|(f, it, _)| f == name && *it == italic)
            {
                return Some(resvg::usvg::FontKey(2 + i as u64));
            }
        }
        Some(resvg::usvg::FontKey(DEJAVU_KEY + u64::from(italic)))
    }
    fn select_fallback(
        &self,
        c: char,
        font: &resvg::usvg::Font,
        used: &[resvg::usvg::FontKey],
    ) -> Option<resvg::usvg::FontKey> {
        // A character the SVG's own face lacks: DejaVu Sans (or its oblique), once.
        let italic = font.style() != resvg::usvg::FontStyle::Normal;
        let key = resvg::usvg::FontKey(DEJAVU_KEY + u64::from(italic));
        let data = if italic {
            crate::text::DEJAVU_OBLIQUE
        } else {
            crate::text::DEJAVU
        };
        let has = ttf_parser::Face::parse(data, 0).is_ok_and(|f| f.glyph_index(c).is_some());
        (has && !used.contains(&key)).then_some(key)
    }
    fn load(&self, key: resvg::usvg::FontKey) -> Option<resvg::usvg::FontData> {
        match key.0 {
            0 => Some(resvg::usvg::FontData::new(crate::text::DEJAVU, 0)),
            1 => Some(resvg::usvg::FontData::new(crate::text::DEJAVU_OBLIQUE, 0)),
            i => {
                let bytes = self.faces.get(usize::try_from(i - 2).ok()?)?.2.clone();
                Some(resvg::usvg::FontData::new(ArcBytes(bytes), 0))
            }
        }
    }
}

/// A shared font file as the `AsRef<[u8]>` that usvg keeps.
struct ArcBytes(std::sync::Arc<Vec<u8>>);

impl AsRef<[u8]> for ArcBytes {
    fn as_ref(&self) -> &[u8] {
        &self.0
    }
}

/// The SVG `bytes` drawn at their own size (text set in the faces its `@font-face` rules
/// embed, else in the embedded DejaVu Sans, the figures' font), within the image size
/// limits and the drawing budget ([`rasterize_svg_noted`]).
///
/// ```
/// use splinefig::diff::vector::rasterize_svg;
/// let svg = splinefig::Figure::new().size("64x48").curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).render_svg()?;
/// let image = rasterize_svg(&svg, std::path::Path::new("fig.svg"))?;
/// assert_eq!((image.width, image.height), (64, 48));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize_svg(bytes: &[u8], path: &Path) -> Result<Image> {
    rasterize_svg_noted(bytes, path).map(|(image, _)| image)
}

/// [`rasterize_svg`], with the notes of what was left out: every external reference the
/// file makes (an `<image>` or `feImage` naming a file or URL, a font or style sheet by
/// URL) is refused, never read, and named in a note. Only the SVG's own bytes are drawn
/// (`data:` URIs inside it included).
///
/// # Errors
/// [`Error::Parse`] for a file that is not SVG; [`Error::LimitExceeded`] naming the file for
/// a canvas beyond the image limits, text beyond [`MAX_SVG_TEXT`] or [`MAX_SVG_TEXT_RUN`]
/// characters, or layers and filter regions beyond [`MAX_SVG_LAYER_PIXELS`] (measured
/// before any layer is drawn).
///
/// ```
/// use splinefig::diff::vector::rasterize_svg_noted;
/// let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><image href="/etc/passwd" width="4" height="4"/></svg>"#;
/// let (image, notes) = rasterize_svg_noted(svg, std::path::Path::new("a.svg"))?;
/// assert_eq!(image.width, 4);
/// assert!(notes[0].contains("/etc/passwd"));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn rasterize_svg_noted(bytes: &[u8], path: &Path) -> Result<(Image, Vec<String>)> {
    let limit = |what: String| Error::LimitExceeded(format!("{}: {what}", path.display()));
    let text = std::str::from_utf8(bytes).map_err(|_| {
        bad(
            path,
            "not an SVG this tool can read (not UTF-8 text)".into(),
        )
    })?;
    let xml = roxmltree::Document::parse_with_options(
        text,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..roxmltree::ParsingOptions::default()
        },
    )
    .map_err(|e| bad(path, format!("not an SVG this tool can read ({e})")))?;
    check_text(&xml).map_err(limit)?;
    let mut notes: Vec<String> = Vec::new();
    let fonts = SvgFonts::of(text, &mut notes);
    let refused = std::sync::Mutex::new(Vec::<String>::new());
    let options = resvg::usvg::Options {
        font_family: "DejaVu Sans".into(),
        // Relative references resolve nowhere: they are refused below in any case.
        resources_dir: None,
        ..resvg::usvg::Options::default()
    };
    let resolvers = resvg::usvg::Resolvers {
        font: &fonts,
        image_href: resvg::usvg::ImageHrefResolver {
            resolve_data: resvg::usvg::ImageHrefResolver::default_data_resolver(),
            resolve_string: Box::new(|href, _, _| {
                if let Ok(mut r) = refused.lock() {
                    r.push(href.to_string());
                }
                None
            }),
        },
    };
    let tree = resvg::usvg::Tree::from_xmltree(&xml, &options, &resolvers)
        .map_err(|e| bad(path, format!("not an SVG this tool can read ({e})")))?;
    drop(resolvers);
    let mut hrefs = refused.into_inner().unwrap_or_default();
    hrefs.sort();
    hrefs.dedup();
    notes.extend(hrefs.iter().map(|h| {
        format!(
            "the external image `{}` was not read (only the file's own content is compared)",
            crate::util::escape::shorten(h, 100)
        )
    }));
    let notes: Vec<String> = notes
        .into_iter()
        .map(|n| format!("{}: {n}", path.display()))
        .collect();
    let size = tree.size().to_int_size();
    let (w, h) = (size.width(), size.height());
    if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(limit(format!(
            "an SVG of {w}x{h} pixels is beyond the limits ({MAX_SIDE} a side, {MAX_PIXELS} in all)"
        )));
    }
    let layers = layer_pixels(tree.root(), (w as f32, h as f32));
    if layers > MAX_SVG_LAYER_PIXELS {
        return Err(limit(format!(
            "drawing this SVG takes {layers} pixels of layers and filter regions, beyond the limit of {MAX_SVG_LAYER_PIXELS}"
        )));
    }
    let mut pixmap =
        tiny_skia::Pixmap::new(w, h).ok_or_else(|| limit(format!("no memory for {w}x{h}")))?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let mut data = Vec::with_capacity(pixmap.data().len());
    for p in pixmap.pixels() {
        let c = p.demultiply();
        data.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    let image = Image {
        width: w,
        height: h,
        data: data.into(),
    };
    Ok((image, notes))
}

/// Refuses text beyond [`MAX_SVG_TEXT`] characters in all or [`MAX_SVG_TEXT_RUN`] in one
/// `<text>` element, before it is laid out.
fn check_text(xml: &roxmltree::Document) -> std::result::Result<(), String> {
    let mut total = 0usize;
    for text in xml.descendants().filter(|n| n.has_tag_name("text")) {
        let run: usize = text
            .descendants()
            .filter_map(|n| n.text().filter(|_| n.is_text()))
            .map(|t| t.chars().count())
            .sum();
        if run > MAX_SVG_TEXT_RUN {
            return Err(format!(
                "a <text> element of {run} characters (line {}) is beyond the limit of {MAX_SVG_TEXT_RUN}",
                xml.text_pos_at(text.range().start).row
            ));
        }
        total += run;
        if total > MAX_SVG_TEXT {
            return Err(format!(
                "more than {MAX_SVG_TEXT} characters of text, beyond the limit"
            ));
        }
    }
    Ok(())
}

/// The pixels resvg takes for the layers of the groups under `root` on a canvas of `canvas`
/// pixels: a group drawn on a layer of its own (opacity, clip, mask, filter) takes its
/// bounding box within the canvas, or, with filters, within the region resvg allows them
/// (from twice the canvas before it to three times after), once for the layer and once
/// per filter primitive. Clip paths, masks, patterns and nested SVG images are counted as
/// groups of their own.
fn layer_pixels(root: &resvg::usvg::Group, canvas: (f32, f32)) -> u64 {
    use resvg::usvg::Node;
    let (w, h) = canvas;
    let area = |r: resvg::usvg::NonZeroRect, (x0, y0, x1, y1): (f32, f32, f32, f32)| -> u64 {
        let dx = (r.right().min(x1) - r.left().max(x0)).max(0.0).ceil();
        let dy = (r.bottom().min(y1) - r.top().max(y0)).max(0.0).ceil();
        // f32 to u64 saturates; clamped sides keep the product small.
        (dx as u64).saturating_mul(dy as u64)
    };
    let mut total = 0u64;
    let mut stack: Vec<&resvg::usvg::Group> = vec![root];
    while let Some(g) = stack.pop() {
        if g.should_isolate()
            && let Some(r) = g.abs_layer_bounding_box()
        {
            let primitives: u64 = g.filters().iter().map(|f| f.nodes().len() as u64).sum();
            let pixels = if g.filters().is_empty() {
                area(r, (0.0, 0.0, w, h))
            } else {
                area(r, (-2.0 * w, -2.0 * h, 3.0 * w, 3.0 * h))
            };
            total = total.saturating_add(pixels.saturating_mul(1 + primitives));
        }
        for node in g.children() {
            match node {
                Node::Group(child) => stack.push(child),
                Node::Text(t) => stack.push(t.flattened()),
                Node::Image(i) => {
                    if let resvg::usvg::ImageKind::SVG(tree) = i.kind() {
                        total = total.saturating_add(layer_pixels(tree.root(), canvas));
                    }
                }
                Node::Path(_) => {}
            }
            node.subroots(|sub| total = total.saturating_add(layer_pixels(sub, canvas)));
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_svg_is_drawn_at_its_size_in_straight_rgba() {
        let svg = br##"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="2"><rect width="2" height="2" fill="#ff0000" fill-opacity="0.5"/></svg>"##;
        let img = rasterize_svg(svg, Path::new("t.svg")).unwrap();
        assert_eq!((img.width, img.height), (4, 2));
        assert_eq!(img.pixel(0, 0), [255, 0, 0, 128]);
        assert_eq!(img.pixel(3, 1), [0, 0, 0, 0]);
        assert!(rasterize_svg(b"not svg", Path::new("t.svg")).is_err());
    }
}
