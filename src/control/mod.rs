//! Powering and steering gaits: the energy each actuator puts in per step, Kuo's push-off
//! laws, the linearised stride function with respect to the state and the control inputs, discrete
//! LQR on it, and footfall ("stepping stone") control.
//!
//! The actuators themselves are walker parameters (the simplest walker's `pushoff` and
//! `kick` and leg-length `pump`, the compass gait's `hip_torque`, `virtual_slope` and `virtual_gravity`), or any
//! state-feedback law on the compass gait through [`TorqueLaw`]; a control input is any
//! parameter, changed between steps.

mod energetics;
mod footfall;
mod kuo;
mod linearise;
mod lqr;
mod pumping;
mod riccati;
mod stepper;
mod torque_law;

pub use energetics::{StepEnergy, step_energy};
pub use footfall::{FootfallLaw, footfall_law, read_footholds};
pub use kuo::{
    kick_for_level_gait, kick_work, pushoff_for_level_gait, pushoff_for_level_gait_at_angle, pushoff_work,
    pushoff_work_at_angle,
};
pub use linearise::{Linearisation, linearise};
pub use linearise::{check_inputs, input_range, input_value, with_inputs};
pub use lqr::{LqrDesign, lqr_design};
pub use pumping::{PumpedGait, mcgeer_eq15, passive_slope_for_step, pumped_gait};
pub use riccati::{RiccatiSolution, solve_dare};
pub use stepper::{ControlledRun, ControlledStep, Controller, run_controlled, run_controlled_with_progress};
pub use torque_law::{TorqueLaw, Torqued};
