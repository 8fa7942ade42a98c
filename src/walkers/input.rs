//! A walker's input ports, the way a Drake plant takes an actuation input: generalized forces
//! added to its equations of motion ([`ForceInput`]) and generalized impulses added to the
//! momentum balance of its impact map ([`ImpulseInput`]). Actuators (`crate::control::Actuator`)
//! write into them; `crate::control::Actuated` joins a walker and its actuators into a walker
//! again.

use super::walker::Walker;
use crate::real::{Real, c};

/// A walker whose state is `(q, q')` and whose equations of motion `M(q) q'' = r(q, q')` take
/// generalized forces `u` on `q`: `M q'' = r + u`.
pub trait ForceInput<const N: usize>: Walker<N> {
    /// Number of generalized coordinates `q`, the length of `u`; the state's rates `q'` follow
    /// the coordinates, `x = (q, q')`. 0 for a walker that takes no forces.
    fn coords(&self) -> usize {
        N / 2
    }
    /// The vector field `x' = f(x, u)` in `mode`, with `u` of length [`ForceInput::coords`].
    fn field_with_forces<D: Real>(&self, mode: usize, x: &[D; N], u: &[D]) -> [D; N];
    /// Start-of-step guesses for Newton's method for the walker driven as `drive` says (a
    /// slope steeper by `drive.slope`, impulses doing about `drive.work_before` and
    /// `drive.work_after` per step); by default the walker's own seeds.
    fn gait_seeds_driven(&self, _drive: &SeedHint) -> Vec<[f64; N]> {
        self.gait_seeds()
    }
    /// The coordinates on either side of the hip, `(stance, swing)`: a torque `tau` at the hip
    /// that swings the swing leg forward is `u[stance] += tau`, `u[swing] -= tau`, and works
    /// through the change of `q[stance] - q[swing]`. `None` for a walker without a hip
    /// coordinate pair.
    fn hip_coords(&self) -> Option<(usize, usize)> {
        None
    }
    /// The torso's coordinate (its angle from the vertical, positive leaning forward) and the
    /// stance leg's, which takes its reaction at the hip: a torque `tau` on the torso is
    /// `u[torso] += tau`, `u[stance] -= tau`. `None` for a walker whose torso (if any) is not a
    /// coordinate.
    fn torso_coords(&self) -> Option<(usize, usize)> {
        None
    }
    /// Guard `guard` in `mode` at `x` with the applied forces that `forces` gives (a buffer of
    /// `N` entries, the first [`ForceInput::coords`] used), for a walker whose checks depend on
    /// them (a ground force, a joint's locking torque); `forces` is called only by such a
    /// guard. By default the walker's own guard.
    fn guard_with_forces<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        _forces: impl Fn() -> [D; N],
    ) -> D {
        self.guard(mode, guard, x)
    }
    /// [`Walker::sample_values`] with the applied forces `u` (length [`ForceInput::coords`]).
    fn sample_values_with_forces(&self, mode: usize, x: &[f64; N], _u: &[f64]) -> Vec<f64> {
        self.sample_values(mode, x)
    }
}

/// What a walker's actuators do, for its first gait guesses
/// ([`ForceInput::gait_seeds_driven`]); all zero for a passive walker.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeedHint {
    /// The slope \[rad\] the force actuators act like (a virtual slope acts like a real one).
    pub slope: f64,
    /// About the work per step of the impulses before the collision (a push-off).
    pub work_before: f64,
    /// About the work per step of the impulses after the collision (a kick).
    pub work_after: f64,
    /// Whether an actuator acts before / after the collision (`[before, after]`).
    pub acting: [bool; 2],
}

/// Most generalized impulses an impact takes at each of its two stages.
pub const MAX_IMPULSES: usize = 4;

/// Generalized impulses at an impact: `before` the collision, on the walker's free coordinates
/// (the mechanism with both feet off the ground, as [`ImpulseInput::hip_impulse`] gives them),
/// and `after` it, on the new stance phase's coordinates. Generic over [`Real`] so that the
/// impact map's exact Jacobian carries them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impulses<D> {
    pub before: [D; MAX_IMPULSES],
    pub after: [D; MAX_IMPULSES],
    /// Whether an actuator acts `[before, after]` the collision: set when the actuators are
    /// built, not from the impulses' values, so that a walker's impact columns do not change
    /// from one step to the next.
    pub acting: [bool; 2],
}

