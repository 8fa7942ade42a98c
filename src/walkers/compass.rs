//! The compass gait biped: Goswami, Thuilot and Espiau (1998), "A study of the passive gait of
//! a compass-like biped robot: symmetry and chaos", Int. J. Robot. Res. 17(12):1282-1301.
//!
//! Two rigid legs of length `l = a + b`, each a point mass `m` at distance `a` from its foot
//! (`b` from the hip), and a point mass `mh` at the hip, on a slope `gamma`; SI units.
//! State `q = (theta_st, theta_sw)`: each leg's angle from the vertical, of the vector from its
//! foot to the hip, positive leaning forward (the direction of walking, down the slope).
//! With `delta = theta_st - theta_sw` the Euler-Lagrange equations are `M(q) q'' = r(q, q')`:
//!   M = [[m a^2 + (mh + m) l^2, -m l b cos(delta)], [-m l b cos(delta), m b^2]]
//!   r = [ m l b sin(delta) theta_sw'^2 + g (m a + (mh + m) l) sin(theta_st),
//!        -m l b sin(delta) theta_st'^2 - g m b sin(theta_sw) ].
//! Heel strike when the swing foot, ahead of the stance foot, reaches the slope:
//! `theta_st + theta_sw = 2 gamma`. At the impact the legs swap and two angular momenta are
//! kept: the whole walker's about the new contact point, and the trailing leg's about the hip
//! (Goswami 1998, eqs. 6-8): `Q+ q'+ = Q- q'-` with, for `c = cos(delta)`,
//!   Q- = [[m a b - (mh l^2 + 2 m a l) c, m a b], [m a b, 0]]
//!   Q+ = [[m l b c - m a^2 - (mh + m) l^2, m l b c - m b^2], [m l b c, -m b^2]].
//!
//! The walker is a [`CompassPlant`], the mechanism above with its torso mass, driven through
//! its input ports ([`ForceInput`]: `M q'' = r + u`; [`ImpulseInput`]: impulses in the impact
//! map, `compass_pushoff.rs`) by the actuators its parameters name ([`CompassDrive`]): the
//! constant hip torque (`hip_torque`, `control::HipTorque`), the torso's holding torque
//! (`torso_*`, `control::TorsoHold`), controlled symmetry (`virtual_slope`,
//! `control::VirtualSlope`), Asano's virtual gravity (`virtual_gravity`,
//! `control::VirtualGravity`) and the push-off (`pushoff`, `pushoff_work`, `pushoff_angle`,
//! `control::PushoffImpulse`); each actuator's module doc gives its law.
//! A torso of mass `m_T` held at a fixed lean only translates with the hip, so its mass joins
//! the hip mass (McGeer 1991, eqs. 16-19); its constant potential offset
//! `m_T g c_T cos(beta)` is left out of the energy.

use super::input::{ForceInput, ImpulseInput, Impulses, SeedHint};
use super::params::{ParamKind, ParamSpec, Params};
use super::walker::{Joint, SI, Units, Walker};
use crate::control::{Actuated, HipTorque, PushoffImpulse, TorsoHold, VirtualGravity, VirtualSlope};
use crate::error::{AmblerError, Result};
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::io::shortest;
use crate::num::Direction;
use crate::real::{Real, c};

const HIP_TORQUE: ParamSpec = ParamSpec {
    name: "hip_torque",
    unit: "N m",
    default: 0.0,
    min: f64::NEG_INFINITY,
    max: f64::INFINITY,
    open: true,
    kind: ParamKind::Real,
    description: "hip torque swinging the swing leg forward, constant through the step (McGeer 1991 Sec. 5)",
};

const VIRTUAL_SLOPE: ParamSpec = ParamSpec::angle(
    "virtual_slope",
    0.0,
    "controlled-symmetry slope: gravity turned by this angle (Spong & Bullo 2005)",
);

const VIRTUAL_GRAVITY: ParamSpec = ParamSpec::angle(
    "virtual_gravity",
    0.0,
    "virtual gravity: a forward field g tan(angle) added by the actuators (Asano 2000)",
);

const PUSHOFF: ParamSpec = ParamSpec::non_negative(
    "pushoff",
    "N s",
    f64::INFINITY,
    "toe-off impulse along the trailing leg just before heel strike (Kuo 2002)",
);

const PUSHOFF_ANGLE: ParamSpec = ParamSpec::angle(
    "pushoff_angle",
    0.0,
    "direction of the push-off from the trailing leg's axis, positive forward (0: along the leg; McGeer 1991 Fig. 14)",
);

