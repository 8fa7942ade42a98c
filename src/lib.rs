//! Ambler: the dynamics of walking.
//!
//! Layers, each using only those above it in this list: [`num`] (integrators, events, roots),
//! [`real`] (the scalar the physics is written in), [`mech`] (planar multibody mechanics),
//! [`hybrid`] (modes, guards, resets, simulation), [`walkers`] (the catalogue), [`gait`]
//! (stride function, fixed points, stability), [`control`] (powered gaits, energetics,
//! step-to-step control), [`design`] (searching walker parameters for robust gaits), [`biomech`] (the gait lab: human walking data, inverse dynamics),
//! [`human`] (whole-body models of human walking on the multibody core),
//! with [`io`] (files written whole or not at all) and [`export`] (walkers for other tools)
//! beside them; the `ambler` command is a thin
//! layer over these.

pub mod biomech;
pub mod control;
pub mod design;
pub mod error;
pub mod export;
pub mod gait;
pub mod human;
pub mod hybrid;
pub mod io;
pub mod mech;
pub mod num;
pub mod plots;
pub mod progress;
pub mod real;
pub mod vision;
pub mod viz;
pub mod walkers;

pub use error::{AmblerError, Result};
