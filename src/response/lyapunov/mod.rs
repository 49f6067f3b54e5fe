//! Continuous Lyapunov equations `A P + P Aᵀ + Q = 0` (RESPONSE.md section 4), A real n×n
//! Hurwitz, Q real symmetric positive semi-definite; for unit-intensity white noise through B,
//! `Q = B Bᵀ` (`B W Bᵀ` for intensity W). Pure numerics: no model knowledge.
//!
//! Three routes, each reporting its accuracy:
//! - [`sign::sign_lyapunov`]: Newton's iteration on the matrix sign function, for any Hurwitz
//!   A (the robust fallback; O(n³) a step, 8–20 steps);
//! - [`modal::modal_covariance`]: the block-triangular modal route for an augmented system
//!   `[[A, M], [0, F]]` with A's eigen-decomposition given and F block diagonal (the fast
//!   production route: the covariance kept in modal coordinates, its residual estimated on
//!   random probes, [`probe`]; its accuracy degrades with cond(V), reported);
//!   [`modal::modal_lyapunov`] forms the full P with its exact residual;
//! - [`frequency::frequency_covariance`]: the output covariance `∫₀^∞ Re(H Φ_in Hᴴ) dω` by
//!   adaptive quadrature in ln ω with analytic tail bounds (the reference), with
//!   [`resolvent::resolvent_transfer`] the direct `C (jωI − A)⁻¹ B`.
//!
//! [`kronecker::kronecker_lyapunov`] is the brute-force oracle for n ≤ 12. Every route
//! reports the relative residual `‖AP + PAᵀ + Q‖_F / (2‖A‖_F‖P‖_F + ‖Q‖_F)`
//! ([`residual::relative_residual`]; [`modal::modal_covariance`] its probe estimate) or, for
//! the frequency route, an error estimate. Faults
//! are [`LyapunovError`]s, never NaN results.
//!
//! RESPONSE.md names Bartels–Stewart on a real Schur form; faer 0.24 keeps its real Schur form
//! crate-private, so the sign function is the general route here [choice].

pub mod check;
pub mod error;
pub mod frequency;
pub mod kronecker;
pub mod modal;
pub mod modal_blocks;
pub mod modal_covariance;
pub mod modal_solution;
pub mod probe;
pub mod product;
pub mod quadrature;
pub mod residual;
pub mod resolvent;
pub mod sign;
pub mod solution;

pub use error::LyapunovError;
pub use frequency::{frequency_covariance, FrequencyCovariance, LightPole, QuadratureSettings, Tail};
pub use kronecker::kronecker_lyapunov;
pub use modal::{modal_covariance, modal_lyapunov, ModalProblem};
pub use modal_covariance::{ModalCovariance, OutputShares};
pub use modal_solution::ModalSolution;
pub use residual::relative_residual;
pub use resolvent::resolvent_transfer;
pub use sign::{sign_lyapunov, SignScaling, SignSettings};
pub use solution::LyapunovSolution;
