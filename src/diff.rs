//! Perceptual image comparison for visual regression tests.
//!
//! The metric ([`METRIC`], "yiq-aa-v1") follows pixelmatch's documented behaviour, written
//! here from the papers: the colour distance is the squared YIQ difference of Kotsarenko
//! and Ramos (2010), `delta = 0.5053 dY^2 + 0.299 dI^2 + 0.1957 dQ^2` (at most 35215, red
//! against cyan; 32857 for black against white, the largest between greys), and a pixel differs when `delta > 35215 threshold^2`. A differing pixel
//! is *anti-aliased* (Vysniauskas 2009) when, in either image, its 3x3 neighbourhood has at
//! most two pixels of equal brightness, both a darker and a brighter neighbour, and the
//! darkest or brightest of those has three or more identical neighbours in both images;
//! such pixels are counted apart unless `include_aa`. Two fully transparent pixels are
//! equal; other pixels with alpha below 255 are blended over white first, as pixelmatch
//! does (`c' = 255 + (c - 255) a`), so the counts are pixelmatch's on translucent images too;
//! [`AlphaBackground::Checkerboard`] blends over a fixed 8-pixel checkerboard (255 and 204
//! grey) instead, which tells a transparent pixel from an opaque white one. Whole pixels are
//! compared as `u32` before any colour maths.

use std::path::Path;
use std::time::Instant;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::limits::{MAX_PIXELS, MAX_SIDE};
use crate::raster::Image;
use crate::render::vector_compare::{VectorKind, normalize_pdf, rasterize};

/// Name and version of the metric, reported with every result so that it can evolve
/// without silently changing what a number means.
pub const METRIC: &str = "yiq-aa-v1";

/// The largest YIQ delta of any two colours (red against cyan); a pixel differs when its
/// delta exceeds `MAX_YIQ_DELTA * threshold^2`.
pub const MAX_YIQ_DELTA: f64 = 35215.0;

/// How the diff image shows the differences.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DiffStyle {
    /// Unchanged pixels faded grey, differences red (or `diff_color_alt` where ACTUAL is
    /// darker), anti-aliasing yellow: pixelmatch's picture.
    #[default]
    Overlay,
    /// Only the differences, transparent elsewhere.
    Mask,
    /// EXPECTED | overlay | ACTUAL.
    SideBySide,
}

/// What translucent pixels are blended over before they are compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AlphaBackground {
    /// White, as pixelmatch: a transparent pixel equals an opaque white one.
    #[default]
    White,
    /// An 8-pixel checkerboard of 255 and 204 grey: transparency itself shows.
    Checkerboard,
}

/// How to compare.
#[derive(Clone, Debug, PartialEq)]
pub struct DiffOptions {
    /// YIQ threshold in [0, 1]; 0.1 by default.
    pub threshold: f64,
    /// Count anti-aliased pixels as differences.
    pub include_aa: bool,
    /// Ignored rectangles `[x1, y1, x2, y2]`, inclusive pixel coordinates.
    pub ignore: Vec<[u32; 4]>,
    /// Ignored pixels: where this image is opaque-ish (alpha >= 128) and not dark
    /// (a channel >= 128). Same size as the images.
    pub ignore_mask: Option<Image>,
    /// Compare the overlap of different-sized images and count the rest as different.
    pub allow_size_mismatch: bool,
    /// Diff image style (made only when the images differ and one is asked for).
    pub style: DiffStyle,
    /// Make a diff image.
    pub want_image: bool,
    /// What translucent pixels are blended over.
    pub alpha_background: AlphaBackground,
    /// How strongly unchanged pixels show in the diff image, 0 (white) to 1 (their grey
    /// brightness); pixelmatch's `alpha`, 0.1 by default.
    pub fade: f64,
    /// Colour of anti-aliased pixels in the diff image (pixelmatch's `aaColor`).
    pub aa_color: [u8; 3],
    /// Colour of differing pixels (pixelmatch's `diffColor`).
    pub diff_color: [u8; 3],
    /// Colour of differing pixels that are darker in ACTUAL (pixelmatch's `diffColorAlt`);
    /// `None` paints them `diff_color` too.
    pub diff_color_alt: Option<[u8; 3]>,
}

impl Default for DiffOptions {
    fn default() -> DiffOptions {
        DiffOptions {
            threshold: 0.1,
            include_aa: false,
            ignore: Vec::new(),
            ignore_mask: None,
            allow_size_mismatch: false,
            style: DiffStyle::Overlay,
            want_image: false,
            alpha_background: AlphaBackground::White,
            fade: 0.1,
            aa_color: [255, 255, 0],
            diff_color: [255, 0, 0],
            diff_color_alt: None,
        }
    }
}

/// What a comparison found.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Pixels that differ (anti-aliasing excluded unless asked for; outside the overlap of
    /// different-sized images every pixel counts).
    pub diff_pixels: u64,
    /// Differing pixels classified as anti-aliasing.
    pub aa_pixels: u64,
    /// Pixels skipped by `ignore` / `ignore_mask`.
    pub ignored_pixels: u64,
    /// Pixels of the union of both images' areas.
    pub total_pixels: u64,
    /// Bounding box `[x1, y1, x2, y2]` (inclusive) of the differing pixels.
    pub bbox: Option<[u32; 4]>,
    /// Largest absolute difference of any channel (0-255) over the compared pixels.
    pub max_channel_delta: u8,
    /// Root mean square channel difference (0-255 scale) over the compared pixels.
    pub rms: f64,
    /// The images have different sizes.
    pub size_mismatch: bool,
    /// The diff image, when asked for and the images differ.
    pub image: Option<Image>,
}

