//! `aerostab sweep CASE [--wind 0:20:1] [--out DIR] [--all-modes] [--force] [--set k=v]…`

use std::path::PathBuf;

use super::args::SweepArgs;
use super::error::CliError;
use super::speeds::sweep_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::model::load_case_recorded;
use crate::report::added_mass_forms::{form_name, other_form};
use crate::report::folder::write_folder;
use crate::report::plot::shapes::SweepShapes;
use crate::report::sweep_files::{stability_summary, sweep_files_with_figures};
use crate::report::sweep_json::SweepReport;
use crate::sweep::run_sweep;

pub fn run(args: &SweepArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::sampled_guard::refuse_sampled(&case, "sweep")?;
    let speeds = sweep_speeds("--wind", args.wind.as_deref(), &case)?;
    let one = Estimate::sweep(case.budget_elements(), &speeds, threads(args.jobs));
    // A network's streamlined aerostat is swept in both added-mass forms (below), the first
    // sweep held while the second runs.
    let both_forms = case.network.is_some() && case.aerostat.is_some();
    let estimate = if both_forms {
        Estimate {
            bytes: 2.0 * one.bytes,
            ..one.then(one)
        }
    } else {
        one
    };
    estimate.check("sweep", args.case.allow_long)?;
    let model = crate::trim::system::model_of(&case)?;
    let sweep = with_jobs(args.jobs, || run_sweep(&model, &speeds, &case.settings))?;
    let folder = provenance.folder_name(&case.name);
    let mut report = SweepReport::recorded(&case, &sweep, provenance.clone());
    // A network's streamlined aerostat: the same sweep in the other added-mass form
    // (MODEL.md sections 5.1 and 13), reported side by side.
    if let (Some(_), Some(aerostat)) = (&case.network, &case.aerostat) {
        let mut other = case.clone();
        let form = other_form(aerostat.added_mass.form);
        other.aerostat.as_mut().expect("checked above").added_mass.form = form;
        let other_model = crate::trim::system::model_of(&other)?;
        let other_sweep = with_jobs(args.jobs, || run_sweep(&other_model, &speeds, &other.settings))?;
        report = report.with_added_mass_forms(&SweepReport::recorded(&other, &other_sweep, provenance));
    }
    // A modified case never lands in (and replaces) the unmodified case's folder.
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports").join(folder));
    let shapes = SweepShapes::of(&model, &sweep);
    let responses = if args.response {
        Some(with_jobs(args.jobs, || {
            crate::sweep::responses::sweep_responses(&case, &model, &sweep, crate::response::Maxima::RiceOnly)
        })?)
    } else {
        None
    };
    let figures = match &responses {
        Some(r) => crate::report::response_sweep::rms_figure(&report.title, r)?
            .into_iter()
            .collect(),
        None => vec![],
    };
    let mut files = sweep_files_with_figures(&report, &shapes, args.all_modes, figures)?;
    if let Some(r) = &responses {
        files.extend(crate::report::response_sweep::response_sweep_files(r));
    }
    write_folder(&dir, &files, args.force)?;
    let mut text = format!(
        "case {}: {} wind speeds from {} to {} m/s\n",
        report.title,
        speeds.len(),
        speeds[0],
        speeds[speeds.len() - 1]
    );
    text.push_str(&stability_summary(&report));
    text.push('\n');
    for p in report.points.iter().filter(|p| !p.is_analyzed()) {
        text.push_str(&format!("{}\n", p.reason.as_deref().unwrap_or("no trim")));
    }
    text.push_str(&warning_lines(&report));
    text.push_str("least damped (resolved modes only: an unresolved chain harmonic is never ranked):\n");
    for l in &report.least_damped {
        text.push_str(&least_damped_line("  ", l));
    }
    text.push_str(&added_mass_lines(&report));
    if let Some(responses) = &responses {
        text.push_str(&response_lines(responses));
    }
    text.push_str(&format!("report: {}/index.html\n", dir.display()));
    out(&text)?;
    Ok(())
}

