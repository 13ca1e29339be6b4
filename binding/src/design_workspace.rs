//! The `Design` handle's workspace operations (the paper's last section, Figs. 7–8, 16, 18–21):
//! one slice, torsion-plane maps, singularity loci, knee cone axes and workspace jobs, with the
//! free functions taking a `DesignSpec` as one-liners over them.

use super::handle::DesignHandle;
use super::workspace::{workspace_options, WithinArg, WorkspaceHandle};
use super::workspace_types::{SliceData, TorsionMapData};
use super::{budget, core_error, finite_array, number, parse_or_default, to_js};
use vertebra::workspace as ws;
use wasm_bindgen::prelude::*;

/// The `options` of a map (`undefined` or `null`: every default), validated.
fn map_options(value: &JsValue) -> Result<ws::MapOptions, JsError> {
    let (o, _) = parse_or_default::<ws::MapOptions>(value, "options")?;
    o.validate().map_err(|e| core_error(e, "options"))
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// See `workspaceSlice`.
    #[wasm_bindgen(js_name = workspaceSlice, unchecked_return_type = "SliceData | null")]
    pub fn workspace_slice(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
        #[wasm_bindgen(unchecked_param_type = "[number, number]")] center: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let torsion = number(&torsion, "torsion")?;
        let center = finite_array::<2>(&center, "center")?;
        let (o, given) = workspace_options(&options)?;
        budget::check(&o, &given, false)?;
        let slice = ws::compute_slice(&self.design, &l, torsion, center, &o).map_err(|e| {
            let field = e.field().to_string();
            JsError::new(&e.within_arg(&field))
        })?;
        match slice {
            Some(s) => to_js(&SliceData::from(&s)),
            None => Ok(JsValue::NULL),
        }
    }

    /// See `torsionMap`.
    #[wasm_bindgen(js_name = torsionMap, unchecked_return_type = "TorsionMapData")]
    pub fn torsion_map(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "MapOptions")] options: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let torsion = number(&torsion, "torsion")?;
        let o = map_options(&options)?;
        let map =
            ws::torsion_map(&self.design, &l, torsion, &o).map_err(|e| core_error(e, "options"))?;
        to_js(&TorsionMapData::from(&map))
    }

    /// See `singularLoci`.
    #[wasm_bindgen(js_name = singularLoci, unchecked_return_type = "SingularLoci")]
    pub fn singular_loci(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "MapOptions")] options: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let torsion = number(&torsion, "torsion")?;
        let o = map_options(&options)?;
        let loci = ws::singular_loci(&self.design, &l, torsion, &o)
            .map_err(|e| core_error(e, "options"))?;
        to_js(&loci)
    }

    /// See `kneeConeAxes`.
    #[wasm_bindgen(js_name = kneeConeAxes, unchecked_return_type = "[Vec3, Vec3]")]
    pub fn knee_cone_axes(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_param_type = "YawPitchRoll")] ypr: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Vec3")] theta: JsValue,
    ) -> Result<JsValue, JsError> {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        let g = vertebra::pose_geometry_with_limits(&self.design, &l, &r, t);
        to_js(&g.knee_cone_axes.map(|a| [a.x, a.y, a.z]))
    }

    /// A workspace job of this design (`new Workspace(spec, limits, options)` without the spec).
    pub fn workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
    ) -> Result<WorkspaceHandle, JsError> {
        WorkspaceHandle::of(&self.design, &limits, &options)
    }

    /// See `computeWorkspace`.
    #[wasm_bindgen(js_name = computeWorkspace, unchecked_return_type = "WorkspaceData")]
    pub fn compute_workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
    ) -> Result<JsValue, JsError> {
        let w = WorkspaceHandle::of(&self.design, &limits, &options)?;
        budget::check_sweep(&w.options, &w.given, w.max_slices as f64)?;
        w.result()
    }
}

/// One torsion slice traced from `center` (polar plane (tilt cos azimuth, tilt sin azimuth)),
/// cold: what a page recomputes while a torsion slider moves. `null` when the centre itself is
/// not a valid pose.
#[wasm_bindgen(js_name = workspaceSlice, unchecked_return_type = "SliceData | null")]
pub fn workspace_slice(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
    #[wasm_bindgen(unchecked_param_type = "[number, number]")] center: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.workspace_slice(limits, torsion, center, options)
}

/// One torsion plane on a grid: validity, first broken constraint, det A and dexterity per
/// cell, as typed arrays (the paper's Figs. 19–20 planes with colour overlays).
#[wasm_bindgen(js_name = torsionMap, unchecked_return_type = "TorsionMapData")]
pub fn torsion_map(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MapOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.torsion_map(limits, torsion, options)
}

/// det A = 0 and det B = 0 in the plane `torsion` over the grid `options` (as `torsionMap`'s),
/// each grid-edge crossing refined by bisection (the paper's Figs. 7 and 8).
#[wasm_bindgen(js_name = singularLoci, unchecked_return_type = "SingularLoci")]
pub fn singular_loci(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] torsion: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "MapOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.singular_loci(limits, torsion, options)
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
    DesignHandle::new(design)?.knee_cone_axes(limits, ypr, theta)
}

/// The whole workspace at once (`new Workspace(...).result()`).
#[wasm_bindgen(js_name = computeWorkspace, unchecked_return_type = "WorkspaceData")]
pub fn compute_workspace(
    #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
) -> Result<JsValue, JsError> {
    DesignHandle::new(design)?.compute_workspace(limits, options)
}
