//! The free functions without a design: presets, defaults, names, validation and the
//! conversions that do not depend on one (those that take a `DesignSpec` are exported with
//! their `Design` method, [`design_exports!`]).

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
#[wasm_bindgen(js_name = defaultLimits, unchecked_return_type = "Required<Limits>")]
pub fn default_limits() -> Result<JsValue, JsError> {
    to_js(&vertebra::Limits::default())
}

/// The limits that reproduce the paper's prototype ranges (θ1, θ2 ∈ [−17°, 38°],
/// θ3 − home ∈ [−35°, 35°]: 37.3° cones, knee cones turned 14.3° towards x = 0; see
/// `Limits::paper_prototype` in the core and docs/prototype.md).
#[wasm_bindgen(js_name = paperPrototypeLimits, unchecked_return_type = "Required<Limits>")]
pub fn paper_prototype_limits() -> Result<JsValue, JsError> {
    to_js(&vertebra::Limits::paper_prototype())
}

design_free_exports! {
    #[doc = " Validated limits with every field filled in (a missing field takes its default); throws"]
    #[doc = " an `Error` naming the field when one is out of its range (`limits.coneLimit: …`)."]
    fn validate_limits as validateLimits(limits: "Limits") -> "Required<Limits>" {
        to_js(&super::limits(&limits)?)
    }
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

/// The size of the module's linear memory, bytes (diagnostics: wasm memory only grows, so this
/// is its peak; the node fuzz checks it stays bounded).
#[wasm_bindgen(js_name = memoryBytes)]
pub fn memory_bytes() -> f64 {
    (core::arch::wasm32::memory_size(0) * 65536) as f64
}
