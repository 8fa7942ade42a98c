//! Atomic file writing and extension dispatch.

use std::path::Path;

use super::error::VizError;

/// Lower-cased extension of `path` if it is one of `allowed`, else an
/// [`VizError::UnsupportedExtension`] naming the path and the allowed list.
pub(crate) fn extension_of(path: &Path, allowed: &'static [&'static str]) -> Result<String, VizError> {
    let ext = path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase());
    match ext {
        Some(e) if allowed.contains(&e.as_str()) => Ok(e),
        _ => Err(VizError::UnsupportedExtension { path: path.to_path_buf(), allowed }),
    }
}

/// Writes `bytes` to `path` whole or not at all, through [`crate::io::write_atomic`]: a
/// temporary file beside it, renamed over it when complete (or staged in the run's
/// transaction).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), VizError> {
    crate::io::write_atomic(path, bytes).map_err(|e| match e {
        crate::io::WriteError::Io { path, error } => VizError::Io { path, source: error },
        crate::io::WriteError::Refused { path, reason } => {
            VizError::Io { path, source: std::io::Error::other(reason) }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_cleans_up() {
        let dir = std::env::temp_dir().join(format!("ambler-viz-io-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.txt");
        write_atomic(&p, b"one").unwrap();
        write_atomic(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        // renaming onto a directory fails: the temp file must be gone afterwards
        let sub = dir.join("sub");
        std::fs::create_dir(&sub).unwrap();
        std::fs::write(sub.join("x"), b"x").unwrap();
        assert!(write_atomic(&sub, b"data").is_err());
        let names: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names.len(), 2, "{names:?}");
        assert!(extension_of(Path::new("x.SVG"), &["svg"]).is_ok());
        assert!(extension_of(Path::new("x.svg.bak"), &["svg"]).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
