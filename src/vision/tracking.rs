//! A whole tracking run: candidates in every frame (in parallel), identities, partly hidden
//! sightings dropped, gaps filled, pixels to metres, angles with rates and accelerations.

use super::components::Blob;
use super::detect::Detector;
use super::error::{Result, VisionError};
use super::fill::fill_gaps;
use super::filter::lowpass;
use super::frames::{FrameInfo, FrameSource};
use super::image::RgbImage;
use super::kinematics::{AngleSeries, angle_series};
use super::markerset::{MarkerSet, Scale};
use super::track::{Flag, Track, assign, drop_partial};

/// The result of tracking a sequence of frames.
#[derive(Clone, Debug)]
pub struct Tracking {
    pub info: FrameInfo,
    /// Frames per second used for time and derivatives.
    pub fps: f64,
    pub tracks: Vec<Track>,
    /// Metres per pixel (given, or from two markers a known distance apart).
    pub metres_per_pixel: f64,
    /// Pixel of the metre coordinates' origin.
    pub origin: [f64; 2],
    pub angles: Vec<AngleSeries>,
    /// Per marker: sightings dropped as partly hidden, frames filled.
    pub dropped: Vec<usize>,
    pub filled: Vec<usize>,
    /// Time spent finding the candidates, summed over the frames (all threads) \[s\].
    pub detect_seconds: f64,
}

impl Tracking {
    /// Time of frame `i` \[s\], the first frame at 0.
    pub fn time(&self, i: usize) -> f64 {
        i as f64 / self.fps
    }

    /// A pixel `p` in metres from the origin, x forward and y up.
    pub fn metres(&self, p: [f64; 2]) -> [f64; 2] {
        let (mpp, o) = (self.metres_per_pixel, self.origin);
        [(p[0] - o[0]) * mpp, (o[1] - p[1]) * mpp]
    }
}

fn check_fps(fps: f64, hint: &str) -> Result<f64> {
    if fps.is_finite() && fps > 0.0 && fps <= 10_000.0 {
        Ok(fps)
    } else {
        Err(VisionError::BadFps { value: fps, hint: hint.into() })
    }
}

/// Track the frames of `source`; `fps` overrides the file's rate (and is required for a
/// folder of frames).
pub fn track_source(source: &FrameSource, set: &MarkerSet, fps: Option<f64>) -> Result<Tracking> {
    let first = source.first()?;
    let detector = Detector::new(set, first.width, first.height);
    let (timed, info) = source.map(|_, img| {
        let t = std::time::Instant::now();
        let c = detector.detect(img);
        (c, t.elapsed().as_secs_f64())
    })?;
    let detect_seconds = timed.iter().map(|t| t.1).sum();
    let candidates: Vec<Vec<Vec<Blob>>> = timed.into_iter().map(|t| t.0).collect();
    let fps = match (fps, info.fps) {
        (Some(f), _) => check_fps(f, "")?,
        (None, Some(f)) => check_fps(f, " (the file's frame rate; give --fps)")?,
        (None, None) => {
            return Err(VisionError::Invalid {
                what: source.path().display().to_string(),
                reason: "a folder of frames carries no frame rate: give --fps".into(),
            });
        }
    };
    let never: Vec<usize> =
        (0..set.markers.len()).filter(|&m| candidates.iter().all(|frame| frame[m].is_empty())).collect();
    if let Some(&m) = never.first() {
        let raw = detector.raw_counts(&first);
        let hint = if raw[m] > 0 {
            format!(
                " (the first frame has {} blob(s) of its colour in its zone, all outside its area range {:?} px)",
                raw[m], set.markers[m].area
            )
        } else {
            String::new()
        };
        return Err(VisionError::NeverFound {
            marker: set.markers[m].name.clone(),
            frames: info.count,
            hint,
        });
    }
    finish(set, &candidates, info, fps, detect_seconds)
}

/// Track frames held in memory (the rendered truth, benchmarks).
pub fn track_images(frames: &[RgbImage], set: &MarkerSet, fps: f64) -> Result<Tracking> {
    use rayon::prelude::*;
    let Some(first) = frames.first() else {
        return Err(VisionError::Invalid { what: "frames".into(), reason: "no frames".into() });
    };
    let detector = Detector::new(set, first.width, first.height);
    let started = std::time::Instant::now();
    let candidates: Vec<Vec<Vec<Blob>>> = frames.par_iter().map(|f| detector.detect(f)).collect();
    let seconds = started.elapsed().as_secs_f64() * rayon::current_num_threads() as f64;
    let info = FrameInfo { count: frames.len(), width: first.width, height: first.height, fps: Some(fps) };
    finish(set, &candidates, info, check_fps(fps, "")?, seconds)
}

fn finish(
    set: &MarkerSet,
    candidates: &[Vec<Vec<Blob>>],
    info: FrameInfo,
    fps: f64,
    detect_seconds: f64,
) -> Result<Tracking> {
    let mut tracks = assign(set, candidates);
    let dropped: Vec<usize> = tracks.iter_mut().map(|t| drop_partial(t, set.limits.partial)).collect();
    let filled: Vec<usize> = tracks.iter_mut().map(|t| fill_gaps(t, &set.limits)).collect();
    let metres_per_pixel = match set.scale {
        Scale::MetresPerPixel(s) => s,
        Scale::Markers { a, b, distance } => {
            let mut d: Vec<f64> = (0..info.count)
                .filter(|&i| tracks[a].flags[i] == Flag::Found && tracks[b].flags[i] == Flag::Found)
                .map(|i| {
                    (tracks[a].px[i][0] - tracks[b].px[i][0]).hypot(tracks[a].px[i][1] - tracks[b].px[i][1])
                })
                .collect();
            if d.is_empty() {
                return Err(VisionError::Invalid {
                    what: "scale".into(),
                    reason: format!(
                        "the markers '{}' and '{}' are never found in the same frame",
                        tracks[a].name, tracks[b].name
                    ),
                });
            }
            d.sort_by(f64::total_cmp);
            distance / d[d.len() / 2]
        }
    };
    let angles = match set.limits.lowpass_hz {
        None => angle_series(&set.angles, &tracks, fps),
        Some(fc) => {
            if fc >= fps / 2.0 {
                return Err(VisionError::Invalid {
                    what: "tracking.lowpass_hz".into(),
                    reason: format!(
                        "{} Hz is not below half the frame rate ({} Hz)",
                        crate::io::shortest(fc),
                        crate::io::shortest(fps / 2.0)
                    ),
                });
            }
            let mut smooth = tracks.clone();
            for t in &mut smooth {
                for c in 0..2 {
                    let mut v: Vec<f64> = t.px.iter().map(|p| p[c]).collect();
                    lowpass(&mut v, fps, fc);
                    for (p, x) in t.px.iter_mut().zip(v) {
                        p[c] = x;
                    }
                }
            }
            angle_series(&set.angles, &smooth, fps)
        }
    };
    Ok(Tracking {
        info,
        fps,
        tracks,
        metres_per_pixel,
        origin: set.origin,
        angles,
        dropped,
        filled,
        detect_seconds,
    })
}
