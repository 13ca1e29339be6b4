//! The pose check: every constraint of docs/design.md's "Mechanical constraints" (the paper's
//! Figs. 15–17) plus the kinematic ones (reachability, working mode, singularities), each
//! reported by name.

use crate::design::Design;
use crate::leg::{leg3_row_trig, JointTrig, RusLeg};
use crate::limits::Limits;
use crate::math;
use crate::orientation::{Rotation, Vec3};
use crate::segment::segment_distance_sq;
use crate::violations::{Constraint, Violations};
use nalgebra::Matrix3;

mod lanes;
pub(crate) use lanes::Columns;

/// What the check needs of a design and its limits, precomputed once (the cosine of the cone,
/// the margins) so that checking a pose costs a few dozen flops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseChecker {
    design: Design,
    cos_cone: f64,
    legs: [LegScales; 2],
    rod_clearance_sq: f64,
    /// (ρ_1/2 + ρ_2/2 + rod clearance)², a little more: rod midpoints this far apart keep the
    /// rods clear of each other without the exact segment distance.
    rod_far_sq: f64,
    margin: f64,
    /// The knee cones' axes in each crank frame, turned by the limits' knee-cone rotation.
    knee_cone: [Vec3; 2],
}

/// The per-leg factors that normalise each constraint's slack (precomputed reciprocals).
#[derive(Clone, Copy, Debug, PartialEq)]
struct LegScales {
    /// 1 / (L_i ρ_i): B_ii / (L_i ρ_i) is the cosine of the crank–rod angle's complement.
    inv_l_rho: f64,
    /// 1 / ρ_i: r_i·axis / ρ_i is the cosine of the rod's angle to a cone axis.
    inv_rho: f64,
    /// base_clearance / L_i: sin θ_i + this ≥ 0 is the crank–base constraint.
    base_over_l: f64,
    /// 1 / (2 L_i) and L_i² − ρ_i²: k = (|d|² + L_i² − ρ_i²) / (2 L_i) of the leg's inverse.
    inv_2l: f64,
    l2_minus_rho2: f64,
    /// L_i.
    crank_length: f64,
}

/// One RUS leg at one pose, as the constraints read it: B_i, C_i, r_i = C_i − B_i, and in the
/// leg's crank frame d·u_i, d·v_i, d·i_i (d = C_i − A_i) and cos θ_i, sin θ_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LegPose {
    knee: Vec3,
    tip: Vec3,
    r: Vec3,
    a: f64,
    b: f64,
    e: f64,
    c: f64,
    s: f64,
}

impl LegPose {
    /// Leg `leg` (crank normal `normal`) with platform point `tip`, d = `tip` − A_i, (a, b) =
    /// (d·u_i, d·v_i) and the joint's (cos, sin).
    #[inline]
    fn new(
        leg: &RusLeg,
        normal: Vec3,
        tip: Vec3,
        d: Vec3,
        (a, b): (f64, f64),
        (c, s): (f64, f64),
    ) -> Self {
        let l = leg.crank_length * (c * leg.crank + s * normal);
        LegPose {
            knee: leg.pivot + l,
            tip,
            r: d - l,
            a,
            b,
            e: d.dot(&leg.axis),
            c,
            s,
        }
    }
}

