//! Source-over of premultiplied RGBA pixels, four channels at once.
//!
//! A pixel is its four bytes `[r, g, b, a]` read as one little-endian `u32`. The channels
//! are spread into the four 16-bit lanes of a `u64` (bytes 0 and 2 in the low half, 1 and 3
//! in the high half), where a product by a byte (at most 255 x 255) and the rounding of its
//! division by 255 stay within the lane. The results are exactly those of the byte-by-byte
//! rule `c = min(255, s + div255(d * (255 - s.a)))`, with `div255(v) = (v + 128 + ((v +
//! 128) >> 8)) >> 8` (the tests check it against that rule), so a pixel is one load, a few
//! multiplies and one store, and the 32-bit store after a 32-bit load never waits on four
//! byte stores of the pixel just drawn.

/// The low byte of each 16-bit lane.
const LANES: u64 = 0x00FF_00FF_00FF_00FF;

/// The pixel's channels in 16-bit lanes, in the order `r, b, g, a`.
#[inline(always)]
fn spread(p: u32) -> u64 {
    let p = u64::from(p);
    (p | (p << 24)) & LANES
}

/// The inverse of [`spread`] (each lane below 256).
#[inline(always)]
fn gather(l: u64) -> u32 {
    (l | (l >> 24)) as u32
}

/// Each channel of `p` times `k / 255` (`k <= 255`), rounded as `div255`.
#[inline(always)]
fn scale_lanes(p: u32, k: u32) -> u64 {
    let t = spread(p) * u64::from(k) + 0x0080_0080_0080_0080;
    ((t + ((t >> 8) & LANES)) >> 8) & LANES
}

/// Lane-wise `min(255, a + b)` for lanes below 256.
#[inline(always)]
fn add_saturating(a: u64, b: u64) -> u64 {
    let s = a + b;
    let over = (s >> 8) & 0x0001_0001_0001_0001;
    (s | (over * 0xFF)) & LANES
}

/// `src` over `dst`: `min(255, src + dst (255 - src.a) / 255)` per channel.
#[inline(always)]
pub(super) fn over(src: u32, dst: u32) -> u32 {
    let inv = 255 - (src >> 24);
    gather(add_saturating(spread(src), scale_lanes(dst, inv)))
}

/// Each channel of `p` times `k / 255` (`k <= 255`), rounded.
#[inline(always)]
pub(super) fn scale(p: u32, k: u32) -> u32 {
    gather(scale_lanes(p, k))
}

/// The pixel at byte `4 i` of `row`.
#[inline(always)]
pub(super) fn load(row: &[u8], i: usize) -> u32 {
    let mut b = [0u8; 4];
    b.copy_from_slice(&row[4 * i..4 * i + 4]);
    u32::from_le_bytes(b)
}

/// Stores pixel `p` at byte `4 i` of `row`.
#[inline(always)]
pub(super) fn store(row: &mut [u8], i: usize, p: u32) {
    row[4 * i..4 * i + 4].copy_from_slice(&p.to_le_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    fn div255(v: u32) -> u32 {
        (v + 128 + ((v + 128) >> 8)) >> 8
    }

    /// The byte-by-byte rule.
    fn over_bytes(src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
        let inv = 255 - u32::from(src[3]);
        std::array::from_fn(|k| {
            (u32::from(src[k]) + div255(u32::from(dst[k]) * inv)).min(255) as u8
        })
    }

    #[test]
    fn over_is_the_byte_rule_for_every_alpha_and_channel_pair() {
        // Every source alpha with every (source, destination) channel value, each channel
        // of the pixel a different pair, including non-premultiplied sources (s > s.a)
        // where the sum saturates.
        for sa in 0..=255u8 {
            for s in 0..=255u8 {
                for d in (0..=255u8).step_by(3) {
                    let src = [s, s.wrapping_mul(7), sa.min(s), sa];
                    let dst = [d, 255 - d, d / 2, d.wrapping_add(s)];
                    let got = over(u32::from_le_bytes(src), u32::from_le_bytes(dst));
                    assert_eq!(got.to_le_bytes(), over_bytes(src, dst), "{src:?} {dst:?}");
                }
            }
        }
    }

    #[test]
    fn scale_is_div255_of_each_channel() {
        for k in 0..=255u32 {
            for v in 0..=255u8 {
                let p = [v, 255 - v, v / 3, v.wrapping_mul(5)];
                let want: [u8; 4] = std::array::from_fn(|c| div255(u32::from(p[c]) * k) as u8);
                assert_eq!(scale(u32::from_le_bytes(p), k).to_le_bytes(), want);
            }
        }
    }

    #[test]
    fn load_and_store_are_little_endian_pixels() {
        let mut row = [0u8; 12];
        store(&mut row, 1, u32::from_le_bytes([1, 2, 3, 4]));
        assert_eq!(row, [0, 0, 0, 0, 1, 2, 3, 4, 0, 0, 0, 0]);
        assert_eq!(load(&row, 1), u32::from_le_bytes([1, 2, 3, 4]));
    }
}
