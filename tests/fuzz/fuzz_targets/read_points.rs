//! Fuzz the point-file reader and the fit behind it: no input may panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use splinefig::{FitOptions, ReadOptions, fit::fit_point_file, parse_points};

fuzz_target!(|data: &[u8]| {
    for (t_column, three_d) in [(false, false), (true, false), (false, true)] {
        let opts = ReadOptions {
            t_column,
            three_d,
            missing: vec!["NA".into()],
            ..ReadOptions::default()
        };
        if let Ok(file) = parse_points(data, "fuzz", &opts) {
            let _ = fit_point_file(&file, FitOptions::default());
        }
    }
});
