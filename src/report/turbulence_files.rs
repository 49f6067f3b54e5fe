//! The files of `aerostab simulate CASE --wind U --turbulence` (the Monte Carlo of
//! [`crate::simulate::turbulence`]): `turbulence.txt` (the table the command prints),
//! `turbulence.json` and `turbulence.csv`.
//!
//! `turbulence.json`: `{ "tool", "provenance", "title", "case", "monte_carlo": { "wind_speed",
//! "settings": {records, duration, interval, seed, intensities}, "step", "fastest_eigenvalue",
//! "burn_in": {seconds, time_constant, slowest, capped, transient_left}, "samples_per_record",
//! "states", "work", "runs": [{ "intensity", "slack_fraction", "outputs": [{ "name", "unit",
//! "trim_value", "lyapunov_rms", "discrete_rms", "discretization_bias", "linear_rms",
//! "nonlinear_rms", "paired_difference", "mean_difference", "normalized_difference" }] }] } }`. Each estimate
//! is `{value, standard_error, ci95}` (ci95 the 95 % half-width); `discretization_bias` and
//! `paired_difference`, `normalized_difference` are null for an output that is not excited
//! (rms 0). Units: the
//! output's (`unit`), times in s, rates in 1/s, relative quantities (bias, paired
//! difference, slack fraction) as fractions.
//!
//! `turbulence.csv`: one row per intensity and output, header
//! `intensity [-],output,unit,trim_value,lyapunov_rms,discrete_rms,discretization_bias [-],linear_rms,linear_rms_se,nonlinear_rms,nonlinear_rms_se,paired_difference [-],paired_difference_se,mean_difference,mean_difference_se,normalized_difference [-],normalized_difference_se,t975`
//! (values in the output's unit unless marked [-]; `_se` the jackknife standard error;
//! the 95 % interval is value ± t975 × se; an empty cell for a null).

use serde::Serialize;

use super::folder::Files;
use super::json::ToolInfo;
use crate::model::{Case, Provenance};
use crate::simulate::turbulence::statistics::t975;
use crate::simulate::turbulence::{Estimate, MonteCarlo, BURN_IN_TIME_CONSTANTS, MAX_BURN_IN};

#[derive(Serialize)]
struct TurbulenceReport<'a> {
    tool: ToolInfo,
    provenance: &'a Provenance,
    title: String,
    case: &'a Case,
    monte_carlo: &'a MonteCarlo,
}

/// Four significant digits, plain or in exponent form.
fn g4(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.3e}")
    }
}

/// `value ± ci95`.
fn pm(e: &Estimate) -> String {
    format!("{} ± {}", g4(e.value), g4(e.ci95))
}

/// A relative estimate in per cent.
fn pct(e: &Estimate) -> String {
    format!("{:+.3} ± {:.3} %", 100.0 * e.value, 100.0 * e.ci95)
}

