//! Errors of the modal layer.

#[derive(Debug, thiserror::Error)]
pub enum ModesError {
    #[error("state matrix entry ({row}, {column}) is not finite: no eigen-analysis")]
    NonFiniteMatrix { row: usize, column: usize },
    #[error("the eigen-decomposition of the {size}×{size} block did not converge")]
    NoConvergence { size: usize },
    #[error("the eigen-decomposition of the {size}×{size} block returned a non-finite eigenvalue")]
    NonFiniteEigenvalue { size: usize },
}