impl Comparison {
    /// `diff_pixels / total_pixels`.
    pub fn diff_ratio(&self) -> f64 {
        if self.total_pixels == 0 {
            0.0
        } else {
            self.diff_pixels as f64 / self.total_pixels as f64
        }
    }

    /// Peak signal-to-noise ratio in dB, `20 log10(255 / rms)`; `None` when identical.
    pub fn psnr_db(&self) -> Option<f64> {
        (self.rms > 0.0).then(|| 20.0 * (255.0 / self.rms).log10())
    }
}

#[inline]
fn px(img: &Image, i: usize) -> [u8; 4] {
    [
        img.data[4 * i],
        img.data[4 * i + 1],
        img.data[4 * i + 2],
        img.data[4 * i + 3],
    ]
}

#[inline]
fn px_u32(img: &Image, i: usize) -> u32 {
    u32::from_ne_bytes(px(img, i))
}

/// A pixel blended over the background at `(x, y)`, as f64 RGB.
#[inline]
fn blended(p: [u8; 4], x: u32, y: u32, on: AlphaBackground) -> [f64; 3] {
    if p[3] == 255 {
        return [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])];
    }
    let bg = if on == AlphaBackground::White || ((x / 8) + (y / 8)).is_multiple_of(2) {
        255.0
    } else {
        204.0
    };
    let a = f64::from(p[3]) / 255.0;
    [0, 1, 2].map(|k| bg + (f64::from(p[k]) - bg) * a)
}

#[inline]
fn yiq(c: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = c;
    [
        r * 0.298_895_31 + g * 0.586_622_47 + b * 0.114_482_23,
        r * 0.595_977_99 - g * 0.274_176_10 - b * 0.321_801_89,
        r * 0.211_470_17 - g * 0.522_617_11 + b * 0.311_146_94,
    ]
}

/// The signed YIQ distance between two pixels at `(x, y)`, translucent ones blended over
/// white: negative when the first is brighter. 0 for equal pixels and for two fully
/// transparent ones.
pub fn color_delta(p: [u8; 4], q: [u8; 4], x: u32, y: u32) -> f64 {
    color_delta_on(p, q, x, y, AlphaBackground::White)
}

/// [`color_delta`] with translucent pixels blended over `on`.
pub fn color_delta_on(p: [u8; 4], q: [u8; 4], x: u32, y: u32, on: AlphaBackground) -> f64 {
    if p == q || (p[3] == 0 && q[3] == 0) {
        return 0.0;
    }
    let (a, b) = (yiq(blended(p, x, y, on)), yiq(blended(q, x, y, on)));
    let (dy, di, dq) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    let delta = 0.5053 * dy * dy + 0.299 * di * di + 0.1957 * dq * dq;
    if a[0] > b[0] { -delta } else { delta }
}

/// Brightness difference (Y of YIQ) of two pixels at the same place.
fn brightness_delta(p: [u8; 4], q: [u8; 4], x: u32, y: u32, on: AlphaBackground) -> f64 {
    if p == q {
        return 0.0;
    }
    yiq(blended(p, x, y, on))[0] - yiq(blended(q, x, y, on))[0]
}

/// True when pixel `(x, y)` of `img` has 3 or more identical neighbours (or sits on an
/// edge with 2 or more).
fn has_many_siblings(img: &Image, x: u32, y: u32) -> bool {
    let (w, h) = (img.width, img.height);
    let at = |x: u32, y: u32| px_u32(img, (y * w + x) as usize);
    let centre = at(x, y);
    let mut zeroes = u32::from(x == 0 || x == w - 1 || y == 0 || y == h - 1);
    for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
        for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
            if (nx, ny) != (x, y) && at(nx, ny) == centre {
                zeroes += 1;
                if zeroes > 2 {
                    return true;
                }
            }
        }
    }
    false
}

/// Vysniauskas' anti-aliasing test for pixel `(x, y)` of `img`, with `other` the other image.
fn is_antialiased(img: &Image, x: u32, y: u32, other: &Image, on: AlphaBackground) -> bool {
    let (w, h) = (img.width, img.height);
    let centre = px(img, (y * w + x) as usize);
    let mut zeroes = u32::from(x == 0 || x == w - 1 || y == 0 || y == h - 1);
    let (mut min, mut max) = (0.0f64, 0.0f64);
    let (mut min_at, mut max_at) = ((0, 0), (0, 0));
    // Columns outer, rows inner, as pixelmatch: the first of equal extremes wins.
    for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
        for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
            if (nx, ny) == (x, y) {
                continue;
            }
            let d = brightness_delta(centre, px(img, (ny * w + nx) as usize), x, y, on);
            if d == 0.0 {
                zeroes += 1;
                if zeroes > 2 {
                    return false;
                }
            } else if d < min {
                min = d;
                min_at = (nx, ny);
            } else if d > max {
                max = d;
                max_at = (nx, ny);
            }
        }
    }
    if min == 0.0 || max == 0.0 {
        return false;
    }
    let sibling =
        |(sx, sy): (u32, u32)| has_many_siblings(img, sx, sy) && has_many_siblings(other, sx, sy);
    sibling(min_at) || sibling(max_at)
}

