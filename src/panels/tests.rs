//! Unit tests of the grid, its layout and its letters.

use super::*;

#[test]
fn grids_parse_and_refuse() {
    assert_eq!(
        "1X3".parse::<PanelGrid>().map(|g| (g.rows, g.cols)),
        Ok((1, 3))
    );
    for bad in ["2", "2x", "x2", "0x1", "2x-1", "a x b"] {
        assert!(bad.parse::<PanelGrid>().is_err(), "{bad}");
    }
    assert!(
        "30x30"
            .parse::<PanelGrid>()
            .unwrap_err()
            .contains("at most 400")
    );
}

#[test]
fn cells_fill_by_row_or_column() {
    let mut g = PanelGrid::new(2, 3);
    assert_eq!(
        (0..6).map(|i| g.cell(i)).collect::<Vec<_>>()[..4],
        [(0, 0), (0, 1), (0, 2), (1, 0)]
    );
    g.order = PanelOrder::Column;
    assert_eq!(
        (0..4).map(|i| g.cell(i)).collect::<Vec<_>>(),
        [(0, 0), (1, 0), (0, 1), (1, 1)]
    );
}

#[test]
fn frames_align_in_rows_and_columns_and_share_one_size() {
    let g = PanelGrid::new(2, 2);
    let at = [(0, 0), (0, 1), (1, 0), (1, 1)];
    let rooms = [
        [40.0, 10.0, 5.0, 30.0],
        [55.0, 12.0, 8.0, 20.0],
        [61.0, 9.0, 4.0, 35.0],
        [38.0, 20.0, 6.0, 31.0],
    ];
    let cells = constrained(&rooms, &at, &g, [600.0, 400.0], 10.0).unwrap();
    let abs = |i: usize| {
        let (o, _, f) = cells[i];
        [o[0] + f[0], o[1] + f[1], o[0] + f[2], o[1] + f[3]]
    };
    let f: Vec<[f64; 4]> = (0..4).map(abs).collect();
    assert_eq!((f[0][0], f[0][2]), (f[2][0], f[2][2])); // a column shares its left and right
    assert_eq!((f[1][0], f[1][2]), (f[3][0], f[3][2]));
    assert_eq!((f[0][1], f[0][3]), (f[1][1], f[1][3])); // a row its top and bottom
    assert_eq!((f[2][1], f[2][3]), (f[3][1], f[3][3]));
    // One frame size; the rooms are the most of each column and row.
    let size = |f: [f64; 4]| (f[2] - f[0], f[3] - f[1]);
    assert!(f.iter().all(|&x| size(x) == size(f[0])));
    assert_eq!(f[0][0], 61.0);
    assert_eq!(f[1][0], 61.0 + 5.0 + size(f[0]).0 + 10.0 + 55.0);
    // Everything fits in the area.
    assert!(f[3][2] + 8.0 <= 600.0 && f[3][3] + 35.0 <= 400.0);
    assert!(constrained(&rooms, &at, &g, [150.0, 100.0], 10.0).is_err());
}

#[test]
fn roman_numerals() {
    assert_eq!(
        [roman(1), roman(4), roman(9), roman(14), roman(40)],
        ["i", "iv", "ix", "xiv", "xl"]
    );
}
