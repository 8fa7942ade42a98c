//! The energy balance of one step: what gravity, the torques in swing and the impulses at the
//! transition put in, what the heel-strike collision and the impacts inside the step (the
//! knee strike) take out, and the cost of transport.

use crate::gait::{Stride, collision_loss};
use crate::walkers::Walker;
use serde::Serialize;

/// Energy flows over one step, in the walker's energy unit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepEnergy {
    /// Work of gravity: weight times the drop of the stance foot, `W d sin(slope)`.
    pub gravity_work: f64,
    /// Work of torques during the step: the walker's closed forms
    /// ([`Walker::swing_work`]) plus the integrated power of the actuators that have none
    /// ([`Stride::actuator_work`]).
    pub swing_work: f64,
    /// Work of impulses at the transition (push-off, kick).
    pub impulse_work: f64,
    /// Energy the heel-strike collision takes out.
    pub collision_loss: f64,
    /// Energy the impacts inside the step take out (a kneed walker's knee strike).
    pub switch_loss: f64,
    /// Change of the total energy from the start of this step to the start of the next, each
    /// measured from its own stance foot; zero at a fixed point.
    pub energy_change: f64,
    /// `gravity + swing + impulse - collision - switch - energy_change`: zero up to
    /// integration error (it is the step's `E_pre + switch - E_start - swing_work`).
    pub imbalance: f64,
    /// Step length along the ground.
    pub step_length: f64,
    /// Actuator work (swing and impulses) per weight and distance.
    pub actuator_cost_of_transport: f64,
    /// Impact losses (heel strike and inside the step) per weight and distance (all the
    /// energy in, at a fixed point).
    pub cost_of_transport: f64,
}

/// The energy balance of the step from `start` that produced `stride`.
pub fn step_energy<W: Walker<N>, const N: usize>(
    walker: &W,
    start: &[f64; N],
    stride: &Stride<N>,
) -> StepEnergy {
    let last_mode = walker.mode_names().len() - 1;
    let d = walker.step_length(&stride.pre);
    let weight = walker.weight();
    let gravity_work = weight * d * walker.slope().sin();
    let swing_work = walker.swing_work(start, &stride.pre) + stride.actuator_work.unwrap_or(0.0);
    let impulse_work = walker.impulse_work(&stride.pre);
    let collision = collision_loss(walker, last_mode, &stride.pre, &stride.next);
    let energy_change = walker.energy(0, &stride.next) - walker.energy(0, start);
    StepEnergy {
        gravity_work,
        swing_work,
        impulse_work,
        collision_loss: collision,
        switch_loss: stride.switch_loss,
        energy_change,
        imbalance: gravity_work + swing_work + impulse_work - collision - stride.switch_loss - energy_change,
        step_length: d,
        actuator_cost_of_transport: (swing_work + impulse_work) / (weight * d),
        cost_of_transport: (collision + stride.switch_loss) / (weight * d),
    }
}
