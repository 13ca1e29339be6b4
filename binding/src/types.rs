//! The JS-side shapes of the core types. Each is `Tsify`, so the package's `.d.ts` is generated
//! from these definitions, and each converts to or from its core twin (the wasm tests check that
//! the two serialise to the same JSON, so they cannot drift apart).
//!
//! Numbers that may be infinite in the core (condition numbers) are `number | null` here: JSON
//! has no infinity.

use serde::de::{Deserializer, Error as _, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::marker::PhantomData;
use tsify::Tsify;
use vertebra::Vec3 as CoreVec3;

/// A 3-vector `[x, y, z]` in the fixed frame (z up).
pub type Vec3 = [f64; 3];
/// A 3×3 matrix, row-major: `m[row][column]`.
pub type Mat3 = [[f64; 3]; 3];

// `tsify::declare` does not accept doc comments on every version; the aliases are declared here.
#[wasm_bindgen::prelude::wasm_bindgen(typescript_custom_section)]
const TS_ALIASES: &'static str = r#"
/** A 3-vector `[x, y, z]` in the fixed frame (z up). */
export type Vec3 = [number, number, number];
/** A 3×3 matrix, row-major: `m[row][column]`. */
export type Mat3 = [Vec3, Vec3, Vec3];
/** A constraint a pose can break; its index in `constraintNames()` is its code in typed arrays. */
export type ConstraintName = Constraint;
/** The name of one of the paper's designs (`presetNames()`). */
export type PresetName = Preset;
"#;

pub(crate) fn vec3(v: &CoreVec3) -> Vec3 {
    [v.x, v.y, v.z]
}

/// Deserialises exactly `N` entries, failing as soon as a sequence is longer (serde's own arrays
/// walk the whole surplus first, which for a JS array of 10⁸ entries takes seconds).
pub(crate) fn fixed<'de, D, T, const N: usize>(d: D) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de> + Copy + Default,
{
    struct Fixed<T, const N: usize>(PhantomData<T>);
    impl<'de, T: Deserialize<'de> + Copy + Default, const N: usize> Visitor<'de> for Fixed<T, N> {
        type Value = [T; N];
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            write!(f, "an array of {N} entries")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; N], A::Error> {
            let mut out = [T::default(); N];
            for (k, slot) in out.iter_mut().enumerate() {
                *slot = seq
                    .next_element()?
                    .ok_or_else(|| A::Error::invalid_length(k, &self))?;
            }
            if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                return Err(A::Error::custom(format_args!(
                    "needs {N} entries, got more"
                )));
            }
            Ok(out)
        }
    }
    d.deserialize_tuple(N, Fixed::<T, N>(PhantomData))
}

/// An optional field that, when present, must hold a value: `null` is rejected like any other
/// wrong type instead of meaning "absent".
pub(crate) fn present<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    T::deserialize(d).map(Some)
}

/// Joint angles θ1, θ2, θ3 (θ3 = yaw), radians.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(transparent)]
pub struct Theta(
    #[tsify(type = "Vec3")]
    #[serde(deserialize_with = "fixed")]
    pub [f64; 3],
);

/// One RUS leg (legs 1 and 2): actuated revolute at `pivot` (A_i) about `axis` (i_i), crank of
/// `crankLength` (L_i) along `crank` (u_i) at θ_i = 0, rod of `rodLength` (ρ_i) to the platform
/// point at `platformRadius` (p_i) from O.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct RusLeg {
    /// A_i, fixed frame.
    #[tsify(type = "Vec3")]
    #[serde(deserialize_with = "fixed")]
    pub pivot: Vec3,
    /// i_i, unit axis of the actuated joint.
    #[tsify(type = "Vec3")]
    #[serde(deserialize_with = "fixed")]
    pub axis: Vec3,
    /// u_i, unit crank direction at θ_i = 0, perpendicular to `axis`.
    #[tsify(type = "Vec3")]
    #[serde(deserialize_with = "fixed")]
    pub crank: Vec3,
    /// L_i = |A_i B_i| > 0.
    pub crank_length: f64,
    /// ρ_i = |B_i C_i| > 0.
    pub rod_length: f64,
    /// p_i = |O C_i| > 0.
    pub platform_radius: f64,
}

/// A vertebra design: legs 1 and 2 and the home orientation (yaw = π/4, pitch = roll = 0 when
/// absent). What `presetDesign` returns and every kinematics call takes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct DesignSpec {
    /// Legs 1 and 2.
    #[tsify(type = "[RusLeg, RusLeg]")]
    #[serde(deserialize_with = "fixed")]
    pub legs: [RusLeg; 2],
    /// The home orientation; T&T angles are measured from it.
    #[serde(default, deserialize_with = "present")]
    #[tsify(optional)]
    pub home: Option<vertebra::YawPitchRoll>,
}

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

/// The result of a pose check.
#[derive(Clone, Debug, PartialEq, Serialize, Tsify)]
pub struct PoseCheck {
    /// No constraint broken.
    pub valid: bool,
    /// The broken constraints, in check order.
    #[tsify(type = "ConstraintName[]")]
    pub violations: vertebra::Violations,
}

/// The JS field names of each input type (the wasm tests check
/// them against the serialised keys).
pub trait Fields {
    /// The accepted keys.
    const FIELDS: &'static [&'static str];
}

impl Fields for RusLeg {
    const FIELDS: &'static [&'static str] = &[
        "pivot",
        "axis",
        "crank",
        "crankLength",
        "rodLength",
        "platformRadius",
    ];
}
impl Fields for vertebra::YawPitchRoll {
    const FIELDS: &'static [&'static str] = &["yaw", "pitch", "roll"];
}
impl Fields for DesignSpec {
    const FIELDS: &'static [&'static str] = &["legs", "home"];
}
impl Fields for vertebra::Limits {
    const FIELDS: &'static [&'static str] = &[
        "coneLimit",
        "baseClearance",
        "rodClearance",
        "singularityMargin",
        "kneeConeRotation",
    ];
}
impl Fields for vertebra::TiltTorsion {
    const FIELDS: &'static [&'static str] = &["azimuth", "tilt", "torsion"];
}
impl Fields for Quaternion {
    const FIELDS: &'static [&'static str] = &["w", "x", "y", "z"];
}
