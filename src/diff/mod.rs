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

use crate::image::Image;
pub mod vector;

use vector::{VectorKind, normalize_pdf, rasterize, rasterize_noted};

mod decode;
mod files;
mod pdf;
#[cfg(feature = "vector-diff")]
mod svg;

pub use decode::*;
pub use files::*;

/// Name and version of the metric, reported with every result so that it can evolve
/// without silently changing what a number means.
pub const METRIC: &str = "yiq-aa-v1";

/// The largest YIQ delta of any two colours (red against cyan); a pixel differs when its
/// delta exceeds `MAX_YIQ_DELTA * threshold^2`.
pub const MAX_YIQ_DELTA: f64 = 35215.0;

/// How the diff image shows the differences.
///
/// ```
/// use splinefig::{DiffOptions, Image, diff::{DiffBudget, DiffStyle}, diff_files};
/// let dir = tempfile::tempdir()?;
/// let (a, b, d) = (dir.path().join("a.png"), dir.path().join("b.png"), dir.path().join("d.png"));
/// Image::from_rgba8(4, 4, [0, 0, 0, 255].repeat(16)).unwrap().save(&a)?;
/// Image::from_rgba8(4, 4, vec![255; 64]).unwrap().save(&b)?;
/// let opts = DiffOptions { style: DiffStyle::SideBySide, ..Default::default() };
/// diff_files(&a, &b, &opts, DiffBudget::default(), Some(&d))?;
/// assert_eq!(Image::open(&d)?.width, 12); // expected | overlay | actual
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DiffStyle {
    /// Unchanged pixels faded grey, differences red (or `diff_color_alt` where ACTUAL is
    /// darker), anti-aliasing yellow: pixelmatch's picture.
    #[default]
    #[cfg_attr(
        feature = "cli",
        value(
            help = "Faded image with differences in --diff-color, anti-aliasing in --aa-color (pixelmatch's picture)"
        )
    )]
    Overlay,
    /// Only the differences, transparent elsewhere.
    #[cfg_attr(
        feature = "cli",
        value(help = "Differences only, transparent elsewhere")
    )]
    Mask,
    /// EXPECTED | overlay | ACTUAL.
    #[cfg_attr(feature = "cli", value(help = "Expected | overlay | actual"))]
    SideBySide,
}

/// What translucent pixels are blended over before they are compared.
///
/// ```
/// use splinefig::diff::{AlphaBackground, color_delta_on};
/// let clear = [0, 0, 0, 0];
/// let white = [255, 255, 255, 255];
/// // Over white a transparent pixel is white; over the checkerboard it is grey here.
/// assert_eq!(color_delta_on(clear, white, 0, 0, AlphaBackground::White), 0.0);
/// assert_ne!(color_delta_on(clear, white, 8, 0, AlphaBackground::Checkerboard), 0.0);
/// ```
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AlphaBackground {
    /// White, as pixelmatch: a transparent pixel equals an opaque white one.
    #[default]
    #[cfg_attr(feature = "cli", value(help = "White, as pixelmatch"))]
    White,
    /// An 8-pixel checkerboard of 255 and 204 grey: transparency itself shows.
    #[cfg_attr(feature = "cli", value(help = "An 8-pixel grey checkerboard"))]
    Checkerboard,
}

