//! Fit a natural cubic spline through five points (uniform t = 0..4) and evaluate it, its
//! first and second derivatives at t = 1.5. `cargo run --example fit_and_eval`
use splinefig::{CubicSpline, FitOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let points = [
        [0.0, 0.0, 0.0],
        [1.0, 2.0, 0.0],
        [2.0, 3.0, 0.0],
        [4.0, 3.0, 0.0],
        [5.0, 1.0, 0.0],
    ];
    let knots = (0..points.len()).map(|i| i as f64).collect();
    let spline = CubicSpline::fit(&points, 2, knots, FitOptions::default())?;
    let (p, d, dd) = (spline.eval(1.5), spline.deriv(1.5), spline.deriv2(1.5));
    println!("P(1.5) = ({:.6}, {:.6})", p[0], p[1]);
    println!(
        "P'(1.5) = ({:.6}, {:.6}), P''(1.5) = ({:.6}, {:.6})",
        d[0], d[1], dd[0], dd[1]
    );
    Ok(())
}
