//! Errors of the check layer: an analysis a check needs could not be completed. Such an
//! error is not a failure of `check` itself: every check that needed the analysis is a
//! failed [`super::CheckResult`] whose reason is the error's text.

use crate::analysis::AnalysisError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum CheckError {
    /// The analysis of `case` at `wind_speed` [m/s] did not complete; the text is the
    /// analysis layer's own.
    #[error("{source}")]
    Analysis {
        case: String,
        wind_speed: f64,
        /// The point-mass variant (`aerostat.freeze_rotation` forced on) was analysed.
        rotation_frozen: bool,
        source: AnalysisError,
    },
    /// The case's model could not be built (a network without passive lengths, …).
    #[error("{source}")]
    System {
        case: String,
        source: crate::trim::system::SystemError,
    },
}
