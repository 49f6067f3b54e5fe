//! The command-line interface: argument types ([`args`]), one module per command, and the
//! mapping of failures to exit codes ([`error`]). `main` only parses and calls [`run`].

pub mod analyze;
pub mod args;
pub mod error;

pub use args::Cli;
pub use error::CliError;

/// Run a parsed command line.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        args::Command::Analyze(a) => analyze::run(a),
    }
}
