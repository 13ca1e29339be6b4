//! The coarse star-shape scan of a slice's rays: samples of each ray about a step apart in
//! the plane, inside its boundary and up to an extent beyond it. An invalid sample inside
//! means the ray leaves the valid set earlier than its search found; a valid one beyond means
//! it re-enters: the slice is not star-shaped from its centre along that ray (docs/design.md,
//! "Workspace"). The samples are checked two or four at a time ([`crate::lanes`]) while the
//! next rays are searched; a ray's finding changes the warm starts of the rays after it, so
//! those are searched again ([`super::slice`]).

use super::eval::Evaluator;
use super::ray::{Ray, RayHit};
use crate::lanes::{Lanes, MAX_LANES};
use crate::violations::Constraint;
use table::samples;
pub(crate) use table::ScanTable;

mod table;

/// The coarse star-shape scan of one ray: its step (0 = off), the ray's index and the angle
/// between rays.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scan<'a> {
    pub step: f64,
    /// How far beyond the boundary the ray is scanned.
    pub extent: f64,
    pub ray: usize,
    pub ray_spacing: f64,
    /// The inside samples' distances and thinning, shared by the slice's rays.
    pub inside: &'a ScanTable,
}

/// Whether `c` is one of leg 2's own constraints.
fn on_leg2(c: Constraint) -> bool {
    matches!(
        c,
        Constraint::UnreachableLeg2
            | Constraint::WorkingModeLeg2
            | Constraint::ConeB2
            | Constraint::ConeC2
            | Constraint::BaseB2
    )
}

/// What the coarse scan found on a ray: an invalid sample inside the boundary (after the
/// valid distance `prev`, 0 for the centre), or a valid one beyond it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Found {
    Exit { prev: f64, t: f64 },
    Reenters,
}

/// One sample: its ray, its distance along the ray and its polar point, and whether it lies
/// inside the ray's boundary.
#[derive(Clone, Copy, Debug)]
struct Sample {
    /// (Rays ≤ 100 000: [`super::WorkspaceOptions::validate`].)
    ray: u32,
    t: f64,
    x: f64,
    y: f64,
    inside: bool,
    /// The leg whose constraints a scalar verdict checks first (0 or 1): past the boundary,
    /// the leg whose constraint stopped the ray most likely breaks first.
    first: u8,
}

/// The queued samples of a slice's rays, in ray order and along each ray in scan order,
/// indexed from the slice's first; those checked are released a batch at a time
/// ([`Queue::release`]), so that a queue holds about one ray's samples, not the slice's.
#[derive(Debug, Default)]
pub(crate) struct Queue {
    /// The samples from the `base`-th on.
    samples: Vec<Sample>,
    base: usize,
}

impl Queue {
    /// How many checked samples are released at once.
    const RELEASE: usize = 4096;

    /// How many samples have been queued (released ones too).
    pub fn len(&self) -> usize {
        self.base + self.samples.len()
    }

    /// The most bytes a queue holds with scan step `step`: one ray's samples (a ray is at
    /// most 2π long, so at most 2π/step + 2 of them), a batch of checked ones and a few
    /// unchecked, with a vector's doubling.
    pub fn max_bytes(step: f64) -> f64 {
        let ray = 2.0 * std::f64::consts::PI / step + 2.0;
        let held = ray + (Self::RELEASE + 1 + MAX_LANES) as f64;
        2.0 * held * std::mem::size_of::<Sample>() as f64
    }

    /// Forgets the samples of ray `j` and after (a ray at or after the first unchecked
    /// sample's: none of them released).
    pub fn forget_from(&mut self, j: usize) {
        let keep = self.samples.partition_point(|s| (s.ray as usize) < j);
        self.samples.truncate(keep);
    }

    /// Releases the samples before the `checked`-th but the last of them (what a finding
    /// after them reads: the valid sample before it on its ray), once a batch of them is
    /// held.
    #[inline]
    pub fn release(&mut self, checked: usize) {
        let done = checked.saturating_sub(self.base + 1);
        if done >= Self::RELEASE {
            self.samples.drain(..done);
            self.base += done;
        }
    }

    /// Queues the samples of ray `j`, whose boundary is `hit`.
    pub fn push(&mut self, j: usize, ray: &Ray<'_>, hit: &RayHit, scan: &Scan<'_>) {
        let beyond = u8::from(hit.bound_by.is_some_and(on_leg2));
        let ray_index = j as u32;
        samples(ray, hit, scan, |t, inside, keep| {
            // Written always, kept when sampled: no branch on the thinning's pattern.
            let n = self.samples.len();
            let [x, y] = ray.point(t);
            self.samples.push(Sample {
                ray: ray_index,
                t,
                x,
                y,
                inside,
                first: if inside { 0 } else { beyond },
            });
            self.samples.truncate(n + usize::from(keep));
        });
        #[cfg(test)]
        HELD.with(|h| h.set(h.get().max(self.samples.capacity())));
    }

