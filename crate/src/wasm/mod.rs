//! The WebAssembly binding: a thin layer over the pure core, compiled only for `wasm32`.
//!
//! Everything crosses as plain JSON-compatible objects (camelCase, no `Map`, no `undefined`,
//! infinities as `null`) described by the generated TypeScript types of [`types`]; bulk data
//! (workspace boundaries, meshes, maps) crosses as typed arrays. Angles are radians.
//!
//! Every argument arrives as a `JsValue` and is checked here, so a wrong type, a missing field,
//! a NaN or an invalid design throws a JS `Error` whose message starts with the field's path
//! (`design.legs[0].crankLength: must be positive, got -1`). Nothing in this module panics on
//! input; a panic hook still reports to the console should one ever happen.

mod api;
mod convert;
mod handle;
mod loci;
mod mjcf;
mod swim;
pub mod types;
mod workspace;
pub mod workspace_types;

pub use api::*;
pub use handle::DesignHandle;
pub use mjcf::*;
pub use swim::*;
pub use workspace::*;

use crate::VertebraError;
use serde::de::DeserializeOwned;
use serde::Serialize;
use types::Fields;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Installs the panic hook (diagnostics only: no export is meant to panic).
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// `parent` + `path` as one dotted field path (`design` + `legs[0].axis`).
fn join(parent: &str, path: &str) -> String {
    match path {
        "" | "." => parent.to_string(),
        p if p.starts_with('[') => format!("{parent}{p}"),
        p => format!("{parent}.{p}"),
    }
}

/// A core error as a JS `Error`, its field path prefixed with the argument's name.
pub(crate) fn core_error(e: VertebraError, arg: &str) -> JsError {
    JsError::new(&e.within(arg).to_string())
}

/// Deserialises argument `arg` into `T`, naming the offending field on failure. The value's
/// shape is checked first ([`check_shape`]) so that serde never formats a huge value into a
/// message.
pub(crate) fn parse<T: DeserializeOwned>(value: &JsValue, arg: &str) -> Result<T, JsError> {
    check_shape(value, arg)?;
    let de = serde_wasm_bindgen::Deserializer::from(value.clone());
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = join(arg, &e.path().to_string());
        JsError::new(&format!("{path}: {}", tidy(&e.into_inner().to_string())))
    })
}

/// The most entries an input array may have (inputs are small: vectors, pairs, legs).
pub const MAX_ARRAY: u32 = 1024;
/// The most keys an input object may have.
pub const MAX_KEYS: u32 = 64;
const MAX_DEPTH: u32 = 8;

// The shape check walks the argument in JS: one call instead of several per value.
#[wasm_bindgen(inline_js = r#"
export function vertebraShapeError(value, path, maxArray, maxKeys, maxDepth) {
  const walk = (v, p, depth) => {
    if (v === null || typeof v !== 'object') return null;
    if (depth > maxDepth) return `${p}: nested too deeply`;
    if (Array.isArray(v)) {
      if (v.length > maxArray) return `${p}: an array of ${v.length} entries is too long (at most ${maxArray})`;
      for (let i = 0; i < v.length; i++) {
        const e = walk(v[i], `${p}[${i}]`, depth + 1);
        if (e !== null) return e;
      }
      return null;
    }
    if (ArrayBuffer.isView(v)) {
      const n = v.length ?? v.byteLength;
      return n > maxArray ? `${p}: a typed array of ${n} entries is too long (at most ${maxArray})` : null;
    }
    const keys = Object.keys(v);
    if (keys.length > maxKeys) return `${p}: an object with ${keys.length} keys is too big (at most ${maxKeys})`;
    for (const k of keys) {
      const e = walk(v[k], `${p}.${k}`, depth + 1);
      if (e !== null) return e;
    }
    return null;
  };
  try {
    return walk(value, path, 0);
  } catch (e) {
    return `${path}: cannot be read (${e})`;
  }
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = vertebraShapeError)]
    fn shape_error(
        value: &JsValue,
        path: &str,
        max_array: u32,
        max_keys: u32,
        depth: u32,
    ) -> Option<String>;
}

/// Rejects, naming the path, what no input of this API can be and what would make serde slow:
/// arrays (plain or typed) longer than [`MAX_ARRAY`] (a sparse `new Array(2 ** 32 - 1)` would
/// otherwise be formatted into an error message, entry by entry), objects with more than
/// [`MAX_KEYS`] keys, nesting deeper than 8 (cycles), objects whose getters throw.
fn check_shape(value: &JsValue, path: &str) -> Result<(), JsError> {
    if !value.is_object() {
        return Ok(());
    }
    match shape_error(value, path, MAX_ARRAY, MAX_KEYS, MAX_DEPTH) {
        Some(message) => Err(JsError::new(&message)),
        None => Ok(()),
    }
}

