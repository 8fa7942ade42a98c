//! A walker with actuators: `Actuated { base, law }` is the walker `base` driven by the
//! actuator (or tuple of actuators) `law` through its input port, and is a walker again, with
//! every method of `base`: guards, resets, validity checks, impact columns, seeds and names
//! are the base's; the field adds the actuators' forces, the impact map their impulses (the
//! base's [`ImpulseInput`], which also checks the impact and reports its columns with them);
//! the energy balance adds their work (closed forms to [`Walker::swing_work`], integrated
//! power to [`HybridModel::actuator_power`], impulses to [`Walker::impulse_work`]). Each method of [`HybridModel`] and [`Walker`] is
//! forwarded here by name; `tests/actuated_forwarding.rs` reads both trait definitions and
//! fails if one is missing, so that a method added to a trait with a default cannot silently
//! fall back to the default on a driven walker.

use super::actuator::{Actuator, add_power, zeros};
use crate::error::Result;
use crate::hybrid::{Guard, HybridModel};
use crate::real::Real;
use crate::walkers::{
    ForceInput, ImpulseInput, Impulses, Joint, MAX_IMPULSES, Params, SeedHint, Units, Walker,
};
use nalgebra::Complex;

/// The walker `base` driven by the actuators `law`.
#[derive(Clone, Debug)]
pub struct Actuated<W, A> {
    pub base: W,
    pub law: A,
}

/// A driven walker reads as its base: its fields and its own methods (the compass gait's `g`,
/// `l` and `impact_margins`). The walker's trait methods are `Actuated`'s own (below).
impl<W, A> std::ops::Deref for Actuated<W, A> {
    type Target = W;
    fn deref(&self) -> &W {
        &self.base
    }
}

impl<W: ForceInput<N> + ImpulseInput<N>, A: Actuator<W, N>, const N: usize> ForceInput<N> for Actuated<W, A> {
    fn coords(&self) -> usize {
        self.base.coords()
    }
    /// The actuators' forces, then `extra`, added to the base's input.
    fn field_with_forces<D: Real>(&self, mode: usize, x: &[D; N], extra: &[D]) -> [D; N] {
        let k = self.base.coords();
        let mut u = self.forces(mode, x);
        for (ui, e) in u.iter_mut().zip(extra) {
            *ui += *e;
        }
        self.base.field_with_forces(mode, x, &u[..k])
    }
    fn hip_coords(&self) -> Option<(usize, usize)> {
        self.base.hip_coords()
    }
    fn torso_coords(&self) -> Option<(usize, usize)> {
        self.base.torso_coords()
    }
    /// The base's guard with the actuators' forces and `extra`'s.
    fn guard_with_forces<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        extra: impl Fn() -> [D; N],
    ) -> D {
        self.base.guard_with_forces(mode, guard, x, || {
            let mut u = self.forces(mode, x);
            for (ui, e) in u.iter_mut().zip(extra()) {
                *ui += e;
            }
            u
        })
    }
    /// The base's samples with the actuators' forces added to `extra`.
    fn sample_values_with_forces(&self, mode: usize, x: &[f64; N], extra: &[f64]) -> Vec<f64> {
        let mut u = self.forces(mode, x);
        for (ui, e) in u.iter_mut().zip(extra) {
            *ui += *e;
        }
        self.base.sample_values_with_forces(mode, x, &u[..self.base.coords()])
    }
    /// The base's seeds for the drive `extra` and the actuators'.
    fn gait_seeds_driven(&self, extra: &SeedHint) -> Vec<[f64; N]> {
        let [before, after] = self.law.impulse_energy(&self.base);
        let acting = self.law.acting();
        self.base.gait_seeds_driven(&SeedHint {
            slope: extra.slope + self.law.acts_like_slope(&self.base),
            work_before: extra.work_before + before,
            work_after: extra.work_after + after,
            acting: [extra.acting[0] || acting[0], extra.acting[1] || acting[1]],
        })
    }
}

impl<W, A> Actuated<W, A> {
    /// The actuators' generalized forces at `x` in `mode` (the first [`ForceInput::coords`]
    /// entries; the rest zero).
    pub fn forces<D: Real, const N: usize>(&self, mode: usize, x: &[D; N]) -> [D; N]
    where
        W: ForceInput<N> + ImpulseInput<N>,
        A: Actuator<W, N>,
    {
        let mut u: [D; N] = zeros();
        self.law.add_forces(&self.base, mode, x, &mut u[..self.base.coords()]);
        u
    }