/// Compares two images; see the module documentation for the metric.
pub fn compare(expected: &Image, actual: &Image, opts: &DiffOptions) -> Comparison {
    let size_mismatch = (expected.width, expected.height) != (actual.width, actual.height);
    let (w, h) = (
        expected.width.min(actual.width),
        expected.height.min(actual.height),
    );
    let (uw, uh) = (
        expected.width.max(actual.width),
        expected.height.max(actual.height),
    );
    let total = u64::from(uw) * u64::from(uh);
    let max_delta = MAX_YIQ_DELTA * opts.threshold * opts.threshold;
    let want_image = opts.want_image;
    // The overlay covers the union of both areas.
    let mut out = want_image.then(|| vec![0u8; 4 * (uw as usize) * (uh as usize)]);
    let (mut diff, mut aa, mut ignored) = (0u64, 0u64, 0u64);
    let mut bbox: Option<[u32; 4]> = None;
    let (mut max_channel, mut sq_sum, mut compared) = (0u8, 0f64, 0u64);
    let ignored_at = |x: u32, y: u32| {
        opts.ignore
            .iter()
            .any(|r| x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3])
            || opts.ignore_mask.as_ref().is_some_and(|m| {
                x < m.width && y < m.height && {
                    let p = m.pixel(x, y);
                    p[3] >= 128 && p[..3].iter().any(|&c| c >= 128)
                }
            })
    };
    let mark = |bbox: &mut Option<[u32; 4]>, x: u32, y: u32| {
        *bbox = Some(match *bbox {
            None => [x, y, x, y],
            Some([x1, y1, x2, y2]) => [x1.min(x), y1.min(y), x2.max(x), y2.max(y)],
        });
    };
    let any_ignore = !opts.ignore.is_empty() || opts.ignore_mask.is_some();
    let on = opts.alpha_background;
    let mask = opts.style == DiffStyle::Mask;
    // An unchanged pixel in the diff image: pixelmatch's grey, or nothing in a mask.
    let fade = |p: [u8; 4]| {
        if mask {
            [0, 0, 0, 0]
        } else {
            faded(p, opts.fade)
        }
    };
    let opaque = |c: [u8; 3]| [c[0], c[1], c[2], 255];
    // Unchanged pixels are mostly one colour (the background): remember the last fade.
    let mut last_faded: Option<(u32, [u8; 4])> = None;
    for y in 0..h {
        let row_e = &expected.data[4 * (y * expected.width) as usize..][..4 * w as usize];
        let row_a = &actual.data[4 * (y * actual.width) as usize..][..4 * w as usize];
        // Without a diff image, equal pixels need nothing: equal rows and runs of 16 equal
        // pixels are skipped with one memory comparison each.
        let fast = out.is_none() && !any_ignore;
        if fast && row_e == row_a {
            compared += u64::from(w);
            continue;
        }
        let mut x = 0u32;
        while x < w {
            if !any_ignore && x.is_multiple_of(16) && x + 16 <= w {
                let j = 4 * x as usize;
                if row_e[j..j + 64] == row_a[j..j + 64] {
                    // 16 equal pixels; with a diff image, the common case of one colour
                    // (the background) is one faded value written 16 times.
                    let run = &row_e[j..j + 64];
                    if let Some(o) = out.as_mut() {
                        let first = [run[0], run[1], run[2], run[3]];
                        if first[3] == 255 && run.chunks_exact(4).all(|p| p == first) {
                            let key = u32::from_ne_bytes(first);
                            let f = match last_faded {
                                Some((k, f)) if k == key => f,
                                _ => {
                                    let f = fade(first);
                                    last_faded = Some((key, f));
                                    f
                                }
                            };
                            let oi = 4 * (y as usize * uw as usize + x as usize);
                            for q in o[oi..oi + 64].chunks_exact_mut(4) {
                                q.copy_from_slice(&f);
                            }
                        } else {
                            for (k, p) in run.chunks_exact(4).enumerate() {
                                let oi = 4 * (y as usize * uw as usize + x as usize + k);
                                o[oi..oi + 4].copy_from_slice(&fade([p[0], p[1], p[2], p[3]]));
                            }
                        }
                    }
                    compared += 16;
                    x += 16;
                    continue;
                }
            }
            let j = 4 * x as usize;
            x += 1;
            let x = x - 1;
            let pe: [u8; 4] = [row_e[j], row_e[j + 1], row_e[j + 2], row_e[j + 3]];
            let pa: [u8; 4] = [row_a[j], row_a[j + 1], row_a[j + 2], row_a[j + 3]];
            let oi = 4 * (y as usize * uw as usize + x as usize);
            let same = pe == pa;
            compared += 1;
            let ignore_here = any_ignore && ignored_at(x, y);
            if same && !ignore_here {
                if let Some(o) = out.as_mut() {
                    let key = u32::from_ne_bytes(pe);
                    let f = match last_faded {
                        Some((k, f)) if k == key && pe[3] == 255 => f,
                        _ => {
                            let f = fade(pe);
                            last_faded = Some((key, f));
                            f
                        }
                    };
                    o[oi..oi + 4].copy_from_slice(&f);
                }
                continue;
            }
            if !same {
                let m = pe
                    .iter()
                    .zip(&pa)
                    .map(|(a, b)| a.abs_diff(*b))
                    .max()
                    .unwrap_or(0);
                max_channel = max_channel.max(m);
                sq_sum += pe
                    .iter()
                    .zip(&pa)
                    .map(|(a, b)| (f64::from(*a) - f64::from(*b)).powi(2))
                    .sum::<f64>();
            }
            if ignore_here {
                ignored += 1;
                if let Some(o) = out.as_mut() {
                    o[oi..oi + 4].copy_from_slice(&fade(pe));
                }
                continue;
            }
            let delta = color_delta_on(pe, pa, x, y, on);
            let colour = if delta.abs() > max_delta {
                if !opts.include_aa
                    && (is_antialiased(expected, x, y, actual, on)
                        || is_antialiased(actual, x, y, expected, on))
                {
                    aa += 1;
                    if mask {
                        [0, 0, 0, 0]
                    } else {
                        opaque(opts.aa_color)
                    }
                } else {
                    diff += 1;
                    mark(&mut bbox, x, y);
                    match opts.diff_color_alt {
                        Some(alt) if delta < 0.0 => opaque(alt),
                        _ => opaque(opts.diff_color),
                    }
                }
            } else {
                fade(pe)
            };
            if let Some(o) = out.as_mut() {
                o[oi..oi + 4].copy_from_slice(&colour);
            }
        }
    }
    // Outside the overlap every pixel differs.
    if size_mismatch {
        for y in 0..uh {
            for x in 0..uw {
                if x < w && y < h {
                    continue;
                }
                diff += 1;
                mark(&mut bbox, x, y);
                if let Some(o) = out.as_mut() {
                    let oi = 4 * (y as usize * uw as usize + x as usize);
                    o[oi..oi + 4].copy_from_slice(&opaque(opts.diff_color));
                }
            }
        }
    }
    let rms = if compared == 0 {
        0.0
    } else {
        (sq_sum / (4.0 * compared as f64)).sqrt()
    };
    let image = match out {
        Some(data) if diff > 0 || size_mismatch => Some(style_image(
            Image {
                width: uw,
                height: uh,
                data: data.into(),
            },
            expected,
            actual,
            opts.style,
        )),
        _ => None,
    };
    Comparison {
        diff_pixels: diff,
        aa_pixels: aa,
        ignored_pixels: ignored,
        total_pixels: total,
        bbox,
        max_channel_delta: max_channel,
        rms,
        size_mismatch,
        image,
    }
}

