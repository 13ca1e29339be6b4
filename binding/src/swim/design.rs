//! The `Design` handle's eel operations: swims, frames and `Eel` handles of this design (the
//! free functions `swim` and `swimFrame` are one-liners over them).

use super::{body, gait, options, triples, EelHandle, SwimData};
use crate::handle::DesignHandle;
use crate::{limits, to_js};
use vertebra::swim::{self as core, VertebraSample};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// See `swim`.
    #[wasm_bindgen(unchecked_return_type = "SwimData")]
    pub fn swim(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "SwimOptions")] options_spec: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = limits(&limits_spec)?;
        let g = gait(&gait_spec)?;
        let b = body(&body_spec)?;
        let o = options(&options_spec, &g, &b)?;
        let run =
            core::swim(&self.design, &l, &g, &b, &o).map_err(|e| JsError::new(&e.to_string()))?;
        let all = || run.samples.iter().flatten();
        let column = |f: fn(&VertebraSample) -> f64| all().map(f).collect::<Vec<_>>().into();
        let theta: Vec<f64> = all().flat_map(|s| triples(s.theta)).collect();
        let theta_dot: Vec<f64> = all().flat_map(|s| triples(s.theta_dot)).collect();
        let valid: Vec<u8> = all().map(|s| u8::from(s.valid)).collect();
        let bits: Vec<u16> = all().map(|s| s.violations.bits()).collect();
        to_js(&SwimData {
            vertebrae: b.vertebrae,
            times: run.times[..].into(),
            eel_yaw: column(|s| s.bend.yaw),
            eel_pitch: column(|s| s.bend.pitch),
            eel_roll: column(|s| s.bend.roll),
            theta: theta.into(),
            theta_dot: theta_dot.into(),
            valid: valid.into(),
            violations: bits.into(),
            boundary_distance: column(|s| s.boundary_distance.unwrap_or(f64::NAN)),
            report: run.report,
        })
    }

    /// See `swimFrame`.
    #[wasm_bindgen(js_name = swimFrame, unchecked_return_type = "SwimFrame")]
    pub fn swim_frame(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Gait | null | undefined")] gait: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Body | null | undefined")] body: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsValue, JsError> {
        let eel = EelHandle::of(&self.design, &limits, &gait, &body)?;
        eel.frame(t)
    }

    /// The eel of this design (`new Eel(spec, limits, gait, body)` without the spec).
    pub fn eel(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Body")] body: JsValue,
    ) -> Result<EelHandle, JsError> {
        EelHandle::of(&self.design, &limits, &gait, &body)
    }
}
