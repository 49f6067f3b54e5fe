//! Errors that end a command, with their exit codes: 2 for bad input (case file, --set,
//! arguments, an output folder that is not a report), 1 for an analysis that could not be
//! completed (no trim, non-finite matrix) or an output that could not be written.

use crate::analysis::AnalysisError;
use crate::model::CaseError;
use crate::report::ReportError;

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Case(#[from] CaseError),
    #[error("{0}")]
    BadArgument(String),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error(transparent)]
    Report(#[from] ReportError),
    #[error("{failed} of {total} checks failed")]
    ChecksFailed { failed: usize, total: usize },
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Case(_) | Self::BadArgument(_) => 2,
            Self::Report(ReportError::NotAReport { .. }) => 2,
            Self::Analysis(AnalysisError::Trim(crate::trim::TrimError::InvalidWindSpeed(_))) => 2,
            Self::Analysis(_) | Self::Report(_) | Self::ChecksFailed { .. } => 1,
        }
    }
}
