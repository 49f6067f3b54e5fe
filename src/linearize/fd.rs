//! State matrix `A = ∂f/∂X` by central differences (MODEL.md section 8).
//!
//! Column j: `(f(X* + h_j e_j) − f(X* − h_j e_j)) / (2 h_j)`, with h_j chosen by the
//! state's kind (position, velocity, angle, rate; [`LinearizeSettings`]). The thesis used
//! one-sided differences with h = 1e-5; central differences have an O(h²) truncation
//! error. An error estimate comes with every matrix: the same matrix at h/2, and the
//! largest entry change relative to A's largest entry. Both routines here are the one
//! routine of [`crate::jacobian`]: [`jacobian_coloured`] gives the same matrix as
//! [`jacobian`] with its columns grouped by the layout's sparsity pattern (MODEL.md
//! section 8).

use nalgebra::DMatrix;

use crate::jacobian::{self, Colouring};
use crate::model::loads::Loads;
use crate::model::state::StateKind;
use crate::model::{state_derivative_into, ElementDamping, Model, StateLayout};
use crate::settings::LinearizeSettings;

/// Step for each state [its unit].
pub fn steps(layout: &StateLayout, settings: &LinearizeSettings, scale: f64) -> Vec<f64> {
    layout
        .entries()
        .iter()
        .map(|e| {
            scale
                * match e.kind {
                    StateKind::Position => settings.step_position,
                    StateKind::Velocity => settings.step_velocity,
                    StateKind::Angle => settings.step_angle,
                    StateKind::Rate => settings.step_rate,
                    StateKind::Auxiliary => e.step.unwrap_or(settings.step_position),
                }
        })
        .collect()
}

/// The state derivative as the function [`jacobian::central_differences`] differentiates.
fn derivative<'a>(
    model: &'a Model,
    damping: &'a ElementDamping,
    wind_speed: f64,
) -> impl FnMut(&[f64], &mut [f64]) + 'a {
    let mut buffer = Loads::default();
    move |x: &[f64], xdot: &mut [f64]| state_derivative_into(model, damping, wind_speed, x, xdot, &mut buffer)
}

/// Central-difference Jacobian of f at `x0` with the given per-state steps, column by
/// column: the oracle of [`jacobian_coloured`].
pub fn jacobian(model: &Model, damping: &ElementDamping, wind_speed: f64, x0: &[f64], steps: &[f64]) -> DMatrix<f64> {
    let m = x0.len();
    let plain = Colouring::plain(m, m);
    jacobian::dense_jacobian(&mut derivative(model, damping, wind_speed), x0, steps, &plain)
}

/// The same matrix as [`jacobian`], bit for bit, with the columns of each group of the
/// layout's colouring ([`StateLayout::colouring`], from its sparsity pattern) perturbed at
/// once: about 2 × 30 evaluations of f instead of 2 × (6n + 6) for the single tether.
pub fn jacobian_coloured(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    x0: &[f64],
    steps: &[f64],
) -> DMatrix<f64> {
    let colouring = model.layout().colouring();
    jacobian::dense_jacobian(&mut derivative(model, damping, wind_speed), x0, steps, colouring)
}
