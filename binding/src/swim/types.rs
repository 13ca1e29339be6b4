//! The JS-side shapes of the eel: gait, body and options in (every field optional, defaults from
//! the core), the report, the series and the frame out (bulk data as typed arrays).

use crate::core_error;
use crate::types::{self, Fields};
use js_sys::{Float64Array, Uint16Array, Uint8Array};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use vertebra::swim as core;
use wasm_bindgen::JsError;

/// Which way the bending wave runs: `"forward"` head to tail, `"backward"` tail to head.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "kebab-case")]
#[allow(missing_docs)]
pub enum SwimDirection {
    Forward,
    Backward,
}

/// The anguilliform gait; a missing field takes its default (`defaultGait()`). Joint k at arc
/// length s bends by eel yaw `A(s) sin(2π(f t − σ s/λ))`, A(s) = tailAmplitude·e^(growth(s−1)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Gait {
    /// Tail-beat frequency f, Hz, in [0, 1000] (eels cruise at about 1 Hz).
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub frequency: Option<f64>,
    /// Wavelength λ of the bending wave, body lengths, in [0.001, 1000].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub wavelength: Option<f64>,
    /// Eel-yaw amplitude of the last vertebra's bend, radians, in [-π, π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub tail_amplitude: Option<f64>,
    /// Exponential growth of the amplitude toward the tail, in [0, 100] (0: uniform).
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub envelope_growth: Option<f64>,
    /// Forward or backward swimming.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub direction: Option<SwimDirection>,
    /// Constant pitch bend of every vertebra (diving), radians, in [-π, π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub dive_pitch: Option<f64>,
    /// Add the roll −yaw·pitch/2 that cancels the torsion of yaw-then-pitch bending.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub roll_compensation: Option<bool>,
}

/// The body; a missing field takes its default (`defaultBody()`: the prototype's 10 vertebrae,
/// 1500 mm overall). Metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Body {
    /// Number of vertebrae, a whole number from 1 to 1000.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub vertebrae: Option<f64>,
    /// Distance between successive wrist centres, in [1e-6, 1000].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub spacing: Option<f64>,
    /// From the snout to the first wrist centre, in [1e-6, 1000].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub head_length: Option<f64>,
    /// From the last wrist centre to the tail tip, in [1e-6, 1000].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub tail_length: Option<f64>,
}

/// How long and how finely `swim` samples; missing fields take the defaults (1 s at 50 Hz).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct SwimOptions {
    /// Seconds simulated, from t = 0, in (0, ∞); at most 10⁶ samples (duration × rate) and
    /// 200 000 vertebra samples (× vertebrae) in all.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub duration: Option<f64>,
    /// Samples per second, in (0, ∞) (see `duration` for the bound on their number).
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub rate: Option<f64>,
    /// Work budget (pose checks plus output numbers), in [1, 1e12]; default 1e8.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "types::present")]
    pub max_work: Option<f64>,
}

impl Fields for Gait {
    const FIELDS: &'static [&'static str] = &[
        "frequency",
        "wavelength",
        "tailAmplitude",
        "envelopeGrowth",
        "direction",
        "divePitch",
        "rollCompensation",
    ];
}
impl Fields for Body {
    const FIELDS: &'static [&'static str] = &["vertebrae", "spacing", "headLength", "tailLength"];
}
impl Fields for SwimOptions {
    const FIELDS: &'static [&'static str] = &["duration", "rate", "maxWork"];
}

impl From<core::Gait> for Gait {
    fn from(g: core::Gait) -> Self {
        Gait {
            frequency: Some(g.frequency),
            wavelength: Some(g.wavelength),
            tail_amplitude: Some(g.tail_amplitude),
            envelope_growth: Some(g.envelope_growth),
            direction: Some(match g.direction {
                core::SwimDirection::Forward => SwimDirection::Forward,
                core::SwimDirection::Backward => SwimDirection::Backward,
            }),
            dive_pitch: Some(g.dive_pitch),
            roll_compensation: Some(g.roll_compensation),
        }
    }
}

impl From<Gait> for core::Gait {
    fn from(g: Gait) -> Self {
        let d = core::Gait::default();
        core::Gait {
            frequency: g.frequency.unwrap_or(d.frequency),
            wavelength: g.wavelength.unwrap_or(d.wavelength),
            tail_amplitude: g.tail_amplitude.unwrap_or(d.tail_amplitude),
            envelope_growth: g.envelope_growth.unwrap_or(d.envelope_growth),
            direction: g.direction.map_or(d.direction, |s| match s {
                SwimDirection::Forward => core::SwimDirection::Forward,
                SwimDirection::Backward => core::SwimDirection::Backward,
            }),
            dive_pitch: g.dive_pitch.unwrap_or(d.dive_pitch),
            roll_compensation: g.roll_compensation.unwrap_or(d.roll_compensation),
        }
    }
}

