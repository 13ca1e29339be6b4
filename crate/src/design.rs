//! The geometry of a vertebra: two RUS legs (1 and 2) and the RRR leg 3 whose axes meet at O.
//!
//! docs/design.md, "A design": leg i has its actuated revolute at A_i with unit axis i_i, the crank
//! direction u_i ⊥ i_i at θ_i = 0, crank length L_i, rod length ρ_i, and its rod ends at
//! C_i = R c_i with c_1 = p_1 x_m, c_2 = p_2 y_m (the mobile frame is defined by them, as in the
//! paper's "Kinematics" section).

use crate::closed_form::solve_trig;
use crate::error::VertebraError;
use crate::leg::{leg3_row, normalized_det, LegState, RusLeg};
use crate::math;
use crate::orientation::{Rotation, Vec3, YawPitchRoll};
use crate::preset::Preset;
use std::f64::consts::FRAC_PI_4;

/// The serialisable form of a [`Design`]: what a design file holds. Deserialising a [`Design`]
/// goes through it and validates.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct DesignSpec {
    /// Legs 1 and 2.
    #[cfg_attr(feature = "ts", tsify(type = "[RusLeg, RusLeg]"))]
    pub legs: [RusLeg; 2],
    /// The home orientation (T&T angles are measured from it); yaw = π/4, pitch = roll = 0 when
    /// absent.
    #[cfg_attr(feature = "serde", serde(default = "default_home"))]
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub home: YawPitchRoll,
}

fn default_home() -> YawPitchRoll {
    YawPitchRoll::new(FRAC_PI_4, 0.0, 0.0)
}

/// A validated vertebra geometry with its home pose resolved.
///
/// The home pose is `home` (yaw = π/4, pitch = roll = 0 for the presets) reached in the positive
/// working mode of both legs; its joints, its rotation and the sign of det A there are cached,
/// because the constraints (docs/design.md, "Mechanical constraints") compare against them.
///
/// ```
/// use vertebra::{Design, Preset};
/// let d = Design::preset(Preset::ParallelActuators);
/// let t = d.home_theta();
/// assert!(t[0].abs() < 1e-12 && t[1].abs() < 1e-12);
/// assert!((t[2] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "DesignSpec", into = "DesignSpec"))]
pub struct Design {
    legs: [RusLeg; 2],
    normals: [Vec3; 2],
    home: YawPitchRoll,
    home_rotation: Rotation,
    home_theta: [f64; 3],
    home_det_a_sign: f64,
    knee_cone: [Vec3; 2],
    knee_cone_turn: [f64; 2],
}

impl Design {
    /// One of the paper's designs.
    ///
    /// ```
    /// let d = vertebra::Design::preset(vertebra::Preset::OrthogonalAxes);
    /// assert_eq!(d.legs()[0].pivot, nalgebra::Vector3::zeros());
    /// ```
    pub fn preset(preset: Preset) -> Self {
        // The presets are known to be buildable (tested); fall back never happens.
        Self::new(DesignSpec {
            legs: preset.legs(),
            home: default_home(),
        })
        .unwrap_or_else(|_| unreachable!("preset {preset} is buildable"))
    }

