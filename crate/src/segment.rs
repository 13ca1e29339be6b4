//! The exact distance between two segments, for the rod–rod constraint (the paper's "The
//! intersection between segments").

use crate::orientation::Vec3;

/// Squared distance between segments [p1, q1] and [p2, q2]: the exact closest points of two
/// segments (Ericson, *Real-Time Collision Detection*, §5.1.9), replacing the paper's sampled
/// projection ("The intersection between segments").
///
/// ```
/// use nalgebra::Vector3 as V;
/// use vertebra::segment_distance_sq;
/// let d = segment_distance_sq(V::new(0., 0., 0.), V::new(1., 0., 0.), V::new(0.5, 1., -1.), V::new(0.5, 1., 1.));
/// assert!((d - 1.0).abs() < 1e-15);
/// // parallel segments, offset along their length
/// let d = segment_distance_sq(V::new(0., 0., 0.), V::new(1., 0., 0.), V::new(2., 1., 0.), V::new(3., 1., 0.));
/// assert!((d - 2.0).abs() < 1e-15);
/// ```
#[inline]
pub fn segment_distance_sq(p1: Vec3, q1: Vec3, p2: Vec3, q2: Vec3) -> f64 {
    const EPS: f64 = 1e-15;
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    let (s, t);
    if a <= EPS && e <= EPS {
        return r.norm_squared();
    }
    if a <= EPS {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(&r);
        if e <= EPS {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > EPS * a * e {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    (p1 + d1 * s - (p2 + d2 * t)).norm_squared()
}
