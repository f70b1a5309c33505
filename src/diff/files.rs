//! Comparing two files: the report (JSON shape of diff --json), the diff image written, the text summary, masks and ignore rectangles.

use crate::diff::{
    DiffStyle, Instant, METRIC, Path, VectorKind, check_size, checked_dimensions, decode_image,
    header_dimensions, normalize_pdf, rasterize_noted, read, vector_size,
};
use crate::error::{Error, Result};
use crate::util::limits::{MAX_PIXELS, MAX_SIDE};
use crate::{Comparison, DiffOptions, Image, compare};
use serde::Serialize;

/// Pass/fail budget: the images are "within tolerance" when every given limit holds;
/// with none given, when no pixel differs.
///
/// ```
/// use splinefig::{DiffOptions, Image, compare, diff::DiffBudget};
/// let a = Image::from_rgba8(2, 1, vec![0, 0, 0, 255, 0, 0, 0, 255]).unwrap();
/// let b = Image::from_rgba8(2, 1, vec![0, 0, 0, 255, 255, 0, 0, 255]).unwrap();
/// let c = compare(&a, &b, &DiffOptions::default());
/// assert!(DiffBudget { max_diff_pixels: Some(1), max_diff_ratio: None }.allows(&c));
/// assert!(!DiffBudget::default().allows(&c));
/// ```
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
///
/// ```
/// use splinefig::{DiffOptions, DiffResult, Image, diff::DiffBudget, diff_files};
/// let dir = tempfile::tempdir()?;
/// let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
/// Image::new(3, 2).unwrap().save(&a)?;
/// Image::new(3, 2).unwrap().save(&b)?;
/// let r = diff_files(&a, &b, &DiffOptions::default(), DiffBudget::default(), None)?;
/// // Same bytes: not even decoded for a pixel comparison.
/// assert_eq!((r.result, r.diff_pixels, r.total_pixels), (DiffResult::Identical, 0, 6));
/// assert_eq!((r.expected.width, r.expected.height), (3, 2));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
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
    /// What the comparison left out and why: the external references of a vector file
    /// (never read). Absent from the JSON when there is none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<String>,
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
///
/// ```
/// use splinefig::{DiffOptions, Image, diff::DiffBudget, diff_files};
/// let dir = tempfile::tempdir()?;
/// let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
/// Image::new(3, 2).unwrap().save(&a)?;
/// Image::new(5, 2).unwrap().save(&b)?;
/// let r = diff_files(&a, &b, &DiffOptions::default(), DiffBudget::default(), None)?;
/// assert_eq!((r.actual.width, r.reason), (5, "size-mismatch"));
/// assert!(r.actual.path.ends_with("b.png"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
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
///
/// ```
/// use splinefig::{DiffOptions, Image, diff::DiffBudget, diff_files};
/// let dir = tempfile::tempdir()?;
/// let a = dir.path().join("a.png");
/// Image::new(3, 2).unwrap().save(&a)?;
/// let t = diff_files(&a, &a, &DiffOptions::default(), DiffBudget::default(), None)?.timing_ms;
/// assert!(t.total >= t.decode && t.decode >= 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct DiffTiming {
    /// Reading and decoding both files.
    pub decode: f64,
    /// Comparing pixels (and building the diff image).
    pub compare: f64,
    /// Everything.
    pub total: f64,
}
/// Compares two image files: byte-identical files answer at once (only their headers are
/// read); otherwise both are decoded in parallel and compared. The diff image, if any, is
/// written atomically to `diff_out` when the images differ.
///
/// ```
/// use splinefig::{DiffOptions, DiffResult, Image, diff::DiffBudget, diff_files};
///
/// let dir = tempfile::tempdir()?;
/// let (a, b) = (dir.path().join("a.png"), dir.path().join("b.png"));
/// Image::from_rgba8(1, 1, vec![0, 0, 0, 255]).unwrap().save(&a)?;
/// Image::from_rgba8(1, 1, vec![255, 255, 255, 255]).unwrap().save(&b)?;
/// let report = diff_files(&a, &b, &DiffOptions::default(), DiffBudget::default(), None)?;
/// assert_eq!(report.result, DiffResult::Fail);
/// assert_eq!(report.diff_pixels, 1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn diff_files(
    expected: &Path,
    actual: &Path,
    opts: &DiffOptions,
    budget: DiffBudget,
    diff_out: Option<&Path>,
) -> Result<DiffReport> {
    let (report, write_error) =
        diff_files_writing(expected, actual, opts, budget, diff_out, &|path, png| {
            crate::util::output::write_atomic(path, png)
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
    let base = |e: ImageInfo, a: ImageInfo| identical_report(opts, e, a);
    // SVG and PDF: identical bytes (or, for PDF, identical once dates and IDs are
    // normalised away) answer at once; else both are drawn and compared as pixels.
    let kinds = (VectorKind::of(expected), VectorKind::of(actual));
    let mut drawn: Option<(Image, Image)> = None;
    let mut notes: Vec<String> = Vec::new();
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
            Some(k) => rasterize_noted(k, bytes, path),
            None => decode_image(bytes, path).map(|i| (i, Vec::new())),
        };
        let ((ei, mut en), (ai, an)) = (draw(kinds.0, &eb, expected)?, draw(kinds.1, &ab, actual)?);
        en.extend(an);
        notes = en;
        drawn = Some((ei, ai));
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
    if let Some(out) = diff_out {
        check_diff_image_size(ed, ad, opts.style, out)?;
    }
    let (ei, ai) = match drawn {
        Some(pair) => pair,
        None => decode_both(&eb, expected, &ab, actual)?,
    };
    let decoded = Instant::now();
    let mut r = base(
        info(expected, (ei.width, ei.height)),
        info(actual, (ai.width, ai.height)),
    );
    r.notes = notes;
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
    fill_counts(&mut r, &c, budget);
    if let (Some(img), Some(path)) = (&c.image, diff_out)
        && r.result == DiffResult::Fail
    {
        let png = crate::image::png::encode_png(img, 96.0, crate::image::png::Compression::Fast)?;
        match write(path, &png) {
            Ok(()) => r.diff_image = Some(path.display().to_string()),
            Err(e) => write_error = Some(e),
        }
    }
    r.timing_ms.compare = decoded.elapsed().as_secs_f64() * 1e3;
    r.timing_ms.total = ms(start);
    Ok((r, write_error))
}
/// The report of two identical files, to be adjusted by the caller.
fn identical_report(opts: &DiffOptions, expected: ImageInfo, actual: ImageInfo) -> DiffReport {
    DiffReport {
        schema: 1,
        result: DiffResult::Identical,
        reason: "identical-bytes",
        metric: METRIC,
        threshold: opts.threshold,
        include_aa: opts.include_aa,
        expected,
        actual,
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
        notes: Vec::new(),
    }
}

/// Refuses, before anything is decoded, a diff image of images `e` and `a` (sizes)
/// beyond the limits.
fn check_diff_image_size(e: (u32, u32), a: (u32, u32), style: DiffStyle, out: &Path) -> Result<()> {
    let (uw, uh) = (e.0.max(a.0), e.1.max(a.1));
    let panels = if style == DiffStyle::SideBySide { 3 } else { 1 };
    check_size(uw.saturating_mul(panels), uh, out).map_err(|_| {
        Error::LimitExceeded(format!(
            "the {}diff image would be {}x{uh} pixels, beyond the limits ({MAX_SIDE} a side, {MAX_PIXELS} in all){}",
            if panels == 3 { "side-by-side " } else { "" },
            u64::from(uw) * u64::from(panels),
            if panels == 3 { "; use --diff-style overlay or mask" } else { "" }
        ))
    })
}

/// Both images decoded, the expected one on a second thread.
fn decode_both(eb: &[u8], expected: &Path, ab: &[u8], actual: &Path) -> Result<(Image, Image)> {
    let (ei, ai) = std::thread::scope(|s| {
        let e = s.spawn(|| decode_image(eb, expected));
        let a = decode_image(ab, actual);
        (
            e.join()
                .unwrap_or_else(|_| Err(Error::InvalidOption("decoder thread failed".into()))),
            a,
        )
    });
    Ok((ei?, ai?))
}

/// The comparison's counts and verdict in the report.
fn fill_counts(r: &mut DiffReport, c: &Comparison, budget: DiffBudget) {
    r.diff_pixels = c.diff_pixels;
    r.aa_pixels = c.aa_pixels;
    r.ignored_pixels = c.ignored_pixels;
    r.total_pixels = c.total_pixels;
    r.diff_ratio = c.diff_ratio();
    r.bbox = c.bbox;
    r.max_channel_delta = Some(c.max_channel_delta);
    r.rms = Some(c.rms);
    r.psnr_db = c.psnr_db();
    let pass = budget.allows(c);
    (r.result, r.reason) = if c.changed_pixels == 0 && !c.size_mismatch {
        (DiffResult::Identical, "identical-pixels")
    } else if pass {
        (DiffResult::Pass, "within-tolerance")
    } else if c.size_mismatch {
        (DiffResult::Fail, "size-mismatch")
    } else {
        (DiffResult::Fail, "pixels-differ")
    };
}

pub(super) fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The one-paragraph text form of a report.
///
/// ```
/// use splinefig::{DiffOptions, Image, diff::{DiffBudget, report_text}, diff_files};
/// let dir = tempfile::tempdir()?;
/// let a = dir.path().join("a.png");
/// Image::new(3, 2).unwrap().save(&a)?;
/// let r = diff_files(&a, &a, &DiffOptions::default(), DiffBudget::default(), None)?;
/// assert!(report_text(&r).starts_with("identical: identical-bytes"));
/// assert!(report_text(&r).contains("0 of 6 pixels differ"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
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
///
/// ```
/// use splinefig::diff::parse_rect;
/// assert_eq!(parse_rect("10:20-4:8"), Ok([4, 8, 10, 20]));
/// assert!(parse_rect("10,20").is_err());
/// ```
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
///
/// ```
/// use splinefig::{Image, diff::read_mask};
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("mask.png");
/// Image::from_rgba8(1, 1, vec![255, 255, 255, 255]).unwrap().save(&path)?;
/// assert_eq!(read_mask(&path)?.pixel(0, 0), [255, 255, 255, 255]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_mask(path: &Path) -> Result<Image> {
    decode_image(&read(path)?, path)
}