    /// The actuators' impulses at the impact from `x` in `mode`, plus `extra`.
    pub fn impulses<D: Real, const N: usize>(
        &self,
        mode: usize,
        x: &[D; N],
        extra: &Impulses<D>,
    ) -> Impulses<D>
    where
        W: ForceInput<N> + ImpulseInput<N>,
        A: Actuator<W, N>,
    {
        let mut imp = Impulses::none();
        imp.acting = self.law.acting();
        self.law.add_impulses(&self.base, mode, x, &mut imp);
        imp.plus(extra)
    }
}

/// The base's impact with the actuators' impulses added to `imp`.
impl<W, A, const N: usize> ImpulseInput<N> for Actuated<W, A>
where
    W: ForceInput<N> + ImpulseInput<N>,
    A: Actuator<W, N>,
{
    fn reset_with_impulses<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        imp: &Impulses<D>,
    ) -> [D; N] {
        self.base.reset_with_impulses(mode, guard, x, &self.impulses(mode, x, imp))
    }
    fn hip_impulse<D: Real>(&self, x: &[D; N], angle: f64) -> [D; MAX_IMPULSES] {
        self.base.hip_impulse(x, angle)
    }
    fn hip_impulse_work<D: Real>(&self, x: &[D; N], angle: f64) -> (D, D) {
        self.base.hip_impulse_work(x, angle)
    }
    fn kick_impulse(&self) -> Option<[f64; MAX_IMPULSES]> {
        self.base.kick_impulse()
    }
    fn push_energy(&self, impulse: f64) -> f64 {
        self.base.push_energy(impulse)
    }
    fn kick_energy(&self, impulse: f64) -> f64 {
        self.base.kick_energy(impulse)
    }
    fn impulse_work_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> f64 {
        self.base.impulse_work_with(pre, &self.impulses(0, pre, imp))
    }
    fn impact_columns_with(&self, acting: [bool; 2]) -> Vec<String> {
        let own = self.law.acting();
        self.base.impact_columns_with([acting[0] || own[0], acting[1] || own[1]])
    }
    fn impact_values_with(&self, mode: usize, pre: &[f64; N], imp: &Impulses<f64>) -> Vec<f64> {
        self.base.impact_values_with(mode, pre, &self.impulses(mode, pre, imp))
    }
    fn impact_admissible_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> Option<bool> {
        self.base.impact_admissible_with(pre, &self.impulses(0, pre, imp))
    }
    fn guard_enabled_with(
        &self,
        mode: usize,
        guard: usize,
        x: &[f64; N],
        extra: impl Fn() -> Impulses<f64>,
    ) -> bool {
        self.base.guard_enabled_with(mode, guard, x, || self.impulses(mode, x, &extra()))
    }
}

impl<W, A, const N: usize> HybridModel<N> for Actuated<W, A>
where
    W: ForceInput<N> + ImpulseInput<N>,
    A: Actuator<W, N>,
{
    fn mode_names(&self) -> &'static [&'static str] {
        self.base.mode_names()
    }
    fn field<D: Real>(&self, mode: usize, x: &[D; N]) -> [D; N] {
        self.field_with_forces(mode, x, &[])
    }
    fn guards(&self, mode: usize) -> &'static [Guard] {
        self.base.guards(mode)
    }
    /// The base's guard, with the actuators' forces for a guard that depends on them.
    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> D {
        self.base.guard_with_forces(mode, guard, x, || self.forces(mode, x))
    }
    fn guard_same_as(&self, mode: usize, guard: usize) -> Option<usize> {
        self.base.guard_same_as(mode, guard)
    }
    /// The base's, with the actuators' impulses for a guard that depends on them.
    fn guard_enabled(&self, mode: usize, guard: usize, x: &[f64; N]) -> bool {
        self.base.guard_enabled_with(mode, guard, x, || self.impulses(mode, x, &Impulses::none()))
    }
    /// Every mode is integrated: the actuators' forces change the flow, so a closed form of
    /// the base's (a ballistic flight) does not hold for the driven walker.
    fn closed_flow<D: Real>(&self, _mode: usize, _x: &[D; N], _t: f64) -> Option<[D; N]> {
        None
    }
    /// None, as [`HybridModel::closed_flow`] is.
    fn guard_time(&self, _mode: usize, _guard: usize, _x: &[f64; N]) -> Option<f64> {
        None
    }
    /// The base's impact map with the actuators' impulses.
    fn reset<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> [D; N] {
        self.reset_with_impulses(mode, guard, x, &Impulses::none())
    }
    fn energy(&self, mode: usize, x: &[f64; N]) -> f64 {
        self.base.energy(mode, x)
    }
    /// The base's own integrated power plus the actuators'.
    fn actuator_power(&self, mode: usize, x: &[f64; N]) -> Option<f64> {
        add_power(self.base.actuator_power(mode, x), self.law.power(&self.base, mode, x))
    }
}

