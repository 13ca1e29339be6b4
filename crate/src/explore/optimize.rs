//! The design that maximises a goal within bounds (issue 14 item 4): a derivative-free
//! search over the sweep machinery. The goals are the measures of [`DesignMetrics`] (the
//! workspace of the paper's last section, its dexterity, its room for the swimming envelope).
//!
//! Method (deterministic): the parameters are mapped to the unit box u ∈ [0, 1]^d by their
//! bounds. Start points: the base design (its values clamped into the bounds) and, for each
//! parameter, `starts` values evenly across its bounds with the others at the base's (a sweep
//! per parameter). From the best start a compass search (coordinate pattern search): poll
//! u ± h e_i for every parameter (clamped to the box), move to the best poll that strictly
//! improves, else halve h; h starts at half the start grid's spacing (¼ with one start) and
//! the search stops when h < `tolerance` or `max_evaluations` designs have been measured.
//! Each batch of polls runs on every core; ties go to the earlier point in poll order. A
//! design that cannot be built or whose goal is undefined counts as −∞. Moves are strict
//! improvements, so the result is at least as good as every start point.

use super::metrics::{DesignMetrics, Metric};
use super::param::Param;
use super::sweep::{step_point, Gap};
use super::{map, ExploreOptions};
use crate::design::{Design, DesignSpec};
use crate::error::{finite, VertebraError};
use crate::limits::Limits;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// The range one parameter may take.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ParamBound {
    /// The parameter.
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
/// assert_eq!((s.starts, s.max_evaluations), (5, 200));
/// assert!(s.validate().is_ok());
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct OptimizeSpec {
    /// The parameters searched, 1 to 8, each at most once.
    pub bounds: Vec<ParamBound>,
    /// The metric maximised.
    pub goal: Metric,
    /// Start values per parameter, 1 to 101 [default 5].
    #[serde(default = "default_starts")]
    pub starts: usize,
    /// The most designs measured, start points included, 1 to 10 000 [default 200].
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    /// The smallest step, as a fraction of each parameter's range, in [1e-6, 0.5]
    /// [default 1e-3].
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
}

fn default_starts() -> usize {
    5
}
fn default_max_evaluations() -> usize {
    200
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
        let range = |field: &str, ok: bool, expected: &'static str, got: f64| {
            if ok {
                Ok(())
            } else {
                Err(VertebraError::OutOfRange {
                    field: field.into(),
                    expected,
                    got,
                })
            }
        };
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
                b.max > b.min,
                "above min",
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
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Evaluated {
    /// The parameters' values, in the order of the bounds.
    pub values: Vec<f64>,
    /// The goal's value; `None` for a design that cannot be built or an undefined goal.
    pub metric: Option<f64>,
    /// Why the design could not be built.
    pub gap: Option<Gap>,
}

/// Where the search is after one iteration (or after the start points, iteration 0).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct OptimizeStep {
    /// 0 for the start points.
    pub iteration: usize,
    /// The best values so far.
    pub values: Vec<f64>,
    /// Their goal value.
    pub metric: Option<f64>,
    /// The poll step h in the unit box.
    pub step: f64,
    /// Designs measured so far.
    pub evaluations: usize,
}

/// The result of [`optimize`].
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Optimum {
    /// The metric maximised.
    pub goal: Metric,
    /// The bounds searched.
    pub bounds: Vec<ParamBound>,
    /// The best values found, in the order of the bounds.
    pub values: Vec<f64>,
    /// The goal's value there (`None` when no design in the search could be measured).
    pub metric: Option<f64>,
    /// The best design.
    pub design: Option<DesignSpec>,
    /// Its limits.
    pub limits: Option<Limits>,
    /// Its measures.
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

struct Search<'a> {
    base: &'a Design,
    limits: &'a Limits,
    spec: &'a OptimizeSpec,
    options: &'a ExploreOptions,
    cache: HashMap<Vec<u64>, (Evaluated, Option<Built>)>,
}

