//! The shape of a case — unknown or missing fields, wrong types, unknown variants — with
//! every problem listed, not only the first.
//!
//! serde stops at the first shape error, so the collection repairs and retries: each error
//! (located by `serde_path_to_error`) is recorded, the offending spot of the JSON tree is
//! repaired — an unknown key is removed; a missing or ill-typed value is replaced by the
//! value at the same path in the baseline case (`cases/baseline.json`, compiled in, list
//! indices mapped to its first entry), else by a value of the type the message expects,
//! else by a few plain values in turn — and the tree is deserialized again. An error at or
//! under a repaired spot is a consequence of the repair and is not reported. At most
//! [`MAX_SHAPE_PROBLEMS`] are listed; the collection also stops when a spot cannot be
//! repaired or after [`MAX_ROUNDS`] retries, so it always ends. The value rules
//! ([`super::validate`]) run once the shape is right.

use std::collections::HashMap;

use serde_json::{Map, Value};
use serde_path_to_error::Segment;

use super::case::Case;
use super::error::ShapeProblem;

/// At most this many shape problems are listed.
pub const MAX_SHAPE_PROBLEMS: usize = 20;
/// At most this many repair-and-retry rounds.
pub const MAX_ROUNDS: usize = 200;

const TEMPLATE: &str = include_str!("../../cases/baseline.json");

/// The shape problems of a tree: `Ok` with the case, or the problems (the first one given
/// as `first` when the caller found it in the text, with its line and column) and whether
/// more may follow the listed ones.
pub fn deserialize(tree: &Value, first: Option<ShapeProblem>) -> Result<Case, (Vec<ShapeProblem>, bool)> {
    let mut problems: Vec<ShapeProblem> = first.into_iter().collect();
    let mut work = tree.clone();
    let template: Value = serde_json::from_str(TEMPLATE).unwrap_or(Value::Null);
    let mut repaired: Vec<String> = vec![];
    let mut attempts: HashMap<String, usize> = HashMap::new();
    let mut more = false;
    for _ in 0..MAX_ROUNDS {
        let error = match serde_path_to_error::deserialize::<_, Case>(&work) {
            Ok(case) if problems.is_empty() => return Ok(case),
            Ok(_) => return Err((problems, false)),
            Err(e) => e,
        };
        let segments: Vec<Key> = error.path().iter().map_while(Key::of).collect();
        let problem = problem(&error.path().to_string(), error.inner(), None);
        let field = dotted(&segments);
        let consequence = repaired.iter().any(|r| covers(r, &field));
        let known = problems
            .iter()
            .any(|q| q.field == problem.field && without_location(&q.message) == problem.message);
        if !consequence && !known {
            if problems.len() == MAX_SHAPE_PROBLEMS {
                more = true;
                break;
            }
            problems.push(problem.clone());
        }
        if !repair(
            &mut work,
            &template,
            &segments,
            &problem.message,
            &mut repaired,
            &mut attempts,
        ) {
            more = true;
            break;
        }
    }
    if problems.is_empty() {
        // Only reachable if the rounds ran out without a reportable error.
        problems.push(ShapeProblem {
            location: None,
            field: None,
            message: "the case's shape could not be checked".into(),
        });
    }
    Err((problems, more))
}

/// A serde error as a problem: list elements named with dots (`list.1.name`), as `--set`
/// and the value checks do; the line and column only when `location` is wanted.
pub fn problem(path: &str, inner: &serde_json::Error, location: Option<(usize, usize)>) -> ShapeProblem {
    let field = path.replace('[', ".").replace(']', "");
    ShapeProblem {
        location,
        field: (field != ".").then_some(field),
        message: inner.to_string().replace("expected usize", "expected a whole number"),
    }
}

