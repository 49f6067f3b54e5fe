//! `aerostab check`: statements a user (or CI) can verify about each case —
//! - the case's own `checks` (schema: [`crate::model::check_spec`]): reference values of
//!   named modes (e.g. thesis Table 3.2, with source and tolerance, [`reference`]) and
//!   stability over wind-speed ranges ([`stability`]);
//! - with `--fail-on-unstable`, "no unstable mode over the case's default sweep"
//!   (`sweep.wind_speeds`, else 0, 1, …, 20 m/s) for every case;
//! - the automatic analytic checks of MODEL.md section 12 at zero wind ([`reference`]),
//!   and a failed check for every analysis whose stability verdict is undetermined.
//!
//! The reference checks analyse each distinct speed once; all the stability checks of a
//! case share one sweep over the union of their speeds (so `check cases/` stays fast).
//! The results are [`CheckResult`]s; the text table is [`table`], the JSON document
//! [`document`].

pub mod document;
pub mod error;
pub mod reference;
pub mod result;
pub mod stability;
pub mod table;

use crate::analysis::{analyze, Analysis};
use crate::format::fmt_num;
use crate::model::check_spec::{grid, Check, Demand};
use crate::model::state::BlockKind::{Lateral, Longitudinal};
use crate::model::Case;
use crate::sweep::{default_speeds, run_sweep};
pub use error::CheckError;
pub use reference::POINT_MASS_TOLERANCE_PCT;
use reference::{analytic, evaluate, label, undetermined, Expectation};
pub use result::CheckResult;
use stability::StabilityCheck;

/// The analysis of a case [`run_checks`] has validated.
fn run(case: &Case, u: f64) -> Result<Analysis, CheckError> {
    let model = crate::trim::system::model_of(case).map_err(|source| CheckError::System {
        case: case.name.clone(),
        source,
    })?;
    analyze(&model, u, &case.settings).map_err(|source| CheckError::Analysis {
        case: case.name.clone(),
        wind_speed: u,
        rotation_frozen: case.aerostat.as_ref().is_some_and(|a| a.freeze_rotation),
        source,
    })
}

/// The distinct speeds of a case's reference checks, increasing.
pub fn reference_speeds(case: &Case) -> Vec<f64> {
    let mut speeds: Vec<f64> = case
        .checks
        .iter()
        .filter_map(|c| match c.resolve("") {
            Ok(Check::Reference { wind_speed, .. }) => Some(wind_speed),
            _ => None,
        })
        .collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup_by(|a, b| a.total_cmp(b).is_eq());
    speeds
}

fn stability_label(demand: Demand, from: f64, to: f64, step: f64) -> String {
    let over = format!(
        "over U ∈ [{}, {}] m/s (step {})",
        fmt_num(from),
        fmt_num(to),
        fmt_num(step)
    );
    match demand {
        Demand::NoUnstable => format!("no unstable mode {over}"),
        Demand::MinZeta(z) => format!("least-damped resolved ζ ≥ {} {over}", fmt_num(z)),
    }
}

/// The `--fail-on-unstable` check: no unstable mode over the case's default sweep.
fn default_sweep_check(case: &Case) -> StabilityCheck {
    let mut speeds = case
        .sweep
        .as_ref()
        .map(|s| s.wind_speeds.clone())
        .unwrap_or_else(default_speeds);
    speeds.sort_by(f64::total_cmp);
    speeds.dedup_by(|a, b| a.total_cmp(b).is_eq());
    let (a, b) = (
        speeds.first().copied().unwrap_or(0.0),
        speeds.last().copied().unwrap_or(0.0),
    );
    StabilityCheck {
        demand: Demand::NoUnstable,
        label: format!(
            "no unstable mode over the default sweep U ∈ [{}, {}] m/s ({} speeds)",
            fmt_num(a),
            fmt_num(b),
            speeds.len()
        ),
        speeds,
        step: None,
        source: "--fail-on-unstable".into(),
        note: "the case's sweep.wind_speeds, else 0, 1, …, 20 m/s".into(),
    }
}

/// Every stability check of a case, in order: its own, then `--fail-on-unstable`'s.
pub fn stability_checks(case: &Case, fail_on_unstable: bool) -> Vec<StabilityCheck> {
    let mut out: Vec<StabilityCheck> = case
        .checks
        .iter()
        .filter_map(|c| match c.resolve("") {
            Ok(Check::Stability { demand, from, to, step }) => Some(StabilityCheck {
                demand,
                speeds: grid(from, to, step),
                step: Some(step),
                label: stability_label(demand, from, to, step),
                source: c.source.clone(),
                note: c.note.clone(),
            }),
            _ => None,
        })
        .collect();
    if fail_on_unstable {
        out.push(default_sweep_check(case));
    }
    out
}

