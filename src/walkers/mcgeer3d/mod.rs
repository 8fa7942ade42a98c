//! McGeer's three-dimensional straight-legged biped with hip width: McGeer (1991), "Passive
//! dynamic biped catalogue", Sec. 3 and Fig. 12 (the catalogue's 3-D walker).
//!
//! Two straight legs of length `l = 1` and mass `m_leg` each, joined by a hip axle of width
//! `w_hip` with a point mass `m_T` at its middle, walk down a slope `gamma`. The stance leg
//! stands on a point (McGeer's blade feet reduced to a point: no rolling along the foot, no
//! torque about the contact) and is free to yaw `psi`, roll `phi` and pitch `theta_C`; the
//! swing leg swings on a hinge about the axle. Units: leg length, gravity, total mass
//! `2 m_leg + m_T = 1` (time in `sqrt(l/g)`).
//!
//! State: McGeer's seven start-of-step variables with the swing leg's pitch `theta_F` (fixed
//! on the section by the contact condition): `[theta_C, phi, psi, theta_F, omega_x, omega_y,
//! Omega_C, Omega_F]`, where `omega_x`, `omega_y` and `Omega_C` are the stance leg's rotation
//! rates about its own axis, its fore/aft axis and the hip axle, and `Omega_F` the swing
//! leg's rate about the axle. The equations of motion are written out for this chain in
//! `dynamics.rs` and checked against the multibody core on the tree of `tree.rs` (both generic
//! over the scalar, so the stride Jacobian is exact).
//!
//! The step ends when the swing foot reaches the slope ahead of the stance foot; the impact
//! keeps the whole machine's angular momentum about the heel-strike point and the trailing
//! leg's component along the axle about the hip (McGeer's end-of-step conditions), and the
//! reset reflects the state in the sagittal plane, so a fixed point of the stride function
//! is a gait whose every step is the mirror image of the one before (yaw and roll change
//! sign), McGeer's cycle condition.
//!
//! Parameters: `m_leg = 0.4`, `m_T = 0.2`, `c = 0.6` and the roll radius of gyration
//! `r_gyr_y = 0.3` are the catalogue's (the text under eq. 9). The rest of the margin list of
//! Fig. 13 is lost; chosen here: the pitch radius `r_gyr_z = 0.3`, the radius about the leg
//! axis `r_gyr_x = 0.05` (a slender leg), the fore/aft offset `dy = -0.02` (the mass centre
//! "slightly aft of the leg axis", Sec. 3) and the lateral offset `dz = 0`. The slope is
//! Fig. 5's, 3.2 %. With these choices the gait on that slope is shorter than McGeer's
//! (`theta_C = -0.198` at `w_hip = 0`, against his `-0.3`) and pinches off at a fold near
//! `w_hip = 0.114` (docs/walking-3d.md), so the default hip width is 0.05 rather than Fig. 5's
//! 0.15.

mod dynamics;
pub(crate) mod tree;

use super::params::{ParamSpec, Params};
use super::walker::{Joint, Pose3, SCALED, Units, Walker, walker_from_params};
use crate::error::Result;
use crate::hybrid::{Guard, GuardEffect, HybridModel};
use crate::mech::multibody::{Data, Model, energy, forward_kinematics};
use crate::num::Direction;
use crate::real::Real;
pub use dynamics::StanceDynamics;
use nalgebra::Complex;
pub use tree::{build_tree, euler_angles, rotation, stance_rotation, swing_foot};

pub(crate) const fn real(name: &'static str, default: f64, min: f64, max: f64, d: &'static str) -> ParamSpec {
    ParamSpec::closed(name, "", default, (min, max), d)
}

pub(crate) const fn length(
    name: &'static str,
    default: f64,
    min: f64,
    max: f64,
    d: &'static str,
) -> ParamSpec {
    ParamSpec::closed(name, "l", default, (min, max), d)
}

