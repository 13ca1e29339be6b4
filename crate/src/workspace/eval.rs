//! The workspace's inner loop: [`PoseChecker::inverse_home`](crate::PoseChecker::inverse_home)
//! for points of one torsion plane, computed with one `sin_cos` per point instead of about
//! seventeen transcendental calls, plus a continuous *margin* that guides the boundary search.
//!
//! It is the same check, term by term (DESIGN.md, "Mechanical constraints"), written without
//! angles: the T&T rotation (the paper's Fig. 3) takes cos/sin of the azimuth from (x, y)
//! directly; the inverse of each RUS leg, θ = atan2(b, a) − acos(q) with q = k/n (DESIGN.md,
//! "Closed forms"), is used through cos θ = (a q + b √(1 − q²))/n and
//! sin θ = (b q − a √(1 − q²))/n, never θ itself; leg 3's yaw likewise.
//! `tests/workspace_eval.rs` checks that it reports the same violations and joints as
//! `inverse_home` on many random poses: if the check in `constraints.rs` changes, that test
//! fails until this file follows.

use crate::constraints::{normalized_det, segment_distance_sq, Constraint, LegState, Violations};
use crate::design::Design;
use crate::limits::Limits;
use crate::orientation::Vec3;
use nalgebra::Matrix3;

/// `closed_form::solve_trig`'s relative slack on |k| ≤ n (kept equal to it).
const TANGENT_SLACK: f64 = 1e-12;

/// One evaluated point: the violations (exactly those of `inverse_home`, or only the first
/// one found when evaluated for validity alone), a margin that is positive inside and
/// negative outside (the smallest normalised slack of the constraints, continuous along a
/// ray wherever the legs reach), and what the joints are made of.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Point {
    pub violations: Violations,
    pub margin: f64,
    /// cos θ1, sin θ1, cos θ2, sin θ2, R00, R10 (yaw = atan2(R10, R00)); meaningless when
    /// a leg does not reach.
    trig: [f64; 6],
    reach: bool,
}

impl Point {
    /// θ1, θ2, θ3 in the home working mode, as `inverse_home` returns them (None when a leg
    /// cannot reach).
    pub fn theta(&self) -> Option<[f64; 3]> {
        let t = &self.trig;
        self.reach
            .then(|| [t[1].atan2(t[0]), t[3].atan2(t[2]), t[5].atan2(t[4])])
    }

    pub fn valid(&self) -> bool {
        self.violations.is_empty()
    }
}

/// The check of one design and limits on one torsion plane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluator {
    design: Design,
    home: Matrix3<f64>,
    normals: [Vec3; 2],
    cos_cone: f64,
    base_clearance: f64,
    rod_clearance: f64,
    margin: f64,
    /// sin and cos of the plane's torsion.
    torsion_sc: (f64, f64),
}

impl Evaluator {
    /// Limits are assumed validated.
    pub fn new(design: &Design, limits: &Limits, torsion: f64) -> Self {
        let legs = design.legs();
        Evaluator {
            design: *design,
            home: *design.home_rotation().matrix(),
            normals: [legs[0].crank_normal(), legs[1].crank_normal()],
            cos_cone: limits.cone_limit.cos(),
            base_clearance: limits.base_clearance,
            rod_clearance: limits.rod_clearance,
            margin: limits.singularity_margin,
            torsion_sc: torsion.sin_cos(),
        }
    }

    /// The same check on another torsion plane.
    pub fn with_torsion(mut self, torsion: f64) -> Self {
        self.torsion_sc = torsion.sin_cos();
        self
    }

    /// `fixed_from_mobile` of the polar point (x, y): `TiltTorsion::from_polar(x, y,
    /// torsion).to_rotation(home)` without atan2.
    #[inline]
    pub fn rotation(&self, x: f64, y: f64) -> Matrix3<f64> {
        let tilt = (x * x + y * y).sqrt();
        let (ca, sa) = if tilt > 0.0 {
            (x / tilt, y / tilt)
        } else {
            (1.0, 0.0)
        };
        let (st, ct) = tilt.sin_cos();
        let (s_tor, c_tor) = self.torsion_sc;
        // cos and sin of (torsion − azimuth)
        let cg = c_tor * ca + s_tor * sa;
        let sg = s_tor * ca - c_tor * sa;
        let m = Matrix3::new(
            ca * ct * cg - sa * sg,
            -ca * ct * sg - sa * cg,
            ca * st,
            sa * ct * cg + ca * sg,
            -sa * ct * sg + ca * cg,
            sa * st,
            -st * cg,
            st * sg,
            ct,
        );
        m * self.home
    }

