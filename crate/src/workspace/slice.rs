//! One torsion slice: rays from the centre, each ray's boundary bracketed and refined to the
//! tolerance, the coarse scan that detects slices not star-shaped from their centre, and the
//! polygon's area centroid (the paper's "geometric center", the next slice's centre).

use super::eval::{Evaluator, Point};
use super::{BoundaryPoint, Slice};
use crate::constraints::{Constraint, Violations};
use std::f64::consts::PI;

/// The fixed march of a ray with no warm start (the first ray of a cold slice): 1°.
pub(crate) const COLD_STEP: f64 = PI / 180.0;
/// The largest step of the warm bracket search before it doubles: 5°.
const MAX_STEP: f64 = PI / 36.0;

/// How far past an estimated boundary a trial is aimed, in tolerances: two trials aimed from
/// both sides of an estimate good to (1 − 2·AIM) tolerance close the bracket.
const AIM: f64 = 0.25;

/// Where one ray leaves the valid set.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayHit {
    /// Distance from the centre of the last valid point found.
    pub t: f64,
    /// The boundary's best estimate (secant root in the final bracket).
    pub root: f64,
    /// The evaluation there.
    pub point: Point,
    /// The first broken constraint at the invalid end of the final bracket (None when the ray
    /// reached the tilt cap, tilt = π, still valid).
    pub bound_by: Option<Constraint>,
    /// |d margin / dt| across the final bracket, to aim the next ray's first steps.
    pub slope: Option<f64>,
    /// False when the coarse scan found the ray leaving and re-entering the valid set.
    pub star: bool,
}

/// A valid end (t, margin, evaluation) and an invalid one (t, margin, violations).
struct Bracket {
    lo: (f64, f64, Point),
    hi: Option<(f64, f64, Point)>,
    /// +1 when the valid end was found last, −1 when the invalid one was.
    last: i8,
}

/// The margin clamped to the side its validity says (the margin only guides the search;
/// validity is decided by the violations).
fn signed(p: &Point, key: Option<Constraint>) -> f64 {
    let f = p.slack(key);
    if p.valid() {
        f.max(f64::MIN_POSITIVE)
    } else {
        f.min(-f64::MIN_POSITIVE)
    }
}

/// The coarse star-shape scan of one ray: its step (0 = off), the ray's index and the angle
/// between rays.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scan {
    pub step: f64,
    /// How far beyond the boundary the ray is scanned.
    pub extent: f64,
    pub ray: usize,
    pub ray_spacing: f64,
}

/// One ray of one slice: points centre + t·(dx, dy), 0 ≤ t ≤ t_max.
pub(crate) struct Ray<'a> {
    pub ev: &'a Evaluator,
    pub center: [f64; 2],
    pub dir: [f64; 2],
    pub t_max: f64,
    pub tolerance: f64,
    /// The constraint expected to stop the ray, whose slack the search follows.
    pub key: Option<Constraint>,
}

