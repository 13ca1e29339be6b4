//! The CLI's one error: a field (a flag such as `--theta`, or a path inside a design file) and
//! what is wrong with it, printed as one line on stderr with exit status 2.

use clap::error::{ContextKind, ContextValue, ErrorKind};
use std::fmt;
use vertebra::VertebraError;

/// Exit status for bad input (the same as clap's usage errors).
pub const EXIT_BAD_INPUT: u8 = 2;

/// Exit status when stdout cannot be written (other than a reader that stopped early).
pub const EXIT_OUTPUT: u8 = 1;
/// Exit status of a job stopped by Ctrl-C (128 + SIGINT, as shells report it).
pub const EXIT_INTERRUPTED: u8 = 130;

/// The longest field name shown, in characters (a longer key is cut, with `…`).
pub const MAX_FIELD_CHARS: usize = 80;
/// The longest message shown, in characters.
pub const MAX_MESSAGE_CHARS: usize = 400;

/// What went wrong: bad input (exit 2), stdout failing, or an interrupt.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Bad input: exit 2.
    Input,
    /// stdout could not be written: exit 0 for a closed pipe, 1 otherwise.
    Output(std::io::ErrorKind),
    /// Ctrl-C: exit 130.
    Interrupted,
}

/// Bad input, naming the offending field. Displays as `FIELD: MESSAGE` on one line, control
/// characters escaped, a long field or quoted key cut.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError {
    field: String,
    message: String,
    kind: Kind,
}

impl CliError {
    /// An error about `field` (a flag like `--theta`, or `design file legs[1].crankLength`).
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        CliError {
            field: truncate(&escape(&field.into()), MAX_FIELD_CHARS),
            message: truncate(&tidy(&message.into()), MAX_MESSAGE_CHARS),
            kind: Kind::Input,
        }
    }

    /// The same error, its message ending with the design file it is about (`shown`, cut to
    /// [`MAX_FIELD_CHARS`] like a key).
    pub fn in_file(self, shown: &str) -> Self {
        let message = format!(
            "{} (in `{}`)",
            self.message,
            truncate(&escape(shown), MAX_FIELD_CHARS)
        );
        CliError { message, ..self }
    }

    /// stdout failed while writing.
    pub fn output(e: &std::io::Error) -> Self {
        CliError {
            kind: Kind::Output(e.kind()),
            ..CliError::new("stdout", e.to_string())
        }
    }

    /// Ctrl-C stopped the job.
    pub fn interrupted() -> Self {
        CliError {
            kind: Kind::Interrupted,
            ..CliError::new("interrupted", "stopped by Ctrl-C (SIGINT)")
        }
    }

    /// What kind of failure this is.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// The exit status of this failure.
    pub fn exit_code(&self) -> u8 {
        match self.kind {
            Kind::Input => EXIT_BAD_INPUT,
            Kind::Output(std::io::ErrorKind::BrokenPipe) => 0,
            Kind::Output(_) => EXIT_OUTPUT,
            Kind::Interrupted => EXIT_INTERRUPTED,
        }
    }

    /// A core error about a job over its budget, under `flag` (the flag of the core's field),
    /// or None for any other error.
    pub fn from_budget(flag: &str, err: &VertebraError) -> Option<Self> {
        match *err {
            VertebraError::OverBudget {
                memory: false,
                estimate,
                limit,
                ..
            } => Some(CliError::new(
                flag,
                format!(
                    "this job needs about {estimate:.2e} units of work (pose checks and output \
                     numbers, estimated), over the budget of {limit:e}; lower it, or raise \
                     --max-work (at most 1e12)"
                ),
            )),
            VertebraError::OverBudget {
                memory: true,
                estimate,
                limit,
                ..
            } => Some(CliError::new(
                flag,
                format!(
                    "this job would hold about {:.0} MiB, over the memory ceiling of \
                     {:.0} MiB (--max-work does not raise it)",
                    estimate / 1048576.0,
                    limit / 1048576.0
                ),
            )),
            _ => None,
        }
    }

    /// A core error about a value that came from flag `flag`: the flag replaces the core's
    /// field name (`yaw` → `--yaw`), the core's message is kept.
    pub fn from_core(flag: &str, err: &VertebraError) -> Self {
        if let Some(e) = CliError::from_budget(flag, err) {
            return e;
        }
        CliError::new(flag, err.reason())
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
            (ErrorKind::InvalidValue, Some(flag)) => {
                let given = match err.get(ContextKind::InvalidValue) {
                    Some(ContextValue::String(s)) => s.clone(),
                    _ => String::new(),
                };
                let valid = match err.get(ContextKind::ValidValue) {
                    Some(ContextValue::Strings(v)) => v.join(", "),
                    _ => String::new(),
                };
                match (given.is_empty(), valid.is_empty()) {
                    (true, _) => CliError::new(flag, "a value is required"),
                    (false, true) => CliError::new(flag, format!("invalid value `{given}`")),
                    (false, false) => CliError::new(
                        flag,
                        format!("unknown value `{given}`, expected one of {valid}"),
                    ),
                }
            }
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

/// Control and bidirectional-format characters escaped (`\n`, `\u{1b}`, `\u{202e}`): an
/// error is one line that cannot drive a terminal (the core's [`vertebra::message_text`]).
pub use vertebra::message_text as escape;

/// At most `max` characters, `…` marking a cut.
pub fn truncate(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(max).collect();
        t.push('…');
        t
    }
}

/// A message as one line: runs of plain whitespace collapsed, control characters escaped, each
/// `quoted` part (a key from a file) cut to [`MAX_FIELD_CHARS`].
fn tidy(s: &str) -> String {
    let parts: Vec<&str> = s.split('`').collect();
    let cut: Vec<String> = parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if i % 2 == 1 {
                // A quoted key or value: every character kept, escaped.
                truncate(&escape(p), MAX_FIELD_CHARS)
            } else {
                let words: Vec<&str> = p.split([' ', '\n']).filter(|w| !w.is_empty()).collect();
                let mut t = escape(&words.join(" "));
                if p.starts_with([' ', '\n']) && i > 0 {
                    t.insert(0, ' ');
                }
                if p.ends_with([' ', '\n']) && i + 1 < parts.len() {
                    t.push(' ');
                }
                t
            }
        })
        .collect();
    cut.join("`")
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

    #[test]
    fn control_characters_are_escaped_and_keys_cut() {
        let e = CliError::new(
            "design file a\nb",
            "unknown field `\u{1b}]0;PWNED\u{7}\u{1b}[2J`, expected `legs`",
        );
        assert_eq!(
            e.to_string(),
            "design file a\\nb: unknown field `\\u{1b}]0;PWNED\\u{7}\\u{1b}[2J`, expected `legs`"
        );
        let long = "k".repeat(1_000_000);
        let e = CliError::new(
            format!("design file {long}"),
            format!("unknown field `{long}`"),
        );
        let line = e.to_string();
        assert!(line.chars().count() < 300, "{}", line.len());
        assert!(!line.chars().any(char::is_control));
    }
}
