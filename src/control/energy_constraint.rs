//! Asano's energy-constraint hip torque (`mech::HipControl`, whose module doc gives the law,
//! its bound and its work) as an actuator on a walker file's mechanism: the torque `u` at the
//! hip, `u[stance] += u`, `u[swing] -= u` on the walker's hip coordinates
//! ([`ForceInput::hip_coords`]); its work `zeta (x_g(pre) - x_g(start))` in closed form; it
//! acts like the slope `gamma_v` for the first gait guesses; the torque and whether the bound
//! held it are sampled along a simulation. A walker file's `[hip_control]` names it.

use super::actuator::Actuator;
use crate::mech::HipControl;
use crate::real::Real;
use crate::walkers::{ForceInput, MechPlant};

impl<const N: usize> Actuator<MechPlant<N>, N> for HipControl {
    fn add_forces<D: Real>(&self, walker: &MechPlant<N>, mode: usize, x: &[D; N], u: &mut [D]) {
        if let Some((st, sw)) = walker.hip_coords() {
            let t = self.torque_at(&walker.model, mode, x).torque;
            u[st] += t;
            u[sw] -= t;
        }
    }
    fn power(&self, _walker: &MechPlant<N>, _mode: usize, _x: &[f64; N]) -> Option<f64> {
        None
    }
    /// `zeta (x_g(pre) - x_g(start))`: exact while the torque is within its bound (a step
    /// that reached the bound shows the shortfall in the energy balance's imbalance).
    fn swing_work(&self, walker: &MechPlant<N>, start: &[f64; N], pre: &[f64; N]) -> f64 {
        self.work(&walker.model, start, pre)
    }
    fn acts_like_slope(&self, _walker: &MechPlant<N>) -> f64 {
        self.virtual_slope
    }
    fn sample_columns(&self, walker: &MechPlant<N>) -> Vec<String> {
        vec![format!("hip_torque [{}]", walker.torque_unit()), "hip_torque_saturated [1]".into()]
    }
    fn sample_values(&self, walker: &MechPlant<N>, mode: usize, x: &[f64; N]) -> Vec<f64> {
        let u = self.torque_at(&walker.model, mode, x);
        vec![u.torque, if u.saturated { 1.0 } else { 0.0 }]
    }
}
