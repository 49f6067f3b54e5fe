//! The controlled/passive comparison of a response with a winch controller (RESPONSE.md
//! section 10.7): "passive" is the open loop at the controlled trim — the mechanical model
//! with the static pay-outs ΔL_j* of the controlled trim on the tethers' bottom elements
//! ([`crate::model::Model::passive`]) and no controller — under the same turbulence.
//!
//! Its trim is the controlled trim's mechanical state (Newton from it: it converges at once,
//! its Newton iterations are recorded). Per output of the controlled response: the passive
//! rms of the output of the same name and the ratio controlled/passive rms; both None for
//! the outputs the passive system has not (the winch outputs), the ratio None where the
//! passive rms is 0 or either rms is not finite, and both None when the passive point has
//! no stationary response (its status and sentence are recorded: this is an outcome, the
//! controlled report goes on).

use serde::Serialize;

use super::{respond_with, Maxima, Response, Status};
use crate::analysis::{analyze_trim, Analysis};
use crate::model::turbulence_case::TurbulenceSpec;
use crate::model::{Case, Model};

/// One output's comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PassiveRatio {
    /// The passive response's rms of the same output (None: it has none).
    pub passive_rms: Option<f64>,
    /// rms / passive_rms [-].
    pub ratio_to_passive: Option<f64>,
}

/// What the passive response was.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PassiveOutcome {
    Stationary,
    /// The passive point has no statistics (an undamped mode, no turbulence).
    NotStationary {
        status: Status,
        message: String,
    },
    /// Its trim did not converge, or its analysis or response failed.
    Failed {
        reason: String,
    },
}

/// The passive response the ratios compare with.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PassiveComparison {
    pub outcome: PassiveOutcome,
    /// The static pay-outs ΔL_j* per winch [m].
    pub payouts: Vec<f64>,
    /// Newton iterations of the passive trim from the controlled trim's state.
    pub trim_iterations: usize,
}

impl PassiveComparison {
    /// The text report's line.
    pub fn line(&self) -> String {
        let payouts: Vec<String> = self.payouts.iter().map(|p| crate::format::fmt_num(*p)).collect();
        let what = match &self.outcome {
            PassiveOutcome::Stationary => "ratios are controlled/passive rms".to_string(),
            PassiveOutcome::NotStationary { message, .. } => format!("no ratios: {message}"),
            PassiveOutcome::Failed { reason } => format!("no ratios: {reason}"),
        };
        format!(
            "  passive: the open loop at the controlled trim (static pay-outs ΔL* = [{}] m, controller disconnected; trim in {} Newton iterations): {what}\n",
            payouts.join(", "),
            self.trim_iterations
        )
    }
}

/// The passive response at `analysis`' controlled trim, and each output's ratio (nothing
/// without a controller or without controlled statistics).
pub fn attach(case: &Case, model: &Model, analysis: &Analysis, spec: &TurbulenceSpec, response: &mut Response) {
    let Some(control) = model.control() else {
        return;
    };
    if response.status != Status::Stationary {
        return;
    }
    let state = &analysis.trim.state;
    let payouts: Vec<f64> = control.winches.iter().map(|w| control.payout(w.line, state)).collect();
    let mut per_line = vec![0.0; model.lines().len()];
    for (w, winch) in control.winches.iter().enumerate() {
        per_line[winch.line] = payouts[w];
    }
    let passive = model.passive(&per_line);
    let mut comparison = PassiveComparison {
        outcome: PassiveOutcome::Stationary,
        payouts,
        trim_iterations: 0,
    };
    let u = analysis.wind_speed;
    let outcome = match passive_response(case, &passive, u, &state[..control.mechanical], spec, &mut comparison) {
        Ok(r) => r,
        Err(reason) => {
            comparison.outcome = PassiveOutcome::Failed { reason };
            None
        }
    };
    for o in &mut response.outputs {
        let passive_rms = outcome
            .as_ref()
            .and_then(|p| p.outputs.iter().find(|q| q.name == o.name))
            .map(|q| q.rms);
        let ratio_to_passive = passive_rms
            .filter(|p| *p > 0.0 && p.is_finite() && o.rms.is_finite())
            .map(|p| o.rms / p);
        o.passive = Some(PassiveRatio {
            passive_rms,
            ratio_to_passive,
        });
    }
    response.passive = Some(comparison);
}

/// The passive response (None with the outcome recorded when it has no statistics).
fn passive_response(
    case: &Case,
    passive: &Model,
    u: f64,
    guess: &[f64],
    spec: &TurbulenceSpec,
    comparison: &mut PassiveComparison,
) -> Result<Option<Response>, String> {
    let trim = crate::trim::trim_from_state(passive, u, &case.settings.trim, guess).map_err(|e| e.to_string())?;
    comparison.trim_iterations = trim.newton_iterations;
    if !trim.converged() {
        return Err(format!(
            "the passive trim from the controlled state did not converge: {}",
            trim.message.as_deref().unwrap_or(trim.status.as_str())
        ));
    }
    let analysis = analyze_trim(passive, trim, &case.settings).map_err(|e| e.to_string())?;
    let response = respond_with(case, passive, &analysis, spec, Maxima::RiceOnly).map_err(|e| e.to_string())?;
    if response.status != Status::Stationary {
        comparison.outcome = PassiveOutcome::NotStationary {
            message: response.status.message(u).unwrap_or_default(),
            status: response.status.clone(),
        };
        return Ok(None);
    }
    Ok(Some(response))
}
