//! `render A B C D --panels 2x2`: the panel flags and the run that draws several point
//! files as one figure.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;

use super::UsageError;
use super::render::RenderArgs;
use crate::panels::{
    LabelWeight, Panel, PanelBy, PanelGrid, PanelLabels, PanelLegend, PanelOrder, Share,
    split_by_series,
};
use crate::style::Length;
use crate::util::escape::escape_controls;

/// The flags of a panel figure.
#[derive(Clone, Debug, Args)]
pub struct PanelArgs {
    /// Draw the point files as the panels of one figure, in a grid of ROWSxCOLS cells
    /// (2x2, 1x3); several files without it get a grid as square as it can be.
    #[arg(long, value_name = "ROWSxCOLS", help_heading = "Panels")]
    pub panels: Option<PanelGrid>,

    /// What makes a panel: each point file (the default), or each series of one file, or
    /// each value of its --group column; without --panels the grid is chosen (in a note).
    #[arg(long, value_enum, value_name = "WHAT", help_heading = "Panels")]
    pub panel_by: Option<PanelBy>,

    /// The order the files fill the cells in: row by row (reading order) or column by
    /// column.
    #[arg(long, value_enum, value_name = "ORDER", default_value_t = PanelOrder::Row, help_heading = "Panels")]
    pub panel_order: PanelOrder,

    /// Panels sharing the x axis (one window, tick labels on the bottom panels):
    /// none, all, or each row or column.
    #[arg(long, value_enum, value_name = "PANELS", default_value_t = Share::None, help_heading = "Panels")]
    pub share_x: Share,

    /// Panels sharing the y axis (one window, tick labels on the left panels).
    #[arg(long, value_enum, value_name = "PANELS", default_value_t = Share::None, help_heading = "Panels")]
    pub share_y: Share,

    /// Extra space between panels: pixels, or with a unit (2mm) [default: 0; each panel
    /// keeps its own margin]
    #[arg(long, value_name = "LENGTH", help_heading = "Panels", value_parser = Length::parse)]
    pub panel_gap: Option<Length>,

    /// A legend per panel (as --legend draws it), or one legend below the panels for the
    /// whole figure, each series name once.
    #[arg(long, value_enum, value_name = "WHERE", default_value_t = PanelLegend::Panel, help_heading = "Panels")]
    pub panel_legend: PanelLegend,

    /// The panels' letters, at each panel's top left: (a), (A), (i), or none.
    #[arg(long, value_enum, value_name = "LETTERS", default_value_t = PanelLabels::Lower, help_heading = "Panels")]
    pub panel_labels: PanelLabels,

    /// The letters' weight: bold (as journals letter panels) or the weight of the other
    /// text.
    #[arg(long, value_enum, value_name = "WEIGHT", default_value_t = LabelWeight::Bold, help_heading = "Panels")]
    pub panel_label_weight: LabelWeight,

    /// Each panel's title, in panel order, separated by commas (default: the file's name;
    /// an empty one leaves the panel untitled). --title titles the whole figure.
    #[arg(
        long,
        value_name = "T1,T2,...",
        value_delimiter = ',',
        help_heading = "Panels"
    )]
    pub panel_titles: Option<Vec<String>>,
}

impl PanelArgs {
    /// Sets `grid`'s order, sharing, letters, legend and gap (`dpi` turns the gap into
    /// pixels) from the flags.
    fn set_grid(&self, grid: &mut PanelGrid, dpi: f64) {
        grid.order = self.panel_order;
        grid.share_x = self.share_x;
        grid.share_y = self.share_y;
        grid.labels = self.panel_labels;
        grid.label_weight = self.panel_label_weight;
        grid.legend = self.panel_legend;
        grid.gap = self.panel_gap.map_or(0.0, |g| g.to_px(dpi));
    }

    /// True when a panel flag other than the defaults was given.
    fn any_given(&self) -> bool {
        self.panels.is_some()
            || self.panel_by.is_some()
            || self.panel_order != PanelOrder::Row
            || self.share_x != Share::None
            || self.share_y != Share::None
            || self.panel_gap.is_some()
            || self.panel_labels != PanelLabels::Lower
            || self.panel_legend != PanelLegend::Panel
            || self.panel_label_weight != LabelWeight::Bold
            || self.panel_titles.is_some()
    }
}

