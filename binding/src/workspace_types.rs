//! The JS-side shapes of the workspace: options in, slices, maps and meshes out, bulk data as
//! typed arrays (`serde_wasm_bindgen::preserve` hands them through the serializer as they are).

use js_sys::{Float64Array, Uint32Array, Uint8Array};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use vertebra::workspace as ws;
use vertebra::Constraint;
use wasm_bindgen::JsError;

/// How finely the workspace is computed, radians; a missing field takes its default
/// (`defaultWorkspaceOptions()`). Besides each field's range, one slice may take at most 5·10⁷
/// pose checks (about rays × 480, plus the star-shape scan) and a `Workspace` sweep may store at
/// most 2·10⁶ boundary points (slices × rays); larger options are refused naming a field.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct WorkspaceOptions {
    /// Distance between torsion slices, in [1e-4, π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub torsion_step: Option<f64>,
    /// Rays per slice, a whole number from 3 to 100000.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub rays: Option<f64>,
    /// Width of each ray's final bracket, in [1e-9, 0.1].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub tolerance: Option<f64>,
    /// Step of the star-shape scan, 0 (off) or in [tolerance, 1]; when absent, the larger of 2°
    /// and `tolerance`.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub star_scan_step: Option<f64>,
    /// How far beyond each ray's boundary the star-shape scan looks, in [0, 2π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub star_scan_extent: Option<f64>,
    /// Largest |torsion| computed, in (0, π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub max_torsion: Option<f64>,
    /// Work budget (pose checks plus output numbers), in [1, 1e12]; default 1e8.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub max_work: Option<f64>,
}

/// The grid of a torsion map over the polar plane; missing fields take their defaults
/// (101 × 101 cells, ±60°, centred on home).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct MapOptions {
    /// Cells per side, a whole number from 1 to 2000.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub resolution: Option<f64>,
    /// Half-width of the square grid, radians, in (0, π].
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub extent: Option<f64>,
    /// Centre of the grid in the polar plane.
    #[tsify(optional, type = "[number, number]")]
    #[serde(default, deserialize_with = "optional_pair")]
    pub center: Option<[f64; 2]>,
    /// Work budget (pose checks plus output numbers), in [1, 1e12]; default 1e8.
    #[tsify(optional)]
    #[serde(default, deserialize_with = "super::types::present")]
    pub max_work: Option<f64>,
}

fn optional_pair<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<[f64; 2]>, D::Error> {
    super::types::fixed(d).map(Some)
}

/// A whole number in `[0, 2^32)`, naming `field` otherwise.
fn count(x: f64, field: &str) -> Result<usize, JsError> {
    if x.is_finite() && x.fract() == 0.0 && (0.0..4_294_967_296.0).contains(&x) {
        Ok(x as usize)
    } else {
        Err(JsError::new(&format!(
            "{field}: must be a whole number, got {x}"
        )))
    }
}

impl WorkspaceOptions {
    /// The core options, validated; errors name `options.<field>`.
    pub fn to_core(self) -> Result<ws::WorkspaceOptions, JsError> {
        let d = ws::WorkspaceOptions::default();
        let o = ws::WorkspaceOptions {
            torsion_step: self.torsion_step.unwrap_or(d.torsion_step),
            rays: self.rays.map_or(Ok(d.rays), |r| count(r, "options.rays"))?,
            tolerance: self.tolerance.unwrap_or(d.tolerance),
            // Absent, the scan step follows a coarse tolerance (it may not be finer), so that
            // `{tolerance: 0.1}` alone is accepted and an error names only fields given.
            star_scan_step: self.star_scan_step.unwrap_or_else(|| {
                d.star_scan_step
                    .max(self.tolerance.unwrap_or(d.tolerance))
                    .min(1.0)
            }),
            star_scan_extent: self.star_scan_extent.unwrap_or(d.star_scan_extent),
            max_torsion: self.max_torsion.unwrap_or(d.max_torsion),
            max_work: self.max_work.unwrap_or(d.max_work),
        };
        o.validate().map_err(|e| super::core_error(e, "options"))
    }
}

impl From<ws::WorkspaceOptions> for WorkspaceOptions {
    fn from(o: ws::WorkspaceOptions) -> Self {
        WorkspaceOptions {
            torsion_step: Some(o.torsion_step),
            rays: Some(o.rays as f64),
            tolerance: Some(o.tolerance),
            star_scan_step: Some(o.star_scan_step),
            star_scan_extent: Some(o.star_scan_extent),
            max_torsion: Some(o.max_torsion),
            max_work: Some(o.max_work),
        }
    }
}

