//! The built-in walker files (embedded in the binary) and walker files loaded by path.

use super::mech_walker::MechWalker;
use super::params::Params;
use super::walker_file::WalkerFile;
use super::{AnyWalker, ModelInfo};
use crate::error::{AmblerError, Result};
use std::sync::{Arc, Mutex, OnceLock};

/// `(name, file text)` of every built-in walker file, `models/NAME.toml`.
pub const FILE_MODELS: &[(&str, &str)] = &[
    ("compass-file", include_str!("../../models/compass-file.toml")),
    ("simplest-file", include_str!("../../models/simplest-file.toml")),
    ("roundfoot", include_str!("../../models/roundfoot.toml")),
    ("roundfoot-level", include_str!("../../models/roundfoot-level.toml")),
    ("mcgeer-arc", include_str!("../../models/mcgeer-arc.toml")),
    ("mcgeer-table1", include_str!("../../models/mcgeer-table1.toml")),
    ("mcgeer-kneed", include_str!("../../models/mcgeer-kneed.toml")),
    ("chen-kneed", include_str!("../../models/chen-kneed.toml")),
    ("guilan-kneed", include_str!("../../models/guilan-kneed.toml")),
    ("torso", include_str!("../../models/torso.toml")),
];

/// Largest walker file read, in bytes: the built-in ones are 2 to 8 KB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the walker file at `path`: a regular file (not a FIFO, a device or a folder,
/// which could block or never end) of at most [`MAX_FILE_BYTES`], in UTF-8.
fn read_walker_file(path: &str) -> Result<String> {
    use std::io::Read;
    let unreadable = |reason: String| AmblerError::WalkerFileUnreadable { path: path.into(), reason };
    // metadata before open: opening a FIFO for reading blocks until a writer comes
    let meta = std::fs::metadata(path).map_err(|e| unreadable(e.to_string()))?;
    if !meta.is_file() {
        return Err(unreadable("it is not a regular file (a folder, FIFO or device)".into()));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(unreadable(format!(
            "it has {} bytes; a walker file has at most {MAX_FILE_BYTES}",
            meta.len()
        )));
    }
    let file = std::fs::File::open(path).map_err(|e| unreadable(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| unreadable(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(unreadable(format!("it grew past {MAX_FILE_BYTES} bytes while being read")));
    }
    String::from_utf8(bytes).map_err(|e| unreadable(format!("it is not UTF-8 text ({e})")))
}

type Cache = Mutex<Vec<(String, Arc<WalkerFile>)>>;

/// Parsed files, so that each is parsed (and its names allocated) once per process.
fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(Vec::new()))
}

/// The walker file called `name` (built in) or at the path `name` (ending in `.toml`);
/// `None` if `name` is neither.
pub fn load_file(name: &str) -> Result<Option<Arc<WalkerFile>>> {
    if let Some((_, f)) = cache().lock().expect("walker file cache").iter().find(|(n, _)| n == name) {
        return Ok(Some(f.clone()));
    }
    let parsed = if let Some((n, text)) = FILE_MODELS.iter().find(|(n, _)| *n == name) {
        WalkerFile::parse(&format!("models/{n}.toml"), text)?
    } else if name.ends_with(".toml") {
        WalkerFile::parse(name, &read_walker_file(name)?)?
    } else {
        return Ok(None);
    };
    let f = Arc::new(parsed);
    cache().lock().expect("walker file cache").push((name.to_string(), f.clone()));
    Ok(Some(f))
}

/// A [`ModelInfo`] for a walker file (for `ambler show` and `ambler models`).
pub fn file_model_info(name: &str) -> Result<Option<&'static ModelInfo>> {
    Ok(load_file(name)?.map(|f| {
        &*Box::leak(Box::new(ModelInfo {
            name: f.name,
            title: f.title,
            source: f.source,
            units: if f.scaled { "scaled by leg length l, gravity g and mass M" } else { "SI" },
            specs: f.specs,
        }))
    }))
}

/// Build a walker from a file with `NAME=VALUE` assignments.
pub fn build_file(file: Arc<WalkerFile>, assignments: &[String]) -> Result<AnyWalker> {
    let mut params = Params::defaults(file.name, file.specs);
    for a in assignments {
        params.assign(a)?;
    }
    let user = |e: AmblerError| blame_assignments(e, assignments);
    Ok(match file.dim {
        4 => AnyWalker::Mech4(MechWalker::new(file, params).map_err(user)?),
        6 => AnyWalker::Mech6(MechWalker::new(file, params).map_err(user)?),
        8 => AnyWalker::Mech8(MechWalker::new(file, params).map_err(user)?),
        dim => {
            return Err(AmblerError::UnsupportedStateSize {
                origin: file.origin.clone(),
                dim,
                supported: "4, 6 or 8",
            });
        }
    })
}

/// An error in a quantity the file computes from its parameters, when the user changed them:
/// said as what the user wrote (`--set mT=1e308 makes hip.mass ...`), with the file's line
/// for reference, since the file itself parsed and worked with its defaults.
fn blame_assignments(e: AmblerError, assignments: &[String]) -> AmblerError {
    match e {
        AmblerError::WalkerFile { file, line, field, message } if !assignments.is_empty() => {
            let set: Vec<String> = assignments.iter().map(|a| format!("--set {a}")).collect();
            AmblerError::AssignmentInvalidates { assignments: set.join(" "), field, file, line, message }
        }
        other => other,
    }
}
