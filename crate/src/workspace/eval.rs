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
    /// A polar distance around the point within which every point is invalid too (a leg
    /// stays unreachable), 0 when unknown: lets the coarse scans skip ahead.
    pub skip: f64,
    /// The normalised slack of each constraint by [`Constraint::code`] (≥ 0 when it holds),
    /// NaN where not computed; `margin` is their minimum.
    pub slacks: [f64; 13],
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

    /// The slack of `key` when computed, else the margin: the function a ray's search
    /// follows (one constraint's slack is smooth where the minimum of all has kinks).
    #[inline]
    pub fn slack(&self, key: Option<Constraint>) -> f64 {
        match key {
            Some(c) if self.slacks[c.code() as usize].is_finite() => self.slacks[c.code() as usize],
            _ => self.margin,
        }
    }
}

/// Per-leg constants of the check, reciprocals precomputed.
#[derive(Clone, Copy, Debug)]
struct LegConst {
    pivot: Vec3,
    axis: Vec3,
    /// u_i and v_i = i_i × u_i.
    crank: Vec3,
    normal: Vec3,
    /// H c_i / |c_i| · p_i: the platform point at home rotation factor, so C_i = M · this.
    tip_home: Vec3,
    crank_length: f64,
    platform_radius: f64,
    /// (L² − ρ²), 1/(2L), 1/ρ, 1/(Lρ), base_clearance/L.
    k_offset: f64,
    inv_2l: f64,
    inv_rho: f64,
    inv_l_rho: f64,
    base_over_l: f64,
    /// The knee cone axis in the crank's frame: axis = (a·c − b·s) u + (a·s + b·c) v + e i at
    /// crank angle θ (c = cos θ, s = sin θ); [`Design::knee_cone_axis`] expanded.
    cone: Vec3,
}

impl LegConst {
    /// For a leg that cannot reach (|k| > n(1 + slack) with d = C − A): a polar distance
    /// within which it still cannot. The polar plane maps to rotations 1-Lipschitz (a unit
    /// step moves the platform by at most one radian: |ω| = 1 radially, 2 sin(tilt/2)/tilt
    /// ≤ 1 across), so C moves by e ≤ p·distance; then |Δk| ≤ (2|d|e + e²)/(2L) and
    /// |Δn| ≤ e, and the leg stays unreachable while e²/(2L) + e(|d|/L + 1 + slack) <
    /// |k| − n(1 + slack).
    #[inline]
    fn unreachable_radius(&self, k: f64, n: f64, d_norm: f64) -> f64 {
        let gap = k.abs() - n * (1.0 + TANGENT_SLACK);
        if !(n > 0.0 && gap > 0.0) {
            return 0.0;
        }
        let l = self.crank_length;
        let b = d_norm / l + 1.0 + TANGENT_SLACK;
        let e = l * (2.0 * gap / l) / (b + (b * b + 2.0 * gap / l).sqrt());
        0.999 * e / self.platform_radius
    }
}