impl<W: ForceInput<N> + ImpulseInput<N>, A: Actuator<W, N>, const N: usize> Walker<N> for Actuated<W, A> {
    fn name(&self) -> &'static str {
        self.base.name()
    }
    /// The base with the parameter changed, and the actuators rebuilt for it.
    fn with_param(&self, name: &str, value: f64) -> Result<Self> {
        let base = self.base.with_param(name, value)?;
        let law = self.law.rebuild(&base)?;
        Ok(Actuated { base, law })
    }
    fn params(&self) -> &Params {
        self.base.params()
    }
    fn units(&self) -> Units {
        self.base.units()
    }
    fn state_names(&self) -> [&'static str; N] {
        self.base.state_names()
    }
    fn state_units(&self) -> [&'static str; N] {
        self.base.state_units()
    }
    fn rate_of(&self, i: usize) -> Option<usize> {
        self.base.rate_of(i)
    }
    fn sign_convention(&self) -> &'static str {
        self.base.sign_convention()
    }
    fn slope(&self) -> f64 {
        self.base.slope()
    }
    fn weight(&self) -> f64 {
        self.base.weight()
    }
    fn step_length(&self, pre: &[f64; N]) -> f64 {
        self.base.step_length(pre)
    }
    /// The base's seeds, as if on the slope the actuators act like.
    fn gait_seeds(&self) -> Vec<[f64; N]> {
        self.gait_seeds_driven(&SeedHint::default())
    }
    fn step_time_limit(&self) -> f64 {
        self.base.step_time_limit()
    }
    fn mass_points<D: Real>(&self, x: &[D; N]) -> Vec<(f64, [D; 2])> {
        self.base.mass_points(x)
    }
    fn gravity(&self) -> f64 {
        self.base.gravity()
    }
    fn pose(&self, x: &[f64; N]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        self.base.pose(x)
    }
    fn pose_3d(&self, x: &[f64; N]) -> Option<crate::walkers::Pose3> {
        self.base.pose_3d(x)
    }
    fn report_slope_sweep(&self) -> bool {
        self.base.report_slope_sweep()
    }
    /// The work of the actuators' impulses (and the base's own).
    fn impulse_work(&self, pre: &[f64; N]) -> f64 {
        self.impulse_work_with(pre, &Impulses::none())
    }
    /// The base's closed-form work plus the actuators'.
    fn swing_work(&self, start: &[f64; N], pre: &[f64; N]) -> f64 {
        self.base.swing_work(start, pre) + self.law.swing_work(&self.base, start, pre)
    }
    fn section(&self) -> &'static str {
        self.base.section()
    }
    fn conservative(&self) -> bool {
        self.base.conservative()
    }
    fn foot_radius(&self) -> f64 {
        self.base.foot_radius()
    }
    fn complete_on_section(&self, x: &mut [f64; N], given: &[bool; N]) {
        self.base.complete_on_section(x, given)
    }
    fn turn_ground(&self, x: &[f64; N], by: f64) -> [f64; N] {
        self.base.turn_ground(x, by)
    }
    /// The base's columns, then the actuators'.
    fn sample_columns(&self) -> Vec<String> {
        let mut c = self.base.sample_columns();
        c.extend(self.law.sample_columns(&self.base));
        c
    }
    /// The base's samples with the actuators' forces, then the actuators' own.
    fn sample_values(&self, mode: usize, x: &[f64; N]) -> Vec<f64> {
        let mut v = self.sample_values_with_forces(mode, x, &[]);
        v.extend(self.law.sample_values(&self.base, mode, x));
        v
    }
    /// The base's impact columns with the actuators' impulses.
    fn impact_columns(&self) -> Vec<String> {
        self.impact_columns_with([false, false])
    }
    fn impact_values(&self, mode: usize, pre: &[f64; N]) -> Vec<f64> {
        self.impact_values_with(mode, pre, &Impulses::none())
    }
    /// The base's checks of the impact (push-off and heel strike), with the actuators' impulses.
    fn impact_admissible(&self, pre: &[f64; N]) -> Option<bool> {
        self.impact_admissible_with(pre, &Impulses::none())
    }
    fn eigen_names(&self, modes: &[(Complex<f64>, &[Complex<f64>])]) -> Vec<String> {
        self.base.eigen_names(modes)
    }
    fn gait_names(&self, count: usize) -> Vec<String> {
        self.base.gait_names(count)
    }
}
