//! A report folder written as a whole: every file goes into a temporary sibling folder,
//! which then replaces the target in one rename, so that an interrupted or failed run
//! leaves the previous report intact and never a half-written one. An existing folder is
//! replaced only if it looks like an aerostab report (it holds `report.json`) or is empty,
//! unless forced.

use std::path::Path;

use super::ReportError;

/// The files of a report: (name, content).
pub type Files = Vec<(String, Vec<u8>)>;

fn io(path: &Path) -> impl Fn(std::io::Error) -> ReportError + '_ {
    move |source| ReportError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Does `dir` hold an aerostab report (or nothing at all)?
fn replaceable(dir: &Path) -> bool {
    dir.join("report.json").is_file() || std::fs::read_dir(dir).map(|mut d| d.next().is_none()).unwrap_or(false)
}

pub fn write_folder(dir: &Path, files: &Files, force: bool) -> Result<(), ReportError> {
    if dir.exists() && !force && !replaceable(dir) {
        return Err(ReportError::NotAReport {
            path: dir.display().to_string(),
        });
    }
    let parent = dir
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(io(parent))?;
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "report".into());
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let old = parent.join(format!(".{name}.old-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    let result = (|| -> Result<(), ReportError> {
        std::fs::create_dir_all(&tmp).map_err(io(&tmp))?;
        for (file, bytes) in files {
            let path = tmp.join(file);
            std::fs::write(&path, bytes).map_err(io(&path))?;
        }
        if dir.exists() {
            std::fs::rename(dir, &old).map_err(io(dir))?;
        }
        std::fs::rename(&tmp, dir).map_err(io(dir))?;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_dir_all(&tmp);
        if old.exists() && !dir.exists() {
            let _ = std::fs::rename(&old, dir);
        }
    }
    result
}
