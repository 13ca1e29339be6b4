//! The builder's slices to trace: the next up and down slice's torsion, centre and warm start,
//! and their tracing, one at a time or two in lockstep.

use super::{Job, WorkspaceBuilder};
use crate::workspace::eval::{Evaluator, Point};
use crate::workspace::slice::{trace, RayMemo, Tracer, Warm};
use crate::workspace::{Slice, StopReason};

impl WorkspaceBuilder {
    /// Whether |torsion| is past the largest computed (`max_torsion`, give or take rounding).
    fn past_limit(&self, torsion: f64) -> bool {
        torsion.abs() > self.options.max_torsion * (1.0 + 1e-12)
    }

    /// The next up slice: its torsion, centre and warm start (None past the torsion limit).
    pub(super) fn up_job(&self) -> Option<Job<'_>> {
        let j = self.up.len();
        let torsion = j as f64 * self.options.torsion_step;
        if self.past_limit(torsion) {
            return None;
        }
        let warm = self.up.last().map(|p| Warm {
            previous: &p.boundary,
            memos: [1, 2, 3].map(|i| j.checked_sub(i).map(|i| &self.up_memos[i][..])),
        });
        let center = self.up.last().map_or([0.0, 0.0], |s| s.centroid);
        Some((torsion, center, warm))
    }

    /// The next down slice (after every one in `down`), from slice 0's centroid and memos and
    /// the down ones; or why the down sweep ends there.
    pub(super) fn down_job(&self) -> Result<Job<'_>, StopReason> {
        let Some(first) = self.up.first() else {
            return Err(StopReason::CenterInvalid);
        };
        let m = self.down.len();
        let torsion = -((m + 1) as f64) * self.options.torsion_step;
        if self.past_limit(torsion) {
            return Err(StopReason::TorsionLimit);
        }
        let previous = self.down.last().unwrap_or(first);
        // The slices before, most recent first: down ones, then slice 0 and up.
        let memo = |i: usize| {
            if i < m {
                Some(&self.down_memos[m - 1 - i][..])
            } else {
                self.up_memos.get(i - m).map(|v| &v[..])
            }
        };
        let warm = Some(Warm {
            previous: &previous.boundary,
            memos: [memo(0), memo(1), memo(2)],
        });
        Ok((torsion, previous.centroid, warm))
    }

    pub(super) fn push_down(&mut self, (s, memos): (Slice, Vec<RayMemo>)) {
        self.down_memos.push(memos);
        self.down.push(s);
    }

    pub(super) fn end_down(&mut self, stop: StopReason) {
        (self.stop_down, self.down_over) = (stop, true);
    }

    fn tracer(&self) -> Tracer<'_> {
        Tracer {
            dirs: &self.dirs,
            tolerance: self.options.tolerance,
            scan_step: self.options.star_scan_step,
            scan_extent: self.options.star_scan_extent,
            inside: &self.scan_table,
        }
    }

    /// The slice `job` (None when its centre is not a valid pose).
    pub(super) fn trace(&self, (torsion, center, warm): Job<'_>) -> Option<(Slice, Vec<RayMemo>)> {
        let ev = self.evaluator.with_torsion(torsion);
        let centre_point = ev.eval(center[0], center[1]);
        centre_point
            .valid()
            .then(|| self.trace_from(&ev, torsion, (center, centre_point), warm))
    }

    /// The slice at `ev`'s torsion from a valid centre (evaluated).
    fn trace_from(
        &self,
        ev: &Evaluator,
        torsion: f64,
        center: ([f64; 2], Point),
        warm: Option<Warm<'_>>,
    ) -> (Slice, Vec<RayMemo>) {
        let tracer = self.tracer();
        #[cfg(target_arch = "x86_64")]
        if four_lanes() {
            // SAFETY: AVX is there (`four_lanes`).
            return unsafe {
                crate::workspace::slice::trace_avx(&tracer, (ev, torsion, center, warm))
            };
        }
        trace::<crate::lanes::F>(&tracer, (ev, torsion, center, warm))
    }

    /// The slices `jobs` (None where a centre is not a valid pose), in lockstep where both
    /// are and there are four lanes ([`four_lanes`]).
    pub(super) fn trace_two(&self, jobs: [Job<'_>; 2]) -> [Option<(Slice, Vec<RayMemo>)>; 2] {
        let [(ta, ca, wa), (tb, cb, wb)] = jobs;
        let (ea, eb) = (
            self.evaluator.with_torsion(ta),
            self.evaluator.with_torsion(tb),
        );
        let (pa, pb) = (ea.eval(ca[0], ca[1]), eb.eval(cb[0], cb[1]));
        #[cfg(target_arch = "x86_64")]
        if pa.valid() && pb.valid() && four_lanes() {
            let tracer = self.tracer();
            // SAFETY: AVX is there (`four_lanes`).
            let [a, b] = unsafe {
                crate::workspace::slice::trace_two_avx(
                    &tracer,
                    [(&ea, ta, (ca, pa), wa), (&eb, tb, (cb, pb), wb)],
                )
            };
            return [Some(a), Some(b)];
        }
        [
            pa.valid().then(|| self.trace_from(&ea, ta, (ca, pa), wa)),
            pb.valid().then(|| self.trace_from(&eb, tb, (cb, pb), wb)),
        ]
    }
}

#[cfg(test)]
thread_local! {
    /// Tests set it to trace with two lanes where AVX would give four.
    pub(crate) static BASELINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Whether slices are traced with four lanes (natively where the CPU has AVX, but in tests
/// that ask for two, [`BASELINE`]): a slice alone by `trace_avx`, an up and a down slice in
/// lockstep by `trace_two_avx`.
pub(super) fn four_lanes() -> bool {
    #[cfg(all(target_arch = "x86_64", test))]
    return std::is_x86_feature_detected!("avx") && !BASELINE.with(|b| b.get());
    #[cfg(all(target_arch = "x86_64", not(test)))]
    return std::is_x86_feature_detected!("avx");
    #[cfg(not(target_arch = "x86_64"))]
    false
}
