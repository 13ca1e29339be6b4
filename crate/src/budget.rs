//! The work budget every job (workspace, torsion map, surface, swim) is held to, and the
//! tables of ranges the option types enforce.
//!
//! Before a job starts it estimates its cost from its options alone ([`WorkEstimate`]): the
//! pose checks it will make plus the numbers it will return (one unit each), and the bytes its
//! result holds in memory. It refuses to start when the work exceeds its `max_work` option
//! (default [`DEFAULT_MAX_WORK`], at most [`MAX_WORK_CEILING`]) or the memory exceeds
//! [`MEMORY_CEILING`], which no option raises. The estimates are upper bounds (worst-case
//! marches and scans), cheap (a few arithmetic operations) and stay within a small factor of
//! the real cost on the paper's designs; the defaults of every job stay well inside
//! (about 1/7 of the budget for the paper-resolution workspace).
//!
//! ```
//! use vertebra::budget::DEFAULT_MAX_WORK;
//! use vertebra::workspace::WorkspaceOptions;
//! let o = WorkspaceOptions::default();
//! assert!(o.estimate().work() < DEFAULT_MAX_WORK / 4.0);
//! let huge = WorkspaceOptions { rays: 20_000, ..o };
//! let e = huge.check_budget().unwrap_err();
//! assert_eq!(e.field(), "rays");
//! assert!(e.to_string().contains("over the budget"));
//! ```

pub use crate::error::number;
use crate::error::{finite, VertebraError};
use crate::math;
use std::f64::consts::PI;

/// The work a job may do unless its `max_work` option says otherwise: 10⁸ units (pose checks
/// plus output numbers), seconds to tens of seconds of one core.
pub const DEFAULT_MAX_WORK: f64 = 1e8;
/// The largest `max_work` accepted: 10¹².
pub const MAX_WORK_CEILING: f64 = 1e12;
/// The most memory a job's result may hold, whatever `max_work` says: 1 GiB.
pub const MEMORY_CEILING: f64 = 1024.0 * 1024.0 * 1024.0;

/// What a job will cost, estimated from its options before it starts.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct WorkEstimate {
    /// Pose checks (inverse kinematics and constraints of one orientation), an upper bound.
    pub pose_checks: f64,
    /// Numbers in the result (what a caller serialises).
    pub output_values: f64,
    /// Bytes the result holds in memory.
    pub memory_bytes: f64,
}

impl WorkEstimate {
    /// The work units: pose checks plus output numbers.
    ///
    /// ```
    /// let e = vertebra::budget::WorkEstimate { pose_checks: 10.0, output_values: 5.0, memory_bytes: 0.0 };
    /// assert_eq!(e.work(), 15.0);
    /// ```
    pub fn work(&self) -> f64 {
        self.pose_checks + self.output_values
    }

    /// `self` repeated `n` times.
    pub fn times(self, n: f64) -> Self {
        WorkEstimate {
            pose_checks: self.pose_checks * n,
            output_values: self.output_values * n,
            memory_bytes: self.memory_bytes * n,
        }
    }

    /// The sum of two estimates.
    pub fn plus(self, other: Self) -> Self {
        WorkEstimate {
            pose_checks: self.pose_checks + other.pose_checks,
            output_values: self.output_values + other.output_values,
            memory_bytes: self.memory_bytes + other.memory_bytes,
        }
    }

    /// Refuses an estimate over `max_work` or over [`MEMORY_CEILING`], naming `field` (the
    /// option that makes the job expensive).
    ///
    /// ```
    /// use vertebra::{budget::WorkEstimate, VertebraError};
    /// let e = WorkEstimate { pose_checks: 2e8, output_values: 0.0, memory_bytes: 0.0 };
    /// let err = e.check(1e8, "rays").unwrap_err();
    /// assert!(matches!(err, VertebraError::OverBudget { estimate, limit, .. } if estimate == 2e8 && limit == 1e8));
    /// assert!(e.check(1e9, "rays").is_ok());
    /// ```
    pub fn check(&self, max_work: f64, field: &str) -> Result<(), VertebraError> {
        if self.memory_bytes > MEMORY_CEILING {
            return Err(VertebraError::OverBudget {
                field: field.to_string(),
                memory: true,
                estimate: self.memory_bytes,
                limit: MEMORY_CEILING,
            });
        }
        // `!(≤)`: a NaN estimate is refused too.
        if !(self.work() <= max_work) {
            return Err(VertebraError::OverBudget {
                field: field.to_string(),
                memory: false,
                estimate: self.work(),
                limit: max_work,
            });
        }
        Ok(())
    }
}

