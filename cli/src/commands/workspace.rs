//! `vertebra workspace`: the paper's workspace algorithm (its last section, Figs. 18–21) slice
//! by slice, with each boundary point's stopping constraint and joints, and the ranges.

use crate::error::CliError;
use crate::options::{parse_finite, Context, Units};
use crate::output::render;
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::fmt::Write;
use vertebra::workspace::StopReason;
use vertebra::{compute_workspace, VertebraError, Workspace, WorkspaceOptions};

/// How finely the workspace is computed (shared by `workspace` and `surface`).
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Workspace resolution")]
pub struct ResolutionArgs {
    /// Distance between torsion slices, degrees
    #[arg(long, default_value_t = 1.0, value_parser = parse_finite, allow_hyphen_values = true)]
    torsion_step_deg: f64,
    /// Rays per slice (ray k at angle 360°·k/rays from the slice's centre)
    #[arg(long, default_value_t = 360)]
    rays: usize,
    /// Each boundary point is valid and the point this much farther along its ray is not,
    /// degrees
    #[arg(long, default_value_t = 0.01, value_parser = parse_finite, allow_hyphen_values = true)]
    tolerance_deg: f64,
    /// Step of the coarse scan that detects slices not star-shaped from their centre, degrees
    /// (0: no scan)
    #[arg(long, default_value_t = 2.0, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_step_deg: f64,
    /// How far beyond each boundary the scan looks, degrees (180: up to tilt = 180°)
    #[arg(long, default_value_t = 10.0, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_extent_deg: f64,
    /// The largest |torsion| computed, degrees
    #[arg(long, default_value_t = 180.0, value_parser = parse_finite, allow_hyphen_values = true)]
    max_torsion_deg: f64,
}

impl ResolutionArgs {
    /// The core's options (validated there).
    pub fn options(&self) -> WorkspaceOptions {
        WorkspaceOptions {
            torsion_step: self.torsion_step_deg.to_radians(),
            rays: self.rays,
            tolerance: self.tolerance_deg.to_radians(),
            star_scan_step: self.star_scan_step_deg.to_radians(),
            star_scan_extent: self.star_scan_extent_deg.to_radians(),
            max_torsion: self.max_torsion_deg.to_radians(),
        }
    }

    /// The workspace of `ctx`'s design and limits; a bad option exits 2 naming its flag.
    pub fn compute(&self, ctx: &Context) -> Result<Workspace, CliError> {
        compute_workspace(&ctx.design, &ctx.limits, &self.options()).map_err(|e| self.error(&e))
    }

    fn error(&self, e: &VertebraError) -> CliError {
        // The core speaks radians; these flags are in degrees.
        let deg = |flag: &str, value: f64, range: &str| {
            CliError::new(flag, format!("must be {range}, got {value}"))
        };
        match e.field() {
            "torsionStep" => deg(
                "--torsion-step-deg",
                self.torsion_step_deg,
                "in [0.0057, 180]",
            ),
            "rays" => CliError::from_core("--rays", e),
            "tolerance" => deg("--tolerance-deg", self.tolerance_deg, "in [5.7e-8, 5.73]"),
            "starScanStep" => deg(
                "--star-scan-step-deg",
                self.star_scan_step_deg,
                "0 (off) or in [--tolerance-deg, 57.3]",
            ),
            "starScanExtent" => deg(
                "--star-scan-extent-deg",
                self.star_scan_extent_deg,
                "in [0, 360]",
            ),
            "maxTorsion" => deg("--max-torsion-deg", self.max_torsion_deg, "in (0, 180]"),
            other => CliError::from_core(other, e),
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
struct WorkspaceOut {
    /// The unit of every angle below.
    angle_unit: &'static str,
    slices: Vec<SliceOut>,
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

/// The JSON form of a workspace, angles in `u`.
fn json(w: &Workspace, u: Units, pretty: bool) -> Result<String, CliError> {
    let slices = w
        .slices
        .iter()
        .map(|s| SliceOut {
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
        })
        .collect();
    let out = WorkspaceOut {
        angle_unit: if u.deg { "deg" } else { "rad" },
        slices,
        torsion_range: w.torsion_range.map(|r| r.map(|a| u.output(a))),
        joint_ranges: ranges(w.joint_ranges, u),
        joint_ranges_from_home: ranges(w.joint_ranges_from_home, u),
        star_shaped: w.star_shaped,
        stop_up: w.stop_up,
        stop_down: w.stop_down,
    };
    render(&out, pretty)
}

fn stop_name(s: StopReason) -> &'static str {
    match s {
        StopReason::CenterInvalid => "center_invalid",
        StopReason::TorsionLimit => "torsion_limit",
    }
}

/// The CSV form: a row per boundary point, in slice then ray order.
fn csv(w: &Workspace, u: Units) -> String {
    let mut s = String::new();
    let unit = if u.deg { "deg" } else { "rad" };
    let _ = writeln!(s, "# vertebra workspace, angles in {unit}");
    let fmt2 = |r: Option<[f64; 2]>| {
        r.map_or("none".to_string(), |[a, b]| {
            format!("{},{}", u.output(a), u.output(b))
        })
    };
    let _ = writeln!(s, "# torsion_range,{}", fmt2(w.torsion_range));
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
        let _ = writeln!(s, "# {name},{text}");
    }
    let _ = writeln!(
        s,
        "# star_shaped,{}\n# stop_up,{}\n# stop_down,{}",
        w.star_shaped,
        stop_name(w.stop_up),
        stop_name(w.stop_down)
    );
    s.push_str("torsion,ray,azimuth,tilt,x,y,bound_by,theta1,theta2,theta3,star_shaped\n");
    for sl in &w.slices {
        for (k, (p, t)) in sl.boundary.iter().zip(&sl.joints).enumerate() {
            let t = u.output3(*t);
            let _ = writeln!(
                s,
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
            );
        }
    }
    s.pop();
    s
}

/// Computes the workspace and prints it.
pub fn run(args: &WorkspaceArgs, ctx: &Context) -> Result<String, CliError> {
    let w = args.resolution.compute(ctx)?;
    match args.format {
        Format::Json => json(&w, ctx.units, ctx.pretty),
        Format::Csv => Ok(csv(&w, ctx.units)),
    }
}
