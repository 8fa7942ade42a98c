//! A walker described by a file and run by the generic multibody algorithms of [`crate::mech`].
//!
//! Phases: a straight-legged walker has one (`stance`); a kneed walker has two, `knee free`
//! (the swing knee swings free, the stance knee is held straight by its stop) and
//! `knee locked` after knee strike. Guards, each named and directed: heel strike (the swing
//! foot's lowest point reaches the slope, ahead of the stance foot: the mid-stance scuff of a
//! straight-legged walker is ignored, as in McGeer 1990 and Garcia 1998), knee strike, and the
//! validity checks, which end the run as a fall when they fail: the hip reaches the ground,
//! the stance foot's normal force reaches zero (it would lift off), the friction needed
//! reaches the coefficient (it would slip), the stance knee's locking torque reaches zero (it
//! would buckle), the swing foot strikes before its knee locks, or the trailing foot would
//! not leave the ground at heel strike.
//!
//! The walker is a [`MechPlant`], the passive mechanism, driven through its input ports
//! (`ports.rs`: generalized forces on its coordinates, a world impulse at the hip before the
//! collision) by the actuators its file names ([`FileDrive`], `drive.rs`): the torso's PD hold
//! (`[torso]`, `control::TorsoPd`), the hip torque law (`[hip_control]`, Asano's energy
//! constraint, `mech::HipControl`) and the toe-off push-off on the trailing foot just before
//! each heel strike (`[pushoff]`, `control::PushoffImpulse`, its direction and work from
//! `mech/pushoff.rs`). The validity checks see the actuators' forces and impulses.

use super::input::{ForceInput, ImpulseInput, Impulses, SeedHint};
use super::params::Params;
use super::walker::{Joint, SCALED, SI, Units, Walker};
use super::walker_file::{Validity, WalkerFile};
use crate::control::Actuated;
use crate::error::{AmblerError, Result};
use crate::hybrid::HybridModel;
use crate::mech::{self, HipControl, MAX_LINKS, Model, Point, Pushoff};
use crate::real::{Real, c};
use nalgebra::Complex;
use std::sync::Arc;

mod drive;
mod hybrid;
mod ports;

pub use drive::FileDrive;

const NAMES_STRAIGHT: [&str; 4] = ["theta_st", "theta_sw", "theta_st_dot", "theta_sw_dot"];
const NAMES_TORSO: [&str; 6] =
    ["theta_st", "theta_sw", "theta_t", "theta_st_dot", "theta_sw_dot", "theta_t_dot"];
const NAMES_KNEED: [&str; 6] =
    ["theta_st", "theta_th", "theta_sh", "theta_st_dot", "theta_th_dot", "theta_sh_dot"];
const NAMES_KNEED_TORSO: [&str; 8] = [
    "theta_st",
    "theta_th",
    "theta_sh",
    "theta_t",
    "theta_st_dot",
    "theta_th_dot",
    "theta_sh_dot",
    "theta_t_dot",
];
const JOINTS_STRAIGHT: [&str; 6] = ["stance foot", "hip", "swing foot", "hip", "hip", "torso top"];
const JOINTS_KNEED: [&str; 10] = [
    "stance foot",
    "stance knee",
    "stance knee",
    "hip",
    "swing knee",
    "hip",
    "swing foot",
    "swing knee",
    "hip",
    "torso top",
];
const PAIRS: [(usize, usize); 5] = [(0, 1), (2, 3), (4, 5), (6, 7), (8, 9)];

/// A walker from a walker file, with an `N`-dimensional state: its mechanism driven by the
/// actuators the file names.
pub type MechWalker<const N: usize> = Actuated<MechPlant<N>, FileDrive>;

impl<const N: usize> MechWalker<N> {
    /// Build from a parsed file and parameter values; `N` must be the file's dimension.
    pub fn new(file: Arc<WalkerFile>, params: Params) -> Result<Self> {
        let base = MechPlant::new(file, params)?;
        let law = FileDrive::of(&base);
        Ok(Actuated { base, law })
    }

    /// The walker with the file's default parameters.
    pub fn with_defaults(file: Arc<WalkerFile>) -> Result<Self> {
        let p = Params::defaults(file.name, file.specs);
        Self::new(file, p)
    }
}

