//! `aerostab sweep CASE [--wind 0:20:1] [--out DIR] [--all-modes] [--force] [--set k=v]…`

use std::path::PathBuf;

use super::args::SweepArgs;
use super::error::CliError;
use super::speeds::parse_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::model::{load_case_recorded, Model};
use crate::report::folder::write_folder;
use crate::report::plot::shapes::SweepShapes;
use crate::report::sweep_files::{stability_summary, sweep_files_with_shapes};
use crate::report::sweep_json::SweepReport;
use crate::sweep::{default_speeds, run_sweep};

pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    let speeds = match &args.wind {
        Some(w) => parse_speeds(w).map_err(CliError::BadArgument)?,
        None => case
            .sweep
            .as_ref()
            .map(|s| s.wind_speeds.clone())
            .unwrap_or_else(default_speeds),
    };
    Estimate::sweep(case.tether.elements, &speeds, threads(args.jobs)).check("sweep", args.case.allow_long)?;
    let model = Model::from_case(&case);
    let sweep = with_jobs(args.jobs, || run_sweep(&model, &speeds, &case.settings))?;
    let folder = provenance.folder_name(&case.name);
    let report = SweepReport::recorded(&case, &sweep, provenance);
    // A modified case never lands in (and replaces) the unmodified case's folder.
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports").join(folder));
    let shapes = SweepShapes::of(&model, &sweep);
    write_folder(
        &dir,
        &sweep_files_with_shapes(&report, &shapes, args.all_modes)?,
        args.force,
    )?;
    let mut text = format!(
        "case {}: {} wind speeds from {} to {} m/s\n",
        report.title,
        speeds.len(),
        speeds[0],
        speeds[speeds.len() - 1]
    );
    text.push_str(&stability_summary(&report));
    text.push('\n');
    for p in report.points.iter().filter(|p| p.status != "analyzed") {
        text.push_str(&format!("{}\n", p.reason.as_deref().unwrap_or("no trim")));
    }
    text.push_str("least damped (resolved modes only: an unresolved chain harmonic is never ranked):\n");
    for l in &report.least_damped {
        text.push_str(&format!(
            "  U = {:>5} m/s  {:<12} {:<22} ζ = {:.4}\n",
            l.wind_speed,
            l.block.as_str(),
            l.mode,
            l.zeta
        ));
    }
    text.push_str(&format!("report: {}/index.html\n", dir.display()));
    out(&text)?;
    Ok(())
}