impl From<core::Body> for Body {
    fn from(b: core::Body) -> Self {
        Body {
            vertebrae: Some(b.vertebrae as f64),
            spacing: Some(b.spacing),
            head_length: Some(b.head_length),
            tail_length: Some(b.tail_length),
        }
    }
}

impl Body {
    /// The core body, validated; errors name `body.<field>`.
    pub(super) fn to_core(self) -> Result<core::Body, JsError> {
        let d = core::Body::default();
        let vertebrae = match self.vertebrae {
            None => d.vertebrae,
            Some(x) if x.fract() == 0.0 && (1.0..=1000.0).contains(&x) => x as usize,
            Some(x) => {
                return Err(JsError::new(&format!(
                    "body.vertebrae: must be a whole number between 1 and 1000, got {x}"
                )))
            }
        };
        core::Body {
            vertebrae,
            spacing: self.spacing.unwrap_or(d.spacing),
            head_length: self.head_length.unwrap_or(d.head_length),
            tail_length: self.tail_length.unwrap_or(d.tail_length),
        }
        .validate()
        .map_err(|e| core_error(e, "body"))
    }
}

#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct VertebraReport {
    /// 0 for the vertebra next to the head.
    pub index: usize,
    /// Arc length from the snout, body lengths.
    pub position: f64,
    /// Some sample is invalid.
    pub leaves_workspace: bool,
    /// [start, end] sample times (s) of each run of invalid samples.
    #[tsify(type = "[number, number][]")]
    pub invalid_intervals: Vec<[f64; 2]>,
    /// Fraction of the samples that are invalid.
    pub invalid_fraction: f64,
    /// Least signed distance to the boundary, radians (negative: how far out it went).
    pub worst_distance: Option<f64>,
    /// Every constraint broken at some sample.
    #[tsify(type = "ConstraintName[]")]
    pub broken: vertebra::Violations,
    /// [min, max] of θ1, θ2, θ3 over the samples where the legs reach.
    #[tsify(type = "[[number, number], [number, number], [number, number]] | null")]
    pub joint_ranges: Option<[[f64; 2]; 3]>,
}

/// The first pose of the paper's envelope grid that is invalid.
#[derive(Clone, Debug, Serialize, Tsify)]
pub struct EnvelopeFailure {
    /// Eel yaw, pitch, roll of the pose, radians.
    #[tsify(type = "Vec3")]
    pub bend: [f64; 3],
    /// What it breaks.
    #[tsify(type = "ConstraintName[]")]
    pub violations: vertebra::Violations,
}

/// Whether the paper's ±30° yaw / ±15° pitch / ±4° roll box fits (a 13 × 7 × 5 grid).
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct EnvelopeReport {
    /// Half-widths: eel yaw, pitch, roll, radians.
    #[tsify(type = "Vec3")]
    pub half_widths: [f64; 3],
    /// Every grid pose is valid.
    pub fits: bool,
    /// Fraction of the grid poses that are valid.
    pub valid_fraction: f64,
    /// The first invalid grid pose.
    pub first_invalid: Option<EnvelopeFailure>,
    /// The largest fraction of the envelope that fits, in [0, 1].
    pub scale: f64,
    /// The first invalid grid pose just past `scale`: the binding constraint.
    pub binding: Option<EnvelopeFailure>,
    /// The eel yaw allowed on each side (pitch = roll = 0), radians: [negative, positive].
    #[tsify(type = "[number, number]")]
    pub yaw_range: [f64; 2],
    /// What stops the eel yaw on each side, null when it reaches ±π/2.
    #[tsify(type = "[ConstraintName | null, ConstraintName | null]")]
    pub yaw_bound_by: [Option<vertebra::Constraint>; 2],
}

/// The feasibility of a gait on a design.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct FeasibilityReport {
    /// No vertebra leaves its workspace.
    pub feasible: bool,
    /// Per vertebra, head first.
    pub vertebrae: Vec<VertebraReport>,
    /// Largest tail amplitude (radians, to 0.01°, ≤ π/2) keeping every vertebra valid over a
    /// cycle; null when even zero amplitude is infeasible.
    pub max_tail_amplitude: Option<f64>,
    /// The paper's envelope.
    pub paper_envelope: EnvelopeReport,
}

