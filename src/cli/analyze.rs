//! `aerostab analyze CASE --wind U [--json FILE] [--export-matrix FILE.npy] [--set k=v]…`

use super::args::AnalyzeArgs;
use super::error::CliError;
use super::out;
use crate::analysis::analyze;
use crate::analysis::payload::{payload_compliance_at, payload_state};
use crate::budget::Estimate;
use crate::model::load_case_recorded;
use crate::report::json::{AnalyzeReport, PayloadReport};
use crate::report::{npy, text, write::write_atomic};

pub fn run(args: &AnalyzeArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::speeds::single("--wind", args.wind)?;
    let count = if args.fd_study {
        1.0 + crate::converge::FD_SCALES.len() as f64
    } else {
        1.0
    };
    Estimate::sequential(case.budget_elements(), count).check("analyze", args.case.allow_long)?;
    let model = crate::trim::system::model_of(&case)?;
    let a = analyze(&model, args.wind, &case.settings)?;
    let mut rendered = text::render_analysis(&provenance.title(&case.name), &a);
    if let (Some(line), Some(end)) = (text::closed_loop_line(&model, &a), rendered.find('\n')) {
        rendered.insert_str(end + 1, &line);
    }
    // `delay_model: sampled`: the sampled-data loop decides the verdict (crate::margins::sampled).
    let sampled = match model.control().filter(|c| c.sampled) {
        Some(_) => crate::margins::sampled::at(&model, &a, &case.settings).transpose()?,
        None => None,
    };
    if let Some(s) = &sampled {
        rendered.push_str(&crate::margins::sampled::text::render(s));
    }
    out(&rendered)?;
    if let Some(path) = &args.json {
        let mut report = AnalyzeReport::recorded(&case, &a, provenance.clone()).with_control(&model, &a);
        if let Some(s) = sampled {
            report = report.with_sampled(s);
        }
        if let Some(state) = payload_state(&case, &a) {
            let compliance = payload_compliance_at(&case, &model, &a);
            report = report.with_payload(PayloadReport::new(&state, compliance.as_ref()), &a);
        }
        write_atomic(path, report.to_json().as_bytes())?;
        out(&format!("\nJSON report: {}\n", path.display()))?;
    }
    if args.fd_study {
        let rows = crate::converge::fd_study(&model, &case, args.wind)?;
        let mut t = String::from("\nFD step study: |λ(h·s) − λ(h)| / |λ(h)| for s =");
        for s in crate::converge::FD_SCALES {
            t.push_str(&format!(" {s:>9}"));
        }
        t.push('\n');
        for r in &rows {
            t.push_str(&format!("  {:<12} {:<20}        ", r.block.as_str(), r.mode));
            for c in &r.relative_change {
                t.push_str(&format!(" {c:>9.1e}"));
            }
            t.push('\n');
        }
        t.push_str("  a plateau (changes near round-off for s around 1) means the step is neither truncation- nor round-off-limited\n");
        out(&t)?;
    }
    if let Some(path) = &args.export_matrix {
        let names = match npy::export_matrix(path, &a, &provenance, &provenance.title(&case.name))? {
            Some(sidecar) => format!("names in {}", sidecar.display()),
            None => "streamed, no names file".into(),
        };
        out(&format!("state matrix: {} ({names})\n", path.display()))?;
    }
    Ok(())
}
