//! Closed-form inverse and direct kinematics, all real solutions (the paper's "Direct and
//! inverse kinematic models", Figs. 13–14), with docs/design.md's erratum on choosing among them.

use crate::closed_form::{solve_trig, wrap};
use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::error::{finite, VertebraError};
use crate::leg::{leg3_row, normalized_det, JointTrig};
use crate::limits::Limits;
use crate::math;
use crate::orientation::{Rotation, YawPitchRoll};
use crate::violations::Violations;

/// |cos pitch| under which a direct solution is flagged degenerate (the paper's Q = 1 root).
pub const DEGENERATE_EPS: f64 = 1e-9;

/// One inverse-kinematics solution: joints, the working mode of legs 1 and 2 (+1 is the sign
/// of (l_i × r_i)·i_i at home), and the pose check.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct InverseSolution {
    /// θ1, θ2 in (−π, π] and θ3 = yaw.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub theta: [f64; 3],
    /// Working modes of legs 1 and 2, ±1.
    #[cfg_attr(feature = "ts", tsify(type = "[1 | -1, 1 | -1]"))]
    pub working_mode: [i8; 2],
    /// True when no constraint is broken.
    pub valid: bool,
    /// The broken constraints, by name.
    #[cfg_attr(feature = "ts", tsify(type = "ConstraintName[]"))]
    pub violations: Violations,
}

/// One direct-kinematics solution.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct DirectSolution {
    /// The orientation; yaw = θ3, pitch in (−π, π] (it may pass ±π/2 along a branch).
    pub orientation: YawPitchRoll,
    /// Leg 1's equation holds for every θ there (pitch = ±π/2, the paper's Q = 1): yaw and roll
    /// are not separable and leg 1 is serially singular.
    pub degenerate: bool,
    /// +1 when det A has its home sign, −1 otherwise (docs/design.md erratum).
    #[cfg_attr(feature = "ts", tsify(type = "1 | -1"))]
    pub assembly_mode: i8,
    /// True when no constraint is broken (and not degenerate).
    pub valid: bool,
    /// The broken constraints, by name.
    #[cfg_attr(feature = "ts", tsify(type = "ConstraintName[]"))]
    pub violations: Violations,
}

fn finite_rotation(r: &Rotation) -> Result<(), VertebraError> {
    for (k, x) in r.matrix().iter().enumerate() {
        finite(&format!("orientation[{}][{}]", k % 3, k / 3), *x)?;
    }
    Ok(())
}

fn sign(x: f64) -> i8 {
    if x >= 0.0 {
        1
    } else {
        -1
    }
}

/// All real inverse solutions of orientation `r` (up to 2 × 2 = 4, the paper's Fig. 14): θ3 is
/// the yaw of `r`, each of legs 1 and 2 has two roots of `a cos θ + b sin θ = k`. Ordered by
/// working modes (+,+), (+,−), (−,+), (−,−); the first is the home working mode. An unreachable
/// pose gives an empty list (data, not an error).
///
/// ```
/// use vertebra::{inverse_kinematics, Design, Limits, YawPitchRoll};
/// use std::f64::consts::PI;
/// let d = Design::default();
/// let r = YawPitchRoll::new(PI / 4.0, PI / 12.0, PI / 12.0).to_rotation();
/// let s = inverse_kinematics(&d, &Limits::default(), &r).unwrap();
/// assert_eq!(s.len(), 4);
/// assert_eq!(s[0].working_mode, [1, 1]);
/// assert!((s[0].theta[0] + 0.373828).abs() < 1e-6 && (s[0].theta[1] - 0.369056).abs() < 1e-6);
/// ```
pub fn inverse_kinematics(
    design: &Design,
    limits: &Limits,
    r: &Rotation,
) -> Result<Vec<InverseSolution>, VertebraError> {
    finite_rotation(r)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let checker = PoseChecker::new(design, &limits);
    let (Some(r1), Some(r2)) = (design.inverse_leg(0, r), design.inverse_leg(1, r)) else {
        return Ok(Vec::new());
    };
    let yaw = YawPitchRoll::from_rotation(r).yaw;
    let mut out = Vec::with_capacity(4);
    for (t1, m1) in [(r1.minus, 1), (r1.plus, -1)] {
        for (t2, m2) in [(r2.minus, 1), (r2.plus, -1)] {
            let theta = [t1, t2, yaw];
            let violations = checker.check_closed(r, theta);
            out.push(InverseSolution {
                theta,
                working_mode: [m1, m2],
                valid: violations.is_empty(),
                violations,
            });
        }
    }
    Ok(out)
}

