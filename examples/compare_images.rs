//! Compare two images as `splinefig diff` does (pixelmatch's YIQ rule, threshold 0.1,
//! anti-aliasing excluded) and count the pixels that differ.
//! `cargo run --example compare_images -- examples/approved.png examples/new.png`
use splinefig::{DiffOptions, Image, compare};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [a, b] = args.as_slice() else {
        return Err("usage: compare_images EXPECTED.png ACTUAL.png".into());
    };
    let c = compare(&Image::open(a)?, &Image::open(b)?, &DiffOptions::default());
    println!("{} of {} pixels differ", c.diff_pixels, c.total_pixels);
    Ok(())
}
