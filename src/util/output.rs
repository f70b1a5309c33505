//! Writing output files as a careful tool does: atomically, through symlinks, never over an
//! input.
//!
//! - A regular file (new or existing) is written to a temporary file in the same folder and
//!   renamed over it, so readers see the old file or the whole new one, never a part. A new
//!   file gets mode 0666 less the umask, an existing one keeps its mode.
//! - A symlink is written through: its target is replaced (atomically, in the target's folder),
//!   the link stays.
//! - A device, pipe or socket (`/dev/null`, `/dev/full`, a FIFO) is written directly, without
//!   rename; a write error (a full disk) is reported.
//! - `-` is standard output.
//!
//! No fsync: a batch of thousands of figures would wait on the disk for each.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// Symlinks followed at most, as the kernel's own limit.
const MAX_LINKS: usize = 40;

/// The file a path finally names: symlinks followed (a dangling link names its target).
///
/// ```
/// use splinefig::util::output::resolve_symlinks;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("real.png"), b"")?;
/// std::os::unix::fs::symlink(dir.path().join("real.png"), dir.path().join("link.png"))?;
/// assert_eq!(resolve_symlinks(&dir.path().join("link.png"))?, dir.path().join("real.png"));
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn resolve_symlinks(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other(format!(
        "more than {MAX_LINKS} levels of symbolic links"
    )))
}

/// Writes `bytes` to `path` as the module documentation says.
///
/// # Errors
/// [`Error::Output`] naming the path: a folder, a missing folder, no permission, a full
/// disk... On any failure the temporary file is removed and an existing file is untouched.
///
/// ```
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("out.txt");
/// splinefig::util::output::write_atomic(&path, b"all or nothing")?;
/// assert_eq!(std::fs::read(&path)?, b"all or nothing");
/// // A folder that does not exist is an error naming it; nothing is left behind.
/// assert!(splinefig::util::output::write_atomic(&dir.path().join("no/such.txt"), b"x").is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomic_with(path, &mut |w| w.write_all(bytes))
}

/// [`write_atomic`] of what `write` produces, streamed into the temporary file (for outputs
/// too large to hold in memory, such as a batch's manifest).
///
/// # Errors
/// As [`write_atomic`]; an error from `write` also removes the temporary file.
///
/// ```
/// use std::io::Write;
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("big.csv");
/// splinefig::util::output::write_atomic_with(&path, &mut |w| {
///     for i in 0..3 { writeln!(w, "{i},{}", i * i)?; }
///     Ok(())
/// })?;
/// assert_eq!(std::fs::read_to_string(&path)?, "0,0\n1,1\n2,4\n");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_atomic_with(
    path: &Path,
    write: &mut dyn FnMut(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    let err = |source: std::io::Error| Error::Output {
        path: path.to_path_buf(),
        source,
    };
    if path.as_os_str() == "-" {
        check_stdout_open().map_err(err)?;
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        return write(&mut out).and_then(|()| out.flush()).map_err(err);
    }
    let target = resolve_symlinks(path).map_err(err)?;
    let existing = match std::fs::metadata(&target) {
        Ok(m) => Some(m),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(err(e)),
    };
    if let Some(m) = &existing {
        if m.is_dir() {
            return Err(err(std::io::Error::new(
                std::io::ErrorKind::IsADirectory,
                "is a folder, not a file: give a file name",
            )));
        }
        if !m.is_file() {
            // Devices and pipes: no rename (it would replace the node by a regular file).
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(err)?;
            let mut out = std::io::BufWriter::new(&mut f);
            return write(&mut out).and_then(|()| out.flush()).map_err(err);
        }
    }
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let prefix = temp_prefix(&target);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // A new file: 0666 less the umask (the kernel applies it), as any tool creates files;
        // an existing file keeps its mode.
        let mode = existing
            .as_ref()
            .map_or(0o666, |m| m.permissions().mode() & 0o7777);
        builder.permissions(std::fs::Permissions::from_mode(mode));
    }
    let mut tmp = builder.tempfile_in(dir).map_err(|e| {
        // Name the folder, not the temporary file that could not be made in it.
        let why = match std::fs::metadata(dir) {
            Err(m) if m.kind() == std::io::ErrorKind::NotFound => {
                format!("the folder {} does not exist: make it first", dir.display())
            }
            Ok(m) if !m.is_dir() => format!("{} is not a folder", dir.display()),
            _ => format!(
                "cannot create a file in {}: {}",
                dir.display(),
                kind_text(&e)
            ),
        };
        err(std::io::Error::new(e.kind(), why))
    })?;
    if let Some(m) = &existing {
        // The umask applied at creation: give the exact mode back.
        std::fs::set_permissions(tmp.path(), m.permissions()).map_err(err)?;
    }
    {
        let mut out = std::io::BufWriter::new(tmp.as_file_mut());
        write(&mut out).and_then(|()| out.flush()).map_err(err)?;
    }
    tmp.persist(&target).map_err(|e| err(e.error))?;
    Ok(())
}

