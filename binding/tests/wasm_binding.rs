//! The wasm binding, called as JavaScript calls it (JsValue in, JsValue out), under
//! `wasm-pack test --node binding`: results equal the native shared vectors, the JS-side types
//! serialise exactly like their core twins, and bad input throws an `Error` naming the field.
#![cfg(target_arch = "wasm32")]

use serde_json::{json, Value};
use vertebra::{Constraint, Design, Limits, Preset, TiltTorsion, YawPitchRoll};
use vertebra_wasm as wasm;
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test as test;

#[allow(dead_code)]
#[path = "../../crate/tests/common/mod.rs"]
mod common;

/// A JSON value as JS sees it (objects, not Maps).
fn js(v: &Value) -> JsValue {
    wasm::to_js(v).map_err(JsValue::from).expect("serialisable")
}

fn rs(v: JsValue) -> Value {
    serde_wasm_bindgen::from_value(v).expect("JSON-compatible result")
}

fn ok(r: Result<JsValue, JsError>) -> Value {
    rs(r.map_err(JsValue::from).expect("no error"))
}

/// The thrown value: a JS `Error`; returns its message.
fn message(r: Result<JsValue, JsError>) -> String {
    let e = JsValue::from(r.expect_err("an error"));
    assert!(
        e.is_instance_of::<js_sys::Error>(),
        "thrown value is an Error"
    );
    String::from(js_sys::Error::from(e).message())
}

fn preset(name: &str) -> JsValue {
    wasm::preset_design(JsValue::from_str(name))
        .map_err(JsValue::from)
        .unwrap()
}

