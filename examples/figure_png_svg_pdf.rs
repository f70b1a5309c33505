//! Two curves with axes and a legend, written as PNG, SVG and PDF (the same figure three
//! times). `cargo run --example figure_png_svg_pdf -- target/figure`
use splinefig::{CurveStyle, Figure};

fn main() -> Result<(), splinefig::Error> {
    let stem = std::env::args().nth(1).unwrap_or_else(|| "figure".into());
    let wave: Vec<(f64, f64)> = (0..9).map(|i| (i as f64, (i as f64 * 0.8).sin())).collect();
    let figure = Figure::new()
        .size("16cmx10cm")
        .dpi(150.0)
        .axes(true)
        .legend(true)
        .curve(&wave, CurveStyle::named("sin 0.8t"))
        .curve(
            [(0.0, 1.0), (4.0, -1.0), (8.0, 1.0)],
            CurveStyle::named("three points"),
        );
    for ext in ["png", "svg", "pdf"] {
        figure.save(format!("{stem}.{ext}"))?;
    }
    Ok(())
}
