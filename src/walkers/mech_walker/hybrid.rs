//! The walker's hybrid system: its phases, its guards (each named and directed, with the kind
//! of check it is) and their enabling conditions, and the resets at knee strike and heel
//! strike. The ground-force and knee-lock checks take the actuators' forces, and heel strike
//! the push-off's impulse, through the ports (`ports.rs`).

use super::MechPlant;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::mech;
use crate::num::Direction;
use crate::real::{Real, c};
use crate::walkers::input::ForceInput;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    HeelStrike,
    NoLiftOff,
    EarlyFootStrike,
    KneeStrike,
    HipFall,
    NormalForce,
    Friction,
    KneeLock,
}

const fn g(name: &'static str, direction: Direction, effect: GuardEffect) -> Guard {
    Guard { name, direction, effect }
}

const HEEL: Guard = g("heel strike", Direction::Falling, GuardEffect::EndStep);
const NO_LIFT: Guard =
    g("trailing foot would not leave the ground at heel strike", Direction::Falling, GuardEffect::Fall);
const EARLY: Guard =
    g("swing foot struck the ground before its knee locked", Direction::Falling, GuardEffect::Fall);
const KNEE: Guard = g("knee strike", Direction::Falling, GuardEffect::Switch { to: 1 });
const HIP: Guard = g("hip hit the ground", Direction::Falling, GuardEffect::Fall);
const NORMAL: Guard =
    g("stance foot lifted off (normal force reached zero)", Direction::Falling, GuardEffect::Fall);
const FRICTION: Guard =
    g("stance foot slipped (friction needed reached the coefficient)", Direction::Falling, GuardEffect::Fall);
const LOCK: Guard =
    g("stance knee buckled (locking torque reached zero)", Direction::Falling, GuardEffect::Fall);

const STRAIGHT_GUARDS: &[Guard] = &[HEEL, NO_LIFT, HIP, NORMAL, FRICTION];
const STRAIGHT_KINDS: &[Kind] =
    &[Kind::HeelStrike, Kind::NoLiftOff, Kind::HipFall, Kind::NormalForce, Kind::Friction];
const FREE_GUARDS: &[Guard] = &[KNEE, EARLY, HIP, NORMAL, FRICTION, LOCK];
const FREE_KINDS: &[Kind] = &[
    Kind::KneeStrike,
    Kind::EarlyFootStrike,
    Kind::HipFall,
    Kind::NormalForce,
    Kind::Friction,
    Kind::KneeLock,
];
const LOCKED_GUARDS: &[Guard] = &[HEEL, NO_LIFT, HIP, NORMAL, FRICTION, LOCK];
const LOCKED_KINDS: &[Kind] =
    &[Kind::HeelStrike, Kind::NoLiftOff, Kind::HipFall, Kind::NormalForce, Kind::Friction, Kind::KneeLock];

const PHASES_STRAIGHT: &[&str] = &["stance"];
const PHASES_KNEED: &[&str] = &["knee free", "knee locked"];

