//! Errors that end a command, with their exit codes: 2 for bad input (case file, --set,
//! arguments, an output folder that is not a report, a job past its budget), 1 for an
//! analysis that could not be completed (no trim, a refused linearization, an eigen
//! failure — also inside `analyze --fd-study` and `bench`), failed checks, or an output
//! that could not be written (a file, a report folder or stdout).

use crate::analysis::AnalysisError;
use crate::model::error::clip_echoes;
use crate::model::CaseError;
use crate::report::ReportError;

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Case(#[from] CaseError),
    /// Echoed arguments are cut to 80 characters when displayed ([`clip_echoes`]).
    #[error("{}", clip_echoes(.0))]
    BadArgument(String),
    /// A refused wind speed or list of them: the flag (or case field), the text given, and
    /// the rule (exit 2).
    #[error("{flag}{}: {source}", text.as_deref().map(|t| format!(" {}", crate::model::error::clip(t))).unwrap_or_default())]
    WindSpeeds {
        flag: &'static str,
        text: Option<String>,
        source: crate::model::wind_speeds::WindSpeedsError,
    },
    /// A job past the time or memory budget ([`crate::budget`]): exit 2.
    #[error(transparent)]
    Budget(#[from] crate::budget::BudgetError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// A study's analysis that could not be completed (`analyze --fd-study`): exit 1.
    #[error(transparent)]
    Converge(#[from] crate::converge::ConvergeError),
    /// A timing's analysis that could not be completed: exit 1.
    #[error(transparent)]
    Bench(#[from] crate::bench::BenchError),
    #[error(transparent)]
    Report(#[from] ReportError),
    /// A simulation past its limits (exit 2) or one that diverged (exit 1).
    #[error(transparent)]
    Simulate(#[from] crate::simulate::SimulateError),
    /// Standard output could not be written (full disk, closed pipe): exit 1.
    #[error("{}", stdout_message(source))]
    Stdout { source: std::io::Error },
    /// A response that could not be computed (exit 1).
    #[error(transparent)]
    Response(#[from] crate::response::ResponseError),
    /// No stationary response: a mode is not damped (exit 1), with the report's sentence.
    #[error("{0}")]
    NotStationary(String),
    #[error("{failed} of {total} checks failed")]
    ChecksFailed { failed: usize, total: usize },
    /// A case's model that could not be built: a bad case (exit 2), or no passive tether
    /// lengths for a network (exit 1: an outcome of its trims).
    #[error(transparent)]
    System(#[from] crate::trim::system::SystemError),
    /// Margins of a case without a controller (exit 2), or whose analyses failed (exit 1).
    #[error(transparent)]
    Margins(#[from] crate::margins::MarginError),
    /// A sampled-data loop that could not be analysed (exit 1).
    #[error(transparent)]
    Sampled(#[from] crate::margins::sampled::SampledError),
}

impl CliError {
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Case(_) | Self::BadArgument(_) | Self::WindSpeeds { .. } | Self::Budget(_) => 2,
            Self::System(crate::trim::system::SystemError::Lengths { .. }) => 1,
            Self::System(_) => 2,
            Self::Report(
                ReportError::NotAReport { .. } | ReportError::NotAFile { .. } | ReportError::Protected { .. },
            ) => 2,
            Self::Analysis(AnalysisError::Trim(crate::trim::TrimError::InvalidWindSpeed(_))) => 2,
            Self::Simulate(e) if e.is_limit() => 2,
            Self::Simulate(_) => 1,
            Self::Margins(crate::margins::MarginError::NoController) => 2,
            Self::Margins(_) => 1,
            Self::Analysis(_)
            | Self::Converge(_)
            | Self::Bench(_)
            | Self::Report(_)
            | Self::ChecksFailed { .. }
            | Self::Response(_)
            | Self::Sampled(_)
            | Self::NotStationary(_)
            | Self::Stdout { .. } => 1,
        }
    }
}

/// A closed pipe gets a short message; any other stdout failure names its cause.
fn stdout_message(e: &std::io::Error) -> String {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        "stdout was closed before the output was written (broken pipe)".into()
    } else {
        format!("cannot write to stdout: {e}")
    }
}
