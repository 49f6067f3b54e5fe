//! `aerostab response CASE --wind U [--json FILE] [--csv FILE] [--export-matrix FILE.npy] [--out DIR] [--set k=v]…`
//!
//! Exit 1 when there is no stationary response (a mode is not damped): the message names
//! the mode and its σ; the JSON report and the folder are written first, with that status.

use super::args::ResponseArgs;
use super::error::CliError;
use super::out;
use crate::analysis::analyze;
use crate::budget::Estimate;
use crate::model::load_case_recorded;
use crate::report::folder::write_folder;
use crate::report::response_files::response_files;
use crate::report::response_json::ResponseReport;
use crate::report::response_text::{render_response, response_csv};
use crate::report::{npy, response_export, write::write_atomic};
use crate::response::{respond, Status};

pub fn run(args: &ResponseArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::sampled_guard::refuse_sampled(&case, "response")?;
    super::speeds::single("--wind", args.wind)?;
    Estimate::sequential(case.budget_elements(), 2.0).check("response", args.case.allow_long)?;
    let model = crate::trim::system::model_of(&case)?;
    let a = analyze(&model, args.wind, &case.settings)?;
    let r = respond(&case, &model, &a)?;
    let title = provenance.title(&case.name);
    out(&render_response(&title, &r))?;
    if let Some(path) = &args.json {
        write_atomic(
            path,
            ResponseReport::new(&case, &provenance, &a, &r).to_json().as_bytes(),
        )?;
        out(&format!("\nJSON report: {}\n", path.display()))?;
    }
    if let Some(path) = &args.csv {
        write_atomic(path, response_csv(&r).as_bytes())?;
        out(&format!("CSV table: {}\n", path.display()))?;
    }
    if let Some(path) = &args.export_matrix {
        npy::export_matrix(path, &a, &provenance, &title)?;
        match &r.system {
            Some(system) => {
                let files = response_export::export_response(path, &r, system, &provenance, &title)?;
                let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
                out(&format!("matrices: {} and {}\n", path.display(), names.join(", ")))?;
            }
            None => out(&format!(
                "state matrix: {} (no response system to export: {})\n",
                path.display(),
                r.status.message(r.wind_speed).unwrap_or_default()
            ))?,
        }
    }
    if let Some(dir) = &args.out {
        write_folder(dir, &response_files(&case, &provenance, &a, &r)?, args.force)?;
        out(&format!("report: {}\n", dir.join("index.html").display()))?;
    }
    if let Status::NotStationary { .. } = r.status {
        return Err(CliError::NotStationary(
            r.status.message(r.wind_speed).unwrap_or_default(),
        ));
    }
    Ok(())
}
