//! `vertebra surface`: the workspace surface (the paper's Fig. 18) or the joint-space boundary
//! (Fig. 21) as a closed triangle mesh, STL or OBJ on stdout, optionally offset (the paper's
//! "security distance").

use super::workspace::{Job, ResolutionArgs};
use crate::error::CliError;
use crate::options::{parse_finite, Context};
use crate::out;
use clap::{Args, ValueEnum};
use std::io::Write;
use vertebra::workspace::{joint_surface, workspace_surface, Mesh};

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

/// Computes the workspace and streams the mesh (coordinates in radians, or degrees with
/// --deg).
pub fn run(args: &SurfaceArgs, ctx: &Context, out: &mut dyn Write) -> Result<(), CliError> {
    let w = args.resolution.compute(ctx, Job::Surface)?;
    let (mesh, name) = match args.of {
        Of::Workspace => (workspace_surface(&w), "vertebra_workspace"),
        Of::Joints => (joint_surface(&w), "vertebra_joint_space"),
    };
    drop(w);
    let offset = ctx.units.input(args.offset);
    let mut mesh = if offset != 0.0 {
        mesh.offset(offset)
    } else {
        mesh
    };
    if ctx.units.deg {
        mesh = mesh.scaled(1f64.to_degrees());
    }
    match args.format {
        MeshFormat::Stl => write_stl(&mesh, name, out),
        MeshFormat::Obj => write_obj(&mesh, out),
    }
}

/// `Mesh::to_stl`, streamed.
fn write_stl(mesh: &Mesh, name: &str, out: &mut dyn Write) -> Result<(), CliError> {
    out!(out, "solid {name}")?;
    for [a, b, c] in mesh.triangles() {
        let (p, q, r) = (mesh.vertex(a), mesh.vertex(b), mesh.vertex(c));
        let n = unit_normal(p, q, r);
        out!(
            out,
            "  facet normal {} {} {}\n    outer loop",
            n[0],
            n[1],
            n[2]
        )?;
        for v in [p, q, r] {
            out!(out, "      vertex {} {} {}", v[0], v[1], v[2])?;
        }
        out!(out, "    endloop\n  endfacet")?;
    }
    out!(out, "endsolid {name}")
}

/// `Mesh::to_obj`, streamed.
fn write_obj(mesh: &Mesh, out: &mut dyn Write) -> Result<(), CliError> {
    for i in 0..mesh.vertex_count() {
        let p = mesh.vertex(i);
        out!(out, "v {} {} {}", p[0], p[1], p[2])?;
    }
    for [a, b, c] in mesh.triangles() {
        out!(out, "f {} {} {}", a + 1, b + 1, c + 1)?;
    }
    Ok(())
}

/// The unit normal (q − p) × (r − p), zero for a degenerate triangle (as `Mesh::to_stl`).
fn unit_normal(p: [f64; 3], q: [f64; 3], r: [f64; 3]) -> [f64; 3] {
    let u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    let v = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 {
        n.map(|x| x / len)
    } else {
        [0.0; 3]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streamed_meshes_are_the_core_writers_text() {
        let m = Mesh {
            positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.5, 2., 2., 2.],
            indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 4, 4, 4],
        };
        let mut stl = Vec::new();
        write_stl(&m, "t", &mut stl).unwrap();
        assert_eq!(String::from_utf8(stl).unwrap(), m.to_stl("t"));
        let mut obj = Vec::new();
        write_obj(&m, &mut obj).unwrap();
        assert_eq!(String::from_utf8(obj).unwrap(), m.to_obj());
    }
}
