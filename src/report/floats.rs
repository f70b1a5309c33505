//! Shortest round-trip digits of floats for the text outputs, by Żmij (the `zmij` crate,
//! serde_json's own formatter): about twice as fast as ryu on the fits' coefficients.
//!
//! Both forms are the shortest decimal that parses back to the same `f64`, in plain
//! notation for decimal exponents -5 to 15 (`0.00001234`, `1234.5`, `3.0`) and scientific
//! notation outside it. They differ only in the sign of a positive exponent:
//! - [`Floats::csv`], the CSV form, is ryu's: `1e20`, `1.5e-7`, `NaN`, `inf`, `-inf`.
//! - [`Floats::json_finite`], the JSON form, is serde_json's: `1e+20`, `1.5e-7`.

/// A reusable digit buffer.
pub(super) struct Floats {
    zmij: zmij::Buffer,
    /// The CSV form of a value whose exponent lost its `+`.
    plain: [u8; 32],
}

impl Floats {
    pub(super) fn new() -> Floats {
        Floats {
            zmij: zmij::Buffer::new(),
            plain: [0; 32],
        }
    }

    /// ryu's form of `v`: shortest round trip, a positive exponent written without `+`,
    /// `NaN`, `inf` and `-inf` for the others.
    #[inline]
    pub(super) fn csv(&mut self, v: f64) -> &[u8] {
        if !v.is_finite() {
            return if v.is_nan() {
                b"NaN"
            } else if v > 0.0 {
                b"inf"
            } else {
                b"-inf"
            };
        }
        let s = self.zmij.format_finite(v).as_bytes();
        // Below 1e16 the notation is plain or has a negative exponent: no `+` to drop.
        if v.abs() < 1e16 {
            return s;
        }
        let mut n = 0;
        for &b in s {
            if b != b'+' && n < self.plain.len() {
                self.plain[n] = b;
                n += 1;
            }
        }
        &self.plain[..n]
    }

    /// serde_json's form of a finite `v` (its writer calls the same formatter).
    #[inline]
    pub(super) fn json_finite(&mut self, v: f64) -> &[u8] {
        self.zmij.format_finite(v).as_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bit patterns of every kind (xorshift over all 64 bits) and data-like values.
    fn values() -> impl Iterator<Item = f64> {
        let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
        let special = [
            0.0,
            -0.0,
            1.0,
            5e2,
            1e15,
            9_999_999_999_999_998.0,
            1e16,
            -1e16,
            1.2345678901234567e20,
            1e21,
            1e-5,
            1e-6,
            1.5e-7,
            5e-324,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
            0.1,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        special.into_iter().chain((0..400_000).flat_map(move |_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            [
                f64::from_bits(s),
                (s % 10_000_000) as f64 / 1000.0 - 5000.0,
                (s >> 11) as f64 * 1e-3,
            ]
        }))
    }

    #[test]
    fn the_csv_form_is_ryus() {
        let (mut ours, mut ryu) = (Floats::new(), ryu::Buffer::new());
        for v in values() {
            assert_eq!(ours.csv(v), ryu.format(v).as_bytes(), "{v:e}");
        }
    }

    #[test]
    fn the_json_form_is_serde_jsons() {
        let mut ours = Floats::new();
        for v in values().filter(|v| v.is_finite()).step_by(7) {
            let want = serde_json::to_string(&v).unwrap();
            assert_eq!(ours.json_finite(v), want.as_bytes(), "{v:e}");
        }
        assert_eq!(ours.json_finite(1e20), b"1e+20");
        assert_eq!(ours.csv(1e20), b"1e20");
    }
}
