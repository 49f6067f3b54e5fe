//! Errors of `bench`: an analysis a timing needs could not be completed (no trim at the
//! bench speed, a refused linearization, an eigen failure). Timings are never partial: the
//! bench stops at the first such count.

use crate::analysis::AnalysisError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum BenchError {
    /// With `elements` tether elements at `wind_speed` [m/s].
    #[error("n = {elements}: {source}")]
    Analysis {
        elements: usize,
        wind_speed: f64,
        source: AnalysisError,
    },
}
