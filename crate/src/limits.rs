//! The mechanical limits of the paper's "Mechanical constraints" section (Figs. 15–17), with the
//! numbers the paper leaves unpublished chosen here and documented.

use crate::error::{finite, VertebraError};
use serde::{Deserialize, Serialize};

/// The limits a pose is checked against ([`crate::check_pose`]). Lengths are in the design's
/// unit (the presets are unit mechanisms: ρ_i = p_i = 1).
///
/// Defaults, chosen because the paper gives no numbers (DESIGN.md): a 45° cone (a common range
/// for a ball joint), 0.2 of crank drop below the actuator axis (θ_i ≥ −16.4° on the
/// parallel-actuators design, near the paper's −17°), rods kept 0.1 apart (10 mm on a 100 mm
/// vertebra), and a singularity margin of 0.05.
///
/// ```
/// use vertebra::Limits;
/// let l = Limits::default();
/// assert_eq!(l.cone_limit_deg(), 45.0);
/// assert!(l.validate().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields, default)]
pub struct Limits {
    /// Half-angle of the joint-limit cones at B_i and C_i (the paper's "Lima"), radians, in
    /// (0, π].
    pub cone_limit: f64,
    /// How far B_i may go below A_i: L_i sin θ_i ≥ −base_clearance (the paper's
    /// sin(θ_i) L_i > lim d, Fig. 17). May be negative to keep the knee above the axis.
    pub base_clearance: f64,
    /// Least distance between the rods B_1C_1 and B_2C_2, ≥ 0.
    pub rod_clearance: f64,
    /// Distance kept from singularities, in [0, 1): det A / (p_1 ρ_1 p_2 ρ_2) must keep the
    /// home sign above it, and cos(pitch) must stay above it (leg 3).
    pub singularity_margin: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            cone_limit: 45f64.to_radians(),
            base_clearance: 0.2,
            rod_clearance: 0.1,
            singularity_margin: 0.05,
        }
    }
}

impl Limits {
    /// Limits chosen so that the parallel-actuators workspace (the paper's last section) comes
    /// as close as it can to the ranges the paper quotes for its prototype, whose limits it
    /// does not publish: base clearance L sin 17° = (√2/2) sin 17° ≈ 0.2067 (θ_i ≥ −17°
    /// exactly, Fig. 17), a 35° cone, rods 0.1 apart, margin 0.05.
    ///
    /// The paper's θ3 is measured from home (yaw − π/4): its range is centred on 0 and home is
    /// yaw = π/4. Found by a grid search over the cone (20°–45°), the rod clearance (0–1.4) and
    /// the margin (0.05–1) at 0.5° torsion steps; the cone fixes θ_max, θ3 and torsion together
    /// and the other two barely bind. At the paper's resolution (1°, 360 rays, 0.01°):
    ///
    /// | range | paper | these limits | residual |
    /// |---|---|---|---|
    /// | θ1, θ2 | [−17°, 38°] | [−17.00°, 38.13°] | +0.13° |
    /// | θ3 − π/4 | [−35°, 35°] | [−30.44°, 30.18°] | 4.6°, 4.8° short |
    /// | torsion | [−18°, 18°] | [−30°, 30°] | 12° too wide |
    ///
    /// No cone matches all three: in this model the torsion range and the θ3 range grow
    /// together (θ3 ≈ torsion plus a few degrees at large tilt), so the paper's wide θ3 with a
    /// narrow torsion cannot both hold: a 20° cone gives the paper's ±18° of torsion but
    /// θ1 ≤ 21.9° and θ3 within ±18.1°. We match the actuated ranges θ1, θ2 instead. (The
    /// least-squares cone over all eight bounds, 32.5°, is hardly better: residuals −2.6°,
    /// −7°, +10°.)
    ///
    /// ```
    /// use vertebra::{compute_workspace, Design, Limits, WorkspaceOptions};
    /// let l = Limits::paper_prototype();
    /// assert!((l.cone_limit_deg() - 35.0).abs() < 1e-12);
    /// let o = WorkspaceOptions { rays: 36, torsion_step: 2f64.to_radians(), ..Default::default() };
    /// let w = compute_workspace(&Design::default(), &l, &o).unwrap();
    /// let [t1, _, t3] = w.joint_ranges_from_home.unwrap();
    /// assert!((t1[0].to_degrees() + 17.0).abs() < 0.05 && (t1[1].to_degrees() - 38.0).abs() < 0.5);
    /// assert!(t3[1].to_degrees() > 29.0 && t3[1].to_degrees() < 31.0);
    /// ```
    pub fn paper_prototype() -> Self {
        Limits {
            cone_limit: 35f64.to_radians(),
            base_clearance: std::f64::consts::FRAC_1_SQRT_2 * 17f64.to_radians().sin(),
            rod_clearance: 0.1,
            singularity_margin: 0.05,
        }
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
        let range = |field: &str, ok: bool, expected: &'static str, got: f64| {
            if ok {
                Ok(())
            } else {
                Err(VertebraError::OutOfRange {
                    field: field.into(),
                    expected,
                    got,
                })
            }
        };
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
        Ok(self)
    }
}
