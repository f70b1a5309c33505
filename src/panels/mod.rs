//! Multi-panel figures: several plots in one grid, "(a)", "(b)", "(c)" at their top left,
//! frames aligned in rows and columns, axes shared where asked, one title above them all.
//!
//! Each panel is a [`FittedFigure`] (its curves and its own style), drawn in its cell as a
//! figure of the cell's size would be, with two changes that make a grid read as one
//! figure:
//!
//! - **Aligned frames.** Every panel is laid out once in a cell of an equal share of the
//!   figure, for the room its labels take around its frame. Then a column gets the most
//!   room any of its panels needs on the left and on the right, a row the most above and
//!   below, and every frame the same size, what the rooms leave of the figure (matplotlib's
//!   constrained layout): frames of one column share their left and right edges and those
//!   of one row their top and bottom edges, to the pixel, whatever the widths of their tick
//!   labels, and panels are as close as their labels allow. Each panel is laid out again in
//!   its frame.
//! - **Shared axes** ([`Share`]). A shared axis has one window for its group (the union of
//!   the panels' data, with the data margin; on a log axis in decades), and only the outer
//!   panels keep its tick labels and axis label: the bottom panel of each column for x,
//!   the left panel of each row for y. Unshared axes fit each panel's own data. A shared
//!   flat panel fills its plot (`--aspect fill`): one scale for both axes would give each
//!   panel its own window again.
//!
//! Limits: 3D panels are drawn in their cells, aligned, but never share a window; a panel
//! whose own `--xlim`/`--ylim` cuts its curves is refused (the figure clips one rectangle,
//! not one per panel).

use std::str::FromStr;

use crate::display::{Anchor, DisplayList, Item, PathOp, display_list, text_at};
use crate::error::{Error, Result};
use crate::figure::FittedFigure;
use crate::render::OutputFormat;
use crate::scene::{Scene, build_figure};
use crate::style::Style;
use crate::text::{self, TextStyle};

mod align;
mod grid;
mod legend;
mod share;
mod split;
pub use grid::FigureGrid;
pub use legend::PanelLegend;
pub use split::{PanelBy, split_by_series};

/// The order the panels fill the grid in.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PanelOrder {
    /// Row by row, left to right (reading order).
    #[default]
    Row,
    /// Column by column, top to bottom.
    Column,
}

/// Which panels share an axis: one window for the group, tick labels on the outer panels.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Share {
    /// Every panel fits its own data.
    #[default]
    None,
    /// One window for every panel.
    All,
    /// One window per row of panels.
    Row,
    /// One window per column of panels.
    Column,
}

/// How panels are lettered: `(a)`, `(A)`, `(i)`, or not at all.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PanelLabels {
    /// (a), (b), (c), ...
    #[default]
    #[cfg_attr(feature = "cli", value(name = "a"))]
    Lower,
    /// (A), (B), (C), ...
    #[cfg_attr(feature = "cli", value(name = "A"))]
    Upper,
    /// (i), (ii), (iii), ...
    #[cfg_attr(feature = "cli", value(name = "i"))]
    Roman,
    /// No letters.
    None,
}

impl PanelLabels {
    /// The label of the panel at `index` (0-based), with its parentheses; `None` for
    /// [`PanelLabels::None`].
    ///
    /// ```
    /// use splinefig::panels::PanelLabels;
    /// assert_eq!(PanelLabels::Lower.label(1).as_deref(), Some("(b)"));
    /// assert_eq!(PanelLabels::Upper.label(27).as_deref(), Some("(AB)"));
    /// assert_eq!(PanelLabels::Roman.label(3).as_deref(), Some("(iv)"));
    /// assert_eq!(PanelLabels::None.label(0), None);
    /// ```
    pub fn label(self, index: usize) -> Option<String> {
        let letters = |base: u8| {
            let mut n = index + 1;
            let mut s = Vec::new();
            while n > 0 {
                n -= 1;
                s.push(base + (n % 26) as u8);
                n /= 26;
            }
            s.reverse();
            String::from_utf8_lossy(&s).into_owned()
        };
        let body = match self {
            PanelLabels::Lower => letters(b'a'),
            PanelLabels::Upper => letters(b'A'),
            PanelLabels::Roman => roman(index + 1),
            PanelLabels::None => return None,
        };
        Some(format!("({body})"))
    }
}

