//! One torsion slice: rays from the centre (each traced by [`super::ray`]), warm-started from
//! the previous slices, and the polygon's area centroid (the paper's "geometric center", the
//! next slice's centre).

use super::eval::{Evaluator, Point};
use super::polygon::{area_centroid, ray_polygon};
use super::ray::{Ray, RayHit};
use super::scan::{Found, Queue, Scan, ScanTable};
use super::{BoundaryPoint, Slice};
use crate::lanes::Lanes;
use crate::leg::JointTrig;
use crate::violations::Constraint;
use std::f64::consts::PI;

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

/// Ray `k` aimed: the ray, its warm start (guess and slope) and the guess before the drift's
/// correction.
type Aimed<'a> = (Ray<'a>, Option<f64>, Option<f64>, Option<f64>);

impl<'a> Trace<'a> {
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
                (ray, guess, slope, raw)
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
                (ray, guess, running_slope, None)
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

/// Traces the slice at the evaluator's torsion from `center` (valid, evaluated as
/// `center_point`); returns it with its rays' memos, the next slices' warm start. Each ray's
/// coarse-scan samples are queued as it is searched and checked `L::N` at a time while the
/// next rays are searched: at the first ray whose scan finds something, its boundary is
/// corrected and the rays after it are searched again (the same result as scanning each ray
/// before searching the next).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(crate) fn trace<L: Lanes>(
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
        ..
    } = *tracer;
    let n = dirs.len();
    let ray_spacing = 2.0 * PI / n as f64;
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
    let mut tr = Trace {
        dirs,
        tolerance,
        ev,
        center,
        warm,
        extrapolated,
        trail: Trail::default(),
        boundary: Vec::with_capacity(n),
        trig: Vec::with_capacity(n),
        memos: Vec::with_capacity(n),
        non_star_rays: Vec::new(),
    };
    // Each ray's scan samples are checked a chunk at a time as the next rays are searched (the
    // checks' arithmetic overlaps the searches' chains of dependent steps). At the first
    // finding, the rays after its ray are forgotten and searched again.
    let mut queue = Queue::default();
    let mut snapshots: Vec<(Trail, Option<f64>, RayHit)> = Vec::with_capacity(n);
    let mut checked = 0;
    #[cfg(test)]
    let stats_base = RAYS.with(|r| r.borrow().len());
    let mut k = 0;
    loop {
        if k < n {
            let trail = tr.trail;
            let (ray, guess, slope, raw) = tr.aim(k);
            #[cfg(test)]
            let before = super::eval::EVALS.with(|c| c.get());
            let hit = ray.search(guess, slope, &center_point);
            #[cfg(test)]
            RAYS.with(|r| {
                let after = super::eval::EVALS.with(|c| c.get());
                r.borrow_mut().push(RayStat {
                    rounds: (after[2] - before[2]) as u32,
                    guess_error: guess.map_or(f64::NAN, |g| (g - hit.root) / tolerance),
                    warm: warm.is_some(),
                });
            });
            if scan_step > 0.0 {
                let scan = Scan {
                    step: scan_step,
                    extent: scan_extent,
                    ray: k,
                    ray_spacing,
                    inside: tracer.inside,
                };
                queue.push(k, &ray, &hit, &scan);
            }
            snapshots.truncate(k);
            snapshots.push((trail, raw, hit));
            tr.record(k, raw, hit);
            k += 1;
        }
        // Whole chunks while rays remain to be searched, then the rest.
        let pending = queue.len() - checked;
        let upto = if k < n {
            queue.len() - pending % L::N
        } else {
            queue.len()
        };
        let Some((j, found)) = queue.first_finding::<L>(checked..upto, ev) else {
            checked = upto;
            if k >= n {
                break;
            }
            continue;
        };
        // The first finding: ray j's boundary corrected, the rays after it searched again.
        let (trail, raw, hit) = snapshots[j];
        tr.undo(j, trail);
        queue.forget_from(j);
        checked = queue.len();
        #[cfg(test)]
        RAYS.with(|r| r.borrow_mut().truncate(stats_base + j + 1));
        let hit = match found {
            Found::Exit { prev, t } => tr.aim(j).0.first_exit(prev, t, &center_point),
            Found::Reenters => RayHit { star: false, ..hit },
        };
        tr.record(j, raw, hit);
        k = j + 1;
    }
    let Trace {
        mut boundary,
        trig,
        memos,
        non_star_rays,
        ..
    } = tr;
    // The angles of every ray at once, after the searches (independent of each other and of
    // the next ray's search), `L::N` at a time: each ray's three joints (none where a leg
    // cannot reach: NaN) and its azimuth.
    let (mut ys, mut xs) = (Vec::with_capacity(4 * n), Vec::with_capacity(4 * n));
    for (j, p) in trig.iter().zip(&boundary) {
        let (sin, cos) = j.map_or(([0.0; 3], [1.0; 3]), |j| (j.sin, j.cos));
        ys.extend_from_slice(&[sin[0], sin[1], sin[2], p.y]);
        xs.extend_from_slice(&[cos[0], cos[1], cos[2], p.x]);
    }
    let mut angles = vec![0.0; ys.len()];
    crate::lanes::atan2_all::<L>(&ys, &xs, &mut angles);
    let mut joints: Vec<[f64; 3]> = Vec::with_capacity(n);
    for ((j, p), a) in trig.iter().zip(&mut boundary).zip(angles.chunks_exact(4)) {
        joints.push(if j.is_some() {
            [a[0], a[1], a[2]]
        } else {
            [f64::NAN; 3]
        });
        p.azimuth = a[3];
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

/// [`trace`] compiled for CPUs with AVX, its scan four samples at a time.
///
/// # Safety
///
/// Only where `is_x86_feature_detected!("avx")`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
pub(crate) unsafe fn trace_avx(
    tracer: &Tracer<'_>,
    ev: &Evaluator,
    torsion: f64,
    center: ([f64; 2], Point),
    warm: Option<Warm<'_>>,
) -> (Slice, Vec<RayMemo>) {
    trace::<crate::lanes::F4>(tracer, ev, torsion, center, warm)
}
