//! The closed-loop trim of a model with a winch controller (RESPONSE.md section 6.2,
//! NETWORK.md section 8).
//!
//! The unknowns are the three static pay-outs ΔL (per winch, [m]); each evaluation is a
//! passive trim of the mechanical model with those bottom pay-outs
//! ([`crate::model::Model::passive`]; Newton from the previous one). The residual:
//! - k_i ≠ 0 (integral action): `p*(ΔL) − p_d` [m] — e = 0, P at p_d;
//! - k_i = 0: the closed-loop rest state `ΔL − k_p e(p*(ΔL))` [m] (at rest ẽ = e and the
//!   derivative terms vanish).
//!
//! Solved by Broyden's method from ΔL = 0 (or a seed's pay-outs): the first Jacobian from
//! forward differences of three trims (step [`super::network_lengths::LENGTH_STEP`]),
//! `J_p = ∂p*/∂ΔL`, then `J = J_p` or `I + k_p Ĉ J_p` (`Ĉ` the rows ĉ_jᵀ), updated by
//! rank-one steps; a step that does not reduce the residual re-differences J. Converged
//! when the residual is below [`PAYOUT_TOLERANCE`].
//!
//! The closed-loop state is the passive trim's, with the controller at rest
//! ([`crate::model::control::Controller::settle`]): delay and filter states at e, the
//! integrator at `z* = (ΔL* − k_p e)/k_i` (= ΔL*/k_i at e = 0), the lag at ΔL*. Its
//! residuals are evaluated on the closed-loop model; the pay-outs are read back by
//! [`payouts`].

use nalgebra::{Matrix3, Vector3};

use super::network_lengths::LENGTH_STEP;
use super::residual::{full_static_residual, ResidualScale};
use super::{Trim, TrimError, TrimStatus};
use crate::format::fmt_num;
use crate::model::control::Controller;
use crate::model::{state_derivative, ElementDamping, Model};
use crate::settings::TrimSettings;

/// The closed-loop residual's tolerance [m]: far below the mm a report prints, above the
/// passive trims' position noise (~1e-10 m).
pub const PAYOUT_TOLERANCE: f64 = 1e-9;

/// The rest state's residual target without integral action [m] (see [`trim_controlled`]).
pub const REST_TOLERANCE: f64 = 1e-12;

/// Broyden steps at most.
pub const MAX_STEPS: usize = 30;

/// The pay-outs ΔL_j = L_j* − L_j⁰ [m] of a closed-loop state (per winch).
pub fn payouts(model: &Model, x: &[f64]) -> Option<Vec<f64>> {
    let c = model.control()?;
    Some(c.winches.iter().map(|w| c.payout(w.line, x)).collect())
}

struct Evaluation {
    trim: Trim,
    residual: Vector3<f64>,
    payload: Vector3<f64>,
}

fn per_line(model: &Model, c: &Controller, payout: &Vector3<f64>) -> Vec<f64> {
    let mut out = vec![0.0; model.lines().len()];
    for (w, winch) in c.winches.iter().enumerate() {
        out[winch.line] = payout[w];
    }
    out
}

/// The passive trim with pay-outs `payout` from `guess` (mechanical state) or from scratch.
fn evaluate(
    model: &Model,
    c: &Controller,
    wind_speed: f64,
    settings: &TrimSettings,
    payout: &Vector3<f64>,
    guess: Option<&[f64]>,
) -> Result<Evaluation, TrimError> {
    let passive = model.passive(&per_line(model, c, payout));
    let mut trim = match guess {
        Some(g) => super::trim_from_state(&passive, wind_speed, settings, g)?,
        None => super::trim(&passive, wind_speed, settings)?,
    };
    if !trim.converged() && guess.is_some() {
        trim = super::trim(&passive, wind_speed, settings)?;
    }
    let k = c.payload;
    let payload = Vector3::new(trim.state[k], trim.state[k + 1], trim.state[k + 2]);
    let residual = if c.gains.ki != 0.0 {
        payload - c.desired
    } else {
        let e = Vector3::from_fn(|w, _| c.winches[w].chord - (payload - c.winches[w].position).norm());
        payout - e * c.gains.kp
    };
    Ok(Evaluation {
        trim,
        residual,
        payload,
    })
}

fn failed(mut trim: Trim, message: String) -> Trim {
    if trim.converged() {
        trim.status = TrimStatus::NewtonStalled;
    }
    trim.message = Some(message);
    trim
}