/// The error's description without the path tempfile adds to it.
fn kind_text(e: &std::io::Error) -> String {
    let text = e.to_string();
    text.split(" at path ").next().unwrap_or(&text).to_string()
}

/// An error when standard output is closed: its descriptor is not open (`fcntl` fails
/// with `EBADF`, tested here by duplicating it).
///
/// Only a descriptor that is really closed counts. Standard output open on `/dev/null`, in
/// any mode (a shell's `> /dev/null`, Python's `subprocess.DEVNULL`, which opens it
/// read-write), is open: the caller asked for the output to be discarded. (On Linux, Rust's
/// runtime puts `/dev/null` on a descriptor that was closed when the process started, so a
/// shell's `>&-` reads as `> /dev/null` there.)
///
/// ```
/// // Before a command that prints: refuse to run with standard output closed.
/// splinefig::util::output::check_stdout_open().expect("the test harness has a standard output");
/// ```
pub fn check_stdout_open() -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        if std::io::stdout().as_fd().try_clone_to_owned().is_err() {
            return Err(std::io::Error::new(
                std::io::ErrorKind::BrokenPipe,
                "standard output is closed",
            ));
        }
    }
    Ok(())
}

/// The temporary file's name prefix for `target`: `.NAME.` with NAME cut to 64 bytes, so
/// that a target of up to 255 bytes (the longest name file systems allow) still gets a
/// temporary name of at most 255 bytes. The target's own name is never shortened.
pub(crate) fn temp_prefix(target: &Path) -> std::ffi::OsString {
    const KEEP: usize = 64;
    let name = target.file_name().unwrap_or_default();
    let mut prefix = std::ffi::OsString::from(".");
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let bytes = name.as_bytes();
        let cut = &bytes[..bytes.len().min(KEEP)];
        prefix.push(std::ffi::OsStr::from_bytes(cut));
    }
    #[cfg(not(unix))]
    {
        let lossy: String = name.to_string_lossy().chars().take(KEEP / 4).collect();
        prefix.push(lossy);
    }
    prefix.push(".");
    prefix
}

/// True when `a` and `b` are the same file (device and inode; through symlinks and hard
/// links). False when either does not exist.
///
/// ```
/// use splinefig::util::output::same_file;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("a.csv"), "0 0\n")?;
/// std::fs::hard_link(dir.path().join("a.csv"), dir.path().join("b.csv"))?;
/// assert!(same_file(&dir.path().join("a.csv"), &dir.path().join("b.csv")));
/// assert!(!same_file(&dir.path().join("a.csv"), &dir.path().join("missing.csv")));
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::metadata(a), std::fs::metadata(b)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
    }
}

/// Refuses an output that is one of the inputs (a PNG written over the point file).
///
/// ```
/// use splinefig::util::output::refuse_overwriting_inputs;
/// let dir = tempfile::tempdir()?;
/// let points = dir.path().join("points.csv");
/// std::fs::write(&points, "0 0\n1 1\n")?;
/// assert!(refuse_overwriting_inputs(&points, [points.as_path()]).is_err());
/// assert!(refuse_overwriting_inputs(&dir.path().join("fig.png"), [points.as_path()]).is_ok());
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn refuse_overwriting_inputs<'a>(
    output: &Path,
    inputs: impl IntoIterator<Item = &'a Path>,
) -> Result<()> {
    let mut set = Inputs::new();
    for input in inputs {
        set.add(input);
    }
    set.check(output)
}

