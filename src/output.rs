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
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let err = |source: std::io::Error| Error::Output {
        path: path.to_path_buf(),
        source,
    };
    if path.as_os_str() == "-" {
        return write_stdout(bytes).map_err(err);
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
            return f.write_all(bytes).and_then(|()| f.flush()).map_err(err);
        }
    }
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let prefix = format!(".{name}.");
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
    let mut tmp = builder.tempfile_in(dir).map_err(err)?;
    if let Some(m) = &existing {
        // The umask applied at creation: give the exact mode back.
        std::fs::set_permissions(tmp.path(), m.permissions()).map_err(err)?;
    }
    tmp.write_all(bytes)
        .and_then(|()| tmp.flush())
        .map_err(err)?;
    tmp.persist(&target).map_err(|e| err(e.error))?;
    Ok(())
}

/// Writes everything to standard output, which must be open.
fn write_stdout(bytes: &[u8]) -> std::io::Result<()> {
    check_stdout_open()?;
    let mut out = std::io::stdout().lock();
    out.write_all(bytes).and_then(|()| out.flush())
}

/// An error when standard output was closed (`>&-`) when the process started.
///
/// Rust's runtime reopens a closed standard descriptor on `/dev/null` (read-write) before
/// `main`, so output would be lost without a word. On Linux that placeholder is told apart
/// from a shell's `> /dev/null` (write-only) by its access mode in `/proc/self/fdinfo/1`;
/// elsewhere only a descriptor that is really closed is detected.
pub fn check_stdout_open() -> std::io::Result<()> {
    let closed =
        || std::io::Error::new(std::io::ErrorKind::BrokenPipe, "standard output is closed");
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        if std::io::stdout().as_fd().try_clone_to_owned().is_err() {
            return Err(closed());
        }
    }
    #[cfg(target_os = "linux")]
    {
        let is_null =
            std::fs::read_link("/proc/self/fd/1").is_ok_and(|p| p == Path::new("/dev/null"));
        let read_write = std::fs::read_to_string("/proc/self/fdinfo/1").is_ok_and(|info| {
            info.lines()
                .find_map(|l| l.strip_prefix("flags:"))
                .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
                .is_some_and(|flags| flags & 0o3 == 0o2)
        });
        if is_null && read_write {
            return Err(closed());
        }
    }
    Ok(())
}

/// True when `a` and `b` are the same file (device and inode; through symlinks and hard
/// links). False when either does not exist.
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
pub fn refuse_overwriting_inputs<'a>(
    output: &Path,
    inputs: impl IntoIterator<Item = &'a Path>,
) -> Result<()> {
    if output.as_os_str() == "-" {
        return Ok(());
    }
    for input in inputs {
        if input.as_os_str() != "-" && same_file(output, input) {
            return Err(Error::InvalidOption(format!(
                "the output {} is the input {}: refusing to overwrite it",
                output.display(),
                input.display()
            )));
        }
    }
    Ok(())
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
