//! `aerostab compare CASE… [--set-variant NAME:k=v,…]… [--wind …] [--at 1,5,10,20] [--out DIR] [--set k=v]…`

use std::path::PathBuf;

use super::args::CompareArgs;
use super::error::CliError;
use super::speeds::parse_speeds;
use super::{out, with_jobs};
use crate::budget::{threads, Estimate};
use crate::compare::{configuration, parse_variant, sweep_all};
use crate::report::compare_files::{compare_files, CompareReport};
use crate::report::folder::write_folder;
use crate::sweep::default_speeds;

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
    for v in &args.variants {
        let (name, sets) = parse_variant(v).map_err(CliError::BadArgument)?;
        if names.contains(&name) {
            return Err(CliError::BadArgument(format!(
                "--set-variant {v}: the name `{name}` is given to an earlier variant (each variant needs its own name)"
            )));
        }
        names.push(name.clone());
        let mut all = args.overrides.clone();
        all.extend(sets.iter().cloned());
        configs.push(configuration(&args.cases[0], name, all)?);
    }
    if configs.len() < 2 {
        return Err(CliError::BadArgument(
            "compare needs at least two configurations: several CASE files and/or --set-variant NAME:k=v".into(),
        ));
    }
    let speeds = match &args.wind {
        Some(w) => parse_speeds(w).map_err(CliError::BadArgument)?,
        None => configs[0]
            .case
            .sweep
            .as_ref()
            .map(|s| s.wind_speeds.clone())
            .unwrap_or_else(default_speeds),
    };
    let at = match &args.at {
        Some(a) => parse_speeds(a).map_err(CliError::BadArgument)?,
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
        .map(|c| Estimate::sweep(c.case.tether.elements, &speeds, threads(args.jobs)))
        .reduce(Estimate::then)
        .expect("at least two configurations")
        .check("compare", args.allow_long)?;
    let sweeps = with_jobs(args.jobs, || sweep_all(configs, &speeds))?;
    let report = CompareReport::new(&sweeps, &at);
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports").join(format!("compare-{}", sweeps[0].configuration.case.name)));
    write_folder(&dir, &compare_files(&report)?, args.force)?;
    let mut text = String::new();
    for c in &report.configurations {
        let r: Vec<String> = c
            .instability_ranges
            .iter()
            .map(|x| format!("{} {} {:.2}–{:.2} m/s", x.block.as_str(), x.mode, x.from, x.to))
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
    for m in &report.modes {
        text.push_str(&format!(
            "{:<12} {:<20} most damped: {:<20} least damped: {}\n",
            m.block.as_str(),
            m.name,
            m.most_damped.as_deref().unwrap_or("– (equal)"),
            m.least_damped.as_deref().unwrap_or("– (equal)")
        ));
    }
    text.push_str(&format!("report: {}/index.html\n", dir.display()));
    out(&text)?;
    Ok(())
}
