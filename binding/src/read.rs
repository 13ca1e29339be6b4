//! Reads a JS argument into [`Plain`] data, bounded, with operations that cannot throw into Rust.
//!
//! A JS exception that unwinds through wasm frames skips their epilogues and destructors: the
//! shadow-stack pointer is never restored, `RefCell` borrow flags stay set, allocations leak, and
//! after a few hundred such escapes the module corrupts (issue 12). So nothing here calls a JS
//! function that may throw unless it catches: `typeof` tests and string copies are wasm-bindgen
//! intrinsics that cannot throw; `Array.isArray` (throws on a revoked Proxy),
//! `ArrayBuffer.isView`, `Object.keys` (runs the `ownKeys` and `getOwnPropertyDescriptor` traps)
//! and `Reflect.get` (runs getters and `get` traps) run inside a JS `try` (below), the thrown
//! value handed back as data. `getPrototypeOf` and `toString` are never called. What a
//! getter or trap throws becomes `<field>: could not be read: <its message>`, described without
//! calling into it beyond a caught `Reflect.get(e, "message")`.

use super::plain::Plain;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The deepest nesting an argument may have (inputs are at most 4 deep; cycles stop here).
pub const MAX_DEPTH: usize = 8;
/// The most keys an input object may have.
pub const MAX_KEYS: u32 = 64;
/// The most entries an input array (plain or typed) may have.
pub const MAX_ARRAY: u32 = 1024;
/// The longest string an input may hold, in UTF-16 units.
pub const MAX_STRING: u32 = 1024;
/// The most values one argument may hold in all (depth × width alone would allow 1024⁸).
pub const MAX_VALUES: usize = 4096;
/// Longest key shown in a message (longer ones are cut, and then match no field).
const MAX_KEY_SHOWN: u32 = 64;
/// Longest thrown message quoted in an error.
const MAX_MESSAGE: usize = 200;

// The reads that may run user code, each inside a JS `try`: a throw is stashed and a sentinel
// Symbol returned, so no exception crosses into wasm (wasm-bindgen's own `catch` would do, but it
// leaks one externref-table slot per caught exception for imports returning a value: ~8 bytes of
// wasm memory per throw, without bound). `catch` stays declared for what a `try` cannot catch
// in its own frame (a stack overflow at the call itself).
#[wasm_bindgen(inline_js = r#"
const FAILED = Symbol("vertebra: read failed");
let failure = null;
const fail = (e) => {
  failure = { e };
  return FAILED;
};
export function vertebraGet(o, k) {
  try {
    return Reflect.get(o, k);
  } catch (e) {
    return fail(e);
  }
}
export function vertebraKeys(o) {
  try {
    return Object.keys(o);
  } catch (e) {
    return fail(e);
  }
}
export function vertebraType(v) {
  switch (typeof v) {
    case "undefined":
      return 0;
    case "boolean":
      return 2;
    case "number":
      return 3;
    case "string":
      return 4;
    case "symbol":
      return 5;
    case "bigint":
      return 6;
    case "function":
      return 7;
  }
  if (v === null) return 1;
  try {
    return Array.isArray(v) ? 8 : ArrayBuffer.isView(v) ? 9 : 10;
  } catch (e) {
    fail(e);
    return -1;
  }
}
export function vertebraFailed() {
  return failure !== null;
}
export function vertebraTakeFailure() {
  const f = failure;
  failure = null;
  return f === null ? undefined : f.e;
}
"#)]
extern "C" {
    #[wasm_bindgen(catch, js_name = vertebraGet)]
    fn js_get(target: &JsValue, key: &JsValue) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = vertebraGet)]
    fn js_get_index(target: &JsValue, index: u32) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = vertebraKeys)]
    fn js_keys(target: &JsValue) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_name = vertebraType)]
    fn js_type(value: &JsValue) -> Result<i32, JsValue>;
    #[wasm_bindgen(js_name = vertebraFailed)]
    fn js_failed() -> bool;
    #[wasm_bindgen(js_name = vertebraTakeFailure)]
    fn js_take_failure() -> JsValue;
}

