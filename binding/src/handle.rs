//! `Design`: a validated design held on the wasm side, for callers that make many calls on one
//! design (the free functions re-validate their `DesignSpec` argument every time).

use super::api;
use super::types::PresetName;
use super::{design, parse};
use wasm_bindgen::prelude::*;

/// A validated design. `new Design(spec)` throws like `validateDesign`; the methods are the free
/// functions without their `design` argument. Call `free()` when done (or rely on the
/// `FinalizationRegistry`).
#[wasm_bindgen(js_name = Design)]
pub struct DesignHandle {
    design: vertebra::Design,
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// Validates `spec` (throws an `Error` naming the field).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "DesignSpec")] spec: JsValue,
    ) -> Result<DesignHandle, JsError> {
        Ok(DesignHandle {
            design: design(&spec)?,
        })
    }

    /// One of the paper's designs.
    pub fn preset(
        #[wasm_bindgen(unchecked_param_type = "PresetName")] name: JsValue,
    ) -> Result<DesignHandle, JsError> {
        let p: PresetName = parse(&name, "name")?;
        Ok(DesignHandle {
            design: vertebra::Design::preset(p.into()),
        })
    }

    /// The normalised spec.
    #[wasm_bindgen(unchecked_return_type = "DesignSpec")]
    pub fn spec(&self) -> Result<JsValue, JsError> {
        api::spec_of(&self.design)
    }

    /// See `homeOrientation`.
    #[wasm_bindgen(js_name = homeOrientation, unchecked_return_type = "YawPitchRoll")]
    pub fn home_orientation(&self) -> Result<JsValue, JsError> {
        api::home_of(&self.design)
    }

    /// See `yprToTiltTorsion`.
    #[wasm_bindgen(js_name = yprToTiltTorsion, unchecked_return_type = "TiltTorsion")]
    pub fn ypr_to_tilt_torsion(
        &self,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    ) -> Result<JsValue, JsError> {
        api::ypr_to_tt_of(&self.design, &ypr)
    }

    /// See `tiltTorsionToYpr`.
    #[wasm_bindgen(js_name = tiltTorsionToYpr, unchecked_return_type = "YawPitchRoll")]
    pub fn tilt_torsion_to_ypr(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TiltTorsion")] tt: JsValue,
    ) -> Result<JsValue, JsError> {
        api::tt_to_ypr_of(&self.design, &tt)
    }

    /// See `inverseKinematics`.
    #[wasm_bindgen(js_name = inverseKinematics, unchecked_return_type = "InverseSolution[]")]
    pub fn inverse_kinematics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    ) -> Result<JsValue, JsError> {
        api::inverse_of(&self.design, &limits, &ypr)
    }

    /// See `directKinematics`.
    #[wasm_bindgen(js_name = directKinematics, unchecked_return_type = "DirectSolution[]")]
    pub fn direct_kinematics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        api::direct_of(&self.design, &limits, &theta)
    }

    /// See `jacobians`.
    #[wasm_bindgen(unchecked_return_type = "Jacobians")]
    pub fn jacobians(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        api::jacobians_of(&self.design, &limits, &ypr, &theta)
    }

    /// See `checkPose`.
    #[wasm_bindgen(js_name = checkPose, unchecked_return_type = "PoseCheck")]
    pub fn check_pose(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        api::check_of(&self.design, &limits, &ypr, &theta)
    }

    /// See `poseGeometry`.
    #[wasm_bindgen(js_name = poseGeometry, unchecked_return_type = "PoseGeometry")]
    pub fn pose_geometry(
        &self,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        api::geometry_of(&self.design, &ypr, &theta)
    }
}
