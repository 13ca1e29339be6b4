//! The binding-only shapes: the quaternion of the conversions, the pose check's result, and the
//! typed arrays bulk data crosses as (every other type is the core's own, its TypeScript
//! declaration derived by the core's `ts` feature).

use serde::{Deserialize, Serialize};
use tsify::Tsify;

/// A quaternion (normalised on input; unit on output).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
pub struct Quaternion {
    /// Scalar part.
    pub w: f64,
    /// i part.
    pub x: f64,
    /// j part.
    pub y: f64,
    /// k part.
    pub z: f64,
}

impl Quaternion {
    /// The unit quaternion of a rotation.
    pub fn of(r: &vertebra::Rotation) -> Self {
        let q = vertebra::to_quaternion(r);
        Quaternion {
            w: q.w,
            x: q.i,
            y: q.j,
            z: q.k,
        }
    }
}

/// The result of a pose check.
#[derive(Clone, Debug, PartialEq, Serialize, Tsify)]
pub struct PoseCheck {
    /// No constraint broken.
    pub valid: bool,
    /// The broken constraints, in check order.
    #[tsify(type = "ConstraintName[]")]
    pub violations: vertebra::Violations,
}

// A typed array in a result, handed to JS as it is (`serde_wasm_bindgen::preserve`); named as
// the JS class, so the derived declaration of a field of this type is that class.
macro_rules! typed_arrays {
    ($($name:ident($t:ty)),*) => {$(
        #[doc = concat!("A `", stringify!($name), "` in a result.")]
        #[derive(Clone, Debug)]
        pub struct $name(pub js_sys::$name);

        impl From<&[$t]> for $name {
            fn from(v: &[$t]) -> Self {
                $name(js_sys::$name::from(v))
            }
        }

        impl From<Vec<$t>> for $name {
            fn from(v: Vec<$t>) -> Self {
                Self::from(&v[..])
            }
        }

        impl Serialize for $name {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                serde_wasm_bindgen::preserve::serialize(&self.0, s)
            }
        }
    )*};
}

typed_arrays!(
    Float32Array(f32),
    Float64Array(f64),
    Uint8Array(u8),
    Uint16Array(u16),
    Uint32Array(u32)
);