/// `r` with a stashed failure (the sentinel Symbol) as `Err(what was thrown)`.
fn checked(r: Result<JsValue, JsValue>) -> Result<JsValue, JsValue> {
    let v = r?;
    if v.is_symbol() && js_failed() {
        return Err(js_take_failure());
    }
    Ok(v)
}

fn reflect_get(target: &JsValue, key: &JsValue) -> Result<JsValue, JsValue> {
    checked(js_get(target, key))
}

fn reflect_get_index(target: &JsValue, index: u32) -> Result<JsValue, JsValue> {
    checked(js_get_index(target, index))
}

/// The type of a value, in one call: 0 undefined, 1 null, 2 boolean, 3 number, 4 string,
/// 5 symbol, 6 bigint, 7 function, 8 array, 9 typed array or DataView, 10 another object.
fn type_of(value: &JsValue) -> Result<i32, JsValue> {
    match js_type(value)? {
        -1 => Err(js_take_failure()),
        k => Ok(k),
    }
}

/// `value`, argument `arg`, as plain data; the error names the path of what could not be read
/// or is too big.
pub(crate) fn read(value: &JsValue, arg: &str) -> Result<Plain, String> {
    let mut r = Reader {
        path: arg.to_string(),
        values: 0,
    };
    r.value(value, 0)
}

struct Reader {
    /// The path of the value being read.
    path: String,
    values: usize,
}

impl Reader {
    fn fail(&self, what: impl std::fmt::Display) -> String {
        format!("{}: {what}", self.path)
    }

    fn unreadable(&self, thrown: &JsValue) -> String {
        self.fail(format_args!("could not be read: {}", describe(thrown)))
    }

    fn value(&mut self, v: &JsValue, depth: usize) -> Result<Plain, String> {
        self.values += 1;
        if self.values > MAX_VALUES {
            return Err(self.fail(format_args!(
                "the argument is too big (more than {MAX_VALUES} values)"
            )));
        }
        let t = type_of(v).map_err(|e| self.unreadable(&e))?;
        if t >= 8 && depth >= MAX_DEPTH {
            return Err(self.fail("nested too deeply"));
        }
        Ok(match t {
            0 => Plain::Undefined,
            1 => Plain::Null,
            2 => Plain::Bool(v.as_bool().unwrap_or_default()),
            3 => Plain::Number(v.as_f64().unwrap_or(f64::NAN)),
            4 => {
                let s: &js_sys::JsString = v.unchecked_ref();
                let n = s.length();
                if n > MAX_STRING {
                    return Err(self.fail(format_args!(
                        "a string of {n} characters is too long (at most {MAX_STRING})"
                    )));
                }
                Plain::String(v.as_string().unwrap_or_default())
            }
            5 => Plain::Other("symbol"),
            6 => Plain::Other("bigint"),
            7 => Plain::Other("function"),
            8 => return self.array(v, depth, "an array"),
            9 => return self.array(v, depth, "a typed array"),
            _ => return self.object(v, depth),
        })
    }

    /// An array or a typed array, entry by entry (a `DataView` has no length: an error).
    fn array(&mut self, v: &JsValue, depth: usize, kind: &str) -> Result<Plain, String> {
        let length =
            reflect_get(v, &JsValue::from_str("length")).map_err(|e| self.unreadable(&e))?;
        let n = match length.as_f64() {
            Some(n) if n >= 0.0 && n.fract() == 0.0 => n,
            _ => return Ok(Plain::Other("DataView")),
        };
        if n > f64::from(MAX_ARRAY) {
            return Err(self.fail(format_args!(
                "{kind} of {n} entries is too long (at most {MAX_ARRAY})"
            )));
        }
        let n = n as u32;
        let mut out = Vec::with_capacity(n as usize);
        let len = self.path.len();
        for i in 0..n {
            use std::fmt::Write;
            let _ = write!(self.path, "[{i}]");
            let e = reflect_get_index(v, i).map_err(|e| self.unreadable(&e))?;
            out.push(self.value(&e, depth + 1)?);
            self.path.truncate(len);
        }
        Ok(Plain::Array(out))
    }

