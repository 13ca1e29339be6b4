//! One ray of a slice: its boundary bracketed and refined to the tolerance (the paper's
//! "increasing the polar radius … until a point appears where at least one constraint is
//! broken", by bisection-safeguarded regula falsi instead of a fixed march, its first two
//! trials a pair checked at once). The coarse scan that detects a ray leaving and re-entering
//! the valid set is [`super::scan`].

use super::eval::{Evaluator, Guide, Point};
use crate::lanes::LANES;
use crate::leg::JointTrig;
use crate::violations::{Constraint, Violations};
use std::f64::consts::PI;

/// The fixed march of a ray with no warm start (the first ray of a cold slice): 1°.
pub(crate) const COLD_STEP: f64 = PI / 180.0;
/// The largest step of the warm bracket search before it doubles: 5°.
const MAX_STEP: f64 = PI / 36.0;

/// How far past an estimated boundary a trial is aimed, in tolerances: two trials aimed from
/// both sides of an estimate good to (1 − 2·AIM) tolerance close the bracket.
const AIM: f64 = 0.25;

/// How far either side of a warm start its first two trials are, in tolerances: the pair
/// brackets a boundary that far from the guess (nine rays in ten at paper resolution) and is
/// narrower than the tolerance, so it needs no refinement.
const PAIR: f64 = 0.45;

/// Where one ray leaves the valid set.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct RayHit {
    /// Distance from the centre of the last valid point found.
    pub t: f64,
    /// The boundary's best estimate (secant root in the final bracket).
    pub root: f64,
    /// The joints there (cos/sin), when both legs reach.
    pub joints: Option<JointTrig>,
    /// The first broken constraint at the invalid end of the final bracket (None when the ray
    /// reached the tilt cap, tilt = π, still valid).
    pub bound_by: Option<Constraint>,
    /// |d margin / dt| across the final bracket, to aim the next ray's first steps.
    pub slope: Option<f64>,
    /// False when the coarse scan found the ray leaving and re-entering the valid set.
    pub star: bool,
}

/// The invalid end of a bracket: what the search reads of it, not the whole evaluation.
#[derive(Clone, Copy, Debug)]
struct Hi {
    t: f64,
    /// The signed slack of the ray's key.
    f: f64,
    violations: Violations,
    /// The constraint the refinement follows from this end (the ray's key when broken here,
    /// else the first broken one) and its signed slack.
    key: Option<Constraint>,
    f_key: f64,
}

/// A valid end (t, its signed slack, what the search reads of its evaluation) and an invalid
/// one.
struct Bracket {
    lo: Lo,
    hi: Option<Hi>,
    /// +1 when the valid end was found last, −1 when the invalid one was.
    last: i8,
}

/// A bracket's valid end: t, its signed slack, the verdict and slacks the search reads, and
/// the joints (kept apart from the ~180-byte point: two short copies instead of a memcpy
/// call on every valid trial).
#[derive(Clone, Copy, Debug)]
struct Lo(f64, f64, Guide, Option<JointTrig>);

impl Lo {
    #[inline(always)]
    fn new(t: f64, f: f64, p: &Point) -> Self {
        Lo(t, f, p.guide(), p.joints())
    }
}

/// The margin clamped to the side its validity says (the margin only guides the search;
/// validity is decided by the violations).
#[inline(always)]
fn signed(p: &Point, key: Option<Constraint>) -> f64 {
    signed_guide(p.guide_ref(), key)
}

