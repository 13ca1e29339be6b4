//! The workspace's typed-array outputs: slices, the whole sweep, meshes, maps and the joint
//! space, bulk data as typed arrays (the options and the loci are the core's own types).

use super::types::{Float32Array, Float64Array, Uint32Array, Uint8Array};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use vertebra::workspace::{self as ws, StopReason, WorkspaceOptions};
use vertebra::Constraint;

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
    pub non_star_rays: Uint32Array,
    /// T&T azimuth of each boundary point.
    pub azimuth: Float64Array,
    /// T&T tilt of each boundary point.
    pub tilt: Float64Array,
    /// tilt cos azimuth.
    pub x: Float64Array,
    /// tilt sin azimuth.
    pub y: Float64Array,
    /// The code (index in `constraintNames()`) of the constraint that stops each ray, 255 when
    /// the ray reaches tilt = π.
    pub bound_by: Uint8Array,
    /// θ1, θ2, θ3 of each boundary point, flat (3 per point): the joint space.
    pub joints: Float64Array,
    /// Area of the boundary polygon.
    pub area: f64,
    /// Its centroid: the next slice's centre.
    #[tsify(type = "[number, number]")]
    pub centroid: [f64; 2],
}

impl From<&ws::Slice> for SliceData {
    fn from(s: &ws::Slice) -> Self {
        let column =
            |f: fn(&ws::BoundaryPoint) -> f64| s.boundary.iter().map(f).collect::<Vec<_>>();
        SliceData {
            torsion: s.torsion,
            center: s.center,
            center_joints: s.center_joints,
            star_shaped: s.star_shaped,
            non_star_rays: s
                .non_star_rays
                .iter()
                .map(|&k| k as u32)
                .collect::<Vec<_>>()
                .into(),
            azimuth: column(|p| p.azimuth).into(),
            tilt: column(|p| p.tilt).into(),
            x: column(|p| p.x).into(),
            y: column(|p| p.y).into(),
            bound_by: s.bound_codes().into(),
            joints: s.joints.concat().into(),
            area: s.area,
            centroid: s.centroid,
        }
    }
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
    #[tsify(type = "Required<WorkspaceOptions>")]
    pub options: WorkspaceOptions,
}

impl From<&ws::Workspace> for WorkspaceData {
    fn from(w: &ws::Workspace) -> Self {
        WorkspaceData {
            slices: w.slices.iter().map(SliceData::from).collect(),
            torsion_range: w.torsion_range,
            joint_ranges: w.joint_ranges,
            joint_ranges_from_home: w.joint_ranges_from_home,
            star_shaped: w.star_shaped,
            stop_up: w.stop_up,
            stop_down: w.stop_down,
            home_joints: w.home_joints,
            options: w.options,
        }
    }
}

/// A closed triangle mesh: `positions` flat (x, y, z per vertex), `normals` per vertex,
/// `indices` three per triangle, outward.
#[derive(Clone, Debug, Serialize, Tsify)]
pub struct MeshData {
    /// Vertex positions, 3 per vertex.
    pub positions: Float64Array,
    /// Area-weighted vertex normals, 3 per vertex.
    pub normals: Float64Array,
    /// Triangle vertex indices, 3 per triangle.
    pub indices: Uint32Array,
}

impl From<&ws::Mesh> for MeshData {
    fn from(m: &ws::Mesh) -> Self {
        MeshData {
            positions: m.positions[..].into(),
            normals: m.vertex_normals().into(),
            indices: m.indices[..].into(),
        }
    }
}

/// A surface as the page draws it: `positions` in degrees and `normals` (area-weighted, unit) as
/// `Float32Array`s (what WebGL takes), `indices` three per triangle, outward.
#[derive(Clone, Debug, Serialize, Tsify)]
pub struct DisplayMesh {
    /// Vertex positions in degrees, 3 per vertex.
    pub positions: Float32Array,
    /// Unit vertex normals, 3 per vertex.
    pub normals: Float32Array,
    /// Triangle vertex indices, 3 per triangle.
    pub indices: Uint32Array,
}

impl From<&ws::Mesh> for DisplayMesh {
    /// `m` in radians, drawn in degrees (the normals of the scaled mesh: the same directions).
    fn from(m: &ws::Mesh) -> Self {
        let deg = m.scaled(180.0 / std::f64::consts::PI);
        let f32s = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();
        DisplayMesh {
            positions: f32s(&deg.positions).into(),
            normals: f32s(&deg.vertex_normals()).into(),
            indices: deg.indices[..].into(),
        }
    }
}

/// Both surfaces of a workspace as the page draws them ([`DisplayMesh`]).
#[derive(Clone, Debug, Serialize, Tsify)]
pub struct DisplayMeshes {
    /// The boundary surface in (x, y, torsion) (Fig. 18).
    pub workspace: DisplayMesh,
    /// The joint-space surface θ − home (Fig. 21).
    pub joints: DisplayMesh,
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
    pub valid: Uint8Array,
    /// Code of the first broken constraint (index in `constraintNames()`), 255 where valid.
    pub first_broken: Uint8Array,
    /// det A of the home-mode solution, NaN where unreachable.
    pub det_a: Float64Array,
    /// 1/κ(J⁻¹) (dexterity, 0 at singularities and where unreachable).
    pub inverse_condition: Float64Array,
}

impl From<&ws::TorsionMap> for TorsionMapData {
    fn from(m: &ws::TorsionMap) -> Self {
        TorsionMapData {
            torsion: m.torsion,
            resolution: m.options.resolution,
            extent: m.options.extent,
            center: m.options.center,
            valid: m
                .valid
                .iter()
                .map(|&v| u8::from(v))
                .collect::<Vec<_>>()
                .into(),
            first_broken: m.first_broken[..].into(),
            det_a: m.det_a[..].into(),
            inverse_condition: m.inverse_condition[..].into(),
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
    pub joints: Float64Array,
    /// The torsion of each point's slice (1 per point).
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
