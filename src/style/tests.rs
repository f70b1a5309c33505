use super::*;

#[test]
fn absurd_sizes_are_refused() {
    let s = Style {
        width: 40_000,
        ..Style::default()
    };
    assert!(s.validate().is_err());
    let s = Style {
        width: 20_000,
        height: 20_000,
        ..Style::default()
    };
    assert!(
        s.validate()
            .unwrap_err()
            .to_string()
            .contains("more than the limit")
    );
    assert!(Style::default().validate().is_ok());
}