/// All real direct solutions of joints `theta` (up to 4, the paper's Fig. 13; docs/design.md,
/// "Closed forms"). C_1 depends on yaw = θ3 and pitch only, so leg 1 gives pitch from
/// `a cos p + b sin p = k` with a = p_1 (cos yaw B_1x + sin yaw B_1y), b = −p_1 B_1z,
/// k = (p_1² + |B_1|² − ρ_1²)/2; then leg 2 gives roll likewise. Ordered: non-degenerate before
/// degenerate, home assembly mode first.
///
/// ```
/// use vertebra::{direct_kinematics, Design, Limits};
/// let s = direct_kinematics(&Design::default(), &Limits::default(), [0.1, 0.2, std::f64::consts::FRAC_PI_4]).unwrap();
/// assert_eq!(s.len(), 4);
/// let best = &s[0];
/// assert!(!best.degenerate && best.assembly_mode == 1);
/// assert!((best.orientation.pitch + 0.070649).abs() < 1e-6);
/// assert!((best.orientation.roll - 0.141301).abs() < 1e-6);
/// ```
pub fn direct_kinematics(
    design: &Design,
    limits: &Limits,
    theta: [f64; 3],
) -> Result<Vec<DirectSolution>, VertebraError> {
    for (i, t) in theta.iter().enumerate() {
        finite(&format!("theta[{i}]"), *t)?;
    }
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let checker = PoseChecker::new(design, &limits);
    let yaw = theta[2];
    let (sy, cy) = math::sincos(yaw);
    let [leg1, leg2] = design.legs();
    let b1 = design.knee(0, theta[0]);
    let b2 = design.knee(1, theta[1]);
    let (p1, p2) = (leg1.platform_radius, leg2.platform_radius);
    let mut out = Vec::with_capacity(4);
    let Some(pitches) = solve_trig(
        p1 * (cy * b1.x + sy * b1.y),
        -p1 * b1.z,
        (p1 * p1 + b1.norm_squared() - leg1.rod_length * leg1.rod_length) / 2.0,
    ) else {
        return Ok(out);
    };
    for pitch in [pitches.minus, pitches.plus] {
        let (sp, cp) = math::sincos(pitch);
        let Some(rolls) = solve_trig(
            p2 * (-sy * b2.x + cy * b2.y),
            p2 * (sp * (cy * b2.x + sy * b2.y) + cp * b2.z),
            (p2 * p2 + b2.norm_squared() - leg2.rod_length * leg2.rod_length) / 2.0,
        ) else {
            continue;
        };
        for roll in [rolls.minus, rolls.plus] {
            let orientation = YawPitchRoll::new(yaw, wrap(pitch), roll);
            let r = orientation.to_rotation();
            let states = design.leg_states(&r, theta);
            let (w, _) = leg3_row(&r, yaw);
            let det = normalized_det(design.legs(), &states, &w) * design.home_det_a_sign();
            let degenerate = cp.abs() < DEGENERATE_EPS;
            let violations = checker.check_closed(&r, theta);
            out.push(DirectSolution {
                orientation,
                degenerate,
                assembly_mode: sign(det),
                valid: violations.is_empty() && !degenerate,
                violations,
            });
        }
    }
    out.sort_by_key(|s| (s.degenerate, s.assembly_mode != 1, !s.valid));
    Ok(out)
}

impl PoseChecker {
    /// The inverse kinematics in the home working mode and the check of that solution, in one
    /// pass: the hot path of the workspace algorithm. Returns the joints when both legs reach
    /// (even if a constraint is broken), and the violations.
    ///
    /// ```
    /// use vertebra::{Design, Limits, PoseChecker};
    /// let d = Design::default();
    /// let (theta, v) = PoseChecker::new(&d, &Limits::default()).inverse_home(&d.home_rotation());
    /// assert!(v.is_empty() && theta.unwrap()[0].abs() < 1e-12);
    /// ```
    #[inline]
    pub fn inverse_home(&self, r: &Rotation) -> (Option<[f64; 3]>, Violations) {
        let e = self.home::<true, false>(r.matrix());
        (e.joints.map(|j| j.theta()), e.evaluation.violations)
    }

