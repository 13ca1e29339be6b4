//! The mechanical limits of the paper's "Mechanical constraints" section (Figs. 15–17), with the
//! numbers the paper leaves unpublished chosen here and documented.

use crate::error::{finite, VertebraError};
use crate::math;

/// The limits a pose is checked against ([`crate::check_pose`]). Lengths are in the design's
/// unit (the presets are unit mechanisms: ρ_i = p_i = 1).
///
/// Defaults, chosen because the paper gives no numbers (docs/design.md): a 45° cone (a common range
/// for a ball joint), 0.2 of crank drop below the actuator axis (θ_i ≥ −16.4° on the
/// parallel-actuators design, near the paper's −17°), rods kept 0.1 apart (10 mm on a 100 mm
/// vertebra), a singularity margin of 0.05, and knee cones not turned (γ = 0).
///
/// ```
/// use vertebra::Limits;
/// let l = Limits::default();
/// assert_eq!(l.cone_limit_deg(), 45.0);
/// assert!(l.validate().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Limits {
    /// Half-angle of the joint-limit cones at B_i and C_i (the paper's "Lima"), radians, in
    /// (0, π].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub cone_limit: f64,
    /// How far B_i may go below A_i: L_i sin θ_i ≥ −base_clearance (the paper's
    /// sin(θ_i) L_i > lim d, Fig. 17). May be negative to keep the knee above the axis.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub base_clearance: f64,
    /// Least distance between the rods B_1C_1 and B_2C_2, in [0, ∞).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub rod_clearance: f64,
    /// Distance kept from singularities, in [0, 1): det A / (p_1 ρ_1 p_2 ρ_2) must keep the
    /// home sign above it, and cos(pitch) must stay above it (leg 3).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub singularity_margin: f64,
    /// Rotation γ of the joint-limit cone's axis at B_i about the crank A_iB_i, radians, in
    /// [−π, π] (0: the rod's home direction, today's axis; the paper's Fig. 16 says only that
    /// the axis is ⊥ A_iB_i). Positive turns each cone **towards the mid-plane x = 0** (the
    /// other leg): leg i turns by s_i γ about l̂_i, with s_i = ±1 fixed per leg at home
    /// ([`crate::Design::knee_cone_turn_sign`]) so legs 1 and 2 stay mirror images for the
    /// symmetric presets. In the crank frame (l̂, i × l̂, i) the axis's coefficients (x, y, z)
    /// become (x, y cos s_iγ − z sin s_iγ, y sin s_iγ + z cos s_iγ).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub knee_cone_rotation: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            cone_limit: 45f64.to_radians(),
            base_clearance: 0.2,
            rod_clearance: 0.1,
            singularity_margin: 0.05,
            knee_cone_rotation: 0.0,
        }
    }
}