impl PoseChecker {
    /// Precomputes the check of `limits` on `design`. Limits are assumed validated
    /// ([`Limits::validate`]).
    ///
    /// ```
    /// use vertebra::{Design, Limits, PoseChecker};
    /// let d = Design::default();
    /// let c = PoseChecker::new(&d, &Limits::default());
    /// assert!(c.check(&d.home_rotation(), d.home_theta()).is_empty());
    /// ```
    pub fn new(design: &Design, limits: &Limits) -> Self {
        PoseChecker {
            design: *design,
            cos_cone: math::cos(limits.cone_limit),
            legs: design.legs().map(|leg| LegScales {
                inv_l_rho: 1.0 / (leg.crank_length * leg.rod_length),
                inv_rho: 1.0 / leg.rod_length,
                base_over_l: limits.base_clearance / leg.crank_length,
                inv_2l: 0.5 / leg.crank_length,
                l2_minus_rho2: leg.crank_length * leg.crank_length
                    - leg.rod_length * leg.rod_length,
                crank_length: leg.crank_length,
            }),
            rod_clearance_sq: limits.rod_clearance * limits.rod_clearance,
            rod_far_sq: {
                // Half rods, padded for rods that close within check's 1e-7 (and rounding).
                let [l1, l2] = design.legs();
                let half = |rho: f64| 0.5 * (rho + 1e-6 * rho.max(1.0));
                let far = half(l1.rod_length) + half(l2.rod_length) + limits.rod_clearance;
                far * far
            },
            margin: limits.singularity_margin,
            knee_cone: [0, 1].map(|i| design.knee_cone_coefficients(i, limits.knee_cone_rotation)),
        }
    }

    /// The design checked against.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// The knee cone axis of leg `i` (0 or 1) for crank vector `l`, with the limits'
    /// knee-cone rotation applied ([`Design::knee_cone_axis_with`], Fig. 16).
    ///
    /// ```
    /// use vertebra::{Design, Limits, PoseChecker};
    /// let d = Design::default();
    /// let c = PoseChecker::new(&d, &Limits { knee_cone_rotation: 0.2, ..Default::default() });
    /// let l = d.knee(1, 0.0) - d.legs()[1].pivot;
    /// assert!(c.knee_cone_axis(1, l).x > 0.0); // leg 2 (x < 0) turns towards x = 0
    /// ```
    pub fn knee_cone_axis(&self, i: usize, l: Vec3) -> Vec3 {
        self.design.knee_cone_axis_with(i, l, self.knee_cone[i])
    }

    /// Every constraint that orientation `r` with joints `theta` breaks. Legs whose rod length
    /// does not match (joints that do not close the loop at `r`) are reported unreachable.
    ///
    /// ```
    /// use vertebra::{Constraint, Design, Limits, PoseChecker};
    /// let d = Design::default();
    /// let c = PoseChecker::new(&d, &Limits::default());
    /// let mut theta = d.home_theta();
    /// theta[0] = 0.3; // leg 1 no longer closes
    /// assert!(c.check(&d.home_rotation(), theta).contains(Constraint::UnreachableLeg1));
    /// ```
    pub fn check(&self, r: &Rotation, theta: [f64; 3]) -> Violations {
        let joints = JointTrig::from_theta(theta);
        let legs = self.leg_poses(r.matrix(), &joints);
        let mut v = Violations::EMPTY;
        for (i, s) in legs.iter().enumerate() {
            let rho = self.design.legs()[i].rod_length;
            let closes = (s.r.norm() - rho).abs() <= 1e-7 * rho.max(1.0);
            v = v.with_if(LEG[i].unreachable, !closes);
        }
        if !v.is_empty() {
            return v;
        }
        self.evaluate::<true, false>(r.matrix(), &joints, &legs)
            .violations
    }

    /// Legs 1 and 2 at orientation `m` with joints given by their cos/sin.
    #[inline]
    pub(crate) fn leg_poses(&self, m: &Matrix3<f64>, j: &JointTrig) -> [LegPose; 2] {
        let d = &self.design;
        [0, 1].map(|i| {
            let leg = &d.legs()[i];
            let tip = leg.platform_radius * Vec3::new(m[(0, i)], m[(1, i)], m[(2, i)]);
            let dv = tip - leg.pivot;
            let normal = d.crank_normal(i);
            LegPose::new(
                leg,
                normal,
                tip,
                dv,
                (dv.dot(&leg.crank), dv.dot(&normal)),
                (j.cos[i], j.sin[i]),
            )
        })
    }

