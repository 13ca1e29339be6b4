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
//! Every kinematic type and function above has one path, at the root (`vertebra::Design`); the
//! jobs built on them are modules: [`workspace`], [`swim`] and [`mjcf`], with the work
//! [`budget`] they share and the [`closed_form`] helpers.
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

// The kinematic core: private modules, every public item re-exported here, so each has one
// path (`vertebra::Constraint`). Imports run one way (tests/module_graph.rs checks it):
// violations, closed_form, error ← orientation, limits, budget ← segment, leg ← preset ←
// design ← constraints, jacobian ← kinematics, geometry (and the job modules above them).
mod constraints;
mod design;
mod error;
mod geometry;
mod jacobian;
mod kinematics;
mod lanes;
mod leg;
mod limits;
mod math;
mod orientation;
mod preset;
mod segment;
#[cfg(test)]
mod test_rng;
mod violations;

// The jobs built on it, and their helpers: public modules, nothing of them re-exported here.
pub mod budget;
pub mod closed_form;
pub mod explore;
pub mod mjcf;
pub mod swim;
pub mod workspace;

// The TypeScript aliases the derived declarations name (`Vec3`, `Mat3`, `Theta`, ...).
#[cfg(feature = "ts")]
mod ts;

pub use constraints::{check_pose, Evaluation, HomeEvaluation, PoseChecker, WORKING_MODE_EPS};
pub use design::{Design, DesignSpec};
pub use error::{message_text, VertebraError};
pub use geometry::{pose_geometry, pose_geometry_with_limits, PoseGeometry};
pub use jacobian::{
    a_and_b, angular_velocity, condition_number, jacobians, joint_velocities, Jacobians,
    Singularity,
};
pub use kinematics::{
    direct_kinematics, inverse_kinematics, nearest_direct, nearest_inverse, nearest_joints,
    nearest_orientation, DirectSolution, InverseSolution, DEGENERATE_EPS,
};
pub use leg::{JointTrig, LegState, RusLeg, UNIT_TOLERANCE};
pub use limits::Limits;
pub use orientation::{
    from_quaternion, to_quaternion, Rotation, TiltTorsion, Vec3, YawPitchRoll, GIMBAL_EPS,
};
pub use preset::Preset;
pub use segment::segment_distance_sq;
pub use violations::{Constraint, Violations};
