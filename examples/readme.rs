//! The README's Library example, verbatim between the two markers (tests/readme_examples.rs
//! checks that they match), run by CI as a program: `cargo run --example readme`. It runs in
//! a scratch folder, so `figure.pdf` lands there.
#![allow(unused_variables)]

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scratch = tempfile::tempdir()?;
    std::env::set_current_dir(scratch.path())?;
    // README begin
    use splinefig::{CurveStyle, EndCondition, Figure, FitOptions, Parameterization, Spline};

    // Fit and evaluate: positions and derivatives come back as points of the spline's type.
    let options = FitOptions {
        parameterization: Parameterization::Centripetal,
        end_condition: EndCondition::NotAKnot,
        ..FitOptions::default()
    };
    let spline = Spline::fit(&[[0.0, 0.0], [1.0, 2.0], [2.5, 3.0], [4.0, 1.5]], options)?;
    let (p, v) = (spline.eval(1.5), spline.deriv(1.5)); // Point2 in data units, dP/dt
    let beziers = spline.to_beziers(); // exact cubic Beziers; to_kurbo()

    // A figure: the options are the CLI's (same names, table, defaults and checks).
    let figure = Figure::new()
        .size("16cmx10cm")
        .dpi(300.0)
        .axes(true)
        .legend(true)
        .set("marker", "square")?
        .curve(&spline, CurveStyle::named("fitted"))
        .curve(
            [(0.0, 3.0), (2.0, 0.5), (4.0, 3.0)],
            CurveStyle::named("raw points"),
        );
    let png: Vec<u8> = figure.render_png()?; // or render_svg, render_pdf
    figure.save("figure.pdf")?; // format from the extension
    // README end
    assert!(png.starts_with(b"\x89PNG") && scratch.path().join("figure.pdf").is_file());
    assert_eq!(beziers.len(), 3);
    println!("P(1.5) = {p:?}, P'(1.5) = {v:?}; {} PNG bytes", png.len());
    Ok(())
}