const PUSHOFF_WORK: ParamSpec = ParamSpec::non_negative(
    "pushoff_work",
    "J",
    f64::INFINITY,
    "work of the push-off per step, its impulse solved at each heel strike (McGeer 1991 Fig. 14's impulse energy)",
);

const TORSO_MASS: ParamSpec = ParamSpec::non_negative(
    "torso_mass",
    "kg",
    f64::INFINITY,
    "torso mass m_T, held at the lean torso_lean above the hip (McGeer 1991 eqs. 16-19)",
);

const TORSO_COM: ParamSpec = ParamSpec {
    name: "torso_com",
    unit: "m",
    default: 0.3,
    min: 0.0,
    max: f64::INFINITY,
    open: true,
    kind: ParamKind::Real,
    description: "distance c_T from the hip to the torso's centre of mass",
};

const TORSO_LEAN: ParamSpec = ParamSpec::angle(
    "torso_lean",
    0.0,
    "torso lean beta from the vertical, positive reclining (brakes the stance leg)",
);

const fn slope(default: f64) -> ParamSpec {
    ParamSpec::angle("slope", default, "ramp slope gamma")
}

/// The compass gait's parameters with the given defaults for the leg mass, gravity and slope.
const fn specs(m: f64, g: f64, gamma: f64) -> [ParamSpec; 16] {
    [
        ParamSpec::positive("m", "kg", m, "mass of each leg, a point at distance a from its foot"),
        ParamSpec::positive("mh", "kg", 10.0, "hip mass"),
        ParamSpec::positive("a", "m", 0.5, "foot to leg mass"),
        ParamSpec::positive("b", "m", 0.5, "leg mass to hip"),
        ParamSpec::positive("l", "m", 1.0, "leg length, l = a + b"),
        ParamSpec::positive("g", "m/s^2", g, "gravitational acceleration"),
        slope(gamma),
        HIP_TORQUE,
        VIRTUAL_SLOPE,
        VIRTUAL_GRAVITY,
        TORSO_MASS,
        TORSO_COM,
        TORSO_LEAN,
        PUSHOFF,
        PUSHOFF_ANGLE,
        PUSHOFF_WORK,
    ]
}

/// Goswami 1998's parameters (Sec. 3): m = 5 kg, mh = 10 kg, a = b = 0.5 m, slope 3 deg.
pub const SPECS: &[ParamSpec] = &specs(5.0, 9.81, 0.052_359_877_559_829_89);

/// Hussain et al. (seed 000), Table 1: M = 10 kg at the hip, m = 1 kg, a = b = 0.5 m,
/// l = 1 m, g = 9.8 m/s^2, slope 0.01 rad.
pub const SPECS_HUSSAIN: &[ParamSpec] = &specs(1.0, 9.8, 0.01);

const GUARDS: &[Guard] = &[
    Guard { name: "heel strike", direction: Direction::Rising, effect: GuardEffect::EndStep },
    Guard {
        name: "hip hit the ground (stance leg reached the slope)",
        direction: Direction::Either,
        effect: GuardEffect::Fall,
    },
];

/// The compass gait's actuators, in the order their forces add.
pub type CompassDrive = (HipTorque, TorsoHold, VirtualSlope, VirtualGravity, PushoffImpulse);

/// The compass-gait biped: the plant driven by the actuators its parameters name.
pub type CompassGait = Actuated<CompassPlant, CompassDrive>;

/// The compass gait's mechanism: legs and hip (with the torso's mass), without the actuators
/// that act through its input ports.
#[derive(Clone, Debug)]
pub struct CompassPlant {
    params: Params,
    name: &'static str,
    pub m: f64,
    pub mh: f64,
    pub a: f64,
    pub b: f64,
    pub l: f64,
    pub g: f64,
    pub gamma: f64,
    /// Torso mass \[kg\], included in `mh`, which is the hip mass with the torso.
    pub torso_mass: f64,
}

