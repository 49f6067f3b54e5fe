//! The marker that makes a folder an aerostab report: a file [`MARKER`] in the folder,
//! JSON `{"tool": "aerostab", "format": 1, "files": [...]}` listing (sorted) every file
//! the tool wrote there besides the marker itself. It is written first, so a temporary
//! folder that was interrupted is recognisable too.
//!
//! Contract ([`check_replaceable`]): an existing folder may be replaced without `--force`
//! only when it is empty, or when it holds a valid marker and nothing but the marker and
//! regular files the marker lists. Anything else (no marker, another tool's marker, an
//! unknown format, a file, folder or link the marker does not list) is refused with the
//! reason, so that a user's work is never deleted by a report run.

use std::path::Path;

use serde::{Deserialize, Serialize};

/// The marker's file name inside a report folder.
pub const MARKER: &str = ".aerostab-report";
/// The `tool` field of a marker.
pub const TOOL: &str = "aerostab";
/// The marker format this version writes and accepts.
pub const FORMAT: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Marker {
    tool: String,
    format: u32,
    files: Vec<String>,
}

/// The marker's bytes for a report made of `files` (names in any order; listed sorted).
pub fn marker_bytes<'a>(files: impl IntoIterator<Item = &'a str>) -> Vec<u8> {
    let mut files: Vec<String> = files.into_iter().map(str::to_string).collect();
    files.sort();
    files.dedup();
    let marker = Marker {
        tool: TOOL.into(),
        format: FORMAT,
        files,
    };
    let mut text = serde_json::to_string_pretty(&marker).expect("the marker serializes");
    text.push('\n');
    text.into_bytes()
}

/// The files a valid marker in `dir` lists, or why `dir` has no valid marker.
fn listed_files(dir: &Path) -> Result<Vec<String>, String> {
    let path = dir.join(MARKER);
    match std::fs::symlink_metadata(&path) {
        Ok(m) if m.file_type().is_file() => {}
        Ok(_) => return Err(format!("{MARKER} is not a regular file")),
        Err(_) => return Err(format!("no {MARKER} marker")),
    }
    let text = std::fs::read(&path).map_err(|e| format!("{MARKER} cannot be read: {e}"))?;
    let marker: Marker =
        serde_json::from_slice(&text).map_err(|e| format!("{MARKER} is not an aerostab marker: {e}"))?;
    if marker.tool != TOOL {
        return Err(format!("{MARKER} names the tool `{}`, not `{TOOL}`", marker.tool));
    }
    if marker.format != FORMAT {
        return Err(format!(
            "{MARKER} has format {}, this version knows format {FORMAT}",
            marker.format
        ));
    }
    Ok(marker.files)
}

/// May the existing folder `dir` be replaced without `--force`? `Err` holds the reason.
pub fn check_replaceable(dir: &Path) -> Result<(), String> {
    let entries: Vec<std::fs::DirEntry> = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot be listed: {e}"))?
        .collect::<Result<_, _>>()
        .map_err(|e| format!("cannot be listed: {e}"))?;
    if entries.is_empty() {
        return Ok(());
    }
    let listed = listed_files(dir)?;
    let mut names: Vec<(String, std::fs::FileType)> = vec![];
    for e in &entries {
        let kind = e.file_type().map_err(|err| format!("cannot be listed: {err}"))?;
        names.push((e.file_name().to_string_lossy().into_owned(), kind));
    }
    names.sort_by(|a, b| a.0.cmp(&b.0));
    for (name, kind) in names {
        if name == MARKER {
            continue;
        }
        if !listed.contains(&name) {
            return Err(format!("it holds `{name}`, which its {MARKER} marker does not list"));
        }
        if !kind.is_file() {
            return Err(format!("`{name}` is not a regular file"));
        }
    }
    Ok(())
}
