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
    /// Analyse over a range of wind speeds, track the modes, write a report folder.
    Sweep(SweepArgs),
    /// Sweep several cases or variants of one case and compare them mode by mode.
    Compare(CompareArgs),
    /// Verify reference values: each case's `checks` and the analytic zero-wind checks.
    Check(CheckArgs),
    /// Nonlinear time response from the trim plus a perturbation, against the linear one.
    Simulate(SimulateArgs),
    /// Named-mode periods and damping against the number of tether elements.
    Converge(ConvergeArgs),
    /// Timings: f, trim, state matrix (plain and coloured), eigen per block, sweeps.
    Bench(BenchArgs),
    /// Stability map over one or two design parameters and the wind speed.
    Scan(ScanArgs),
    /// Gust response at one wind speed: rms, expected maxima and modal shares of every
    /// output in turbulence (the case's `turbulence` section).
    Response(ResponseArgs),
    /// Gain and delay margins of the winch loop at one wind speed (a case with `control`).
    Margins(MarginsArgs),
}

/// Options every command that reads a case takes.
#[derive(Debug, Args)]
pub struct CaseArgs {
    /// Case file (JSON), e.g. cases/baseline.json.
    pub case: PathBuf,
    /// Override a case field by dotted path, e.g. --set tether.length=100 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Run even if the estimated run time exceeds 10 minutes (the estimate and the cost
    /// model: src/budget.rs). An estimated memory above 8 GiB is refused even so.
    #[arg(long)]
    pub allow_long: bool,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed U [m/s].
    #[arg(long, allow_negative_numbers = true, value_parser = user_number)]
    pub wind: f64,
    /// Write the full JSON report here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Export the state matrix as .npy (state names in FILE.states.json).
    #[arg(long, value_name = "FILE.npy")]
    pub export_matrix: Option<PathBuf>,
    /// Also show the low modes' eigenvalues for finite-difference steps h·{4, 2, 1, 1/2, 1/4}.
    #[arg(long)]
    pub fd_study: bool,
}

#[derive(Debug, Args)]
pub struct MarginsArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed(s) U [m/s]: one speed, or START:STOP:STEP or a comma list (each
    /// speed a full margins run).
    #[arg(long, allow_hyphen_values = true)]
    pub wind: String,
    /// Latencies τ_L [s], applied as control.latency: one value, or START:STOP:STEP or a
    /// comma list, increasing (default: the case's).
    #[arg(long, allow_hyphen_values = true)]
    pub latency: Option<String>,
    /// Write the JSON report here (several points: {case, title, points}).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the report folder here: index.html, margins.json, margins.csv and margins.svg
    /// (an existing folder is replaced only if it is an aerostab report).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
}

#[derive(Debug, Args)]
pub struct ResponseArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed U [m/s].
    #[arg(long, allow_negative_numbers = true, value_parser = user_number)]
    pub wind: f64,
    /// Write the JSON report here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the outputs' statistics as CSV here.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Export A (FILE.npy), A_a (FILE.aug.npy), B_n (FILE.b.npy), C (FILE.c.npy) and their
    /// names with W (FILE.response.json).
    #[arg(long, value_name = "FILE.npy")]
    pub export_matrix: Option<PathBuf>,
    /// Write the report folder here: index.html, response.json, outputs.csv, psd.svg and
    /// transfer.svg (an existing folder is replaced only if it is an aerostab report).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Wind speeds [m/s]: START:STOP:STEP or a comma list (default: the case's
    /// `sweep.wind_speeds`, else 0:20:1).
    #[arg(long, allow_hyphen_values = true)]
    pub wind: Option<String>,
    /// Report folder (default: reports/<case name>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Plot every tracked mode, not only the six lowest of each block (short pieces of
    /// split branches, covering under a quarter of the speeds, come last).
    #[arg(long)]
    pub all_modes: bool,
    /// Threads for the speeds' analyses and the crossings (0: one per core); the report
    /// is the same for any number.
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
    /// Also compute the gust response at every speed (the case's `turbulence` section):
    /// response.json, response.csv and rms.svg in the folder (expected maxima by Rice's
    /// formula only; `aerostab response` adds the Monte Carlo's).
    #[arg(long)]
    pub response: bool,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Case files (JSON); variants are made from the first one.
    #[arg(required = true)]
    pub cases: Vec<PathBuf>,
    /// A variant of the first case: NAME:key=value[,key=value…] (repeatable).
    #[arg(long = "set-variant", value_name = "NAME:K=V,…")]
    pub variants: Vec<String>,
    /// Override applied to every configuration (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Wind speeds [m/s]: START:STOP:STEP or a comma list (default as for sweep).
    #[arg(long, allow_hyphen_values = true)]
    pub wind: Option<String>,
    /// Wind speeds of the comparison table (default: 1, 5, 10, 20 where swept).
    #[arg(long)]
    pub at: Option<String>,
    /// Threads for the sweeps' analyses (0: one per core); the report is the same for any
    /// number.
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Report folder (default: reports/compare-<first case name>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
    /// Run even if the estimated run time exceeds 10 minutes (the estimate and the cost
    /// model: src/budget.rs). An estimated memory above 8 GiB is refused even so.
    #[arg(long)]
    pub allow_long: bool,
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Case files or folders of them (default: cases/).
    pub cases: Vec<PathBuf>,
    /// Write the results as JSON here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Override applied to every case (repeatable); recorded in the JSON output.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Also check, for every case, that no mode is unstable over its default sweep
    /// (`sweep.wind_speeds`, else 0:20:1).
    #[arg(long)]
    pub fail_on_unstable: bool,
    /// Run even if the estimated run time exceeds 10 minutes (the estimate and the cost
    /// model: src/budget.rs). An estimated memory above 8 GiB is refused even so.
    #[arg(long)]
    pub allow_long: bool,
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed U [m/s].
    #[arg(long, allow_negative_numbers = true, value_parser = user_number)]
    pub wind: f64,
    /// Aerostat perturbation, e.g. x=0.1,y=0.1,z=0.1,phi=0.01,theta=0.01,psi=0.01 (the
    /// default, the thesis' one); metres and radians.
    #[arg(long, conflicts_with = "turbulence")]
    pub perturb: Option<String>,
    /// Instead: a Monte Carlo of the nonlinear model in turbulence against the linear
    /// covariance, at each of --intensities (src/simulate/turbulence.rs); --duration is each
    /// record's length after the burn-in, --interval the sampling interval.
    #[arg(long)]
    pub turbulence: bool,
    /// With --turbulence: records per intensity (at least 2) [default: 4].
    #[arg(long, value_name = "N", requires = "turbulence")]
    pub records: Option<usize>,
    /// With --turbulence: the noise's seed (the same seed gives the same numbers) [default: 1].
    #[arg(long, value_name = "S", requires = "turbulence")]
    pub seed: Option<u64>,
    /// With --turbulence: turbulence intensities I_u, increasing, comma separated
    /// [default: 0.01,0.04,0.08].
    #[arg(long, value_name = "I,…", requires = "turbulence")]
    pub intensities: Option<String>,
    /// Simulated time [s].
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true, value_parser = user_number)]
    pub duration: f64,
    /// Output interval [s].
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true, value_parser = user_number)]
    pub interval: f64,
    /// Output folder (default: reports/<case>-simulate-U<U>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
}

