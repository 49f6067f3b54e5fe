//! `aerostab bench [CASE] [--elements 10,20,50,100,200] [--sweep-up-to 100]`; a network
//! case times its own pipeline ([`crate::bench::network`]) at its `network.tether_elements`
//! (or the `--elements` given for it).

use super::args::BenchArgs;
use super::error::CliError;
use super::out;
use crate::bench::{bench, bench_network, network::network_speeds, NetworkBenchRow};
use crate::budget::{threads, Estimate};
use crate::model::load::parse_case;
use crate::model::load_case;

/// The baseline case, for `aerostab bench` without a case file (timings run anywhere).
const BUILT_IN_BASELINE: &str = include_str!("../../cases/baseline.json");

pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    let case = match &args.case {
        Some(path) => load_case(path, &args.overrides)?,
        None => parse_case(
            BUILT_IN_BASELINE,
            "the built-in baseline (cases/baseline.json)",
            &args.overrides,
        )?,
    };
    if args.response {
        let b = crate::bench::response::bench_response(&case, crate::bench::response::RESPONSE_WIND)?;
        return out(&format!(
            "gust response of {} at U = {} m/s ({} states, {} with the filters), median of {} runs:\n  eigen-analysis (every block) {:.2} ms\n  A_a {:.2} ms, C {:.2} ms\n  covariance (modal route + output statistics) {:.2} ms = {:.2} × the eigen-analysis\n  sign route on the whole A_a {:.2} ms\n  Monte Carlo of the maxima {:.1} ms\n  sweep 0…20 m/s: {:.3} s, with the response at every speed {:.3} s (+{:.3} s)\n",
            case.name,
            b.wind_speed,
            b.states,
            b.augmented_states,
            crate::bench::response::RUNS,
            b.eigen_ms,
            b.augmented_matrix_ms,
            b.output_rows_ms,
            b.covariance_ms,
            b.covariance_over_eigen,
            b.sign_route_ms,
            b.maxima_ms,
            b.sweep_s,
            b.sweep_with_response_s,
            b.sweep_with_response_s - b.sweep_s
        ));
    }
    let network = case.network.as_ref().map(|n| n.tether_elements);
    let elements = match (&args.elements, network) {
        (Some(e), _) => e.clone(),
        (None, Some(n)) => n.to_string(),
        (None, None) => "10,20,50,100,200".into(),
    };
    let counts: Vec<usize> = elements
        .split(',')
        .map(|s| {
            s.trim()
                .parse::<usize>()
                .map_err(|_| CliError::BadArgument(format!("--elements: `{s}` is not a whole number")))
        })
        .collect::<Result<_, _>>()?;
    if counts
        .iter()
        .any(|&n| n == 0 || n > crate::model::validate::MAX_ELEMENTS)
    {
        return Err(CliError::BadArgument("--elements: counts must be in 1..=2000".into()));
    }
    if network.is_some() {
        return run_network(&case, &counts, args);
    }
    // Per count: the timed parts (about three analyses), and three timed sweeps up to
    // --sweep-up-to.
    let speeds = crate::sweep::default_speeds();
    counts
        .iter()
        .map(|&n| {
            let timed = Estimate::sequential(n, 3.0);
            if n <= args.sweep_up_to {
                let s = Estimate::sweep(n, &speeds, threads(0));
                timed.then(s).then(s).then(s)
            } else {
                timed
            }
        })
        .reduce(Estimate::then)
        .map_or(Ok(()), |e| e.check("bench", args.allow_long))?;
    let rows = bench(&case, &counts, args.sweep_up_to)?;
    let mut text = format!(
        "case {}, U = 10 m/s (sweeps: 0…20 m/s, 21 speeds, report files rendered, median of 3 runs)\n{:>5} {:>7} {:>9} {:>9} {:>13} {:>10} {:>10} {:>8} {:>10} {:>10} {:>10} {:>10} {:>11} {:>9}\n",
        case.name, "n", "states", "f [µs]", "trim [ms]", "cont. [ms]", "A plain", "A colour", "A/f", "eig long", "eig lat", "λ long", "λ lat", "analysis", "sweep [s] (files)"
    );
    for r in &rows {
        text.push_str(&format!(
            "{:>5} {:>7} {:>9.2} {:>9.2} {:>6.2}/{:<6.2} {:>8.2}ms {:>8.2}ms {:>8.1} {:>8.2}ms {:>8.2}ms {:>8.2}ms {:>8.2}ms {:>9.1}ms {:>9}\n",
            r.elements,
            r.states,
            r.f_eval_us,
            r.trim_ms,
            r.trim_continuation_ms,
            r.trim_continuation_fresh_ms,
            r.matrix_plain_ms,
            r.matrix_coloured_ms,
            r.matrix_coloured_in_f_evals,
            r.eigen_longitudinal_ms,
            r.eigen_lateral_ms,
            r.eigenvalues_longitudinal_ms,
            r.eigenvalues_lateral_ms,
            r.analysis_ms,
            match (r.sweep_s, r.sweep_reports_s) {
                (Some(s), Some(f)) => format!("{s:.3} ({f:.3})"),
                _ => "–".into(),
            }
        ));
    }
    text.push_str(
        "cont.: trim by continuation from U − 1 m/s, reusing its Jacobian / a fresh Jacobian every iteration\neig: eigenvalues and eigenvectors (right and left); λ: eigenvalues only\nA/f: the coloured state matrix in units of one f evaluation (30 colours × 2 evaluations + assembly)\n",
    );
    out(&text)?;
    Ok(())
}

