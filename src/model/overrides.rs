//! `--set key=value`: override any case field by its dotted path.
//!
//! The override is applied to the case's JSON tree before it is deserialized, so an
//! overridden case goes through exactly the same parsing and validation as a file: an
//! unknown path is an unknown field, a wrong type is a type error. Array elements are
//! addressed by index (`aerostat.fins.list.0.roll_deg`). The value is read as JSON when
//! it parses as JSON (`33.3`, `true`, `[1,2,3]`), else as a string (`relative`).
//!
//! Limits (bad input, exit 2): a key of at most [`MAX_KEY_BYTES`] bytes and
//! [`MAX_KEY_COMPONENTS`] components (no case field is deeper than 6; a path of 60 000
//! components built a tree whose drop and deserialization overflowed the stack), a value of
//! at most [`MAX_VALUE_BYTES`] bytes (a JSON value nested deeper than serde_json's 128
//! levels would otherwise be taken silently as a string). The path is walked iteratively.

use serde_json::Value;

use super::error::CaseError;

/// At most this many bytes in a `--set` key.
pub const MAX_KEY_BYTES: usize = 256;
/// At most this many dotted components in a `--set` key.
pub const MAX_KEY_COMPONENTS: usize = 32;
/// At most this many bytes in a `--set` value.
pub const MAX_VALUE_BYTES: usize = 4096;

/// Parse `key=value` into the path and the JSON value.
pub fn parse_assignment(argument: &str) -> Result<(Vec<String>, Value), CaseError> {
    let bad = |reason: &str| CaseError::Override {
        argument: argument.to_string(),
        reason: reason.to_string(),
    };
    let (key, raw) = argument
        .split_once('=')
        .ok_or_else(|| bad("expected key=value, e.g. tether.length=100"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(bad("the key before '=' is empty"));
    }
    if key.len() > MAX_KEY_BYTES {
        return Err(bad(&format!(
            "the key is {} bytes long, at most {MAX_KEY_BYTES}",
            key.len()
        )));
    }
    let components = key.split('.').count();
    if components > MAX_KEY_COMPONENTS {
        return Err(bad(&format!(
            "the key has {components} components, at most {MAX_KEY_COMPONENTS}"
        )));
    }
    let path: Vec<String> = key.split('.').map(str::to_string).collect();
    if path.iter().any(String::is_empty) {
        return Err(bad("the key has an empty component (two dots in a row?)"));
    }
    let raw = raw.trim();
    if raw.is_empty() {
        return Err(bad("the value after '=' is empty"));
    }
    if raw.len() > MAX_VALUE_BYTES {
        return Err(bad(&format!(
            "the value is {} bytes long, at most {MAX_VALUE_BYTES}",
            raw.len()
        )));
    }
    let value = serde_json::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
    Ok((path, value))
}

/// Apply one override to a JSON tree. Missing object keys are created (the case schema
/// then decides whether they exist); arrays must already hold the index.
pub fn apply(tree: &mut Value, argument: &str) -> Result<(), CaseError> {
    let (path, value) = parse_assignment(argument)?;
    let bad = |reason: String| CaseError::Override {
        argument: argument.to_string(),
        reason,
    };
    let mut node = tree;
    for (depth, key) in path.iter().enumerate() {
        let here = path[..depth].join(".");
        let last = depth + 1 == path.len();
        node = match node {
            Value::Object(map) => {
                if last {
                    map.insert(key.clone(), value);
                    return Ok(());
                }
                map.entry(key.clone())
                    .or_insert_with(|| Value::Object(Default::default()))
            }
            Value::Array(items) => {
                let index: usize = key
                    .parse()
                    .map_err(|_| bad(format!("`{here}` is a list: `{key}` must be an index")))?;
                let len = items.len();
                let slot = items
                    .get_mut(index)
                    .ok_or_else(|| bad(format!("`{here}` has {len} entries, index {index} is out of range")))?;
                if last {
                    *slot = value;
                    return Ok(());
                }
                slot
            }
            other => {
                return Err(bad(format!(
                    "`{here}` is a value ({}), not a section: `{key}` cannot be set inside it",
                    kind(other)
                )))
            }
        };
    }
    unreachable!("a non-empty path always returns inside the loop")
}

fn kind(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "a section",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn sets_numbers_strings_and_list_entries() {
        let mut tree = json!({"tether": {"length": 300.0}, "fins": [{"roll_deg": 90}]});
        apply(&mut tree, "tether.length=33.3").unwrap();
        apply(&mut tree, "form=relative").unwrap();
        apply(&mut tree, "fins.0.roll_deg=45").unwrap();
        assert_eq!(tree["tether"]["length"], json!(33.3));
        assert_eq!(tree["form"], json!("relative"));
        assert_eq!(tree["fins"][0]["roll_deg"], json!(45));
    }

    #[test]
    fn rejects_malformed_assignments() {
        let mut tree = json!({"tether": {"length": 300.0}, "fins": []});
        for bad in [
            "tether.length",
            "=3",
            "a..b=1",
            "tether.length=",
            "fins.x=1",
            "fins.3=1",
        ] {
            assert!(apply(&mut tree, bad).is_err(), "{bad} should be rejected");
        }
        assert!(apply(&mut tree, "tether.length.x=1").is_err());
    }
}
