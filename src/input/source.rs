//! The bytes of a point file: read whole, with fallible allocation, on several threads
//! when the file is big.

use std::io::{Read, Seek};
use std::path::Path;

use crate::error::{Error, Result};

/// The bytes of a point file (`-`: standard input) and its name for messages, read with
/// fallible allocation (a file too big for memory is an error, not an abort).
///
/// ```
/// use splinefig::input::read_source;
/// let dir = tempfile::tempdir()?;
/// std::fs::write(dir.path().join("a.csv"), "0 0\n")?;
/// let (bytes, name) = read_source(&dir.path().join("a.csv"))?;
/// assert_eq!(bytes, b"0 0\n");
/// assert!(name.ends_with("a.csv"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn read_source(path: &Path) -> Result<(Vec<u8>, String)> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let (bytes, name) = if path.as_os_str() == "-" {
        (
            read_bounded(std::io::stdin().lock(), 0).map_err(io)?,
            "<stdin>".to_string(),
        )
    } else {
        let file = std::fs::File::open(path).map_err(io)?;
        let (len, regular) = file
            .metadata()
            .map_or((0, false), |m| (m.len(), m.is_file()));
        let shared = match read_shared(&file, len, regular) {
            Some(Ok(bytes)) => Some(bytes),
            Some(Err(e)) if e.kind() == std::io::ErrorKind::OutOfMemory => return Err(io(e)),
            // Anything else (a file that changed size meanwhile): read it in turn.
            _ => None,
        };
        let bytes = match shared {
            Some(bytes) => bytes,
            None => {
                let mut file = file;
                file.seek(std::io::SeekFrom::Start(0)).map_err(io)?;
                read_bounded(file, len).map_err(io)?
            }
        };
        (bytes, path.display().to_string())
    };
    Ok((bytes, name))
}

/// Reads everything, taking memory with `try_reserve` so that a file too big for memory is
/// an error, not an abort.
pub(super) fn read_bounded(mut r: impl Read, hint: u64) -> std::io::Result<Vec<u8>> {
    let mut buf: Vec<u8> = Vec::new();
    buf.try_reserve_exact(
        usize::try_from(hint)
            .map_err(|_| too_big())?
            .saturating_add(1),
    )
    .map_err(|_| too_big())?;
    // Into memory already reserved: for a file of known size one `read_to_end` fills it
    // (never growing the buffer, which would abort when memory runs out); otherwise a chunk
    // at a time into capacity reserved fallibly.
    if hint > 0 {
        r.read_to_end(&mut buf)?;
        if buf.len() < buf.capacity() {
            return Ok(buf);
        }
    }
    loop {
        if buf.len() == buf.capacity() {
            buf.try_reserve(buf.len().max(64 * 1024))
                .map_err(|_| too_big())?;
        }
        let room = (buf.capacity() - buf.len()) as u64;
        if (&mut r).take(room).read_to_end(&mut buf)? == 0 {
            return Ok(buf);
        }
    }
}

/// Files at least this big are read in pieces on rayon's threads (when one figure may use
/// them): copying the page cache into fresh memory is a page fault every 4 KiB, which
/// costs microseconds on some machines.
const SHARED_READ: u64 = 4 << 20;

/// Pieces of a shared read.
const READ_PIECES: usize = 8;

/// The file `file` of `len` bytes (`regular`: a regular file) read in pieces on rayon's
/// threads ([`read_in_pieces`]) when it is big and one figure may use the pool; `None`
/// otherwise.
fn read_shared(file: &std::fs::File, len: u64, regular: bool) -> Option<std::io::Result<Vec<u8>>> {
    (cfg!(unix) && regular && len >= SHARED_READ && crate::util::parallel::may_share())
        .then(|| read_in_pieces(file, len))
}

/// The whole regular file `file` of `len` bytes read in [`READ_PIECES`] pieces on rayon's
/// threads, into zeroed memory that the system maps lazily (so the pages are first touched
/// by the reading threads): an error when a piece cannot be read whole or memory runs out.
/// A file that grew meanwhile is read on to its end.
#[cfg(unix)]
fn read_in_pieces(file: &std::fs::File, len: u64) -> std::io::Result<Vec<u8>> {
    use rayon::prelude::*;
    use std::os::unix::fs::FileExt;
    let n = usize::try_from(len).map_err(|_| too_big())?;
    let mut buf = bytemuck::allocation::try_zeroed_vec::<u8>(n).map_err(|()| too_big())?;
    let piece = n.div_ceil(READ_PIECES).max(1);
    buf.par_chunks_mut(piece)
        .enumerate()
        .try_for_each(|(k, chunk)| file.read_exact_at(chunk, (k * piece) as u64))?;
    // More than the size said (a file still being written): the rest in turn.
    let mut more = file;
    more.seek(std::io::SeekFrom::Start(len))?;
    let rest = read_bounded(more, 0)?;
    buf.try_reserve_exact(rest.len()).map_err(|_| too_big())?;
    buf.extend_from_slice(&rest);
    Ok(buf)
}

#[cfg(not(unix))]
fn read_in_pieces(_file: &std::fs::File, _len: u64) -> std::io::Result<Vec<u8>> {
    Err(std::io::Error::other("reads in pieces are for unix"))
}

fn too_big() -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::OutOfMemory,
        "the file is too large to read into memory",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A big file read in pieces is the file, and so is one that grows past its size; a
    /// file that shrank is an error.
    #[test]
    fn shared_reads_give_the_whole_file() {
        let dir = tempfile::tempdir().expect("a temporary directory");
        let path = dir.path().join("big.csv");
        let bytes: Vec<u8> = (0..(SHARED_READ as usize + 12_345))
            .map(|i| b"0123456789,\n"[i % 12])
            .collect();
        std::fs::write(&path, &bytes).expect("written");
        let (got, _) = read_source(&path).expect("read");
        assert!(got == bytes);
        let file = std::fs::File::open(&path).expect("opened");
        let len = bytes.len() as u64;
        assert!(read_in_pieces(&file, len).expect("read") == bytes);
        // A size smaller than the file: the rest is read on.
        assert!(read_in_pieces(&file, SHARED_READ).expect("read") == bytes);
        // A size bigger than the file: an error (the caller reads it again in turn).
        assert!(read_in_pieces(&file, len + 10).is_err());
        // Small files and other kinds of file are read in turn.
        assert!(read_shared(&file, 100, true).is_none());
        assert!(read_shared(&file, len, false).is_none());
    }
}
