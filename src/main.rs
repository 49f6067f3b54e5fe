//! Thin binary: parse, run, map errors to exit codes (0 ok, 1 analysis failed, 2 bad input).

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = aerostab::cli::Cli::parse();
    match aerostab::cli::run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Not `eprintln!`: it panics when stderr itself cannot be written
            // (`2>/dev/full`); the exit code still tells.
            use std::io::Write;
            let _ = writeln!(std::io::stderr().lock(), "error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
