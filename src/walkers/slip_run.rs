//! Spring-mass running (the spring-loaded inverted pendulum, SLIP): Blickhan (1989), "The
//! spring-mass model for running and hopping", J. Biomech. 22:1217; Seyfarth, Geyer, Günther
//! and Blickhan (2002), "A movement criterion for running", J. Biomech. 35:649-655.
//!
//! A point mass `m` on a massless spring leg of rest length `l0` and stiffness `k`. State
//! `(x, y, vx, vy, s)` (named `x, y, x_dot, y_dot, s`): the body's position relative to the last foot contact point, its
//! velocity, and the distance `s` run since the last apex (`s' = vx`). A stride runs from one
//! apex to the next:
//! - **flight** (mode 0, falling from the apex): `x'' = 0`, `y'' = -g`;
//! - **touch-down** when the leg, held at the angle of attack `alpha` to the ground, reaches
//!   it: `y = l0 sin(alpha)` falling; the new foot is at `x = -l0 cos(alpha)` ahead of the body;
//! - **stance** (mode 1): `m r'' = k (l0 - |r|) r / |r|` with the foot at the origin, `m g` down;
//! - **lift-off** when the leg force `k (l0 - |r|)` reaches zero, `|r| = l0` rising;
//! - **flight** (mode 2, rising) to the **apex**, `vy = 0` falling: the Poincaré section.
//!
//! The flights are parabolas in closed form ([`super::flight`]): a stride integrates only
//! its stance.
//!
//! Energy `E = m (vx^2 + vy^2) / 2 + m g y + k (l0 - |r|)^2 / 2` (the spring term in stance)
//! is conserved. Seyfarth et al. give the energy as the speed `vx0` at the apex height
//! `y0 = l0`; the apex return map is one-dimensional in the apex height `y`, `vx` following
//! from the energy. The apex reset writes that: `vx = sqrt(2 (E/m - g y))`, `s = 0`, which
//! is the identity on the energy surface the flow keeps, and fixes the neutral direction of
//! the energy so that the gait is an isolated fixed point: its multipliers are the apex map's
//! slope `dy'/dy` and zeros (position, section, energy and distance).

use super::flight::{apex_time, fall_through, parabola};
use super::params::{ParamKind, ParamSpec, Params};
use super::spring_leg::SpringLeg;
use super::walker::{Joint, SI, Units, Walker, walker_from_params};
use crate::error::Result;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::num::Direction;
use crate::real::{Real, c};

/// Seyfarth et al. (2002), Sec. 2: m = 80 kg, l0 = 1 m, k = 20 kN/m, running at 5 m/s from
/// an apex at 1 m; alpha = 68 deg lies inside the self-stable band at that stiffness (Fig. 3).
pub const SPECS: &[ParamSpec] = &[
    ParamSpec::positive("m", "kg", 80.0, "body mass"),
    ParamSpec::positive("l0", "m", 1.0, "rest length of the leg spring"),
    ParamSpec::positive("k", "N/m", 20000.0, "leg stiffness"),
    ParamSpec {
        name: "alpha",
        unit: "rad",
        default: 68.0 * std::f64::consts::PI / 180.0,
        min: 0.0,
        max: std::f64::consts::FRAC_PI_2,
        open: true,
        kind: ParamKind::Angle,
        description: "angle of attack: the leg's angle to the ground at touch-down",
    },
    ParamSpec::positive(
        "speed",
        "m/s",
        5.0,
        "horizontal speed at an apex of height l0, which sets the energy",
    ),
    ParamSpec::positive("g", "m/s^2", 9.81, "gravitational acceleration"),
];

/// The ground under the body: a run that reaches it has fallen.
const GROUND: Guard =
    Guard { name: "the body reached the ground", direction: Direction::Falling, effect: GuardEffect::Fall };

const FLIGHT_DOWN: &[Guard] = &[
    Guard { name: "touch-down", direction: Direction::Falling, effect: GuardEffect::Switch { to: 1 } },
    GROUND,
];
const STANCE: &[Guard] = &[
    Guard { name: "lift-off", direction: Direction::Rising, effect: GuardEffect::Switch { to: 2 } },
    GROUND,
    Guard {
        name: "stopped: the body moved backwards in stance",
        direction: Direction::Falling,
        effect: GuardEffect::Fall,
    },
];
const FLIGHT_UP: &[Guard] =
    &[Guard { name: "apex", direction: Direction::Falling, effect: GuardEffect::EndStep }, GROUND];

