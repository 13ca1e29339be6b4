//! The leg primitives, below every other kinematic module: one RUS leg's geometry (legs 1
//! and 2 of the paper's Fig. 5), the state of both legs at a pose, leg 3's row of A, and the
//! cosines and sines of the joints that the hot paths share.
//!
//! [`crate::Design`] holds two [`RusLeg`]s and builds their [`LegState`]s
//! ([`crate::Design::leg_states`]); the pose check, the kinematics and the Jacobians read them.

use crate::error::{finite, positive, VertebraError};
use crate::math;
use crate::orientation::{Rotation, Vec3};
use nalgebra::Matrix3;

/// How far from 1 the norm of a given axis may be, and how far from 0 the dot product of an
/// axis and its crank direction, before a design is rejected. Within it, directions are
/// re-normalised (so `0.7071` is accepted for √2/2).
pub const UNIT_TOLERANCE: f64 = 1e-4;

/// One RUS leg (legs 1 and 2 of the paper's Fig. 5): actuated revolute at `pivot` (A_i) about
/// `axis` (i_i), crank of `crank_length` (L_i) pointing along `crank` (u_i) at θ_i = 0, rod of
/// `rod_length` (ρ_i) to the platform point at distance `platform_radius` (p_i) from O.
///
/// ```
/// let leg = vertebra::Design::preset(vertebra::Preset::ParallelActuators).legs()[0];
/// assert_eq!(leg.crank_length, std::f64::consts::FRAC_1_SQRT_2);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct RusLeg {
    /// A_i, the actuated joint's centre, fixed frame.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub pivot: Vec3,
    /// i_i, unit axis of the actuated joint.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub axis: Vec3,
    /// u_i, unit crank direction at θ_i = 0, perpendicular to `axis`.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub crank: Vec3,
    /// L_i = |A_i B_i| > 0.
    pub crank_length: f64,
    /// ρ_i = |B_i C_i| > 0.
    pub rod_length: f64,
    /// p_i = |O C_i| > 0.
    pub platform_radius: f64,
}

impl RusLeg {
    /// v_i = i_i × u_i: with u_i the crank turns in the plane (u_i, v_i).
    ///
    /// ```
    /// let leg = vertebra::Design::preset(vertebra::Preset::ParallelActuators).legs()[0];
    /// assert_eq!(leg.crank_normal(), nalgebra::Vector3::z());
    /// ```
    #[inline]
    pub fn crank_normal(&self) -> Vec3 {
        self.axis.cross(&self.crank)
    }

    /// B_i(θ_i) = A_i + L_i (cos θ_i u_i + sin θ_i v_i) (docs/design.md; the paper's B_1, B_2 of the
    /// "Direct and inverse kinematic models" section for the parallel-actuators design).
    ///
    /// ```
    /// let leg = vertebra::Design::preset(vertebra::Preset::ParallelActuators).legs()[0];
    /// let b = leg.knee(0.0);
    /// assert!((b - nalgebra::Vector3::new(0.5f64.sqrt(), 0.5f64.sqrt(), -1.0)).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn knee(&self, theta: f64) -> Vec3 {
        let (s, c) = math::sincos(theta);
        self.pivot + self.crank_length * (c * self.crank + s * self.crank_normal())
    }

    pub(crate) fn validated(mut self) -> Result<Self, VertebraError> {
        for (name, v) in [
            ("pivot", self.pivot),
            ("axis", self.axis),
            ("crank", self.crank),
        ] {
            for (k, x) in v.iter().enumerate() {
                finite(&format!("{name}[{k}]"), *x)?;
            }
        }
        for (name, v) in [("axis", self.axis), ("crank", self.crank)] {
            let norm = v.norm();
            if (norm - 1.0).abs() > UNIT_TOLERANCE {
                return Err(VertebraError::NotUnit {
                    field: name.into(),
                    norm,
                });
            }
        }
        let dot = self.axis.dot(&self.crank);
        if dot.abs() > UNIT_TOLERANCE {
            return Err(VertebraError::NotPerpendicular {
                field: "crank".into(),
                other: "axis",
                dot,
            });
        }
        positive("crankLength", self.crank_length)?;
        positive("rodLength", self.rod_length)?;
        positive("platformRadius", self.platform_radius)?;
        self.axis = self.axis.normalize();
        self.crank = (self.crank - self.axis * self.axis.dot(&self.crank)).normalize();
        Ok(self)
    }
}

