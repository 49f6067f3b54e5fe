//! `aerostab scan CASE --param PATH=START:STOP:STEP [--param PATH2=…] [--wind 0:20:1]
//! [--jobs N] [--out DIR] [--force] [--set k=v]…`

use std::io::IsTerminal;
use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::args::ScanArgs;
use super::error::CliError;
use super::speeds::sweep_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::model::load_case_recorded;
use crate::report::folder::write_folder;
use crate::report::scan_files::{best_summary, scan_files};
use crate::scan::{run_scan, ScanParameter};

/// At most this many values in one `--param` grid.
pub const MAX_PARAMETER_VALUES: usize = 10_000;

fn parse_parameter(text: &str) -> Result<ScanParameter, String> {
    let (path, range) = text
        .split_once('=')
        .ok_or_else(|| format!("--param {text}: expected PATH=START:STOP:STEP"))?;
    // The value grid uses the wind-speed syntax but may be negative (e.g. a pitch).
    let values =
        crate::model::range::parse_range(range, MAX_PARAMETER_VALUES).map_err(|e| format!("--param {text}: {e}"))?;
    Ok(ScanParameter {
        path: path.trim().to_string(),
        values,
    })
}

pub fn run(args: &ScanArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::error::single_tether(&case, "scan")?;
    if args.params.is_empty() || args.params.len() > 2 {
        return Err(CliError::BadArgument(
            "scan takes one or two --param PATH=START:STOP:STEP".into(),
        ));
    }
    let parameters: Vec<ScanParameter> = args
        .params
        .iter()
        .map(|p| parse_parameter(p))
        .collect::<Result<_, _>>()
        .map_err(CliError::BadArgument)?;
    if let [first, second] = parameters.as_slice() {
        if first.path == second.path {
            return Err(CliError::BadArgument(format!(
                "--param {}: the path `{}` is given twice (scan two different parameters, or one)",
                args.params[1], second.path
            )));
        }
    }
    let speeds = sweep_speeds("--wind", args.wind.as_deref(), &case)?;
    // Counted before the grid is built: the product of the lengths, in f64.
    let cells: f64 = parameters.iter().map(|p| p.values.len() as f64).product();
    let ns: Vec<usize> = match parameters.iter().find(|p| p.path == "tether.elements") {
        Some(p) => p
            .values
            .iter()
            .map(|v| (v.max(1.0) as usize).min(crate::model::validate::MAX_ELEMENTS))
            .collect(),
        None => vec![case.budget_elements()],
    };
    Estimate::scan(&ns, cells / ns.len() as f64, &speeds, threads(args.jobs)).check("scan", args.case.allow_long)?;
    let total = cells as u64;
    let bar = ProgressBar::with_draw_target(
        Some(total),
        if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(ProgressStyle::with_template("{bar:40} {pos}/{len} designs, ETA {eta}").expect("valid template"));
    let folder = format!("scan-{}", provenance.folder_name(&case.name));
    let scan = with_jobs(args.jobs, || {
        run_scan(&case, provenance, &parameters, &speeds, &|| bar.inc(1))
    })??;
    bar.finish_and_clear();
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports").join(folder));
    write_folder(&dir, &scan_files(&case, &scan)?, args.force)?;
    out(&format!(
        "case {}: {} designs × {} wind speeds\n{}\nreport: {}/index.html\n",
        scan.title,
        total,
        speeds.len(),
        best_summary(&scan),
        dir.display()
    ))?;
    Ok(())
}