/// The weight of the panels' letters.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LabelWeight {
    /// Bold (the embedded DejaVu Sans Bold), as journals letter panels.
    #[default]
    Bold,
    /// The weight of the other text.
    Normal,
}

impl LabelWeight {
    /// `label` laid out at `size` pixels per em in this weight.
    fn shape(self, ts: &TextStyle, label: &str, size: f64) -> text::ShapedText {
        match self {
            LabelWeight::Bold => ts.shape_bold(label, size),
            LabelWeight::Normal => ts.shape_plain(label, size),
        }
    }
}

/// `n` in lowercase Roman numerals.
fn roman(mut n: usize) -> String {
    const PARTS: [(usize, &str); 13] = [
        (1000, "m"),
        (900, "cm"),
        (500, "d"),
        (400, "cd"),
        (100, "c"),
        (90, "xc"),
        (50, "l"),
        (40, "xl"),
        (10, "x"),
        (9, "ix"),
        (5, "v"),
        (4, "iv"),
        (1, "i"),
    ];
    let mut s = String::new();
    for (v, r) in PARTS {
        while n >= v {
            s.push_str(r);
            n -= v;
        }
    }
    s
}

/// The largest grid, in cells.
pub const MAX_PANELS: usize = 400;

/// A grid of panels and how they are drawn together.
///
/// ```
/// use splinefig::panels::{PanelGrid, Share};
/// let grid: PanelGrid = "2x3".parse()?;
/// assert_eq!((grid.rows, grid.cols, grid.share_x), (2, 3, Share::None));
/// assert!("0x2".parse::<PanelGrid>().is_err());
/// # Ok::<(), String>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PanelGrid {
    /// Rows of cells.
    pub rows: usize,
    /// Columns of cells.
    pub cols: usize,
    /// The order panels fill the cells in.
    pub order: PanelOrder,
    /// Which panels share the horizontal axis.
    pub share_x: Share,
    /// Which panels share the vertical axis.
    pub share_y: Share,
    /// Space between neighbouring cells, pixels (each panel keeps its own margin too).
    pub gap: f64,
    /// The panels' letters.
    pub labels: PanelLabels,
    /// The place of the first panel's letter: 0 letters the panels (a), (b), ...; 3
    /// starts at (d), as the second sheet of a contact sheet of three panels a sheet does.
    pub first_label: usize,
    /// The letters' weight.
    pub label_weight: LabelWeight,
    /// The figure's title, above every panel.
    pub title: Option<String>,
    /// A legend per panel, or one for the figure.
    pub legend: PanelLegend,
}

impl PanelGrid {
    /// A grid of `rows` x `cols` cells, filled row by row, nothing shared, lettered (a),
    /// (b), ...
    pub fn new(rows: usize, cols: usize) -> PanelGrid {
        PanelGrid {
            rows,
            cols,
            order: PanelOrder::Row,
            share_x: Share::None,
            share_y: Share::None,
            gap: 0.0,
            labels: PanelLabels::Lower,
            first_label: 0,
            label_weight: LabelWeight::Bold,
            title: None,
            legend: PanelLegend::Panel,
        }
    }

    /// The name of the panel at `index` in messages and SVG ids: its letter, `(b)` (after
    /// [`PanelGrid::first_label`]), else its number.
    pub(crate) fn panel_name(&self, index: usize) -> String {
        let k = index + self.first_label;
        self.labels.label(k).unwrap_or_else(|| format!("{}", k + 1))
    }

    /// The cell `(row, column)` of the panel at `index` in the fill order.
    pub fn cell(&self, index: usize) -> (usize, usize) {
        match self.order {
            PanelOrder::Row => (index / self.cols, index % self.cols),
            PanelOrder::Column => (index % self.rows, index / self.rows),
        }
    }