/// McGeer (1991), Sec. 3, eq. 9 and Fig. 5; the chosen values in the module doc.
pub const SPECS: &[ParamSpec] = &[
    length("w_hip", 0.05, 0.0, 1.0, "hip width: the lateral distance between the legs"),
    real(
        "m_leg",
        0.4,
        0.0,
        0.5,
        "mass of each leg (total mass 2 m_leg + m_T = 1); the hip mass is 1 - 2 m_leg",
    ),
    length("c", 0.6, 0.0, 1.0, "axial position of the leg's mass centre from the foot"),
    length(
        "dy",
        -0.02,
        -0.5,
        0.5,
        "fore/aft offset of the leg's mass centre from its axis, positive forward",
    ),
    length(
        "dz",
        0.0,
        -0.5,
        0.5,
        "lateral offset of the leg's mass centre from its axis, positive towards the other leg",
    ),
    length("r_gyr_x", 0.05, 0.0, 1.0, "leg's radius of gyration about its own axis (yaw)"),
    length("r_gyr_y", 0.3, 0.0, 1.0, "leg's radius of gyration about its fore/aft axis (roll)"),
    length("r_gyr_z", 0.3, 0.0, 1.0, "leg's radius of gyration about the hip axle (pitch)"),
    ParamSpec::angle("slope", 0.031_989_084_039_315_11, "ramp slope gamma (Fig. 5: 3.2 %, atan(0.032))"),
];

/// The leg split below which a swing foot at the slope does not count as heel strike: the
/// point foot passes the slope at mid-stride (McGeer's "slightly below ground level").
pub const MIN_SPLIT: f64 = 0.1;

pub(crate) const GUARDS: &[Guard] = &[
    Guard { name: "heel strike", direction: Direction::Falling, effect: GuardEffect::EndStep },
    Guard { name: "hip reached the slope", direction: Direction::Falling, effect: GuardEffect::Fall },
];

/// The geometry and masses, in leg lengths and total mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    pub w_hip: f64,
    pub m_leg: f64,
    pub m_t: f64,
    pub c: f64,
    pub dy: f64,
    pub dz: f64,
    pub r_gyr_x: f64,
    pub r_gyr_y: f64,
    pub r_gyr_z: f64,
    pub slope: f64,
}

impl Geometry {
    /// The geometry from a parameter set holding [`SPECS`]'s names.
    pub fn from_params(params: &Params) -> Self {
        let m_leg = params.get("m_leg");
        Geometry {
            w_hip: params.get("w_hip"),
            m_leg,
            m_t: 1.0 - 2.0 * m_leg,
            c: params.get("c"),
            dy: params.get("dy"),
            dz: params.get("dz"),
            r_gyr_x: params.get("r_gyr_x"),
            r_gyr_y: params.get("r_gyr_y"),
            r_gyr_z: params.get("r_gyr_z"),
            slope: params.get("slope"),
        }
    }
}

/// McGeer's 3-D biped.
#[derive(Clone, Debug)]
pub struct McGeer3d {
    params: Params,
    pub geometry: Geometry,
    stance_tree: Model,
    impact_tree: Model,
    dynamics: StanceDynamics,
}

/// State names, McGeer's (Sec. 3 and Table 2) with the swing pitch.
pub const STATE_NAMES: [&str; 8] =
    ["theta_C", "phi", "psi", "theta_F", "omega_x", "omega_y", "Omega_C", "Omega_F"];

impl McGeer3d {
    pub fn new(params: Params) -> Result<Self> {
        let geometry = Geometry::from_params(&params);
        let stance_tree = build_tree(&geometry, false)?;
        let impact_tree = build_tree(&geometry, true)?;
        let dynamics = StanceDynamics::new(&geometry);
        Ok(McGeer3d { params, geometry, stance_tree, impact_tree, dynamics })
    }

    /// The walker with its defaults changed by `NAME=VALUE` pairs.
    pub fn with(pairs: &[(&str, f64)]) -> Result<Self> {
        let mut p = Params::defaults("mcgeer-3d", SPECS);
        for (k, v) in pairs {
            p.set(k, *v)?;
        }
        Self::new(p)
    }

    /// The tree on the stance foot (`q = (psi, phi, theta_C, theta_F - theta_C)`).
    pub fn stance_tree(&self) -> &Model {
        &self.stance_tree
    }

