//! Closed triangle meshes of the workspace surface (Fig. 18) and of the joint-space boundary
//! (Fig. 21), with the paper's "security distance" as an offset along vertex normals.

use super::Workspace;
use crate::closed_form::wrap;
use rings::{interpolate, ring_points, slice_samples, Samples};
use std::collections::HashMap;

mod rings;
#[cfg(test)]
mod tests;

/// An indexed triangle mesh in typed-array form: `positions` = [x0, y0, z0, x1, …],
/// `indices` = three vertex indices per triangle, counter-clockwise seen from outside.
///
/// ```
/// use vertebra::workspace::Mesh;
/// // a tetrahedron
/// let m = Mesh {
///     positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
///     indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
/// };
/// assert!(m.is_closed() && m.is_consistently_oriented());
/// assert!((m.signed_volume() - 1.0 / 6.0).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Mesh {
    /// Vertex coordinates, three per vertex.
    pub positions: Vec<f64>,
    /// Vertex indices, three per triangle.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// The number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// Vertex `i`.
    pub fn vertex(&self, i: usize) -> [f64; 3] {
        [
            self.positions[3 * i],
            self.positions[3 * i + 1],
            self.positions[3 * i + 2],
        ]
    }

    /// The triangles as vertex-index triples.
    pub fn triangles(&self) -> impl Iterator<Item = [usize; 3]> + '_ {
        self.indices
            .chunks_exact(3)
            .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
    }

    /// Σ v0·(v1 × v2)/6 over the triangles: the enclosed volume, positive when the normals
    /// point outward.
    pub fn signed_volume(&self) -> f64 {
        self.triangles()
            .map(|[a, b, c]| {
                let (p, q, r) = (self.vertex(a), self.vertex(b), self.vertex(c));
                p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                    + p[2] * (q[0] * r[1] - q[1] * r[0])
            })
            .sum::<f64>()
            / 6.0
    }

    fn directed_edges(&self) -> HashMap<(usize, usize), usize> {
        let mut edges = HashMap::with_capacity(self.indices.len());
        for [a, b, c] in self.triangles() {
            for e in [(a, b), (b, c), (c, a)] {
                *edges.entry(e).or_insert(0) += 1;
            }
        }
        edges
    }

    /// True when every edge is shared by exactly two triangles (a closed, manifold-edged
    /// surface).
    pub fn is_closed(&self) -> bool {
        let mut undirected: HashMap<(usize, usize), usize> = HashMap::new();
        for ((a, b), n) in self.directed_edges() {
            *undirected.entry((a.min(b), a.max(b))).or_insert(0) += n;
        }
        undirected.values().all(|&n| n == 2)
    }

    /// True when every edge is used once in each direction by its two triangles: the
    /// triangles' orientations agree.
    pub fn is_consistently_oriented(&self) -> bool {
        let edges = self.directed_edges();
        edges
            .iter()
            .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1))
    }

    /// Per-vertex normals: the area-weighted sum of the adjacent triangles' normals,
    /// normalised (zero for a vertex whose triangles are all degenerate); flat [nx, ny, nz, …].
    pub fn vertex_normals(&self) -> Vec<f64> {
        let mut n = vec![0.0; self.positions.len()];
        for [a, b, c] in self.triangles() {
            let f = face_normal(self.vertex(a), self.vertex(b), self.vertex(c));
            for v in [a, b, c] {
                for k in 0..3 {
                    n[3 * v + k] += f[k];
                }
            }
        }
        for v in n.chunks_exact_mut(3) {
            let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if len > 0.0 {
                v.iter_mut().for_each(|x| *x /= len);
            }
        }
        n
    }

    /// Every vertex moved `distance` along its vertex normal: outward when positive, inward
    /// (the paper's "security distance", Fig. 21) when negative. This is a per-vertex offset,
    /// exact for smooth parts and approximate at creases (the rim of the caps), where it may
    /// fold for a distance comparable to the local feature size.
    ///
    /// ```
    /// use vertebra::workspace::Mesh;
    /// let m = Mesh {
    ///     positions: vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
    ///     indices: vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3],
    /// };
    /// assert!(m.offset(0.1).signed_volume() > m.signed_volume());
    /// assert!(m.offset(-0.05).signed_volume() < m.signed_volume());
    /// ```
    pub fn offset(&self, distance: f64) -> Mesh {
        let n = self.vertex_normals();
        Mesh {
            positions: self
                .positions
                .iter()
                .zip(&n)
                .map(|(p, n)| p + distance * n)
                .collect(),
            indices: self.indices.clone(),
        }
    }

    /// Every coordinate multiplied by `factor` (e.g. 180/π for a mesh in degrees).
    pub fn scaled(&self, factor: f64) -> Mesh {
        Mesh {
            positions: self.positions.iter().map(|p| p * factor).collect(),
            indices: self.indices.clone(),
        }
    }

    fn flip(&mut self) {
        for t in self.indices.chunks_exact_mut(3) {
            t.swap(1, 2);
        }
    }
}

