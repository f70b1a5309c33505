//! Build-time tables for the curve rasteriser (src/render/coverage.rs): the masks of the
//! 64 sample points of a pixel that lie on the inner side of a line, for 256 directions and
//! 184 offsets. Computed here (about 3 million tests) so that no run pays for them.

use std::f64::consts::PI;
use std::io::Write;

/// Directions of the line normal, over the full turn.
const ANGLES: usize = 256;
/// Offsets of the line from the pixel centre, in steps of 1/128 pixel.
const OFFSETS: usize = 184;
/// The offsets span [-DMAX, DMAX]; every sample is closer than this to the centre.
const DMAX: f64 = 92.0 / 128.0;

/// Sample `i` of 64, relative to the pixel centre: the Hammersley points
/// ((i + 0.5) / 64, (bit-reversed i + 0.5) / 64), a (0, 6, 2)-net in base 2 (every
/// elementary box of area 1/64 holds exactly one sample).
fn sample(i: usize) -> (f64, f64) {
    let rev = (i as u32).reverse_bits() >> 26;
    (
        (i as f64 + 0.5) / 64.0 - 0.5,
        (rev as f64 + 0.5) / 64.0 - 0.5,
    )
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR is set"));
    let mut bytes = Vec::with_capacity(ANGLES * OFFSETS * 8);
    for a in 0..ANGLES {
        let theta = 2.0 * PI * a as f64 / ANGLES as f64;
        let (uy, ux) = theta.sin_cos();
        for k in 0..OFFSETS {
            // The middle of offset bin k.
            let d = -DMAX + (k as f64 + 0.5) / 128.0;
            let mut mask = 0u64;
            for i in 0..64 {
                let (sx, sy) = sample(i);
                if sx * ux + sy * uy <= d {
                    mask |= 1 << i;
                }
            }
            bytes.extend_from_slice(&mask.to_le_bytes());
        }
    }
    let mut f = std::fs::File::create(out.join("coverage_lut.bin")).expect("OUT_DIR is writable");
    f.write_all(&bytes).expect("the table is written");
}
