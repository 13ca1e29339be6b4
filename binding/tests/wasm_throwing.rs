//! Arguments that throw while they are read (issue 12), from inside wasm under
//! `wasm-pack test --node binding`: each becomes an `Err` naming the field, the module's memory
//! does not grow over thousands of them, and a valid call afterwards answers as before.
#![cfg(target_arch = "wasm32")]

use vertebra_wasm as wasm;
use wasm_bindgen::{JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test as test;

/// A JS value made by `body` (the text of a function returning it).
fn make(body: &str) -> JsValue {
    js_sys::Function::new_no_args(body)
        .call0(&JsValue::UNDEFINED)
        .expect("the maker runs")
}

fn message(r: Result<JsValue, JsError>) -> String {
    let e = JsValue::from(r.expect_err("an error"));
    String::from(js_sys::Error::from(e).message())
}

fn preset() -> JsValue {
    wasm::preset_design(JsValue::from_str("parallel-actuators"))
        .map_err(JsValue::from)
        .unwrap()
}

const THROWERS: [(&str, &str); 6] = [
    (
        "return new Proxy({}, { ownKeys() { throw new Error('boom'); } })",
        "ypr: could not be read: boom",
    ),
    (
        "return new Proxy({ a: 1 }, { get() { throw new Error('boom'); } })",
        "ypr.a: could not be read: boom",
    ),
    (
        "const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy",
        "ypr: could not be read: ",
    ),
    (
        "return { yaw: 1, pitch: 0, get roll() { throw new Error('boom'); } }",
        "ypr.roll: could not be read: boom",
    ),
    (
        "return { yaw: 1, pitch: 0, get roll() { throw Symbol('s'); } }",
        "ypr.roll: could not be read: a Symbol was thrown",
    ),
    (
        "return { yaw: 1, pitch: 0, get roll() { throw { toString() { throw 1; } }; } }",
        "ypr.roll: could not be read: an exception without a message",
    ),
];

#[test]
fn throwing_arguments_become_errors_naming_the_field() {
    let design = preset();
    let limits = wasm::default_limits().map_err(JsValue::from).unwrap();
    let ypr = make("return { yaw: 0.8, pitch: 0.1, roll: 0 }");
    let before = wasm::inverse_kinematics(design.clone(), limits.clone(), ypr.clone())
        .map_err(JsValue::from)
        .unwrap();
    let before = js_sys::JSON::stringify(&before).unwrap();
    let memory = wasm::memory_bytes();
    for round in 0..2000 {
        for (body, want) in THROWERS {
            let m = message(wasm::inverse_kinematics(
                design.clone(),
                limits.clone(),
                make(body),
            ));
            assert!(m.starts_with(want), "round {round}: {m:?} for {body}");
        }
    }
    assert_eq!(wasm::memory_bytes(), memory, "memory grew");
    let after = wasm::inverse_kinematics(design, limits, ypr)
        .map_err(JsValue::from)
        .unwrap();
    assert_eq!(js_sys::JSON::stringify(&after).unwrap(), before);
}

#[test]
fn oversized_arguments_are_refused_before_they_are_copied() {
    let m = message(wasm::preset_design(make("return 'a'.repeat(1e6)")));
    assert!(
        m.starts_with("name: a string of 1000000 characters is too long"),
        "{m}"
    );
    let m = message(wasm::validate_design(make(
        "let o = {}; for (let i = 0; i < 100; i++) o['k' + i] = i; return o",
    )));
    assert!(
        m.starts_with("design: an object with 100 keys is too big"),
        "{m}"
    );
    let m = message(wasm::validate_design(make(
        "const a = []; a.push(a); return { legs: a }",
    )));
    assert!(m.contains("nested too deeply"), "{m}");
    let m = message(wasm::validate_design(make(
        "const a = new Array(1000).fill(0).map(() => new Array(1000).fill(0)); return { legs: a.slice(0, 8) }",
    )));
    assert!(m.contains("too big (more than 4096 values)"), "{m}");
    let m = message(wasm::validate_design(make(
        "return { ['x'.repeat(1e5) + '\\n']: 1 }",
    )));
    assert!(m.len() < 300 && !m.contains('\n'), "{m}");
}
