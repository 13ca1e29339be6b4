//! The margin by which a workspace contains the paper's swimming envelope: ±30° yaw, ±15°
//! pitch, ±4° roll per vertebra (its "Description" of the eel, after Fig. 2), the same box
//! and grid as the swim report's `paper_envelope` ([`crate::swim::EnvelopeReport`]), scaled
//! past 1 as well as below.

use crate::swim::{envelope_grid, orientation_of};
use crate::{Constraint, PoseChecker};

/// The envelope's half-widths: eel yaw, pitch, roll (radians of 30°, 15°, 4°).
pub const ENVELOPE_HALF_WIDTHS: [f64; 3] = [
    30.0 * std::f64::consts::PI / 180.0,
    15.0 * std::f64::consts::PI / 180.0,
    4.0 * std::f64::consts::PI / 180.0,
];

/// The largest scale searched: 4 (±120° yaw, ±60° pitch, ±16° roll).
pub const MAX_ENVELOPE_SCALE: f64 = 4.0;

/// How the workspace holds the swimming envelope.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct EnvelopeMargin {
    /// The largest s in [0, [`MAX_ENVELOPE_SCALE`]] (to 1e-4) such that every pose of the
    /// 13 × 7 × 5 grid over the box s·(±30°, ±15°, ±4°) is valid; 0 when home is invalid.
    pub scale: f64,
    /// `scale − 1`: positive when the envelope fits with room to spare (0.2: 20 % more in
    /// every direction would still fit), negative when it does not.
    pub margin: f64,
    /// The constraint broken first just past `scale` (by 1e-4); `None` at the largest scale.
    #[cfg_attr(feature = "ts", tsify(type = "Constraint | null"))]
    pub binding: Option<Constraint>,
}

fn first_broken(checker: &PoseChecker, scale: f64) -> Option<Constraint> {
    let home = checker.design().home_rotation();
    envelope_grid(ENVELOPE_HALF_WIDTHS.map(|x| x * scale)).find_map(|bend| {
        let r = orientation_of(&bend, &home);
        checker
            .evaluate_home::<false>(r.matrix())
            .evaluation
            .violations
            .first()
    })
}

/// The envelope margin of a design and its limits: bisection on the scale s of the box
/// (assuming that a box that fits fits scaled down, true for a workspace star-shaped about
/// home), at most 17 grids of 455 poses plus one.
///
/// ```
/// use vertebra::{explore::envelope_margin, Design, Limits, PoseChecker};
/// let m = envelope_margin(&PoseChecker::new(&Design::default(), &Limits::default()));
/// assert!(m.scale > 0.0 && (m.margin - (m.scale - 1.0)).abs() < 1e-15);
/// assert!(m.binding.is_some());
/// ```
pub fn envelope_margin(checker: &PoseChecker) -> EnvelopeMargin {
    let done = |scale: f64, binding| EnvelopeMargin {
        scale,
        margin: scale - 1.0,
        binding,
    };
    if let Some(c) = first_broken(checker, 0.0) {
        return done(0.0, Some(c));
    }
    if first_broken(checker, MAX_ENVELOPE_SCALE).is_none() {
        return done(MAX_ENVELOPE_SCALE, None);
    }
    let (mut lo, mut hi) = (0.0, MAX_ENVELOPE_SCALE);
    while hi - lo > 1e-4 {
        let mid = 0.5 * (lo + hi);
        if first_broken(checker, mid).is_none() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    done(lo, first_broken(checker, hi))
}
