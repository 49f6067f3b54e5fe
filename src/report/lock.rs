//! The writers' lock: an exclusive `flock` on the output's parent folder itself, opened
//! read-only (no lock file is created, so none is left behind). Every aerostab write into
//! a folder (report folders and single files) holds it from its checks to its final
//! rename, so two runs writing into the same place serialize: both succeed and the one
//! that swaps last wins. The lock is released when the [`ParentLock`] is dropped, and by
//! the kernel when the process dies. It is advisory: programs other than aerostab do not
//! take it. On non-Unix systems there is no lock (documented limitation).

use std::fs::File;
use std::io;
use std::path::Path;

/// An exclusive lock on a folder, held while this value lives.
pub struct ParentLock {
    folder: File,
}

impl ParentLock {
    /// Wait for and take the exclusive lock on `folder` (which must exist).
    pub fn acquire(folder: &Path) -> io::Result<Self> {
        let folder = File::open(folder)?;
        #[cfg(unix)]
        {
            use std::os::fd::AsRawFd;
            loop {
                // SAFETY: flock on a file descriptor this value owns.
                if unsafe { libc::flock(folder.as_raw_fd(), libc::LOCK_EX) } == 0 {
                    break;
                }
                let e = io::Error::last_os_error();
                if e.kind() != io::ErrorKind::Interrupted {
                    return Err(e);
                }
            }
        }
        Ok(Self { folder })
    }

    /// The locked folder, for `*at` system calls relative to it.
    pub fn folder(&self) -> &File {
        &self.folder
    }
}
