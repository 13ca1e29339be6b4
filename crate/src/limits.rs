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
