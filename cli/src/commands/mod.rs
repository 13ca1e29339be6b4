//! The subcommands. Each lives in its own file with its arguments (a clap `Args` struct) and a
//! `run` that writes its output to stdout as it is produced (small outputs are built as a
//! string first). Adding one: a file here, a variant of [`Command`] and
//! a line in [`Command::run`].

use crate::error::CliError;
use crate::options::Context;
use clap::Subcommand;
use std::io::Write;

pub mod compare;
pub mod dk;
pub mod explore_args;
pub mod export;
pub mod ik;
pub mod jacobian;
pub mod map;
pub mod optimize;
pub mod surface;
pub mod sweep;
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
    /// The three designs and each --design-file side by side: torsion range, volume, SO(3)
    /// fraction, joint ranges, dexterity, det A, bounding constraints, envelope margin
    Compare(compare::CompareArgs),
    /// One design or limit parameter across a range, the metrics of each step (invalid
    /// steps are gaps with their reason)
    Sweep(sweep::SweepArgs),
    /// The design within bounds on chosen parameters that maximises a metric
    Optimize(optimize::OptimizeArgs),
}

impl Command {
    /// True for the commands that take several `--design-file` (`compare`).
    pub fn takes_many_designs(&self) -> bool {
        matches!(self, Command::Compare(_))
    }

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
            Command::Compare(args) => return compare::run(args, ctx, out),
            Command::Sweep(args) => return sweep::run(args, ctx, out),
            Command::Optimize(args) => return optimize::run(args, ctx, out),
        };
        crate::out!(out, "{text}")
    }
}
