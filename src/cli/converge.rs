//! `aerostab converge CASE --wind U [--elements 5,10,20,40,80] [--drag-lumping both|element_mean|node]
//! [--json FILE] [--set k=v]…`: one table per drag lumping. A network case (NETWORK.md):
//! n is `network.tether_elements` (the leash scaled with it), one table (its lines lump
//! drag by element mean), the network's mode names per block.

use super::args::ConvergeArgs;
use super::error::CliError;
use super::out;
use crate::budget::Estimate;
use crate::converge::{converge, own_elements, with_elements, LumpingStudy};
use crate::model::case::DragLumping;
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
    if let Some(n) = counts
        .iter()
        .enumerate()
        .find_map(|(i, n)| counts[..i].contains(n).then_some(n))
    {
        return Err(format!(
            "--elements {text}: each count must be given once ({n} is repeated)"
        ));
    }
    if counts.len() < 2 {
        return Err(format!(
            "--elements {text}: give at least two distinct counts to extrapolate"
        ));
    }
    Ok(counts)
}

fn parse_lumpings(text: &str) -> Result<Vec<DragLumping>, String> {
    match text {
        "both" => Ok(vec![DragLumping::ElementMean, DragLumping::Node]),
        "element_mean" => Ok(vec![DragLumping::ElementMean]),
        "node" => Ok(vec![DragLumping::Node]),
        _ => Err(format!(
            "--drag-lumping {}: must be `both`, `element_mean` or `node`",
            crate::model::error::clip(text)
        )),
    }
}

fn cell(v: Option<f64>, d: usize) -> String {
    v.map(|x| format!("{x:.d$}")).unwrap_or_else(|| "–".into())
}

pub fn run(args: &ConvergeArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    super::sampled_guard::refuse_sampled(&case, "converge")?;
    super::speeds::single("--wind", args.wind)?;
    let counts = parse_counts(&args.elements).map_err(CliError::BadArgument)?;
    let lumpings = parse_lumpings(&args.drag_lumping).map_err(CliError::BadArgument)?;
    let network = case.network.is_some();
    if network && !lumpings.contains(&DragLumping::ElementMean) {
        return Err(CliError::BadArgument(format!(
            "--drag-lumping {}: a network's lines lump drag by element mean only; use `element_mean` or `both`",
            args.drag_lumping
        )));
    }
    // A network runs one lumping; its passive lengths cost about one more analysis per count.
    let per_count = if network { 2.0 } else { lumpings.len() as f64 };
    let mut all = counts.clone();
    all.push(own_elements(&case));
    all.sort_unstable();
    all.dedup();
    all.iter()
        .map(|&n| {
            let elements = with_elements(&case, n, DragLumping::ElementMean).budget_elements();
            Estimate::sequential(elements, per_count)
        })
        .reduce(Estimate::then)
        .expect("at least two counts")
        .check("converge", args.case.allow_long)?;
    let c = converge(&case, args.wind, &counts, &lumpings);
    let mut text = String::new();
    for st in &c.studies {
        if network {
            let leash: Vec<String> = c.leash_elements.iter().map(|(n, l)| format!("{n} → {l}")).collect();
            text.push_str(&format!(
                "case {}, U = {} m/s, network (drag lumped by element mean): natural period τ_n [s] (ζ) against the ground tethers' element count n = network.tether_elements (case: n = {}); the leash scales with it (network.leash.elements, at least 2: {})\n",
                provenance.title(&case.name),
                args.wind,
                c.case_elements,
                leash.join(", ")
            ));
        } else {
            text.push_str(&format!(
                "case {}, U = {} m/s, tether.drag_lumping = {}{}: natural period τ_n [s] (ζ) against the number of elements n (case: n = {})\n",
                provenance.title(&case.name),
                args.wind,
                st.drag_lumping.as_str(),
                if st.drag_lumping == c.case_drag_lumping { " (the case's)" } else { "" },
                c.case_elements
            ));
        }
        table(&mut text, st);
        text.push('\n');
    }
    text.push_str("– : the mode is not found as one mode of that name at that n (mixed, or named twice)\n");
    text.push_str(
        "error at case n: |τ_n − τ∞|/τ∞, (ζ − ζ∞)/ζ∞; expected: the chain's error bound for a harmonic (ω, ζ; modes/discretization.rs)\n",
    );
    out(&text)?;
    if let Some(path) = &args.json {
        // The study with where its case came from: `{ "provenance", "title", …the study… }`.
        #[derive(serde::Serialize)]
        struct Recorded<'a, T: serde::Serialize> {
            provenance: &'a crate::model::Provenance,
            title: String,
            #[serde(flatten)]
            study: &'a T,
        }
        let recorded = Recorded {
            provenance: &provenance,
            title: provenance.title(&case.name),
            study: &c,
        };
        write_atomic(
            path,
            serde_json::to_string_pretty(&recorded).expect("serializes").as_bytes(),
        )?;
    }
    Ok(())
}

fn percent(v: Option<f64>) -> String {
    v.map(|e| format!("{:.2} %", 100.0 * e)).unwrap_or_else(|| "–".into())
}

fn table(text: &mut String, st: &LumpingStudy) {
    let ns: Vec<usize> = st
        .rows
        .first()
        .map(|r| r.points.iter().map(|p| p.elements).collect())
        .unwrap_or_default();
    // Columns as wide as the longest block and mode name (at least the single tether's).
    let bw = st
        .rows
        .iter()
        .map(|r| r.block.as_str().len())
        .max()
        .unwrap_or(0)
        .max(12);
    let mw = st
        .rows
        .iter()
        .map(|r| r.mode.chars().count())
        .max()
        .unwrap_or(0)
        .max(18);
    text.push_str(&format!("{:<bw$} {:<mw$}", "block", "mode"));
    for n in &ns {
        text.push_str(&format!(" {:>16}", format!("n = {n}")));
    }
    text.push_str(&format!(
        " {:>18} {:>6} {:>20} {:>18}\n",
        "limit (Richardson)", "order", "error at case n τ, ζ", "expected ω, ζ"
    ));
    for r in &st.rows {
        text.push_str(&format!("{:<bw$} {:<mw$}", r.block.as_str(), r.mode));
        for p in &r.points {
            text.push_str(&format!(
                " {:>16}",
                format!("{} ({})", cell(p.period_n, 4), cell(p.zeta, 4))
            ));
        }
        text.push_str(&format!(
            " {:>18} {:>6} {:>20} {:>18}{}\n",
            format!("{} ({})", cell(r.period_limit, 4), cell(r.zeta_limit, 4)),
            cell(r.observed_order, 2),
            format!("{}, {}", percent(r.case_period_error), percent(r.case_zeta_error)),
            r.expected_error
                .map(|e| format!("{}, {}", percent(Some(e.omega)), percent(e.zeta)))
                .unwrap_or_else(|| "–".into()),
            if r.unresolved {
                "  unresolved (expected error above settings.modes.max_discretization_error)"
            } else {
                ""
            }
        ));
    }
    for (n, why) in &st.failures {
        text.push_str(&format!("n = {n}: no analysis: {why}\n"));
    }
}
