//! The feasibility report of a swim: which vertebrae leave their workspace, when and by how
//! much; the largest tail amplitude the design allows; and whether the paper's design envelope
//! (±30° yaw, ±15° pitch, ±4° roll) fits in the workspace.

use super::{orientation_of, Bend, Body, Gait, SwimOptions, VertebraSample};
use crate::constraints::PoseChecker;
use crate::violations::{Constraint, Violations};

/// One vertebra over the whole swim.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct VertebraReport {
    /// 0 for the vertebra next to the head.
    pub index: usize,
    /// Arc length from the snout, body lengths.
    pub position: f64,
    /// True when some sample is invalid.
    pub leaves_workspace: bool,
    /// Time intervals [start, end] (seconds, sample times) during which it is invalid.
    #[cfg_attr(feature = "ts", tsify(type = "[number, number][]"))]
    pub invalid_intervals: Vec<[f64; 2]>,
    /// Fraction of the samples that are invalid.
    pub invalid_fraction: f64,
    /// The smallest signed distance to the boundary (radians; negative: how far out it went).
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub worst_distance: Option<f64>,
    /// Every constraint broken at some sample.
    #[cfg_attr(feature = "ts", tsify(type = "ConstraintName[]"))]
    pub broken: Violations,
    /// Range [min, max] of θ1, θ2, θ3 over the samples where the legs reach.
    #[cfg_attr(
        feature = "ts",
        tsify(type = "[[number, number], [number, number], [number, number]] | null")
    )]
    pub joint_ranges: Option<[[f64; 2]; 3]>,
}

/// A pose of the envelope's grid that is invalid: the bend and what it breaks.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct EnvelopeFailure {
    /// Eel yaw, pitch, roll of the pose, radians.
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub bend: [f64; 3],
    /// What it breaks.
    #[cfg_attr(feature = "ts", tsify(type = "ConstraintName[]"))]
    pub violations: Violations,
}

/// Whether the paper's per-vertebra design envelope fits inside the workspace, checked on a
/// grid over the box (13 × 7 × 5 = 455 poses including its corners).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct EnvelopeReport {
    /// Half-widths of the box: eel yaw, pitch, roll, radians (30°, 15°, 4°).
    #[cfg_attr(feature = "ts", tsify(type = "Vec3"))]
    pub half_widths: [f64; 3],
    /// True when every grid pose is valid.
    pub fits: bool,
    /// Fraction of the grid poses that are valid.
    pub valid_fraction: f64,
    /// The first invalid grid pose (eel yaw, pitch, roll) and what it breaks.
    #[cfg_attr(feature = "ts", tsify(type = "EnvelopeFailure | null"))]
    pub first_invalid: Option<EnvelopeFailure>,
    /// The largest fraction s ∈ [0, 1] of the envelope that fits (to 1e-4): every pose of the
    /// same grid over the box scaled by s is valid. 1 when it fits, 0 when home is invalid.
    pub scale: f64,
    /// The binding constraint: the first invalid grid pose of the box scaled just past
    /// `scale` (by 1e-4) and what it breaks; `None` when the whole envelope fits.
    #[cfg_attr(feature = "ts", tsify(type = "EnvelopeFailure | null"))]
    pub binding: Option<EnvelopeFailure>,
    /// The eel yaw allowed on each side with pitch = roll = 0, [negative side, positive side]
    /// (radians, to 0.01°, searched to ±π/2 in 0.1° steps from 0): where the knee clearance
    /// caps one side, the two differ.
    #[cfg_attr(feature = "ts", tsify(type = "[number, number]"))]
    pub yaw_range: [f64; 2],
    /// What stops the eel yaw on each side (the first broken constraint just beyond), `None`
    /// when the side reaches ±π/2.
    #[cfg_attr(
        feature = "ts",
        tsify(type = "[ConstraintName | null, ConstraintName | null]")
    )]
    pub yaw_bound_by: [Option<Constraint>; 2],
}

/// The feasibility of a gait on a design.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct FeasibilityReport {
    /// True when no vertebra leaves its workspace.
    pub feasible: bool,
    /// Per vertebra, head first.
    pub vertebrae: Vec<VertebraReport>,
    /// The largest tail amplitude (radians, to 0.01°, at most π/2) for which this gait, all
    /// else equal, keeps every vertebra valid over one cycle; `None` when even a zero amplitude
    /// is infeasible (a dive pitch outside the workspace, say).
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub max_tail_amplitude: Option<f64>,
    /// The paper's ±30°/±15°/±4° envelope.
    pub paper_envelope: EnvelopeReport,
}

