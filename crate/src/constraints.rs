//! The pose check: every constraint of DESIGN.md's "Mechanical constraints" (the paper's
//! Figs. 15–17) plus the kinematic ones (reachability, working mode, singularities), each
//! reported by name.

use crate::design::Design;
use crate::limits::Limits;
use crate::orientation::{Rotation, Vec3};
use serde::{Serialize, Serializer};
use std::fmt;

/// One constraint a pose can break. The order is the order of [`Violations::iter`] and of
/// "the first broken constraint" in workspace maps.
///
/// ```
/// use vertebra::Constraint;
/// assert_eq!(Constraint::ConeB1.name(), "cone_b1");
/// assert_eq!(Constraint::from_name("rod_rod"), Some(Constraint::RodRod));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Constraint {
    /// Leg 1 cannot close: the inverse kinematics has no real root.
    UnreachableLeg1,
    /// Leg 2 cannot close.
    UnreachableLeg2,
    /// Leg 1 is not in its home working mode: (l_1 × r_1)·i_1 ≤ 0 (DESIGN.md erratum).
    WorkingModeLeg1,
    /// Leg 2 is not in its home working mode.
    WorkingModeLeg2,
    /// Leg 3 at or near its serial singularity: cos(pitch) below the singularity margin.
    Leg3Singular,
    /// det A has lost its home sign or is within the margin of 0: a parallel singularity was
    /// reached or crossed (the paper's Fig. 7).
    DetASign,
    /// The rod leaves the cone at B_1 (axis [`Design::knee_cone_axis`], the paper's Fig. 16).
    ConeB1,
    /// The rod leaves the cone at C_1 (axis the platform normal).
    ConeC1,
    /// The rod leaves the cone at B_2.
    ConeB2,
    /// The rod leaves the cone at C_2.
    ConeC2,
    /// Crank 1 dips into the base: L_1 sin θ_1 < −base_clearance (Fig. 17).
    BaseB1,
    /// Crank 2 dips into the base.
    BaseB2,
    /// The rods B_1C_1 and B_2C_2 come closer than the rod clearance.
    RodRod,
}

impl Constraint {
    /// Every constraint, in check order.
    pub const ALL: [Constraint; 13] = [
        Constraint::UnreachableLeg1,
        Constraint::UnreachableLeg2,
        Constraint::WorkingModeLeg1,
        Constraint::WorkingModeLeg2,
        Constraint::Leg3Singular,
        Constraint::DetASign,
        Constraint::ConeB1,
        Constraint::ConeC1,
        Constraint::ConeB2,
        Constraint::ConeC2,
        Constraint::BaseB1,
        Constraint::BaseB2,
        Constraint::RodRod,
    ];

