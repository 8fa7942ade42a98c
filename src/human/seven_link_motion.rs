//! The seven-link model's prescribed motion from a real gait trial: one measured stride of
//! both legs (right foot strike to right foot strike) as smooth periodic joint angles, and the
//! force plates' total vertical force over it.
//!
//! The model's upper body cannot rotate, so its hip angle is the thigh's angle from the
//! vertical, not the measured hip angle (which is relative to the tilting pelvis): from the
//! gait lab's sagittal angles (`biomech::trial`, hip `theta_thigh - theta_pelvis`, knee
//! `-(theta_shank - theta_thigh)`, ankle `-(theta_foot - theta_shank)`, with the segment
//! angles counter-clockwise from forward) the model's hinges are
//!
//! `q_hip = hip + theta_pelvis + pi/2`, `q_knee = -knee`, `q_ankle = -ankle - pi/2`,
//!
//! `theta_pelvis` the angle of the pelvis axis (mid-ASIS downwards along the pelvis's vertical)
//! as the gait lab defines it. Each angle over the stride, less the linear drift that closes
//! it, is a Fourier series of `HARMONICS` harmonics (least squares on the samples), so the
//! motion has exact rates and accelerations and repeats stride after stride.

use crate::biomech::anthropometry::Anthropometry;
use crate::biomech::error::{BiomechError, Result};
use crate::biomech::events::{EventKind, times};
use crate::biomech::inverse::GRAVITY;
use crate::biomech::io::C3d;
use crate::biomech::leg2d::FilterSettings;
use crate::biomech::segments::{Track, axis_motion};
use crate::biomech::signal::PassStart;
use crate::biomech::trial::{JointCentres, Moments, Side, TrialSettings, c3d_inverse};
use std::f64::consts::PI;

/// Harmonics of each joint's series (up to 12 / T, about 11 Hz at a stride of 1.1 s: above
/// the 6 Hz low-pass of the markers).
pub const HARMONICS: usize = 12;

/// A periodic signal `a_0 + sum a_k cos(k w t) + b_k sin(k w t)`, `w = 2 pi / T`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    pub period: f64,
    pub a0: f64,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
}

impl Fourier {
    /// Fit `harmonics` harmonics to samples `y` at `n` equal steps over one period
    /// (the discrete Fourier transform, the least-squares fit on an equispaced grid).
    pub fn fit(period: f64, y: &[f64], harmonics: usize) -> Fourier {
        let n = y.len() as f64;
        let mut a = vec![0.0; harmonics];
        let mut b = vec![0.0; harmonics];
        for (k, (ak, bk)) in a.iter_mut().zip(b.iter_mut()).enumerate() {
            let kk = (k + 1) as f64;
            for (i, yi) in y.iter().enumerate() {
                let ph = 2.0 * PI * kk * i as f64 / n;
                *ak += 2.0 / n * yi * ph.cos();
                *bk += 2.0 / n * yi * ph.sin();
            }
        }
        Fourier { period, a0: y.iter().sum::<f64>() / n, a, b }
    }

    /// Value, rate and acceleration at time `t` from the period's start.
    pub fn eval(&self, t: f64) -> [f64; 3] {
        let w = 2.0 * PI / self.period;
        let mut out = [self.a0, 0.0, 0.0];
        for (k, (a, b)) in self.a.iter().zip(&self.b).enumerate() {
            let kw = (k + 1) as f64 * w;
            let (s, c) = (kw * t).sin_cos();
            out[0] += a * c + b * s;
            out[1] += kw * (-a * s + b * c);
            out[2] += -kw * kw * (a * c + b * s);
        }
        out
    }
}

/// One measured stride of both legs, as the seven-link model's joint motion.
#[derive(Debug, Clone, PartialEq)]
pub struct GaitMotion {
    /// Trial time of the stride's first right foot strike, and the stride's duration \[s\].
    pub t0: f64,
    pub period: f64,
    /// Hip, knee, ankle of the left leg, then of the right (the model's `q[2..8]`).
    pub joints: Vec<Fourier>,
    /// Subject's mass \[kg\].
    pub mass_kg: f64,
    /// Time from the stride's start \[s\] and the plates' total vertical force \[N\].
    pub plate_time: Vec<f64>,
    pub plate_vertical: Vec<f64>,
    /// Left foot strike and both foot offs within the stride, from its start \[s\].
    pub events: Vec<(String, f64)>,
    /// The measured sagittal moments of each joint over the stride (left hip, knee, ankle,
    /// then right) [N m], at `moment_time` from the stride's start.
    pub moment_time: Vec<f64>,
    pub moments: Vec<Vec<f64>>,
}

