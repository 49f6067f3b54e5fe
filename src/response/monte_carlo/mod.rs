//! Linear Monte Carlo of expected maxima (RESPONSE.md section 9): records of the exact
//! discrete system of a stationary linear process, started from its stationary covariance,
//! and the 5–95 % band of each output's largest value over a duration. Also the matrix
//! exponential and Van Loan's discrete noise integral (RESPONSE.md section 7(b)), which the
//! sampled-data controller uses too. Pure numerics: no model knowledge.
//!
//! Reproducible: the same seed gives the same numbers on every machine (own generator, own
//! logarithm, products in one fixed order, records combined in record order).

pub mod band;
mod dense;
pub mod discrete;
pub mod error;
pub mod expm;
pub mod maxima;
pub mod rng;

pub use band::Band;
pub use discrete::{discrete_system, DiscreteSystem};
pub use error::MonteCarloError;
pub use expm::{expm, van_loan};
pub use maxima::{run, Magnitude, MonteCarloMaxima, MonteCarloProblem, DEFAULT_RECORDS, WORK_CAP_FLOPS};
