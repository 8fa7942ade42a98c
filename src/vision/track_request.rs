//! A tracking run in one call: load the marker set, open the frames, track the markers and,
//! asked for, set a walker's gait against the tracked angles. `ambler track` and the Python
//! package's `ambler.track` both run [`track_frames`], so their numbers are the same.

use super::compare::{Comparison, compare};
use super::error::{Result, VisionError};
use super::frames::FrameSource;
use super::markerset::{FillMethod, MarkerSet};
use super::motion::Motion;
use super::tracking::{Tracking, track_source};
use crate::walkers::{Walker, build};
use crate::with_walker;
use std::path::PathBuf;

/// Which frames, which markers, and what to compare. Every option is named as the command
/// line's (`--markers`, `--fps`, ...) and `None` takes the same default.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackRequest {
    /// A folder of PNG/JPEG frames, an animated GIF, or a video file (read with ffmpeg).
    pub frames: PathBuf,
    /// The marker set (TOML).
    pub markers: PathBuf,
    /// Frames per second (overrides the file's rate; needed for a folder of frames).
    pub fps: Option<f64>,
    /// Gap filling: `linear`, `cubic`, `spline` or `none` (overrides the set's).
    pub fill: Option<String>,
    /// A walker (see `ambler models`) whose gait is set against the tracked angles.
    pub compare: Option<String>,
    /// `NAME=VALUE` assignments to the compared walker's parameters.
    pub set: Vec<String>,
}

impl TrackRequest {
    /// The frames and the marker set, with every option at its default.
    pub fn new(frames: impl Into<PathBuf>, markers: impl Into<PathBuf>) -> TrackRequest {
        TrackRequest {
            frames: frames.into(),
            markers: markers.into(),
            fps: None,
            fill: None,
            compare: None,
            set: Vec::new(),
        }
    }
}

/// The tracked frames, and the walker set against them.
#[derive(Debug, Clone)]
pub struct TrackRun {
    pub set: MarkerSet,
    pub source: FrameSource,
    pub tracking: Tracking,
    /// Wall-clock time of decoding and tracking \[s\].
    pub seconds: f64,
    /// The compared walker's name (as given) and the comparison.
    pub comparison: Option<(String, Comparison)>,
}

/// Track the frames the request names and compare them with its walker.
pub fn track_frames(r: &TrackRequest) -> Result<TrackRun> {
    let mut set = MarkerSet::load(&r.markers)?;
    if let Some(f) = &r.fill {
        let Some(m) = FillMethod::parse(f) else {
            return Err(VisionError::BadOption {
                option: "--fill",
                message: format!("--fill {f}: choose linear, cubic, spline or none"),
            });
        };
        set.limits.fill = m;
    }
    if !r.set.is_empty() && r.compare.is_none() {
        return Err(VisionError::BadOption {
            option: "--set",
            message: "--set changes the --compare walker's parameters; give --compare MODEL".into(),
        });
    }
    // the walker first, so that a bad model name fails before any work
    let walker = match &r.compare {
        Some(model) => Some((model.clone(), build(model, &r.set)?)),
        None => None,
    };
    let source = FrameSource::open(&r.frames)?;
    let started = std::time::Instant::now();
    let tracking = track_source(&source, &set, r.fps)?;
    let seconds = started.elapsed().as_secs_f64();
    let comparison = match walker {
        Some((model, w)) => Some((model, with_walker!(&w, w => model_comparison(w, &set, &tracking))?)),
        None => None,
    };
    Ok(TrackRun { set, source, tracking, seconds, comparison })
}

/// Simulate enough of the walker's gait to cover the video and two steps more, and compare.
fn model_comparison<const N: usize, W: Walker<N>>(
    w: &W,
    set: &MarkerSet,
    tr: &Tracking,
) -> Result<Comparison> {
    // the commands' default integrator: DOP853 at 1e-10
    let options = crate::num::Options::default();
    let video = tr.info.count as f64 / tr.fps;
    // one step to learn the period, then the steps the video needs
    let probe = Motion::of_gait(w, options, 1, 1e-3)?;
    let period = probe.duration().max(1e-3);
    let steps = ((video / period).ceil() as usize + 3).min(100_000);
    let motion = Motion::of_gait(w, options, steps, (1.0 / tr.fps / 20.0).min(1e-3))?;
    compare(set, tr, &motion)
}
