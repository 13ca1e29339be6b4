//! What one design with its limits is worth (issue 14 item 2): the measures of its workspace
//! (the paper's last section, Figs. 18–21), its dexterity (the "Condition number and
//! isotropic configurations" section) and its room for the swimming envelope.

use super::envelope::{envelope_margin, EnvelopeMargin};
use super::sample::measure;
use super::ExploreOptions;
use crate::design::Design;
use crate::error::VertebraError;
use crate::limits::Limits;
use crate::workspace::{compute_workspace, Workspace, WorkspaceOptions};
use crate::{Constraint, PoseChecker};

/// The share of the boundary one constraint bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct BoundShare {
    /// The constraint that stops the rays (`None`: rays reaching tilt = π valid).
    #[cfg_attr(feature = "ts", tsify(type = "Constraint | null"))]
    pub constraint: Option<Constraint>,
    /// The fraction of every slice's boundary points it stops, in (0, 1].
    pub share: f64,
}

/// The measures of one design and its limits at given options (issue 14 item 2; the
/// workspace of the paper's Figs. 18–21). Angles in radians; volumes in rad³ and deg³ of the
/// (tilt cos azimuth, tilt sin azimuth, torsion) space of Fig. 18. docs/design.md,
/// "Exploring designs", defines each.
///
/// ```
/// use vertebra::explore::{design_metrics, ExploreOptions};
/// use vertebra::{Design, Limits};
/// let m = design_metrics(&Design::default(), &Limits::default(), &ExploreOptions::coarse()).unwrap();
/// let [lo, hi] = m.torsion_range.unwrap();
/// assert!((m.torsion_span - (hi - lo)).abs() < 1e-15);
/// assert!(m.so3_fraction > 0.0 && m.so3_fraction < 1.0);
/// assert!(m.min_dexterity.unwrap() <= m.mean_dexterity.unwrap());
/// assert!((m.bound_by.iter().map(|b| b.share).sum::<f64>() - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct DesignMetrics {
    /// [min, max] torsion of the slices ([`Workspace::torsion_range`]).
    #[cfg_attr(feature = "ts", tsify(type = "[number, number] | null"))]
    pub torsion_range: Option<[f64; 2]>,
    /// max − min torsion, 0 without slices.
    pub torsion_span: f64,
    /// The volume of the solid between the extreme slices (trapezoid rule in torsion over
    /// the slices' polygon areas), rad³.
    pub volume: f64,
    /// The same in deg³.
    pub volume_deg3: f64,
    /// The fraction of SO(3) it covers by the Haar measure, sin(tilt)/tilt dx dy dψ / (8π²).
    pub so3_fraction: f64,
    /// [min, max] of θ1, θ2, θ3 ([`Workspace::joint_ranges`]).
    #[cfg_attr(
        feature = "ts",
        tsify(type = "[[number, number], [number, number], [number, number]] | null")
    )]
    pub joint_ranges: Option<[[f64; 2]; 3]>,
    /// The same relative to home ([`Workspace::joint_ranges_from_home`]).
    #[cfg_attr(
        feature = "ts",
        tsify(type = "[[number, number], [number, number], [number, number]] | null")
    )]
    pub joint_ranges_from_home: Option<[[f64; 2]; 3]>,
    /// The weighted mean of 1/κ(J⁻¹) over the interior samples (1: isotropic).
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub mean_dexterity: Option<f64>,
    /// The least 1/κ(J⁻¹) over the samples, boundary points and centres.
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub min_dexterity: Option<f64>,
    /// The least |det A| over the same points.
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub min_abs_det_a: Option<f64>,
    /// The share of the boundary each constraint bounds, largest first.
    pub bound_by: Vec<BoundShare>,
    /// The margin to the paper's ±30° / ±15° / ±4° swimming envelope.
    pub envelope: EnvelopeMargin,
    /// Slices computed.
    pub slices: usize,
    /// Interior samples evaluated.
    pub samples: usize,
    /// Interior samples that were not valid poses (slices not star-shaped from their centre).
    pub invalid_samples: usize,
    /// True when every slice is star-shaped from its centre.
    pub star_shaped: bool,
}

/// A measure to maximise ([`super::optimize`]) or to plot ([`super::sweep`]).
///
/// ```
/// use vertebra::explore::Metric;
/// assert_eq!(serde_json::to_string(&Metric::EnvelopeMargin).unwrap(), "\"envelopeMargin\"");
/// assert_eq!("volume".parse::<Metric>().unwrap(), Metric::Volume);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub enum Metric {
    /// [`DesignMetrics::torsion_span`].
    TorsionRange,
    /// [`DesignMetrics::volume`].
    Volume,
    /// [`DesignMetrics::so3_fraction`].
    So3Fraction,
    /// [`DesignMetrics::mean_dexterity`].
    MeanDexterity,
    /// [`DesignMetrics::min_dexterity`].
    MinDexterity,
    /// [`DesignMetrics::min_abs_det_a`].
    MinAbsDetA,
    /// [`EnvelopeMargin::margin`].
    EnvelopeMargin,
}

impl Metric {
    /// Every metric.
    pub const ALL: [Metric; 7] = [
        Metric::TorsionRange,
        Metric::Volume,
        Metric::So3Fraction,
        Metric::MeanDexterity,
        Metric::MinDexterity,
        Metric::MinAbsDetA,
        Metric::EnvelopeMargin,
    ];

