//! The raster backend: a [`DisplayList`] drawn into an RGBA image. The only module that
//! imports tiny-skia.
//!
//! Curves go through our own coverage rasteriser (`coverage`; tiny-skia's stroker only
//! for strokes wider than its limit), markers are stamped from sub-pixel sprites
//! (`sprite`), and every other path (axes, grid, overlays, text outlines, the legend) is
//! tiny-skia's. Everything arrives in device pixels (f64) and is converted to f32 only
//! here, with an identity transform; drawing never panics (paths tiny-skia refuses are
//! skipped).

mod bands;
mod blend;
mod coverage;
mod marker;
mod span;
mod sprite;

use tiny_skia::{
    FillRule, LineCap as SkCap, LineJoin as SkJoin, Mask, Paint, Path, PathBuilder, PixmapMut,
    Rect, Stroke, StrokeDash, Transform,
};

use crate::display::{
    CurveItem, DisplayList, Item, LineCap, LineJoin, MarkerItem, PathOp, StrokeItem, TextItem,
};
use crate::error::{Error, Result};
use crate::image::{Image, Pixels};
use crate::paint::Color;
use crate::text;
use crate::util::timing::Timings;

/// Vertices per stroked chunk of a long opaque curve (tiny-skia's stroker).
const STROKE_CHUNK: usize = 512;

/// Draws `list` into an image, adding the time of strokes, markers and text to `timings`.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let file = parse_points(b"# name: run 7\n0 0\n1 1\n2 0\n3 1\n", "run.dat", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { axes: true, legend: true, ..Default::default() };
/// # let scene = build_figure(&fitted, &style, None)?;
/// # let list = splinefig::display::display_list(&scene, &style)?;
/// use splinefig::util::timing::Timings;
/// let image = splinefig::render::raster::draw(&list, &mut Timings::default())?;
/// assert_eq!(image, splinefig::render::render(&list, None)?);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn draw(list: &DisplayList, timings: &mut Timings) -> Result<Image> {
    draw_with_threads(list, None, timings)
}

