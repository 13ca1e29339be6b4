//! `Design`: a validated design held on the wasm side, the binding's main entry. Every
//! operation is a method (kinematics here; slices, maps, loci and workspace jobs in
//! [`super::design_workspace`]; eels in [`super::swim`]; MJCF in [`super::mjcf`]; explorations
//! in [`super::explore`]), exported with its free function ([`design_exports!`]).

use super::types::PoseCheck;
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
}

design_exports! {
    #[doc = " The home orientation of a design."]
    fn home_orientation as homeOrientation(&self) -> "YawPitchRoll" {
        to_js(&self.design.home())
    }

    #[doc = " Leg-3 angles to tilt-and-torsion relative to the design's home (the paper's Fig. 3)."]
    fn ypr_to_tilt_torsion as yprToTiltTorsion(&self, ypr: "YawPitchRoll") -> "TiltTorsion" {
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        to_js(&TiltTorsion::from_rotation(&r, &self.design.home_rotation()))
    }

    #[doc = " Tilt-and-torsion relative to the design's home to leg-3 angles."]
    fn tilt_torsion_to_ypr as tiltTorsionToYpr(&self, tt: "TiltTorsion") -> "YawPitchRoll" {
        let t = TiltTorsion::validate(parse(&tt, "tt")?).map_err(|e| core_error(e, "tt"))?;
        let r = t.to_rotation(&self.design.home_rotation());
        to_js(&YawPitchRoll::from_rotation(&r))
    }

    #[doc = " Every real inverse solution of an orientation (up to 4; the paper's Fig. 14), home working"]
    #[doc = " mode first, each checked against the limits. Empty when unreachable."]
    fn inverse_kinematics as inverseKinematics(
        &self, limits: "Limits", ypr: "YawPitchRoll"
    ) -> "InverseSolution[]" {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let s =
            vertebra::inverse_kinematics(&self.design, &l, &r).map_err(|e| core_error(e, "ypr"))?;
        to_js(&s)
    }

    #[doc = " Every real direct solution of joint angles (up to 4; the paper's Fig. 13), valid home"]
    #[doc = " assembly mode first."]
    fn direct_kinematics as directKinematics(&self, limits: "Limits", theta: "Theta") -> "DirectSolution[]" {
        let l = super::limits(&limits)?;
        let t = super::theta(&theta)?;
        let s = vertebra::direct_kinematics(&self.design, &l, t)
            .map_err(super::js_error)?;
        to_js(&s)
    }

    #[doc = " A, B, J⁻¹ = B⁻¹A, their determinants and condition numbers, and the singularity the pose is"]
    #[doc = " at or near (within `limits.singularityMargin`) (the paper's Eqs. (7)–(9))."]
    fn jacobians as jacobians(
        &self, limits: "Limits", ypr: "YawPitchRoll", theta: "Theta"
    ) -> "Jacobians" {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        to_js(&vertebra::jacobians(&self.design, &r, t, l.singularity_margin))
    }

    #[doc = " Every constraint the pose (orientation with joints) breaks."]
    fn check_pose as checkPose(
        &self, limits: "Limits", ypr: "YawPitchRoll", theta: "Theta"
    ) -> "PoseCheck" {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        let v = vertebra::check_pose(&self.design, &l, &r, t);
        to_js(&PoseCheck {
            valid: v.is_empty(),
            violations: v,
        })
    }

    #[doc = " The points and axes a renderer draws for one pose (A_i, axes, B_i, C_i, leg-3 axes, cone"]
    #[doc = " axes, platform normal, rotation), fixed frame, O at the origin."]
    fn pose_geometry as poseGeometry(&self, ypr: "YawPitchRoll", theta: "Theta") -> "PoseGeometry" {
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        to_js(&vertebra::pose_geometry(&self.design, &r, t))
    }
}
