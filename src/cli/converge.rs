//! `aerostab converge CASE --wind U [--elements 5,10,20,40,80] [--json FILE] [--set k=v]…`

use super::args::ConvergeArgs;
use super::error::CliError;
use super::out;
use crate::budget::Estimate;
use crate::converge::converge;
use crate::model::load_case_recorded;
use crate::model::validate::MAX_ELEMENTS;
use crate::report::write::write_atomic;

fn parse_counts(text: &str) -> Result<Vec<usize>, String> {
    let counts: Vec<usize> = text
        .split(',')
        .map(|s| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| format!("--elements {text}: `{s}` is not a whole number"))
        })
        .collect::<Result<_, _>>()?;
    if counts.is_empty() || counts.iter().any(|&n| n == 0 || n > MAX_ELEMENTS) {
        return Err(format!("--elements {text}: counts must be in 1..={MAX_ELEMENTS}"));
    }
    if counts.len() < 2 {
        return Err(format!("--elements {text}: give at least two counts to extrapolate"));
    }
    Ok(counts)
}

fn cell(v: Option<f64>, d: usize) -> String {
    v.map(|x| format!("{x:.d$}")).unwrap_or_else(|| "–".into())
}

pub fn run(args: &ConvergeArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::check_wind(args.wind)?;
    let counts = parse_counts(&args.elements).map_err(CliError::BadArgument)?;
    let mut all = counts.clone();
    all.push(case.tether.elements);
    all.sort_unstable();
    all.dedup();
    all.iter()
        .map(|&n| Estimate::sequential(n, 1.0))
        .reduce(Estimate::then)
        .expect("at least two counts")
        .check("converge", args.case.allow_long)?;
    let c = converge(&case, args.wind, &counts);
    let ns: Vec<usize> = c
        .rows
        .first()
        .map(|r| r.points.iter().map(|p| p.elements).collect())
        .unwrap_or_default();
    let mut text = format!(
        "case {}, U = {} m/s: natural period τ_n [s] (ζ) against the number of elements n (case: n = {})\n{:<12} {:<18}",
        provenance.title(&case.name),
        args.wind,
        c.case_elements,
        "block",
        "mode"
    );
    for n in &ns {
        text.push_str(&format!(" {:>16}", format!("n = {n}")));
    }
    text.push_str(&format!(
        " {:>16} {:>7} {:>12}\n",
        "limit (Richardson)", "order", "error at case n"
    ));
    for r in &c.rows {
        text.push_str(&format!("{:<12} {:<18}", r.block.as_str(), r.mode));
        for p in &r.points {
            text.push_str(&format!(
                " {:>16}",
                format!("{} ({})", cell(p.period_n, 4), cell(p.zeta, 4))
            ));
        }
        text.push_str(&format!(
            " {:>16} {:>7} {:>12}{}\n",
            format!("{} ({})", cell(r.period_limit, 4), cell(r.zeta_limit, 4)),
            cell(r.observed_order, 2),
            r.case_period_error
                .map(|e| format!("{:.3} %", 100.0 * e))
                .unwrap_or_else(|| "–".into()),
            if r.unresolved {
                "  above the chain's resolution (k > n/2)"
            } else {
                ""
            }
        ));
    }
    for (n, why) in &c.failures {
        text.push_str(&format!("n = {n}: no analysis: {why}\n"));
    }
    text.push_str("– : the mode is not found as one mode of that name at that n (mixed, or named twice)\n");
    out(&text)?;
    if let Some(path) = &args.json {
        // The table with where its case came from: `{ "provenance", "title", …the table… }`.
        #[derive(serde::Serialize)]
        struct Recorded<'a, T: serde::Serialize> {
            provenance: &'a crate::model::Provenance,
            title: String,
            #[serde(flatten)]
            table: &'a T,
        }
        let recorded = Recorded {
            provenance: &provenance,
            title: provenance.title(&case.name),
            table: &c,
        };
        write_atomic(
            path,
            serde_json::to_string_pretty(&recorded).expect("serializes").as_bytes(),
        )?;
    }
    Ok(())
}
