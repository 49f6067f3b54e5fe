//! Reading a case: file → JSON tree → `--set` overrides → typed [`Case`] → value checks.
//!
//! A case file is read up to [`MAX_CASE_BYTES`] (4 MiB; the baseline is 9 KB): a bigger
//! file, or a stream that does not end within it (a FIFO, `/dev/zero`), is refused as bad
//! input naming the limit, without reading more than one byte past it. Shape problems are
//! all listed ([`super::shape`]), then all value problems ([`super::validate`]).

use std::io::Read;
use std::path::Path;

use super::case::Case;
use super::error::CaseError;
use super::provenance::Provenance;
use super::{overrides, shape, validate};

/// The largest case file read [bytes]: 4 MiB.
pub const MAX_CASE_BYTES: u64 = 4 * 1024 * 1024;

/// Read, override and validate a case file.
pub fn load_case(path: &Path, overrides: &[String]) -> Result<Case, CaseError> {
    let text = read_case_file(path)?;
    parse_case(&text, &path.display().to_string(), overrides)
}

/// Read, override and validate a case file, with its [`Provenance`] (the path, the hash of
/// the bytes read, the overrides in order) for the reports.
pub fn load_case_recorded(path: &Path, overrides: &[String]) -> Result<(Case, Provenance), CaseError> {
    let text = read_case_file(path)?;
    let case = parse_case(&text, &path.display().to_string(), overrides)?;
    Ok((case, Provenance::from_file(path, text.as_bytes(), overrides)))
}

/// Every case file this process has read (canonical paths): a report folder that would
/// hold one of them is never replaced, even with `--force` (`report::folder`).
static INPUTS: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// The case files read so far (canonical paths).
pub fn inputs_read() -> Vec<std::path::PathBuf> {
    INPUTS.lock().map(|v| v.clone()).unwrap_or_default()
}

/// The text of a case file, at most [`MAX_CASE_BYTES`] of it: a regular file's size is
/// checked first, anything else (a FIFO, a device) is read to one byte past the limit.
pub fn read_case_file(path: &Path) -> Result<String, CaseError> {
    if let (Ok(canonical), Ok(mut inputs)) = (std::fs::canonicalize(path), INPUTS.lock()) {
        if !inputs.contains(&canonical) {
            inputs.push(canonical);
        }
    }
    let shown = path.display().to_string();
    let io = |source| CaseError::Io {
        path: shown.clone(),
        source,
    };
    let too_large = || CaseError::TooLarge {
        path: shown.clone(),
        limit_bytes: MAX_CASE_BYTES,
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if meta.is_dir() {
        return Err(io(std::io::Error::other("is a folder, not a case file")));
    }
    if meta.is_file() && meta.len() > MAX_CASE_BYTES {
        return Err(too_large());
    }
    let mut bytes = vec![];
    file.take(MAX_CASE_BYTES + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > MAX_CASE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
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
    // Line numbers refer to the file; after overrides only the field is meaningful.
    let path = if overrides.is_empty() {
        origin.to_string()
    } else {
        format!("{origin} (after --set)")
    };
    // Without overrides the first problem is found in the text, for its line and column.
    let first = if overrides.is_empty() {
        match serde_path_to_error::deserialize::<_, Case>(&mut serde_json::Deserializer::from_str(text)) {
            Ok(case) => return validated(case, origin),
            Err(e) => {
                let inner = e.inner();
                let location = (inner.line() > 0).then(|| (inner.line(), inner.column()));
                Some(shape::problem(&e.path().to_string(), inner, location))
            }
        }
    } else {
        None
    };
    match shape::deserialize(&tree, first) {
        Ok(case) => validated(case, origin),
        Err((mut problems, more)) if problems.len() == 1 && !more => {
            let p = problems.remove(0);
            Err(CaseError::Parse {
                path,
                location: p.location,
                field: p.field,
                message: p.message,
            })
        }
        Err((problems, more)) => Err(CaseError::Shapes { path, problems, more }),
    }
}

fn validated(case: Case, origin: &str) -> Result<Case, CaseError> {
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
