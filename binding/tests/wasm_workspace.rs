//! The workspace binding inside wasm (`wasm-pack test --node binding`): the typed arrays hold
//! exactly the core's numbers, the incremental handle equals the one-shot computation, the
//! meshes and maps cross intact, and the option types track the core's.
#![cfg(target_arch = "wasm32")]

use js_sys::{Float32Array, Float64Array, Reflect, Uint32Array, Uint8Array};
use serde_json::{json, Value};
use vertebra::workspace::{self as ws, WorkspaceOptions};
use vertebra::{Design, Limits};
use vertebra_wasm as wasm;
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test as test;

fn js(v: &Value) -> JsValue {
    wasm::to_js(v).map_err(JsValue::from).expect("serialisable")
}

fn ok(r: Result<JsValue, JsError>) -> JsValue {
    r.map_err(JsValue::from).expect("no error")
}

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).expect("an object")
}

fn f64s(v: &JsValue, key: &str) -> Vec<f64> {
    get(v, key)
        .dyn_into::<Float64Array>()
        .expect("a Float64Array")
        .to_vec()
}

fn design() -> JsValue {
    ok(wasm::preset_design(JsValue::from_str("parallel-actuators")))
}

fn small() -> (Value, WorkspaceOptions) {
    let options = json!({"rays": 24, "torsionStep": 0.1});
    let core = WorkspaceOptions {
        rays: 24,
        torsion_step: 0.1,
        ..Default::default()
    };
    (options, core)
}

/// A slice as JS sees it equals the core's slice, number for number.
fn assert_slice(js_slice: &JsValue, s: &ws::Slice) {
    let num = |k: &str| get(js_slice, k).as_f64().unwrap();
    assert_eq!(num("torsion"), s.torsion);
    assert_eq!(num("area"), s.area);
    assert_eq!(
        f64s(js_slice, "x"),
        s.boundary.iter().map(|p| p.x).collect::<Vec<_>>()
    );
    assert_eq!(
        f64s(js_slice, "y"),
        s.boundary.iter().map(|p| p.y).collect::<Vec<_>>()
    );
    assert_eq!(
        f64s(js_slice, "tilt"),
        s.boundary.iter().map(|p| p.tilt).collect::<Vec<_>>()
    );
    assert_eq!(
        f64s(js_slice, "azimuth"),
        s.boundary.iter().map(|p| p.azimuth).collect::<Vec<_>>()
    );
    let joints: Vec<f64> = s.joints.iter().flatten().copied().collect();
    assert_eq!(f64s(js_slice, "joints"), joints);
    let bound = get(js_slice, "boundBy")
        .dyn_into::<Uint8Array>()
        .unwrap()
        .to_vec();
    assert_eq!(bound, s.bound_codes());
    let rays = get(js_slice, "nonStarRays")
        .dyn_into::<Uint32Array>()
        .unwrap()
        .to_vec();
    assert_eq!(
        rays,
        s.non_star_rays
            .iter()
            .map(|&k| k as u32)
            .collect::<Vec<_>>()
    );
    assert_eq!(get(js_slice, "starShaped").as_bool(), Some(s.star_shaped));
}

#[test]
fn a_slice_crosses_as_the_cores_numbers() {
    let (options, core) = small();
    let limits = ok(wasm::default_limits());
    let got = ok(wasm::workspace_slice(
        design(),
        limits,
        JsValue::from_f64(0.1),
        js(&json!([0.0, 0.0])),
        js(&options),
    ));
    let want = ws::compute_slice(
        &Design::default(),
        &Limits::default(),
        0.1,
        [0.0, 0.0],
        &core,
    )
    .unwrap()
    .unwrap();
    assert_eq!(f64s(&got, "x").len(), 24);
    assert_slice(&got, &want);
    // A centre outside the workspace is `null`, not an error.
    let none = ok(wasm::workspace_slice(
        design(),
        ok(wasm::default_limits()),
        JsValue::from_f64(0.0),
        js(&json!([2.0, 0.0])),
        JsValue::UNDEFINED,
    ));
    assert!(none.is_null());
}

