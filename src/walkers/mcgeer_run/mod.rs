//! McGeer's passive running and hopping (seed 003, Figs. 6 and 7; McGeer 1989, "Passive
//! bipedal running", Proc. R. Soc. Lond. B 240:107-134): "two telescoping legs with linear
//! springs, connected by a hip joint with a torsional spring" (the paper's abstract). The
//! paper's text and tables could not be read for Ambler; the model below is derived from that
//! description, and its numbers are Ambler's own.
//!
//! A planar biped: a hip mass `M`; two legs hinged at the hip, each with mass `m` at `c` below
//! the hip and radius of gyration `rho`, and a telescopic lower part ending in a massless point
//! foot, on a linear spring of rest length `l0` and stiffness `k`; a torsional spring
//! `k_hip (theta1 - theta2)` between the legs. The equations are in [`dynamics`]. State
//! `(x, y, theta1, theta2, x', y', theta1', theta2', s)`: the hip relative to the last contact
//! point, the legs' angles from the vertical (positive with the foot ahead), their rates, and
//! the distance `s` run since the last apex. Leg 2 is the leg that lands next (the leading
//! leg at the apex), leg 1 the other. A stride runs from one apex to the next:
//! - **flight** (mode 0, from the apex): both legs swing on the hip spring, each at its rest
//!   length; the centre of mass falls ballistically;
//! - **touch-down** when leg 2's foot reaches the ground, `y = l0 cos(theta2)` falling; the
//!   contact point becomes the origin and the foot's velocity across the leg is stopped by an
//!   impulse (none when it lands moving along the leg);
//! - **stance** (mode 1) on leg 2, its spring compressing, leg 1 swinging;
//! - **lift-off** when the stance spring is back at its rest length, `r = l0` rising, where its
//!   force `k (l0 - r)` reaches zero;
//! - **flight** (mode 2) to the **apex**, the centre of mass's vertical velocity zero falling:
//!   the Poincaré section. The runner (`mcgeer-run`) swaps the legs' names there, so that leg 2
//!   is always the next to land; the hopper (`mcgeer-hop`) lands on the same leg every time,
//!   the other scissoring back and forth on the hip spring.
//!
//! Falls: the other foot striking the ground in flight, the body stopping or reaching the
//! ground in stance. The swing foot passes the ground while the stance leg is compressed (at
//! mid-stance both legs are vertical and the swing leg is longer): as the walkers' mid-stance
//! scuff it is ignored, the massless foot being free to clear it.
//!
//! McGeer's running is passive on the level when no energy is lost at touch-down: the foot,
//! massless below the spring, must land with no velocity across the leg (the legs then are
//! "retracting", turning backwards, at the apex). The flow keeps the energy `E = T + V` in
//! flight and stance; the touch-down impulse takes `(G q'-)^2 / (2 G A^-1 G^T)`, zero on the
//! gaits found here, and a quadratic form of the deviation from them. The energy is set as
//! the speed `v` of the runner with its hip at height `l0` and the legs vertical and still,
//! `E = Mt v^2 / 2 + Mt g l0 - 2 m g c`, and the apex reset puts the hip's forward speed back on
//! that energy (the identity on the gait, whose loss is zero), so that the gait is an isolated
//! fixed point: its multipliers are those of the map on the energy surface, and zeros (the
//! position `x`, the section, the energy, the distance).

mod dynamics;

pub use dynamics::RunnerBody;

use super::params::{ParamKind, ParamSpec, Params};
use super::walker::{Joint, SI, Units, Walker};
use crate::error::Result;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::num::Direction;
use crate::real::Real;

/// A runner of 80 kg on legs of 1 m with the leg spring of Seyfarth et al. (2002), 20 kN/m;
/// the leg's mass, centre of mass and radius of gyration in proportion to a human leg's
/// (about an eighth of the body's mass each, the centre of mass 0.4 l below the hip, the
/// radius of gyration a quarter of the leg). The hopper (`mcgeer-hop`) has the same.
pub const SPECS: &[ParamSpec] = &[
    ParamSpec::positive("M", "kg", 60.0, "hip (body) mass"),
    ParamSpec::positive("m", "kg", 10.0, "mass of each leg"),
    ParamSpec::positive("c", "m", 0.4, "distance of a leg's centre of mass below the hip"),
    ParamSpec {
        name: "rho",
        unit: "m",
        default: 0.25,
        min: 0.0,
        max: f64::INFINITY,
        open: false,
        kind: ParamKind::Real,
        description: "radius of gyration of a leg about its centre of mass",
    },
    ParamSpec::positive("l0", "m", 1.0, "rest length of the leg springs"),
    ParamSpec::positive("k", "N/m", 20000.0, "leg spring stiffness"),
    ParamSpec::positive("k_hip", "N m/rad", 100.0, "hip spring stiffness"),
    ParamSpec::positive(
        "speed",
        "m/s",
        4.0,
        "speed with the hip at height l0, the legs vertical and still, which sets the energy",
    ),
    ParamSpec::positive("g", "m/s^2", 9.81, "gravitational acceleration"),
];