/// How to compare.
///
/// ```
/// let strict = splinefig::DiffOptions { threshold: 0.0, include_aa: true, ..Default::default() };
/// assert_eq!(splinefig::DiffOptions::default().threshold, 0.1);
/// assert!(strict.include_aa);
/// ```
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
///
/// ```
/// use splinefig::{DiffOptions, Image, compare};
/// let a = Image::from_rgba8(2, 1, vec![0, 0, 0, 255, 0, 0, 0, 255]).unwrap();
/// let b = Image::from_rgba8(2, 1, vec![0, 0, 0, 255, 255, 0, 0, 255]).unwrap();
/// let c = compare(&a, &b, &DiffOptions::default());
/// assert_eq!((c.diff_pixels, c.total_pixels), (1, 2));
/// assert_eq!(c.bbox, Some([1, 0, 1, 0]));
/// assert_eq!(c.max_channel_delta, 255);
/// ```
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
    /// Largest absolute difference of any channel (0-255) over the compared pixels, both
    /// blended over the alpha background as for the counts.
    pub max_channel_delta: u8,
    /// Pixels of the overlap whose stored RGBA values differ at all, even where they look
    /// the same once blended (transparent white against opaque white over white): zero
    /// only when the overlap is identical.
    pub changed_pixels: u64,
    /// Root mean square channel difference (0-255 scale) over the compared pixels, taken
    /// as RGBA after blending over the alpha background (so alpha adds nothing): what is
    /// seen, the same basis as the counts.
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

    /// Peak signal-to-noise ratio in dB, `20 log10(255 / rms)`; `None` when `rms` is 0 (the
    /// images look the same).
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
///
/// ```
/// use splinefig::diff::{MAX_YIQ_DELTA, color_delta};
/// let d = color_delta([0, 0, 0, 255], [255, 255, 255, 255], 0, 0);
/// assert!(d > 0.0 && d <= MAX_YIQ_DELTA); // black against white, the first darker
/// assert_eq!(color_delta([9, 9, 9, 255], [9, 9, 9, 255], 0, 0), 0.0);
/// ```
pub fn color_delta(p: [u8; 4], q: [u8; 4], x: u32, y: u32) -> f64 {
    color_delta_on(p, q, x, y, AlphaBackground::White)
}

/// [`color_delta`] with translucent pixels blended over `on`.
///
/// ```
/// use splinefig::diff::{AlphaBackground, color_delta_on};
/// let half_black = [0, 0, 0, 128];
/// assert!(color_delta_on(half_black, [255; 4], 0, 0, AlphaBackground::White).abs() > 0.0);
/// ```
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
///
/// ```
/// use splinefig::{DiffOptions, Image, compare};
///
/// let white = Image::from_rgba8(2, 1, vec![255; 8]).unwrap();
/// let mut one_red = white.clone();
/// one_red.data[4..8].copy_from_slice(&[255, 0, 0, 255]);
/// let c = compare(&white, &one_red, &DiffOptions::default());
/// assert_eq!((c.diff_pixels, c.total_pixels), (1, 2));
/// ```
pub fn compare(expected: &Image, actual: &Image, opts: &DiffOptions) -> Comparison {
    let mut c = Comparer::new(expected, actual, opts);
    let (w, h) = (c.w, c.h);
    for y in 0..h {
        let row_e = &expected.data[4 * (y * expected.width) as usize..][..4 * w as usize];
        let row_a = &actual.data[4 * (y * actual.width) as usize..][..4 * w as usize];
        // Without a diff image, equal pixels need nothing: equal rows and runs of 16 equal
        // pixels are skipped with one memory comparison each.
        if c.out.is_none() && !c.any_ignore && row_e == row_a {
            c.compared += u64::from(w);
            continue;
        }
        let mut x = 0u32;
        while x < w {
            if !c.any_ignore && x.is_multiple_of(16) && x + 16 <= w {
                let j = 4 * x as usize;
                if row_e[j..j + 64] == row_a[j..j + 64] {
                    c.equal_run(&row_e[j..j + 64], x, y);
                    x += 16;
                    continue;
                }
            }
            let j = 4 * x as usize;
            let pe: [u8; 4] = [row_e[j], row_e[j + 1], row_e[j + 2], row_e[j + 3]];
            let pa: [u8; 4] = [row_a[j], row_a[j + 1], row_a[j + 2], row_a[j + 3]];
            c.pixel(pe, pa, x, y);
            x += 1;
        }
    }
    c.finish()
}

