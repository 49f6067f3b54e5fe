//! A report folder written as a whole, so that `--out` always holds either the previous
//! report or the complete new one, never a half-written one, and never replaces a folder
//! that is not an aerostab report without `--force`.
//!
//! Contract, in order:
//! 1. `--out` is resolved lexically and physically ([`super::resolve`]): `..` through a
//!    folder that does not exist yet and symbolic links cannot move the write past the
//!    checks. The resolved parent folder is created if missing.
//! 2. The writers' lock is taken on that parent ([`super::lock`]: `flock`, no lock file),
//!    so concurrent runs into one folder serialize; both succeed, the last one wins.
//! 3. Temporaries of dead runs in the parent are removed ([`super::stale`]: only the tool's
//!    own names, dead PIDs, carrying the marker).
//! 4. An existing `--out` is replaced only if it is an empty folder or a marked report
//!    holding only the files its marker lists ([`super::marker`]); otherwise the run fails
//!    with [`ReportError::NotAReport`] and its reason (exit 2), unless `force`. A folder
//!    holding the working directory or a case file the run read is never replaced, not
//!    even with `force`.
//! 5. The files go into the sibling `.<name>.tmp-<PID>`: the marker first, then each file,
//!    each synced to disk, then the folder itself. Report files are plain names; no
//!    sub-folders are created.
//! 6. The temporary folder replaces `--out` in one atomic step ([`super::swap`]:
//!    `renameat2` exchange, or no-replace when `--out` is new; two renames only where that
//!    is unsupported), then the swapped-out previous folder is deleted, its marker last (a
//!    kill during the deletion leaves a marked folder that the next run's step 3 removes).
//!
//! Any failure before step 6 deletes the temporary folder and leaves `--out` untouched.
//! Every I/O failure is an error, including failing to delete the previous folder after
//! the swap (the new report is then in place and the error names the leftover).

use std::path::{Path, PathBuf};

use super::lock::ParentLock;
use super::marker::{check_replaceable, marker_bytes, MARKER};
use super::resolve::resolve;
use super::swap::{swap_into_place, Swapped};
use super::ReportError;

/// The files of a report: (name, content).
pub type Files = Vec<(String, Vec<u8>)>;

