//! The clock that time-slices work (`Workspace.stepFor`): the global scope's `performance`
//! object, so the same code runs in a window, a worker and node (all have
//! `globalThis.performance`, none necessarily has `window`). `performance.now` is the page's
//! to replace, so it is called inside a JS `try` (a throw never crosses into wasm, see
//! [`super::read`]), and anything but a finite number is no reading.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::Performance;

#[wasm_bindgen(inline_js = r#"
export function vertebraNow(p) {
  try {
    const t = p.now();
    return typeof t === "number" && Number.isFinite(t) ? t : NaN;
  } catch (e) {
    return NaN;
  }
}
"#)]
extern "C" {
    // `catch` for what a `try` cannot catch in its own frame (a stack overflow at the call).
    #[wasm_bindgen(catch, js_name = vertebraNow)]
    fn js_now(performance: &Performance) -> Result<f64, JsValue>;
}

/// `globalThis.performance`, checked once.
pub(crate) struct Clock(Performance);

impl Clock {
    /// The global scope's clock, or an error when the scope has none.
    pub(crate) fn global() -> Result<Clock, JsError> {
        js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
            .ok()
            .filter(|p| p.is_object())
            .map(|p| Clock(p.unchecked_into()))
            .ok_or_else(|| JsError::new("performance: the global scope has no performance clock"))
    }

    /// Milliseconds since the time origin; None when `performance.now()` throws or returns
    /// anything but a finite number.
    pub(crate) fn now(&self) -> Option<f64> {
        js_now(&self.0).ok().filter(|t| t.is_finite())
    }
}
