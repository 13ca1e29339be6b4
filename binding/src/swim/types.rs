//! The eel's typed-array outputs: the series of a swim and one frame (the gait, the body, the
//! options and the report are the core's own types).

use crate::types::{Float64Array, Uint16Array, Uint8Array};
use serde::Serialize;
use tsify::Tsify;

/// A simulated swim: `n` vertebrae at every sample time.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SwimData {
    /// Number of vertebrae n.
    pub vertebrae: usize,
    /// The sample times, seconds.
    pub times: Float64Array,
    /// Eel yaw of each bend (about x), [time × vertebra].
    pub eel_yaw: Float64Array,
    /// Eel pitch (about y), [time × vertebra].
    pub eel_pitch: Float64Array,
    /// Eel roll (torsion about z), [time × vertebra].
    pub eel_roll: Float64Array,
    /// θ1, θ2, θ3 in the home working mode, [time × vertebra × 3], NaN where a leg cannot reach.
    pub theta: Float64Array,
    /// θ̇ = J⁻¹ω, rad/s, [time × vertebra × 3], NaN where unreachable or serially singular.
    pub theta_dot: Float64Array,
    /// 1 where no constraint is broken, [time × vertebra].
    pub valid: Uint8Array,
    /// Broken constraints as bits (bit c is `constraintNames()[c]`), [time × vertebra].
    pub violations: Uint16Array,
    /// Signed distance to the workspace boundary along the T&T ray, radians, NaN for none.
    pub boundary_distance: Float64Array,
    /// Which vertebrae leave their workspace, the largest feasible amplitude, the envelope.
    pub report: vertebra::swim::FeasibilityReport,
}

/// The eel at one instant: per vertebra, n of them, what drawing it needs.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SwimFrame {
    /// Number of vertebrae n.
    pub vertebrae: usize,
    /// The time, seconds.
    pub t: f64,
    /// Eel yaw, pitch, roll of each wrist's bend, n × 3.
    pub bends: Float64Array,
    /// Wrist centre O_k in the world, metres, n × 3.
    pub positions: Float64Array,
    /// World orientation of the segment after wrist k (its platform side), row-major, n × 9.
    /// Wrist k's base sits on segment k − 1 (the head, the world frame, for k = 0).
    pub rotations: Float64Array,
    /// 1 where the vertebra is inside its workspace, n.
    pub valid: Uint8Array,
    /// Broken constraints as bits (bit c is `constraintNames()[c]`), n.
    pub violations: Uint16Array,
    /// θ1, θ2, θ3 in the home working mode, n × 3, NaN where a leg cannot reach.
    pub theta: Float64Array,
    /// θ̇, rad/s, n × 3, NaN where unreachable or serially singular.
    pub theta_dot: Float64Array,
    /// Azimuth, tilt, torsion of each vertebra's orientation relative to home, n × 3.
    pub tilt_torsion: Float64Array,
    /// Knees B_1, B_2 in the vertebra's fixed frame, n × 6, NaN where the legs cannot reach.
    pub knees: Float64Array,
    /// Rod ends C_1, C_2 in the vertebra's fixed frame, n × 6.
    pub tips: Float64Array,
    /// The vertebra's fixed_from_mobile (home orientation times the bend), row-major, n × 9.
    pub fixed_from_mobile: Float64Array,
}
