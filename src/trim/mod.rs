//! Trim: the static equilibrium `f(X*) = 0` in steady wind (MODEL.md section 7).
//!
//! By symmetry the trim lies in the x-z plane. The path:
//! 1. [`convex_stage`]: pitch balance, then the tension-only network as a second-order-cone
//!    QP (Clarabel, behind [`conic::ConicBackend`]), alternated with the drag loads —
//!    globally convergent, and the place where "no equilibrium" is detected;
//! 2. [`newton`]: damped Newton with line search on the 2n + 1 symmetric-plane residuals
//!    ([`residual`]) to round-off, its Jacobian banded ([`banded`], [`banded_lu`]: O(n)
//!    per iteration); the tolerance is the configured one or, for a long finely divided
//!    tether, a few times the residual's round-off floor ([`residual::ResidualScale::tolerance`]);
//! 3. the full 3-D static residual is evaluated (every force and moment component): a trim
//!    is `Converged` only when it too is below the tolerance, else `NotSymmetric`; the
//!    state residual `‖f(X*)‖∞` over all 6n + 6 states is reported, with its lateral part
//!    separately (zero by symmetry); a node below the anchor means no equilibrium.
//!
//! Any other topology (NETWORK.md section 8): [`network_stage`], the same cone program in
//! 3-D over every element of every line with the loads re-evaluated on each shape, then
//! Newton on the layout's trim unknowns (every mirror-even position and angle; all of them
//! without a mirror plane) and the full residual.
//!
//! A model with a winch controller: the closed-loop trim of [`controlled`] (Broyden on the
//! static pay-outs over passive trims), from every entry here.
//!
//! A continuation trim ([`trim_from`]) starts Newton from a neighbouring trim and falls
//! back to the full path if that fails.

pub mod banded;
pub mod banded_lu;
pub mod conic;
pub mod controlled;
pub mod convex_stage;
pub mod error;
pub mod network_lengths;
pub mod network_stage;
pub mod newton;
pub mod outcome;
pub mod pitch;
pub mod residual;
pub mod static_network;
pub mod summary;
pub mod system;
pub mod warning;

pub use error::TrimError;
pub use outcome::{Trim, TrimStatus};
pub use summary::TrimSummary;
pub use warning::{ValidityWarning, WarningKind};

use crate::format::fmt_num;
use crate::model::attachment::zero_wind_pitch;
use crate::model::state::{Owner, StateKind};
use crate::model::{state_derivative, ElementDamping, Model};
use crate::settings::TrimSettings;
use conic::ClarabelBackend;
use newton::NewtonStatus;
use residual::{full_static_residual, state_from_unknowns, static_residual, unknowns_from_state, ResidualScale};

/// The eq. 2.9 pitch with the model's own pull: the zero-wind trim pitch, and the seed of
/// every pitch search.
pub fn attachment_pitch_seed(model: &Model) -> f64 {
    let a = &model.aerostat();
    zero_wind_pitch(
        a.attachment.x,
        a.attachment.z,
        a.buoyancy,
        a.centre_of_buoyancy.x,
        a.centre_of_buoyancy.z,
        model.net_lift(),
    )
}

pub use crate::model::wind::MAX_WIND_SPEED;

/// The one wind-speed rule ([`crate::model::wind_speeds::check_speed`]), for a library
/// caller that passes an unchecked speed.
fn check_wind(wind_speed: f64) -> Result<(), TrimError> {
    crate::model::wind_speeds::check_speed(wind_speed)
        .map(drop)
        .map_err(|e| TrimError::InvalidWindSpeed(e.value))
}

/// Trim from scratch: convex stage, then Newton. The single tether has the plane stage
/// with its pitch alternation ([`convex_stage`]); any other topology the 3-D network stage
/// ([`network_stage`]).
pub fn trim(model: &Model, wind_speed: f64, settings: &TrimSettings) -> Result<Trim, TrimError> {
    check_wind(wind_speed)?;
    if model.control().is_some() {
        return controlled::trim_controlled(model, wind_speed, settings, None);
    }
    let layout = model.layout();
    let stage = if model.is_single_tether() {
        convex_stage::convex_stage(model, wind_speed, settings, &ClarabelBackend).map(|s| (s.unknowns, s.record))
    } else {
        network_stage::network_stage(model, wind_speed, settings, &ClarabelBackend)
            .map(|s| (unknowns_from_state(layout, &s.state), s.record))
    };
    Ok(match stage {
        Ok((unknowns, record)) => polish(model, wind_speed, settings, unknowns, Some(record), None),
        Err(failure) => {
            let u = vec![0.0; residual::trim_unknowns(layout).len()];
            let mut t = finish(model, wind_speed, u, failure.status, 0, None);
            t.message = Some(outcome::brief(failure.message));
            t
        }
    })
}

/// Continuation: Newton from a neighbouring trim `seed`; the full path if that fails.
pub fn trim_from(model: &Model, wind_speed: f64, settings: &TrimSettings, seed: &Trim) -> Result<Trim, TrimError> {
    check_wind(wind_speed)?;
    if model.control().is_some() {
        let from = seed.converged().then_some(&seed.state[..]);
        return controlled::trim_controlled(model, wind_speed, settings, from);
    }
    if seed.converged() {
        let layout = model.layout();
        let t = polish(
            model,
            wind_speed,
            settings,
            unknowns_from_state(layout, &seed.state),
            None,
            seed.jacobian.clone(),
        );
        if t.converged() {
            return Ok(t);
        }
    }
    trim(model, wind_speed, settings)
}

