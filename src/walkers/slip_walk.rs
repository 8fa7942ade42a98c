//! Spring-mass walking (the bipedal spring-loaded inverted pendulum): Geyer, Seyfarth and
//! Blickhan (2006), "Compliant leg behaviour explains basic dynamics of walking and
//! running", Proc. R. Soc. B 273:2861-2867.
//!
//! A point mass `m` on two massless spring legs ([`SpringLeg`]: rest length `l0`, stiffness
//! `k`, angle of attack `alpha`). State `(x, y, vx, vy, rear, s)` (named `x, y, x_dot, y_dot,
//! rear_foot, s`): the body's position relative to the stance foot (the leading foot in double
//! support), its velocity, the trailing foot's position `rear < 0` along the ground in double
//! support (0 otherwise), and the distance `s` walked since mid-stance (`s' = vx`). A stride
//! runs from one vertical mid-stance to the next:
//! - **single support** (mode 0, after mid-stance): `m r'' = F(r) - m g y_hat` on the stance
//!   spring, the swing leg held at the angle of attack;
//! - **touch-down** when the swing foot reaches the ground, `y = l0 sin(alpha)` falling: the
//!   new foot lands `l0 cos(alpha)` ahead of the body and becomes the origin, the old one is
//!   at `rear = -(x + l0 cos(alpha))`;
//! - **double support** (mode 1): both springs, `m r'' = F(r) + F(r - (rear, 0)) - m g y_hat`;
//! - **lift-off** of the trailing leg when its spring is back at rest length, `|r - (rear,
//!   0)| = l0` rising (its force reaches zero);
//! - **single support** (mode 2) on the new leg to **mid-stance**, `x = 0` rising (the stance
//!   leg vertical): the Poincaré section.
//!
//! Walking ends as a fall when the stance leg reaches its rest length in single support (the
//! body would take off into flight: running, not walking), when the leading leg does in double
//! support, when the body stops or reaches the ground.
//!
//! Energy `E = m (vx^2 + vy^2) / 2 + m g y + sum k (l0 - |r_i|)^2 / 2` over the legs on the
//! ground is conserved. The mid-stance reset puts `vx = sqrt(2 (E/m - g y - k (l0 - y)^2 /
//! (2 m)) - vy^2)`, the identity on the energy surface, and `rear = s = 0`, so that the gait is
//! an isolated fixed point whose multipliers are those of the map of `(y, vy)` at mid-stance,
//! and zeros.

use super::params::{ParamKind, ParamSpec, Params};
use super::spring_leg::SpringLeg;
use super::walker::{Joint, SI, Units, Walker, walker_from_params};
use crate::error::Result;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::num::Direction;
use crate::real::{Real, c};

/// `m = 80 kg`, `l0 = 1 m` (Geyer et al. 2006, as Seyfarth et al. 2002), `k = 15 kN/m`,
/// `alpha = 70 deg` and a system energy of 820 J, where Ambler finds a stable walking gait.
pub const SPECS: &[ParamSpec] = &[
    ParamSpec::positive("m", "kg", 80.0, "body mass"),
    ParamSpec::positive("l0", "m", 1.0, "rest length of each leg spring"),
    ParamSpec::positive("k", "N/m", 15000.0, "leg stiffness"),
    ParamSpec {
        name: "alpha",
        unit: "rad",
        default: 70.0 * std::f64::consts::PI / 180.0,
        min: 0.0,
        max: std::f64::consts::FRAC_PI_2,
        open: true,
        kind: ParamKind::Angle,
        description: "angle of attack: the swing leg's angle to the ground at touch-down",
    },
    ParamSpec::positive(
        "energy",
        "J",
        820.0,
        "system energy m v^2 / 2 + m g y + spring energy (height from the ground)",
    ),
    ParamSpec::positive("g", "m/s^2", 9.81, "gravitational acceleration"),
];

/// Walking's falls, shared by the modes (each mode's guards list the ones that apply).
const GROUND: Guard =
    Guard { name: "the body reached the ground", direction: Direction::Falling, effect: GuardEffect::Fall };
const STOPPED: Guard = Guard {
    name: "stopped: the body moved backwards",
    direction: Direction::Falling,
    effect: GuardEffect::Fall,
};
const FLIGHT: Guard = Guard {
    name: "flight: the stance leg reached its rest length in single support",
    direction: Direction::Rising,
    effect: GuardEffect::Fall,
};

