//! Singularity loci of one torsion plane (docs/design.md, "Velocities and singularities"; the
//! paper's Figs. 7 and 8) as polylines in the polar plane: det A = 0 (parallel) and det B = 0
//! (serial: B_11 = 0, B_22 = 0, and leg 3's cos pitch = 0).
//!
//! How: the [`MapOptions`] grid's cell centres are the nodes of a marching-squares pass over a
//! function whose zero set is the locus; every crossing of a grid edge is refined by bisection
//! along the edge (to 1e-12 of its length), and the crossings are chained into polylines.
//! - det A = 0: det A / (p_1 ρ_1 p_2 ρ_2) in the home working mode, where both legs reach.
//! - B_ii = 0: in one working mode B_ii = (l_i × r_i)·i_i keeps its sign and vanishes exactly
//!   where leg i's two inverse roots merge, the edge of its reach: |k_i| = n_i in its closed
//!   form `a cos θ + b sin θ = k` (n = √(a² + b²)). The function is 1 − (k_i / n_i)², defined
//!   everywhere n_i > 0.
//! - cos pitch = 0 is where x_m = R e_x is vertical: two conditions, so isolated points of a
//!   torsion plane, found in closed form (at tilt 90° for the presets, outside the default
//!   60° grid).

use super::MapOptions;
use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::error::{finite, VertebraError};
use crate::limits::Limits;
use crate::math;
use crate::orientation::{Rotation, TiltTorsion, Vec3};
use std::collections::HashMap;

/// A polyline of the polar plane, (x, y) = (tilt cos azimuth, tilt sin azimuth), radians.
pub type Polyline = Vec<[f64; 2]>;

/// The singularity loci of one torsion plane ([`singular_loci`]).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct SingularLoci {
    /// The plane's torsion.
    pub torsion: f64,
    /// The grid searched.
    pub options: MapOptions,
    /// det A = 0 (parallel singularity, Fig. 7) in the home working mode: polylines of
    /// [x, y].
    #[cfg_attr(feature = "ts", tsify(type = "[number, number][][]"))]
    pub det_a: Vec<Polyline>,
    /// B_11 = 0 and B_22 = 0 (serial singularity of leg 1, leg 2, Fig. 8): the edge of each
    /// leg's reach, polylines per leg.
    #[cfg_attr(
        feature = "ts",
        tsify(type = "[[number, number][][], [number, number][][]]")
    )]
    pub det_b: [Vec<Polyline>; 2],
    /// cos pitch = 0 (leg 3's serial singularity): points inside the grid's square.
    #[cfg_attr(feature = "ts", tsify(type = "[number, number][]"))]
    pub cos_pitch: Vec<[f64; 2]>,
}

impl SingularLoci {
    /// True when no det B = 0 locus (B_11, B_22 or cos pitch) crosses the grid.
    ///
    /// ```
    /// use vertebra::{workspace::{singular_loci, MapOptions}, Design, Limits};
    /// let o = MapOptions { resolution: 11, extent: 0.2, ..Default::default() };
    /// let l = singular_loci(&Design::default(), &Limits::default(), 0.0, &o).unwrap();
    /// assert!(l.det_a.is_empty() && l.det_b_is_empty());
    /// ```
    pub fn det_b_is_empty(&self) -> bool {
        self.det_b.iter().all(Vec::is_empty) && self.cos_pitch.is_empty()
    }
}

/// 1 − (k_i / n_i)² of leg `i` at `r`: positive where it reaches, 0 where B_ii = 0.
fn reach(design: &Design, i: usize, r: &Rotation) -> f64 {
    let leg = &design.legs()[i];
    let d = design.platform_point(i, r) - leg.pivot;
    let l = leg.crank_length;
    let k = (d.norm_squared() + l * l - leg.rod_length * leg.rod_length) / (2.0 * l);
    let (a, b) = (d.dot(&leg.crank), d.dot(&design.crank_normal(i)));
    let n2 = a * a + b * b;
    if n2 > 0.0 {
        1.0 - k * k / n2
    } else {
        f64::NAN
    }
}