/// The one sweep's speeds: the union of the checks' speeds, increasing.
pub fn sweep_speeds(checks: &[StabilityCheck]) -> Vec<f64> {
    let mut speeds: Vec<f64> = checks.iter().flat_map(|c| c.speeds.iter().copied()).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup_by(|a, b| a.total_cmp(b).is_eq());
    speeds
}

/// Every check of a case: its own (in the file's order), `--fail-on-unstable`'s, then the
/// automatic analytic ones and the undetermined analyses.
/// A case that is not valid ([`Model::from_case`]) is one failed `invalid` result naming
/// every problem, and nothing is analysed.
pub fn run_checks(case: &Case, fail_on_unstable: bool) -> Vec<CheckResult> {
    let model = match crate::trim::system::model_of(case) {
        Ok(model) => model,
        Err(e) => {
            let mut r = CheckResult::new(&case.name, "case".into(), "invalid", String::new(), String::new());
            r.reason = Some(e.to_string());
            return vec![r];
        }
    };
    let mut cache: Vec<(f64, Result<Analysis, CheckError>)> =
        reference_speeds(case).into_iter().map(|u| (u, run(case, u))).collect();
    let stability = stability_checks(case, fail_on_unstable);
    let sweep = (!stability.is_empty()).then(|| run_sweep(&model, &sweep_speeds(&stability), &case.settings));
    let mut pending = stability.iter();
    let mut results = vec![];
    for (i, c) in case.checks.iter().enumerate() {
        match c.resolve(&format!("checks.{i}")) {
            Ok(Check::Reference {
                block,
                mode,
                wind_speed,
                expected,
                tolerance,
            }) => {
                let a = &cache
                    .iter()
                    .find(|(u, _)| u.total_cmp(&wind_speed).is_eq())
                    .expect("every reference speed is analysed above")
                    .1;
                for (quantity, value) in expected {
                    let e = Expectation {
                        block,
                        mode: &mode,
                        wind_speed,
                        quantity,
                        expected: value,
                        tolerance,
                        kind: "reference",
                        label: label(block, &mode, quantity, wind_speed),
                        source: c.source.clone(),
                        note: c.note.clone(),
                    };
                    results.push(evaluate(&case.name, a, e));
                }
            }
            Ok(Check::Stability { .. }) => {
                if let (Some(s), Some(sweep)) = (pending.next(), &sweep) {
                    results.push(stability::evaluate(&case.name, sweep, s));
                }
            }
            Err(problems) => {
                // Unreachable for a loaded case (its checks are validated), never silent.
                let mut r = CheckResult::new(
                    &case.name,
                    format!("checks.{i}"),
                    "invalid",
                    c.source.clone(),
                    c.note.clone(),
                );
                let list: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
                r.reason = Some(list.join("; "));
                results.push(r);
            }
        }
    }
    if let Some(sweep) = &sweep {
        for s in pending {
            results.push(stability::evaluate(&case.name, sweep, s));
        }
    }
    // The analytic references of MODEL.md section 12 are the single tether's.
    let Some((aerostat, _)) = case.single_tether() else {
        cache.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (u, a) in &cache {
            if let Some(r) = undetermined(&case.name, *u, a, "") {
                results.push(r);
            }
        }
        return results;
    };
    let mut frozen = case.clone();
    if let Some(a) = frozen.aerostat.as_mut() {
        a.freeze_rotation = true;
    }
    let free = if aerostat.freeze_rotation {
        None
    } else {
        Some(run(case, 0.0))
    };
    let frozen = run(&frozen, 0.0);
    let point_mass = [
        (Longitudinal, "pendulum"),
        (Lateral, "pendulum"),
        (Longitudinal, "axial_spring"),
        (Longitudinal, "tether_harmonic_1"),
        (Longitudinal, "tether_harmonic_2"),
        (Lateral, "tether_harmonic_1"),
        (Lateral, "tether_harmonic_2"),
    ];
    for (block, mode) in point_mass {
        results.push(analytic(
            &case.name,
            &frozen,
            block,
            mode,
            "point-mass limit (rotation frozen)",
        ));
    }
    if let Some(free) = &free {
        for (block, mode) in [
            (Longitudinal, "tether_harmonic_1"),
            (Longitudinal, "tether_harmonic_2"),
            (Lateral, "tether_harmonic_2"),
        ] {
            results.push(analytic(&case.name, free, block, mode, "free aerostat"));
        }
    }
    cache.sort_by(|a, b| a.0.total_cmp(&b.0));
    let analysed = cache
        .iter()
        .map(|(u, a)| (*u, a, ""))
        .chain(free.iter().map(|a| (0.0, a, ", free aerostat")))
        .chain(std::iter::once((0.0, &frozen, ", rotation frozen")));
    for (u, a, variant) in analysed {
        if let Some(r) = undetermined(&case.name, u, a, variant) {
            results.push(r);
        }
    }
    results
}
