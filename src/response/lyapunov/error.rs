//! Why a covariance route of this module gives no answer. Every variant names what failed with
//! numbers (shapes, indices, iteration counts); a route never returns a NaN result instead.

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LyapunovError {
    #[error("{name} must be square: it is {rows}×{columns}")]
    NotSquare {
        name: &'static str,
        rows: usize,
        columns: usize,
    },
    #[error("{name} is {rows}×{columns}, expected {expected_rows}×{expected_columns}")]
    ShapeMismatch {
        name: &'static str,
        rows: usize,
        columns: usize,
        expected_rows: usize,
        expected_columns: usize,
    },
    #[error("{name} has {len} entries, expected {expected}")]
    LengthMismatch {
        name: &'static str,
        len: usize,
        expected: usize,
    },
    #[error("{name} entry ({row}, {column}) is not finite")]
    NonFinite {
        name: &'static str,
        row: usize,
        column: usize,
    },
    #[error("{what} is singular (or its inverse is not finite) at iteration {iteration}")]
    Singular { what: &'static str, iteration: usize },
    #[error("the sign iteration did not converge in {iterations} iterations (last ‖A_k+1 − A_k‖_F = {last_change:e}, ‖A_k+1 + I‖_F/√n = {distance:e})")]
    NoConvergence {
        iterations: usize,
        last_change: f64,
        distance: f64,
    },
    #[error("the sign iteration converged after {iterations} iterations to a sign with {unstable} eigenvalue(s) +1: A is not Hurwitz (eigenvalues in the right half-plane), the equation has no covariance solution")]
    NotStable { iterations: usize, unstable: usize },
    #[error("{name}: {rule}")]
    InvalidInput { name: &'static str, rule: String },
    #[error("a_aug entry ({row}, {column}) = {value:e} breaks the block structure [[A, M], [0, F]] with F block diagonal in the given filter blocks: it must be zero")]
    OutsideBlocks { row: usize, column: usize, value: f64 },
    #[error("{what} is singular for the pair ({first}, {second}): λ_a + conj λ_b = 0 (an eigenvalue on the imaginary axis, or a non-Hurwitz system)")]
    SingularPair {
        what: &'static str,
        first: usize,
        second: usize,
    },
    #[error("the Kronecker system of size {size} is too large for the brute-force solver (at most {max} unknowns)")]
    TooLarge { size: usize, max: usize },
    #[error("{what} is not finite at ω = {omega:e} rad/s")]
    NonFiniteIntegrand { what: &'static str, omega: f64 },
    #[error(
        "{what} changed shape at ω = {omega:e} rad/s: {rows}×{columns}, expected {expected_rows}×{expected_columns}"
    )]
    IntegrandShape {
        what: &'static str,
        omega: f64,
        rows: usize,
        columns: usize,
        expected_rows: usize,
        expected_columns: usize,
    },
    #[error("the {end} tail of the spectrum is not integrable: fitted Φ ∝ ω^{exponent:.3} at ω = {omega:e} rad/s (the variance is infinite or the range too short)")]
    TailNotIntegrable {
        end: &'static str,
        exponent: f64,
        omega: f64,
    },
    #[error("the quadrature used its {evaluations} evaluations with the error estimate {estimate:e} above the tolerance {tolerance:e}")]
    QuadratureBudget {
        evaluations: usize,
        estimate: f64,
        tolerance: f64,
    },
}
