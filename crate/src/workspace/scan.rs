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

/// Whether `k` is a multiple of the m of `c` = [`divisor`]`(m)`: one multiplication instead of a
/// division (D. Lemire, "Faster remainder by direct computation", 2019).
#[inline]
fn divides(c: u64, k: u32) -> bool {
    u64::from(k).wrapping_mul(c) <= c.wrapping_sub(1)
}

/// The constant of [`divides`] for m ≥ 1 (m past 32 bits divides only k = 0, as c = 1 says).
fn divisor(m: usize) -> u64 {
    match u32::try_from(m) {
        Ok(m) => (u64::MAX / u64::from(m)).wrapping_add(1),
        Err(_) => 1,
    }
}

/// The inside samples of every ray of a workspace: distances t = step, 2·step, … (accumulated
/// as the scan does) with the [`divisor`] of their thinning m = ⌊step/(t·Δα)⌋ ≥ 1, up to
/// [`ScanTable::LEN`] of them (the scan computes farther ones itself), and for each ray the
/// first of them (up to [`ScanTable::LISTED`]) on that ray: a ray reads the few samples it
/// has there instead of testing every distance.
#[derive(Clone, Debug, Default)]
pub(crate) struct ScanTable {
    samples: Vec<(f64, u64)>,
    /// How many samples the rays' lists cover.
    listed: usize,
    /// Ray k's samples below `listed`, by index: `lists[starts[k]..starts[k + 1]]`.
    starts: Vec<usize>,
    lists: Vec<u16>,
}

impl ScanTable {
    const LEN: usize = 1024;
    /// The rays' lists cover the samples closer than this many steps (the others are
    /// sampled on nearly every ray there).
    const LISTED: usize = 64;

    /// The table for `step` (> 0) and `rays` rays Δα apart, for rays up to `t_max` long.
    pub fn new(step: f64, ray_spacing: f64, t_max: f64, rays: usize) -> Self {
        let mut samples = Vec::new();
        let mut t = step;
        while step > 0.0 && t < t_max && samples.len() < Self::LEN {
            samples.push((t, divisor(thinning(step, t, ray_spacing))));
            t += step;
        }
        // Past the first sample on every ray (m = 1), every ray is sampled everywhere.
        let every = divisor(1);
        let listed = samples
            .iter()
            .take(Self::LISTED)
            .position(|&(_, c)| c == every)
            .unwrap_or(samples.len().min(Self::LISTED));
        let (mut starts, mut lists) = (vec![0], Vec::new());
        for k in 0..rays {
            for (j, &(t, c)) in samples[..listed].iter().enumerate() {
                let on = match u32::try_from(k) {
                    Ok(k) => divides(c, k),
                    Err(_) => sampled(step, t, ray_spacing, k),
                };
                if on {
                    // j < LISTED < 2^16.
                    lists.push(j as u16);
                }
            }
            starts.push(lists.len());
        }
        ScanTable {
            samples,
            listed,
            starts,
            lists,
        }
    }
}

/// Every m-th ray is sampled at distance t, m = ⌊step/(t·Δα)⌋ ≥ 1, so that the samples are
/// about `step` apart in the plane.
#[inline]
fn thinning(step: f64, t: f64, ray_spacing: f64) -> usize {
    ((step / (t * ray_spacing)) as usize).max(1)
}

/// Whether ray `k` is sampled at distance `t`: every m-th ray, m = ⌊q⌋ ≥ 1 with
/// q = step/(t·Δα) (the quotient of [`thinning`]). m ≤ 1/Δα < 2^32 for t ≥ step, so it
/// converts to 32 bits exactly; a shorter t (a scan end close to the centre) saturates to
/// u32::MAX, which, like the exact m, divides no ray index but 0.
#[inline]
fn sampled(step: f64, t: f64, ray_spacing: f64, k: usize) -> bool {
    let q = step / (t * ray_spacing);
    // ⌊q⌋ ≤ 1: every ray, without the conversion and the remainder.
    if q < 2.0 {
        return true;
    }
    let m = q as u32;
    match u32::try_from(k) {
        Ok(k) => k % m == 0,
        Err(_) => k % m as usize == 0,
    }
}

