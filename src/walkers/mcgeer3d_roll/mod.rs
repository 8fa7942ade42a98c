//! McGeer's 3-D biped with roll-spring hips: McGeer (1991), "Passive dynamic biped
//! catalogue", Sec. 3, end: "install roll joints at the top of each leg ... stiff torsional
//! springs", which adds four modes to the rigid model's seven, and "one could stabilise the
//! cycle by varying the equilibrium positions of the roll springs".
//!
//! The walker is `mcgeer-3d` (its geometry, masses, slope and point foot; `mcgeer3d/mod.rs`)
//! with each hip a universal joint: pitch about the axle, then roll about the leg's own
//! fore/aft axis, held by a torsional spring of stiffness `k_roll` (in `M g l` per radian) and
//! damping `c_roll` about an equilibrium angle (`tree.rs`). Positive roll at either hip is
//! abduction (the foot outward). The hip mass `m_T` is a point at the axle's middle; the axle
//! pitches with the stance leg. With the roll angles held at zero it is `mcgeer-3d`.
//!
//! State: `mcgeer-3d`'s eight, then the hip roll angles and their rates, `[theta_C, phi, psi,
//! theta_F, omega_x, omega_y, Omega_C, Omega_F, beta_C, beta_F, beta_C', beta_F']`, where
//! `Omega_F - Omega_C` is the swing hip's pitch rate; on the section (swing foot on the slope)
//! that is eleven free variables, so eleven multipliers besides the section's zero.
//!
//! The springs' equilibria belong to the hips' roles in the step: `beta0_C` at the stance hip,
//! and at the swing hip the angle that aims the swing foot at the lateral placement
//! `step_width` from the stance foot with the stance leg and axle upright in roll,
//! `step_width = w_hip + sin(beta0_F)`. Both are step-to-step inputs (`ambler control
//! --input beta0_C,step_width`): a hip's equilibrium switches with its role at heel strike, so
//! when `beta0_C` differs from `beta0_F` the spring energy jumps there (work done by whatever
//! sets the equilibria).
//!
//! Heel strike and the leg swap are in `impact.rs`; the stance dynamics come from the
//! multibody core on the tree, generic over the scalar so the stride Jacobian is exact.

mod impact;
mod modes;
mod seeds;
pub mod tree;

use super::mcgeer3d::{self, GUARDS, Geometry, MIN_SPLIT, length, real};
use super::params::{ParamSpec, Params};
use super::walker::{Joint, Pose3, SCALED, Units, Walker, walker_from_params};
use crate::error::{AmblerError, Result};
use crate::hybrid::{Guard, HybridModel};
use crate::mech::multibody::{Data, Model, forward_kinematics};
use crate::real::Real;
use nalgebra::Complex;
pub use tree::Springs;

/// The roll springs' parameters, after `mcgeer-3d`'s.
const ROLL_SPECS: [ParamSpec; 4] = [
    ParamSpec::closed("k_roll", "M g l/rad", 20.0, (0.5, 1.0e6), "stiffness of each hip's roll spring"),
    ParamSpec::closed("c_roll", "M sqrt(g l^3)/rad", 0.5, (0.0, 100.0), "damping of each hip's roll spring"),
    real("beta0_C", 0.0, -0.5, 0.5, "stance hip's roll-spring equilibrium [rad], positive abducting"),
    length(
        "step_width",
        0.05,
        -0.5,
        1.5,
        "lateral foot placement the swing hip's spring aims at: beta0_F = asin(step_width - w_hip)",
    ),
];

const N_SPECS: usize = mcgeer3d::SPECS.len() + ROLL_SPECS.len();

const ALL_SPECS: [ParamSpec; N_SPECS] = {
    let mut out = [ROLL_SPECS[0]; N_SPECS];
    let mut i = 0;
    while i < mcgeer3d::SPECS.len() {
        out[i] = mcgeer3d::SPECS[i];
        i += 1;
    }
    let mut j = 0;
    while j < ROLL_SPECS.len() {
        out[i + j] = ROLL_SPECS[j];
        j += 1;
    }
    out
};