impl Limits {
    /// Limits refitted so that the parallel-actuators workspace (the paper's last section)
    /// reproduces the three actuated ranges the paper quotes for its prototype, whose limits
    /// it does not publish (docs/prototype.md): one cone half-angle ("Lima") of 37.3° at B_i
    /// and C_i, the cone at B_i turned by γ = 14.3° about A_iB_i towards the mid-plane x = 0
    /// (its axis still ⊥ A_iB_i, as Fig. 16 has it), knee clearance L sin 17° =
    /// (√2/2) sin 17° ≈ 0.2067 (θ_i ≥ −17° exactly, Fig. 17), rods 0.1 apart, margin 0.05.
    ///
    /// The paper's θ3 is measured from home (yaw − π/4). Found by `cargo run --release -p
    /// vertebra --example fit_prototype`: a grid over the cone (30°–46°) and γ (−10°–30°),
    /// then a coordinate search minimising the largest of the six actuated residuals with
    /// torsion slices every 0.1° (best: 37.125°, 13.969°, residual 0.06°); rounded to
    /// (37.3°, 14.3°), which keeps 0.2° of torsion between the workspace's top and the 35°
    /// slice so the default 1° slicing cannot lose it. At the CLI's default resolution (1°,
    /// 360 rays, 0.01°), and with 0.1° slices:
    ///
    /// | range | paper | these limits (1° / 0.1° slices) | residual |
    /// |---|---|---|---|
    /// | θ1, θ2 | [−17°, 38°] | [−17.00°, 38.01°] / [−17.00°, 38.04°] | +0.01° / +0.04° |
    /// | θ3 − π/4 | [−35°, 35°] | [−35.06°, 35.00°] / [−35.25°, 35.20°] | −0.06°, 0.00° / −0.25°, +0.20° |
    /// | torsion | [−18°, 18°] | [−35°, 35°] / [−35.2°, 35.2°] | 17° too wide: the stated discrepancy |
    ///
    /// Torsion cannot match at the same time: |θ3 − ψ| ≤ atan(1/√cos t) − atan(√cos t) at
    /// every pose (docs/prototype.md), so with θ1, θ2 ∈ [−17°, 38°] a torsion within ±18°
    /// leaves θ3 under 24°. Two parameters fitted to two numbers: consistency, not
    /// confirmation of the paper's real limits.
    ///
    /// ```
    /// use vertebra::{Design, Limits};
    /// use vertebra::workspace::{compute_workspace, WorkspaceOptions};
    /// let l = Limits::paper_prototype();
    /// assert!((l.cone_limit_deg() - 37.3).abs() < 1e-12 && (l.knee_cone_rotation_deg() - 14.3).abs() < 1e-12);
    /// let o = WorkspaceOptions { rays: 36, ..Default::default() };
    /// let w = compute_workspace(&Design::default(), &l, &o).unwrap();
    /// let [t1, _, t3] = w.joint_ranges_from_home.unwrap();
    /// assert!((t1[0].to_degrees() + 17.0).abs() < 0.05 && (t1[1].to_degrees() - 38.0).abs() < 0.5);
    /// assert!((t3[1].to_degrees() - 35.0).abs() < 0.5 && (t3[0].to_degrees() + 35.0).abs() < 0.5);
    /// ```
    pub fn paper_prototype() -> Self {
        Limits {
            cone_limit: 37.3f64.to_radians(),
            base_clearance: std::f64::consts::FRAC_1_SQRT_2 * math::sin(17f64.to_radians()),
            rod_clearance: 0.1,
            singularity_margin: 0.05,
            knee_cone_rotation: 14.3f64.to_radians(),
        }
    }

    /// The knee-cone rotation γ in degrees.
    ///
    /// ```
    /// assert_eq!(vertebra::Limits::default().knee_cone_rotation_deg(), 0.0);
    /// ```
    pub fn knee_cone_rotation_deg(&self) -> f64 {
        self.knee_cone_rotation.to_degrees()
    }

    /// The cone half-angle in degrees.
    ///
    /// ```
    /// assert_eq!(vertebra::Limits::default().cone_limit_deg(), 45.0);
    /// ```
    pub fn cone_limit_deg(&self) -> f64 {
        self.cone_limit.to_degrees()
    }

    /// Rejects a limit set that cannot be used, naming the field: non-finite values, a cone
    /// outside (0, π], a negative rod clearance, a margin outside [0, 1).
    ///
    /// ```
    /// let l = vertebra::Limits { rod_clearance: -0.1, ..Default::default() };
    /// assert_eq!(l.validate().unwrap_err().field(), "rodClearance");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        let range = crate::error::in_range;
        let c = finite("coneLimit", self.cone_limit)?;
        range(
            "coneLimit",
            c > 0.0 && c <= std::f64::consts::PI,
            "in (0, π]",
            c,
        )?;
        finite("baseClearance", self.base_clearance)?;
        let r = finite("rodClearance", self.rod_clearance)?;
        range("rodClearance", r >= 0.0, "non-negative", r)?;
        let m = finite("singularityMargin", self.singularity_margin)?;
        range("singularityMargin", (0.0..1.0).contains(&m), "in [0, 1)", m)?;
        let g = finite("kneeConeRotation", self.knee_cone_rotation)?;
        range(
            "kneeConeRotation",
            g.abs() <= std::f64::consts::PI,
            "in [−π, π]",
            g,
        )?;
        Ok(self)
    }
}
