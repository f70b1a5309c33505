//! Golden-image comparison for the tests (resvg's harness is the model).
//!
//! `golden/<group>/<case>.png` holds the approved image. Images are compared as decoded
//! pixels, never bytes: a pixel differs when any channel differs by more than 1; two fully
//! transparent pixels are equal. On a difference, `target/golden-diffs/<group>/<case>.png`
//! shows expected | mask | actual. `UPDATE_GOLDEN=1 cargo test` writes missing or changed
//! goldens and still fails; with the `CI` variable set goldens are never written.
#![allow(dead_code)]

use std::path::PathBuf;

use super::root;

/// Number of differing pixels between two RGBA8 buffers of the same size.
pub fn count_differences(a: &[u8], b: &[u8]) -> (usize, Vec<bool>) {
    let mut mask = Vec::with_capacity(a.len() / 4);
    let mut n = 0;
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let both_clear = p[3] == 0 && q[3] == 0;
        let differs = !both_clear && p.iter().zip(q).any(|(x, y)| x.abs_diff(*y) > 1);
        n += differs as usize;
        mask.push(differs);
    }
    (n, mask)
}

/// Compares PNG bytes with `golden/<name>.png`; see the module docs.
#[track_caller]
pub fn assert_golden(name: &str, png: &[u8]) {
    let path = root().join("golden").join(format!("{name}.png"));
    let actual = image::load_from_memory(png)
        .expect("our PNG decodes")
        .to_rgba8();
    let update =
        std::env::var("UPDATE_GOLDEN").is_ok_and(|v| v == "1") && std::env::var_os("CI").is_none();
    let expected = match image::open(&path) {
        Ok(img) => img.to_rgba8(),
        Err(_) if update => {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, png).unwrap();
            panic!(
                "golden {} written (it was missing): look at it, then rerun",
                path.display()
            );
        }
        Err(e) => panic!(
            "golden {} missing or unreadable ({e}); run UPDATE_GOLDEN=1 cargo test to create it",
            path.display()
        ),
    };
    if expected.dimensions() != actual.dimensions() {
        if update {
            std::fs::write(&path, png).unwrap();
            panic!(
                "golden {} updated (size changed): look at it, then rerun",
                path.display()
            );
        }
        panic!(
            "{name}: size {:?} differs from the golden's {:?}",
            actual.dimensions(),
            expected.dimensions()
        );
    }
    let (n, mask) = count_differences(expected.as_raw(), actual.as_raw());
    if n == 0 {
        return;
    }
    if update {
        std::fs::write(&path, png).unwrap();
        panic!(
            "golden {} updated ({n} pixels changed): look at it, then rerun",
            path.display()
        );
    }
    let diff_path = write_diff(name, &expected, &mask, &actual);
    panic!(
        "{name}: {n} pixels differ from {}; expected | mask | actual in {}",
        path.display(),
        diff_path.display()
    );
}

fn write_diff(
    name: &str,
    expected: &image::RgbaImage,
    mask: &[bool],
    actual: &image::RgbaImage,
) -> PathBuf {
    let (w, h) = expected.dimensions();
    let mut out = image::RgbaImage::new(3 * w, h);
    for y in 0..h {
        for x in 0..w {
            out.put_pixel(x, y, *expected.get_pixel(x, y));
            let m = if mask[(y * w + x) as usize] {
                [255, 0, 0, 255]
            } else {
                [255, 255, 255, 255]
            };
            out.put_pixel(w + x, y, image::Rgba(m));
            out.put_pixel(2 * w + x, y, *actual.get_pixel(x, y));
        }
    }
    let path = root()
        .join("target/golden-diffs")
        .join(format!("{name}.png"));
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    out.save(&path).unwrap();
    path
}
