//! Planar multibody mechanics of walkers: a tree of rigid links rooted at the stance foot.
//!
//! A [`Model`] is fixed once built; a state is plain data (the walker's coordinates and rates,
//! `[D; N]`); the algorithms are free functions of `(model, state)` generic over [`Real`](crate::real::Real) so
//! that the same code runs on `f64` and on dual numbers for exact Jacobians.
//!
//! # Notation
//! | symbol | meaning |
//! | --- | --- |
//! | `th_k` | angle of link `k` from the vertical, of its axis pointing from its lower end (foot side) to its upper end (hip side), positive leaning forward |
//! | `u_k = (sin th_k, cos th_k)` | unit vector along link `k`, upward |
//! | `p_k = (cos th_k, -sin th_k)` | unit vector across link `k`, forward |
//! | `t = (cos g, -sin g)`, `n = (sin g, cos g)` | slope tangent (downhill) and normal, slope `g` |
//! | `C` | centre of the stance foot's arc (the foot point for point feet) |
//!
//! Every point fixed to the mechanism is `C(th_root) + sum_k (a_k u_k + b_k p_k)`, a [`Point`]
//! with one `(a_k, b_k)` pair per link. The stance arc rolls without slip, so
//! `C = R (th_root - g) t + R n` and its contact point lies on the slope line through the origin.
//! Then `d/dt (a u + b p) = (a p - b u) th'` and `d2/dt2 = (a p - b u) th'' - (a u + b p) th'^2`.
//! With the walker's coordinates `q` each link angle is one coordinate (links locked together,
//! like a stance leg with its knee locked, share one), so the body Jacobians, the mass matrix
//! and the bias follow from sums over bodies: `M = sum m J^T J + sum I e e^T`.

#![allow(non_snake_case)]
// the kernels index small fixed arrays by link, body and coordinate, as the equations do
#![allow(clippy::needless_range_loop)]

mod dynamics;
mod hip_control;
mod impact;
mod kinematics;
mod linalg;
mod model;
pub mod multibody;
mod pairs;
mod pushoff;
mod trig;

pub use dynamics::{
    Dynamics, Motion, accelerations, accelerations_with, energy, ground_force, joint_torque_residual,
    kinetic_energy, mass_matrix, motion, motion_with, potential_energy,
};
pub use hip_control::{HipControl, HipTorque, com_position, com_velocity};
pub use impact::{ImpactResult, heel_strike, heel_strike_pushed, knee_strike};
pub use kinematics::{
    LinkFrames, frames, frames_of, point_position, point_velocity, relative_position, slope_axes,
};
pub use linalg::{solve_spd, solve_spd_upper};
pub use model::{
    Body, Knees, LeggedSpec, Link, MAX_BODIES, MAX_COORDS, MAX_LINKS, Model, Phase, Point, Segment,
    TorsoControl, TorsoSpec,
};
pub use pairs::{LinkPairs, PairTerm};
pub use pushoff::{Pushoff, push_work, push_work_terms};
pub use trig::{sin_cos, sin_cos_f64};
