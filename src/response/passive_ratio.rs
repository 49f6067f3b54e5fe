//! The controlled/passive comparison of a response with a winch controller (RESPONSE.md
//! section 10.7): "passive" is the open loop at the controlled trim — the mechanical model
//! with the static pay-outs ΔL_j* of the controlled trim on the tethers' bottom elements
//! ([`crate::model::Model::passive`]) and no controller — under the same turbulence.
//!
//! **Its trim is the controlled trim's mechanical state, used as it is.** The controlled
//! trim has e = 0 and pay-outs ΔL_j*: its mechanical equations are those of the passive model
//! with ΔL_j* on the bottom elements, so the mechanical part of its state is the passive
//! model's equilibrium (the controller's states only feed ΔL, which the passive model holds
//! fixed). It is taken directly, without a Newton solve, after the passive model's full
//! static residual there is checked against the trim tolerance (it is the controlled trim's
//! own residual, round-off); only when that check fails does a Newton trim start from it
//! (its iterations are recorded). [`PassiveComparison::trim_residual`] records the residual. Per output of the controlled response: the passive
//! rms of the output of the same name and the ratio controlled/passive rms; both None for
//! the outputs the passive system has not (the winch outputs), the ratio None where the
//! passive rms is 0 or either rms is not finite, and both None when the passive point has
//! no stationary response (its status and sentence are recorded: this is an outcome, the
//! controlled report goes on).

use serde::Serialize;

use super::{respond_with, Maxima, Response, Status};
use crate::analysis::{analyze_trim, Analysis};
use crate::model::turbulence_case::TurbulenceSpec;
use crate::model::{state_derivative, Case, ElementDamping, Model};
use crate::numeric::max_abs;
use crate::settings::TrimSettings;
use crate::trim::residual::{full_static_residual, state_from_unknowns, unknowns_from_state, ResidualScale};
use crate::trim::{Trim, TrimStatus};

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
    /// Newton iterations of the passive trim from the controlled trim's state (0: the state
    /// was taken as it is, module docs).
    pub trim_iterations: usize,
    /// The passive model's full static residual at its trim (scaled, as [`crate::trim::Trim`]'s;
    /// None when the trim failed).
    pub trim_residual: Option<f64>,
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
        let trim = match self.trim_residual {
            None => "no passive trim".to_string(),
            Some(r) if self.trim_iterations == 0 => {
                format!("its trim the controlled trim's mechanical state, static residual {r:.1e}")
            }
            Some(r) => format!(
                "trim in {} Newton iterations from the controlled trim's mechanical state, static residual {r:.1e}",
                self.trim_iterations
            ),
        };
        format!(
            "  passive: the open loop at the controlled trim (static pay-outs ΔL* = [{}] m, controller disconnected; {trim}): {what}\n",
            payouts.join(", "),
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
        trim_residual: None,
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
    let trim = passive_trim(passive, u, &case.settings.trim, guess)?;
    comparison.trim_iterations = trim.newton_iterations;
    comparison.trim_residual = Some(trim.residual);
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

/// The passive model's trim at the controlled trim's mechanical state `state` (module docs):
/// the state itself when the full static residual there is within the trim tolerance (as
/// the Newton solve from it would return at 0 iterations, without its solve), else the Newton
/// trim from it.
pub fn passive_trim(passive: &Model, u: f64, settings: &TrimSettings, state: &[f64]) -> Result<Trim, String> {
    let layout = passive.layout();
    if state.len() == layout.len() {
        let scale = ResidualScale::of(passive);
        let mut x = state_from_unknowns(layout, &unknowns_from_state(layout, state));
        for group in passive.auxiliary() {
            group.settle(&mut x);
        }
        let residual = full_static_residual(passive, u, &scale, &x);
        if residual <= scale.tolerance(settings.residual_tolerance) {
            let xdot = state_derivative(passive, &ElementDamping::none(passive.total_elements()), u, &x);
            return Ok(Trim {
                wind_speed: u,
                status: TrimStatus::Converged,
                message: None,
                residual,
                state_residual: max_abs(xdot.iter().copied()),
                lateral_residual: max_abs(layout.lateral_indices().into_iter().map(|i| xdot[i])),
                state: x,
                newton_iterations: 0,
                reused_jacobian_steps: 0,
                jacobian: None,
                convex_stage: None,
            });
        }
    }
    crate::trim::trim_from_state(passive, u, settings, state).map_err(|e| e.to_string())
}
