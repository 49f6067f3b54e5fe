//! Errors of the trim layer: only "could not start". A trim that runs and fails is a
//! [`super::TrimStatus`], not an error.

#[derive(Debug, Clone, thiserror::Error)]
pub enum TrimError {
    #[error("wind speed must be a finite number in [0, 100] m/s (incompressible aerodynamics, Mach < 0.3), got {}", crate::format::fmt_num(*.0))]
    InvalidWindSpeed(f64),
    #[error("the conic solver could not be set up: {0}")]
    ConicSetup(String),
    #[error("the trim guess has {found} states, the model's layout {expected}")]
    GuessLength { expected: usize, found: usize },
}
