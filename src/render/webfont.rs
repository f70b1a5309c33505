//! Subset fonts a browser accepts, for SVG `@font-face` rules.
//!
//! The PDF's subsets (subsetter) drop the `cmap` and `OS/2` tables, which a PDF does not
//! need but a browser's font sanitizer (OTS, in Chromium and Firefox) does: without a
//! `cmap` no character finds its glyph. [`subset_for_web`] keeps the glyphs of the given
//! characters, then adds a `cmap` mapping those characters to the subset's glyph ids
//! (format 4 for the Basic Multilingual Plane, format 12 as well when a character lies
//! beyond it) and the original `OS/2`, and rebuilds the table directory with its
//! checksums and `head.checkSumAdjustment`, as the OpenType specification gives them.

use std::collections::BTreeMap;

use crate::text::FontData;

/// The font `data` cut down to the glyphs of `chars` (and `.notdef`), with a `cmap` for
/// exactly those characters; `None` when the font does not parse or subset (the SVG then
/// names the family alone).
pub fn subset_for_web(data: &FontData, chars: impl IntoIterator<Item = char>) -> Option<Vec<u8>> {
    let face = data.face()?;
    let mut remapper = subsetter::GlyphRemapper::new();
    remapper.remap(0);
    let mut wanted: BTreeMap<char, u16> = BTreeMap::new();
    for c in chars {
        if let Some(gid) = face.glyph_index(c) {
            wanted.insert(c, gid.0);
        }
    }
    // Subset ids in the order of the original ids: the same characters, the same bytes.
    let mut gids: Vec<u16> = wanted.values().copied().collect();
    gids.sort_unstable();
    for gid in gids {
        remapper.remap(gid);
    }
    let map: BTreeMap<char, u16> = wanted
        .into_iter()
        .filter_map(|(c, gid)| Some((c, remapper.get(gid)?)))
        .collect();
    let subset = subsetter::subset(data.data, data.index, &remapper).ok()?;
    let mut tables = read_tables(&subset)?;
    tables.retain(|(tag, _)| tag != b"cmap" && tag != b"OS/2");
    tables.push((*b"cmap", cmap(&map)));
    let original = read_face_tables(data.data, data.index)?;
    if let Some((_, os2)) = original.into_iter().find(|(tag, _)| tag == b"OS/2") {
        tables.push((*b"OS/2", os2));
    }
    tables.sort_by_key(|t| t.0);
    Some(write_sfnt(&subset[0..4], &tables))
}

/// The tables of a single-face sfnt, as `(tag, bytes)`.
fn read_tables(font: &[u8]) -> Option<Vec<([u8; 4], Vec<u8>)>> {
    read_directory(font, 0)
}

/// The tables of face `index` of a font file or collection.
fn read_face_tables(font: &[u8], index: u32) -> Option<Vec<([u8; 4], Vec<u8>)>> {
    if font.get(0..4)? == b"ttcf" {
        let at = 12 + 4 * index as usize;
        let offset = u32::from_be_bytes(font.get(at..at + 4)?.try_into().ok()?) as usize;
        read_directory(font, offset)
    } else {
        read_directory(font, 0)
    }
}

fn read_directory(font: &[u8], at: usize) -> Option<Vec<([u8; 4], Vec<u8>)>> {
    let u16_at = |i: usize| Some(u16::from_be_bytes(font.get(i..i + 2)?.try_into().ok()?));
    let u32_at = |i: usize| Some(u32::from_be_bytes(font.get(i..i + 4)?.try_into().ok()?));
    let count = usize::from(u16_at(at + 4)?);
    let mut tables = Vec::with_capacity(count);
    for i in 0..count {
        let record = at + 12 + 16 * i;
        let tag: [u8; 4] = font.get(record..record + 4)?.try_into().ok()?;
        let offset = u32_at(record + 8)? as usize;
        let len = u32_at(record + 12)? as usize;
        tables.push((tag, font.get(offset..offset.checked_add(len)?)?.to_vec()));
    }
    Some(tables)
}

