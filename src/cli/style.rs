//! The figure options as flags, built from the library's one option table
//! ([`crate::options::OPTIONS`]), and `splinefig style`.

use std::path::PathBuf;

use crate::{Style, options::OPTIONS, options::OptionDef, options::Setting, options::StyleFile};
use clap::builder::{PossibleValue, PossibleValuesParser};
use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches, Args, Command};

/// `splinefig style`.
#[derive(Debug, Args)]
pub struct StyleCmdArgs {
    /// Print every key of a style file with its default and a comment line.
    #[arg(long, required = true)]
    pub default: bool,
}

/// Every visual option of a figure (shared by `render` and `batch`): a style file and the
/// flags given, in the table's order.
#[derive(Clone, Debug, Default)]
pub struct StyleArgs {
    /// `--style FILE.toml`.
    pub style_file: Option<PathBuf>,
    /// The flags given on the command line.
    pub settings: Vec<Setting>,
}

impl StyleArgs {
    /// The style: defaults, then the style file, then the flags, lengths at the final dpi;
    /// an error names the flag or the file, line and key.
    pub fn style(&self) -> Result<Style, String> {
        let file = match &self.style_file {
            Some(path) => StyleFile::read(path).map_err(|e| e.to_string())?,
            None => StyleFile::default(),
        };
        crate::options::resolve(&file.settings, &self.settings).map_err(|e| e.to_string())
    }
}

fn help_of(def: &OptionDef) -> String {
    let mut help = def.help.to_string();
    if let (Some(d), false) = (def.default, def.is_switch()) {
        help.push_str(&format!(" [default: {d}]"));
    }
    help
}

/// The `--help` heading of a figure option: help groups them by what they set.
fn heading_of(name: &str) -> &'static str {
    match name {
        "compression" | "svg-text" => "Output",
        "width" | "height" | "size" | "dpi" | "margin" | "background" | "aspect" | "box-aspect"
        | "view" | "azimuth" | "elevation" => "Size and layout",
        "stroke-color" | "palette" | "stroke-width" | "dash" | "series-style" | "tolerance"
        | "per-segment" => "Curves",
        "marker" | "marker-size" | "marker-color" | "marker-outline" | "mark-start" => "Markers",
        "tangents" | "curvature-comb" | "knots" | "polygon" | "labels" => "Overlays",
        _ => "Axes and text",
    }
}

/// The order of the headings in help: Output first, then Size and layout, Curves, Markers,
/// Axes and text, Overlays (and the command's reading options after them).
fn heading_rank(heading: &str) -> usize {
    match heading {
        "Output" => 1,
        "Size and layout" => 2,
        "Curves" => 3,
        "Markers" => 4,
        "Axes and text" => 5,
        "Overlays" => 6,
        _ => 7,
    }
}

/// The names people type first for a figure option (matplotlib's and gnuplot's words):
/// accepted as the flag, shown in help, and met by the suggestions of a mistyped flag.
fn aliases_of(name: &str) -> &'static [&'static str] {
    match name {
        "stroke-color" => &["color", "colour"],
        "stroke-width" => &["linewidth"],
        "name" => &["label"],
        _ => &[],
    }
}

fn arg_of(def: &'static OptionDef) -> Arg {
    let heading = heading_of(def.name);
    let arg = Arg::new(def.name)
        .long(def.name)
        .visible_aliases(aliases_of(def.name))
        .help(help_of(def))
        .help_heading(heading);
    let Some(value_name) = def.value_name else {
        return arg
            .action(ArgAction::SetTrue)
            .conflicts_with_all(def.conflicts);
    };
    let arg = arg
        .value_name(value_name)
        .action(ArgAction::Set)
        .conflicts_with_all(def.conflicts)
        .hide_possible_values(false);
    let arg = if def.hyphen_values {
        arg.allow_hyphen_values(true)
    } else {
        arg
    };
    if def.choices.is_empty() {
        arg.value_parser(move |s: &str| def.check(s).map(|()| s.to_string()))
    } else {
        arg.value_parser(PossibleValuesParser::new(
            def.choices
                .iter()
                .map(|(name, help)| PossibleValue::new(*name).help(*help)),
        ))
    }
}

impl Args for StyleArgs {
    fn augment_args(cmd: Command) -> Command {
        let mut cmd = cmd.arg(
            Arg::new("style")
                .long("style")
                .help_heading("Size and layout")
                .value_name("FILE.toml")
                .value_parser(clap::value_parser!(PathBuf))
                .help(
                    "Take options from a TOML style file (keys named as these flags); flags \
                     given here override it. `splinefig style --default` prints every key",
                ),
        );
        // Added heading by heading: help shows the headings in the order it first meets
        // them.
        let mut defs: Vec<&'static OptionDef> = OPTIONS.iter().collect();
        defs.sort_by_key(|d| heading_rank(heading_of(d.name)));
        for def in defs {
            cmd = cmd.arg(arg_of(def));
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for StyleArgs {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let mut args = StyleArgs::default();
        args.update_from_arg_matches(matches)?;
        Ok(args)
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        self.style_file = matches.get_one::<PathBuf>("style").cloned();
        self.settings.clear();
        for def in OPTIONS {
            if matches.value_source(def.name) != Some(ValueSource::CommandLine) {
                continue;
            }
            let value = if def.is_switch() {
                "true".to_string()
            } else {
                matches
                    .get_one::<String>(def.name)
                    .cloned()
                    .unwrap_or_default()
            };
            self.settings.push(Setting {
                name: def.name,
                value,
                origin: format!("--{}", def.name),
            });
        }
        Ok(())
    }
}