    /// Validates a custom design: finite numbers, unit axes and cranks with u_i ⊥ i_i (within
    /// [`crate::UNIT_TOLERANCE`], then re-normalised), positive lengths, and a home pose that both legs
    /// reach in their positive working mode, off a parallel singularity. Errors name the field,
    /// e.g. `legs[1].crankLength`.
    ///
    /// ```
    /// use vertebra::{Design, DesignSpec, Preset};
    /// let mut spec = Design::preset(Preset::ParallelActuators).spec();
    /// spec.legs[1].crank_length = -1.0;
    /// assert_eq!(Design::new(spec).unwrap_err().field(), "legs[1].crankLength");
    /// ```
    pub fn new(spec: DesignSpec) -> Result<Self, VertebraError> {
        let mut legs = spec.legs;
        for (i, leg) in legs.iter_mut().enumerate() {
            *leg = leg
                .validated()
                .map_err(|e| e.within(&format!("legs[{i}]")))?;
        }
        let home = spec.home.validate().map_err(|e| e.within("home"))?;
        let home_rotation = home.to_rotation();
        let normals = [legs[0].crank_normal(), legs[1].crank_normal()];
        let mut design = Design {
            legs,
            normals,
            home,
            home_rotation,
            home_theta: [0.0, 0.0, home.yaw],
            home_det_a_sign: 1.0,
            knee_cone: [Vec3::new(0.0, 1.0, 0.0); 2],
            knee_cone_turn: [1.0; 2],
        };
        for i in 0..2 {
            let roots = design
                .inverse_leg(i, &home_rotation)
                .filter(|r| (r.plus - r.minus).abs() > 1e-9)
                .ok_or_else(|| VertebraError::Unbuildable {
                    field: format!("legs[{i}]"),
                    reason: "the leg cannot be assembled at the home pose away from a serial \
                             singularity (check lengths and pivot)"
                        .into(),
                })?;
            design.home_theta[i] = roots.minus;
            // The cone at B_i is centred on the rod's home direction, carried by the crank:
            // its coordinates in the crank's frame (l̂_i, i_i × l̂_i, i_i).
            let leg = &design.legs[i];
            let knee = design.knee(i, roots.minus);
            let l_hat = (knee - leg.pivot) / leg.crank_length;
            let rod = (design.platform_point(i, &home_rotation) - knee).normalize();
            design.knee_cone[i] = Vec3::new(
                rod.dot(&l_hat),
                rod.dot(&leg.axis.cross(&l_hat)),
                rod.dot(&leg.axis),
            );
            // Turning the axis by +γ about l̂ moves it, at γ = 0, along
            // d = −c_z (i × l̂) + c_y i. Leg i turns by s_i γ with s_i chosen so that this
            // moves the axis towards the mid-plane x = 0, i.e. against the side of C_i.
            let c = design.knee_cone[i];
            let d = -c.z * leg.axis.cross(&l_hat) + c.y * leg.axis;
            let side = design.platform_point(i, &home_rotation).x;
            design.knee_cone_turn[i] = if d.x * side > 0.0 { -1.0 } else { 1.0 };
        }
        let det = design.normalized_det_a(&home_rotation, design.home_theta);
        if !(det.abs() > 1e-9) {
            return Err(VertebraError::Unbuildable {
                field: "home".into(),
                reason: "the home pose is a parallel singularity (det A = 0)".into(),
            });
        }
        design.home_det_a_sign = det.signum();
        Ok(design)
    }

    /// The serialisable description of this design.
    ///
    /// ```
    /// let d = vertebra::Design::preset(vertebra::Preset::ParallelAxes);
    /// assert_eq!(vertebra::Design::new(d.spec()).unwrap(), d);
    /// ```
    pub fn spec(&self) -> DesignSpec {
        DesignSpec {
            legs: self.legs,
            home: self.home,
        }
    }

    /// Legs 1 and 2 (index 0 and 1).
    ///
    /// ```
    /// assert_eq!(vertebra::Design::default().legs().len(), 2);
    /// ```
    pub fn legs(&self) -> &[RusLeg; 2] {
        &self.legs
    }

    /// The home orientation in leg-3 angles.
    ///
    /// ```
    /// assert_eq!(vertebra::Design::default().home().pitch, 0.0);
    /// ```
    pub fn home(&self) -> YawPitchRoll {
        self.home
    }

    /// The home orientation as a rotation (T&T angles are relative to it).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// assert!((d.home_rotation().angle() - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    /// ```
    pub fn home_rotation(&self) -> Rotation {
        self.home_rotation
    }

    /// The joints at home, positive working mode: (0, 0, π/4) for the presets.
    ///
    /// ```
    /// assert!(vertebra::Design::default().home_theta()[0].abs() < 1e-12);
    /// ```
    pub fn home_theta(&self) -> [f64; 3] {
        self.home_theta
    }

    /// The sign of det A at home (+1 for the presets); the assembly mode compares against it.
    ///
    /// ```
    /// assert_eq!(vertebra::Design::default().home_det_a_sign(), 1.0);
    /// ```
    pub fn home_det_a_sign(&self) -> f64 {
        self.home_det_a_sign
    }

