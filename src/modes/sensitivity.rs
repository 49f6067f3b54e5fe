//! Per-mode finite-difference uncertainty: how far an eigenvalue moves when every FD step
//! is halved (MODEL.md section 8), `|λ(h/2) − λ(h)|`.
//!
//! With `ΔA = A(h/2) − A(h)` (tiny: ~1e-9 of max |A| on the baseline), first-order
//! perturbation theory gives `λ(h/2) − λ(h) = wᴴΔA v / wᴴv + O(κ²‖ΔA‖²/gap)` with the left
//! and right eigenvectors w, v of the decomposition ([`eigen::EigenTriple`]). That costs a
//! sparse product per mode instead of a second eigenvalue solve (ΔA has the sparsity of A:
//! f couples neighbouring nodes only). It is used where the eigenvalue is well
//! conditioned, κ ≤ [`CONDITION_LIMIT`]; for a worse-conditioned eigenvalue (a defective
//! pair, like the neutral yaw at U = 0, moves like √‖ΔA‖, not ‖ΔA‖) the uncertainty is
//! the distance to the nearest eigenvalue of the h/2 block, from an eigenvalue solve done
//! only when a block has such a mode.

use nalgebra::{Complex, DMatrix};

use super::eigen::{self, EigenTriple};
use super::ModesError;

/// Above this eigenvalue condition number the first-order shift is not trusted. The
/// remainder relative to the shift is ~κ‖ΔA‖/gap; with ‖ΔA‖ ~ 1e-8 max |A| (the step
/// study) that stays small for the tether modes, whose κ stays below ~9e3 up to n = 100,
/// while the defective pairs (the U = 0 yaw pair, κ ~ 6e5–9e5) take the eigenvalue solve.
/// Checked against the h/2 eigenvalues in `tests/linearization.rs` (and, by the reviewer,
/// against A + 1000ΔA: agreement 1e-5…3e-4).
pub const CONDITION_LIMIT: f64 = 1e4;

/// The non-zero entries of `b − a`.
pub struct SparseDifference {
    entries: Vec<(usize, usize, f64)>,
}

impl SparseDifference {
    pub fn between(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Self {
        let mut entries = vec![];
        for j in 0..a.ncols() {
            for i in 0..a.nrows() {
                let d = b[(i, j)] - a[(i, j)];
                if d != 0.0 {
                    entries.push((i, j, d));
                }
            }
        }
        Self { entries }
    }

    /// `wᴴ D v / wᴴ v`: the first-order eigenvalue shift.
    pub fn first_order_shift(&self, t: &EigenTriple) -> Complex<f64> {
        let wdv: Complex<f64> = self
            .entries
            .iter()
            .map(|&(i, j, d)| t.left[i].conj() * t.vector[j] * d)
            .sum();
        wdv / t.left.dotc(&t.vector)
    }
}

/// |λ(h/2) − λ(h)| for each of `triples` (eigenpairs of `matrix`), with `half` the block at
/// half steps.
pub fn fd_uncertainties(
    matrix: &DMatrix<f64>,
    half: &DMatrix<f64>,
    triples: &[&EigenTriple],
) -> Result<Vec<f64>, ModesError> {
    let difference = SparseDifference::between(matrix, half);
    let mut out: Vec<Option<f64>> = triples
        .iter()
        .map(|t| {
            let shift = difference.first_order_shift(t).norm();
            (t.condition <= CONDITION_LIMIT && shift.is_finite()).then_some(shift)
        })
        .collect();
    if out.iter().any(Option::is_none) {
        let half_values = eigen::eigenvalues(half)?;
        for (slot, t) in out.iter_mut().zip(triples) {
            if slot.is_none() {
                *slot = Some(nearest_distance(&half_values, t.value));
            }
        }
    }
    Ok(out.into_iter().map(|d| d.unwrap_or(f64::INFINITY)).collect())
}

/// Distance from `value` to the nearest of `values`.
pub fn nearest_distance(values: &[Complex<f64>], value: Complex<f64>) -> f64 {
    values.iter().map(|h| (h - value).norm()).fold(f64::INFINITY, f64::min)
}