/// Linear interpolation of `(t, y)` at `s` (clamped at the ends).
pub fn interpolate(t: &[f64], y: &[f64], s: f64) -> f64 {
    let n = t.len();
    if n == 0 {
        return f64::NAN;
    }
    if s <= t[0] {
        return y[0];
    }
    if s >= t[n - 1] {
        return y[n - 1];
    }
    let i = t.partition_point(|&x| x <= s).clamp(1, n - 1);
    let w = (s - t[i - 1]) / (t[i] - t[i - 1]);
    y[i - 1] + w * (y[i] - y[i - 1])
}

/// The pelvis axis's angle at every frame, as `biomech::trial` defines the hip angle's
/// reference (mid-ASIS to 0.1 m below it along the pelvis's vertical).
fn pelvis_angle(c3d: &C3d, settings: &TrialSettings, forward: [f64; 3], time: &[f64]) -> Result<Vec<f64>> {
    let up = match c3d.parameters.strings("POINT", "Y_SCREEN").and_then(|v| v.first().cloned()).as_deref() {
        Some("+Y") => [0.0, 1.0, 0.0],
        _ => [0.0, 0.0, 1.0],
    };
    let to_m = match c3d.point_units.to_ascii_lowercase().as_str() {
        "m" => 1.0,
        "cm" => 0.01,
        _ => 0.001,
    };
    let m = |l: &str| -> Result<Vec<[f64; 3]>> {
        Ok(c3d.point(l)?.into_iter().map(|p| p.map(|c| c * to_m)).collect())
    };
    let (la, ra, lp, rp) = (m("LASIS")?, m("RASIS")?, m("LPSIS")?, m("RPSIS")?);
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let mid = |a: [f64; 3], b: [f64; 3]| [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0, (a[2] + b[2]) / 2.0];
    let unit = |a: [f64; 3]| {
        let n = dot(a, a).sqrt();
        [a[0] / n, a[1] / n, a[2] / n]
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    };
    let n = time.len();
    let (mut tx, mut ty, mut bx, mut by) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let masis = mid(la[i], ra[i]);
        let right = unit(sub(ra[i], la[i]));
        let ant0 = sub(masis, mid(lp[i], rp[i]));
        let ant = unit(sub(ant0, right.map(|c| c * dot(ant0, right))));
        let pelvis_up = cross(right, ant);
        let bottom = sub(masis, pelvis_up.map(|c| c * 0.1));
        (tx[i], ty[i]) = (dot(masis, forward), dot(masis, up));
        (bx[i], by[i]) = (dot(bottom, forward), dot(bottom, up));
    }
    let f = settings.filter;
    let top = Track::filtered(time, &tx, &ty, f.cutoff_hz, f.start, "pelvis")?;
    let bottom = Track::filtered(time, &bx, &by, f.cutoff_hz, f.start, "pelvis")?;
    Ok(axis_motion(&top, &bottom).angle)
}

/// The gait lab's default settings for a C3D trial: 6 Hz zero-lag Butterworth, Winter's
/// segments, the trial's own body mass, 20 N plate threshold, both legs.
pub fn default_settings() -> TrialSettings {
    TrialSettings {
        filter: FilterSettings { cutoff_hz: 6.0, start: PassStart::Reset },
        anthro: Anthropometry::winter(),
        mass_kg: None,
        fz_threshold: 20.0,
        sides: vec![Side::Left, Side::Right],
        joint_centres: JointCentres::Markers,
        moments: Moments::Sagittal,
    }
}

impl GaitMotion {
    /// Stride `stride` of the C3D file at `path` under [`default_settings`].
    pub fn from_file(path: &std::path::Path, stride: usize) -> Result<GaitMotion> {
        GaitMotion::from_trial(&C3d::read(path)?, &default_settings(), stride)
    }

