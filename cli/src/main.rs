//! `vertebra`: the kinematics of the eel-robot vertebra on the command line, JSON on stdout.
//!
//! Bad input exits with status 2 and one line on stderr naming the offending field; nothing is
//! printed on stdout then. Output is streamed to stdout as it is produced. See README.md for
//! the commands and their output.

mod commands;
mod design_file;
mod error;
#[cfg(test)]
mod fuzz;
mod interrupt;
mod options;
mod output;

use clap::error::ErrorKind;
use clap::Parser;
use error::{CliError, Kind};
use std::io::{BufWriter, Write};
use std::process::ExitCode;

/// Kinematics of the eel-robot vertebra (Chablat, IDETC 2008): a spherical wrist with two RUS
/// legs and one RRR leg. JSON on stdout; angles in radians unless --deg.
#[derive(Parser, Debug)]
#[command(name = "vertebra", version)]
struct Cli {
    #[command(flatten)]
    common: options::CommonArgs,
    #[command(subcommand)]
    command: commands::Command,
}

/// Parses `args` (the program name first); help and version text is Err(Ok(text)).
fn parse<I, T>(args: I) -> Result<Cli, Result<String, CliError>>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    Cli::try_parse_from(args).map_err(|e| {
        if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
            Ok(e.render().to_string().trim_end().to_string())
        } else {
            Err(CliError::from_clap(&e))
        }
    })
}

/// Parses the arguments, builds the context and runs the command, writing to `out`.
fn run<I, T>(args: I, out: &mut dyn Write) -> Result<(), CliError>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match parse(args) {
        Ok(cli) => cli,
        Err(Ok(text)) => return out!(out, "{text}"),
        Err(Err(e)) => return Err(e),
    };
    let ctx = cli.common.context(cli.command.takes_many_designs())?;
    cli.command.run(&ctx, out)
}

fn main() -> ExitCode {
    let stdout = std::io::stdout();
    let mut out = BufWriter::with_capacity(1 << 16, stdout.lock());
    let result = run(std::env::args_os(), &mut out)
        .and_then(|()| out.flush().map_err(|e| CliError::output(&e)));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped early (`vertebra … | head`) is not an error of ours.
        Err(e) if e.kind() == Kind::Output(std::io::ErrorKind::BrokenPipe) => ExitCode::SUCCESS,
        Err(e) => {
            // stderr may be closed or full (`2>/dev/full`): the exit status still tells.
            let mut stderr = std::io::stderr().lock();
            let _ = writeln!(stderr, "error: {e}");
            let _ = stderr.flush();
            ExitCode::from(e.exit_code())
        }
    }
}
