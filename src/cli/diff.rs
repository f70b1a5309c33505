//! `diff`: its arguments and its run.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::UsageError;
use super::run::{ExitOne, found_differences, install_signal_handler, write_stdout};
use crate::util::escape::escape_controls;

/// `splinefig diff`: two images, or two folders of images.
#[derive(Debug, Args)]
pub struct DiffArgs {
    /// The approved image, or a folder of approved images.
    pub expected: PathBuf,

    /// The image to check, or a folder of new images (compared by relative path).
    pub actual: PathBuf,

    /// Write a diff image here when the images differ.
    #[arg(short = 'o', long = "output", value_name = "DIFF.png")]
    pub output: Option<PathBuf>,

    /// YIQ colour-distance threshold, 0 (exact) to 1.
    #[arg(long, default_value_t = 0.1)]
    pub threshold: f64,

    /// Count anti-aliased pixels as differences.
    #[arg(long)]
    pub include_aa: bool,

    /// Pass with at most N differing pixels.
    #[arg(long, value_name = "N")]
    pub max_diff_pixels: Option<u64>,

    /// Pass with at most this fraction (0-1) of differing pixels.
    #[arg(long, value_name = "R")]
    pub max_diff_ratio: Option<f64>,

    /// Rectangles to ignore, x1:y1-x2:y2 (pixels, inclusive), comma-separated.
    #[arg(long, value_name = "x1:y1-x2:y2,...", value_delimiter = ',', value_parser = crate::diff::parse_rect)]
    pub ignore: Vec<[u32; 4]>,

    /// Ignore the pixels where this image is light and opaque (same size as the images).
    #[arg(long, value_name = "MASK.png")]
    pub ignore_mask: Option<PathBuf>,

    /// Compare images of different sizes on their overlap; the rest counts as different.
    #[arg(long)]
    pub allow_size_mismatch: bool,

    /// How the diff image shows the differences.
    #[arg(long, value_enum, default_value_t = crate::diff::DiffStyle::Overlay)]
    pub diff_style: crate::diff::DiffStyle,

    /// The diff image shows only the differences, transparent elsewhere (pixelmatch's
    /// diffMask; the same as --diff-style mask).
    #[arg(long, conflicts_with = "diff_style")]
    pub diff_mask: bool,

    /// What translucent pixels are blended over: white (pixelmatch's rule, the default) or a
    /// grey checkerboard (a transparent pixel then differs from an opaque white one).
    #[arg(long, value_enum, default_value_t = crate::diff::AlphaBackground::White)]
    pub alpha_background: crate::diff::AlphaBackground,

    /// How strongly unchanged pixels show in the diff image, 0 to 1 (pixelmatch's alpha).
    #[arg(long, value_name = "A", default_value_t = 0.1)]
    pub alpha: f64,

    /// Colour of anti-aliased pixels in the diff image.
    #[arg(long, value_name = "COLOR", value_parser = rgb, default_value = "#ffff00")]
    pub aa_color: [u8; 3],

    /// Colour of differing pixels in the diff image.
    #[arg(long, value_name = "COLOR", value_parser = rgb, default_value = "#ff0000")]
    pub diff_color: [u8; 3],

    /// Colour of the differing pixels that are darker in ACTUAL (default: --diff-color).
    #[arg(long, value_name = "COLOR", value_parser = rgb)]
    pub diff_color_alt: Option<[u8; 3]>,

    /// Report format.
    #[arg(long, value_enum, default_value_t = DiffFormatArg::Text)]
    pub format: DiffFormatArg,

    /// Print nothing; only the exit code tells.
    #[arg(short, long)]
    pub quiet: bool,

    /// Folders: worker threads (default: all cores).
    #[arg(short = 'j', long = "jobs", value_name = "N", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub jobs: Option<u32>,

    /// Folders: write the diff images of the changed images here, mirroring their paths.
    #[arg(long, value_name = "DIR")]
    pub diff_dir: Option<PathBuf>,

    /// Folders: new and deleted images fail the run (exit 1), as pytest-mpl, insta and
    /// Playwright fail on a missing baseline. This is the default; the flag is kept.
    #[arg(long, conflicts_with = "lenient")]
    pub strict: bool,

    /// Folders: images only in ACTUAL (new) pass.
    #[arg(long)]
    pub allow_new: bool,

    /// Folders: images only in EXPECTED (deleted) pass.
    #[arg(long)]
    pub allow_deleted: bool,

    /// Folders: new and deleted images pass (the behaviour before the safe default;
    /// --allow-new and --allow-deleted together).
    #[arg(long)]
    pub lenient: bool,

    /// Folders: write reg-cli's reg.json (with our per-image details under "splinefig").
    #[arg(long, value_name = "FILE.json")]
    pub json: Option<PathBuf>,

    /// Folders: write JUnit XML, one test case per image.
    #[arg(long, value_name = "FILE.xml")]
    pub junit: Option<PathBuf>,

    /// Folders: write one self-contained HTML page of the results (diff images next to it
    /// in FILE-diffs/ unless --diff-dir).
    #[arg(long, value_name = "FILE.html")]
    pub report: Option<PathBuf>,

    /// With --report: put the images into the page as data URIs (one file to mail or upload).
    #[arg(long, requires = "report")]
    pub report_embed: bool,

    /// Folders: copy the changed and new images from ACTUAL over EXPECTED (printing each).
    #[arg(long)]
    pub update: bool,

    /// With --update: also delete the images only in EXPECTED.
    #[arg(long, requires = "update")]
    pub prune: bool,
}

