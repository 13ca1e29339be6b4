//! Swimming the eel: ten vertebrae driven by an anguilliform gait, every vertebra checked
//! against its workspace (the paper's "Biomimetic robotics" section and its design envelope:
//! ±30° yaw, ±15° pitch, ±4° roll per vertebra).

mod body;
mod gait;
mod report;

pub use body::{angular_velocity_of, body_poses, orientation_of, Body, SegmentPose};
pub use gait::{Bend, Gait, SwimDirection};
pub use report::{feasibility, EnvelopeReport, FeasibilityReport, VertebraReport};

use crate::constraints::{PoseChecker, Violations};
use crate::design::Design;
use crate::error::{positive, VertebraError};
use crate::jacobian::joint_velocities;
use crate::limits::Limits;
use crate::orientation::{Rotation, TiltTorsion};
use serde::{Deserialize, Serialize};

/// How long and how finely to sample the gait.
///
/// ```
/// let o = vertebra::swim::SwimOptions::default();
/// assert_eq!((o.duration, o.rate), (1.0, 50.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields, default)]
pub struct SwimOptions {
    /// Seconds simulated, from t = 0.
    pub duration: f64,
    /// Samples per second.
    pub rate: f64,
}

impl Default for SwimOptions {
    fn default() -> Self {
        SwimOptions {
            duration: 1.0,
            rate: 50.0,
        }
    }
}

impl SwimOptions {
    /// Rejects unusable options (and more than a million samples), naming the field.
    ///
    /// ```
    /// let o = vertebra::swim::SwimOptions { rate: -1.0, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "rate");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        positive("duration", self.duration)?;
        positive("rate", self.rate)?;
        // Counted in f64: on wasm32 a usize cast of a huge product would saturate.
        if (self.duration * self.rate).floor() + 1.0 > 1e6 {
            return Err(VertebraError::OutOfRange {
                field: "rate".into(),
                expected: "at most 1e6 samples in all (duration × rate)",
                got: self.rate,
            });
        }
        Ok(self)
    }

    /// The number of samples, t = 0, 1/rate, … ≤ duration (at most 1e6 once validated).
    pub fn samples(&self) -> usize {
        ((self.duration * self.rate).floor().clamp(0.0, 1e6) as usize).saturating_add(1)
    }

    /// The sample times.
    pub fn times(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.samples()).map(move |i| i as f64 / self.rate)
    }
}

/// One vertebra at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct VertebraSample {
    /// The gait's bend (eel yaw, pitch, roll and rates).
    pub bend: Bend,
    /// Joints in the home working mode; `None` when a leg cannot reach.
    pub theta: Option<[f64; 3]>,
    /// Joint speeds θ̇ = J⁻¹ ω (rad/s); `None` when unreachable or serially singular.
    pub theta_dot: Option<[f64; 3]>,
    /// True when no constraint is broken.
    pub valid: bool,
    /// The broken constraints.
    pub violations: Violations,
    /// Signed angular distance to the workspace boundary ([`boundary_distance`]), radians.
    pub boundary_distance: Option<f64>,
}

/// A simulated swim: every vertebra at every sample time, and the feasibility report.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SwimRun {
    /// The sample times, seconds.
    pub times: Vec<f64>,
    /// `samples[i][k]`: vertebra k (head first) at `times[i]`.
    pub samples: Vec<Vec<VertebraSample>>,
    /// Which vertebrae leave their workspace, the largest feasible amplitude, the paper's
    /// envelope.
    pub report: FeasibilityReport,
}

/// One vertebra's state for a bend: the inverse kinematics in the home working mode, the
/// check, the joint speeds and the distance to the boundary.
///
/// ```
/// use vertebra::{swim::{sample, Bend}, Design, Limits, PoseChecker};
/// let d = Design::default();
/// let c = PoseChecker::new(&d, &Limits::default());
/// let rest = Bend { yaw: 0.0, pitch: 0.0, roll: 0.0, yaw_rate: 0.0, pitch_rate: 0.0, roll_rate: 0.0 };
/// let s = sample(&c, rest);
/// assert!(s.valid && s.theta.unwrap()[0].abs() < 1e-12 && s.boundary_distance.unwrap() > 0.0);
/// ```
pub fn sample(checker: &PoseChecker, bend: Bend) -> VertebraSample {
    let design = checker.design();
    let r = orientation_of(&bend, &design.home_rotation());
    let (theta, violations) = checker.inverse_home(&r);
    let theta_dot = theta.and_then(|t| {
        joint_velocities(design, &r, t, angular_velocity_of(&bend)).map(|v| [v.x, v.y, v.z])
    });
    VertebraSample {
        bend,
        theta,
        theta_dot,
        valid: violations.is_empty(),
        violations,
        boundary_distance: boundary_distance(checker, &r),
    }
}

