//! The workspace's inner loop: a polar point of one torsion plane turned into a rotation
//! without atan2 (the paper's T&T, Fig. 3, with cos/sin of the azimuth taken from (x, y)),
//! then [`PoseChecker::evaluate_home`] (the home-working-mode inverse and every check, on
//! cos/sin of the joints).

use crate::constraints::{Columns, Evaluation, HomeEvaluation, PoseChecker};
use crate::design::Design;
use crate::lanes::{Lanes, F, LANES, MAX_LANES};
use crate::leg::JointTrig;
use crate::limits::Limits;
use crate::math;
use crate::violations::{Constraint, Violations};
use nalgebra::Matrix3;

#[cfg(test)]
thread_local! {
    /// Evaluations on this thread so far (tests count them): full or trial points,
    /// verdict-only points (the scan's), and trial rounds (a pair checked at once is one).
    pub(crate) static EVALS: std::cell::Cell<[u64; 3]> = const { std::cell::Cell::new([0; 3]) };
}

/// Adds `points`, `verdicts` and `rounds` to this thread's [`EVALS`].
#[cfg(test)]
pub(crate) fn count(points: u64, verdicts: u64, rounds: u64) {
    EVALS.with(|c| {
        let [p, v, r] = c.get();
        c.set([p + points, v + verdicts, r + rounds]);
    });
}

/// One evaluated point: violations and per-constraint slacks (normalised, ≥ 0 where a
/// constraint holds), and the joints when both legs reach.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Point {
    guide: Guide,
    joints: Option<JointTrig>,
}

/// What a ray's search reads of an evaluated point: its verdict and slacks (112 bytes, copied
/// inline where the whole point would take a memcpy call).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Guide {
    pub violations: Violations,
    slacks: [f64; Constraint::ALL.len()],
}

impl Guide {
    pub fn valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// The slack of `key` when evaluated, else the margin (the smallest evaluated slack,
    /// computed only here: a key's slack is nearly always there): the function a ray's search
    /// follows (one constraint's slack is smooth where the minimum of all has kinks).
    #[inline]
    pub fn slack(&self, key: Option<Constraint>) -> f64 {
        match key.map(|c| self.slacks[c.code() as usize]) {
            Some(s) if s.is_finite() => s,
            _ => Evaluation::smallest(&self.slacks),
        }
    }
}

impl Point {
    #[inline(always)]
    fn new(e: &HomeEvaluation) -> Self {
        Point {
            guide: Guide {
                violations: e.evaluation.violations,
                slacks: e.evaluation.slacks,
            },
            joints: e.joints,
        }
    }

    /// The verdict and slacks.
    #[inline(always)]
    pub fn guide(&self) -> Guide {
        self.guide
    }

    /// [`Point::guide`] by reference.
    #[inline(always)]
    pub fn guide_ref(&self) -> &Guide {
        &self.guide
    }

    /// The broken constraints.
    #[inline(always)]
    pub fn violations(&self) -> Violations {
        self.guide.violations
    }

    /// θ1, θ2, θ3 in the home working mode (None when a leg cannot reach).
    pub fn theta(&self) -> Option<[f64; 3]> {
        self.joints.map(|j| j.theta())
    }

    pub fn valid(&self) -> bool {
        self.guide.valid()
    }

    /// cos/sin of the joints (None when a leg cannot reach).
    #[inline]
    pub fn joints(&self) -> Option<JointTrig> {
        self.joints
    }

    /// The slack of `key` when evaluated, else the margin: the function a ray's search
    /// follows (one constraint's slack is smooth where the minimum of all has kinks).
    #[inline]
    pub fn slack(&self, key: Option<Constraint>) -> f64 {
        self.guide.slack(key)
    }
}

/// The check of one design and limits on one torsion plane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Evaluator {
    checker: PoseChecker,
    home: Matrix3<f64>,
    /// Rz(torsion) · home: the plane's rotation at tilt 0.
    plane: Matrix3<f64>,
}

/// sin θ / θ = Σ (−1)^k θ^2k / (2k+1)! and (1 − cos θ) / θ² = Σ (−1)^k θ^2k / (2k+2)!, k < 14,
/// the coefficients rounded from the exact fractions: both series truncated past 1e-17 for
/// θ ≤ π (the tilt cap), where their largest terms are below 2, so a few ulps.
const SINC: [f64; 14] = [
    1.0,
    -0.16666666666666666,
    0.008333333333333333,
    -0.0001984126984126984,
    2.7557319223985893e-06,
    -2.505210838544172e-08,
    1.6059043836821613e-10,
    -7.647163731819816e-13,
    2.8114572543455206e-15,
    -8.22063524662433e-18,
    1.9572941063391263e-20,
    -3.868170170630684e-23,
    6.446950284384474e-26,
    -9.183689863795546e-29,
];
const VERSINC: [f64; 14] = [
    0.5,
    -0.041666666666666664,
    0.001388888888888889,
    -2.48015873015873e-05,
    2.755731922398589e-07,
    -2.08767569878681e-09,
    1.1470745597729725e-11,
    -4.779477332387385e-14,
    1.5619206968586225e-16,
    -4.110317623312165e-19,
    8.896791392450574e-22,
    -1.6117375710961184e-24,
    2.4795962632247976e-27,
    -3.279889237069838e-30,
];

