//! Error type of the drawing layer.

use std::fmt;
use std::path::PathBuf;

/// Everything that can go wrong while rendering or saving a picture.
#[derive(Debug)]
pub enum VizError {
    /// The file name has an extension this writer does not handle.
    UnsupportedExtension {
        /// The offending path.
        path: PathBuf,
        /// The extensions that would have been accepted, without dots.
        allowed: &'static [&'static str],
    },
    /// Reading or writing a file failed.
    Io {
        /// The file that was being written.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The picture could not be rendered (e.g. a zero-sized canvas).
    Render(String),
    /// Encoding the picture (PNG, GIF) failed.
    Encode(String),
}

impl fmt::Display for VizError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VizError::UnsupportedExtension { path, allowed } => {
                let list: Vec<String> = allowed.iter().map(|e| format!(".{e}")).collect();
                write!(
                    f,
                    "cannot save {}: unsupported file extension (allowed: {})",
                    path.display(),
                    list.join(", ")
                )
            }
            VizError::Io { path, source } => write!(f, "cannot write {}: {source}", path.display()),
            VizError::Render(msg) => write!(f, "rendering failed: {msg}"),
            VizError::Encode(msg) => write!(f, "encoding failed: {msg}"),
        }
    }
}

/// No `source`: every cause is already in the message, and `{:#}` must not print it twice.
impl std::error::Error for VizError {}