    /// The check of legs already known to close: the one implementation of every constraint
    /// (docs/design.md, "Mechanical constraints"), written on cos/sin of the joints and on each
    /// leg's frame (u_i, v_i, i_i) so that the hot paths need no trigonometry. With `FULL` every
    /// constraint is checked; without it the check stops at the first broken constraint (for
    /// validity scans). With `EXACT` every evaluated slack is recorded exactly (the margin, the
    /// smallest of them, is [`Evaluation::smallest`], left to whoever needs it); without it
    /// (verdicts only) the rod–rod slack is a lower bound when the rods are clearly apart.
    ///
    /// In the crank frame of leg i, with d = C_i − A_i, a = d·u_i, b = d·v_i, e = d·i_i and
    /// l̂_i = cos θ u_i + sin θ v_i: (i_i × l_i)·r_i = L_i (b cos θ − a sin θ) (the working
    /// mode, B_ii), l̂_i·r_i = a cos θ + b sin θ − L_i and (i_i × l̂_i)·r_i = b cos θ − a sin θ
    /// (the cone at B_i, whose axis has coefficients (x, y, z) in (l̂_i, i_i × l̂_i, i_i)), and
    /// i_i·r_i = e.
    #[inline]
    pub(crate) fn evaluate<const FULL: bool, const EXACT: bool>(
        &self,
        m: &Matrix3<f64>,
        joints: &JointTrig,
        legs: &[LegPose; 2],
    ) -> Evaluation {
        let mut out = Evaluation {
            violations: Violations::EMPTY,
            margin: f64::INFINITY,
            slacks: [f64::NAN; Constraint::ALL.len()],
        };
        let z_m = Vec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        if !self.leg_check::<FULL, EXACT>(0, &legs[0], &z_m, &mut out)
            || !self.leg_check::<FULL, EXACT>(1, &legs[1], &z_m, &mut out)
        {
            return out;
        }
        self.past_legs::<FULL, EXACT>(m, (joints.cos[2], joints.sin[2]), legs, out)
    }

    /// The constraints after the legs' own (leg 3, det A, the rods) of [`PoseChecker::evaluate`],
    /// recorded in `out`; `yaw` is (cos, sin) of θ3.
    #[inline(always)]
    fn past_legs<const FULL: bool, const EXACT: bool>(
        &self,
        m: &Matrix3<f64>,
        (cy, sy): (f64, f64),
        legs: &[LegPose; 2],
        mut out: Evaluation,
    ) -> Evaluation {
        let d = &self.design;
        let (w, cos_pitch) = leg3_row_trig(m, cy, sy);
        if !out.record::<FULL, EXACT>(
            Constraint::Leg3Singular,
            cos_pitch >= self.margin,
            cos_pitch - self.margin,
        ) {
            return out;
        }
        let [l1, l2] = d.legs();
        let a1 = legs[0].tip.cross(&legs[0].r);
        let a2 = legs[1].tip.cross(&legs[1].r);
        let det = a1.dot(&a2.cross(&w))
            / (l1.platform_radius * l1.rod_length * l2.platform_radius * l2.rod_length)
            * d.home_det_a_sign();
        if !out.record::<FULL, EXACT>(Constraint::DetASign, det >= self.margin, det - self.margin) {
            return out;
        }
        if !EXACT || !FULL {
            // Rods whose midpoints are far apart are clear: no closest points needed. (A
            // partial check's rod slack is 0 wherever it is recorded, below as here: only
            // `FULL` measures it.)
            let gap = (legs[0].knee + legs[0].tip) - (legs[1].knee + legs[1].tip);
            let far_sq = 0.25 * gap.norm_squared();
            if far_sq >= self.rod_far_sq {
                out.record::<FULL, EXACT>(Constraint::RodRod, true, 0.0);
                return out;
            }
        }
        let gap_sq = segment_distance_sq(legs[0].knee, legs[0].tip, legs[1].knee, legs[1].tip);
        let ok = gap_sq >= self.rod_clearance_sq;
        let slack = if FULL {
            gap_sq.sqrt() - self.rod_clearance_sq.sqrt()
        } else {
            0.0
        };
        out.record::<FULL, EXACT>(Constraint::RodRod, ok, slack);
        out
    }

