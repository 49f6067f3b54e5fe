//! State matrix `A = ∂f/∂X` by central differences (MODEL.md section 8).
//!
//! Column j: `(f(X* + h_j e_j) − f(X* − h_j e_j)) / (2 h_j)`, with h_j chosen by the
//! state's kind (position, velocity, angle, rate; [`LinearizeSettings`]). The thesis used
//! one-sided differences with h = 1e-5; central differences have an O(h²) truncation
//! error. An error estimate comes with every matrix: the same matrix at h/2, and the
//! largest entry change relative to A's largest entry.

use nalgebra::DMatrix;

use crate::model::state::StateKind;
use crate::model::{state_derivative_into, ElementDamping, Model, StateLayout};
use crate::settings::LinearizeSettings;

/// Step for each state [its unit].
pub fn steps(layout: &StateLayout, settings: &LinearizeSettings, scale: f64) -> Vec<f64> {
    (0..layout.len())
        .map(|i| {
            scale
                * match layout.kind(i) {
                    StateKind::Position => settings.step_position,
                    StateKind::Velocity => settings.step_velocity,
                    StateKind::Angle => settings.step_angle,
                    StateKind::Rate => settings.step_rate,
                }
        })
        .collect()
}

/// Central-difference Jacobian of f at `x0` with the given per-state steps.
pub fn jacobian(model: &Model, damping: &ElementDamping, wind_speed: f64, x0: &[f64], steps: &[f64]) -> DMatrix<f64> {
    let m = x0.len();
    let mut a = DMatrix::zeros(m, m);
    let mut x = x0.to_vec();
    let mut fp = vec![0.0; m];
    let mut fm = vec![0.0; m];
    for j in 0..m {
        let h = steps[j];
        x[j] = x0[j] + h;
        state_derivative_into(model, damping, wind_speed, &x, &mut fp);
        x[j] = x0[j] - h;
        state_derivative_into(model, damping, wind_speed, &x, &mut fm);
        x[j] = x0[j];
        for i in 0..m {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    a
}
