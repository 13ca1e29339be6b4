//! `vertebra`: the kinematics of the eel-robot vertebra on the command line, JSON on stdout.
//!
//! Bad input exits with status 2 and one line on stderr naming the offending field; nothing is
//! printed on stdout then. See README.md for the commands and their output.

mod commands;
mod error;
mod options;
mod output;

use clap::error::ErrorKind;
use clap::Parser;
use error::{CliError, EXIT_BAD_INPUT};
use std::io::Write;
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

fn run() -> Result<String, CliError> {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            return Ok(e.render().to_string().trim_end().to_string());
        }
        Err(e) => return Err(CliError::from_clap(&e)),
    };
    let ctx = cli.common.context()?;
    cli.command.run(&ctx)
}

fn main() -> ExitCode {
    match run() {
        Ok(text) => {
            let mut stdout = std::io::stdout().lock();
            match writeln!(stdout, "{text}").and_then(|()| stdout.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                // A reader that stopped early (`vertebra … | head`) is not an error of ours.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: stdout: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}
