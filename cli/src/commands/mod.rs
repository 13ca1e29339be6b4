//! The subcommands. Each lives in its own file with its arguments (a clap `Args` struct) and a
//! `run` that writes its output to stdout as it is produced (small outputs are built as a
//! string first). Adding one: a file here, a variant of [`Command`] and
//! a line in [`Command::run`].

use crate::error::CliError;
use crate::options::Context;
use clap::Subcommand;
use std::io::Write;

pub mod dk;
pub mod export;
pub mod ik;
pub mod jacobian;
pub mod map;
pub mod surface;
pub mod swim;
pub mod workspace;

/// What to compute.
#[derive(Subcommand, Debug, Clone)]
pub enum Command {
    /// Inverse kinematics: every real joint solution (up to 4) of one orientation
    Ik(ik::IkArgs),
    /// Direct kinematics: every real orientation (up to 4) of one set of joints
    Dk(dk::DkArgs),
    /// Jacobians A, B, J⁻¹ of one pose, with determinants, condition numbers and singularity
    Jacobian(jacobian::JacobianArgs),
    /// Swim the eel: an anguilliform gait on ten vertebrae, each checked against its workspace
    Swim(swim::SwimArgs),
    /// The workspace, slice by slice: each ray's boundary, stopping constraint and joints
    Workspace(workspace::WorkspaceArgs),
    /// The workspace (or joint-space) surface as a closed triangle mesh, STL or OBJ
    Surface(surface::SurfaceArgs),
    /// One torsion plane on a grid: validity, first broken constraint, det A, 1/κ(J⁻¹)
    Map(map::MapArgs),
    /// The vertebra or the whole eel as a MuJoCo model (MJCF), closed loops and actuators
    Export(export::ExportArgs),
}

impl Command {
    /// Runs the command against `ctx`, writing to `out`.
    pub fn run(&self, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
        let text = match self {
            Command::Ik(args) => ik::run(args, ctx)?,
            Command::Dk(args) => dk::run(args, ctx)?,
            Command::Jacobian(args) => jacobian::run(args, ctx)?,
            Command::Export(args) => export::run(args, ctx)?,
            Command::Swim(args) => return swim::run(args, ctx, out),
            Command::Workspace(args) => return workspace::run(args, ctx, out),
            Command::Surface(args) => return surface::run(args, ctx, out),
            Command::Map(args) => return map::run(args, ctx, out),
        };
        crate::out!(out, "{text}")
    }
}