impl CompassPlant {
    /// Build from parameters. `l = a + b` must hold: setting only `l` scales `a` and `b`
    /// in proportion, setting only `a` or `b` makes `l = a + b`.
    pub fn new(name: &'static str, mut params: Params) -> Result<Self> {
        let (mut a, mut b, mut l) = (params.get("a"), params.get("b"), params.get("l"));
        let set_ab = params.was_set("a") || params.was_set("b");
        params.derived.clear();
        if params.was_set("l") && !set_ab {
            let s = l / (a + b);
            if s != 1.0 {
                params.derived.push(format!(
                    "l = {} m: a and b scaled in proportion, from {} and {} to {} and {} m (l = a + b)",
                    shortest(l),
                    shortest(a),
                    shortest(b),
                    shortest(a * s),
                    shortest(b * s)
                ));
            }
            a *= s;
            b *= s;
        } else if set_ab && !params.was_set("l") {
            if a + b != l {
                params.derived.push(format!(
                    "l = a + b = {} + {} = {} m (was {} m)",
                    shortest(a),
                    shortest(b),
                    shortest(a + b),
                    shortest(l)
                ));
            }
            l = a + b;
        } else if (a + b - l).abs() > 1e-9 * l {
            return Err(AmblerError::LegLengthMismatch { l, a, b });
        }
        params.values[2] = a;
        params.values[3] = b;
        params.values[4] = l;
        Ok(CompassPlant {
            m: params.get("m"),
            mh: params.get("mh") + params.get("torso_mass"),
            g: params.get("g"),
            gamma: params.get("slope"),
            torso_mass: params.get("torso_mass"),
            params,
            name,
            a,
            b,
            l,
        })
    }

    /// Goswami's walker on a given slope.
    pub fn goswami(gamma: f64) -> Result<Self> {
        let mut p = Params::defaults("compass", SPECS);
        p.set("slope", gamma)?;
        Self::new("compass", p)
    }

    /// `-G(q)`, the gravity part of `r`.
    pub fn gravity_rhs<D: Real>(&self, q1: D, q2: D) -> [D; 2] {
        let (m, mh, a, b, l, g) = (self.m, self.mh, self.a, self.b, self.l, self.g);
        [q1.sin() * (g * (m * a + (mh + m) * l)), -(q2.sin() * (g * m * b))]
    }

    /// Potential energy `V(q)` with the stance foot at the origin.
    pub fn potential(&self, q1: f64, q2: f64) -> f64 {
        let (m, mh, a, b, l, g) = (self.m, self.mh, self.a, self.b, self.l, self.g);
        g * ((m * a + (mh + m) * l) * q1.cos() - m * b * q2.cos())
    }

    /// `sum m_i x_i`: the walker's mass moment along the ground (stance foot at the origin).
    pub fn forward_moment<D: Real>(&self, q1: D, q2: D) -> D {
        let (m, mh, a, b, l) = (self.m, self.mh, self.a, self.b, self.l);
        q1.sin() * (m * a + (mh + m) * l) - q2.sin() * (m * b)
    }

    /// Mass matrix and right-hand side `r` of `M q'' = r + u`.
    fn mass_and_rhs<D: Real>(&self, x: &[D; 4]) -> ([[D; 2]; 2], [D; 2]) {
        let (m, mh, a, b, l, g) = (self.m, self.mh, self.a, self.b, self.l, self.g);
        let [th1, th2, w1, w2] = *x;
        let (sd, cd) = (th1 - th2).sin_cos();
        let m12 = cd * (-m * l * b);
        let mm = [[c::<D>(m * a * a + (mh + m) * l * l), m12], [m12, c::<D>(m * b * b)]];
        let r = [
            sd * w2 * w2 * (m * l * b) + th1.sin() * (g * (m * a + (mh + m) * l)),
            -(sd * w1 * w1 * (m * l * b)) - th2.sin() * (g * m * b),
        ];
        (mm, r)
    }
}

fn solve2<D: Real>(a: [[D; 2]; 2], r: [D; 2]) -> [D; 2] {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [(r[0] * a[1][1] - r[1] * a[0][1]) / det, (a[0][0] * r[1] - a[1][0] * r[0]) / det]
}

