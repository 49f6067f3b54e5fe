//! Cleaning up what killed runs left behind in an output's parent folder.
//!
//! Contract: only entries named like this tool's own temporaries, `.<name>.tmp-<PID>` and
//! `.<name>.old-<PID>`, are considered; only when process `<PID>` is dead (`kill(pid, 0)`
//! answers ESRCH; any other answer, our own PID and non-Unix systems count as alive); only
//! real folders (not links); and only when they are empty or carry a valid aerostab
//! marker and nothing it does not list (see [`super::marker`]). Anything else is left
//! alone: the tool never deletes what it did not write. Folders are deleted marker last
//! ([`super::folder`]), so an interrupted cleaning is finished by the next one. Single-file
//! temporaries (`.<file>.tmp-<PID>`) carry no marker: they are removed only by the next
//! write of that same file ([`super::write`]). Called under
//! the writers' lock, so no live aerostab writer is using the parent meanwhile. Failures
//! to remove are not errors of the run (the debris stays and is retried next time).

use std::path::Path;

use super::marker::check_replaceable;

/// The PID of a temporary's name `.<name>.tmp-<PID>` / `.<name>.old-<PID>`, if it is one.
pub fn temporary_pid(file_name: &str) -> Option<i32> {
    let rest = file_name.strip_prefix('.')?;
    let (head, pid) = rest.rsplit_once('-')?;
    if !(head.ends_with(".tmp") || head.ends_with(".old")) || head.len() <= 4 {
        return None;
    }
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse::<i32>().ok().filter(|&p| p > 0)
}

/// Is process `pid` certainly gone?
pub fn is_dead(pid: i32) -> bool {
    if pid as u32 == std::process::id() {
        return false;
    }
    #[cfg(unix)]
    {
        // SAFETY: signal 0 only checks that the process exists.
        let r = unsafe { libc::kill(pid, 0) };
        r != 0 && std::io::Error::last_os_error().raw_os_error() == Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        false
    }
}

/// Remove the dead processes' temporaries in `parent`.
pub fn clean(parent: &Path) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(pid) = temporary_pid(&name) else {
            continue;
        };
        let is_folder = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
        if !is_folder || !is_dead(pid) {
            continue;
        }
        let path = e.path();
        if check_replaceable(&path).is_ok() {
            let _ = super::folder::remove_report(&path);
        }
    }
}
