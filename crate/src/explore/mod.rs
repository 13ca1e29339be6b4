//! Exploring designs (issue 14): the paper's three designs compared side by side (its
//! "Condition number and isotropic configurations" section, Figs. 5, 9, 11), one design or
//! limit parameter swept across a range, and a derivative-free search for the design that
//! maximises a goal, each design measured by its workspace (the paper's last section,
//! Figs. 18–21) in [`DesignMetrics`].
//!
//! - [`design_metrics`] / [`workspace_metrics`]: torsion range, volume (rad³ and deg³ in the
//!   (tilt cos azimuth, tilt sin azimuth, torsion) space, and as a fraction of SO(3) by the
//!   Haar measure), joint ranges, mean and minimum 1/κ(J⁻¹), minimum |det A|, the share of
//!   the boundary each constraint bounds, and the margin to the swimming envelope;
//! - [`compare`]: a row per named design;
//! - [`sweep`]: one [`Param`] across a range, invalid steps as gaps with their reason;
//! - [`optimize`]: a grid of start points then a compass search ([`OptimizeSpec`]).
//!
//! Every job checks its work budget first ([`ExploreOptions::check_budget`]) and evaluates
//! its designs on every core natively (rayon) with results identical to the single-threaded
//! run (`parallel: false`); on wasm32 it runs them in order. docs/design.md, "Exploring
//! designs", documents the measures.
//!
//! ```
//! use vertebra::explore::{compare, ExploreOptions, NamedDesign};
//! use vertebra::{Limits, Preset};
//! let o = ExploreOptions::coarse();
//! let c = compare(&NamedDesign::presets(), &Limits::default(), &o).unwrap();
//! assert_eq!(c.rows.len(), 3);
//! assert!(c.rows.iter().all(|r| r.metrics.volume_deg3 > 0.0));
//! ```

mod compare;
mod envelope;
mod metrics;
mod optimize;
mod optimize_spec;
mod param;
mod sample;
mod sweep;

pub use compare::{compare, compare_with, Comparison, ComparisonRow, NamedDesign, MAX_DESIGNS};
pub use envelope::{envelope_margin, EnvelopeMargin, ENVELOPE_HALF_WIDTHS, MAX_ENVELOPE_SCALE};
pub use metrics::{design_metrics, workspace_metrics, BoundShare, DesignMetrics, Metric};
pub use optimize::{optimize, optimize_with};
pub use optimize_spec::{Evaluated, OptimizeSpec, OptimizeStep, Optimum, ParamBound};
pub use param::{candidate, Param};
pub use sweep::{sweep, sweep_point, sweep_with, Gap, Sweep, SweepPoint, SweepSpec};

use crate::budget::{check_max_work, culprit, WorkEstimate, DEFAULT_MAX_WORK};
use crate::error::VertebraError;
use crate::workspace::WorkspaceOptions;

/// How each design of an exploration is measured, and the whole job's budget.
///
/// Defaults: the workspace at 90 rays per slice and 2° between slices with the star-shape
/// scan off (the other [`WorkspaceOptions`] at their defaults), 4 interior samples per ray,
/// every core, the default budget. `workspace.max_work` is not used: `max_work` bounds the
/// whole job.
///
/// ```
/// use vertebra::explore::ExploreOptions;
/// let o = ExploreOptions::default();
/// assert_eq!((o.workspace.rays, o.radial_samples), (90, 4));
/// assert!((o.workspace.torsion_step.to_degrees() - 2.0).abs() < 1e-12);
/// let bad = ExploreOptions { radial_samples: 0, ..o };
/// assert_eq!(bad.validate().unwrap_err().field(), "radialSamples");
/// // Read from JSON, a workspace's missing fields are the exploration's defaults.
/// let given: ExploreOptions = serde_json::from_str(r#"{"workspace": {"rays": 24}}"#).unwrap();
/// assert_eq!(given.workspace, vertebra::workspace::WorkspaceOptions { rays: 24, ..o.workspace });
/// let empty: ExploreOptions = serde_json::from_str(r#"{"workspace": {}}"#).unwrap();
/// assert_eq!(empty, o);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct ExploreOptions {
    /// The resolution of each design's workspace. Missing fields take the exploration's
    /// defaults (90 rays, 2°, the star-shape scan off, the rest [`WorkspaceOptions::default`]'s),
    /// whether the whole object or some of its fields are missing: `{rays: 24}` is 24 rays at
    /// 2°, as `vertebra compare --rays 24` is.
    #[cfg_attr(feature = "ts", tsify(optional))]
    #[cfg_attr(feature = "serde", serde(deserialize_with = "workspace_over_defaults"))]
    pub workspace: WorkspaceOptions,
    /// Interior samples per ray of each slice for the dexterity and det A measures, 1 to 64
    /// (docs/design.md, "Exploring designs").
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub radial_samples: usize,
    /// Evaluate the designs on every core (native only; the results do not depend on it).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub parallel: bool,
    /// The work budget of the whole job (every design), in [1, 1e12].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_work: f64,
}