/// A walker file's mechanism, without the actuators that act through its input ports. The
/// torso's gains (`model.torso`), the hip law (`model.hip_control`) and the push-off
/// (`pushoff`) are the file's description of its actuators, which [`FileDrive`] applies; the
/// plant's own dynamics are passive.
#[derive(Clone, Debug)]
pub struct MechPlant<const N: usize> {
    file: Arc<WalkerFile>,
    params: Params,
    pub model: Model,
    pub validity: Validity,
    /// The push-off, if the file has one and its impulse is not zero.
    pub pushoff: Option<Pushoff>,
    /// For each coordinate, the link its generalized force acts on: of the links it turns, the
    /// one nearest the hip (the stance thigh for a kneed stance leg), as a hip or torso
    /// torque does.
    force_link: [usize; mech::MAX_COORDS],
}

impl<const N: usize> MechPlant<N> {
    /// Build from a parsed file and parameter values; `N` must be the file's dimension.
    pub fn new(file: Arc<WalkerFile>, params: Params) -> Result<Self> {
        if file.dim != N {
            return Err(AmblerError::StateSizeMismatch {
                origin: file.origin.clone(),
                dim: file.dim,
                expected: N,
            });
        }
        let (spec, validity) = file.evaluate(&params)?;
        let pushoff = file.pushoff(&params)?.filter(|p| p.impulse != 0.0);
        let mut model = Model::legged(&spec);
        if let Some(h) = file.hip_law(&params)? {
            model.hip_control = Some(HipControl::energy_constraint(&model, h.virtual_slope, h.max_torque));
        }
        let mut force_link = [0; mech::MAX_COORDS];
        for k in 0..model.nl() {
            force_link[model.angle_of[k]] = k;
        }
        Ok(MechPlant { file, params, model, validity, pushoff, force_link })
    }

    pub fn file(&self) -> &WalkerFile {
        &self.file
    }

    /// The sum of the `(a, b)` terms of a point.
    fn offset<D: Real>(&self, x: &[D; N], pt: &Point) -> [D; 2] {
        mech::relative_position(&self.model, x, pt)
    }

    /// Height of the swing foot's lowest point above the slope, and how far its arc centre
    /// is ahead of the stance foot's, along the slope.
    pub fn swing_foot<D: Real>(&self, x: &[D; N]) -> (D, D) {
        let (t, n) = mech::slope_axes(&self.model);
        let s = self.offset(x, &self.model.swing_foot);
        (s[0] * n[0] + s[1] * n[1], s[0] * t[0] + s[1] * t[1])
    }

    /// The applied generalized forces `u` on the coordinates as torques on the link angles
    /// (each coordinate's on its link nearest the hip), for [`mech::motion_with`].
    pub fn link_torques<D: Real>(&self, u: &[D]) -> [D; MAX_LINKS] {
        let mut q = [c::<D>(0.0); MAX_LINKS];
        for (i, &ui) in u.iter().enumerate() {
            q[self.force_link[i]] = ui;
        }
        q
    }

    /// Ground reaction force (tangential forward, normal) on the stance foot, with the applied
    /// forces `u` on the coordinates (empty: the passive mechanism).
    pub fn ground_reaction<D: Real>(&self, mode: usize, x: &[D; N], u: &[D]) -> [D; 2] {
        let m = mech::motion_with(&self.model, mode, x, &self.link_torques(u));
        let f = mech::ground_force(&self.model, mode, &m);
        let (t, n) = mech::slope_axes(&self.model);
        [f[0] * t[0] + f[1] * t[1], f[0] * n[0] + f[1] * n[1]]
    }

    /// The stance knee's locking torque (> 0: the stop holds the knee straight), with the
    /// applied forces `u`.
    pub fn stance_knee_torque<D: Real>(&self, mode: usize, x: &[D; N], u: &[D]) -> D {
        match self.model.knees {
            Some(k) => {
                let d = mech::accelerations_with(&self.model, mode, x, &self.link_torques(u));
                -mech::joint_torque_residual(&self.model, mode, &d, k.stance_thigh)
            }
            None => c(f64::NAN),
        }
    }

    /// The swing knee's locking torque in the knee-locked phase (NaN while it swings free),
    /// with the applied forces `u`.
    pub fn swing_knee_torque(&self, mode: usize, x: &[f64; N], u: &[f64]) -> f64 {
        match self.model.knees {
            Some(k) if mode == 1 => {
                let d = mech::accelerations_with(&self.model, mode, x, &self.link_torques(u));
                mech::joint_torque_residual(&self.model, mode, &d, k.swing_shank)
            }
            _ => f64::NAN,
        }
    }