/// det A / (p_1 ρ_1 p_2 ρ_2) in the home working mode, NaN where a leg cannot reach.
fn det_a(design: &Design, checker: &PoseChecker, r: &Rotation) -> f64 {
    match checker.inverse_home(r).0 {
        Some(theta) => design.normalized_det_a(r, theta),
        None => f64::NAN,
    }
}

/// Crossing points on grid edges, chained into polylines.
fn contour(options: &MapOptions, values: &[f64], f: &dyn Fn([f64; 2]) -> f64) -> Vec<Polyline> {
    let n = options.resolution;
    let node = |c: usize, r: usize| options.cell_center(c, r);
    let value = |c: usize, r: usize| values[r * n + c];
    // Edge keys: (0, c, r) from node (c, r) to (c + 1, r); (1, c, r) to (c, r + 1).
    let mut points: HashMap<(u8, usize, usize), [f64; 2]> = HashMap::new();
    let mut crossing = |key: (u8, usize, usize)| -> Option<[f64; 2]> {
        if let Some(p) = points.get(&key) {
            return Some(*p);
        }
        let (kind, c, r) = key;
        let (c1, r1) = if kind == 0 { (c + 1, r) } else { (c, r + 1) };
        let (v0, v1) = (value(c, r), value(c1, r1));
        if !(v0.is_finite() && v1.is_finite()) || (v0 > 0.0) == (v1 > 0.0) {
            return None;
        }
        let (p0, p1) = (node(c, r), node(c1, r1));
        let at = |s: f64| [p0[0] + s * (p1[0] - p0[0]), p0[1] + s * (p1[1] - p0[1])];
        let (mut lo, mut hi) = (0.0, 1.0);
        while hi - lo > 1e-12 {
            let mid = 0.5 * (lo + hi);
            let v = f(at(mid));
            if !v.is_finite() {
                return None;
            }
            if (v > 0.0) == (v0 > 0.0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let p = at(0.5 * (lo + hi));
        points.insert(key, p);
        Some(p)
    };
    let mut segments: Vec<[(u8, usize, usize); 2]> = Vec::new();
    for r in 0..n.saturating_sub(1) {
        for c in 0..n - 1 {
            // Bottom, right, top, left edges of the cell.
            let edges = [(0, c, r), (1, c + 1, r), (0, c, r + 1), (1, c, r)];
            let hits: Vec<(u8, usize, usize)> = edges
                .into_iter()
                .filter(|&e| crossing(e).is_some())
                .collect();
            match hits.len() {
                2 => segments.push([hits[0], hits[1]]),
                // A saddle: pair the crossings by the sign at the cell's centre.
                4 => {
                    let centre = options.cell_center(c, r);
                    let h = 2.0 * options.extent / n as f64;
                    let mid = f([centre[0] + 0.5 * h, centre[1] + 0.5 * h]);
                    if (mid > 0.0) == (value(c, r) > 0.0) {
                        segments.push([hits[0], hits[1]]);
                        segments.push([hits[2], hits[3]]);
                    } else {
                        segments.push([hits[0], hits[3]]);
                        segments.push([hits[1], hits[2]]);
                    }
                }
                _ => {}
            }
        }
    }
    chain(&segments, &points)
}

/// Joins segments that share an edge crossing into polylines.
fn chain(
    segments: &[[(u8, usize, usize); 2]],
    points: &HashMap<(u8, usize, usize), [f64; 2]>,
) -> Vec<Polyline> {
    let mut at: HashMap<(u8, usize, usize), Vec<usize>> = HashMap::new();
    for (k, s) in segments.iter().enumerate() {
        for e in s {
            at.entry(*e).or_default().push(k);
        }
    }
    let mut used = vec![false; segments.len()];
    let mut out = Vec::new();
    // Start from open ends first (an edge with one segment), then close the loops.
    let mut order: Vec<usize> = (0..segments.len())
        .filter(|&k| segments[k].iter().any(|e| at[e].len() == 1))
        .collect();
    order.extend(0..segments.len());
    for start in order {
        if used[start] {
            continue;
        }
        used[start] = true;
        let [a, b] = segments[start];
        let (first, mut end) = if at[&a].len() == 1 { (a, b) } else { (b, a) };
        let mut line = vec![points[&first], points[&end]];
        while let Some(&next) = at[&end].iter().find(|&&k| !used[k]) {
            used[next] = true;
            let [p, q] = segments[next];
            end = if p == end { q } else { p };
            line.push(points[&end]);
        }
        out.push(line);
    }
    out
}

/// The points of the plane `torsion` where x_m = R e_x is vertical (cos pitch = 0): with
/// h = R_home e_x at azimuth ψ + atan2(h_y, h_x) (+ π) and tilt atan2(|h_xy|, ∓h_z).
fn cos_pitch_points(design: &Design, torsion: f64, options: &MapOptions) -> Vec<[f64; 2]> {
    let h: Vec3 = design.home_rotation() * Vec3::x();
    let rho = math::hypot(h.x, h.y);
    let base = math::atan2(h.y, h.x);
    let inside = |p: [f64; 2]| {
        (p[0] - options.center[0]).abs() <= options.extent
            && (p[1] - options.center[1]).abs() <= options.extent
    };
    let mut out = Vec::new();
    for (shift, z) in [(0.0, -h.z), (std::f64::consts::PI, h.z)] {
        let azimuth = torsion + base - shift;
        let tilt = math::atan2(rho, z);
        let p = [tilt * math::cos(azimuth), tilt * math::sin(azimuth)];
        if inside(p) && !out.contains(&p) {
            out.push(p);
        }
    }
    out
}

/// The singularity loci of the plane `torsion` on the grid `options` (module doc): det A = 0,
/// B_11 = 0, B_22 = 0 as polylines refined by bisection, cos pitch = 0 as points. Errors name
/// `torsion`, `limits.<field>` or the grid's field.
///
/// ```
/// use vertebra::{workspace::{singular_loci, MapOptions}, Design, Limits, TiltTorsion};
/// let d = Design::default();
/// let o = MapOptions { resolution: 41, extent: 1.6, ..Default::default() };
/// let loci = singular_loci(&d, &Limits::default(), 0.0, &o).unwrap();
/// // x_m is vertical at tilt 90° (the presets' home has x_m horizontal).
/// assert_eq!(loci.cos_pitch.len(), 2);
/// let [x, y] = loci.cos_pitch[0];
/// assert!(((x * x + y * y).sqrt() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn singular_loci(
    design: &Design,
    limits: &Limits,
    torsion: f64,
    options: &MapOptions,
) -> Result<SingularLoci, VertebraError> {
    finite("torsion", torsion)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let options = options.validate()?;
    let checker = PoseChecker::new(design, &limits);
    let home = design.home_rotation();
    let rotation = |p: [f64; 2]| TiltTorsion::from_polar(p[0], p[1], torsion).to_rotation(&home);
    let n = options.resolution;
    // One value per grid node, computed on the fly: storing the node rotations would hold
    // 72 bytes a node (72 MB at resolution 1000) where the values need 8.
    let node = |k: usize| rotation(options.cell_center(k % n, k / n));
    let det_f = |p: [f64; 2]| det_a(design, &checker, &rotation(p));
    let det_values: Vec<f64> = (0..n * n)
        .map(|k| det_a(design, &checker, &node(k)))
        .collect();
    let det_b = [0, 1].map(|i| {
        let values: Vec<f64> = (0..n * n).map(|k| reach(design, i, &node(k))).collect();
        contour(&options, &values, &|p| reach(design, i, &rotation(p)))
    });
    Ok(SingularLoci {
        torsion,
        options,
        det_a: contour(&options, &det_values, &det_f),
        det_b,
        cos_pitch: cos_pitch_points(design, torsion, &options),
    })
}
