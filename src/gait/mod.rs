//! Gait analysis on any walker: the stride function, fixed points, stability.

mod basin;
mod bifurcation;
mod bifurcation_diagram;
mod continuation;
mod contour;
mod corrector;
mod eigen;
mod gaits;
mod names;
mod newton;
mod scaling;
mod stride;

pub use basin::{
    Attractor, Axis, BasinSpec, Cell, CellOutcome, MAX_PERIOD, basin, classify, gait_attractors,
};
pub use bifurcation::{Bifurcation, Kind as BifurcationKind, TestValues, test_values};
pub use bifurcation_diagram::{
    DiagramColumn, DiagramOptions, SAME_STATE, bifurcation_diagram, cycle_period, with_step,
};
pub use continuation::{
    Branch, BranchEnd, BranchPoint, Continuation, ContinuationOptions, Scale, continue_gaits,
};
pub use contour::{ContourCell, ContourGait, ContourMap, GridAxis, MAX_GRID_CELLS, contour};
pub use eigen::{MARGINAL, Mode, is_stable, modes, spectral_radius};
pub use gaits::{Gait, GaitSearch, collision_loss, find_gaits, gait_from_fixed_point};
pub use nalgebra::Complex;
pub use names::{ONLY_GAIT, gait_label, the_gait, the_gait_capitalised};
pub use newton::{FixedPoint, NewtonOptions, fixed_point};
pub use scaling::{PowerLaw, fit_power_law};
pub use stride::{Stride, StrideFailure, StrideMap};
