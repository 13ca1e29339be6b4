//! The free functions: the ones without a design (presets, defaults, names, conversions that do
//! not depend on it) and, for callers that hold a `DesignSpec` object, one-liners over the
//! `Design` handle ([`super::handle`]), which re-validate the spec on every call.

use super::handle::DesignHandle;
use super::types::Quaternion;
use super::{parse, to_js};
use vertebra::from_quaternion;
use vertebra::{Constraint, Design, Preset, YawPitchRoll};
use wasm_bindgen::prelude::*;

/// The names of the paper's designs, in the paper's order.
#[wasm_bindgen(js_name = presetNames, unchecked_return_type = "PresetName[]")]
pub fn preset_names() -> Vec<String> {
    Preset::ALL.iter().map(|p| p.name().to_string()).collect()
}

/// The spec of a preset design, `name` one of `presetNames()`.
#[wasm_bindgen(js_name = presetDesign, unchecked_return_type = "DesignSpec")]
pub fn preset_design(
    #[wasm_bindgen(unchecked_param_type = "PresetName")] name: JsValue,
) -> Result<JsValue, JsError> {
    let p: Preset = parse(&name, "name")?;
    to_js(&Design::preset(p).spec())
}

/// The default mechanical limits (45° cones, 0.2 base clearance, 0.1 rod clearance, 0.05
/// singularity margin, knee cones not turned).
#[wasm_bindgen(js_name = defaultLimits, unchecked_return_type = "Limits")]
pub fn default_limits() -> Result<JsValue, JsError> {
    to_js(&vertebra::Limits::default())
}

/// The limits that reproduce the paper's prototype ranges (θ1, θ2 ∈ [−17°, 38°],
/// θ3 − home ∈ [−35°, 35°]: 37.3° cones, knee cones turned 14.3° towards x = 0; see
/// `Limits::paper_prototype` in the core and docs/prototype.md).
#[wasm_bindgen(js_name = paperPrototypeLimits, unchecked_return_type = "Limits")]
pub fn paper_prototype_limits() -> Result<JsValue, JsError> {
    to_js(&vertebra::Limits::paper_prototype())
}

/// Validated limits with every field filled in (a missing field takes its default); throws an
/// `Error` naming the field when one is out of its range (`limits.coneLimit: …`).
#[wasm_bindgen(js_name = validateLimits, unchecked_return_type = "Limits")]
pub fn validate_limits(
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&super::limits(&limits)?)
}

/// The constraint names; the index of a name is the code used in typed arrays
/// (`Constraint::code`).
#[wasm_bindgen(js_name = constraintNames, unchecked_return_type = "ConstraintName[]")]
pub fn constraint_names() -> Vec<String> {
    Constraint::ALL
        .iter()
        .map(|c| c.name().to_string())
        .collect()
}

/// A validated, normalised copy of a design (unit axes re-normalised, `home` filled in); throws
/// an `Error` naming the field when the design is not usable.
#[wasm_bindgen(js_name = validateDesign, unchecked_return_type = "DesignSpec")]
pub fn validate_design(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.spec()
}

/// The home orientation of a design.
#[wasm_bindgen(js_name = homeOrientation, unchecked_return_type = "YawPitchRoll")]
pub fn home_orientation(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.home_orientation()
}

/// Leg-3 angles to tilt-and-torsion relative to the design's home (the paper's Fig. 3).
#[wasm_bindgen(js_name = yprToTiltTorsion, unchecked_return_type = "TiltTorsion")]
pub fn ypr_to_tilt_torsion(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.ypr_to_tilt_torsion(ypr)
}

/// Tilt-and-torsion relative to the design's home to leg-3 angles.
#[wasm_bindgen(js_name = tiltTorsionToYpr, unchecked_return_type = "YawPitchRoll")]
pub fn tilt_torsion_to_ypr(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TiltTorsion")] tt: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.tilt_torsion_to_ypr(tt)
}

/// The unit quaternion of leg-3 angles.
#[wasm_bindgen(js_name = yprToQuaternion, unchecked_return_type = "Quaternion")]
pub fn ypr_to_quaternion(
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&Quaternion::of(&super::ypr(&ypr, "ypr")?.to_rotation()))
}

/// The leg-3 angles of a quaternion (normalised first; a zero quaternion throws).
#[wasm_bindgen(js_name = quaternionToYpr, unchecked_return_type = "YawPitchRoll")]
pub fn quaternion_to_ypr(
    #[wasm_bindgen(unchecked_param_type = "Quaternion")] q: JsValue,
) -> Result<JsValue, JsError> {
    let q: Quaternion = parse(&q, "q")?;
    let r = from_quaternion([q.w, q.x, q.y, q.z]).map_err(|e| {
        // The core names `quaternion[k]`; the JS object has w, x, y, z.
        let field = match e.field() {
            "quaternion[0]" => "q.w",
            "quaternion[1]" => "q.x",
            "quaternion[2]" => "q.y",
            "quaternion[3]" => "q.z",
            _ => "q",
        };
        JsError::new(&e.with_field(field).to_string())
    })?;
    to_js(&YawPitchRoll::from_rotation(&r))
}

/// Every real inverse solution of an orientation (up to 4; the paper's Fig. 14), home working
/// mode first, each checked against the limits. Empty when unreachable.
#[wasm_bindgen(js_name = inverseKinematics, unchecked_return_type = "InverseSolution[]")]
pub fn inverse_kinematics(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.inverse_kinematics(limits, ypr)
}

/// Every real direct solution of joint angles (up to 4; the paper's Fig. 13), valid home
/// assembly mode first.
#[wasm_bindgen(js_name = directKinematics, unchecked_return_type = "DirectSolution[]")]
pub fn direct_kinematics(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.direct_kinematics(limits, theta)
}

/// A, B, J⁻¹ = B⁻¹A, their determinants and condition numbers, and the singularity the pose is
/// at or near (within `limits.singularityMargin`) (the paper's Eqs. (7)–(9)).
#[wasm_bindgen(unchecked_return_type = "Jacobians")]
pub fn jacobians(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.jacobians(limits, ypr, theta)
}

/// Every constraint the pose (orientation with joints) breaks.
#[wasm_bindgen(js_name = checkPose, unchecked_return_type = "PoseCheck")]
pub fn check_pose(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.check_pose(limits, ypr, theta)
}

/// The points and axes a renderer draws for one pose (A_i, axes, B_i, C_i, leg-3 axes, cone
/// axes, platform normal, rotation), fixed frame, O at the origin.
#[wasm_bindgen(js_name = poseGeometry, unchecked_return_type = "PoseGeometry")]
pub fn pose_geometry(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.pose_geometry(ypr, theta)
}

/// The size of the module's linear memory, bytes (diagnostics: wasm memory only grows, so this
/// is its peak; the node fuzz checks it stays bounded).
#[wasm_bindgen(js_name = memoryBytes)]
pub fn memory_bytes() -> f64 {
    (core::arch::wasm32::memory_size(0) * 65536) as f64
}
