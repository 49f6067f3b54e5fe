//! Errors of `bench`: an analysis a timing needs could not be completed (no trim at the
//! bench speed, a refused linearization, an eigen failure), or the case at a count is not
//! valid. Timings are never partial: the bench stops at the first such count.

use std::sync::Arc;

use crate::analysis::AnalysisError;
use crate::model::CaseError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum BenchError {
    /// With `elements` tether elements at `wind_speed` [m/s].
    #[error("n = {elements}: {source}")]
    Analysis {
        elements: usize,
        wind_speed: f64,
        source: AnalysisError,
    },
    /// The case with `elements` tether elements is not a valid case (`Model::from_case`);
    /// shared (`Arc`) to keep the error `Clone`.
    #[error("n = {elements}: {source}")]
    Case { elements: usize, source: Arc<CaseError> },
    /// The network case with `elements` ground-tether elements does not build
    /// (`crate::trim::system::model_of`: its spec, its passive lengths).
    #[error("n = {elements}: {source}")]
    System {
        elements: usize,
        source: Box<crate::trim::system::SystemError>,
    },
    /// The response timing's set-up (the model, the analysis, the response) failed.
    #[error("response bench: {0}")]
    Setup(String),
}
