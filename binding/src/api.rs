//! The kinematics exports: free functions taking a `DesignSpec` object (validated on every call,
//! which costs about as much as one inverse kinematics), sharing their bodies with the methods of
//! the `Design` handle ([`super::handle`]) that validates once.

use super::types::{self, PresetName, Quaternion};
use super::{core_error, parse, to_js};
use vertebra::orientation::from_quaternion;
use vertebra::{Constraint, Design, Preset, TiltTorsion, YawPitchRoll};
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
    let p: PresetName = parse(&name, "name")?;
    to_js(&types::DesignSpec::from(Design::preset(p.into()).spec()))
}

/// The default mechanical limits (45° cones, 0.2 base clearance, 0.1 rod clearance, 0.05
/// singularity margin, knee cones not turned).
#[wasm_bindgen(js_name = defaultLimits, unchecked_return_type = "Limits")]
pub fn default_limits() -> Result<JsValue, JsError> {
    to_js(&types::Limits::from(vertebra::Limits::default()))
}

/// The limits that reproduce the paper's prototype ranges (θ1, θ2 ∈ [−17°, 38°],
/// θ3 − home ∈ [−35°, 35°]: 37.3° cones, knee cones turned 14.3° towards x = 0; see
/// `Limits::paper_prototype` in the core and docs/prototype.md).
#[wasm_bindgen(js_name = paperPrototypeLimits, unchecked_return_type = "Limits")]
pub fn paper_prototype_limits() -> Result<JsValue, JsError> {
    to_js(&types::Limits::from(vertebra::Limits::paper_prototype()))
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
    spec_of(&super::design(&design)?)
}

pub(super) fn spec_of(d: &Design) -> Result<JsValue, JsError> {
    to_js(&types::DesignSpec::from(d.spec()))
}

/// The home orientation of a design.
#[wasm_bindgen(js_name = homeOrientation, unchecked_return_type = "YawPitchRoll")]
pub fn home_orientation(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
) -> Result<JsValue, JsError> {
    home_of(&super::design(&design)?)
}

pub(super) fn home_of(d: &Design) -> Result<JsValue, JsError> {
    to_js(&types::YawPitchRoll::from(d.home()))
}

/// Leg-3 angles to tilt-and-torsion relative to the design's home (the paper's Fig. 3).
#[wasm_bindgen(js_name = yprToTiltTorsion, unchecked_return_type = "TiltTorsion")]
pub fn ypr_to_tilt_torsion(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
) -> Result<JsValue, JsError> {
    ypr_to_tt_of(&super::design(&design)?, &ypr)
}

pub(super) fn ypr_to_tt_of(d: &Design, ypr: &JsValue) -> Result<JsValue, JsError> {
    let r = super::ypr(ypr, "ypr")?.to_rotation();
    to_js(&types::TiltTorsion::from(TiltTorsion::from_rotation(
        &r,
        &d.home_rotation(),
    )))
}

/// Tilt-and-torsion relative to the design's home to leg-3 angles.
#[wasm_bindgen(js_name = tiltTorsionToYpr, unchecked_return_type = "YawPitchRoll")]
pub fn tilt_torsion_to_ypr(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "TiltTorsion")] tt: JsValue,
) -> Result<JsValue, JsError> {
    tt_to_ypr_of(&super::design(&design)?, &tt)
}

pub(super) fn tt_to_ypr_of(d: &Design, tt: &JsValue) -> Result<JsValue, JsError> {
    let t: types::TiltTorsion = parse(tt, "tt")?;
    let t = TiltTorsion::from(t)
        .validate()
        .map_err(|e| core_error(e, "tt"))?;
    let r = t.to_rotation(&d.home_rotation());
    to_js(&types::YawPitchRoll::from(YawPitchRoll::from_rotation(&r)))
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
        JsError::new(&format!(
            "{field}: {}",
            e.to_string().split_once(": ").map_or("", |(_, m)| m)
        ))
    })?;
    to_js(&types::YawPitchRoll::from(YawPitchRoll::from_rotation(&r)))
}

