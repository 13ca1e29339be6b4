//! One design or limit parameter ([`Param`]) across a range, each step's design measured
//! ([`DesignMetrics`]): the curves of issue 14 item 3. A step whose design cannot be built
//! (a leg that cannot reach home, the paper's "Direct and inverse kinematic models" having
//! no real root) or whose limits are invalid is a gap carrying its reason.

use super::metrics::{measure_one, DesignMetrics};
use super::param::{candidate, Param};
use super::{map, threads, ExploreOptions};
use crate::design::{Design, DesignSpec};
use crate::error::{finite, VertebraError};
use crate::limits::Limits;

/// What to sweep: `steps` values of `param` evenly from `from` to `to` (both included; one
/// step is `from` alone). Angles in radians.
///
/// ```
/// use vertebra::explore::{Param, SweepSpec};
/// let s = SweepSpec { param: Param::ConeLimit, from: 0.5, to: 1.0, steps: 3 };
/// assert_eq!(s.values().unwrap(), vec![0.5, 0.75, 1.0]);
/// assert_eq!(SweepSpec { steps: 0, ..s }.values().unwrap_err().field(), "steps");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct SweepSpec {
    /// The parameter (its name, `Param::ALL`).
    #[cfg_attr(feature = "ts", tsify(type = "string"))]
    pub param: Param,
    /// The first value.
    pub from: f64,
    /// The last value.
    pub to: f64,
    /// How many values, 1 to 10 000.
    pub steps: usize,
}

impl SweepSpec {
    /// The most steps a sweep takes.
    pub const MAX_STEPS: usize = 10_000;

    /// The values swept, or the error naming `from`, `to` or `steps`.
    pub fn values(&self) -> Result<Vec<f64>, VertebraError> {
        finite("from", self.from)?;
        finite("to", self.to)?;
        if !(self.to - self.from).is_finite() {
            return Err(VertebraError::OutOfRange {
                field: "to".into(),
                expected: "within a finite distance of from",
                got: self.to,
            });
        }
        if !(1..=Self::MAX_STEPS).contains(&self.steps) {
            return Err(VertebraError::OutOfRange {
                field: "steps".into(),
                expected: "from 1 to 10000",
                got: self.steps as f64,
            });
        }
        let n = self.steps;
        Ok((0..n)
            .map(|i| match i {
                0 => self.from,
                _ if i == n - 1 => self.to,
                _ => self.from + (self.to - self.from) * (i as f64 / (n - 1) as f64),
            })
            .collect())
    }
}

/// Why a step has no metrics: the error of its design or limits.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Gap {
    /// The field the error names (`legs[0]`, `limits.coneLimit`, …).
    pub field: String,
    /// The whole message.
    pub reason: String,
}

/// One step of a sweep: its value, and either the design's metrics or a gap.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct SweepPoint {
    /// The parameter's value.
    pub value: f64,
    /// The design at this step (what a page loads when the point is clicked); `None` in a
    /// gap.
    #[cfg_attr(feature = "ts", tsify(type = "DesignSpec | null"))]
    pub design: Option<DesignSpec>,
    /// The limits at this step; `None` in a gap.
    #[cfg_attr(feature = "ts", tsify(type = "Limits | null"))]
    pub limits: Option<Limits>,
    /// Its measures; `None` in a gap.
    #[cfg_attr(feature = "ts", tsify(type = "DesignMetrics | null"))]
    pub metrics: Option<DesignMetrics>,
    /// Why there are no metrics.
    #[cfg_attr(feature = "ts", tsify(type = "Gap | null"))]
    pub gap: Option<Gap>,
}

/// A finished sweep.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Sweep {
    /// What was swept.
    pub spec: SweepSpec,
    /// The parameter's value in the base design and limits (the current design's mark).
    pub base_value: f64,
    /// One point per step, in order.
    pub points: Vec<SweepPoint>,
    /// The options each step was measured at.
    pub options: ExploreOptions,
}

/// Measures the design and limits of one step (a gap when they cannot be built).
pub(crate) fn step_point(
    base: &Design,
    limits: &Limits,
    values: &[(Param, f64)],
    options: &ExploreOptions,
) -> Result<(SweepPoint, Option<(Design, Limits)>), VertebraError> {
    let value = values.first().map_or(f64::NAN, |v| v.1);
    match candidate(base, limits, values) {
        Err(e) => Ok((
            SweepPoint {
                value,
                design: None,
                limits: None,
                metrics: None,
                gap: Some(Gap {
                    field: e.field().to_string(),
                    reason: e.to_string(),
                }),
            },
            None,
        )),
        Ok((d, l)) => {
            let metrics = measure_one(&d, &l, options)?;
            Ok((
                SweepPoint {
                    value,
                    design: Some(d.spec()),
                    limits: Some(l),
                    metrics: Some(metrics),
                    gap: None,
                },
                Some((d, l)),
            ))
        }
    }
}