fn valid(checker: &PoseChecker, bend: &Bend) -> bool {
    let r = orientation_of(bend, &checker.design().home_rotation());
    checker
        .evaluate_home::<false>(r.matrix())
        .evaluation
        .violations
        .is_empty()
}

fn vertebra_report(
    k: usize,
    body: &Body,
    times: &[f64],
    column: &[&VertebraSample],
) -> VertebraReport {
    let mut intervals: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    let mut broken = Violations::EMPTY;
    let mut ranges: Option<[[f64; 2]; 3]> = None;
    for (t, s) in times.iter().zip(column) {
        if !s.valid {
            broken = s.violations.iter().fold(broken, Violations::with);
            match (open, intervals.last_mut()) {
                (true, Some(last)) => last[1] = *t,
                _ => intervals.push([*t, *t]),
            }
        }
        open = !s.valid;
        if let Some(theta) = s.theta {
            let r = ranges.get_or_insert([[f64::INFINITY, f64::NEG_INFINITY]; 3]);
            for j in 0..3 {
                r[j] = [r[j][0].min(theta[j]), r[j][1].max(theta[j])];
            }
        }
    }
    let invalid = column.iter().filter(|s| !s.valid).count();
    VertebraReport {
        index: k,
        position: body.joint_position(k),
        leaves_workspace: invalid > 0,
        invalid_intervals: intervals,
        invalid_fraction: invalid as f64 / column.len().max(1) as f64,
        worst_distance: column
            .iter()
            .filter_map(|s| s.boundary_distance)
            .reduce(f64::min),
        broken,
        joint_ranges: ranges,
    }
}

fn feasible_over_a_cycle(checker: &PoseChecker, gait: &Gait, body: &Body, rate: f64) -> bool {
    let period = if gait.frequency > 0.0 {
        1.0 / gait.frequency
    } else {
        0.0
    };
    // At most 10 000 instants per cycle, whatever the frequency.
    let steps = (period * rate).ceil().clamp(1.0, 1e4) as usize;
    (0..steps).all(|i| {
        let t = i as f64 * period / steps as f64;
        (0..body.vertebrae).all(|k| valid(checker, &gait.bend(body.joint_position(k), t)))
    })
}