impl Default for ExploreOptions {
    fn default() -> Self {
        ExploreOptions {
            workspace: WorkspaceOptions {
                rays: 90,
                torsion_step: 2f64.to_radians(),
                star_scan_step: 0.0,
                ..WorkspaceOptions::default()
            },
            radial_samples: 4,
            parallel: true,
            max_work: DEFAULT_MAX_WORK,
        }
    }
}

/// `ExploreOptions::workspace` as given, its missing fields from [`ExploreOptions::default`].
#[cfg(feature = "serde")]
fn workspace_over_defaults<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<WorkspaceOptions, D::Error> {
    #[derive(serde::Deserialize)]
    #[serde(rename_all = "camelCase", deny_unknown_fields)]
    struct Given {
        torsion_step: Option<f64>,
        rays: Option<usize>,
        tolerance: Option<f64>,
        star_scan_step: Option<f64>,
        star_scan_extent: Option<f64>,
        max_torsion: Option<f64>,
        max_work: Option<f64>,
    }
    let g = <Given as serde::Deserialize>::deserialize(d)?;
    let b = ExploreOptions::default().workspace;
    Ok(WorkspaceOptions {
        torsion_step: g.torsion_step.unwrap_or(b.torsion_step),
        rays: g.rays.unwrap_or(b.rays),
        tolerance: g.tolerance.unwrap_or(b.tolerance),
        star_scan_step: g.star_scan_step.unwrap_or(b.star_scan_step),
        star_scan_extent: g.star_scan_extent.unwrap_or(b.star_scan_extent),
        max_torsion: g.max_torsion.unwrap_or(b.max_torsion),
        max_work: g.max_work.unwrap_or(b.max_work),
    })
}

impl ExploreOptions {
    /// A quick resolution for previews and doc examples: 24 rays, 5° slices, 0.05°
    /// tolerance, 2 samples per ray.
    pub fn coarse() -> Self {
        let d = ExploreOptions::default();
        ExploreOptions {
            workspace: WorkspaceOptions {
                rays: 24,
                torsion_step: 5f64.to_radians(),
                tolerance: 0.05f64.to_radians(),
                ..d.workspace
            },
            radial_samples: 2,
            ..d
        }
    }

    /// Rejects options that cannot be used, naming the field (`workspace.<field>`,
    /// `radialSamples`, `maxWork`).
    pub fn validate(self) -> Result<Self, VertebraError> {
        let workspace = WorkspaceOptions {
            max_work: crate::budget::MAX_WORK_CEILING,
            ..self.workspace
        }
        .validate()
        .map_err(|e| e.within("workspace"))?;
        if !(1..=64).contains(&self.radial_samples) {
            return Err(VertebraError::OutOfRange {
                field: "radialSamples".into(),
                expected: "from 1 to 64",
                got: self.radial_samples as f64,
            });
        }
        check_max_work("maxWork", self.max_work)?;
        Ok(ExploreOptions { workspace, ..self })
    }