/// The check of one design and limits on one torsion plane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluator {
    design: Design,
    home: Matrix3<f64>,
    legs: [LegConst; 2],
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
        let home = *design.home_rotation().matrix();
        let legs = [0, 1].map(|i| {
            let leg = &design.legs()[i];
            let normal = leg.crank_normal();
            let axis0 = design.knee_cone_axis(i, leg.crank_length * leg.crank);
            let column = home.column(i);
            LegConst {
                pivot: leg.pivot,
                axis: leg.axis,
                crank: leg.crank,
                normal,
                tip_home: leg.platform_radius * Vec3::new(column[0], column[1], column[2]),
                crank_length: leg.crank_length,
                platform_radius: leg.platform_radius,
                k_offset: leg.crank_length * leg.crank_length - leg.rod_length * leg.rod_length,
                inv_2l: 0.5 / leg.crank_length,
                inv_rho: 1.0 / leg.rod_length,
                inv_l_rho: 1.0 / (leg.crank_length * leg.rod_length),
                base_over_l: limits.base_clearance / leg.crank_length,
                cone: Vec3::new(axis0.dot(&leg.crank), axis0.dot(&normal), axis0.dot(&leg.axis)),
            }
        });
        Evaluator {
            design: *design,
            home,
            legs,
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

    /// Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) of the polar point (x, y), without atan2;
    /// `fixed_from_mobile` is this times home (`TiltTorsion::from_polar(x, y,
    /// torsion).to_rotation(home)`).
    #[inline]
    fn tilt_torsion(&self, x: f64, y: f64) -> Matrix3<f64> {
        let tilt = (x * x + y * y).sqrt();
        let (ca, sa) = if tilt > 0.0 {
            let inv = 1.0 / tilt;
            (x * inv, y * inv)
        } else {
            (1.0, 0.0)
        };
        let (st, ct) = tilt.sin_cos();
        let (s_tor, c_tor) = self.torsion_sc;
        // cos and sin of (torsion − azimuth)
        let cg = c_tor * ca + s_tor * sa;
        let sg = s_tor * ca - c_tor * sa;
        Matrix3::new(
            ca * ct * cg - sa * sg,
            -ca * ct * sg - sa * cg,
            ca * st,
            sa * ct * cg + ca * sg,
            -sa * ct * sg + ca * cg,
            sa * st,
            -st * cg,
            st * sg,
            ct,
        )
    }

    /// `fixed_from_mobile` of the polar point (x, y).
    #[cfg(test)]
    pub fn rotation(&self, x: f64, y: f64) -> Matrix3<f64> {
        self.tilt_torsion(x, y) * self.home
    }

    /// Evaluates the polar point (x, y). With `FULL` every constraint is checked and the
    /// margin computed; without it the check stops at the first broken constraint (for the
    /// coarse scans, where only validity matters).
    #[inline]
    pub fn eval<const FULL: bool>(&self, x: f64, y: f64) -> Point {
        
        let t = self.tilt_torsion(x, y);
        let mut trig = [0.0; 6];
        let mut v = Violations::EMPTY;
        let mut margin = f64::INFINITY;
        let mut skip: f64 = 0.0;
        let mut slacks = [f64::NAN; 13];
        let mut states = [LegState {
            knee: Vec3::zeros(),
            tip: Vec3::zeros(),
            l: Vec3::zeros(),
            r: Vec3::zeros(),
        }; 2];
        let unreachable = [Constraint::UnreachableLeg1, Constraint::UnreachableLeg2];
        for i in 0..2 {
            let leg = &self.legs[i];
            let tip = t * leg.tip_home;
            let d = tip - leg.pivot;
            let k = (d.norm_squared() + leg.k_offset) * leg.inv_2l;
            let a = d.dot(&leg.crank);
            let b = d.dot(&leg.normal);
            let n = (a * a + b * b).sqrt();
            let q = k / n;
            let slack = 1.0 + TANGENT_SLACK - q.abs();
            if !(n > 0.0 && slack >= 0.0) {
                v = v.with(unreachable[i]);
                skip = skip.max(leg.unreachable_radius(k, n, d.norm()));
                let slack = if n > 0.0 { slack } else { -1.0 };
                slacks[unreachable[i].code() as usize] = slack;
                margin = margin.min(slack);
                if !FULL {
                    return Point { violations: v, margin, trig, reach: false, skip, slacks };
                }
                continue;
            }
            slacks[unreachable[i].code() as usize] = slack;
            margin = margin.min(slack);
            // θ = α − β with cos α = a/n, sin α = b/n, cos β = q, sin β = √(1 − q²) ≥ 0.
            let qc = q.clamp(-1.0, 1.0);
            let sb = (1.0 - qc * qc).sqrt();
            let inv_n = 1.0 / n;
            let (ca, sa) = (a * inv_n, b * inv_n);
            let (c, s) = (ca * qc + sa * sb, sa * qc - ca * sb);
            trig[2 * i] = c;
            trig[2 * i + 1] = s;
            let l = leg.crank_length * (c * leg.crank + s * leg.normal);
            let knee = leg.pivot + l;
            states[i] = LegState { knee, tip, l, r: tip - knee };
        }
        if !v.is_empty() {
            return Point { violations: v, margin, trig, reach: false, skip, slacks };
        }
        let m = t * self.home;
        trig[4] = m[(0, 0)];
        trig[5] = m[(1, 0)];
        let z_m = Vec3::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]);
        let codes = [
            [Constraint::WorkingModeLeg1, Constraint::ConeB1, Constraint::ConeC1, Constraint::BaseB1],
            [Constraint::WorkingModeLeg2, Constraint::ConeB2, Constraint::ConeC2, Constraint::BaseB2],
        ];
        for (i, s) in states.iter().enumerate() {
            let leg = &self.legs[i];
            let (c, sn) = (trig[2 * i], trig[2 * i + 1]);
            // B_ii = (i × l)·r with i × l = L (c v − s u) (DESIGN.md erratum).
            let b_ii = leg.crank_length * (c * leg.normal - sn * leg.crank).dot(&s.r);
            let e = leg.cone;
            let cone_axis = (e.x * c - e.y * sn) * leg.crank + (e.x * sn + e.y * c) * leg.normal + e.z * leg.axis;
            let cos_b = cone_axis.dot(&s.r) * leg.inv_rho;
            let cos_c = s.r.dot(&z_m) * leg.inv_rho;
            let checks = [
                (b_ii > 0.0, b_ii * leg.inv_l_rho),
                (cos_b >= self.cos_cone, cos_b - self.cos_cone),
                (cos_c >= self.cos_cone, cos_c - self.cos_cone),
                (leg.crank_length * sn >= -self.base_clearance, sn + leg.base_over_l),
            ];
            for (j, (ok, slack)) in checks.into_iter().enumerate() {
                slacks[codes[i][j].code() as usize] = slack;
                if !ok {
                    v = v.with(codes[i][j]);
                    if !FULL {
                        return Point { violations: v, margin, trig, reach: true, skip: 0.0, slacks };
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
        slacks[Constraint::Leg3Singular.code() as usize] = cos_pitch - self.margin;
        if !(cos_pitch >= self.margin) {
            v = v.with(Constraint::Leg3Singular);
            if !FULL {
                return Point { violations: v, margin, trig, reach: true, skip: 0.0, slacks };
            }
        }
        margin = margin.min(cos_pitch - self.margin);
        let w = Vec3::new(cy * sp, sy * sp, cos_pitch);
        let det = normalized_det(&self.design, &states, &w) * self.design.home_det_a_sign();
        slacks[Constraint::DetASign.code() as usize] = det - self.margin;
        if !(det >= self.margin) {
            v = v.with(Constraint::DetASign);
            if !FULL {
                return Point { violations: v, margin, trig, reach: true, skip: 0.0, slacks };
            }
        }
        margin = margin.min(det - self.margin);
        let gap_sq = segment_distance_sq(states[0].knee, states[0].tip, states[1].knee, states[1].tip);
        if !(gap_sq >= self.rod_clearance * self.rod_clearance) {
            v = v.with(Constraint::RodRod);
        }
        if FULL {
            let slack = gap_sq.sqrt() - self.rod_clearance;
            slacks[Constraint::RodRod.code() as usize] = slack;
            margin = margin.min(slack);
        }
        Point { violations: v, margin, trig, reach: true, skip: 0.0, slacks }
    }
}