/// `M q'' = r + u` on the leg angles.
impl ForceInput<4> for CompassPlant {
    fn field_with_forces<D: Real>(&self, _mode: usize, x: &[D; 4], u: &[D]) -> [D; 4] {
        let (mm, r) = self.mass_and_rhs(x);
        let acc = solve2(mm, [r[0] + u[0], r[1] + u[1]]);
        [x[2], x[3], acc[0], acc[1]]
    }
    /// Start-of-step states on the heel-strike surface shaped like Goswami's two gaits at
    /// 3 degrees (half inter-leg angle 0.271 and 0.257 rad; rates per unit angle and
    /// `sqrt(g/l)`), scaled to the slope by the small-slope law `alpha ~ gamma^(1/3)`, the
    /// slope made steeper by `drive.slope` for actuators that act like one.
    /// The two leg angles.
    fn hip_coords(&self) -> Option<(usize, usize)> {
        Some((0, 1))
    }
    fn gait_seeds_driven(&self, drive: &SeedHint) -> Vec<[f64; 4]> {
        let gm = self.gamma;
        let w = (self.g / self.l).sqrt();
        // a push-off's work (P^2 / 2M, `push_energy`) spread over a step of about 0.4 l acts
        // like a slope
        let total = self.mh + 2.0 * self.m;
        let push = drive.work_before / (total * self.g * 0.4 * self.l);
        let effective = (gm + drive.slope).abs() + push;
        let s = (effective / 0.052_359_877_559_829_89).cbrt().max(0.05);
        let mut seeds = Vec::new();
        // the push-off's slope estimate is rough: try longer steps too
        let scales: &[f64] = if drive.acting[0] { &[1.0, 1.5, 2.0, 3.0] } else { &[1.0, 0.8, 1.2, 0.65] };
        for spread in scales {
            for (alpha, k1, k2) in [(0.271, 1.29, 0.44), (0.257, 1.50, 0.886), (0.257, 1.35, 1.1)] {
                let a = alpha * s * spread;
                seeds.push([gm - a, gm + a, k1 * a * w, k2 * a * w]);
            }
        }
        seeds
    }
}

impl HybridModel<4> for CompassPlant {
    fn field<D: Real>(&self, mode: usize, x: &[D; 4]) -> [D; 4] {
        self.field_with_forces(mode, x, &[c::<D>(0.0), c::<D>(0.0)])
    }
    fn guards(&self, _mode: usize) -> &'static [Guard] {
        GUARDS
    }
    fn guard<D: Real>(&self, _mode: usize, guard: usize, x: &[D; 4]) -> D {
        match guard {
            0 => x[0] + x[1] - c::<D>(2.0 * self.gamma),
            _ => (x[0] - c::<D>(self.gamma)).cos(),
        }
    }
    fn guard_enabled(&self, _mode: usize, guard: usize, x: &[f64; 4]) -> bool {
        guard != 0 || x[0] > x[1]
    }
    fn reset<D: Real>(&self, mode: usize, guard: usize, x: &[D; 4]) -> [D; 4] {
        self.reset_with_impulses(mode, guard, x, &Impulses::none())
    }
    fn energy(&self, _mode: usize, x: &[f64; 4]) -> f64 {
        let (mm, _) = self.mass_and_rhs(x);
        let (w1, w2) = (x[2], x[3]);
        let t = 0.5 * (mm[0][0] * w1 * w1 + 2.0 * mm[0][1] * w1 * w2 + mm[1][1] * w2 * w2);
        // heights are measured in the world frame, stance foot at the origin
        t + self.potential(x[0], x[1])
    }
}

impl CompassPlant {
    /// Goswami's impact map (module docs).
    pub(super) fn heel_strike<D: Real>(&self, x: &[D; 4]) -> [D; 4] {
        let (m, mh, a, b, l) = (self.m, self.mh, self.a, self.b, self.l);
        let cd = (x[0] - x[1]).cos();
        let qm = [
            [-(cd * (mh * l * l + 2.0 * m * a * l)) + m * a * b, c::<D>(m * a * b)],
            [c::<D>(m * a * b), c::<D>(0.0)],
        ];
        let qp = [
            [cd * (m * l * b) - (m * a * a + (mh + m) * l * l), cd * (m * l * b) - m * b * b],
            [cd * (m * l * b), c::<D>(-m * b * b)],
        ];
        let h = [qm[0][0] * x[2] + qm[0][1] * x[3], qm[1][0] * x[2] + qm[1][1] * x[3]];
        let w = solve2(qp, h);
        [x[1], x[0], w[0], w[1]]
    }
}

