//! `tests/vectors/nearest.json`: the core's continuity rule (`nearest_inverse`,
//! `nearest_direct`, docs/design.md "Choosing a solution") at the poses of
//! `tests/vectors/poses.json` from deterministic previous joints and orientations, which the
//! wasm binding's `nearestInverse` / `nearestDirect` must reproduce (tests/node/nearest.test.mjs).
//! `VERTEBRA_WRITE_VECTORS=1 cargo test -p vertebra --test nearest_vectors` rewrites the file.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[allow(dead_code)]
mod common;

use serde_json::{json, Value};
use vertebra::{direct_kinematics, inverse_kinematics, Design, Limits, Preset, YawPitchRoll};
use vertebra::{nearest_direct, nearest_inverse};

/// A small linear congruential sequence in [-1, 1).
fn sequence(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// True when the least distance is clearly the least (by 1e-6), or there is at most one.
fn clear_winner(distances: impl Iterator<Item = f64>) -> bool {
    let mut d: Vec<f64> = distances.collect();
    d.sort_by(f64::total_cmp);
    d.len() < 2 || d[1] - d[0] > 1e-6
}

fn cases() -> Value {
    let poses: Value =
        serde_json::from_str(include_str!("../../tests/vectors/poses.json")).expect("poses.json");
    let limits = Limits::default();
    let mut next = sequence(0x6e65_6172_6573_7421);
    let mut out = Vec::new();
    for case in poses["cases"].as_array().expect("cases") {
        let design = Design::preset(case["design"].as_str().unwrap().parse::<Preset>().unwrap());
        let o = &case["orientation"];
        let ypr = YawPitchRoll::new(
            o["yaw"].as_f64().unwrap(),
            o["pitch"].as_f64().unwrap(),
            o["roll"].as_f64().unwrap(),
        );
        let inverse = inverse_kinematics(&design, &limits, &ypr.to_rotation()).unwrap();
        let mut previous_theta = vec![design.home_theta()];
        for s in &inverse {
            previous_theta.push(s.theta.map(|x| x + 0.2 * next()));
        }
        previous_theta.push([3.0 * next(), 3.0 * next(), 3.0 * next()]);
        // Near-ties (two solutions as near, e.g. a double root) are left out: their index may
        // turn on the last bit of a sine, which differs between native and wasm.
        previous_theta.retain(|p| {
            clear_winner(inverse.iter().map(|s| {
                (0..3)
                    .map(|k| vertebra::closed_form::angle_diff(p[k], s.theta[k]).abs())
                    .fold(0.0, f64::max)
            }))
        });
        let inverse_nearest: Vec<Option<usize>> = previous_theta
            .iter()
            .map(|p| nearest_inverse(&inverse, *p))
            .collect();
        let theta = inverse.first().map_or(design.home_theta(), |s| s.theta);
        let direct = direct_kinematics(&design, &limits, theta).unwrap();
        let mut previous_ypr = vec![design.home()];
        for s in &direct {
            let p = s.orientation;
            previous_ypr.push(YawPitchRoll::new(
                p.yaw + 0.2 * next(),
                p.pitch + 0.2 * next(),
                p.roll + 0.2 * next(),
            ));
        }
        previous_ypr.push(YawPitchRoll::new(3.0 * next(), 1.5 * next(), 3.0 * next()));
        previous_ypr.retain(|p| {
            let r = p.to_rotation();
            clear_winner(
                direct
                    .iter()
                    .map(|s| (s.orientation.to_rotation().matrix() - r.matrix()).norm()),
            )
        });
        let direct_nearest: Vec<Option<usize>> = previous_ypr
            .iter()
            .map(|p| nearest_direct(&direct, &p.to_rotation()))
            .collect();
        out.push(json!({
            "design": case["design"],
            "orientation": ypr,
            "previousTheta": previous_theta,
            "inverseNearest": inverse_nearest,
            "theta": theta,
            "previousOrientation": previous_ypr,
            "directNearest": direct_nearest,
        }));
    }
    json!({
        "about": "The core's nearest_inverse / nearest_direct at the poses of poses.json (regenerate: VERTEBRA_WRITE_VECTORS=1 cargo test -p vertebra --test nearest_vectors). Inverse solutions of `orientation`, direct solutions of `theta`; default limits; radians.",
        "cases": out,
    })
}

#[test]
fn nearest_solutions_equal_the_shared_vectors() {
    let got = cases();
    #[cfg(not(target_arch = "wasm32"))]
    if std::env::var_os("VERTEBRA_WRITE_VECTORS").is_some() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/vectors/nearest.json");
        std::fs::write(path, serde_json::to_string_pretty(&got).unwrap() + "\n").unwrap();
    }
    let want: Value = serde_json::from_str(include_str!("../../tests/vectors/nearest.json"))
        .expect("nearest.json");
    // Indices exactly; the poses to 1e-12 (wasm's sin and cos may differ in the last bit, and
    // serde_json's default float parsing too).
    common::vectors::assert_close(&got, &want, 1e-12, "nearest");
}
