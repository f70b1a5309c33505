//! After the pass over the rows: the data sets `--index` selects, and blocks kept as lone
//! points.

use crate::error::{Error, Result};
use crate::input::{Curve, HashMap, IndexSelection, Reader, Series, Warning, shown};

impl<'a> Reader<'a> {
    /// `--index`: keeps the curves of the data sets (or the series) selected, renumbering
    /// the series left; an error naming what there is when nothing is selected.
    pub(super) fn select_index(
        &self,
        sel: &IndexSelection,
        curves: &mut Vec<Curve>,
        series: Vec<Series>,
        datasets: usize,
    ) -> Result<Vec<Series>> {
        let keep = |c: &Curve| match sel {
            IndexSelection::Name(n) => c.name.as_deref() == Some(n.as_str()),
            _ => sel.selects(c.dataset),
        };
        curves.retain(keep);
        if curves.is_empty() {
            let names: Vec<String> = series
                .iter()
                .filter_map(|s| s.name.as_deref())
                .take(20)
                .map(|n| format!("\"{}\"", shown(n.as_bytes())))
                .collect();
            return Err(Error::InvalidOption(match sel {
                IndexSelection::Name(n) => format!(
                    "--index: {} has no series named \"{}\"{}",
                    self.source_name,
                    shown(n.as_bytes()),
                    if names.is_empty() {
                        String::new()
                    } else {
                        format!("; it has {}", names.join(", "))
                    }
                ),
                _ => format!(
                    "--index selects no data set: {} has {datasets} (0 to {})",
                    self.source_name,
                    datasets.saturating_sub(1)
                ),
            }));
        }
        // Renumber the series that are left.
        let mut renumber: HashMap<usize, usize> = HashMap::new();
        let mut kept = Vec::new();
        for c in curves.iter_mut() {
            let n = *renumber.entry(c.series).or_insert_with(|| {
                kept.push(series[c.series].clone());
                kept.len() - 1
            });
            c.series = n;
        }
        Ok(kept)
    }

    /// Blocks of one point (or of coincident points) are kept as lone points, with a
    /// warning; an error when every curve is one (naming the lines where missing values
    /// broke the curve).
    pub(super) fn keep_lone_points(&mut self, curves: &mut [Curve]) -> Result<()> {
        let broken: Vec<String> = self
            .warnings
            .iter()
            .filter(|w| w.message.contains("is missing"))
            .map(|w| w.line.to_string())
            .collect();
        // Missing values that leave only lone points: they are kept, and said (a series
        // with every other value missing is still data).
        let all_lone = curves.iter().all(Curve::is_lone_point);
        if all_lone && !broken.is_empty() && curves.len() > 1 {
            self.warnings.push(Warning {
                source_name: self.source_name.to_string(),
                line: curves[0].lines[0],
                message: format!(
                    "missing values leave no two points together ({} lone points, broken on line {}{}): they are drawn as markers; --gaps join joins the curve across the missing values",
                    curves.len(),
                    broken.iter().take(8).cloned().collect::<Vec<_>>().join(", "),
                    if broken.len() > 8 { ", ..." } else { "" }
                ),
                note: false,
                routine: false,
            });
        } else if all_lone {
            let first = &curves[0];
            return Err(Error::TooFewPoints {
                source_name: self.source_name.to_string(),
                line: first.lines[0],
                found: 1,
                note: if broken.is_empty() {
                    String::new()
                } else {
                    format!(
                        " (missing values broke the curve on line {})",
                        broken.join(", ")
                    )
                },
            });
        }
        for curve in curves.iter_mut().filter(|b| b.is_lone_point()) {
            let what = if curve.points.len() == 1 {
                "a block of 1 point".to_string()
            } else {
                format!("a block of {} coincident points", curve.points.len())
            };
            self.warnings.push(Warning {
                source_name: self.source_name.to_string(),
                line: curve.lines[0],
                message: format!("{what} is kept as a lone point (marker only, no curve)"),
                note: false,
                routine: false,
            });
            curve.points.truncate(1);
            curve.lines.truncate(1);
            if let Some(t) = curve.t.as_mut() {
                t.truncate(1);
            }
            if let Some(l) = curve.labels.as_mut() {
                l.truncate(1);
            }
        }
        Ok(())
    }
}