    /// A grid for `n` panels when none is given: as square as it can be, wider than tall
    /// (1x2, 2x2, 2x3, 3x3, 3x4...).
    ///
    /// ```
    /// use splinefig::panels::PanelGrid;
    /// let shape = |n| { let g = PanelGrid::for_count(n); (g.rows, g.cols) };
    /// assert_eq!([shape(1), shape(2), shape(3), shape(4), shape(6), shape(7)],
    ///     [(1, 1), (1, 2), (1, 3), (2, 2), (2, 3), (3, 3)]);
    /// ```
    pub fn for_count(n: usize) -> PanelGrid {
        let n = n.max(1);
        let cols = (1..=n).find(|c| c * c >= n).unwrap_or(n);
        let rows = n.div_ceil(cols);
        if n <= 3 {
            return PanelGrid::new(1, n);
        }
        PanelGrid::new(rows, cols)
    }
}

impl FromStr for PanelGrid {
    type Err = String;

    /// `ROWSxCOLS`: `2x2`, `1x3`, `3X2`.
    fn from_str(s: &str) -> std::result::Result<PanelGrid, String> {
        let bad = || format!("\"{s}\" is not a grid: expected ROWSxCOLS, such as 2x2 or 1x3");
        let (r, c) = s.trim().split_once(['x', 'X']).ok_or_else(bad)?;
        let (rows, cols): (usize, usize) = (
            r.trim().parse().map_err(|_| bad())?,
            c.trim().parse().map_err(|_| bad())?,
        );
        if rows == 0 || cols == 0 {
            return Err(bad());
        }
        if rows * cols > MAX_PANELS {
            return Err(format!(
                "\"{s}\": {} cells; a grid holds at most {MAX_PANELS}",
                rows * cols
            ));
        }
        Ok(PanelGrid::new(rows, cols))
    }
}

/// One panel: a fitted figure (its curves and its own style, whose size the grid sets).
#[derive(Clone, Debug)]
pub struct Panel {
    /// The curves and the style they are drawn with.
    pub figure: FittedFigure,
}

/// A multi-panel figure, laid out: its display list and where each panel went.
#[derive(Clone, Debug)]
pub struct PanelFigure {
    /// What the backends draw.
    pub list: DisplayList,
    /// Each panel's frame (its plot area) in figure pixels, in the panels' order.
    pub frames: Vec<[f64; 4]>,
    /// Each panel's cell `(row, column)`.
    pub cells: Vec<(usize, usize)>,
    /// Whether each panel kept its x and its y tick labels (shared axes leave them to the
    /// outer panels).
    pub tick_labels: Vec<[bool; 2]>,
}

impl PanelFigure {
    /// The figure as bytes of `format`.
    pub fn encode(&self, format: OutputFormat) -> Result<Vec<u8>> {
        crate::render::encode(&self.list, format, &[], None)
    }
}

