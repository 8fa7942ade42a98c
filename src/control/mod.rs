//! Powering and steering gaits: actuators, the energy each puts in per step, Kuo's push-off
//! laws, the linearised stride function with respect to the state and the control inputs,
//! discrete LQR on it, and footfall ("stepping stone") control.
//!
//! An actuator is a part ([`Actuator`]) that adds generalized forces to a walker through its
//! force input port ([`crate::walkers::ForceInput`]) and generalized impulses to its impact
//! map through its impulse port ([`crate::walkers::ImpulseInput`]), and [`Actuated`] is a
//! walker with its actuators, a walker again with every method of the one without them. The
//! compass gait is its plant driven by the actuators its parameters name ([`HipTorque`],
//! [`TorsoHold`], [`VirtualSlope`], [`VirtualGravity`], [`PushoffImpulse`]); the simplest
//! walker is its plant driven by [`PushoffImpulse`] and [`KickImpulse`]. Any state-feedback
//! law on the compass gait is a [`TorqueLaw`], and [`Torqued`] drives it with one. A walker
//! file's mechanism is driven the same way by the actuators its file names
//! (`walkers::FileDrive`): the torso's PD hold ([`TorsoPd`]), Asano's energy-constraint hip law
//! (`mech::HipControl`, an actuator here) and the push-off ([`PushoffImpulse`]). A control
//! input is any parameter, changed between steps.

mod actuated;
mod actuator;
mod energetics;
mod energy_constraint;
mod footfall;
mod hip_torque;
mod kick;
mod kuo;
mod linearise;
mod lqr;
mod pumping;
mod pushoff;
mod riccati;
mod stepper;
mod torque_law;
mod torso_hold;
mod torso_pd;
mod virtual_gravity;
mod virtual_slope;

pub use actuated::Actuated;
pub use actuator::Actuator;
pub use energetics::{StepEnergy, step_energy};
pub use footfall::{FootfallLaw, footfall_law, read_footholds};
pub use hip_torque::HipTorque;
pub use kick::KickImpulse;
pub use kuo::{
    kick_for_level_gait, kick_work, pushoff_for_level_gait, pushoff_for_level_gait_at_angle, pushoff_work,
    pushoff_work_at_angle,
};
pub use linearise::{Linearisation, linearise};
pub use linearise::{check_inputs, input_range, input_value, with_inputs};
pub use lqr::{LqrDesign, lqr_design};
pub use pumping::{PumpedGait, mcgeer_eq15, passive_slope_for_step, pumped_gait};
pub use pushoff::{PushoffImpulse, PushoffSize, pushoff_given_twice};
pub use riccati::{RiccatiSolution, solve_dare};
pub use stepper::{ControlledRun, ControlledStep, Controller, run_controlled, run_controlled_with_progress};
pub use torque_law::{TorqueLaw, Torqued};
pub use torso_hold::TorsoHold;
pub use torso_pd::TorsoPd;
pub use virtual_gravity::VirtualGravity;
pub use virtual_slope::VirtualSlope;
