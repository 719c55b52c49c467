//! The `eulerlab` program: parses the command line and hands it to the library.

use clap::Parser;
use clap::error::ErrorKind;
use eulerlab::cli::{Cli, run};
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    ExitCode::SUCCESS
                }
                _ => {
                    // clap's message, without its usage block: one line.
                    let text = e.to_string();
                    let line = text
                        .lines()
                        .next()
                        .unwrap_or("bad usage")
                        .trim_start_matches("error: ");
                    eprintln!("eulerlab: error: {line}");
                    ExitCode::from(2)
                }
            };
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("eulerlab: error: {:#}", failure.error);
            ExitCode::from(failure.code)
        }
    }
}