/// The table `turbulence.txt` holds and the command prints.
pub fn render_turbulence(title: &str, mc: &MonteCarlo) -> String {
    let s = &mc.settings;
    let b = &mc.burn_in;
    let mut t = format!(
        "{title}: nonlinear Monte Carlo in turbulence at U = {} m/s against the linear covariance (common random numbers)\n",
        g4(mc.wind_speed)
    );
    t.push_str(&format!(
        "  N = {} records × T = {} s per intensity, sampled every Δt = {} s ({} samples); seed {}\n",
        s.records,
        g4(s.duration),
        g4(s.interval),
        mc.samples_per_record,
        s.seed
    ));
    t.push_str(&format!(
        "  RK4 at h = {:.4e} s (|λ|max = {:.4} 1/s, h|λ|max ≤ 1), {} augmented states, {:.3e} state-steps\n",
        mc.step, mc.fastest_eigenvalue, mc.states, mc.work
    ));
    t.push_str(&format!(
        "  burn-in {} s per record: {} × τ = {} s ({}){}; transient covariance left {:.1e}\n",
        g4(b.seconds),
        BURN_IN_TIME_CONSTANTS,
        g4(b.time_constant),
        b.slowest,
        if b.capped {
            format!(", CAPPED at {MAX_BURN_IN} s")
        } else {
            String::new()
        },
        b.transient_left
    ));
    t.push_str(&format!(
        "  ± : 95 % interval, t0.975({}) = {:.4} × the jackknife standard error over the records\n",
        s.records - 1,
        t975(s.records - 1)
    ));
    t.push_str("  Lyapunov: sqrt(C P Cᵀ); discrete: the linear RK4 scheme's own stationary rms (bias: discrete/Lyapunov − 1);\n  linear, nonlinear: sample rms about the trim value; paired: rms_nl/rms_lin − 1 over the same noise;\n  mean diff: ⟨y_nl − y_lin⟩ (the nonlinear mean shift); nl part: sqrt(⟨(y_nl − y_lin)²⟩/⟨y_lin²⟩)\n");
    let width = mc
        .runs
        .first()
        .map(|r| r.outputs.iter().map(|o| o.name.chars().count()).max().unwrap_or(6))
        .unwrap_or(6)
        .max(6);
    for run in &mc.runs {
        t.push_str(&format!(
            "\nI_u = {} (slack samples {:.2} %)\n  {:<width$} {:>5} {:>11} {:>11} {:>9} {:>22} {:>22} {:>20} {:>22} {:>20}\n",
            g4(run.intensity),
            100.0 * run.slack_fraction,
            "output",
            "unit",
            "Lyapunov",
            "discrete",
            "bias",
            "linear rms",
            "nonlinear rms",
            "paired",
            "mean diff",
            "nl part"
        ));
        for o in &run.outputs {
            t.push_str(&format!(
                "  {:<width$} {:>5} {:>11} {:>11} {:>9} {:>22} {:>22} {:>20} {:>22} {:>20}\n",
                o.name,
                o.unit,
                g4(o.lyapunov_rms),
                g4(o.discrete_rms),
                o.discretization_bias
                    .map(|x| format!("{x:+.1e}"))
                    .unwrap_or_else(|| "–".into()),
                pm(&o.linear_rms),
                pm(&o.nonlinear_rms),
                o.paired_difference
                    .as_ref()
                    .map(pct)
                    .unwrap_or_else(|| "– (not excited)".into()),
                pm(&o.mean_difference),
                o.normalized_difference
                    .as_ref()
                    .map(|e| format!("{:.3} ± {:.3} %", 100.0 * e.value, 100.0 * e.ci95))
                    .unwrap_or_else(|| "–".into())
            ));
        }
    }
    if mc.runs.len() > 1 {
        t.push_str("\nthe nonlinear part sqrt(⟨(y_nl − y_lin)²⟩/⟨y_lin²⟩) against I_u:\n");
        for (k, o) in mc.runs[0].outputs.iter().enumerate() {
            let values: Vec<String> = mc
                .runs
                .iter()
                .map(|r| {
                    r.outputs[k]
                        .normalized_difference
                        .map(|e| format!("{:.3} %", 100.0 * e.value))
                        .unwrap_or_else(|| "–".into())
                })
                .collect();
            let verdict = match mc.grows(k) {
                Some(true) => "grows",
                Some(false) => "does not grow",
                None => "not excited",
            };
            t.push_str(&format!("  {:<width$} {}  ({verdict})\n", o.name, values.join("  ")));
        }
        let largest: Vec<String> = mc
            .runs
            .iter()
            .zip(mc.largest_difference())
            .map(|(r, (d, name))| format!("I_u = {}: {:.3} % ({name})", g4(r.intensity), 100.0 * d))
            .collect();
        t.push_str(&format!("  largest: {}\n", largest.join("; ")));
    }
    t
}

/// The CSV table.
fn turbulence_csv(mc: &MonteCarlo) -> String {
    let mut csv = String::from("intensity [-],output,unit,trim_value,lyapunov_rms,discrete_rms,discretization_bias [-],linear_rms,linear_rms_se,nonlinear_rms,nonlinear_rms_se,paired_difference [-],paired_difference_se,mean_difference,mean_difference_se,normalized_difference [-],normalized_difference_se,t975\n");
    let t = t975(mc.settings.records - 1);
    let opt = |x: Option<f64>| x.map(|v| v.to_string()).unwrap_or_default();
    for run in &mc.runs {
        for o in &run.outputs {
            csv.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                run.intensity,
                o.name,
                o.unit,
                o.trim_value,
                o.lyapunov_rms,
                o.discrete_rms,
                opt(o.discretization_bias),
                o.linear_rms.value,
                o.linear_rms.standard_error,
                o.nonlinear_rms.value,
                o.nonlinear_rms.standard_error,
                opt(o.paired_difference.map(|e| e.value)),
                opt(o.paired_difference.map(|e| e.standard_error)),
                o.mean_difference.value,
                o.mean_difference.standard_error,
                opt(o.normalized_difference.map(|e| e.value)),
                opt(o.normalized_difference.map(|e| e.standard_error)),
                t
            ));
        }
    }
    csv
}

/// The report folder's files.
pub fn turbulence_files(case: &Case, provenance: &Provenance, mc: &MonteCarlo) -> Files {
    let title = provenance.title(&case.name);
    let report = TurbulenceReport {
        tool: ToolInfo::current(),
        provenance,
        title: title.clone(),
        case,
        monte_carlo: mc,
    };
    let json = serde_json::to_string_pretty(&report).expect("serializes");
    vec![
        ("turbulence.txt".into(), render_turbulence(&title, mc).into_bytes()),
        ("turbulence.json".into(), json.into_bytes()),
        ("turbulence.csv".into(), turbulence_csv(mc).into_bytes()),
    ]
}