    /// The name in JSON and on the CLI.
    pub const fn name(self) -> &'static str {
        match self {
            Metric::TorsionRange => "torsionRange",
            Metric::Volume => "volume",
            Metric::So3Fraction => "so3Fraction",
            Metric::MeanDexterity => "meanDexterity",
            Metric::MinDexterity => "minDexterity",
            Metric::MinAbsDetA => "minAbsDetA",
            Metric::EnvelopeMargin => "envelopeMargin",
        }
    }

    /// The metric's value; `None` when it is undefined (no valid sample).
    ///
    /// ```
    /// use vertebra::explore::{design_metrics, ExploreOptions, Metric};
    /// use vertebra::{Design, Limits};
    /// let m = design_metrics(&Design::default(), &Limits::default(), &ExploreOptions::coarse()).unwrap();
    /// assert_eq!(Metric::Volume.value(&m), Some(m.volume));
    /// ```
    pub fn value(self, m: &DesignMetrics) -> Option<f64> {
        match self {
            Metric::TorsionRange => Some(m.torsion_span),
            Metric::Volume => Some(m.volume),
            Metric::So3Fraction => Some(m.so3_fraction),
            Metric::MeanDexterity => m.mean_dexterity,
            Metric::MinDexterity => m.min_dexterity,
            Metric::MinAbsDetA => m.min_abs_det_a,
            Metric::EnvelopeMargin => Some(m.envelope.margin),
        }
    }
}

impl std::str::FromStr for Metric {
    type Err = VertebraError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Metric::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| VertebraError::Unknown {
                field: "goal".into(),
                got: s.chars().take(64).collect(),
                expected: Metric::ALL.map(Metric::name).join(", "),
            })
    }
}

/// The shares of each stopping constraint over every boundary point, largest first (ties in
/// check order, `None` last).
fn bound_shares(w: &Workspace) -> Vec<BoundShare> {
    let mut counts = [0usize; 14];
    let mut total = 0usize;
    for p in w.slices.iter().flat_map(|s| &s.boundary) {
        counts[p.bound_by.map_or(13, |c| c.code() as usize)] += 1;
        total += 1;
    }
    let mut shares: Vec<(usize, usize)> = (0..14)
        .filter(|&i| counts[i] > 0)
        .map(|i| (i, counts[i]))
        .collect();
    shares.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    shares
        .into_iter()
        .map(|(i, n)| BoundShare {
            constraint: Constraint::ALL.get(i).copied(),
            share: n as f64 / total as f64,
        })
        .collect()
}

/// The metrics of a workspace already computed for `design` and `limits` (what a page that
/// shows the workspace measures without recomputing it). Errors name `limits.<field>` or
/// `radialSamples`.
///
/// ```
/// use vertebra::explore::{workspace_metrics, ExploreOptions};
/// use vertebra::workspace::compute_workspace;
/// use vertebra::{Design, Limits};
/// let (d, l, o) = (Design::default(), Limits::default(), ExploreOptions::coarse());
/// let w = compute_workspace(&d, &l, &o.workspace).unwrap();
/// let m = workspace_metrics(&d, &l, &w, o.radial_samples).unwrap();
/// assert_eq!(m.joint_ranges, w.joint_ranges);
/// assert_eq!(m.slices, w.slices.len());
/// ```
pub fn workspace_metrics(
    design: &Design,
    limits: &Limits,
    workspace: &Workspace,
    radial_samples: usize,
) -> Result<DesignMetrics, VertebraError> {
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    ExploreOptions {
        radial_samples,
        ..ExploreOptions::default()
    }
    .validate()?;
    let checker = PoseChecker::new(design, &limits);
    let m = measure(design, &checker, workspace, radial_samples);
    let deg = 180.0 / std::f64::consts::PI;
    Ok(DesignMetrics {
        torsion_range: workspace.torsion_range,
        torsion_span: workspace.torsion_range.map_or(0.0, |[lo, hi]| hi - lo),
        volume: m.volume,
        volume_deg3: m.volume * deg * deg * deg,
        so3_fraction: m.haar,
        joint_ranges: workspace.joint_ranges,
        joint_ranges_from_home: workspace.joint_ranges_from_home,
        mean_dexterity: m.mean_dexterity,
        min_dexterity: m.min_dexterity,
        min_abs_det_a: m.min_abs_det_a,
        bound_by: bound_shares(workspace),
        envelope: envelope_margin(&checker),
        slices: workspace.slices.len(),
        samples: m.samples,
        invalid_samples: m.invalid_samples,
        star_shaped: workspace.star_shaped,
    })
}

/// The workspace of `design` under `limits` at `options.workspace`, measured
/// ([`workspace_metrics`]); the budget of one design is checked first
/// ([`ExploreOptions::check_budget`]).
///
/// ```
/// use vertebra::explore::{design_metrics, ExploreOptions};
/// use vertebra::{Design, Limits, Preset};
/// let o = ExploreOptions::coarse();
/// let a = design_metrics(&Design::preset(Preset::ParallelActuators), &Limits::default(), &o).unwrap();
/// let b = design_metrics(&Design::preset(Preset::OrthogonalAxes), &Limits::default(), &o).unwrap();
/// assert!(a.volume > 0.0 && b.volume > 0.0 && a.volume != b.volume);
/// ```
pub fn design_metrics(
    design: &Design,
    limits: &Limits,
    options: &ExploreOptions,
) -> Result<DesignMetrics, VertebraError> {
    options.check_budget(1.0, "designs", 1.0)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    measure_one(design, &limits, &options.validate()?)
}

/// [`design_metrics`] without the checks (options and limits validated, budget checked).
pub(crate) fn measure_one(
    design: &Design,
    limits: &Limits,
    options: &ExploreOptions,
) -> Result<DesignMetrics, VertebraError> {
    let o = WorkspaceOptions {
        max_work: crate::budget::MAX_WORK_CEILING,
        ..options.workspace
    };
    let w = compute_workspace(design, limits, &o).map_err(|e| e.within("workspace"))?;
    workspace_metrics(design, limits, &w, options.radial_samples)
}
