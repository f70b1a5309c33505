//! Big zeroed buffers taken from the system in transparent huge pages where it offers them.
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
/// huge-page boundary, with the whole huge pages under them advised as such.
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

/// `len` zeroed 64-bit words, in huge pages when the system offers them, else on the heap.
pub(crate) struct Words(WordStorage);

enum WordStorage {
    Heap(Vec<u64>),
    Mapped {
        map: MmapMut,
        start: usize,
        len: usize,
    },
}

impl Words {
    /// `len` zero words, or `None` when the memory cannot be had.
    pub(crate) fn zeroed(len: usize) -> Option<Words> {
        let bytes = len.checked_mul(8)?;
        if let Some((map, start)) = huge_map(bytes) {
            // Page-aligned, so the cast to words cannot fail; checked all the same.
            let words = Words(WordStorage::Mapped { map, start, len });
            if bytemuck::try_cast_slice::<u8, u64>(words.bytes()).is_ok() {
                return Some(words);
            }
        }
        let mut v: Vec<u64> = Vec::new();
        v.try_reserve_exact(len).ok()?;
        v.resize(len, 0);
        Some(Words(WordStorage::Heap(v)))
    }

    /// `len` zero words on the heap (aborting when there is no memory, as `vec!` does).
    pub(crate) fn heap(len: usize) -> Words {
        Words(WordStorage::Heap(vec![0; len]))
    }

    fn bytes(&self) -> &[u8] {
        match &self.0 {
            WordStorage::Heap(v) => bytemuck::cast_slice(v),
            WordStorage::Mapped { map, start, len } => &map[*start..*start + *len * 8],
        }
    }

    /// The words.
    pub(crate) fn as_mut(&mut self) -> &mut [u64] {
        match &mut self.0 {
            WordStorage::Heap(v) => v,
            WordStorage::Mapped { map, start, len } => {
                // Checked when made: aligned and a whole number of words.
                bytemuck::try_cast_slice_mut(&mut map[*start..*start + *len * 8])
                    .unwrap_or_default()
            }
        }
    }

    /// The words.
    #[cfg(test)]
    pub(crate) fn as_ref(&self) -> &[u64] {
        bytemuck::try_cast_slice(self.bytes()).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_zero_aligned_and_writable() {
        for len in [1, 1000, HUGE_PAGE / 8, HUGE_PAGE / 8 + 3] {
            let mut w = Words::zeroed(len).unwrap();
            assert_eq!(w.as_ref().len(), len);
            assert!(w.as_ref().iter().all(|&x| x == 0));
            w.as_mut()[len - 1] = 7;
            assert_eq!(w.as_ref()[len - 1], 7);
        }
        let (map, start) = huge_map(10).unwrap();
        assert_eq!((map.as_ptr() as usize + start) % HUGE_PAGE, 0);
    }
}