/// [`draw`] on `threads` threads: `None` for every thread of rayon's global pool (one
/// inside a pool's worker, such as a batch's, whose figures already keep every core busy).
///
/// Curves and markers are drawn in bands of rows dealt out to the threads, each drawing
/// every item into its own rows, so the image is the same, byte for byte, whatever the
/// number of threads. Curves of fewer than [`PARALLEL_VERTICES`] vertices and runs of fewer
/// than [`PARALLEL_MARKERS`] markers are drawn on one thread (the hand-over costs more than
/// it saves). Everything else (axes, text, legend) is drawn on the calling thread.
///
/// ```
/// # use splinefig::{FitOptions, Style, parse_points, fit::fit_point_file, scene::build_figure};
/// # let mut csv = String::from("x,y\n");
/// # for i in 0..3000 { let t = i as f64 * 0.01; csv.push_str(&format!("{},{}\n", t.cos() * t, t.sin() * t)); }
/// # let file = parse_points(csv.as_bytes(), "spiral.csv", &Default::default())?;
/// # let fitted = fit_point_file(&file, FitOptions::default())?;
/// # let style = Style { marker: splinefig::style::MarkerShape::Circle, ..Default::default() };
/// # let list = splinefig::display::display_list(&build_figure(&fitted, &style, None)?, &style)?;
/// use splinefig::{render::raster::draw_with_threads, util::timing::Timings};
/// let one = draw_with_threads(&list, Some(1), &mut Timings::default())?;
/// let three = draw_with_threads(&list, Some(3), &mut Timings::default())?;
/// assert_eq!(one, three);
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn draw_with_threads(
    list: &DisplayList,
    threads: Option<usize>,
    timings: &mut Timings,
) -> Result<Image> {
    let workers = bands::workers(threads);
    let mut clock = std::time::Instant::now();
    // The background, premultiplied, written once while allocating (no clear-then-fill).
    let bg = list.background;
    let premultiplied = tiny_skia::ColorU8::from_rgba(bg.r, bg.g, bg.b, bg.a).premultiply();
    let pixel = [
        premultiplied.red(),
        premultiplied.green(),
        premultiplied.blue(),
        premultiplied.alpha(),
    ];
    let no_memory = || {
        Error::LimitExceeded(format!(
            "not enough memory for a {}x{} image",
            list.width, list.height
        ))
    };
    let bytes = 4 * list.width as usize * list.height as usize;
    // Taken fallibly: a big image on a small machine is an error, not an abort.
    let mut pixels = Pixels::filled(bytes, pixel).ok_or_else(no_memory)?;
    let mut pixmap =
        PixmapMut::from_bytes(&mut pixels, list.width, list.height).ok_or_else(no_memory)?;
    timings.canvas += Timings::lap(&mut clock);

    let mask = clip_mask(list)?;
    let mask_for = |clipped: bool| if clipped { mask.as_ref() } else { None };

    let mut canvases = Canvases::default();
    let items = &list.items;
    let mut i = 0;
    while i < items.len() {
        match &items[i] {
            Item::Curve(_) => {
                i = draw_curve_run(&mut pixmap, list, i, &mut canvases, workers, mask.as_ref());
                timings.stroke += Timings::lap(&mut clock);
            }
            Item::Markers(_) => {
                let mut j = i;
                let mut run: Vec<&MarkerItem> = Vec::new();
                while let Some(Item::Markers(m)) = items.get(j) {
                    run.push(m);
                    j += 1;
                }
                let count: usize = run.iter().map(|m| m.centres.len()).sum();
                let size = run.iter().map(|m| m.size).fold(0.0, f64::max);
                let front_to_back = count >= 256
                    && size <= 56.0
                    && marker_overdraw(&run, list.width, list.height, size) >= HEAVY_OVERDRAW;
                let workers = if count >= PARALLEL_MARKERS {
                    workers
                } else {
                    1
                };
                draw_markers(&mut pixmap, &run, mask.as_ref(), front_to_back, workers);
                timings.markers += Timings::lap(&mut clock);
                i = j;
            }
            Item::Stroke(st) => {
                stroke_item(&mut pixmap, st, mask_for(st.clipped));
                timings.stroke += Timings::lap(&mut clock);
                i += 1;
            }
            Item::Fill(f) => {
                if let Some(path) = sk_path(&f.path) {
                    pixmap.fill_path(
                        &path,
                        &paint(f.color),
                        FillRule::Winding,
                        Transform::identity(),
                        mask_for(f.clipped),
                    );
                }
                timings.text += Timings::lap(&mut clock);
                i += 1;
            }
            Item::Text(t) => {
                draw_text(&mut pixmap, t);
                timings.text += Timings::lap(&mut clock);
                i += 1;
            }
        }
    }

    // Source-over onto an opaque background keeps every pixel opaque, and opaque
    // premultiplied pixels are already straight: no pass needed.
    if bg.a != 255 {
        demultiply(pixmap.data_mut());
    }
    timings.text += Timings::lap(&mut clock);
    Ok(Image {
        width: list.width,
        height: list.height,
        data: pixels,
    })
}

/// The clip mask of the plot rectangle, when the list has one.
fn clip_mask(list: &DisplayList) -> Result<Option<Mask>> {
    let Some(clip) = list.clip else {
        return Ok(None);
    };
    let [l, t, r, b] = clip.map(|v| v as f32);
    let mut mask = Mask::new(list.width, list.height)
        .ok_or_else(|| Error::InvalidOption("cannot allocate the clip mask".into()))?;
    if let Some(rect) = Rect::from_ltrb(l, t, r, b) {
        mask.fill_path(
            &PathBuilder::from_rect(rect),
            FillRule::Winding,
            false,
            Transform::identity(),
        );
    }
    Ok(Some(mask))
}

/// Curves of fewer vertices than this are drawn on one thread.
pub const PARALLEL_VERTICES: usize = 2048;
/// Runs of fewer markers than this are drawn on one thread.
pub const PARALLEL_MARKERS: usize = 512;

/// The coverage canvases of a figure, kept from curve to curve (their tiles are reused):
/// one of the whole image, and one per worker for curves drawn in bands.
#[derive(Default)]
struct Canvases {
    whole: Option<coverage::MaskCanvas>,
    banded: Vec<coverage::MaskCanvas>,
}

impl Canvases {
    /// The canvases for `workers` workers (one of the whole image for one).
    fn get(&mut self, workers: usize, width: u32, height: u32) -> &mut [coverage::MaskCanvas] {
        if workers == 1 {
            let whole = self.whole.get_or_insert_with(|| {
                coverage::MaskCanvas::with_share(width, height, bands::Share::ALL)
            });
            return std::slice::from_mut(whole);
        }
        if self.banded.len() != workers {
            self.banded = (0..workers)
                .map(|index| {
                    coverage::MaskCanvas::with_share(
                        width,
                        height,
                        bands::Share::new(workers, index),
                    )
                })
                .collect();
        }
        &mut self.banded
    }
}

