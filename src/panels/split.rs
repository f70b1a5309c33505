//! What makes the panels: one per file, or one per series of a file.

use crate::input::PointFile;

/// What each panel of a figure is.
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PanelBy {
    /// One panel per point file.
    #[default]
    File,
    /// One panel per series of one file (its data sets, named blocks or header blocks).
    Series,
    /// One panel per value of the file's `--group` column (the series it makes).
    Group,
}

impl PanelBy {
    /// The flag's word: `file`, `series` or `group`.
    pub fn word(self) -> &'static str {
        match self {
            PanelBy::File => "file",
            PanelBy::Series => "series",
            PanelBy::Group => "group",
        }
    }
}

/// One point file per series of `file`, in the series' order, each with the series' name
/// (`series N` for an unnamed one) and its index among the file's series (the colour it
/// has in the whole file's palette).
///
/// ```
/// use splinefig::panels::split_by_series;
/// let file = splinefig::parse_points(b"# name: left\n0 0\n1 1\n\n\n# name: right\n0 1\n1 0\n", "two.dat", &Default::default())?;
/// let parts = split_by_series(&file);
/// let names: Vec<&str> = parts.iter().map(|(name, _, _)| name.as_str()).collect();
/// assert_eq!(names, ["left", "right"]);
/// assert_eq!(parts[1].2.curves[0].points[0][..2], [0.0, 1.0]);
/// assert_eq!((parts[1].1, parts[1].2.series.len()), (1, 1));
/// # Ok::<(), splinefig::Error>(())
/// ```
pub fn split_by_series(file: &PointFile) -> Vec<(String, usize, PointFile)> {
    file.series
        .iter()
        .enumerate()
        .map(|(k, series)| {
            let mut part = file.clone();
            part.curves = file
                .curves
                .iter()
                .filter(|c| c.series == k)
                .cloned()
                .map(|mut c| {
                    c.series = 0;
                    c
                })
                .collect();
            part.series = vec![series.clone()];
            let name = series
                .name
                .clone()
                .unwrap_or_else(|| format!("series {}", k + 1));
            (name, k, part)
        })
        .filter(|(_, _, part)| !part.curves.is_empty())
        .collect()
}
