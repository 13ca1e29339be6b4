//! The clock that time-slices work (`Workspace.stepFor`): the global scope's `performance`
//! object through web-sys, so the same code runs in a window, a worker and node (all have
//! `globalThis.performance`, none necessarily has `window`).

use wasm_bindgen::{JsCast, JsError, JsValue};
use web_sys::Performance;

/// `globalThis.performance`, checked once.
pub(crate) struct Clock(Performance);

impl Clock {
    /// The global scope's clock, or an error when the scope has none.
    pub(crate) fn global() -> Result<Clock, JsError> {
        let p = js_sys::Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
            .ok()
            .filter(|p| p.is_object())
            .ok_or_else(|| {
                JsError::new("performance: the global scope has no performance clock")
            })?;
        Ok(Clock(p.unchecked_into()))
    }

    /// Milliseconds since the time origin.
    pub(crate) fn now(&self) -> f64 {
        self.0.now()
    }
}
