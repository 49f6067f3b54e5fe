//! Errors of the model layer: a case that cannot be read, parsed or accepted.
//!
//! Every variant names the field or the place in the file, so that the user can fix the
//! case without reading the source. All of them are "bad input" (exit code 2).

use std::fmt;

/// One rule a case breaks: the dotted field path and the rule in words.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub field: String,
    pub rule: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.rule)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    #[error("cannot read case file {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        path: String,
        line: usize,
        column: usize,
        message: String,
    },
    #[error("--set {argument}: {reason}")]
    Override { argument: String, reason: String },
    #[error("{path}: {} problem(s):\n{}", problems.len(), list(problems))]
    Invalid { path: String, problems: Vec<Problem> },
}

fn list(problems: &[Problem]) -> String {
    problems
        .iter()
        .map(|p| format!("  - {p}"))
        .collect::<Vec<_>>()
        .join("\n")
}