    /// B_i(θ_i), the knee of leg `i` (0 or 1).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// assert!((d.knee(1, 0.0).x + 0.5f64.sqrt()).abs() < 1e-15);
    /// ```
    #[inline]
    pub fn knee(&self, i: usize, theta: f64) -> Vec3 {
        let leg = &self.legs[i];
        let (s, c) = math::sincos(theta);
        leg.pivot + leg.crank_length * (c * leg.crank + s * self.normals[i])
    }

    /// The axis of the joint-limit cone at B_i for crank vector `l` = B_i − A_i (the paper's
    /// Fig. 16): the rod's home direction, carried by the crank. For the parallel-actuators and
    /// parallel-axes designs the rod is ⊥ the crank at home and this is i_i × l̂_i exactly
    /// (docs/design.md); for the orthogonal-axes reconstruction the home rod is at 45° from
    /// i_i × l̂_i, and centring the cone on it keeps home inside the cone.
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// let l = d.knee(0, 0.3) - d.legs()[0].pivot;
    /// let axis = d.knee_cone_axis(0, l);
    /// assert!((axis - d.legs()[0].axis.cross(&l.normalize())).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn knee_cone_axis(&self, i: usize, l: Vec3) -> Vec3 {
        let leg = &self.legs[i];
        let c = self.knee_cone[i];
        let l_hat = l * (1.0 / leg.crank_length);
        c.x * l_hat + c.y * leg.axis.cross(&l_hat) + c.z * leg.axis
    }

    /// s_i = ±1, the sense in which leg `i`'s knee cone turns for a positive
    /// [`crate::Limits::knee_cone_rotation`]: the sense (about l̂_i) that moves the axis towards
    /// the mid-plane x = 0 at home, away from the side of C_i. Opposite for the two legs of the
    /// presets, whose legs mirror each other through x = 0; +1 when the home axis does not
    /// move in x at all (a custom design with no such side).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// assert_eq!((d.knee_cone_turn_sign(0), d.knee_cone_turn_sign(1)), (-1.0, 1.0));
    /// ```
    pub fn knee_cone_turn_sign(&self, i: usize) -> f64 {
        self.knee_cone_turn[i]
    }

    /// The knee cone axis's coefficients in the crank frame (l̂_i, i_i × l̂_i, i_i) after the
    /// rotation `rotation` (γ, [`crate::Limits::knee_cone_rotation`]) about A_iB_i: leg i turns
    /// by s_i γ ([`Design::knee_cone_turn_sign`]), (x, y, z) ↦ (x, y cos − z sin,
    /// y sin + z cos) (the paper's Fig. 16 cone, axis kept ⊥ A_iB_i when it was).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// let c = d.knee_cone_coefficients(0, 0.5);
    /// assert!((c - nalgebra::Vector3::new(0.0, 0.5f64.cos(), -(0.5f64.sin()))).norm() < 1e-15);
    /// ```
    pub fn knee_cone_coefficients(&self, i: usize, rotation: f64) -> Vec3 {
        let c = self.knee_cone[i];
        let (s, co) = math::sincos(self.knee_cone_turn[i] * rotation);
        Vec3::new(c.x, c.y * co - c.z * s, c.y * s + c.z * co)
    }

    /// The knee cone axis of leg `i` for crank vector `l`, from crank-frame coefficients `c`
    /// ([`Design::knee_cone_coefficients`]): c_x l̂ + c_y (i × l̂) + c_z i (Fig. 16).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// let l = d.knee(0, 0.0) - d.legs()[0].pivot;
    /// let axis = d.knee_cone_axis_with(0, l, d.knee_cone_coefficients(0, 0.3));
    /// // Leg 1 (x > 0) turns towards x = 0.
    /// assert!((axis - nalgebra::Vector3::new(-(0.3f64.sin()), 0.0, 0.3f64.cos())).norm() < 1e-12);
    /// ```
    #[inline]
    pub fn knee_cone_axis_with(&self, i: usize, l: Vec3, c: Vec3) -> Vec3 {
        let leg = &self.legs[i];
        let l_hat = l * (1.0 / leg.crank_length);
        c.x * l_hat + c.y * leg.axis.cross(&l_hat) + c.z * leg.axis
    }

    /// v_i = i_i × u_i of leg `i`, cached.
    #[inline]
    pub(crate) fn crank_normal(&self, i: usize) -> Vec3 {
        self.normals[i]
    }

    /// C_i = R c_i with c_1 = p_1 x_m, c_2 = p_2 y_m (the paper's C_1, C_2 in ℜ_fixed).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// let c = d.platform_point(0, &d.home_rotation());
    /// assert!((c - nalgebra::Vector3::new(0.5f64.sqrt(), 0.5f64.sqrt(), 0.0)).norm() < 1e-15);
    /// ```
    #[inline]
    pub fn platform_point(&self, i: usize, r: &Rotation) -> Vec3 {
        let column = r.matrix().column(i);
        self.legs[i].platform_radius * Vec3::new(column[0], column[1], column[2])
    }

    /// B_i and C_i of both legs at orientation `r` with joints `theta` (the paper's Eq. (2)).
    ///
    /// ```
    /// let d = vertebra::Design::default();
    /// let s = d.leg_states(&d.home_rotation(), d.home_theta());
    /// assert!((s[0].r - nalgebra::Vector3::z()).norm() < 1e-12); // rods vertical at home
    /// ```
    #[inline]
    pub fn leg_states(&self, r: &Rotation, theta: [f64; 3]) -> [LegState; 2] {
        let state = |i: usize| {
            let knee = self.knee(i, theta[i]);
            let tip = self.platform_point(i, r);
            LegState {
                knee,
                tip,
                l: knee - self.legs[i].pivot,
                r: tip - knee,
            }
        };
        [state(0), state(1)]
    }

    /// det A / (p_1 ρ_1 p_2 ρ_2) at orientation `r` with joints `theta`: a scale-free
    /// parallel-singularity measure in [−1, 1] (the paper's "Singular configurations").
    pub(crate) fn normalized_det_a(&self, r: &Rotation, theta: [f64; 3]) -> f64 {
        let s = self.leg_states(r, theta);
        let (w, _) = leg3_row(r, theta[2]);
        normalized_det(&self.legs, &s, &w)
    }

    /// The two crank angles of leg `i` that close it for orientation `r`: the inverse kinematics
    /// of one RUS leg, `a cos θ + b sin θ = k` with d = C_i − A_i, a = d·u_i, b = d·v_i,
    /// k = (|d|² + L_i² − ρ_i²)/(2 L_i) (docs/design.md, "Closed forms"; the paper's R = tan(θ_1/2)
    /// quadratic). `minus` is the positive working mode. `None` if the leg cannot reach.
    ///
    /// ```
    /// use vertebra::{Design, YawPitchRoll};
    /// use std::f64::consts::PI;
    /// let d = Design::default();
    /// let r = YawPitchRoll::new(PI / 4.0, PI / 12.0, PI / 12.0).to_rotation();
    /// let roots = d.inverse_leg(0, &r).unwrap();
    /// assert!((roots.minus + 0.373828).abs() < 1e-6 && (roots.plus - 2.026265).abs() < 1e-6);
    /// ```
    #[inline]
    pub fn inverse_leg(&self, i: usize, r: &Rotation) -> Option<crate::closed_form::Roots> {
        let leg = &self.legs[i];
        let d = self.platform_point(i, r) - leg.pivot;
        let l = leg.crank_length;
        let k = (d.norm_squared() + l * l - leg.rod_length * leg.rod_length) / (2.0 * l);
        solve_trig(d.dot(&leg.crank), d.dot(&self.normals[i]), k)
    }
}

impl Default for Design {
    /// The parallel-actuators design, the one the paper analyses.
    fn default() -> Self {
        Design::preset(Preset::ParallelActuators)
    }
}

impl TryFrom<DesignSpec> for Design {
    type Error = VertebraError;
    fn try_from(spec: DesignSpec) -> Result<Self, Self::Error> {
        Design::new(spec)
    }
}

impl From<Design> for DesignSpec {
    fn from(d: Design) -> Self {
        d.spec()
    }
}
