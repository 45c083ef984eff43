//! A report folder replaced whole. A run writes into a fresh staging folder
//! beside its report folder, which then takes the report folder's place, so
//! nothing of an earlier run survives beside the new results (an old
//! `padding_effect.csv`, an `unpadded/` folder) and a reader sees the old
//! folder or the new one, never a mixture. On Linux the swap is one
//! `renameat2(RENAME_EXCHANGE)`; elsewhere two renames.

use std::path::{Path, PathBuf};
use thiserror::Error;

/// The marker file every staged report folder holds; a folder with it may be
/// replaced.
pub const MARKER: &str = ".injury-sim";

/// Files by which a folder written before the marker existed is recognised
/// as a report folder.
const OUTPUTS: [&str; 8] = [
    "channels.csv",
    "summary.csv",
    "report.html",
    "search.csv",
    "table.csv",
    "sensitivity.csv",
    "map.csv",
    "checks.csv",
];

/// Why a report folder could not be staged or put in place.
#[derive(Debug, Error)]
pub enum FolderError {
    /// The target holds something that is not an earlier report.
    #[error("{0}: exists and is not an injury-sim report folder (no {MARKER}, channels.csv or summary.csv): choose another --out or remove it")]
    NotAReport(PathBuf),
    /// The target is the working folder or one of its parents.
    #[error(
        "{0}: is the working folder or contains it; choose a folder of its own for the report"
    )]
    ContainsWorkingDir(PathBuf),
    /// A file-system operation failed.
    #[error("{path}: {reason}")]
    Io { path: PathBuf, reason: String },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> FolderError + '_ {
    move |e| FolderError::Io {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

/// A staging folder that will replace `target` when published.
#[derive(Debug)]
pub struct StagedFolder {
    target: PathBuf,
    staging: PathBuf,
    /// Set once the staging folder is in the target's place.
    published: bool,
}

impl StagedFolder {
    /// Checks that `target` may be replaced (absent, empty, or an earlier
    /// report) and creates an empty staging folder beside it, in the same
    /// parent, so paths relative to the report are the same in both.
    pub fn begin(target: &Path) -> Result<Self, FolderError> {
        check_replaceable(target)?;
        let parent = parent_of(target);
        std::fs::create_dir_all(&parent).map_err(io(&parent))?;
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "report".into());
        let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(io(&staging))?;
        }
        std::fs::create_dir(&staging).map_err(io(&staging))?;
        std::fs::write(
            staging.join(MARKER),
            "A report folder written by injury-sim; a new run replaces it whole.\n",
        )
        .map_err(io(&staging))?;
        Ok(StagedFolder {
            target: target.to_path_buf(),
            staging,
            published: false,
        })
    }

    /// Where the run writes its files.
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// Whether anything besides the marker was written.
    pub fn is_empty(&self) -> bool {
        std::fs::read_dir(&self.staging)
            .map(|d| d.flatten().all(|e| e.file_name() == MARKER))
            .unwrap_or(true)
    }

    /// Puts the staging folder in the target's place and removes the old
    /// target.
    pub fn publish(mut self) -> Result<(), FolderError> {
        if !self.target.exists() {
            std::fs::rename(&self.staging, &self.target).map_err(io(&self.target))?;
        } else if exchange(&self.staging, &self.target) {
            // The staging path now holds the old folder.
            std::fs::remove_dir_all(&self.staging).map_err(io(&self.staging))?;
        } else {
            let old = self.staging.with_extension("old");
            std::fs::rename(&self.target, &old).map_err(io(&self.target))?;
            std::fs::rename(&self.staging, &self.target).map_err(io(&self.target))?;
            std::fs::remove_dir_all(&old).map_err(io(&old))?;
        }
        self.published = true;
        Ok(())
    }

    /// Removes the staging folder, leaving the target as it was.
    pub fn discard(self) {
        drop(self);
    }
}

impl Drop for StagedFolder {
    fn drop(&mut self) {
        if !self.published {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// The folder `path` sits in (`.` for a bare name).
fn parent_of(path: &Path) -> PathBuf {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf()
}

/// `target` may be replaced: it does not exist, is empty, or is an earlier
/// report folder, and it is not the working folder or one of its parents.
fn check_replaceable(target: &Path) -> Result<(), FolderError> {
    if !target.exists() {
        return Ok(());
    }
    let full = target.canonicalize().map_err(io(target))?;
    let cwd = std::env::current_dir().map_err(io(Path::new(".")))?;
    if cwd.starts_with(&full) {
        return Err(FolderError::ContainsWorkingDir(target.to_path_buf()));
    }
    if !target.is_dir() {
        return Err(FolderError::NotAReport(target.to_path_buf()));
    }
    let names: Vec<std::ffi::OsString> = std::fs::read_dir(target)
        .map_err(io(target))?
        .flatten()
        .map(|e| e.file_name())
        .collect();
    let ours = |n: &std::ffi::OsString| {
        let n = n.to_string_lossy();
        n == MARKER || OUTPUTS.contains(&n.as_ref()) || n.ends_with(".mme")
    };
    if names.is_empty() || names.iter().any(ours) {
        Ok(())
    } else {
        Err(FolderError::NotAReport(target.to_path_buf()))
    }
}

/// Swaps two folders in one step where the system can (Linux); false when
/// it cannot, and nothing was changed.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> bool {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let (Ok(ca), Ok(cb)) = (
        CString::new(a.as_os_str().as_bytes()),
        CString::new(b.as_os_str().as_bytes()),
    ) else {
        return false;
    };
    // SAFETY: both arguments are valid NUL-terminated paths for the call.
    unsafe {
        libc::renameat2(
            libc::AT_FDCWD,
            ca.as_ptr(),
            libc::AT_FDCWD,
            cb.as_ptr(),
            libc::RENAME_EXCHANGE,
        ) == 0
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> bool {
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_an_earlier_report_whole() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("r");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("summary.csv"), "old").unwrap();
        std::fs::write(target.join("padding_effect.csv"), "stale").unwrap();
        let staged = StagedFolder::begin(&target).unwrap();
        std::fs::write(staged.path().join("summary.csv"), "new").unwrap();
        staged.publish().unwrap();
        assert_eq!(
            std::fs::read_to_string(target.join("summary.csv")).unwrap(),
            "new"
        );
        assert!(!target.join("padding_effect.csv").exists());
        assert!(target.join(MARKER).exists());
        let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().flatten().collect();
        assert_eq!(left.len(), 1, "no staging or old folder left: {left:?}");
    }

    #[test]
    fn refuses_a_folder_that_is_not_a_report() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("thesis.tex"), "mine").unwrap();
        let e = StagedFolder::begin(dir.path()).unwrap_err();
        assert!(matches!(e, FolderError::NotAReport(_)), "{e}");
        assert!(dir.path().join("thesis.tex").exists());
    }

    #[test]
    fn discarding_leaves_the_target_as_it_was() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("r");
        std::fs::create_dir(&target).unwrap();
        std::fs::write(target.join("channels.csv"), "old").unwrap();
        let staged = StagedFolder::begin(&target).unwrap();
        assert!(staged.is_empty());
        staged.discard();
        assert_eq!(
            std::fs::read_to_string(target.join("channels.csv")).unwrap(),
            "old"
        );
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
