//! Where a render's time goes: the phases of the pipeline, for `render --stats` and the
//! `SPLINEFIG_TIMING` variable.

use std::time::Instant;

/// Milliseconds spent in each phase of one render.
///
/// ```
/// use splinefig::{Figure, OutputFormat, util::timing::Timings};
/// let mut t = Timings::default();
/// let fitted = Figure::new().curve([[0.0, 0.0], [1.0, 1.0]], Default::default()).into_fitted(Some(&mut t))?;
/// fitted.render_with(OutputFormat::Png, Some(&mut t), |_| {})?;
/// assert!(t.report().contains("encode"));
/// # Ok::<(), splinefig::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    /// Reading and parsing the point file.
    pub parse: f64,
    /// Fitting the splines.
    pub fit: f64,
    /// The data window, projection and layout (axes, ticks, margins).
    pub view: f64,
    /// Flattening the curves into polylines (and clipping them).
    pub flatten: f64,
    /// Allocating the image and filling its background (mostly the page faults of
    /// touching `4 x width x height` fresh bytes).
    pub canvas: f64,
    /// Stroking the curves (and the control polygon and overlays).
    pub stroke: f64,
    /// Drawing the markers.
    pub markers: f64,
    /// Axes, text, labels and the legend.
    pub text: f64,
    /// PNG encoding.
    pub encode: f64,
    /// Writing the file.
    pub write: f64,
}

impl Timings {
    /// Milliseconds since `start`, and restarts it.
    pub fn lap(start: &mut Instant) -> f64 {
        let now = Instant::now();
        let ms = (now - *start).as_secs_f64() * 1e3;
        *start = now;
        ms
    }

    /// Every phase and the total on one line.
    pub fn report(&self) -> String {
        let phases = [
            ("parse", self.parse),
            ("fit", self.fit),
            ("view", self.view),
            ("flatten", self.flatten),
            ("canvas", self.canvas),
            ("stroke", self.stroke),
            ("markers", self.markers),
            ("text", self.text),
            ("encode", self.encode),
            ("write", self.write),
        ];
        let total: f64 = phases.iter().map(|(_, ms)| ms).sum();
        let mut s: Vec<String> = phases
            .iter()
            .map(|(name, ms)| format!("{name} {ms:.2}"))
            .collect();
        s.push(format!("total {total:.2} ms"));
        s.join(", ")
    }
}
