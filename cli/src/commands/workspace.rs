//! `vertebra workspace`: the paper's workspace algorithm (its last section, Figs. 18–21) slice
//! by slice, with each boundary point's stopping constraint and joints, and the ranges.

use crate::design_file::FileResolution;
use crate::error::CliError;
use crate::options::{check_degrees, parse_count, parse_finite, Context, Units};
use crate::out;
use crate::output::{write_json, Seq};
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::io::Write;
use vertebra::workspace::{Slice, StopReason, Workspace, WorkspaceBuilder, WorkspaceOptions};
use vertebra::VertebraError;

/// How finely the workspace is computed (shared by `workspace` and `surface`). The ranges are
/// those of `WorkspaceOptions::RANGES` in degrees, rounded inward (a test compares them).
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Workspace resolution")]
pub struct ResolutionArgs {
    /// Distance between torsion slices, degrees, in [0.00573, 180] [default: 1]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    torsion_step_deg: Option<f64>,
    /// Rays per slice, from 3 to 100000 (ray k at angle 360°·k/rays from the slice's centre)
    /// [default: 360]
    #[arg(long, value_parser = parse_count, allow_hyphen_values = true)]
    rays: Option<usize>,
    /// Each boundary point is valid and the point this much farther along its ray is not,
    /// degrees, in [5.73e-8, 5.729] [default: 0.01]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    tolerance_deg: Option<f64>,
    /// Step of the coarse scan that detects slices not star-shaped from their centre, degrees,
    /// 0 (off) or in [5.73e-8, 57.29], and at least --tolerance-deg [default: 2]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_step_deg: Option<f64>,
    /// How far beyond each boundary the scan looks, degrees, in [0, 360] (180: up to
    /// tilt = 180°) [default: 10]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_extent_deg: Option<f64>,
    /// The largest |torsion| computed, degrees, in (0, 180] [default: 180]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    max_torsion_deg: Option<f64>,
}

/// The degree flags of the resolution and their core fields.
pub const RESOLUTION_FLAGS: [(&str, &str); 5] = [
    ("--torsion-step-deg", "torsionStep"),
    ("--tolerance-deg", "tolerance"),
    ("--star-scan-step-deg", "starScanStep"),
    ("--star-scan-extent-deg", "starScanExtent"),
    ("--max-torsion-deg", "maxTorsion"),
];

/// The values of the [`RESOLUTION_FLAGS`], in their order, each checked against its range in
/// degrees (so a message's range is the one enforced, in the flag's unit), in radians.
pub fn resolution_radians(degrees: [f64; 5]) -> Result<[f64; 5], CliError> {
    let mut rad = [0.0; 5];
    for (k, (flag, field)) in RESOLUTION_FLAGS.iter().enumerate() {
        let range = WorkspaceOptions::range(field).expect("a field of the table");
        rad[k] = check_degrees(flag, degrees[k], range)?;
    }
    Ok(rad)
}

/// The core options of the resolution flags: the [`RESOLUTION_FLAGS`]' values in degrees
/// (checked by [`resolution_radians`]), the rays and the work budget; not yet validated.
pub fn resolution_options(
    degrees: [f64; 5],
    rays: usize,
    max_work: f64,
) -> Result<WorkspaceOptions, CliError> {
    let rad = resolution_radians(degrees)?;
    Ok(WorkspaceOptions {
        torsion_step: rad[0],
        rays,
        tolerance: rad[1],
        star_scan_step: rad[2],
        star_scan_extent: rad[3],
        max_torsion: rad[4],
        max_work,
    })
}

/// The resolution flags as given on the command line (None: not given), in the order of
/// [`RESOLUTION_FLAGS`], and `--rays`.
#[derive(Clone, Copy, Debug)]
pub struct GivenResolution {
    /// The degree flags.
    pub degrees: [Option<f64>; 5],
    /// `--rays`.
    pub rays: Option<usize>,
}

impl GivenResolution {
    /// The core options (not yet validated): each flag given (checked in degrees), else the
    /// design file's value (`file`, radians, checked when the file was read), else the
    /// command's default (`defaults`: the degrees, then the rays).
    pub fn options(
        &self,
        defaults: ([f64; 5], usize),
        file: &FileResolution,
        max_work: f64,
    ) -> Result<WorkspaceOptions, CliError> {
        let mut deg = defaults.0;
        for (d, given) in deg.iter_mut().zip(self.degrees) {
            *d = given.unwrap_or(*d);
        }
        let mut o = resolution_options(deg, self.rays.unwrap_or(defaults.1), max_work)?;
        let from_file = [
            file.torsion_step,
            file.tolerance,
            file.star_scan_step,
            file.star_scan_extent,
            file.max_torsion,
        ];
        let fields = [
            &mut o.torsion_step,
            &mut o.tolerance,
            &mut o.star_scan_step,
            &mut o.star_scan_extent,
            &mut o.max_torsion,
        ];
        for ((field, value), given) in fields.into_iter().zip(from_file).zip(self.degrees) {
            if let (None, Some(x)) = (given, value) {
                *field = x;
            }
        }
        if let (None, Some(r)) = (self.rays, file.rays) {
            o.rays = r;
        }
        Ok(o)
    }

