//! Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone 2008, ch. 5,
//! Table 5.1): `tau = M(q) a + C(q, v) v + g(q) - sum J_i^T f_ext,i`.

use super::data::Data;
use super::error::{MultibodyError, check_len};
use super::kinematics::forward_kinematics;
use super::model::Model;
use super::spatial::{Force, Motion, lift};
use crate::real::{Real, c};

/// The world's spatial acceleration in a root's frame: `-a_g` (gravity as a fictitious
/// upward acceleration of the base, Featherstone 2008, Sec. 5.3).
#[inline]
pub(crate) fn base_acceleration<T: Real>(model: &Model) -> Motion<T> {
    let g: [T; 3] = lift(model.gravity);
    Motion { ang: [c(0.0); 3], lin: [-g[0], -g[1], -g[2]] }
}

/// The generalized forces `tau` that give accelerations `a` at `(q, v)`, with optional
/// external forces on the bodies (world axes, about the world origin), into `data.tau`.
pub fn inverse_dynamics<'a, T: Real>(
    model: &Model,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
    a: &[T],
    f_ext: Option<&[Force<T>]>,
) -> Result<&'a [T], MultibodyError> {
    check_len("a", a, model.nv)?;
    if let Some(f) = f_ext {
        check_len("external forces", f, model.nb())?;
    }
    forward_kinematics(model, data, q, v)?;
    let a0 = base_acceleration(model);
    // forward pass: body accelerations and the net forces they need
    for i in 0..model.nb() {
        let js = data.joint[i];
        let vs = model.v_start[i];
        let mut acc = js.cj.add(&data.vel[i].cross_motion(&js.vj));
        for k in 0..model.joints[i].kind.nv() {
            acc = acc.add(&js.s[k].scale(a[vs + k]));
        }
        let up = match model.parent[i] {
            Some(p) => data.acc[p],
            None => a0,
        };
        data.acc[i] = data.x_up[i].apply_motion(&up).add(&acc);
        let inertia = &data.inertia[i];
        let vel = data.vel[i];
        let mut f = inertia.mul_motion(&data.acc[i]).add(&vel.cross_force(&inertia.mul_motion(&vel)));
        if let Some(fe) = f_ext {
            f = f.sub(&data.x_world[i].apply_force(&fe[i]));
        }
        data.force[i] = f;
    }
    // backward pass: joint forces, projected on the motion subspaces
    for i in (0..model.nb()).rev() {
        let vs = model.v_start[i];
        for k in 0..model.joints[i].kind.nv() {
            data.tau[vs + k] = data.joint[i].s[k].dot(&data.force[i]);
        }
        if let Some(p) = model.parent[i] {
            let fp = data.x_up[i].inv_apply_force(&data.force[i]);
            data.force[p] = data.force[p].add(&fp);
        }
    }
    Ok(&data.tau)
}

/// The bias `C(q, v) v + g(q)` (inverse dynamics at zero acceleration) into `data.bias`.
pub fn bias_force<'a, T: Real>(
    model: &Model,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<&'a [T], MultibodyError> {
    data.tmp.fill(c(0.0));
    let zero = std::mem::take(&mut data.tmp);
    let r = inverse_dynamics(model, data, q, v, &zero, None).map(|_| ());
    data.tmp = zero;
    r?;
    data.bias.copy_from_slice(&data.tau);
    Ok(&data.bias)
}

/// The spatial force (world axes, about the world origin) of a force `f` at world point `p`.
pub fn force_at_point<T: Real>(p: [T; 3], f: [T; 3]) -> Force<T> {
    Force { ang: super::spatial::cross(p, f), lin: f }
}
