//! `vertebra map`: one torsion plane on a grid (docs/design.md: "1/κ as a dexterity map over each
//! torsion plane"): per cell validity, the first broken constraint, det A and 1/κ(J⁻¹); in
//! JSON also the plane's singularity loci (det A = 0, B_11 = 0, B_22 = 0 as polylines, cos pitch
//! = 0 as points; `vertebra::workspace::singular_loci`).

use crate::error::CliError;
use crate::options::{check_degrees, parse_count, parse_finite, Context};
use crate::out;
use crate::output::{write_json, Seq};
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::io::Write;
use vertebra::workspace::torsion_map_until;
use vertebra::workspace::{singular_loci, MapOptions, SingularLoci};

/// Output format of `map`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// One JSON document with a list of cells.
    Json,
    /// One row per cell.
    Csv,
}

/// Arguments of `map`.
#[derive(Args, Debug, Clone)]
pub struct MapArgs {
    /// The torsion of the plane (radians, or degrees with --deg)
    #[arg(long, default_value_t = 0.0, value_parser = parse_finite, allow_hyphen_values = true)]
    torsion: f64,
    /// Cells per side, from 1 to 2000
    #[arg(long, default_value_t = 101, value_parser = parse_count, allow_hyphen_values = true)]
    resolution: usize,
    /// Half-width of the square grid around --center, degrees, in (0, 180]
    #[arg(long, default_value_t = 60.0, value_parser = parse_finite, allow_hyphen_values = true)]
    extent_deg: f64,
    /// Centre of the grid in the polar plane, X,Y (radians, or degrees with --deg)
    #[arg(long, default_value = "0,0", value_parser = parse_pair, allow_hyphen_values = true)]
    center: [f64; 2],
    /// Output format
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
}

fn parse_pair(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        return Err(format!("needs 2 values X,Y, got {}", parts.len()));
    }
    let mut out = [0.0; 2];
    for (i, p) in parts.iter().enumerate() {
        out[i] = parse_finite(p).map_err(|e| format!("center[{i}] {e}"))?;
    }
    Ok(out)
}

#[derive(Serialize)]
struct Cell {
    x: f64,
    y: f64,
    valid: bool,
    first_broken: Option<&'static str>,
    /// null where a leg cannot reach.
    det_a: Option<f64>,
    inverse_condition: f64,
}

/// The singularity loci of the plane, in the output unit: polylines of [x, y] points.
#[derive(Serialize)]
struct LociOut {
    /// det A = 0 (parallel singularity, Fig. 7), home working mode.
    det_a: Vec<Vec<[f64; 2]>>,
    /// B_11 = 0 (leg 1's serial singularity, Fig. 8): the edge of its reach.
    det_b_leg1: Vec<Vec<[f64; 2]>>,
    /// B_22 = 0, leg 2.
    det_b_leg2: Vec<Vec<[f64; 2]>>,
    /// cos pitch = 0 (leg 3's serial singularity): isolated points.
    cos_pitch: Vec<[f64; 2]>,
}

impl LociOut {
    fn new(l: &SingularLoci, out: impl Fn(f64) -> f64 + Copy) -> Self {
        let lines = |v: &[Vec<[f64; 2]>]| -> Vec<Vec<[f64; 2]>> {
            v.iter()
                .map(|line| line.iter().map(|p| p.map(out)).collect())
                .collect()
        };
        LociOut {
            det_a: lines(&l.det_a),
            det_b_leg1: lines(&l.det_b[0]),
            det_b_leg2: lines(&l.det_b[1]),
            cos_pitch: l.cos_pitch.iter().map(|p| p.map(out)).collect(),
        }
    }
}

#[derive(Serialize)]
struct MapOut<C> {
    angle_unit: &'static str,
    torsion: f64,
    resolution: usize,
    extent: f64,
    center: [f64; 2],
    /// Row-major: row (y) by row, x growing within a row.
    cells: C,
    /// Where the plane meets det A = 0 and det B = 0 (empty lists: no locus crosses the grid).
    loci: LociOut,
}

/// Computes the map and streams it.
pub fn run(args: &MapArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let u = ctx.units;
    let extent_range = MapOptions::RANGES
        .iter()
        .find(|r| r.field == "extent")
        .expect("extent is in the table");
    let grid = MapOptions {
        resolution: args.resolution,
        extent: check_degrees("--extent-deg", args.extent_deg, extent_range)?,
        center: args.center.map(|c| u.input(c)),
        max_work: ctx.max_work,
    };
    let flag = |field: &str| match field {
        "resolution" => "--resolution".to_string(),
        "extent" => "--extent-deg".to_string(),
        "maxWork" => "--max-work".to_string(),
        f if f.starts_with("center") => "--center".to_string(),
        "torsion" => "--torsion".to_string(),
        other => other.to_string(),
    };
    crate::interrupt::install();
    let mut stop = crate::interrupt::requested;
    let m = torsion_map_until(
        &ctx.design,
        &ctx.limits,
        u.input(args.torsion),
        &grid,
        &mut stop,
    )
    .map_err(|e| CliError::from_core(&flag(e.field()), &e))?
    .ok_or_else(CliError::interrupted)?;
    let cell = |i: usize| {
        let (row, col) = (i / grid.resolution, i % grid.resolution);
        let [x, y] = grid.cell_center(col, row);
        Cell {
            x: u.output(x),
            y: u.output(y),
            valid: m.valid[i],
            first_broken: m.first_broken_at(i).map(|c| c.name()),
            det_a: m.det_a[i].is_finite().then_some(m.det_a[i]),
            inverse_condition: m.inverse_condition[i],
        }
    };
    let n = m.valid.len();
    match args.format {
        Format::Json => write_json(
            out,
            &MapOut {
                angle_unit: if u.deg { "deg" } else { "rad" },
                torsion: u.output(m.torsion),
                resolution: grid.resolution,
                extent: u.output(grid.extent),
                center: grid.center.map(|c| u.output(c)),
                cells: Seq(|| (0..n).map(cell)),
                loci: LociOut::new(
                    &singular_loci(&ctx.design, &ctx.limits, u.input(args.torsion), &grid)
                        .map_err(|e| CliError::from_core(&flag(e.field()), &e))?,
                    |a| u.output(a),
                ),
            },
            ctx.pretty,
        ),
        Format::Csv => {
            out!(out, "x,y,valid,first_broken,det_a,inverse_condition")?;
            for c in (0..n).map(cell) {
                let det = c.det_a.map_or(String::new(), |d| d.to_string());
                out!(
                    out,
                    "{},{},{},{},{det},{}",
                    c.x,
                    c.y,
                    c.valid,
                    c.first_broken.unwrap_or(""),
                    c.inverse_condition
                )?;
            }
            Ok(())
        }
    }
}
