//! Atomic file writes: the bytes go to a temporary file beside the target, then a rename puts
//! them in place, so a reader never sees half a file and a failure leaves none.

use crate::shown::shown_path;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error("cannot write '{}': not a file name", shown_path(.0))]
    NotAFileName(PathBuf),
    #[error("cannot write '{}': the directory '{}' does not exist", shown_path(.path), shown_path(.directory))]
    NoDirectory { path: PathBuf, directory: PathBuf },
    #[error("cannot write '{}': {source}", shown_path(.path))]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// Checks, before any work is done, that `path` names a file in an existing directory.
pub fn check_writable(path: &Path) -> Result<(), WriteError> {
    if path.file_name().is_none() || path.is_dir() {
        return Err(WriteError::NotAFileName(path.to_path_buf()));
    }
    let parent = parent_dir(path);
    if !parent.is_dir() {
        return Err(WriteError::NoDirectory {
            path: path.to_path_buf(),
            directory: parent.to_path_buf(),
        });
    }
    Ok(())
}

fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    check_writable(path)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = parent_dir(path).join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut file = std::fs::File::create(&temporary)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&temporary, path)
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&temporary);
        WriteError::Io {
            path: path.to_path_buf(),
            source: e,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_whole_files_and_leaves_no_temporaries() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_atomically(&path, b"hello").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"hello");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn missing_directory_is_an_error_naming_it() {
        let err = write_atomically(Path::new("/nonexistent-dir/x.png"), b"x").unwrap_err();
        assert!(
            err.to_string()
                .contains("'/nonexistent-dir' does not exist"),
            "{err}"
        );
        let dir = tempfile::tempdir().unwrap();
        assert!(check_writable(dir.path()).is_err());
    }
}