    /// The first ray with a finding among the samples `range`, and the finding: the samples
    /// checked `L::N` at a time, their verdicts read in order.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn first_finding<L: Lanes>(
        &self,
        range: std::ops::Range<usize>,
        ev: &Evaluator,
    ) -> Option<(usize, Found)> {
        let (mut xs, mut ys, mut first) = ([0.0; MAX_LANES], [0.0; MAX_LANES], [0; MAX_LANES]);
        let from = range.start - self.base;
        for (c, chunk) in self.samples[from..range.end - self.base]
            .chunks(L::N)
            .enumerate()
        {
            #[cfg(test)]
            super::eval::count(0, chunk.len() as u64, 0);
            // Inside samples should be valid, the others invalid.
            let mut inside = 0;
            for (i, s) in chunk.iter().enumerate() {
                (xs[i], ys[i], first[i]) = (s.x, s.y, s.first);
                inside |= u32::from(s.inside) << i;
            }
            let n = chunk.len();
            let odd = ev.valid_lanes::<L>(&xs[..n], &ys[..n], &first[..n]) ^ inside;
            if odd == 0 {
                continue;
            }
            // The first sample that is not as it should be; the one before it on its ray (if
            // any) is inside and valid.
            let at = from + c * L::N + odd.trailing_zeros() as usize;
            let s = self.samples[at];
            if !s.inside {
                return Some((s.ray as usize, Found::Reenters));
            }
            let prev = match at.checked_sub(1).map(|p| self.samples[p]) {
                Some(p) if p.ray == s.ray => p.t,
                _ => 0.0,
            };
            return Some((s.ray as usize, Found::Exit { prev, t: s.t }));
        }
        None
    }
}

#[cfg(test)]
thread_local! {
    /// The largest capacity of a queue on this thread (tests read it).
    pub(crate) static HELD: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

#[cfg(test)]
mod tests {
    use crate::workspace::{compute_workspace, Workspace, WorkspaceOptions};
    use crate::{Design, Limits, Preset};

    /// Every number of a workspace, as bits (NaN joints compare equal to themselves).
    fn bits(w: &Workspace) -> Vec<u64> {
        let mut out = Vec::new();
        for s in &w.slices {
            out.extend([s.torsion, s.center[0], s.center[1], s.area].map(f64::to_bits));
            out.push(u64::from(s.star_shaped));
            for (p, j) in s.boundary.iter().zip(&s.joints) {
                out.extend([p.x, p.y, p.azimuth, p.tilt, j[0], j[1], j[2]].map(f64::to_bits));
                out.push(p.bound_by.map_or(99, |c| u64::from(c.code())));
            }
            out.extend(s.non_star_rays.iter().map(|&k| k as u64));
        }
        out
    }

    /// A slice's queue holds about one ray's samples, whatever the rays ([`super::Queue::release`]):
    /// 300 rays scanned 0.05° apart to 360° past their boundary queue about a million
    /// samples, of which a few thousand are held at once.
    #[test]
    fn a_queue_holds_about_one_rays_samples() {
        let o = WorkspaceOptions {
            rays: 300,
            star_scan_step: 0.05f64.to_radians(),
            star_scan_extent: 2.0 * std::f64::consts::PI,
            ..Default::default()
        };
        super::HELD.with(|h| h.set(0));
        let before = crate::workspace::eval::EVALS.with(|c| c.get()[1]);
        let s = crate::workspace::compute_slice(
            &Design::default(),
            &Limits::default(),
            0.0,
            [0.0; 2],
            &o,
        )
        .unwrap()
        .unwrap();
        let scanned = crate::workspace::eval::EVALS.with(|c| c.get()[1]) - before;
        let held = super::HELD.with(|h| h.get());
        let bound =
            super::Queue::max_bytes(o.star_scan_step) / std::mem::size_of::<super::Sample>() as f64;
        assert!(
            s.star_shaped && scanned > 500_000,
            "{scanned} samples checked"
        );
        assert!(
            held > 0 && (held as f64) < bound && 50 * held < scanned as usize,
            "{held} held, bound {bound}"
        );
    }

    /// The scan four samples at a time (natively, where the CPU has AVX) and two at a time
    /// give the same workspace, bit for bit, for every preset under both limit sets, with
    /// the scan on (paper resolution) and at a coarse resolution where more slices are not
    /// star-shaped.
    #[test]
    fn four_lanes_and_two_give_the_same_bits() {
        let coarse = WorkspaceOptions {
            rays: 90,
            torsion_step: 3f64.to_radians(),
            star_scan_step: 0.5f64.to_radians(),
            ..Default::default()
        };
        let mut non_star = 0;
        for preset in Preset::ALL {
            for limits in [Limits::default(), Limits::paper_prototype()] {
                for o in [WorkspaceOptions::default(), coarse] {
                    let d = Design::preset(preset);
                    let run = |baseline: bool| {
                        crate::workspace::builder::BASELINE.with(|b| b.set(baseline));
                        let w = compute_workspace(&d, &limits, &o).unwrap();
                        crate::workspace::builder::BASELINE.with(|b| b.set(false));
                        w
                    };
                    let (four, two) = (run(false), run(true));
                    assert_eq!(bits(&four), bits(&two), "{preset}");
                    non_star += two
                        .slices
                        .iter()
                        .map(|s| s.non_star_rays.len())
                        .sum::<usize>();
                }
            }
        }
        // The rays' corrections after a finding are exercised too.
        assert!(non_star > 10, "{non_star} non-star rays");
    }
}