/// Newton on the static residual from a given state (its unknowns, [`residual::trim_unknowns`]),
/// without the convex stage: the trim of any topology from a guess, for instance straight
/// lines from the anchors to a guessed body position. The convex stages of [`trim`] detect
/// "no equilibrium" and need no guess.
pub fn trim_from_state(
    model: &Model,
    wind_speed: f64,
    settings: &TrimSettings,
    guess: &[f64],
) -> Result<Trim, TrimError> {
    check_wind(wind_speed)?;
    let layout = model.layout();
    if guess.len() != layout.len() {
        return Err(TrimError::GuessLength {
            expected: layout.len(),
            found: guess.len(),
        });
    }
    if model.control().is_some() {
        return controlled::trim_controlled(model, wind_speed, settings, Some(guess));
    }
    Ok(polish(
        model,
        wind_speed,
        settings,
        unknowns_from_state(layout, guess),
        None,
        None,
    ))
}

fn polish(
    model: &Model,
    wind_speed: f64,
    settings: &TrimSettings,
    u0: Vec<f64>,
    record: Option<outcome::ConvexStageRecord>,
    jacobian: Option<std::sync::Arc<newton::JacobianFactor>>,
) -> Trim {
    let scale = ResidualScale::of(model);
    let tolerance = scale.tolerance(settings.residual_tolerance);
    let r = |u: &[f64]| static_residual(model, wind_speed, &scale, u);
    let reuse = newton::Reuse {
        enabled: settings.reuse_jacobian,
        initial: jacobian,
    };
    let colouring = residual::residual_colouring(model.layout());
    let out = newton::solve(
        &r,
        u0,
        tolerance,
        settings.max_newton_iterations,
        reuse,
        newton::JacobianMethod::Coloured(&colouring),
    );
    let status = match out.status {
        NewtonStatus::Converged => TrimStatus::Converged,
        NewtonStatus::LineSearchFailed => TrimStatus::LineSearchFailed,
        _ => TrimStatus::NewtonStalled,
    };
    let mut t = finish(model, wind_speed, out.u, status, out.iterations, record);
    t.reused_jacobian_steps = out.reused_steps;
    t.jacobian = out.factor;
    if status != TrimStatus::Converged {
        t.message = Some(format!(
            "Newton ended {:?} after {} iterations with scaled residual {} (tolerance {})",
            out.status,
            out.iterations,
            fmt_num(out.residual),
            fmt_num(tolerance)
        ));
        return t;
    }
    // The symmetric-plane solution must also be a 3-D equilibrium.
    if t.residual > tolerance {
        t.status = TrimStatus::NotSymmetric;
        t.message = Some(format!(
            "the x-z plane trim leaves a full 3-D scaled residual of {} (tolerance {}; lateral ‖f‖∞ = {}): the aerostat is not mirror-symmetric about its x-z plane (check the y components of centre_of_buoyancy, nose and fin positions, and per-fin overrides); the symmetric trim and the long/lat split do not apply",
            fmt_num(t.residual),
            fmt_num(tolerance),
            fmt_num(t.lateral_residual)
        ));
        return t;
    }
    let layout = model.layout();
    let below = layout.entries().iter().enumerate().find_map(|(k, e)| match e.owner {
        Owner::Node { line, node } if e.kind == StateKind::Position && e.component == 2 && t.state[k] < 0.0 => {
            Some((k, line, node))
        }
        _ => None,
    });
    if let Some((k, line, node)) = below {
        let which = if layout.lines() == 1 {
            format!("node {node}")
        } else {
            format!("node {node} of line `{}`", model.lines()[line].name)
        };
        t.status = TrimStatus::NoEquilibrium;
        t.message = Some(format!(
            "at U = {} m/s the equilibrium has {which} {} m below the anchor: the tether would lie on the ground",
            fmt_num(wind_speed),
            fmt_num(-t.state[k])
        ));
    }
    t
}

fn finish(
    model: &Model,
    wind_speed: f64,
    u: Vec<f64>,
    status: TrimStatus,
    newton_iterations: usize,
    convex_stage: Option<outcome::ConvexStageRecord>,
) -> Trim {
    let layout = model.layout();
    let scale = ResidualScale::of(model);
    let mut state = state_from_unknowns(layout, &u);
    for group in model.auxiliary() {
        group.settle(&mut state);
    }
    let residual = full_static_residual(model, wind_speed, &scale, &state);
    let xdot = state_derivative(model, &ElementDamping::none(model.total_elements()), wind_speed, &state);
    let state_residual = crate::numeric::max_abs(xdot.iter().copied());
    let lateral_residual = crate::numeric::max_abs(layout.lateral_indices().into_iter().map(|i| xdot[i]));
    Trim {
        wind_speed,
        status,
        message: None,
        state,
        residual,
        state_residual,
        lateral_residual,
        newton_iterations,
        reused_jacobian_steps: 0,
        jacobian: None,
        convex_stage,
    }
}
