//! The continuity rule of docs/design.md ("Choosing a solution": along a path, the solution
//! nearest the previous one), the core's `nearest_joints` / `nearest_orientation`, for the lists
//! `inverseKinematics` and `directKinematics` return.

use super::handle::DesignHandle;
use super::{core_error, parse};
use vertebra::YawPitchRoll;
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

design_free_exports! {
    #[doc = " The index in `solutions` (as `inverseKinematics` returns them) of the one nearest"]
    #[doc = " `previous` joints: the largest wrapped joint difference is least. `null` for an empty list."]
    fn nearest_inverse as nearestInverse(
        solutions: "InverseSolution[]", previous: "Theta"
    ) -> "number | null" {
        let list: Vec<Joints> = parse(&solutions, "solutions")?;
        let previous = super::finite_array(&previous, "previous")?;
        for (i, s) in list.iter().enumerate() {
            super::all_finite(&s.theta, &format!("solutions[{i}].theta"))?;
        }
        Ok(index(vertebra::nearest_joints(list.iter().map(|s| s.theta), previous)))
    }

    #[doc = " The index in `solutions` (as `directKinematics` returns them) of the one nearest"]
    #[doc = " `previous` orientation: the Frobenius distance of the rotation matrices is least. `null`"]
    #[doc = " for an empty list."]
    fn nearest_direct as nearestDirect(
        solutions: "DirectSolution[]", previous: "YawPitchRoll"
    ) -> "number | null" {
        let list: Vec<Orientation> = parse(&solutions, "solutions")?;
        let previous = super::ypr(&previous, "previous")?.to_rotation();
        let mut all = Vec::with_capacity(list.len());
        for (i, s) in list.iter().enumerate() {
            let field = format!("solutions[{i}].orientation");
            all.push(s.orientation.validate().map_err(|e| core_error(e, &field))?);
        }
        Ok(index(vertebra::nearest_orientation(all, &previous)))
    }
}

fn index(i: Option<usize>) -> JsValue {
    i.map_or(JsValue::NULL, |i| JsValue::from_f64(i as f64))
}

// The flat forms (issue 11 item 4): the solutions as `inverseKinematicsInto` /
// `directKinematicsInto` write them (7 numbers each, `FlatLayouts.solution`), so a caller can
// hand back the array it got; nothing but the joints or the orientation of a row is read.
#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// `nearestInverse` without objects: of the first `count` (0–4) rows of `solutions` (a
    /// Float64Array of 28 as `inverseKinematicsInto` writes it), the index of the one whose
    /// joints (θ1, θ2, θ3, each row's first 3 numbers) are nearest `previous` (3) — the largest
    /// wrapped joint difference is least; −1 when `count` is 0.
    #[wasm_bindgen(js_name = nearestInverseFlat)]
    pub fn nearest_inverse_flat(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] solutions: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] previous: JsValue,
    ) -> Result<i32, JsError> {
        let rows = flat_rows(&solutions, &count)?;
        let previous = super::flat::read::<3>(&previous, "previous")?;
        Ok(flat_index(vertebra::nearest_joints(rows, previous)))
    }

    /// `nearestDirect` without objects: of the first `count` (0–4) rows of `solutions` (a
    /// Float64Array of 28 as `directKinematicsInto` writes it), the index of the one whose
    /// orientation (yaw, pitch, roll, each row's first 3 numbers) is nearest `previous` (3: yaw,
    /// pitch, roll) — the Frobenius distance of the rotation matrices is least; −1 when `count`
    /// is 0.
    #[wasm_bindgen(js_name = nearestDirectFlat)]
    pub fn nearest_direct_flat(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] solutions: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] count: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] previous: JsValue,
    ) -> Result<i32, JsError> {
        let rows = flat_rows(&solutions, &count)?;
        let [yaw, pitch, roll] = super::flat::read::<3>(&previous, "previous")?;
        let previous = YawPitchRoll::new(yaw, pitch, roll).to_rotation();
        let orientations = rows
            .into_iter()
            .map(|[yaw, pitch, roll]| YawPitchRoll::new(yaw, pitch, roll));
        Ok(flat_index(vertebra::nearest_orientation(
            orientations,
            &previous,
        )))
    }
}

/// The first 3 numbers of each of the first `count` rows of a flat solutions array (28 finite
/// numbers, `count` 0–4).
fn flat_rows(solutions: &JsValue, count: &JsValue) -> Result<Vec<[f64; 3]>, JsError> {
    let n = super::whole(count, "count", 0.0, 4.0)?;
    let all = super::flat::read::<{ 4 * STRIDE }>(solutions, "solutions")?;
    Ok((0..n)
        .map(|k| [all[k * STRIDE], all[k * STRIDE + 1], all[k * STRIDE + 2]])
        .collect())
}

const STRIDE: usize = super::flat::SOLUTION_STRIDE;

fn flat_index(i: Option<usize>) -> i32 {
    i.map_or(-1, |i| i as i32)
}
