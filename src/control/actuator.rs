//! An actuator: a part that drives a walker through its input ports ([`ForceInput`] and
//! [`ImpulseInput`]), written once and generic over [`Real`] so that the stride function's
//! exact Jacobian carries it.
//!
//! An actuator adds generalized forces `u(x)` to `M q'' = r + u`, generalized impulses to the
//! momentum balance of the impact map ([`Actuator::add_impulses`]: a push-off before the
//! collision, a kick after it), or both. The work of its forces over a step enters the energy
//! balance in one of two ways: in closed form ([`Actuator::swing_work`], for a constant torque
//! or a potential force) or as the power `u . q'` that the step integrates
//! ([`Actuator::power`], the default); the work of its impulses is the walker's
//! ([`ImpulseInput::impulse_work_with`]). A tuple of actuators is an actuator: their forces
//! and impulses add, in order; so is an `Option` of one (`None` adds nothing).

use crate::error::Result;
use crate::real::{Real, c};
use crate::walkers::{ForceInput, ImpulseInput, Impulses};
use std::fmt::Debug;

/// A part that adds generalized forces to walker `W`.
pub trait Actuator<W: ForceInput<N> + ImpulseInput<N>, const N: usize>: Clone + Debug + Send + Sync {
    /// Add this actuator's generalized forces at `x` in `mode` to `u` (length
    /// [`ForceInput::coords`]).
    fn add_forces<D: Real>(&self, walker: &W, mode: usize, x: &[D; N], u: &mut [D]);
    /// The power `u . q'` at `x` that the step integrates, or `None` when the work has a
    /// closed form ([`Actuator::swing_work`]) or the walker takes no forces.
    fn power(&self, walker: &W, mode: usize, x: &[f64; N]) -> Option<f64> {
        let k = walker.coords();
        if k == 0 {
            return None;
        }
        let mut u = [0.0; N];
        self.add_forces(walker, mode, x, &mut u[..k]);
        Some((0..k).fold(0.0, |s, i| s + u[i] * x[k + i]))
    }
    /// The work over the step from `start` to `pre` of an actuator whose [`Actuator::power`]
    /// is `None`; 0 otherwise.
    fn swing_work(&self, _walker: &W, _start: &[f64; N], _pre: &[f64; N]) -> f64 {
        0.0
    }
    /// The same actuator for `walker` after one of its parameters changed (an actuator read
    /// from the walker's parameter set reads it again); by default itself.
    fn rebuild(&self, _walker: &W) -> Result<Self> {
        Ok(self.clone())
    }
    /// The slope \[rad\] this actuator acts like, for the walker's first gait guesses (a
    /// virtual slope acts like a real one); 0 by default.
    fn acts_like_slope(&self, _walker: &W) -> f64 {
        0.0
    }
    /// Add this actuator's generalized impulses at the impact from `x` in `mode` to `imp`
    /// (walker `W`'s [`ImpulseInput`]); none by default.
    fn add_impulses<D: Real>(&self, _walker: &W, _mode: usize, _x: &[D; N], _imp: &mut Impulses<D>) {}
    /// Whether this actuator gives impulses `[before, after]` the collision (fixed when it is
    /// built); `[false, false]` by default.
    fn acting(&self) -> [bool; 2] {
        [false, false]
    }
    /// About the work per step of its impulses `[before, after]` the collision, for the
    /// walker's first gait guesses; 0 by default.
    fn impulse_energy(&self, _walker: &W) -> [f64; 2] {
        [0.0, 0.0]
    }
    /// Columns this actuator adds to a simulation's samples (its torque, say), after the
    /// walker's own; none by default.
    fn sample_columns(&self, _walker: &W) -> Vec<String> {
        Vec::new()
    }
    /// The values of [`Actuator::sample_columns`] at `x` in `mode`.
    fn sample_values(&self, _walker: &W, _mode: usize, _x: &[f64; N]) -> Vec<f64> {
        Vec::new()
    }
}

/// `a + b`, where `None` (no power to integrate) is the identity.
pub(crate) fn add_power(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a + b),
        (a, None) => a,
        (None, b) => b,
    }
}

/// No actuator.
impl<W: ForceInput<N> + ImpulseInput<N>, const N: usize> Actuator<W, N> for () {
    fn add_forces<D: Real>(&self, _walker: &W, _mode: usize, _x: &[D; N], _u: &mut [D]) {}
    fn power(&self, _walker: &W, _mode: usize, _x: &[f64; N]) -> Option<f64> {
        None
    }
}

