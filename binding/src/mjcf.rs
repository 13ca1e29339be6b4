//! The MJCF exports (issue 15): one vertebra or the whole eel as a MuJoCo model, and the eel's
//! actuator targets over a swim as CSV ([`vertebra::mjcf`]). Strings; radians, seconds, metres.

use super::handle::DesignHandle;
use super::swim::{body, gait, options};
use super::{core_error, limits, number};
use vertebra::mjcf::{self as core, MjcfOptions};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Longest `note` accepted, UTF-16 units (checked before the string is copied).
const MAX_NOTE: u32 = 4096;

fn scale(value: &JsValue, default: f64) -> Result<f64, JsError> {
    if value.is_undefined() || value.is_null() {
        Ok(default)
    } else {
        number(value, "scale")
    }
}

fn note(value: &JsValue) -> Result<String, JsError> {
    if value.is_undefined() || value.is_null() {
        return Ok(String::new());
    }
    let Some(text) = value.dyn_ref::<js_sys::JsString>() else {
        return Err(JsError::new("note: must be a string"));
    };
    if text.length() > MAX_NOTE {
        return Err(JsError::new(&format!(
            "note: at most {MAX_NOTE} characters, got {}",
            text.length()
        )));
    }
    Ok(String::from(text))
}

fn mjcf_options(
    scale_arg: &JsValue,
    note_arg: &JsValue,
    default: f64,
) -> Result<MjcfOptions, JsError> {
    let o = MjcfOptions {
        scale: scale(scale_arg, default)?,
        note: note(note_arg)?,
    };
    o.validate().map_err(|e| JsError::new(&e.to_string()))?;
    Ok(o)
}

/// One vertebra as MJCF: closed loops by `connect` equalities, position actuators `theta1..3`
/// (qpos = θ), home as qpos0. `scale` (default 1) multiplies every length; `note` goes in the
/// leading comment.
#[wasm_bindgen(js_name = vertebraMjcf)]
pub fn vertebra_mjcf(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design_spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] scale_arg: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
) -> Result<String, JsError> {
    DesignHandle::new(design_spec)?.vertebra_mjcf(limits_spec, scale_arg, note_arg)
}

/// The eel as MJCF: the vertebrae chained platform to base, a free head, a tail, water;
/// actuators `v{k}_theta{i}`. `gait` (recorded in the comment) and `body` may be omitted;
/// `scale` defaults to the prototype's 0.05 m per design unit.
#[wasm_bindgen(js_name = eelMjcf)]
pub fn eel_mjcf(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design_spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] scale_arg: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
) -> Result<String, JsError> {
    DesignHandle::new(design_spec)?.eel_mjcf(limits_spec, gait_spec, body_spec, scale_arg, note_arg)
}

/// The eel model's actuator targets over a swim (`options` as for `swim`, same bounds), as CSV:
/// `# ` lines (the `note`, then the parameters), a header `time,v1_theta1,…`, one row per
/// sample, radians.
#[wasm_bindgen(js_name = eelCtrlCsv)]
pub fn eel_ctrl_csv(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design_spec: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "SwimOptions")] options_spec: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
) -> Result<String, JsError> {
    DesignHandle::new(design_spec)?.eel_ctrl_csv(
        limits_spec,
        gait_spec,
        body_spec,
        options_spec,
        note_arg,
    )
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// See `vertebraMjcf`.
    #[wasm_bindgen(js_name = vertebraMjcf)]
    pub fn vertebra_mjcf(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] scale_arg: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
    ) -> Result<String, JsError> {
        let l = limits(&limits_spec)?;
        let o = mjcf_options(&scale_arg, &note_arg, 1.0)?;
        core::vertebra_mjcf(&self.design, &l, &o).map_err(|e| JsError::new(&e.to_string()))
    }

    /// See `eelMjcf`.
    #[wasm_bindgen(js_name = eelMjcf)]
    pub fn eel_mjcf(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] scale_arg: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
    ) -> Result<String, JsError> {
        let l = limits(&limits_spec)?;
        let g = gait(&gait_spec)?;
        let b = body(&body_spec)?;
        let o = mjcf_options(&scale_arg, &note_arg, core::PROTOTYPE_SCALE)?;
        core::eel_mjcf(&self.design, &l, Some(&g), &b, &o).map_err(|e| JsError::new(&e.to_string()))
    }

    /// See `eelCtrlCsv`.
    #[wasm_bindgen(js_name = eelCtrlCsv)]
    pub fn eel_ctrl_csv(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "SwimOptions")] options_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string")] note_arg: JsValue,
    ) -> Result<String, JsError> {
        let l = limits(&limits_spec)?;
        let g = gait(&gait_spec)?;
        let b = body(&body_spec)?;
        let o = options(&options_spec, &g, &b)?;
        let text = note(&note_arg)?;
        let run = vertebra::swim::swim(&self.design, &l, &g, &b, &o)
            .map_err(|e| core_error(e, "swim"))?;
        let mut comment = vec![
            "vertebra actuator targets (ctrl) for the eel MJCF model: joints in the home working \
             mode, radians; seconds"
                .to_string(),
        ];
        if !text.is_empty() {
            comment.push(text);
        }
        comment.push(format!(
            "gait: frequency {} Hz, wavelength {}, tailAmplitude {} rad, envelopeGrowth {}, \
             direction {:?}, divePitch {} rad, rollCompensation {}; duration {} s, rate {} Hz",
            g.frequency,
            g.wavelength,
            g.tail_amplitude,
            g.envelope_growth,
            g.direction,
            g.dive_pitch,
            g.roll_compensation,
            o.duration,
            o.rate
        ));
        Ok(core::ctrl_series(&self.design, &run).to_csv(&comment))
    }
}