    /// The snake_case name used in JSON, CSV and on the page.
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::DetASign.name(), "det_a_sign");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Constraint::UnreachableLeg1 => "unreachable_leg1",
            Constraint::UnreachableLeg2 => "unreachable_leg2",
            Constraint::WorkingModeLeg1 => "working_mode_leg1",
            Constraint::WorkingModeLeg2 => "working_mode_leg2",
            Constraint::Leg3Singular => "leg3_singular",
            Constraint::DetASign => "det_a_sign",
            Constraint::ConeB1 => "cone_b1",
            Constraint::ConeC1 => "cone_c1",
            Constraint::ConeB2 => "cone_b2",
            Constraint::ConeC2 => "cone_c2",
            Constraint::BaseB1 => "base_b1",
            Constraint::BaseB2 => "base_b2",
            Constraint::RodRod => "rod_rod",
        }
    }

    /// The constraint of a name, if any.
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::from_name("x"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Constraint> {
        Constraint::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Its index in [`Constraint::ALL`] (a stable code for typed arrays).
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::RodRod.code(), 12);
    /// ```
    pub const fn code(self) -> u8 {
        self as u8
    }

    const fn bit(self) -> u16 {
        1 << (self as u8)
    }
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for Constraint {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// The set of constraints a pose breaks; empty means valid. Serialises as a list of names.
///
/// ```
/// use vertebra::{Constraint, Violations};
/// let v = Violations::EMPTY.with(Constraint::RodRod).with(Constraint::ConeB1);
/// assert_eq!(v.names(), vec!["cone_b1", "rod_rod"]);
/// assert_eq!(v.first(), Some(Constraint::ConeB1));
/// assert!(!v.is_empty() && v.contains(Constraint::RodRod));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Violations(u16);

impl Violations {
    /// No constraint broken.
    pub const EMPTY: Violations = Violations(0);

    /// This set plus `c`.
    #[inline]
    pub const fn with(self, c: Constraint) -> Self {
        Violations(self.0 | c.bit())
    }

    /// This set plus `c` when `broken`.
    #[inline]
    const fn with_if(self, c: Constraint, broken: bool) -> Self {
        Violations(self.0 | (c.bit() * broken as u16))
    }

    /// True when no constraint is broken: the pose is valid.
    #[inline]
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Whether `c` is broken.
    #[inline]
    pub const fn contains(self, c: Constraint) -> bool {
        self.0 & c.bit() != 0
    }

    /// The first broken constraint in check order.
    #[inline]
    pub fn first(self) -> Option<Constraint> {
        (self.0 != 0).then(|| Constraint::ALL[self.0.trailing_zeros() as usize])
    }

    /// The broken constraints, in check order.
    pub fn iter(self) -> impl Iterator<Item = Constraint> {
        Constraint::ALL.into_iter().filter(move |c| self.contains(*c))
    }

    /// Their names.
    pub fn names(self) -> Vec<&'static str> {
        self.iter().map(Constraint::name).collect()
    }

    /// The raw bit set (bit k is `Constraint::ALL[k]`), for typed arrays.
    pub const fn bits(self) -> u16 {
        self.0
    }
}

impl Serialize for Violations {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter())
    }
}

/// What the check needs of a design and its limits, precomputed once (the cosine of the cone,
/// the margins) so that checking a pose costs a few dozen flops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseChecker {
    design: Design,
    cos_cone: f64,
    base_clearance: f64,
    rod_clearance_sq: f64,
    margin: f64,
}

/// The state of legs 1 and 2 at one pose: B_i, C_i and the derived vectors of the paper's
/// Jacobian section (l_i = B_i − A_i, r_i = C_i − B_i, p_i = C_i − O).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegState {
    /// B_i, the knee.
    pub knee: Vec3,
    /// C_i, the platform point.
    pub tip: Vec3,
    /// l_i = B_i − A_i.
    pub l: Vec3,
    /// r_i = C_i − B_i.
    pub r: Vec3,
}

/// B_i and C_i of both legs at orientation `r` with joints `theta` (the paper's Eq. (2)).
///
/// ```
/// let d = vertebra::Design::default();
/// let s = vertebra::constraints::leg_states(&d, &d.home_rotation(), d.home_theta());
/// assert!((s[0].r - nalgebra::Vector3::z()).norm() < 1e-12); // rods vertical at home
/// ```
#[inline]
pub fn leg_states(design: &Design, r: &Rotation, theta: [f64; 3]) -> [LegState; 2] {
    let state = |i: usize| {
        let knee = design.knee(i, theta[i]);
        let tip = design.platform_point(i, r);
        LegState {
            knee,
            tip,
            l: knee - design.legs()[i].pivot,
            r: tip - knee,
        }
    };
    [state(0), state(1)]
}

