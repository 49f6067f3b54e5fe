//! Reference values of named modes at one speed: a case's `reference` checks and the
//! automatic analytic checks of MODEL.md section 12 at zero wind, and the check that every
//! analysis used decided the stability of all its modes.
//!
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
//! that reason: nothing passes silently. A mode the chain's element count does not resolve
//! (`Mode::resolved`) is marked (`resolved: false`), and a failure there says so with the
//! mode's expected discretization error. The deviation is given in the tolerance's kind:
//! (got − expected)/|expected| in per cent for a per-cent tolerance, got − expected in the
//! quantity's unit for an absolute one.

use super::error::CheckError;
use super::result::{CheckResult, Measure};
use crate::analysis::Analysis;
use crate::format::fmt_num;
use crate::model::check_spec::{Quantity, Tolerance};
use crate::model::state::BlockKind;
use crate::modes::{Stability, Verdict};

/// MODEL.md section 13: the point-mass limit holds within about 1.5 %.
pub const POINT_MASS_TOLERANCE_PCT: f64 = 1.5;

/// One value of one mode to compare.
pub struct Expectation<'a> {
    pub block: BlockKind,
    pub mode: &'a str,
    pub wind_speed: f64,
    pub quantity: Quantity,
    pub expected: f64,
    pub tolerance: Tolerance,
    pub kind: &'static str,
    pub label: String,
    pub source: String,
    pub note: String,
}

fn quantity_label(q: Quantity) -> &'static str {
    match q {
        Quantity::Period => "τ_n [s]",
        Quantity::Zeta => "ζ",
    }
}

/// Label of a case's reference check.
pub fn label(block: BlockKind, mode: &str, q: Quantity, u: f64) -> String {
    format!(
        "{} {mode} {} at U = {} m/s",
        block.as_str(),
        quantity_label(q),
        fmt_num(u)
    )
}

pub fn evaluate(case: &str, analysis: &Result<Analysis, CheckError>, e: Expectation) -> CheckResult {
    let mut r = CheckResult::new(case, e.label, e.kind, e.source, e.note);
    r.unit = e.quantity.unit();
    r.expected = e.expected.is_finite().then_some(e.expected);
    r.tolerance = Some(match e.tolerance {
        Tolerance::Relative(p) => Measure::relative(p),
        Tolerance::Absolute(a) => Measure::absolute(a, e.quantity.unit()),
    });
    let a = match analysis {
        Ok(a) => a,
        Err(why) => {
            r.reason = Some(why.to_string());
            return r;
        }
    };
    let Some(block) = a.find_block(e.block) else {
        let kinds: Vec<&str> = a.blocks.iter().map(|b| b.kind.as_str()).collect();
        r.reason = Some(format!(
            "no {} block at U = {} m/s (the analysis has: {})",
            e.block.as_str(),
            fmt_num(e.wind_speed),
            kinds.join(", ")
        ));
        return r;
    };
    let found: Vec<_> = block.named(e.mode).collect();
    let m = match found.as_slice() {
        [m] => *m,
        [] => {
            let names: Vec<&str> = block.modes.iter().take(8).map(|m| m.name.as_str()).collect();
            r.reason = Some(format!(
                "no {} mode named `{}` at U = {} m/s (lowest modes: {})",
                e.block.as_str(),
                e.mode,
                fmt_num(e.wind_speed),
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
            match e.quantity {
                Quantity::Period => "period",
                Quantity::Zeta => "damping ratio",
            }
        ));
        return r;
    };
    r.got = Some(got);
    r.resolved = Some(m.resolved);
    if !e.expected.is_finite() {
        r.reason = Some("no expected value".into());
        return r;
    }
    let difference = got - e.expected;
    let (deviation, limit) = match e.tolerance {
        Tolerance::Relative(p) => (Measure::relative(difference / e.expected.abs() * 100.0), p),
        Tolerance::Absolute(a) => (Measure::absolute(difference, e.quantity.unit()), a),
    };
    if !deviation.value.is_finite() {
        r.reason = Some(format!("the deviation is not finite ({})", fmt_num(deviation.value)));
        return r;
    }
    r.passed = deviation.value.abs() <= limit;
    r.deviation = Some(deviation);
    if !r.passed && !m.resolved {
        r.reason = Some(unresolved_reason(m));
    }
    r
}

/// Why a failing check's mode value is not the continuum's: the chain is too coarse.
fn unresolved_reason(m: &crate::modes::Mode) -> String {
    match m.discretization_error {
        Some(d) => format!(
            "the tether's element count does not resolve the `{}` mode (expected discretization error {} %, above settings.modes.max_discretization_error); add elements",
            m.name,
            fmt_num(d.bound() * 100.0)
        ),
        None => format!(
            "the tether's element count does not resolve the `{}` mode (a harmonic mixed with a body mode or an unresolved harmonic)",
            m.name
        ),
    }
}

/// A section 12 check at U = 0: the reference attached to the mode (lumped chain for the
/// harmonics, point mass otherwise).
pub fn analytic(
    case: &str,
    a: &Result<Analysis, CheckError>,
    block: BlockKind,
    mode: &str,
    variant: &str,
) -> CheckResult {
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
            tolerance: Tolerance::Relative(POINT_MASS_TOLERANCE_PCT),
            kind: "analytic",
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

/// A failed check for an analysis whose verdict is undetermined: the finite differences
/// cannot decide the sign of some real part, so nothing about its stability may pass.
pub fn undetermined(case: &str, u: f64, a: &Result<Analysis, CheckError>, variant: &str) -> Option<CheckResult> {
    let a = a.as_ref().ok()?;
    if a.verdict() != Verdict::Undetermined {
        return None;
    }
    let modes: Vec<String> = a
        .modes()
        .filter(|m| m.metrics.stability == Stability::Undetermined)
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
    let mut r = CheckResult::new(
        case,
        format!("stability decided at U = {} m/s{variant}", fmt_num(u)),
        "decided",
        "modes/metrics.rs (stability rule)".into(),
        "change settings.linearize steps, or the case".into(),
    );
    r.reason = Some(format!(
        "undetermined: the finite-difference uncertainty cannot decide the sign of σ for {}",
        modes.join(", ")
    ));
    Some(r)
}
