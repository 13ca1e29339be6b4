//! Swimming the eel: ten vertebrae driven by an anguilliform gait, every vertebra checked
//! against its workspace (the paper's "Biomimetic robotics" section and its design envelope:
//! ±30° yaw, ±15° pitch, ±4° roll per vertebra).

mod body;
mod frame;
mod gait;
mod report;

pub use body::{angular_velocity_of, body_poses, orientation_of, Body, SegmentPose};
pub use frame::{eel_frame, VertebraFrame};
pub use gait::{Bend, Gait, SwimDirection};
pub(crate) use report::envelope_grid;
pub use report::{feasibility, EnvelopeFailure, EnvelopeReport, FeasibilityReport, VertebraReport};

use crate::budget::{check_max_work, culprit, in_table, Range, WorkEstimate, DEFAULT_MAX_WORK};
use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::error::VertebraError;
use crate::jacobian::joint_velocities;
use crate::limits::Limits;
use crate::orientation::{Rotation, TiltTorsion};
use crate::violations::Violations;

/// How long and how finely to sample the gait.
///
/// ```
/// let o = vertebra::swim::SwimOptions::default();
/// assert_eq!((o.duration, o.rate), (1.0, 50.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct SwimOptions {
    /// Seconds simulated, from t = 0, in (0, ∞); at most 10⁶ samples (duration × rate) (the
    /// wasm binding: and 200 000 vertebra samples, × vertebrae, per call).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub duration: f64,
    /// Samples per second, in (0, ∞).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub rate: f64,
    /// The work budget ([`crate::budget`]): the job is refused when its estimate
    /// ([`SwimOptions::estimate`]) is over it; in [1, 1e12].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_work: f64,
}

impl Default for SwimOptions {
    fn default() -> Self {
        SwimOptions {
            duration: 1.0,
            rate: 50.0,
            max_work: DEFAULT_MAX_WORK,
        }
    }
}

