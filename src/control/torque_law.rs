//! A general torque-law hook: any state feedback `u(x)` on the compass gait, written once and
//! generic over [`Real`] so that the stride function's Jacobian stays exact (dual numbers
//! differentiate the law with the dynamics).
//!
//! `u = (u_st, u_sw)` are generalized forces on the absolute leg angles: a hip torque `tau`
//! swinging the swing leg forward is `(tau, -tau)`, an ankle torque `tau_a` pushing the stance
//! leg forward is `(tau_a, 0)` (the compass gait's module doc).

use crate::error::Result;
use crate::hybrid::{Guard, HybridModel};
use crate::real::Real;
use crate::walkers::{CompassGait, Joint, Params, Units, Walker};

/// A state-feedback law for the compass gait.
pub trait TorqueLaw: Clone + Send + Sync {
    /// Generalized forces `(u_st, u_sw)` at state `x` of `walker`.
    fn forces<D: Real>(&self, walker: &CompassGait, x: &[D; 4]) -> [D; 2];
}

/// A compass gait driven by a torque law on top of its own actuation parameters.
#[derive(Clone, Debug)]
pub struct Torqued<L> {
    pub base: CompassGait,
    pub law: L,
}

impl<L: TorqueLaw> HybridModel<4> for Torqued<L> {
    fn mode_names(&self) -> &'static [&'static str] {
        self.base.mode_names()
    }
    fn field<D: Real>(&self, _mode: usize, x: &[D; 4]) -> [D; 4] {
        self.base.field_with(x, self.law.forces(&self.base, x))
    }
    fn guards(&self, mode: usize) -> &'static [Guard] {
        self.base.guards(mode)
    }
    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; 4]) -> D {
        self.base.guard(mode, guard, x)
    }
    fn guard_enabled(&self, mode: usize, guard: usize, x: &[f64; 4]) -> bool {
        self.base.guard_enabled(mode, guard, x)
    }
    fn reset<D: Real>(&self, mode: usize, guard: usize, x: &[D; 4]) -> [D; 4] {
        self.base.reset(mode, guard, x)
    }
    fn energy(&self, mode: usize, x: &[f64; 4]) -> f64 {
        self.base.energy(mode, x)
    }
    /// `u_st w_st + u_sw w_sw`: the law's generalized forces times the leg rates (the base's
    /// own actuators have closed forms, [`Walker::swing_work`]).
    fn actuator_power(&self, _mode: usize, x: &[f64; 4]) -> Option<f64> {
        let u = self.law.forces(&self.base, x);
        Some(u[0] * x[2] + u[1] * x[3])
    }
}

impl<L: TorqueLaw + std::fmt::Debug> Walker<4> for Torqued<L> {
    fn name(&self) -> &'static str {
        self.base.name()
    }
    fn with_param(&self, name: &str, value: f64) -> Result<Self> {
        Ok(Torqued { base: self.base.with_param(name, value)?, law: self.law.clone() })
    }
    fn params(&self) -> &Params {
        self.base.params()
    }
    fn units(&self) -> Units {
        self.base.units()
    }
    fn sign_convention(&self) -> &'static str {
        self.base.sign_convention()
    }
    fn state_names(&self) -> [&'static str; 4] {
        self.base.state_names()
    }
    fn state_units(&self) -> [&'static str; 4] {
        self.base.state_units()
    }
    fn slope(&self) -> f64 {
        self.base.slope()
    }
    fn weight(&self) -> f64 {
        self.base.weight()
    }
    fn step_length(&self, pre: &[f64; 4]) -> f64 {
        self.base.step_length(pre)
    }
    fn gait_seeds(&self) -> Vec<[f64; 4]> {
        self.base.gait_seeds()
    }
    fn step_time_limit(&self) -> f64 {
        self.base.step_time_limit()
    }
    fn mass_points<D: Real>(&self, x: &[D; 4]) -> Vec<(f64, [D; 2])> {
        self.base.mass_points(x)
    }
    fn gravity(&self) -> f64 {
        self.base.gravity()
    }
    fn pose(&self, x: &[f64; 4]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        self.base.pose(x)
    }
    fn impulse_work(&self, pre: &[f64; 4]) -> f64 {
        self.base.impulse_work(pre)
    }
    fn swing_work(&self, start: &[f64; 4], pre: &[f64; 4]) -> f64 {
        self.base.swing_work(start, pre)
    }
}
