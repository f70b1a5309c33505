//! Two curves with axes and a legend, written as PNG, SVG and PDF (the same figure three
//! times). `cargo run --example figure_png_svg_pdf -- target/figure`
use splinefig::{CurveStyle, Figure};

fn main() -> Result<(), splinefig::Error> {
    let stem = std::env::args().nth(1).unwrap_or_else(|| "figure".into());
    let wave: Vec<(f64, f64)> = (0..9).map(|i| (i as f64, (i as f64 * 0.8).sin())).collect();
    let three = [(0.0, 1.0), (4.0, -1.0), (8.0, 1.0)];
    let figure = Figure::new().size("16cmx10cm").axes(true).legend(true);
    let figure = figure.curve(&wave, CurveStyle::named("sin 0.8t"));
    let figure = figure.curve(three, CurveStyle::named("three points"));
    let save = |ext| figure.save(format!("{stem}.{ext}"));
    save("png").and(save("svg")).and(save("pdf"))
}
