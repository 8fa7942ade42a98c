//! A simulation laid out in world time and space: each sample with its time since the start
//! and the world position of its step's stance foot.

use super::timeline3d::{Timeline3d, world_walk};
use crate::hybrid::{Sample, Trajectory};
use crate::walkers::Walker;

/// Samples in walking order with global time and stance-foot origin.
pub struct Timeline<const N: usize> {
    /// `(time since the start, step, stance foot in the world, sample)`.
    pub points: Vec<(f64, usize, [f64; 2], Sample<N>)>,
    /// Global times of the heel strikes.
    pub strikes: Vec<f64>,
    /// Global times and names of the impacts inside the steps (a kneed walker's knee strike).
    pub switches: Vec<(f64, &'static str)>,
    /// World positions of each step's stance foot (one more than the completed steps).
    pub feet: Vec<[f64; 2]>,
    /// The walk in three dimensions, for a walker with a 3-D pose ([`Walker::pose_3d`]).
    pub walk3d: Option<Timeline3d>,
}

/// Lay out a trajectory's samples: the contact point moves `step_length` down the slope at
/// each heel strike.
pub fn timeline<const N: usize, W: Walker<N>>(w: &W, traj: &Trajectory<N>) -> Timeline<N> {
    let (s, c) = w.slope().sin_cos();
    let mut feet = vec![[0.0, 0.0]];
    let mut starts = vec![0.0];
    let mut switches = Vec::new();
    for r in &traj.steps {
        let t0 = *starts.last().expect("non-empty");
        switches.extend(r.events.iter().filter(|e| e.energy_lost > 0.0).map(|e| (t0 + e.time, e.name)));
        let d = w.step_length(&r.pre_impact);
        let last = *feet.last().expect("non-empty");
        feet.push([last[0] + d * c, last[1] - d * s]);
        starts.push(starts.last().expect("non-empty") + r.duration);
    }
    let points = traj
        .samples
        .iter()
        .map(|(step, smp)| {
            let k = (*step).min(feet.len() - 1);
            (starts[k] + smp.time, *step, feet[k], smp.clone())
        })
        .collect::<Vec<_>>();
    let strikes = starts[1..].to_vec();
    let walk3d = world_walk(w, traj, &points, &strikes);
    Timeline { points, strikes, switches, feet, walk3d }
}
