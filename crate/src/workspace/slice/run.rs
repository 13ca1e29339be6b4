//! A slice traced ray by ray ([`Run`]): alone ([`trace`]), or two slices in lockstep
//! ([`trace_two_avx`]: the up and the down sweep's, their first trials four at once).

use super::{Aimed, RayMemo, Trace, Tracer, Trail, Warm};
#[cfg(test)]
use super::{RayStat, RAYS};
use crate::lanes::Lanes;
use crate::workspace::eval::{Evaluator, Point};
use crate::workspace::polygon::area_centroid;
use crate::workspace::ray::RayHit;
use crate::workspace::scan::{Found, Queue, Scan};
use crate::workspace::Slice;
use std::f64::consts::PI;

/// A slice being traced. Each ray's coarse-scan samples are queued as it is searched and
/// checked `L::N` at a time while the next rays are searched (the checks' arithmetic overlaps
/// the searches' chains of dependent steps): at the first ray whose scan finds something, its
/// boundary is corrected and the rays after it are forgotten and searched again (the same
/// result as scanning each ray before searching the next).
pub(crate) struct Run<'a> {
    tr: Trace<'a>,
    tracer: &'a Tracer<'a>,
    /// The angle between rays.
    ray_spacing: f64,
    torsion: f64,
    center_point: Point,
    queue: Queue,
    /// Each searched ray's trail before it, its guess before the drift's correction and its
    /// hit (what a correction starts again from).
    snapshots: Vec<(Trail, Option<f64>, RayHit)>,
    /// How many queued samples are checked.
    checked: usize,
    /// The next ray to search.
    k: usize,
    /// The rays' statistics, in ray order.
    #[cfg(test)]
    stats: Vec<RayStat>,
}

/// Trial rounds on this thread so far (tests count a ray's).
#[inline(always)]
fn rounds() -> u64 {
    #[cfg(test)]
    return crate::workspace::eval::EVALS.with(|c| c.get()[2]);
    #[cfg(not(test))]
    0
}

impl<'a> Run<'a> {
    /// The slice `start`: at the evaluator's torsion from the centre (valid, evaluated), with
    /// the previous slices' warm start.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn new(
        tracer: &'a Tracer<'a>,
        (ev, torsion, (center, center_point), warm): Start<'a>,
    ) -> Self {
        let n = tracer.dirs.len();
        Run {
            tr: Trace::new(tracer, ev, center, warm),
            tracer,
            ray_spacing: 2.0 * PI / n as f64,
            torsion,
            center_point,
            queue: Queue::default(),
            snapshots: Vec::with_capacity(n),
            checked: 0,
            k: 0,
            #[cfg(test)]
            stats: Vec::with_capacity(n),
        }
    }

    /// The next ray to search, aimed (None when every ray is traced).
    #[inline(always)]
    pub fn next(&self) -> Option<Aimed<'a>> {
        if self.k < self.tr.dirs.len() {
            Some(self.tr.aim(self.k))
        } else {
            None
        }
    }

    /// Searches the ray [`Run::next`] aimed, alone.
    #[inline(always)]
    pub fn search<L: Lanes>(&mut self, aimed: Aimed<'a>) {
        let before = rounds();
        let hit = aimed
            .ray
            .search(aimed.guess, aimed.slope, &self.center_point);
        self.searched::<L>(aimed, hit, rounds() - before);
    }

    /// Searches the ray [`Run::next`] aimed, whose first pair of trials, at `pair`, was
    /// checked with another ray's as `trials`.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    fn search_paired<L: Lanes>(&mut self, aimed: Aimed<'a>, pair: [f64; 2], trials: [&Point; 2]) {
        let before = rounds();
        let hit = aimed
            .ray
            .search_paired(pair, trials, aimed.slope, &self.center_point);
        self.searched::<L>(aimed, hit, 1 + rounds() - before);
    }

    /// The next ray's `hit` (of `aimed` = [`Run::next`], in `rounds` trial rounds, which tests
    /// count): its samples queued, the whole chunks of the queue checked (all of it after the
    /// last ray) and a finding corrected.
    #[inline(always)]
    pub fn searched<L: Lanes>(&mut self, aimed: Aimed<'a>, hit: RayHit, rounds: u64) {
        let Aimed {
            ray, guess, raw, ..
        } = aimed;
        let k = self.k;
        let n = self.tr.dirs.len();
        #[cfg(test)]
        self.stats.push(RayStat {
            rounds: rounds as u32,
            guess_error: guess.map_or(f64::NAN, |g| (g - hit.root) / self.tr.tolerance),
            warm: self.tr.warm.is_some(),
        });
        #[cfg(not(test))]
        let _ = (guess, rounds);
        let tracer = self.tracer;
        if tracer.scan_step > 0.0 {
            let scan = Scan {
                step: tracer.scan_step,
                extent: tracer.scan_extent,
                ray: k,
                ray_spacing: self.ray_spacing,
                inside: tracer.inside,
            };
            self.queue.push(k, &ray, &hit, &scan);
        }
        self.snapshots.truncate(k);
        // (`aim` leaves the trail as it was.)
        self.snapshots.push((self.tr.trail, raw, hit));
        self.tr.record(k, raw, hit);
        self.k = k + 1;
        // Whole chunks while rays remain to be searched, then the rest.
        let (queued, checked) = (self.queue.len(), self.checked);
        let upto = if self.k < n {
            queued - (queued - checked) % L::N
        } else {
            queued
        };
        let Some((j, found)) = self.queue.first_finding::<L>(checked..upto, self.tr.ev) else {
            self.checked = upto;
            self.queue.release(upto);
            return;
        };
        // The first finding: ray j's boundary corrected, the rays after it searched again.
        let (trail, raw, hit) = self.snapshots[j];
        self.tr.undo(j, trail);
        self.queue.forget_from(j);
        self.checked = self.queue.len();
        #[cfg(test)]
        self.stats.truncate(j + 1);
        let hit = match found {
            Found::Exit { prev, t } => self.tr.aim(j).ray.first_exit(prev, t, &self.center_point),
            Found::Reenters => RayHit { star: false, ..hit },
        };
        self.tr.record(j, raw, hit);
        self.k = j + 1;
    }

    /// The traced slice and its rays' memos, the next slices' warm start: the angles of every
    /// ray computed at once, after the searches (independent of each other and of the next
    /// ray's search), `L::N` at a time: each ray's three joints (none where a leg cannot
    /// reach: NaN) and its azimuth.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn finish<L: Lanes>(self) -> (Slice, Vec<RayMemo>) {
        #[cfg(test)]
        RAYS.with(|r| r.borrow_mut().extend_from_slice(&self.stats));
        let Trace {
            mut boundary,
            trig,
            memos,
            non_star_rays,
            center,
            ..
        } = self.tr;
        let n = boundary.len();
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
            torsion: self.torsion,
            center,
            center_joints: self.center_point.theta().unwrap_or([f64::NAN; 3]),
            star_shaped: non_star_rays.is_empty(),
            non_star_rays,
            boundary,
            joints,
            area,
            centroid,
        };
        (slice, memos)
    }
}