/// The spelling of the legend's place, `--legend figure` and `--legend panel`
/// (also `--legend=figure`), in the `render` and `batch` arguments: `--legend` itself is a
/// switch, so the word after it is taken as the place before clap reads it, as
/// `--legend --panel-legend WORD`. Arguments after `--` are left alone. A point file named
/// `figure` or `panel` beside such a word is said in a note (write `./figure` for it).
pub(super) fn legend_words(args: Vec<std::ffi::OsString>) -> Vec<std::ffi::OsString> {
    const WORDS: [&str; 2] = ["figure", "panel"];
    let command = args.get(1).and_then(|a| a.to_str());
    if !matches!(command, Some("render" | "batch")) {
        return args;
    }
    let mut out = Vec::with_capacity(args.len() + 1);
    let mut rest = args.into_iter().peekable();
    let place = |word: &str, out: &mut Vec<std::ffi::OsString>| {
        if std::path::Path::new(word).exists() {
            say!(
                "note: `--legend {word}` is read as the legend's place (--panel-legend {word}); write ./{word} for the point file named {word}"
            );
        }
        out.push("--legend".into());
        out.push(format!("--panel-legend={word}").into());
    };
    while let Some(a) = rest.next() {
        let word = match a.to_str() {
            Some("--") => {
                out.push(a);
                out.extend(rest.by_ref());
                break;
            }
            Some("--legend") => rest
                .peek()
                .and_then(|n| n.to_str())
                .filter(|w| WORDS.contains(w))
                .map(str::to_string),
            Some(s) => s
                .strip_prefix("--legend=")
                .filter(|w| WORDS.contains(w))
                .map(str::to_string),
            None => None,
        };
        match word {
            Some(w) => {
                if a.to_str() == Some("--legend") {
                    rest.next();
                }
                place(&w, &mut out);
            }
            None => out.push(a),
        }
    }
    out
}

/// True when `render` draws panels: more than one file, a folder, or `--panels`.
pub(super) fn wanted(args: &RenderArgs) -> bool {
    !args.more.is_empty()
        || args.panel.panels.is_some()
        || args.panel.panel_by.is_some()
        || args.input.file.is_dir()
}

/// The point files `render` was given: each file as it is (`-` too), each folder's point
/// files and each glob pattern's matches as `batch` takes them, in order; a folder is said
/// in a note with its count.
fn listed_files(args: &RenderArgs) -> anyhow::Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for input in std::iter::once(&args.input.file).chain(&args.more) {
        let text = input.to_string_lossy();
        let pattern = !input.exists() && crate::batch::has_glob(&text);
        if !input.is_dir() && !pattern {
            files.push(input.clone());
            continue;
        }
        let found = crate::batch::point_files(std::slice::from_ref(input), false)?;
        if !args.quiet {
            say!(
                "note: {}: {} point file{} as panels, in the order of their names",
                escape_controls(&text),
                found.len(),
                if found.len() == 1 { "" } else { "s" }
            );
        }
        files.extend(found.into_iter().map(|(path, _)| path));
    }
    Ok(files)
}

/// A usage error for panel flags given to a render of one file without `--panels`.
pub(super) fn refuse_lone_flags(args: &RenderArgs) -> Result<(), UsageError> {
    if args.panel.any_given() {
        return Err(UsageError(
            "the panel flags (--share-x, --panel-labels, --legend figure...) need --panels ROWSxCOLS or more than one point file"
                .into(),
        ));
    }
    Ok(())
}

/// What `batch` makes of the panel flags: `None` (one figure per file) without
/// `--panel-by file` or `--panels`, where the other panel flags are an error; else contact
/// sheets, with the grid `--panels` fixes (if any) and the sharing, letters, order, legend
/// and gap every sheet takes (`dpi` turns `--panel-gap` into pixels).
#[allow(clippy::type_complexity)]
pub(super) fn contact_sheets(
    args: &PanelArgs,
    sharded: bool,
    dpi: f64,
) -> Result<Option<(Option<(usize, usize)>, PanelGrid)>, UsageError> {
    let sheets = match args.panel_by {
        Some(PanelBy::File) => true,
        Some(by @ (PanelBy::Series | PanelBy::Group)) => {
            let what = by.word();
            return Err(UsageError(format!(
                "batch --panel-by {what} is not built: batch --panel-by file draws each folder's files as one contact sheet, and render FILE --panel-by {what} draws one file's {what} as panels"
            )));
        }
        None => args.panels.is_some(),
    };
    if !sheets {
        if args.any_given() {
            return Err(UsageError(
                "the panel flags (--share-x, --panel-labels, --legend figure...) of batch need --panel-by file: one contact sheet of the files of each folder".into(),
            ));
        }
        return Ok(None);
    }
    if args.panel_titles.is_some() {
        return Err(UsageError(
            "--panel-titles does not go with batch --panel-by file: each panel of a contact sheet is titled with its file's name".into(),
        ));
    }
    if sharded {
        return Err(UsageError(
            "--shard does not go with --panel-by file: a contact sheet draws a whole folder, and shards split its files".into(),
        ));
    }
    let mut grid = PanelGrid::new(1, 1);
    args.set_grid(&mut grid, dpi);
    Ok(Some((args.panels.as_ref().map(|g| (g.rows, g.cols)), grid)))
}