/// An unchanged pixel in the overlay, as pixelmatch draws it: its brightness Y (of the
/// unblended colour) faded towards white by `fade` times its opacity.
fn faded(p: [u8; 4], fade: f64) -> [u8; 4] {
    let yv = yiq([f64::from(p[0]), f64::from(p[1]), f64::from(p[2])])[0];
    let a = fade * f64::from(p[3]) / 255.0;
    let v = (255.0 + (yv - 255.0) * a).clamp(0.0, 255.0) as u8;
    [v, v, v, 255]
}

fn style_image(overlay: Image, expected: &Image, actual: &Image, style: DiffStyle) -> Image {
    match style {
        DiffStyle::Overlay => overlay,
        // The mask is made transparent where nothing differs while comparing.
        DiffStyle::Mask => overlay,
        DiffStyle::SideBySide => {
            let (w, h) = (overlay.width, overlay.height);
            let mut data = vec![0u8; 4 * 3 * w as usize * h as usize];
            let row = 4 * 3 * w as usize;
            for (panel, img) in [expected, &overlay, actual].into_iter().enumerate() {
                for y in 0..img.height.min(h) {
                    let src =
                        &img.data[4 * (y * img.width) as usize..4 * ((y + 1) * img.width) as usize];
                    let at = y as usize * row + 4 * panel * w as usize;
                    data[at..at + src.len()].copy_from_slice(src);
                }
            }
            Image {
                width: 3 * w,
                height: h,
                data: data.into(),
            }
        }
    }
}

/// Pass/fail budget: the images are "within tolerance" when every given limit holds;
/// with none given, when no pixel differs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DiffBudget {
    /// At most this many differing pixels.
    pub max_diff_pixels: Option<u64>,
    /// At most this fraction of differing pixels.
    pub max_diff_ratio: Option<f64>,
}

impl DiffBudget {
    /// True when `c` is within the budget.
    pub fn allows(&self, c: &Comparison) -> bool {
        match (self.max_diff_pixels, self.max_diff_ratio) {
            (None, None) => c.diff_pixels == 0,
            (p, r) => p.is_none_or(|p| c.diff_pixels <= p) && r.is_none_or(|r| c.diff_ratio() <= r),
        }
    }
}

/// The JSON report of `splinefig diff --format json` (keys are a contract).
#[derive(Clone, Debug, Serialize)]
pub struct DiffReport {
    /// Version of this report's shape.
    pub schema: u32,
    /// `identical`, `pass` or `fail` (as JSON strings).
    pub result: DiffResult,
    /// Why: `identical-bytes`, `identical-pixels`, `within-tolerance`, `pixels-differ`
    /// or `size-mismatch`.
    pub reason: &'static str,
    /// [`METRIC`].
    pub metric: &'static str,
    /// The YIQ threshold.
    pub threshold: f64,
    /// Whether anti-aliased pixels counted.
    pub include_aa: bool,
    /// The expected image.
    pub expected: ImageInfo,
    /// The actual image.
    pub actual: ImageInfo,
    /// Differing pixels.
    pub diff_pixels: u64,
    /// Anti-aliased pixels (not counted unless `include_aa`).
    pub aa_pixels: u64,
    /// Ignored pixels.
    pub ignored_pixels: u64,
    /// Pixels compared (union of both areas).
    pub total_pixels: u64,
    /// `diff_pixels / total_pixels`.
    pub diff_ratio: f64,
    /// `[x1, y1, x2, y2]` of the differences, inclusive, or null.
    pub bbox: Option<[u32; 4]>,
    /// Largest channel difference, 0-255; null when the pixels were not compared (images
    /// of different sizes without `allow_size_mismatch`).
    pub max_channel_delta: Option<u8>,
    /// RMS channel difference, 0-255; null when the pixels were not compared.
    pub rms: Option<f64>,
    /// PSNR in dB, null for identical images and when the pixels were not compared.
    pub psnr_db: Option<f64>,
    /// Where the diff image was written, or null.
    pub diff_image: Option<String>,
    /// Milliseconds spent (the only non-deterministic part).
    pub timing_ms: DiffTiming,
}