#[test]
fn stepping_equals_the_one_shot_workspace() {
    let (options, core) = small();
    let want = ws::compute_workspace(&Design::default(), &Limits::default(), &core).unwrap();
    let w = wasm::WorkspaceHandle::new(design(), ok(wasm::default_limits()), js(&options))
        .map_err(JsValue::from)
        .unwrap();
    let mut stepped = Vec::new();
    loop {
        let s = ok(w.step());
        if s.is_null() {
            break;
        }
        stepped.push(s);
        assert!(!w.done() || stepped.len() == want.slices.len());
    }
    assert!(w.done());
    assert_eq!(stepped.len(), want.slices.len());
    let progress: Value = serde_wasm_bindgen::from_value(ok(w.progress())).unwrap();
    assert_eq!(progress["slices"], json!(want.slices.len()));
    assert_eq!(progress["done"], json!(true));
    // Stepping order is 0, +, +, …, −, −, …; the result is sorted by torsion.
    let result = ok(w.result());
    let slices: js_sys::Array = get(&result, "slices").dyn_into().unwrap();
    assert_eq!(slices.length() as usize, want.slices.len());
    for (i, s) in want.slices.iter().enumerate() {
        assert_slice(&slices.get(i as u32), s);
    }
    let data: Value = serde_json::to_value(
        serde_wasm_bindgen::from_value::<Value>(get(&result, "jointRanges")).unwrap(),
    )
    .unwrap();
    assert_eq!(data, serde_json::to_value(want.joint_ranges).unwrap());
    let mesh = ok(w.mesh(JsValue::from_str("workspace")));
    let core_mesh = ws::workspace_surface(&want);
    assert_eq!(f64s(&mesh, "positions"), core_mesh.positions);
    assert_eq!(f64s(&mesh, "normals"), core_mesh.vertex_normals());
    let indices = get(&mesh, "indices")
        .dyn_into::<Uint32Array>()
        .unwrap()
        .to_vec();
    assert_eq!(indices, core_mesh.indices);
    let joints = ws::joint_surface(&want);
    assert_eq!(
        w.obj(JsValue::from_str("joints"))
            .map_err(JsValue::from)
            .unwrap(),
        joints.to_obj()
    );
    assert_eq!(
        w.stl(JsValue::from_str("joints"), JsValue::from_str("j"))
            .map_err(JsValue::from)
            .unwrap(),
        joints.to_stl("j")
    );
    assert_eq!(
        w.stl_binary(JsValue::from_str("workspace"))
            .map_err(JsValue::from)
            .unwrap(),
        core_mesh.to_stl_binary()
    );
}

#[test]
fn the_display_meshes_are_the_cores_sampled_surfaces_in_degrees() {
    let (options, core) = small();
    let want = ws::compute_workspace(&Design::default(), &Limits::default(), &core).unwrap();
    let w = wasm::WorkspaceHandle::new(design(), ok(wasm::default_limits()), js(&options))
        .map_err(JsValue::from)
        .unwrap();
    let f32s = |v: &JsValue, key: &str| {
        get(v, key)
            .dyn_into::<Float32Array>()
            .expect("a Float32Array")
            .to_vec()
    };
    for samples in [8, 24] {
        let shown = ok(w.display_meshes_deg(JsValue::from(samples as f64)));
        let cores = ws::sampled_surfaces(&want, samples);
        for (name, m) in ["workspace", "joints"].into_iter().zip(&cores) {
            let mesh = get(&shown, name);
            let deg = m.scaled(180.0 / std::f64::consts::PI);
            let narrow = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<_>>();
            assert_eq!(f32s(&mesh, "positions"), narrow(&deg.positions), "{name}");
            assert_eq!(
                f32s(&mesh, "normals"),
                narrow(&deg.vertex_normals()),
                "{name}"
            );
            let indices = get(&mesh, "indices").dyn_into::<Uint32Array>().unwrap();
            assert_eq!(indices.to_vec(), m.indices, "{name}");
        }
    }
    // Every ray kept: the downloads' meshes.
    assert_eq!(
        ws::sampled_surfaces(&want, 24)[0],
        ws::workspace_surface(&want)
    );
}

#[test]
fn a_torsion_map_crosses_as_the_cores_numbers() {
    let options = json!({"resolution": 9, "extent": 0.8});
    let core = ws::MapOptions {
        resolution: 9,
        extent: 0.8,
        ..Default::default()
    };
    let got = ok(wasm::torsion_map(
        design(),
        ok(wasm::default_limits()),
        JsValue::from_f64(0.05),
        js(&options),
    ));
    let want = ws::torsion_map(&Design::default(), &Limits::default(), 0.05, &core).unwrap();
    let valid = get(&got, "valid")
        .dyn_into::<Uint8Array>()
        .unwrap()
        .to_vec();
    assert_eq!(
        valid,
        want.valid.iter().map(|&v| u8::from(v)).collect::<Vec<_>>()
    );
    assert!(valid.contains(&1) && valid.contains(&0));
    let first = get(&got, "firstBroken")
        .dyn_into::<Uint8Array>()
        .unwrap()
        .to_vec();
    assert_eq!(first, want.first_broken);
    let same = |a: Vec<f64>, b: &[f64]| {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert!(x == y || (x.is_nan() && y.is_nan()), "{x} vs {y}");
        }
    };
    same(f64s(&got, "detA"), &want.det_a);
    same(f64s(&got, "inverseCondition"), &want.inverse_condition);
}

#[test]
fn the_option_defaults_are_the_core_s() {
    // The option types are the core's own: the defaults the JS side reports are the core's.
    let core = WorkspaceOptions::default();
    let defaults: Value =
        serde_wasm_bindgen::from_value(ok(wasm::default_workspace_options())).unwrap();
    // Compared as numbers: JS has one number type, so 1e8 comes back as an integer.
    assert_eq!(
        as_f64s(defaults),
        as_f64s(serde_json::to_value(core).unwrap())
    );
}

/// Every number of an object as f64, by key.
fn as_f64s(v: Value) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = v
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, x)| (k.clone(), x.as_f64().unwrap()))
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}
