//! Controller participation of a mode (RESPONSE.md section 8, NETWORK.md section 11): a
//! winch controller's states (delay, integrator, filter, lag: [`crate::model::control`])
//! carry no kinetic energy, so a mode's kinetic-energy shares cannot say whether it is the
//! controller's. Its **control share** is the controller's part of the mode's
//! **participation factors** (Pérez-Arriaga, Verghese & Schweppe 1982, "Selective modal
//! analysis with applications to electric power systems", IEEE Trans. PAS-101):
//!
//! ```text
//! p_k = w̄_k v_k / (wᴴv),   Σ_k p_k = 1,   control share = Σ_{k ∈ control} |p_k| / Σ_k |p_k|
//! ```
//!
//! with v and w the right and left eigenvectors in the block's coordinates. p_k is the
//! sensitivity of λ to the k-th diagonal entry of the block, so it does not change when a
//! state is rescaled (a unit of the integrator, m·s, against the positions' m): unlike a
//! share of ‖v‖², it needs no choice of scales. A block coordinate is a controller one when
//! its basis column touches only controller states (on a mirror plane the controllers of a
//! swapped pair of winches combine as `control.int2+3.sym`, still controller-only).
//!
//! A mode whose control share is at least [`CONTROL_DOMINANCE`] is named `control.<k>`,
//! k = 1, 2, … by increasing ω_n within its block (with the block's `.sym`/`.anti`
//! suffix on a mirror plane); the others keep their mechanical names.

use nalgebra::{Complex, DVector};

use crate::linearize::{Basis, BlockKind};
use crate::model::Model;

/// The control share from which a mode is the controller's (the classifier's 60 % rule
/// of NETWORK.md section 11).
pub const CONTROL_DOMINANCE: f64 = 0.6;

/// Which of a block's coordinates are controller coordinates (their basis column is zero
/// on every mechanical state); None without a controller.
pub fn control_coordinates(model: &Model, basis: &Basis) -> Option<Vec<bool>> {
    let c = model.control()?;
    let q = basis.columns(model.layout().len());
    Some(
        (0..q.ncols())
            .map(|k| (0..c.mechanical).all(|i| q[(i, k)] == 0.0))
            .collect(),
    )
}

/// The control share of the mode with right and left eigenvectors `right`, `left` (block
/// coordinates), given [`control_coordinates`]; None without a controller.
pub fn control_share(
    coordinates: Option<&[bool]>,
    right: &DVector<Complex<f64>>,
    left: &DVector<Complex<f64>>,
) -> Option<f64> {
    let coordinates = coordinates?;
    let participation = |k: usize| (left[k].conj() * right[k]).norm();
    let total: f64 = (0..right.len()).map(participation).sum();
    let control: f64 = (0..right.len()).filter(|&k| coordinates[k]).map(participation).sum();
    Some(if total > 0.0 { control / total } else { 0.0 })
}

/// The name of the k-th (1-based) control mode of block `block`.
pub fn control_name(k: usize, block: BlockKind) -> String {
    match block {
        BlockKind::Symmetric => format!("control.{k}.sym"),
        BlockKind::Antisymmetric => format!("control.{k}.anti"),
        _ => format!("control.{k}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Participation factors do not change under a rescaling of a state, a share of ‖v‖²
    /// does: the 2×2 system of a mechanical state and a controller state, the controller
    /// state in two units (×1 and ×1000).
    #[test]
    fn the_share_is_invariant_to_the_units_of_a_state() {
        let coordinates = [false, true];
        let share_of = |scale: f64| {
            // A = D A₀ D⁻¹ with D = diag(1, scale): v → D v, w → D⁻¹ w.
            let (v, w) = (
                DVector::from_vec(vec![Complex::new(1.0, 0.0), Complex::new(0.5 * scale, 0.2 * scale)]),
                DVector::from_vec(vec![Complex::new(0.3, 0.0), Complex::new(0.8 / scale, -0.1 / scale)]),
            );
            control_share(Some(&coordinates), &v, &w).unwrap()
        };
        let (a, b) = (share_of(1.0), share_of(1000.0));
        assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        // |p| = (0.3, |(0.8 + 0.1j)(0.5 + 0.2j)|): the control share is its part.
        let p2 = (Complex::new(0.8, 0.1) * Complex::new(0.5, 0.2)).norm();
        assert!((a - p2 / (0.3 + p2)).abs() < 1e-15);
        assert_eq!(control_share(None, &DVector::zeros(2), &DVector::zeros(2)), None);
    }
}