/// Signed angular distance from orientation `r` to the workspace boundary, measured along the
/// T&T ray from home through `r` in `r`'s torsion plane (the polar plane of the paper's
/// Figs. 19–20): positive inside (how much further the tilt may grow), negative outside (how
/// much it must shrink). Found by a 1° march and bisection to 0.001°; `None` when no point of
/// the ray is valid.
///
/// ```
/// use vertebra::{swim::boundary_distance, Design, Limits, PoseChecker, TiltTorsion};
/// let d = Design::default();
/// let c = PoseChecker::new(&d, &Limits::default());
/// let inside = boundary_distance(&c, &TiltTorsion::new(0.0, 0.1, 0.0).to_rotation(&d.home_rotation())).unwrap();
/// let outside = boundary_distance(&c, &TiltTorsion::new(0.0, 1.2, 0.0).to_rotation(&d.home_rotation())).unwrap();
/// assert!(inside > 0.0 && outside < 0.0);
/// ```
pub fn boundary_distance(checker: &PoseChecker, r: &Rotation) -> Option<f64> {
    let home = checker.design().home_rotation();
    let tt = TiltTorsion::from_rotation(r, &home);
    if !(tt.tilt.is_finite() && tt.azimuth.is_finite() && tt.torsion.is_finite()) {
        return None;
    }
    let valid = |tilt: f64| {
        let p = TiltTorsion::new(tt.azimuth, tilt, tt.torsion).to_rotation(&home);
        checker
            .evaluate_home::<false>(p.matrix())
            .evaluation
            .violations
            .is_empty()
    };
    let step = 1f64.to_radians();
    let tolerance = 0.001f64.to_radians();
    let inside = valid(tt.tilt);
    // March until validity flips, then bisect between the last two samples.
    let (mut a, mut b) = (tt.tilt, tt.tilt);
    loop {
        let next = if inside { b + step } else { b - step };
        if inside && next > std::f64::consts::PI {
            return Some(std::f64::consts::PI - tt.tilt);
        }
        if !inside && next < 0.0 {
            if valid(0.0) {
                b = 0.0;
                break;
            }
            return None;
        }
        a = b;
        b = next;
        if valid(b) != inside {
            break;
        }
    }
    // a has the validity of `inside`, b the other.
    while (b - a).abs() > tolerance {
        let mid = 0.5 * (a + b);
        if valid(mid) == inside {
            a = mid;
        } else {
            b = mid;
        }
    }
    let boundary = if inside { a } else { b };
    Some(boundary - tt.tilt)
}

/// Simulates the gait on the body: every vertebra at every sample time ([`sample`]), and the
/// feasibility report ([`feasibility`]). Errors name the field of the input that is unusable.
///
/// ```
/// use vertebra::{swim::{swim, Body, Gait, SwimOptions}, Design, Limits};
/// let run = swim(&Design::default(), &Limits::default(), &Gait::default(), &Body::default(), &SwimOptions::default()).unwrap();
/// assert_eq!(run.samples.len(), 51);
/// assert_eq!(run.samples[0].len(), 10);
/// ```
pub fn swim(
    design: &Design,
    limits: &Limits,
    gait: &Gait,
    body: &Body,
    options: &SwimOptions,
) -> Result<SwimRun, VertebraError> {
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let gait = gait.validate().map_err(|e| e.within("gait"))?;
    let body = body.validate().map_err(|e| e.within("body"))?;
    let options = options.validate().map_err(|e| e.within("options"))?;
    let checker = PoseChecker::new(design, &limits);
    let times: Vec<f64> = options.times().collect();
    let samples: Vec<Vec<VertebraSample>> = times
        .iter()
        .map(|&t| {
            (0..body.vertebrae)
                .map(|k| sample(&checker, gait.bend(body.joint_position(k), t)))
                .collect()
        })
        .collect();
    let report = feasibility(&checker, &gait, &body, &options, &times, &samples);
    Ok(SwimRun {
        times,
        samples,
        report,
    })
}
