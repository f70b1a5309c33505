//! A visual regression test as a program: render a figure and check it against its golden
//! image under golden/ (UPDATE_GOLDEN=new writes it for `splinefig golden review`).
//! `cargo run --example golden_test`
use splinefig::golden::{GoldenTolerance, check};
use splinefig::{Figure, Spline};

fn main() -> Result<(), splinefig::Error> {
    let points = [[0.0, 0.0], [1.0, 2.0], [2.0, 3.0], [4.0, 3.0], [5.0, 1.0]];
    let spline = Spline::fit(&points, Default::default())?;
    let figure = Figure::new().size("400x300").axes(true);
    let image = figure.curve(&spline, Default::default()).render_image()?;
    check("examples/golden_test", &image, GoldenTolerance::Exact)
}