    /// The star-scan and tolerance line for `o`: each flag's value as given, else the
    /// option's in degrees.
    pub fn star_scan_error(&self, flag: &str, o: &WorkspaceOptions) -> CliError {
        star_scan_error(
            flag,
            self.degrees[2].unwrap_or(o.star_scan_step.to_degrees()),
            self.degrees[1].unwrap_or(o.tolerance.to_degrees()),
        )
    }
}

/// The flag of a core field of `WorkspaceOptions`, if it has one.
pub fn resolution_flag(field: &str) -> Option<&'static str> {
    match field {
        "rays" => Some("--rays"),
        "maxWork" => Some("--max-work"),
        f => RESOLUTION_FLAGS
            .iter()
            .find(|(_, core)| *core == f)
            .map(|(flag, _)| *flag),
    }
}

/// The one line for star-scan and tolerance flags that do not fit together (the core's
/// cross-field check), in the flags' degrees.
pub fn star_scan_error(flag: &str, star_scan_step_deg: f64, tolerance_deg: f64) -> CliError {
    CliError::new(
        flag,
        format!(
            "--star-scan-step-deg ({star_scan_step_deg}) must be 0 (off) or at least \
             --tolerance-deg ({tolerance_deg})"
        ),
    )
}

/// Which surface or workspace job the budget is checked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Job {
    /// `workspace`.
    Workspace,
    /// `surface`: the workspace and its mesh.
    Surface,
}

/// The defaults of `workspace` and `surface` (the core's): 1°, 0.01°, 2°, 10°, 180°, 360 rays.
const DEFAULTS: ([f64; 5], usize) = ([1.0, 0.01, 2.0, 10.0, 180.0], 360);

impl ResolutionArgs {
    fn given(&self) -> GivenResolution {
        GivenResolution {
            degrees: [
                self.torsion_step_deg,
                self.tolerance_deg,
                self.star_scan_step_deg,
                self.star_scan_extent_deg,
                self.max_torsion_deg,
            ],
            rays: self.rays,
        }
    }

    /// The core's options: each degree flag checked against its range in degrees (so a
    /// message's range is the one enforced, in the flag's unit), a design file's resolution
    /// where no flag is given, then the core's checks.
    pub fn options(&self, ctx: &Context) -> Result<WorkspaceOptions, CliError> {
        let o = self
            .given()
            .options(DEFAULTS, &ctx.resolution, ctx.max_work)?;
        o.validate().map_err(|e| self.error(&e, &o))
    }

    /// The workspace of `ctx`'s design and limits, slice by slice (Ctrl-C stops it between
    /// slices); a bad option or a job over budget exits 2 naming its flag.
    pub fn compute(&self, ctx: &Context, job: Job) -> Result<Workspace, CliError> {
        let o = self.options(ctx)?;
        match job {
            Job::Workspace => o.check_budget(),
            Job::Surface => o.check_surface_budget(),
        }
        .map_err(|e| self.error(&e, &o))?;
        let mut b =
            WorkspaceBuilder::new(&ctx.design, &ctx.limits, &o).map_err(|e| self.error(&e, &o))?;
        crate::interrupt::install();
        while b.next_slice().is_some() {
            crate::interrupt::check()?;
        }
        Ok(b.finish())
    }

    fn error(&self, e: &VertebraError, o: &WorkspaceOptions) -> CliError {
        let flag = resolution_flag(e.field()).unwrap_or(e.field());
        match e {
            // Cross-field: the core names the field given; the message, in degrees.
            VertebraError::Inconsistent { .. } => self.given().star_scan_error(flag, o),
            _ => CliError::from_core(flag, e),
        }
    }
}

/// Output format of `workspace`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One JSON document: the slices and the ranges.
    Json,
    /// One row per boundary point; ranges and stops as `#` lines.
    Csv,
}

/// Arguments of `workspace`.
#[derive(Args, Debug, Clone)]
pub struct WorkspaceArgs {
    #[command(flatten)]
    resolution: ResolutionArgs,
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
}

#[derive(Serialize)]
struct PointOut {
    azimuth: f64,
    tilt: f64,
    x: f64,
    y: f64,
    bound_by: Option<&'static str>,
}

#[derive(Serialize)]
struct SliceOut {
    torsion: f64,
    center: [f64; 2],
    star_shaped: bool,
    non_star_rays: Vec<usize>,
    area: f64,
    boundary: Vec<PointOut>,
    joints: Vec<[f64; 3]>,
}