/// The spring-mass runner.
#[derive(Clone, Debug)]
pub struct SlipRunner {
    params: Params,
    pub m: f64,
    pub l0: f64,
    pub k: f64,
    pub alpha: f64,
    pub g: f64,
    /// Total energy per unit mass, `E / m = vx0^2 / 2 + g l0`.
    pub energy_per_mass: f64,
    /// The leg spring (`l0`, `k`, `alpha` above).
    pub leg: SpringLeg,
}

impl SlipRunner {
    pub fn new(params: Params) -> Result<Self> {
        let (m, l0, k) = (params.get("m"), params.get("l0"), params.get("k"));
        let (alpha, v, g) = (params.get("alpha"), params.get("speed"), params.get("g"));
        let leg = SpringLeg { l0, k, alpha };
        Ok(SlipRunner { params, m, l0, k, alpha, g, energy_per_mass: 0.5 * v * v + g * l0, leg })
    }

    /// The horizontal speed at an apex of height `y` on the energy surface, `sqrt(2 (E/m - g y))`
    /// (NaN above the highest apex the energy allows, all of it in height).
    pub fn apex_speed<D: Real>(&self, y: D) -> D {
        ((c::<D>(self.energy_per_mass) - y * self.g) * 2.0).sqrt()
    }

    /// The start-of-stride state at an apex of height `y`, `x` ahead of the last foot.
    pub fn apex_state(&self, x: f64, y: f64) -> [f64; 5] {
        [x, y, self.apex_speed(y), 0.0, 0.0]
    }

    /// The height at which the leg touches down, `l0 sin(alpha)`.
    pub fn touchdown_height(&self) -> f64 {
        self.leg.touchdown_height()
    }

    /// The leg force `k (l0 - |r|)` in stance \[N\] (positive pushes the body away from the foot).
    pub fn leg_force(&self, mode: usize, x: &[f64; 5]) -> f64 {
        if mode == 1 { self.leg.force([x[0], x[1]]) } else { 0.0 }
    }
}

impl HybridModel<5> for SlipRunner {
    fn mode_names(&self) -> &'static [&'static str] {
        &["flight", "stance", "flight"]
    }

    fn field<D: Real>(&self, mode: usize, x: &[D; 5]) -> [D; 5] {
        let [px, py, vx, vy, _] = *x;
        let g = c::<D>(-self.g);
        if mode != 1 {
            return [vx, vy, D::zero(), g, vx];
        }
        // m r'' = k (l0 - |r|) r_hat - m g y_hat
        let a = self.leg.acceleration(self.m, [px, py]);
        [vx, vy, a[0], a[1] + g, vx]
    }

    fn guards(&self, mode: usize) -> &'static [Guard] {
        match mode {
            0 => FLIGHT_DOWN,
            1 => STANCE,
            _ => FLIGHT_UP,
        }
    }

    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; 5]) -> D {
        match (mode, guard) {
            (0, 0) => x[1] - self.touchdown_height(),
            (1, 0) => SpringLeg::length([x[0], x[1]]) - self.l0,
            (1, 2) => x[2],
            (2, 0) => x[3],
            _ => x[1],
        }
    }

    /// Both flights are parabolas; the distance run grows with `vx`.
    fn closed_flow<D: Real>(&self, mode: usize, x: &[D; 5], t: f64) -> Option<[D; 5]> {
        (mode != 1).then(|| {
            let [px, py, vx, vy] = parabola([x[0], x[1], x[2], x[3]], self.g, t);
            [px, py, vx, vy, x[4] + x[2] * t]
        })
    }

    /// Touch-down and the ground: the body falling through their heights; the apex: `vy`
    /// falling through zero.
    fn guard_time(&self, mode: usize, guard: usize, x: &[f64; 5]) -> Option<f64> {
        match (mode, guard) {
            (0, 0) => fall_through(x[1] - self.touchdown_height(), x[3], self.g),
            (2, 0) => apex_time(x[3], self.g),
            (0 | 2, _) => fall_through(x[1], x[3], self.g),
            _ => None,
        }
    }

    fn reset<D: Real>(&self, mode: usize, _guard: usize, x: &[D; 5]) -> [D; 5] {
        match mode {
            // touch-down: the new foot lands l0 cos(alpha) ahead of the body
            0 => [c::<D>(-self.leg.touchdown_reach()), x[1], x[2], x[3], x[4]],
            // apex: back onto the energy surface, the distance counted afresh
            2 => [x[0], x[1], self.apex_speed(x[1]), x[3], D::zero()],
            _ => *x,
        }
    }

    fn energy(&self, mode: usize, x: &[f64; 5]) -> f64 {
        let spring = if mode == 1 { self.leg.energy([x[0], x[1]]) } else { 0.0 };
        0.5 * self.m * (x[2] * x[2] + x[3] * x[3]) + self.m * self.g * x[1] + spring
    }
}

