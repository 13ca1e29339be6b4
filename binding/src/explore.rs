//! The exploration exports (issue 14 items 2–4, `crate::explore`): one design's measures, the
//! values and the steps of a sweep, and the bounded search for a better design. One design per
//! call for the comparison and the sweep, so a page's workers report progress and stop
//! between designs; the search runs whole, reporting each iteration to an optional callback.
//! Designs and limits cross in the shapes every other export takes (`DesignSpec`, `Limits`).

use super::handle::DesignHandle;
use super::{core_error, field_error, number, parse, to_js, valid_or_default};
use serde::Serialize;
use vertebra::explore::{self as ex, ExploreOptions, Metric, OptimizeSpec, Param, SweepSpec};
use wasm_bindgen::prelude::*;

/// The options of an exploration (`undefined` or `null`: the defaults, 90 rays, 2° slices,
/// 4 samples per ray), validated; errors name `options.<field>`.
fn explore_options(value: &JsValue) -> Result<ExploreOptions, JsError> {
    valid_or_default(value, "options", ExploreOptions::validate)
}

/// What the page offers: the default options, every parameter's name (angles in radians)
/// with whether it is a limit or an angle, and every metric's name.
#[wasm_bindgen(
    js_name = exploreCatalog,
    unchecked_return_type = "{ options: ExploreOptions; params: { name: string; limit: boolean; angle: boolean }[]; metrics: Metric[] }"
)]
pub fn explore_catalog() -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct ParamInfo {
        name: String,
        limit: bool,
        angle: bool,
    }
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Catalog {
        options: ExploreOptions,
        params: Vec<ParamInfo>,
        metrics: Vec<&'static str>,
    }
    to_js(&Catalog {
        options: ExploreOptions::default(),
        params: Param::ALL
            .iter()
            .map(|p| ParamInfo {
                name: p.to_string(),
                limit: p.is_limit(),
                angle: p.is_angle(),
            })
            .collect(),
        metrics: Metric::ALL.iter().map(|m| m.name()).collect(),
    })
}

design_exports! {
    #[doc = " The measures of one design under `limits` at `options`"]
    #[doc = " (`vertebra::explore::design_metrics`, one row of `vertebra compare`): refused when over"]
    #[doc = " the work budget, naming the option."]
    fn design_metrics as designMetrics(
        &self, limits: "Limits"; options: "ExploreOptions"
    ) -> "DesignMetrics" {
        let d = &self.design;
        let l = super::limits(&limits)?;
        let o = explore_options(&options)?;
        let m = ex::design_metrics(d, &l, &o).map_err(|e| core_error(e, "options"))?;
        to_js(&m)
    }

    #[doc = " A sweep's plan: the values of `spec` ({param, from, to, steps}, angles in radians; steps"]
    #[doc = " 1 to 10 000) and the parameter's value in `design` and `limits` (the current design's"]
    #[doc = " mark)."]
    fn sweep_plan as sweepPlan(
        &self, limits: "Limits", spec: "SweepSpec"
    ) -> "{ values: number[]; baseValue: number }" {
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct Plan {
            values: Vec<f64>,
            base_value: f64,
        }
        let l = super::limits(&limits)?;
        let s: SweepSpec = parse(&spec, "spec")?;
        let values = s.values().map_err(|e| core_error(e, "spec"))?;
        let base_value = s.param.get(&self.design.spec(), &l);
        to_js(&Plan { values, base_value })
    }

    #[doc = " One step of a sweep: `design` and `limits` with `param` set to `value`, measured at"]
    #[doc = " `options` as `vertebra sweep` measures it; a design that cannot be built (a leg that"]
    #[doc = " cannot reach home) or invalid limits are a gap with its field and reason, not an error."]
    fn sweep_point as sweepPoint(
        &self, limits: "Limits", param: "string", value: "number"; options: "ExploreOptions"
    ) -> "SweepPoint" {
        let l = super::limits(&limits)?;
        let p: Param = parse(&param, "param")?;
        let v = number(&value, "value")?;
        let o = explore_options(&options)?;
        let point = ex::sweep_point(&self.design, &l, p, v, &o).map_err(|e| core_error(e, "options"))?;
        to_js(&point)
    }

    #[doc = " The design within `spec.bounds` that maximises `spec.goal`"]
    #[doc = " (`vertebra::explore::optimize`: start points, then a compass search; `vertebra"]
    #[doc = " optimize`), refused when its `maxEvaluations` designs could exceed the work budget."]
    #[doc = " `onStep`, when given, is called with the best point after the start points and after"]
    #[doc = " every iteration; returning `false` stops the search (the result is then `null`), and an"]
    #[doc = " error it throws stops it: the call then throws an Error `onStep: <its message>`."]
    fn optimize_design as optimizeDesign(
        &self, limits: "Limits", spec: "OptimizeSpec";
        options: "ExploreOptions", on_step: "(step: OptimizeStep) => boolean | void"
    ) -> "Optimum | null" {
        let d = &self.design;
        let l = super::limits(&limits)?;
        let s: OptimizeSpec = parse(&spec, "spec")?;
        let o = explore_options(&options)?;
        let callback = if on_step.is_undefined() || on_step.is_null() {
            None
        } else if let Some(f) = on_step.dyn_ref::<js_sys::Function>() {
            Some(f.clone())
        } else {
            return Err(JsError::new("onStep: must be a function"));
        };
        let mut thrown: Option<String> = None;
        let mut report = |step: &ex::OptimizeStep| -> bool {
            let Some(f) = &callback else { return true };
            let arg = match to_js(step) {
                Ok(a) => a,
                Err(_) => {
                    thrown = Some("onStep: the step could not be converted".into());
                    return false;
                }
            };
            match f.call1(&JsValue::NULL, &arg) {
                Ok(r) => r.as_bool() != Some(false),
                Err(e) => {
                    // Described without running its code (a `message` getter may throw too).
                    thrown = Some(format!("onStep: {}", super::read::describe(&e)));
                    false
                }
            }
        };
        let result = ex::optimize_with(d, &l, &s, &o, &mut report).map_err(|e| {
            // Errors of the spec name its fields; the rest are the options' or the limits'.
            let f = e.field();
            let options = f.starts_with("workspace") || f == "radialSamples" || f == "maxWork";
            field_error(e, &["limits"], if options { "options" } else { "spec" })
        })?;
        if let Some(message) = thrown {
            return Err(JsError::new(&message));
        }
        match result {
            Some(r) => to_js(&r),
            None => Ok(JsValue::NULL),
        }
    }
}
