//! The roll-spring biped as a tree of the multibody core: its joints, coordinates, frames
//! and vector field.
//!
//! Axes and the stance leg's Euler angles are `mcgeer-3d`'s (`mcgeer3d/tree.rs`): slope frame
//! `x` down the fall line, `y` along the slope normal, `z` to the walker's right; a leg's own
//! axes `x_b` fore/aft, `y_b` foot to hip, `z_b` along the hip axle. Each hip is the same
//! universal joint: pitch about the axle line, then roll about the leg's `x_b`. The axle is a
//! point mass `m_T` on its own line with no inertia, so its spin about that line is free of
//! mass and is fixed by letting the axle pitch with the stance leg. The chain:
//!
//! ```text
//! foot point -> yaw psi (y) -> roll phi (x) -> pitch theta_C (-z): stance leg
//!   -> hip roll beta_C about -x_b at (0, 1, 0): axle, R_A = R_C R_x(-beta_C)
//!   -> pitch q_rel = theta_F - theta_C about -z at (0, 0, w_hip): massless frame P
//!   -> hip roll beta_F about -x_b: swing leg, R_F = R_P R_x(-beta_F)
//! ```
//!
//! so that a positive roll angle at either hip swings that leg's foot outward, away from the
//! other leg (abduction), and the two hips are mirror images of each other. Tree coordinates
//! `q = (psi, phi, theta_C, beta_C, q_rel, beta_F)`.
//!
//! Each roll joint carries a torsional spring-damper, `tau = -k_roll (beta - beta_0) - c_roll
//! beta'`, with its own equilibrium `beta_0` at the stance hip and the swing hip.

use crate::mech::multibody::spatial::{M3, V3, add, lift, mat_mul, mul};
use crate::mech::multibody::{Contact, ContactRows, forward_kinematics};
use crate::mech::multibody::{Data, Model, TreeError, body_accelerations, energy, forward_dynamics_crba};
use crate::real::{Real, c};
use crate::walkers::mcgeer3d::Geometry;
use crate::walkers::mcgeer3d::tree::{
    self as rigid, foot_frames, leg_inertia, revolute, rotation, stance_rotation, with_data,
};

/// Bodies of the stance tree after the yaw and roll frames.
pub const STANCE_LEG: usize = 2;
pub const SWING_LEG: usize = 5;

/// The roll joints' axis, `-x_b` (positive roll is abduction at both hips).
pub const ROLL_AXIS: [f64; 3] = [-1.0, 0.0, 0.0];
/// The pitch joints' axis, `-z_b` (positive pitch leans forward).
pub const PITCH_AXIS: [f64; 3] = [0.0, 0.0, -1.0];

/// The roll springs: stiffness, damping, and the equilibrium of the stance and swing hip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Springs {
    pub k: f64,
    pub c: f64,
    pub beta0: [f64; 2],
}

impl Springs {
    /// The springs' torques on `beta_C` and `beta_F`.
    pub fn torques<D: Real>(&self, beta: [D; 2], rate: [D; 2]) -> [D; 2] {
        std::array::from_fn(|i| {
            -(beta[i] - c::<D>(self.beta0[i])) * c::<D>(self.k) - rate[i] * c::<D>(self.c)
        })
    }

    /// The springs' energy, `k/2 sum (beta - beta_0)^2`.
    pub fn energy(&self, beta: [f64; 2]) -> f64 {
        0.5 * self.k * (0..2).map(|i| (beta[i] - self.beta0[i]).powi(2)).sum::<f64>()
    }
}

/// The tree on the stance foot (`floating = false`) or free in translation for the impact
/// (`floating = true`: `q = (x, y, z, psi, phi, theta_C, beta_C, q_rel, beta_F)`), with the
/// swing foot as a point contact.
pub fn build_tree(g: &Geometry, floating: bool) -> Result<Model, TreeError> {
    let (mut model, roll) = foot_frames(g, floating)?;
    let zero = [[0.0; 3]; 3];
    let leg = leg_inertia(g);
    let stance = model.add_body(
        Some(roll),
        revolute(PITCH_AXIS, [0.0; 3]),
        "stance leg",
        g.m_leg,
        [g.dy, g.c, g.dz],
        leg,
    )?;
    let axle = model.add_body(
        Some(stance),
        revolute(ROLL_AXIS, [0.0, 1.0, 0.0]),
        "axle",
        g.m_t,
        [0.0, 0.0, 0.5 * g.w_hip],
        zero,
    )?;
    let pitch = model.add_body(
        Some(axle),
        revolute(PITCH_AXIS, [0.0, 0.0, g.w_hip]),
        "swing pitch",
        0.0,
        [0.0; 3],
        zero,
    )?;
    let swing = model.add_body(
        Some(pitch),
        revolute(ROLL_AXIS, [0.0; 3]),
        "swing leg",
        g.m_leg,
        [g.dy, g.c - 1.0, -g.dz],
        leg,
    )?;
    model.add_contact(Contact {
        name: "swing foot".into(),
        body: swing,
        centre: [0.0, -1.0, 0.0],
        radius: 0.0,
        normal: [0.0, 1.0, 0.0],
        rows: ContactRows::Spatial,
    })?;
    Ok(model)
}

