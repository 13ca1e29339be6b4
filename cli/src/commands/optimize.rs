//! `vertebra optimize`: the design, within bounds on chosen parameters, that maximises a goal
//! (`vertebra::explore::optimize`: start points swept across each bound, then a compass
//! search); the progress streamed after every iteration, the result at the end.

use super::explore_args::{ExploreArgs, JsonStream, MetricsOut};
use super::sweep::parse_param;
use crate::error::CliError;
use crate::options::{parse_count, parse_finite, Context, Units};
use clap::Args;
use serde::Serialize;
use std::io::Write;
use vertebra::explore::{optimize_with, Metric, OptimizeSpec, Param, ParamBound};

/// Arguments of `optimize`.
#[derive(Args, Debug, Clone)]
pub struct OptimizeArgs {
    /// A parameter and its range, NAME:MIN:MAX (names as `sweep --param`; angles in radians,
    /// or degrees with --deg); 1 to 8 of them
    #[arg(long = "bound", value_name = "NAME:MIN:MAX", value_parser = parse_bound,
          allow_hyphen_values = true, required = true, action = clap::ArgAction::Append)]
    bounds: Vec<(Param, f64, f64)>,
    /// What to maximise: torsionRange, volume, so3Fraction, meanDexterity, minDexterity,
    /// minAbsDetA or envelopeMargin
    #[arg(long, value_name = "METRIC", value_parser = parse_goal)]
    goal: Metric,
    /// Start values per parameter, from 1 to 101
    #[arg(long, default_value_t = 5, value_parser = parse_count, allow_hyphen_values = true)]
    starts: usize,
    /// The most designs measured, start points included, from 1 to 10000
    #[arg(long, default_value_t = 100, value_parser = parse_count, allow_hyphen_values = true)]
    max_evaluations: usize,
    /// The smallest step as a fraction of each parameter's range, in [1e-6, 0.5]
    #[arg(long, default_value_t = 1e-3, value_parser = parse_finite, allow_hyphen_values = true)]
    tolerance: f64,
    #[command(flatten)]
    resolution: ExploreArgs,
}

/// `NAME:MIN:MAX`.
fn parse_bound(s: &str) -> Result<(Param, f64, f64), String> {
    let parts: Vec<&str> = s.splitn(4, ':').collect();
    if parts.len() != 3 {
        return Err("must be NAME:MIN:MAX".into());
    }
    let param = parse_param(parts[0])?;
    let min = parse_finite(parts[1]).map_err(|e| format!("MIN {e}"))?;
    let max = parse_finite(parts[2]).map_err(|e| format!("MAX {e}"))?;
    Ok((param, min, max))
}

/// A goal name.
fn parse_goal(s: &str) -> Result<Metric, String> {
    s.parse::<Metric>().map_err(|_| {
        let shown: String = s.chars().take(64).collect();
        format!(
            "unknown goal `{shown}`, expected one of {}",
            Metric::ALL.map(Metric::name).join(", ")
        )
    })
}

/// The flags of the job's own fields.
const FLAGS: [(&str, &str); 4] = [
    ("--starts", "starts"),
    ("--max-evaluations", "maxEvaluations"),
    ("--tolerance", "tolerance"),
    ("--bound", "bounds"),
];

fn shown(param: Param, x: f64, u: Units) -> f64 {
    if param.is_angle() {
        u.output(x)
    } else {
        x
    }
}

#[derive(Serialize)]
struct BoundOut {
    param: String,
    min: f64,
    max: f64,
}

#[derive(Serialize)]
struct StepOut {
    iteration: usize,
    values: Vec<f64>,
    metric: Option<f64>,
    step: f64,
    evaluations: usize,
}

#[derive(Serialize)]
struct StartOut<'a> {
    values: Vec<f64>,
    metric: Option<f64>,
    gap: Option<&'a str>,
}

/// Runs the search, streaming the history; Ctrl-C stops between iterations.
pub fn run(args: &OptimizeArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let options = args.resolution.options(ctx)?;
    let u = ctx.units;
    if args.bounds.len() > 8 {
        return Err(CliError::new(
            "--bound",
            format!("given {} times, at most 8", args.bounds.len()),
        ));
    }
    let input = |p: Param, x: f64| if p.is_angle() { u.input(x) } else { x };
    let spec = OptimizeSpec {
        bounds: args
            .bounds
            .iter()
            .map(|&(param, min, max)| ParamBound {
                param,
                min: input(param, min),
                max: input(param, max),
            })
            .collect(),
        goal: args.goal,
        starts: args.starts,
        max_evaluations: args.max_evaluations,
        tolerance: args.tolerance,
    };
    let error = |e: &vertebra::VertebraError| {
        // `bounds[i].max` and the like: the i-th --bound.
        if e.field().starts_with("bounds[") {
            return crate::error::CliError::from_core("--bound", e);
        }
        args.resolution.error(e, &options, &FLAGS)
    };
    spec.validate().map_err(|e| error(&e))?;
    options
        .check_budget(spec.max_evaluations as f64, "maxEvaluations", 100.0)
        .map_err(|e| error(&e))?;
    crate::interrupt::install();
    let values = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .zip(&spec.bounds)
            .map(|(&x, b)| shown(b.param, x, u))
            .collect()
    };
    let mut doc = JsonStream::new(out, ctx.pretty)?;
    doc.field("angle_unit", &if u.deg { "deg" } else { "rad" })?;
    doc.field("goal", &args.goal.name())?;
    let bounds: Vec<BoundOut> = spec
        .bounds
        .iter()
        .map(|b| BoundOut {
            param: b.param.to_string(),
            min: shown(b.param, b.min, u),
            max: shown(b.param, b.max, u),
        })
        .collect();
    doc.field("bounds", &bounds)?;
    doc.begin_array("history")?;
    let mut failure = None;
    let result = optimize_with(&ctx.design, &ctx.limits, &spec, &options, &mut |s| {
        let step = StepOut {
            iteration: s.iteration,
            values: values(&s.values),
            metric: s.metric,
            step: s.step,
            evaluations: s.evaluations,
        };
        let w = crate::interrupt::check().and_then(|()| doc.item(&step));
        w.map_err(|e| failure = Some(e)).is_ok()
    })
    .map_err(|e| error(&e))?;
    if let Some(e) = failure {
        return Err(e);
    }
    let Some(o) = result else {
        return Err(CliError::interrupted());
    };
    doc.end_array()?;
    doc.field("values", &values(&o.values))?;
    doc.field("metric", &o.metric)?;
    doc.field("design", &o.design)?;
    doc.field("limits", &o.limits)?;
    doc.field(
        "metrics",
        &o.metrics.as_ref().map(|m| MetricsOut::new(m, u)),
    )?;
    let starts: Vec<StartOut> = o
        .start_points
        .iter()
        .map(|s| StartOut {
            values: values(&s.values),
            metric: s.metric,
            gap: s.gap.as_ref().map(|g| g.reason.as_str()),
        })
        .collect();
    doc.field("start_points", &starts)?;
    doc.field("evaluations", &o.evaluations)?;
    doc.field("iterations", &o.iterations)?;
    doc.field("stopped_by", &o.stopped_by)?;
    doc.field("method", &o.method)?;
    doc.finish()
}
