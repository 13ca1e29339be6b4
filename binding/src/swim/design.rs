//! The `Design` handle's eel operations: swims, frames and `Eel` handles of this design, each
//! swim and frame with its free function ([`design_exports!`]).

use super::{triples, EelHandle, SwimData};
use crate::handle::DesignHandle;
use crate::to_js;
use vertebra::swim::{self as core, VertebraSample};
use wasm_bindgen::prelude::*;

design_exports! {
    #[doc = " Simulates the gait on the body (every vertebra every 1/rate s for `duration` s) and"]
    #[doc = " reports its feasibility. `gait`, `body` and `options` may be omitted for the defaults."]
    #[doc = " At most 200 000 vertebra samples per call."]
    fn swim as swim(
        &self, limits: "Limits"; gait: "Gait", body: "Body", options: "SwimOptions"
    ) -> "SwimData" {
        let l = crate::limits(&limits)?;
        let (g, b) = super::gait_body(&gait, &body)?;
        let o = super::options(&options, &g, &b)?;
        let run =
            core::swim(&self.design, &l, &g, &b, &o).map_err(crate::js_error)?;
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
            report: run.report.clone(),
        })
    }

    #[doc = " The eel at time `t` (seconds): each wrist's bend, inverse kinematics, validity and parts,"]
    #[doc = " and the body's chain of poses (about 0.1 ms for 10 vertebrae, most of it checking the"]
    #[doc = " arguments: `Eel` checks them once). `gait` and `body` may be `null` or `undefined` for"]
    #[doc = " the defaults."]
    fn swim_frame as swimFrame(
        &self, limits: "Limits", gait: "Gait | null | undefined", body: "Body | null | undefined",
        t: "number"
    ) -> "SwimFrame" {
        EelHandle::of(&self.design, &limits, &gait, &body)?.frame(t)
    }
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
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
