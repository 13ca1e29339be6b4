//! # vertebra
//!
//! The kinematics of the vertebra of an eel-like robot: a 3-DOF spherical parallel wrist with
//! two RUS legs and one RRR leg, from D. Chablat, *Kinematic analysis of the vertebra of an eel
//! like robot*, ASME IDETC 2008 (DETC2008-49519).
//!
//! Everything is closed form and allocation-free on the hot paths:
//! - [`Design`]: the paper's three designs ([`Preset`]) and custom ones, validated;
//! - [`YawPitchRoll`], [`TiltTorsion`]: orientations relative to the fixed frame and to home;
//! - [`inverse_kinematics`], [`direct_kinematics`]: all (up to four) solutions;
//! - [`jacobians`]: A, B, J⁻¹, determinants, condition numbers, singularity;
//! - [`check_pose`] / [`PoseChecker`]: every mechanical constraint, by name;
//! - [`pose_geometry`]: the points and axes a renderer draws.
//!
//! Conventions (docs/design.md): radians everywhere, z up, `fixed_from_mobile` rotations,
//! `R = Rz(yaw) Ry(pitch) Rx(roll)`, T&T `R = Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) R_home`.
//!
//! ```
//! use vertebra::{inverse_kinematics, Design, Limits, TiltTorsion};
//! let design = Design::default();
//! let r = TiltTorsion::new(0.0, 10f64.to_radians(), 0.0).to_rotation(&design.home_rotation());
//! let solutions = inverse_kinematics(&design, &Limits::default(), &r).unwrap();
//! assert!(solutions[0].valid);
//! ```

// Comparisons are written `!(x >= limit)` on purpose: a NaN then counts as a broken
// constraint instead of silently passing.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod budget;
pub mod closed_form;
pub mod constraints;
pub mod design;
pub mod error;
pub mod geometry;
pub mod jacobian;
pub mod kinematics;
pub mod limits;
pub mod mjcf;
pub mod orientation;
pub mod preset;
pub mod segment;
pub mod swim;
pub mod violations;
pub mod workspace;

pub use constraints::{check_pose, Constraint, PoseChecker, Violations};
pub use design::{Design, DesignSpec, Preset, RusLeg};
pub use error::VertebraError;
pub use geometry::{pose_geometry, pose_geometry_with_limits, PoseGeometry};
pub use jacobian::{jacobians, Jacobians, Singularity};
pub use kinematics::{direct_kinematics, inverse_kinematics, DirectSolution, InverseSolution};
pub use limits::Limits;
pub use orientation::{Rotation, TiltTorsion, Vec3, YawPitchRoll};
pub use workspace::{
    compute_slice, compute_workspace, joint_surface, torsion_map, workspace_surface, MapOptions,
    Mesh, Slice, TorsionMap, Workspace, WorkspaceBuilder, WorkspaceOptions,
};