/// A `cmap` table for `map` (character to glyph id): a (3, 1) format-4 subtable of the
/// characters up to U+FFFF, one segment per run of consecutive characters with consecutive
/// glyph ids, and a (3, 10) format-12 subtable of all of them when any lies beyond.
fn cmap(map: &BTreeMap<char, u16>) -> Vec<u8> {
    // Runs of (first char, last char, first glyph).
    let mut runs: Vec<(u32, u32, u16)> = Vec::new();
    for (&c, &g) in map {
        let c = u32::from(c);
        match runs.last_mut() {
            Some((start, last, first_glyph))
                if *last + 1 == c && u32::from(*first_glyph) + (c - *start) == u32::from(g) =>
            {
                *last = c;
            }
            _ => runs.push((c, c, g)),
        }
    }
    let bmp: Vec<(u32, u32, u16)> = runs
        .iter()
        .filter(|r| r.0 <= 0xFFFF)
        .map(|&(a, b, g)| (a, b.min(0xFFFE), g))
        .collect();
    let wide = runs.iter().any(|r| r.1 > 0xFFFF);

    let mut f4 = Vec::new();
    let seg_count = bmp.len() + 1; // and the closing 0xFFFF segment
    let mut search = 1usize;
    let mut selector = 0u16;
    while search * 2 <= seg_count {
        search *= 2;
        selector += 1;
    }
    let push16 = |v: &mut Vec<u8>, x: u16| v.extend_from_slice(&x.to_be_bytes());
    push16(&mut f4, 4); // format
    push16(&mut f4, 0); // length, set below
    push16(&mut f4, 0); // language
    push16(&mut f4, (2 * seg_count) as u16);
    push16(&mut f4, (2 * search) as u16);
    push16(&mut f4, selector);
    push16(&mut f4, (2 * seg_count - 2 * search) as u16);
    for &(_, end, _) in &bmp {
        push16(&mut f4, end as u16);
    }
    push16(&mut f4, 0xFFFF);
    push16(&mut f4, 0); // reservedPad
    for &(start, _, _) in &bmp {
        push16(&mut f4, start as u16);
    }
    push16(&mut f4, 0xFFFF);
    for &(start, _, glyph) in &bmp {
        push16(&mut f4, glyph.wrapping_sub(start as u16));
    }
    push16(&mut f4, 1); // 0xFFFF + 1 = glyph 0
    for _ in 0..seg_count {
        push16(&mut f4, 0); // idRangeOffset: glyph = char + idDelta
    }
    let len = f4.len() as u16;
    f4[2..4].copy_from_slice(&len.to_be_bytes());

    let mut f12 = Vec::new();
    if wide {
        let push32 = |v: &mut Vec<u8>, x: u32| v.extend_from_slice(&x.to_be_bytes());
        push16(&mut f12, 12);
        push16(&mut f12, 0);
        push32(&mut f12, (16 + 12 * runs.len()) as u32);
        push32(&mut f12, 0);
        push32(&mut f12, runs.len() as u32);
        for &(start, end, glyph) in &runs {
            push32(&mut f12, start);
            push32(&mut f12, end);
            push32(&mut f12, u32::from(glyph));
        }
    }

    let subtables = if wide { 2 } else { 1 };
    let mut out = Vec::new();
    push16(&mut out, 0); // version
    push16(&mut out, subtables);
    let first = 4 + 8 * u32::from(subtables);
    push16(&mut out, 3);
    push16(&mut out, 1);
    out.extend_from_slice(&first.to_be_bytes());
    if wide {
        push16(&mut out, 3);
        push16(&mut out, 10);
        out.extend_from_slice(&(first + f4.len() as u32).to_be_bytes());
    }
    out.extend_from_slice(&f4);
    out.extend_from_slice(&f12);
    out
}

