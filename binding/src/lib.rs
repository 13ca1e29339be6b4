//! The WebAssembly binding of the `vertebra` core: a thin layer over the pure core, compiled
//! only for `wasm32` (on any other target this crate is empty). `wasm-pack build binding`
//! builds the package the page and node import (scripts/build-wasm.sh).
//!
//! Everything crosses as plain JSON-compatible objects (camelCase, no `Map`, no `undefined`,
//! infinities as `null`): the core's own input and result types, whose TypeScript declarations
//! the core derives (its feature `ts`), plus what is binding-only: the input guards (every
//! argument read into bounded plain data by the `read` and `plain` modules, which also reject unknown
//! keys, nulls, fractional counts and arrays of the wrong length) and typed-array outputs
//! (bulk data: workspace boundaries, meshes, maps, swims). The per-frame calls also have flat
//! `Float64Array` forms (the `flat` module). Angles are radians.
//!
//! Every argument arrives as a `JsValue` and is checked here, so a wrong type, a missing field,
//! a NaN or an invalid design throws a JS `Error` whose message starts with the field's path
//! (`design.legs[0].crankLength: must be positive, got -1`). Nothing in this module panics on
//! input; a panic hook still reports to the console should one ever happen.

#![cfg(target_arch = "wasm32")]

#[macro_use]
mod export;

mod api;
mod budget;
mod clock;
mod design_workspace;
mod explore;
mod flat;
mod handle;
mod mjcf;
mod nearest;
mod plain;
mod read;
mod swim;
mod typed;
pub mod types;
mod workspace;
pub mod workspace_types;

pub use api::*;
pub use design_workspace::*;
pub use explore::*;
pub use flat::*;
pub use handle::*;
pub use mjcf::*;
pub use nearest::*;
pub use swim::*;
pub use workspace::*;

use serde::de::DeserializeOwned;
use serde::Serialize;
use vertebra::VertebraError;
use wasm_bindgen::prelude::*;

pub use read::{MAX_ARRAY, MAX_KEYS};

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
    JsError::new(&read::escape(&e.within(arg).to_string()))
}

/// A core error as a JS `Error` whose field may already name an argument (one of `args`:
/// `torsion`, `limits.coneLimit`): that one stays, any other field gets `arg.` in front.
pub(crate) fn field_error(e: VertebraError, args: &[&str], arg: &str) -> JsError {
    if args.iter().any(|a| e.field().starts_with(a)) {
        js_error(e)
    } else {
        core_error(e, arg)
    }
}

/// Deserialises argument `arg` into `T`, naming the offending field on failure. The argument is
/// first copied into plain data ([`read`]: bounded, and nothing a getter or Proxy trap throws
/// reaches Rust), then deserialised from that copy without calling JS again.
pub(crate) fn parse<T: DeserializeOwned>(value: &JsValue, arg: &str) -> Result<T, JsError> {
    Ok(parse_given(value, arg)?.0)
}

/// [`parse`], with the keys the caller gave (an object's own keys; none for anything else):
/// messages about a field's cost name only fields the caller set.
pub(crate) fn parse_given<T: DeserializeOwned>(
    value: &JsValue,
    arg: &str,
) -> Result<(T, Vec<String>), JsError> {
    let plain = read::read(value, arg).map_err(|m| JsError::new(&m))?;
    let t = serde_path_to_error::deserialize(&plain).map_err(|e| {
        let path = join(arg, &e.path().to_string());
        // serde quotes the value it refused (`unknown variant …`): escaped, one line.
        JsError::new(&read::escape(&format!("{path}: {}", e.into_inner())))
    })?;
    Ok((t, plain.keys()))
}

/// Argument `arg` as `T`, where `undefined` or `null` means every default.
pub(crate) fn parse_or_default<T: DeserializeOwned + Default>(
    value: &JsValue,
    arg: &str,
) -> Result<(T, Vec<String>), JsError> {
    if value.is_undefined() || value.is_null() {
        Ok((T::default(), Vec::new()))
    } else {
        parse_given(value, arg)
    }
}

/// Argument `arg` as `T` (`undefined` or `null`: every default), checked by the core's
/// `validate`; errors name `arg.<field>`.
pub(crate) fn valid_or_default<T: DeserializeOwned + Default>(
    value: &JsValue,
    arg: &str,
    validate: fn(T) -> Result<T, VertebraError>,
) -> Result<T, JsError> {
    validate(parse_or_default(value, arg)?.0).map_err(|e| core_error(e, arg))
}

/// A core error as a JS `Error`, its message as the core words it (its field as it is).
pub(crate) fn js_error(e: VertebraError) -> JsError {
    JsError::new(&read::escape(&e.to_string()))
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

/// The `design` argument (a `DesignSpec`), validated.
pub(crate) fn design(value: &JsValue) -> Result<vertebra::Design, JsError> {
    let spec: vertebra::DesignSpec = parse(value, "design")?;
    vertebra::Design::new(spec).map_err(|e| core_error(e, "design"))
}

/// The `limits` argument, validated (missing fields take the defaults).
pub(crate) fn limits(value: &JsValue) -> Result<vertebra::Limits, JsError> {
    vertebra::Limits::validate(parse(value, "limits")?).map_err(|e| core_error(e, "limits"))
}

/// The `ypr` argument, finite.
pub(crate) fn ypr(value: &JsValue, arg: &str) -> Result<vertebra::YawPitchRoll, JsError> {
    vertebra::YawPitchRoll::validate(parse(value, arg)?).map_err(|e| core_error(e, arg))
}

/// The `theta` argument, three finite numbers.
pub(crate) fn theta(value: &JsValue) -> Result<[f64; 3], JsError> {
    finite_array(value, "theta")
}

/// Argument `arg`, an array of `N` finite numbers.
pub(crate) fn finite_array<const N: usize>(value: &JsValue, arg: &str) -> Result<[f64; N], JsError>
where
    [f64; N]: DeserializeOwned,
{
    let t: [f64; N] = parse(value, arg)?;
    all_finite(&t, arg)?;
    Ok(t)
}

/// Refuses the first entry of `xs` (argument `arg`) that is not finite: `arg[i]: …`.
pub(crate) fn all_finite(xs: &[f64], arg: &str) -> Result<(), JsError> {
    match xs.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(JsError::new(&format!(
            "{arg}[{i}]: must be a finite number"
        ))),
        None => Ok(()),
    }
}

/// A whole-number argument in `[lo, hi]`.
pub(crate) fn whole(value: &JsValue, arg: &str, lo: f64, hi: f64) -> Result<usize, JsError> {
    let n = number(value, arg)?;
    if n.fract() != 0.0 || !(lo..=hi).contains(&n) {
        return Err(JsError::new(&format!(
            "{arg}: must be a whole number from {lo} to {hi}, got {n}"
        )));
    }
    Ok(n as usize)
}