    /// The four constraints of RUS leg `i` at pose `s` (platform normal `z_m`), in check
    /// order; false when the partial check stops.
    #[inline(always)]
    fn leg_check<const FULL: bool, const EXACT: bool>(
        &self,
        i: usize,
        s: &LegPose,
        z_m: &Vec3,
        out: &mut Evaluation,
    ) -> bool {
        let k = &self.legs[i];
        let cone = &self.knee_cone[i];
        let across = s.b * s.c - s.a * s.s;
        // B_ii / (L_i ρ_i): the working mode (docs/design.md erratum). A serially singular leg
        // (B_ii = 0, e.g. the degenerate direct solutions) is not in its working mode,
        // whatever the rounding of its sign.
        let mode = across * k.inv_rho;
        let along = s.a * s.c + s.b * s.s - k.crank_length;
        let cone_b = (cone.x * along + cone.y * across + cone.z * s.e) * k.inv_rho - self.cos_cone;
        let cone_c = s.r.dot(z_m) * k.inv_rho - self.cos_cone;
        let base = s.s + k.base_over_l;
        let c = &LEG[i];
        out.record::<FULL, EXACT>(c.working_mode, mode > WORKING_MODE_EPS, mode)
            && out.record::<FULL, EXACT>(c.cone_b, cone_b >= 0.0, cone_b)
            && out.record::<FULL, EXACT>(c.cone_c, cone_c >= 0.0, cone_c)
            && out.record::<FULL, EXACT>(c.base, base >= 0.0, base)
    }

    /// Leg `i` of the home working mode at orientation `m`: its pose, or None when it cannot
    /// reach (recorded in `out`, with `stop` set when the partial check stops).
    #[inline(always)]
    fn home_leg<const FULL: bool, const EXACT: bool>(
        &self,
        i: usize,
        m: &Matrix3<f64>,
        out: &mut Evaluation,
        stop: &mut bool,
    ) -> Option<LegPose> {
        let d = &self.design;
        let leg = &d.legs()[i];
        let tip = leg.platform_radius * Vec3::new(m[(0, i)], m[(1, i)], m[(2, i)]);
        let dv = tip - leg.pivot;
        let scales = &self.legs[i];
        let k = (dv.norm_squared() + scales.l2_minus_rho2) * scales.inv_2l;
        let normal = d.crank_normal(i);
        let (a, b) = (dv.dot(&leg.crank), dv.dot(&normal));
        let n = (a * a + b * b).sqrt();
        let inv_n = 1.0 / n;
        let q = k * inv_n;
        let slack = 1.0 + crate::closed_form::TANGENT_SLACK - q.abs();
        let reaches = n > 0.0 && slack >= 0.0;
        if !out.record::<FULL, EXACT>(
            LEG[i].unreachable,
            reaches,
            if n > 0.0 { slack } else { -1.0 },
        ) {
            *stop = true;
            return None;
        }
        if !reaches {
            return None;
        }
        // cos θ = (a k + b h)/n², sin θ = (b k − a h)/n², h = √(n² − k²) (k clamped to ±n
        // at a tangent reach): one root on the way to the joint instead of a root, a division
        // and a root (the reach test above keeps its own q = k/n).
        let n2 = a * a + b * b;
        let h2 = n2 - k * k;
        let (kc, h) = if h2 > 0.0 {
            (k, h2.sqrt())
        } else {
            (n.copysign(k), 0.0)
        };
        let inv_n2 = 1.0 / n2;
        let (c, s) = ((a * kc + b * h) * inv_n2, (b * kc - a * h) * inv_n2);
        Some(LegPose::new(leg, normal, tip, dv, (a, b), (c, s)))
    }

