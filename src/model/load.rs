//! Reading a case: file → JSON tree → `--set` overrides → typed [`Case`] → value checks.

use std::path::Path;

use super::case::Case;
use super::error::CaseError;
use super::{overrides, validate};

/// Read, override and validate a case file.
pub fn load_case(path: &Path, overrides: &[String]) -> Result<Case, CaseError> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| CaseError::Io {
        path: shown.clone(),
        source,
    })?;
    parse_case(&text, &shown, overrides)
}

/// Parse case text (named `origin` in messages), apply overrides and validate.
pub fn parse_case(text: &str, origin: &str, overrides: &[String]) -> Result<Case, CaseError> {
    let parse_error = |e: serde_json::Error| CaseError::Parse {
        path: origin.to_string(),
        line: e.line(),
        column: e.column(),
        message: e.to_string(),
    };
    let mut tree: serde_json::Value = serde_json::from_str(text).map_err(parse_error)?;
    for argument in overrides {
        overrides::apply(&mut tree, argument)?;
    }
    let case: Case = if overrides.is_empty() {
        serde_json::from_str(text).map_err(parse_error)?
    } else {
        // Line numbers refer to the file; after overrides only the message is meaningful.
        serde_json::from_value(tree).map_err(|e| CaseError::Parse {
            path: format!("{origin} (after --set)"),
            line: 0,
            column: 0,
            message: e.to_string(),
        })?
    };
    let problems = validate::problems(&case);
    if problems.is_empty() {
        Ok(case)
    } else {
        Err(CaseError::Invalid {
            path: origin.to_string(),
            problems,
        })
    }
}
