//! `aerostab scan CASE --param PATH=START:STOP:STEP [--param PATH2=…] [--wind 0:20:1]
//! [--jobs N] [--out DIR] [--force] [--response] [--set k=v]…`
//!
//! `--out` is checked before the work ([`check_folder`]); `--response` adds each design
//! point's gust response at every speed ([`crate::scan::response`]) to the estimate (two
//! analyses' worth per point and speed) and to the report.

use std::io::IsTerminal;
use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::args::ScanArgs;
use super::error::CliError;
use super::speeds::sweep_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::model::load_case_recorded;
use crate::model::Case;
use crate::report::folder::{check_folder, write_folder};
use crate::report::scan_files::{best_summary, scan_files};
use crate::scan::{design_case, run_scan_with, ScanParameter, ScanValue};

/// At most this many values in one `--param` grid.
pub const MAX_PARAMETER_VALUES: usize = 10_000;

/// The network fields that change a design's state count (the budget's element count).
const NETWORK_SIZE_PATHS: [&str; 3] = ["network.tether_elements", "network.leash.elements", "network.aerostat"];

fn parse_parameter(text: &str) -> Result<ScanParameter, String> {
    let (path, grid) = text
        .split_once('=')
        .ok_or_else(|| format!("--param {text}: expected PATH=START:STOP:STEP or PATH=V1,V2,…"))?;
    let values = if crate::model::range::is_range(grid) {
        // The value grid uses the wind-speed syntax but may be negative (e.g. a pitch).
        crate::model::range::parse_range(grid, MAX_PARAMETER_VALUES)
            .map_err(|e| format!("--param {text}: {e}"))?
            .into_iter()
            .map(ScanValue::Number)
            .collect()
    } else {
        parse_list(grid).map_err(|e| format!("--param {text}: {e}"))?
    };
    Ok(ScanParameter {
        path: path.trim().to_string(),
        values,
    })
}

/// A comma list of values: each a finite number or else a word; all numbers must increase,
/// words must differ.
fn parse_list(list: &str) -> Result<Vec<ScanValue>, String> {
    let items: Vec<&str> = list.split(',').map(str::trim).collect();
    if items.len() > MAX_PARAMETER_VALUES {
        return Err(format!(
            "{} values exceed the limit of {MAX_PARAMETER_VALUES}",
            items.len()
        ));
    }
    if items.iter().any(|i| i.is_empty()) {
        return Err("an empty value in the list (expected V1,V2,… or START:STOP:STEP)".into());
    }
    let values: Vec<ScanValue> = items
        .iter()
        .map(|i| match i.parse::<f64>() {
            Ok(v) if v.is_finite() => ScanValue::Number(crate::format::unsigned_zero(v)),
            _ => ScanValue::Text(i.to_string()),
        })
        .collect();
    let numbers: Option<Vec<f64>> = values
        .iter()
        .map(|v| match v {
            ScanValue::Number(x) => Some(*x),
            ScanValue::Text(_) => None,
        })
        .collect();
    match numbers {
        Some(n) => {
            if let Some(w) = n.windows(2).find(|w| w[1] <= w[0]) {
                return Err(format!(
                    "the numbers must increase, got {} then {}",
                    crate::format::fmt_num(w[0]),
                    crate::format::fmt_num(w[1])
                ));
            }
        }
        None => {
            for (k, v) in items.iter().enumerate() {
                if items[..k].contains(v) {
                    return Err(format!("the value `{v}` is given twice"));
                }
            }
        }
    }
    Ok(values)
}

/// The element counts the budget prices the grid at, and how many cells each stands for:
/// `tether.elements`' values, or the network size fields' (each value's case, validated:
/// a bad value is bad input here, before any work); a second size field adds its largest
/// increase to every count (the state count is additive in them: an upper bound).
fn design_elements(case: &Case, parameters: &[ScanParameter], cells: f64) -> Result<(Vec<usize>, f64), CliError> {
    let base = case.budget_elements();
    let mut sized: Vec<Vec<usize>> = vec![];
    for p in parameters {
        if p.path == "tether.elements" {
            sized.push(
                p.values
                    .iter()
                    .map(|v| match v {
                        ScanValue::Number(v) => (v.max(1.0) as usize).min(crate::model::validate::MAX_ELEMENTS),
                        ScanValue::Text(_) => base,
                    })
                    .collect(),
            );
        } else if NETWORK_SIZE_PATHS.contains(&p.path.as_str()) {
            let one = std::slice::from_ref(p);
            sized.push(
                p.values
                    .iter()
                    .map(|v| design_case(case, one, std::slice::from_ref(v)).map(|c| c.budget_elements()))
                    .collect::<Result<_, _>>()?,
            );
        }
    }
    Ok(match sized.as_slice() {
        [] => (vec![base], cells),
        [ns] => (ns.clone(), cells / ns.len() as f64),
        [ns, more, ..] => {
            let extra = more.iter().map(|n| n.saturating_sub(base)).max().unwrap_or(0);
            (ns.iter().map(|n| n + extra).collect(), cells / ns.len() as f64)
        }
    })
}

pub fn run(args: &ScanArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::sampled_guard::refuse_sampled(&case, "scan")?;
    if args.params.is_empty() || args.params.len() > 2 {
        return Err(CliError::BadArgument(
            "scan takes one or two --param PATH=START:STOP:STEP (or PATH=V1,V2,…)".into(),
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
    let (ns, repeat) = design_elements(&case, &parameters, cells)?;
    let mut estimate = Estimate::scan(&ns, repeat, &speeds, threads(args.jobs));
    if args.response {
        let largest = ns.iter().copied().max().unwrap_or(case.budget_elements());
        let responses = Estimate::sequential(largest, 2.0 * cells * speeds.len() as f64 / threads(args.jobs) as f64);
        estimate = estimate.then(responses);
    }
    estimate.check("scan", args.case.allow_long)?;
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
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports").join(folder));
    check_folder(&dir, args.force)?;
    let scan = with_jobs(args.jobs, || {
        run_scan_with(&case, provenance, &parameters, &speeds, args.response, &|| bar.inc(1))
    })??;
    bar.finish_and_clear();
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