/// The verdict of a diff: written `identical`, `pass` or `fail` in JSON and text.
///
/// ```
/// use splinefig::{DiffOptions, DiffResult, Image, diff_files};
/// let dir = tempfile::tempdir().unwrap();
/// let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
/// Image::from_rgba8(1, 1, vec![255, 0, 0, 255]).unwrap().save(&a).unwrap();
/// Image::from_rgba8(1, 1, vec![0, 0, 255, 255]).unwrap().save(&b).unwrap();
/// let report = diff_files(&a, &b, &DiffOptions::default(), Default::default(), None).unwrap();
/// assert_eq!((report.result, report.diff_pixels), (DiffResult::Fail, 1));
/// assert_eq!(report.result.to_string(), "fail");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DiffResult {
    /// The same pixels (or bytes).
    Identical,
    /// Different, within the tolerance asked for.
    Pass,
    /// Different beyond it, or of another size.
    Fail,
}

impl DiffResult {
    /// The word the JSON and text reports use.
    pub fn as_str(self) -> &'static str {
        match self {
            DiffResult::Identical => "identical",
            DiffResult::Pass => "pass",
            DiffResult::Fail => "fail",
        }
    }
}

impl std::fmt::Display for DiffResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One input of a diff.
#[derive(Clone, Debug, Serialize)]
pub struct ImageInfo {
    /// As given.
    pub path: String,
    /// Pixels.
    pub width: u32,
    /// Pixels.
    pub height: u32,
}

/// Where the time of a diff went, milliseconds.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct DiffTiming {
    /// Reading and decoding both files.
    pub decode: f64,
    /// Comparing pixels (and building the diff image).
    pub compare: f64,
    /// Everything.
    pub total: f64,
}

/// Decodes an image file (PNG, JPEG, BMP, GIF, TIFF, WebP) into RGBA8.
///
/// The header is read first: an image beyond the size limits ([`MAX_SIDE`], [`MAX_PIXELS`])
/// is refused before any pixel memory is taken.
pub fn decode_image(bytes: &[u8], path: &Path) -> Result<Image> {
    let unreadable = |e: image::ImageError| Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: format!("not an image this tool can read ({e})"),
    };
    header_dimensions(bytes, path)?;
    if let Some(img) = decode_rgba_png(bytes) {
        return Ok(img);
    }
    let mut reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| unreadable(e.into()))?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE);
    limits.max_image_height = Some(MAX_SIDE);
    limits.max_alloc = Some(MAX_PIXELS * 4 + (1 << 20));
    reader.limits(limits);
    let img = reader.decode().map_err(unreadable)?;
    let rgba = img.into_rgba8();
    Ok(Image {
        width: rgba.width(),
        height: rgba.height(),
        data: rgba.into_raw().into(),
    })
}

/// The fast path for the common case, an 8-bit RGBA PNG (as splinefig and most tools write
/// them): decoded straight into the image's buffer (in huge pages when big, so a 1600x1200
/// image is one page fault, not two thousand). `None` for anything else, or an error, which
/// the general decoder then reports.
fn decode_rgba_png(bytes: &[u8]) -> Option<Image> {
    if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        return None;
    }
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_limits(png::Limits {
        bytes: (MAX_PIXELS * 4) as usize + (1 << 20),
    });
    let mut reader = decoder.read_info().ok()?;
    let info = reader.info();
    if info.color_type != png::ColorType::Rgba
        || info.bit_depth != png::BitDepth::Eight
        || info.is_animated()
    {
        return None;
    }
    let (width, height) = (info.width, info.height);
    let len = reader.output_buffer_size()?;
    if len != 4 * width as usize * height as usize {
        return None;
    }
    let mut data = crate::raster::Pixels::zeroed(len)?;
    reader.next_frame(&mut data).ok()?;
    Some(Image {
        width,
        height,
        data,
    })
}

fn read(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The size of a byte-identical pair, checked without decoding pixels: a PNG must pass
/// [`crate::png_out::walk_png`] (signature, IHDR, CRCs, IEND) and have a size within the
/// limits; other formats are decoded once.
fn checked_dimensions(bytes: &[u8], path: &Path) -> Result<(u32, u32)> {
    if !bytes.starts_with(b"\x89PNG") {
        let img = decode_image(bytes, path)?;
        return Ok((img.width, img.height));
    }
    let info = crate::png_out::walk_png(bytes).map_err(|what| Error::Parse {
        source_name: path.display().to_string(),
        line: 1,
        column: None,
        message: what,
    })?;
    check_size(info.width, info.height, path)?;
    Ok((info.width, info.height))
}

/// The size an image's header declares, refused beyond the limits.
fn header_dimensions(bytes: &[u8], path: &Path) -> Result<(u32, u32)> {
    let (w, h) = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .ok()
        .and_then(|r| r.into_dimensions().ok())
        .ok_or_else(|| Error::Parse {
            source_name: path.display().to_string(),
            line: 1,
            column: None,
            message: "not an image this tool can read".into(),
        })?;
    check_size(w, h, path)?;
    Ok((w, h))
}

/// Refuses an image beyond the size limits of every image this tool reads or writes
/// ([`MAX_SIDE`] a side, [`MAX_PIXELS`] in all).
fn check_size(w: u32, h: u32, path: &Path) -> Result<()> {
    if w == 0 || h == 0 || w > MAX_SIDE || h > MAX_SIDE || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(Error::LimitExceeded(format!(
            "{}: a {w}x{h} image is beyond the limits ({MAX_SIDE} pixels a side, {MAX_PIXELS} in all)",
            path.display()
        )));
    }
    Ok(())
}