    /// The tree free in translation that the heel strike's impulse is solved on.
    pub fn impact_tree(&self) -> &Model {
        &self.impact_tree
    }

    /// The vector field from the multibody core on the stance tree: the reference that the
    /// written-out equations of motion the walker integrates (`dynamics.rs`) are checked against.
    pub fn field_from_tree(&self, x: &[f64; 8]) -> [f64; 8] {
        tree::field(&self.stance_tree, x)
    }

    /// The stance tree's `(q, q')` at a state.
    pub fn tree_coordinates(&self, x: &[f64; 8]) -> ([f64; 4], [f64; 4]) {
        tree::tree_coordinates(x)
    }

    /// Angular momentum of the whole machine about the slope-frame point `p`, at a state.
    pub fn angular_momentum_about(&self, x: &[f64; 8], p: [f64; 3]) -> [f64; 3] {
        let (q, v) = tree::tree_coordinates(x);
        let mut d = Data::<f64>::new(&self.stance_tree);
        forward_kinematics(&self.stance_tree, &mut d, &q, &v).expect("tree sizes");
        crate::mech::multibody::angular_momentum_about(&self.stance_tree, &d, p)
    }

    /// The hip's lateral sway: the stance hip's `z` in the slope frame.
    pub fn hip_sway(&self, x: &[f64; 8]) -> f64 {
        tree::stance_hip(x)[2] + 0.5 * self.geometry.w_hip * tree::stance_rotation(x[2], x[1], x[0])[2][2]
    }

    /// The swing foot in the slope frame.
    pub fn swing_foot(&self, x: &[f64; 8]) -> [f64; 3] {
        tree::swing_foot(self.geometry.w_hip, x)
    }

    /// McGeer's eq. 9: the roll mode's inverted-pendulum rate, normalised by `sqrt(g/l)`,
    /// `sigma = sqrt((2 m_leg c + m_T) / (2 m_leg (c^2 + r_gyr_y^2) + m_T))`.
    pub fn roll_sigma(&self) -> f64 {
        let g = &self.geometry;
        ((2.0 * g.m_leg * g.c + g.m_t) / (2.0 * g.m_leg * (g.c * g.c + g.r_gyr_y * g.r_gyr_y) + g.m_t)).sqrt()
    }

    /// McGeer's eq. 14: the yaw excursion that balances the swing leg's unsupported weight by
    /// the centrifugal torque of the turn, `w_hip / 2 tau0^2 / (4 alpha0) / (2 m_leg c + m_T)`,
    /// for step period `tau0` and stance pitch excursion `alpha0`.
    pub fn yaw_amplitude(&self, tau0: f64, alpha0: f64) -> f64 {
        let g = &self.geometry;
        0.5 * g.w_hip * tau0 * tau0 / (4.0 * alpha0) / (2.0 * g.m_leg * g.c + g.m_t)
    }

    /// A start state on the section from the stance pitch, with both feet on the slope:
    /// `theta_F = -theta_C` when yaw and roll are zero and `w_hip = 0`; otherwise the swing
    /// pitch that puts the swing foot at the slope, by Newton's method.
    pub fn swing_pitch_on_slope(&self, x: &[f64; 8]) -> f64 {
        let mut y = *x;
        if y[3] == 0.0 {
            y[3] = -y[0];
        }
        for _ in 0..30 {
            let h = self.swing_foot(&y)[1];
            let mut z = y;
            z[3] += 1e-7;
            let dh = (self.swing_foot(&z)[1] - h) / 1e-7;
            if dh == 0.0 || !dh.is_finite() {
                break;
            }
            y[3] -= h / dh;
            if h.abs() < 1e-14 {
                break;
            }
        }
        y[3]
    }
}

