//! Where the star-shape scan samples a ray: about a step apart in the plane (every m-th ray
//! at distance t), inside its boundary from per-ray lists built once a workspace, and past it
//! up to the scan's extent ([`super`]).

use super::Scan;
use crate::workspace::ray::{Ray, RayHit};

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
    /// [`divisor`]`(m)` for every thinning m of a sample past the boundary (m < 1/Δα + 2):
    /// their remainder tests without a division.
    divisors: Vec<u64>,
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
                    Err(_) => sampled(step, t, ray_spacing, k, &[]),
                };
                if on {
                    // j < LISTED < 2^16.
                    lists.push(j as u16);
                }
            }
            starts.push(lists.len());
        }
        // Past the boundary t > step, so m = ⌊step/(t·Δα)⌋ < 1/Δα (but for a scan end nearer
        // the centre than a step, which `sampled` leaves to the remainder).
        let most = if ray_spacing > 0.0 {
            (1.0 / ray_spacing).min(u16::MAX as f64) as usize + 2
        } else {
            0
        };
        ScanTable {
            samples,
            listed,
            starts,
            lists,
            // (m = 0 never: q ≥ 2 there.)
            divisors: (0..most).map(|m| divisor(m.max(1))).collect(),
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
/// u32::MAX, which, like the exact m, divides no ray index but 0. The remainder test is a
/// multiplication by `divisors[m]` ([`divides`]) where the table has m.
#[inline(always)]
fn sampled(step: f64, t: f64, ray_spacing: f64, k: usize, divisors: &[u64]) -> bool {
    let q = step / (t * ray_spacing);
    // ⌊q⌋ ≤ 1: every ray, without the conversion and the remainder.
    if q < 2.0 {
        return true;
    }
    let m = q as u32;
    match (u32::try_from(k), divisors.get(m as usize)) {
        (Ok(k), Some(&c)) => divides(c, k),
        (Ok(k), None) => k % m == 0,
        (Err(_), _) => k % m as usize == 0,
    }
}

impl Scan<'_> {
    /// Whether this ray is sampled at distance `t` ([`sampled`], with the workspace's
    /// divisors).
    #[inline(always)]
    fn sampled(&self, t: f64) -> bool {
        sampled(
            self.step,
            t,
            self.ray_spacing,
            self.ray,
            &self.inside.divisors,
        )
    }
}

/// The scan's samples of the ray whose boundary is `hit`, in order, to `emit` (distance,
/// whether inside the boundary, whether sampled: `emit` keeps only those sampled): inside,
/// every m-th ray at distance t, m = ⌊step/(t·Δα)⌋, so that the samples are about `step`
/// apart in the plane; outside likewise, up to `scan.extent` beyond the boundary (when a
/// constraint bounds the ray).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(super) fn samples(
    ray: &Ray<'_>,
    hit: &RayHit,
    scan: &Scan<'_>,
    mut emit: impl FnMut(f64, bool, bool),
) {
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

    /// The thinning test by the table's divisors is the remainder's, at every distance from a
    /// step to the longest ray, on every ray, for coarse and fine rays and scan steps.
    #[test]
    fn table_thinning_is_sampled() {
        for (rays, step_deg) in [(360, 2.0), (90, 0.5), (3600, 0.01), (7, 1.0)] {
            let step = f64::to_radians(step_deg);
            let spacing = 2.0 * std::f64::consts::PI / rays as f64;
            let table = ScanTable::new(step, spacing, 2.0 * std::f64::consts::PI, rays);
            let mut kept = 0;
            for k in (0..rays).step_by(rays / 60 + 1).chain([rays - 1]) {
                let mut t = step * 1.000_001;
                while t < 2.0 * std::f64::consts::PI {
                    let want = sampled(step, t, spacing, k, &[]);
                    assert_eq!(sampled(step, t, spacing, k, &table.divisors), want);
                    kept += usize::from(want);
                    t *= 1.013;
                }
            }
            assert!(kept > 100, "{kept}");
        }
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
