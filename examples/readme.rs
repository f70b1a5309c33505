//! The README's Library example, verbatim between the two markers (tests/readme_examples.rs
//! checks that they match), run by CI as a program: `cargo run --example readme`. It runs in
//! a scratch folder (holding a copy of `examples/seed.csv`), so `figure.pdf` lands there.
#![allow(unused_variables)]

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scratch = tempfile::tempdir()?;
    std::fs::create_dir(scratch.path().join("examples"))?;
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/examples/seed.csv"),
        scratch.path().join("examples/seed.csv"),
    )?;
    std::env::set_current_dir(scratch.path())?;
    // README begin
    use splinefig::{CurveStyle, EndCondition, Figure, FitOptions, Parameterization, Spline};

    // Read a point file (CSV, TSV, whitespace columns...): its curves, their source lines
    // and what the reader noticed. Fit the first curve in the plane.
    let file = splinefig::read_points("examples/seed.csv", &Default::default())?;
    let options = FitOptions {
        parameterization: Parameterization::Centripetal,
        end_condition: EndCondition::NotAKnot,
        ..FitOptions::default()
    };
    let spline = Spline::fit(&file.curves[0].points_2d()?, options)?;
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
    assert_eq!(beziers.len(), 5); // the six points of seed.csv
    println!("P(1.5) = {p:?}, P'(1.5) = {v:?}; {} PNG bytes", png.len());
    Ok(())
}
