//! State matrix `A = ∂f/∂X` by central differences (MODEL.md section 8).
//!
//! Column j: `(f(X* + h_j e_j) − f(X* − h_j e_j)) / (2 h_j)`, with h_j chosen by the
//! state's kind (position, velocity, angle, rate; [`LinearizeSettings`]). The thesis used
//! one-sided differences with h = 1e-5; central differences have an O(h²) truncation
//! error. An error estimate comes with every matrix: the same matrix at h/2, and the
//! largest entry change relative to A's largest entry. [`jacobian_coloured`] gives the
//! same matrix with 2 × 30 evaluations instead of 2 × (6n + 6), using the chain's
//! neighbour-only coupling (MODEL.md section 8).

use nalgebra::DMatrix;

use crate::model::loads::Loads;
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
    let mut buffer = Loads::default();
    for j in 0..m {
        let h = steps[j];
        x[j] = x0[j] + h;
        state_derivative_into(model, damping, wind_speed, &x, &mut fp, &mut buffer);
        x[j] = x0[j] - h;
        state_derivative_into(model, damping, wind_speed, &x, &mut fm, &mut buffer);
        x[j] = x0[j];
        for i in 0..m {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    a
}

/// The rows that state `column` can influence: `f` couples each tether node only to its
/// neighbours (element e depends on its two end nodes), and the aerostat only to node n−1.
fn influenced_rows(layout: &StateLayout, column: usize) -> Vec<usize> {
    let n = layout.elements;
    let a = layout.aerostat();
    let node_rows = |i: usize| (layout.node(i)..layout.node(i) + 6).collect::<Vec<_>>();
    let aerostat_rows = || (a..a + 12).collect::<Vec<_>>();
    let mut rows = vec![];
    if column >= a {
        rows.extend(aerostat_rows());
        if n >= 2 {
            rows.extend(node_rows(n - 1));
        }
    } else {
        let i = column / 6 + 1;
        for j in i.saturating_sub(1).max(1)..=(i + 1).min(n - 1) {
            rows.extend(node_rows(j));
        }
        if i == n - 1 {
            rows.extend(aerostat_rows());
        }
    }
    rows
}

/// Column groups that can be perturbed together: component c of every node i with the same
/// i mod 3 (their influenced rows never overlap), and each aerostat state on its own —
/// 18 + 12 groups whatever n is.
pub fn colours(layout: &StateLayout) -> Vec<Vec<usize>> {
    let mut groups = vec![];
    for residue in 0..3 {
        for c in 0..6 {
            let g: Vec<usize> = (1..layout.elements)
                .filter(|i| i % 3 == residue)
                .map(|i| layout.node(i) + c)
                .collect();
            if !g.is_empty() {
                groups.push(g);
            }
        }
    }
    groups.extend((layout.aerostat()..layout.len()).map(|k| vec![k]));
    groups
}

/// The same central-difference Jacobian as [`jacobian`], with the columns of each colour
/// perturbed at once (2 evaluations per colour instead of per column). Because every row
/// is computed from exactly the same arithmetic as in the plain version, the result is
/// bit-for-bit identical.
pub fn jacobian_coloured(
    model: &Model,
    damping: &ElementDamping,
    wind_speed: f64,
    x0: &[f64],
    steps: &[f64],
) -> DMatrix<f64> {
    let layout = StateLayout::new(model.tether.elements);
    let m = x0.len();
    let mut a = DMatrix::zeros(m, m);
    let mut x = x0.to_vec();
    let mut fp = vec![0.0; m];
    let mut fm = vec![0.0; m];
    let mut buffer = Loads::default();
    for group in colours(&layout) {
        for &j in &group {
            x[j] = x0[j] + steps[j];
        }
        state_derivative_into(model, damping, wind_speed, &x, &mut fp, &mut buffer);
        for &j in &group {
            x[j] = x0[j] - steps[j];
        }
        state_derivative_into(model, damping, wind_speed, &x, &mut fm, &mut buffer);
        for &j in &group {
            x[j] = x0[j];
            for i in influenced_rows(&layout, j) {
                a[(i, j)] = (fp[i] - fm[i]) / (2.0 * steps[j]);
            }
        }
    }
    a
}
