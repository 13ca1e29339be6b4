//! The continuity rule of docs/design.md ("Choosing a solution": along a path, the solution
//! nearest the previous one), the core's `nearest_inverse` / `nearest_direct`, for the lists
//! `inverseKinematics` and `directKinematics` return.

use super::{core_error, parse};
use vertebra::{DirectSolution, InverseSolution};
use vertebra::{Violations, YawPitchRoll};
use wasm_bindgen::prelude::*;

/// What `nearestInverse` reads of a solution: its joints (other fields are ignored).
#[derive(serde::Deserialize)]
struct Joints {
    theta: [f64; 3],
}

/// What `nearestDirect` reads of a solution: its orientation (other fields are ignored).
#[derive(serde::Deserialize)]
struct Orientation {
    orientation: YawPitchRoll,
}

fn finite(field: String, x: f64) -> Result<(), JsError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(JsError::new(&format!("{field}: must be a finite number")))
    }
}

/// The index in `solutions` (as `inverseKinematics` returns them) of the one nearest `previous`
/// joints: the largest wrapped joint difference is least. `null` for an empty list.
#[wasm_bindgen(js_name = nearestInverse, unchecked_return_type = "number | null")]
pub fn nearest_inverse(
    #[wasm_bindgen(unchecked_param_type = "InverseSolution[]")] solutions: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Theta")] previous: JsValue,
) -> Result<JsValue, JsError> {
    let list: Vec<Joints> = parse(&solutions, "solutions")?;
    let previous = super::finite_array(&previous, "previous")?;
    let mut all = Vec::with_capacity(list.len());
    for (i, s) in list.iter().enumerate() {
        for (k, x) in s.theta.iter().enumerate() {
            finite(format!("solutions[{i}].theta[{k}]"), *x)?;
        }
        all.push(InverseSolution {
            theta: s.theta,
            working_mode: [1, 1],
            valid: true,
            violations: Violations::default(),
        });
    }
    Ok(index(vertebra::nearest_inverse(&all, previous)))
}

/// The index in `solutions` (as `directKinematics` returns them) of the one nearest `previous`
/// orientation: the Frobenius distance of the rotation matrices is least. `null` for an empty
/// list.
#[wasm_bindgen(js_name = nearestDirect, unchecked_return_type = "number | null")]
pub fn nearest_direct(
    #[wasm_bindgen(unchecked_param_type = "DirectSolution[]")] solutions: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] previous: JsValue,
) -> Result<JsValue, JsError> {
    let list: Vec<Orientation> = parse(&solutions, "solutions")?;
    let previous = super::ypr(&previous, "previous")?.to_rotation();
    let mut all = Vec::with_capacity(list.len());
    for (i, s) in list.iter().enumerate() {
        let o = s
            .orientation
            .validate()
            .map_err(|e| core_error(e, &format!("solutions[{i}].orientation")))?;
        all.push(DirectSolution {
            orientation: o,
            degenerate: false,
            assembly_mode: 1,
            valid: true,
            violations: Violations::default(),
        });
    }
    Ok(index(vertebra::nearest_direct(&all, &previous)))
}

fn index(i: Option<usize>) -> JsValue {
    i.map_or(JsValue::NULL, |i| JsValue::from_f64(i as f64))
}
