use super::*;

#[test]
fn yiq_distance_of_black_and_white_is_the_largest_between_greys() {
    // Black against white: only Y differs, by 255 (the Y weights sum to 1).
    let d = color_delta([0, 0, 0, 255], [255, 255, 255, 255], 0, 0);
    assert!((d - 0.5053 * 255.0 * 255.0).abs() < 0.01, "{d}");
    for g in [1u8, 60, 128, 254] {
        assert!(color_delta([0, 0, 0, 255], [g, g, g, 255], 0, 0) < d);
    }
    // The largest of all is red against cyan: MAX_YIQ_DELTA.
    let max = color_delta([255, 0, 0, 255], [0, 255, 255, 255], 0, 0);
    assert!((max - MAX_YIQ_DELTA).abs() < 0.5, "{max}");
    // The first brighter: negative.
    assert!(color_delta([255, 255, 255, 255], [0, 0, 0, 255], 0, 0) < 0.0);
    assert_eq!(color_delta([10, 20, 30, 255], [10, 20, 30, 255], 0, 0), 0.0);
    assert_eq!(color_delta([10, 20, 30, 0], [200, 0, 0, 0], 0, 0), 0.0);
}

#[test]
fn yiq_distance_matches_a_hand_computation() {
    // Pure red against black: Y = 0.29889531 * 255, I = 0.59597799 * 255, Q = 0.21147017 * 255.
    let (y, i, q) = (
        0.298_895_31 * 255.0,
        0.595_977_99 * 255.0,
        0.211_470_17 * 255.0,
    );
    let want = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
    let got = color_delta([0, 0, 0, 255], [255, 0, 0, 255], 3, 4);
    assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    // Every distance stays within [0, 35215].
    for (p, q) in [
        ([255, 0, 0, 255], [0, 255, 255, 255]),
        ([0, 0, 255, 255], [255, 255, 0, 255]),
    ] {
        assert!(color_delta(p, q, 0, 0).abs() <= 35215.5);
    }
}

#[test]
fn translucent_pixels_are_blended_over_the_checkerboard() {
    // 50 % black over the light square (255) and over the dark one (204) differ.
    let on = AlphaBackground::Checkerboard;
    let a = color_delta_on([0, 0, 0, 128], [128, 128, 128, 255], 0, 0, on);
    let b = color_delta_on([0, 0, 0, 128], [128, 128, 128, 255], 8, 0, on);
    assert!(a.abs() < 1.0 && b.abs() > 100.0, "{a} {b}");
}

fn flat(w: u32, h: u32, c: [u8; 4]) -> Image {
    Image {
        width: w,
        height: h,
        data: c.repeat((w * h) as usize).into(),
    }
}

#[test]
fn counts_bbox_and_rms_of_a_changed_block() {
    let a = flat(10, 10, [255, 255, 255, 255]);
    let mut b = a.clone();
    for y in 2..4 {
        for x in 5..8 {
            let i = 4 * (y * 10 + x) as usize;
            b.data[i..i + 4].copy_from_slice(&[0, 0, 0, 255]);
        }
    }
    let c = compare(
        &a,
        &b,
        &DiffOptions {
            want_image: true,
            ..DiffOptions::default()
        },
    );
    assert_eq!(c.diff_pixels, 6);
    assert_eq!(c.bbox, Some([5, 2, 7, 3]));
    assert_eq!(c.max_channel_delta, 255);
    let rms = (6.0 * 3.0 * 255.0f64.powi(2) / 400.0).sqrt();
    assert!((c.rms - rms).abs() < 1e-9);
    let img = c.image.unwrap();
    assert_eq!(
        img.pixel(5, 2),
        [255, 0, 0, 255],
        "red: pixelmatch paints darker pixels red too"
    );
    let ignore = DiffOptions {
        ignore: vec![[5, 2, 6, 3]],
        ..DiffOptions::default()
    };
    let c = compare(&a, &b, &ignore);
    assert_eq!((c.diff_pixels, c.ignored_pixels), (2, 4));
}

#[test]
fn size_mismatch_counts_the_rest_as_different() {
    let a = flat(4, 4, [1, 2, 3, 255]);
    let b = flat(5, 4, [1, 2, 3, 255]);
    let c = compare(&a, &b, &DiffOptions::default());
    assert!(c.size_mismatch);
    assert_eq!(c.diff_pixels, 4);
    assert_eq!(c.total_pixels, 20);
}

#[test]
fn rectangles_parse() {
    assert_eq!(parse_rect("1:2-30:40"), Ok([1, 2, 30, 40]));
    assert_eq!(parse_rect("30:40-1:2"), Ok([1, 2, 30, 40]));
    assert!(parse_rect("1:2:3").is_err());
}
