//! The paper's three designs (its "Condition number and isotropic configurations" section:
//! parallel axes, Fig. 5; orthogonal axes, Fig. 9; parallel actuators, Fig. 11) and any
//! custom one, measured side by side under one set of limits.

use super::metrics::{measure_one, DesignMetrics};
use super::{map, threads, ExploreOptions};
use crate::error::VertebraError;
use crate::limits::Limits;
use crate::{Design, Preset};

/// A design with the name a table shows.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields)
)]
pub struct NamedDesign {
    /// The row's name (a preset's kebab-case name, a file name, "custom").
    pub name: String,
    /// The design (validated when deserialised).
    pub design: Design,
}

impl NamedDesign {
    /// The paper's three designs in its order of discussion, named as [`Preset::name`].
    ///
    /// ```
    /// let p = vertebra::explore::NamedDesign::presets();
    /// assert_eq!(p[0].name, "parallel-actuators");
    /// ```
    pub fn presets() -> Vec<NamedDesign> {
        Preset::ALL
            .iter()
            .map(|&p| NamedDesign {
                name: p.name().into(),
                design: Design::preset(p),
            })
            .collect()
    }
}

/// One row of a comparison.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct ComparisonRow {
    /// The design's name.
    pub name: String,
    /// Its measures.
    pub metrics: DesignMetrics,
}

/// Designs measured under the same limits and options.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Comparison {
    /// One row per design, in the order given.
    pub rows: Vec<ComparisonRow>,
    /// The limits every design was measured under.
    pub limits: Limits,
    /// The options they were measured at.
    pub options: ExploreOptions,
}

/// The most designs one comparison takes.
pub const MAX_DESIGNS: usize = 1000;

fn prepare(
    designs: &[NamedDesign],
    limits: &Limits,
    options: &ExploreOptions,
) -> Result<(Limits, ExploreOptions), VertebraError> {
    if designs.is_empty() || designs.len() > MAX_DESIGNS {
        return Err(VertebraError::OutOfRange {
            field: "designs".into(),
            expected: "from 1 to 1000 designs",
            got: designs.len() as f64,
        });
    }
    let options = options.validate()?;
    options.check_budget(designs.len() as f64, "designs", 3.0)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    Ok((limits, options))
}

/// Each design measured ([`super::design_metrics`]) under `limits` at `options`, on every
/// core when `options.parallel`; the budget of all of them is checked first. Errors name
/// `designs` (none, or more than 1000), `limits.<field>`, an option's field or the budget's.
///
/// ```
/// use vertebra::explore::{compare, ExploreOptions, NamedDesign};
/// use vertebra::Limits;
/// let o = ExploreOptions::coarse();
/// let c = compare(&NamedDesign::presets(), &Limits::default(), &o).unwrap();
/// let serial = compare(&NamedDesign::presets(), &Limits::default(), &ExploreOptions { parallel: false, ..o }).unwrap();
/// assert_eq!(c.rows, serial.rows);
/// assert!(compare(&[], &Limits::default(), &o).is_err());
/// ```
pub fn compare(
    designs: &[NamedDesign],
    limits: &Limits,
    options: &ExploreOptions,
) -> Result<Comparison, VertebraError> {
    match compare_with(designs, limits, options, &mut |_| true)? {
        Some(c) => Ok(c),
        None => unreachable!("on_row never stops the comparison"),
    }
}

/// [`compare`] that hands each row to `on_row` as soon as it and the rows before it are done
/// (designs are computed a batch of one per thread at a time) and stops when `on_row`
/// returns false (`Ok(None)`): how the CLI streams rows and stops on Ctrl-C.
///
/// ```
/// use vertebra::explore::{compare_with, ExploreOptions, NamedDesign};
/// use vertebra::Limits;
/// let mut seen = 0;
/// let r = compare_with(&NamedDesign::presets(), &Limits::default(), &ExploreOptions::coarse(), &mut |_| {
///     seen += 1;
///     false
/// }).unwrap();
/// assert!(r.is_none() && seen == 1);
/// ```
pub fn compare_with(
    designs: &[NamedDesign],
    limits: &Limits,
    options: &ExploreOptions,
    on_row: &mut dyn FnMut(&ComparisonRow) -> bool,
) -> Result<Option<Comparison>, VertebraError> {
    let (limits, options) = prepare(designs, limits, options)?;
    let mut rows = Vec::with_capacity(designs.len());
    for batch in designs.chunks(threads(options.parallel)) {
        let done = map(batch, options.parallel, |d| {
            measure_one(&d.design, &limits, &options).map(|metrics| ComparisonRow {
                name: d.name.clone(),
                metrics,
            })
        });
        for row in done {
            let row = row?;
            if !on_row(&row) {
                return Ok(None);
            }
            rows.push(row);
        }
    }
    Ok(Some(Comparison {
        rows,
        limits,
        options,
    }))
}
