//! `Design`: a validated design held on the wasm side, the binding's main entry. Every
//! operation is a method (kinematics here; slices, maps, loci and workspace jobs in
//! [`super::workspace`] and [`super::loci`]; eels in [`super::swim`]; MJCF in [`super::mjcf`]).
//! The free functions that take a `DesignSpec` are one-liners over these methods.

use super::types;
use super::{core_error, parse, to_js};
use vertebra::{TiltTorsion, YawPitchRoll};
use wasm_bindgen::prelude::*;

/// A validated design. `new Design(spec)` throws like `validateDesign`; the methods are the free
/// functions without their `design` argument. Call `free()` when done (or rely on the
/// `FinalizationRegistry`).
#[wasm_bindgen(js_name = Design)]
pub struct DesignHandle {
    pub(crate) design: vertebra::Design,
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// Validates `spec` (throws an `Error` naming the field).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "DesignSpec")] spec: JsValue,
    ) -> Result<DesignHandle, JsError> {
        Ok(DesignHandle {
            design: super::design(&spec)?,
        })
    }

    /// One of the paper's designs.
    pub fn preset(
        #[wasm_bindgen(unchecked_param_type = "PresetName")] name: JsValue,
    ) -> Result<DesignHandle, JsError> {
        let p: vertebra::Preset = parse(&name, "name")?;
        Ok(DesignHandle {
            design: vertebra::Design::preset(p),
        })
    }

    /// The normalised spec.
    #[wasm_bindgen(unchecked_return_type = "DesignSpec")]
    pub fn spec(&self) -> Result<JsValue, JsError> {
        to_js(&self.design.spec())
    }

    /// See `validateLimits` (limits do not depend on the design; here for a handle-only caller).
    #[wasm_bindgen(js_name = validateLimits, unchecked_return_type = "Limits")]
    pub fn validate_limits(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    ) -> Result<JsValue, JsError> {
        super::api::validate_limits(limits)
    }

    /// See `homeOrientation`.
    #[wasm_bindgen(js_name = homeOrientation, unchecked_return_type = "YawPitchRoll")]
    pub fn home_orientation(&self) -> Result<JsValue, JsError> {
        to_js(&self.design.home())
    }

    /// See `yprToTiltTorsion`.
    #[wasm_bindgen(js_name = yprToTiltTorsion, unchecked_return_type = "TiltTorsion")]
    pub fn ypr_to_tilt_torsion(
        &self,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    ) -> Result<JsValue, JsError> {
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let home = self.design.home_rotation();
        to_js(&(TiltTorsion::from_rotation(&r, &home)))
    }

    /// See `tiltTorsionToYpr`.
    #[wasm_bindgen(js_name = tiltTorsionToYpr, unchecked_return_type = "YawPitchRoll")]
    pub fn tilt_torsion_to_ypr(
        &self,
        #[wasm_bindgen(unchecked_param_type = "TiltTorsion")] tt: JsValue,
    ) -> Result<JsValue, JsError> {
        let t: TiltTorsion = parse(&tt, "tt")?;
        let t = t.validate().map_err(|e| core_error(e, "tt"))?;
        let r = t.to_rotation(&self.design.home_rotation());
        to_js(&YawPitchRoll::from_rotation(&r))
    }

    /// See `inverseKinematics`.
    #[wasm_bindgen(js_name = inverseKinematics, unchecked_return_type = "InverseSolution[]")]
    pub fn inverse_kinematics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let s =
            vertebra::inverse_kinematics(&self.design, &l, &r).map_err(|e| core_error(e, "ypr"))?;
        to_js(&s)
    }

    /// See `directKinematics`.
    #[wasm_bindgen(js_name = directKinematics, unchecked_return_type = "DirectSolution[]")]
    pub fn direct_kinematics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let t = super::theta(&theta)?;
        let s = vertebra::direct_kinematics(&self.design, &l, t)
            .map_err(|e| JsError::new(&e.to_string()))?;
        to_js(&s)
    }

    /// See `jacobians`.
    #[wasm_bindgen(unchecked_return_type = "Jacobians")]
    pub fn jacobians(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        let j = vertebra::jacobians(&self.design, &r, t, l.singularity_margin);
        to_js(&j)
    }

    /// See `checkPose`.
    #[wasm_bindgen(js_name = checkPose, unchecked_return_type = "PoseCheck")]
    pub fn check_pose(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        let v = vertebra::check_pose(&self.design, &l, &r, t);
        to_js(&types::PoseCheck {
            valid: v.is_empty(),
            violations: v,
        })
    }

    /// See `poseGeometry`.
    #[wasm_bindgen(js_name = poseGeometry, unchecked_return_type = "PoseGeometry")]
    pub fn pose_geometry(
        &self,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        to_js(&vertebra::pose_geometry(&self.design, &r, t))
    }

    /// See `nearestInverse` (the same for every design; here for a handle-only caller).
    #[wasm_bindgen(js_name = nearestInverse, unchecked_return_type = "number | null")]
    pub fn nearest_inverse(
        &self,
        #[wasm_bindgen(unchecked_param_type = "InverseSolution[]")] solutions: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Theta")] previous: JsValue,
    ) -> Result<JsValue, JsError> {
        super::nearest::nearest_inverse(solutions, previous)
    }

    /// See `nearestDirect` (the same for every design; here for a handle-only caller).
    #[wasm_bindgen(js_name = nearestDirect, unchecked_return_type = "number | null")]
    pub fn nearest_direct(
        &self,
        #[wasm_bindgen(unchecked_param_type = "DirectSolution[]")] solutions: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] previous: JsValue,
    ) -> Result<JsValue, JsError> {
        super::nearest::nearest_direct(solutions, previous)
    }
}
