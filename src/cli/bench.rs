//! `aerostab bench [CASE] [--elements 10,20,50,100,200] [--sweep-up-to 100]`

use super::args::BenchArgs;
use super::error::CliError;
use super::out;
use crate::bench::bench;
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
    super::error::single_tether(&case, "bench")?;
    let counts: Vec<usize> = args
        .elements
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