/// [`signed`] of what a point's guide keeps.
#[inline(always)]
fn signed_guide(p: &Guide, key: Option<Constraint>) -> f64 {
    let f = p.slack(key);
    if p.valid() {
        f.max(f64::MIN_POSITIVE)
    } else {
        f.min(-f64::MIN_POSITIVE)
    }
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
    /// The invalid end at `t`, evaluated as `q`.
    #[inline(always)]
    fn hi(&self, t: f64, q: &Point) -> Hi {
        let key = self
            .key
            .filter(|k| q.violations().contains(*k))
            .or(q.violations().first());
        Hi {
            t,
            f: signed(q, self.key),
            violations: q.violations(),
            key,
            f_key: signed(q, key),
        }
    }

    #[inline]
    fn at(&self, t: f64) -> Point {
        let [x, y] = self.point(t);
        self.ev.trial(x, y)
    }

    /// The polar point at distance `t`: centre + t·(dx, dy) (the trials' and the scan's).
    #[inline(always)]
    pub fn point(&self, t: f64) -> [f64; 2] {
        [
            self.center[0] + t * self.dir[0],
            self.center[1] + t * self.dir[1],
        ]
    }

    /// The trials at distances `t`, checked at once.
    #[inline]
    fn at_lanes(&self, t: [f64; LANES]) -> [Point; LANES] {
        let p = t.map(|t| self.point(t));
        self.ev.trial_lanes(p.map(|p| p[0]), p.map(|p| p[1]))
    }

    /// The ray length from `center` to the circle tilt = π (|center| ≤ π).
    pub fn length_to_cap(center: [f64; 2], dir: [f64; 2]) -> f64 {
        let b = center[0] * dir[0] + center[1] * dir[1];
        let c = center[0] * center[0] + center[1] * center[1] - PI * PI;
        (-b + (b * b - c).max(0.0).sqrt()).max(0.0)
    }

    /// A fixed march from `from` (valid, evaluated as `p`) by `step` until the first invalid
    /// point or the cap: the paper's "increasing the polar radius" with a coarse step.
    fn march(&self, from: f64, p: &Point, step: f64) -> Bracket {
        self.walk_out(Lo::new(from, signed(p, self.key), p), step, None, false)
    }

    /// The step the margin `f` predicts to the boundary, [`AIM`] tolerance past it.
    fn predicted(&self, f: f64, slope: Option<f64>) -> f64 {
        let guess = slope.map_or(4.0 * self.tolerance, |s| f.abs() / s);
        (guess + AIM * self.tolerance).clamp(AIM * self.tolerance, MAX_STEP)
    }

    /// The first two trials of a search from `guess` ([`PAIR`] tolerance either side of it,
    /// checked at once), or None where the search starts otherwise (a cold march, or one
    /// trial where the pair would reach the centre).
    #[inline(always)]
    pub fn pair(&self, guess: Option<f64>) -> Option<[f64; 2]> {
        let g = guess?.min(self.t_max);
        if !(g > 0.0) {
            return None;
        }
        let half = PAIR * self.tolerance;
        let (a, b) = (g - half, (g + half).min(self.t_max));
        (a > 0.0).then_some([a, b])
    }

    /// A bracket near `guess` (an estimate of the boundary): first two points [`PAIR`]
    /// tolerance either side of it, checked at once (a guess that good closes the bracket),
    /// else one point at it; then walk outward from the outer valid point, or inward from the
    /// inner invalid one, with steps the margin predicts (aimed [`AIM`] past the boundary),
    /// doubling when a prediction falls short.
    fn bracket(&self, guess: f64, slope: Option<f64>, center: &Point) -> Bracket {
        if let Some(pair) = self.pair(Some(guess)) {
            let [p, q] = self.at_lanes(pair);
            return self.paired(pair, &p, &q, slope, center);
        }
        let g = guess.min(self.t_max);
        if !(g > 0.0) {
            return self.march(0.0, center, COLD_STEP);
        }
        let p = self.at(g);
        let step = self.predicted(p.slack(self.key), slope);
        if p.valid() {
            self.walk_out(Lo::new(g, signed(&p, self.key), &p), step, slope, true)
        } else {
            self.walk_in(self.hi(g, &p), step, slope, center)
        }
    }

    /// The bracket from the first pair of trials at `[a, b]` ([`Ray::pair`]), evaluated as
    /// `p` and `q`.
    #[inline(always)]
    fn paired(
        &self,
        [a, b]: [f64; 2],
        p: &Point,
        q: &Point,
        slope: Option<f64>,
        center: &Point,
    ) -> Bracket {
        let (fp, fq) = (signed(p, self.key), signed(q, self.key));
        // The pair's slope (only where the pair does not close the bracket).
        let local = || {
            Some(((fp - fq) / (b - a)).abs())
                .filter(|s| s.is_finite() && *s > 0.0)
                .or(slope)
        };
        match (p.valid(), q.valid()) {
            (true, false) => Bracket {
                lo: Lo::new(a, fp, p),
                hi: Some(self.hi(b, q)),
                last: -1,
            },
            (true, true) => {
                self.walk_out(Lo::new(b, fq, q), self.predicted(fq, local()), slope, true)
            }
            // The first exit is inside the pair (or before it).
            (false, _) => self.walk_in(self.hi(a, p), self.predicted(fp, local()), slope, center),
        }
    }

    /// The bracket walking outward from the valid `lo` by `step`; with `grow`, the steps then
    /// predicted by the last two points' slope (a secant step, at least doubling).
    fn walk_out(&self, mut lo: Lo, mut step: f64, slope: Option<f64>, grow: bool) -> Bracket {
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
                    hi: Some(self.hi(x, &q)),
                    last: -1,
                };
            }
            let f = signed(&q, self.key);
            if grow {
                let local = ((lo.1 - f) / (x - lo.0)).abs();
                step = self
                    .predicted(
                        f,
                        Some(local).filter(|s| s.is_finite() && *s > 0.0).or(slope),
                    )
                    .max(2.0 * step);
            }
            lo = Lo::new(x, f, &q);
        }
    }

    /// The bracket walking inward from the invalid `hi` by `step` (to the centre at most),
    /// as [`Ray::walk_out`].
    fn walk_in(&self, mut hi: Hi, mut step: f64, slope: Option<f64>, center: &Point) -> Bracket {
        loop {
            let x = hi.t - step;
            if x <= 0.0 {
                return Bracket {
                    lo: Lo::new(0.0, signed(center, self.key), center),
                    hi: Some(hi),
                    last: 1,
                };
            }
            let q = self.at(x);
            if q.valid() {
                return Bracket {
                    lo: Lo::new(x, signed(&q, self.key), &q),
                    hi: Some(hi),
                    last: 1,
                };
            }
            let f = signed(&q, self.key);
            let local = ((hi.f - f) / (hi.t - x)).abs();
            step = self
                .predicted(
                    f,
                    Some(local).filter(|s| s.is_finite() && *s > 0.0).or(slope),
                )
                .max(2.0 * step);
            hi = self.hi(x, &q);
        }
    }

    /// Shrinks a bracket to at most the tolerance: regula falsi on the margin with the
    /// Illinois weighting, each trial aimed a little past its estimate toward the end that did
    /// not move last (so an accurate estimate closes the bracket in two evaluations), and a
    /// bisection whenever the same end moves three times in a row. Validity, not the margin,
    /// decides which end a trial replaces, so the result is a true bracket.
    #[inline(always)]
    fn refine(
        &self,
        lo: Lo,
        hi: Hi,
        mut last: i8,
    ) -> (f64, Option<JointTrig>, f64, Violations, f64, f64) {
        let Lo(mut lo_t, _, mut plo, mut jlo) = lo;
        let (mut hi_t, mut vhi) = (hi.t, hi.violations);
        let tol = self.tolerance;
        // Follow the slack of what breaks at the invalid end (it changes at corners).
        let mut key = hi.key;
        let (mut flo, mut fhi) = (signed_guide(&plo, key), hi.f_key);
        // The ends' signed slacks of `key` without the Illinois weights.
        let (mut raw_lo, mut raw_hi) = (flo, fhi);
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
                (lo_t, plo, jlo, flo) = (x, q.guide(), q.joints(), signed(&q, key));
                raw_lo = flo;
            } else {
                (hi_t, vhi) = (x, q.violations());
                if !key.is_some_and(|k| q.violations().contains(k)) {
                    key = q.violations().first();
                    flo = signed_guide(&plo, key);
                    raw_lo = flo;
                    same = 0;
                }
                fhi = signed(&q, key);
                raw_hi = fhi;
            }
        }
        let (flo, fhi) = (raw_lo, raw_hi);
        let slope = (flo - fhi) / (hi_t - lo_t);
        // The secant root inside the final bracket: far more accurate than either end, it is
        // what the next slices extrapolate from.
        let root = lo_t + (hi_t - lo_t) * (flo / (flo - fhi)).clamp(0.0, 1.0);
        (lo_t, jlo, hi_t, vhi, slope, root)
    }

    /// The boundary of this ray: its first exit from the valid set found from `guess` (or a
    /// cold march) and refined to the tolerance. The coarse scan ([`super::scan`]) then checks
    /// that the ray leaves the valid set only there.
    pub fn search(&self, guess: Option<f64>, slope: Option<f64>, center: &Point) -> RayHit {
        let b = match guess {
            Some(g) => self.bracket(g, slope, center),
            None => self.march(0.0, center, COLD_STEP),
        };
        self.finish(b)
    }

    /// [`Ray::search`] from `guess` whose first two trials, at `pair` = [`Ray::pair`]`(guess)`,
    /// were checked elsewhere (two rays' at once) as `p` and `q`: the same hit.
    #[cfg(target_arch = "x86_64")]
    pub fn search_paired(
        &self,
        pair: [f64; 2],
        [p, q]: [&Point; 2],
        slope: Option<f64>,
        center: &Point,
    ) -> RayHit {
        self.finish(self.paired(pair, p, q, slope, center))
    }

    /// The boundary refined between the valid distance `prev` (0: the centre) and the invalid
    /// `t`: the first exit where the scan found one before the search's; not star-shaped.
    pub fn first_exit(&self, prev: f64, t: f64, center: &Point) -> RayHit {
        let p = if prev > 0.0 { self.at(prev) } else { *center };
        let q = self.at(t);
        let mut hit = self.finish(Bracket {
            lo: Lo::new(prev, signed(&p, self.key), &p),
            hi: Some(self.hi(t, &q)),
            last: -1,
        });
        hit.star = false;
        hit
    }

    #[inline(always)]
    fn finish(&self, b: Bracket) -> RayHit {
        match b.hi {
            None => RayHit {
                t: b.lo.0,
                root: b.lo.0,
                joints: b.lo.3,
                bound_by: None,
                slope: None,
                star: true,
            },
            Some(hi) => {
                let (t, joints, _, vhi, slope, root) = self.refine(b.lo, hi, b.last);
                RayHit {
                    t,
                    root,
                    joints,
                    bound_by: vhi.first(),
                    slope: (slope.is_finite() && slope > 0.0).then_some(slope),
                    star: true,
                }
            }
        }
    }
}
