//! The `Design` handle's workspace operations (the paper's last section, Figs. 7–8, 16, 18–21):
//! one slice, torsion-plane maps, singularity loci, knee cone axes and workspace jobs, each
//! with its free function ([`design_exports!`]).

use super::handle::DesignHandle;
use super::workspace::{workspace_options, WorkspaceHandle};
use super::workspace_types::{SliceData, TorsionMapData};
use super::{budget, core_error, field_error, finite_array, number, to_js, valid_or_default};
use vertebra::workspace as ws;
use wasm_bindgen::prelude::*;

/// A torsion plane's arguments: the limits, the torsion and the map options (`undefined` or
/// `null`: every default).
fn plane(
    limits: &JsValue,
    torsion: &JsValue,
    options: &JsValue,
) -> Result<(vertebra::Limits, f64, ws::MapOptions), JsError> {
    Ok((
        super::limits(limits)?,
        number(torsion, "torsion")?,
        valid_or_default(options, "options", ws::MapOptions::validate)?,
    ))
}

design_exports! {
    #[doc = " One torsion slice traced from `center` (polar plane (tilt cos azimuth, tilt sin"]
    #[doc = " azimuth)), cold: what a page recomputes while a torsion slider moves. `null` when the"]
    #[doc = " centre itself is not a valid pose."]
    fn workspace_slice as workspaceSlice(
        &self, limits: "Limits", torsion: "number", center: "[number, number]";
        options: "WorkspaceOptions"
    ) -> "SliceData | null" {
        let l = super::limits(&limits)?;
        let torsion = number(&torsion, "torsion")?;
        let center = finite_array::<2>(&center, "center")?;
        let (o, given) = workspace_options(&options)?;
        budget::check(&o, &given, false)?;
        let slice = ws::compute_slice(&self.design, &l, torsion, center, &o)
            .map_err(|e| field_error(e, &["torsion", "center", "limits"], "options"))?;
        match slice {
            Some(s) => to_js(&SliceData::from(&s)),
            None => Ok(JsValue::NULL),
        }
    }

    #[doc = " One torsion plane on a grid: validity, first broken constraint, det A and dexterity per"]
    #[doc = " cell, as typed arrays (the paper's Figs. 19–20 planes with colour overlays)."]
    fn torsion_map as torsionMap(
        &self, limits: "Limits", torsion: "number"; options: "MapOptions"
    ) -> "TorsionMapData" {
        let (l, torsion, o) = plane(&limits, &torsion, &options)?;
        let map =
            ws::torsion_map(&self.design, &l, torsion, &o).map_err(|e| core_error(e, "options"))?;
        to_js(&TorsionMapData::from(&map))
    }

    #[doc = " det A = 0 and det B = 0 in the plane `torsion` over the grid `options` (as `torsionMap`'s),"]
    #[doc = " each grid-edge crossing refined by bisection (the paper's Figs. 7 and 8)."]
    fn singular_loci as singularLoci(
        &self, limits: "Limits", torsion: "number"; options: "MapOptions"
    ) -> "SingularLoci" {
        let (l, torsion, o) = plane(&limits, &torsion, &options)?;
        let loci = ws::singular_loci(&self.design, &l, torsion, &o)
            .map_err(|e| core_error(e, "options"))?;
        to_js(&loci)
    }

    #[doc = " The knee cone axes at B_1, B_2 for orientation `ypr` and joints `theta`, with the limits'"]
    #[doc = " knee-cone rotation applied (`poseGeometry`'s `kneeConeAxes` are those of rotation 0;"]
    #[doc = " Fig. 16)."]
    fn knee_cone_axes as kneeConeAxes(
        &self, limits: "Limits", ypr: "YawPitchRoll", theta: "Vec3"
    ) -> "[Vec3, Vec3]" {
        let l = super::limits(&limits)?;
        let r = super::ypr(&ypr, "ypr")?.to_rotation();
        let t = super::theta(&theta)?;
        let g = vertebra::pose_geometry_with_limits(&self.design, &l, &r, t);
        to_js(&g.knee_cone_axes.map(|a| [a.x, a.y, a.z]))
    }

    #[doc = " The whole workspace at once (`new Workspace(...).result()`)."]
    fn compute_workspace as computeWorkspace(
        &self, limits: "Limits"; options: "WorkspaceOptions"
    ) -> "WorkspaceData" {
        let w = WorkspaceHandle::of(&self.design, &limits, &options)?;
        budget::check_sweep(&w.options, &w.given, w.max_slices as f64)?;
        w.result()
    }
}

#[wasm_bindgen(js_class = Design)]
impl DesignHandle {
    /// A workspace job of this design (`new Workspace(spec, limits, options)` without the spec).
    pub fn workspace(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
    ) -> Result<WorkspaceHandle, JsError> {
        WorkspaceHandle::of(&self.design, &limits, &options)
    }
}