    /// The check of joints `theta` that are known to close the legs at `r` (inverse and direct
    /// solutions).
    #[inline]
    pub(crate) fn check_closed(&self, r: &Rotation, theta: [f64; 3]) -> Violations {
        let joints = JointTrig::from_theta(theta);
        let legs = self.leg_poses(r.matrix(), &joints);
        self.evaluate::<true, false>(r.matrix(), &joints, &legs)
            .violations
    }
}

/// The index of the inverse solution nearest `previous` joints: the continuity rule of docs/design.md
/// ("Choosing a solution": along a path, the solution nearest the previous one), measured as
/// the largest wrapped joint difference. `None` for an empty list.
///
/// ```
/// use vertebra::{inverse_kinematics, nearest_inverse, Design, Limits, YawPitchRoll};
/// let d = Design::default();
/// let r = YawPitchRoll::new(0.8, 0.05, 0.02).to_rotation();
/// let s = inverse_kinematics(&d, &Limits::default(), &r).unwrap();
/// // from the home joints, the home working mode is the nearest
/// assert_eq!(nearest_inverse(&s, d.home_theta()), Some(0));
/// ```
pub fn nearest_inverse(solutions: &[InverseSolution], previous: [f64; 3]) -> Option<usize> {
    nearest_joints(solutions.iter().map(|s| s.theta), previous)
}

/// [`nearest_inverse`] over bare joint triples (θ1, θ2, θ3): the index of the one nearest
/// `previous`, by the largest wrapped joint difference (docs/design.md, "Choosing a solution");
/// the first of equals, `None` when there is none. For callers that hold the joints without
/// their solutions (the wasm binding's flat arrays).
///
/// ```
/// use vertebra::nearest_joints;
/// let candidates = [[0.0, 3.0, 0.0], [0.1, 0.0, 0.0], [6.2, 0.0, 0.0]];
/// // 6.2 rad is 0.083 rad from 0 the other way round: the nearest after wrapping
/// assert_eq!(nearest_joints(candidates, [0.0; 3]), Some(2));
/// assert_eq!(nearest_joints([], [0.0; 3]), None);
/// ```
pub fn nearest_joints(
    candidates: impl IntoIterator<Item = [f64; 3]>,
    previous: [f64; 3],
) -> Option<usize> {
    let distance = |theta: [f64; 3]| {
        (0..3)
            .map(|k| crate::closed_form::angle_diff(previous[k], theta[k]).abs())
            .fold(0.0, f64::max)
    };
    first_least(candidates.into_iter().map(distance))
}

/// The index of the first least of `distances`.
fn first_least(distances: impl Iterator<Item = f64>) -> Option<usize> {
    distances
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// The index of the direct solution nearest `previous` orientation (Frobenius distance of the
/// rotation matrices), the continuity rule of docs/design.md for animating the joints.
///
/// ```
/// use vertebra::{direct_kinematics, nearest_direct, Design, Limits};
/// let d = Design::default();
/// let s = direct_kinematics(&d, &Limits::default(), [0.1, 0.2, std::f64::consts::FRAC_PI_4]).unwrap();
/// let i = nearest_direct(&s, &d.home_rotation()).unwrap();
/// assert!(s[i].valid && !s[i].degenerate);
/// ```
pub fn nearest_direct(solutions: &[DirectSolution], previous: &Rotation) -> Option<usize> {
    nearest_orientation(solutions.iter().map(|s| s.orientation), previous)
}

/// [`nearest_direct`] over bare orientations: the index of the one whose rotation is nearest
/// `previous` (Frobenius distance of the matrices; docs/design.md, "Choosing a solution"), the
/// first of equals, `None` when there is none. For callers that hold the orientations without
/// their solutions (the wasm binding's flat arrays).
///
/// ```
/// use vertebra::{nearest_orientation, YawPitchRoll};
/// let previous = YawPitchRoll::new(0.5, 0.0, 0.0).to_rotation();
/// let candidates = [YawPitchRoll::new(-0.5, 0.0, 0.0), YawPitchRoll::new(0.4, 0.1, 0.0)];
/// assert_eq!(nearest_orientation(candidates, &previous), Some(1));
/// ```
pub fn nearest_orientation(
    candidates: impl IntoIterator<Item = YawPitchRoll>,
    previous: &Rotation,
) -> Option<usize> {
    first_least(
        candidates
            .into_iter()
            .map(|o| (o.to_rotation().matrix() - previous.matrix()).norm()),
    )
}