/// The largest feasible tail amplitude by bisection (assuming feasibility shrinks as the
/// amplitude grows, which holds for a workspace that is star-shaped about home).
fn max_tail_amplitude(checker: &PoseChecker, gait: &Gait, body: &Body, rate: f64) -> Option<f64> {
    let with = |a: f64| Gait {
        tail_amplitude: a,
        ..*gait
    };
    let ok = |a: f64| feasible_over_a_cycle(checker, &with(a), body, rate);
    let (mut lo, mut hi) = (0.0, std::f64::consts::FRAC_PI_2);
    if !ok(lo) {
        return None;
    }
    if ok(hi) {
        return Some(hi);
    }
    while hi - lo > 0.01f64.to_radians() {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The first invalid pose of the 13 × 7 × 5 grid over the box of `half_widths`, and the
/// count of valid poses.
fn scan_box(
    checker: &PoseChecker,
    half_widths: [f64; 3],
    stop: bool,
) -> (usize, Option<EnvelopeFailure>) {
    let home = checker.design().home_rotation();
    let mut good = 0;
    let mut first_invalid = None;
    for bend in envelope_grid(half_widths) {
        let (_, v) = checker.inverse_home(&orientation_of(&bend, &home));
        if v.is_empty() {
            good += 1;
        } else if first_invalid.is_none() {
            first_invalid = Some(EnvelopeFailure {
                bend: [bend.yaw, bend.pitch, bend.roll],
                violations: v,
            });
            if stop {
                return (good, first_invalid);
            }
        }
    }
    (good, first_invalid)
}

/// The 13 × 7 × 5 grid of bends (yaw, then pitch, then roll, each from −half-width to
/// +half-width, rates 0) over the box of `half_widths`: the envelope both the swim report and
/// the exploration's margin check.
pub(crate) fn envelope_grid(half_widths: [f64; 3]) -> impl Iterator<Item = Bend> {
    const COUNTS: [usize; 3] = [13, 7, 5];
    let axis =
        move |j: usize, i: usize| half_widths[j] * (2.0 * i as f64 / (COUNTS[j] - 1) as f64 - 1.0);
    (0..COUNTS[0]).flat_map(move |a| {
        (0..COUNTS[1]).flat_map(move |b| {
            (0..COUNTS[2]).map(move |c| Bend {
                yaw: axis(0, a),
                pitch: axis(1, b),
                roll: axis(2, c),
                yaw_rate: 0.0,
                pitch_rate: 0.0,
                roll_rate: 0.0,
            })
        })
    })
}

fn bend_of(yaw: f64) -> Bend {
    Bend {
        yaw,
        pitch: 0.0,
        roll: 0.0,
        yaw_rate: 0.0,
        pitch_rate: 0.0,
        roll_rate: 0.0,
    }
}

/// How far the eel yaw goes on the side `sign` (±1) with pitch = roll = 0: 0.1° steps from 0
/// to π/2, then bisection to 0.01°; and the constraint that stops it.
fn yaw_extent(checker: &PoseChecker, sign: f64) -> (f64, Option<Constraint>) {
    let home = checker.design().home_rotation();
    let check = |yaw: f64| {
        let (_, v) = checker.inverse_home(&orientation_of(&bend_of(sign * yaw), &home));
        v
    };
    if !check(0.0).is_empty() {
        return (0.0, check(0.0).first());
    }
    let step = 0.1f64.to_radians();
    let limit = std::f64::consts::FRAC_PI_2;
    let mut lo = 0.0;
    while lo < limit {
        let hi = (lo + step).min(limit);
        if check(hi).is_empty() {
            lo = hi;
            continue;
        }
        let mut hi = hi;
        while hi - lo > 0.01f64.to_radians() {
            let mid = 0.5 * (lo + hi);
            if check(mid).is_empty() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (sign * lo, check(hi).first());
    }
    (sign * limit, None)
}

/// The paper's envelope, ±30° eel yaw, ±15° pitch, ±4° roll, on a 13 × 7 × 5 grid: whether it
/// fits, the largest fraction of it that does (bisection on the scale), what binds, and the
/// eel yaw allowed on each side.
fn paper_envelope(checker: &PoseChecker) -> EnvelopeReport {
    let half_widths = [30f64, 15.0, 4.0].map(f64::to_radians);
    let (good, first_invalid) = scan_box(checker, half_widths, false);
    let total = 13 * 7 * 5;
    let scaled = |s: f64| scan_box(checker, half_widths.map(|h| h * s), true).1;
    let (scale, binding) = if first_invalid.is_none() {
        (1.0, None)
    } else if scaled(0.0).is_some() {
        (0.0, scaled(0.0))
    } else {
        let (mut lo, mut hi) = (0.0, 1.0);
        while hi - lo > 1e-4 {
            let mid = 0.5 * (lo + hi);
            if scaled(mid).is_none() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (lo, scaled(hi))
    };
    let (neg, pos) = (yaw_extent(checker, -1.0), yaw_extent(checker, 1.0));
    EnvelopeReport {
        half_widths,
        fits: good == total,
        valid_fraction: good as f64 / total as f64,
        first_invalid,
        scale,
        binding,
        yaw_range: [neg.0, pos.0],
        yaw_bound_by: [neg.1, pos.1],
    }
}

/// The report of a simulated swim (`samples[i][k]` is vertebra k at `times[i]`).
///
/// ```
/// use vertebra::{swim::{swim, Body, Gait, SwimOptions}, Design, Limits};
/// let run = swim(&Design::default(), &Limits::default(), &Gait::default(), &Body::default(), &SwimOptions::default()).unwrap();
/// let r = &run.report;
/// assert_eq!(r.vertebrae.len(), 10);
/// assert_eq!(r.feasible, r.vertebrae.iter().all(|v| !v.leaves_workspace));
/// assert!(r.max_tail_amplitude.unwrap() > 0.0);
/// ```
pub fn feasibility(
    checker: &PoseChecker,
    gait: &Gait,
    body: &Body,
    options: &SwimOptions,
    times: &[f64],
    samples: &[Vec<VertebraSample>],
) -> FeasibilityReport {
    let vertebrae: Vec<VertebraReport> = (0..body.vertebrae)
        .map(|k| {
            let column: Vec<&VertebraSample> = samples.iter().map(|row| &row[k]).collect();
            vertebra_report(k, body, times, &column)
        })
        .collect();
    FeasibilityReport {
        feasible: vertebrae.iter().all(|v| !v.leaves_workspace),
        vertebrae,
        max_tail_amplitude: max_tail_amplitude(checker, gait, body, options.rate),
        paper_envelope: paper_envelope(checker),
    }
}
