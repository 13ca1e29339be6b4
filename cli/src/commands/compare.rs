//! `vertebra compare`: the paper's three designs (its "Condition number and isotropic
//! configurations" section, Figs. 5, 9, 11) and each `--design-file`, measured
//! (`vertebra::explore::compare`) under the command's limits, or a file's own limits and
//! resolution for its row, one JSON row per design streamed as it finishes.

use super::explore_args::{ExploreArgs, JsonStream, MetricsOut};
use crate::design_file::FileResolution;
use crate::error::CliError;
use crate::options::Context;
use clap::Args;
use serde::Serialize;
use std::io::Write;
use vertebra::explore::{compare_with, ExploreOptions, NamedDesign};
use vertebra::Limits;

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
    /// The limits the row was measured under (its design file's own, or the command's).
    limits: &'a Limits,
    #[serde(flatten)]
    metrics: MetricsOut,
}

/// The flags of the job's own fields.
const FLAGS: [(&str, &str); 1] = [("--design-file", "designs")];

/// One row to measure: the design, its limits and its resolution.
struct Row {
    design: NamedDesign,
    limits: Limits,
    options: ExploreOptions,
}

/// Measures the designs and streams the rows, each under its own limits and resolution
/// (rows in a run that share them are measured together, on every core); Ctrl-C stops
/// between designs.
pub fn run(args: &CompareArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let options = args
        .resolution
        .options_for(ctx, &FileResolution::default())?;
    let mut rows: Vec<Row> = if args.no_presets {
        Vec::new()
    } else {
        NamedDesign::presets()
            .into_iter()
            .map(|design| Row {
                design,
                limits: ctx.base_limits,
                options,
            })
            .collect()
    };
    for f in &ctx.design_files {
        rows.push(Row {
            design: NamedDesign {
                name: f.name.clone(),
                design: f.design,
            },
            limits: f.limits,
            options: args.resolution.options_for(ctx, &f.workspace)?,
        });
    }
    if rows.is_empty() {
        return Err(CliError::new(
            "--no-presets",
            "leaves no design to compare: add --design-file",
        ));
    }
    // Runs of rows measured alike.
    let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
    for k in 0..rows.len() {
        match runs.last_mut() {
            Some(r)
                if rows[r.start].limits == rows[k].limits
                    && rows[r.start].options == rows[k].options =>
            {
                r.end = k + 1
            }
            _ => runs.push(k..k + 1),
        }
    }
    // Refused before anything is printed: each resolution for its rows (the message names
    // the flag to change), then all the rows together.
    let mut total = 0.0;
    for (k, row) in rows.iter().enumerate() {
        let o = &row.options;
        total += o.design_estimate().work();
        if rows[..k].iter().any(|r| r.options == *o) {
            continue;
        }
        let n = rows.iter().filter(|r| r.options == *o).count();
        o.check_budget(n as f64, "designs", 3.0)
            .map_err(|e| args.resolution.error(&e, o, &FLAGS))?;
    }
    if total > ctx.max_work {
        return Err(CliError::new(
            "--max-work",
            format!(
                "these designs need about {total:.2e} units of work together (their files' \
                 resolutions), over the budget of {:e}; raise --max-work (at most 1e12) or \
                 lower the resolution with its flags",
                ctx.max_work
            ),
        ));
    }
    crate::interrupt::install();
    let mut doc = JsonStream::new(out, ctx.pretty)?;
    doc.field("angle_unit", &if ctx.units.deg { "deg" } else { "rad" })?;
    doc.field("limits", &ctx.base_limits)?;
    doc.begin_array("rows")?;
    let mut failure = None;
    for run in runs {
        let first = &rows[run.start];
        let designs: Vec<NamedDesign> =
            rows[run.clone()].iter().map(|r| r.design.clone()).collect();
        let finished = compare_with(&designs, &first.limits, &first.options, &mut |row| {
            let written = crate::interrupt::check().and_then(|()| {
                doc.item(&RowOut {
                    name: &row.name,
                    limits: &first.limits,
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
        .map_err(|e| args.resolution.error(&e, &first.options, &FLAGS))?;
        if let Some(e) = failure {
            return Err(e);
        }
        if finished.is_none() {
            return Err(CliError::interrupted());
        }
    }
    doc.end_array()?;
    doc.finish()
}