#[test]
fn shared_vectors_through_the_binding() {
    let want: Value = serde_json::from_str(include_str!("../../tests/vectors/poses.json")).unwrap();
    let limits = js(&want["limits"]);
    let cases = want["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 72);
    for (k, case) in cases.iter().enumerate() {
        let design = preset(case["design"].as_str().unwrap());
        let path = format!("cases[{k}]");
        let inverse = ok(wasm::inverse_kinematics(
            design.clone(),
            limits.clone(),
            js(&case["orientation"]),
        ));
        common::vectors::assert_close(
            &inverse,
            &case["inverse"],
            1e-12,
            &format!("{path}.inverse"),
        );
        let tt = ok(wasm::ypr_to_tilt_torsion(
            design.clone(),
            js(&case["orientation"]),
        ));
        common::vectors::assert_close(&tt, &case["tiltTorsion"], 1e-9, &format!("{path}.tt"));
        if let Some(first) = inverse.as_array().and_then(|s| s.first()) {
            let theta = js(&first["theta"]);
            let jac = ok(wasm::jacobians(
                design.clone(),
                limits.clone(),
                js(&case["orientation"]),
                theta.clone(),
            ));
            common::vectors::assert_close(&jac, &case["jacobians"], 1e-12, &format!("{path}.jac"));
            let direct = ok(wasm::direct_kinematics(
                design.clone(),
                limits.clone(),
                theta,
            ));
            common::vectors::assert_close(
                &direct,
                &case["direct"],
                1e-12,
                &format!("{path}.direct"),
            );
        }
    }
}

#[test]
fn js_types_serialise_like_the_core_types() {
    // Numbers compared as numbers (JS has one number type: 0.0 comes back as 0).
    let same =
        |core: Value, js: Value, what: &str| common::vectors::assert_close(&js, &core, 0.0, what);
    let limits = Limits::default();
    same(
        serde_json::to_value(limits).unwrap(),
        rs(wasm::to_js(&limits).map_err(JsValue::from).unwrap()),
        "Limits",
    );
    for p in Preset::ALL {
        let d = Design::preset(p);
        same(
            serde_json::to_value(d.spec()).unwrap(),
            rs(wasm::to_js(&d.spec()).map_err(JsValue::from).unwrap()),
            "DesignSpec",
        );
        let name: Preset = serde_json::from_value(json!(p.name())).unwrap();
        assert_eq!(name, p);
        let tt = TiltTorsion::new(0.4, 0.3, -0.2);
        let r = tt.to_rotation(&d.home_rotation());
        same(
            serde_json::to_value(tt).unwrap(),
            rs(wasm::to_js(&tt).map_err(JsValue::from).unwrap()),
            "TiltTorsion",
        );
        let o = YawPitchRoll::from_rotation(&r);
        // The core's own types cross the boundary: what JS gets is what the CLI prints.
        same(
            serde_json::to_value(o).unwrap(),
            rs(wasm::to_js(&o).map_err(JsValue::from).unwrap()),
            "YawPitchRoll",
        );
        let inverse = vertebra::inverse_kinematics(&d, &limits, &r).unwrap();
        assert!(!inverse.is_empty());
        for s in &inverse {
            same(
                serde_json::to_value(s).unwrap(),
                rs(wasm::to_js(&s).map_err(JsValue::from).unwrap()),
                "InverseSolution",
            );
            let j = vertebra::jacobians(&d, &r, s.theta, limits.singularity_margin);
            same(
                serde_json::to_value(j).unwrap(),
                rs(wasm::to_js(&j).map_err(JsValue::from).unwrap()),
                "Jacobians",
            );
            let g = vertebra::pose_geometry(&d, &r, s.theta);
            same(
                serde_json::to_value(g).unwrap(),
                rs(wasm::to_js(&g).map_err(JsValue::from).unwrap()),
                "PoseGeometry",
            );
            for s in vertebra::direct_kinematics(&d, &limits, s.theta).unwrap() {
                same(
                    serde_json::to_value(s).unwrap(),
                    rs(wasm::to_js(&s).map_err(JsValue::from).unwrap()),
                    "DirectSolution",
                );
            }
        }
    }
    // At a singularity the core's infinite condition numbers are null, in JSON and in JS.
    let d = Design::default();
    let r = YawPitchRoll::new(0.3, std::f64::consts::FRAC_PI_2, 0.0).to_rotation();
    let j = vertebra::jacobians(&d, &r, [0.0, 0.0, 0.3], 0.05);
    same(
        serde_json::to_value(j).unwrap(),
        rs(wasm::to_js(&j).map_err(JsValue::from).unwrap()),
        "singular Jacobians",
    );
    let js_j = rs(wasm::to_js(&j).map_err(JsValue::from).unwrap());
    assert!(
        ["condA", "condB", "condJInv"]
            .iter()
            .any(|k| js_j[k].is_null()),
        "an infinite condition number is null: {js_j}"
    );
    for c in Constraint::ALL {
        same(
            serde_json::to_value(c).unwrap(),
            json!(c.name()),
            "ConstraintName",
        );
    }
    let names: Vec<String> = wasm::constraint_names();
    assert_eq!(names.len(), Constraint::ALL.len());
    for c in Constraint::ALL {
        assert_eq!(names[c.code() as usize], c.name());
    }
}

#[test]
fn bad_input_throws_an_error_naming_the_field() {
    let spec = ok(wasm::preset_design(JsValue::from_str("parallel-actuators")));
    let limits = ok(wasm::default_limits());
    let ypr = json!({"yaw": 0.8, "pitch": 0.1, "roll": 0.0});
    let with = |path: &[&str], v: Value| {
        let mut s = spec.clone();
        let mut node = &mut s;
        for p in path {
            node = match p.parse::<usize>() {
                Ok(i) => &mut node[i],
                Err(_) => &mut node[*p],
            };
        }
        *node = v;
        js(&s)
    };
    let cases: Vec<(JsValue, &str)> = vec![
        (JsValue::NULL, "design:"),
        (JsValue::UNDEFINED, "design:"),
        (JsValue::from_str("parallel-actuators"), "design:"),
        (js(&json!({})), "design: missing field `legs`"),
        (js(&json!({"legs": []})), "design.legs:"),
        (
            with(&["legs", "1", "crankLength"], json!(-1.0)),
            "design.legs[1].crankLength:",
        ),
        (
            with(&["legs", "0", "axis"], json!("x")),
            "design.legs[0].axis:",
        ),
        (
            with(&["legs", "0", "axis", "2"], json!(null)),
            "design.legs[0].axis[2]:",
        ),
        (
            with(&["legs", "0", "axis"], json!([0.0, 1.0, 0.0])),
            "design.legs[0].crank:",
        ),
        (
            with(&["legs", "0", "pivot"], json!([0.0, 0.0, 0.0, 0.0])),
            "design.legs[0].pivot:",
        ),
        (with(&["home", "pitch"], json!("0")), "design.home.pitch:"),
        (
            with(&["legs", "1", "rodLength"], json!(100.0)),
            "design.legs[1]:",
        ),
    ];
    for (design, want) in cases {
        let m = message(wasm::inverse_kinematics(design, js(&limits), js(&ypr)));
        assert!(m.starts_with(want), "{m:?} should start with {want:?}");
    }
    let nan = JsValue::from_f64(f64::NAN);
    let limits_cases: Vec<(JsValue, &str)> = vec![
        (JsValue::NULL, "limits:"),
        (js(&json!({"coneLimit": "x"})), "limits.coneLimit:"),
        (js(&json!({"coneLimit": -1.0})), "limits.coneLimit:"),
        (
            js(&json!({"singularityMargin": 1.0})),
            "limits.singularityMargin:",
        ),
    ];
    for (l, want) in limits_cases {
        let m = message(wasm::inverse_kinematics(js(&spec), l, js(&ypr)));
        assert!(m.starts_with(want), "{m:?} should start with {want:?}");
    }
    let obj = js_sys::Object::new();
    js_sys::Reflect::set(&obj, &"yaw".into(), &nan).unwrap();
    js_sys::Reflect::set(&obj, &"pitch".into(), &0.into()).unwrap();
    js_sys::Reflect::set(&obj, &"roll".into(), &0.into()).unwrap();
    let m = message(wasm::inverse_kinematics(js(&spec), js(&limits), obj.into()));
    assert!(m.starts_with("ypr.yaw: must be a finite number"), "{m}");
    let m = message(wasm::inverse_kinematics(
        js(&spec),
        js(&limits),
        js(&json!({"yaw": 1})),
    ));
    assert!(m.starts_with("ypr: missing field `pitch`"), "{m}");
    let theta_cases: Vec<(JsValue, &str)> = vec![
        (JsValue::NULL, "theta:"),
        (JsValue::from_str("abc"), "theta:"),
        (js(&json!([1.0, 2.0])), "theta:"),
        (js(&json!([1.0, 2.0, 3.0, 4.0])), "theta:"),
        (js(&json!([1.0, "2", 3.0])), "theta[1]:"),
        (js(&json!({})), "theta:"),
    ];
    for (t, want) in theta_cases {
        let m = message(wasm::direct_kinematics(js(&spec), js(&limits), t));
        assert!(m.starts_with(want), "{m:?} should start with {want:?}");
    }
    let big = js_sys::Array::new_with_length(100_000_000);
    let m = message(wasm::direct_kinematics(js(&spec), js(&limits), big.into()));
    assert!(m.starts_with("theta: an array of 100000000 entries"), "{m}");
    let m = message(wasm::quaternion_to_ypr(js(
        &json!({"w": 0, "x": 0, "y": 0, "z": 0}),
    )));
    assert!(m.starts_with("q:"), "{m}");
    let m = message(wasm::preset_design(JsValue::from_str("nope")));
    assert!(m.starts_with("name: unknown variant `nope`"), "{m}");
    let m = message(wasm::tilt_torsion_to_ypr(
        js(&spec),
        js(&json!({"azimuth": 0, "tilt": 0})),
    ));
    assert!(m.starts_with("tt: missing field `torsion`"), "{m}");
}

#[test]
fn conversions_round_trip_through_the_binding() {
    let spec = js(&ok(wasm::preset_design(JsValue::from_str("parallel-axes"))));
    let ypr = json!({"yaw": 0.7, "pitch": -0.3, "roll": 0.2});
    let tt = ok(wasm::ypr_to_tilt_torsion(spec.clone(), js(&ypr)));
    let back = ok(wasm::tilt_torsion_to_ypr(spec.clone(), js(&tt)));
    common::vectors::assert_close(&back, &ypr, 1e-12, "ypr → tt → ypr");
    let q = ok(wasm::ypr_to_quaternion(js(&ypr)));
    let norm: f64 = ["w", "x", "y", "z"]
        .iter()
        .map(|k| q[k].as_f64().unwrap().powi(2))
        .sum();
    assert!((norm - 1.0).abs() < 1e-12);
    let back = ok(wasm::quaternion_to_ypr(js(&q)));
    common::vectors::assert_close(&back, &ypr, 1e-12, "ypr → q → ypr");
    let home = ok(wasm::home_orientation(spec.clone()));
    let tt_home = ok(wasm::ypr_to_tilt_torsion(spec.clone(), js(&home)));
    assert!(tt_home["tilt"].as_f64().unwrap().abs() < 1e-12);
    // A pose that validates and its geometry: the rods have their lengths.
    let limits = ok(wasm::default_limits());
    let theta = json!([0.0, 0.0, std::f64::consts::FRAC_PI_4]);
    let check = ok(wasm::check_pose(
        spec.clone(),
        js(&limits),
        js(&home),
        js(&theta),
    ));
    assert_eq!(check, json!({"valid": true, "violations": []}));
    let g = ok(wasm::pose_geometry(spec.clone(), js(&home), js(&theta)));
    for i in 0..2 {
        let d: f64 = (0..3)
            .map(|k| g["tips"][i][k].as_f64().unwrap() - g["knees"][i][k].as_f64().unwrap())
            .map(|x| x * x)
            .sum();
        assert!((d.sqrt() - 1.0).abs() < 1e-12, "rod {i}");
    }
    let normalized = ok(wasm::validate_design(spec.clone()));
    assert_eq!(normalized, rs(spec));
}

#[test]
fn the_design_handle_matches_the_free_functions() {
    let spec = preset("orthogonal-axes");
    let handle = wasm::DesignHandle::new(spec.clone())
        .map_err(JsValue::from)
        .unwrap();
    let limits = ok(wasm::default_limits());
    let ypr = json!({"yaw": 0.9, "pitch": 0.1, "roll": -0.1});
    assert_eq!(
        ok(handle.inverse_kinematics(js(&limits), js(&ypr))),
        ok(wasm::inverse_kinematics(
            spec.clone(),
            js(&limits),
            js(&ypr)
        ))
    );
    assert_eq!(ok(handle.spec()), rs(spec));
    assert!(wasm::DesignHandle::preset(JsValue::from_str("x")).is_err());
}