/// The closed-loop trim (see the module doc), from the pay-outs and mechanical state of
/// `seed` (a closed-loop state) when given.
pub fn trim_controlled(
    model: &Model,
    wind_speed: f64,
    settings: &TrimSettings,
    seed: Option<&[f64]>,
) -> Result<Trim, TrimError> {
    let c = model
        .control()
        .expect("trim_controlled is called on a model with a controller");
    let mechanical = c.mechanical;
    let mut payout = match seed {
        Some(x) => Vector3::from_fn(|w, _| c.payout(c.winches[w].line, x)),
        None => Vector3::zeros(),
    };
    if !payout.iter().all(|v| v.is_finite()) {
        payout = Vector3::zeros();
    }
    let mut at = evaluate(model, c, wind_speed, settings, &payout, seed.map(|x| &x[..mechanical]))?;
    if !at.trim.converged() {
        return Ok(failed(
            at.trim,
            "the controlled trim: the passive trim at the first pay-outs did not converge".into(),
        ));
    }
    let mut jacobian: Option<Matrix3<f64>> = None;
    let mut steps = 0;
    // Without integral action the pay-outs feed back through k_p e: a residual of 1e-9 m
    // leaves the closed loop a static force of EA/l × 1e-9 m, above its tolerance on a
    // stiff rope, so the rest state is pressed on to REST_TOLERANCE, and accepted (for the
    // closed-loop residual to judge) once below PAYOUT_TOLERANCE when a step no longer helps.
    let target = if c.gains.ki != 0.0 {
        PAYOUT_TOLERANCE
    } else {
        REST_TOLERANCE
    };
    while at.residual.norm() > target {
        if steps == MAX_STEPS && at.residual.norm() <= PAYOUT_TOLERANCE {
            break;
        }
        if steps == MAX_STEPS {
            let message = format!(
                "the controlled trim: the closed-loop residual is {} m after {MAX_STEPS} pay-out steps (tolerance {} m)",
                fmt_num(at.residual.norm()),
                fmt_num(PAYOUT_TOLERANCE)
            );
            return Ok(failed(at.trim, message));
        }
        let j = match jacobian {
            Some(j) => j,
            None => differences(model, c, wind_speed, settings, &payout, &at)?,
        };
        let Some(step) = j.lu().solve(&(-at.residual)) else {
            return Ok(failed(
                at.trim,
                "the controlled trim: a singular pay-out Jacobian".into(),
            ));
        };
        let next_payout = payout + step;
        let next = evaluate(model, c, wind_speed, settings, &next_payout, Some(&at.trim.state))?;
        steps += 1;
        if !next.trim.converged() {
            return Ok(failed(
                next.trim,
                format!("the controlled trim: the passive trim at pay-outs {next_payout:?} m did not converge"),
            ));
        }
        if next.residual.norm() >= at.residual.norm() && at.residual.norm() <= PAYOUT_TOLERANCE {
            break;
        }
        jacobian = if next.residual.norm() < at.residual.norm() {
            let change = next.residual - at.residual;
            Some(j + (change - j * step) * step.transpose() / step.norm_squared())
        } else {
            None
        };
        (payout, at) = (next_payout, next);
    }
    Ok(closed_loop(model, c, wind_speed, settings, &payout, at))
}

/// The residual's Jacobian by forward differences of the passive trims.
fn differences(
    model: &Model,
    c: &Controller,
    wind_speed: f64,
    settings: &TrimSettings,
    payout: &Vector3<f64>,
    at: &Evaluation,
) -> Result<Matrix3<f64>, TrimError> {
    let mut jp = Matrix3::zeros();
    for w in 0..3 {
        let mut p = *payout;
        p[w] += LENGTH_STEP;
        let e = evaluate(model, c, wind_speed, settings, &p, Some(&at.trim.state))?;
        jp.set_column(w, &((e.payload - at.payload) / LENGTH_STEP));
    }
    if c.gains.ki != 0.0 {
        return Ok(jp);
    }
    let chat = Matrix3::from_fn(|w, k| ((at.payload - c.winches[w].position).normalize())[k]);
    Ok(Matrix3::identity() + chat * jp * c.gains.kp)
}

/// The closed-loop trim of the converged pay-outs.
fn closed_loop(
    model: &Model,
    c: &Controller,
    wind_speed: f64,
    settings: &TrimSettings,
    payout: &Vector3<f64>,
    at: Evaluation,
) -> Trim {
    let mut state = vec![0.0; model.layout().len()];
    state[..c.mechanical].copy_from_slice(&at.trim.state);
    c.settle(payout.as_slice(), &mut state);
    for group in model.auxiliary() {
        group.settle(&mut state);
    }
    let scale = ResidualScale::of(model);
    let residual = full_static_residual(model, wind_speed, &scale, &state);
    let xdot = state_derivative(model, &ElementDamping::none(model.total_elements()), wind_speed, &state);
    let state_residual = crate::numeric::max_abs(xdot.iter().copied());
    let layout = model.layout();
    let lateral_residual = crate::numeric::max_abs(layout.lateral_indices().into_iter().map(|i| xdot[i]));
    let mut trim = Trim {
        state,
        residual,
        state_residual,
        lateral_residual,
        jacobian: None,
        ..at.trim
    };
    let tolerance = scale.tolerance(settings.residual_tolerance);
    if trim.converged() && (!residual.is_finite() || residual > tolerance) {
        trim.status = TrimStatus::NewtonStalled;
        trim.message = Some(format!(
            "the controlled trim: with the controller in place the scaled static residual is {} (tolerance {})",
            fmt_num(residual),
            fmt_num(tolerance)
        ));
    }
    trim
}
