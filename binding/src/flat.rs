//! The per-frame path without object traffic (issue 11 item 4): inverse and direct kinematics,
//! the pose check and the pose geometry as `Design` methods (the nearest-solution choice over
//! their solutions in [`super::nearest`]) reading flat `Float64Array`s and
//! writing into a caller-owned `Float64Array` (the eel's frame is `Eel.frameInto`, in
//! [`super::swim`]). Nothing is allocated on the JS side per call; no serde runs.
//!
//! The layouts are `FlatLayouts` in the package's `.d.ts` (the TypeScript section below).

use super::handle::DesignHandle;
use super::{core_error, to_js, typed};
use vertebra::{Limits, Rotation, Vec3, Violations, YawPitchRoll};
use wasm_bindgen::prelude::*;

/// Numbers per inverse or direct solution.
pub const SOLUTION_STRIDE: usize = 7;
/// Numbers of a pose geometry.
pub const GEOMETRY_LEN: usize = 51;

#[wasm_bindgen(typescript_custom_section)]
const TS_FLAT: &'static str = r#"
/**
 * The flat layouts of the per-frame `Design` methods (`inverseKinematicsInto`,
 * `directKinematicsInto`, `nearestInverseFlat`, `nearestDirectFlat`, `checkPoseFlat`,
 * `poseGeometryInto`) and `Eel.frameInto`:
 * - limits (5): coneLimit, baseClearance, rodClearance, singularityMargin, kneeConeRotation;
 * - ypr (3): yaw, pitch, roll; theta (3): θ1, θ2, θ3; pose (6): yaw, pitch, roll, θ1, θ2, θ3;
 * - inverse solution (7 each, up to 4): θ1, θ2, θ3, workingMode1, workingMode2, valid (1/0),
 *   violations (bit k set: constraint code k of `constraintNames()` broken);
 * - direct solution (7 each, up to 4): yaw, pitch, roll, degenerate (1/0), assemblyMode,
 *   valid (1/0), violations;
 * - pose geometry (51): pivots 2×3, axes 2×3, knees 2×3, tips 2×3, leg3Axes 3×3,
 *   kneeConeAxes 2×3, platformNormal 3, fixedFromMobile 3×3 row-major;
 * - eel frame (per vertebra, 47 each): bend yaw, pitch, roll (3), position (3), rotation 3×3,
 *   valid (1/0), violations, theta (3, NaN if unreachable), thetaDot (3), tiltTorsion (3),
 *   knees 2×3, tips 2×3, fixedFromMobile 3×3.
 */
export type FlatLayouts = {
  limits: 5; ypr: 3; theta: 3; pose: 6; solution: 7; geometry: 51; eelVertebra: 47;
};
"#;

/// Argument `arg`: a `Float64Array` of exactly `N` finite numbers, copied out (by
/// [`super::typed`]: none of the argument's own code runs).
pub(crate) fn read<const N: usize>(value: &JsValue, arg: &str) -> Result<[f64; N], JsError> {
    let mut v = [0.0; N];
    if !(typed::is_f64_array(value, N) && typed::read_into(value, &mut v)) {
        return Err(JsError::new(&format!(
            "{arg}: must be a Float64Array of {N} numbers"
        )));
    }
    super::all_finite(&v, arg)?;
    Ok(v)
}

/// The caller's output array, checked to be a `Float64Array` of the length written.
pub(crate) struct Output<'a>(&'a JsValue);

impl Output<'_> {
    /// Writes `values` (as many as the array holds) into the caller's array.
    pub(crate) fn write(&self, values: &[f64]) -> Result<(), JsError> {
        if typed::write_from(self.0, values) {
            Ok(())
        } else {
            Err(JsError::new("out: could not be written"))
        }
    }
}

/// The caller's output array: a `Float64Array` of exactly `n` numbers.
pub(crate) fn output(value: &JsValue, n: usize) -> Result<Output<'_>, JsError> {
    if typed::is_f64_array(value, n) {
        Ok(Output(value))
    } else {
        Err(JsError::new(&format!(
            "out: must be a Float64Array of {n} numbers"
        )))
    }
}

/// Flat limits (5 numbers), validated.
pub(crate) fn limits(value: &JsValue) -> Result<Limits, JsError> {
    let l = read::<5>(value, "limits")?;
    Limits {
        cone_limit: l[0],
        base_clearance: l[1],
        rod_clearance: l[2],
        singularity_margin: l[3],
        knee_cone_rotation: l[4],
    }
    .validate()
    .map_err(|e| core_error(e, "limits"))
}

fn rotation(value: &JsValue, arg: &str) -> Result<Rotation, JsError> {
    let [yaw, pitch, roll] = read::<3>(value, arg)?;
    Ok(YawPitchRoll::new(yaw, pitch, roll).to_rotation())
}

