//! Errors of the modal layer.

#[derive(Debug, Clone, thiserror::Error)]
pub enum ModesError {
    #[error("state matrix entry ({row}, {column}) is not finite: no eigen-analysis")]
    NonFiniteMatrix { row: usize, column: usize },
    #[error("the eigen-decomposition of the {size}×{size} block did not converge")]
    NoConvergence { size: usize },
    #[error("the eigen-decomposition of the {size}×{size} block did not return within {seconds:.0} s (faer's Schur iteration; the matrix may be badly scaled): no eigen-analysis at this speed")]
    Deadline { size: usize, seconds: f64 },
    #[error("the eigen-decomposition of the {size}×{size} block returned a non-finite eigenvalue")]
    NonFiniteEigenvalue { size: usize },
    #[error("the kinetic energy of the mode λ = {re:.6e} {im:+.6e}i is {energy:e}, not a positive finite number: its energy shares are undefined")]
    NonFiniteEnergy { re: f64, im: f64, energy: f64 },
}