    /// Heel strike from `mode`, with the world impulse `push` at the hip in the same instant
    /// (a push-off) if there is one.
    pub fn heel_strike<D: Real>(
        &self,
        mode: usize,
        x: &[D; N],
        push: Option<[D; 2]>,
    ) -> ([D; N], mech::ImpactResult<D>) {
        match push {
            Some(p) => mech::heel_strike_pushed(&self.model, mode, x, Some((&self.model.hip, p))),
            None => mech::heel_strike(&self.model, mode, x),
        }
    }

    fn lifts_off(&self, mode: usize, x: &[f64; N], push: Option<[f64; 2]>) -> bool {
        let (_, r) = self.heel_strike(mode, x, push);
        r.trailing_normal_velocity > 0.0 && r.impulse_normal(&self.model) > 0.0
    }

    fn force_unit(&self) -> &'static str {
        if self.file.scaled { "M g" } else { "N" }
    }

    /// The unit of a torque.
    pub fn torque_unit(&self) -> &'static str {
        if self.file.scaled { "M g l" } else { "N m" }
    }

    /// The last mode, the one that ends at heel strike.
    fn impact_mode(&self) -> usize {
        self.mode_names().len() - 1
    }
}

impl<D: Real> mech::ImpactResult<D> {
    /// Normal component of the heel-strike impulse.
    pub fn impulse_normal(&self, model: &Model) -> D {
        let (_, n) = mech::slope_axes(model);
        self.impulse[0] * n[0] + self.impulse[1] * n[1]
    }
}