impl Scan<'_> {
    /// Whether this ray is sampled at distance `t` ([`sampled`]).
    #[inline]
    fn sampled(&self, t: f64) -> bool {
        sampled(self.step, t, self.ray_spacing, self.ray)
    }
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
    ray: usize,
    t: f64,
    x: f64,
    y: f64,
    inside: bool,
    /// The leg whose constraints a scalar verdict checks first (0 or 1): past the boundary,
    /// the leg whose constraint stopped the ray most likely breaks first.
    first: u8,
}

/// The queued samples of a slice's rays, in ray order and along each ray in scan order.
#[derive(Debug, Default)]
pub(crate) struct Queue {
    samples: Vec<Sample>,
}

impl Queue {
    /// How many samples are queued.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Forgets the samples of ray `j` and after.
    pub fn forget_from(&mut self, j: usize) {
        let keep = self.samples.partition_point(|s| s.ray < j);
        self.samples.truncate(keep);
    }

    /// Queues the samples of ray `j`, whose boundary is `hit`.
    pub fn push(&mut self, j: usize, ray: &Ray<'_>, hit: &RayHit, scan: &Scan<'_>) {
        let beyond = u8::from(hit.bound_by.is_some_and(on_leg2));
        samples(ray, hit, scan, |t, inside, keep| {
            // Written always, kept when sampled: no branch on the thinning's pattern.
            let n = self.samples.len();
            let [x, y] = ray.point(t);
            self.samples.push(Sample {
                ray: j,
                t,
                x,
                y,
                inside,
                first: if inside { 0 } else { beyond },
            });
            self.samples.truncate(n + usize::from(keep));
        });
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
        let from = range.start;
        for (c, chunk) in self.samples[range].chunks(L::N).enumerate() {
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
                return Some((s.ray, Found::Reenters));
            }
            let prev = match at.checked_sub(1).map(|p| self.samples[p]) {
                Some(p) if p.ray == s.ray => p.t,
                _ => 0.0,
            };
            return Some((s.ray, Found::Exit { prev, t: s.t }));
        }
        None
    }
}

/// The scan's samples of the ray whose boundary is `hit`, in order, to `emit` (distance,
/// whether inside the boundary, whether sampled: `emit` keeps only those sampled): inside,
/// every m-th ray at distance t, m = ⌊step/(t·Δα)⌋, so that the samples are about `step`
/// apart in the plane; outside likewise, up to `scan.extent` beyond the boundary (when a
/// constraint bounds the ray).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn samples(ray: &Ray<'_>, hit: &RayHit, scan: &Scan<'_>, mut emit: impl FnMut(f64, bool, bool)) {
    let step = scan.step;
    let table = scan.inside;
    let entries = &table.samples;
    let k = scan.ray;
    // The ray's own list first, then the rest of the table, then past it.
    let mut stopped = false;
    let list = match (table.starts.get(k), table.starts.get(k + 1)) {
        (Some(&a), Some(&b)) => &table.lists[a..b],
        _ => &[],
    };
    for &j in list {
        let x = entries[usize::from(j)].0;
        if !(x < hit.t) {
            stopped = true;
            break;
        }
        emit(x, true, true);
    }
    if !stopped {
        let k32 = u32::try_from(k).ok();
        for &(x, c) in &entries[table.listed..] {
            if !(x < hit.t) {
                stopped = true;
                break;
            }
            emit(
                x,
                true,
                k32.map_or_else(|| scan.sampled(x), |k| divides(c, k)),
            );
        }
    }
    if !stopped && entries.len() == ScanTable::LEN {
        let mut t = entries[ScanTable::LEN - 1].0 + step;
        while t < hit.t {
            emit(t, true, scan.sampled(t));
            t += step;
        }
    }
    if hit.bound_by.is_some() {
        let end = (hit.t + scan.extent).min(ray.t_max);
        let mut t = hit.t + ray.tolerance + step;
        while t < end + step {
            let x = t.min(end);
            emit(x, false, scan.sampled(x));
            if x >= end {
                break;
            }
            t = x + step;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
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

    #[test]
    fn divides_is_the_remainder_test() {
        // m past 32 bits only where usize has them (not on wasm32).
        let past_32_bits = 1usize.checked_shl(40).filter(|&m| m > 0);
        for m in (1..200)
            .chain([1 << 20, u32::MAX as usize])
            .chain(past_32_bits)
        {
            let c = divisor(m);
            for k in (0..1000u32).chain([u32::MAX - 1, u32::MAX]) {
                assert_eq!(divides(c, k), k as usize % m == 0, "{k} % {m}");
            }
        }
    }
}
