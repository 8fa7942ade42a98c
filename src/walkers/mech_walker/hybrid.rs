//! The walker's hybrid system: its phases, its guards (each named and directed, with the kind
//! of check it is) and their enabling conditions, and the resets at knee strike and heel
//! strike.

use super::MechWalker;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::mech;
use crate::num::Direction;
use crate::real::{Real, c};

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

impl<const N: usize> MechWalker<N> {
    fn kinds(&self, mode: usize) -> &'static [Kind] {
        match (self.model.knees.is_some(), mode) {
            (false, _) => STRAIGHT_KINDS,
            (true, 0) => FREE_KINDS,
            _ => LOCKED_KINDS,
        }
    }
}

impl<const N: usize> HybridModel<N> for MechWalker<N> {
    fn mode_names(&self) -> &'static [&'static str] {
        if self.model.knees.is_some() { PHASES_KNEED } else { PHASES_STRAIGHT }
    }
    fn field<D: Real>(&self, mode: usize, x: &[D; N]) -> [D; N] {
        let n = N / 2;
        let acc = mech::motion(&self.model, mode, x).acc;
        std::array::from_fn(|i| if i < n { x[n + i] } else { acc[i - n] })
    }
    fn guards(&self, mode: usize) -> &'static [Guard] {
        match (self.model.knees.is_some(), mode) {
            (false, _) => STRAIGHT_GUARDS,
            (true, 0) => FREE_GUARDS,
            _ => LOCKED_GUARDS,
        }
    }
    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> D {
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
            Kind::NormalForce => self.ground_reaction(mode, x)[1],
            Kind::Friction => {
                let f = self.ground_reaction(mode, x);
                f[1] * self.validity.friction.unwrap_or(f64::INFINITY) - f[0].abs()
            }
            Kind::KneeLock => self.stance_knee_torque(mode, x),
        }
    }
    fn guard_same_as(&self, mode: usize, guard: usize) -> Option<usize> {
        let kinds = self.kinds(mode);
        (kinds[guard] == Kind::NoLiftOff).then(|| kinds.iter().position(|&k| k == Kind::HeelStrike)).flatten()
    }
    fn guard_enabled(&self, mode: usize, guard: usize, x: &[f64; N]) -> bool {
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
            Kind::HeelStrike => ahead() && (!self.validity.lift_off || self.lifts_off(mode, x)),
            Kind::NoLiftOff => ahead() && self.validity.lift_off && !self.lifts_off(mode, x),
            Kind::EarlyFootStrike => ahead(),
            Kind::KneeStrike | Kind::HipFall => true,
            Kind::NormalForce => self.validity.normal_force,
            Kind::Friction => self.validity.friction.is_some(),
            Kind::KneeLock => self.validity.knee_lock,
        }
    }
    fn reset<D: Real>(&self, mode: usize, guard: usize, x: &[D; N]) -> [D; N] {
        match self.kinds(mode)[guard] {
            Kind::HeelStrike => self.heel_strike(mode, x).0,
            Kind::KneeStrike => mech::knee_strike(&self.model, x).0,
            _ => *x,
        }
    }
    fn energy(&self, mode: usize, x: &[f64; N]) -> f64 {
        mech::energy(&self.model, mode, x)
    }
    fn actuator_power(&self, mode: usize, x: &[f64; N]) -> Option<f64> {
        mech::torso_power(&self.model, mode, x)
    }
}
