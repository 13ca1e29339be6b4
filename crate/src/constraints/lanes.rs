//! [`PoseChecker::home`] for N orientations at once (N = 2 or 4): every constraint of both lanes computed
//! in [`crate::lanes`], then read lane by lane in check order, where the scalar check stops at
//! the first broken one. Each lane's arithmetic is the scalar check's, operation for operation,
//! so each lane's verdict, slacks and joints are the scalar ones, bit for bit (a test compares
//! them on random poses of every preset).

use super::{Evaluation, HomeEvaluation, PoseChecker, WORKING_MODE_EPS};
use crate::closed_form::TANGENT_SLACK;
#[cfg(target_arch = "x86_64")]
use crate::lanes::F4;
use crate::lanes::{LaneMask, Lanes, F, LANES, MAX_LANES, V3};
use crate::leg::JointTrig;
use crate::segment::segment_distance_sq;
use crate::violations::{Constraint, Violations};

/// Two orientations by columns: `m[j]` is column j of each lane's `fixed_from_mobile`.
pub(crate) type Columns<L> = [V3<L>; 3];

/// How many constraints there are.
const COUNT: usize = Constraint::ALL.len();

/// The last of the two reach constraints: past it both legs reach, and the scalar check keeps
/// the slacks from the legs' own constraints on (the reach's are not recorded).
const REACH: usize = Constraint::UnreachableLeg2.code() as usize;

/// The slacks a trial records when its first broken constraint is `broken` (COUNT when none),
/// by bit: those checked up to it, the reach's only when it is one of them.
const fn recorded(broken: usize) -> u16 {
    let mut bits = 0;
    let mut k = 0;
    while k < COUNT {
        if k <= broken && (k > REACH || broken <= REACH) {
            bits |= 1 << k;
        }
        k += 1;
    }
    bits
}

/// [`recorded`] of every first broken constraint, and of none (COUNT).
const RECORDED: [u16; COUNT + 1] = {
    let mut t = [0; COUNT + 1];
    let mut b = 0;
    while b <= COUNT {
        t[b] = recorded(b);
        b += 1;
    }
    t
};

/// One RUS leg at N poses (the lanes' [`super::LegPose`] and its four constraints).
#[derive(Clone, Copy)]
struct LegLanes<L: Lanes> {
    knee: V3<L>,
    tip: V3<L>,
    r: V3<L>,
    c: L,
    s: L,
    /// The reach's slack and verdict, then the working mode's, the cones' and the base's.
    slack: [L; 5],
    ok: [L::Mask; 5],
}

/// Every constraint of N poses, by [`Constraint::code`] (= check order), and the joints.
struct Checked<L: Lanes> {
    slack: [L; COUNT],
    ok: [L::Mask; COUNT],
    /// cos/sin of θ1, θ2 and yaw.
    cos: [L; 3],
    sin: [L; 3],
}

