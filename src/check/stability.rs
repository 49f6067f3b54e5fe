//! Stability checks over a wind-speed range, from one sweep of the case
//! ([`crate::sweep::run_sweep`] over the union of its stability checks' grids).
//!
//! A check over the speeds S (from a to b) fails, each with its reason, when
//! - a sweep instability range (ends bisected to [`crate::sweep::CROSSING_RESOLUTION`])
//!   meets [a, b] — so an unstable window between grid points counts where the sweep
//!   finds it — or a speed of S has an unstable mode outside those ranges;
//! - a speed of S has an undetermined verdict (the sign of some σ is not decided);
//! - a speed of S has no analysis (no trim…): nothing can be said there;
//! - a speed of S has an `overload` (safety factor < 1) or `strain_limit` validity
//!   warning: a design whose tether breaks, or leaves its elastic law, is not "stable";
//! - `min_zeta` only: the least-damped resolved mode's ζ at a speed of S is below the
//!   bound (the smallest is reported as `got`, the margin got − bound as the deviation),
//!   or, for a bound ≥ 0, an instability range meets [a, b] (ζ < 0 there).

use super::result::{CheckResult, Measure, Over, UnstableRange};
use crate::format::fmt_num;
use crate::model::check_spec::Demand;
use crate::modes::Verdict;
use crate::sweep::Sweep;
use crate::trim::warning::{ValidityWarning, WarningKind};

/// A stability check to evaluate on a case's sweep.
#[derive(Debug, Clone)]
pub struct StabilityCheck {
    pub demand: Demand,
    /// Increasing; every one of them is in the sweep.
    pub speeds: Vec<f64>,
    /// The grid step, `None` for an explicit list.
    pub step: Option<f64>,
    pub label: String,
    pub source: String,
    pub note: String,
}

/// Warnings that disqualify a stability claim.
const DISQUALIFYING: [WarningKind; 2] = [WarningKind::Overload, WarningKind::StrainLimit];

/// "U = 57, 58 … 100 m/s (44 speeds)".
fn speeds_text(speeds: &[f64]) -> String {
    match speeds {
        [] => String::new(),
        [u] => format!("U = {} m/s", fmt_num(*u)),
        [a, b] => format!("U = {}, {} m/s", fmt_num(*a), fmt_num(*b)),
        [a, .., b] => format!("U = {} … {} m/s ({} speeds)", fmt_num(*a), fmt_num(*b), speeds.len()),
    }
}

pub fn evaluate(case: &str, sweep: &Sweep, c: &StabilityCheck) -> CheckResult {
    let kind = match c.demand {
        Demand::NoUnstable => "no_unstable",
        Demand::MinZeta(_) => "min_zeta",
    };
    let mut r = CheckResult::new(case, c.label.clone(), kind, c.source.clone(), c.note.clone());
    let (from, to) = match (c.speeds.first(), c.speeds.last()) {
        (Some(a), Some(b)) => (*a, *b),
        _ => {
            r.reason = Some("no wind speeds to examine".into());
            return r;
        }
    };
    let inside = |u: f64| c.speeds.iter().any(|s| s.total_cmp(&u).is_eq());
    let points: Vec<_> = sweep.points.iter().filter(|p| inside(p.wind_speed)).collect();
    let mut reasons: Vec<String> = vec![];

    r.unstable_ranges = sweep
        .instability_ranges
        .iter()
        .filter(|g| g.from <= to && g.to >= from)
        .map(|g| UnstableRange {
            block: g.block.as_str().to_string(),
            mode: g.mode.clone(),
            from: g.from,
            to: g.to,
        })
        .collect();
    // A bound below zero allows unstable modes down to it; any other check does not.
    let instability_fails = !matches!(c.demand, Demand::MinZeta(b) if b < 0.0);
    if instability_fails && !r.unstable_ranges.is_empty() {
        let ranges: Vec<String> = r
            .unstable_ranges
            .iter()
            .map(|g| format!("{} {} from {:.2} to {:.2} m/s", g.block, g.mode, g.from, g.to))
            .collect();
        reasons.push(format!("unstable: {}", ranges.join(", ")));
    }
    let in_ranges = |u: f64| r.unstable_ranges.iter().any(|g| g.from <= u && u <= g.to);
    let mut unstable_elsewhere = vec![];
    let mut undetermined = vec![];
    let mut failed = vec![];
    let mut first_failure = None;
    for p in &points {
        match p.analysis() {
            Some(a) => match a.verdict() {
                Verdict::Unstable if !in_ranges(p.wind_speed) => unstable_elsewhere.push(p.wind_speed),
                Verdict::Undetermined => undetermined.push(p.wind_speed),
                _ => {}
            },
            None => {
                failed.push(p.wind_speed);
                if first_failure.is_none() {
                    if let crate::sweep::PointOutcome::Failed { error } = &p.outcome {
                        first_failure = Some(error.to_string());
                    }
                }
            }
        }
    }
    if instability_fails && !unstable_elsewhere.is_empty() {
        reasons.push(format!("unstable at {}", speeds_text(&unstable_elsewhere)));
    }
    if !undetermined.is_empty() {
        reasons.push(format!(
            "undetermined (the sign of some σ is not decided) at {}",
            speeds_text(&undetermined)
        ));
    }
    if !failed.is_empty() {
        reasons.push(format!(
            "no analysis at {}: {}",
            speeds_text(&failed),
            first_failure.unwrap_or_default()
        ));
    }
    for kind in DISQUALIFYING {
        let hits: Vec<(f64, &str)> = points
            .iter()
            .filter_map(|p| p.analysis())
            .filter_map(|a| {
                a.summary
                    .validity_warnings
                    .iter()
                    .find(|w| w.kind == kind)
                    .map(|w| (a.wind_speed, w.message.as_str()))
            })
            .collect();
        if let Some((_, message)) = hits.first() {
            let speeds: Vec<f64> = hits.iter().map(|h| h.0).collect();
            let text = format!("{} at {}: {message}", kind.as_str(), speeds_text(&speeds));
            r.warnings.push(ValidityWarning::new(kind, text.clone()));
            reasons.push(text);
        }
    }
    let analysed = points.iter().filter(|p| p.analysis().is_some()).count();
    if analysed == 0 && failed.is_empty() {
        reasons.push("no speed of the range was analysed".into());
    }
    if let Demand::MinZeta(bound) = c.demand {
        r.expected = Some(bound);
        let lowest = sweep
            .least_damped
            .iter()
            .filter(|l| inside(l.wind_speed))
            .min_by(|a, b| a.zeta.total_cmp(&b.zeta).then(a.wind_speed.total_cmp(&b.wind_speed)));
        match lowest {
            Some(l) => {
                r.got = Some(l.zeta);
                r.deviation = Some(Measure::absolute(l.zeta - bound, "-"));
                if l.zeta < bound {
                    reasons.push(format!(
                        "ζ = {:.4} < {} for the {} {} at U = {} m/s",
                        l.zeta,
                        fmt_num(bound),
                        l.block.as_str(),
                        l.mode,
                        fmt_num(l.wind_speed)
                    ));
                }
            }
            None => reasons.push("no resolved damped mode at any speed of the range".into()),
        }
    }
    r.over = Some(Over {
        from,
        to,
        step: c.step,
        analysed,
        speeds: c.speeds.len(),
    });
    r.passed = reasons.is_empty();
    r.reason = (!reasons.is_empty()).then(|| reasons.join("; "));
    r
}
