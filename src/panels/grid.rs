//! The library's door to panels: `Figure::new().size("16cmx12cm").panels(2, 2)`, a panel
//! per closure, drawn as `render --panels` draws them. (`Figure::grid` is taken: it turns
//! the grid lines on.)

use std::path::Path;

use super::{Panel, PanelFigure, PanelGrid, PanelLabels, PanelLegend, PanelOrder, Share, layout};
use crate::error::Result;
use crate::figure::{Figure, Notice};
use crate::render::OutputFormat;

/// A panel figure under construction: the page (its size, dpi, title and the options every
/// panel takes) and the panels, in the grid's order.
///
/// ```
/// use splinefig::{CurveStyle, Figure};
/// use splinefig::panels::Share;
///
/// let png = Figure::new()
///     .size("16cmx8cm")
///     .dpi(100.0)
///     .axes(true)
///     .title("Two panels")
///     .panels(1, 2)
///     .share_y(Share::All)
///     .panel(|p| p.title("rise").curve([[0.0, 0.0], [1.0, 2.0], [2.0, 3.0]], CurveStyle::default()))
///     .panel(|p| p.title("fall").curve([[0.0, 3.0], [1.0, 1.0], [2.0, 0.5]], CurveStyle::default()))
///     .render_png()?;
/// assert_eq!(&png[1..4], b"PNG");
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct FigureGrid {
    page: Figure,
    grid: PanelGrid,
    panels: Vec<Figure>,
}

impl Figure {
    /// This figure as the page of a grid of `rows` x `cols` panels: its size, dpi and
    /// title are the whole figure's, its other options every panel's. A grid holds 1 to
    /// [`super::MAX_PANELS`] cells (checked when drawn).
    pub fn panels(self, rows: usize, cols: usize) -> FigureGrid {
        FigureGrid {
            page: self,
            grid: PanelGrid::new(rows, cols),
            panels: Vec::new(),
        }
    }
}

impl FigureGrid {
    /// Adds the next panel: `build` gets a figure with the page's options (not its title
    /// or its curves) and the page's style file's `[panel.N]` section of this panel, and
    /// returns the panel.
    pub fn panel(mut self, build: impl FnOnce(Figure) -> Figure) -> FigureGrid {
        let number = self.panels.len() + 1;
        self.panels.push(build(self.page.panel_base(number)));
        self
    }

    /// Which panels share the x axis.
    pub fn share_x(mut self, share: Share) -> FigureGrid {
        self.grid.share_x = share;
        self
    }

    /// Which panels share the y axis.
    pub fn share_y(mut self, share: Share) -> FigureGrid {
        self.grid.share_y = share;
        self
    }

    /// The panels' letters.
    pub fn labels(mut self, labels: PanelLabels) -> FigureGrid {
        self.grid.labels = labels;
        self
    }

    /// The letters' weight (bold by default).
    pub fn label_weight(mut self, weight: super::LabelWeight) -> FigureGrid {
        self.grid.label_weight = weight;
        self
    }

    /// The order the panels fill the cells in.
    pub fn order(mut self, order: PanelOrder) -> FigureGrid {
        self.grid.order = order;
        self
    }

    /// A legend per panel, or one for the figure.
    pub fn legend(mut self, legend: PanelLegend) -> FigureGrid {
        self.grid.legend = legend;
        self
    }

    /// Extra space between cells, pixels.
    pub fn gap(mut self, pixels: f64) -> FigureGrid {
        self.grid.gap = pixels;
        self
    }

    /// The panels laid out: the display list, each frame, which tick labels each kept. The
    /// list's warnings and notes hold what fitting each panel said too, naming the panel.
    ///
    /// # Errors
    /// As [`layout`], and the errors of fitting a panel's curves.
    pub fn layout(&self) -> Result<PanelFigure> {
        if !(1..=super::MAX_PANELS).contains(&(self.grid.rows * self.grid.cols)) {
            return Err(crate::Error::InvalidOption(format!(
                "a {}x{} grid: a grid has 1 to {} cells",
                self.grid.rows,
                self.grid.cols,
                super::MAX_PANELS
            )));
        }
        let page = self.page.resolved_style()?;
        let panels = self
            .panels
            .iter()
            .map(|f| {
                Ok(Panel {
                    figure: f.fitted()?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let mut laid = layout(&panels, &self.grid, &page)?;
        // What reading and fitting each panel said (merged points, an unused name...),
        // before what the layout said, each naming its panel.
        let (mut warnings, mut notes, mut routine) = (Vec::new(), Vec::new(), Vec::new());
        for (i, p) in panels.iter().enumerate() {
            let name = self.grid.panel_name(i);
            p.figure.fit_notices(|n| match n {
                Notice::Warning(w) => warnings.push(format!("panel {name}: {w}")),
                Notice::Note(w) => notes.push(format!("panel {name}: {w}")),
                Notice::Routine(w) => routine.push(format!("panel {name}: {w}")),
            });
        }
        laid.list.warnings.splice(0..0, warnings);
        laid.list.notes.splice(0..0, notes);
        laid.list.routine.splice(0..0, routine);
        Ok(laid)
    }

    /// The figure as bytes of `format`.
    pub fn render(&self, format: OutputFormat) -> Result<Vec<u8>> {
        self.layout()?.encode(format)
    }

    /// PNG bytes.
    pub fn render_png(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Png)
    }

    /// SVG bytes (each panel a `<g id="panel-a">`).
    pub fn render_svg(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Svg)
    }

    /// PDF bytes.
    pub fn render_pdf(&self) -> Result<Vec<u8>> {
        self.render(OutputFormat::Pdf)
    }

    /// Writes the figure to `path` in the format of its extension, atomically.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let format = OutputFormat::choose(None, path)?;
        crate::util::output::write_atomic(path, &self.render(format)?)
    }
}
