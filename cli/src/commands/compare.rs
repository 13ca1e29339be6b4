//! `vertebra compare`: the paper's three designs (its "Condition number and isotropic
//! configurations" section, Figs. 5, 9, 11) and each `--design-file`, measured under the same
//! limits (`vertebra::explore::compare`), one JSON row per design streamed as it finishes.

use super::explore_args::{ExploreArgs, JsonStream, MetricsOut};
use crate::error::CliError;
use crate::options::Context;
use clap::Args;
use serde::Serialize;
use std::io::Write;
use vertebra::explore::{compare_with, NamedDesign};

/// Arguments of `compare` (the designs: the three presets, then every `--design-file`).
#[derive(Args, Debug, Clone)]
pub struct CompareArgs {
    /// Only the --design-file designs, not the three presets
    #[arg(long)]
    no_presets: bool,
    #[command(flatten)]
    resolution: ExploreArgs,
}

#[derive(Serialize)]
struct RowOut<'a> {
    name: &'a str,
    #[serde(flatten)]
    metrics: MetricsOut,
}

/// The flags of the job's own fields.
const FLAGS: [(&str, &str); 1] = [("--design-file", "designs")];

/// Measures the designs and streams the rows; Ctrl-C stops between designs.
pub fn run(args: &CompareArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let options = args.resolution.options(ctx)?;
    let mut designs = if args.no_presets {
        Vec::new()
    } else {
        NamedDesign::presets()
    };
    designs.extend(ctx.design_files.iter().map(|(name, d)| NamedDesign {
        name: name.clone(),
        design: *d,
    }));
    if designs.is_empty() {
        return Err(CliError::new(
            "--no-presets",
            "leaves no design to compare: add --design-file",
        ));
    }
    let error = |e: &vertebra::VertebraError| args.resolution.error(e, &FLAGS);
    // Refused before anything is printed.
    options
        .check_budget(designs.len() as f64, "designs", 3.0)
        .map_err(|e| error(&e))?;
    crate::interrupt::install();
    let mut doc = JsonStream::new(out, ctx.pretty)?;
    doc.field("angle_unit", &if ctx.units.deg { "deg" } else { "rad" })?;
    doc.field("limits", &ctx.limits)?;
    doc.begin_array("rows")?;
    let mut failure = None;
    let finished = compare_with(&designs, &ctx.limits, &options, &mut |row| {
        let written = crate::interrupt::check().and_then(|()| {
            doc.item(&RowOut {
                name: &row.name,
                metrics: MetricsOut::new(&row.metrics, ctx.units),
            })
        });
        match written {
            Ok(()) => true,
            Err(e) => {
                failure = Some(e);
                false
            }
        }
    })
    .map_err(|e| error(&e))?;
    if let Some(e) = failure {
        return Err(e);
    }
    if finished.is_none() {
        return Err(CliError::interrupted());
    }
    doc.end_array()?;
    doc.finish()
}
