//! The relative Lyapunov residual estimated on random probes, for a P known only in factored
//! form (the modal route: `P G = Re(T P̃ Tᴴ G)` costs O(n² k), P itself O(n³)).
//!
//! With R = A P + P Aᵀ + Q and G an N×k matrix of independent N(0, 1) entries (fixed seed
//! [`SEED`], [`PROBES`] columns),
//!
//! ```text
//! ρ̂ = ‖R G‖_F / (2‖A‖_F ‖P G‖_F + ‖Q G‖_F)
//! ```
//!
//! estimates [`super::residual::relative_residual`]'s `‖R‖_F / (2‖A‖_F‖P‖_F + ‖Q‖_F)`: for any
//! matrix X, `E‖X G‖_F² = k ‖X‖_F²`, so each of the three norms is estimated by the same
//! probes (the common factor √k cancels). `R G = A (P G) + P (Aᵀ G) + Q G` needs P only as
//! applied to the 2k columns `G` and `Aᵀ G`.
//!
//! **How far to trust it.** `‖X G‖_F² = Σ_i σ_i² χ²_k,i` (σ_i the singular values of X, the χ²
//! independent), so `‖X G‖_F²/k` is `‖X‖_F²` times a weighted mean of χ²_k/k variables; its
//! lower tail is heaviest when X has rank one, where it is exactly χ²_k/k. With k = 16:
//! P(χ²₁₆/16 < 1/4) ≈ 1e-3 and P(χ²₁₆/16 < 1/16) ≈ 1e-7, i.e. the numerator underestimates
//! ‖R‖_F by more than 2× with probability ≤ 1e-3 and by more than 4× with probability
//! ≤ 1e-7, for any R (a full-rank R concentrates much closer to 1). Each denominator norm
//! (‖P G‖_F, ‖Q G‖_F) is overestimated by more than 2× with probability ≤ P(χ²₁₆ > 64) ≈ 1e-7.
//! So, outside a union of these tails of probability < 3e-7, the true relative residual is at
//! most 8ρ̂. The probes are fixed (a seeded generator), so the estimate is deterministic; R is
//! not built to defeat them. A caller's acceptance threshold far above round-off (1e-8
//! against ≈ 1e-14) absorbs such a factor.
//!
//! The same probes give `‖Im (T P̃ Tᴴ) G‖_F / ‖Re (T P̃ Tᴴ) G‖_F`, the estimate of the
//! imaginary part a conjugation-closed eigen-set leaves at round-off.

use nalgebra::{Complex, DMatrix};

use crate::response::monte_carlo::rng::{Normal, Xoshiro256StarStar};

/// Probe columns.
pub const PROBES: usize = 16;

/// The probes' seed (any fixed value: the estimate is deterministic).
pub const SEED: u64 = 0x05ee_d1a9;

/// The two probe estimates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbeEstimate {
    /// ρ̂ (module docs), in [0, 1] up to round-off; 0 when A, P and Q all vanish on the probes.
    pub residual: f64,
    /// `‖Im S G‖_F / ‖Re S G‖_F` for S = `apply`'s operator (0 when its real part vanishes).
    pub imaginary: f64,
}

/// The probe estimates for `A P + P Aᵀ + B Bᵀ`, P = Re S and `apply(G) = S G` (N×k complex
/// for a real N×k G), A N×N, B N×q (the caller has checked the shapes).
pub fn probe_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    apply: impl Fn(&DMatrix<f64>) -> DMatrix<Complex<f64>>,
) -> ProbeEstimate {
    let total = a.nrows();
    let mut normal = Normal::new(Xoshiro256StarStar::seed_from_u64(SEED));
    let mut g = DMatrix::<f64>::zeros(total, PROBES);
    normal.fill(g.as_mut_slice());
    let s_g = apply(&g);
    let p_g = s_g.map(|z| z.re);
    let p_atg = apply(&a.tr_mul(&g)).map(|z| z.re);
    let q_g = b * b.tr_mul(&g);
    let r_g = a * &p_g + p_atg + &q_g;
    let denominator = 2.0 * a.norm() * p_g.norm() + q_g.norm();
    let residual = if denominator == 0.0 {
        0.0
    } else {
        r_g.norm() / denominator
    };
    let real = p_g.norm();
    let imaginary = if real > 0.0 {
        s_g.map(|z| z.im).norm() / real
    } else {
        0.0
    };
    ProbeEstimate { residual, imaginary }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On a small system with P known exactly the estimate is 0 to round-off, and on a
    /// perturbed P it is within a factor 4 of the exact relative residual.
    #[test]
    fn estimates_the_relative_residual() {
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -2.0]);
        let b = DMatrix::from_row_slice(2, 1, &[1.0, 1.0]);
        // A P + P Aᵀ + BBᵀ = 0: P_ij = 1/(−a_i − a_j) = [[1/2, 1/3], [1/3, 1/4]].
        let p = DMatrix::from_row_slice(2, 2, &[0.5, 1.0 / 3.0, 1.0 / 3.0, 0.25]);
        let exact = |p: DMatrix<f64>| move |g: &DMatrix<f64>| (&p * g).map(|v| Complex::new(v, 0.0));
        let e = probe_residual(&a, &b, exact(p.clone()));
        assert!(e.residual < 1e-15 && e.imaginary == 0.0, "{e:?}");
        let wrong = &p + DMatrix::from_row_slice(2, 2, &[1e-3, 0.0, 0.0, -2e-3]);
        let truth = super::super::residual::relative_residual(&a, &wrong, &(&b * b.transpose()));
        let e = probe_residual(&a, &b, exact(wrong.clone()));
        assert!(
            e.residual > truth / 4.0 && e.residual < truth * 4.0,
            "{e:?} against {truth:e}"
        );
    }
}
