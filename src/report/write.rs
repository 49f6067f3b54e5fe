//! Single output files (`--json FILE`, `--export-matrix FILE`, …), written according to
//! what is at FILE.
//!
//! Contract: FILE is first resolved ([`super::resolve`]): `..` and symbolic links are
//! followed to the final target, so a link survives and its target gets the content.
//! Then, by what the target is:
//! - nothing, or a regular file: replaced atomically. The bytes go to `.<name>.tmp-<PID>`
//!   beside the target, are synced, take over an existing file's permissions, and the
//!   temporary is renamed over the target, all under the writers' lock on the target's
//!   folder ([`super::lock`]); a failed write removes the temporary and leaves the old
//!   file intact. A missing parent folder is created. The temporaries of this same FILE
//!   that killed runs left (`.<name>.tmp-<PID>`, a regular file, PID dead) are removed
//!   under the lock first: each was an unfinished copy of what FILE is being replaced with.
//! - a FIFO or a character device (`/dev/null`, `/dev/stdout`, a named pipe): written
//!   straight through, opened for writing without create or truncate, never replaced;
//!   a write error (e.g. `/dev/full`) is an error.
//! - a folder, a socket or a block device: refused ([`ReportError::NotAFile`], exit 2).
//! - a case file this run read: refused ([`ReportError::Protected`], exit 2), whatever
//!   path leads to it.

use std::io::Write;
use std::path::Path;

use super::lock::ParentLock;
use super::resolve::resolve;
use super::ReportError;

/// How [`write_atomic`] delivered the bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delivery {
    /// A regular file was created or atomically replaced.
    File,
    /// Written through to a FIFO or character device, which stays what it was.
    Stream,
}

/// Where [`write_atomic`] would put the bytes.
enum Target {
    Stream(std::path::PathBuf),
    File {
        target: std::path::PathBuf,
        existing: Option<std::fs::Metadata>,
    },
}

/// Resolve `path` and decide how it is written, refusing what is never written.
fn classify(path: &Path) -> Result<Target, ReportError> {
    let io = |source| ReportError::Io {
        path: path.display().to_string(),
        source,
    };
    let target = resolve(path).map_err(io)?;
    let refuse = |kind: &str| ReportError::NotAFile {
        path: path.display().to_string(),
        kind: kind.into(),
    };
    let existing = match std::fs::symlink_metadata(&target) {
        Ok(m) => Some(m),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(io(e)),
    };
    if let Some(m) = &existing {
        let t = m.file_type();
        if t.is_dir() {
            return Err(refuse("a folder"));
        }
        if !t.is_file() {
            return match special_kind(&t) {
                Special::Stream => Ok(Target::Stream(target)),
                Special::Refused(kind) => Err(refuse(kind)),
            };
        }
        // A case file this run read is never overwritten (`--json cases/baseline.json`).
        if let Ok(canonical) = std::fs::canonicalize(&target) {
            if crate::model::load::inputs_read().contains(&canonical) {
                return Err(ReportError::Protected {
                    path: path.display().to_string(),
                    what: format!("the case file {} this run read", canonical.display()),
                });
            }
        }
    }
    if target.parent().is_none() || target.file_name().is_none() {
        return Err(refuse("a file system root"));
    }
    Ok(Target::File { target, existing })
}

/// Check, before any work, that [`write_atomic`] would accept `path`: the same resolution
/// and refusals (a folder, a socket, a block device, a case file this run read, a root),
/// and an existing ancestor of the target's folder that is a folder. Nothing is written.
pub fn check_target(path: &Path) -> Result<(), ReportError> {
    let Target::File { target, .. } = classify(path)? else {
        return Ok(());
    };
    let mut dir = target.parent().map(Path::to_path_buf);
    while let Some(d) = dir {
        match std::fs::metadata(&d) {
            Ok(m) if m.is_dir() => return Ok(()),
            Ok(_) => {
                return Err(ReportError::NotAFile {
                    path: path.display().to_string(),
                    kind: format!("below {}, which is not a folder", d.display()),
                })
            }
            Err(_) => dir = d.parent().map(Path::to_path_buf),
        }
    }
    Ok(())
}

/// Write `bytes` to `path` (see the module docs for what happens to each kind of target).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<Delivery, ReportError> {
    let io = |source| ReportError::Io {
        path: path.display().to_string(),
        source,
    };
    let (target, existing) = match classify(path)? {
        Target::Stream(target) => return stream(&target, bytes).map(|()| Delivery::Stream).map_err(io),
        Target::File { target, existing } => (target, existing),
    };
    let (Some(dir), Some(name)) = (target.parent(), target.file_name()) else {
        unreachable!("classify refuses a root");
    };
    std::fs::create_dir_all(dir).map_err(io)?;
    let _lock = ParentLock::acquire(dir).map_err(io)?;
    clean_stale(dir, &name.to_string_lossy());
    let tmp = dir.join(format!(".{}.tmp-{}", name.to_string_lossy(), std::process::id()));
    let result = (|| {
        let _ = std::fs::remove_file(&tmp);
        let mut f = std::fs::File::create_new(&tmp)?;
        f.write_all(bytes)?;
        if let Some(m) = &existing {
            f.set_permissions(m.permissions())?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, &target)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map(|()| Delivery::File).map_err(io)
}

/// Remove the temporaries `.<name>.tmp-<PID>` of dead processes beside the target `name`
/// (regular files only; module docs). Failures are not errors: the debris is retried on the
/// next write.
fn clean_stale(dir: &Path, name: &str) {
    let prefix = format!(".{name}.tmp-");
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let file = e.file_name().to_string_lossy().into_owned();
        let Some(digits) = file.strip_prefix(&prefix) else {
            continue;
        };
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            continue;
        }
        let Ok(pid) = digits.parse::<i32>() else {
            continue;
        };
        let regular = e.file_type().is_ok_and(|t| t.is_file());
        if regular && pid > 0 && super::stale::is_dead(pid) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

enum Special {
    Stream,
    Refused(&'static str),
}

#[cfg(unix)]
fn special_kind(t: &std::fs::FileType) -> Special {
    use std::os::unix::fs::FileTypeExt;
    if t.is_fifo() || t.is_char_device() {
        Special::Stream
    } else if t.is_socket() {
        Special::Refused("a socket")
    } else if t.is_block_device() {
        Special::Refused("a block device")
    } else {
        Special::Refused("not a regular file")
    }
}

#[cfg(not(unix))]
fn special_kind(_: &std::fs::FileType) -> Special {
    Special::Refused("not a regular file")
}

/// Write through to a FIFO or device: no create, no truncate, every error reported.
fn stream(target: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::OpenOptions::new().write(true).open(target)?;
    f.write_all(bytes)?;
    f.flush()
}
