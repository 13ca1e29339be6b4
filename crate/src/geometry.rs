//! Everything a renderer needs to draw one pose (the paper's Figs. 5, 15, 16) in one call.

use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::limits::Limits;
use crate::math;
use crate::orientation::{Rotation, Vec3};

/// The points and axes of one pose, fixed frame (z up). The centre O is the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct PoseGeometry {
    /// A_1, A_2: the actuated joints.
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3]"))]
    pub pivots: [Vec3; 2],
    /// i_1, i_2: the actuated joint axes.
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3]"))]
    pub axes: [Vec3; 2],
    /// B_1, B_2: the knees (crank–rod joints).
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3]"))]
    pub knees: [Vec3; 2],
    /// C_1, C_2: the rod ends on the platform.
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3]"))]
    pub tips: [Vec3; 2],
    /// Leg 3's revolute axes through O: z, y' (after yaw), x'' (after pitch).
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3, Vec3]"))]
    pub leg3_axes: [Vec3; 3],
    /// The joint-limit cone axes at B_1, B_2 ([`Design::knee_cone_axis`], Fig. 16).
    #[cfg_attr(feature = "ts", tsify(type = "[Vec3, Vec3]"))]
    pub knee_cone_axes: [Vec3; 2],
    /// The platform normal z_m = R e_z: the cone axis at C_1 and C_2.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub platform_normal: Vec3,
    /// fixed_from_mobile, row-major.
    #[cfg_attr(feature = "ts", tsify(type = "Mat3"))]
    pub fixed_from_mobile: [[f64; 3]; 3],
}

/// The geometry of orientation `r` with joints `theta` (θ3 = yaw).
///
/// ```
/// use vertebra::{pose_geometry, Design};
/// let d = Design::default();
/// let g = pose_geometry(&d, &d.home_rotation(), d.home_theta());
/// assert!((g.knee_cone_axes[0] - nalgebra::Vector3::z()).norm() < 1e-12);
/// assert!((g.tips[1] - g.knees[1] - nalgebra::Vector3::z()).norm() < 1e-12);
/// ```
pub fn pose_geometry(design: &Design, r: &Rotation, theta: [f64; 3]) -> PoseGeometry {
    let states = design.leg_states(r, theta);
    let legs = design.legs();
    let (sy, cy) = math::sincos(theta[2]);
    let m = r.matrix();
    let col = |j: usize| Vec3::new(m[(0, j)], m[(1, j)], m[(2, j)]);
    PoseGeometry {
        pivots: [legs[0].pivot, legs[1].pivot],
        axes: [legs[0].axis, legs[1].axis],
        knees: [states[0].knee, states[1].knee],
        tips: [states[0].tip, states[1].tip],
        leg3_axes: [Vec3::z(), Vec3::new(-sy, cy, 0.0), col(0)],
        knee_cone_axes: [0, 1].map(|i| design.knee_cone_axis(i, states[i].l)),
        platform_normal: col(2),
        fixed_from_mobile: [0, 1, 2].map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]),
    }
}

/// [`pose_geometry`] with the knee cone axes turned by `limits.knee_cone_rotation` (the cones
/// the check uses, [`PoseChecker::knee_cone_axis`], Fig. 16).
///
/// ```
/// use vertebra::{pose_geometry_with_limits, Design, Limits};
/// let d = Design::default();
/// let l = Limits { knee_cone_rotation: 0.25, ..Default::default() };
/// let g = pose_geometry_with_limits(&d, &l, &d.home_rotation(), d.home_theta());
/// // Both cones lean towards the mid-plane x = 0, mirror images of each other.
/// assert!(g.knee_cone_axes[0].x < 0.0 && (g.knee_cone_axes[0].x + g.knee_cone_axes[1].x).abs() < 1e-12);
/// ```
pub fn pose_geometry_with_limits(
    design: &Design,
    limits: &Limits,
    r: &Rotation,
    theta: [f64; 3],
) -> PoseGeometry {
    let mut g = pose_geometry(design, r, theta);
    let checker = PoseChecker::new(design, limits);
    g.knee_cone_axes = [0, 1].map(|i| checker.knee_cone_axis(i, g.knees[i] - g.pivots[i]));
    g
}