const OTHER_FOOT: Guard = Guard {
    name: "the other foot struck the ground",
    direction: Direction::Falling,
    effect: GuardEffect::Fall,
};
const FLIGHT_DOWN: &[Guard] = &[
    Guard { name: "touch-down", direction: Direction::Falling, effect: GuardEffect::Switch { to: 1 } },
    OTHER_FOOT,
];
const STANCE: &[Guard] = &[
    Guard { name: "lift-off", direction: Direction::Rising, effect: GuardEffect::Switch { to: 2 } },
    Guard { name: "the body reached the ground", direction: Direction::Falling, effect: GuardEffect::Fall },
    Guard {
        name: "stopped: the body moved backwards in stance",
        direction: Direction::Falling,
        effect: GuardEffect::Fall,
    },
];
const FLIGHT_UP: &[Guard] =
    &[Guard { name: "apex", direction: Direction::Falling, effect: GuardEffect::EndStep }, OTHER_FOOT];

/// McGeer's passive runner (or hopper).
#[derive(Clone, Debug)]
pub struct McGeerRunner {
    params: Params,
    name: &'static str,
    /// Whether the same leg lands every stride (`mcgeer-hop`) instead of the other one.
    pub hopping: bool,
    pub body: RunnerBody,
    /// The total energy `E` \[J\] the speed sets.
    pub energy: f64,
}

impl McGeerRunner {
    /// The runner (`mcgeer-run`) or the hopper (`mcgeer-hop`) from its parameters.
    pub fn new(name: &'static str, params: Params) -> Result<Self> {
        let body = RunnerBody {
            hip_mass: params.get("M"),
            leg_mass: params.get("m"),
            leg_com: params.get("c"),
            leg_gyration: params.get("rho"),
            l0: params.get("l0"),
            k: params.get("k"),
            k_hip: params.get("k_hip"),
            g: params.get("g"),
        };
        let (mt, v) = (body.total_mass(), params.get("speed"));
        let energy = 0.5 * mt * v * v + mt * body.g * body.l0 - 2.0 * body.leg_mass * body.g * body.leg_com;
        Ok(McGeerRunner { params, name, hopping: name == "mcgeer-hop", body, energy })
    }

    fn split<D: Real>(x: &[D; 9]) -> ([D; 4], [D; 4]) {
        ([x[0], x[1], x[2], x[3]], [x[4], x[5], x[6], x[7]])
    }

    /// An apex state: the hip at height `y`, the legs at `theta` turning at `rate`, the
    /// vertical velocity that puts the centre of mass at its apex and the forward speed that
    /// gives the energy.
    pub fn apex_state(&self, y: f64, theta: [f64; 2], rate: [f64; 2]) -> [f64; 9] {
        let q = [0.0, y, theta[0], theta[1]];
        let share = self.body.leg_mass * self.body.leg_com / self.body.total_mass();
        let rise = -(rate[0] * theta[0].sin() + rate[1] * theta[1].sin()) * share;
        let v = [0.0, rise, rate[0], rate[1]];
        let xd = self.body.forward_speed_for(&q, &v, self.energy);
        [0.0, y, theta[0], theta[1], xd, rise, rate[0], rate[1], 0.0]
    }

    /// The stance leg's length `r` in stance, `l0` otherwise.
    pub fn leg_length(&self, mode: usize, x: &[f64; 9]) -> f64 {
        if mode == 1 { x[0].hypot(x[1]) } else { self.body.l0 }
    }

    /// The leg spring's force `k (l0 - r)` \[N\] (0 in flight).
    pub fn leg_force(&self, mode: usize, x: &[f64; 9]) -> f64 {
        self.body.k * (self.body.l0 - self.leg_length(mode, x))
    }