    /// Stride number `stride` (0 the first whole one) of a trial with both legs on plates.
    pub fn from_trial(c3d: &C3d, settings: &TrialSettings, stride: usize) -> Result<GaitMotion> {
        let settings = TrialSettings { sides: vec![Side::Left, Side::Right], ..settings.clone() };
        let trial = c3d_inverse(c3d, &settings)?;
        let invalid = |reason: String| BiomechError::Invalid { what: c3d.path.clone(), reason };
        let [left, right] = [&trial.sides[0], &trial.sides[1]];
        let strikes = times(&right.events, EventKind::FootStrike);
        if strikes.len() < stride + 2 {
            return Err(invalid(format!(
                "stride {stride} asked for, but the right foot strikes {} times ({} whole strides)",
                strikes.len(),
                strikes.len().saturating_sub(1)
            )));
        }
        let (t0, t1) = (strikes[stride], strikes[stride + 1]);
        let period = t1 - t0;
        let time = &trial.time;
        let pelvis = pelvis_angle(c3d, &settings, trial.forward, time)?;
        let samples = 200;
        let mut joints = Vec::with_capacity(6);
        for side in [left, right] {
            let r = &side.result;
            let model_angle = |j: usize, i: usize| match j {
                0 => r.angle[0][i] + pelvis[i] + PI / 2.0,
                1 => -r.angle[1][i],
                _ => -r.angle[2][i] - PI / 2.0,
            };
            for j in 0..3 {
                let y: Vec<f64> = (0..time.len()).map(|i| model_angle(j, i)).collect();
                if y.iter().any(|v| !v.is_finite()) {
                    return Err(invalid(format!(
                        "the {} {} angle has gaps",
                        side.side.name(),
                        ["hip", "knee", "ankle"][j]
                    )));
                }
                let (y0, y1) = (interpolate(time, &y, t0), interpolate(time, &y, t1));
                let closed: Vec<f64> = (0..samples)
                    .map(|i| {
                        let s = i as f64 / samples as f64;
                        interpolate(time, &y, t0 + s * period) - s * (y1 - y0)
                    })
                    .collect();
                joints.push(Fourier::fit(period, &closed, HARMONICS));
            }
        }
        let (plate_time, plate_vertical): (Vec<f64>, Vec<f64>) = trial
            .analog_time
            .iter()
            .zip(&trial.total_vertical_n)
            .filter(|(t, _)| **t >= t0 && **t <= t1)
            .map(|(t, f)| (t - t0, *f))
            .unzip();
        let mut events = Vec::new();
        for side in [left, right] {
            for e in &side.events {
                if e.time > t0 && e.time < t1 {
                    events.push((format!("{} {}", side.side.name(), e.kind.label()), e.time - t0));
                }
            }
        }
        events.sort_by(|a, b| a.1.total_cmp(&b.1));
        let in_stride: Vec<usize> = (0..time.len()).filter(|&i| time[i] >= t0 && time[i] <= t1).collect();
        let moment_time = in_stride.iter().map(|&i| time[i] - t0).collect();
        let mut moments = Vec::new();
        for side in [left, right] {
            for j in 0..3 {
                moments.push(in_stride.iter().map(|&i| side.result.moment[j][i] * trial.mass_kg).collect());
            }
        }
        Ok(GaitMotion {
            t0,
            period,
            joints,
            mass_kg: trial.mass_kg,
            plate_time,
            plate_vertical,
            events,
            moment_time,
            moments,
        })
    }

    /// Joint angles, rates and accelerations (`q[2..8]` of the model) at time `t` from the
    /// stride's start (periodic).
    pub fn eval(&self, t: f64) -> ([f64; 6], [f64; 6], [f64; 6]) {
        let (mut q, mut v, mut a) = ([0.0; 6], [0.0; 6], [0.0; 6]);
        for (j, f) in self.joints.iter().enumerate() {
            [q[j], v[j], a[j]] = f.eval(t);
        }
        (q, v, a)
    }

    /// The plates' total vertical force at `t` from the stride's start, in body weights.
    pub fn plate_vertical_bw(&self, t: f64) -> f64 {
        interpolate(&self.plate_time, &self.plate_vertical, t) / (self.mass_kg * GRAVITY)
    }
}
