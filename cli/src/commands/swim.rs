//! `vertebra swim`: the whole eel swimming (issue 6; the paper's "Biomimetic robotics"
//! section): every vertebra's bend, joints, joint speeds and validity over time, and the
//! feasibility report.

use crate::error::CliError;
use crate::options::{check_degrees, parse_finite, Context, Units};
use crate::out;
use crate::output::{render, write_json, Seq};
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::io::Write;
use vertebra::swim::{
    swim_until, Body, FeasibilityReport, Gait, SwimDirection, SwimOptions, SwimRun, VertebraSample,
};

/// Output format of `swim`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One JSON document: parameters, samples and report.
    Json,
    /// One row per vertebra and sample time, parameters and report summary as `#` lines.
    Csv,
    /// The eel model's actuator targets (`vertebra export --format mjcf --eel`): one row per
    /// sample time, one column per actuator v{k}_theta{i}, radians; parameters as `#` lines.
    MjcfCtrl,
}

/// Arguments of `swim` (gait defaults: an eel cruising at 1 Hz).
#[derive(Args, Debug, Clone)]
pub struct SwimArgs {
    /// Tail-beat frequency, Hz, in [0, 1000]
    #[arg(long, default_value_t = 1.0, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Gait")]
    frequency: f64,
    /// Wavelength of the bending wave, body lengths, in [0.001, 1000]
    #[arg(long, default_value_t = 0.6, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Gait")]
    wavelength: f64,
    /// Yaw amplitude of the last vertebra's bend (radians, or degrees with --deg), in
    /// [-π, π] ([-180, 180]°) [default: 20°]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Gait")]
    tail_amplitude: Option<f64>,
    /// Exponential growth rate of the amplitude toward the tail (0: uniform), in [0, 100]
    #[arg(long, default_value_t = 2.0, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Gait")]
    envelope_growth: f64,
    /// Swim backward (the wave runs from tail to head)
    #[arg(long, help_heading = "Gait")]
    backward: bool,
    /// Constant pitch bend of every vertebra, for diving (radians, or degrees with --deg), in
    /// [-π, π] ([-180, 180]°)
    #[arg(long, default_value_t = 0.0, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Gait")]
    dive_pitch: f64,
    /// Do not add the roll that cancels the torsion of yaw-then-pitch bending
    #[arg(long, help_heading = "Gait")]
    no_roll_compensation: bool,
    /// Seconds simulated, positive (at most 1e6 samples in all)
    #[arg(long, default_value_t = 1.0, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Sampling")]
    duration: f64,
    /// Samples per second, positive
    #[arg(long, default_value_t = 50.0, value_parser = parse_finite, allow_hyphen_values = true, help_heading = "Sampling")]
    rate: f64,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
}

impl SwimArgs {
    /// The gait; with --deg the angle flags are checked in degrees (so a message echoes the
    /// value as given).
    fn gait(&self, units: Units) -> Result<Gait, CliError> {
        let defaults = Gait::default();
        let angle = |flag: &str, field: &str, value: f64| {
            if units.deg {
                let range = Gait::RANGES
                    .iter()
                    .find(|r| r.field == field)
                    .expect("a field of the table");
                check_degrees(flag, value, range)
            } else {
                Ok(value)
            }
        };
        let tail_amplitude = match self.tail_amplitude {
            Some(a) => angle("--tail-amplitude", "tailAmplitude", a)?,
            None => defaults.tail_amplitude,
        };
        let dive_pitch = angle("--dive-pitch", "divePitch", self.dive_pitch)?;
        Ok(Gait {
            frequency: self.frequency,
            wavelength: self.wavelength,
            tail_amplitude,
            envelope_growth: self.envelope_growth,
            direction: if self.backward {
                SwimDirection::Backward
            } else {
                SwimDirection::Forward
            },
            dive_pitch,
            roll_compensation: !self.no_roll_compensation,
        })
    }
}

/// The flag of a core field, for error messages.
fn flag_of(field: &str) -> String {
    let name = field.rsplit('.').next().unwrap_or(field);
    let mut flag = String::from("--");
    for c in name.chars() {
        if c.is_ascii_uppercase() {
            flag.push('-');
            flag.push(c.to_ascii_lowercase());
        } else {
            flag.push(c);
        }
    }
    flag
}

