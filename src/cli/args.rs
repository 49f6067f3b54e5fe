//! Command-line arguments (clap derive).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(
    name = "aerostab",
    version,
    about = "Linear stability analysis of a tethered streamlined aerostat"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Trim, linearize and classify the modes at one wind speed.
    Analyze(AnalyzeArgs),
}

/// Options every command that reads a case takes.
#[derive(Debug, Args)]
pub struct CaseArgs {
    /// Case file (JSON), e.g. cases/baseline.json.
    pub case: PathBuf,
    /// Override a case field by dotted path, e.g. --set tether.length=100 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed U [m/s].
    #[arg(long, allow_negative_numbers = true)]
    pub wind: f64,
    /// Write the full JSON report here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Export the state matrix as .npy (state names in FILE.states.json).
    #[arg(long, value_name = "FILE.npy")]
    pub export_matrix: Option<PathBuf>,
}