impl HybridModel<8> for McGeer3d {
    fn field<D: Real>(&self, _mode: usize, x: &[D; 8]) -> [D; 8] {
        self.dynamics.field(x)
    }
    fn guards(&self, _mode: usize) -> &'static [Guard] {
        GUARDS
    }
    fn guard<D: Real>(&self, _mode: usize, guard: usize, x: &[D; 8]) -> D {
        match guard {
            0 => tree::swing_foot(self.geometry.w_hip, x)[1],
            _ => tree::stance_hip(x)[1],
        }
    }
    fn guard_enabled(&self, _mode: usize, guard: usize, x: &[f64; 8]) -> bool {
        guard != 0 || x[0] - x[3] > MIN_SPLIT
    }
    fn reset<D: Real>(&self, _mode: usize, _guard: usize, x: &[D; 8]) -> [D; 8] {
        tree::heel_strike(&self.impact_tree, x)
    }
    fn energy(&self, _mode: usize, x: &[f64; 8]) -> f64 {
        let (q, v) = tree::tree_coordinates(x);
        let mut d = Data::<f64>::new(&self.stance_tree);
        match forward_kinematics(&self.stance_tree, &mut d, &q, &v) {
            Ok(()) => energy(&self.stance_tree, &d),
            Err(_) => f64::NAN,
        }
    }
}

