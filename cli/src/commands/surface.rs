//! `vertebra surface`: the workspace surface (the paper's Fig. 18) or the joint-space boundary
//! (Fig. 21) as a closed triangle mesh, STL or OBJ on stdout, optionally offset (the paper's
//! "security distance").

use super::workspace::ResolutionArgs;
use crate::error::CliError;
use crate::options::{parse_finite, Context};
use clap::{Args, ValueEnum};
use vertebra::{joint_surface, workspace_surface};

/// Which surface.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Of {
    /// (tilt cos azimuth, tilt sin azimuth, torsion), Fig. 18.
    Workspace,
    /// (θ1, θ2, θ3) − home joints, Fig. 21.
    Joints,
}

/// Mesh format.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// ASCII STL.
    Stl,
    /// Wavefront OBJ.
    Obj,
}

/// Arguments of `surface`.
#[derive(Args, Debug, Clone)]
pub struct SurfaceArgs {
    /// The surface to mesh
    #[arg(long, value_enum, default_value_t = Of::Workspace)]
    of: Of,
    /// Move every vertex this far along its normal: positive outward, negative inward (a
    /// security margin); radians, or degrees with --deg
    #[arg(long, default_value_t = 0.0, value_parser = parse_finite, allow_hyphen_values = true)]
    offset: f64,
    /// Mesh format
    #[arg(long, value_enum, default_value_t = MeshFormat::Stl)]
    format: MeshFormat,
    #[command(flatten)]
    resolution: ResolutionArgs,
}

/// Computes the workspace and prints the mesh (coordinates in radians, or degrees with
/// --deg).
pub fn run(args: &SurfaceArgs, ctx: &Context) -> Result<String, CliError> {
    let w = args.resolution.compute(ctx)?;
    let (mesh, name) = match args.of {
        Of::Workspace => (workspace_surface(&w), "vertebra_workspace"),
        Of::Joints => (joint_surface(&w), "vertebra_joint_space"),
    };
    let offset = ctx.units.input(args.offset);
    let mut mesh = if offset != 0.0 {
        mesh.offset(offset)
    } else {
        mesh
    };
    if ctx.units.deg {
        mesh = mesh.scaled(1f64.to_degrees());
    }
    let mut text = match args.format {
        MeshFormat::Stl => mesh.to_stl(name),
        MeshFormat::Obj => mesh.to_obj(),
    };
    text.pop();
    Ok(text)
}