/// The (unnormalised, twice the area) normal (q − p) × (r − p).
pub(crate) fn face_normal(p: [f64; 3], q: [f64; 3], r: [f64; 3]) -> [f64; 3] {
    let u = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
    let v = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// A closed tube: rings of equal length stacked bottom to top, each counter-clockwise seen
/// from the top, joined by quads (two triangles) ray to ray and closed by a fan from
/// `caps[0]` below the first ring and `caps[1]` above the last.
fn tube(rings: &[Vec<[f64; 3]>], caps: [[f64; 3]; 2]) -> Mesh {
    let m = rings.len();
    let Some(n) = rings.first().map(Vec::len) else {
        return Mesh::default();
    };
    let mut positions = Vec::with_capacity(3 * (m * n + 2));
    for ring in rings {
        ring.iter().for_each(|p| positions.extend_from_slice(p));
    }
    positions.extend_from_slice(&caps[0]);
    positions.extend_from_slice(&caps[1]);
    let id = |j: usize, k: usize| (j * n + k % n) as u32;
    let (bottom, top) = ((m * n) as u32, (m * n + 1) as u32);
    let mut indices = Vec::with_capacity(6 * n * m);
    for j in 0..m.saturating_sub(1) {
        for k in 0..n {
            let (a, b, c, d) = (id(j, k), id(j, k + 1), id(j + 1, k + 1), id(j + 1, k));
            indices.extend_from_slice(&[a, b, c, a, c, d]);
        }
    }
    for k in 0..n {
        indices.extend_from_slice(&[bottom, id(0, k + 1), id(0, k)]);
        indices.extend_from_slice(&[top, id(m - 1, k), id(m - 1, k + 1)]);
    }
    Mesh { positions, indices }
}

/// The workspace surface of Fig. 18, (x, y, z) = (tilt cos azimuth, tilt sin azimuth,
/// torsion) in radians: the slices' boundaries, each resampled at as many points as it has
/// rays evenly in arc length from an aligned start (see `rings::arc_samples`: joining the raw rays
/// would twist the tube where the slice centres jump), joined point to point, closed by flat
/// caps on the lowest and highest slices (fans from their centres), normals outward. Every
/// vertex lies on its slice's boundary polygon. Empty without slices.
///
/// ```
/// use vertebra::{workspace::{compute_workspace, workspace_surface, WorkspaceOptions}, Design, Limits};
/// let w = compute_workspace(&Design::default(), &Limits::default(), &WorkspaceOptions { rays: 36, ..Default::default() }).unwrap();
/// let m = workspace_surface(&w);
/// assert_eq!(m.vertex_count(), 36 * w.slices.len() + 2);
/// assert!(m.is_closed() && m.is_consistently_oriented() && m.signed_volume() > 0.0);
/// ```
pub fn workspace_surface(workspace: &Workspace) -> Mesh {
    let samples = slice_samples(workspace, ring_points(workspace, usize::MAX));
    workspace_mesh(workspace, &samples)
}

fn workspace_mesh(workspace: &Workspace, samples: &[Samples]) -> Mesh {
    let s = &workspace.slices;
    let rings: Vec<Vec<[f64; 3]>> = s
        .iter()
        .zip(samples)
        .map(|(s, at)| {
            let xy: Vec<[f64; 2]> = s.boundary.iter().map(|p| [p.x, p.y]).collect();
            interpolate(&xy, at)
                .into_iter()
                .map(|[x, y]| [x, y, s.torsion])
                .collect()
        })
        .collect();
    let (Some(lo), Some(hi)) = (s.first(), s.last()) else {
        return Mesh::default();
    };
    tube(
        &rings,
        [
            [lo.center[0], lo.center[1], lo.torsion],
            [hi.center[0], hi.center[1], hi.torsion],
        ],
    )
}

/// The joint-space boundary of Fig. 21: the same triangulation as [`workspace_surface`] (the
/// same samples of each slice's boundary) with each vertex mapped through the
/// home-working-mode inverse, coordinates (θ1, θ2, θ3) − home joints in radians (wrapped to
/// (−π, π]; the paper's θ3 is measured from home), interpolated between the boundary points'
/// joints like the samples between the points, caps fanned from the end slices' centres. The
/// map from orientations to joints is one-to-one in the working mode, so the surface stays
/// closed; its orientation is made outward (positive volume). Empty without slices.
///
/// ```
/// use vertebra::{workspace::{compute_workspace, joint_surface, WorkspaceOptions}, Design, Limits};
/// let w = compute_workspace(&Design::default(), &Limits::default(), &WorkspaceOptions { rays: 36, ..Default::default() }).unwrap();
/// let m = joint_surface(&w);
/// assert!(m.is_closed() && m.is_consistently_oriented() && m.signed_volume() > 0.0);
/// ```
pub fn joint_surface(workspace: &Workspace) -> Mesh {
    let samples = slice_samples(workspace, ring_points(workspace, usize::MAX));
    joint_mesh(workspace, &samples)
}

fn joint_mesh(workspace: &Workspace, samples: &[Samples]) -> Mesh {
    let home = workspace.home_joints;
    let rel = |t: &[f64; 3]| [0, 1, 2].map(|i| wrap(t[i] - home[i]));
    let s = &workspace.slices;
    let rings: Vec<Vec<[f64; 3]>> = s
        .iter()
        .zip(samples)
        .map(|(s, at)| {
            let joints: Vec<[f64; 3]> = s.joints.iter().map(rel).collect();
            interpolate(&joints, at)
        })
        .collect();
    let (Some(lo), Some(hi)) = (s.first(), s.last()) else {
        return Mesh::default();
    };
    let mut mesh = tube(&rings, [rel(&lo.center_joints), rel(&hi.center_joints)]);
    if mesh.signed_volume() < 0.0 {
        mesh.flip();
    }
    mesh
}

/// Both surfaces, [`workspace_surface`] (Fig. 18) and [`joint_surface`] (Fig. 21), with
/// `samples` points per ring instead of one per ray: each slice's boundary resampled at
/// `samples` points evenly in arc length from the same aligned start, the rings turned and
/// joined, the caps fanned, exactly as those (at `samples` ≥ the rays they are those meshes;
/// `samples` is taken between 3 and the rays). Fewer points draw faster: the page shows 120 of
/// the paper resolution's 360 rays, on a volume within 1 % of the full one. The two meshes
/// share the samples, computed once.
///
/// ```
/// use vertebra::{workspace::{compute_workspace, joint_surface, sampled_surfaces, workspace_surface, WorkspaceOptions}, Design, Limits};
/// let w = compute_workspace(&Design::default(), &Limits::default(), &WorkspaceOptions { rays: 36, ..Default::default() }).unwrap();
/// let [full, joints] = sampled_surfaces(&w, 36);
/// assert_eq!((full, joints), (workspace_surface(&w), joint_surface(&w)));
/// let [m, j] = sampled_surfaces(&w, 12);
/// assert_eq!(m.vertex_count(), 12 * w.slices.len() + 2);
/// assert!(m.is_closed() && m.is_consistently_oriented() && m.signed_volume() > 0.0);
/// assert!(j.is_closed() && j.is_consistently_oriented() && j.signed_volume() > 0.0);
/// ```
pub fn sampled_surfaces(workspace: &Workspace, samples: usize) -> [Mesh; 2] {
    let at = slice_samples(workspace, ring_points(workspace, samples));
    [workspace_mesh(workspace, &at), joint_mesh(workspace, &at)]
}