    /// The inverse kinematics in the home working mode and its check, without computing any
    /// angle: cos θ_i and sin θ_i come from the closed form of docs/design.md directly
    /// (θ = atan2(b, a) − acos(q), q = k/n, so cos θ = (a q + b √(1 − q²))/n and
    /// sin θ = (b q − a √(1 − q²))/n), and yaw's from the first column of `m`. The hot path of
    /// the workspace algorithm (the paper's last section).
    ///
    /// ```
    /// use vertebra::{Design, Limits, PoseChecker};
    /// let d = Design::default();
    /// let e = PoseChecker::new(&d, &Limits::default()).evaluate_home::<true>(d.home_rotation().matrix());
    /// assert!(e.evaluation.violations.is_empty() && e.evaluation.margin > 0.0);
    /// assert!(e.joints.unwrap().theta()[0].abs() < 1e-12);
    /// ```
    #[inline]
    pub fn evaluate_home<const FULL: bool>(&self, m: &Matrix3<f64>) -> HomeEvaluation {
        let mut e = self.home::<FULL, true>(m);
        e.evaluation.margin = Evaluation::smallest(&e.evaluation.slacks);
        e
    }

    /// Whether orientation `m` is valid in the home working mode: the verdict of
    /// [`PoseChecker::home`] alone, kept free of every slack and joint, with leg `first`'s
    /// constraints (0 or 1) checked before the other leg is solved (any order gives the same
    /// verdict; a pose that breaks one of the first leg's needs no other leg). The star-shape
    /// scan's verdicts in wasm, where the lanes are the scalar code without its early exits;
    /// natively the lanes' (a test compares the two).
    #[cfg(any(target_arch = "wasm32", test))]
    #[inline]
    pub(crate) fn home_valid(&self, m: &Matrix3<f64>, first: usize) -> bool {
        let mut out = Evaluation {
            violations: Violations::EMPTY,
            margin: f64::INFINITY,
            slacks: [f64::NAN; Constraint::ALL.len()],
        };
        let mut stop = false;
        let z_m = Vec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        let (i, j) = if first == 1 { (1, 0) } else { (0, 1) };
        let Some(a) = self.home_leg::<false, false>(i, m, &mut out, &mut stop) else {
            return false;
        };
        if !self.leg_check::<false, false>(i, &a, &z_m, &mut out) {
            return false;
        }
        let Some(b) = self.home_leg::<false, false>(j, m, &mut out, &mut stop) else {
            return false;
        };
        if !self.leg_check::<false, false>(j, &b, &z_m, &mut out) {
            return false;
        }
        let legs = if i == 0 { [a, b] } else { [b, a] };
        self.past_legs::<false, false>(m, yaw_trig(m), &legs, out)
            .violations
            .is_empty()
    }

    /// [`PoseChecker::evaluate_home`], with exact slacks or (without `EXACT`) verdicts only, its
    /// margin left uncomputed (infinite): [`Evaluation::smallest`] of the slacks gives it, and
    /// the workspace's searches need it only where their key's slack was not evaluated.
    /// Inlined into each caller natively (the workspace's trials, about 1 % of its time); only
    /// a hint in wasm, where the copies would cost 4 KB of the gzipped package.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    #[cfg_attr(target_arch = "wasm32", inline)]
    pub(crate) fn home<const FULL: bool, const EXACT: bool>(
        &self,
        m: &Matrix3<f64>,
    ) -> HomeEvaluation {
        let mut out = Evaluation {
            violations: Violations::EMPTY,
            margin: f64::INFINITY,
            slacks: [f64::NAN; Constraint::ALL.len()],
        };
        let mut stop = false;
        let l1 = self.home_leg::<FULL, EXACT>(0, m, &mut out, &mut stop);
        let l2 = if stop {
            None
        } else {
            self.home_leg::<FULL, EXACT>(1, m, &mut out, &mut stop)
        };
        let (Some(l1), Some(l2)) = (l1, l2) else {
            return HomeEvaluation {
                evaluation: out,
                joints: None,
            };
        };
        let (cy, sy) = yaw_trig(m);
        let joints = JointTrig {
            cos: [l1.c, l2.c, cy],
            sin: [l1.s, l2.s, sy],
        };
        HomeEvaluation {
            evaluation: self.evaluate::<FULL, EXACT>(m, &joints, &[l1, l2]),
            joints: Some(joints),
        }
    }
}