/// Runs the swim and streams it in the chosen format.
pub fn run(args: &SwimArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let gait = args.gait(ctx.units)?;
    let body = Body::default();
    let options = SwimOptions {
        duration: args.duration,
        rate: args.rate,
        max_work: ctx.max_work,
    };
    crate::interrupt::install();
    let mut stop = crate::interrupt::requested;
    let run = swim_until(&ctx.design, &ctx.limits, &gait, &body, &options, &mut stop)
        .map_err(|e| CliError::from_core(&flag_of(e.field()), &e))?
        .ok_or_else(CliError::interrupted)?;
    match args.format {
        Format::Json => write_json(
            out,
            &SwimOutput::new(&run, ctx, &gait, &body, &options),
            ctx.pretty,
        ),
        Format::Csv => csv(&run, ctx, &gait, &body, &options, out),
        Format::MjcfCtrl => {
            let text = mjcf_ctrl(&run, ctx, &gait, &body, &options)?;
            out!(out, "{text}")
        }
    }
}

#[derive(Serialize)]
struct Parameters<'a> {
    design: vertebra::DesignSpec,
    limits: vertebra::Limits,
    gait: &'a Gait,
    body: &'a Body,
    duration: f64,
    rate: f64,
    /// The unit of the angles in the samples and report (parameters are in radians).
    data_angle_unit: &'static str,
}

#[derive(Serialize)]
struct SampleOut {
    eel_yaw: f64,
    eel_pitch: f64,
    eel_roll: f64,
    theta: Option<[f64; 3]>,
    theta_dot: Option<[f64; 3]>,
    valid: bool,
    violations: Vec<&'static str>,
    boundary_distance: Option<f64>,
}

impl SampleOut {
    fn new(s: &VertebraSample, u: Units) -> Self {
        SampleOut {
            eel_yaw: u.output(s.bend.yaw),
            eel_pitch: u.output(s.bend.pitch),
            eel_roll: u.output(s.bend.roll),
            theta: s.theta.map(|t| u.output3(t)),
            theta_dot: s.theta_dot.map(|t| u.output3(t)),
            valid: s.valid,
            violations: s.violations.names(),
            boundary_distance: s.boundary_distance.map(|d| u.output(d)),
        }
    }
}

#[derive(Serialize)]
struct StepOut {
    t: f64,
    vertebrae: Vec<SampleOut>,
}

#[derive(Serialize)]
struct VertebraReportOut {
    index: usize,
    position: f64,
    leaves_workspace: bool,
    invalid_intervals: Vec<[f64; 2]>,
    invalid_fraction: f64,
    worst_distance: Option<f64>,
    broken: Vec<&'static str>,
    joint_ranges: Option<[[f64; 2]; 3]>,
}

