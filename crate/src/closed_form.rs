//! The one equation behind every closed form of the paper: `a cos x + b sin x = k`.
//!
//! Inverse kinematics (R = tan(θ_i/2) substitution of the paper) and direct kinematics (the Q
//! substitution of Eqs. (10)–(11)) both reduce to it; solving it with `atan2` and `acos` avoids the
//! tangent half-angle's blow-up at x = π.

use crate::math;
use std::f64::consts::PI;

/// The two roots of `a cos x + b sin x = k`, or none.
///
/// `minus` is `atan2(b, a) − acos(k / n)`, `plus` is `atan2(b, a) + acos(k / n)`, with
/// n = √(a² + b²), both wrapped to (−π, π]. They coincide at a double root (|k| = n), which is a
/// serial singularity of a leg or a workspace boundary. `margin` is `1 − |k|/n`: how far the
/// equation is from losing its real roots (0 at a double root, negative when unreachable).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Roots {
    /// atan2(b, a) − acos(k/n): the root with the positive working mode for a RUS leg.
    pub minus: f64,
    /// atan2(b, a) + acos(k/n).
    pub plus: f64,
}

/// Relative slack allowed on |k| ≤ n before a near-tangent equation is called unreachable.
pub(crate) const TANGENT_SLACK: f64 = 1e-12;

/// Solves `a cos x + b sin x = k` (docs/design.md, "Closed forms"; the paper's quadratics in
/// R = tan(θ/2) and Q = tan(φ/2)).
///
/// Returns `None` when |k| > √(a² + b²) (no real root) or when a = b = 0.
///
/// ```
/// use vertebra::closed_form::solve_trig;
/// // cos x = 0.5 → x = ±π/3
/// let r = solve_trig(1.0, 0.0, 0.5).unwrap();
/// assert!((r.minus + std::f64::consts::FRAC_PI_3).abs() < 1e-15);
/// assert!((r.plus - std::f64::consts::FRAC_PI_3).abs() < 1e-15);
/// assert!(solve_trig(1.0, 0.0, 1.5).is_none());
/// ```
#[inline]
pub fn solve_trig(a: f64, b: f64, k: f64) -> Option<Roots> {
    let n = (a * a + b * b).sqrt();
    if !(n > 0.0) {
        return None;
    }
    let c = k / n;
    if !(c.abs() <= 1.0 + TANGENT_SLACK) {
        return None;
    }
    let alpha = math::atan2(b, a);
    let beta = math::acos(c.clamp(-1.0, 1.0));
    Some(Roots {
        minus: wrap(alpha - beta),
        plus: wrap(alpha + beta),
    })
}

/// Wraps an angle to (−π, π].
///
/// ```
/// use vertebra::closed_form::wrap;
/// assert!((wrap(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
/// assert_eq!(wrap(-std::f64::consts::PI), std::f64::consts::PI);
/// assert_eq!(wrap(0.5), 0.5);
/// ```
#[inline]
pub fn wrap(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    let w = angle - 2.0 * PI * ((angle + PI) / (2.0 * PI)).floor();
    // `w` is in [−π, π); move −π (and rounding spill) to +π.
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

/// The signed difference `to − from` wrapped to (−π, π]: the shortest turn between two angles.
///
/// ```
/// use vertebra::closed_form::angle_diff;
/// assert!((angle_diff(3.1, -3.1) - (2.0 * std::f64::consts::PI - 6.2)).abs() < 1e-12);
/// ```
#[inline]
pub fn angle_diff(from: f64, to: f64) -> f64 {
    wrap(to - from)
}
