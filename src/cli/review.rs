//! `splinefig golden review` at a terminal: one pending golden at a time, as `cargo insta
//! review` does. Its summary (size, differing pixels, where), the images (inline where the
//! terminal shows images: kitty's graphics protocol or iTerm2's; else their paths, and the
//! review page for a browser), and one key: `a` accept, `r` reject, `s` skip, `q` quit.
//! Without a terminal the command keeps its plain listing.

use std::io::{IsTerminal, Write};
use std::path::Path;

use base64::Engine;

/// True when both standard input and standard output are terminals (and `SPLINEFIG_REVIEW`
/// is not `list`).
pub fn interactive() -> bool {
    std::env::var("SPLINEFIG_REVIEW").as_deref() != Ok("list")
        && std::io::stdin().is_terminal()
        && std::io::stdout().is_terminal()
}

/// Which inline image protocol the terminal speaks, from its environment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Protocol {
    Kitty,
    ITerm,
    None,
}

fn protocol() -> Protocol {
    let term = std::env::var("TERM").unwrap_or_default();
    let program = std::env::var("TERM_PROGRAM").unwrap_or_default();
    if term.contains("kitty") || std::env::var_os("KITTY_WINDOW_ID").is_some() {
        Protocol::Kitty
    } else if program == "iTerm.app" || program == "WezTerm" {
        Protocol::ITerm
    } else {
        Protocol::None
    }
}

/// The escape sequence that shows `png` inline, or `None` when the terminal shows no images.
fn inline_image(png: &[u8], proto: Protocol) -> Option<String> {
    let data = base64::engine::general_purpose::STANDARD.encode(png);
    match proto {
        Protocol::Kitty => {
            // Chunks of at most 4096 bytes, `m=1` on all but the last.
            let chunks: Vec<&[u8]> = data.as_bytes().chunks(4096).collect();
            let mut out = String::new();
            for (i, c) in chunks.iter().enumerate() {
                let more = u8::from(i + 1 < chunks.len());
                let head = if i == 0 { "a=T,f=100," } else { "" };
                out.push_str(&format!(
                    "\x1b_G{head}m={more};{}\x1b\\",
                    String::from_utf8_lossy(c)
                ));
            }
            Some(out)
        }
        Protocol::ITerm => Some(format!(
            "\x1b]1337;File=inline=1;size={}:{data}\x07",
            png.len()
        )),
        Protocol::None => None,
    }
}

/// Reviews `pending` goldens of `dir` one by one.
pub fn run(dir: &Path, pending: &[String]) -> anyhow::Result<()> {
    let term = console::Term::stdout();
    let proto = protocol();
    let (mut accepted, mut rejected, mut skipped) = (0usize, 0usize, 0usize);
    let total = pending.len();
    for (k, name) in pending.iter().enumerate() {
        let shown = crate::util::escape::escape_controls(name);
        let mut out = std::io::stdout().lock();
        // A golden whose files leave the folder is refused: nothing of it is read or shown.
        let (golden, new) = match crate::golden::pending_files(dir, name) {
            Ok(files) => files,
            Err(e) => {
                writeln!(
                    out,
                    "\n[{}/{total}] {}",
                    k + 1,
                    crate::util::escape::escape_controls(&e.to_string())
                )?;
                writeln!(out, "skipped {shown}")?;
                skipped += 1;
                continue;
            }
        };
        let line = crate::golden::review_line(dir, name)?;
        writeln!(
            out,
            "\n[{}/{total}] {}",
            k + 1,
            crate::util::escape::escape_controls(&line)
        )?;
        for (label, path) in [("golden", &golden), ("new", &new)] {
            if !path.exists() {
                writeln!(out, "  {label}: (none)")?;
                continue;
            }
            writeln!(
                out,
                "  {label}: {}",
                crate::util::escape::escape_os(path.as_os_str())
            )?;
            // Vector goldens have no inline picture: their paths, and the review page.
            if path.extension().is_some_and(|e| e == "png" || e == "new")
                && crate::golden::pending_format(dir, name) == "png"
                && let Ok(png) = std::fs::read(path)
                && let Some(seq) = inline_image(&png, proto)
            {
                writeln!(out, "{seq}")?;
            }
        }
        write!(out, "  a accept, r reject, s skip, q quit: ")?;
        out.flush()?;
        drop(out);
        let key = loop {
            match term.read_char() {
                Ok(c @ ('a' | 'r' | 's' | 'q')) => break Some(c),
                Ok(_) => continue,
                Err(_) => break None, // end of input: stop as with q
            }
        };
        let mut out = std::io::stdout().lock();
        match key {
            Some('a') => {
                crate::golden::accept(dir, name)?;
                writeln!(out, "accepted {shown}")?;
                accepted += 1;
            }
            Some('r') => {
                crate::golden::reject(dir, name)?;
                writeln!(out, "rejected {shown}")?;
                rejected += 1;
            }
            Some('s') => {
                writeln!(out, "skipped {shown}")?;
                skipped += 1;
            }
            _ => {
                writeln!(out, "quit")?;
                break;
            }
        }
    }
    let left = total - accepted - rejected;
    let _ = writeln!(
        std::io::stdout(),
        "\n{accepted} accepted, {rejected} rejected, {skipped} skipped, {left} still pending"
    );
    Ok(())
}