impl Ray<'_> {
    #[inline]
    fn at(&self, t: f64) -> Point {
        self.ev.eval::<true>(
            self.center[0] + t * self.dir[0],
            self.center[1] + t * self.dir[1],
        )
    }

    #[inline]
    fn valid_at(&self, t: f64) -> bool {
        self.ev
            .eval::<false>(
                self.center[0] + t * self.dir[0],
                self.center[1] + t * self.dir[1],
            )
            .valid()
    }

    /// The ray length from `center` to the circle tilt = π (|center| ≤ π).
    pub fn length_to_cap(center: [f64; 2], dir: [f64; 2]) -> f64 {
        let b = center[0] * dir[0] + center[1] * dir[1];
        let c = center[0] * center[0] + center[1] * center[1] - PI * PI;
        (-b + (b * b - c).max(0.0).sqrt()).max(0.0)
    }

    /// A fixed march from `from` (valid, evaluated as `p`) by `step` until the first invalid
    /// point or the cap: the paper's "increasing the polar radius" with a coarse step.
    fn march(&self, from: f64, p: Point, step: f64) -> Bracket {
        let mut lo = (from, signed(&p, self.key), p);
        loop {
            if lo.0 >= self.t_max {
                return Bracket {
                    lo,
                    hi: None,
                    last: 1,
                };
            }
            let x = (lo.0 + step).min(self.t_max);
            let q = self.at(x);
            if !q.valid() {
                return Bracket {
                    lo,
                    hi: Some((x, signed(&q, self.key), q)),
                    last: -1,
                };
            }
            lo = (x, signed(&q, self.key), q);
        }
    }

    /// The step the margin `f` predicts to the boundary, [`AIM`] tolerance past it.
    fn predicted(&self, f: f64, slope: Option<f64>) -> f64 {
        let guess = slope.map_or(4.0 * self.tolerance, |s| f.abs() / s);
        (guess + AIM * self.tolerance).clamp(AIM * self.tolerance, MAX_STEP)
    }

    /// A bracket near `guess` (an estimate of the boundary): first a point [`AIM`] tolerance
    /// inside it, then walk outward from it if valid, inward if not, with steps the margin
    /// predicts (aimed [`AIM`] past the boundary), doubling when a prediction falls short.
    fn bracket(&self, guess: f64, slope: Option<f64>, center: Point) -> Bracket {
        let g = guess.min(self.t_max);
        if !(g > 0.0) {
            return self.march(0.0, center, COLD_STEP);
        }
        let p = self.at(g);
        let mut step = self.predicted(p.slack(self.key), slope);
        if p.valid() {
            let mut lo = (g, signed(&p, self.key), p);
            loop {
                if lo.0 >= self.t_max {
                    return Bracket {
                        lo,
                        hi: None,
                        last: 1,
                    };
                }
                let x = (lo.0 + step).min(self.t_max);
                let q = self.at(x);
                if !q.valid() {
                    return Bracket {
                        lo,
                        hi: Some((x, signed(&q, self.key), q)),
                        last: -1,
                    };
                }
                // The last two points measure the slope: a secant step, at least doubling.
                let f = signed(&q, self.key);
                let local = ((lo.1 - f) / (x - lo.0)).abs();
                step = self
                    .predicted(
                        f,
                        Some(local).filter(|s| s.is_finite() && *s > 0.0).or(slope),
                    )
                    .max(2.0 * step);
                lo = (x, f, q);
            }
        }
        let mut hi = (g, signed(&p, self.key), p);
        loop {
            let x = hi.0 - step;
            if x <= 0.0 {
                return Bracket {
                    lo: (0.0, signed(&center, self.key), center),
                    hi: Some(hi),
                    last: 1,
                };
            }
            let q = self.at(x);
            if q.valid() {
                return Bracket {
                    lo: (x, signed(&q, self.key), q),
                    hi: Some(hi),
                    last: 1,
                };
            }
            let f = signed(&q, self.key);
            let local = ((hi.1 - f) / (hi.0 - x)).abs();
            step = self
                .predicted(
                    f,
                    Some(local).filter(|s| s.is_finite() && *s > 0.0).or(slope),
                )
                .max(2.0 * step);
            hi = (x, f, q);
        }
    }

    /// Shrinks a bracket to at most the tolerance: regula falsi on the margin with the
    /// Illinois weighting, each trial aimed a little past its estimate toward the end that did
    /// not move last (so an accurate estimate closes the bracket in two evaluations), and a
    /// bisection whenever the same end moves three times in a row. Validity, not the margin,
    /// decides which end a trial replaces, so the result is a true bracket.
    fn refine(
        &self,
        lo: (f64, f64, Point),
        hi: (f64, f64, Point),
        mut last: i8,
    ) -> (f64, Point, f64, Violations, f64, f64) {
        let (mut lo_t, _, mut plo) = lo;
        let (mut hi_t, _, mut phi) = hi;
        let tol = self.tolerance;
        // Follow the slack of what breaks at the invalid end (it changes at corners).
        let mut key = self
            .key
            .filter(|k| phi.violations.contains(*k))
            .or(phi.violations.first());
        let (mut flo, mut fhi) = (signed(&plo, key), signed(&phi, key));
        let mut same = 0;
        while hi_t - lo_t > tol {
            let w = hi_t - lo_t;
            let mut x = if same >= 2 {
                lo_t + 0.5 * w
            } else {
                let est = lo_t + w * (flo / (flo - fhi));
                est + AIM * tol * f64::from(last)
            };
            let edge = (0.25 * tol).min(0.25 * w);
            x = x.clamp(lo_t + edge, hi_t - edge);
            let q = self.at(x);
            let side: i8 = if q.valid() { 1 } else { -1 };
            if side == last {
                same += 1;
                // Illinois: halve the stale end's weight.
                if side > 0 {
                    fhi *= 0.5;
                } else {
                    flo *= 0.5;
                }
            } else {
                same = 0;
            }
            if same >= 3 {
                same = 0;
            }
            last = side;
            if side > 0 {
                (lo_t, plo, flo) = (x, q, signed(&q, key));
            } else {
                (hi_t, phi) = (x, q);
                if !key.is_some_and(|k| q.violations.contains(k)) {
                    key = q.violations.first();
                    flo = signed(&plo, key);
                    same = 0;
                }
                fhi = signed(&q, key);
            }
        }
        let (flo, fhi) = (signed(&plo, key), signed(&phi, key));
        let slope = (flo - fhi) / (hi_t - lo_t);
        // The secant root inside the final bracket: far more accurate than either end, it is
        // what the next slices extrapolate from.
        let root = lo_t + (hi_t - lo_t) * (flo / (flo - fhi)).clamp(0.0, 1.0);
        (lo_t, plo, hi_t, phi.violations, slope, root)
    }

    /// The boundary of this ray: the first exit from the valid set, refined to the tolerance,
    /// starting from `guess` (or a cold march), then, if `scan.step` > 0, the coarse scan of
    /// the whole ray (centre to the cap) that checks the slice is star-shaped along it: a valid
    /// sample beyond the boundary means the ray re-enters; an invalid sample before it means
    /// the warm start found a later exit, and the first one is refined instead. Inside, the
    /// ray is sampled only where the rays are farther apart than the step (every m-th ray at
    /// distance t, m = ⌊step/(t·Δα)⌋), so the samples are about `step` apart in the plane;
    /// outside likewise, up to `scan.extent` beyond the boundary.
    pub fn hit(&self, guess: Option<f64>, slope: Option<f64>, center: Point, scan: Scan) -> RayHit {
        let b = match guess {
            Some(g) => self.bracket(g, slope, center),
            None => self.march(0.0, center, COLD_STEP),
        };
        let mut hit = self.finish(b);
        let step = scan.step;
        if step > 0.0 {
            let mut prev = 0.0;
            let mut t = step;
            while t < hit.t {
                let thin = (step / (t * scan.ray_spacing)).floor().max(1.0) as usize;
                if scan.ray % thin == 0 {
                    if !self.valid_at(t) {
                        let p = if prev > 0.0 { self.at(prev) } else { center };
                        let q = self.at(t);
                        let b = Bracket {
                            lo: (prev, signed(&p, self.key), p),
                            hi: Some((t, signed(&q, self.key), q)),
                            last: -1,
                        };
                        hit = self.finish(b);
                        hit.star = false;
                        return hit;
                    }
                    prev = t;
                }
                t += step;
            }
            if hit.bound_by.is_some() {
                let end = (hit.t + scan.extent).min(self.t_max);
                let mut t = hit.t + self.tolerance + step;
                while t < end + step {
                    let x = t.min(end);
                    let thin = (step / (x * scan.ray_spacing)).floor().max(1.0) as usize;
                    if scan.ray % thin == 0 {
                        let p = self.ev.eval::<false>(
                            self.center[0] + x * self.dir[0],
                            self.center[1] + x * self.dir[1],
                        );
                        if p.valid() {
                            hit.star = false;
                            break;
                        }
                    }
                    if x >= end {
                        break;
                    }
                    t = x + step;
                }
            }
        }
        hit
    }

    fn finish(&self, b: Bracket) -> RayHit {
        match b.hi {
            None => RayHit {
                t: b.lo.0,
                root: b.lo.0,
                point: b.lo.2,
                bound_by: None,
                slope: None,
                star: true,
            },
            Some(hi) => {
                let (t, point, _, vhi, slope, root) = self.refine(b.lo, hi, b.last);
                RayHit {
                    t,
                    root,
                    point,
                    bound_by: vhi.first(),
                    slope: (slope.is_finite() && slope > 0.0).then_some(slope),
                    star: true,
                }
            }
        }
    }
}