/// Flat `pose` (6: yaw, pitch, roll, θ1, θ2, θ3): its rotation and joints.
fn pose(value: &JsValue) -> Result<(Rotation, [f64; 3]), JsError> {
    let [yaw, pitch, roll, t1, t2, t3] = read::<6>(value, "pose")?;
    let r = YawPitchRoll::new(yaw, pitch, roll).to_rotation();
    Ok((r, [t1, t2, t3]))
}

fn write(out: &mut [f64], at: &mut usize, values: &[f64]) {
    out[*at..*at + values.len()].copy_from_slice(values);
    *at += values.len();
}

fn vecs(out: &mut [f64], at: &mut usize, vs: &[Vec3]) {
    for v in vs {
        write(out, at, &[v.x, v.y, v.z]);
    }
}

fn bits(v: Violations) -> f64 {
    f64::from(v.bits())
}

fn flag(b: bool) -> f64 {
    f64::from(u8::from(b))
}

/// Up to 4 solutions written into the caller's array, 7 numbers each (the rows after them
/// zeros); returns how many.
fn solutions_into(
    target: &Output<'_>,
    rows: impl Iterator<Item = [f64; SOLUTION_STRIDE]>,
) -> Result<u32, JsError> {
    let mut out = [0.0; 4 * SOLUTION_STRIDE];
    let mut n = 0;
    for (slot, row) in out.chunks_exact_mut(SOLUTION_STRIDE).zip(rows) {
        slot.copy_from_slice(&row);
        n += 1;
    }
    target.write(&out)?;
    Ok(n)
}

/// `limits` (as `validateLimits` takes them) as the flat array of 5 the per-frame methods take.
#[wasm_bindgen(js_name = limitsToArray)]
pub fn limits_to_array(
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
) -> Result<Vec<f64>, JsError> {
    let l = super::limits(&limits)?;
    Ok(vec![
        l.cone_limit,
        l.base_clearance,
        l.rod_clearance,
        l.singularity_margin,
        l.knee_cone_rotation,
    ])
}

/// The flat layout sizes (`FlatLayouts` in the `.d.ts` documents each layout).
#[wasm_bindgen(js_name = flatLayouts, unchecked_return_type = "FlatLayouts")]
pub fn flat_layouts() -> Result<JsValue, JsError> {
    #[derive(serde::Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Layouts {
        limits: u8,
        ypr: u8,
        theta: u8,
        pose: u8,
        solution: u8,
        geometry: u8,
        eel_vertebra: u8,
    }
    to_js(&Layouts {
        limits: 5,
        ypr: 3,
        theta: 3,
        pose: 6,
        solution: SOLUTION_STRIDE as u8,
        geometry: GEOMETRY_LEN as u8,
        eel_vertebra: super::swim::EEL_STRIDE as u8,
    })
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// `inverseKinematics` without objects: `limits` (5) and `ypr` (3) flat, the solutions
    /// written into `out` (a Float64Array of 28: 7 numbers each, up to 4; `FlatLayouts`); returns
    /// how many. Home working mode first, as `inverseKinematics`.
    #[wasm_bindgen(js_name = inverseKinematicsInto)]
    pub fn inverse_kinematics_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<u32, JsError> {
        let l = self::limits(&limits)?;
        let r = rotation(&ypr, "ypr")?;
        let target = output(&out, 4 * SOLUTION_STRIDE)?;
        let s =
            vertebra::inverse_kinematics(&self.design, &l, &r).map_err(|e| core_error(e, "ypr"))?;
        solutions_into(
            &target,
            s.iter().map(|s| {
                let [t1, t2, t3] = s.theta;
                let [m1, m2] = s.working_mode.map(f64::from);
                [t1, t2, t3, m1, m2, flag(s.valid), bits(s.violations)]
            }),
        )
    }

    /// `directKinematics` without objects: `limits` (5) and `theta` (3) flat, the solutions
    /// written into `out` (a Float64Array of 28: 7 numbers each, up to 4; `FlatLayouts`); returns
    /// how many, in `directKinematics`'s order.
    #[wasm_bindgen(js_name = directKinematicsInto)]
    pub fn direct_kinematics_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] theta: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<u32, JsError> {
        let l = self::limits(&limits)?;
        let t = read::<3>(&theta, "theta")?;
        let target = output(&out, 4 * SOLUTION_STRIDE)?;
        let s = vertebra::direct_kinematics(&self.design, &l, t).map_err(super::js_error)?;
        solutions_into(
            &target,
            s.iter().map(|s| {
                let YawPitchRoll { yaw, pitch, roll } = s.orientation;
                let mode = f64::from(s.assembly_mode);
                [
                    yaw,
                    pitch,
                    roll,
                    flag(s.degenerate),
                    mode,
                    flag(s.valid),
                    bits(s.violations),
                ]
            }),
        )
    }

    /// `checkPose` without objects: `limits` (5) and `pose` (6: yaw, pitch, roll, θ1, θ2, θ3)
    /// flat; returns the broken constraints as bits (bit k: code k of `constraintNames()`), 0
    /// when the pose is valid.
    #[wasm_bindgen(js_name = checkPoseFlat)]
    pub fn check_pose_flat(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] pose: JsValue,
    ) -> Result<u32, JsError> {
        let l = self::limits(&limits)?;
        let (r, theta) = self::pose(&pose)?;
        let v = vertebra::check_pose(&self.design, &l, &r, theta);
        Ok(u32::from(v.bits()))
    }

    /// `poseGeometry` without objects: `pose` (6: yaw, pitch, roll, θ1, θ2, θ3) flat, the 51
    /// numbers of `FlatLayouts.geometry` written into `out` (a Float64Array of 51).
    #[wasm_bindgen(js_name = poseGeometryInto)]
    pub fn pose_geometry_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] pose: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<(), JsError> {
        let (r, theta) = self::pose(&pose)?;
        let target = output(&out, GEOMETRY_LEN)?;
        let mut out = [0.0; GEOMETRY_LEN];
        let g = vertebra::pose_geometry(&self.design, &r, theta);
        let mut at = 0;
        vecs(&mut out, &mut at, &g.pivots);
        vecs(&mut out, &mut at, &g.axes);
        vecs(&mut out, &mut at, &g.knees);
        vecs(&mut out, &mut at, &g.tips);
        vecs(&mut out, &mut at, &g.leg3_axes);
        vecs(&mut out, &mut at, &g.knee_cone_axes);
        vecs(&mut out, &mut at, &[g.platform_normal]);
        for row in g.fixed_from_mobile {
            write(&mut out, &mut at, &row);
        }
        debug_assert_eq!(at, GEOMETRY_LEN);
        target.write(&out)?;
        Ok(())
    }
}