const SINGLE_BEFORE_TOUCHDOWN: &[Guard] = &[
    Guard { name: "touch-down", direction: Direction::Falling, effect: GuardEffect::Switch { to: 1 } },
    FLIGHT,
    GROUND,
    STOPPED,
];
const DOUBLE: &[Guard] = &[
    Guard { name: "lift-off", direction: Direction::Rising, effect: GuardEffect::Switch { to: 2 } },
    Guard {
        name: "the leading leg reached its rest length in double support",
        direction: Direction::Rising,
        effect: GuardEffect::Fall,
    },
    GROUND,
    STOPPED,
];
const SINGLE_TO_MID_STANCE: &[Guard] = &[
    Guard { name: "mid-stance", direction: Direction::Rising, effect: GuardEffect::EndStep },
    FLIGHT,
    GROUND,
    STOPPED,
];

/// The spring-mass walker.
#[derive(Clone, Debug)]
pub struct SlipWalker {
    params: Params,
    pub m: f64,
    pub g: f64,
    /// Each leg's spring and angle of attack.
    pub leg: SpringLeg,
    /// Total energy per unit mass, `E / m` [J/kg].
    pub energy_per_mass: f64,
}

impl SlipWalker {
    pub fn new(params: Params) -> Result<Self> {
        let (m, g) = (params.get("m"), params.get("g"));
        let leg = SpringLeg { l0: params.get("l0"), k: params.get("k"), alpha: params.get("alpha") };
        let energy_per_mass = params.get("energy") / m;
        Ok(SlipWalker { params, m, g, leg, energy_per_mass })
    }

    /// The horizontal speed at mid-stance (`x = 0`) at height `y` with vertical speed `vy` on
    /// the energy surface (NaN where the energy does not reach).
    pub fn mid_stance_speed<D: Real>(&self, y: D, vy: D) -> D {
        let spring = self.leg.energy([D::zero(), y]) / self.m;
        ((c::<D>(self.energy_per_mass) - y * self.g - spring) * 2.0 - vy * vy).sqrt()
    }

    /// The start-of-stride state at mid-stance at height `y`, rising at `vy`.
    pub fn mid_stance_state(&self, y: f64, vy: f64) -> [f64; 6] {
        [0.0, y, self.mid_stance_speed(y, vy), vy, 0.0, 0.0]
    }

    /// The force of the stance leg (the leading leg in double support) and of the trailing leg
    /// (0 in single support) \[N\], positive when compressed.
    pub fn leg_forces(&self, mode: usize, x: &[f64; 6]) -> [f64; 2] {
        let rear = if mode == 1 { self.leg.force([x[0] - x[4], x[1]]) } else { 0.0 };
        [self.leg.force([x[0], x[1]]), rear]
    }

    /// The ground's total force on the body, `(horizontal, vertical)` \[N\]: the legs' forces,
    /// each along its leg.
    pub fn ground_force(&self, mode: usize, x: &[f64; 6]) -> [f64; 2] {
        let mut a = self.leg.acceleration(self.m, [x[0], x[1]]);
        if mode == 1 {
            let b = self.leg.acceleration(self.m, [x[0] - x[4], x[1]]);
            a = [a[0] + b[0], a[1] + b[1]];
        }
        [self.m * a[0], self.m * a[1]]
    }
}

impl HybridModel<6> for SlipWalker {
    fn mode_names(&self) -> &'static [&'static str] {
        &["single support", "double support", "single support"]
    }

    fn field<D: Real>(&self, mode: usize, x: &[D; 6]) -> [D; 6] {
        let [px, py, vx, vy, rear, _] = *x;
        let mut a = self.leg.acceleration(self.m, [px, py]);
        if mode == 1 {
            let b = self.leg.acceleration(self.m, [px - rear, py]);
            a = [a[0] + b[0], a[1] + b[1]];
        }
        [vx, vy, a[0], a[1] - self.g, D::zero(), vx]
    }

    fn guards(&self, mode: usize) -> &'static [Guard] {
        match mode {
            0 => SINGLE_BEFORE_TOUCHDOWN,
            1 => DOUBLE,
            _ => SINGLE_TO_MID_STANCE,
        }
    }

    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; 6]) -> D {
        let l0 = c::<D>(self.leg.l0);
        match (mode, guard) {
            (0, 0) => x[1] - self.leg.touchdown_height(),
            (1, 0) => SpringLeg::length([x[0] - x[4], x[1]]) - l0,
            (2, 0) => x[0],
            (_, 1) => SpringLeg::length([x[0], x[1]]) - l0,
            (_, 2) => x[1],
            _ => x[2],
        }
    }

    fn reset<D: Real>(&self, mode: usize, _guard: usize, x: &[D; 6]) -> [D; 6] {
        let reach = self.leg.touchdown_reach();
        match mode {
            // touch-down: the new foot, l0 cos(alpha) ahead of the body, is the origin
            0 => [c::<D>(-reach), x[1], x[2], x[3], -(x[0] + reach), x[5]],
            // lift-off: the trailing foot leaves the ground
            1 => [x[0], x[1], x[2], x[3], D::zero(), x[5]],
            // mid-stance: back onto the energy surface, the distance counted afresh
            _ => [x[0], x[1], self.mid_stance_speed(x[1], x[3]), x[3], D::zero(), D::zero()],
        }
    }

    fn energy(&self, mode: usize, x: &[f64; 6]) -> f64 {
        let mut spring = self.leg.energy([x[0], x[1]]);
        if mode == 1 {
            spring += self.leg.energy([x[0] - x[4], x[1]]);
        }
        0.5 * self.m * (x[2] * x[2] + x[3] * x[3]) + self.m * self.g * x[1] + spring
    }
}