/// An sfnt file of `tables` (sorted by tag) after the version `flavor` (4 bytes), each
/// table on a 4-byte boundary with its checksum, and `head.checkSumAdjustment` made so
/// that the whole file sums to 0xB1B0AFBA.
fn write_sfnt(flavor: &[u8], tables: &[([u8; 4], Vec<u8>)]) -> Vec<u8> {
    let count = tables.len();
    let mut search = 1usize;
    let mut selector = 0u16;
    while search * 2 <= count {
        search *= 2;
        selector += 1;
    }
    let mut out = Vec::new();
    out.extend_from_slice(flavor);
    out.extend_from_slice(&(count as u16).to_be_bytes());
    out.extend_from_slice(&((16 * search) as u16).to_be_bytes());
    out.extend_from_slice(&selector.to_be_bytes());
    out.extend_from_slice(&((16 * count - 16 * search) as u16).to_be_bytes());
    let mut offset = 12 + 16 * count;
    let mut head_at = None;
    for (tag, data) in tables {
        let mut data = data.clone();
        if tag == b"head" && data.len() >= 12 {
            data[8..12].fill(0);
            head_at = Some(offset);
        }
        out.extend_from_slice(tag);
        out.extend_from_slice(&checksum(&data).to_be_bytes());
        out.extend_from_slice(&(offset as u32).to_be_bytes());
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        offset += data.len().div_ceil(4) * 4;
    }
    for (tag, data) in tables {
        let start = out.len();
        out.extend_from_slice(data);
        if tag == b"head" && data.len() >= 12 {
            out[start + 8..start + 12].fill(0);
        }
        while out.len() % 4 != 0 {
            out.push(0);
        }
    }
    if let Some(at) = head_at {
        let adjust = 0xB1B0_AFBAu32.wrapping_sub(checksum(&out));
        out[at + 8..at + 12].copy_from_slice(&adjust.to_be_bytes());
    }
    out
}

/// The OpenType table checksum: the sum of big-endian u32 words, zero-padded.
fn checksum(data: &[u8]) -> u32 {
    data.chunks(4).fold(0u32, |sum, word| {
        let mut w = [0u8; 4];
        w[..word.len()].copy_from_slice(word);
        sum.wrapping_add(u32::from_be_bytes(w))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::{DEFAULT_FONT, font};

    #[test]
    fn the_subset_maps_each_character_to_its_own_glyph() {
        let text = "Seed curve 0123 (m s\u{2212}2) \u{b5}\u{e9}";
        let bytes = subset_for_web(font(DEFAULT_FONT), text.chars()).unwrap();
        // Whole-file checksum as the OpenType specification sets it.
        assert_eq!(checksum(&bytes), 0xB1B0_AFBA);
        let sub = ttf_parser::Face::parse(&bytes, 0).unwrap();
        let original = font(DEFAULT_FONT).face().unwrap();
        for c in text.chars() {
            let new = sub.glyph_index(c).unwrap_or_else(|| panic!("{c:?} lost"));
            let old = original.glyph_index(c).unwrap();
            assert_eq!(
                sub.glyph_hor_advance(new),
                original.glyph_hor_advance(old),
                "{c:?}"
            );
            assert_eq!(
                sub.glyph_bounding_box(new),
                original.glyph_bounding_box(old),
                "{c:?}"
            );
        }
        assert!(sub.glyph_index('Z').is_none(), "a glyph not asked for");
        assert!(sub.tables().os2.is_some(), "OS/2 kept for browsers");
        assert!(bytes.len() < 20_000, "{} bytes", bytes.len());
    }

    #[test]
    fn characters_beyond_the_bmp_get_a_format_12_subtable() {
        let map: BTreeMap<char, u16> = [('A', 3), ('B', 4), ('C', 9), ('\u{1d465}', 5)].into();
        let table = cmap(&map);
        let parsed = ttf_parser::cmap::Table::parse(&table).unwrap();
        let look = |c: char| {
            parsed
                .subtables
                .into_iter()
                .find_map(|s| s.glyph_index(u32::from(c)))
                .map(|g| g.0)
        };
        assert_eq!(look('A'), Some(3));
        assert_eq!(look('B'), Some(4));
        assert_eq!(look('C'), Some(9));
        assert_eq!(look('\u{1d465}'), Some(5));
        assert_eq!(look('D'), None);
        assert_eq!(parsed.subtables.len(), 2);
    }
}
