//! `aerostab check`: reference values a user can verify — the case's own `checks` (e.g.
//! thesis Table 3.2, with source and tolerance) and the automatic analytic checks of
//! MODEL.md section 12 at zero wind:
//! - the point-mass variant (rotation frozen) for every mode section 12 describes
//!   (pendulum in both blocks, axial spring, the first two tether harmonics in both
//!   blocks), within [`POINT_MASS_TOLERANCE_PCT`] — MODEL.md section 13's 1.5 %, which
//!   covers the tether's own mass and the tension falling down the tether;
//! - the free aerostat for the modes the aerostat's rotation does not touch: the
//!   longitudinal first and second and the lateral second tether harmonics (the lateral
//!   first harmonic mixes with roll, the pendulum and the axial spring with the rotations;
//!   MODEL.md section 13), within the same tolerance.
//!
//! The harmonics are compared with the lumped-chain value of section 12, the others with
//! the point-mass formula evaluated with the pitched body's effective mass along the
//! motion (section 12 assumes a level aerostat; at θ₀ = −7° that alone is 0.6 % of the
//! pendulum period). A check whose mode is not found, or found twice, fails with
//! that reason: nothing passes silently.

use serde::Serialize;

use crate::analysis::{analyze, Analysis};
use crate::model::case::CheckSpec;
use crate::model::state::BlockKind::{self, Lateral, Longitudinal};
use crate::model::{Case, Model};

/// MODEL.md section 13: the point-mass limit holds within about 1.5 %.
pub const POINT_MASS_TOLERANCE_PCT: f64 = 1.5;

#[derive(Debug, Clone, Serialize)]
pub struct CheckResult {
    pub case: String,
    /// What is checked, in words.
    pub check: String,
    pub expected: f64,
    pub got: Option<f64>,
    /// got − expected, in the quantity's unit.
    pub deviation: Option<f64>,
    /// The tolerance in words (e.g. "5 %", "0.01").
    pub tolerance: String,
    pub passed: bool,
    /// Why it failed without a value (mode not found, no trim…).
    pub reason: Option<String>,
    pub source: String,
    pub note: String,
}

/// Which quantity a check compares.
#[derive(Debug, Clone, Copy)]
enum Quantity {
    Period,
    Zeta,
}

struct Expectation<'a> {
    block: BlockKind,
    mode: &'a str,
    wind_speed: f64,
    quantity: Quantity,
    expected: f64,
    tolerance_pct: Option<f64>,
    tolerance_abs: Option<f64>,
    label: String,
    source: String,
    note: String,
}

fn evaluate(case: &str, analysis: &Result<Analysis, String>, e: Expectation) -> CheckResult {
    let tolerance = match (e.tolerance_pct, e.tolerance_abs) {
        (Some(p), _) => format!("{p} %"),
        (None, Some(a)) => format!("{a}"),
        (None, None) => "–".into(),
    };
    let mut r = CheckResult {
        case: case.to_string(),
        check: e.label,
        expected: e.expected,
        got: None,
        deviation: None,
        tolerance,
        passed: false,
        reason: None,
        source: e.source,
        note: e.note,
    };
    let a = match analysis {
        Ok(a) => a,
        Err(why) => {
            r.reason = Some(why.clone());
            return r;
        }
    };
    let found: Vec<_> = a.block(e.block).named(e.mode).collect();
    let m = match found.as_slice() {
        [m] => *m,
        [] => {
            let names: Vec<&str> = a.block(e.block).modes.iter().take(8).map(|m| m.name.as_str()).collect();
            r.reason = Some(format!(
                "no {} mode named `{}` at U = {} m/s (lowest modes: {})",
                e.block.as_str(),
                e.mode,
                e.wind_speed,
                names.join(", ")
            ));
            return r;
        }
        many => {
            r.reason = Some(format!(
                "{} {} modes are named `{}`: ambiguous",
                many.len(),
                e.block.as_str(),
                e.mode
            ));
            return r;
        }
    };
    let got = match e.quantity {
        Quantity::Period => m.metrics.period_n,
        Quantity::Zeta => m.metrics.zeta,
    };
    let Some(got) = got else {
        r.reason = Some(format!(
            "the `{}` mode has no {} (zero eigenvalue)",
            e.mode,
            if matches!(e.quantity, Quantity::Period) {
                "period"
            } else {
                "damping ratio"
            }
        ));
        return r;
    };
    let deviation = got - e.expected;
    let limit = e
        .tolerance_pct
        .map(|p| p / 100.0 * e.expected.abs())
        .or(e.tolerance_abs)
        .unwrap_or(0.0);
    r.got = Some(got);
    r.deviation = Some(deviation);
    r.passed = deviation.abs() <= limit;
    r
}