/// One slice to trace: its evaluator (the torsion's plane), torsion, centre (valid, evaluated)
/// and warm start.
pub(crate) type Start<'a> = (&'a Evaluator, f64, ([f64; 2], Point), Option<Warm<'a>>);

/// Traces the slice `start`; returns it with its rays' memos, the next slices' warm start
/// ([`Run`]).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(crate) fn trace<L: Lanes>(tracer: &Tracer<'_>, start: Start<'_>) -> (Slice, Vec<RayMemo>) {
    let mut run = Run::new(tracer, start);
    while let Some(aimed) = run.next() {
        run.search::<L>(aimed);
    }
    run.finish::<L>()
}

/// [`trace`] compiled for CPUs with AVX, its scan four samples at a time.
///
/// # Safety
///
/// Only where `is_x86_feature_detected!("avx")`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
pub(crate) unsafe fn trace_avx(tracer: &Tracer<'_>, start: Start<'_>) -> (Slice, Vec<RayMemo>) {
    trace::<crate::lanes::F4>(tracer, start)
}

/// Two slices of one design and limits (the up and the down sweep's, independent of each
/// other) traced in lockstep, with AVX: where both slices' next rays start with a pair of
/// trials, the four trials are checked at once ([`Evaluator::trial_four`]), else each ray is
/// searched alone. Every lane is the scalar trial and each slice's rays, scan and corrections
/// are its own, so each slice is the one [`trace`] gives, bit for bit.
///
/// # Safety
///
/// Only where `is_x86_feature_detected!("avx")`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
pub(crate) unsafe fn trace_two_avx(
    tracer: &Tracer<'_>,
    [a, b]: [Start<'_>; 2],
) -> [(Slice, Vec<RayMemo>); 2] {
    use crate::lanes::F4;
    let mut runs = [Run::new(tracer, a), Run::new(tracer, b)];
    loop {
        match (runs[0].next(), runs[1].next()) {
            (Some(x), Some(y)) => match (x.ray.pair(x.guess), y.ray.pair(y.guess)) {
                (Some(px), Some(py)) => {
                    let (p0, p1) = (x.ray.point(px[0]), x.ray.point(px[1]));
                    let (p2, p3) = (y.ray.point(py[0]), y.ray.point(py[1]));
                    let trials = x.ray.ev.trial_four(
                        y.ray.ev,
                        [p0[0], p1[0], p2[0], p3[0]],
                        [p0[1], p1[1], p2[1], p3[1]],
                    );
                    let [r0, r1] = &mut runs;
                    r0.search_paired::<F4>(x, px, [&trials[0], &trials[1]]);
                    r1.search_paired::<F4>(y, py, [&trials[2], &trials[3]]);
                }
                _ => {
                    runs[0].search::<F4>(x);
                    runs[1].search::<F4>(y);
                }
            },
            (Some(x), None) => runs[0].search::<F4>(x),
            (None, Some(y)) => runs[1].search::<F4>(y),
            (None, None) => break,
        }
    }
    let [r0, r1] = runs;
    [r0.finish::<F4>(), r1.finish::<F4>()]
}
