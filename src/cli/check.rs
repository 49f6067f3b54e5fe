//! `aerostab check [CASE|DIR]… [--json FILE] [--set k=v]… [--fail-on-unstable]`: run
//! every case's checks and the automatic analytic ones ([`crate::check`]); exit 0 when all
//! pass, 1 when any fails, 2 on bad input (a check naming an unknown mode or field, a bad
//! `--set`, more than [`MAX_CASE_FILES`] case files, or one larger than 4 MiB) — every case
//! is read and validated before any analysis runs. The text table is
//! [`crate::check::table`]; the JSON output (each case file's
//! [`crate::model::Provenance`], as every report records it, the summary and every result) is documented in [`crate::check::document`].

use std::path::PathBuf;

use super::args::CheckArgs;
use super::error::CliError;
use super::out;
use crate::budget::{threads, Estimate};
use crate::check::document::{CheckDocument, Input};
use crate::check::{reference_speeds, run_checks, stability_checks, sweep_speeds, table, CheckResult};
use crate::model::load_case_recorded;
use crate::report::write::write_atomic;

/// At most this many case files in one `check` (each read up to
/// [`crate::model::load::MAX_CASE_BYTES`]).
pub const MAX_CASE_FILES: usize = 10_000;

fn too_many() -> CliError {
    CliError::BadArgument(format!(
        "check: at most {MAX_CASE_FILES} case files at once (folders included); give fewer or split the folder"
    ))
}

fn case_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>, CliError> {
    let mut files = vec![];
    for p in paths {
        if p.is_dir() {
            let mut in_dir: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|e| CliError::BadArgument(format!("{}: {e}", p.display())))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| f.extension().and_then(|x| x.to_str()) == Some("json"))
                .take(MAX_CASE_FILES + 1 - files.len())
                .collect();
            if files.len() + in_dir.len() > MAX_CASE_FILES {
                return Err(too_many());
            }
            in_dir.sort();
            if in_dir.is_empty() {
                return Err(CliError::BadArgument(format!(
                    "{}: no case files (*.json)",
                    p.display()
                )));
            }
            files.extend(in_dir);
        } else {
            files.push(p.clone());
        }
        if files.len() > MAX_CASE_FILES {
            return Err(too_many());
        }
    }
    Ok(files)
}

pub fn run(args: &CheckArgs) -> Result<(), CliError> {
    let paths = if args.cases.is_empty() {
        vec![PathBuf::from("cases")]
    } else {
        args.cases.clone()
    };
    let mut cases = vec![];
    let mut inputs = vec![];
    for f in case_files(&paths)? {
        let (case, provenance) = load_case_recorded(&f, &args.overrides)?;
        inputs.push(Input {
            case: case.name.clone(),
            provenance,
        });
        cases.push(case);
    }
    cases
        .iter()
        .map(|c| {
            // The reference checks' speeds, the two analytic analyses at zero wind, and
            // the one sweep of the stability checks.
            let n = c.budget_elements();
            let single = Estimate::sequential(n, reference_speeds(c).len() as f64 + 2.0);
            let speeds = sweep_speeds(&stability_checks(c, args.fail_on_unstable));
            if speeds.is_empty() {
                single
            } else {
                single.then(Estimate::sweep(n, &speeds, threads(0)))
            }
        })
        .reduce(Estimate::then)
        .map_or(Ok(()), |e| e.check("check", args.allow_long))?;
    let results: Vec<CheckResult> = cases
        .iter()
        .flat_map(|c| run_checks(c, args.fail_on_unstable))
        .collect();
    out(&table::render(&results))?;
    if let Some(path) = &args.json {
        let json = CheckDocument::new(&inputs, args.fail_on_unstable, &results).to_json();
        write_atomic(path, json.as_bytes())?;
    }
    let failed = results.iter().filter(|r| !r.passed).count();
    if failed > 0 {
        return Err(CliError::ChecksFailed {
            failed,
            total: results.len(),
        });
    }
    Ok(())
}
