//! Typed errors of the tracking layer: each names the file, frame or value that was wrong and,
//! where there is one, the valid range.

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum VisionError {
    #[error("{path}: no such file or folder")]
    NotFound { path: PathBuf },
    #[error("{path}: cannot read: {reason}")]
    Read { path: PathBuf, reason: String },
    #[error("{path}: cannot decode frame: {reason}")]
    Decode { path: PathBuf, reason: String },
    #[error("{path}: the folder holds no .png, .jpg or .jpeg frames")]
    NoFrames { path: PathBuf },
    #[error("{path}: frame {frame} is {found_w}x{found_h} but the first frame is {expected_w}x{expected_h}")]
    MixedSizes { path: PathBuf, frame: usize, expected_w: u32, expected_h: u32, found_w: u32, found_h: u32 },
    #[error(
        "{path}: '.{ext}' files are read through the ffmpeg program, which is not installed; install it (Debian/Ubuntu: apt-get install ffmpeg) or give a folder of PNG/JPEG frames or a GIF"
    )]
    FfmpegMissing { path: PathBuf, ext: String },
    #[error("ffmpeg failed on {path}: {reason}")]
    Ffmpeg { path: PathBuf, reason: String },
    #[error("{path}: cannot write: {reason}")]
    Write { path: PathBuf, reason: String },
    #[error("marker set {path}: {reason}")]
    MarkerSet { path: String, reason: String },
    #[error("marker '{marker}': {field} = {value} is outside its valid range {range}")]
    MarkerRange { marker: String, field: String, value: String, range: String },
    #[error("angle '{angle}' names the unknown marker '{marker}'; the markers are: {known}")]
    UnknownMarker { angle: String, marker: String, known: String },
    #[error(
        "marker '{marker}': its colour box finds nothing in any of the {frames} frames{hint}; check the box against a frame (e.g. a pixel picker) and the zone"
    )]
    NeverFound { marker: String, frames: usize, hint: String },
    #[error("--fps {} is outside its valid range (0, 10000]{hint}", crate::io::shortest(*value))]
    BadFps { value: f64, hint: String },
    #[error("{what}: {reason}")]
    Invalid { what: String, reason: String },
    /// An option of a run with a bad value; the message names the option as the command line
    /// spells it (`--set`), the value and what is valid.
    #[error("{message}")]
    BadOption { option: &'static str, message: String },
    /// The walker to compare with could not be built.
    #[error(transparent)]
    Walker(#[from] crate::AmblerError),
}

pub type Result<T> = std::result::Result<T, VisionError>;