/// One line per validity-warning kind seen at the trims of the sweep, with the speeds it
/// applies to: "warning: overload (safety factor < 1) at U = 13–20 m/s (8 speeds)".
pub fn warning_lines(report: &SweepReport) -> String {
    use crate::trim::WarningKind;
    let mut kinds: Vec<(WarningKind, Vec<f64>)> = vec![];
    for p in &report.points {
        for w in p.trim.iter().flat_map(|t| &t.validity_warnings) {
            match kinds.iter_mut().find(|(k, _)| *k == w.kind) {
                Some((_, at)) if at.contains(&p.wind_speed) => {}
                Some((_, at)) => at.push(p.wind_speed),
                None => kinds.push((w.kind, vec![p.wind_speed])),
            }
        }
    }
    let mut text = String::new();
    for (kind, at) in kinds {
        let what = match kind {
            WarningKind::Overload => "overload (safety factor < 1)".to_string(),
            k => k.as_str().replace('_', " "),
        };
        let (lo, hi) = at
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &u| (a.min(u), b.max(u)));
        let range = if at.len() == 1 {
            format!("U = {} m/s (1 speed)", crate::format::fmt_num(lo))
        } else {
            format!(
                "U = {}–{} m/s ({} speeds)",
                crate::format::fmt_num(lo),
                crate::format::fmt_num(hi),
                at.len()
            )
        };
        text.push_str(&format!("warning: {what} at {range}\n"));
    }
    text
}

/// Both added-mass forms (network cases with a streamlined aerostat): each form's
/// instability ranges and least-damped mode per speed, and the verdict; empty otherwise.
pub fn added_mass_lines(report: &SweepReport) -> String {
    let Some(forms) = &report.added_mass_forms else {
        return String::new();
    };
    let mut text = String::from("added-mass forms (aerostat.added_mass.form, MODEL.md section 5.1):\n");
    for f in &forms.forms {
        let run = if f.as_run { " (as run)" } else { "" };
        let ranges: Vec<String> = f
            .instability_ranges
            .iter()
            .map(|r| format!("{} {} {}", r.block.as_str(), r.mode, r.describe()))
            .collect();
        let ranges = if ranges.is_empty() {
            "no mode unstable".to_string()
        } else {
            format!("UNSTABLE: {}", ranges.join("; "))
        };
        text.push_str(&format!("  {}{run}: {ranges}\n", form_name(f.form)));
        if f.as_run {
            text.push_str("    least damped: as listed above\n");
            continue;
        }
        for l in &f.least_damped {
            text.push_str(&least_damped_line("    ", l));
        }
    }
    text.push_str(&format!(
        "{}{}\n",
        if forms.differs { "WARNING: " } else { "" },
        forms.statement
    ));
    text
}

/// One least-damped row of the text output, after `indent`.
fn least_damped_line(indent: &str, l: &crate::report::sweep_json::LeastDampedRecord) -> String {
    format!(
        "{indent}U = {:>5} m/s  {:<12} {:<22} ζ = {:.4}\n",
        l.wind_speed,
        l.block.as_str(),
        l.mode,
        l.zeta
    )
}

/// One line per speed of `sweep --response`: the status, or the largest displacement rms.
fn response_lines(responses: &[crate::sweep::responses::SweepResponse]) -> String {
    let mut t = String::from("gust response (response.csv, rms.svg):\n");
    for s in responses {
        let u = crate::format::fmt_num(s.wind_speed);
        match &s.response {
            Some(r) => match r.status.message(s.wind_speed) {
                Some(m) => t.push_str(&format!("  {m}\n")),
                None => {
                    let top = r
                        .outputs
                        .iter()
                        .filter(|o| o.unit == "m")
                        .max_by(|a, b| a.rms.total_cmp(&b.rms).then_with(|| b.name.cmp(&a.name)));
                    if let Some(o) = top {
                        t.push_str(&format!(
                            "  U = {u} m/s: largest displacement rms {} = {} m\n",
                            o.name,
                            crate::format::fmt_num(o.rms)
                        ));
                    }
                }
            },
            None => t.push_str(&format!(
                "  U = {u} m/s: {}\n",
                s.reason.as_deref().unwrap_or("no response")
            )),
        }
    }
    t
}
