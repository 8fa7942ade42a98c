//! Pictures of walkers and their gaits, built from simulations and gait analyses and drawn by
//! [`crate::viz`]: angles against time, phase portraits, the hip's path, ground reaction
//! forces, multipliers against the unit circle, the walker walking, and the human models walking.

mod analysis;
mod animation;
mod animation3d;
mod contour;
mod design;
mod eigen;
mod gait_report;
mod human_animation;
mod human_poses;
mod human_scene;
mod stability;
mod state_figures;
mod terrain;
mod timeline;
mod timeline3d;
mod trajectory;
mod walk3d_figures;

pub use analysis::{basin_map, continuation_figure, diagram_figure, multiplier_figure};
pub use animation::walker_animation;
pub use animation3d::walker_animation_3d;
pub use contour::{CONTOUR_BANDS, contour_figures, contour_map};
pub use design::{pareto_figure, search_figure};
pub use eigen::eigenvalue_figure;
pub use gait_report::{SideBand, cycle_panel, side_colour};
pub use human_animation::{nine_segment_animation, seven_link_animation};
pub use human_poses::{load_arrow, nine_segment_figure, seven_link_figure};
pub use human_scene::{
    AppliedForce, BodyFigure, MEASURED, SIMULATED, SceneFrame, Style, arrow, body_animation,
};
pub use stability::{STABLE_BANDS, stability_figure};
pub use state_figures::{diagram_figures, drawn_states, param_label, sweep_figures};
pub use terrain::{metastable_map, mfpt_figure, survival_figure};
pub use timeline::{Timeline, timeline};
pub use timeline3d::{Timeline3d, axle, hip_centre, joint_at, mirror, to_world, yaw_roll};
pub use trajectory::{angles_figure, grf_figure, hip_path_figure, phase_figure};
pub use walk3d_figures::{hip_sway_figure, yaw_roll_figure};
