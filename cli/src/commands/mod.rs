//! The subcommands. Each lives in its own file with its arguments (a clap `Args` struct) and a
//! `run` that returns the JSON text to print. Adding one: a file here, a variant of [`Command`] and
//! a line in [`Command::run`].

use crate::error::CliError;
use crate::options::Context;
use clap::Subcommand;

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
    /// Runs the command against `ctx`.
    pub fn run(&self, ctx: &Context) -> Result<String, CliError> {
        match self {
            Command::Ik(args) => ik::run(args, ctx),
            Command::Dk(args) => dk::run(args, ctx),
            Command::Jacobian(args) => jacobian::run(args, ctx),
            Command::Swim(args) => swim::run(args, ctx),
            Command::Workspace(args) => workspace::run(args, ctx),
            Command::Surface(args) => surface::run(args, ctx),
            Command::Map(args) => map::run(args, ctx),
            Command::Export(args) => export::run(args, ctx),
        }
    }
}