/// Draws the run of curve items from `list.items[i]` of one colour, width and clip (the
/// pieces of a series) as one union, composited once: by our coverage rasteriser up to
/// its largest radius (in bands on `workers` threads when the run is long enough), else
/// by tiny-skia. Returns the index after the run.
fn draw_curve_run(
    pixmap: &mut PixmapMut<'_>,
    list: &DisplayList,
    i: usize,
    canvases: &mut Canvases,
    workers: usize,
    mask: Option<&Mask>,
) -> usize {
    use rayon::prelude::*;
    let items = &list.items;
    let (run, j) = crate::display::curve_run(items, i);
    let Some(&first) = run.first() else {
        return i + 1;
    };
    let radius = first.width / 2.0;
    if radius <= coverage::MAX_RADIUS {
        let vertices: usize = run.iter().flat_map(|c| &c.paths).map(Vec::len).sum();
        let workers = if vertices >= PARALLEL_VERTICES {
            workers
        } else {
            1
        };
        let clip = if first.clipped { list.clip } else { None };
        let canvases = canvases.get(workers, list.width, list.height);
        let mut bands = bands::Bands::split(pixmap.data_mut(), list.width as usize, workers);
        let work = |(canvas, band): (&mut coverage::MaskCanvas, &mut bands::Bands<'_>)| {
            for c in &run {
                for (k, path) in c.paths.iter().enumerate() {
                    canvas.stroke(path, radius, c.closed && k == 0);
                }
            }
            canvas.composite(band, first.color, clip);
        };
        if workers == 1 {
            canvases.iter_mut().zip(bands.iter_mut()).for_each(work);
        } else {
            canvases
                .par_iter_mut()
                .zip(bands.par_iter_mut())
                .for_each(work);
        }
    } else {
        for c in &run {
            stroke_with_tiny_skia(pixmap, c, if c.clipped { mask } else { None });
        }
    }
    j
}

/// A display-list path as a tiny-skia path (`None` when tiny-skia refuses it: empty or
/// not finite).
fn sk_path(ops: &[PathOp]) -> Option<Path> {
    let mut pb = PathBuilder::new();
    let f = |p: [f64; 2]| (p[0] as f32, p[1] as f32);
    for op in ops {
        match *op {
            PathOp::Move(p) => {
                let (x, y) = f(p);
                pb.move_to(x, y)
            }
            PathOp::Line(p) => {
                let (x, y) = f(p);
                pb.line_to(x, y)
            }
            PathOp::Quad(c, p) => {
                let ((a, b), (x, y)) = (f(c), f(p));
                pb.quad_to(a, b, x, y)
            }
            PathOp::Cubic(c1, c2, p) => {
                let ((a, b), (c, d), (x, y)) = (f(c1), f(c2), f(p));
                pb.cubic_to(a, b, c, d, x, y)
            }
            PathOp::Close => pb.close(),
        }
    }
    pb.finish()
}

fn stroke_item(pixmap: &mut PixmapMut<'_>, st: &StrokeItem, mask: Option<&Mask>) {
    let Some(path) = sk_path(&st.path) else {
        return;
    };
    let stroke = Stroke {
        width: st.width as f32,
        line_cap: match st.cap {
            LineCap::Butt => SkCap::Butt,
            LineCap::Round => SkCap::Round,
        },
        line_join: match st.join {
            LineJoin::Miter => SkJoin::Miter,
            LineJoin::Round => SkJoin::Round,
        },
        dash: st
            .dash
            .as_ref()
            .and_then(|d| StrokeDash::new(d.iter().map(|&v| v as f32).collect(), 0.0)),
        ..Stroke::default()
    };
    pixmap.stroke_path(
        &path,
        &paint(st.color),
        &stroke,
        Transform::identity(),
        mask,
    );
}