/// Every real inverse solution of an orientation (up to 4; the paper's Fig. 14), home working
/// mode first, each checked against the limits. Empty when unreachable.
#[wasm_bindgen(js_name = inverseKinematics, unchecked_return_type = "InverseSolution[]")]
pub fn inverse_kinematics(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
) -> Result<JsValue, JsError> {
    inverse_of(&super::design(&design)?, &limits, &ypr)
}

pub(super) fn inverse_of(d: &Design, limits: &JsValue, ypr: &JsValue) -> Result<JsValue, JsError> {
    let l = super::limits(limits)?;
    let r = super::ypr(ypr, "ypr")?.to_rotation();
    let s = vertebra::inverse_kinematics(d, &l, &r).map_err(|e| core_error(e, "ypr"))?;
    to_js(
        &s.into_iter()
            .map(types::InverseSolution::from)
            .collect::<Vec<_>>(),
    )
}

/// Every real direct solution of joint angles (up to 4; the paper's Fig. 13), valid home
/// assembly mode first.
#[wasm_bindgen(js_name = directKinematics, unchecked_return_type = "DirectSolution[]")]
pub fn direct_kinematics(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    direct_of(&super::design(&design)?, &limits, &theta)
}

pub(super) fn direct_of(d: &Design, limits: &JsValue, theta: &JsValue) -> Result<JsValue, JsError> {
    let l = super::limits(limits)?;
    let t = super::theta(theta)?;
    let s = vertebra::direct_kinematics(d, &l, t).map_err(|e| JsError::new(&e.to_string()))?;
    to_js(
        &s.into_iter()
            .map(types::DirectSolution::from)
            .collect::<Vec<_>>(),
    )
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
    jacobians_of(&super::design(&design)?, &limits, &ypr, &theta)
}

pub(super) fn jacobians_of(
    d: &Design,
    limits: &JsValue,
    ypr: &JsValue,
    theta: &JsValue,
) -> Result<JsValue, JsError> {
    let l = super::limits(limits)?;
    let r = super::ypr(ypr, "ypr")?.to_rotation();
    let t = super::theta(theta)?;
    to_js(&types::Jacobians::from(vertebra::jacobians(
        d,
        &r,
        t,
        l.singularity_margin,
    )))
}

/// Every constraint the pose (orientation with joints) breaks.
#[wasm_bindgen(js_name = checkPose, unchecked_return_type = "PoseCheck")]
pub fn check_pose(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    check_of(&super::design(&design)?, &limits, &ypr, &theta)
}

pub(super) fn check_of(
    d: &Design,
    limits: &JsValue,
    ypr: &JsValue,
    theta: &JsValue,
) -> Result<JsValue, JsError> {
    let l = super::limits(limits)?;
    let r = super::ypr(ypr, "ypr")?.to_rotation();
    let t = super::theta(theta)?;
    let v = vertebra::check_pose(d, &l, &r, t);
    to_js(&types::PoseCheck {
        valid: v.is_empty(),
        violations: super::convert::violations(v),
    })
}

/// The points and axes a renderer draws for one pose (A_i, axes, B_i, C_i, leg-3 axes, cone
/// axes, platform normal, rotation), fixed frame, O at the origin.
#[wasm_bindgen(js_name = poseGeometry, unchecked_return_type = "PoseGeometry")]
pub fn pose_geometry(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
) -> Result<JsValue, JsError> {
    geometry_of(&super::design(&design)?, &ypr, &theta)
}

pub(super) fn geometry_of(d: &Design, ypr: &JsValue, theta: &JsValue) -> Result<JsValue, JsError> {
    let r = super::ypr(ypr, "ypr")?.to_rotation();
    let t = super::theta(theta)?;
    to_js(&types::PoseGeometry::from(vertebra::pose_geometry(
        d, &r, t,
    )))
}

/// The size of the module's linear memory, bytes (diagnostics: wasm memory only grows, so this
/// is its peak; the node fuzz checks it stays bounded).
#[wasm_bindgen(js_name = memoryBytes)]
pub fn memory_bytes() -> f64 {
    (core::arch::wasm32::memory_size(0) * 65536) as f64
}