/// Every file a run reads (points, style file, font, images, masks): no output may replace
/// one of them. One check for every command: [`Inputs::check`] before each write.
///
/// Files are told apart by device and inode (so a hard link or a symlink to an input is the
/// input), and by their full path (so an input named twice is one).
///
/// ```
/// use splinefig::util::output::Inputs;
/// let dir = tempfile::tempdir()?;
/// let style = dir.path().join("style.toml");
/// std::fs::write(&style, "")?;
/// let mut inputs = Inputs::new();
/// inputs.add(&style);
/// assert!(inputs.check(&style).is_err());
/// assert!(inputs.check(&dir.path().join("out.png")).is_ok());
/// # Ok::<(), std::io::Error>(())
/// ```
#[derive(Clone, Debug, Default)]
pub struct Inputs {
    ids: std::collections::HashMap<(u64, u64), PathBuf>,
    paths: Vec<(PathBuf, PathBuf)>,
}

impl Inputs {
    /// No inputs yet.
    pub fn new() -> Inputs {
        Inputs::default()
    }

    /// Records `path` as read by this run (`-`, standard input, and missing files are
    /// nothing to protect and are ignored).
    pub fn add(&mut self, path: &Path) {
        if path.as_os_str() == "-" {
            return;
        }
        if let Some(id) = file_id(path) {
            self.ids.entry(id).or_insert_with(|| path.to_path_buf());
        } else if path.exists() {
            self.paths.push((full_path(path), path.to_path_buf()));
        }
    }

    /// An error when writing `output` would replace one of the inputs.
    ///
    /// # Errors
    /// [`Error::InvalidOption`] naming both paths.
    pub fn check(&self, output: &Path) -> Result<()> {
        if output.as_os_str() == "-" {
            return Ok(());
        }
        let hit = file_id(output)
            .and_then(|id| self.ids.get(&id))
            .or_else(|| {
                if self.paths.is_empty() {
                    return None;
                }
                let full = full_path(output);
                self.paths.iter().find(|(p, _)| *p == full).map(|(_, n)| n)
            });
        match hit {
            Some(input) => Err(Error::InvalidOption(format!(
                "the output {} is the input {}: refusing to overwrite it",
                output.display(),
                input.display()
            ))),
            None => Ok(()),
        }
    }
}

/// Device and inode of the file `path` names (through symlinks), if it exists.
fn file_id(path: &Path) -> Option<(u64, u64)> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

/// The absolute path `path` names, with the symlinks of its existing part resolved: the
/// nearest existing ancestor canonicalized, the rest appended (an output need not exist
/// yet).
///
/// ```
/// use splinefig::util::output::full_path;
/// let p = full_path(std::path::Path::new("not/yet/made.png"));
/// assert!(p.is_absolute() && p.ends_with("not/yet/made.png"));
/// ```
pub fn full_path(path: &Path) -> PathBuf {
    let abs = |p: &Path| {
        std::fs::canonicalize(p)
            .or_else(|_| std::path::absolute(p))
            .unwrap_or_else(|_| p.to_path_buf())
    };
    let mut probe = path.to_path_buf();
    let mut rest = Vec::new();
    while std::fs::symlink_metadata(&probe).is_err() {
        match (probe.parent(), probe.file_name()) {
            (Some(p), Some(n)) => {
                rest.push(n.to_os_string());
                probe = p.to_path_buf();
            }
            _ => break,
        }
    }
    let mut full = abs(if probe.as_os_str().is_empty() {
        Path::new(".")
    } else {
        &probe
    });
    for n in rest.into_iter().rev() {
        full.push(n);
    }
    full
}

/// True when `inner` is `outer` or lies inside it, both taken as [`full_path`]s.
///
/// ```
/// use splinefig::util::output::is_inside;
/// use std::path::Path;
/// assert!(is_inside(Path::new("/tmp/a/b.png"), Path::new("/tmp/a")));
/// assert!(!is_inside(Path::new("/tmp/ab"), Path::new("/tmp/a")));
/// ```
pub fn is_inside(inner: &Path, outer: &Path) -> bool {
    full_path(inner).starts_with(full_path(outer))
}

