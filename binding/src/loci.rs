//! The singularity loci of one torsion plane (`vertebra::workspace::singular_loci`): det A = 0
//! and det B = 0 (B_11, B_22 as polylines, cos pitch = 0 as points), for the cross-section.

use super::workspace::options_or_default;
use super::workspace_types::MapOptions;
use super::{core_error, number, to_js};
use serde::Serialize;
use tsify::Tsify;
use vertebra::workspace as ws;
use wasm_bindgen::prelude::*;

/// The loci of one torsion plane, polar plane (x, y) = (tilt cos azimuth, tilt sin azimuth),
/// radians. Empty lists where no locus crosses the grid.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SingularLociData {
    /// The plane's torsion.
    pub torsion: f64,
    /// det A = 0 (parallel singularity), home working mode: polylines of [x, y].
    #[tsify(type = "[number, number][][]")]
    pub det_a: Vec<Vec<[f64; 2]>>,
    /// B_11 = 0 and B_22 = 0 (legs 1 and 2's serial singularities): polylines per leg.
    #[tsify(type = "[[number, number][][], [number, number][][]]")]
    pub det_b: [Vec<Vec<[f64; 2]>>; 2],
    /// cos pitch = 0 (leg 3's serial singularity): points.
    #[tsify(type = "[number, number][]")]
    pub cos_pitch: Vec<[f64; 2]>,
}

/// det A = 0 and det B = 0 in the plane `torsion` over the grid `options` (as `torsionMap`'s),
/// each grid-edge crossing refined by bisection (the paper's Figs. 7 and 8).
#[wasm_bindgen(js_name = singularLoci, unchecked_return_type = "SingularLociData")]
pub fn singular_loci(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MapOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    let d = super::design(&design)?;
    let l = super::limits(&limits)?;
    let torsion = number(&torsion, "torsion")?;
    let o = options_or_default::<MapOptions>(&options)?.to_core()?;
    let loci = ws::singular_loci(&d, &l, torsion, &o).map_err(|e| core_error(e, "options"))?;
    to_js(&SingularLociData {
        torsion: loci.torsion,
        det_a: loci.det_a,
        det_b: loci.det_b,
        cos_pitch: loci.cos_pitch,
    })
}

/// The knee cone axes at B_1, B_2 for orientation `ypr` and joints `theta`, with the limits'
/// knee-cone rotation applied (`poseGeometry`'s `kneeConeAxes` are those of rotation 0; Fig. 16).
#[wasm_bindgen(js_name = kneeConeAxes, unchecked_return_type = "[Vec3, Vec3]")]
pub fn knee_cone_axes(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Vec3")] theta: JsValue,
) -> Result<JsValue, JsError> {
    let d = super::design(&design)?;
    let l = super::limits(&limits)?;
    let r = super::ypr(&ypr, "ypr")?.to_rotation();
    let t = super::theta(&theta)?;
    let g = vertebra::pose_geometry_with_limits(&d, &l, &r, t);
    to_js(&g.knee_cone_axes.map(|a| [a.x, a.y, a.z]))
}