/// `mcgeer-3d`'s parameters and the roll springs'.
pub const SPECS: &[ParamSpec] = &ALL_SPECS;

/// The largest swing-spring equilibrium `|step_width - w_hip|` (`|sin beta0_F|`) allowed.
pub const MAX_SPLAY: f64 = 0.5;

/// State names: `mcgeer-3d`'s and the hip roll angles with their rates.
pub const STATE_NAMES: [&str; 12] = [
    "theta_C",
    "phi",
    "psi",
    "theta_F",
    "omega_x",
    "omega_y",
    "Omega_C",
    "Omega_F",
    "beta_C",
    "beta_F",
    "beta_C_dot",
    "beta_F_dot",
];

/// McGeer's 3-D biped with roll-spring hips.
#[derive(Clone, Debug)]
pub struct McGeer3dRoll {
    params: Params,
    /// `mcgeer-3d`'s parameters at the same values.
    rigid_params: Params,
    pub geometry: Geometry,
    pub springs: Springs,
    stance_tree: Model,
    impact_tree: Model,
}

impl McGeer3dRoll {
    pub fn new(params: Params) -> Result<Self> {
        let geometry = Geometry::from_params(&params);
        if geometry.w_hip <= 0.0 {
            return Err(AmblerError::OutOfRange {
                name: "w_hip".into(),
                value: geometry.w_hip,
                range: "(0, 1] (at w_hip = 0 the two hips' roll axes meet when the legs pass, and the \
                        mass matrix is singular)"
                    .into(),
            });
        }
        let splay = params.get("step_width") - geometry.w_hip;
        if splay.abs() > MAX_SPLAY {
            return Err(AmblerError::OutOfRange {
                name: "step_width".into(),
                value: params.get("step_width"),
                range: format!(
                    "[w_hip - {MAX_SPLAY}, w_hip + {MAX_SPLAY}] = [{}, {}] (the swing spring's equilibrium \
                     beta0_F = asin(step_width - w_hip))",
                    geometry.w_hip - MAX_SPLAY,
                    geometry.w_hip + MAX_SPLAY
                ),
            });
        }
        let springs = Springs {
            k: params.get("k_roll"),
            c: params.get("c_roll"),
            beta0: [params.get("beta0_C"), splay.asin()],
        };
        let mut rigid_params = Params::defaults("mcgeer-3d", mcgeer3d::SPECS);
        for spec in mcgeer3d::SPECS {
            rigid_params.set(spec.name, params.get(spec.name))?;
        }
        let stance_tree = tree::build_tree(&geometry, false)?;
        let impact_tree = tree::build_tree(&geometry, true)?;
        Ok(McGeer3dRoll { params, rigid_params, geometry, springs, stance_tree, impact_tree })
    }

    /// The walker with its defaults changed by `NAME=VALUE` pairs.
    pub fn with(pairs: &[(&str, f64)]) -> Result<Self> {
        let mut p = Params::defaults("mcgeer-3d-roll", SPECS);
        for (k, v) in pairs {
            p.set(k, *v)?;
        }
        Self::new(p)
    }

    /// The tree on the stance foot (`q = (psi, phi, theta_C, beta_C, q_rel, beta_F)`).
    pub fn stance_tree(&self) -> &Model {
        &self.stance_tree
    }

    /// The tree free in translation that the heel strike's impulse is solved on.
    pub fn impact_tree(&self) -> &Model {
        &self.impact_tree
    }

    /// The stance tree's `(q, q')` at a state.
    pub fn tree_coordinates(&self, x: &[f64; 12]) -> ([f64; 6], [f64; 6]) {
        tree::tree_coordinates(x)
    }