/// The field to blame for an estimate over budget: the one whose reset to its default lowers
/// the cost most (`maxWork` when no field raises it). `variants` pairs each field with the
/// work of the options with that field at its default.
pub(crate) fn culprit(work: f64, variants: &[(&'static str, f64)]) -> &'static str {
    let mut best = ("maxWork", 1.0);
    for &(field, reset) in variants {
        let ratio = work / reset.max(f64::MIN_POSITIVE);
        if ratio > best.1 * (1.0 + 1e-9) {
            best = (field, ratio);
        }
    }
    best.0
}

/// The range of one numeric option field: the table its validation, its messages, the CLI's
/// `--help` and the README use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// The field (serde name, camelCase).
    pub field: &'static str,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound (may be infinite).
    pub hi: f64,
    /// The lower bound is excluded.
    pub lo_open: bool,
    /// The value is an angle in radians (the CLI takes it in degrees).
    pub angle: bool,
    /// 0 is accepted as well (a switch: "0 (off) or …").
    pub zero_ok: bool,
    /// The range in words, as messages print it: `in [1e-4, π]`.
    pub text: &'static str,
}

impl Range {
    /// True when `x` is accepted.
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let r = WorkspaceOptions::range("maxTorsion").unwrap();
    /// assert!(r.contains(std::f64::consts::PI) && !r.contains(0.0) && !r.contains(f64::NAN));
    /// ```
    pub fn contains(&self, x: f64) -> bool {
        if self.zero_ok && x == 0.0 {
            return true;
        }
        let above = if self.lo_open {
            x > self.lo
        } else {
            x >= self.lo
        };
        above && x <= self.hi
    }

    /// `x` if finite and in range, else the error naming the field.
    pub fn check(&self, x: f64) -> Result<f64, VertebraError> {
        if !x.is_finite() {
            return Err(VertebraError::NotFinite {
                field: self.field.to_string(),
            });
        }
        if self.contains(x) {
            Ok(x)
        } else {
            Err(VertebraError::OutOfRange {
                field: self.field.to_string(),
                expected: self.text,
                got: x,
            })
        }
    }

    /// The bounds in degrees, rounded inward to 4 significant digits (so that every value the
    /// degree bounds accept is accepted once converted to radians).
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let r = WorkspaceOptions::range("torsionStep").unwrap();
    /// assert_eq!(r.degrees(), (0.00573, 180.0));
    /// ```
    pub fn degrees(&self) -> (f64, f64) {
        (
            round4(self.lo.to_degrees(), true),
            round4(self.hi.to_degrees(), false),
        )
    }

    /// The range in degrees in words, as the CLI prints it: `in [0.00573, 180]`.
    pub fn degrees_text(&self) -> String {
        let (lo, hi) = self.degrees();
        let infinite = hi.is_infinite();
        let (lo, hi) = (number(lo), number(hi));
        let open = if self.lo_open { "(" } else { "[" };
        let body = if infinite {
            format!("≥ {lo}")
        } else {
            format!("in {open}{lo}, {hi}]")
        };
        if self.zero_ok {
            format!("0 (off) or {body}")
        } else {
            body
        }
    }

    /// True when `deg` (degrees) is within [`Range::degrees`].
    pub fn contains_degrees(&self, deg: f64) -> bool {
        if self.zero_ok && deg == 0.0 {
            return true;
        }
        let (lo, hi) = self.degrees();
        let above = if self.lo_open { deg > lo } else { deg >= lo };
        above && deg <= hi
    }

    /// Radians of a value in degrees that [`Range::contains_degrees`] accepts, kept inside
    /// the radian bounds against the last bit of rounding.
    pub fn radians_of(&self, deg: f64) -> f64 {
        let r = deg.to_radians();
        if deg == 0.0 {
            return 0.0;
        }
        if self.lo_open {
            r.min(self.hi)
        } else {
            r.clamp(self.lo, self.hi)
        }
    }
}

/// `x` rounded to 4 significant digits, up or down.
fn round4(x: f64, up: bool) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(3 - math::log10(x.abs()).floor() as i32);
    let y = x * scale;
    let r = if up { y.ceil() } else { y.floor() };
    // Round to the nearest integer first when y is one (180 × 10 is exactly 1800).
    let r = if (y - y.round()).abs() < 1e-9 {
        y.round()
    } else {
        r
    };
    r / scale
}

/// Checks a `maxWork` option: finite, in [1, 10¹²].
pub(crate) fn check_max_work(field: &str, x: f64) -> Result<f64, VertebraError> {
    let r = Range {
        field: "maxWork",
        lo: 1.0,
        hi: MAX_WORK_CEILING,
        lo_open: false,
        angle: false,
        zero_ok: false,
        text: MAX_WORK_TEXT,
    };
    r.check(x).map_err(|e| match e {
        VertebraError::NotFinite { .. } => VertebraError::NotFinite {
            field: field.into(),
        },
        VertebraError::OutOfRange { expected, got, .. } => VertebraError::OutOfRange {
            field: field.into(),
            expected,
            got,
        },
        other => other,
    })
}

/// The range of every `maxWork` option, in words.
pub const MAX_WORK_TEXT: &str = "in [1, 1e12]";

/// Finds a field's range in a table.
pub(crate) fn find(table: &'static [Range], field: &str) -> Option<&'static Range> {
    table.iter().find(|r| r.field == field)
}

/// Checks a value against its entry in a table of ranges ([`Range`]), or that it is finite
/// when the table has none.
pub(crate) fn in_table(
    table: &'static [Range],
    field: &str,
    value: f64,
) -> Result<f64, VertebraError> {
    match find(table, field) {
        Some(r) => r.check(value),
        None => finite(field, value),
    }
}

/// 2π, for tables.
pub(crate) const TAU: f64 = 2.0 * PI;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inward_rounding_keeps_degree_bounds_inside_the_radian_ones() {
        assert_eq!(round4(180.0, false), 180.0);
        assert_eq!(round4(5.729577951308232, false), 5.729);
        assert_eq!(round4(5.729577951308232e-8, true), 5.73e-8);
        assert_eq!(round4(57.29577951308232, false), 57.29);
        assert_eq!(round4(360.0, false), 360.0);
        assert!(180f64.to_radians() <= PI);
    }

    #[test]
    fn the_culprit_is_the_field_that_raises_the_cost_most() {
        assert_eq!(culprit(100.0, &[("a", 50.0), ("b", 10.0)]), "b");
        assert_eq!(culprit(100.0, &[("a", 100.0)]), "maxWork");
    }
}