/// Compares two image files: byte-identical files answer at once (only their headers are
/// read); otherwise both are decoded in parallel and compared. The diff image, if any, is
/// written atomically to `diff_out` when the images differ.
pub fn diff_files(
    expected: &Path,
    actual: &Path,
    opts: &DiffOptions,
    budget: DiffBudget,
    diff_out: Option<&Path>,
) -> Result<DiffReport> {
    let (report, write_error) =
        diff_files_writing(expected, actual, opts, budget, diff_out, &|path, png| {
            crate::output::write_atomic(path, png)
        })?;
    match write_error {
        Some(e) => Err(e),
        None => Ok(report),
    }
}

/// [`diff_files`] with the diff image written by `write` (PNG bytes to the path), whose
/// failure is returned beside the comparison's report instead of replacing it: a folder
/// suite keeps a changed image "changed" when its diff image cannot be written.
pub(crate) fn diff_files_writing(
    expected: &Path,
    actual: &Path,
    opts: &DiffOptions,
    budget: DiffBudget,
    diff_out: Option<&Path>,
    write: &(dyn Fn(&Path, &[u8]) -> Result<()> + Sync),
) -> Result<(DiffReport, Option<Error>)> {
    let start = Instant::now();
    let (eb, ab) = (read(expected)?, read(actual)?);
    let info = |p: &Path, (width, height): (u32, u32)| ImageInfo {
        path: p.display().to_string(),
        width,
        height,
    };
    let base = |e: ImageInfo, a: ImageInfo| DiffReport {
        schema: 1,
        result: DiffResult::Identical,
        reason: "identical-bytes",
        metric: METRIC,
        threshold: opts.threshold,
        include_aa: opts.include_aa,
        expected: e,
        actual: a,
        diff_pixels: 0,
        aa_pixels: 0,
        ignored_pixels: 0,
        total_pixels: 0,
        diff_ratio: 0.0,
        bbox: None,
        max_channel_delta: Some(0),
        rms: Some(0.0),
        psnr_db: None,
        diff_image: None,
        timing_ms: DiffTiming::default(),
    };
    // SVG and PDF: identical bytes (or, for PDF, identical once dates and IDs are
    // normalised away) answer at once; else both are drawn and compared as pixels.
    let kinds = (VectorKind::of(expected), VectorKind::of(actual));
    let mut drawn: Option<(Image, Image)> = None;
    if kinds.0.is_some() || kinds.1.is_some() {
        let pdfs = kinds == (Some(VectorKind::Pdf), Some(VectorKind::Pdf));
        let same_content = pdfs && eb != ab && normalize_pdf(&eb) == normalize_pdf(&ab);
        if eb == ab || same_content {
            let d = vector_size(kinds.0, &eb, expected)?;
            let mut r = base(info(expected, d), info(actual, d));
            if same_content {
                r.reason = "identical-content";
            }
            r.total_pixels = u64::from(d.0) * u64::from(d.1);
            r.timing_ms.total = ms(start);
            return Ok((r, None));
        }
        let draw = |kind: Option<VectorKind>, bytes: &[u8], path: &Path| match kind {
            Some(k) => rasterize(k, bytes, path),
            None => decode_image(bytes, path),
        };
        drawn = Some((draw(kinds.0, &eb, expected)?, draw(kinds.1, &ab, actual)?));
    }
    if eb == ab {
        let d = checked_dimensions(&eb, expected)?;
        let mut r = base(info(expected, d), info(actual, d));
        r.total_pixels = u64::from(d.0) * u64::from(d.1);
        r.timing_ms.total = ms(start);
        return Ok((r, None));
    }
    // Sizes from the headers first: nothing too big is decoded, or written.
    let (ed, ad) = match &drawn {
        Some((e, a)) => ((e.width, e.height), (a.width, a.height)),
        None => (
            header_dimensions(&eb, expected)?,
            header_dimensions(&ab, actual)?,
        ),
    };
    if diff_out.is_some() {
        let (uw, uh) = (ed.0.max(ad.0), ed.1.max(ad.1));
        let panels = if opts.style == DiffStyle::SideBySide {
            3
        } else {
            1
        };
        check_size(uw.saturating_mul(panels), uh, diff_out.unwrap_or(Path::new("diff image")))
            .map_err(|_| {
                Error::LimitExceeded(format!(
                    "the {}diff image would be {}x{uh} pixels, beyond the limits ({MAX_SIDE} a side, {MAX_PIXELS} in all){}",
                    if panels == 3 { "side-by-side " } else { "" },
                    u64::from(uw) * u64::from(panels),
                    if panels == 3 { "; use --diff-style overlay or mask" } else { "" }
                ))
            })?;
    }
    let (ei, ai) = match drawn {
        Some(pair) => pair,
        None => {
            let (ei, ai) = std::thread::scope(|s| {
                let e = s.spawn(|| decode_image(&eb, expected));
                let a = decode_image(&ab, actual);
                (
                    e.join().unwrap_or_else(|_| {
                        Err(Error::InvalidOption("decoder thread failed".into()))
                    }),
                    a,
                )
            });
            (ei?, ai?)
        }
    };
    let decoded = Instant::now();
    let mut r = base(
        info(expected, (ei.width, ei.height)),
        info(actual, (ai.width, ai.height)),
    );
    r.timing_ms.decode = ms(start);
    if let Some(m) = &opts.ignore_mask
        && (m.width, m.height) != (ei.width, ei.height)
    {
        return Err(Error::InvalidOption(format!(
            "--ignore-mask is {}x{} but the images are {}x{}",
            m.width, m.height, ei.width, ei.height
        )));
    }
    let size_mismatch = (ei.width, ei.height) != (ai.width, ai.height);
    if size_mismatch && !opts.allow_size_mismatch {
        r.result = DiffResult::Fail;
        r.reason = "size-mismatch";
        r.max_channel_delta = None;
        r.rms = None;
        r.total_pixels = u64::from(ei.width.max(ai.width)) * u64::from(ei.height.max(ai.height));
        r.diff_pixels = r.total_pixels;
        r.diff_ratio = 1.0;
        r.timing_ms.total = ms(start);
        return Ok((r, None));
    }
    let o = DiffOptions {
        want_image: diff_out.is_some(),
        ..opts.clone()
    };
    let c = compare(&ei, &ai, &o);
    let mut write_error = None;
    r.diff_pixels = c.diff_pixels;
    r.aa_pixels = c.aa_pixels;
    r.ignored_pixels = c.ignored_pixels;
    r.total_pixels = c.total_pixels;
    r.diff_ratio = c.diff_ratio();
    r.bbox = c.bbox;
    r.max_channel_delta = Some(c.max_channel_delta);
    r.rms = Some(c.rms);
    r.psnr_db = c.psnr_db();
    let pass = budget.allows(&c);
    (r.result, r.reason) = if c.rms == 0.0 && !c.size_mismatch {
        (DiffResult::Identical, "identical-pixels")
    } else if pass {
        (DiffResult::Pass, "within-tolerance")
    } else if c.size_mismatch {
        (DiffResult::Fail, "size-mismatch")
    } else {
        (DiffResult::Fail, "pixels-differ")
    };
    if let (Some(img), Some(path)) = (&c.image, diff_out)
        && r.result == DiffResult::Fail
    {
        let png = crate::png_out::encode_png(img, 96.0, crate::png_out::Compression::Fast)?;
        match write(path, &png) {
            Ok(()) => r.diff_image = Some(path.display().to_string()),
            Err(e) => write_error = Some(e),
        }
    }
    r.timing_ms.compare = decoded.elapsed().as_secs_f64() * 1e3;
    r.timing_ms.total = ms(start);
    Ok((r, write_error))
}