#[derive(Debug, Args)]
pub struct ConvergeArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Reference wind speed U [m/s].
    #[arg(long, allow_negative_numbers = true, value_parser = user_number)]
    pub wind: f64,
    /// Element counts, comma separated (each doubling the last is best for Richardson).
    #[arg(long, default_value = "5,10,20,40,80")]
    pub elements: String,
    /// Tether drag lumping(s) to study: `both` (default: one table each), `element_mean`
    /// or `node` (the case's `tether.drag_lumping` is ignored here).
    #[arg(long, value_name = "both|element_mean|node", default_value = "both")]
    pub drag_lumping: String,
    /// Write the table as JSON here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Case file (JSON); default: the baseline case built into the binary (cases/baseline.json).
    pub case: Option<PathBuf>,
    /// Override a case field by dotted path, e.g. --set tether.length=100 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Run even if the estimated run time exceeds 10 minutes (the estimate and the cost
    /// model: src/budget.rs). An estimated memory above 8 GiB is refused even so.
    #[arg(long)]
    pub allow_long: bool,
    /// Element counts to time [default: 10,20,50,100,200; a network case: its own
    /// network.tether_elements], for a network the ground tethers' network.tether_elements.
    #[arg(long)]
    pub elements: Option<String>,
    /// Time the whole 0…20 m/s sweep for counts up to this.
    #[arg(long, default_value_t = 100)]
    pub sweep_up_to: usize,
    /// Time the gust response instead (at 10 m/s: A_a, C, the covariance against the
    /// eigen-analysis, the sign route, the maxima, the 0…20 m/s response sweep).
    #[arg(long)]
    pub response: bool,
}

#[derive(Debug, Args)]
pub struct ScanArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// A design parameter and its grid: PATH=START:STOP:STEP, e.g.
    /// aerostat.attachment.pitch_deg=-10:0:1, or a comma list of values, numbers increasing
    /// or words each once, e.g. network.leash.length=11.1,33.3,100 or
    /// network.aerostat=streamlined,sphere (one or two).
    #[arg(long = "param", value_name = "PATH=START:STOP:STEP", allow_hyphen_values = true)]
    pub params: Vec<String>,
    /// Wind speeds [m/s]: START:STOP:STEP or a comma list (default as for sweep).
    #[arg(long, allow_hyphen_values = true)]
    pub wind: Option<String>,
    /// Threads: design points in parallel, and within each the speeds of its sweep (0, the
    /// default: one per core); the scan is the same for any number.
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Report folder (default: reports/scan-<case name>).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace the output folder even if it does not look like an aerostab report.
    #[arg(long)]
    pub force: bool,
    /// Also compute the gust response (the case's turbulence section) at every design point
    /// and speed: the payload's focal-plane error rms and the winch power rms (a point with
    /// an unstable mode has none: recorded as such), in the CSV, the JSON and maps.
    #[arg(long)]
    pub response: bool,
}

/// A number given on the command line, −0 read as 0 (so that it is echoed as `0`); range
/// rules are the command's.
pub fn user_number(text: &str) -> Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .map(crate::format::unsigned_zero)
        .map_err(|_| format!("`{text}` is not a number"))
}