/// An actuator that may be absent (a walker file without the table that names it): `None`
/// adds nothing.
impl<W: ForceInput<N> + ImpulseInput<N>, A: Actuator<W, N>, const N: usize> Actuator<W, N> for Option<A> {
    fn add_forces<D: Real>(&self, walker: &W, mode: usize, x: &[D; N], u: &mut [D]) {
        if let Some(a) = self {
            a.add_forces(walker, mode, x, u);
        }
    }
    fn power(&self, walker: &W, mode: usize, x: &[f64; N]) -> Option<f64> {
        self.as_ref().and_then(|a| a.power(walker, mode, x))
    }
    fn swing_work(&self, walker: &W, start: &[f64; N], pre: &[f64; N]) -> f64 {
        self.as_ref().map_or(0.0, |a| a.swing_work(walker, start, pre))
    }
    fn rebuild(&self, walker: &W) -> Result<Self> {
        self.as_ref().map(|a| a.rebuild(walker)).transpose()
    }
    fn acts_like_slope(&self, walker: &W) -> f64 {
        self.as_ref().map_or(0.0, |a| a.acts_like_slope(walker))
    }
    fn add_impulses<D: Real>(&self, walker: &W, mode: usize, x: &[D; N], imp: &mut Impulses<D>) {
        if let Some(a) = self {
            a.add_impulses(walker, mode, x, imp);
        }
    }
    fn acting(&self) -> [bool; 2] {
        self.as_ref().map_or([false, false], |a| a.acting())
    }
    fn impulse_energy(&self, walker: &W) -> [f64; 2] {
        self.as_ref().map_or([0.0, 0.0], |a| a.impulse_energy(walker))
    }
    fn sample_columns(&self, walker: &W) -> Vec<String> {
        self.as_ref().map_or_else(Vec::new, |a| a.sample_columns(walker))
    }
    fn sample_values(&self, walker: &W, mode: usize, x: &[f64; N]) -> Vec<f64> {
        self.as_ref().map_or_else(Vec::new, |a| a.sample_values(walker, mode, x))
    }
}

macro_rules! tuple_actuator {
    ($($a:ident $i:tt),+) => {
        /// Several actuators: forces, impulses and closed-form works add in order, powers add.
        impl<W: ForceInput<N> + ImpulseInput<N>, const N: usize, $($a: Actuator<W, N>),+> Actuator<W, N> for ($($a,)+) {
            fn add_forces<D: Real>(&self, walker: &W, mode: usize, x: &[D; N], u: &mut [D]) {
                $(self.$i.add_forces(walker, mode, x, u);)+
            }
            fn power(&self, walker: &W, mode: usize, x: &[f64; N]) -> Option<f64> {
                let p = None;
                $(let p = add_power(p, self.$i.power(walker, mode, x));)+
                p
            }
            fn swing_work(&self, walker: &W, start: &[f64; N], pre: &[f64; N]) -> f64 {
                let w = 0.0;
                $(let w = w + self.$i.swing_work(walker, start, pre);)+
                w
            }
            fn rebuild(&self, walker: &W) -> Result<Self> {
                Ok(($(self.$i.rebuild(walker)?,)+))
            }
            fn acts_like_slope(&self, walker: &W) -> f64 {
                let s = 0.0;
                $(let s = s + self.$i.acts_like_slope(walker);)+
                s
            }
            fn add_impulses<D: Real>(&self, walker: &W, mode: usize, x: &[D; N], imp: &mut Impulses<D>) {
                $(self.$i.add_impulses(walker, mode, x, imp);)+
            }
            fn acting(&self) -> [bool; 2] {
                let a = [false, false];
                $(let b = self.$i.acting(); let a = [a[0] || b[0], a[1] || b[1]];)+
                a
            }
            fn impulse_energy(&self, walker: &W) -> [f64; 2] {
                let e = [0.0, 0.0];
                $(let f = self.$i.impulse_energy(walker); let e = [e[0] + f[0], e[1] + f[1]];)+
                e
            }
            fn sample_columns(&self, walker: &W) -> Vec<String> {
                let mut c = Vec::new();
                $(c.extend(self.$i.sample_columns(walker));)+
                c
            }
            fn sample_values(&self, walker: &W, mode: usize, x: &[f64; N]) -> Vec<f64> {
                let mut v = Vec::new();
                $(v.extend(self.$i.sample_values(walker, mode, x));)+
                v
            }
        }
    };
}

tuple_actuator!(A 0);
tuple_actuator!(A 0, B 1);
tuple_actuator!(A 0, B 1, C 2);
tuple_actuator!(A 0, B 1, C 2, E 3);
tuple_actuator!(A 0, B 1, C 2, E 3, F 4);
tuple_actuator!(A 0, B 1, C 2, E 3, F 4, G 5);

/// The zero of a scalar type, for force buffers.
#[inline(always)]
pub(crate) fn zeros<D: Real, const N: usize>() -> [D; N] {
    [c::<D>(0.0); N]
}