/// A measured design: its spec, limits and metrics.
type Built = (DesignSpec, Limits, DesignMetrics);

fn key(u: &[f64]) -> Vec<u64> {
    u.iter().map(|x| x.to_bits()).collect()
}

fn score(m: Option<f64>) -> f64 {
    m.filter(|x| !x.is_nan()).unwrap_or(f64::NEG_INFINITY)
}

impl Search<'_> {
    fn values(&self, u: &[f64]) -> Vec<f64> {
        self.spec
            .bounds
            .iter()
            .zip(u)
            .map(|(b, &u)| {
                if u >= 1.0 {
                    b.max
                } else {
                    b.min + u * (b.max - b.min)
                }
            })
            .collect()
    }

    /// Measures the points not measured yet (every core), then returns each point's score.
    fn evaluate(&mut self, points: &[Vec<f64>]) -> Result<Vec<f64>, VertebraError> {
        let mut fresh: Vec<Vec<f64>> = Vec::new();
        for u in points {
            if !self.cache.contains_key(&key(u)) && !fresh.contains(u) {
                fresh.push(u.clone());
            }
        }
        let room = self.spec.max_evaluations.saturating_sub(self.cache.len());
        fresh.truncate(room);
        let params: Vec<Param> = self.spec.bounds.iter().map(|b| b.param).collect();
        let jobs: Vec<Vec<(Param, f64)>> = fresh
            .iter()
            .map(|u| params.iter().copied().zip(self.values(u)).collect())
            .collect();
        let (base, limits, options, goal) = (self.base, self.limits, self.options, self.spec.goal);
        let done = map(&jobs, options.parallel, |job| {
            step_point(base, limits, job, options)
        });
        for (u, r) in fresh.iter().zip(done) {
            let (point, built) = r?;
            let metric = point.metrics.as_ref().and_then(|m| goal.value(m));
            let values = self.values(u);
            let built = match (built, point.metrics) {
                (Some((d, l)), Some(m)) => Some((d.spec(), l, m)),
                _ => None,
            };
            let e = Evaluated {
                values,
                metric,
                gap: point.gap,
            };
            self.cache.insert(key(u), (e, built));
        }
        Ok(points
            .iter()
            .map(|u| {
                self.cache
                    .get(&key(u))
                    .map_or(f64::NEG_INFINITY, |e| score(e.0.metric))
            })
            .collect())
    }
}

/// Maximises `spec.goal` over the bounded parameters from `base` and `limits` (see the
/// module's method); the budget of `max_evaluations` designs is checked first (an estimate
/// over it names `maxEvaluations` or an option). Errors name a field of `spec`,
/// `limits.<field>` or an option.
///
/// ```
/// use vertebra::explore::{optimize, ExploreOptions, Metric, OptimizeSpec, Param, ParamBound};
/// use vertebra::{Design, Limits};
/// let bounds = vec![ParamBound { param: Param::ConeLimit, min: 0.5, max: 0.9 }];
/// let spec = OptimizeSpec { max_evaluations: 12, ..OptimizeSpec::new(bounds, Metric::TorsionRange) };
/// let o = optimize(&Design::default(), &Limits::default(), &spec, &ExploreOptions::coarse()).unwrap();
/// let best = o.metric.unwrap();
/// assert!(o.start_points.iter().all(|s| s.metric.unwrap() <= best));
/// assert!(o.evaluations <= 12);
/// ```
pub fn optimize(
    base: &Design,
    limits: &Limits,
    spec: &OptimizeSpec,
    options: &ExploreOptions,
) -> Result<Optimum, VertebraError> {
    match optimize_with(base, limits, spec, options, &mut |_| true)? {
        Some(o) => Ok(o),
        None => unreachable!("on_step never stops the search"),
    }
}

