//! `vertebra sweep`: one design or limit parameter across a range, each step's design
//! measured (`vertebra::explore::sweep`); a step whose design or limits cannot be built is a
//! gap with its reason. JSON or CSV, one point streamed per step as it finishes.

use super::explore_args::{csv_cell, ExploreArgs, JsonStream, MetricsOut};
use crate::error::CliError;
use crate::options::{parse_count, parse_finite, Context, Units};
use crate::out;
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::io::Write;
use vertebra::explore::{sweep_with, Param, SweepPoint, SweepSpec};

/// Output format of `sweep`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One JSON document: the spec, then a point per step.
    Json,
    /// One row per step; the spec as `#` lines.
    Csv,
}

/// Arguments of `sweep`.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// The parameter: a, b, c (both pivots, A_2 = (−a, b, c)), leg1.a … leg2.c, crankLength,
    /// rodLength, platformRadius (both legs) or leg1./leg2. of each, coneLimit, baseClearance,
    /// rodClearance, singularityMargin, kneeConeRotation
    #[arg(long, value_name = "NAME", value_parser = parse_param)]
    param: Param,
    /// First value (angles in radians, or degrees with --deg)
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    from: f64,
    /// Last value
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    to: f64,
    /// Number of values, from 1 to 10000, both ends included
    #[arg(long, default_value_t = 21, value_parser = parse_count, allow_hyphen_values = true)]
    steps: usize,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    #[command(flatten)]
    resolution: ExploreArgs,
}

/// A parameter name.
pub fn parse_param(s: &str) -> Result<Param, String> {
    s.parse::<Param>().map_err(|e| {
        let shown: String = s.chars().take(64).collect();
        let _ = e;
        format!(
            "unknown parameter `{shown}`, expected one of {}",
            Param::names()
        )
    })
}

/// The flags of the job's own fields.
const FLAGS: [(&str, &str); 3] = [("--steps", "steps"), ("--from", "from"), ("--to", "to")];

#[derive(Serialize)]
struct GapOut<'a> {
    field: &'a str,
    reason: &'a str,
}

#[derive(Serialize)]
struct PointOut<'a> {
    value: f64,
    design: Option<vertebra::DesignSpec>,
    limits: Option<vertebra::Limits>,
    metrics: Option<MetricsOut>,
    gap: Option<GapOut<'a>>,
}

/// A value of the parameter in the user's unit.
fn shown(param: Param, x: f64, u: Units) -> f64 {
    if param.is_angle() {
        u.output(x)
    } else {
        x
    }
}

fn point_out(p: &SweepPoint, value: f64, u: Units) -> PointOut<'_> {
    PointOut {
        value,
        design: p.design,
        limits: p.limits,
        metrics: p.metrics.as_ref().map(|m| MetricsOut::new(m, u)),
        gap: p.gap.as_ref().map(|g| GapOut {
            field: &g.field,
            reason: &g.reason,
        }),
    }
}

const CSV_HEADER: &str = "value,status,torsion_min,torsion_max,torsion_span,volume_rad3,\
volume_deg3,so3_fraction,theta1_min,theta1_max,theta2_min,theta2_max,theta3_min,theta3_max,\
mean_dexterity,min_dexterity,min_abs_det_a,envelope_scale,envelope_margin,envelope_binding,\
bound_by_first,bound_by_first_share,gap_field,gap_reason";

