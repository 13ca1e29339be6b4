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
    /// A direction that must be a unit vector is not (within [`crate::UNIT_TOLERANCE`]).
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

    fn field_mut(&mut self) -> &mut String {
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

    /// What is wrong with the field, in words, without the field: the error displays as
    /// `{field}: {reason}`, so a caller that names the field its own way (a CLI flag, a JS
    /// argument) shows its name and this.
    ///
    /// ```
    /// use vertebra::VertebraError;
    /// let e = VertebraError::OutOfRange { field: "rays".into(), expected: "in [3, 4096]", got: 1.0 };
    /// assert_eq!(e.reason(), "must be in [3, 4096], got 1");
    /// assert_eq!(e.to_string(), format!("{}: {}", e.field(), e.reason()));
    /// ```
    pub fn reason(&self) -> String {
        Reason(self).to_string()
    }

    /// The same error with its field path prefixed by `parent` (`legs[0]` + `axis` →
    /// `legs[0].axis`, `theta` + `[1]` → `theta[1]`).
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
        *self.field_mut() = path;
        self
    }

    /// The same error about another field (the name a caller gives it: `quaternion[0]` →
    /// `q.w`), its reason unchanged.
    ///
    /// ```
    /// use vertebra::VertebraError;
    /// let e = VertebraError::NotFinite { field: "quaternion[0]".into() }.with_field("q.w");
    /// assert_eq!(e.to_string(), "q.w: must be a finite number");
    /// ```
    pub fn with_field(mut self, field: impl Into<String>) -> Self {
        *self.field_mut() = field.into();
        self
    }
}

/// The reason of an error, its Display without the field.
struct Reason<'a>(&'a VertebraError);

impl fmt::Display for Reason<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            VertebraError::NotFinite { .. } => f.write_str("must be a finite number"),
            VertebraError::OutOfRange { expected, got, .. } => {
                write!(f, "must be {expected}, got {}", number(*got))
            }
            VertebraError::NotUnit { norm, .. } => {
                write!(f, "must be a unit vector, its norm is {norm}")
            }
            VertebraError::NotPerpendicular { other, dot, .. } => write!(
                f,
                "must be perpendicular to {other}, their dot product is {dot}"
            ),
            VertebraError::WrongLength { expected, got, .. } => {
                write!(f, "needs {expected} values, got {got}")
            }
            VertebraError::Unknown { got, expected, .. } => {
                write!(f, "unknown value `{got}`, expected one of {expected}")
            }
            VertebraError::Unbuildable { reason, .. }
            | VertebraError::Inconsistent { reason, .. } => f.write_str(reason),
            VertebraError::OverBudget {
                memory: false,
                estimate,
                limit,
                ..
            } => write!(
                f,
                "this job needs about {estimate:.2e} units of work (pose checks and output \
                 numbers, estimated), over the budget of {limit:e}; lower it, or raise maxWork \
                 (at most 1e12)"
            ),
            VertebraError::OverBudget {
                memory: true,
                estimate,
                limit,
                ..
            } => write!(
                f,
                "this job would hold about {:.0} MiB, over the memory ceiling of {:.0} \
                 MiB",
                estimate / 1048576.0,
                limit / 1048576.0
            ),
        }
    }
}

impl fmt::Display for VertebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field(), Reason(self))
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

/// `Ok` when `ok`, else [`VertebraError::OutOfRange`] for `field` with its expected range.
pub(crate) fn in_range(
    field: &str,
    ok: bool,
    expected: &'static str,
    got: f64,
) -> Result<(), VertebraError> {
    if ok {
        Ok(())
    } else {
        Err(VertebraError::OutOfRange {
            field: field.into(),
            expected,
            got,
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

/// A number as messages print it: shortest round-trip form, with an exponent when tiny or
/// huge (`5.73e-8`, not `0.0000000573`).
///
/// ```
/// use vertebra::budget::number;
/// assert_eq!(number(5.73e-8), "5.73e-8");
/// assert_eq!(number(0.00573), "0.00573");
/// assert_eq!(number(-180.0), "-180");
/// ```
pub fn number(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// `s` as an error message may quote it: one line that cannot drive a terminal or reorder the
/// text around it. Newlines, carriage returns and tabs become `\n`, `\r`, `\t`; other control
/// characters, the line and paragraph separators and the bidirectional formatting characters
/// (U+200E, U+200F, U+202A–U+202E, U+2066–U+2069) become `\u{…}`. What the CLI's and the wasm
/// binding's messages quote of their input (a key, a value, a name) goes through here.
///
/// ```
/// assert_eq!(vertebra::message_text("a\nb\u{1b}[2J"), "a\\nb\\u{1b}[2J");
/// assert_eq!(vertebra::message_text("x\u{202e}y"), "x\\u{202e}y");
/// assert_eq!(vertebra::message_text("θ1 ≥ 0"), "θ1 ≥ 0");
/// ```
pub fn message_text(s: &str) -> String {
    let special = |c: char| {
        c.is_control()
            || matches!(
                c,
                '\u{2028}' | '\u{2029}' | '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}'
                    | '\u{2066}'..='\u{2069}'
            )
    };
    if !s.chars().any(special) {
        return s.to_string();
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        match c {
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if special(c) => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
            c => out.push(c),
        }
    }
    out
}
