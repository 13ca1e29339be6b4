//! `vertebra map`: one torsion plane on a grid (DESIGN.md: "1/κ as a dexterity map over each
//! torsion plane"): per cell validity, the first broken constraint, det A and 1/κ(J⁻¹); in
//! JSON also the plane's singularity loci (det A = 0, B_11 = 0, B_22 = 0 as polylines, cos pitch
//! = 0 as points; `vertebra::workspace::singular_loci`).

use crate::error::CliError;
use crate::options::{parse_finite, Context};
use crate::output::render;
use clap::{Args, ValueEnum};
use serde::Serialize;
use std::fmt::Write;
use vertebra::torsion_map;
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
    /// Cells per side
    #[arg(long, default_value_t = 101)]
    resolution: usize,
    /// Half-width of the square grid around --center, degrees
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
struct MapOut {
    angle_unit: &'static str,
    torsion: f64,
    resolution: usize,
    extent: f64,
    center: [f64; 2],
    /// Row-major: row (y) by row, x growing within a row.
    cells: Vec<Cell>,
    /// Where the plane meets det A = 0 and det B = 0 (empty lists: no locus crosses the grid).
    loci: LociOut,
}

/// Computes the map and prints it.
pub fn run(args: &MapArgs, ctx: &Context) -> Result<String, CliError> {
    let u = ctx.units;
    let grid = MapOptions {
        resolution: args.resolution,
        extent: args.extent_deg.to_radians(),
        center: args.center.map(|c| u.input(c)),
    };
    let to_cli = |e: vertebra::VertebraError| match e.field() {
        "resolution" => CliError::from_core("--resolution", &e),
        "extent" => CliError::new(
            "--extent-deg",
            format!("must be in (0, 180], got {}", args.extent_deg),
        ),
        f if f.starts_with("center") => CliError::from_core("--center", &e),
        other => CliError::from_core(other, &e),
    };
    let torsion = u.input(args.torsion);
    let m = torsion_map(&ctx.design, &ctx.limits, torsion, &grid).map_err(to_cli)?;
    let mut cells = Vec::with_capacity(m.valid.len());
    for row in 0..grid.resolution {
        for col in 0..grid.resolution {
            let i = row * grid.resolution + col;
            let [x, y] = grid.cell_center(col, row);
            cells.push(Cell {
                x: u.output(x),
                y: u.output(y),
                valid: m.valid[i],
                first_broken: m.first_broken_at(i).map(|c| c.name()),
                det_a: m.det_a[i].is_finite().then_some(m.det_a[i]),
                inverse_condition: m.inverse_condition[i],
            });
        }
    }
    match args.format {
        Format::Json => render(
            &MapOut {
                angle_unit: if u.deg { "deg" } else { "rad" },
                torsion: u.output(m.torsion),
                resolution: grid.resolution,
                extent: u.output(grid.extent),
                center: grid.center.map(|c| u.output(c)),
                cells,
                loci: LociOut::new(
                    &singular_loci(&ctx.design, &ctx.limits, torsion, &grid).map_err(to_cli)?,
                    |a| u.output(a),
                ),
            },
            ctx.pretty,
        ),
        Format::Csv => {
            let mut s = String::from("x,y,valid,first_broken,det_a,inverse_condition");
            for c in &cells {
                let det = c.det_a.map_or(String::new(), |d| d.to_string());
                let _ = write!(
                    s,
                    "\n{},{},{},{},{det},{}",
                    c.x,
                    c.y,
                    c.valid,
                    c.first_broken.unwrap_or(""),
                    c.inverse_condition
                );
            }
            Ok(s)
        }
    }
}