impl From<&core::FeasibilityReport> for FeasibilityReport {
    fn from(r: &core::FeasibilityReport) -> Self {
        let e = &r.paper_envelope;
        FeasibilityReport {
            feasible: r.feasible,
            vertebrae: r
                .vertebrae
                .iter()
                .map(|v| VertebraReport {
                    index: v.index,
                    position: v.position,
                    leaves_workspace: v.leaves_workspace,
                    invalid_intervals: v.invalid_intervals.clone(),
                    invalid_fraction: v.invalid_fraction,
                    worst_distance: v.worst_distance,
                    broken: v.broken,
                    joint_ranges: v.joint_ranges,
                })
                .collect(),
            max_tail_amplitude: r.max_tail_amplitude,
            paper_envelope: EnvelopeReport {
                half_widths: e.half_widths,
                fits: e.fits,
                valid_fraction: e.valid_fraction,
                first_invalid: e.first_invalid.map(|(bend, v)| EnvelopeFailure {
                    bend,
                    violations: v,
                }),
                scale: e.scale,
                binding: e.binding.map(|(bend, v)| EnvelopeFailure {
                    bend,
                    violations: v,
                }),
                yaw_range: e.yaw_range,
                yaw_bound_by: e.yaw_bound_by,
            },
        }
    }
}

/// A simulated swim: `n` vertebrae at every sample time.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SwimData {
    /// Number of vertebrae n.
    pub vertebrae: usize,
    /// The sample times, seconds.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub times: Float64Array,
    /// Eel yaw of each bend (about x), [time × vertebra].
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub eel_yaw: Float64Array,
    /// Eel pitch (about y), [time × vertebra].
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub eel_pitch: Float64Array,
    /// Eel roll (torsion about z), [time × vertebra].
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub eel_roll: Float64Array,
    /// θ1, θ2, θ3 in the home working mode, [time × vertebra × 3], NaN where a leg cannot reach.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub theta: Float64Array,
    /// θ̇ = J⁻¹ω, rad/s, [time × vertebra × 3], NaN where unreachable or serially singular.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub theta_dot: Float64Array,
    /// 1 where no constraint is broken, [time × vertebra].
    #[tsify(type = "Uint8Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub valid: Uint8Array,
    /// Broken constraints as bits (bit c is `constraintNames()[c]`), [time × vertebra].
    #[tsify(type = "Uint16Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub violations: Uint16Array,
    /// Signed distance to the workspace boundary along the T&T ray, radians, NaN for none.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub boundary_distance: Float64Array,
    /// Which vertebrae leave their workspace, the largest feasible amplitude, the envelope.
    pub report: FeasibilityReport,
}

#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SwimFrame {
    /// Number of vertebrae n.
    pub vertebrae: usize,
    /// The time, seconds.
    pub t: f64,
    /// Eel yaw, pitch, roll of each wrist's bend, n × 3.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub bends: Float64Array,
    /// Wrist centre O_k in the world, metres, n × 3.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub positions: Float64Array,
    /// World orientation of the segment after wrist k (its platform side), row-major, n × 9.
    /// Wrist k's base sits on segment k − 1 (the head, the world frame, for k = 0).
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub rotations: Float64Array,
    /// 1 where the vertebra is inside its workspace, n.
    #[tsify(type = "Uint8Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub valid: Uint8Array,
    /// Broken constraints as bits (bit c is `constraintNames()[c]`), n.
    #[tsify(type = "Uint16Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub violations: Uint16Array,
    /// θ1, θ2, θ3 in the home working mode, n × 3, NaN where a leg cannot reach.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub theta: Float64Array,
    /// θ̇, rad/s, n × 3, NaN where unreachable or serially singular.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub theta_dot: Float64Array,
    /// Azimuth, tilt, torsion of each vertebra's orientation relative to home, n × 3.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub tilt_torsion: Float64Array,
    /// Knees B_1, B_2 in the vertebra's fixed frame, n × 6, NaN where the legs cannot reach.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub knees: Float64Array,
    /// Rod ends C_1, C_2 in the vertebra's fixed frame, n × 6.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub tips: Float64Array,
    /// The vertebra's fixed_from_mobile (home orientation times the bend), row-major, n × 9.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub fixed_from_mobile: Float64Array,
}
