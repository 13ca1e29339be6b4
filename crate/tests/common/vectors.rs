//! The computation behind `tests/vectors/poses.json`, shared by its generator
//! (`examples/vectors.rs`) and by the test that checks native and wasm results against it.

use serde_json::{json, Value};
use vertebra::{
    direct_kinematics, inverse_kinematics, jacobians, Design, Limits, Preset, TiltTorsion,
    YawPitchRoll,
};

/// Deterministic poses: a small linear congruential sequence over a ±50° T&T box.
fn poses() -> Vec<TiltTorsion> {
    let mut state: u64 = 0x2008_4951_9d5e_c0de;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..24)
        .map(|_| {
            TiltTorsion::new(
                (next() * 2.0 - 1.0) * std::f64::consts::PI,
                next() * 50f64.to_radians(),
                (next() * 2.0 - 1.0) * 50f64.to_radians(),
            )
        })
        .collect()
}

/// Every case: design, pose, inverse solutions, Jacobians of the first one, direct solutions of
/// its joints.
pub fn cases() -> Value {
    let limits = Limits::default();
    let mut out = Vec::new();
    for preset in Preset::ALL {
        let design = Design::preset(preset);
        for tt in poses() {
            let r = tt.to_rotation(&design.home_rotation());
            let ypr = YawPitchRoll::from_rotation(&r);
            let inverse = inverse_kinematics(&design, &limits, &r).expect("valid input");
            let first = inverse.first();
            let jac = first.map(|s| jacobians(&design, &r, s.theta, limits.singularity_margin));
            let direct =
                first.map(|s| direct_kinematics(&design, &limits, s.theta).expect("valid"));
            out.push(json!({
                "design": preset.name(),
                "tiltTorsion": tt,
                "orientation": ypr,
                "inverse": inverse,
                "jacobians": jac,
                "direct": direct,
            }));
        }
    }
    json!({
        "about": "Native results at fixed poses (regenerate: cargo run -p vertebra --example vectors > tests/vectors/poses.json). Radians; default limits.",
        "limits": limits,
        "cases": out,
    })
}

/// Asserts two JSON trees are equal, numbers to `tol` (relative above 1).
pub fn assert_close(got: &Value, want: &Value, tol: f64, path: &str) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!(
                (a - b).abs() <= tol * b.abs().max(1.0),
                "{path}: got {a}, want {b}"
            );
        }
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{path}: length");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                assert_close(x, y, tol, &format!("{path}[{i}]"));
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            assert_eq!(
                a.len(),
                b.len(),
                "{path}: keys {:?} vs {:?}",
                a.keys(),
                b.keys()
            );
            for (k, y) in b {
                let x = a.get(k).unwrap_or_else(|| panic!("{path}.{k} missing"));
                assert_close(x, y, tol, &format!("{path}.{k}"));
            }
        }
        _ => assert_eq!(got, want, "{path}"),
    }
}