    /// The energy the touch-down impulse takes from the state `pre` just before it.
    pub fn touchdown_loss(&self, pre: &[f64; 9]) -> f64 {
        let (mut q, v) = Self::split(pre);
        q[0] = -self.body.l0 * q[3].sin();
        self.body.touchdown(&q, &v).1
    }
}

impl HybridModel<9> for McGeerRunner {
    fn mode_names(&self) -> &'static [&'static str] {
        &["flight", "stance", "flight"]
    }

    fn field<D: Real>(&self, mode: usize, x: &[D; 9]) -> [D; 9] {
        let (q, v) = Self::split(x);
        let a = self.body.accelerations(&q, &v, mode == 1);
        [v[0], v[1], v[2], v[3], a[0], a[1], a[2], a[3], v[0]]
    }

    fn guards(&self, mode: usize) -> &'static [Guard] {
        match mode {
            0 => FLIGHT_DOWN,
            1 => STANCE,
            _ => FLIGHT_UP,
        }
    }

    fn guard<D: Real>(&self, mode: usize, guard: usize, x: &[D; 9]) -> D {
        let l0 = self.body.l0;
        match (mode, guard) {
            (0, 0) => x[1] - x[3].cos() * l0,
            (1, 0) => (x[0] * x[0] + x[1] * x[1]).sqrt() - l0,
            (1, 1) => x[1],
            (1, 2) => x[4],
            (2, 0) => {
                let (q, v) = Self::split(x);
                self.body.com_rise(&q, &v)
            }
            // the other foot: leg 1's
            _ => x[1] - x[2].cos() * l0,
        }
    }

    fn reset<D: Real>(&self, mode: usize, _guard: usize, x: &[D; 9]) -> [D; 9] {
        match mode {
            // touch-down: the new contact point is the origin; the impulse across the leg
            0 => {
                let (mut q, v) = Self::split(x);
                q[0] = -(q[3].sin() * self.body.l0);
                let (w, _) = self.body.touchdown(&q, &v);
                [q[0], q[1], q[2], q[3], w[0], w[1], w[2], w[3], x[8]]
            }
            // apex: the legs' names swapped for the runner, the forward speed back on the
            // energy, the distance counted afresh
            2 => {
                let mut y = *x;
                if !self.hopping {
                    y.swap(2, 3);
                    y.swap(6, 7);
                }
                let (q, v) = Self::split(&y);
                y[4] = self.body.forward_speed_for(&q, &v, self.energy);
                y[8] = D::zero();
                y
            }
            _ => *x,
        }
    }

    fn energy(&self, mode: usize, x: &[f64; 9]) -> f64 {
        let (q, v) = Self::split(x);
        self.body.kinetic(&q, &v) + self.body.potential(&q, mode == 1)
    }
}

