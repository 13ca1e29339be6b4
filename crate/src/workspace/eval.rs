//! The workspace's inner loop: a polar point of one torsion plane turned into a rotation
//! without atan2 (the paper's T&T, Fig. 3, with cos/sin of the azimuth taken from (x, y)),
//! then [`PoseChecker::evaluate_home`] (the home-working-mode inverse and every check, on
//! cos/sin of the joints).

use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::leg::JointTrig;
use crate::limits::Limits;
use crate::violations::{Constraint, Violations};
use nalgebra::Matrix3;

#[cfg(test)]
thread_local! {
    /// Evaluations on this thread so far, full and verdict-only (tests count them).
    pub(crate) static EVALS: std::cell::Cell<[u64; 2]> = const { std::cell::Cell::new([0; 2]) };
}

/// One evaluated point: violations, margin and per-constraint slacks (normalised, ≥ 0 where a
/// constraint holds), and the joints when both legs reach.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Point {
    pub violations: Violations,
    pub margin: f64,
    slacks: [f64; Constraint::ALL.len()],
    joints: Option<JointTrig>,
}

impl Point {
    /// θ1, θ2, θ3 in the home working mode (None when a leg cannot reach).
    pub fn theta(&self) -> Option<[f64; 3]> {
        self.joints.map(|j| j.theta())
    }

    pub fn valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// The slack of `key` when evaluated, else the margin: the function a ray's search
    /// follows (one constraint's slack is smooth where the minimum of all has kinks).
    #[inline]
    pub fn slack(&self, key: Option<Constraint>) -> f64 {
        match key.map(|c| self.slacks[c.code() as usize]) {
            Some(s) if s.is_finite() => s,
            _ => self.margin,
        }
    }
}

/// The check of one design and limits on one torsion plane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluator {
    checker: PoseChecker,
    home: Matrix3<f64>,
    /// sin and cos of the plane's torsion.
    torsion_sc: (f64, f64),
}

impl Evaluator {
    /// Limits are assumed validated.
    pub fn new(design: &Design, limits: &Limits, torsion: f64) -> Self {
        Evaluator {
            checker: PoseChecker::new(design, limits),
            home: *design.home_rotation().matrix(),
            torsion_sc: torsion.sin_cos(),
        }
    }

    /// The same check on another torsion plane.
    pub fn with_torsion(mut self, torsion: f64) -> Self {
        self.torsion_sc = torsion.sin_cos();
        self
    }

    /// `fixed_from_mobile` of the polar point (x, y): `TiltTorsion::from_polar(x, y,
    /// torsion).to_rotation(home)`, i.e. Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) · home,
    /// with cos/sin of the azimuth from (x, y) and of torsion − azimuth by the angle
    /// difference formulas: one `sin_cos` per point.
    #[inline]
    pub fn rotation(&self, x: f64, y: f64) -> Matrix3<f64> {
        let tilt = (x * x + y * y).sqrt();
        let (ca, sa) = if tilt > 0.0 {
            let inv = 1.0 / tilt;
            (x * inv, y * inv)
        } else {
            (1.0, 0.0)
        };
        let (st, ct) = tilt.sin_cos();
        let (s_tor, c_tor) = self.torsion_sc;
        let cg = c_tor * ca + s_tor * sa;
        let sg = s_tor * ca - c_tor * sa;
        crate::orientation::tilt_torsion_matrix((ca, sa), (ct, st), (cg, sg)) * self.home
    }

    /// A trial of a ray search at the polar point (x, y): exact slacks of every constraint
    /// checked, stopping at the first broken one (an invalid trial needs only that one's
    /// slack, which the search follows, and the first broken constraint, the boundary's
    /// `bound_by`).
    #[inline]
    pub fn trial(&self, x: f64, y: f64) -> Point {
        #[cfg(test)]
        EVALS.with(|c| {
            let mut n = c.get();
            n[0] += 1;
            c.set(n);
        });
        let e = self.checker.home::<false, true>(&self.rotation(x, y));
        Point {
            violations: e.evaluation.violations,
            margin: e.evaluation.margin,
            slacks: e.evaluation.slacks,
            joints: e.joints,
        }
    }

    /// Whether the polar point (x, y) is valid: the verdict alone (the star-shape scan), the
    /// check stopping at the first broken constraint and keeping no slack, leg `first`'s
    /// constraints (0 or 1) checked first.
    #[inline]
    pub fn valid(&self, x: f64, y: f64, first: usize) -> bool {
        #[cfg(test)]
        EVALS.with(|c| {
            let mut n = c.get();
            n[1] += 1;
            c.set(n);
        });
        self.checker.home_valid(&self.rotation(x, y), first)
    }

    /// Evaluates the polar point (x, y); without `FULL` the check stops at the first broken
    /// constraint (validity scans).
    #[inline]
    pub fn eval<const FULL: bool>(&self, x: f64, y: f64) -> Point {
        #[cfg(test)]
        EVALS.with(|c| {
            let mut n = c.get();
            n[usize::from(!FULL)] += 1;
            c.set(n);
        });
        // A full evaluation guides the ray searches by its exact slacks; a partial one (the
        // star-shape scan) needs only the verdict.
        let e = if FULL {
            self.checker.home::<true, true>(&self.rotation(x, y))
        } else {
            self.checker.home::<false, false>(&self.rotation(x, y))
        };
        Point {
            violations: e.evaluation.violations,
            margin: e.evaluation.margin,
            slacks: e.evaluation.slacks,
            joints: e.joints,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Preset, TiltTorsion};

    /// The fast rotation and the evaluation agree with `TiltTorsion::to_rotation` and
    /// `PoseChecker::inverse_home` on random points of random planes, for every preset.
    #[test]
    fn agrees_with_inverse_home() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let limits = Limits::default();
        let mut valid = 0;
        for preset in Preset::ALL {
            let d = Design::preset(preset);
            let checker = PoseChecker::new(&d, &limits);
            for _ in 0..3000 {
                let torsion = (rnd() - 0.5) * 2.0;
                let (x, y) = ((rnd() - 0.5) * 1.6, (rnd() - 0.5) * 1.6);
                let ev = Evaluator::new(&d, &limits, torsion);
                let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&d.home_rotation());
                assert!((ev.rotation(x, y) - r.matrix()).abs().max() < 1e-14);
                let (theta, v) = checker.inverse_home(&r);
                let p = ev.eval::<true>(x, y);
                assert_eq!(p.violations, v, "{preset} ({x}, {y}) at {torsion}");
                assert_eq!(p.theta().is_some(), theta.is_some());
                if let (Some(a), Some(b)) = (p.theta(), theta) {
                    assert!((0..3).all(|i| (a[i] - b[i]).abs() < 1e-12));
                }
                // The partial check agrees on validity and finds the first broken constraint.
                let q = ev.eval::<false>(x, y);
                assert_eq!(q.valid(), v.is_empty());
                assert_eq!(q.violations.first(), v.first());
                // The verdict alone (either leg checked before the other is solved) agrees too.
                assert_eq!(ev.valid(x, y, 0), v.is_empty());
                assert_eq!(ev.valid(x, y, 1), v.is_empty());
                // Slack signs match the verdicts.
                for c in Constraint::ALL {
                    let s = p.slacks[c.code() as usize];
                    if s.is_finite() && s.abs() > 1e-9 {
                        assert_eq!(s < 0.0, v.contains(c), "{c} slack {s}");
                    }
                }
                valid += usize::from(v.is_empty());
            }
        }
        assert!(valid > 500, "only {valid} valid samples");
    }
}
