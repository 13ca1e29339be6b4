//! The one error type of the crate: bad input, always naming the offending field.
//!
//! Expected outcomes — an unreachable pose, a singular one, a colliding one — are *not* errors:
//! they are data in the results ([`crate::Violations`], `valid: false`). An error means the input
//! itself cannot be used: a NaN, a non-unit axis, a negative length, an unknown preset.

use std::fmt;

/// Why an input was rejected. Every variant names the field (a dotted path such as
/// `legs[0].crankLength` or `limits.coneLimit`) so a caller can point at it.
///
/// ```
/// use vertebra::{Limits, VertebraError};
/// let bad = Limits { cone_limit: f64::NAN, ..Limits::default() };
/// let err = bad.validate().unwrap_err();
/// assert_eq!(err.field(), "coneLimit");
/// assert!(err.to_string().contains("coneLimit"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum VertebraError {
    /// The value is NaN or infinite.
    NotFinite {
        /// The offending field.
        field: String,
    },
    /// The value is finite but outside what the field allows.
    OutOfRange {
        /// The offending field.
        field: String,
        /// What the field allows, in words.
        expected: &'static str,
        /// The value that was given.
        got: f64,
    },
    /// A direction that must be a unit vector is not (within [`crate::design::UNIT_TOLERANCE`]).
    NotUnit {
        /// The offending field.
        field: String,
        /// Its Euclidean norm.
        norm: f64,
    },
    /// Two directions that must be perpendicular are not.
    NotPerpendicular {
        /// The offending field.
        field: String,
        /// The field it must be perpendicular to.
        other: &'static str,
        /// Their dot product.
        dot: f64,
    },
    /// A list has the wrong number of entries (for example three joint angles).
    WrongLength {
        /// The offending field.
        field: String,
        /// The number of entries required.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A name that is not one of the known choices (a preset, a constraint, a format).
    Unknown {
        /// The offending field.
        field: String,
        /// The name that was given.
        got: String,
        /// The accepted names, comma separated.
        expected: String,
    },
    /// A design whose home pose cannot be assembled (see [`crate::Design::new`]).
    Unbuildable {
        /// The offending field.
        field: String,
        /// What goes wrong at home.
        reason: String,
    },
    /// A value that is fine alone but not with another field's (the reason names both).
    Inconsistent {
        /// The offending field (the one given, when the other kept its default).
        field: String,
        /// What is wrong, naming the other field.
        reason: String,
    },
    /// A job whose estimated cost ([`crate::budget::WorkEstimate`]) is over its budget.
    OverBudget {
        /// The option that makes the job expensive (`maxWork` when none does).
        field: String,
        /// True when the memory ceiling is passed, false when the work budget is.
        memory: bool,
        /// The estimate: work units, or bytes.
        estimate: f64,
        /// The limit it passes: `maxWork`, or [`crate::budget::MEMORY_CEILING`] bytes.
        limit: f64,
    },
}

impl VertebraError {
    /// The field this error is about.
    ///
    /// ```
    /// use vertebra::VertebraError;
    /// let e = VertebraError::NotFinite { field: "theta[1]".into() };
    /// assert_eq!(e.field(), "theta[1]");
    /// ```
    pub fn field(&self) -> &str {
        match self {
            Self::NotFinite { field }
            | Self::OutOfRange { field, .. }
            | Self::NotUnit { field, .. }
            | Self::NotPerpendicular { field, .. }
            | Self::WrongLength { field, .. }
            | Self::Unknown { field, .. }
            | Self::Unbuildable { field, .. }
            | Self::Inconsistent { field, .. }
            | Self::OverBudget { field, .. } => field,
        }
    }

    /// The same error with its field path prefixed by `parent` (`legs[0]` + `axis` →
    /// `legs[0].axis`).
    ///
    /// ```
    /// use vertebra::VertebraError;
    /// let e = VertebraError::NotFinite { field: "coneLimit".into() }.within("limits");
    /// assert_eq!(e.field(), "limits.coneLimit");
    /// ```
    pub fn within(mut self, parent: &str) -> Self {
        let path = if self.field().starts_with('[') {
            format!("{parent}{}", self.field())
        } else {
            format!("{parent}.{}", self.field())
        };
        match &mut self {
            Self::NotFinite { field }
            | Self::OutOfRange { field, .. }
            | Self::NotUnit { field, .. }
            | Self::NotPerpendicular { field, .. }
            | Self::WrongLength { field, .. }
            | Self::Unknown { field, .. }
            | Self::Unbuildable { field, .. }
            | Self::Inconsistent { field, .. }
            | Self::OverBudget { field, .. } => *field = path,
        }
        self
    }
}

impl fmt::Display for VertebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { field } => write!(f, "{field}: must be a finite number"),
            Self::OutOfRange {
                field,
                expected,
                got,
            } => write!(
                f,
                "{field}: must be {expected}, got {}",
                crate::budget::number(*got)
            ),
            Self::NotUnit { field, norm } => {
                write!(f, "{field}: must be a unit vector, its norm is {norm}")
            }
            Self::NotPerpendicular { field, other, dot } => {
                write!(
                    f,
                    "{field}: must be perpendicular to {other}, their dot product is {dot}"
                )
            }
            Self::WrongLength {
                field,
                expected,
                got,
            } => write!(f, "{field}: needs {expected} values, got {got}"),
            Self::Unknown {
                field,
                got,
                expected,
            } => write!(
                f,
                "{field}: unknown value `{got}`, expected one of {expected}"
            ),
            Self::Unbuildable { field, reason } | Self::Inconsistent { field, reason } => {
                write!(f, "{field}: {reason}")
            }
            Self::OverBudget {
                field,
                memory: false,
                estimate,
                limit,
            } => write!(
                f,
                "{field}: this job needs about {estimate:.2e} units of work (pose checks and \
                 output numbers, estimated), over the budget of {limit:e}; lower it, or raise \
                 maxWork (at most 1e12)"
            ),
            Self::OverBudget {
                field,
                memory: true,
                estimate,
                limit,
            } => write!(
                f,
                "{field}: this job's result would hold about {:.0} MiB, over the memory \
                 ceiling of {:.0} MiB",
                estimate / 1048576.0,
                limit / 1048576.0
            ),
        }
    }
}

impl std::error::Error for VertebraError {}

/// Checks that `value` is finite, naming `field` otherwise.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, VertebraError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(VertebraError::NotFinite {
            field: field.to_string(),
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, VertebraError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(VertebraError::OutOfRange {
            field: field.to_string(),
            expected: "positive",
            got: value,
        })
    }
}

/// Checks a value against its entry in a table of ranges ([`crate::budget::Range`]).
pub(crate) fn in_table(
    table: &'static [crate::budget::Range],
    field: &str,
    value: f64,
) -> Result<f64, VertebraError> {
    match crate::budget::find(table, field) {
        Some(r) => r.check(value),
        None => finite(field, value),
    }
}