impl SwimOptions {
    /// The ranges [`SwimOptions::validate`] enforces field by field (then at most 10⁶ samples
    /// in all).
    pub const RANGES: &'static [Range] = &[
        Range {
            field: "duration",
            lo: 0.0,
            hi: f64::INFINITY,
            lo_open: true,
            angle: false,
            zero_ok: false,
            text: "positive",
        },
        Range {
            field: "rate",
            lo: 0.0,
            hi: f64::INFINITY,
            lo_open: true,
            angle: false,
            zero_ok: false,
            text: "positive",
        },
    ];

    /// Rejects unusable options (and more than a million samples), naming the field; the
    /// sample count names `duration` or `rate`, whichever is further above its default.
    ///
    /// ```
    /// use vertebra::swim::SwimOptions;
    /// let o = SwimOptions { rate: -1.0, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "rate");
    /// let o = SwimOptions { duration: 1e6, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "duration");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        in_table(Self::RANGES, "duration", self.duration)?;
        in_table(Self::RANGES, "rate", self.rate)?;
        check_max_work("maxWork", self.max_work)?;
        // Counted in f64: on wasm32 a usize cast of a huge product would saturate.
        let count = |o: &SwimOptions| (o.duration * o.rate).floor() + 1.0;
        let n = count(&self);
        if n > 1e6 {
            let d = SwimOptions::default();
            let field = culprit(
                n,
                &[
                    (
                        "duration",
                        count(&SwimOptions {
                            duration: d.duration,
                            ..self
                        }),
                    ),
                    (
                        "rate",
                        count(&SwimOptions {
                            rate: d.rate,
                            ..self
                        }),
                    ),
                ],
            );
            let field = if field == "maxWork" { "rate" } else { field };
            return Err(VertebraError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "duration {} × rate {} gives {n} samples, at most 1e6 are allowed",
                    self.duration, self.rate
                ),
            });
        }
        Ok(self)
    }

    /// What [`swim`] costs with `gait` and `body` (an upper bound): per vertebra and sample
    /// one pose check, the Jacobians and the boundary distance's march (≤ 180 1° steps) and
    /// bisection (10), 14 output numbers; the report's amplitude search (15 bisection steps of
    /// ≤ 10⁴ instants per cycle) and the paper's envelope (455 poses).
    ///
    /// ```
    /// use vertebra::{budget::DEFAULT_MAX_WORK, swim::{Body, Gait, SwimOptions}};
    /// let e = SwimOptions::default().estimate(&Gait::default(), &Body::default());
    /// assert!(e.work() < DEFAULT_MAX_WORK / 100.0);
    /// ```
    pub fn estimate(&self, gait: &Gait, body: &Body) -> WorkEstimate {
        let samples = ((self.duration * self.rate).floor() + 1.0).max(1.0);
        let vertebrae = body.vertebrae as f64;
        let per_sample = WorkEstimate {
            pose_checks: 2.0 + 190.0,
            output_values: 14.0,
            memory_bytes: std::mem::size_of::<VertebraSample>() as f64 + 8.0 / vertebrae,
        };
        let period = if gait.frequency > 0.0 {
            1.0 / gait.frequency
        } else {
            0.0
        };
        let cycle = (period * self.rate).ceil().clamp(1.0, 1e4);
        let report = WorkEstimate {
            pose_checks: 15.0 * cycle * vertebrae + 455.0,
            output_values: 30.0 * vertebrae,
            memory_bytes: 0.0,
        };
        per_sample.times(samples * vertebrae).plus(report)
    }

    /// Refuses a swim whose [`SwimOptions::estimate`] is over `max_work` or the memory
    /// ceiling, naming `duration` or `rate` (whichever raises the cost most) or `maxWork`.
    ///
    /// ```
    /// use vertebra::swim::{Body, Gait, SwimOptions};
    /// let o = SwimOptions { duration: 99999.9, rate: 10.0, ..Default::default() };
    /// let e = o.check_budget(&Gait::default(), &Body::default()).unwrap_err();
    /// assert_eq!(e.field(), "duration");
    /// ```
    pub fn check_budget(&self, gait: &Gait, body: &Body) -> Result<(), VertebraError> {
        let e = self.estimate(gait, body);
        let d = SwimOptions::default();
        let work = |o: SwimOptions| o.estimate(gait, body).work();
        let field = culprit(
            e.work(),
            &[
                (
                    "duration",
                    work(SwimOptions {
                        duration: d.duration,
                        ..*self
                    }),
                ),
                (
                    "rate",
                    work(SwimOptions {
                        rate: d.rate,
                        ..*self
                    }),
                ),
            ],
        );
        e.check(self.max_work, field)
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
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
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
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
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
    let run = swim_until(design, limits, gait, body, options, &mut || false)?;
    Ok(run.expect("never stopped"))
}

/// [`swim`], asking `stop` before each sample time: `Ok(None)` when it says so (a CLI's
/// Ctrl-C).
///
/// ```
/// use vertebra::{swim::{swim_until, Body, Gait, SwimOptions}, Design, Limits};
/// let (d, l, g, b, o) = (Design::default(), Limits::default(), Gait::default(), Body::default(), SwimOptions::default());
/// assert!(swim_until(&d, &l, &g, &b, &o, &mut || true).unwrap().is_none());
/// ```
pub fn swim_until(
    design: &Design,
    limits: &Limits,
    gait: &Gait,
    body: &Body,
    options: &SwimOptions,
    stop: &mut dyn FnMut() -> bool,
) -> Result<Option<SwimRun>, VertebraError> {
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let gait = gait.validate().map_err(|e| e.within("gait"))?;
    let body = body.validate().map_err(|e| e.within("body"))?;
    let options = options.validate().map_err(|e| e.within("options"))?;
    options
        .check_budget(&gait, &body)
        .map_err(|e| e.within("options"))?;
    let checker = PoseChecker::new(design, &limits);
    let times: Vec<f64> = options.times().collect();
    let mut samples: Vec<Vec<VertebraSample>> = Vec::with_capacity(times.len());
    for &t in &times {
        if stop() {
            return Ok(None);
        }
        samples.push(
            (0..body.vertebrae)
                .map(|k| sample(&checker, gait.bend(body.joint_position(k), t)))
                .collect(),
        );
    }
    let report = feasibility(&checker, &gait, &body, &options, &times, &samples);
    Ok(Some(SwimRun {
        times,
        samples,
        report,
    }))
}