    /// An object's own enumerable string keys (`Object.keys`) and their values.
    fn object(&mut self, v: &JsValue, depth: usize) -> Result<Plain, String> {
        let keys = checked(js_keys(v)).map_err(|e| self.unreadable(&e))?;
        let keys: js_sys::Array = keys.unchecked_into();
        let n = keys.length();
        if n > MAX_KEYS {
            return Err(self.fail(format_args!(
                "an object with {n} keys is too big (at most {MAX_KEYS})"
            )));
        }
        let mut out = Vec::with_capacity(n as usize);
        let len = self.path.len();
        for i in 0..n {
            // Object.keys returns a fresh array of strings: reading it cannot run user code.
            let key = keys.get(i);
            let name = key_name(&key);
            if name == "__wbg_ptr" {
                // A wasm-bindgen class instance (its one own key): a handle, not its data.
                return Err(self.fail(
                    "a handle (Design, Workspace, Eel), not plain data: pass a Design's \
                     spec() here, or call the handle's own method",
                ));
            }
            if len > 0 {
                self.path.push('.');
            }
            self.path.push_str(&name);
            let e = reflect_get(v, &key).map_err(|e| self.unreadable(&e))?;
            if !e.is_undefined() {
                let value = self.value(&e, depth + 1)?;
                out.push((name, value));
            }
            self.path.truncate(len);
        }
        Ok(Plain::Object(out))
    }
}

/// A key as it may appear in a message: cut to [`MAX_KEY_SHOWN`] characters, control characters
/// escaped (so it can match a field only if it is exactly one).
fn key_name(key: &JsValue) -> String {
    let Some(s) = key.dyn_ref::<js_sys::JsString>() else {
        return String::from("?");
    };
    if s.length() > MAX_KEY_SHOWN {
        let head: String = s.slice(0, MAX_KEY_SHOWN).into();
        return format!("{}…", escape(&head));
    }
    escape(&String::from(s))
}

/// `s` with control and bidirectional-format characters escaped (`\n`, `\u{1b}`,
/// `\u{202e}`): one line, no terminal escapes ([`vertebra::message_text`]).
pub(crate) use vertebra::message_text as escape;

/// `s` cut to [`MAX_MESSAGE`] characters and escaped, in quotes.
pub(crate) fn quoted(s: &str) -> String {
    format!("\"{}\"", clip(s))
}

fn clip(s: &str) -> String {
    match s.char_indices().nth(MAX_MESSAGE) {
        Some((cut, _)) => format!("{}…", escape(&s[..cut])),
        None => escape(s),
    }
}

/// What a getter or trap threw, in words, without running any of its code except a caught
/// `Reflect.get(e, "message")` (an Error's message; a Symbol, a bigint or an object whose
/// `toString` throws are never converted).
pub(crate) fn describe(thrown: &JsValue) -> String {
    let text = |v: &JsValue| -> Option<String> {
        let s = v.dyn_ref::<js_sys::JsString>()?;
        Some(if s.length() > MAX_MESSAGE as u32 * 2 {
            let head: String = s.slice(0, MAX_MESSAGE as u32).into();
            format!("{}…", escape(&head))
        } else {
            clip(&String::from(s))
        })
    };
    if let Some(s) = text(thrown) {
        return s;
    }
    if let Some(x) = thrown.as_f64() {
        return format!("the number {x} was thrown");
    }
    if thrown.is_symbol() {
        return "a Symbol was thrown".into();
    }
    if thrown.is_object() || thrown.is_function() {
        return match reflect_get(thrown, &JsValue::from_str("message")) {
            Ok(m) => text(&m).unwrap_or_else(|| "an exception without a message".into()),
            Err(_) => "an exception whose message could not be read".into(),
        };
    }
    format!(
        "a {} was thrown",
        thrown.js_typeof().as_string().unwrap_or_default()
    )
}
