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
//! Actuation adds generalized forces `u` to `r`: a hip torque `tau` held constant through the
//! step (McGeer 1991, Sec. 5), positive swinging the swing leg forward (decreasing
//! `theta_sw`), reacts on the stance leg: `u = (tau, -tau)`; the controlled-symmetry law of Spong and Bullo (2005, "Controlled
//! symmetries and passive walking", IEEE TAC 50(7)) with a virtual slope `beta` replaces
//! gravity by gravity turned through `beta`, `u = G(q) - G(q + beta)` with `G = dV/dq` (the
//! `+` because angles here are positive leaning downhill), so that `q + beta` obeys the
//! passive equations on slope `beta` while the guard stays the level one. It needs an ankle
//! torque as well as the hip torque: `tau_hip = -u_sw`, `tau_ankle = u_st + u_sw` (positive
//! pushing the stance leg forward). Asano's virtual gravity (Asano, Yamakita & Furuta 2000,
//! "Virtual passive dynamic walking and energy-based control laws", IROS) with angle `phi`
//! adds a forward field `g tan(phi)` to real gravity: `u = g tan(phi) sum m_i dx_i/dq`, so the
//! level walker is the passive walker on slope `phi` under gravity `g / cos(phi)`, again with
//! angles turned by `phi`. Asano's walker has arc feet and only a hip actuator; with point feet
//! this needs the ankle torque too (the arc-footed, hip-only form is not built here).
//!
//! Torso lean (McGeer 1991, eqs. 16-19): a torso of mass `m_T` with its centre `c_T`
//! from the hip, held at a lean `beta` (positive reclining backward) by a torque against the
//! stance leg. Held at a fixed angle the torso only translates with the hip, so its mass joins
//! the hip mass; the holding torque is McGeer's quasi-static `T_H = -m_T g c_T sin(beta)`
//! (eq. 16: the part of the exact holding torque due to the hip's acceleration is neglected,
//! as McGeer's estimate does), acting on the stance leg: it brakes a descent for `beta > 0`.
//! Its constant potential offset `m_T g c_T cos(beta)` is left out of the energy.

use super::params::{ParamKind, ParamSpec, Params};
use super::walker::{Joint, SI, Units, Walker};
use crate::error::{AmblerError, Result};
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::io::shortest;
use crate::num::Direction;
use crate::real::{Real, c};

const fn positive(name: &'static str, unit: &'static str, default: f64, d: &'static str) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        default,
        min: 0.0,
        max: f64::INFINITY,
        open: true,
        kind: ParamKind::Real,
        description: d,
    }
}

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
        positive("m", "kg", m, "mass of each leg, a point at distance a from its foot"),
        positive("mh", "kg", 10.0, "hip mass"),
        positive("a", "m", 0.5, "foot to leg mass"),
        positive("b", "m", 0.5, "leg mass to hip"),
        positive("l", "m", 1.0, "leg length, l = a + b"),
        positive("g", "m/s^2", g, "gravitational acceleration"),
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

/// The compass-gait biped.
#[derive(Clone, Debug)]
pub struct CompassGait {
    params: Params,
    name: &'static str,
    pub m: f64,
    pub mh: f64,
    pub a: f64,
    pub b: f64,
    pub l: f64,
    pub g: f64,
    pub gamma: f64,
    /// Hip torque [N m] swinging the swing leg forward, constant through the step.
    pub hip_torque: f64,
    /// Virtual slope of the controlled-symmetry law [rad].
    pub virtual_slope: f64,
    /// Angle of Asano's virtual gravity [rad].
    pub virtual_gravity: f64,
    /// Torso mass [kg] (included in `mh`, which is the hip mass with the torso), its centre's
    /// distance from the hip [m] and its lean [rad].
    pub torso_mass: f64,
    pub torso_com: f64,
    pub torso_lean: f64,
    /// Push-off impulse [N s] (`compass_pushoff.rs`).
    pub pushoff: f64,
    /// Direction of the push-off from the trailing leg's axis, positive forward [rad].
    pub pushoff_angle: f64,
    /// Work of the push-off per step [J], >= 0; when non-zero the impulse is solved from it at
    /// each heel strike and `pushoff` is 0.
    pub pushoff_work: f64,
}