impl<D: Real> Impulses<D> {
    /// No impulse.
    pub fn none() -> Self {
        Impulses { before: [c(0.0); MAX_IMPULSES], after: [c(0.0); MAX_IMPULSES], acting: [false; 2] }
    }
    /// `self + other`.
    pub fn plus(&self, other: &Impulses<D>) -> Self {
        Impulses {
            before: std::array::from_fn(|i| self.before[i] + other.before[i]),
            after: std::array::from_fn(|i| self.after[i] + other.after[i]),
            acting: [self.acting[0] || other.acting[0], self.acting[1] || other.acting[1]],
        }
    }
    /// Whether an actuator acts before the collision (a push-off).
    pub fn pushes(&self) -> bool {
        self.acting[0]
    }
}

/// A walker whose impact map takes generalized impulses: `before` the collision on its free
/// coordinates (`M_f v' = M_f v- + Pi`, then the plastic collision from `v'`), `after` it on
/// the new stance phase's coordinates (`M w+ = M w' + H`). The impact's validity checks, its
/// columns and the work of the impulses are the walker's, with the impulses given; the
/// walker's own [`Walker`] methods are these with no impulse.
pub trait ImpulseInput<const N: usize>: Walker<N> {
    /// The impact map of `guard` in `mode` with the impulses `imp` in its momentum balances.
    fn reset_with_impulses<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        imp: &Impulses<D>,
    ) -> [D; N];
    /// The generalized impulse on the free coordinates of a unit impulse on the hip, at
    /// `angle` \[rad\] from the trailing leg's axis (foot to hip), positive turned forward, just
    /// before heel strike from `x`: the push-off's direction (McGeer 1991, Sec. 4 and Fig. 14).
    fn hip_impulse<D: Real>(&self, x: &[D; N], angle: f64) -> [D; MAX_IMPULSES];
    /// `(A, B)` of the work `A P^2 + B P` that the impulse `P hip_impulse(x, angle)` does on
    /// the free mechanism: `A = pi^T M_f^-1 pi / 2`, `B = pi^T v-`.
    fn hip_impulse_work<D: Real>(&self, x: &[D; N], angle: f64) -> (D, D);
    /// The generalized impulse on the new stance phase's coordinates of a unit impulse on the
    /// hip across the new stance leg, forward, just after the collision (a kick); `None` when
    /// the walker takes no impulse after the collision.
    fn kick_impulse(&self) -> Option<[f64; MAX_IMPULSES]> {
        None
    }
    /// About the kinetic energy a push-off of `impulse` adds, for the first gait guesses.
    fn push_energy(&self, impulse: f64) -> f64;
    /// About the kinetic energy a kick of `impulse` adds, for the first gait guesses.
    fn kick_energy(&self, _impulse: f64) -> f64 {
        0.0
    }
    /// Work done by the impulses `imp` at the heel strike from `pre` ([`Walker::impulse_work`]).
    fn impulse_work_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> f64;
    /// [`Walker::impact_columns`] with impulses acting as `acting` says (`[before, after]`).
    fn impact_columns_with(&self, acting: [bool; 2]) -> Vec<String>;
    /// [`Walker::impact_values`] with the impulses `imp`.
    fn impact_values_with(&self, mode: usize, pre: &[f64; N], imp: &Impulses<f64>) -> Vec<f64>;
    /// [`Walker::impact_admissible`] with the impulses `imp`.
    fn impact_admissible_with(&self, pre: &[f64; N], imp: &Impulses<f64>) -> Option<bool>;
    /// [`crate::hybrid::HybridModel::guard_enabled`] with the impulses that `impulses` gives at the impact
    /// from `x`, for a walker whose guard depends on them (the trailing foot must leave the
    /// ground after the push-off); `impulses` is called only by such a guard. By default the
    /// walker's own.
    fn guard_enabled_with(
        &self,
        mode: usize,
        guard: usize,
        x: &[f64; N],
        _impulses: impl Fn() -> Impulses<f64>,
    ) -> bool {
        self.guard_enabled(mode, guard, x)
    }
}