impl Walker<6> for SlipWalker {
    walker_from_params!("slip-walk", SI);
    fn sign_convention(&self) -> &'static str {
        "x forward and y up from the stance foot (the leading foot in double support); rear_foot is the trailing foot's position along the ground in double support"
    }
    fn state_names(&self) -> [&'static str; 6] {
        ["x", "y", "x_dot", "y_dot", "rear_foot", "s"]
    }
    fn state_units(&self) -> [&'static str; 6] {
        ["m", "m", "m/s", "m/s", "m", "m"]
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
    /// The distance walked from one mid-stance to the next (on a gait, the distance between
    /// the feet).
    fn step_length(&self, pre: &[f64; 6]) -> f64 {
        pre[5]
    }
    /// Mid-stance states from just above the touch-down height to the rest length, level.
    fn gait_seeds(&self) -> Vec<[f64; 6]> {
        let (lo, l0) = (self.leg.touchdown_height(), self.leg.l0);
        let sag = self.m * self.g / self.leg.k;
        let mut heights: Vec<f64> = [0.5, 1.0, 1.5, 2.0].iter().map(|f| l0 - f * sag).collect();
        heights.extend([0.995, 0.985, 0.975, 0.96].iter().map(|f| f * l0));
        heights
            .into_iter()
            .filter(|y| *y > lo && *y < l0)
            .map(|y| self.mid_stance_state(y, 0.0))
            .filter(|x| x[2].is_finite())
            .collect()
    }
    fn step_time_limit(&self) -> f64 {
        // a slow step over the arc of the leg and many spring periods
        4.0 * (self.leg.l0 / self.g).sqrt() + 20.0 * (self.m / self.leg.k).sqrt()
    }
    /// On the section the stance leg is vertical, the body has the speed the energy leaves it
    /// at its height and vertical speed, no trailing foot and no distance walked, unless given.
    fn complete_on_section(&self, x: &mut [f64; 6], given: &[bool; 6]) {
        if !given[0] {
            x[0] = 0.0;
        }
        if !given[2] {
            let spring = self.leg.energy([x[0], x[1]]) / self.m;
            x[2] = (2.0 * (self.energy_per_mass - self.g * x[1] - spring) - x[3] * x[3]).max(0.0).sqrt();
        }
        for i in [4, 5] {
            if !given[i] {
                x[i] = 0.0;
            }
        }
    }
    fn mass_points<D: Real>(&self, x: &[D; 6]) -> Vec<(f64, [D; 2])> {
        vec![(self.m, [x[0], x[1]])]
    }
    /// The body, the stance foot at the origin, and the other foot: on the ground at
    /// `rear_foot` in double support, held at the angle of attack in the air otherwise.
    fn pose(&self, x: &[f64; 6]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let body = [x[0], x[1]];
        let other = if x[4] < 0.0 { [x[4], 0.0] } else { self.leg.foot_in_the_air(body) };
        (
            vec![
                Joint { name: "body", at: body },
                Joint { name: "stance foot", at: [0.0, 0.0] },
                Joint { name: "other foot", at: other },
            ],
            &[(0, 1), (0, 2)],
        )
    }
    fn sample_columns(&self) -> Vec<String> {
        vec![
            "stance_leg_force [N]".into(),
            "rear_leg_force [N]".into(),
            "ground_force_x [N]".into(),
            "ground_force_y [N]".into(),
        ]
    }
    fn sample_values(&self, mode: usize, x: &[f64; 6]) -> Vec<f64> {
        let [lead, rear] = self.leg_forces(mode, x);
        let f = self.ground_force(mode, x);
        vec![lead, rear, f[0], f[1]]
    }
    fn section(&self) -> &'static str {
        "mid-stance"
    }
    fn conservative(&self) -> bool {
        true
    }
    fn gait_names(&self, count: usize) -> Vec<String> {
        match count {
            1 => vec!["walking".into()],
            n => (1..=n).map(|i| format!("walking-{i}")).collect(),
        }
    }
}
