//! Closed triangle meshes of the workspace surface (Fig. 18) and of the joint-space boundary
//! (Fig. 21), with the paper's "security distance" as an offset along vertex normals.

use super::Workspace;
use crate::closed_form::wrap;
use std::collections::HashMap;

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

/// Where a ring's samples fall: for each, the boundary point it starts from and the fraction
/// of the way to the next one (`(k, s)`: the point is `(1 − s)·p_k + s·p_{k+1}`).
type Samples = Vec<(usize, f64)>;

/// `n` samples of the closed polygon `ring`, evenly spaced in arc length, starting where the ray
/// from the polygon's area centroid along +x leaves it (its outermost crossing; the rightmost
/// vertex if it crosses none).
///
/// Why: each slice's rays are cast from that slice's own centre, and the centres jump (the
/// ψ = 0 slice is traced from the home pose, its neighbours from its centroid, ≈ 12° away on
/// the default design), so "ray k" of two neighbouring slices can hit far-apart parts of the
/// boundary. Joining them ray to ray twisted the tube into thin flaps (mid-height) and
/// zigzags (the small top and bottom slices, where a centre shift is large against the
/// slice). Samples at the same fraction of arc length from an aligned start match points that
/// correspond along the boundary, whatever the centres.
fn arc_samples(ring: &[[f64; 2]], n: usize) -> Samples {
    let m = ring.len();
    if m == 0 || n == 0 {
        return Vec::new();
    }
    let (c, _) = centroid(ring);
    // The start: the outermost crossing of the +x ray from the centroid.
    let mut start: Option<(usize, f64, f64)> = None; // (edge, s, t along the ray)
    for k in 0..m {
        let (p, q) = (ring[k], ring[(k + 1) % m]);
        let (dy0, dy1) = (p[1] - c[1], q[1] - c[1]);
        if (dy0 < 0.0) == (dy1 < 0.0) || dy0 == dy1 {
            continue;
        }
        let s = dy0 / (dy0 - dy1);
        let t = p[0] + s * (q[0] - p[0]) - c[0];
        let further = match start {
            Some((_, _, best)) => t > best,
            None => true,
        };
        if t >= 0.0 && further {
            start = Some((k, s, t));
        }
    }
    let (k0, s0) = match start {
        Some((k, s, _)) => (k, s),
        None => {
            let k = (0..m)
                .max_by(|&a, &b| ring[a][0].total_cmp(&ring[b][0]))
                .unwrap_or(0);
            (k, 0.0)
        }
    };
    let len = |k: usize| {
        let (p, q) = (ring[k % m], ring[(k + 1) % m]);
        (q[0] - p[0]).hypot(q[1] - p[1])
    };
    let total: f64 = (0..m).map(len).sum();
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return (0..n).map(|i| (i * m / n, 0.0)).collect();
    }
    // Walk the edges from the start, placing a sample every total/n of arc length.
    let mut out = Vec::with_capacity(n);
    let mut edge = k0;
    let mut along = s0 * len(k0); // arc length from the start of `edge` to the walker
    let mut walked = 0.0; // arc length from the start point
    let mut remaining_on_edge = len(k0) - along;
    for i in 0..n {
        let target = total * i as f64 / n as f64;
        while walked + remaining_on_edge < target && edge < k0 + m {
            walked += remaining_on_edge;
            edge += 1;
            along = 0.0;
            remaining_on_edge = len(edge);
        }
        let l = len(edge);
        let a = along + (target - walked);
        let s = if l > 0.0 {
            (a / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push((edge % m, s));
    }
    out
}

/// The area centroid of a closed polygon (shoelace); the vertex mean when its area is zero.
fn centroid(ring: &[[f64; 2]]) -> ([f64; 2], f64) {
    let m = ring.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..m {
        let (p, q) = (ring[k], ring[(k + 1) % m]);
        let cross = p[0] * q[1] - q[0] * p[1];
        a2 += cross;
        cx += (p[0] + q[0]) * cross;
        cy += (p[1] + q[1]) * cross;
    }
    if a2.abs() > 1e-300 {
        ([cx / (3.0 * a2), cy / (3.0 * a2)], 0.5 * a2)
    } else {
        let n = m.max(1) as f64;
        (
            [
                ring.iter().map(|p| p[0]).sum::<f64>() / n,
                ring.iter().map(|p| p[1]).sum::<f64>() / n,
            ],
            0.0,
        )
    }
}

/// The samples of every slice's boundary (one ring per slice, as many samples as rays), each
/// ring's start turned (a cyclic shift of its samples) to match the previous ring's best in
/// least squares: near the ends of the sweep a small slice's "+x" start is not stable.
fn slice_samples(workspace: &Workspace) -> Vec<Samples> {
    let mut out: Vec<Samples> = Vec::with_capacity(workspace.slices.len());
    let mut previous: Option<Vec<[f64; 2]>> = None;
    for s in &workspace.slices {
        let ring: Vec<[f64; 2]> = s.boundary.iter().map(|p| [p.x, p.y]).collect();
        let mut at = arc_samples(&ring, ring.len());
        let points = interpolate(&ring, &at);
        if let Some(prev) = previous.as_ref().filter(|p| p.len() == points.len()) {
            let n = points.len();
            let cost = |shift: usize| -> f64 {
                (0..n)
                    .map(|k| {
                        let (p, q) = (prev[k], points[(k + shift) % n]);
                        (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
                    })
                    .sum()
            };
            // Each shift's cost once (the first of equal minima, as `min_by` on the costs).
            let best = (0..n)
                .map(|shift| (shift, cost(shift)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map_or(0, |(shift, _)| shift);
            at.rotate_left(best);
        }
        previous = Some(interpolate(&ring, &at));
        out.push(at);
    }
    out
}

/// `values` (one per boundary point) interpolated at the samples.
fn interpolate<const N: usize>(values: &[[f64; N]], samples: &Samples) -> Vec<[f64; N]> {
    let m = values.len();
    samples
        .iter()
        .map(|&(k, s)| {
            let (p, q) = (values[k], values[(k + 1) % m]);
            std::array::from_fn(|i| p[i] + s * (q[i] - p[i]))
        })
        .collect()
}

/// The workspace surface of Fig. 18, (x, y, z) = (tilt cos azimuth, tilt sin azimuth,
/// torsion) in radians: the slices' boundaries, each resampled at as many points as it has
/// rays evenly in arc length from an aligned start (see `arc_samples`: joining the raw rays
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
    let s = &workspace.slices;
    let samples = slice_samples(workspace);
    let rings: Vec<Vec<[f64; 3]>> = s
        .iter()
        .zip(&samples)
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
    let home = workspace.home_joints;
    let rel = |t: &[f64; 3]| [0, 1, 2].map(|i| wrap(t[i] - home[i]));
    let s = &workspace.slices;
    let samples = slice_samples(workspace);
    let rings: Vec<Vec<[f64; 3]>> = s
        .iter()
        .zip(&samples)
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
