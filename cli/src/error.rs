//! The CLI's one error: a field (a flag such as `--theta`, or a path inside a design file) and
//! what is wrong with it, printed as one line on stderr with exit status 2.

use clap::error::{ContextKind, ContextValue, ErrorKind};
use std::fmt;
use vertebra::VertebraError;

/// Exit status for bad input (the same as clap's usage errors).
pub const EXIT_BAD_INPUT: u8 = 2;

/// Bad input, naming the offending field. Displays as `FIELD: MESSAGE` on one line.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError {
    field: String,
    message: String,
}

impl CliError {
    /// An error about `field` (a flag like `--theta`, or `design file legs[1].crankLength`).
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        CliError {
            field: field.into(),
            message: one_line(&message.into()),
        }
    }

    /// A core error about a value that came from flag `flag`: the flag replaces the core's
    /// field name (`yaw` → `--yaw`), the core's message is kept.
    pub fn from_core(flag: &str, err: &VertebraError) -> Self {
        let text = err.to_string();
        let message = text
            .strip_prefix(err.field())
            .and_then(|m| m.strip_prefix(": "))
            .unwrap_or(&text);
        CliError::new(flag, message)
    }

    /// A clap parse error as one line: the flag it is about, then clap's reason (usage and
    /// tips dropped).
    pub fn from_clap(err: &clap::Error) -> Self {
        let flag = match err.get(ContextKind::InvalidArg) {
            Some(ContextValue::String(s)) => Some(flag_name(s)),
            Some(ContextValue::Strings(v)) => Some(
                v.iter()
                    .map(|s| flag_name(s))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            _ => None,
        };
        let rendered = err.render().to_string();
        let first = rendered.lines().next().unwrap_or("invalid arguments");
        let first = first.strip_prefix("error: ").unwrap_or(first);
        let prior = match err.get(ContextKind::PriorArg) {
            Some(ContextValue::String(s)) => Some(flag_name(s)),
            Some(ContextValue::Strings(v)) => Some(
                v.iter()
                    .map(|s| flag_name(s))
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
            _ => None,
        };
        match (err.kind(), flag) {
            (ErrorKind::ValueValidation, Some(flag)) => {
                let reason = std::error::Error::source(err)
                    .map(|s| s.to_string())
                    .unwrap_or_else(|| first.to_string());
                CliError::new(flag, reason)
            }
            (ErrorKind::MissingRequiredArgument, Some(flag)) => {
                CliError::new(flag, "required but not given")
            }
            (ErrorKind::ArgumentConflict, Some(flag)) => match prior {
                Some(prior) if prior == flag => CliError::new(flag, "given more than once"),
                Some(prior) => CliError::new(flag, format!("cannot be used with {prior}")),
                None => CliError::new(flag, first),
            },
            (ErrorKind::InvalidValue, Some(flag)) => CliError::new(flag, "a value is required"),
            (ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand, _)
            | (ErrorKind::MissingSubcommand, _) => CliError::new("command", "missing (try --help)"),
            (ErrorKind::InvalidSubcommand, _) => CliError::new("command", first),
            (_, Some(flag)) => CliError::new(flag, first),
            (_, None) => CliError::new("arguments", first),
        }
    }
}

/// `--yaw <ANGLE>` → `--yaw`.
fn flag_name(s: &str) -> String {
    s.split_whitespace().next().unwrap_or(s).to_string()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for CliError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn core_errors_keep_their_message_under_the_flag() {
        let e = VertebraError::NotFinite {
            field: "yaw".into(),
        };
        assert_eq!(
            CliError::from_core("--yaw", &e).to_string(),
            "--yaw: must be a finite number"
        );
    }

    #[test]
    fn messages_are_one_line() {
        let e = CliError::new("--theta", "a\nb\n  c");
        assert_eq!(e.to_string(), "--theta: a b c");
    }
}