/// (sin θ / θ, (1 − cos θ) / θ²) from θ², lane by lane (Estrin's scheme on the even series,
/// its depth 4 instead of Horner's 13: no root, division or trigonometric call).
#[inline(always)]
fn sinc_versinc<L: Lanes>(s: L) -> (L, L) {
    let (s2, s4) = (s * s, s * s * (s * s));
    let s8 = s4 * s4;
    (
        estrin(&SINC, s, s2, s4, s8),
        estrin(&VERSINC, s, s2, s4, s8),
    )
}

/// Σ c_j s^j by Estrin's scheme, given s², s⁴ and s⁸ (a function, not a closure: a closure
/// is compiled without its caller's target features, AVX's intrinsics not inlined).
#[inline(always)]
fn estrin<L: Lanes>(c: &[f64; 14], s: L, s2: L, s4: L, s8: L) -> L {
    let mut q = [s; 7];
    for (j, q) in q.iter_mut().enumerate() {
        *q = L::splat(c[2 * j]) + L::splat(c[2 * j + 1]) * s;
    }
    let low = (q[0] + q[1] * s2) + (q[2] + q[3] * s2) * s4;
    let high = (q[4] + q[5] * s2) + q[6] * s4;
    low + high * s8
}

/// The rotation of polar points (x, y) by lanes ([`Evaluator::rotation`]), each lane's plane
/// `m` (Rz(torsion) · home, `m[i][j]` its entry (i, j)).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn rotate<L: Lanes>(m: &[[L; 3]; 3], x: L, y: L) -> Columns<L> {
    let s2 = x * x + y * y;
    let (sigma, nu) = sinc_versinc(s2);
    let cos = L::splat(1.0) - nu * s2;
    let (sx, sy, nx, ny) = (sigma * x, sigma * y, nu * x, nu * y);
    // A loop, not a closure (see `estrin`).
    let mut columns = [crate::lanes::V3 {
        x: s2,
        y: s2,
        z: s2,
    }; 3];
    for (j, c) in columns.iter_mut().enumerate() {
        let (m0, m1, m2) = (m[0][j], m[1][j], m[2][j]);
        let u = x * m0 + y * m1;
        *c = crate::lanes::V3 {
            x: m0 + sx * m2 - nx * u,
            y: m1 + sy * m2 - ny * u,
            z: cos * m2 - sigma * u,
        };
    }
    columns
}

impl Evaluator {
    /// Limits are assumed validated.
    pub fn new(design: &Design, limits: &Limits, torsion: f64) -> Self {
        let home = *design.home_rotation().matrix();
        Evaluator {
            checker: PoseChecker::new(design, limits),
            home,
            plane: Self::plane(&home, torsion),
        }
    }