impl CompassGait {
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
            return Err(AmblerError::Inconsistent {
                message: format!("l = {l} must equal a + b = {a} + {b} = {}", a + b),
            });
        }
        let (pushoff, pushoff_work) = (params.get("pushoff"), params.get("pushoff_work"));
        if pushoff != 0.0 && pushoff_work != 0.0 {
            return Err(AmblerError::Inconsistent {
                message: format!(
                    "pushoff = {pushoff} and pushoff_work = {pushoff_work} are both non-zero: give the \
                     push-off by its impulse (pushoff) or by its work (pushoff_work), not both"
                ),
            });
        }
        params.values[2] = a;
        params.values[3] = b;
        params.values[4] = l;
        Ok(CompassGait {
            m: params.get("m"),
            mh: params.get("mh") + params.get("torso_mass"),
            g: params.get("g"),
            gamma: params.get("slope"),
            hip_torque: params.get("hip_torque"),
            virtual_slope: params.get("virtual_slope"),
            virtual_gravity: params.get("virtual_gravity"),
            torso_mass: params.get("torso_mass"),
            torso_com: params.get("torso_com"),
            torso_lean: params.get("torso_lean"),
            pushoff,
            pushoff_angle: params.get("pushoff_angle"),
            pushoff_work,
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
    fn gravity_rhs<D: Real>(&self, q1: D, q2: D) -> [D; 2] {
        let (m, mh, a, b, l, g) = (self.m, self.mh, self.a, self.b, self.l, self.g);
        [q1.sin() * (g * (m * a + (mh + m) * l)), -(q2.sin() * (g * m * b))]
    }

    /// Potential energy `V(q)` with the stance foot at the origin.
    fn potential(&self, q1: f64, q2: f64) -> f64 {
        let (m, mh, a, b, l, g) = (self.m, self.mh, self.a, self.b, self.l, self.g);
        g * ((m * a + (mh + m) * l) * q1.cos() - m * b * q2.cos())
    }

    /// McGeer's eq. 16, `T_H = -m_T g c_T sin(beta)`, on the stance leg.
    pub fn torso_torque(&self) -> f64 {
        -self.torso_mass * self.g * self.torso_com * self.torso_lean.sin()
    }

    /// `sum m_i x_i`: the walker's mass moment along the ground (stance foot at the origin).
    fn forward_moment<D: Real>(&self, q1: D, q2: D) -> D {
        let (m, mh, a, b, l) = (self.m, self.mh, self.a, self.b, self.l);
        q1.sin() * (m * a + (mh + m) * l) - q2.sin() * (m * b)
    }

    /// Generalized forces of the actuators `(u_st, u_sw)`: the constant hip torque, the
    /// controlled-symmetry law, the virtual gravity and the torso's braking torque (module
    /// doc).
    pub fn actuation<D: Real>(&self, x: &[D; 4]) -> [D; 2] {
        let mut u = [c::<D>(self.hip_torque + self.torso_torque()), c::<D>(-self.hip_torque)];
        if self.virtual_slope != 0.0 {
            let beta = self.virtual_slope;
            let turned = self.gravity_rhs(x[0] + beta, x[1] + beta);
            let plain = self.gravity_rhs(x[0], x[1]);
            u[0] += turned[0] - plain[0];
            u[1] += turned[1] - plain[1];
        }
        if self.virtual_gravity != 0.0 {
            let (m, mh, a, b, l) = (self.m, self.mh, self.a, self.b, self.l);
            let f = self.g * self.virtual_gravity.tan();
            u[0] += x[0].cos() * (f * (m * a + (mh + m) * l));
            u[1] -= x[1].cos() * (f * m * b);
        }
        u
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

impl CompassGait {
    /// The vector field with generalized forces `extra` added to the walker's own actuation:
    /// the hook for torque laws defined outside the walker (`control::Torqued`).
    pub fn field_with<D: Real>(&self, x: &[D; 4], extra: [D; 2]) -> [D; 4] {
        let (mm, r) = self.mass_and_rhs(x);
        let u = self.actuation(x);
        let acc = solve2(mm, [r[0] + u[0] + extra[0], r[1] + u[1] + extra[1]]);
        [x[2], x[3], acc[0], acc[1]]
    }
}

impl HybridModel<4> for CompassGait {
    fn field<D: Real>(&self, _mode: usize, x: &[D; 4]) -> [D; 4] {
        self.field_with(x, [c::<D>(0.0), c::<D>(0.0)])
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
    fn reset<D: Real>(&self, _mode: usize, _guard: usize, x: &[D; 4]) -> [D; 4] {
        if self.pushes() {
            return self.pushoff_reset(x);
        }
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
    fn energy(&self, _mode: usize, x: &[f64; 4]) -> f64 {
        let (mm, _) = self.mass_and_rhs(x);
        let (w1, w2) = (x[2], x[3]);
        let t = 0.5 * (mm[0][0] * w1 * w1 + 2.0 * mm[0][1] * w1 * w2 + mm[1][1] * w2 * w2);
        // heights are measured in the world frame, stance foot at the origin
        t + self.potential(x[0], x[1])
    }
}

impl Walker<4> for CompassGait {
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
    /// Start-of-step states on the heel-strike surface shaped like Goswami's two gaits at
    /// 3 degrees (half inter-leg angle 0.271 and 0.257 rad; rates per unit angle and
    /// `sqrt(g/l)`), scaled to the slope by the small-slope law `alpha ~ gamma^(1/3)`.
    fn gait_seeds(&self) -> Vec<[f64; 4]> {
        let gm = self.gamma;
        let w = (self.g / self.l).sqrt();
        // the virtual slope acts like a real one (module doc)
        // a push-off's work P^2 / 2M spread over a step of about 0.4 l acts like a slope
        let total = self.mh + 2.0 * self.m;
        let work = self.pushoff_work + self.pushoff * self.pushoff / (2.0 * total);
        let push = work / (total * self.g * 0.4 * self.l);
        let effective = (gm + self.virtual_slope + self.virtual_gravity).abs() + push;
        let s = (effective / 0.052_359_877_559_829_89).cbrt().max(0.05);
        let mut seeds = Vec::new();
        // the push-off's slope estimate is rough: try longer steps too
        let scales: &[f64] = if self.pushes() { &[1.0, 1.5, 2.0, 3.0] } else { &[1.0, 0.8, 1.2, 0.65] };
        for spread in scales {
            for (alpha, k1, k2) in [(0.271, 1.29, 0.44), (0.257, 1.50, 0.886), (0.257, 1.35, 1.1)] {
                let a = alpha * s * spread;
                seeds.push([gm - a, gm + a, k1 * a * w, k2 * a * w]);
            }
        }
        seeds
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
        if self.pushes() { self.push_work(pre) } else { 0.0 }
    }
    /// With a push-off: the normal impulses of the heel strike and of the push-off
    /// ([`CompassGait::impact_margins`]) and the push-off's size; none for the passive walker.
    fn impact_columns(&self) -> Vec<String> {
        if !self.pushes() {
            return Vec::new();
        }
        vec![
            "heel-strike normal impulse [N s]".into(),
            "push-off normal impulse [N s]".into(),
            "push-off impulse P [N s]".into(),
        ]
    }
    fn impact_values(&self, _mode: usize, pre: &[f64; 4]) -> Vec<f64> {
        if !self.pushes() {
            return Vec::new();
        }
        let m = self.impact_margins(pre);
        vec![m.heel_strike, m.pushoff, self.pushoff_impulse(pre)]
    }
    fn impact_admissible(&self, pre: &[f64; 4]) -> Option<bool> {
        self.pushes().then(|| self.impact_margins(pre).valid())
    }
    /// `tau (phi_pre - phi_start)` for the hip torque on the inter-leg angle
    /// `phi = theta_st - theta_sw` (the swing leg's forward swing), plus `[V(q) - V(q + beta)]` from start to pre for the
    /// controlled-symmetry law, whose force is the gradient of that potential, plus
    /// `g tan(phi)` times the change of `sum m_i x_i` for the virtual gravity, plus `T_H`
    /// times the stance leg's rotation for the torso (McGeer eq. 17).
    fn swing_work(&self, start: &[f64; 4], pre: &[f64; 4]) -> f64 {
        let hip = self.hip_torque * ((pre[0] - pre[1]) - (start[0] - start[1]));
        let beta = self.virtual_slope;
        let phi = |x: &[f64; 4]| self.potential(x[0], x[1]) - self.potential(x[0] + beta, x[1] + beta);
        let field = self.g * self.virtual_gravity.tan();
        let forward = field * (self.forward_moment(pre[0], pre[1]) - self.forward_moment(start[0], start[1]));
        let torso = self.torso_torque() * (pre[0] - start[0]);
        hip + phi(pre) - phi(start) + forward + torso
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
