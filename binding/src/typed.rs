//! The per-frame methods' `Float64Array`s, read and written without running any of the caller's
//! code, so that nothing they do can throw into wasm ([`super::read`] says why that must never
//! happen: a JS exception unwinding through wasm frames leaves borrow flags set and the shadow
//! stack unrestored, and after a few thousand the module corrupts).
//!
//! js-sys's `length()`, `copy_to` and `copy_from` look `length` and `set` up on the argument, so
//! a subclass's getter, an own `length` property, an overridden `set` or a Proxy runs there.
//! Here the checks and copies call the intrinsic `%TypedArray%.prototype` accessors and `set`
//! captured when the module loads, which read internal slots only: a value that is not a
//! genuine `Float64Array` (a Proxy of one included) has no `[[TypedArrayName]]` and is refused,
//! and what a copy throws anyway (a detached buffer) is caught in JS and handed back as `false`.

use wasm_bindgen::prelude::*;

#[wasm_bindgen(inline_js = r#"
const TA = Object.getPrototypeOf(Float64Array.prototype);
const tag = Object.getOwnPropertyDescriptor(TA, Symbol.toStringTag).get;
const len = Object.getOwnPropertyDescriptor(TA, "length").get;
const set = TA.set;
export function vertebraF64Length(v) {
  try {
    return tag.call(v) === "Float64Array" ? len.call(v) : -1;
  } catch (e) {
    return -1;
  }
}
export function vertebraF64Copy(target, source) {
  try {
    set.call(target, source);
    return true;
  } catch (e) {
    return false;
  }
}
"#)]
extern "C" {
    // `catch` for what a `try` cannot catch in its own frame (a stack overflow at the call).
    #[wasm_bindgen(catch, js_name = vertebraF64Length)]
    fn js_length(v: &JsValue) -> Result<f64, JsValue>;
    #[wasm_bindgen(catch, js_name = vertebraF64Copy)]
    fn js_read(target: &mut [f64], source: &JsValue) -> Result<bool, JsValue>;
    #[wasm_bindgen(catch, js_name = vertebraF64Copy)]
    fn js_write(target: &JsValue, source: &[f64]) -> Result<bool, JsValue>;
}

/// Whether `value` is a genuine `Float64Array` of exactly `n` numbers (never a Proxy, and no
/// getter of its own or of a subclass is run).
pub(crate) fn is_f64_array(value: &JsValue, n: usize) -> bool {
    js_length(value).is_ok_and(|len| len == n as f64)
}

/// Copies the genuine `Float64Array` `source` (of `target.len()` numbers, checked by
/// [`is_f64_array`]) into `target`; false if it could not be read.
pub(crate) fn read_into(source: &JsValue, target: &mut [f64]) -> bool {
    js_read(target, source).unwrap_or(false)
}

/// Copies `source` into the genuine `Float64Array` `target` (of `source.len()` numbers);
/// false if it could not be written.
pub(crate) fn write_from(target: &JsValue, source: &[f64]) -> bool {
    js_write(target, source).unwrap_or(false)
}