/// The state of legs 1 and 2 at one pose: B_i, C_i and the derived vectors of the paper's
/// Jacobian section (l_i = B_i − A_i, r_i = C_i − B_i, p_i = C_i − O).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegState {
    /// B_i, the knee.
    pub knee: Vec3,
    /// C_i, the platform point.
    pub tip: Vec3,
    /// l_i = B_i − A_i.
    pub l: Vec3,
    /// r_i = C_i − B_i.
    pub r: Vec3,
}

/// w = x'' × y' = (cos yaw sin pitch, sin yaw sin pitch, cos pitch): leg 3's row of A
/// (docs/design.md erratum: wᵀω = cos(pitch) θ̇3). Returns (w, cos pitch) with yaw = θ3 = `yaw`.
#[inline]
pub(crate) fn leg3_row(r: &Rotation, yaw: f64) -> (Vec3, f64) {
    let (sy, cy) = math::sincos(yaw);
    leg3_row_trig(r.matrix(), cy, sy)
}

/// [`leg3_row`] from cos and sin of yaw.
#[inline]
pub(crate) fn leg3_row_trig(m: &Matrix3<f64>, cy: f64, sy: f64) -> (Vec3, f64) {
    let sp = -m[(2, 0)];
    // x'' = (cy cp, sy cp, −sp), so cp = cy R00 + sy R10 keeps its sign beyond |pitch| = π/2.
    let cp = cy * m[(0, 0)] + sy * m[(1, 0)];
    (Vec3::new(cy * sp, sy * sp, cp), cp)
}

/// det A / (p_1 ρ_1 p_2 ρ_2) with A's rows p_1 × r_1, p_2 × r_2, w: in [−1, 1], ±1 when A is
/// isotropic.
#[inline]
pub(crate) fn normalized_det(legs: &[RusLeg; 2], states: &[LegState; 2], w: &Vec3) -> f64 {
    let [l1, l2] = legs;
    let a1 = states[0].tip.cross(&states[0].r);
    let a2 = states[1].tip.cross(&states[1].r);
    a1.dot(&a2.cross(w)) / (l1.platform_radius * l1.rod_length * l2.platform_radius * l2.rod_length)
}

/// cos and sin of the three joints θ1, θ2, θ3 (= yaw).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTrig {
    /// cos θ1, cos θ2, cos θ3.
    pub cos: [f64; 3],
    /// sin θ1, sin θ2, sin θ3.
    pub sin: [f64; 3],
}

impl JointTrig {
    /// The cosines and sines of `theta`.
    ///
    /// ```
    /// let j = vertebra::JointTrig::from_theta([0.0, 0.5, -1.0]);
    /// assert!((j.theta()[1] - 0.5).abs() < 1e-15);
    /// ```
    pub fn from_theta(theta: [f64; 3]) -> Self {
        let sc = theta.map(math::sincos);
        JointTrig {
            cos: sc.map(|x| x.1),
            sin: sc.map(|x| x.0),
        }
    }

    /// The angles, in (−π, π] (fdlibm's atan2, within an ulp of the platform's).
    ///
    /// ```
    /// let j = vertebra::JointTrig { cos: [0.0, -1.0, 1.0], sin: [1.0, 0.0, 0.0] };
    /// assert_eq!(j.theta(), [std::f64::consts::FRAC_PI_2, std::f64::consts::PI, 0.0]);
    /// ```
    #[inline]
    pub fn theta(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| math::atan2(self.sin[i], self.cos[i]))
    }
}