#[derive(Serialize)]
struct EnvelopeOut {
    half_widths: [f64; 3],
    fits: bool,
    valid_fraction: f64,
    first_invalid: Option<([f64; 3], Vec<&'static str>)>,
    /// The largest fraction of the envelope that fits.
    scale: f64,
    /// The first invalid pose just past that fraction, and what it breaks.
    binding: Option<([f64; 3], Vec<&'static str>)>,
    /// The eel yaw allowed on each side (pitch = roll = 0), and what stops each side.
    yaw_range: [f64; 2],
    yaw_bound_by: [Option<&'static str>; 2],
}

#[derive(Serialize)]
struct ReportOut {
    feasible: bool,
    vertebrae: Vec<VertebraReportOut>,
    max_tail_amplitude: Option<f64>,
    paper_envelope: EnvelopeOut,
}

impl ReportOut {
    fn new(r: &FeasibilityReport, u: Units) -> Self {
        ReportOut {
            feasible: r.feasible,
            vertebrae: r
                .vertebrae
                .iter()
                .map(|v| VertebraReportOut {
                    index: v.index,
                    position: v.position,
                    leaves_workspace: v.leaves_workspace,
                    invalid_intervals: v.invalid_intervals.clone(),
                    invalid_fraction: v.invalid_fraction,
                    worst_distance: v.worst_distance.map(|d| u.output(d)),
                    broken: v.broken.names(),
                    joint_ranges: v.joint_ranges.map(|r| r.map(|p| p.map(|a| u.output(a)))),
                })
                .collect(),
            max_tail_amplitude: r.max_tail_amplitude.map(|a| u.output(a)),
            paper_envelope: EnvelopeOut {
                half_widths: u.output3(r.paper_envelope.half_widths),
                fits: r.paper_envelope.fits,
                valid_fraction: r.paper_envelope.valid_fraction,
                first_invalid: r
                    .paper_envelope
                    .first_invalid
                    .map(|f| (u.output3(f.bend), f.violations.names())),
                scale: r.paper_envelope.scale,
                binding: r
                    .paper_envelope
                    .binding
                    .map(|f| (u.output3(f.bend), f.violations.names())),
                yaw_range: r.paper_envelope.yaw_range.map(|a| u.output(a)),
                yaw_bound_by: r.paper_envelope.yaw_bound_by.map(|c| c.map(|c| c.name())),
            },
        }
    }
}

type Steps<'a> = Box<dyn Fn() -> Box<dyn Iterator<Item = StepOut> + 'a> + 'a>;

#[derive(Serialize)]
struct SwimOutput<'a> {
    parameters: Parameters<'a>,
    samples: Seq<Steps<'a>>,
    report: ReportOut,
}

impl<'a> SwimOutput<'a> {
    fn new(
        run: &'a SwimRun,
        ctx: &Context,
        gait: &'a Gait,
        body: &'a Body,
        o: &SwimOptions,
    ) -> Self {
        let u = ctx.units;
        SwimOutput {
            parameters: Parameters {
                design: ctx.design.spec(),
                limits: ctx.limits,
                gait,
                body,
                duration: o.duration,
                rate: o.rate,
                data_angle_unit: if u.deg { "deg" } else { "rad" },
            },
            samples: Seq(Box::new(move || {
                Box::new(
                    run.times
                        .iter()
                        .zip(&run.samples)
                        .map(move |(t, row)| StepOut {
                            t: *t,
                            vertebrae: row.iter().map(|s| SampleOut::new(s, u)).collect(),
                        }),
                )
            })),
            report: ReportOut::new(&run.report, u),
        }
    }
}

/// The CSV form, streamed: `#` lines with the parameters (JSON) and the report summary,
/// then one row per sample time and vertebra.
fn csv(
    run: &SwimRun,
    ctx: &Context,
    gait: &Gait,
    body: &Body,
    o: &SwimOptions,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let u = ctx.units;
    let full = SwimOutput::new(run, ctx, gait, body, o);
    let parameters = render(&full.parameters, false)?;
    let report = render(&full.report, false)?;
    out!(out, "# vertebra swim parameters: {parameters}")?;
    out!(out, "# report: {report}")?;
    out!(
        out,
        "t,vertebra,position,eel_yaw,eel_pitch,eel_roll,theta1,theta2,theta3,\
         theta1_dot,theta2_dot,theta3_dot,valid,violations,boundary_distance"
    )?;
    let opt = |x: Option<f64>| x.map_or(String::new(), |v| v.to_string());
    for (t, row) in run.times.iter().zip(&run.samples) {
        for (k, s) in row.iter().enumerate() {
            let theta = s.theta.map(|a| u.output3(a));
            let rate = s.theta_dot.map(|a| u.output3(a));
            out!(
                out,
                "{t},{k},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                body.joint_position(k),
                u.output(s.bend.yaw),
                u.output(s.bend.pitch),
                u.output(s.bend.roll),
                opt(theta.map(|a| a[0])),
                opt(theta.map(|a| a[1])),
                opt(theta.map(|a| a[2])),
                opt(rate.map(|a| a[0])),
                opt(rate.map(|a| a[1])),
                opt(rate.map(|a| a[2])),
                s.valid,
                s.violations.names().join(";"),
                opt(s.boundary_distance.map(|d| u.output(d))),
            )?;
        }
    }
    Ok(())
}

/// The MJCF actuator targets: `#` lines with the parameters (JSON, radians whatever `--deg`),
/// then `time,v1_theta1,...` rows ([`vertebra::mjcf::CtrlSeries::to_csv`]).
fn mjcf_ctrl(
    run: &SwimRun,
    ctx: &Context,
    gait: &Gait,
    body: &Body,
    o: &SwimOptions,
) -> Result<String, CliError> {
    let parameters = render(
        &Parameters {
            design: ctx.design.spec(),
            limits: ctx.limits,
            gait,
            body,
            duration: o.duration,
            rate: o.rate,
            data_angle_unit: "rad",
        },
        false,
    )?;
    let series = vertebra::mjcf::ctrl_series(&ctx.design, run);
    let comment = [
        "vertebra swim actuator targets (ctrl) for the eel MJCF model (vertebra export --format \
         mjcf --eel, same design and limits): joints in the home working mode, radians; seconds"
            .to_string(),
        format!("parameters: {parameters}"),
    ];
    Ok(series.to_csv(&comment).trim_end().to_string())
}