/// Lays out `panels` in `grid` on a figure of `page`'s size, resolution, background and
/// fonts (its title and panel letters are set in `page`'s font).
///
/// ```
/// use splinefig::panels::{Panel, PanelGrid, Share, layout};
/// use splinefig::{Figure, OutputFormat};
///
/// let panel = |points: &[[f64; 2]]| -> splinefig::Result<Panel> {
///     Ok(Panel { figure: Figure::new().axes(true).curve(points, Default::default()).fitted()? })
/// };
/// let panels = [panel(&[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])?, panel(&[[0.0, 5.0], [3.0, 50.0]])?];
/// let mut grid = PanelGrid::new(1, 2);
/// grid.share_y = Share::All;
/// let page = Figure::new().size("16cmx6cm").dpi(100.0).resolved_style()?;
/// let figure = layout(&panels, &grid, &page)?;
/// let [a, b] = [figure.frames[0], figure.frames[1]];
/// assert_eq!((a[1], a[3]), (b[1], b[3])); // one row: the same top and bottom edges
/// assert_eq!(figure.tick_labels, [[true, true], [true, false]]); // y labels on the left only
/// assert!(figure.encode(OutputFormat::Svg)?.starts_with(b"<svg") || !figure.encode(OutputFormat::Png)?.is_empty());
/// # Ok::<(), splinefig::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidOption`] for more panels than cells, cells too small to draw in, or a
/// panel whose own window cuts its curves; the errors of laying out a panel.
pub fn layout(panels: &[Panel], grid: &PanelGrid, page: &Style) -> Result<PanelFigure> {
    page.validate()?;
    let ts = TextStyle::from_style(page)?;
    let font = page.pt(page.font_size);
    let (w, h) = (f64::from(page.view.width), f64::from(page.view.height));
    let title = figure_title(page, grid, &ts, font);
    let title_h = title.as_ref().map_or(0.0, |(lines, size)| {
        lines.len() as f64 * (text::ascent(*size) + text::descent(*size)) + page.view.margin
    });
    let cell = cell_size(panels.len(), grid, page, title_h)?;
    let at: Vec<(usize, usize)> = (0..panels.len()).map(|i| grid.cell(i)).collect();
    let keeps = share::tick_labels(&at, grid);
    let mut styles = panel_styles(panels, &keeps, grid, &ts, font, cell);
    let notes = share::windows(panels, &at, grid, &mut styles);
    let (rooms, mut entries) = rooms(panels, &styles, &keeps, grid, page, cell)?;
    if grid.legend == PanelLegend::Panel {
        entries.clear();
    }
    let legend_h = legend::height(&entries, &ts, page);
    let area = [w, h - title_h - legend_h];
    let cells_at = constrained(&rooms, &at, grid, area, grid.gap.max(0.0))?;
    // Pass 2: each panel in its own cell, its frame fixed.
    let mut scenes = Vec::with_capacity(panels.len());
    for (i, (p, s)) in panels.iter().zip(styles.iter_mut()).enumerate() {
        let (_, size, plot) = cells_at[i];
        s.view.width = size[0] as u32;
        s.view.height = size[1] as u32;
        s.view.plot = Some(plot);
        scenes.push(build_figure(p.figure.file(), s, None)?);
    }
    align::one_tick_size(panels, &mut styles, &mut scenes)?;
    for (scene, keep) in scenes.iter_mut().zip(&keeps) {
        hide_tick_labels(scene, *keep);
    }
    align::align_titles(&mut scenes, &at, grid.rows);
    let mut items = Vec::new();
    let mut said = Said::default();
    let mut frames = Vec::with_capacity(panels.len());
    let mut groups = Vec::with_capacity(panels.len());
    let letter_at = align::letter_lines(&scenes, &at, grid.rows, font);
    for (i, (scene, s)) in scenes.iter().zip(&styles).enumerate() {
        let list = display_list(scene, s)?;
        let origin = [cells_at[i].0[0], title_h + cells_at[i].0[1]];
        let k = i + grid.first_label;
        let name = grid.panel_name(i);
        said.take(&name, &list);
        let start = items.len();
        items.extend(placed(list, origin, &name)?);
        let f = scene.plot;
        if let Some(label) = grid.labels.label(k) {
            items.push(text_at(
                grid.label_weight.shape(&ts, &label, font),
                [origin[0] + page.view.margin, origin[1] + letter_at[at[i].0]],
                Anchor::BottomLeft,
                false,
            ));
        }
        frames.push([
            f[0] + origin[0],
            f[1] + origin[1],
            f[2] + origin[0],
            f[3] + origin[1],
        ]);
        let id = format!("panel-{}", name.trim_matches(['(', ')']));
        groups.push((id, start..items.len()));
    }
    if let Some((lines, size)) = title {
        let line_h = text::ascent(size) + text::descent(size);
        for (k, line) in lines.iter().enumerate() {
            items.push(text_at(
                ts.shape(line, size),
                [w / 2.0, page.view.margin + k as f64 * line_h],
                Anchor::TopCentre,
                false,
            ));
        }
    }
    said.notes.extend(notes);
    said.notes
        .extend(legend::draw(&entries, grid.legend, &ts, page, &mut items));
    if legend_h > 0.25 * h {
        said.notes.push(format!(
            "--legend figure: the legend takes {:.0} % of the figure's height, below the panels: a wider figure or shorter names give the panels more",
            100.0 * legend_h / h
        ));
    }
    let list = DisplayList {
        width: page.view.width,
        height: page.view.height,
        dpi: page.dpi,
        page: page.page,
        background: page.background,
        clip: None,
        items,
        groups,
        warnings: said.warnings,
        notes: said.notes,
        routine: said.routine,
        compression: page.compression,
        svg_text: page.svg_text,
    };
    Ok(PanelFigure {
        list,
        frames,
        cells: at,
        tick_labels: keeps,
    })
}

