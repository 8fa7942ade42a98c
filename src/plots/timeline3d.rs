//! A 3-D walker's simulation laid out in the world: each sample's stick figure in the slope
//! frame with the stance foot where it stands, and the reflection of the walker's states
//! undone, so that the feet alternate sides as a real walk's do.
//!
//! A 3-D walker's state describes every step as if the swing leg were on the right (`+z`):
//! its heel-strike map reflects the state in the sagittal plane (McGeer 1991, Sec. 3). In the
//! world the legs alternate, so step `k`'s figure is its pose mirrored, `z -> (-1)^k z`, put at
//! the stance foot `F_k`; the next stance foot is where the swing foot lands,
//! `F_{k+1} = F_k + M_k s_k` with `s_k` the swing foot of the pose just before heel strike and
//! `M_k = diag(1, 1, (-1)^k)`.

use crate::hybrid::{Sample, Trajectory};
use crate::walkers::{Joint, Walker};

/// A 3-D walk in the world's slope frame (`x` down the fall line, `y` along the normal, `z`
/// to the right of the first step's walking direction), lengths in the walker's unit.
pub struct Timeline3d {
    /// `(time since the start, step, joints of the pose in the world)`, one per sample.
    pub points: Vec<(f64, usize, Vec<Joint<3>>)>,
    /// The links between the joints (indices into each point's joints).
    pub links: &'static [(usize, usize)],
    /// Global times of the heel strikes.
    pub strikes: Vec<f64>,
    /// Each step's stance foot in the world (one more than the completed steps).
    pub feet: Vec<[f64; 3]>,
}

/// `+1` on even steps, `-1` on odd ones: the sign that turns a step's description into the
/// world.
pub fn mirror(step: usize) -> f64 {
    if step % 2 == 0 { 1.0 } else { -1.0 }
}

/// A point `p` of step `step`'s pose in the world, for the stance foot at `foot`.
pub fn to_world(step: usize, foot: [f64; 3], p: [f64; 3]) -> [f64; 3] {
    [foot[0] + p[0], foot[1] + p[1], foot[2] + mirror(step) * p[2]]
}

/// The walk in the world from a trajectory and its 2-D layout's points and heel-strike
/// times, or `None` for a walker without a 3-D pose.
pub(super) fn world_walk<const N: usize, W: Walker<N>>(
    w: &W,
    traj: &Trajectory<N>,
    points: &[(f64, usize, [f64; 2], Sample<N>)],
    strikes: &[f64],
) -> Option<Timeline3d> {
    let (_, links) = w.pose_3d(&points.first().map_or([0.0; N], |p| p.3.state))?;
    let mut feet = vec![[0.0; 3]];
    for (k, r) in traj.steps.iter().enumerate() {
        let (joints, _) = w.pose_3d(&r.pre_impact)?;
        let last = *feet.last().expect("non-empty");
        feet.push(to_world(k, last, joint_at(&joints, "swing foot")?));
    }
    let mut world = Vec::with_capacity(points.len());
    for (t, step, _, smp) in points {
        let foot = feet[(*step).min(feet.len() - 1)];
        let (joints, _) = w.pose_3d(&smp.state)?;
        let at =
            joints.into_iter().map(|j| Joint { name: j.name, at: to_world(*step, foot, j.at) }).collect();
        world.push((*t, *step, at));
    }
    Some(Timeline3d { points: world, links, strikes: strikes.to_vec(), feet })
}

/// The world position of the named joint in a point's joints.
pub fn joint_at(joints: &[Joint<3>], name: &str) -> Option<[f64; 3]> {
    joints.iter().find(|j| j.name == name).map(|j| j.at)
}

/// The hip axle from the left hip to the right one, from a step's joints in the world (a
/// [`Timeline3d`] point's, mirror undone): the first step's stance leg is the left one, so the
/// axle runs from the stance hip to the swing hip on even steps and back on odd ones.
pub fn axle(step: usize, joints: &[Joint<3>]) -> Option<[f64; 3]> {
    let (a, b) = (joint_at(joints, "stance hip")?, joint_at(joints, "swing hip")?);
    let m = mirror(step);
    Some(std::array::from_fn(|k| m * (b[k] - a[k])))
}

/// The pelvis's yaw and roll \[rad\] from its axle `a` (left to right hip): yaw
/// `atan2(a_x, a_z)` about the slope normal, positive turning the right hip forward, and roll
/// `-asin(a_y / |a|)` about the walking direction, positive dropping the right hip; with the
/// stance leg's axes `R_y(psi) R_x(phi) R_z(-theta)` the axle is `(cos phi sin psi, -sin phi,
/// cos phi cos psi)`, so on a step described unmirrored these are the state's `psi` and `phi`.
pub fn yaw_roll(a: [f64; 3]) -> Option<(f64, f64)> {
    let len = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    (len > 0.0).then(|| (a[0].atan2(a[2]), -(a[1] / len).asin()))
}

/// The middle of the hip axle (where a hip mass sits) in the world.
pub fn hip_centre(joints: &[Joint<3>]) -> Option<[f64; 3]> {
    let (a, b) = (joint_at(joints, "stance hip")?, joint_at(joints, "swing hip")?);
    Some(std::array::from_fn(|k| 0.5 * (a[k] + b[k])))
}