impl<const N: usize> Walker<N> for MechPlant<N> {
    fn name(&self) -> &'static str {
        self.file.name
    }
    fn with_param(&self, name: &str, value: f64) -> Result<Self> {
        let mut p = self.params.clone();
        p.set(name, value)?;
        Self::new(self.file.clone(), p)
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn units(&self) -> Units {
        if self.file.scaled { SCALED } else { SI }
    }
    fn sign_convention(&self) -> &'static str {
        "each link's angle from the vertical, of its axis from the foot side to the hip side (the torso's from the hip up), positive leaning forward (down the slope)"
    }
    fn state_names(&self) -> [&'static str; N] {
        let names: &[&str] = match (self.model.knees.is_some(), self.model.torso.is_some()) {
            (false, false) => &NAMES_STRAIGHT,
            (false, true) => &NAMES_TORSO,
            (true, false) => &NAMES_KNEED,
            (true, true) => &NAMES_KNEED_TORSO,
        };
        names.try_into().expect("state names match the dimension")
    }
    fn state_units(&self) -> [&'static str; N] {
        let rate = if self.file.scaled { "rad/sqrt(l/g)" } else { "rad/s" };
        std::array::from_fn(|i| if i < N / 2 { "rad" } else { rate })
    }
    fn slope(&self) -> f64 {
        self.model.slope
    }
    fn weight(&self) -> f64 {
        self.model.total_mass() * self.model.gravity
    }
    /// Distance along the slope from this step's contact reference (the contact point at
    /// zero roll) to the next one's.
    fn step_length(&self, pre: &[f64; N]) -> f64 {
        let m = &self.model;
        let (_, ahead) = self.swing_foot(pre);
        let th_root = pre[m.angle_of[m.root]];
        let th_new = pre[m.angle_of[m.swing_foot_link]];
        ahead + m.radius * (th_root - th_new)
    }
    fn gait_seeds(&self) -> Vec<[f64; N]> {
        self.gait_seeds_driven(&SeedHint::default())
    }
    fn step_time_limit(&self) -> f64 {
        10.0 * (self.model.leg_length() / self.model.gravity).sqrt()
    }
    fn mass_points<D: Real>(&self, x: &[D; N]) -> Vec<(f64, [D; 2])> {
        let f = mech::frames(&self.model, 0, x);
        self.model.bodies.iter().map(|b| (b.mass, mech::point_position(&self.model, &f, &b.com))).collect()
    }
    fn gravity(&self) -> f64 {
        self.model.gravity
    }
    fn pose(&self, x: &[f64; N]) -> (Vec<Joint>, &'static [(usize, usize)]) {
        let m = &self.model;
        let f = mech::frames(m, 0, x);
        let names: &[&'static str] = if m.knees.is_some() { &JOINTS_KNEED } else { &JOINTS_STRAIGHT };
        let mut joints = Vec::new();
        for (k, l) in m.links.iter().enumerate() {
            let lo = mech::point_position(m, &f, &l.origin);
            let hi = mech::point_position(m, &f, &l.origin.plus(k, l.length, 0.0));
            joints.push(Joint { name: names[2 * k], at: lo });
            joints.push(Joint { name: names[2 * k + 1], at: hi });
        }
        (joints, &PAIRS[..m.nl()])
    }
    fn foot_radius(&self) -> f64 {
        self.model.radius
    }
    fn sample_columns(&self) -> Vec<String> {
        let (fu, l) = (self.force_unit(), self.units().length);
        let tq = self.torque_unit();
        vec![
            format!("grf_tangential [{fu}]"),
            format!("grf_normal [{fu}]"),
            "friction_needed [1]".into(),
            format!("swing_clearance [{l}]"),
            format!("stance_knee_torque [{tq}]"),
            format!("swing_knee_torque [{tq}]"),
        ]
    }
    /// The passive mechanism's (`ForceInput::sample_values_with_forces` with the forces).
    fn sample_values(&self, mode: usize, x: &[f64; N]) -> Vec<f64> {
        self.samples(mode, x, &[])
    }
    /// For straight legs without a torso, McGeer's names (McGeer 1991, Table 1): the mode whose
    /// eigenvector is mostly the swing leg's rate is "swing"; of the other two, the one
    /// mostly in the leg angle (a mismatch of step length and speed) is "totter" and the one
    /// with comparable angle and stance rate is "speed". The eigenvalue that is zero because
    /// every start state lies on the heel-strike surface is "section". A complex pair is
    /// named as one oscillation of the two modes that the real one is not, the real one by the
    /// same rules against the pair (the pair's angle to stance-rate ratio standing for its
    /// partner's): so the short gait's strongly unstable real mode is "totter", as in Table 1.
    fn eigen_names(&self, modes: &[(Complex<f64>, &[Complex<f64>])]) -> Vec<String> {
        if self.model.knees.is_some() || self.model.torso.is_some() || modes.len() != 4 {
            return Vec::new();
        }
        let mut names = vec![String::new(); 4];
        let zero = (0..4).min_by(|&a, &b| modes[a].0.norm().total_cmp(&modes[b].0.norm())).unwrap_or(3);
        names[zero] = "section".into();
        let rest: Vec<usize> = (0..4).filter(|&i| i != zero).collect();
        let complex: Vec<usize> = rest.iter().copied().filter(|&i| modes[i].0.im.abs() > 1e-12).collect();
        let share = |i: usize, k: usize| {
            let v = modes[i].1;
            v[k].norm() / (v[0].norm() + v[2].norm() + v[3].norm())
        };
        let ratio = |i: usize| modes[i].1[0].norm() / modes[i].1[2].norm().max(1e-300);
        if complex.len() == 2 {
            let pair = if let Some(r) = rest.iter().copied().find(|i| !complex.contains(i)) {
                let (own, pair) = if share(r, 3) > 0.5 {
                    ("swing", "speed-totter")
                } else if ratio(r) >= ratio(complex[0]) {
                    ("totter", "swing-speed")
                } else {
                    ("speed", "swing-totter")
                };
                names[r] = own.into();
                pair
            } else {
                "swing-totter"
            };
            for &i in &complex {
                names[i] = format!("{pair} (complex pair)");
            }
            return names;
        }
        let swing =
            rest.iter().copied().max_by(|&a, &b| share(a, 3).total_cmp(&share(b, 3))).unwrap_or(rest[0]);
        names[swing] = "swing".into();
        let others: Vec<usize> = rest.iter().copied().filter(|&i| i != swing).collect();
        let (t, sp) = if ratio(others[0]) >= ratio(others[1]) {
            (others[0], others[1])
        } else {
            (others[1], others[0])
        };
        names[t] = "totter".into();
        names[sp] = "speed".into();
        names
    }
    /// The heel-strike impulse on the leading foot and the trailing foot's lift-off speed
    /// (`ImpulseInput::impact_columns_with` for a push-off's).
    fn impact_columns(&self) -> Vec<String> {
        self.impact_columns_with([false, false])
    }
    fn impact_values(&self, mode: usize, pre: &[f64; N]) -> Vec<f64> {
        self.impact_values_with(mode, pre, &Impulses::none())
    }
    /// None: the passive walker's impact is always admissible; a push-off's checks are
    /// `ImpulseInput::impact_admissible_with`.
    fn impact_admissible(&self, _pre: &[f64; N]) -> Option<bool> {
        None
    }
}
