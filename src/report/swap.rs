//! Putting a finished temporary folder in place as one step seen from the target path.
//!
//! On Linux: `renameat2(tmp, out, RENAME_EXCHANGE)` when `out` exists (afterwards the old
//! contents sit at the temporary name, for the caller to delete), `renameat2(tmp, out,
//! RENAME_NOREPLACE)` when it does not; `out` is never missing and never half-written,
//! whenever the process is killed. Where `renameat2` is unsupported (the file system
//! answers EINVAL, the kernel ENOSYS) and on other systems, the documented fallback is two
//! renames (`out` → `old`, `tmp` → `out`, the old one moved back if the second fails):
//! a kill between them leaves the previous report at `old` and nothing at `out`.

use std::io;
use std::path::{Path, PathBuf};

/// What [`swap_into_place`] left behind for the caller to delete.
#[derive(Debug)]
pub enum Swapped {
    /// Nothing: `out` did not exist.
    Nothing,
    /// The previous contents of `out`, now at this path.
    Previous(PathBuf),
}

/// Move `parent/tmp` to `parent/out`; `exists` says whether `out` exists now (checked by
/// the caller under the writers' lock); `old` is the fallback's parking name.
pub fn swap_into_place(
    parent_dir: &std::fs::File,
    parent: &Path,
    tmp: &str,
    out: &str,
    old: &str,
    exists: bool,
) -> io::Result<Swapped> {
    match rename2(parent_dir, tmp, out, exists) {
        Ok(()) if exists => return Ok(Swapped::Previous(parent.join(tmp))),
        Ok(()) => return Ok(Swapped::Nothing),
        Err(e) if !unsupported(&e) => return Err(e),
        Err(_) => {}
    }
    let (tmp, out, old) = (parent.join(tmp), parent.join(out), parent.join(old));
    if !exists {
        std::fs::rename(&tmp, &out)?;
        return Ok(Swapped::Nothing);
    }
    std::fs::rename(&out, &old)?;
    if let Err(e) = std::fs::rename(&tmp, &out) {
        let _ = std::fs::rename(&old, &out);
        return Err(e);
    }
    Ok(Swapped::Previous(old))
}

fn unsupported(e: &io::Error) -> bool {
    #[cfg(target_os = "linux")]
    {
        matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS))
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = e;
        true
    }
}

#[cfg(target_os = "linux")]
fn rename2(parent_dir: &std::fs::File, tmp: &str, out: &str, exchange: bool) -> io::Result<()> {
    use std::ffi::CString;
    use std::os::fd::AsRawFd;
    let c = |s: &str| CString::new(s).map_err(|_| io::Error::from(io::ErrorKind::InvalidInput));
    let (tmp, out) = (c(tmp)?, c(out)?);
    let flags = if exchange {
        libc::RENAME_EXCHANGE
    } else {
        libc::RENAME_NOREPLACE
    };
    let fd = parent_dir.as_raw_fd();
    // SAFETY: two NUL-terminated names relative to a folder descriptor this process holds.
    let r = unsafe { libc::syscall(libc::SYS_renameat2, fd, tmp.as_ptr(), fd, out.as_ptr(), flags) };
    if r == 0 {
        Ok(())
    } else {
        Err(io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn rename2(_: &std::fs::File, _: &str, _: &str, _: bool) -> io::Result<()> {
    Err(io::Error::from(io::ErrorKind::Unsupported))
}