impl Walker<5> for SlipRunner {
    walker_from_params!("slip-run", SI);
    fn state_names(&self) -> [&'static str; 5] {
        ["x", "y", "x_dot", "y_dot", "s"]
    }
    fn state_units(&self) -> [&'static str; 5] {
        ["m", "m", "m/s", "m/s", "m"]
    }
    fn slope(&self) -> f64 {
        0.0
    }
    fn weight(&self) -> f64 {
        self.m * self.g
    }
    fn gravity(&self) -> f64 {
        self.g
    }
    /// The distance run from one apex to the next.
    fn step_length(&self, pre: &[f64; 5]) -> f64 {
        pre[4]
    }
    /// Apexes from just above the touch-down height to near the highest the energy allows,
    /// each at the fixed point's position of a stance symmetric about the vertical.
    fn gait_seeds(&self) -> Vec<[f64; 5]> {
        let lo = self.touchdown_height();
        let hi = self.energy_per_mass / self.g;
        [0.02, 0.1, 0.3, 0.6]
            .iter()
            .map(|f| lo + f * (hi - lo))
            .filter(|y| *y > lo)
            .map(|y| {
                let vx = self.apex_speed(y);
                let fall = (2.0 * (y - lo) / self.g).sqrt();
                self.apex_state(self.l0 * self.alpha.cos() + vx * fall, y)
            })
            .collect()
    }
    fn step_time_limit(&self) -> f64 {
        // a fall from the highest apex to the ground and a stance of many spring periods
        let hi = self.energy_per_mass / self.g;
        2.0 * (2.0 * hi.max(self.l0) / self.g).sqrt() + 20.0 * (self.m / self.k).sqrt()
    }
    /// On the section the body is at rest vertically, has the speed the energy leaves it at
    /// its height, and has run no distance yet, unless given.
    fn complete_on_section(&self, x: &mut [f64; 5], given: &[bool; 5]) {
        if !given[3] {
            x[3] = 0.0;
        }
        if !given[2] {
            x[2] = (2.0 * (self.energy_per_mass - self.g * x[1]) - x[3] * x[3]).max(0.0).sqrt();
        }
        if !given[4] {
            x[4] = 0.0;
        }
    }
    fn mass_points<D: Real>(&self, x: &[D; 5]) -> Vec<(f64, [D; 2])> {
        vec![(self.m, [x[0], x[1]])]
    }
    /// The body and the foot: in stance the foot on the ground at the origin, the leg
    /// compressed; in flight the leg at its rest length, held at the angle of attack.
    fn pose(&self, x: &[f64; 5]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let body = [x[0], x[1]];
        let in_stance = x[0].hypot(x[1]) < self.l0 && x[0] <= self.leg.touchdown_reach() + 1e-12;
        let foot = if in_stance { [0.0, 0.0] } else { self.leg.foot_in_the_air(body) };
        (vec![Joint { name: "body", at: body }, Joint { name: "foot", at: foot }], &[(0, 1)])
    }
    fn sample_columns(&self) -> Vec<String> {
        vec!["leg_force [N]".into(), "leg_length [m]".into()]
    }
    fn sample_values(&self, mode: usize, x: &[f64; 5]) -> Vec<f64> {
        let length = if mode == 1 { x[0].hypot(x[1]) } else { self.l0 };
        vec![self.leg_force(mode, x), length]
    }
    fn section(&self) -> &'static str {
        "apex"
    }
    fn conservative(&self) -> bool {
        true
    }
    fn gait_names(&self, count: usize) -> Vec<String> {
        match count {
            1 => vec!["running".into()],
            n => (1..=n).map(|i| format!("running-{i}")).collect(),
        }
    }
}
