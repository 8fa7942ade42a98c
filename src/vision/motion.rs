//! A simulated gait as the points a camera would see: the walker's stick-figure joints in the
//! world (x forward, y up, the first stance contact at the origin) per sample, named by the
//! physical leg: the near leg (the one nearer the camera) is the stance leg of even steps and
//! the swing leg of odd ones, so `stance knee` becomes `near knee` or `far knee` by step.

use super::error::{Result, VisionError};
use super::markerset::{Leg, Placement};
use crate::gait::find_gaits;
use crate::hybrid::{Outcome, Trajectory, simulate};
use crate::num::Options;
use crate::plots::timeline;
use crate::walkers::Walker;

/// The named points of a walker through time.
#[derive(Clone, Debug)]
pub struct Motion {
    /// Physical point names: `hip`, `near knee`, `far foot`, ...
    pub names: Vec<String>,
    /// Sample times since the first sample.
    pub times: Vec<f64>,
    /// Step of each sample.
    pub steps: Vec<usize>,
    /// World positions `[x, y]` of every named point, per sample.
    pub points: Vec<Vec<[f64; 2]>>,
    /// Times of the impacts (knee strikes, heel strikes), where rates jump.
    pub impacts: Vec<f64>,
    /// Times of the heel strikes.
    pub strikes: Vec<f64>,
    /// The stick figure's links, as pairs of point indices.
    pub links: Vec<(usize, usize)>,
}

/// The physical name of a pose joint in step `step`.
fn physical(name: &str, step: usize) -> String {
    let (stance, swing) = if step % 2 == 0 { ("near", "far") } else { ("far", "near") };
    if let Some(rest) = name.strip_prefix("stance ") {
        format!("{stance} {rest}")
    } else if let Some(rest) = name.strip_prefix("swing ") {
        format!("{swing} {rest}")
    } else {
        name.to_string()
    }
}

impl Motion {
    /// The points of `w` along a trajectory recorded with samples.
    pub fn new<const N: usize, W: Walker<N>>(w: &W, traj: &Trajectory<N>) -> Motion {
        let tl = timeline(w, traj);
        let mut names: Vec<String> = Vec::new();
        let mut times = Vec::new();
        let mut steps = Vec::new();
        let mut points = Vec::new();
        let mut links = Vec::new();
        for (t, step, foot, smp) in &tl.points {
            let (joints, pairs) = w.pose(&smp.state);
            let mut row = vec![[f64::NAN; 2]; names.len()];
            for j in &joints {
                let n = physical(j.name, *step);
                let p = [foot[0] + j.at[0], foot[1] + j.at[1]];
                match names.iter().position(|k| *k == n) {
                    Some(i) => row[i] = p,
                    None => {
                        names.push(n);
                        row.push(p);
                    }
                }
            }
            if links.is_empty() {
                let at = |j: usize| names.iter().position(|k| *k == physical(joints[j].name, *step));
                links = pairs
                    .iter()
                    .filter_map(|&(a, b)| Some((at(a)?, at(b)?)))
                    .filter(|(a, b)| a != b)
                    .collect();
            }
            times.push(*t);
            steps.push(*step);
            points.push(row);
        }
        let width = names.len();
        for r in &mut points {
            r.resize(width, [f64::NAN; 2]);
        }
        let mut impacts = Vec::new();
        let mut start = 0.0;
        for r in &traj.steps {
            impacts.extend(r.events.iter().map(|e| start + e.time));
            start += r.duration;
            impacts.push(start);
        }
        impacts.sort_by(f64::total_cmp);
        impacts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        Motion { names, times, steps, points, impacts, strikes: tl.strikes, links }
    }

    /// `steps` steps of the walker's stable gait (or its first), sampled every `sample_dt`.
    pub fn of_gait<const N: usize, W: Walker<N>>(
        w: &W,
        options: Options,
        steps: usize,
        sample_dt: f64,
    ) -> Result<Motion> {
        let search = find_gaits(w, options);
        let Some(gait) = search.gaits.iter().find(|g| g.stable).or(search.gaits.first()) else {
            return Err(VisionError::Invalid {
                what: w.name().into(),
                reason: format!(
                    "no gait found to walk{}",
                    search.failures.first().map(|f| format!(" ({f})")).unwrap_or_default()
                ),
            });
        };
        let traj = simulate(w, options, &gait.fixed_point.state, steps, w.step_time_limit(), Some(sample_dt));
        if !matches!(traj.outcome, Outcome::Completed { .. }) {
            return Err(VisionError::Invalid {
                what: w.name().into(),
                reason: format!("the gait did not walk: {}", traj.outcome),
            });
        }
        Ok(Motion::new(w, &traj))
    }

    /// Duration covered by the samples.
    pub fn duration(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// Index of a point, by physical name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Where `place` is on this walker: indices of its two points and the fraction between.
    pub fn resolve(&self, marker: &str, place: &Placement) -> Result<(usize, usize, f64)> {
        let full = |p: &str| match place.leg {
            Some(Leg::Near) => format!("near {p}"),
            Some(Leg::Far) => format!("far {p}"),
            None => p.to_string(),
        };
        let find = |p: &str| {
            let n = full(p);
            self.index(&n).or_else(|| self.index(p)).ok_or_else(|| VisionError::Invalid {
                what: format!("marker '{marker}'"),
                reason: format!("the walker has no point '{n}'; its points are: {}", self.names.join(", ")),
            })
        };
        let a = find(&place.point)?;
        let b = match &place.toward {
            Some(t) => find(t)?,
            None => a,
        };
        Ok((a, b, place.at))
    }

    /// The world positions of all points at time `t` (linear between the samples of one step;
    /// at a heel strike, the later step). `None` outside the samples.
    pub fn at(&self, t: f64) -> Option<Vec<[f64; 2]>> {
        let n = self.times.len();
        if n == 0 || !(self.times[0]..=self.times[n - 1]).contains(&t) {
            return None;
        }
        let k = self.times.partition_point(|&s| s <= t);
        if k >= n {
            return Some(self.points[n - 1].clone());
        }
        let k = k.max(1);
        let (i, j) = (k - 1, k);
        let span = self.times[j] - self.times[i];
        if self.steps[i] != self.steps[j] || span <= 0.0 {
            return Some(self.points[j].clone());
        }
        let s = (t - self.times[i]) / span;
        Some(
            self.points[i]
                .iter()
                .zip(&self.points[j])
                .map(|(p, q)| [p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])])
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::physical;

    #[test]
    fn the_near_leg_stands_in_even_steps() {
        assert_eq!(physical("stance knee", 0), "near knee");
        assert_eq!(physical("swing foot", 0), "far foot");
        assert_eq!(physical("stance knee", 3), "far knee");
        assert_eq!(physical("hip", 3), "hip");
    }
}