fn draw_text(pixmap: &mut PixmapMut<'_>, t: &TextItem) {
    let mut ops = Vec::new();
    for g in &t.text.glyphs {
        text::glyph_outline(g, t.origin, t.angle, &mut ops);
    }
    if let Some(path) = sk_path(&ops) {
        pixmap.fill_path(
            &path,
            &paint(t.color),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
}

/// The markers of `run` over `pixmap`. Back to front, each sprite straight onto the
/// image; or, when `front_to_back` (heavy overdraw: markers covering the same place many
/// times), front to back into a layer that skips what it has already made opaque, then the
/// layer over the image. The two give the same picture (source-over is associative) up to
/// 8-bit rounding: a level or two for opaque markers, a few where many translucent ones
/// stack (each blend rounds once).
///
/// In bands on `workers` threads, unless a marker is too big for a sprite (then on this
/// one, in order).
fn draw_markers(
    pixmap: &mut PixmapMut<'_>,
    run: &[&MarkerItem],
    mask: Option<&Mask>,
    front_to_back: bool,
    workers: usize,
) {
    use rayon::prelude::*;
    let key_of = |m: &MarkerItem| sprite::MarkerKey {
        shape: m.shape,
        size: m.size.to_bits(),
        fill: m.fill,
        outline: m.outline,
    };
    let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
    if !run.iter().all(|m| sprite::has_sprite(key_of(m))) {
        // Big markers (rare: they must fit the image) are paths, drawn in order with the
        // others, all on this thread.
        let mut sprites = sprite::SpriteCache::default();
        for m in run {
            let key = key_of(m);
            let mask = mask.filter(|_| m.clipped);
            for p in &m.centres {
                if sprite::has_sprite(key) {
                    let mut whole = bands::Bands::split(pixmap.data_mut(), w, 1);
                    let mask = mask.map(|m| m.data());
                    sprites.draw(&mut whole[0], (w, h), key, p[0], p[1], mask);
                } else {
                    sprite::draw_big(pixmap, key, p[0], p[1], mask);
                }
            }
        }
        return;
    }
    let mut bands = bands::Bands::split(pixmap.data_mut(), w, workers);
    let work = |band: &mut bands::Bands<'_>| {
        let mut sprites = sprite::SpriteCache::default();
        if front_to_back {
            let mut cells = sprite::Cells::new(w, h);
            let mut layer = sprite::TileLayer::new(w, h, band.share());
            let share = band.share();
            for m in run.iter().rev() {
                let key = key_of(m);
                let mask_data = mask.filter(|_| m.clipped).map(|m| m.data());
                // Markers wholly in other workers' rows are passed over before they
                // are placed.
                let reach = sprite::row_reach(m.size);
                for p in m.centres.iter().rev() {
                    if share.owns_any(p[1] - reach, p[1] + reach) {
                        sprites.draw_under(&mut layer, &mut cells, key, p[0], p[1], mask_data);
                    }
                }
            }
            layer.composite_over(band);
        } else {
            for m in run {
                let key = key_of(m);
                let mask = mask.filter(|_| m.clipped).map(|m| m.data());
                for p in &m.centres {
                    sprites.draw(band, (w, h), key, p[0], p[1], mask);
                }
            }
        }
    };
    if workers == 1 {
        bands.iter_mut().for_each(work);
    } else {
        bands.par_iter_mut().for_each(work);
    }
}

/// Markers per occupied cell (cells of the marker's size) above which drawing them front
/// to back pays. Measured on random walks of 3 000 to 1 000 000 points (12 px markers):
/// back to front was faster up to an overdraw of 6.4 (10 000 points: 4.2 against 5.2 ms),
/// front to back from 19 (30 000 points: 7.6 against 11.7 ms; 1 000 000: 87 against 323).
const HEAVY_OVERDRAW: f64 = 8.0;

/// How many times, on average, the markers of `run` land on the same place: markers per
/// occupied cell of a grid whose cells are the marker's size.
fn marker_overdraw(run: &[&MarkerItem], width: u32, height: u32, size: f64) -> f64 {
    let cell = size.max(1.0);
    let cols = (f64::from(width) / cell).ceil() as usize + 1;
    let rows = (f64::from(height) / cell).ceil() as usize + 1;
    let mut seen = vec![0u64; (cols * rows).div_ceil(64)];
    let (mut count, mut occupied) = (0usize, 0usize);
    for p in run.iter().flat_map(|m| &m.centres) {
        let (cx, cy) = ((p[0] / cell).floor(), (p[1] / cell).floor());
        if !(cx >= 0.0 && cy >= 0.0 && (cx as usize) < cols && (cy as usize) < rows) {
            continue;
        }
        let i = cy as usize * cols + cx as usize;
        count += 1;
        if seen[i / 64] & (1 << (i % 64)) == 0 {
            seen[i / 64] |= 1 << (i % 64);
            occupied += 1;
        }
    }
    count as f64 / occupied.max(1) as f64
}

/// Thick strokes (beyond the coverage rasteriser's half-width): tiny-skia's stroker.
fn stroke_with_tiny_skia(pixmap: &mut PixmapMut<'_>, c: &CurveItem, mask: Option<&Mask>) {
    let stroke = Stroke {
        width: c.width as f32,
        line_cap: SkCap::Round,
        line_join: SkJoin::Round,
        ..Stroke::default()
    };
    let paint = paint(c.color);
    // tiny-skia sorts all edges of a path, so a path of millions of vertices costs
    // O(E log E) and much memory: opaque curves are stroked in overlapping chunks,
    // which covers the same pixels (only anti-aliased edge pixels at a seam can
    // differ by a level). Translucent curves are stroked whole, so no seam shows.
    let chunk = if c.color.a == 255 {
        STROKE_CHUNK
    } else {
        usize::MAX
    };
    for (k, path) in c.paths.iter().enumerate() {
        let whole_loop = c.closed && k == 0 && path.len() <= chunk;
        let mut start = 0;
        while start + 1 < path.len() || (start == 0 && path.len() == 1) {
            let end = start.saturating_add(chunk).min(path.len() - 1);
            let mut pb = PathBuilder::new();
            pb.move_to(path[start][0] as f32, path[start][1] as f32);
            for p in &path[start + 1..=end] {
                pb.line_to(p[0] as f32, p[1] as f32);
            }
            if whole_loop {
                pb.close();
            }
            if let Some(path) = pb.finish() {
                pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), mask);
            }
            if end <= start {
                break;
            }
            start = end;
        }
    }
}

