//! Where the surfaces' rings sample each slice's boundary: evenly in arc length from an aligned
//! start, each ring turned to match the previous one (see [`slice_samples`]).

use super::super::Workspace;
use crate::math;

/// Where a ring's samples fall: for each, the boundary point it starts from and the fraction
/// of the way to the next one (`(k, s)`: the point is `(1 − s)·p_k + s·p_{k+1}`).
pub(super) type Samples = Vec<(usize, f64)>;

/// `n` samples of the closed polygon `ring`, evenly spaced in arc length, starting where the ray
/// from the polygon's area centroid along +x leaves it (its outermost crossing; the rightmost
/// vertex if it crosses none).
///
/// Why: each slice's rays are cast from that slice's own centre, and the centres jump (the
/// ψ = 0 slice is traced from the home pose, its neighbours from its centroid, ≈ 12° away on
/// the default design), so "ray k" of two neighbouring slices can hit far-apart parts of the
/// boundary. Joining them ray to ray twisted the tube into thin flaps (mid-height) and
/// zigzags (the small top and bottom slices, where a centre shift is large against the
/// slice). Samples at the same fraction of arc length from an aligned start match points that
/// correspond along the boundary, whatever the centres.
fn arc_samples(ring: &[[f64; 2]], n: usize) -> Samples {
    let m = ring.len();
    if m == 0 || n == 0 {
        return Vec::new();
    }
    let (c, _) = centroid(ring);
    // The start: the outermost crossing of the +x ray from the centroid.
    let mut start: Option<(usize, f64, f64)> = None; // (edge, s, t along the ray)
    for k in 0..m {
        let (p, q) = (ring[k], ring[(k + 1) % m]);
        let (dy0, dy1) = (p[1] - c[1], q[1] - c[1]);
        if (dy0 < 0.0) == (dy1 < 0.0) || dy0 == dy1 {
            continue;
        }
        let s = dy0 / (dy0 - dy1);
        let t = p[0] + s * (q[0] - p[0]) - c[0];
        let further = match start {
            Some((_, _, best)) => t > best,
            None => true,
        };
        if t >= 0.0 && further {
            start = Some((k, s, t));
        }
    }
    let (k0, s0) = match start {
        Some((k, s, _)) => (k, s),
        None => {
            let k = (0..m)
                .max_by(|&a, &b| ring[a][0].total_cmp(&ring[b][0]))
                .unwrap_or(0);
            (k, 0.0)
        }
    };
    let len = |k: usize| {
        let (p, q) = (ring[k % m], ring[(k + 1) % m]);
        math::hypot(q[0] - p[0], q[1] - p[1])
    };
    let total: f64 = (0..m).map(len).sum();
    if total.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return (0..n).map(|i| (i * m / n, 0.0)).collect();
    }
    // Walk the edges from the start, placing a sample every total/n of arc length.
    let mut out = Vec::with_capacity(n);
    let mut edge = k0;
    let mut along = s0 * len(k0); // arc length from the start of `edge` to the walker
    let mut walked = 0.0; // arc length from the start point
    let mut remaining_on_edge = len(k0) - along;
    for i in 0..n {
        let target = total * i as f64 / n as f64;
        while walked + remaining_on_edge < target && edge < k0 + m {
            walked += remaining_on_edge;
            edge += 1;
            along = 0.0;
            remaining_on_edge = len(edge);
        }
        let l = len(edge);
        let a = along + (target - walked);
        let s = if l > 0.0 {
            (a / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push((edge % m, s));
    }
    out
}

/// The area centroid of a closed polygon (shoelace); the vertex mean when its area is zero.
fn centroid(ring: &[[f64; 2]]) -> ([f64; 2], f64) {
    let m = ring.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..m {
        let (p, q) = (ring[k], ring[(k + 1) % m]);
        let cross = p[0] * q[1] - q[0] * p[1];
        a2 += cross;
        cx += (p[0] + q[0]) * cross;
        cy += (p[1] + q[1]) * cross;
    }
    if a2.abs() > 1e-300 {
        ([cx / (3.0 * a2), cy / (3.0 * a2)], 0.5 * a2)
    } else {
        let n = m.max(1) as f64;
        (
            [
                ring.iter().map(|p| p[0]).sum::<f64>() / n,
                ring.iter().map(|p| p[1]).sum::<f64>() / n,
            ],
            0.0,
        )
    }
}

/// How many points each ring of the surfaces has for `samples` asked: at most the fewest rays
/// of a slice (every ray when `samples` is at least the rays), at least 3 (unless a slice has
/// fewer rays).
pub(super) fn ring_points(workspace: &Workspace, samples: usize) -> usize {
    let rays = workspace
        .slices
        .iter()
        .map(|s| s.boundary.len())
        .min()
        .unwrap_or(0);
    samples.max(3).min(rays)
}

/// The samples of every slice's boundary (one ring per slice, `n` samples each, see
/// [`ring_points`]), each ring's start turned (a cyclic shift of its samples) to match the
/// previous ring's best in least squares: near the ends of the sweep a small slice's "+x"
/// start is not stable.
pub(super) fn slice_samples(workspace: &Workspace, n: usize) -> Vec<Samples> {
    let mut out: Vec<Samples> = Vec::with_capacity(workspace.slices.len());
    let mut previous: Option<Vec<[f64; 2]>> = None;
    for s in &workspace.slices {
        let ring: Vec<[f64; 2]> = s.boundary.iter().map(|p| [p.x, p.y]).collect();
        let mut at = arc_samples(&ring, n);
        let points = interpolate(&ring, &at);
        if let Some(prev) = previous.as_ref().filter(|p| p.len() == points.len()) {
            at.rotate_left(best_shift(prev, &points));
        }
        previous = Some(interpolate(&ring, &at));
        out.push(at);
    }
    out
}

/// The cyclic shift `t` of `points` with the least Σ |prev_i − points_(i+t) mod n|² (of equal
/// least costs the smallest `t`): every shift's cost is that of the exhaustive search, but
/// neighbouring slices are alike, so the shifts are tried from 0 outwards (0, 1, n − 1, 2, …),
/// the best comes early, and every other sum stops as soon as it passes the best so far (its
/// terms are not negative, so a partial sum past the best is a full sum past it). Linear in `n`
/// when the rings are aligned, instead of quadratic.
pub(super) fn best_shift(prev: &[[f64; 2]], points: &[[f64; 2]]) -> usize {
    let n = points.len();
    let (mut best, mut shift) = (f64::INFINITY, 0);
    for u in 0..n {
        let t = if u % 2 == 1 {
            u.div_ceil(2)
        } else {
            (n - u / 2) % n
        };
        let mut cost = 0.0;
        for (i, p) in prev.iter().enumerate() {
            if cost > best {
                break;
            }
            let q = points[(i + t) % n];
            cost += (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        }
        if cost < best || (cost == best && t < shift) {
            best = cost;
            shift = t;
        }
    }
    shift
}

/// `values` (one per boundary point) interpolated at the samples.
pub(super) fn interpolate<const N: usize>(values: &[[f64; N]], samples: &Samples) -> Vec<[f64; N]> {
    let m = values.len();
    samples
        .iter()
        .map(|&(k, s)| {
            let (p, q) = (values[k], values[(k + 1) % m]);
            std::array::from_fn(|i| p[i] + s * (q[i] - p[i]))
        })
        .collect()
}