/// One step of a sweep on its own (issue 14 item 3; a page's worker measures a sweep step by
/// step): `base` and `limits` with `param` set to `value`, measured at `options` as [`sweep`]
/// measures each of its steps, the budget of one design checked first
/// ([`ExploreOptions::check_budget`]). A design that cannot be built or limits made invalid are
/// a gap, not an error; errors name `value`, an option or `limits.<field>` (of the base
/// limits).
///
/// ```
/// use vertebra::explore::{sweep, sweep_point, ExploreOptions, Param, SweepSpec};
/// use vertebra::{Design, Limits};
/// let (d, l, o) = (Design::default(), Limits::default(), ExploreOptions::coarse());
/// let c = Param::Pivot { leg: None, axis: 2 };
/// let p = sweep_point(&d, &l, c, -1.0, &o).unwrap();
/// assert!(p.metrics.is_some() && p.gap.is_none());
/// let spec = SweepSpec { param: c, from: -1.0, to: -3.0, steps: 2 };
/// assert_eq!(p, sweep(&d, &l, &spec, &o).unwrap().points[0]); // the sweep's own step
/// let gap = sweep_point(&d, &l, c, -3.0, &o).unwrap();
/// assert_eq!(gap.gap.unwrap().field, "legs[0]"); // too far to reach home
/// assert_eq!(sweep_point(&d, &l, c, f64::NAN, &o).unwrap_err().field(), "value");
/// ```
pub fn sweep_point(
    base: &Design,
    limits: &Limits,
    param: Param,
    value: f64,
    options: &ExploreOptions,
) -> Result<SweepPoint, VertebraError> {
    let value = finite("value", value)?;
    let options = options.validate()?;
    options.check_budget(1.0, "designs", 1.0)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    Ok(step_point(base, &limits, &[(param, value)], &options)?.0)
}

/// Sweeps `spec.param` from `base` and `limits` (issue 14 item 3), every step measured at
/// `options` on every core when `options.parallel`; the budget of all steps is checked
/// first (an estimate over it names `steps` or an option). Errors name `from`, `to`,
/// `steps`, `limits.<field>` (of the base limits) or an option; an invalid step is a gap.
///
/// ```
/// use vertebra::explore::{sweep, ExploreOptions, Param, SweepSpec};
/// use vertebra::{Design, Limits};
/// let spec = SweepSpec { param: Param::Pivot { leg: None, axis: 2 }, from: -1.0, to: -3.0, steps: 2 };
/// let s = sweep(&Design::default(), &Limits::default(), &spec, &ExploreOptions::coarse()).unwrap();
/// assert!(s.points[0].metrics.is_some());
/// assert_eq!(s.points[1].gap.as_ref().unwrap().field, "legs[0]"); // too far to reach home
/// assert_eq!(s.base_value, -1.0);
/// ```
pub fn sweep(
    base: &Design,
    limits: &Limits,
    spec: &SweepSpec,
    options: &ExploreOptions,
) -> Result<Sweep, VertebraError> {
    match sweep_with(base, limits, spec, options, &mut |_| true)? {
        Some(s) => Ok(s),
        None => unreachable!("on_point never stops the sweep"),
    }
}

/// [`sweep`] handing each point to `on_point` in order as soon as it and those before it are
/// done (a batch of one step per thread at a time); stops when `on_point` returns false
/// (`Ok(None)`).
///
/// ```
/// use vertebra::explore::{sweep_with, ExploreOptions, Param, SweepSpec};
/// use vertebra::{Design, Limits};
/// let spec = SweepSpec { param: Param::ConeLimit, from: 0.6, to: 0.8, steps: 3 };
/// let mut values = vec![];
/// let s = sweep_with(&Design::default(), &Limits::default(), &spec, &ExploreOptions::coarse(), &mut |p| {
///     values.push(p.value);
///     true
/// }).unwrap().unwrap();
/// assert_eq!(values, vec![0.6, 0.7, 0.8]);
/// assert_eq!(s.points.len(), 3);
/// ```
pub fn sweep_with(
    base: &Design,
    limits: &Limits,
    spec: &SweepSpec,
    options: &ExploreOptions,
    on_point: &mut dyn FnMut(&SweepPoint) -> bool,
) -> Result<Option<Sweep>, VertebraError> {
    let values = spec.values()?;
    let options = options.validate()?;
    options.check_budget(values.len() as f64, "steps", 21.0)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let mut points = Vec::with_capacity(values.len());
    for batch in values.chunks(threads(options.parallel)) {
        let done = map(batch, options.parallel, |&v| {
            step_point(base, &limits, &[(spec.param, v)], &options).map(|p| p.0)
        });
        for p in done {
            let p = p?;
            if !on_point(&p) {
                return Ok(None);
            }
            points.push(p);
        }
    }
    Ok(Some(Sweep {
        spec: *spec,
        base_value: spec.param.get(&base.spec(), &limits),
        points,
        options,
    }))
}