/// serde_json ends a located message with " at line L column C".
fn without_location(message: &str) -> &str {
    match message.rfind(" at line ") {
        Some(k) => &message[..k],
        None => message,
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Key {
    Index(usize),
    Name(String),
}

impl Key {
    fn of(segment: &Segment) -> Option<Key> {
        match segment {
            Segment::Seq { index } => Some(Key::Index(*index)),
            Segment::Map { key } => Some(Key::Name(key.clone())),
            Segment::Enum { variant } => Some(Key::Name(variant.clone())),
            Segment::Unknown => None,
        }
    }
}

fn dotted(keys: &[Key]) -> String {
    keys.iter()
        .map(|k| match k {
            Key::Index(i) => i.to_string(),
            Key::Name(n) => n.clone(),
        })
        .collect::<Vec<_>>()
        .join(".")
}

/// Is `field` the repaired spot `spot` or inside it? (The root "" covers everything.)
fn covers(spot: &str, field: &str) -> bool {
    spot.is_empty() || field == spot || field.starts_with(&format!("{spot}."))
}

fn node<'a>(tree: &'a mut Value, keys: &[Key]) -> Option<&'a mut Value> {
    keys.iter().try_fold(tree, |v, k| match (v, k) {
        (Value::Object(m), Key::Name(n)) => m.get_mut(n),
        (Value::Array(a), Key::Index(i)) => a.get_mut(*i),
        _ => None,
    })
}

/// The template's value at the same path, list indices mapped to the first entry.
fn template_at(template: &Value, keys: &[Key]) -> Option<Value> {
    keys.iter()
        .try_fold(template, |v, k| match (v, k) {
            (Value::Object(m), Key::Name(n)) => m.get(n),
            (Value::Array(a), Key::Index(_)) => a.first(),
            _ => None,
        })
        .cloned()
}

/// A value of the type serde's message expects, when it says.
fn expected_value(message: &str) -> Option<Value> {
    let expected = &message[message.find("expected")?..];
    if let Some(name) = expected.split('`').nth(1) {
        return Some(Value::String(name.to_string()));
    }
    let value = if expected.contains("whole number") || expected.contains("u32") || expected.contains("integer") {
        Value::from(1)
    } else if expected.contains("f64") || expected.contains("float") {
        Value::from(1.0)
    } else if expected.contains("boolean") {
        Value::Bool(false)
    } else if expected.contains("string") {
        Value::String("x".into())
    } else if let Some(n) = expected
        .strip_prefix("expected an array of length ")
        .and_then(|n| n.trim().parse::<usize>().ok())
    {
        Value::Array(vec![Value::from(0.0); n.min(16)])
    } else if expected.contains("sequence") {
        Value::Array(vec![])
    } else if expected.contains("struct") || expected.contains("map") {
        Value::Object(Map::new())
    } else {
        return None;
    };
    Some(value)
}

/// Repair the tree at the error's spot; false when it cannot be repaired any more.
fn repair(
    work: &mut Value,
    template: &Value,
    keys: &[Key],
    message: &str,
    repaired: &mut Vec<String>,
    attempts: &mut HashMap<String, usize>,
) -> bool {
    let named = message.split('`').nth(1).map(str::to_string);
    if let (Some(name), true) = (&named, message.starts_with("unknown field")) {
        if let Some(Value::Object(m)) = node(work, keys) {
            if m.remove(name).is_some() {
                return true;
            }
        }
        if let (Some(Key::Name(last)), Some(Value::Object(m))) =
            (keys.last(), node(work, &keys[..keys.len().saturating_sub(1)]))
        {
            if m.remove(last).is_some() {
                return true;
            }
        }
    }
    let mut spot = keys.to_vec();
    if let (Some(name), true) = (&named, message.starts_with("missing field")) {
        if matches!(node(work, keys), Some(Value::Object(_))) {
            spot.push(Key::Name(name.clone()));
        }
    }
    let field = dotted(&spot);
    let attempt = attempts.entry(field.clone()).or_insert(0);
    let candidates: Vec<Value> = template_at(template, &spot)
        .into_iter()
        .chain(expected_value(message))
        .chain([
            Value::from(1.0),
            Value::String("x".into()),
            Value::Bool(false),
            Value::Array(vec![]),
            Value::Object(Map::new()),
            Value::Null,
        ])
        .collect();
    let Some(candidate) = candidates.get(*attempt).cloned() else {
        return false;
    };
    *attempt += 1;
    if !repaired.contains(&field) {
        repaired.push(field);
    }
    match spot.split_last() {
        None => {
            *work = candidate;
            true
        }
        Some((last, parent)) => match (node(work, parent), last) {
            (Some(Value::Object(m)), Key::Name(n)) => {
                m.insert(n.clone(), candidate);
                true
            }
            (Some(Value::Array(a)), Key::Index(i)) if *i < a.len() => {
                a[*i] = candidate;
                true
            }
            _ => false,
        },
    }
}
