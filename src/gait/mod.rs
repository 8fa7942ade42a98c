//! Gait analysis on any walker: the stride function, fixed points, stability.

mod ballistic;
mod ballistic_error;
mod ballistic_knee;
mod ballistic_shoot;
mod basin;
mod bifurcation;
mod bifurcation_diagram;
mod continuation;
mod contour;
mod contour_run;
mod contour_table;
mod corrector;
mod eigen;
mod first_passage;
mod fixed_stride;
mod fixed_stride_error;
mod fixed_stride_sweep;
mod gaits;
mod kd_tree;
mod markov;
mod names;
mod newton;
mod reachable;
mod resumable;
mod rough_stride;
mod scaling;
mod stability_map;
mod stride;
pub mod terrain;
mod terrain_error;

pub use ballistic::{
    ANGLE_TOLERANCE as BALLISTIC_TOLERANCE, BallisticCell, BallisticStep, ballistic_grid, linear_start_rates,
    natural_swing_time, solve as solve_ballistic, step_half_angle,
};
pub use ballistic_error::BallisticError;
pub use ballistic_knee::{
    KneedCell, KneedStep, check_kneed, kneed_energy, kneed_grid, kneed_leg_length, kneed_natural_swing_time,
    solve_kneed, swing_pendulum,
};
pub use ballistic_shoot::{Lowest, SWING_SAMPLES, Shot, end_and_jacobian, shoot};
pub use basin::{
    Attractor, Axis, BasinSpec, Cell, CellOutcome, MAX_PERIOD, basin, classify, farthest_start,
    gait_attractors, steps_to_settle,
};
pub use bifurcation::{Bifurcation, Kind as BifurcationKind, TestValues, test_values};
pub use bifurcation_diagram::{
    DiagramColumn, DiagramOptions, SAME_STATE, bifurcation_diagram, bifurcation_diagram_with_progress,
    cycle_period, diagram_part, with_step,
};
pub use continuation::{
    Branch, BranchEnd, BranchPoint, Continuation, ContinuationOptions, Scale, continue_gaits,
    continue_gaits_with_progress,
};
pub use contour::{
    ContourCell, ContourGait, ContourMap, GridAxis, MAX_GRID_CELLS, contour, contour_with_progress,
    parse_grid_axis,
};
pub use contour_run::{ContourJob, ContourOutcome, ContourRun, contour_job};
pub use contour_table::{ContourQuantity, axis_label, axis_name, contour_csv, contour_quantities};
pub use eigen::{MARGINAL, Mode, is_stable, modes, spectral_radius};
pub use first_passage::{Passage, PassageSpec, PassageStats, first_passage, histogram, walk};
pub use fixed_stride::{
    FixedStride, FixedStrideGait, FixedStrideSearch, find_fixed_stride_gaits, fixed_stride_point,
};
pub use fixed_stride_error::FixedStrideError;
pub use fixed_stride_sweep::{
    FixedStrideBranch, FixedStridePoint, FixedStrideSweep, FixedStrideSweepOptions, sweep_fixed_stride,
};
pub use gaits::{Gait, GaitSearch, collision_loss, find_gaits, gait_from_fixed_point};
pub use kd_tree::KdTree;
pub use markov::{
    ChainSpec, Metastable, NodeWalkers, Row, expected_steps, metastable, transition_row, transition_rows,
};
pub use nalgebra::Complex;
pub use names::{ONLY_GAIT, gait_label, the_gait, the_gait_capitalised};
pub use newton::{FixedPoint, NewtonOptions, fixed_point};
pub use reachable::{
    ReachableMesh, ReachableSpec, SAMPLE_WALK_STEPS, mesh_rows, reachable_mesh, reachable_states, thin,
};
pub use rough_stride::{RoughStride, SLOPE, check_tiltable, fall_cause};
pub use scaling::{PowerLaw, fit_power_law};
pub use stability_map::{StabilityCell, StabilityMap, stability_map};
pub use stride::{Stride, StrideFailure, StrideMap};
pub use terrain::{Nodes, Roughness, Terrain};
pub use terrain_error::TerrainError;
