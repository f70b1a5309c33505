//! Fuzz the point-file reader and the fit behind it: no input may panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use splinefig::{FitOptions, ReadOptions, fit_point_file, parse_points};

fuzz_target!(|data: &[u8]| {
    for t_column in [false, true] {
        let opts = ReadOptions { columns: None, t_column, label_column: None };
        if let Ok(file) = parse_points(data, "fuzz", &opts) {
            let _ = fit_point_file(&file, FitOptions::default());
        }
    }
});
