//! Typed errors of the gait lab. Each names the file (or the channel) and what is wrong.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum BiomechError {
    #[error("cannot read {path}: {reason}")]
    Unreadable { path: String, reason: String },
    #[error("{path}: not a C3D file: {reason}")]
    NotC3d { path: String, reason: String },
    #[error("{path}: truncated: {what} needs bytes up to {needed}, the file has {len}")]
    Truncated { path: String, what: String, needed: usize, len: usize },
    #[error("{path}: parameter {group}:{name}: {reason}")]
    BadParameter { path: String, group: String, name: String, reason: String },
    #[error("{path}: no marker '{label}'; the markers are: {known}")]
    UnknownMarker { path: String, label: String, known: String },
    #[error("{path}: no channel '{label}'; the channels are: {known}")]
    UnknownChannel { path: String, label: String, known: String },
    #[error("{path}: {channel} has no finite sample")]
    EmptyChannel { path: String, channel: String },
    #[error("{path}:{line}: {reason}")]
    BadLine { path: String, line: usize, reason: String },
    #[error("{what} = {value} is outside its valid range {range}")]
    OutOfRange { what: String, value: f64, range: String },
    #[error("{what}: {reason}")]
    Invalid { what: String, reason: String },
}

pub type Result<T> = std::result::Result<T, BiomechError>;

/// A value outside its valid range.
pub fn out_of_range(what: impl Into<String>, value: f64, range: impl Into<String>) -> BiomechError {
    BiomechError::OutOfRange { what: what.into(), value, range: range.into() }
}

/// Something inconsistent about an input, with what it was.
pub fn invalid(what: impl Into<String>, reason: impl Into<String>) -> BiomechError {
    BiomechError::Invalid { what: what.into(), reason: reason.into() }
}