/// w = x'' × y' = (cos yaw sin pitch, sin yaw sin pitch, cos pitch): leg 3's row of A
/// (DESIGN.md erratum: wᵀω = cos(pitch) θ̇3). Returns (w, cos pitch) with yaw = θ3 = `yaw`.
#[inline]
pub(crate) fn leg3_row(r: &Rotation, yaw: f64) -> (Vec3, f64) {
    let m = r.matrix();
    let (sy, cy) = yaw.sin_cos();
    let sp = -m[(2, 0)];
    // x'' = (cy cp, sy cp, −sp), so cp = cy R00 + sy R10 keeps its sign beyond |pitch| = π/2.
    let cp = cy * m[(0, 0)] + sy * m[(1, 0)];
    (Vec3::new(cy * sp, sy * sp, cp), cp)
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
            cos_cone: limits.cone_limit.cos(),
            base_clearance: limits.base_clearance,
            rod_clearance_sq: limits.rod_clearance * limits.rod_clearance,
            margin: limits.singularity_margin,
        }
    }

    /// The design checked against.
    pub fn design(&self) -> &Design {
        &self.design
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
        let states = leg_states(&self.design, r, theta);
        let mut v = Violations::EMPTY;
        for (i, s) in states.iter().enumerate() {
            let rho = self.design.legs()[i].rod_length;
            let closes = (s.r.norm() - rho).abs() <= 1e-7 * rho.max(1.0);
            v = v.with_if(
                [Constraint::UnreachableLeg1, Constraint::UnreachableLeg2][i],
                !closes,
            );
        }
        if !v.is_empty() {
            return v;
        }
        self.check_closed(r, theta, &states)
    }

    /// The check for legs already known to close (the hot path of IK and the workspace).
    #[inline]
    pub(crate) fn check_closed(
        &self,
        r: &Rotation,
        theta: [f64; 3],
        states: &[LegState; 2],
    ) -> Violations {
        let d = &self.design;
        let mut v = Violations::EMPTY;
        let z_m = {
            let c = r.matrix().column(2);
            Vec3::new(c[0], c[1], c[2])
        };
        for (i, s) in states.iter().enumerate() {
            let leg = &d.legs()[i];
            // B_ii = (l × r)·i = (i × l)·r, the working mode (DESIGN.md erratum).
            let b_ii = leg.axis.cross(&s.l).dot(&s.r);
            let cos_b = d.knee_cone_axis(i, s.l).dot(&s.r);
            let (wm, cone_b, cone_c, base) = [
                (
                    Constraint::WorkingModeLeg1,
                    Constraint::ConeB1,
                    Constraint::ConeC1,
                    Constraint::BaseB1,
                ),
                (
                    Constraint::WorkingModeLeg2,
                    Constraint::ConeB2,
                    Constraint::ConeC2,
                    Constraint::BaseB2,
                ),
            ][i];
            v = v
                .with_if(wm, !(b_ii > 0.0))
                .with_if(cone_b, !(cos_b >= self.cos_cone * leg.rod_length))
                .with_if(
                    cone_c,
                    !(s.r.dot(&z_m) >= self.cos_cone * leg.rod_length),
                )
                .with_if(
                    base,
                    !(leg.crank_length * theta[i].sin() >= -self.base_clearance),
                );
        }
        let (w, cos_pitch) = leg3_row(r, theta[2]);
        v = v.with_if(Constraint::Leg3Singular, !(cos_pitch >= self.margin));
        let det = normalized_det(d, states, &w) * d.home_det_a_sign();
        v = v.with_if(Constraint::DetASign, !(det >= self.margin));
        let gap = segment_distance_sq(states[0].knee, states[0].tip, states[1].knee, states[1].tip);
        v.with_if(Constraint::RodRod, !(gap >= self.rod_clearance_sq))
    }
}

/// det A / (p_1 ρ_1 p_2 ρ_2) with A's rows p_1 × r_1, p_2 × r_2, w: in [−1, 1], ±1 when A is
/// isotropic.
#[inline]
pub(crate) fn normalized_det(d: &Design, states: &[LegState; 2], w: &Vec3) -> f64 {
    let [l1, l2] = d.legs();
    let a1 = states[0].tip.cross(&states[0].r);
    let a2 = states[1].tip.cross(&states[1].r);
    a1.dot(&a2.cross(w))
        / (l1.platform_radius * l1.rod_length * l2.platform_radius * l2.rod_length)
}

/// Every constraint broken by orientation `r` with joints `theta` (DESIGN.md, "Mechanical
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

/// Squared distance between segments [p1, q1] and [p2, q2]: the exact closest points of two
/// segments (Ericson, *Real-Time Collision Detection*, §5.1.9), replacing the paper's sampled
/// projection ("The intersection between segments").
///
/// ```
/// use nalgebra::Vector3 as V;
/// use vertebra::constraints::segment_distance_sq;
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
