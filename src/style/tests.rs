use super::*;

#[test]
fn absurd_sizes_are_refused() {
    let s = Style {
        view: crate::view::ViewOptions {
            width: 40_000,
            ..Default::default()
        },
        ..Style::default()
    };
    assert!(s.validate().is_err());
    let s = Style {
        view: crate::view::ViewOptions {
            width: 20_000,
            height: 20_000,
            ..Default::default()
        },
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
