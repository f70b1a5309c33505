//! Which columns are read: --columns, headers, label and t columns, groups.

use crate::error::{Error, Result};
use crate::input::{ColumnRef, Layout, Opening, Reader, shown};

impl<'a> Reader<'a> {
    /// The columns that will be read when the file has no header (0-based): the ones
    /// `--columns` numbers, else the first two (three with `--3d`). `None` when a header is
    /// needed to know them (a column named in `--columns` or `--labels`, `--param column`).
    pub(super) fn selected_columns(&self) -> Option<Vec<usize>> {
        let o = self.options;
        if o.t_column
            || matches!(o.label_column, Some(ColumnRef::Name(_)))
            || matches!(o.group, Some(ColumnRef::Name(_)))
        {
            return None;
        }
        match &o.columns {
            Some(cols) => cols
                .iter()
                .map(|c| match c {
                    ColumnRef::Index(i) => Some(i - 1),
                    ColumnRef::Name(_) => None,
                })
                .collect(),
            None => Some((0..if o.three_d { 3 } else { 2 }).collect()),
        }
    }

    pub(super) fn layout(&self, opening: &Opening) -> Result<Layout> {
        let options = self.options;
        let header = opening.header.as_deref();
        let source_name = self.source_name;
        let column_err = |message: String| Error::Column {
            source_name: source_name.to_string(),
            message,
        };
        let find = |name: &str| -> Option<usize> {
            header.and_then(|h| h.iter().position(|c| c.eq_ignore_ascii_case(name)))
        };
        let field_count = opening.first_data.map_or(0, |(_, n)| n);
        let available = || match header {
            Some(h) => {
                let mut names: Vec<String> =
                    h.iter().take(20).map(|n| shown(n.as_bytes())).collect();
                if h.len() > 20 {
                    names.push(format!("... ({} in all)", h.len()));
                }
                format!("the header has: {}", names.join(", "))
            }
            None => format!("the file has no header row and {field_count} columns"),
        };
        let t = if options.t_column {
            match find("t") {
                Some(i) => Some(i),
                None => {
                    return Err(column_err(format!(
                        "--param column needs a column named \"t\"; {}",
                        available()
                    )));
                }
            }
        } else {
            None
        };
        let resolve = |c: &ColumnRef, what: &str| -> Result<usize> {
            match c {
                // A header name that is a number (seaborn's seaice.csv has a column `1979`)
                // is matched as a name first.
                ColumnRef::Index(i) if find(&i.to_string()).is_some() => {
                    Ok(find(&i.to_string()).unwrap_or(i - 1))
                }
                ColumnRef::Index(i) => Ok(i - 1),
                ColumnRef::Name(n) => find(n).ok_or_else(|| {
                    column_err(format!(
                        "{what}no column named \"{}\"; {}",
                        shown(n.as_bytes()),
                        available()
                    ))
                }),
            }
        };
        let coords: Vec<usize> = if let Some(cols) = &options.columns {
            if !(2..=3).contains(&cols.len()) {
                return Err(Error::InvalidOption(format!(
                    "--columns takes 2 or 3 columns (x,y or x,y,z), got {}",
                    cols.len()
                )));
            }
            if options.three_d && cols.len() == 2 {
                return Err(Error::InvalidOption(
                    "--3d needs three columns: give --columns X,Y,Z".into(),
                ));
            }
            cols.iter().map(|c| resolve(c, "")).collect::<Result<_>>()?
        } else if let (Some(x), Some(y)) = (find("x"), find("y")) {
            let mut c = vec![x, y];
            match find("z") {
                Some(z) => c.push(z),
                None if options.three_d => {
                    return Err(column_err(format!(
                        "--3d: the header names x and y but no z column; {}",
                        available()
                    )));
                }
                None => {}
            }
            c
        } else {
            self.default_coords(opening, t, &find)?
        };
        let label = match &options.label_column {
            None => None,
            Some(c) => Some(resolve(c, "--labels: ")?),
        };
        let group = match &options.group {
            None => None,
            Some(c) => Some(resolve(c, "--group: ")?),
        };
        let needed = coords
            .iter()
            .chain(t.iter())
            .chain(group.iter())
            .max()
            .map_or(0, |m| m + 1);
        Ok(Layout {
            coords,
            t,
            label,
            group,
            needed,
        })
    }

    /// The coordinate columns of a file whose header names no x and y: the first two
    /// (three with `--3d`) after an index column, a column named `t` skipped when enough
    /// others are left (`t,counts` is two columns of data).
    fn default_coords(
        &self,
        opening: &Opening,
        t: Option<usize>,
        find: &dyn Fn(&str) -> Option<usize>,
    ) -> Result<Vec<usize>> {
        let options = self.options;
        let field_count = opening.first_data.map_or(0, |(_, n)| n);
        let want = if options.three_d { 3 } else { 2 };
        let first = usize::from(opening.index_column);
        let others = (first..field_count)
            .filter(|&i| find("t") != Some(i))
            .count();
        let skip_t = !options.t_column && others >= want;
        let candidates: Vec<usize> = (first..field_count.max(want))
            .filter(|&i| Some(i) != t && (find("t") != Some(i) || !skip_t))
            .take(want)
            .collect();
        let usable = (0..field_count).filter(|i| candidates.contains(i)).count();
        if usable < want && field_count > 0 {
            return Err(Error::Parse {
                source_name: self.source_name.to_string(),
                line: opening.first_data.map_or(1, |(l, _)| l),
                column: None,
                message: if want == 3 {
                    format!("--3d expects at least 3 columns (x y z), found {usable}")
                } else {
                    format!("expected at least 2 columns (x y), found {usable}")
                },
            });
        }
        Ok(candidates)
    }
}