fn csv_row(p: &SweepPoint, value: f64, u: Units) -> String {
    let opt = |x: Option<f64>| x.map_or(String::new(), |x| x.to_string());
    match (&p.metrics, &p.gap) {
        (Some(m), _) => {
            let [t0, t1] = m
                .torsion_range
                .map_or([None; 2], |r| r.map(|a| Some(u.output(a))));
            let j = m
                .joint_ranges_from_home
                .map_or([[None; 2]; 3], |r| r.map(|x| x.map(|a| Some(u.output(a)))));
            let first = m.bound_by.first();
            [
                value.to_string(),
                "ok".into(),
                opt(t0),
                opt(t1),
                u.output(m.torsion_span).to_string(),
                m.volume.to_string(),
                m.volume_deg3.to_string(),
                m.so3_fraction.to_string(),
                opt(j[0][0]),
                opt(j[0][1]),
                opt(j[1][0]),
                opt(j[1][1]),
                opt(j[2][0]),
                opt(j[2][1]),
                opt(m.mean_dexterity),
                opt(m.min_dexterity),
                opt(m.min_abs_det_a),
                m.envelope.scale.to_string(),
                m.envelope.margin.to_string(),
                m.envelope.binding.map_or("", |c| c.name()).into(),
                first.map_or(String::new(), |b| {
                    b.constraint.map_or("none", |c| c.name()).into()
                }),
                opt(first.map(|b| b.share)),
                String::new(),
                String::new(),
            ]
            .join(",")
        }
        (None, gap) => {
            let (field, reason) = gap
                .as_ref()
                .map_or(("", ""), |g| (g.field.as_str(), g.reason.as_str()));
            format!(
                "{value},gap{},{},{}",
                ",".repeat(20),
                csv_cell(field),
                csv_cell(reason)
            )
        }
    }
}

/// Sweeps and streams the points; Ctrl-C stops between designs.
pub fn run(args: &SweepArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let options = args.resolution.options(ctx)?;
    let u = ctx.units;
    let input = |x: f64| if args.param.is_angle() { u.input(x) } else { x };
    let spec = SweepSpec {
        param: args.param,
        from: input(args.from),
        to: input(args.to),
        steps: args.steps,
    };
    let error = |e: &vertebra::VertebraError| args.resolution.error(e, &options, &FLAGS);
    spec.values().map_err(|e| error(&e))?;
    options
        .check_budget(spec.steps as f64, "steps", 21.0)
        .map_err(|e| error(&e))?;
    crate::interrupt::install();
    let base = args.param.get(&ctx.design.spec(), &ctx.limits);
    // The values as the user gave them (the same steps in the user's unit, not converted
    // back from radians).
    let given = SweepSpec {
        from: args.from,
        to: args.to,
        ..spec
    }
    .values()
    .map_err(|e| error(&e))?;
    let mut next = given.iter().copied();
    let unit = if u.deg { "deg" } else { "rad" };
    let mut failure = None;
    let finished = match args.format {
        Format::Json => {
            let mut doc = JsonStream::new(out, ctx.pretty)?;
            doc.field("angle_unit", &unit)?;
            doc.field("param", &args.param.to_string())?;
            doc.field("from", &args.from)?;
            doc.field("to", &args.to)?;
            doc.field("steps", &spec.steps)?;
            doc.field("base_value", &shown(args.param, base, u))?;
            doc.begin_array("points")?;
            let r = sweep_with(&ctx.design, &ctx.limits, &spec, &options, &mut |p| {
                let w = crate::interrupt::check()
                    .and_then(|()| doc.item(&point_out(p, next.next().unwrap_or(p.value), u)));
                w.map_err(|e| failure = Some(e)).is_ok()
            })
            .map_err(|e| error(&e))?;
            if r.is_some() {
                doc.end_array()?;
                doc.finish()?;
            }
            r.is_some()
        }
        Format::Csv => {
            out!(
                out,
                "# vertebra sweep, angles in {unit}\n# param,{}\n# from,{}\n# to,{}\n# steps,{}\n# base_value,{}",
                args.param,
                args.from,
                args.to,
                spec.steps,
                shown(args.param, base, u)
            )?;
            out!(out, "{CSV_HEADER}")?;
            let r = sweep_with(&ctx.design, &ctx.limits, &spec, &options, &mut |p| {
                let w = crate::interrupt::check().and_then(|()| {
                    out!(out, "{}", csv_row(p, next.next().unwrap_or(p.value), u))?;
                    out.flush().map_err(|e| CliError::output(&e))
                });
                w.map_err(|e| failure = Some(e)).is_ok()
            })
            .map_err(|e| error(&e))?;
            r.is_some()
        }
    };
    if let Some(e) = failure {
        return Err(e);
    }
    if !finished {
        return Err(CliError::interrupted());
    }
    Ok(())
}