/// One panel's points, the title it takes by default, and its colour when it is one series
/// of a file (the colour that series has in the whole file).
struct Source {
    points: crate::PointFile,
    title: Option<String>,
    series: Option<usize>,
}

/// The panels' points: one per file, or one per series (or `--group` value) of one file,
/// titled by `names` (`--names`) where given.
fn sources(
    args: &RenderArgs,
    read: &crate::ReadOptions,
    names: &[String],
) -> anyhow::Result<Vec<Source>> {
    let files = listed_files(args)?;
    let by = args.panel.panel_by.unwrap_or_default();
    if by == PanelBy::File {
        return files
            .iter()
            .map(|f| {
                Ok(Source {
                    points: crate::read_points(f, read)?,
                    title: f
                        .file_stem()
                        .map(|s| s.to_string_lossy().into_owned())
                        .filter(|s| !s.is_empty() && s != "-"),
                    series: None,
                })
            })
            .collect();
    }
    let what = by.word();
    if files.len() > 1 {
        return Err(UsageError(format!(
            "--panel-by {what} makes the panels of one point file, and {} were given (--panel-by file makes one panel per file)",
            files.len()
        ))
        .into());
    }
    if by == PanelBy::Group && read.group.is_none() {
        return Err(UsageError(
            "--panel-by group needs --group COLUMN: the column whose values make the panels".into(),
        )
        .into());
    }
    let file = crate::read_points(&files[0], read)?;
    // --names renames the file's series: their panels' titles too.
    Ok(split_by_series(&file)
        .into_iter()
        .map(|(name, k, points)| Source {
            points,
            title: Some(names.get(k).cloned().unwrap_or(name)),
            series: Some(k),
        })
        .collect())
}

/// Warns that a style file's `[panel.N]` sections do nothing where no panels are drawn.
pub(super) fn warn_unused_sections(style_file: Option<&std::path::Path>, command: &str) {
    let Some(path) = style_file else { return };
    if let Ok(file) = crate::options::StyleFile::read(path)
        && !file.panels.is_empty()
    {
        say!(
            "warning: {}: its [panel.N] sections apply to the panels of a panel figure (render --panels), not to {command}: not used",
            escape_controls(&path.display().to_string())
        );
    }
}

/// The style file's `[panel.N]` sections, each with the file's own keys; an error for a
/// section past the `n` panels.
#[allow(clippy::type_complexity)]
fn panel_sections(
    args: &RenderArgs,
    n: usize,
) -> anyhow::Result<
    Vec<(
        usize,
        (Vec<crate::options::Setting>, Vec<crate::options::Setting>),
    )>,
> {
    let Some(path) = &args.style.style_file else {
        return Ok(Vec::new());
    };
    let file = crate::options::StyleFile::read(path)?;
    if let Some((k, _)) = file.panels.iter().find(|(k, _)| *k > n) {
        return Err(UsageError(format!(
            "{}: [panel.{k}], but the figure has {n} panel{}",
            path.display(),
            if n == 1 { "" } else { "s" }
        ))
        .into());
    }
    Ok(file
        .panels
        .iter()
        .map(|(k, keys)| (*k, (file.settings.clone(), keys.clone())))
        .collect())
}