#[derive(Serialize)]
struct WorkspaceOut<S> {
    /// The unit of every angle below.
    angle_unit: &'static str,
    slices: S,
    torsion_range: Option<[f64; 2]>,
    joint_ranges: Option<[[f64; 2]; 3]>,
    /// θ − home joints (θ3 − π/4 on the presets): the form of the paper's ranges.
    joint_ranges_from_home: Option<[[f64; 2]; 3]>,
    star_shaped: bool,
    stop_up: StopReason,
    stop_down: StopReason,
}

fn ranges(r: Option<[[f64; 2]; 3]>, u: Units) -> Option<[[f64; 2]; 3]> {
    r.map(|r| r.map(|x| x.map(|a| u.output(a))))
}

/// A slice in JSON form, angles in `u`.
fn slice_out(s: &Slice, u: Units) -> SliceOut {
    SliceOut {
        torsion: u.output(s.torsion),
        center: s.center.map(|a| u.output(a)),
        star_shaped: s.star_shaped,
        non_star_rays: s.non_star_rays.clone(),
        area: u.output(u.output(s.area)),
        boundary: s
            .boundary
            .iter()
            .map(|p| PointOut {
                azimuth: u.output(p.azimuth),
                tilt: u.output(p.tilt),
                x: u.output(p.x),
                y: u.output(p.y),
                bound_by: p.bound_by.map(|c| c.name()),
            })
            .collect(),
        joints: s.joints.iter().map(|t| u.output3(*t)).collect(),
    }
}

/// Streams the JSON form of a workspace, angles in `u`.
fn json(w: &Workspace, u: Units, pretty: bool, out: &mut dyn Write) -> Result<(), CliError> {
    let slices = Seq(|| w.slices.iter().map(|s| slice_out(s, u)));
    let doc = WorkspaceOut {
        angle_unit: if u.deg { "deg" } else { "rad" },
        slices,
        torsion_range: w.torsion_range.map(|r| r.map(|a| u.output(a))),
        joint_ranges: ranges(w.joint_ranges, u),
        joint_ranges_from_home: ranges(w.joint_ranges_from_home, u),
        star_shaped: w.star_shaped,
        stop_up: w.stop_up,
        stop_down: w.stop_down,
    };
    write_json(out, &doc, pretty)
}

fn stop_name(s: StopReason) -> &'static str {
    match s {
        StopReason::CenterInvalid => "center_invalid",
        StopReason::TorsionLimit => "torsion_limit",
    }
}

/// The CSV form, streamed: a row per boundary point, in slice then ray order.
fn csv(w: &Workspace, u: Units, out: &mut dyn Write) -> Result<(), CliError> {
    let unit = if u.deg { "deg" } else { "rad" };
    out!(out, "# vertebra workspace, angles in {unit}")?;
    let fmt2 = |r: Option<[f64; 2]>| {
        r.map_or("none".to_string(), |[a, b]| {
            format!("{},{}", u.output(a), u.output(b))
        })
    };
    out!(out, "# torsion_range,{}", fmt2(w.torsion_range))?;
    for (name, r) in [
        ("joint_ranges", w.joint_ranges),
        ("joint_ranges_from_home", w.joint_ranges_from_home),
    ] {
        let text = r.map_or("none".to_string(), |r| {
            r.iter()
                .map(|x| fmt2(Some(*x)))
                .collect::<Vec<_>>()
                .join(",")
        });
        out!(out, "# {name},{text}")?;
    }
    out!(
        out,
        "# star_shaped,{}\n# stop_up,{}\n# stop_down,{}",
        w.star_shaped,
        stop_name(w.stop_up),
        stop_name(w.stop_down)
    )?;
    out!(
        out,
        "torsion,ray,azimuth,tilt,x,y,bound_by,theta1,theta2,theta3,star_shaped"
    )?;
    for sl in &w.slices {
        for (k, (p, t)) in sl.boundary.iter().zip(&sl.joints).enumerate() {
            let t = u.output3(*t);
            out!(
                out,
                "{},{k},{},{},{},{},{},{},{},{},{}",
                u.output(sl.torsion),
                u.output(p.azimuth),
                u.output(p.tilt),
                u.output(p.x),
                u.output(p.y),
                p.bound_by.map_or("", |c| c.name()),
                t[0],
                t[1],
                t[2],
                !sl.non_star_rays.contains(&k)
            )?;
        }
    }
    Ok(())
}

/// Computes the workspace and streams it.
pub fn run(args: &WorkspaceArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let w = args.resolution.compute(ctx, Job::Workspace)?;
    match args.format {
        Format::Json => json(&w, ctx.units, ctx.pretty, out),
        Format::Csv => csv(&w, ctx.units, out),
    }
}