/// One comparison under way: the images, the options, the diff image being drawn and the
/// counts so far.
struct Comparer<'a> {
    expected: &'a Image,
    actual: &'a Image,
    opts: &'a DiffOptions,
    /// The overlap's size.
    w: u32,
    h: u32,
    /// The union's size (the diff image's).
    uw: u32,
    uh: u32,
    max_delta: f64,
    any_ignore: bool,
    mask: bool,
    out: Option<Vec<u8>>,
    /// Unchanged pixels are mostly one colour (the background): the last fade.
    last_faded: Option<(u32, [u8; 4])>,
    diff: u64,
    aa: u64,
    ignored: u64,
    bbox: Option<[u32; 4]>,
    max_channel: u8,
    sq_sum: f64,
    compared: u64,
    /// Pixels of the overlap whose stored RGBA values differ at all.
    changed: u64,
}

impl<'a> Comparer<'a> {
    fn new(expected: &'a Image, actual: &'a Image, opts: &'a DiffOptions) -> Comparer<'a> {
        let (uw, uh) = (
            expected.width.max(actual.width),
            expected.height.max(actual.height),
        );
        Comparer {
            expected,
            actual,
            opts,
            w: expected.width.min(actual.width),
            h: expected.height.min(actual.height),
            uw,
            uh,
            max_delta: MAX_YIQ_DELTA * opts.threshold * opts.threshold,
            any_ignore: !opts.ignore.is_empty() || opts.ignore_mask.is_some(),
            mask: opts.style == DiffStyle::Mask,
            // The overlay covers the union of both areas.
            out: opts
                .want_image
                .then(|| vec![0u8; 4 * (uw as usize) * (uh as usize)]),
            last_faded: None,
            diff: 0,
            aa: 0,
            ignored: 0,
            bbox: None,
            max_channel: 0,
            sq_sum: 0.0,
            compared: 0,
            changed: 0,
        }
    }

    fn ignored_at(&self, x: u32, y: u32) -> bool {
        self.opts
            .ignore
            .iter()
            .any(|r| x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3])
            || self.opts.ignore_mask.as_ref().is_some_and(|m| {
                x < m.width && y < m.height && {
                    let p = m.pixel(x, y);
                    p[3] >= 128 && p[..3].iter().any(|&c| c >= 128)
                }
            })
    }

    fn mark(&mut self, x: u32, y: u32) {
        self.bbox = Some(match self.bbox {
            None => [x, y, x, y],
            Some([x1, y1, x2, y2]) => [x1.min(x), y1.min(y), x2.max(x), y2.max(y)],
        });
    }

    /// An unchanged pixel in the diff image: pixelmatch's grey, or nothing in a mask.
    #[inline]
    fn fade(&self, p: [u8; 4]) -> [u8; 4] {
        if self.mask {
            [0, 0, 0, 0]
        } else {
            faded(p, self.opts.fade)
        }
    }

    /// [`Self::fade`] of an opaque pixel, remembered for the next one of its colour.
    #[inline]
    fn fade_cached(&mut self, p: [u8; 4]) -> [u8; 4] {
        let key = u32::from_ne_bytes(p);
        match self.last_faded {
            Some((k, f)) if k == key && p[3] == 255 => f,
            _ => {
                let f = self.fade(p);
                self.last_faded = Some((key, f));
                f
            }
        }
    }

    #[inline]
    fn put(&mut self, x: u32, y: u32, colour: [u8; 4]) {
        let uw = self.uw as usize;
        if let Some(o) = self.out.as_mut() {
            let oi = 4 * (y as usize * uw + x as usize);
            o[oi..oi + 4].copy_from_slice(&colour);
        }
    }

    /// 16 equal pixels from `(x, y)`; with a diff image, the common case of one colour (the
    /// background) is one faded value written 16 times.
    fn equal_run(&mut self, run: &[u8], x: u32, y: u32) {
        self.compared += 16;
        if self.out.is_none() {
            return;
        }
        let first = [run[0], run[1], run[2], run[3]];
        if first[3] == 255 && run.chunks_exact(4).all(|p| p == first) {
            let f = self.fade_cached(first);
            for k in 0..16 {
                self.put(x + k, y, f);
            }
        } else {
            for (k, p) in run.chunks_exact(4).enumerate() {
                let f = self.fade([p[0], p[1], p[2], p[3]]);
                self.put(x + k as u32, y, f);
            }
        }
    }