/// The size in pixels of a vector file (SVG: its own size; PDF: its first `/MediaBox` at
/// 96 dpi), for reports on identical files.
fn vector_size(kind: Option<VectorKind>, bytes: &[u8], path: &Path) -> Result<(u32, u32)> {
    match kind {
        Some(VectorKind::Svg) => {
            let img = rasterize(VectorKind::Svg, bytes, path)?;
            Ok((img.width, img.height))
        }
        Some(VectorKind::Pdf) => {
            let key = b"/MediaBox";
            let at = bytes
                .windows(key.len())
                .position(|w| w == key)
                .map(|i| i + key.len());
            let numbers: Vec<f64> = at
                .and_then(|i| {
                    let rest = &bytes[i..];
                    let open = rest.iter().position(|&c| c == b'[')?;
                    let close = rest.iter().position(|&c| c == b']')?;
                    std::str::from_utf8(rest.get(open + 1..close)?).ok()
                })
                .map(|t| {
                    t.split_whitespace()
                        .filter_map(|n| n.parse().ok())
                        .collect()
                })
                .unwrap_or_default();
            match numbers[..] {
                [x0, y0, x1, y1] => Ok((
                    ((x1 - x0).abs() * 96.0 / 72.0).round() as u32,
                    ((y1 - y0).abs() * 96.0 / 72.0).round() as u32,
                )),
                _ => Ok((0, 0)),
            }
        }
        None => checked_dimensions(bytes, path),
    }
}

fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The one-paragraph text form of a report.
pub fn report_text(r: &DiffReport) -> String {
    if r.reason == "size-mismatch" && r.rms.is_none() {
        return format!(
            "fail: size-mismatch: {} is {}x{} but {} is {}x{}; the pixels were not compared \
             (--allow-size-mismatch compares the overlap and counts the rest as different)",
            r.expected.path,
            r.expected.width,
            r.expected.height,
            r.actual.path,
            r.actual.width,
            r.actual.height
        );
    }
    let mut s = format!(
        "{}: {} ({}): {} of {} pixels differ ({:.4} %), {} anti-aliased, {} ignored",
        r.result,
        r.reason,
        r.metric,
        r.diff_pixels,
        r.total_pixels,
        100.0 * r.diff_ratio,
        r.aa_pixels,
        r.ignored_pixels
    );
    if let Some(b) = r.bbox {
        s.push_str(&format!("; bbox {}:{}-{}:{}", b[0], b[1], b[2], b[3]));
    }
    s.push_str(&format!(
        "; max channel delta {}, rms {:.3}, psnr {}",
        r.max_channel_delta.unwrap_or(0),
        r.rms.unwrap_or(0.0),
        r.psnr_db
            .map_or_else(|| "inf".to_string(), |p| format!("{p:.2} dB"))
    ));
    if let Some(d) = &r.diff_image {
        s.push_str(&format!("; diff image {d}"));
    }
    s
}