fn run(case: &Case, u: f64) -> Result<Analysis, String> {
    let model = Model::from_case(case);
    analyze(&model, u, &case.settings).map_err(|e| e.to_string())
}

/// Every check of a case: its own, then the automatic analytic ones.
pub fn run_checks(case: &Case) -> Vec<CheckResult> {
    let mut results = vec![];
    let mut cache: Vec<(f64, Result<Analysis, String>)> = vec![];
    for c in &case.checks {
        if !cache.iter().any(|(u, _)| *u == c.wind_speed) {
            cache.push((c.wind_speed, run(case, c.wind_speed)));
        }
        let a = &cache.iter().find(|(u, _)| *u == c.wind_speed).expect("cached").1;
        for e in user_expectations(c) {
            results.push(evaluate(&case.name, a, e));
        }
    }
    let mut frozen = case.clone();
    frozen.aerostat.freeze_rotation = true;
    let free = if case.aerostat.freeze_rotation {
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

/// A failed check for an analysis whose verdict is undetermined: the finite differences
/// cannot decide the sign of some real part, so nothing about its stability may pass.
fn undetermined(case: &str, u: f64, a: &Result<Analysis, String>, variant: &str) -> Option<CheckResult> {
    let a = a.as_ref().ok()?;
    if a.verdict() != crate::modes::Verdict::Undetermined {
        return None;
    }
    let modes: Vec<String> = a
        .modes()
        .filter(|m| m.metrics.stability == crate::modes::Stability::Undetermined)
        .map(|m| {
            format!(
                "{} {} (σ = {:.3e} ± {:.1e} 1/s)",
                m.block.as_str(),
                m.name,
                m.metrics.sigma,
                m.fd_uncertainty
            )
        })
        .collect();
    Some(CheckResult {
        case: case.to_string(),
        check: format!("stability decided at U = {u} m/s{variant}"),
        expected: 0.0,
        got: None,
        deviation: None,
        tolerance: "–".into(),
        passed: false,
        reason: Some(format!(
            "undetermined: the finite-difference uncertainty cannot decide the sign of σ for {}",
            modes.join(", ")
        )),
        source: "modes/metrics.rs (stability rule)".into(),
        note: "change settings.linearize steps, or the case".into(),
    })
}

fn user_expectations(c: &CheckSpec) -> Vec<Expectation<'_>> {
    let mut out = vec![];
    let mut push = |quantity, expected: f64, what: &str| {
        out.push(Expectation {
            block: c.block,
            mode: &c.mode,
            wind_speed: c.wind_speed,
            quantity,
            expected,
            tolerance_pct: c.tolerance_pct,
            tolerance_abs: c.tolerance_abs,
            label: format!("{} {} {what} at U = {} m/s", c.block.as_str(), c.mode, c.wind_speed),
            source: c.source.clone(),
            note: c.note.clone(),
        })
    };
    if let Some(p) = c.period_s {
        push(Quantity::Period, p, "τ_n [s]");
    }
    if let Some(z) = c.zeta {
        push(Quantity::Zeta, z, "ζ");
    }
    out
}

/// A section 12 check at U = 0: the reference attached to the mode (lumped chain for the
/// harmonics, point mass otherwise).
fn analytic(case: &str, a: &Result<Analysis, String>, block: BlockKind, mode: &str, variant: &str) -> CheckResult {
    let reference = a
        .as_ref()
        .ok()
        .and_then(|a| a.references.iter().find(|r| r.block == block && r.mode == mode));
    let harmonic = mode.starts_with("tether_harmonic");
    let expected = reference
        .map(|r| {
            if harmonic {
                r.lumped_chain.unwrap_or(r.point_mass)
            } else {
                r.point_mass_at_trim_attitude.unwrap_or(r.point_mass)
            }
        })
        .unwrap_or(f64::NAN);
    let formula = if harmonic {
        "lumped-chain harmonic"
    } else {
        "point mass at the trim attitude"
    };
    let mut r = evaluate(
        case,
        a,
        Expectation {
            block,
            mode,
            wind_speed: 0.0,
            quantity: Quantity::Period,
            expected,
            tolerance_pct: Some(POINT_MASS_TOLERANCE_PCT),
            tolerance_abs: None,
            label: format!("{} {mode} τ_n [s] at U = 0, {variant}", block.as_str()),
            source: format!("MODEL.md section 12, {formula}"),
            note: "tolerance: MODEL.md section 13 (tether mass, tension falling down the tether)".into(),
        },
    );
    if reference.is_none() && r.reason.is_none() {
        r.reason = Some("no analytic reference for this mode".into());
        r.passed = false;
    }
    r
}
