//! The MJCF exports (issue 15): one vertebra or the whole eel as a MuJoCo model, and the eel's
//! actuator targets over a swim as CSV ([`vertebra::mjcf`]). Strings; radians, seconds, metres.

use super::handle::DesignHandle;
use super::{core_error, js_error, number};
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
    o.validate().map_err(js_error)?;
    Ok(o)
}

design_exports! {
    #[doc = " One vertebra as MJCF: closed loops by `connect` equalities, position actuators"]
    #[doc = " `theta1..3` (qpos = θ), home as qpos0. `scale` (default 1) multiplies every length;"]
    #[doc = " `note` goes in the leading comment."]
    fn vertebra_mjcf as vertebraMjcf(
        &self, limits: "Limits"; scale: "number", note: "string"
    ) -> "string" {
        let l = super::limits(&limits)?;
        let o = mjcf_options(&scale, &note, 1.0)?;
        let xml = core::vertebra_mjcf(&self.design, &l, &o).map_err(js_error)?;
        Ok(xml.into())
    }

    #[doc = " The eel as MJCF: the vertebrae chained platform to base, a free head, a tail, water;"]
    #[doc = " actuators `v{k}_theta{i}`. `gait` (recorded in the comment) and `body` may be omitted;"]
    #[doc = " `scale` defaults to the prototype's 0.05 m per design unit."]
    fn eel_mjcf as eelMjcf(
        &self, limits: "Limits"; gait: "Gait", body: "Body", scale: "number", note: "string"
    ) -> "string" {
        let l = super::limits(&limits)?;
        let (g, b) = super::swim::gait_body(&gait, &body)?;
        let o = mjcf_options(&scale, &note, core::PROTOTYPE_SCALE)?;
        let xml = core::eel_mjcf(&self.design, &l, Some(&g), &b, &o)
            .map_err(js_error)?;
        Ok(xml.into())
    }

    #[doc = " The eel model's actuator targets over a swim (`options` as for `swim`, same bounds), as"]
    #[doc = " CSV: `# ` lines (the `note`, then the parameters), a header `time,v1_theta1,…`, one row"]
    #[doc = " per sample, radians."]
    fn eel_ctrl_csv as eelCtrlCsv(
        &self, limits: "Limits"; gait: "Gait", body: "Body", options: "SwimOptions", note: "string"
    ) -> "string" {
        let l = super::limits(&limits)?;
        let (g, b) = super::swim::gait_body(&gait, &body)?;
        let o = super::swim::options(&options, &g, &b)?;
        let text = self::note(&note)?;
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
        Ok(core::ctrl_series(&self.design, &run).to_csv(&comment).into())
    }
}
