//! Big zeroed buffers taken from the system in transparent huge pages where it offers them
//! (the image, [`crate::image::Pixels`], and the rasteriser's tile slabs).
//!
//! Touching fresh memory costs a page fault per 4 KiB page (about 1.5 µs each on the
//! machines measured): a 1600 x 1200 image is 1 900 of them, more than drawing a small
//! figure. Backed by 2 MiB pages the same bytes take a handful. The advice is only a hint:
//! where huge pages are off (or not on Linux) the buffers behave the same, only slower to
//! touch the first time.

use memmap2::MmapMut;

/// The size of a transparent huge page on x86-64 and most arm64 kernels.
pub(crate) const HUGE_PAGE: usize = 2 << 20;

/// An anonymous (zeroed) map holding `len` bytes from offset `start`, which is on a
/// huge-page boundary, with the whole huge pages under them advised as such. `None` when
/// the system refuses the map.
pub(crate) fn huge_map(len: usize) -> Option<(MmapMut, usize)> {
    // Whole huge pages for the bytes, and room to slide them to a boundary.
    let whole = len.checked_next_multiple_of(HUGE_PAGE)?.max(HUGE_PAGE);
    let mut map = MmapMut::map_anon(whole.checked_add(HUGE_PAGE)?).ok()?;
    let address = map.as_mut_ptr() as usize;
    let start = address.next_multiple_of(HUGE_PAGE) - address;
    #[cfg(target_os = "linux")]
    {
        // A hint; refused (an old kernel, huge pages off) it changes nothing.
        let _ = map.advise_range(memmap2::Advice::HugePage, start, whole);
    }
    Some((map, start))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_are_zero_aligned_and_hold_the_bytes() {
        for len in [1, 1000, HUGE_PAGE, HUGE_PAGE + 3] {
            let (mut map, start) = huge_map(len).unwrap();
            assert_eq!((map.as_ptr() as usize + start) % HUGE_PAGE, 0);
            assert!(map.len() >= start + len);
            assert!(map[start..start + len].iter().all(|&b| b == 0));
            map[start + len - 1] = 7;
            assert_eq!(map[start + len - 1], 7);
        }
    }
}
