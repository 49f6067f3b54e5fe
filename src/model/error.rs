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
    /// Not JSON, or JSON of the wrong shape (unknown or missing field, wrong type).
    #[error("{path}{}: {}{message}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default(), field.as_ref().map(|f| format!("{f}: ")).unwrap_or_default())]
    Parse {
        path: String,
        /// Line and column in the file, when the text itself is at fault.
        location: Option<(usize, usize)>,
        /// Dotted path of the offending field, when known.
        field: Option<String>,
        message: String,
    },
    /// Several shape problems (unknown or missing fields, wrong types), all of them listed:
    /// see [`super::shape`] for how they are collected.
    #[error("{path}: {} problem(s) of shape{}:\n{}", problems.len(), if *more { format!(" (the first {})", problems.len()) } else { String::new() }, list(problems))]
    Shapes {
        path: String,
        problems: Vec<ShapeProblem>,
        /// More problems may follow the listed ones (the list is capped).
        more: bool,
    },
    /// The file is larger than [`super::load::MAX_CASE_BYTES`] (or a stream that does not end).
    #[error("{path}: a case file may hold at most {limit_bytes} bytes (4 MiB); this one holds more")]
    TooLarge { path: String, limit_bytes: u64 },
    #[error("--set {argument}: {reason}")]
    Override { argument: String, reason: String },
    #[error("{path}: {} problem(s):\n{}", problems.len(), list(problems))]
    Invalid { path: String, problems: Vec<Problem> },
}

/// One shape problem of a case: where (line and column when the file's text is at fault),
/// which field (dotted path), and serde's rule in words.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeProblem {
    pub location: Option<(usize, usize)>,
    pub field: Option<String>,
    pub message: String,
}

impl fmt::Display for ShapeProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((l, c)) = self.location {
            write!(f, "{l}:{c}: ")?;
        }
        if let Some(field) = &self.field {
            write!(f, "{field}: ")?;
        }
        write!(f, "{}", self.message)
    }
}

/// At most this many problems are printed; the count says how many there are.
const LISTED: usize = 20;

fn list<T: fmt::Display>(problems: &[T]) -> String {
    let mut lines: Vec<String> = problems.iter().take(LISTED).map(|p| format!("  - {p}")).collect();
    if problems.len() > LISTED {
        lines.push(format!("  … and {} more", problems.len() - LISTED));
    }
    lines.join("\n")
}
