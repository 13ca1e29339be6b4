//! `vertebra export`: the vertebra, or the whole eel, as a MuJoCo model (MJCF) on stdout
//! (issue 15). The parameters are in the model's leading XML comment.

use crate::error::CliError;
use crate::options::{parse_finite, Context};
use clap::{Args, ValueEnum};
use vertebra::mjcf::{eel_mjcf, vertebra_mjcf, MjcfOptions};
use vertebra::swim::Body;
use vertebra::{Design, Preset};

/// Export format.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// MuJoCo's XML model format: closed loops by `connect` equalities, position actuators
    /// theta1..3 (v{k}_theta{i} for the eel).
    Mjcf,
}

/// Arguments of `export`.
#[derive(Args, Debug, Clone)]
pub struct ExportArgs {
    /// Model format
    #[arg(long, value_enum)]
    format: Format,
    /// The whole eel (10 vertebrae, head, tail, in water) instead of one vertebra
    #[arg(long)]
    eel: bool,
    /// Exported length = design length × this [default: 1 for a vertebra, 0.05 (metres, the
    /// prototype) for the eel]
    #[arg(long, value_name = "S", value_parser = parse_finite, allow_hyphen_values = true)]
    scale: Option<f64>,
}

/// The preset's name when the design is one, for the model's comment.
fn design_name(design: &Design) -> String {
    Preset::ALL
        .iter()
        .find(|p| Design::preset(**p) == *design)
        .map_or_else(|| "custom design".to_string(), |p| p.name().to_string())
}

/// The MJCF text.
pub fn run(args: &ExportArgs, ctx: &Context) -> Result<String, CliError> {
    let Format::Mjcf = args.format;
    let defaults = if args.eel {
        MjcfOptions::eel()
    } else {
        MjcfOptions::default()
    };
    let options = MjcfOptions {
        scale: args.scale.unwrap_or(defaults.scale),
        note: format!("design {} (vertebra export)", design_name(&ctx.design)),
    };
    let text = if args.eel {
        eel_mjcf(&ctx.design, &ctx.limits, None, &Body::default(), &options)
    } else {
        vertebra_mjcf(&ctx.design, &ctx.limits, &options)
    };
    // The text ends with a newline; main adds one.
    text.map(|t| t.trim_end().to_string())
        .map_err(|e| CliError::from_core(&format!("--{}", e.field()), &e))
}
