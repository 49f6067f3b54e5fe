//! `aerostab compare CASE… [--set-variant NAME:k=v,…]… [--wind …] [--at 1,5,10,20] [--out DIR] [--set k=v]…`

use std::path::PathBuf;

use super::args::CompareArgs;
use super::error::CliError;
use super::speeds::sweep_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::compare::{configuration, parse_variant, sweep_all};
use crate::report::compare_files::{compare_files, speeds_note, CompareProvenance, CompareReport};
use crate::report::folder::write_folder;

pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let mut configs = vec![];
    for path in &args.cases {
        let c = configuration(path, String::new(), args.overrides.clone())?;
        let label = if configs
            .iter()
            .any(|x: &crate::compare::Configuration| x.case.name == c.case.name)
        {
            format!("{} ({})", c.case.name, configs.len() + 1)
        } else {
            c.case.name.clone()
        };
        configs.push(crate::compare::Configuration { label, ..c });
    }
    let mut names: Vec<String> = vec![];
    let mut variants: Vec<(String, Vec<String>)> = vec![];
    for v in &args.variants {
        let (name, sets) = parse_variant(v).map_err(CliError::BadArgument)?;
        variants.push((name.clone(), sets.clone()));
        if names.contains(&name) {
            return Err(CliError::BadArgument(format!(
                "--set-variant {v}: the name `{name}` is given to an earlier variant (each variant needs its own name)"
            )));
        }
        if let Some(c) = configs.iter().find(|c| c.label == name) {
            return Err(CliError::BadArgument(format!(
                "--set-variant {v}: the name `{name}` is already the label of the configuration from {} (each configuration needs its own label)",
                c.provenance.case_file.as_deref().unwrap_or("a case file")
            )));
        }
        names.push(name.clone());
        let mut all = args.overrides.clone();
        all.extend(sets.iter().cloned());
        configs.push(configuration(&args.cases[0], name, all)?);
    }
    crate::compare::same_system(&configs).map_err(compare_error)?;
    if configs.len() < 2 {
        return Err(CliError::BadArgument(
            "compare needs at least two configurations: several CASE files and/or --set-variant NAME:k=v".into(),
        ));
    }
    let speeds = sweep_speeds("--wind", args.wind.as_deref(), &configs[0].case)?;
    let at: Vec<f64> = match &args.at {
        Some(a) => super::speeds::parse("--at", a)?.into_vec(),
        None => [1.0, 5.0, 10.0, 20.0]
            .into_iter()
            .filter(|u| speeds.contains(u))
            .collect(),
    };
    if let Some(u) = at.iter().find(|u| !speeds.contains(u)) {
        return Err(CliError::BadArgument(format!(
            "--at {}: not one of the sweep's wind speeds",
            crate::format::fmt_num(*u)
        )));
    }
    configs
        .iter()
        .map(|c| Estimate::sweep(c.case.budget_elements(), &speeds, threads(args.jobs)))
        .reduce(Estimate::then)
        .expect("at least two configurations")
        .check("compare", args.allow_long)?;
    let sweeps = with_jobs(args.jobs, || sweep_all(configs, &speeds))?.map_err(compare_error)?;
    let provenance = CompareProvenance::new(&sweeps, &args.overrides, &variants);
    let report = CompareReport::new(&sweeps, &at, provenance);
    // Each comparison its own folder: `compare-` + every label, + the common `--set`s.
    let dir = args.out.clone().unwrap_or_else(|| {
        let labels: Vec<&str> = sweeps.iter().map(|s| s.configuration.label.as_str()).collect();
        let common = crate::model::Provenance {
            case_file: None,
            case_fnv1a64: None,
            overrides: report.provenance.overrides.clone(),
        };
        PathBuf::from("reports").join(common.folder_name(&format!("compare-{}", labels.join("+"))))
    });
    write_folder(&dir, &compare_files(&report)?, args.force)?;
    let mut text = format!("{}\n", report.title);
    for c in &report.configurations {
        let r: Vec<String> = c
            .instability_ranges
            .iter()
            .map(|x| format!("{} {} {}", x.block.as_str(), x.mode, x.describe()))
            .collect();
        text.push_str(&format!(
            "{:<24} {}\n",
            c.label,
            if r.is_empty() {
                "stable".into()
            } else {
                format!("UNSTABLE: {}", r.join("; "))
            }
        ));
    }
    text.push_str(&format!(
        "worst ζ per mode (resolved, non-neutral points above zero wind; closer than Δζ = {} is a tie):\n",
        crate::format::fmt_num(report.zeta_resolution)
    ));
    let mut unresolved_everywhere: Vec<String> = vec![];
    for m in &report.modes {
        let unresolved: Vec<&str> = m
            .rows
            .iter()
            .filter(|r| r.unresolved)
            .map(|r| r.label.as_str())
            .collect();
        if m.ranking.top.is_empty() && !m.rows.is_empty() && unresolved.len() == m.rows.len() {
            // One line for them all below: a chain harmonic no configuration resolves.
            unresolved_everywhere.push(format!("{} {}", m.block.as_str(), m.name));
            continue;
        }
        text.push_str(&format!(
            "{:<12} {:<20} {}{}\n",
            m.block.as_str(),
            m.name,
            m.ranking_text(),
            if unresolved.is_empty() {
                String::new()
            } else {
                format!(" · unresolved in {} (those points not ranked)", unresolved.join(", "))
            }
        ));
        if !m.dropped_speeds.is_empty() && !m.ranking.top.is_empty() {
            text.push_str(&format!("{:<33} {}\n", "", speeds_note(m)));
        }
    }
    if !unresolved_everywhere.is_empty() {
        text.push_str(&format!(
            "not ranked, unresolved in every configuration ({} modes; the HTML lists them too): {}\n",
            unresolved_everywhere.len(),
            unresolved_everywhere.join(", ")
        ));
    }
    text.push_str(&format!("report: {}/index.html\n", dir.display()));
    out(&text)?;
    Ok(())
}

/// A refused comparison: a bad case or model as for any command, a mix of systems as bad
/// input (exit 2).
fn compare_error(e: crate::compare::CompareError) -> CliError {
    match e {
        crate::compare::CompareError::System(e) => CliError::System(e),
        mixed @ crate::compare::CompareError::Mixed { .. } => CliError::BadArgument(mixed.to_string()),
    }
}
