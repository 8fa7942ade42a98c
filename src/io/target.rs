//! Where a write really goes: through symlinks, into an existing folder, onto a regular file.

use super::WriteError;
use std::path::{Path, PathBuf};

/// Symlinks followed before giving up (the kernel's own limit, MAXSYMLINKS, is 40).
const MAX_LINKS: usize = 40;

/// The file a write to `path` replaces: `path` itself, or the end of its chain of symlinks
/// (a dangling link is written through too, creating its target).
pub fn resolve_target(path: &Path) -> Result<PathBuf, WriteError> {
    let refused = |reason: String| WriteError::Refused { path: path.to_path_buf(), reason };
    if path.as_os_str().is_empty() {
        return Err(refused("the path is empty".into()));
    }
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&p).map_err(|e| WriteError::io(path, e))?;
                p = if link.is_absolute() { link } else { parent_of(&p).join(link) };
            }
            _ => return Ok(p),
        }
    }
    Err(refused(format!("more than {MAX_LINKS} symbolic links in a chain")))
}

/// The folder holding `path` (`.` for a bare file name).
pub(crate) fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Check, before any work, that `path` can be written as a regular file: its folder exists,
/// and it is not a folder, a device, a FIFO or a socket. Returns the resolved target.
pub fn check_target(path: &Path) -> Result<PathBuf, WriteError> {
    let refused = |reason: String| WriteError::Refused { path: path.to_path_buf(), reason };
    let target = resolve_target(path)?;
    if target.file_name().is_none() || path.as_os_str().to_string_lossy().ends_with('/') {
        return Err(refused("it names a folder; give a file name".into()));
    }
    match std::fs::metadata(&target) {
        Ok(m) if m.is_dir() => return Err(refused("it is a folder; give a file name".into())),
        Ok(m) if !m.is_file() => {
            return Err(refused(
                "it is not a regular file (a device, FIFO or socket); Ambler writes regular files only"
                    .into(),
            ));
        }
        _ => {}
    }
    let dir = parent_of(&target);
    if !dir.is_dir() {
        return Err(refused(format!("the folder {} does not exist", dir.display())));
    }
    Ok(target)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folders_devices_and_missing_folders_are_refused() {
        let dir = std::env::temp_dir().join(format!("ambler-io-target-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for bad in [dir.clone(), dir.join("missing/x.csv"), PathBuf::from("/"), PathBuf::from(".")] {
            assert!(check_target(&bad).is_err(), "{}", bad.display());
        }
        #[cfg(unix)]
        assert!(check_target(Path::new("/dev/null")).unwrap_err().to_string().contains("regular"));
        let ok = dir.join("x.csv");
        assert_eq!(check_target(&ok).unwrap(), ok);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn symlinks_are_followed_to_their_target() {
        let dir = std::env::temp_dir().join(format!("ambler-io-link-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("real")).unwrap();
        std::os::unix::fs::symlink("real/data.csv", dir.join("link.csv")).unwrap();
        assert_eq!(resolve_target(&dir.join("link.csv")).unwrap(), dir.join("real/data.csv"));
        std::os::unix::fs::symlink("loop", dir.join("loop")).unwrap();
        assert!(resolve_target(&dir.join("loop")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
