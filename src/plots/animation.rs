//! The walker walking on its slope, to scale.

use super::animation3d::walker_animation_3d;
use super::timeline::Timeline;
use crate::viz::{Animation, Shape};
use crate::walkers::Walker;

/// Frames of a simulation, one per sample, in world coordinates; a walker with a 3-D pose is
/// drawn from the side and, beside it, from the front ([`walker_animation_3d`]).
pub fn walker_animation<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline<N>, fps: f64) -> Animation {
    let (s, c) = w.slope().sin_cos();
    let first = tl.feet.first().copied().unwrap_or([0.0, 0.0]);
    let last = tl.feet.last().copied().unwrap_or([0.0, 0.0]);
    let reach = 1.5;
    let ground =
        vec![(first[0] - reach * c, first[1] + reach * s), (last[0] + reach * c, last[1] - reach * s)];
    if let Some(walk) = &tl.walk3d {
        return walker_animation_3d(w, walk, ground, fps);
    }
    let mut anim = Animation::new(format!("{} walking", w.name()));
    anim.fps = fps;
    anim.time_unit = w.units().time.to_string();
    anim.ground = ground;
    let masses = w.mass_points(&[0.0; N]).len();
    for (t, step, foot, smp) in &tl.points {
        let (joints, links) = w.pose(&smp.state);
        let at = |i: usize| (foot[0] + joints[i].at[0], foot[1] + joints[i].at[1]);
        // each leg keeps its colour: the first half of the links is the stance leg, and the
        // legs swap roles at every heel strike
        let swapped = step % 2 == 1;
        let mut shapes: Vec<Shape> = links
            .iter()
            .enumerate()
            .map(|(k, (a, b))| Shape::Line {
                a: at(*a),
                b: at(*b),
                width: 3.0,
                color: if (k < links.len() / 2) != swapped { 0 } else { 1 },
            })
            .collect();
        let r_foot = w.foot_radius();
        for (a, b) in links.iter() {
            for (end, other) in [(*a, *b), (*b, *a)] {
                let name = joints[end].name;
                if name.contains("knee") {
                    shapes.push(Shape::Circle { c: at(end), r: 0.015, fill: false, color: 7 });
                }
                if r_foot > 0.0 && name.contains("foot") {
                    // an arc foot, drawn with its centre a radius up the leg from the foot
                    let (p, q) = (at(end), at(other));
                    let len = ((q.0 - p.0).powi(2) + (q.1 - p.1).powi(2)).sqrt().max(1e-12);
                    let c = (p.0 + r_foot * (q.0 - p.0) / len, p.1 + r_foot * (q.1 - p.1) / len);
                    let down = (p.1 - c.1).atan2(p.0 - c.0);
                    shapes.push(Shape::Arc {
                        c,
                        r: r_foot,
                        start: down - 0.7,
                        end: down + 0.7,
                        width: 3.0,
                        color: 2,
                    });
                }
            }
        }
        let pts = w.mass_points(&smp.state);
        let biggest = pts.iter().map(|p| p.0).fold(0.0, f64::max);
        for (m, p) in pts.iter().take(masses) {
            if *m > 0.0 {
                let r = 0.02 + 0.04 * (m / biggest).sqrt();
                shapes.push(Shape::Circle { c: (foot[0] + p[0], foot[1] + p[1]), r, fill: true, color: 3 });
            }
        }
        anim.push(*t, *step, shapes);
    }
    anim
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gait::find_gaits;
    use crate::hybrid::simulate;
    use crate::num::Options;
    use crate::plots::timeline;
    use crate::walkers::{MODELS, Params, SimplestWalker};

    /// The segments drawn in palette colour `color`.
    fn legs(shapes: &[Shape], color: usize) -> Vec<((f64, f64), (f64, f64))> {
        shapes
            .iter()
            .filter_map(|s| match s {
                Shape::Line { a, b, color: c, .. } if *c == color => Some((*a, *b)),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn each_leg_keeps_its_colour_through_heel_strike() {
        // issue 11, item 13: coloured by role, the colours swapped at every heel strike
        let w = SimplestWalker::new(Params::defaults("simplest", MODELS[1].specs)).unwrap();
        let options = Options::default();
        let gait = find_gaits(&w, options).gaits.pop().unwrap();
        let traj = simulate(&w, options, &gait.fixed_point.state, 3, w.step_time_limit(), Some(0.05));
        let anim = walker_animation(&w, &timeline(&w, &traj), 25.0);
        let mut strikes = 0;
        for pair in anim.frames.windows(2) {
            if pair[0].step == pair[1].step {
                continue;
            }
            strikes += 1;
            // the leg that lands keeps its place and its colour: its far end stays put
            for color in [0, 1] {
                let (before, after) = (legs(&pair[0].shapes, color), legs(&pair[1].shapes, color));
                let d = |p: (f64, f64), q: (f64, f64)| ((p.0 - q.0).powi(2) + (p.1 - q.1).powi(2)).sqrt();
                let moved = before
                    .iter()
                    .zip(&after)
                    .map(|((a0, b0), (a1, b1))| d(*a0, *a1).min(d(*a0, *b1)) + d(*b0, *b1).min(d(*b0, *a1)))
                    .fold(0.0, f64::max);
                assert!(
                    moved < 0.1,
                    "colour {color} jumps by {moved} at the heel strike into step {}",
                    pair[1].step
                );
            }
        }
        assert!(strikes >= 2);
    }
}