/// Writes `bytes` to `path`, a path inside the folder `root`, never outside it.
///
/// As [`write_atomic`], except for symlinks: a file link that leads outside `root` is
/// replaced by the file itself (the link's own path is written; the file it pointed to is
/// untouched), and a path that passes through a folder link leading outside `root` is
/// refused. Returns true when a link was replaced, so that callers can say so.
///
/// # Errors
/// [`Error::Output`]: the path leaves `root` through a folder link, or the write failed.
///
/// ```
/// use splinefig::util::output::write_within;
/// let dir = tempfile::tempdir()?;
/// assert!(!write_within(dir.path(), &dir.path().join("a.png"), b"png")?); // no link replaced
/// assert_eq!(std::fs::read(dir.path().join("a.png"))?, b"png");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn write_within(root: &Path, path: &Path, bytes: &[u8]) -> Result<bool> {
    let root_full = full_path(root);
    let err = |why: String| Error::Output {
        path: path.to_path_buf(),
        source: std::io::Error::new(std::io::ErrorKind::PermissionDenied, why),
    };
    if let Some(parent) = path.parent()
        && !full_path(parent).starts_with(&root_full)
    {
        return Err(err(format!(
            "a folder link leads outside {}: refusing to write through it",
            root.display()
        )));
    }
    let is_link = std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink());
    if is_link {
        let target = resolve_symlinks(path).map_err(|source| Error::Output {
            path: path.to_path_buf(),
            source,
        })?;
        if !full_path(&target).starts_with(&root_full) {
            // A temporary file renamed over the link replaces the link itself.
            let io = |source: std::io::Error| Error::Output {
                path: path.to_path_buf(),
                source,
            };
            let dir = match path.parent() {
                Some(d) if !d.as_os_str().is_empty() => d,
                _ => Path::new("."),
            };
            let mut tmp = tempfile::Builder::new()
                .prefix(&temp_prefix(path))
                .suffix(".tmp")
                .tempfile_in(dir)
                .map_err(io)?;
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o644))
                    .map_err(io)?;
            }
            tmp.write_all(bytes)
                .and_then(|()| tmp.flush())
                .map_err(io)?;
            tmp.persist(path).map_err(|e| io(e.error))?;
            return Ok(true);
        }
    }
    write_atomic(path, bytes)?;
    Ok(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temporary_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.png");
        std::fs::write(&path, b"old").unwrap();
        write_atomic(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        let missing = dir.path().join("no/such/dir/out.png");
        assert!(write_atomic(&missing, b"x").is_err());
        let e = write_atomic(dir.path(), b"x").unwrap_err().to_string();
        assert!(e.contains("is a folder"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn symlinks_are_written_through_and_modes_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("sub/real.png");
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        std::fs::write(&real, b"old").unwrap();
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o640)).unwrap();
        let link = dir.path().join("link.png");
        std::os::unix::fs::symlink("sub/real.png", &link).unwrap();
        write_atomic(&link, b"new").unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o640);
        // A dangling link creates its target.
        let dangling = dir.path().join("dangling.png");
        std::os::unix::fs::symlink("sub/made.png", &dangling).unwrap();
        write_atomic(&dangling, b"made").unwrap();
        assert_eq!(
            std::fs::read(dir.path().join("sub/made.png")).unwrap(),
            b"made"
        );
        // A device is written directly, and its errors reported.
        write_atomic(Path::new("/dev/null"), b"x").unwrap();
        assert!(
            !std::fs::metadata("/dev/null")
                .unwrap()
                .file_type()
                .is_file()
        );
        if Path::new("/dev/full").exists() {
            let e = write_atomic(Path::new("/dev/full"), b"x").unwrap_err();
            assert!(e.to_string().contains("/dev/full"), "{e}");
        }
    }

    #[test]
    fn the_same_file_is_recognised_through_links() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.csv");
        std::fs::write(&a, b"1 2\n").unwrap();
        assert!(same_file(&a, &dir.path().join(".").join("a.csv")));
        assert!(!same_file(&a, &dir.path().join("b.csv")));
        assert!(refuse_overwriting_inputs(&a, [a.as_path()]).is_err());
        assert!(refuse_overwriting_inputs(&dir.path().join("b.png"), [a.as_path()]).is_ok());
    }
}