    /// Rz(torsion) · home.
    fn plane(home: &Matrix3<f64>, torsion: f64) -> Matrix3<f64> {
        let (s, c) = math::sincos(torsion);
        Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0) * home
    }

    /// The same check on another torsion plane.
    pub fn with_torsion(mut self, torsion: f64) -> Self {
        self.plane = Self::plane(&self.home, torsion);
        self
    }

    /// `fixed_from_mobile` of the polar point (x, y): `TiltTorsion::from_polar(x, y,
    /// torsion).to_rotation(home)` = Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) · home, i.e.
    /// the turn by the tilt about the axis (−sin azimuth, cos azimuth, 0) (Rodrigues:
    /// I + σ X + ν X², X = [[0, 0, x], [0, 0, y], [−x, −y, 0]], σ = sin θ/θ,
    /// ν = (1 − cos θ)/θ², θ² = x² + y²) applied to the plane's Rz(torsion) · home: no root,
    /// division or trigonometric call per point.
    #[inline(always)]
    pub fn rotation(&self, x: f64, y: f64) -> Matrix3<f64> {
        let [c0, c1, c2] = self.rotation_lanes(x, y).map(|c| c.lane(0));
        Matrix3::from_columns(&[c0, c1, c2])
    }

    /// [`Evaluator::rotation`] of N polar points, by columns.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn rotation_lanes<L: Lanes>(&self, x: L, y: L) -> Columns<L> {
        let m = &self.plane;
        // A loop, not a closure (see `estrin`).
        let mut plane = [[x; 3]; 3];
        for (i, row) in plane.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = L::splat(m[(i, j)]);
            }
        }
        rotate(&plane, x, y)
    }

    /// Trials of four polar points at once: the first two on this torsion plane, the last
    /// two on `other`'s (the same design and limits on another plane: the up and the down
    /// sweep's slices traced in lockstep), each lane [`Evaluator::trial`]'s point bit for bit.
    /// Counted as two rounds of two trials.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub fn trial_four(&self, other: &Evaluator, xs: [f64; 4], ys: [f64; 4]) -> [Point; 4] {
        use crate::lanes::F4;
        #[cfg(test)]
        count(4, 0, 2);
        let (a, b) = (&self.plane, &other.plane);
        let mut plane = [[F4::splat(0.0); 3]; 3];
        for (i, row) in plane.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = F4::load(&[a[(i, j)], a[(i, j)], b[(i, j)], b[(i, j)]]);
            }
        }
        let columns = rotate(&plane, F4::load(&xs), F4::load(&ys));
        self.checker.home_lanes4(&columns).map(|e| Point::new(&e))
    }

    /// Whether each polar point (xs[i], ys[i]) is valid (bit i): the verdicts alone (the
    /// star-shape scan), up to `L::N` at once; a scalar verdict checks leg `first[i]`'s
    /// constraints first (the verdict is the same either way).
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn valid_lanes<L: Lanes>(&self, xs: &[f64], ys: &[f64], first: &[u8]) -> u32 {
        let n = xs.len().min(ys.len()).min(L::N);
        #[cfg(not(target_arch = "wasm32"))]
        let _ = first;
        // In wasm the lanes are the scalar code without its early exit at the first broken
        // constraint: the scalar verdicts are faster there (and the same).
        #[cfg(target_arch = "wasm32")]
        if n > 0 {
            let mut bits = 0;
            for i in 0..n {
                let leg = usize::from(first.get(i).copied().unwrap_or(0));
                let valid = self.checker.home_valid(&self.rotation(xs[i], ys[i]), leg);
                bits |= u32::from(valid) << i;
            }
            return bits;
        }
        if n == 0 {
            return 0;
        }
        // Unused lanes repeat the last point.
        let (mut px, mut py) = ([xs[n - 1]; MAX_LANES], [ys[n - 1]; MAX_LANES]);
        px[..n].copy_from_slice(&xs[..n]);
        py[..n].copy_from_slice(&ys[..n]);
        let valid = self
            .checker
            .home_valid_lanes(&self.rotation_lanes(L::load(&px), L::load(&py)));
        valid & ((1 << n) - 1)
    }

    /// A trial of a ray search at the polar point (x, y): exact slacks of every constraint
    /// checked, stopping at the first broken one (an invalid trial needs only that one's
    /// slack, which the search follows, and the first broken constraint, the boundary's
    /// `bound_by`).
    #[inline]
    pub fn trial(&self, x: f64, y: f64) -> Point {
        #[cfg(test)]
        count(1, 0, 1);
        self.trial_uncounted(x, y)
    }

    /// [`Evaluator::trial`], not counted by the tests.
    #[inline(always)]
    fn trial_uncounted(&self, x: f64, y: f64) -> Point {
        Point::new(&self.checker.home::<false, true>(&self.rotation(x, y)))
    }

    /// [`Evaluator::trial`] at the polar points (xs[i], ys[i]) at once.
    #[inline]
    pub fn trial_lanes(&self, xs: [f64; LANES], ys: [f64; LANES]) -> [Point; LANES] {
        #[cfg(test)]
        count(LANES as u64, 0, 1);
        // In wasm the lanes are the scalar code without its early exit at the first broken
        // constraint: the scalar trials are faster there (and the same points).
        #[cfg(target_arch = "wasm32")]
        if LANES == 2 {
            let a = self.trial_uncounted(xs[0], ys[0]);
            return [a, self.trial_uncounted(xs[1], ys[1])];
        }
        self.checker
            .home_lanes(&self.rotation_lanes(F::load(&xs), F::load(&ys)))
            .map(|e| Point::new(&e))
    }

    /// Evaluates the polar point (x, y) in full: every constraint checked and its exact slack
    /// (a slice's centre, which guides its rays' searches).
    #[inline]
    pub fn eval(&self, x: f64, y: f64) -> Point {
        #[cfg(test)]
        count(1, 0, 0);
        Point::new(&self.checker.home::<true, true>(&self.rotation(x, y)))
    }
}

#[cfg(test)]
mod tests;