/// The figure's title (the page's `--title`, else the grid's), set on as many lines as it
/// needs at its size (or smaller), and that size.
fn figure_title(
    page: &Style,
    grid: &PanelGrid,
    ts: &TextStyle,
    font: f64,
) -> Option<(Vec<String>, f64)> {
    let title = page.title.as_ref().or(grid.title.as_ref())?;
    let room = f64::from(page.view.width) - 2.0 * page.view.margin;
    Some(crate::scene::legend::fit_title(
        ts,
        title,
        1.2 * font,
        room,
        font,
    ))
}

/// The size of an equal share of the figure below its title, for the first layout; an
/// error for more panels than cells or cells too small to draw in.
fn cell_size(count: usize, grid: &PanelGrid, page: &Style, title_h: f64) -> Result<[f64; 2]> {
    let cells = grid.rows * grid.cols;
    if count > cells {
        return Err(Error::InvalidOption(format!(
            "{count} panels for a {}x{} grid of {cells} cells: give a larger --panels",
            grid.rows, grid.cols
        )));
    }
    if count == 0 {
        return Err(Error::InvalidOption(
            "a panel figure needs at least one panel".into(),
        ));
    }
    let gap = grid.gap.max(0.0);
    let (cols, rows) = (grid.cols as f64, grid.rows as f64);
    let (w, h) = (f64::from(page.view.width), f64::from(page.view.height));
    let cell_w = ((w - gap * (cols - 1.0)) / cols).floor();
    let cell_h = ((h - title_h - gap * (rows - 1.0)) / rows).floor();
    if cell_w < 48.0 || cell_h < 36.0 {
        return Err(Error::InvalidOption(format!(
            "a {}x{} grid on a {}x{} figure leaves cells of {cell_w}x{cell_h} pixels: make the figure larger (--size) or the grid smaller",
            grid.rows, grid.cols, page.view.width, page.view.height
        )));
    }
    Ok([cell_w, cell_h])
}

/// Each panel's style for its first layout: a cell of `cell` pixels, no legend of its own
/// under one figure legend, the axis labels only where its panel keeps the tick labels,
/// and the title clear of the letter.
fn panel_styles(
    panels: &[Panel],
    keeps: &[[bool; 2]],
    grid: &PanelGrid,
    ts: &TextStyle,
    font: f64,
    cell: [f64; 2],
) -> Vec<Style> {
    // A title keeps clear of the letter at its panel's top left (both sides: it is
    // centred).
    let letters = (0..panels.len())
        .filter_map(|i| grid.labels.label(i + grid.first_label))
        .map(|l| grid.label_weight.shape(ts, &l, font).width + 0.4 * font)
        .fold(0.0, f64::max);
    panels
        .iter()
        .zip(keeps)
        .map(|(p, keep)| {
            let mut s = p.figure.style().clone();
            s.view.width = cell[0] as u32;
            s.view.height = cell[1] as u32;
            s.view.plot = None;
            s.view.title_inset = letters;
            s.legend &= grid.legend == PanelLegend::Panel;
            // One axis label per shared row or column: the outer panels'.
            if !keep[0] {
                s.xlabel = None;
            }
            if !keep[1] {
                s.ylabel = None;
            }
            s
        })
        .collect()
}

