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
    let mut tree: serde_json::Value = serde_json::from_str(text).map_err(|e| CaseError::Parse {
        path: origin.to_string(),
        location: Some((e.line(), e.column())),
        field: None,
        message: e.to_string(),
    })?;
    for argument in overrides {
        overrides::apply(&mut tree, argument)?;
    }
    let shape_error = |e: serde_path_to_error::Error<serde_json::Error>| {
        // Name list elements with dots, as `--set` and the value checks do: `list.1.name`.
        let field = e.path().to_string().replace('[', ".").replace(']', "");
        let inner = e.into_inner();
        CaseError::Parse {
            // Line numbers refer to the file; after overrides only the field is meaningful.
            path: if overrides.is_empty() {
                origin.to_string()
            } else {
                format!("{origin} (after --set)")
            },
            location: (overrides.is_empty() && inner.line() > 0).then(|| (inner.line(), inner.column())),
            field: (field != ".").then_some(field),
            message: inner.to_string().replace("expected usize", "expected a whole number"),
        }
    };
    let case: Case = if overrides.is_empty() {
        serde_path_to_error::deserialize(&mut serde_json::Deserializer::from_str(text)).map_err(shape_error)?
    } else {
        serde_path_to_error::deserialize(tree).map_err(shape_error)?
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