impl Walker<9> for McGeerRunner {
    fn name(&self) -> &'static str {
        self.name
    }
    fn with_param(&self, name: &str, value: f64) -> Result<Self> {
        let mut p = self.params.clone();
        p.set(name, value)?;
        Self::new(self.name, p)
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn units(&self) -> Units {
        SI
    }
    fn state_names(&self) -> [&'static str; 9] {
        ["x", "y", "theta1", "theta2", "x_dot", "y_dot", "theta1_dot", "theta2_dot", "s"]
    }
    fn state_units(&self) -> [&'static str; 9] {
        ["m", "m", "rad", "rad", "m/s", "m/s", "rad/s", "rad/s", "m"]
    }
    fn sign_convention(&self) -> &'static str {
        "x, y: the hip from the last contact point; theta1, theta2: the legs from the vertical, positive with the foot ahead; leg 2 lands next"
    }
    fn slope(&self) -> f64 {
        0.0
    }
    fn weight(&self) -> f64 {
        self.body.total_mass() * self.body.g
    }
    fn gravity(&self) -> f64 {
        self.body.g
    }
    /// The distance run from one apex to the next.
    fn step_length(&self, pre: &[f64; 9]) -> f64 {
        pre[8]
    }
    /// Apexes near the gaits of the default runner and hopper, found by shooting half a
    /// stride from a symmetric apex to a symmetric mid-stance: the runner's legs spread
    /// symmetrically and turning backwards together, the hopper's both vertical and turning
    /// apart; each scaled to the leg length and to the hip spring's frequency.
    fn gait_seeds(&self) -> Vec<[f64; 9]> {
        let l0 = self.body.l0;
        // the hip spring's scissoring frequency relative to the default runner's
        let j = self.body.leg_mass * (self.body.leg_com.powi(2) + self.body.leg_gyration.powi(2));
        let f = (self.body.k_hip / j / (100.0 / 2.5)).sqrt().max(0.25);
        let cases: &[(f64, f64, f64, f64)] = if self.hopping {
            &[(1.1998, 0.0, -4.4831, 3.9503), (1.15, 0.0, -4.0, 3.5), (1.25, 0.0, -5.0, 4.5)]
        } else {
            &[(0.9571, 0.5044, -0.3454, -0.3454), (0.95, 0.45, -0.5, -0.5), (0.97, 0.55, -0.2, -0.2)]
        };
        cases
            .iter()
            .flat_map(|&(y, spread, r1, r2)| {
                let run = |scale: f64| {
                    let (a, b) = if self.hopping { (0.0, 0.0) } else { (-spread, spread) };
                    self.apex_state(y * l0, [a, b], [r1 * scale, r2 * scale])
                };
                [run(1.0), run(f)]
            })
            .filter(|x| x.iter().all(|v| v.is_finite()))
            .collect()
    }
    fn step_time_limit(&self) -> f64 {
        // a fall from well above the legs and many spring periods
        let spring = (self.body.total_mass() / self.body.k).sqrt();
        4.0 * (2.0 * self.energy / (self.weight()) / self.body.g).sqrt() + 20.0 * spring
    }
    /// On the section the centre of mass is at its apex, the forward speed is the energy's,
    /// and no distance is run yet, unless given.
    fn complete_on_section(&self, x: &mut [f64; 9], given: &[bool; 9]) {
        let share = self.body.leg_mass * self.body.leg_com / self.body.total_mass();
        if !given[5] {
            x[5] = -(x[6] * x[2].sin() + x[7] * x[3].sin()) * share;
        }
        if !given[4] {
            let (q, v) = Self::split(x);
            x[4] = self.body.forward_speed_for(&q, &v, self.energy).max(0.0);
        }
        if !given[8] {
            x[8] = 0.0;
        }
    }
    fn mass_points<D: Real>(&self, x: &[D; 9]) -> Vec<(f64, [D; 2])> {
        let cl = self.body.leg_com;
        let leg = |th: D| [x[0] + th.sin() * cl, x[1] - th.cos() * cl];
        vec![
            (self.body.hip_mass, [x[0], x[1]]),
            (self.body.leg_mass, leg(x[2])),
            (self.body.leg_mass, leg(x[3])),
        ]
    }
    /// The hip and the two feet: leg 2's foot at the origin while it stands (the leg
    /// compressed), each other foot at the leg's rest length.
    fn pose(&self, x: &[f64; 9]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let l0 = self.body.l0;
        let hip = [x[0], x[1]];
        let foot = |th: f64| [x[0] + l0 * th.sin(), x[1] - l0 * th.cos()];
        let standing = x[0].hypot(x[1]) < l0 && (x[0] * x[3].cos() + x[1] * x[3].sin()).abs() < 1e-6;
        let foot2 = if standing { [0.0, 0.0] } else { foot(x[3]) };
        (
            vec![
                Joint { name: "hip", at: hip },
                Joint { name: "foot1", at: foot(x[2]) },
                Joint { name: "foot2", at: foot2 },
            ],
            &[(0, 1), (0, 2)],
        )
    }
    fn sample_columns(&self) -> Vec<String> {
        vec!["leg_force [N]".into(), "leg_length [m]".into(), "hip_torque [N m]".into()]
    }
    fn sample_values(&self, mode: usize, x: &[f64; 9]) -> Vec<f64> {
        vec![self.leg_force(mode, x), self.leg_length(mode, x), -self.body.k_hip * (x[2] - x[3])]
    }
    fn section(&self) -> &'static str {
        "apex"
    }
    fn conservative(&self) -> bool {
        true
    }
    fn gait_names(&self, count: usize) -> Vec<String> {
        let base = if self.hopping { "hopping" } else { "running" };
        match count {
            1 => vec![base.into()],
            n => (1..=n).map(|i| format!("{base}-{i}")).collect(),
        }
    }
}