/// Pass 1: each panel laid out in a cell of the first size, for the room `[left, top,
/// right, bottom]` its labels need around its frame: less where a shared axis leaves its
/// tick labels out (the ticks and a margin remain), more on top for the panel's letter.
fn rooms(
    panels: &[Panel],
    styles: &[Style],
    keeps: &[[bool; 2]],
    grid: &PanelGrid,
    page: &Style,
    cell: [f64; 2],
) -> Result<(Vec<[f64; 4]>, Vec<crate::scene::LegendEntry>)> {
    let font = page.pt(page.font_size);
    let letter_room = page.view.margin + text::ascent(font) + text::descent(font) + 0.4 * font;
    let mut rooms = Vec::with_capacity(panels.len());
    let mut scenes = Vec::with_capacity(panels.len());
    for (i, (p, s)) in panels.iter().zip(styles).enumerate() {
        let scene = build_figure(p.figure.file(), s, None)?;
        let f = scene.plot;
        let mut room = [f[0], f[1], cell[0] - f[2], cell[1] - f[3]];
        if let Some(a) = &scene.axes {
            let bare = page.view.margin + a.tick_len + 0.4 * a.font_px;
            if !keeps[i][0] {
                room[3] = room[3].min(bare);
            }
            if !keeps[i][1] {
                room[0] = room[0].min(bare);
            }
        }
        if grid.labels != PanelLabels::None {
            room[1] = room[1].max(letter_room);
        }
        rooms.push(room.map(f64::ceil));
        scenes.push(scene);
    }
    Ok((rooms, legend::entries(&scenes)))
}

/// What the panels said, each line naming its panel.
#[derive(Default)]
struct Said {
    warnings: Vec<String>,
    notes: Vec<String>,
    routine: Vec<String>,
}

impl Said {
    fn take(&mut self, name: &str, list: &DisplayList) {
        let tag = |m: &String| format!("panel {name}: {m}");
        self.warnings.extend(list.warnings.iter().map(tag));
        self.notes.extend(list.notes.iter().map(tag));
        self.routine.extend(list.routine.iter().map(tag));
    }
}

/// Each panel's cell (its origin and size in the grid's area, whole pixels) and its frame in
/// the cell, from the room each panel needs around its frame `[left, top, right, bottom]`:
/// a column takes the most any of its panels needs on the left and on the right, a row the
/// most on top and below, and every frame gets the same size, what is left of `area` once
/// the rooms and `gap`s are taken (matplotlib's constrained layout). Frames of one column
/// share their left and right edges, those of one row their top and bottom edges.
#[allow(clippy::type_complexity)]
fn constrained(
    rooms: &[[f64; 4]],
    at: &[(usize, usize)],
    grid: &PanelGrid,
    area: [f64; 2],
    gap: f64,
) -> Result<Vec<([f64; 2], [f64; 2], [f64; 4])>> {
    let (mut left, mut right) = (vec![0.0f64; grid.cols], vec![0.0f64; grid.cols]);
    let (mut top, mut bottom) = (vec![0.0f64; grid.rows], vec![0.0f64; grid.rows]);
    for (room, &(r, c)) in rooms.iter().zip(at) {
        left[c] = left[c].max(room[0]);
        right[c] = right[c].max(room[2]);
        top[r] = top[r].max(room[1]);
        bottom[r] = bottom[r].max(room[3]);
    }
    let gaps = |n: usize| gap.round() * (n as f64 - 1.0);
    let frame_w = ((area[0] - gaps(grid.cols) - left.iter().chain(&right).sum::<f64>())
        / grid.cols as f64)
        .floor();
    let frame_h = ((area[1] - gaps(grid.rows) - top.iter().chain(&bottom).sum::<f64>())
        / grid.rows as f64)
        .floor();
    if frame_w < 16.0 || frame_h < 16.0 {
        return Err(Error::InvalidOption(format!(
            "a {}x{} grid leaves frames of {frame_w}x{frame_h} pixels once its labels have their room: make the figure larger (--size) or the grid smaller",
            grid.rows, grid.cols
        )));
    }
    let col_w: Vec<f64> = (0..grid.cols)
        .map(|c| left[c] + frame_w + right[c])
        .collect();
    let row_h: Vec<f64> = (0..grid.rows)
        .map(|r| top[r] + frame_h + bottom[r])
        .collect();
    let col_x = |c: usize| col_w[..c].iter().sum::<f64>() + gap.round() * c as f64;
    let row_y = |r: usize| row_h[..r].iter().sum::<f64>() + gap.round() * r as f64;
    Ok(at
        .iter()
        .map(|&(r, c)| {
            (
                [col_x(c), row_y(r)],
                [col_w[c], row_h[r]],
                [left[c], top[r], left[c] + frame_w, top[r] + frame_h],
            )
        })
        .collect())
}

