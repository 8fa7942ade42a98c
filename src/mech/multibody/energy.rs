//! Energy and momentum of the tree, from the bodies' velocities and frames (Featherstone
//! 2008, Sec. 2.13 and 2.16): `T = sum v_i . I_i v_i / 2`, `V = -sum m_i g . c_i`, and the
//! spatial momentum `h = sum 0X_i^* I_i v_i`.

use super::data::Data;
use super::model::Model;
use super::spatial::{Force, V3, add, cross, dot, lift, scale, sub};
use crate::real::{Real, c};

/// Kinetic energy, after the kinematics at `(q, v)`.
pub fn kinetic_energy<T: Real>(model: &Model, data: &Data<T>) -> T {
    let mut t = c::<T>(0.0);
    for i in 0..model.nb() {
        let v = &data.vel[i];
        t += v.dot(&data.inertia[i].mul_motion(v));
    }
    t * 0.5
}

/// World position of body `i`'s mass centre.
pub fn body_com<T: Real>(model: &Model, data: &Data<T>, i: usize) -> V3<T> {
    data.x_world[i].point_to_parent(lift(model.bodies[i].com))
}

/// Potential energy in gravity, zero at the world origin.
pub fn potential_energy<T: Real>(model: &Model, data: &Data<T>) -> T {
    let g: V3<T> = lift(model.gravity);
    let mut u = c::<T>(0.0);
    for i in 0..model.nb() {
        u -= dot(g, body_com(model, data, i)) * model.bodies[i].mass;
    }
    u
}

/// Kinetic plus potential energy.
pub fn energy<T: Real>(model: &Model, data: &Data<T>) -> T {
    kinetic_energy(model, data) + potential_energy(model, data)
}

/// The world mass centre (`None` for a massless tree).
pub fn centre_of_mass<T: Real>(model: &Model, data: &Data<T>) -> Option<V3<T>> {
    let m = model.total_mass();
    if m <= 0.0 {
        return None;
    }
    let mut s = [c::<T>(0.0); 3];
    for i in 0..model.nb() {
        s = add(s, scale(body_com(model, data, i), c(model.bodies[i].mass)));
    }
    Some(scale(s, c(1.0 / m)))
}

/// The spatial momentum, world axes, about the world origin: `(L_O, p)`.
pub fn momentum<T: Real>(model: &Model, data: &Data<T>) -> Force<T> {
    let mut h = Force::zero();
    for i in 0..model.nb() {
        let hi = data.inertia[i].mul_motion(&data.vel[i]);
        h = h.add(&data.x_world[i].inv_apply_force(&hi));
    }
    h
}

/// The angular momentum about the world point `p`: `L_p = L_O - p x p_lin`.
pub fn angular_momentum_about<T: Real>(model: &Model, data: &Data<T>, p: V3<T>) -> V3<T> {
    let h = momentum(model, data);
    sub(h.ang, cross(p, h.lin))
}
