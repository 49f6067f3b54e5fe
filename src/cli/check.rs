//! `aerostab check [CASE|DIR]… [--json FILE] [--set k=v]…`: run every case's checks and
//! the automatic analytic ones; exit 0 when all pass, 1 when any fails, 2 on bad input
//! (also: more than [`MAX_CASE_FILES`] case files, or one larger than 4 MiB).

use std::path::PathBuf;

use super::args::CheckArgs;
use super::error::CliError;
use super::out;
use crate::budget::Estimate;
use crate::check::{run_checks, CheckResult};
use crate::model::load_case;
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

fn fmt(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.4}")).unwrap_or_else(|| "–".into())
}

pub fn run(args: &CheckArgs) -> Result<(), CliError> {
    let paths = if args.cases.is_empty() {
        vec![PathBuf::from("cases")]
    } else {
        args.cases.clone()
    };
    let mut cases = vec![];
    for f in case_files(&paths)? {
        cases.push(load_case(&f, &args.overrides)?);
    }
    cases
        .iter()
        .map(|c| {
            let mut speeds: Vec<f64> = c.checks.iter().map(|k| k.wind_speed).collect();
            speeds.sort_by(f64::total_cmp);
            speeds.dedup();
            // The case's check speeds, then the two analytic checks at zero wind.
            Estimate::sequential(c.tether.elements, speeds.len() as f64 + 2.0)
        })
        .reduce(Estimate::then)
        .map_or(Ok(()), |e| e.check("check", args.allow_long))?;
    let results: Vec<CheckResult> = cases.iter().flat_map(run_checks).collect();
    let mut sources: Vec<(String, String)> = vec![];
    let mut text = format!(
        "{:<16} {:<72} {:>10} {:>10} {:>10} {:>8} {:>4}  result\n",
        "case", "check", "expected", "got", "deviation", "tol.", "src"
    );
    for r in &results {
        let key = (r.source.clone(), r.note.clone());
        let src = match sources.iter().position(|s| *s == key) {
            Some(k) => k + 1,
            None => {
                sources.push(key);
                sources.len()
            }
        };
        let verdict = if r.passed {
            "PASS".to_string()
        } else {
            format!(
                "FAIL{}",
                r.reason.as_ref().map(|w| format!(": {w}")).unwrap_or_default()
            )
        };
        text.push_str(&format!(
            "{:<16} {:<72} {:>10} {:>10} {:>10} {:>8} {:>4}  {verdict}\n",
            r.case,
            r.check,
            fmt(Some(r.expected).filter(|e| e.is_finite())),
            fmt(r.got),
            fmt(r.deviation),
            r.tolerance,
            format!("[{src}]")
        ));
    }
    text.push_str("sources:\n");
    for (k, (source, note)) in sources.iter().enumerate() {
        text.push_str(&format!(
            "  [{}] {source}{}\n",
            k + 1,
            if note.is_empty() {
                String::new()
            } else {
                format!(" — {note}")
            }
        ));
    }
    let failed = results.iter().filter(|r| !r.passed).count();
    text.push_str(&format!("{} passed, {failed} failed\n", results.len() - failed));
    out(&text)?;
    if let Some(path) = &args.json {
        let json = serde_json::to_string_pretty(&results).expect("check results serialize");
        write_atomic(path, json.as_bytes())?;
    }
    if failed > 0 {
        return Err(CliError::ChecksFailed {
            failed,
            total: results.len(),
        });
    }
    Ok(())
}
