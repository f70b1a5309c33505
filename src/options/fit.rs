//! The option table, third part: the fit keys of a style file.
//!
//! These keys say how the curves are fitted, not how they are drawn: `param`, `smooth` and
//! `weights`. On the command line they are the fit flags every fitting command shares
//! (`--param`, `--smooth`, `--weights`, defined with the other reading and fitting flags),
//! so they make no figure flag of their own. A flag given on the command line overrides the
//! style file's key, as for every other key.

use crate::options::{ColumnRef, OptionDef};
use crate::spline::{Parameterization, Smoothing};

/// The fit keys (3 options), after the figure options in `style --default`.
pub(super) const OPTIONS: [OptionDef; 3] = [
    OptionDef {
        name: "param",
        value_name: Some("NAME"),
        default: None,
        example: "x",
        help: "The parameterization of the fit, as --param (uniform when neither is given)",
        choices: &[
            ("uniform", "t_i = i (the article's choice)"),
            ("chord", "t_i = t_{i-1} + |P_i - P_{i-1}|"),
            ("centripetal", "t_i = t_{i-1} + |P_i - P_{i-1}|^0.5"),
            ("column", "t from the column named t"),
            ("x", "t_i = x_i: y as a function of x"),
        ],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.param = Some(v.parse::<Parameterization>()?);
            Ok(())
        },
    },
    OptionDef {
        name: "smooth",
        value_name: Some("auto|lambda=V|df=V|rms=V"),
        default: None,
        example: "auto",
        help: "A smoothing spline instead of the interpolating one, as --smooth (interpolating when neither is given)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.smooth = Some(v.trim().parse::<Smoothing>()?);
            Ok(())
        },
    },
    OptionDef {
        name: "weights",
        value_name: Some("COLUMN"),
        default: None,
        example: "w",
        help: "The column of a smoothing spline's weights, as --weights (needs smooth)",
        choices: &[],
        conflicts: &[],
        hyphen_values: false,
        apply: |s, v, _| {
            s.weights = Some(v.trim().parse::<ColumnRef>()?);
            Ok(())
        },
    },
];

#[cfg(test)]
mod tests {
    use crate::options::{StyleFile, resolve};
    use crate::spline::{Parameterization, Smoothing};

    #[test]
    fn a_style_file_sets_the_fit_keys_and_flags_keep_their_names() {
        let file = StyleFile::parse(
            "param = \"x\"\nsmooth = \"df=7.5\"\nweights = 3\n",
            "fit.toml",
        )
        .unwrap();
        let style = resolve(&file.settings, &[]).unwrap();
        assert_eq!(style.param, Some(Parameterization::X));
        assert_eq!(style.smooth, Some(Smoothing::Df(7.5)));
        assert_eq!(style.weights, Some("3".parse().unwrap()));
        let unset = resolve(&[], &[]).unwrap();
        assert_eq!(
            (unset.param, unset.smooth, unset.weights),
            (None, None, None)
        );
        for (text, message) in [
            (
                "param = \"chordal\"\n",
                "s.toml:1: style file: key param: \"chordal\" is not a parameterization",
            ),
            ("smooth = \"df=-1\"\n", "s.toml:1: style file: key smooth:"),
            ("smooth = \"often\"\n", "s.toml:1: style file: key smooth:"),
        ] {
            let e = StyleFile::parse(text, "s.toml").unwrap_err().to_string();
            assert!(e.starts_with(message), "{text}: {e}");
        }
    }

    #[test]
    fn a_figure_takes_the_fit_keys_over_its_fit_options() {
        let mut text = String::from("x,y\n");
        for i in 0..30 {
            let x = f64::from(i) * 0.5;
            text += &format!("{x},{}\n", x.sin() + if i % 2 == 0 { 0.3 } else { -0.3 });
        }
        let read = |weights: Option<&str>| {
            let options = crate::ReadOptions {
                weights: weights.map(|w| w.parse().unwrap()),
                ..Default::default()
            };
            crate::parse_points(text.as_bytes(), "noisy.csv", &options).unwrap()
        };
        let figure = crate::Figure::from_points_file(read(None))
            .set("param", "x")
            .unwrap()
            .set("smooth", "df=6")
            .unwrap();
        let fitted = figure.fitted().unwrap();
        let curve = &fitted.file().curves[0];
        assert_eq!(curve.spline.knots()[3], 1.5, "t = x");
        let df = curve.smoothing.as_ref().unwrap().df;
        assert!((df - 6.0).abs() < 1e-6, "{df}");
        // weights are read with the file: a key without them is an error, not ignored.
        let unread = crate::Figure::from_points_file(read(None))
            .set("weights", "y")
            .unwrap();
        let e = unread.fitted().err().unwrap().to_string();
        assert!(
            e.contains("the weights key names a column of the point file"),
            "{e}"
        );
    }
}
