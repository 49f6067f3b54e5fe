//! Output paths are resolved before anything is checked or written, so that the checks
//! see the place the write will land in.
//!
//! Contract: the path is made absolute (against the current folder) and walked component
//! by component. The part that exists is physical: each existing component is looked up
//! with `lstat`, a symbolic link is replaced by its target (relative targets against the
//! link's folder, up to [`MAX_LINKS`] links, so a loop is an error), and `..` steps to the
//! physical parent of what has been resolved so far. The part that does not exist yet is
//! lexical: `.` is dropped and `..` removes the previous component, which is what the
//! folder creation that follows will produce. A dangling link resolves to its (missing)
//! target. The result has no `.`, `..` or symbolic link in it, and its final component is
//! the name that will be written.

use std::io;
use std::path::{Component, Path, PathBuf};

/// More links than this on one path is a loop (Linux' own limit is 40).
pub const MAX_LINKS: usize = 40;

/// The absolute, link-free path a write to `path` lands on.
pub fn resolve(path: &Path) -> io::Result<PathBuf> {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()?.join(path)
    };
    let mut links = 0;
    let mut out = PathBuf::new();
    walk(&absolute, &mut out, &mut links)?;
    Ok(out)
}

fn walk(path: &Path, out: &mut PathBuf, links: &mut usize) -> io::Result<()> {
    for component in path.components() {
        match component {
            Component::Prefix(_) | Component::RootDir => {
                out.clear();
                out.push(component.as_os_str());
            }
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            Component::Normal(name) => {
                out.push(name);
                let is_link = std::fs::symlink_metadata(&*out)
                    .map(|m| m.file_type().is_symlink())
                    .unwrap_or(false);
                if is_link {
                    *links += 1;
                    if *links > MAX_LINKS {
                        return Err(io::Error::other(format!(
                            "more than {MAX_LINKS} symbolic links (a loop?) while resolving {}",
                            path.display()
                        )));
                    }
                    let target = std::fs::read_link(&*out)?;
                    out.pop();
                    // An absolute target restarts from the root; a relative one continues
                    // from the link's folder.
                    walk(&target, out, links)?;
                }
            }
        }
    }
    Ok(())
}
