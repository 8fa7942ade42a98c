//! Figures of a 3-D walk in world terms (the reflection of each step's description undone):
//! the hip's lateral sway against the distance walked (McGeer 1991, Fig. 5, upper right
//! panel, in leg lengths) and the pelvis's yaw and roll against time.

use super::timeline3d::{Timeline3d, axle, hip_centre, yaw_roll};
use crate::viz::Figure;
use crate::walkers::Walker;

/// The hip's lateral sway (the middle of the axle, `z`) against its distance down the slope
/// (`x`), with the feet's lateral positions at the distance where each stands.
pub fn hip_sway_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline3d) -> Figure {
    let u = w.units().length;
    let sway = tl.points.iter().filter_map(|(_, _, j)| hip_centre(j)).map(|h| (h[0], h[2])).collect();
    Figure::new(
        format!("{}: lateral sway of the hip over {} steps", w.name(), tl.strikes.len()),
        format!("distance down the slope [{u}]"),
        format!("lateral position, to the right [{u}]"),
    )
    .line("hip", sway, 0)
    .markers("feet", tl.feet.iter().map(|f| (f[0], f[2])).collect(), 7)
}

/// The pelvis's yaw and roll against time, from its axle in the world (left to right hip).
pub fn yaw_roll_figure<const N: usize, W: Walker<N>>(w: &W, tl: &Timeline3d) -> Figure {
    let (mut yaw, mut roll) = (Vec::new(), Vec::new());
    for (t, step, joints) in &tl.points {
        if let Some((y, r)) = axle(*step, joints).and_then(yaw_roll) {
            yaw.push((*t, y));
            roll.push((*t, r));
        }
    }
    let mut fig = Figure::new(
        format!("{}: yaw and roll of the hips over {} steps", w.name(), tl.strikes.len()),
        format!("time [{}]", w.units().time),
        "angle [rad]",
    )
    .line("yaw (right hip forward)", yaw, 0)
    .line("roll (right hip down)", roll, 1);
    for (k, t) in tl.strikes.iter().enumerate() {
        fig = fig.vline(*t, if k == 0 { "heel strike" } else { "" });
    }
    fig
}