fn io(path: &Path) -> impl Fn(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The resolved target split into its parent folder and its name.
fn target(dir: &Path) -> Result<(PathBuf, String), ReportError> {
    let resolved = resolve(dir).map_err(io(dir))?;
    let not_a_name = || ReportError::NotAReport {
        path: dir.display().to_string(),
        reason: "it resolves to a file system root, not a folder with a name".into(),
    };
    let name = resolved.file_name().ok_or_else(not_a_name)?;
    let name = name
        .to_str()
        .map(str::to_string)
        .ok_or_else(|| ReportError::NotAReport {
            path: dir.display().to_string(),
            reason: "its name is not valid UTF-8".into(),
        })?;
    let parent = resolved.parent().ok_or_else(not_a_name)?.to_path_buf();
    Ok((parent, name))
}

/// Never replaced, even with `force`: a folder holding the working directory or a case
/// file this run read (`--out . --force` would delete the case being analysed).
fn protect_inputs(dir: &Path, out: &Path) -> Result<(), ReportError> {
    let refuse = |what: String| ReportError::Protected {
        path: dir.display().to_string(),
        what,
    };
    if let Ok(cwd) = std::env::current_dir().and_then(std::fs::canonicalize) {
        if cwd.starts_with(out) {
            return Err(refuse("the working directory".into()));
        }
    }
    if let Some(input) = crate::model::load::inputs_read()
        .into_iter()
        .find(|p| p.starts_with(out))
    {
        return Err(refuse(format!("the case file {} this run read", input.display())));
    }
    Ok(())
}

/// Check, before any work, that [`write_folder`] would accept `dir` (steps 1 and 4 of the
/// contract, without the lock): the same resolution, the same refusals (a protected
/// folder; without `force`, an existing target that is not a replaceable report).
/// Nothing is written.
pub fn check_folder(dir: &Path, force: bool) -> Result<(), ReportError> {
    let (parent, name) = target(dir)?;
    let out = parent.join(&name);
    protect_inputs(dir, &out)?;
    match std::fs::symlink_metadata(&out) {
        Ok(m) if !force => replaceable(dir, &out, &m),
        Ok(_) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(io(&out)(e)),
    }
}

/// Without `--force`, an existing `out` (what `dir` leads to) must be a replaceable report.
fn replaceable(dir: &Path, out: &Path, m: &std::fs::Metadata) -> Result<(), ReportError> {
    let verdict = if m.is_dir() {
        check_replaceable(out)
    } else {
        Err("it is not a folder".into())
    };
    verdict.map_err(|reason| ReportError::NotAReport {
        path: dir.display().to_string(),
        reason,
    })
}

/// Write `files` as the report folder `dir` (see the module docs for the contract).
pub fn write_folder(dir: &Path, files: &Files, force: bool) -> Result<(), ReportError> {
    let (parent, name) = target(dir)?;
    std::fs::create_dir_all(&parent).map_err(io(&parent))?;
    let lock = ParentLock::acquire(&parent).map_err(io(&parent))?;
    super::stale::clean(&parent);
    let out = parent.join(&name);
    protect_inputs(dir, &out)?;
    let exists = match std::fs::symlink_metadata(&out) {
        Ok(m) => {
            if !force {
                replaceable(dir, &out, &m)?;
            }
            true
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
        Err(e) => return Err(io(&out)(e)),
    };
    let pid = std::process::id();
    let tmp_name = format!(".{name}.tmp-{pid}");
    let old_name = format!(".{name}.old-{pid}");
    let tmp = parent.join(&tmp_name);
    // Ours from an earlier failure in this process, or a dead run's that had our PID.
    if tmp.exists() {
        check_replaceable(&tmp)
            .map_err(|reason| ReportError::NotAReport {
                path: tmp.display().to_string(),
                reason: format!("a leftover temporary that is not the tool's: {reason}"),
            })
            .and_then(|()| std::fs::remove_dir_all(&tmp).map_err(io(&tmp)))?;
    }
    std::fs::create_dir(&tmp).map_err(io(&tmp))?;
    let written = fill(&tmp, files)
        .and_then(|()| swap_into_place(lock.folder(), &parent, &tmp_name, &name, &old_name, exists).map_err(io(dir)));
    let swapped = match written {
        Ok(s) => s,
        Err(e) => {
            let _ = remove_report(&tmp);
            return Err(e);
        }
    };
    if let Swapped::Previous(previous) = swapped {
        let removed = if previous.is_dir() {
            remove_report(&previous)
        } else {
            std::fs::remove_file(&previous)
        };
        removed.map_err(io(&previous))?;
    }
    drop(lock);
    Ok(())
}

/// Delete a report folder with its marker last, so that a run killed midway leaves a folder
/// that still carries its marker and only files the marker lists, which the next run's
/// [`super::stale`] cleaning recognises and removes (`remove_dir_all` goes in directory order
/// and may take the marker first, leaving unmarked debris no run would ever delete). A
/// folder without a marker (one `--force` replaces) is removed as it is.
pub(super) fn remove_report(dir: &Path) -> std::io::Result<()> {
    let marker = dir.join(MARKER);
    if !marker.is_file() {
        return std::fs::remove_dir_all(dir);
    }
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        if entry.file_name() == MARKER {
            continue;
        }
        if entry.file_type()?.is_dir() {
            std::fs::remove_dir_all(entry.path())?;
        } else {
            std::fs::remove_file(entry.path())?;
        }
    }
    std::fs::remove_file(&marker)?;
    std::fs::remove_dir(dir)
}

/// The marker, then every file, each synced, then the folder.
fn fill(tmp: &Path, files: &Files) -> Result<(), ReportError> {
    let marker = marker_bytes(files.iter().map(|(n, _)| n.as_str()));
    write_synced(&tmp.join(MARKER), &marker)?;
    for (file, bytes) in files {
        write_synced(&tmp.join(file), bytes)?;
    }
    sync_folder(tmp)
}

fn write_synced(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    use std::io::Write;
    let mut f = std::fs::File::create_new(path).map_err(io(path))?;
    f.write_all(bytes).map_err(io(path))?;
    f.sync_all().map_err(io(path))
}

fn sync_folder(dir: &Path) -> Result<(), ReportError> {
    #[cfg(unix)]
    std::fs::File::open(dir).and_then(|d| d.sync_all()).map_err(io(dir))?;
    #[cfg(not(unix))]
    let _ = dir;
    Ok(())
}
