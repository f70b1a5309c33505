//! Fit a natural cubic spline through five points (uniform t = 0..4) and evaluate it, its
//! first and second derivatives at t = 1.5. `cargo run --example fit_and_eval`
use splinefig::{FitOptions, Spline};

fn main() -> Result<(), splinefig::Error> {
    let points = [[0.0, 0.0], [1.0, 2.0], [2.0, 3.0], [4.0, 3.0], [5.0, 1.0]];
    let spline = Spline::fit(&points, FitOptions::default())?;
    println!("P(1.5) = {:?}", spline.eval(1.5));
    println!("P'(1.5) = {:?}", spline.deriv(1.5));
    println!("P''(1.5) = {:?}", spline.second_deriv(1.5));
    Ok(())
}