    /// The core's workspace after the kinematics at a state, for momenta and point velocities.
    pub fn kinematics(&self, x: &[f64; 12]) -> Data<f64> {
        let (q, v) = tree::tree_coordinates(x);
        let mut d = Data::<f64>::new(&self.stance_tree);
        forward_kinematics(&self.stance_tree, &mut d, &q, &v).expect("tree sizes");
        d
    }

    /// Angular momentum of the whole machine about the slope-frame point `p`, at a state.
    pub fn angular_momentum_about(&self, x: &[f64; 12], p: [f64; 3]) -> [f64; 3] {
        crate::mech::multibody::angular_momentum_about(&self.stance_tree, &self.kinematics(x), p)
    }

    /// The heel strike's reset: the impulse, the leg swap and the reflection.
    pub fn heel_strike(&self, x: &[f64; 12]) -> [f64; 12] {
        impact::heel_strike(&self.impact_tree, x)
    }

    /// The points of the machine in the slope frame.
    pub fn points(&self, x: &[f64; 12]) -> tree::Points<f64> {
        tree::points(self.geometry.w_hip, x)
    }

    /// The swing foot in the slope frame.
    pub fn swing_foot(&self, x: &[f64; 12]) -> [f64; 3] {
        self.points(x).swing_foot
    }

    /// The hip's lateral sway: the hip mass's `z` in the slope frame.
    pub fn hip_sway(&self, x: &[f64; 12]) -> f64 {
        self.points(x).hip_mass[2]
    }

    /// Kinetic, gravitational and spring energy.
    pub fn total_energy(&self, x: &[f64; 12]) -> f64 {
        tree::energy_of(&self.stance_tree, &self.springs, x)
    }
}

impl HybridModel<12> for McGeer3dRoll {
    fn field<D: Real>(&self, _mode: usize, x: &[D; 12]) -> [D; 12] {
        tree::field(&self.stance_tree, &self.springs, x)
    }
    fn guards(&self, _mode: usize) -> &'static [Guard] {
        GUARDS
    }
    fn guard<D: Real>(&self, _mode: usize, guard: usize, x: &[D; 12]) -> D {
        let p = tree::points(self.geometry.w_hip, x);
        match guard {
            0 => p.swing_foot[1],
            _ => p.stance_hip[1],
        }
    }
    fn guard_enabled(&self, _mode: usize, guard: usize, x: &[f64; 12]) -> bool {
        guard != 0 || x[0] - x[3] > MIN_SPLIT
    }
    fn reset<D: Real>(&self, _mode: usize, _guard: usize, x: &[D; 12]) -> [D; 12] {
        impact::heel_strike(&self.impact_tree, x)
    }
    fn energy(&self, _mode: usize, x: &[f64; 12]) -> f64 {
        self.total_energy(x)
    }
    /// The dampers' power, `-c_roll (beta_C'^2 + beta_F'^2)`, so that the energy they take
    /// enters the stride's balance.
    fn actuator_power(&self, _mode: usize, x: &[f64; 12]) -> Option<f64> {
        (self.springs.c > 0.0).then(|| -self.springs.c * (x[10] * x[10] + x[11] * x[11]))
    }
}