/// serde-wasm-bindgen's messages, readable: no `Error: ` prefix, no `JsValue(...)` dumps, no
/// serde jargon for `null`.
fn tidy(message: &str) -> String {
    let m = message.strip_prefix("Error: ").unwrap_or(message);
    if m.contains("Reflect.get called on non-object") || m.contains("is not iterable") {
        return "invalid type, expected an array".into();
    }
    if let Some(rest) = m.strip_prefix("invalid type: JsValue(") {
        let expected = rest.split_once("), expected ").map_or("", |(_, e)| e);
        return format!("invalid type: object, expected {expected}");
    }
    let m = m
        .replace("unit value", "null or undefined")
        .replace("floating point", "number");
    // A long string argument must not make a long message.
    match m.char_indices().nth(200) {
        Some((cut, _)) => format!("{}…", &m[..cut]),
        None => m,
    }
}

/// Rejects keys of a plain object that are not among `fields` (serde-wasm-bindgen reads only
/// the fields it knows, so a typo such as `{ray: 90}` would otherwise pass silently).
pub(crate) fn known_fields(value: &JsValue, fields: &[&str], path: &str) -> Result<(), JsError> {
    if !value.is_object()
        || js_sys::Array::is_array(value)
        || js_sys::ArrayBuffer::is_view(value)
        || value.is_function()
    {
        return Ok(());
    }
    let keys = js_sys::Object::keys(value.unchecked_ref::<js_sys::Object>());
    for key in keys.iter() {
        let key = key.as_string().unwrap_or_default();
        if !fields.contains(&key.as_str()) {
            return Err(JsError::new(&format!(
                "{}: unknown field, expected one of {}",
                join(path, &key),
                fields.join(", ")
            )));
        }
    }
    Ok(())
}

/// The property `key` of `value` when it is a plain object, else `undefined`.
fn property(value: &JsValue, key: &str) -> JsValue {
    if value.is_object() {
        js_sys::Reflect::get(value, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    } else {
        JsValue::UNDEFINED
    }
}

/// A finite number argument.
pub fn number(value: &JsValue, arg: &str) -> Result<f64, JsError> {
    match value.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        Some(_) => Err(JsError::new(&format!("{arg}: must be a finite number"))),
        None => Err(JsError::new(&format!(
            "{arg}: must be a number, got {}",
            type_name(value)
        ))),
    }
}

/// A JS type's name for messages.
fn type_name(value: &JsValue) -> String {
    if value.is_null() {
        "null".into()
    } else {
        value.js_typeof().as_string().unwrap_or_default()
    }
}

/// Serialises a result as a plain JSON-compatible JS value.
pub fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("result: {e}")))
}

/// The `design` argument, validated.
pub(crate) fn design(value: &JsValue) -> Result<crate::Design, JsError> {
    known_fields(value, types::DesignSpec::FIELDS, "design")?;
    known_fields(
        &property(value, "home"),
        types::YawPitchRoll::FIELDS,
        "design.home",
    )?;
    let legs = property(value, "legs");
    if js_sys::Array::is_array(&legs) {
        let legs: &js_sys::Array = legs.unchecked_ref();
        for i in 0..legs.length().min(2) {
            let path = format!("design.legs[{i}]");
            known_fields(&legs.get(i), types::RusLeg::FIELDS, &path)?;
        }
    }
    let spec: types::DesignSpec = parse(value, "design")?;
    crate::Design::new(spec.to_core()).map_err(|e| core_error(e, "design"))
}

/// The `limits` argument, validated (missing fields take the defaults).
pub(crate) fn limits(value: &JsValue) -> Result<crate::Limits, JsError> {
    known_fields(value, types::Limits::FIELDS, "limits")?;
    let l: types::Limits = parse(value, "limits")?;
    crate::Limits::from(l)
        .validate()
        .map_err(|e| core_error(e, "limits"))
}

/// The `ypr` argument, finite.
pub(crate) fn ypr(value: &JsValue, arg: &str) -> Result<crate::YawPitchRoll, JsError> {
    known_fields(value, types::YawPitchRoll::FIELDS, arg)?;
    let o: types::YawPitchRoll = parse(value, arg)?;
    crate::YawPitchRoll::from(o)
        .validate()
        .map_err(|e| core_error(e, arg))
}

/// The `theta` argument, three finite numbers.
pub(crate) fn theta(value: &JsValue) -> Result<[f64; 3], JsError> {
    let types::Theta(t) = parse(value, "theta")?;
    for (i, x) in t.iter().enumerate() {
        if !x.is_finite() {
            return Err(JsError::new(&format!(
                "theta[{i}]: must be a finite number"
            )));
        }
    }
    Ok(t)
}
