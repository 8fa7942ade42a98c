//! The actuators a walker file names, built from its tables at its parameter values: the
//! torso's PD hold (`[torso]`: `kp`, `kd`, `angle`; `control::TorsoPd`), the hip torque law
//! (`[hip_control]`; `mech::HipControl`) and the push-off (`[pushoff]`: `impulse`, `angle`;
//! `control::PushoffImpulse`), in that order (their forces add in it). A parameter change
//! rebuilds them from the file.

use super::MechPlant;
use crate::control::{Actuator, PushoffImpulse, PushoffSize, TorsoPd};
use crate::error::Result;
use crate::mech::HipControl;
use crate::real::Real;
use crate::walkers::input::Impulses;

/// A walker file's actuators (each `None` without its table).
pub type FileParts = (Option<TorsoPd>, Option<HipControl>, Option<PushoffImpulse>);

/// The actuators of a walker file, rebuilt from the file when a parameter changes.
#[derive(Clone, Debug)]
pub struct FileDrive {
    pub parts: FileParts,
}

impl FileDrive {
    /// The actuators that `plant`'s file names, at its parameter values.
    pub fn of<const N: usize>(plant: &MechPlant<N>) -> Self {
        let m = &plant.model;
        let torso = m.torso.map(|t| TorsoPd { kp: t.kp, kd: t.kd, angle: t.angle });
        let pushoff =
            plant.pushoff.map(|p| PushoffImpulse { size: PushoffSize::Impulse(p.impulse), angle: p.angle });
        FileDrive { parts: (torso, m.hip_control, pushoff) }
    }

    /// The torso's PD hold.
    pub fn torso(&self) -> Option<TorsoPd> {
        self.parts.0
    }

    /// The hip torque law.
    pub fn hip_control(&self) -> Option<HipControl> {
        self.parts.1
    }

    /// The push-off.
    pub fn pushoff(&self) -> Option<PushoffImpulse> {
        self.parts.2
    }
}

impl<const N: usize> Actuator<MechPlant<N>, N> for FileDrive {
    fn add_forces<D: Real>(&self, w: &MechPlant<N>, mode: usize, x: &[D; N], u: &mut [D]) {
        self.parts.add_forces(w, mode, x, u)
    }
    fn power(&self, w: &MechPlant<N>, mode: usize, x: &[f64; N]) -> Option<f64> {
        self.parts.power(w, mode, x)
    }
    fn swing_work(&self, w: &MechPlant<N>, start: &[f64; N], pre: &[f64; N]) -> f64 {
        self.parts.swing_work(w, start, pre)
    }
    /// From the file again, at the walker's new parameter values.
    fn rebuild(&self, w: &MechPlant<N>) -> Result<Self> {
        Ok(Self::of(w))
    }
    fn acts_like_slope(&self, w: &MechPlant<N>) -> f64 {
        self.parts.acts_like_slope(w)
    }
    fn add_impulses<D: Real>(&self, w: &MechPlant<N>, mode: usize, x: &[D; N], imp: &mut Impulses<D>) {
        self.parts.add_impulses(w, mode, x, imp)
    }
    fn acting(&self) -> [bool; 2] {
        <FileParts as Actuator<MechPlant<N>, N>>::acting(&self.parts)
    }
    fn impulse_energy(&self, w: &MechPlant<N>) -> [f64; 2] {
        self.parts.impulse_energy(w)
    }
    fn sample_columns(&self, w: &MechPlant<N>) -> Vec<String> {
        self.parts.sample_columns(w)
    }
    fn sample_values(&self, w: &MechPlant<N>, mode: usize, x: &[f64; N]) -> Vec<f64> {
        self.parts.sample_values(w, mode, x)
    }
}