fn rgb(s: &str) -> Result<[u8; 3], String> {
    let c = crate::Color::parse(s)?;
    if c.a != 255 {
        return Err(format!("\"{s}\" is translucent: give an opaque colour"));
    }
    Ok([c.r, c.g, c.b])
}

/// `diff --format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DiffFormatArg {
    /// One line.
    Text,
    /// One JSON object with stable keys.
    Json,
}

impl DiffArgs {
    /// The comparison options (the mask is read by the caller).
    pub fn options(&self) -> crate::DiffOptions {
        crate::DiffOptions {
            threshold: self.threshold,
            include_aa: self.include_aa,
            ignore: self.ignore.clone(),
            ignore_mask: None,
            allow_size_mismatch: self.allow_size_mismatch,
            style: if self.diff_mask {
                crate::diff::DiffStyle::Mask
            } else {
                self.diff_style
            },
            want_image: self.output.is_some(),
            alpha_background: self.alpha_background,
            fade: self.alpha,
            aa_color: self.aa_color,
            diff_color: self.diff_color,
            diff_color_alt: self.diff_color_alt,
        }
    }
}

/// `diff`: the exit code says the result; errors still map to 2.
pub(super) fn run(args: &DiffArgs) -> anyhow::Result<()> {
    install_signal_handler(None);
    let e_dir = check_diff_args(args)?;
    if let Some(out) = &args.output {
        let inputs = [
            Some(args.expected.as_path()),
            Some(args.actual.as_path()),
            args.ignore_mask.as_deref(),
        ];
        crate::util::output::refuse_overwriting_inputs(out, inputs.into_iter().flatten())?;
    }
    let mut options = args.options();
    if let Some(mask) = &args.ignore_mask {
        options.ignore_mask = Some(crate::diff::read_mask(mask)?);
    }
    if e_dir {
        return if super::suite::diff_dirs(args, options)? {
            Err(ExitOne.into())
        } else {
            Ok(())
        };
    }
    let budget = crate::diff::DiffBudget {
        max_diff_pixels: args.max_diff_pixels,
        max_diff_ratio: args.max_diff_ratio,
    };
    let report = crate::diff_files(
        &args.expected,
        &args.actual,
        &options,
        budget,
        args.output.as_deref(),
    )?;
    if report.result == crate::DiffResult::Fail {
        found_differences();
    }
    for n in &report.notes {
        say!("note: {}", escape_controls(n));
    }
    if !args.quiet {
        match args.format {
            super::DiffFormatArg::Json => {
                let json = serde_json::to_string_pretty(&report)?;
                write_stdout(|out| writeln!(out, "{json}"))?;
            }
            super::DiffFormatArg::Text => {
                let text = crate::diff::report_text(&report);
                write_stdout(|out| writeln!(out, "{text}"))?;
            }
        }
    }
    if report.result == crate::DiffResult::Fail {
        // The verdict on stderr too, for callers that capture only stderr.
        if !args.quiet {
            say!(
                "diff: {} and {} differ: {} of {} pixels ({})",
                args.expected.display(),
                args.actual.display(),
                report.diff_pixels,
                report.total_pixels,
                report.reason
            );
        }
        return Err(ExitOne.into());
    }
    Ok(())
}

/// Refuses `diff` arguments that do not fit together (a folder and a file, folder flags for
/// two files, values out of range); returns whether folders are compared.
fn check_diff_args(args: &DiffArgs) -> anyhow::Result<bool> {
    let (e_dir, a_dir) = (args.expected.is_dir(), args.actual.is_dir());
    if e_dir != a_dir {
        let (dir, file) = if e_dir {
            (&args.expected, &args.actual)
        } else {
            (&args.actual, &args.expected)
        };
        let what = if file.exists() {
            "is not"
        } else {
            "does not exist"
        };
        return Err(UsageError(format!(
            "diff compares two images or two folders: {} is a folder but {} {what}",
            dir.display(),
            file.display()
        ))
        .into());
    }
    if !e_dir {
        let flags = super::suite::folder_flags(args);
        let missing: Vec<String> = [&args.expected, &args.actual]
            .into_iter()
            .filter(|p| !p.exists() && p.as_os_str() != "-")
            .map(|p| p.display().to_string())
            .collect();
        if !flags.is_empty() && !missing.is_empty() {
            return Err(UsageError(format!(
                "{} compare folders, but {} {}",
                flags.join(", "),
                missing.join(" and "),
                if missing.len() == 1 {
                    "does not exist"
                } else {
                    "do not exist"
                }
            ))
            .into());
        }
        if !flags.is_empty() {
            return Err(UsageError(format!(
                "{} compare folders; {} and {} are files",
                flags.join(", "),
                args.expected.display(),
                args.actual.display()
            ))
            .into());
        }
    } else if args.output.is_some() {
        return Err(UsageError(
            "-o writes the diff image of one pair; for folders use --diff-dir".into(),
        )
        .into());
    }
    if !(0.0..=1.0).contains(&args.threshold) {
        return Err(UsageError(format!(
            "--threshold must be between 0 and 1, got {}",
            args.threshold
        ))
        .into());
    }
    if !(0.0..=1.0).contains(&args.alpha) {
        return Err(UsageError(format!(
            "--alpha must be between 0 and 1, got {}",
            args.alpha
        ))
        .into());
    }
    if let Some(r) = args.max_diff_ratio
        && !(0.0..=1.0).contains(&r)
    {
        return Err(
            UsageError(format!("--max-diff-ratio must be between 0 and 1, got {r}")).into(),
        );
    }
    Ok(e_dir)
}