    /// What measuring one design costs, an upper bound: its workspace
    /// ([`WorkspaceOptions::estimate`]), then per boundary point of every possible slice one
    /// evaluation of the pose and the Jacobians for the point and each interior sample (two
    /// units each), and the envelope search ([`envelope_margin`]: at most 18 grids of 455
    /// poses).
    ///
    /// ```
    /// use vertebra::explore::ExploreOptions;
    /// let e = ExploreOptions::default().design_estimate();
    /// assert!(e.work() > 1e5 && e.work() < 1e7);
    /// ```
    pub fn design_estimate(&self) -> WorkEstimate {
        let w = &self.workspace;
        let points = w.rays as f64 * w.max_slices();
        let samples = WorkEstimate {
            pose_checks: 2.0 * points * (self.radial_samples as f64 + 1.0) + 18.0 * 455.0,
            output_values: 64.0,
            memory_bytes: 4096.0,
        };
        w.estimate().plus(samples)
    }

    /// Refuses a job of `designs` designs over the budget (`max_work`, the memory ceiling),
    /// naming the option whose reset lowers the estimate most: `workspace.rays`,
    /// `workspace.torsionStep`, `workspace.tolerance`, `workspace.starScanStep`,
    /// `radialSamples`, or `count_field` (the number of designs, compared with
    /// `count_default`), else `maxWork`.
    ///
    /// ```
    /// use vertebra::explore::ExploreOptions;
    /// let o = ExploreOptions::default();
    /// assert!(o.check_budget(3.0, "designs", 3.0).is_ok());
    /// assert_eq!(o.check_budget(1e5, "steps", 21.0).unwrap_err().field(), "steps");
    /// ```
    pub fn check_budget(
        &self,
        designs: f64,
        count_field: &'static str,
        count_default: f64,
    ) -> Result<(), VertebraError> {
        let o = self.validate()?;
        let e = o.design_estimate().times(designs);
        // The memory held at once: one workspace per thread, not per design.
        let held = WorkEstimate {
            memory_bytes: o.design_estimate().memory_bytes * threads(o.parallel) as f64,
            ..e
        };
        let d = ExploreOptions::default();
        let work = |x: ExploreOptions, n: f64| x.design_estimate().times(n).work();
        let ws = |w: WorkspaceOptions| ExploreOptions { workspace: w, ..o };
        let variants = [
            (
                "workspace.rays",
                work(
                    ws(WorkspaceOptions {
                        rays: d.workspace.rays,
                        ..o.workspace
                    }),
                    designs,
                ),
            ),
            (
                "workspace.torsionStep",
                work(
                    ws(WorkspaceOptions {
                        torsion_step: d.workspace.torsion_step,
                        ..o.workspace
                    }),
                    designs,
                ),
            ),
            (
                "workspace.tolerance",
                work(
                    ws(WorkspaceOptions {
                        tolerance: d.workspace.tolerance,
                        ..o.workspace
                    }),
                    designs,
                ),
            ),
            (
                "workspace.starScanStep",
                work(
                    ws(WorkspaceOptions {
                        star_scan_step: d.workspace.star_scan_step,
                        ..o.workspace
                    }),
                    designs,
                ),
            ),
            (
                "radialSamples",
                work(
                    ExploreOptions {
                        radial_samples: d.radial_samples,
                        ..o
                    },
                    designs,
                ),
            ),
            (count_field, work(o, count_default.min(designs))),
        ];
        held.check(o.max_work, culprit(e.work(), &variants))
    }
}

/// The worker threads a job uses (1 when not parallel, and on wasm32).
pub(crate) fn threads(parallel: bool) -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    if parallel {
        return rayon::current_num_threads().max(1);
    }
    let _ = parallel;
    1
}

/// `f` over `items` in order: on every core when `parallel` (native), else one after the
/// other. The results are the same either way (each item is computed alone).
pub(crate) fn map<T: Sync, R: Send>(
    items: &[T],
    parallel: bool,
    f: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    #[cfg(not(target_arch = "wasm32"))]
    if parallel && items.len() > 1 {
        use rayon::prelude::*;
        return items.par_iter().map(f).collect();
    }
    let _ = parallel;
    items.iter().map(f).collect()
}