/// Premultiplied to straight alpha in place; opaque and empty pixels, the most common,
/// take no division.
fn demultiply(data: &mut [u8]) {
    for px in data.chunks_exact_mut(4) {
        let a = u32::from(px[3]);
        match a {
            255 => {}
            0 => px[..3].fill(0),
            _ => {
                for c in &mut px[..3] {
                    *c = ((u32::from(*c) * 255 + a / 2) / a).min(255) as u8;
                }
            }
        }
    }
}

fn paint(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.r, c.g, c.b, c.a);
    p.anti_alias = true;
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::display::display_list;
    use crate::fit::fit_point_file;
    use crate::scene::build_figure;
    use crate::style::{Color, Style};
    use crate::{FitOptions, ReadOptions, parse_points};

    /// A dense cloud: 3 000 points on a small spiral, so that markers land on one another.
    fn dense_list(style: &Style) -> DisplayList {
        let mut csv = String::from("x,y\n");
        for i in 0..3000 {
            let t = i as f64 * 0.05;
            csv.push_str(&format!(
                "{},{}\n",
                t.cos() * (1.0 + 0.01 * t),
                t.sin() * (1.0 + 0.01 * t)
            ));
        }
        let points = parse_points(csv.as_bytes(), "dense.csv", &ReadOptions::default()).unwrap();
        let fitted = fit_point_file(&points, FitOptions::default()).unwrap();
        display_list(&build_figure(&fitted, style, None).unwrap(), style).unwrap()
    }

    fn markers_only(list: &DisplayList, front_to_back: bool) -> Vec<u8> {
        let run: Vec<&MarkerItem> = list
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Markers(m) => Some(m),
                _ => None,
            })
            .collect();
        let mut bytes = vec![255u8; 4 * list.width as usize * list.height as usize];
        let mut pixmap = PixmapMut::from_bytes(&mut bytes, list.width, list.height).unwrap();
        draw_markers(&mut pixmap, &run, None, front_to_back, 1);
        bytes
    }

    #[test]
    fn both_marker_orders_paint_the_same_picture() {
        for fill in [
            None,
            Some(Color {
                r: 200,
                g: 30,
                b: 60,
                a: 128,
            }),
        ] {
            let style = Style {
                marker_color: fill,
                marker: crate::style::MarkerShape::Circle,
                view: crate::view::ViewOptions {
                    width: 300,
                    height: 240,
                    ..Default::default()
                },
                ..Style::default()
            };
            let list = dense_list(&style);
            let run: Vec<&MarkerItem> = list
                .items
                .iter()
                .filter_map(|i| match i {
                    Item::Markers(m) => Some(m),
                    _ => None,
                })
                .collect();
            assert!(
                marker_overdraw(&run, list.width, list.height, style.marker_size) >= HEAVY_OVERDRAW
            );
            let back = markers_only(&list, false);
            let front = markers_only(&list, true);
            let worst = back
                .iter()
                .zip(&front)
                .map(|(a, b)| a.abs_diff(*b))
                .max()
                .unwrap();
            // Opaque markers round only at their edges; translucent ones stacked many deep
            // round once per layer, in a different order.
            let bound = if fill.is_some() { 6 } else { 2 };
            assert!(
                worst <= bound,
                "{fill:?}: the orders differ by {worst} levels"
            );
            assert!(back.iter().any(|&v| v != 255), "markers were drawn");
        }
    }
}