/// Parses `x1:y1-x2:y2` (inclusive pixel coordinates).
pub fn parse_rect(s: &str) -> std::result::Result<[u32; 4], String> {
    let bad = || format!("\"{s}\" is not a rectangle: expected x1:y1-x2:y2 (pixels, inclusive)");
    let (a, b) = s.trim().split_once('-').ok_or_else(bad)?;
    let pair = |p: &str| -> Option<(u32, u32)> {
        let (x, y) = p.split_once(':')?;
        Some((x.trim().parse().ok()?, y.trim().parse().ok()?))
    };
    let ((x1, y1), (x2, y2)) = (pair(a).ok_or_else(bad)?, pair(b).ok_or_else(bad)?);
    Ok([x1.min(x2), y1.min(y2), x1.max(x2), y1.max(y2)])
}

/// Reads an ignore mask image.
pub fn read_mask(path: &Path) -> Result<Image> {
    decode_image(&read(path)?, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yiq_distance_of_black_and_white_is_the_largest_between_greys() {
        // Black against white: only Y differs, by 255 (the Y weights sum to 1).
        let d = color_delta([0, 0, 0, 255], [255, 255, 255, 255], 0, 0);
        assert!((d - 0.5053 * 255.0 * 255.0).abs() < 0.01, "{d}");
        for g in [1u8, 60, 128, 254] {
            assert!(color_delta([0, 0, 0, 255], [g, g, g, 255], 0, 0) < d);
        }
        // The largest of all is red against cyan: MAX_YIQ_DELTA.
        let max = color_delta([255, 0, 0, 255], [0, 255, 255, 255], 0, 0);
        assert!((max - MAX_YIQ_DELTA).abs() < 0.5, "{max}");
        // The first brighter: negative.
        assert!(color_delta([255, 255, 255, 255], [0, 0, 0, 255], 0, 0) < 0.0);
        assert_eq!(color_delta([10, 20, 30, 255], [10, 20, 30, 255], 0, 0), 0.0);
        assert_eq!(color_delta([10, 20, 30, 0], [200, 0, 0, 0], 0, 0), 0.0);
    }

    #[test]
    fn yiq_distance_matches_a_hand_computation() {
        // Pure red against black: Y = 0.29889531 * 255, I = 0.59597799 * 255, Q = 0.21147017 * 255.
        let (y, i, q) = (
            0.298_895_31 * 255.0,
            0.595_977_99 * 255.0,
            0.211_470_17 * 255.0,
        );
        let want = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
        let got = color_delta([0, 0, 0, 255], [255, 0, 0, 255], 3, 4);
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        // Every distance stays within [0, 35215].
        for (p, q) in [
            ([255, 0, 0, 255], [0, 255, 255, 255]),
            ([0, 0, 255, 255], [255, 255, 0, 255]),
        ] {
            assert!(color_delta(p, q, 0, 0).abs() <= 35215.5);
        }
    }

    #[test]
    fn translucent_pixels_are_blended_over_the_checkerboard() {
        // 50 % black over the light square (255) and over the dark one (204) differ.
        let on = AlphaBackground::Checkerboard;
        let a = color_delta_on([0, 0, 0, 128], [128, 128, 128, 255], 0, 0, on);
        let b = color_delta_on([0, 0, 0, 128], [128, 128, 128, 255], 8, 0, on);
        assert!(a.abs() < 1.0 && b.abs() > 100.0, "{a} {b}");
    }

    fn flat(w: u32, h: u32, c: [u8; 4]) -> Image {
        Image {
            width: w,
            height: h,
            data: c.repeat((w * h) as usize).into(),
        }
    }

    #[test]
    fn counts_bbox_and_rms_of_a_changed_block() {
        let a = flat(10, 10, [255, 255, 255, 255]);
        let mut b = a.clone();
        for y in 2..4 {
            for x in 5..8 {
                let i = 4 * (y * 10 + x) as usize;
                b.data[i..i + 4].copy_from_slice(&[0, 0, 0, 255]);
            }
        }
        let c = compare(
            &a,
            &b,
            &DiffOptions {
                want_image: true,
                ..DiffOptions::default()
            },
        );
        assert_eq!(c.diff_pixels, 6);
        assert_eq!(c.bbox, Some([5, 2, 7, 3]));
        assert_eq!(c.max_channel_delta, 255);
        let rms = (6.0 * 3.0 * 255.0f64.powi(2) / 400.0).sqrt();
        assert!((c.rms - rms).abs() < 1e-9);
        let img = c.image.unwrap();
        assert_eq!(
            img.pixel(5, 2),
            [255, 0, 0, 255],
            "red: pixelmatch paints darker pixels red too"
        );
        let ignore = DiffOptions {
            ignore: vec![[5, 2, 6, 3]],
            ..DiffOptions::default()
        };
        let c = compare(&a, &b, &ignore);
        assert_eq!((c.diff_pixels, c.ignored_pixels), (2, 4));
    }

    #[test]
    fn size_mismatch_counts_the_rest_as_different() {
        let a = flat(4, 4, [1, 2, 3, 255]);
        let b = flat(5, 4, [1, 2, 3, 255]);
        let c = compare(&a, &b, &DiffOptions::default());
        assert!(c.size_mismatch);
        assert_eq!(c.diff_pixels, 4);
        assert_eq!(c.total_pixels, 20);
    }

    #[test]
    fn rectangles_parse() {
        assert_eq!(parse_rect("1:2-30:40"), Ok([1, 2, 30, 40]));
        assert_eq!(parse_rect("30:40-1:2"), Ok([1, 2, 30, 40]));
        assert!(parse_rect("1:2:3").is_err());
    }
}
