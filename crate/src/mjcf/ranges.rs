//! Joint ranges from the limits, where a limit is a joint range (docs/design.md, "Mechanical
//! constraints"): the crank–base clearance (Fig. 17) and leg 3's distance from its serial
//! singularity.

use crate::math;
use std::f64::consts::PI;

/// The range of a crank angle allowed by the crank–base clearance (the paper's
/// sin θ_i L_i > lim d, Fig. 17): L sin θ ≥ −c ⇔ θ ∈ [−asin(c/L), π + asin(c/L)], shifted by a
/// turn to hold the home angle. `None` when the clearance does not bind (c ≥ L) or no angle
/// satisfies it (c ≤ −L).
pub(crate) fn crank_range(clearance: f64, length: f64, home: f64) -> Option<[f64; 2]> {
    let s = clearance / length;
    if !(s.abs() < 1.0) {
        return None;
    }
    let lo = -math::asin(s);
    let hi = PI + math::asin(s);
    let shift = if home < lo - 1e-12 { -2.0 * PI } else { 0.0 };
    Some([lo + shift, hi + shift])
}

/// The pitch range kept away from leg 3's serial singularity: cos pitch ≥ margin.
pub(crate) fn pitch_range(margin: f64) -> [f64; 2] {
    let p = math::acos(margin.clamp(0.0, 1.0));
    [-p, p]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crank_range_is_the_base_clearance() {
        let [lo, hi] = crank_range(0.2, std::f64::consts::FRAC_1_SQRT_2, 0.0).unwrap();
        assert!((std::f64::consts::FRAC_1_SQRT_2 * math::sin(lo) + 0.2).abs() < 1e-15);
        assert!((hi - (PI - lo)).abs() < 1e-15);
        assert_eq!(crank_range(2.0, 1.0, 0.0), None);
        assert_eq!(crank_range(-1.0, 1.0, 0.0), None);
    }

    #[test]
    fn the_pitch_range_keeps_cos_pitch_above_the_margin() {
        let [lo, hi] = pitch_range(0.05);
        assert!((math::cos(hi) - 0.05).abs() < 1e-15 && lo == -hi);
    }
}