/// The grid given, or one chosen for `n` panels (said in a note).
fn grid_for(args: &RenderArgs, n: usize, what: &str) -> anyhow::Result<PanelGrid> {
    let grid = match args.panel.panels.clone() {
        Some(g) => g,
        None => {
            let g = PanelGrid::for_count(n);
            if !args.quiet {
                say!(
                    "note: {n} {what}: a {}x{} grid of panels (--panels ROWSxCOLS chooses another)",
                    g.rows,
                    g.cols
                );
            }
            g
        }
    };
    if n > grid.rows * grid.cols {
        return Err(UsageError(format!(
            "{n} {what} for --panels {}x{}, which has {} cells",
            grid.rows,
            grid.cols,
            grid.rows * grid.cols
        ))
        .into());
    }
    if let Some(titles) = &args.panel.panel_titles
        && titles.len() > n
    {
        return Err(UsageError(format!(
            "--panel-titles gives {} titles for {n} panels",
            titles.len()
        ))
        .into());
    }
    Ok(grid)
}

/// `render FILE MORE... [--panels RxC]`: each file (or each series of one file) a panel
/// of one figure.
pub(super) fn run(args: &RenderArgs, format: crate::OutputFormat) -> anyhow::Result<()> {
    let mut page = args.style.style().map_err(UsageError)?;
    page.validate()?;
    let mut fit_args = args.input.fit.clone();
    fit_args.take_style_keys(&mut page);
    let mut read = fit_args.read_options();
    read.label_column = page.labels.as_ref().and_then(|l| l.column());
    let options = fit_args.fit_options().map_err(UsageError)?;
    let sources = sources(args, &read, &page.names)?;
    let what = match args.panel.panel_by.unwrap_or_default() {
        PanelBy::File => "point files",
        PanelBy::Series => "series",
        PanelBy::Group => "groups",
    };
    let mut grid = grid_for(args, sources.len(), what)?;
    args.panel.set_grid(&mut grid, page.dpi);
    let print = |n: crate::Notice<'_>| super::render::say_notice(n, args.quiet, fit_args.verbose);
    let sections = panel_sections(args, sources.len())?;
    if sources.iter().any(|s| s.series.is_some()) && page.names.len() > sources.len() {
        let unused: Vec<String> = page.names[sources.len()..]
            .iter()
            .map(|n| format!("\"{}\"", escape_controls(n)))
            .collect();
        print(crate::Notice::Warning(&format!(
            "--names gives {} names for {} series: {} not used",
            page.names.len(),
            sources.len(),
            unused.join(", ")
        )));
    }
    let mut panels = Vec::with_capacity(sources.len());
    for (i, source) in sources.into_iter().enumerate() {
        let section = sections.iter().find(|(n, _)| *n == i + 1);
        let mut style = match section {
            // A [panel.N] section over the file's keys and the flags.
            Some((_, (file, keys))) => {
                let flags = [args.style.settings.clone(), keys.clone()].concat();
                crate::options::resolve(file, &flags)?
            }
            None => page.clone(),
        };
        let own_title = section.and_then(|(_, (_, keys))| {
            keys.iter()
                .rev()
                .find(|s| s.name == "title")
                .map(|s| s.value.clone())
        });
        style.title = match (&args.panel.panel_titles, own_title) {
            (_, Some(t)) => Some(t),
            (Some(t), None) => t.get(i).filter(|t| !t.is_empty()).cloned(),
            (None, None) => source.title,
        };
        // A series keeps its name (--names names the file's series) and its colour of the
        // whole file: panel k is drawn as series k was.
        if let Some(k) = source.series
            && !page.names.is_empty()
            && style.names == page.names
        {
            style.names = page.names.get(k).cloned().into_iter().collect();
        }
        if let Some(k) = source.series {
            let colors = if page.stroke_colors.is_empty() {
                page.palette.colors()
            } else {
                &page.stroke_colors
            };
            if page.palette != crate::style::Palette::Grey || !page.stroke_colors.is_empty() {
                style.stroke_colors = vec![colors[k % colors.len()]];
            }
        }
        let fitted = crate::Figure::from_points_file(source.points)
            .with_style(style)
            .fit(options)
            .into_fitted(None)?;
        fitted.fit_notices(print);
        panels.push(Panel { figure: fitted });
    }
    let figure = crate::panels::layout(&panels, &grid, &page)
        .with_context(|| format!("laying out {} panels", panels.len()))?;
    for w in &figure.list.warnings {
        print(crate::Notice::Warning(w));
    }
    for n in &figure.list.notes {
        print(crate::Notice::Note(n));
    }
    for n in &figure.list.routine {
        print(crate::Notice::Routine(n));
    }
    let bytes = figure.encode(format)?;
    crate::util::output::write_atomic(&args.output, &bytes)?;
    Ok(())
}