/// (cos, sin) of the yaw of `m` (leg 3's θ3) from its first column; (1, 0) when undefined.
#[inline(always)]
fn yaw_trig(m: &Matrix3<f64>) -> (f64, f64) {
    let (m00, m10) = (m[(0, 0)], m[(1, 0)]);
    let h = (m00 * m00 + m10 * m10).sqrt();
    if h > 0.0 {
        let inv_h = 1.0 / h;
        (m00 * inv_h, m10 * inv_h)
    } else {
        (1.0, 0.0)
    }
}

/// |B_ii| / (L_i ρ_i) at or under which a leg counts as serially singular, not in its working
/// mode: the verdict must not depend on the last bit of a libm's sin and cos.
pub const WORKING_MODE_EPS: f64 = 1e-9;

/// The constraints of one RUS leg, by name.
struct LegConstraints {
    unreachable: Constraint,
    working_mode: Constraint,
    cone_b: Constraint,
    cone_c: Constraint,
    base: Constraint,
}

/// The constraints of legs 1 and 2.
const LEG: [LegConstraints; 2] = [
    LegConstraints {
        unreachable: Constraint::UnreachableLeg1,
        working_mode: Constraint::WorkingModeLeg1,
        cone_b: Constraint::ConeB1,
        cone_c: Constraint::ConeC1,
        base: Constraint::BaseB1,
    },
    LegConstraints {
        unreachable: Constraint::UnreachableLeg2,
        working_mode: Constraint::WorkingModeLeg2,
        cone_b: Constraint::ConeB2,
        cone_c: Constraint::ConeC2,
        base: Constraint::BaseB2,
    },
];

/// The result of checking one pose: the broken constraints and the margin, the smallest
/// normalised slack of all constraints (positive inside the workspace, negative outside,
/// continuous along a path wherever the legs reach). Without a full check the margin covers
/// only the constraints evaluated up to the first broken one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// The broken constraints.
    pub violations: Violations,
    /// The smallest normalised slack.
    pub margin: f64,
    /// Each constraint's normalised slack by [`Constraint::code`] (NaN where not evaluated):
    /// the workspace search follows the slack of the constraint that stops a ray, smooth where
    /// the minimum has kinks.
    pub slacks: [f64; Constraint::ALL.len()],
}

impl Evaluation {
    /// The smallest of `slacks` that were evaluated (NaN entries are skipped), taken in check
    /// order: the margin.
    #[inline]
    pub(crate) fn smallest(slacks: &[f64; Constraint::ALL.len()]) -> f64 {
        slacks.iter().fold(f64::INFINITY, |m, &s| m.min(s))
    }

    /// Records one constraint (its slack only with `EXACT`: verdicts alone need none; the
    /// margin is [`Evaluation::smallest`] of the slacks, computed by whoever needs it);
    /// returns false when the check should stop here.
    #[inline]
    fn record<const FULL: bool, const EXACT: bool>(
        &mut self,
        c: Constraint,
        ok: bool,
        slack: f64,
    ) -> bool {
        if EXACT {
            self.slacks[c as usize] = slack;
        }
        if !ok {
            self.violations = self.violations.with(c);
        }
        FULL || ok
    }
}

/// [`PoseChecker::evaluate_home`]'s result: the check, and the joints when both legs reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HomeEvaluation {
    /// Violations and margin.
    pub evaluation: Evaluation,
    /// cos/sin of θ1, θ2 (home working mode) and yaw; `None` when a leg cannot reach.
    pub joints: Option<JointTrig>,
}

/// Every constraint broken by orientation `r` with joints `theta` (docs/design.md, "Mechanical
/// constraints"): the cones at B_i and C_i, crank–base, rod–rod, working mode, det A sign and
/// leg-3 singularity. Convenience over [`PoseChecker`].
///
/// ```
/// use vertebra::{check_pose, Design, Limits, YawPitchRoll};
/// let d = Design::default();
/// assert!(check_pose(&d, &Limits::default(), &d.home_rotation(), d.home_theta()).is_empty());
/// ```
pub fn check_pose(design: &Design, limits: &Limits, r: &Rotation, theta: [f64; 3]) -> Violations {
    PoseChecker::new(design, limits).check(r, theta)
}