impl PoseChecker {
    /// Whether each of N orientations is valid in the home working mode (bit i for lane i): the
    /// verdicts of
    /// [`PoseChecker::home`] (the paper's constraints, Figs. 15–17, and the kinematic
    /// ones), lane by lane.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub(crate) fn home_valid_lanes<L: Lanes>(&self, m: &Columns<L>) -> u32 {
        // Loops, not closures, in code generic over the lanes: a closure is a function of its
        // own, compiled without the caller's target features (and so without AVX inlined).
        let c = self.check_lanes(m);
        let mut ok = c.ok[0];
        for o in &c.ok[1..] {
            ok = ok.and(*o);
        }
        ok.bits()
    }

    /// [`PoseChecker::home`] without `FULL` (stopping at the first broken constraint) and with
    /// `EXACT` slacks, of two orientations: what a ray search's trial reads.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub(crate) fn home_lanes(&self, m: &Columns<F>) -> [HomeEvaluation; LANES] {
        self.home_evaluations::<F, LANES>(m)
    }

    /// [`PoseChecker::home_lanes`] of four orientations (natively, with AVX).
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(crate) fn home_lanes4(&self, m: &Columns<F4>) -> [HomeEvaluation; 4] {
        self.home_evaluations::<F4, 4>(m)
    }

    /// [`PoseChecker::home_lanes`] of `N` = `L::N` orientations.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn home_evaluations<L: Lanes, const N: usize>(&self, m: &Columns<L>) -> [HomeEvaluation; N] {
        // The lanes' verdicts fit one word, interleaved.
        const { assert!(N * COUNT <= 64 && N <= MAX_LANES) };
        debug_assert_eq!(N, L::N);
        // Every N-th bit of the interleaved verdicts, from bit 0: lane 0's.
        let lane0: u64 = (u64::MAX / ((1 << N) - 1)) & ((1 << (N * COUNT)) - 1);
        let c = self.check_lanes(m);
        // Loops, not closures (see `home_valid_lanes`).
        let mut slacks = [[0.0; MAX_LANES]; COUNT];
        for (s, l) in slacks.iter_mut().zip(&c.slack) {
            l.store(s);
        }
        let (mut cos, mut sin) = ([[0.0; MAX_LANES]; 3], [[0.0; MAX_LANES]; 3]);
        for j in 0..3 {
            c.cos[j].store(&mut cos[j]);
            c.sin[j].store(&mut sin[j]);
        }
        // The lanes' verdicts interleaved by check order (bit N·k + i: constraint k holds
        // in lane i); a lane's first broken constraint is its lowest clear bit (COUNT when
        // none).
        let mut held = 0u64;
        for (k, o) in c.ok.iter().enumerate() {
            held |= u64::from(o.bits()) << (N * k);
        }
        let mut out = [HomeEvaluation {
            evaluation: Evaluation {
                violations: Violations::EMPTY,
                margin: f64::INFINITY,
                slacks: [f64::NAN; COUNT],
            },
            joints: None,
        }; N];
        for (i, e) in out.iter_mut().enumerate() {
            let broken = ((!held & (lane0 << i)).trailing_zeros() as usize / N).min(COUNT);
            let recorded = RECORDED[broken];
            for (k, s) in e.evaluation.slacks.iter_mut().enumerate() {
                *s = if recorded >> k & 1 == 1 {
                    slacks[k][i]
                } else {
                    f64::NAN
                };
            }
            if let Some(&c) = Constraint::ALL.get(broken) {
                e.evaluation.violations = Violations::EMPTY.with(c);
            }
            // Both legs reach: the joints.
            if broken > REACH {
                e.joints = Some(JointTrig {
                    cos: [cos[0][i], cos[1][i], cos[2][i]],
                    sin: [sin[0][i], sin[1][i], sin[2][i]],
                });
            }
        }
        out
    }

    /// Every constraint of N orientations (natively inlined into each caller, for the
    /// lanes' target features; once in wasm, for its size).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn check_lanes<L: Lanes>(&self, m: &Columns<L>) -> Checked<L> {
        let (p, q) = (self.leg_lanes(0, m), self.leg_lanes(1, m));
        // Yaw from the first column ((1, 0) where undefined) and leg 3's row.
        let c0 = &m[0];
        let h = (c0.x * c0.x + c0.y * c0.y).sqrt();
        let defined = h.gt(L::splat(0.0));
        let inv_h = h.recip();
        let cy = L::select(defined, c0.x * inv_h, L::splat(1.0));
        let sy = L::select(defined, c0.y * inv_h, L::splat(0.0));
        let sp = -c0.z;
        let cp = cy * c0.x + sy * c0.y;
        let w = V3 {
            x: cy * sp,
            y: sy * sp,
            z: cp,
        };
        let margin = L::splat(self.margin);
        let d = &self.design;
        let [l1, l2] = d.legs();
        let a1 = p.tip.cross(&p.r);
        let a2 = q.tip.cross(&q.r);
        let scale = l1.platform_radius * l1.rod_length * l2.platform_radius * l2.rod_length;
        let det = a1.dot(&a2.cross(&w)).div(L::splat(scale)) * L::splat(d.home_det_a_sign());
        // Rods whose midpoints are far apart are clear; the others are measured one by one.
        // (The slack is 0 where recorded, as the scalar check's without `FULL`.)
        let gap = (p.knee + p.tip) - (q.knee + q.tip);
        let mut rods = (L::splat(0.25) * gap.dot(&gap)).ge(L::splat(self.rod_far_sq));
        let mut before = cp.ge(margin).and(det.ge(margin));
        for o in p.ok.iter().chain(&q.ok) {
            before = before.and(*o);
        }
        let (before, far) = (before.bits(), rods.bits());
        for i in 0..L::N {
            if before & !far & (1 << i) != 0 {
                let gap_sq = segment_distance_sq(
                    p.knee.lane(i),
                    p.tip.lane(i),
                    q.knee.lane(i),
                    q.tip.lane(i),
                );
                rods = rods.with(i, gap_sq >= self.rod_clearance_sq);
            }
        }
        let zero = L::splat(0.0);
        Checked {
            slack: [
                p.slack[0],
                q.slack[0],
                p.slack[1],
                p.slack[2],
                p.slack[3],
                p.slack[4],
                q.slack[1],
                q.slack[2],
                q.slack[3],
                q.slack[4],
                cp - margin,
                det - margin,
                zero,
            ],
            ok: [
                p.ok[0],
                q.ok[0],
                p.ok[1],
                p.ok[2],
                p.ok[3],
                p.ok[4],
                q.ok[1],
                q.ok[2],
                q.ok[3],
                q.ok[4],
                cp.ge(margin),
                det.ge(margin),
                rods,
            ],
            cos: [p.c, q.c, cy],
            sin: [p.s, q.s, sy],
        }
    }

    /// Leg `i` of the home working mode at N orientations: [`PoseChecker::home_leg`] and
    /// [`PoseChecker::leg_check`] lane by lane.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn leg_lanes<L: Lanes>(&self, i: usize, m: &Columns<L>) -> LegLanes<L> {
        let d = &self.design;
        let leg = &d.legs()[i];
        let sc = &self.legs[i];
        let tip = m[i].scale(L::splat(leg.platform_radius));
        let dv = tip - V3::splat(&leg.pivot);
        let k = (dv.dot(&dv) + L::splat(sc.l2_minus_rho2)) * L::splat(sc.inv_2l);
        let normal = d.crank_normal(i);
        let (a, b) = (dv.dot_splat(&leg.crank), dv.dot_splat(&normal));
        let n2 = a * a + b * b;
        let n = n2.sqrt();
        let zero = L::splat(0.0);
        let positive = n.gt(zero);
        let reach = L::select(
            positive,
            L::splat(1.0 + TANGENT_SLACK) - (k * n.recip()).abs(),
            L::splat(-1.0),
        );
        let h2 = n2 - k * k;
        let inside = h2.gt(zero);
        let kc = L::select(inside, k, n.copysign(k));
        let h = L::select(inside, h2.sqrt(), zero);
        let inv_n2 = n2.recip();
        let (c, s) = ((a * kc + b * h) * inv_n2, (b * kc - a * h) * inv_n2);
        let l = (V3::splat(&leg.crank).scale(c) + V3::splat(&normal).scale(s))
            .scale(L::splat(sc.crank_length));
        let knee = V3::splat(&leg.pivot) + l;
        let r = dv - l;
        let e = dv.dot_splat(&leg.axis);
        // The leg's own four constraints ([`PoseChecker::leg_check`]).
        let cone = &self.knee_cone[i];
        let inv_rho = L::splat(sc.inv_rho);
        let cos_cone = L::splat(self.cos_cone);
        let across = b * c - a * s;
        let mode = across * inv_rho;
        let along = a * c + b * s - L::splat(sc.crank_length);
        let cone_b = (L::splat(cone.x) * along + L::splat(cone.y) * across + L::splat(cone.z) * e)
            * inv_rho
            - cos_cone;
        let cone_c = r.dot(&m[2]) * inv_rho - cos_cone;
        let base = s + L::splat(sc.base_over_l);
        LegLanes {
            knee,
            tip,
            r,
            c,
            s,
            slack: [reach, mode, cone_b, cone_c, base],
            ok: [
                positive.and(reach.ge(zero)),
                mode.gt(L::splat(WORKING_MODE_EPS)),
                cone_b.ge(zero),
                cone_c.ge(zero),
                base.ge(zero),
            ],
        }
    }
}