impl<const N: usize> MechPlant<N> {
    fn kinds(&self, mode: usize) -> &'static [Kind] {
        match (self.model.knees.is_some(), mode) {
            (false, _) => STRAIGHT_KINDS,
            (true, 0) => FREE_KINDS,
            _ => LOCKED_KINDS,
        }
    }

    /// Whether guard `guard` of `mode` depends on the applied forces (a check that is on and
    /// reads the ground force or the knee's locking torque).
    pub(super) fn guard_takes_forces(&self, mode: usize, guard: usize) -> bool {
        match self.kinds(mode)[guard] {
            Kind::NormalForce => self.validity.normal_force,
            Kind::Friction => self.validity.friction.is_some(),
            Kind::KneeLock => self.validity.knee_lock,
            _ => false,
        }
    }

    /// Guard `guard` of `mode` at `x` with the applied forces `u` on the coordinates.
    pub(super) fn guard_u<D: Real>(&self, mode: usize, guard: usize, x: &[D; N], u: &[D]) -> D {
        match self.kinds(mode)[guard] {
            Kind::HeelStrike | Kind::NoLiftOff | Kind::EarlyFootStrike => self.swing_foot(x).0,
            Kind::KneeStrike => x[2] - x[1] + self.model.knee_stop,
            Kind::HipFall => {
                let (_, n) = mech::slope_axes(&self.model);
                let s = self.offset(x, &self.model.hip);
                s[0] * n[0] + s[1] * n[1] + self.model.radius
            }
            // a check that is switched off is never enabled: skip its dynamics
            Kind::NormalForce if !self.validity.normal_force => c(1.0),
            Kind::Friction if self.validity.friction.is_none() => c(1.0),
            Kind::KneeLock if !self.validity.knee_lock => c(1.0),
            Kind::NormalForce => self.ground_reaction(mode, x, u)[1],
            Kind::Friction => {
                let f = self.ground_reaction(mode, x, u);
                f[1] * self.validity.friction.unwrap_or(f64::INFINITY) - f[0].abs()
            }
            Kind::KneeLock => self.stance_knee_torque(mode, x, u),
        }
    }

    /// Whether guard `guard` counts at `x`, the heel strike with the push-off `push` gives.
    pub(super) fn guard_enabled_pushed(
        &self,
        mode: usize,
        guard: usize,
        x: &[f64; N],
        push: impl Fn() -> Option<[f64; 2]>,
    ) -> bool {
        // the swing foot ahead of the stance foot; for straight legs also the legs on either
        // side of the slope normal, so that the mid-stance scuff (the swing foot dipping
        // below the ground as the legs pass each other) is ignored, as McGeer 1990 and
        // Garcia 1998 do
        let ahead = || {
            let m = &self.model;
            self.swing_foot(x).1 > 0.0
                && (m.knees.is_some()
                    || (x[m.angle_of[m.root]] > m.slope && x[m.angle_of[m.swing_foot_link]] < m.slope))
        };
        match self.kinds(mode)[guard] {
            Kind::HeelStrike => ahead() && (!self.validity.lift_off || self.lifts_off(mode, x, push())),
            Kind::NoLiftOff => ahead() && self.validity.lift_off && !self.lifts_off(mode, x, push()),
            Kind::EarlyFootStrike => ahead(),
            Kind::KneeStrike | Kind::HipFall => true,
            Kind::NormalForce => self.validity.normal_force,
            Kind::Friction => self.validity.friction.is_some(),
            Kind::KneeLock => self.validity.knee_lock,
        }
    }

    /// The reset of `guard` with the push-off `push` at heel strike.
    pub(super) fn reset_pushed<D: Real>(
        &self,
        mode: usize,
        guard: usize,
        x: &[D; N],
        push: Option<[D; 2]>,
    ) -> [D; N] {
        match self.kinds(mode)[guard] {
            Kind::HeelStrike => self.heel_strike(mode, x, push).0,
            Kind::KneeStrike => mech::knee_strike(&self.model, x).0,
            _ => *x,
        }
    }
}

/// The passive mechanism; `ForceInput` and `ImpulseInput` (`ports.rs`) give it forces and
/// impulses.
impl<const N: usize> HybridModel<N> for MechPlant<N> {
    fn mode_names(&self) -> &'static [&'static str] {
        if self.model.knees.is_some() { PHASES_KNEED } else { PHASES_STRAIGHT }
    }
    fn field<D: Real>(&self, mode: usize, x: &[D; N]) -> [D; N] {
        self.field_with_forces(mode, x, &[])
    }
    fn guards(&self, mode: usize) -> &'static [Guard] {
        match (self.model.knees.is_some(), mode) {
            (false, _) => STRAIGHT_GUARDS,
            (true, 0) => FREE_GUARDS,
            _ => LOCKED_GUARDS,
        }
    }
    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> D {
        self.guard_u(mode, guard, x, &[])
    }
    fn guard_same_as(&self, mode: usize, guard: usize) -> Option<usize> {
        let kinds = self.kinds(mode);
        (kinds[guard] == Kind::NoLiftOff).then(|| kinds.iter().position(|&k| k == Kind::HeelStrike)).flatten()
    }
    fn guard_enabled(&self, mode: usize, guard: usize, x: &[f64; N]) -> bool {
        self.guard_enabled_pushed(mode, guard, x, || None)
    }
    fn reset<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> [D; N] {
        self.reset_pushed(mode, guard, x, None)
    }
    fn energy(&self, mode: usize, x: &[f64; N]) -> f64 {
        mech::energy(&self.model, mode, x)
    }
}
