//! The TypeScript aliases that the declarations derived with the `ts` feature name in their
//! field types (nalgebra vectors and matrices cross as nested arrays).

#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const TS_ALIASES: &'static str = r#"
/** A 3-vector `[x, y, z]` in the fixed frame (z up). */
export type Vec3 = [number, number, number];
/** A 3×3 matrix, row-major: `m[row][column]`. */
export type Mat3 = [Vec3, Vec3, Vec3];
/** Joint angles θ1, θ2, θ3 (θ3 = yaw), radians. */
export type Theta = Vec3;
/** A constraint a pose can break; its index in `constraintNames()` is its code in typed arrays. */
export type ConstraintName = Constraint;
/** The name of one of the paper's designs (`presetNames()`). */
export type PresetName = Preset;
"#;