impl MapOptions {
    /// The core options, validated; errors name `options.<field>`.
    pub fn to_core(self) -> Result<ws::MapOptions, JsError> {
        let d = ws::MapOptions::default();
        let o = ws::MapOptions {
            resolution: self
                .resolution
                .map_or(Ok(d.resolution), |r| count(r, "options.resolution"))?,
            extent: self.extent.unwrap_or(d.extent),
            center: self.center.unwrap_or(d.center),
            max_work: self.max_work.unwrap_or(d.max_work),
        };
        o.validate().map_err(|e| super::core_error(e, "options"))
    }
}

/// One torsion slice: the boundary as parallel typed arrays, one entry per ray (ray k at angle
/// 2πk/rays from the centre).
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SliceData {
    /// The torsion of the plane.
    pub torsion: f64,
    /// The centre the rays start from, polar plane.
    #[tsify(type = "[number, number]")]
    pub center: [f64; 2],
    /// Home-working-mode joints at the centre.
    #[tsify(type = "Vec3")]
    pub center_joints: [f64; 3],
    /// No ray leaves and re-enters the valid set.
    pub star_shaped: bool,
    /// The rays that leave and re-enter.
    #[tsify(type = "Uint32Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub non_star_rays: Uint32Array,
    /// T&T azimuth of each boundary point.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub azimuth: Float64Array,
    /// T&T tilt of each boundary point.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub tilt: Float64Array,
    /// tilt cos azimuth.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub x: Float64Array,
    /// tilt sin azimuth.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub y: Float64Array,
    /// The code (index in `constraintNames()`) of the constraint that stops each ray, 255 when
    /// the ray reaches tilt = π.
    #[tsify(type = "Uint8Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub bound_by: Uint8Array,
    /// θ1, θ2, θ3 of each boundary point, flat (3 per point): the joint space.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub joints: Float64Array,
    /// Area of the boundary polygon.
    pub area: f64,
    /// Its centroid: the next slice's centre.
    #[tsify(type = "[number, number]")]
    pub centroid: [f64; 2],
}

impl From<&ws::Slice> for SliceData {
    fn from(s: &ws::Slice) -> Self {
        let column = |f: fn(&ws::BoundaryPoint) -> f64| {
            Float64Array::from(&s.boundary.iter().map(f).collect::<Vec<_>>()[..])
        };
        let rays: Vec<u32> = s.non_star_rays.iter().map(|&k| k as u32).collect();
        let joints: Vec<f64> = s.joints.iter().flatten().copied().collect();
        SliceData {
            torsion: s.torsion,
            center: s.center,
            center_joints: s.center_joints,
            star_shaped: s.star_shaped,
            non_star_rays: Uint32Array::from(&rays[..]),
            azimuth: column(|p| p.azimuth),
            tilt: column(|p| p.tilt),
            x: column(|p| p.x),
            y: column(|p| p.y),
            bound_by: Uint8Array::from(&s.bound_codes()[..]),
            joints: Float64Array::from(&joints[..]),
            area: s.area,
            centroid: s.centroid,
        }
    }
}

/// Why the sweep stopped going up (or down) in torsion.
#[derive(Clone, Copy, Debug, Serialize, Tsify)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum StopReason {
    CenterInvalid,
    TorsionLimit,
}

/// The whole workspace: slices by increasing torsion and what they sum up to.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct WorkspaceData {
    /// Slices by increasing torsion (empty when home itself is invalid).
    pub slices: Vec<SliceData>,
    /// [min, max] torsion of the slices.
    #[tsify(type = "[number, number] | null")]
    pub torsion_range: Option<[f64; 2]>,
    /// [min, max] of θ1, θ2, θ3 over the boundary (θ3 = yaw, absolute): the joint space.
    #[tsify(type = "[[number, number], [number, number], [number, number]] | null")]
    pub joint_ranges: Option<[[f64; 2]; 3]>,
    /// The same relative to the home joints.
    #[tsify(type = "[[number, number], [number, number], [number, number]] | null")]
    pub joint_ranges_from_home: Option<[[f64; 2]; 3]>,
    /// Every slice is star-shaped.
    pub star_shaped: bool,
    /// Why the upward sweep stopped.
    pub stop_up: StopReason,
    /// Why the downward sweep stopped.
    pub stop_down: StopReason,
    /// The design's home joints.
    #[tsify(type = "Vec3")]
    pub home_joints: [f64; 3],
    /// The options used (all fields filled in).
    pub options: WorkspaceOptions,
}

fn stop(s: ws::StopReason) -> StopReason {
    match s {
        ws::StopReason::CenterInvalid => StopReason::CenterInvalid,
        ws::StopReason::TorsionLimit => StopReason::TorsionLimit,
    }
}