    /// Evaluates the polar point (x, y). With `FULL` every constraint is checked and the
    /// margin computed; without it the check stops at the first broken constraint (for the
    /// coarse scans, where only validity matters).
    #[inline]
    pub fn eval<const FULL: bool>(&self, x: f64, y: f64) -> Point {
        if FULL { EVALS_FULL.fetch_add(1, std::sync::atomic::Ordering::Relaxed); } else { EVALS_FAST.fetch_add(1, std::sync::atomic::Ordering::Relaxed); }
        let m = self.rotation(x, y);
        let legs = self.design.legs();
        let mut trig = [0.0; 6];
        let mut v = Violations::EMPTY;
        let mut margin = f64::INFINITY;
        let mut states = [LegState {
            knee: Vec3::zeros(),
            tip: Vec3::zeros(),
            l: Vec3::zeros(),
            r: Vec3::zeros(),
        }; 2];
        let unreachable = [Constraint::UnreachableLeg1, Constraint::UnreachableLeg2];
        for i in 0..2 {
            let leg = &legs[i];
            let tip = leg.platform_radius * Vec3::new(m[(0, i)], m[(1, i)], m[(2, i)]);
            let d = tip - leg.pivot;
            let len = leg.crank_length;
            let k = (d.norm_squared() + len * len - leg.rod_length * leg.rod_length) / (2.0 * len);
            let a = d.dot(&leg.crank);
            let b = d.dot(&self.normals[i]);
            let n = (a * a + b * b).sqrt();
            let q = k / n;
            let slack = 1.0 + TANGENT_SLACK - q.abs();
            if !(n > 0.0 && slack >= 0.0) {
                v = v.with(unreachable[i]);
                margin = margin.min(if n > 0.0 { slack } else { -1.0 });
                if !FULL {
                    return Point { violations: v, margin, trig, reach: false };
                }
                continue;
            }
            // θ = α − β with cos α = a/n, sin α = b/n, cos β = q, sin β = √(1 − q²) ≥ 0.
            let qc = q.clamp(-1.0, 1.0);
            let sb = (1.0 - qc * qc).sqrt();
            let (ca, sa) = (a / n, b / n);
            let (c, s) = (ca * qc + sa * sb, sa * qc - ca * sb);
            trig[2 * i] = c;
            trig[2 * i + 1] = s;
            let l = len * (c * leg.crank + s * self.normals[i]);
            let knee = leg.pivot + l;
            states[i] = LegState { knee, tip, l, r: tip - knee };
        }
        if !v.is_empty() {
            return Point { violations: v, margin, trig, reach: false };
        }
        trig[4] = m[(0, 0)];
        trig[5] = m[(1, 0)];
        let z_m = Vec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        let codes = [
            [Constraint::WorkingModeLeg1, Constraint::ConeB1, Constraint::ConeC1, Constraint::BaseB1],
            [Constraint::WorkingModeLeg2, Constraint::ConeB2, Constraint::ConeC2, Constraint::BaseB2],
        ];
        for (i, s) in states.iter().enumerate() {
            let leg = &legs[i];
            let rho = leg.rod_length;
            let b_ii = leg.axis.cross(&s.l).dot(&s.r);
            let cos_b = self.design.knee_cone_axis(i, s.l).dot(&s.r);
            let cos_c = s.r.dot(&z_m);
            let sin_theta = trig[2 * i + 1];
            let checks = [
                (b_ii > 0.0, b_ii / (leg.crank_length * rho)),
                (cos_b >= self.cos_cone * rho, cos_b / rho - self.cos_cone),
                (cos_c >= self.cos_cone * rho, cos_c / rho - self.cos_cone),
                (
                    leg.crank_length * sin_theta >= -self.base_clearance,
                    sin_theta + self.base_clearance / leg.crank_length,
                ),
            ];
            for (j, (ok, slack)) in checks.into_iter().enumerate() {
                if !ok {
                    v = v.with(codes[i][j]);
                    if !FULL {
                        return Point { violations: v, margin, trig, reach: true };
                    }
                }
                margin = margin.min(slack);
            }
        }
        // Leg 3: yaw = atan2(R10, R00), so cos pitch = √(R00² + R10²) ≥ 0 (DESIGN.md erratum).
        let (m00, m10) = (m[(0, 0)], m[(1, 0)]);
        let h = (m00 * m00 + m10 * m10).sqrt();
        let (cy, sy) = if h > 0.0 { (m00 / h, m10 / h) } else { (1.0, 0.0) };
        let cos_pitch = cy * m00 + sy * m10;
        let sp = -m[(2, 0)];
        if !(cos_pitch >= self.margin) {
            v = v.with(Constraint::Leg3Singular);
            if !FULL {
                return Point { violations: v, margin, trig, reach: true };
            }
        }
        margin = margin.min(cos_pitch - self.margin);
        let w = Vec3::new(cy * sp, sy * sp, cos_pitch);
        let det = normalized_det(&self.design, &states, &w) * self.design.home_det_a_sign();
        if !(det >= self.margin) {
            v = v.with(Constraint::DetASign);
            if !FULL {
                return Point { violations: v, margin, trig, reach: true };
            }
        }
        margin = margin.min(det - self.margin);
        let gap_sq = segment_distance_sq(states[0].knee, states[0].tip, states[1].knee, states[1].tip);
        if !(gap_sq >= self.rod_clearance * self.rod_clearance) {
            v = v.with(Constraint::RodRod);
        }
        if FULL {
            margin = margin.min(gap_sq.sqrt() - self.rod_clearance);
        }
        Point { violations: v, margin, trig, reach: true }
    }
}

pub static EVALS_FULL: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
pub static EVALS_FAST: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
pub fn bench_eval(n: usize) -> f64 { let ev = Evaluator::new(&Design::default(), &Limits::default(), 0.1); let t = std::time::Instant::now(); let mut acc = 0.0; for i in 0..n { let a = i as f64 * 0.001; let r = (i % 1000) as f64 * 0.0007; let p = ev.eval::<true>(r * a.cos(), r * a.sin()); acc += p.margin; } std::hint::black_box(acc); t.elapsed().as_nanos() as f64 / n as f64 }