/// Numbers of `Design.poseReadoutsInto`: tilt-and-torsion 3, detA, detB, condA, condB,
/// condJInv, singular, kneeConeAxes 2×3.
pub const READOUTS_LEN: usize = 15;

// The page's remaining per-frame calls in flat form (the readouts beside the check and the
// geometry, and the tilt-and-torsion drive's conversion), so an animation frame makes no
// object call.
#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// What a pose's readouts need beside `checkPoseFlat` and `poseGeometryInto`, without
    /// objects: `limits` (5) and `pose` (6: yaw, pitch, roll, θ1, θ2, θ3) flat; into `out` (a
    /// Float64Array of 15): the orientation's tilt-and-torsion (azimuth, tilt, torsion; as
    /// `yprToTiltTorsion`), the Jacobians' measures (Eqs. 7–9: detA, detB, condA, condB,
    /// condJInv, Infinity at a singularity; as `jacobians`), the singularity (0 none, 1 parallel,
    /// 2 serial, 3 both) and the knee-cone axes turned by the limits' knee-cone rotation (2×3,
    /// Fig. 16; as `kneeConeAxes`).
    #[wasm_bindgen(js_name = poseReadoutsInto)]
    pub fn pose_readouts_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] pose: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<(), JsError> {
        let l = self::limits(&limits)?;
        let (r, theta) = self::pose(&pose)?;
        let target = output(&out, READOUTS_LEN)?;
        let tt = vertebra::TiltTorsion::from_rotation(&r, &self.design.home_rotation());
        let j = vertebra::jacobians(&self.design, &r, theta, l.singularity_margin);
        let g = vertebra::pose_geometry_with_limits(&self.design, &l, &r, theta);
        let singular = match j.singular {
            None => 0.0,
            Some(vertebra::Singularity::Parallel) => 1.0,
            Some(vertebra::Singularity::Serial) => 2.0,
            Some(vertebra::Singularity::ParallelAndSerial) => 3.0,
        };
        let mut out = [0.0; READOUTS_LEN];
        let mut at = 0;
        write(&mut out, &mut at, &[tt.azimuth, tt.tilt, tt.torsion]);
        write(
            &mut out,
            &mut at,
            &[j.det_a, j.det_b, j.cond_a, j.cond_b, j.cond_j_inv, singular],
        );
        vecs(&mut out, &mut at, &g.knee_cone_axes);
        debug_assert_eq!(at, READOUTS_LEN);
        target.write(&out)?;
        Ok(())
    }

    /// `tiltTorsionToYpr` without objects: `tt` (3: azimuth, tilt, torsion, relative to the
    /// home pose, Fig. 3) flat, the orientation's yaw, pitch, roll written into `out` (a
    /// Float64Array of 3).
    #[wasm_bindgen(js_name = tiltTorsionToYprInto)]
    pub fn tilt_torsion_to_ypr_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] tt: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<(), JsError> {
        let [azimuth, tilt, torsion] = read::<3>(&tt, "tt")?;
        let target = output(&out, 3)?;
        let r = vertebra::TiltTorsion::new(azimuth, tilt, torsion)
            .to_rotation(&self.design.home_rotation());
        let o = YawPitchRoll::from_rotation(&r);
        target.write(&[o.yaw, o.pitch, o.roll])?;
        Ok(())
    }
}