/// [`optimize`] handing the best point to `on_step` after the start points and after every
/// iteration; stops when it returns false (`Ok(None)`).
pub fn optimize_with(
    base: &Design,
    limits: &Limits,
    spec: &OptimizeSpec,
    options: &ExploreOptions,
    on_step: &mut dyn FnMut(&OptimizeStep) -> bool,
) -> Result<Option<Optimum>, VertebraError> {
    spec.validate()?;
    let options = options.validate()?;
    options.check_budget(spec.max_evaluations as f64, "maxEvaluations", 200.0)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let d = spec.bounds.len();
    let base_spec = base.spec();
    let u_base: Vec<f64> = spec
        .bounds
        .iter()
        .map(|b| ((b.param.get(&base_spec, &limits) - b.min) / (b.max - b.min)).clamp(0.0, 1.0))
        .collect();
    let grid = |j: usize| match spec.starts {
        1 => 0.5,
        n => j as f64 / (n - 1) as f64,
    };
    let mut starts = vec![u_base.clone()];
    for i in 0..d {
        for j in 0..spec.starts {
            let mut u = u_base.clone();
            u[i] = grid(j);
            starts.push(u);
        }
    }
    let mut s = Search {
        base,
        limits: &limits,
        spec,
        options: &options,
        cache: HashMap::new(),
    };
    let start_scores = s.evaluate(&starts)?;
    let start_points: Vec<Evaluated> = starts.iter().map(|u| s.cache[&key(u)].0.clone()).collect();
    // The best start (the first of equals).
    let (mut x, mut fx) = (starts[0].clone(), start_scores[0]);
    for (u, &f) in starts.iter().zip(&start_scores) {
        if f > fx {
            (x, fx) = (u.clone(), f);
        }
    }
    let mut h = if spec.starts > 1 {
        0.5 / (spec.starts - 1) as f64
    } else {
        0.25
    };
    let mut history = Vec::new();
    let step = |it: usize, s: &Search, x: &[f64], fx: f64, h: f64| OptimizeStep {
        iteration: it,
        values: s.values(x),
        metric: fx.is_finite().then_some(fx),
        step: h,
        evaluations: s.cache.len(),
    };
    let first = step(0, &s, &x, fx, h);
    if !on_step(&first) {
        return Ok(None);
    }
    history.push(first);
    let mut iterations = 0;
    let stopped_by = loop {
        if h < spec.tolerance {
            break "tolerance";
        }
        if s.cache.len() >= spec.max_evaluations {
            break "maxEvaluations";
        }
        iterations += 1;
        let mut polls = Vec::with_capacity(2 * d);
        for i in 0..d {
            for sign in [1.0, -1.0] {
                let mut u = x.clone();
                u[i] = (u[i] + sign * h).clamp(0.0, 1.0);
                if u != x {
                    polls.push(u);
                }
            }
        }
        let scores = s.evaluate(&polls)?;
        let mut moved = false;
        for (u, &f) in polls.iter().zip(&scores) {
            if f > fx {
                (x, fx, moved) = (u.clone(), f, true);
            }
        }
        if !moved {
            h *= 0.5;
        }
        let now = step(iterations, &s, &x, fx, h);
        if !on_step(&now) {
            return Ok(None);
        }
        history.push(now);
    };
    let best = s.cache.get(&key(&x)).and_then(|e| e.1.clone());
    let method = format!(
        "{} start points (the base, then {} values across each of the {d} parameters' bounds), \
         then a compass search in the unit box from the best start: poll ±h along each \
         parameter, move to the best strict improvement, else halve h (from {}); stopped by \
         {stopped_by} after {iterations} iterations and {} designs",
        starts.len(),
        spec.starts,
        history[0].step,
        s.cache.len()
    );
    Ok(Some(Optimum {
        goal: spec.goal,
        bounds: spec.bounds.clone(),
        values: s.values(&x),
        metric: fx.is_finite().then_some(fx),
        design: best.as_ref().map(|b| b.0),
        limits: best.as_ref().map(|b| b.1),
        metrics: best.map(|b| b.2),
        start_points,
        history,
        evaluations: s.cache.len(),
        iterations,
        stopped_by,
        method,
    }))
}
