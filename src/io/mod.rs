//! Writing files whole or not at all, and numbers as text that reads back exactly.
//!
//! Every file goes to a hidden temporary file beside its target (`.NAME.tmpPID-N`), is synced,
//! and is renamed over the target only when it is complete. A [`Transaction`] holds the
//! renames of a whole run until [`Transaction::commit`], so a run that fails part-way leaves
//! none of its files; dropping it uncommitted removes the temporary files. Targets are
//! regular files only: a symlink is written through (its target is replaced), an existing
//! file keeps its permissions, and a folder, device or FIFO is refused before anything is
//! written. Temporary files left by killed runs (whose process no longer exists) are removed
//! when the same target is written again.

mod number;
mod stale;
mod target;
mod transaction;

pub use number::{grid_value, shortest};
pub use stale::remove_stale_temporaries;
pub use target::{check_target, resolve_target};
pub use transaction::{StagedFile, Transaction, create_staged, write_atomic};

use std::path::PathBuf;

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    #[error("cannot write {path}: {reason}")]
    Refused { path: PathBuf, reason: String },
    /// The cause is part of the message (and not a `source`), so that `{:#}` prints it once.
    #[error("cannot write {path}: {error}")]
    Io { path: PathBuf, error: std::io::Error },
}

impl WriteError {
    fn io(path: &std::path::Path, source: std::io::Error) -> WriteError {
        WriteError::Io { path: path.to_path_buf(), error: source }
    }
}
