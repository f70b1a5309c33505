use super::*;

#[test]
fn parses_hex_and_named_colours() {
    assert_eq!(Color::parse("#fff"), Ok(Color::WHITE));
    assert_eq!(Color::parse("#0072B2"), Ok(Color::rgb(0, 0x72, 0xb2)));
    assert_eq!(
        Color::parse("#11223344"),
        Ok(Color::rgba(0x11, 0x22, 0x33, 0x44))
    );
    assert_eq!(
        Color::parse("RebeccaPurple"),
        Ok(Color::rgb(0x66, 0x33, 0x99))
    );
    assert_eq!(Color::parse("transparent"), Ok(Color::TRANSPARENT));
    assert!(Color::parse("#12").is_err());
    assert!(Color::parse("#ggg").is_err());
    assert!(Color::parse("blurple").is_err());
}

#[test]
fn the_colour_table_is_sorted_for_binary_search() {
    assert!(CSS_COLORS.windows(2).all(|w| w[0].0 < w[1].0));
}