/// Where the ray from `c` along `d` crosses the closed polygon `poly`, searching the edges
/// outward from edge `k` (the ray's own index, where it crosses when the centre has moved
/// little); None if it crosses none.
fn ray_polygon(c: [f64; 2], d: [f64; 2], poly: &[[f64; 2]], k: usize) -> Option<f64> {
    let n = poly.len();
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let edge = |j: usize| {
        let p = poly[j % n];
        let q = poly[(j + 1) % n];
        let e = [q[0] - p[0], q[1] - p[1]];
        let denom = cross(d, e);
        if denom == 0.0 {
            return None;
        }
        let w = [p[0] - c[0], p[1] - c[1]];
        let t = cross(w, e) / denom;
        let s = cross(w, d) / denom;
        ((0.0..=1.0).contains(&s) && t >= 0.0).then_some(t)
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

/// What a traced ray leaves for the next slices: its boundary's best estimate (absolute
/// polar point) and the margin slope there (NaN if unknown).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RayMemo {
    pub root: [f64; 2],
    pub slope: f64,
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
    let mut joints = Vec::with_capacity(n);
    let mut memos = Vec::with_capacity(n);
    let mut non_star_rays = Vec::new();
    let mut running_slope: Option<f64> = None;
    let ray_spacing = 2.0 * PI / n as f64;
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
            Some(w) => w.previous[k].bound_by,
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
        let (guess, slope) = match warm {
            Some(w) => {
                let s = w.memos[0].map_or(f64::NAN, |m| m[k].slope);
                let guess = ray_polygon(center, *dir, &extrapolated, k);
                (
                    guess,
                    if s.is_finite() {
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
        };
        let hit = ray.hit(guess, slope, center_point, scan);
        if hit.slope.is_some() {
            running_slope = hit.slope;
        }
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
            azimuth: y.atan2(x),
            tilt: x.hypot(y),
            x,
            y,
            bound_by: hit.bound_by,
        });
        joints.push(hit.point.theta().unwrap_or([f64::NAN; 3]));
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
