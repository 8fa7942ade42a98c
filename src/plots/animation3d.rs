//! A 3-D walker walking: a side view (down the slope and up, in the world with gravity down)
//! and beside it a front view (lateral and along the slope's normal, looking down the
//! slope), both from the same world walk ([`Timeline3d`]), so that the hips' sway and the
//! feet alternating from side to side show.

use super::timeline3d::{Timeline3d, hip_centre};
use crate::viz::{Animation, Panel, Shape};
use crate::walkers::{Joint, Walker, slope_to_world};

/// Width of the front view in px.
const FRONT_WIDTH: u32 = 300;
/// Most segments of the hip's trailing path in each view.
const TRAIL_SEGMENTS: usize = 24;

/// A projection of the world slope frame onto a view's plane.
type Project = fn(f64, [f64; 3]) -> (f64, f64);

/// The side view: the slope frame's `(x, y)` in the world (x forward, y up).
fn side(slope: f64, p: [f64; 3]) -> (f64, f64) {
    let q = slope_to_world(slope, [p[0], p[1]]);
    (q[0], q[1])
}

/// The front view, looking down the slope: lateral `z` to the right, the normal `y` up.
fn front(_slope: f64, p: [f64; 3]) -> (f64, f64) {
    (p[2], p[1])
}

/// Legs in the colour of the leg (each keeps its colour through heel strike: the first half
/// of the links is the stance leg, and the legs swap roles at every step), the hip mass, and
/// the hip's path over the last two steps.
fn view_shapes(
    tl: &Timeline3d,
    frame: usize,
    slope: f64,
    project: Project,
    trail: &[(f64, f64)],
) -> Vec<Shape> {
    let (_, step, joints) = &tl.points[frame];
    let at = |j: &Joint<3>| project(slope, j.at);
    let swapped = step % 2 == 1;
    let half = tl.links.len() / 2;
    let mut shapes: Vec<Shape> =
        trail.windows(2).map(|p| Shape::Line { a: p[0], b: p[1], width: 1.5, color: 8 }).collect();
    shapes.extend(tl.links.iter().enumerate().map(|(k, (a, b))| Shape::Line {
        a: at(&joints[*a]),
        b: at(&joints[*b]),
        width: 3.0,
        color: if (k < half) != swapped { 0 } else { 1 },
    }));
    if let Some(h) = hip_centre(joints) {
        shapes.push(Shape::Circle { c: project(slope, h), r: 0.05, fill: true, color: 3 });
    }
    shapes
}

/// The hip's positions over the frames from `from` to `to`, at most [`TRAIL_SEGMENTS`] of
/// them evenly spaced, the last the current one.
fn trail(tl: &Timeline3d, from: usize, to: usize, slope: f64, project: Project) -> Vec<(f64, f64)> {
    let every = (to - from).div_ceil(TRAIL_SEGMENTS).max(1);
    let mut idx: Vec<usize> = (from..=to).rev().step_by(every).collect();
    idx.reverse();
    idx.iter().filter_map(|&i| hip_centre(&tl.points[i].2)).map(|h| project(slope, h)).collect()
}

/// Frames of a 3-D walk, one per sample: the side view in the world with the ground at the
/// slope, the front view beside it with the slope's surface as its ground.
pub fn walker_animation_3d<const N: usize, W: Walker<N>>(
    w: &W,
    tl: &Timeline3d,
    ground: Vec<(f64, f64)>,
    fps: f64,
) -> Animation {
    let mut anim = Animation::new(format!("{} walking", w.name()));
    anim.fps = fps;
    anim.time_unit = w.units().time.to_string();
    anim.ground = ground;
    let (lo, hi) = tl
        .points
        .iter()
        .flat_map(|p| p.2.iter().map(|j| j.at[2]))
        .fold((0.0_f64, 0.0_f64), |(l, h), z| (l.min(z), h.max(z)));
    anim.panels.push(Panel {
        title: "front view, looking down the slope".into(),
        width: FRONT_WIDTH,
        ground: vec![(lo - 1.0, 0.0), (hi + 1.0, 0.0)],
        view: None,
    });
    let slope = w.slope();
    // the first frame of each step, to know where the last two steps began
    let mut first = Vec::new();
    for (i, (_, step, _)) in tl.points.iter().enumerate() {
        while first.len() <= *step {
            first.push(i);
        }
    }
    for (i, (t, step, _)) in tl.points.iter().enumerate() {
        let from = first[step.saturating_sub(1)];
        let main = view_shapes(tl, i, slope, side, &trail(tl, from, i, slope, side));
        let beside = view_shapes(tl, i, slope, front, &trail(tl, from, i, slope, front));
        anim.push_with_panels(*t, *step, main, vec![beside]);
    }
    anim
}