impl Walker<8> for McGeer3d {
    walker_from_params!("mcgeer-3d", SCALED);
    fn state_names(&self) -> [&'static str; 8] {
        STATE_NAMES
    }
    /// McGeer's pitch rates: Omega_C of the stance leg, Omega_F between the legs.
    fn rate_of(&self, i: usize) -> Option<usize> {
        match i {
            0 => Some(6),
            3 => Some(7),
            _ => None,
        }
    }
    fn state_units(&self) -> [&'static str; 8] {
        ["rad", "rad", "rad", "rad", "1/sqrt(l/g)", "1/sqrt(l/g)", "1/sqrt(l/g)", "1/sqrt(l/g)"]
    }
    fn sign_convention(&self) -> &'static str {
        "pitch angles from the slope normal, positive leaning forward (downhill); yaw about the slope \
         normal and roll about the forward axis, positive turning towards and leaning towards the swing \
         leg's side; rates about the stance leg's own axes (omega_x along the leg, omega_y fore/aft, \
         Omega_C and Omega_F about the hip axle, positive pitching forward); each step is reflected \
         so the swing leg is always on the right"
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
    /// The swing foot's advance down the fall line at heel strike (the potential energy's datum
    /// moves by this times `sin(slope)`).
    fn step_length(&self, pre: &[f64; 8]) -> f64 {
        self.swing_foot(pre)[0]
    }
    /// Sagittal starts (yaw and roll zero) at the scale of the gaits on the slope (the compass
    /// gait's starts and a longer, slower one), McGeer's
    /// starting point for narrow hips (Sec. 3); with hip width, the same with the yaw of eq. 14
    /// for a step of period 2.9 (the 2-D gait's).
    fn gait_seeds(&self) -> Vec<[f64; 8]> {
        let s = (self.geometry.slope.abs() / 0.032).cbrt().max(0.05);
        let mut seeds = Vec::new();
        for (alpha, k1, k2) in
            [(0.12, 1.2, -0.2), (0.271, 1.29, 0.44), (0.257, 1.50, 0.886), (0.257, 1.35, 1.1)]
        {
            let a = alpha * s;
            let mut x = [-a, 0.0, 0.0, 0.0, 0.0, 0.0, k1 * a, k2 * a];
            x[3] = self.swing_pitch_on_slope(&x);
            seeds.push(x);
            if self.geometry.w_hip > 0.0 {
                x[2] = self.yaw_amplitude(2.9, 0.18 * s);
                x[3] = self.swing_pitch_on_slope(&x);
                seeds.push(x);
            }
        }
        seeds
    }
    fn step_time_limit(&self) -> f64 {
        10.0
    }
    fn mass_points<D: Real>(&self, x: &[D; 8]) -> Vec<(f64, [D; 2])> {
        let g = &self.geometry;
        let r_c = tree::stance_rotation(x[2], x[1], x[0]);
        let r_f =
            crate::mech::multibody::spatial::mat_mul(&r_c, &tree::rotation([0.0, 0.0, -1.0], x[3] - x[0]));
        let at = |r: &[[D; 3]; 3], p: [f64; 3]| -> [D; 3] {
            crate::mech::multibody::spatial::mul(r, crate::mech::multibody::spatial::lift(p))
        };
        let stance = at(&r_c, [g.dy, g.c, g.dz]);
        let hip = at(&r_c, [0.0, 1.0, 0.5 * g.w_hip]);
        let top = at(&r_c, [0.0, 1.0, g.w_hip]);
        let swing_rel = at(&r_f, [g.dy, g.c - 1.0, -g.dz]);
        let swing = std::array::from_fn::<D, 3, _>(|k| top[k] + swing_rel[k]);
        vec![(g.m_leg, [stance[0], stance[1]]), (g.m_t, [hip[0], hip[1]]), (g.m_leg, [swing[0], swing[1]])]
    }
    /// Side view (slope frame `x`, `y`): stance foot, stance hip, swing hip, swing foot.
    fn pose(&self, x: &[f64; 8]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let r_c = tree::stance_rotation(x[2], x[1], x[0]);
        let top = crate::mech::multibody::spatial::mul(&r_c, [0.0, 1.0, self.geometry.w_hip]);
        let hip = tree::stance_hip(x);
        let foot = self.swing_foot(x);
        let pts = vec![
            Joint { name: "stance foot", at: [0.0, 0.0] },
            Joint { name: "stance hip", at: [hip[0], hip[1]] },
            Joint { name: "swing hip", at: [top[0], top[1]] },
            Joint { name: "swing foot", at: [foot[0], foot[1]] },
        ];
        (pts, &[(0, 1), (1, 2), (2, 3)])
    }
    /// The side view's joints in 3-D, from the tree's kinematics: the stance hip `R_C (0, 1,
    /// 0)`, the swing hip `R_C (0, 1, w_hip)` and the swing foot.
    fn pose_3d(&self, x: &[f64; 8]) -> Option<Pose3> {
        let r_c = tree::stance_rotation(x[2], x[1], x[0]);
        let top = crate::mech::multibody::spatial::mul(&r_c, [0.0, 1.0, self.geometry.w_hip]);
        let pts = vec![
            Joint { name: "stance foot", at: [0.0; 3] },
            Joint { name: "stance hip", at: tree::stance_hip(x) },
            Joint { name: "swing hip", at: top },
            Joint { name: "swing foot", at: self.swing_foot(x) },
        ];
        Some((pts, &[(0, 1), (1, 2), (2, 3)]))
    }
    fn complete_on_section(&self, x: &mut [f64; 8], given: &[bool; 8]) {
        if !given[3] {
            x[3] = 0.0;
            x[3] = self.swing_pitch_on_slope(x);
        }
    }
    fn sample_columns(&self) -> Vec<String> {
        vec!["hip_sway [l]".into(), "swing_foot_height [l]".into()]
    }
    fn sample_values(&self, _mode: usize, x: &[f64; 8]) -> Vec<f64> {
        vec![self.hip_sway(x), self.swing_foot(x)[1]]
    }
    fn eigen_names(&self, modes: &[(Complex<f64>, &[Complex<f64>])]) -> Vec<String> {
        modes.iter().map(|(z, v)| mode_name(*z, v)).collect()
    }
}

/// A multiplier named by where its eigenvector lies: `sagittal` when its yaw, roll and their
/// rates vanish, `lateral` when its pitch parts do; a lateral multiplier outside the unit
/// circle on the real axis is McGeer's spiral (`z` > 1 in magnitude, roll and yaw growing
/// together), one on the unit circle (to 1e-6) neutral, a zero one the section's constraint.
pub(crate) fn mode_name(z: Complex<f64>, v: &[Complex<f64>]) -> String {
    if z.norm() < 1e-9 {
        return "section".into();
    }
    let part = |idx: &[usize]| idx.iter().map(|&i| v[i].norm()).fold(0.0, f64::max);
    let lateral = part(&[1, 2, 4, 5]);
    let sagittal = part(&[0, 3, 6, 7]);
    if lateral < 1e-6 * sagittal {
        "sagittal".into()
    } else if sagittal < 1e-6 * lateral {
        if (z.norm() - 1.0).abs() < 1e-6 {
            "neutral".into()
        } else if z.im == 0.0 && z.norm() > 1.0 {
            "spiral".into()
        } else {
            "lateral".into()
        }
    } else {
        "coupled".into()
    }
}
