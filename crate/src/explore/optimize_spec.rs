//! The inputs and results of [`super::optimize`] (issue 14 item 4): the bounds, the goal and
//! the search's limits, each measured point, the history and the optimum.

use super::metrics::{DesignMetrics, Metric};
use super::param::Param;
use super::sweep::Gap;
use crate::design::DesignSpec;
use crate::error::{finite, VertebraError};
use crate::limits::Limits;

/// The range one parameter may take.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct ParamBound {
    /// The parameter (its name, `Param::ALL`).
    #[cfg_attr(feature = "ts", tsify(type = "string"))]
    pub param: Param,
    /// Its least value.
    pub min: f64,
    /// Its largest value, above `min`.
    pub max: f64,
}

/// What to optimise and how long to search (see the module's method).
///
/// ```
/// use vertebra::explore::{Metric, OptimizeSpec, Param, ParamBound};
/// let s = OptimizeSpec::new(vec![ParamBound { param: Param::ConeLimit, min: 0.5, max: 1.0 }], Metric::Volume);
/// assert_eq!((s.starts, s.max_evaluations), (5, 100));
/// assert!(s.validate().is_ok());
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct OptimizeSpec {
    /// The parameters searched, 1 to 8, each at most once.
    pub bounds: Vec<ParamBound>,
    /// The metric maximised.
    pub goal: Metric,
    /// Start values per parameter, 1 to 101 [default 5].
    #[cfg_attr(feature = "serde", serde(default = "default_starts"))]
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub starts: usize,
    /// The most designs measured, start points included, 1 to 10 000 [default 100].
    #[cfg_attr(feature = "serde", serde(default = "default_max_evaluations"))]
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_evaluations: usize,
    /// The smallest step, as a fraction of each parameter's range, in [1e-6, 0.5]
    /// [default 1e-3].
    #[cfg_attr(feature = "serde", serde(default = "default_tolerance"))]
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub tolerance: f64,
}

fn default_starts() -> usize {
    5
}
fn default_max_evaluations() -> usize {
    100
}
fn default_tolerance() -> f64 {
    1e-3
}

impl OptimizeSpec {
    /// `bounds` and `goal` with the defaults.
    pub fn new(bounds: Vec<ParamBound>, goal: Metric) -> Self {
        OptimizeSpec {
            bounds,
            goal,
            starts: default_starts(),
            max_evaluations: default_max_evaluations(),
            tolerance: default_tolerance(),
        }
    }

    /// Rejects a spec that cannot be searched, naming the field (`bounds`, `bounds[i].min`,
    /// `bounds[i].max`, `bounds[i].param` for a repeat, `starts`, `maxEvaluations`,
    /// `tolerance`).
    pub fn validate(&self) -> Result<(), VertebraError> {
        let range = crate::error::in_range;
        let n = self.bounds.len();
        range(
            "bounds",
            (1..=8).contains(&n),
            "1 to 8 parameters",
            n as f64,
        )?;
        for (i, b) in self.bounds.iter().enumerate() {
            finite(&format!("bounds[{i}].min"), b.min)?;
            finite(&format!("bounds[{i}].max"), b.max)?;
            range(
                &format!("bounds[{i}].max"),
                b.max > b.min && (b.max - b.min).is_finite(),
                "above min, within a finite distance",
                b.max,
            )?;
            if self.bounds[..i].iter().any(|o| o.param == b.param) {
                return Err(VertebraError::Inconsistent {
                    field: format!("bounds[{i}].param"),
                    reason: format!("{} is bounded twice", b.param),
                });
            }
        }
        range(
            "starts",
            (1..=101).contains(&self.starts),
            "from 1 to 101",
            self.starts as f64,
        )?;
        range(
            "maxEvaluations",
            (1..=10_000).contains(&self.max_evaluations),
            "from 1 to 10000",
            self.max_evaluations as f64,
        )?;
        let t = finite("tolerance", self.tolerance)?;
        range("tolerance", (1e-6..=0.5).contains(&t), "in [1e-6, 0.5]", t)?;
        let first = 1 + n * self.starts;
        if first > self.max_evaluations {
            return Err(VertebraError::Inconsistent {
                field: "starts".into(),
                reason: format!(
                    "the {first} start points (1 + {n} parameters × {} starts) need \
                     maxEvaluations ≥ {first}, got {}",
                    self.starts, self.max_evaluations
                ),
            });
        }
        Ok(())
    }
}

/// One measured point of the search.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Evaluated {
    /// The parameters' values, in the order of the bounds.
    pub values: Vec<f64>,
    /// The goal's value; `None` for a design that cannot be built or an undefined goal.
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub metric: Option<f64>,
    /// Why the design could not be built.
    #[cfg_attr(feature = "ts", tsify(type = "Gap | null"))]
    pub gap: Option<Gap>,
}

/// Where the search is after one iteration (or after the start points, iteration 0).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct OptimizeStep {
    /// 0 for the start points.
    pub iteration: usize,
    /// The best values so far.
    pub values: Vec<f64>,
    /// Their goal value.
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub metric: Option<f64>,
    /// The poll step h in the unit box.
    pub step: f64,
    /// Designs measured so far.
    pub evaluations: usize,
}

/// The result of [`super::optimize`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Optimum {
    /// The metric maximised.
    pub goal: Metric,
    /// The bounds searched.
    pub bounds: Vec<ParamBound>,
    /// The best values found, in the order of the bounds.
    pub values: Vec<f64>,
    /// The goal's value there (`None` when no design in the search could be measured).
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub metric: Option<f64>,
    /// The best design.
    #[cfg_attr(feature = "ts", tsify(type = "DesignSpec | null"))]
    pub design: Option<DesignSpec>,
    /// Its limits.
    #[cfg_attr(feature = "ts", tsify(type = "Limits | null"))]
    pub limits: Option<Limits>,
    /// Its measures.
    #[cfg_attr(feature = "ts", tsify(type = "DesignMetrics | null"))]
    pub metrics: Option<DesignMetrics>,
    /// The start points, in order: the base, then each parameter's sweep.
    pub start_points: Vec<Evaluated>,
    /// After the starts and after every iteration.
    pub history: Vec<OptimizeStep>,
    /// Distinct designs measured.
    pub evaluations: usize,
    /// Compass iterations run.
    pub iterations: usize,
    /// `tolerance` (the step fell below it) or `maxEvaluations`.
    pub stopped_by: &'static str,
    /// How it was found, in words.
    pub method: String,
}