impl Walker<12> for McGeer3dRoll {
    walker_from_params!("mcgeer-3d-roll", SCALED);
    fn state_names(&self) -> [&'static str; 12] {
        STATE_NAMES
    }
    /// McGeer's pitch rates, and each roll angle's rate.
    fn rate_of(&self, i: usize) -> Option<usize> {
        match i {
            0 => Some(6),
            3 => Some(7),
            8 => Some(10),
            9 => Some(11),
            _ => None,
        }
    }
    fn state_units(&self) -> [&'static str; 12] {
        let rate = "1/sqrt(l/g)";
        ["rad", "rad", "rad", "rad", rate, rate, rate, rate, "rad", "rad", rate, rate]
    }
    fn sign_convention(&self) -> &'static str {
        "as mcgeer-3d (pitch from the slope normal, positive leaning forward; yaw about the slope \
         normal and roll about the forward axis, positive towards the swing leg's side; rates about \
         the stance leg's own axes; each step reflected so the swing leg is on the right); hip roll \
         angles about each leg's fore/aft axis, positive abducting (the foot away from the other leg)"
    }
    fn slope(&self) -> f64 {
        self.geometry.slope
    }
    fn weight(&self) -> f64 {
        1.0
    }
    fn gravity(&self) -> f64 {
        1.0
    }
    fn step_length(&self, pre: &[f64; 12]) -> f64 {
        self.swing_foot(pre)[0]
    }
    /// `mcgeer-3d`'s gaits at the same geometry with the springs' static deflections
    /// (`seeds.rs`).
    fn gait_seeds(&self) -> Vec<[f64; 12]> {
        self.seeds()
    }
    fn step_time_limit(&self) -> f64 {
        10.0
    }
    fn mass_points<D: Real>(&self, x: &[D; 12]) -> Vec<(f64, [D; 2])> {
        let g = &self.geometry;
        let p = tree::points(g.w_hip, x);
        let [r_c, _, _, r_f] = tree::frames(x);
        use crate::mech::multibody::spatial::{add, lift, mul};
        let stance = mul(&r_c, lift([g.dy, g.c, g.dz]));
        let swing = add(p.swing_hip, mul(&r_f, lift([g.dy, g.c - 1.0, -g.dz])));
        vec![
            (g.m_leg, [stance[0], stance[1]]),
            (g.m_t, [p.hip_mass[0], p.hip_mass[1]]),
            (g.m_leg, [swing[0], swing[1]]),
        ]
    }
    /// Side view (slope frame `x`, `y`): stance foot, stance hip, swing hip, swing foot.
    fn pose(&self, x: &[f64; 12]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let p = self.points(x);
        let pts = vec![
            Joint { name: "stance foot", at: [0.0, 0.0] },
            Joint { name: "stance hip", at: [p.stance_hip[0], p.stance_hip[1]] },
            Joint { name: "swing hip", at: [p.swing_hip[0], p.swing_hip[1]] },
            Joint { name: "swing foot", at: [p.swing_foot[0], p.swing_foot[1]] },
        ];
        (pts, &[(0, 1), (1, 2), (2, 3)])
    }
    /// The side view's joints in 3-D, from the tree's kinematics (`tree::points`): the axle's
    /// ends roll with the stance hip's spring, the swing foot with both springs.
    fn pose_3d(&self, x: &[f64; 12]) -> Option<Pose3> {
        let p = self.points(x);
        let pts = vec![
            Joint { name: "stance foot", at: [0.0; 3] },
            Joint { name: "stance hip", at: p.stance_hip },
            Joint { name: "swing hip", at: p.swing_hip },
            Joint { name: "swing foot", at: p.swing_foot },
        ];
        Some((pts, &[(0, 1), (1, 2), (2, 3)]))
    }
    /// A stride on the general core takes about 12 ms and a gait search 12 s, so the report's
    /// slope continuation would take many minutes.
    fn report_slope_sweep(&self) -> bool {
        false
    }
    fn complete_on_section(&self, x: &mut [f64; 12], given: &[bool; 12]) {
        if !given[3] {
            x[3] = 0.0;
            x[3] = self.swing_pitch_on_slope(x);
        }
    }
    fn sample_columns(&self) -> Vec<String> {
        vec!["hip_sway [l]".into(), "swing_foot_height [l]".into(), "feet_lateral_gap [l]".into()]
    }
    fn sample_values(&self, _mode: usize, x: &[f64; 12]) -> Vec<f64> {
        let p = self.points(x);
        vec![p.hip_mass[2], p.swing_foot[1], p.swing_foot[2]]
    }
    fn eigen_names(&self, modes: &[(Complex<f64>, &[Complex<f64>])]) -> Vec<String> {
        modes.iter().map(|(z, v)| modes::mode_name(*z, v)).collect()
    }
}
