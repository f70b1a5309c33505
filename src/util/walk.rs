//! Walking folders: files in sorted order, symlinked folders followed at most once.
//!
//! Every folder entered is remembered by device and inode, so a symlink back to a parent
//! (or two symlinks to `.`) is not entered again, as `find -L` and ripgrep do. A folder
//! reached twice is skipped silently; the files under it are listed once.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// Folder entries examined at most in one walk: a bound on the time a hostile tree can take.
pub const MAX_ENTRIES: usize = 10_000_000;

/// The identity of a folder: device and inode (the canonical path where they do not exist).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum DirId {
    #[cfg(unix)]
    Inode(u64, u64),
    #[allow(dead_code)]
    Path(PathBuf),
}

fn dir_id(path: &Path) -> std::io::Result<DirId> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let m = std::fs::metadata(path)?;
        Ok(DirId::Inode(m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        std::fs::canonicalize(path).map(DirId::Path)
    }
}

/// The files under `dir` (into subfolders when `recursive`) for which `keep` is true,
/// sorted by path within each folder, folders in the order met.
///
/// # Errors
/// [`Error::Io`] for a folder that cannot be read, [`Error::LimitExceeded`] past
/// [`MAX_ENTRIES`] entries.
///
/// ```
/// use splinefig::util::walk::files;
/// let dir = tempfile::tempdir()?;
/// std::fs::create_dir(dir.path().join("sub"))?;
/// std::fs::write(dir.path().join("a.csv"), "0 0\n")?;
/// std::fs::write(dir.path().join("sub/b.csv"), "0 0\n")?;
/// std::fs::write(dir.path().join("notes.txt"), "")?;
/// let csv = |p: &std::path::Path| p.extension().is_some_and(|e| e == "csv");
/// assert_eq!(files(dir.path(), false, &csv)?.len(), 1);
/// assert_eq!(files(dir.path(), true, &csv)?.len(), 2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn files(dir: &Path, recursive: bool, keep: &dyn Fn(&Path) -> bool) -> Result<Vec<PathBuf>> {
    let mut seen: HashSet<DirId> = HashSet::new();
    let mut out = Vec::new();
    let mut budget = MAX_ENTRIES;
    walk(dir, recursive, keep, &mut seen, &mut out, &mut budget)?;
    Ok(out)
}

fn walk(
    dir: &Path,
    recursive: bool,
    keep: &dyn Fn(&Path) -> bool,
    seen: &mut HashSet<DirId>,
    out: &mut Vec<PathBuf>,
    budget: &mut usize,
) -> Result<()> {
    let io = |source| Error::Io {
        path: dir.to_path_buf(),
        source,
    };
    if !seen.insert(dir_id(dir).map_err(io)?) {
        return Ok(());
    }
    let mut entries: Vec<PathBuf> = Vec::new();
    for e in std::fs::read_dir(dir).map_err(io)? {
        if *budget == 0 {
            return Err(Error::LimitExceeded(format!(
                "{}: more than {MAX_ENTRIES} folder entries",
                dir.display()
            )));
        }
        *budget -= 1;
        entries.push(e.map_err(io)?.path());
    }
    entries.sort();
    for p in entries {
        // `is_dir` follows symlinks; a dangling link is neither folder nor file.
        if p.is_dir() {
            if recursive {
                walk(&p, recursive, keep, seen, out, budget)?;
            }
        } else if p.is_file() && keep(&p) {
            out.push(p);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn symlink_loops_are_entered_once() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        std::fs::create_dir(d.join("sub")).unwrap();
        std::fs::write(d.join("a.csv"), b"").unwrap();
        std::fs::write(d.join("sub/b.csv"), b"").unwrap();
        std::os::unix::fs::symlink(".", d.join("loop1")).unwrap();
        std::os::unix::fs::symlink(".", d.join("loop2")).unwrap();
        std::os::unix::fs::symlink("..", d.join("sub/up")).unwrap();
        let found = files(d, true, &|_| true).unwrap();
        let names: Vec<String> = found
            .iter()
            .map(|p| p.strip_prefix(d).unwrap().display().to_string())
            .collect();
        assert_eq!(names, ["a.csv", "sub/b.csv"]);
        // A symlink to a folder outside is followed (once).
        let other = tempfile::tempdir().unwrap();
        std::fs::write(other.path().join("c.csv"), b"").unwrap();
        std::os::unix::fs::symlink(other.path(), d.join("zlink")).unwrap();
        assert_eq!(files(d, true, &|_| true).unwrap().len(), 3);
        assert_eq!(files(d, false, &|_| true).unwrap().len(), 1);
    }
}