/// The first eight states, `mcgeer-3d`'s.
pub fn rigid_part<D: Real>(x: &[D; 12]) -> [D; 8] {
    std::array::from_fn(|k| x[k])
}

/// Tree coordinates `(q, q')` of a state `[theta_C, phi, psi, theta_F, omega_x, omega_y,
/// Omega_C, Omega_F, beta_C, beta_F, beta_C', beta_F']`: the first eight as in `mcgeer-3d`
/// (`Omega_F - Omega_C` is the swing hip's pitch rate `q_rel'`).
pub fn tree_coordinates<D: Real>(x: &[D; 12]) -> ([D; 6], [D; 6]) {
    let (q, v) = rigid::tree_coordinates(&rigid_part(x));
    ([q[0], q[1], q[2], x[8], q[3], x[9]], [v[0], v[1], v[2], x[10], v[3], x[11]])
}

/// `x' = f(x)`: the tree's forward dynamics (CRBA and Cholesky) with the springs' torques,
/// and the stance leg's body accelerations; NaN where the mass matrix is singular.
pub fn field<D: Real>(model: &Model, springs: &Springs, x: &[D; 12]) -> [D; 12] {
    let (q, v) = tree_coordinates(x);
    let t = springs.torques([q[3], q[5]], [v[3], v[5]]);
    let zero = D::zero();
    let tau = [zero, zero, zero, t[0], zero, t[1]];
    with_data::<D, _>(model, |data| {
        let qdd: [D; 6] = match forward_dynamics_crba(model, data, &q, &v, &tau) {
            Ok(a) => std::array::from_fn(|k| a[k]),
            Err(_) => return [c(f64::NAN); 12],
        };
        if body_accelerations(model, data, &qdd).is_err() {
            return [c(f64::NAN); 12];
        }
        let a = data.acc[STANCE_LEG].ang;
        [v[2], v[1], v[0], v[2] + v[4], a[1], a[0], -a[2], -a[2] + qdd[4], v[3], v[5], qdd[3], qdd[5]]
    })
}

/// Kinetic and gravitational energy of the tree, and the springs' energy.
pub fn energy_of(model: &Model, springs: &Springs, x: &[f64; 12]) -> f64 {
    let (q, v) = tree_coordinates(x);
    let mut d = Data::<f64>::new(model);
    match forward_kinematics(model, &mut d, &q, &v) {
        Ok(()) => energy(model, &d) + springs.energy([x[8], x[9]]),
        Err(_) => f64::NAN,
    }
}

/// The axes of the stance leg, the axle, the swing pitch frame and the swing leg in the slope
/// frame: `R_C`, `R_A = R_C R_x(-beta_C)`, `R_P = R_A R_z(-q_rel)`, `R_F = R_P R_x(-beta_F)`.
pub fn frames<D: Real>(x: &[D; 12]) -> [M3<D>; 4] {
    let r_c = stance_rotation(x[2], x[1], x[0]);
    let r_a = mat_mul(&r_c, &rotation(ROLL_AXIS, x[8]));
    let r_p = mat_mul(&r_a, &rotation(PITCH_AXIS, x[3] - x[0]));
    let r_f = mat_mul(&r_p, &rotation(ROLL_AXIS, x[9]));
    [r_c, r_a, r_p, r_f]
}

/// Points in the slope frame (stance foot at the origin).
#[derive(Clone, Copy, Debug)]
pub struct Points<D> {
    pub stance_hip: V3<D>,
    pub hip_mass: V3<D>,
    pub swing_hip: V3<D>,
    pub swing_foot: V3<D>,
}

pub fn points<D: Real>(w_hip: f64, x: &[D; 12]) -> Points<D> {
    let [r_c, r_a, _, r_f] = frames(x);
    let stance_hip = mul(&r_c, lift([0.0, 1.0, 0.0]));
    let hip_mass = add(stance_hip, mul(&r_a, lift([0.0, 0.0, 0.5 * w_hip])));
    let swing_hip = add(stance_hip, mul(&r_a, lift([0.0, 0.0, w_hip])));
    let swing_foot = add(swing_hip, mul(&r_f, lift([0.0, -1.0, 0.0])));
    Points { stance_hip, hip_mass, swing_hip, swing_foot }
}
