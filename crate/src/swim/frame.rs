//! One instant of the eel as a renderer draws it (issue 6; the paper's Figs. 1–2): every
//! vertebra's bend, its segment's pose in the world, its joints, speeds and check, and the parts
//! of the vertebra in its own fixed frame.

use super::{angular_velocity_of, body_poses, orientation_of, Bend, Body, Gait, SegmentPose};
use crate::constraints::PoseChecker;
use crate::geometry::pose_geometry;
use crate::jacobian::joint_velocities;
use crate::orientation::{TiltTorsion, Vec3};
use crate::violations::Violations;

/// One vertebra of the eel at one instant ([`eel_frame`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VertebraFrame {
    /// The gait's bend of this wrist (eel yaw, pitch, roll and rates).
    pub bend: Bend,
    /// The segment after this wrist in the world ([`body_poses`]).
    pub pose: SegmentPose,
    /// Joints in the home working mode; `None` when a leg cannot reach.
    pub theta: Option<[f64; 3]>,
    /// Joint speeds θ̇ = J⁻¹ ω (rad/s); `None` when unreachable or serially singular.
    pub theta_dot: Option<[f64; 3]>,
    /// The broken constraints (none: the vertebra is valid).
    pub violations: Violations,
    /// The wrist's orientation as tilt-and-torsion from the design's home (Fig. 3).
    pub tilt_torsion: TiltTorsion,
    /// The knees C₁, C₂ in the vertebra's fixed frame; `None` when unreachable (they need the
    /// joints).
    pub knees: Option<[Vec3; 2]>,
    /// The rod ends on the mobile platform, fixed frame (they depend on the orientation only).
    pub tips: [Vec3; 2],
    /// The wrist's rotation, row-major.
    pub fixed_from_mobile: [[f64; 3]; 3],
}

/// The eel at time `t` (seconds): its vertebrae head first, each bent by the gait
/// ([`Gait::bend`] at its joint position), its segment placed by [`body_poses`], its joints
/// from the inverse kinematics in the home working mode (Fig. 14) with their speeds (Eq. 9)
/// and its parts from [`pose_geometry`]. The gait and the body are taken as given (validate
/// them first: [`Gait::validate`], [`Body::validate`]).
///
/// ```
/// use vertebra::swim::{eel_frame, sample, Body, Gait};
/// use vertebra::{Design, Limits, PoseChecker};
/// let d = Design::default();
/// let c = PoseChecker::new(&d, &Limits::default());
/// let (g, b) = (Gait::default(), Body::default());
/// let f = eel_frame(&c, &g, &b, 0.25);
/// assert_eq!(f.len(), b.vertebrae);
/// // The default gait is feasible: every vertebra reachable and valid, as `sample` finds it.
/// for v in &f {
///     let s = sample(&c, v.bend);
///     assert!(v.violations.is_empty() && v.knees.is_some());
///     assert_eq!((v.theta, v.theta_dot), (s.theta, s.theta_dot));
/// }
/// ```
pub fn eel_frame(checker: &PoseChecker, gait: &Gait, body: &Body, t: f64) -> Vec<VertebraFrame> {
    let d = checker.design();
    let home = d.home_rotation();
    let bends: Vec<Bend> = (0..body.vertebrae)
        .map(|k| gait.bend(body.joint_position(k), t))
        .collect();
    let poses = body_poses(body, &bends);
    bends
        .iter()
        .zip(poses)
        .map(|(&bend, pose)| {
            let r = orientation_of(&bend, &home);
            let (theta, violations) = checker.inverse_home(&r);
            let theta_dot = theta.and_then(|th| {
                joint_velocities(d, &r, th, angular_velocity_of(&bend)).map(|v| [v.x, v.y, v.z])
            });
            // The rod ends depend on the orientation only; the knees need the joints.
            let geometry = pose_geometry(d, &r, theta.unwrap_or([0.0, 0.0, 0.0]));
            VertebraFrame {
                bend,
                pose,
                theta,
                theta_dot,
                violations,
                tilt_torsion: TiltTorsion::from_rotation(&r, &home),
                knees: theta.map(|_| geometry.knees),
                tips: geometry.tips,
                fixed_from_mobile: geometry.fixed_from_mobile,
            }
        })
        .collect()
}
