//! One torsion slice: rays from the centre (each traced by [`super::ray`]), warm-started from
//! the previous slices, and the polygon's area centroid (the paper's "geometric center", the
//! next slice's centre).

use super::eval::Evaluator;
use super::polygon::ray_polygon;
use super::ray::{Ray, RayHit};
use super::scan::ScanTable;
use super::BoundaryPoint;
use crate::leg::JointTrig;
use crate::violations::Constraint;

mod run;

pub(crate) use run::trace;
#[cfg(target_arch = "x86_64")]
pub(crate) use run::{trace_avx, trace_two_avx};

/// The largest correction of a warm start by the previous ray's error, in tolerances (larger
/// errors are corners, where the boundary's shape changes, not drift).
const DRIFT_CAP: f64 = 32.0;
/// A larger correction is applied when the two previous rays' errors agree to this fraction
/// (a smooth drift, e.g. a slice extrapolated from one or two slices).
const SMOOTH: f64 = 0.25;

/// What one traced ray cost (tests collect them).
#[cfg(test)]
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayStat {
    /// Sequential search trials (a pair checked at once is one).
    pub rounds: u32,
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
    /// The scan's inside samples of every ray.
    pub inside: &'a ScanTable,
}

/// What a slice's rays hand on from one ray to the next: the last known margin slope, the
/// warm starts' errors and a takeover front.
#[derive(Clone, Copy, Debug, Default)]
struct Trail {
    running_slope: Option<f64>,
    /// The previous ray's warm-start error (its root minus its guess) and the constraint that
    /// stopped it: the extrapolation's error varies slowly from ray to ray along one
    /// constraint, so it corrects the next guess.
    drift: Option<(f64, Option<Constraint>)>,
    /// The drift of the ray before that (to tell a smooth drift from a corner).
    drift2: Option<(f64, Option<Constraint>)>,
    /// The previous ray's change of constraint since the previous slice (from, to), if any.
    takeover: Option<(Option<Constraint>, Option<Constraint>)>,
}

/// A slice being traced: what its rays read, and what they have found so far.
struct Trace<'a> {
    dirs: &'a [[f64; 2]],
    tolerance: f64,
    ev: &'a Evaluator,
    center: [f64; 2],
    warm: Option<Warm<'a>>,
    /// The previous slices' boundaries extrapolated (linearly or quadratically) in torsion,
    /// ray by ray: the warm start is where each ray crosses that polygon.
    extrapolated: Vec<[f64; 2]>,
    trail: Trail,
    boundary: Vec<BoundaryPoint>,
    trig: Vec<Option<JointTrig>>,
    memos: Vec<RayMemo>,
    non_star_rays: Vec<usize>,
}

/// A ray aimed: the constraint expected to stop it, its warm start (guess and margin slope)
/// and the guess before the drift's correction.
struct Aimed<'a> {
    ray: Ray<'a>,
    guess: Option<f64>,
    slope: Option<f64>,
    raw: Option<f64>,
}

impl<'a> Trace<'a> {
    /// The slice from `center` with the previous slices' warm start: nothing traced yet.
    fn new(
        tracer: &Tracer<'a>,
        ev: &'a Evaluator,
        center: [f64; 2],
        warm: Option<Warm<'a>>,
    ) -> Self {
        let (dirs, n) = (tracer.dirs, tracer.dirs.len());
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
        Trace {
            dirs,
            tolerance: tracer.tolerance,
            ev,
            center,
            warm,
            extrapolated,
            trail: Trail::default(),
            boundary: Vec::with_capacity(n),
            trig: Vec::with_capacity(n),
            memos: Vec::with_capacity(n),
            non_star_rays: Vec::new(),
        }
    }

    /// Ray `k` with the constraint expected to stop it and its warm start.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn aim(&self, k: usize) -> Aimed<'a> {
        let (center, dir, tolerance) = (self.center, self.dirs[k], self.tolerance);
        let Trail {
            running_slope,
            drift,
            drift2,
            takeover,
        } = self.trail;
        let boundary = &self.boundary;
        let key = match self.warm {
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
        let ray = Ray {
            ev: self.ev,
            center,
            dir,
            t_max: Ray::length_to_cap(center, dir),
            tolerance,
            key,
        };
        // Warm start: the previous slices' points on this ray, extrapolated linearly in
        // torsion and projected on the ray; cold: the previous rays' distances, extrapolated.
        let project = |p: [f64; 2]| (p[0] - center[0]) * dir[0] + (p[1] - center[1]) * dir[1];
        match self.warm {
            Some(w) => {
                let s = w.memos[0].map_or(f64::NAN, |m| m[k].slope);
                let raw = ray_polygon(center, dir, &self.extrapolated, k);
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
                let slope = if s.is_finite() && key == w.previous[k].bound_by {
                    Some(s)
                } else {
                    running_slope
                };
                Aimed {
                    ray,
                    guess,
                    slope,
                    raw,
                }
            }
            None => {
                let guess = match boundary.len() {
                    0 => None,
                    1 => Some(project([boundary[0].x, boundary[0].y])),
                    m => {
                        let (a, b) = (&boundary[m - 1], &boundary[m - 2]);
                        let dirs = self.dirs;
                        let ta =
                            (a.x - center[0]) * dirs[m - 1][0] + (a.y - center[1]) * dirs[m - 1][1];
                        let tb =
                            (b.x - center[0]) * dirs[m - 2][0] + (b.y - center[1]) * dirs[m - 2][1];
                        Some(2.0 * ta - tb)
                    }
                };
                Aimed {
                    ray,
                    guess,
                    slope: running_slope,
                    raw: None,
                }
            }
        }
    }

    /// Records ray `k`'s boundary `hit` (`raw`: its guess before the drift's correction) and
    /// hands on what the next ray reads.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn record(&mut self, k: usize, raw: Option<f64>, hit: RayHit) {
        let (center, dir) = (self.center, self.dirs[k]);
        let trail = &mut self.trail;
        if hit.slope.is_some() {
            trail.running_slope = hit.slope;
        }
        trail.takeover = self
            .warm
            .map(|w| (w.previous[k].bound_by, hit.bound_by))
            .filter(|(was, by)| was != by && hit.star);
        trail.drift2 = trail.drift;
        trail.drift = match (self.warm, raw) {
            (Some(_), Some(g)) if hit.star => Some((hit.root - g, hit.bound_by)),
            _ => None,
        };
        self.memos.push(RayMemo {
            root: [center[0] + hit.root * dir[0], center[1] + hit.root * dir[1]],
            slope: hit.slope.unwrap_or(f64::NAN),
        });
        if !hit.star {
            self.non_star_rays.push(k);
        }
        let x = center[0] + hit.t * dir[0];
        let y = center[1] + hit.t * dir[1];
        self.boundary.push(BoundaryPoint {
            // Set below, with the joints' angles.
            azimuth: f64::NAN,
            // |(x, y)| by a root (correctly rounded everywhere, so native and wasm agree; no
            // overflow or underflow to guard against with |(x, y)| ≤ π).
            tilt: (x * x + y * y).sqrt(),
            x,
            y,
            bound_by: hit.bound_by,
        });
        self.trig.push(hit.joints);
    }

    /// Forgets rays `k` and after, and restores the trail they started from.
    fn undo(&mut self, k: usize, trail: Trail) {
        self.boundary.truncate(k);
        self.trig.truncate(k);
        self.memos.truncate(k);
        self.non_star_rays.retain(|&r| r < k);
        self.trail = trail;
    }
}