impl From<&ws::Workspace> for WorkspaceData {
    fn from(w: &ws::Workspace) -> Self {
        WorkspaceData {
            slices: w.slices.iter().map(SliceData::from).collect(),
            torsion_range: w.torsion_range,
            joint_ranges: w.joint_ranges,
            joint_ranges_from_home: w.joint_ranges_from_home,
            star_shaped: w.star_shaped,
            stop_up: stop(w.stop_up),
            stop_down: stop(w.stop_down),
            home_joints: w.home_joints,
            options: w.options.into(),
        }
    }
}

/// A closed triangle mesh: `positions` flat (x, y, z per vertex), `normals` per vertex,
/// `indices` three per triangle, outward.
#[derive(Clone, Debug, Serialize, Tsify)]
pub struct MeshData {
    /// Vertex positions, 3 per vertex.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub positions: Float64Array,
    /// Area-weighted vertex normals, 3 per vertex.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub normals: Float64Array,
    /// Triangle vertex indices, 3 per triangle.
    #[tsify(type = "Uint32Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub indices: Uint32Array,
}

impl From<&ws::Mesh> for MeshData {
    fn from(m: &ws::Mesh) -> Self {
        MeshData {
            positions: Float64Array::from(&m.positions[..]),
            normals: Float64Array::from(&m.vertex_normals()[..]),
            indices: Uint32Array::from(&m.indices[..]),
        }
    }
}

/// One torsion plane sampled on a grid (row-major, row = y, column = x; cell (col, row) at
/// centre − extent + (col + ½, row + ½)·2·extent/resolution).
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct TorsionMapData {
    /// The torsion of the plane.
    pub torsion: f64,
    /// Cells per side.
    pub resolution: usize,
    /// Half-width of the grid.
    pub extent: f64,
    /// Centre of the grid.
    #[tsify(type = "[number, number]")]
    pub center: [f64; 2],
    /// 1 where the pose is valid, 0 elsewhere.
    #[tsify(type = "Uint8Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub valid: Uint8Array,
    /// Code of the first broken constraint (index in `constraintNames()`), 255 where valid.
    #[tsify(type = "Uint8Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub first_broken: Uint8Array,
    /// det A of the home-mode solution, NaN where unreachable.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub det_a: Float64Array,
    /// 1/κ(J⁻¹) (dexterity, 0 at singularities and where unreachable).
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub inverse_condition: Float64Array,
}

impl From<&ws::TorsionMap> for TorsionMapData {
    fn from(m: &ws::TorsionMap) -> Self {
        let valid: Vec<u8> = m.valid.iter().map(|&v| u8::from(v)).collect();
        TorsionMapData {
            torsion: m.torsion,
            resolution: m.options.resolution,
            extent: m.options.extent,
            center: m.options.center,
            valid: Uint8Array::from(&valid[..]),
            first_broken: Uint8Array::from(&m.first_broken[..]),
            det_a: Float64Array::from(&m.det_a[..]),
            inverse_condition: Float64Array::from(&m.inverse_condition[..]),
        }
    }
}

/// The code of "no constraint" in `boundBy` and `firstBroken`.
pub const NO_CONSTRAINT: u8 = 255;
const _: () = assert!(Constraint::ALL.len() < NO_CONSTRAINT as usize);

/// Which surface of a workspace to mesh.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, Tsify)]
#[serde(rename_all = "snake_case")]
pub enum Surface {
    /// The boundary surface in (x, y, torsion) = (tilt cos azimuth, tilt sin azimuth, torsion),
    /// the paper's Fig. 18.
    Workspace,
    /// The joint-space surface θ − home, the paper's Fig. 21.
    Joints,
}

/// The joint space: the boundary mapped through the home-working-mode inverse (Fig. 21).
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct JointSpace {
    /// θ1, θ2, θ3 of every boundary point, flat (3 per point), slices by increasing torsion.
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub joints: Float64Array,
    /// The torsion of each point's slice (1 per point).
    #[tsify(type = "Float64Array")]
    #[serde(with = "serde_wasm_bindgen::preserve")]
    pub torsion: Float64Array,
    /// [min, max] of θ1, θ2, θ3 (absolute).
    #[tsify(type = "[[number, number], [number, number], [number, number]] | null")]
    pub ranges: Option<[[f64; 2]; 3]>,
    /// The same relative to the home joints.
    #[tsify(type = "[[number, number], [number, number], [number, number]] | null")]
    pub ranges_from_home: Option<[[f64; 2]; 3]>,
    /// The design's home joints.
    #[tsify(type = "Vec3")]
    pub home_joints: [f64; 3],
}

impl super::types::Fields for WorkspaceOptions {
    const FIELDS: &'static [&'static str] = &[
        "torsionStep",
        "rays",
        "tolerance",
        "starScanStep",
        "starScanExtent",
        "maxTorsion",
        "maxWork",
    ];
}
impl super::types::Fields for MapOptions {
    const FIELDS: &'static [&'static str] = &["resolution", "extent", "center", "maxWork"];
}
