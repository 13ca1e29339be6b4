//! One torsion slice: rays from the centre (each traced by [`super::ray`]), warm-started from
//! the previous slices, and the polygon's area centroid (the paper's "geometric center", the
//! next slice's centre).

use super::eval::{Evaluator, Point};
use super::ray::{Ray, Scan, ScanTable};
use super::{BoundaryPoint, Slice};
use crate::math;
use crate::violations::Constraint;
use std::f64::consts::PI;

/// The largest correction of a warm start by the previous ray's error, in tolerances (larger
/// errors are corners, where the boundary's shape changes, not drift).
const DRIFT_CAP: f64 = 32.0;
/// A larger correction is applied when the two previous rays' errors agree to this fraction
/// (a smooth drift, e.g. a slice extrapolated from one or two slices).
const SMOOTH: f64 = 0.25;

/// Where the ray from `c` along `d` crosses the closed polygon `poly`, searching the edges
/// outward from edge `k` (the ray's own index, where it crosses when the centre has moved
/// little); None if it crosses none.
fn ray_polygon(c: [f64; 2], d: [f64; 2], poly: &[[f64; 2]], k: usize) -> Option<f64> {
    let n = poly.len();
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    // j < 2n: one subtraction instead of a division.
    let wrap = |j: usize| if j >= n { j - n } else { j };
    let edge = |j: usize| {
        let j = wrap(j);
        let p = poly[j];
        let q = poly[wrap(j + 1)];
        let e = [q[0] - p[0], q[1] - p[1]];
        let denom = cross(d, e);
        if denom == 0.0 {
            return None;
        }
        let w = [p[0] - c[0], p[1] - c[1]];
        // The edge parameter first: most edges tried miss, and need no ray distance.
        let s = cross(w, d) / denom;
        if !(0.0..=1.0).contains(&s) {
            return None;
        }
        let t = cross(w, e) / denom;
        (t >= 0.0).then_some(t)
    };
    (0..n.div_ceil(2)).find_map(|i| edge(k + i).or_else(|| edge(k + n - 1 - i)))
}

/// Area and area centroid of the polygon (x_k, y_k) (shoelace); the vertex mean when the area
/// is zero.
pub(crate) fn area_centroid(points: &[BoundaryPoint]) -> (f64, [f64; 2]) {
    let n = points.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let p = &points[k];
        let q = &points[(k + 1) % n];
        let cross = p.x * q.y - q.x * p.y;
        a2 += cross;
        cx += (p.x + q.x) * cross;
        cy += (p.y + q.y) * cross;
    }
    if a2.abs() > 1e-300 && n >= 3 {
        (0.5 * a2, [cx / (3.0 * a2), cy / (3.0 * a2)])
    } else {
        let m = n.max(1) as f64;
        let sx: f64 = points.iter().map(|p| p.x).sum();
        let sy: f64 = points.iter().map(|p| p.y).sum();
        (0.0, [sx / m, sy / m])
    }
}

/// What one traced ray cost (tests collect them).
#[cfg(test)]
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayStat {
    /// Search trials (full or first-broken evaluations).
    pub full: u32,
    /// (guess − root) / tolerance, NaN without a guess.
    pub guess_error: f64,
    pub warm: bool,
}

#[cfg(test)]
thread_local! {
    /// Every ray traced on this thread, in order.
    pub(crate) static RAYS: std::cell::RefCell<Vec<RayStat>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// What a traced ray leaves for the next slices: its boundary's best estimate (absolute
/// polar point) and the margin slope there (NaN if unknown).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayMemo {
    pub root: [f64; 2],
    pub slope: f64,
}

/// The memos of slice 0 (traced from the origin) seen from `center`, the next slices' centre:
/// each ray's root moved to where the ray from `center` crosses slice 0's polygon of roots,
/// so that the torsion extrapolations combine points of the same rays (None where a ray
/// crosses none: the root is kept).
pub(crate) fn reproject(memos: &mut [RayMemo], dirs: &[[f64; 2]], center: [f64; 2]) {
    let roots: Vec<[f64; 2]> = memos.iter().map(|m| m.root).collect();
    for (k, (m, d)) in memos.iter_mut().zip(dirs).enumerate() {
        if let Some(t) = ray_polygon(center, *d, &roots, k) {
            m.root = [center[0] + t * d[0], center[1] + t * d[1]];
        }
    }
}