/// The network's timings: the budget at each count's state count, then one table.
fn run_network(case: &crate::model::Case, counts: &[usize], args: &BenchArgs) -> Result<(), CliError> {
    let speeds = network_speeds();
    let at = |n: usize| {
        let mut c = case.clone();
        if let Some(net) = c.network.as_mut() {
            net.tether_elements = n;
        }
        c.budget_elements()
    };
    counts
        .iter()
        .map(|&n| {
            // The passive lengths, the trims and matrices timed: about five analyses.
            let timed = Estimate::sequential(at(n), 5.0);
            if n <= args.sweep_up_to {
                let s = Estimate::sweep(at(n), &speeds, threads(0));
                timed.then(s).then(s).then(s)
            } else {
                timed
            }
        })
        .reduce(Estimate::then)
        .map_or(Ok(()), |e| e.check("bench", args.allow_long))?;
    let rows = bench_network(case, counts, args.sweep_up_to)?;
    out(&network_table(&case.name, &rows))?;
    Ok(())
}

fn network_table(name: &str, rows: &[NetworkBenchRow]) -> String {
    let mut text = format!(
        "case {name} (network), U = {} m/s (sweeps: 0…6 m/s by 0.5, 13 speeds, report files rendered, median of 3 runs)\n",
        crate::bench::network::NETWORK_WIND
    );
    for r in rows {
        text.push_str(&format!(
            "n_t = {}, n_l = {}: {} states{}\n",
            r.tether_elements,
            r.leash_elements,
            r.states,
            if r.passive { " (passive lengths)" } else { "" }
        ));
        text.push_str(&format!("  f                          {:>10.2} µs\n", r.f_eval_us));
        text.push_str(&format!(
            "  model{}  {:>10.2} ms\n",
            if r.passive {
                " (passive lengths)"
            } else {
                " (lengths given)  "
            },
            r.model_ms
        ));
        text.push_str(&format!("  trim, lengths given        {:>10.2} ms\n", r.trim_ms));
        text.push_str(&format!(
            "  trim from scratch, in all  {:>10.2} ms\n",
            r.model_ms + r.trim_ms
        ));
        text.push_str(&format!(
            "  state matrix (h, h/2)      {:>10.2} ms (one coloured matrix {:.2} ms)\n",
            r.state_matrix_ms, r.matrix_coloured_ms
        ));
        for b in &r.blocks {
            text.push_str(&format!(
                "  eigen {:<13} {:>4}  {:>10.2} ms (eigenvalues only {:.2} ms)\n",
                b.kind.as_str(),
                b.states,
                b.eigen_ms,
                b.eigenvalues_ms
            ));
        }
        text.push_str(&format!(
            "  analysis (model built)     {:>10.2} ms (trim, A, eigen, classification; CPU {:.2} ms)\n",
            r.analysis_ms, r.analysis_cpu_ms
        ));
        text.push_str(&format!(
            "  sweep 0…6 m/s              {:>10}\n",
            match (r.sweep_s, r.sweep_reports_s, r.sweep_cpu_s) {
                (Some(s), Some(f), Some(c)) => format!("{s:.3} s (files {f:.3} s; CPU {c:.3} s, all threads)"),
                _ => "–".into(),
            }
        ));
    }
    text
}