    /// One pixel of the overlap: `pe` expected, `pa` actual.
    fn pixel(&mut self, pe: [u8; 4], pa: [u8; 4], x: u32, y: u32) {
        let same = pe == pa;
        self.compared += 1;
        let ignore_here = self.any_ignore && self.ignored_at(x, y);
        if same && !ignore_here {
            if self.out.is_some() {
                let f = self.fade_cached(pe);
                self.put(x, y, f);
            }
            return;
        }
        if !same {
            // The statistics of what is seen: both pixels blended over the background, as
            // the counts are (fully transparent white and fully transparent black are the
            // same pixel; opaque pixels are their own values).
            self.changed += 1;
            let on = self.opts.alpha_background;
            let (be, ba) = (blended(pe, x, y, on), blended(pa, x, y, on));
            let d = [0, 1, 2].map(|k| (be[k] - ba[k]).abs());
            let m = d[0].max(d[1]).max(d[2]).round().min(255.0) as u8;
            self.max_channel = self.max_channel.max(m);
            self.sq_sum += d.iter().map(|v| v * v).sum::<f64>();
        }
        if ignore_here {
            self.ignored += 1;
            let f = self.fade(pe);
            self.put(x, y, f);
            return;
        }
        let opts = self.opts;
        let on = opts.alpha_background;
        let opaque = |c: [u8; 3]| [c[0], c[1], c[2], 255];
        let delta = color_delta_on(pe, pa, x, y, on);
        let colour = if delta.abs() > self.max_delta {
            if !opts.include_aa
                && (is_antialiased(self.expected, x, y, self.actual, on)
                    || is_antialiased(self.actual, x, y, self.expected, on))
            {
                self.aa += 1;
                if self.mask {
                    [0, 0, 0, 0]
                } else {
                    opaque(opts.aa_color)
                }
            } else {
                self.diff += 1;
                self.mark(x, y);
                match opts.diff_color_alt {
                    Some(alt) if delta < 0.0 => opaque(alt),
                    _ => opaque(opts.diff_color),
                }
            }
        } else {
            self.fade(pe)
        };
        self.put(x, y, colour);
    }

    /// The counts and the diff image; outside the overlap every pixel differs.
    fn finish(mut self) -> Comparison {
        let (expected, actual) = (self.expected, self.actual);
        let size_mismatch = (expected.width, expected.height) != (actual.width, actual.height);
        if size_mismatch {
            let c = self.opts.diff_color;
            for y in 0..self.uh {
                for x in 0..self.uw {
                    if x < self.w && y < self.h {
                        continue;
                    }
                    self.diff += 1;
                    self.mark(x, y);
                    self.put(x, y, [c[0], c[1], c[2], 255]);
                }
            }
        }
        let rms = if self.compared == 0 {
            0.0
        } else {
            (self.sq_sum / (4.0 * self.compared as f64)).sqrt()
        };
        let image = match self.out {
            Some(data) if self.diff > 0 || size_mismatch => Some(style_image(
                Image {
                    width: self.uw,
                    height: self.uh,
                    data: data.into(),
                },
                expected,
                actual,
                self.opts.style,
            )),
            _ => None,
        };
        Comparison {
            diff_pixels: self.diff,
            aa_pixels: self.aa,
            ignored_pixels: self.ignored,
            total_pixels: u64::from(self.uw) * u64::from(self.uh),
            bbox: self.bbox,
            max_channel_delta: self.max_channel,
            changed_pixels: self.changed,
            rms,
            size_mismatch,
            image,
        }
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

#[cfg(test)]
mod tests;