/// Warm start of one slice: the previous slice (for each ray's stopping constraint) and the
/// memos of the last three slices, most recent first (for a quadratic extrapolation in
/// torsion).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Warm<'a> {
    pub previous: &'a [BoundaryPoint],
    pub memos: [Option<&'a [RayMemo]>; 3],
}

/// What every slice of one computation shares.
pub(crate) struct Tracer<'a> {
    /// Unit ray directions, ray k at angle 2πk/n.
    pub dirs: &'a [[f64; 2]],
    pub tolerance: f64,
    pub scan_step: f64,
    pub scan_extent: f64,
}

/// Traces the slice at the evaluator's torsion from `center` (valid, evaluated as
/// `center_point`); returns it with its rays' memos, the next slices' warm start.
pub(crate) fn trace(
    tracer: &Tracer<'_>,
    ev: &Evaluator,
    torsion: f64,
    (center, center_point): ([f64; 2], Point),
    warm: Option<Warm<'_>>,
) -> (Slice, Vec<RayMemo>) {
    let Tracer {
        dirs,
        tolerance,
        scan_step,
        scan_extent,
    } = *tracer;
    let n = dirs.len();
    let mut boundary: Vec<BoundaryPoint> = Vec::with_capacity(n);
    let mut trig = Vec::with_capacity(n);
    let mut memos = Vec::with_capacity(n);
    let mut non_star_rays = Vec::new();
    let mut running_slope: Option<f64> = None;
    // The previous ray's warm-start error (its root minus its guess) and the constraint that
    // stopped it: the extrapolation's error varies slowly from ray to ray along one
    // constraint, so it corrects the next guess.
    let mut drift: Option<(f64, Option<Constraint>)> = None;
    // The drift of the ray before that (to tell a smooth drift from a corner).
    let mut drift2: Option<(f64, Option<Constraint>)> = None;
    // The previous ray's change of constraint since the previous slice (from, to), if any.
    let mut takeover: Option<(Option<Constraint>, Option<Constraint>)> = None;
    let ray_spacing = 2.0 * PI / n as f64;
    // No ray is longer than the diameter of the disc tilt ≤ π.
    let inside = ScanTable::new(scan_step, ray_spacing, 2.0 * PI);
    // The previous slices' boundaries extrapolated (linearly or quadratically) in torsion,
    // ray by ray: the warm start is where each ray crosses that polygon.
    let extrapolated: Vec<[f64; 2]> = match warm {
        None => Vec::new(),
        Some(w) => (0..n)
            .map(|k| {
                let at = |i: usize| w.memos[i].map(|m| m[k].root);
                match (at(0), at(1), at(2)) {
                    (Some(p), Some(q), Some(r)) => [0, 1].map(|i| 3.0 * (p[i] - q[i]) + r[i]),
                    (Some(p), Some(q), None) => [0, 1].map(|i| 2.0 * p[i] - q[i]),
                    (Some(p), _, _) => p,
                    _ => [w.previous[k].x, w.previous[k].y],
                }
            })
            .collect(),
    };
    for (k, dir) in dirs.iter().enumerate() {
        let key = match warm {
            Some(w) => {
                let was = w.previous[k].bound_by;
                // A takeover front: where the previous ray's constraint gave way to another
                // since the previous slice, this ray's most likely does too.
                match takeover {
                    Some((from, to)) if from == was => to,
                    _ => was,
                }
            }
            None => boundary.last().and_then(|b| b.bound_by),
        };
        let t_max = Ray::length_to_cap(center, *dir);
        let ray = Ray {
            ev,
            center,
            dir: *dir,
            t_max,
            tolerance,
            key,
        };
        // Warm start: the previous slices' points on this ray, extrapolated linearly in
        // torsion and projected on the ray; cold: the previous rays' distances, extrapolated.
        let project = |p: [f64; 2]| (p[0] - center[0]) * dir[0] + (p[1] - center[1]) * dir[1];
        let mut raw = None;
        let (guess, slope) = match warm {
            Some(w) => {
                let s = w.memos[0].map_or(f64::NAN, |m| m[k].slope);
                raw = ray_polygon(center, *dir, &extrapolated, k);
                let guess = raw.map(|g| match (drift, drift2) {
                    (Some((e, by)), d2) if by == key => {
                        let smooth = d2.filter(|&(e2, by2)| {
                            by2 == key && (e - e2).abs() <= SMOOTH * e.abs().max(tolerance)
                        });
                        match smooth {
                            Some((e2, _)) => (g + 2.0 * e - e2).max(0.0),
                            None if e.abs() <= DRIFT_CAP * tolerance => (g + e).max(0.0),
                            None => g,
                        }
                    }
                    _ => g,
                });
                (
                    guess,
                    if s.is_finite() && key == w.previous[k].bound_by {
                        Some(s)
                    } else {
                        running_slope
                    },
                )
            }
            None => {
                let guess = match boundary.len() {
                    0 => None,
                    1 => Some(project([boundary[0].x, boundary[0].y])),
                    m => {
                        let (a, b) = (&boundary[m - 1], &boundary[m - 2]);
                        let ta =
                            (a.x - center[0]) * dirs[m - 1][0] + (a.y - center[1]) * dirs[m - 1][1];
                        let tb =
                            (b.x - center[0]) * dirs[m - 2][0] + (b.y - center[1]) * dirs[m - 2][1];
                        Some(2.0 * ta - tb)
                    }
                };
                (guess, running_slope)
            }
        };
        let scan = Scan {
            step: scan_step,
            extent: scan_extent,
            ray: k,
            ray_spacing,
            inside: &inside,
        };
        #[cfg(test)]
        let before = super::eval::EVALS.with(|c| c.get());
        let hit = ray.hit(guess, slope, &center_point, scan);
        #[cfg(test)]
        {
            let after = super::eval::EVALS.with(|c| c.get());
            let err = guess.map_or(f64::NAN, |g| (g - hit.root) / tolerance);
            RAYS.with(|r| {
                r.borrow_mut().push(RayStat {
                    full: (after[0] - before[0]) as u32,
                    guess_error: err,
                    warm: warm.is_some(),
                })
            });
        }
        if hit.slope.is_some() {
            running_slope = hit.slope;
        }
        takeover = warm
            .map(|w| (w.previous[k].bound_by, hit.bound_by))
            .filter(|(was, by)| was != by && hit.star);
        drift2 = drift;
        drift = match (warm, raw) {
            (Some(_), Some(g)) if hit.star => Some((hit.root - g, hit.bound_by)),
            _ => None,
        };
        memos.push(RayMemo {
            root: [center[0] + hit.root * dir[0], center[1] + hit.root * dir[1]],
            slope: hit.slope.unwrap_or(f64::NAN),
        });
        if !hit.star {
            non_star_rays.push(k);
        }
        let x = center[0] + hit.t * dir[0];
        let y = center[1] + hit.t * dir[1];
        boundary.push(BoundaryPoint {
            // Set below, with the joints' angles.
            azimuth: f64::NAN,
            // |(x, y)| by a root (correctly rounded everywhere, so native and wasm agree; no
            // overflow or underflow to guard against with |(x, y)| ≤ π).
            tilt: (x * x + y * y).sqrt(),
            x,
            y,
            bound_by: hit.bound_by,
        });
        trig.push(hit.joints);
    }
    // The angles of every ray at once, after the searches: four atan2 per point, independent
    // of each other and of the next ray's search, overlap here where inside the ray loop each
    // waited on its division and polynomial.
    let joints: Vec<[f64; 3]> = trig
        .iter()
        .map(|j| j.map_or([f64::NAN; 3], |j| j.theta()))
        .collect();
    for p in &mut boundary {
        p.azimuth = math::atan2(p.y, p.x);
    }
    let (area, centroid) = area_centroid(&boundary);
    let slice = Slice {
        torsion,
        center,
        center_joints: center_point.theta().unwrap_or([f64::NAN; 3]),
        star_shaped: non_star_rays.is_empty(),
        non_star_rays,
        boundary,
        joints,
        area,
        centroid,
    };
    (slice, memos)
}