/// Leaves out the tick labels (and the axis' factor or offset) of an axis whose labels the
/// outer panels carry; the ticks stay.
fn hide_tick_labels(scene: &mut Scene, keep: [bool; 2]) {
    let Some(axes) = scene.axes.as_mut() else {
        return;
    };
    if !keep[0] {
        axes.x_ticks.iter_mut().for_each(|t| t.1.clear());
        axes.x_exponent = None;
        axes.x_offset = None;
    }
    if !keep[1] {
        axes.y_ticks.iter_mut().for_each(|t| t.1.clear());
        axes.y_exponent = None;
    }
}

/// A panel's items moved to its cell. A clipped item must lie inside the panel's clip
/// rectangle already (the figure clips no rectangle of its own per panel): its flag is
/// dropped, or the panel is refused.
fn placed(list: DisplayList, origin: [f64; 2], name: &str) -> Result<Vec<Item>> {
    let clip = list.clip;
    let mut out = Vec::with_capacity(list.items.len());
    for mut item in list.items {
        if let Some(rect) = clip
            && clipped_outside(&item, rect)
        {
            return Err(Error::InvalidOption(format!(
                "panel {name}: its --xlim/--ylim cuts its curves, and a panel figure does not clip panels one by one: widen the window, or draw the panel alone"
            )));
        }
        shift(&mut item, origin);
        out.push(item);
    }
    Ok(out)
}

/// True when `item` is marked clipped and reaches outside `rect` (by more than half a
/// pixel); its flag is cleared otherwise.
fn clipped_outside(item: &Item, rect: [f64; 4]) -> bool {
    let inside = |p: &[f64; 2], pad: f64| {
        p[0] >= rect[0] - pad
            && p[0] <= rect[2] + pad
            && p[1] >= rect[1] - pad
            && p[1] <= rect[3] + pad
    };
    let ops_inside = |ops: &[PathOp]| {
        ops.iter().all(|op| match op {
            PathOp::Move(p) | PathOp::Line(p) => inside(p, 0.5),
            PathOp::Quad(a, p) => inside(a, 0.5) && inside(p, 0.5),
            PathOp::Cubic(a, b, p) => inside(a, 0.5) && inside(b, 0.5) && inside(p, 0.5),
            PathOp::Close => true,
        })
    };
    match item {
        Item::Stroke(s) => s.clipped && !ops_inside(&s.path),
        Item::Fill(f) => f.clipped && !ops_inside(&f.path),
        Item::Curve(c) => c.clipped && !c.paths.iter().flatten().all(|p| inside(p, 0.5)),
        Item::Markers(m) => m.clipped && !m.centres.iter().all(|p| inside(p, 0.5)),
        Item::Text(_) => false,
    }
}

/// `item` moved by `d` pixels, no longer marked clipped.
fn shift(item: &mut Item, d: [f64; 2]) {
    let mv = |p: &mut [f64; 2]| {
        p[0] += d[0];
        p[1] += d[1];
    };
    let mv_ops = |ops: &mut Vec<PathOp>| {
        for op in ops.iter_mut() {
            match op {
                PathOp::Move(p) | PathOp::Line(p) => mv(p),
                PathOp::Quad(a, p) => {
                    mv(a);
                    mv(p);
                }
                PathOp::Cubic(a, b, p) => {
                    mv(a);
                    mv(b);
                    mv(p);
                }
                PathOp::Close => {}
            }
        }
    };
    match item {
        Item::Stroke(s) => {
            mv_ops(&mut s.path);
            s.clipped = false;
        }
        Item::Fill(f) => {
            mv_ops(&mut f.path);
            f.clipped = false;
        }
        Item::Curve(c) => {
            c.paths.iter_mut().flatten().for_each(mv);
            c.clipped = false;
        }
        Item::Markers(m) => {
            m.centres.iter_mut().for_each(mv);
            m.clipped = false;
        }
        Item::Text(t) => mv(&mut t.origin),
    }
}

#[cfg(test)]
mod tests;
