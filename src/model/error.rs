//! Errors of the model layer: a case that cannot be read, parsed or accepted.
//!
//! Every variant names the field or the place in the file, so that the user can fix the
//! case without reading the source. All of them are "bad input" (exit code 2).
//!
//! Echoed input is bounded: every quoted span (`` `…` `` or `"…"`) and every word longer
//! than [`ECHO_LIMIT`] characters in a message, and every echoed field path and `--set`
//! argument, is cut to its first [`ECHO_LIMIT`] characters + `… (N bytes)` when displayed
//! ([`clip`], [`clip_echoes`]); the error's fields keep the whole text.

use std::fmt;

/// One rule a case breaks: the dotted field path and the rule in words.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub field: String,
    pub rule: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", clip(&self.field), clip_echoes(&self.rule))
    }
}

/// At most this many characters of one echoed user string in a message.
pub const ECHO_LIMIT: usize = 80;

/// `text` itself when at most [`ECHO_LIMIT`] characters, else its first [`ECHO_LIMIT`]
/// characters + `… (N bytes)`.
pub fn clip(text: &str) -> String {
    match text.char_indices().nth(ECHO_LIMIT) {
        None => text.to_string(),
        Some((cut, _)) => format!("{}… ({} bytes)", &text[..cut], text.len()),
    }
}

/// A message with every quoted span and every whitespace-free word [`clip`]ped.
pub fn clip_echoes(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * ECHO_LIMIT));
    let mut rest = message;
    while let Some(open) = rest.find(['`', '"']) {
        let quote = rest[open..].chars().next().expect("found a quote");
        clip_words(&rest[..open], &mut out);
        let inside = &rest[open + 1..];
        match inside.find(quote) {
            Some(close) => {
                out.push(quote);
                out.push_str(&clip(&inside[..close]));
                out.push(quote);
                rest = &inside[close + 1..];
            }
            None => {
                out.push(quote);
                rest = inside;
            }
        }
    }
    clip_words(rest, &mut out);
    out
}

fn clip_words(text: &str, out: &mut String) {
    let mut word = 0;
    for (k, c) in text.char_indices() {
        if c.is_whitespace() {
            out.push_str(&clip_word(&text[word..k]));
            out.push(c);
            word = k + c.len_utf8();
        }
    }
    out.push_str(&clip_word(&text[word..]));
}

/// A word [`clip`]ped, its closing `:` kept (`--wind VALUE: why`).
fn clip_word(word: &str) -> String {
    match word.strip_suffix(':') {
        Some(head) if head.chars().nth(ECHO_LIMIT).is_some() => format!("{}:", clip(head)),
        _ => clip(word),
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
    #[error("{path}{}: {}{}", location.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default(), field.as_ref().map(|f| format!("{}: ", clip(f))).unwrap_or_default(), clip_echoes(message))]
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
    #[error("--set {}: {}", clip(argument), clip_echoes(reason))]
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
            write!(f, "{}: ", clip(field))?;
        }
        write!(f, "{}", clip_echoes(&self.message))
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