impl Walker<4> for CompassPlant {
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
    fn sign_convention(&self) -> &'static str {
        "each leg's angle from the vertical, of the line from its foot to the hip, positive leaning forward (down the slope)"
    }
    fn state_names(&self) -> [&'static str; 4] {
        ["theta_st", "theta_sw", "theta_st_dot", "theta_sw_dot"]
    }
    fn state_units(&self) -> [&'static str; 4] {
        ["rad", "rad", "rad/s", "rad/s"]
    }
    fn slope(&self) -> f64 {
        self.gamma
    }
    fn weight(&self) -> f64 {
        (self.mh + 2.0 * self.m) * self.g
    }
    fn gravity(&self) -> f64 {
        self.g
    }
    /// `2 l sin(half inter-leg angle)` between the feet at heel strike.
    fn step_length(&self, pre: &[f64; 4]) -> f64 {
        2.0 * self.l * (0.5 * (pre[0] - pre[1])).sin()
    }
    fn gait_seeds(&self) -> Vec<[f64; 4]> {
        self.gait_seeds_driven(&SeedHint::default())
    }
    fn step_time_limit(&self) -> f64 {
        10.0 * (self.l / self.g).sqrt()
    }
    /// Just after heel strike both feet are on the slope: `theta_st + theta_sw = 2 gamma`.
    /// Given one leg angle (and not the other), the other follows.
    fn complete_on_section(&self, x: &mut [f64; 4], given: &[bool; 4]) {
        if given[0] && !given[1] {
            x[1] = 2.0 * self.gamma - x[0];
        } else if given[1] && !given[0] {
            x[0] = 2.0 * self.gamma - x[1];
        }
    }
    fn impulse_work(&self, pre: &[f64; 4]) -> f64 {
        self.impulse_work_with(pre, &Impulses::none())
    }
    fn impact_columns(&self) -> Vec<String> {
        self.impact_columns_with([false, false])
    }
    fn impact_values(&self, mode: usize, pre: &[f64; 4]) -> Vec<f64> {
        self.impact_values_with(mode, pre, &Impulses::none())
    }
    fn impact_admissible(&self, pre: &[f64; 4]) -> Option<bool> {
        self.impact_admissible_with(pre, &Impulses::none())
    }
    fn mass_points<D: Real>(&self, x: &[D; 4]) -> Vec<(f64, [D; 2])> {
        let e1 = [x[0].sin(), x[0].cos()];
        let e2 = [x[1].sin(), x[1].cos()];
        let hip = [e1[0] * self.l, e1[1] * self.l];
        vec![
            (self.m, [e1[0] * self.a, e1[1] * self.a]),
            (self.mh, hip),
            (self.m, [hip[0] - e2[0] * self.b, hip[1] - e2[1] * self.b]),
        ]
    }
    fn pose(&self, x: &[f64; 4]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let pts = self.mass_points(x);
        let hip = pts[1].1;
        let foot = [hip[0] - self.l * x[1].sin(), hip[1] - self.l * x[1].cos()];
        (
            vec![
                Joint { name: "stance foot", at: [0.0, 0.0] },
                Joint { name: "stance leg mass", at: pts[0].1 },
                Joint { name: "hip", at: hip },
                Joint { name: "swing leg mass", at: pts[2].1 },
                Joint { name: "swing foot", at: foot },
            ],
            &[(0, 1), (1, 2), (2, 3), (3, 4)],
        )
    }
}

impl CompassGait {
    /// Build from parameters: the plant ([`CompassPlant::new`]) and the actuators its
    /// parameters name.
    pub fn new(name: &'static str, params: Params) -> Result<Self> {
        let base = CompassPlant::new(name, params)?;
        let law = (
            HipTorque::from_params(&base),
            TorsoHold::from_params(&base),
            VirtualSlope::from_params(&base),
            VirtualGravity::from_params(&base),
            PushoffImpulse::from_params(&base)?,
        );
        Ok(Actuated { base, law })
    }

    /// Goswami's walker on a given slope.
    pub fn goswami(gamma: f64) -> Result<Self> {
        let mut p = Params::defaults("compass", SPECS);
        p.set("slope", gamma)?;
        Self::new("compass", p)
    }

    /// The constant hip torque [N m].
    pub fn hip_torque(&self) -> f64 {
        self.law.0.torque
    }

    /// McGeer's eq. 16, the torso's holding torque `T_H` [N m] on the stance leg.
    pub fn torso_torque(&self) -> f64 {
        self.law.1.torque
    }

    /// The controlled-symmetry slope \[rad\].
    pub fn virtual_slope(&self) -> f64 {
        self.law.2.angle
    }

    /// The push-off impulse's magnitude `P` [N s] at the heel strike from `pre`: `pushoff`, or
    /// the one solved from `pushoff_work` (`control::PushoffImpulse`).
    pub fn pushoff_impulse(&self, pre: &[f64; 4]) -> f64 {
        let pi = self.impulses(0, pre, &Impulses::none()).before;
        pi[0].hypot(pi[1])
    }

    /// The normal impulses of the transition from `pre` with the push-off (`compass_pushoff.rs`).
    pub fn impact_margins(&self, pre: &[f64; 4]) -> super::ImpactMargins {
        self.base.impact_margins_with(pre, &self.impulses(0, pre, &Impulses::none()))
    }

    /// The vector field with generalized forces `extra` added to the actuators'.
    pub fn field_with<D: Real>(&self, x: &[D; 4], extra: [D; 2]) -> [D; 4] {
        self.field_with_forces(0, x, &extra)
    }
}
