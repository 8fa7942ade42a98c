//! Forward kinematics (Featherstone 2008, ch. 4 and Sec. 5.3's first pass): body frames and
//! velocities, and any body point's position, velocity, Jacobian and velocity-product
//! acceleration `J' v`.

use super::data::Data;
use super::error::{MultibodyError, check_len};
use super::joint::{joint_q_rate, joint_state};
use super::model::Model;
use super::spatial::{Motion, Transform, V3, add, cross, lift, tmul};
use crate::real::{Real, c};

/// Joint states, `iX_lambda`, `iX_0` and body velocities `v_i = iX_lambda v_lambda + S_i q_i'`
/// into `data`, at configuration `q` and velocity `v`.
pub fn forward_kinematics<T: Real>(
    model: &Model,
    data: &mut Data<T>,
    q: &[T],
    v: &[T],
) -> Result<(), MultibodyError> {
    check_len("q", q, model.nq)?;
    check_len("v", v, model.nv)?;
    for i in 0..model.nb() {
        let joint = &model.joints[i];
        let (qs, vs) = (model.q_start[i], model.v_start[i]);
        let js = joint_state(&joint.kind, &q[qs..qs + joint.kind.nq()], &v[vs..vs + joint.kind.nv()]);
        // iX_lambda = X_J X_T
        let x_up = js.x.compose(&Transform::lift(&joint.placement));
        let (x_world, vel) = match model.parent[i] {
            Some(p) => (x_up.compose(&data.x_world[p]), x_up.apply_motion(&data.vel[p]).add(&js.vj)),
            None => (x_up, js.vj),
        };
        data.joint[i] = js;
        data.x_up[i] = x_up;
        data.x_world[i] = x_world;
        data.vel[i] = vel;
    }
    Ok(())
}

/// World position of the point with body-`body` coordinates `p` (after
/// [`forward_kinematics`]).
pub fn point_position<T: Real>(data: &Data<T>, body: usize, p: V3<f64>) -> V3<T> {
    data.x_world[body].point_to_parent(lift(p))
}

/// World velocity of the point with body coordinates `p`: `E^T (v_o + w x p)`.
pub fn point_velocity<T: Real>(data: &Data<T>, body: usize, p: V3<f64>) -> V3<T> {
    let v = &data.vel[body];
    tmul(&data.x_world[body].rot, add(v.lin, cross(v.ang, lift(p))))
}

/// World angular velocity of a body.
pub fn angular_velocity<T: Real>(data: &Data<T>, body: usize) -> V3<T> {
    tmul(&data.x_world[body].rot, data.vel[body].ang)
}

/// The spatial Jacobian column of velocity coordinate `k` of joint `j`, world axes about the
/// world origin: `0X_j S_jk`.
#[inline]
fn world_column<T: Real>(data: &Data<T>, j: usize, k: usize) -> Motion<T> {
    data.x_world[j].inv_apply_motion(&data.joint[j].s[k])
}

/// The Jacobian of the point with body coordinates `p` into `data.point_jac` (6 x nv,
/// row-major): rows 0..3 the body's world angular velocity, rows 3..6 the point's world
/// velocity, per velocity coordinate. Columns of joints not supporting `body` are zero.
pub fn point_jacobian<'a, T: Real>(model: &Model, data: &'a mut Data<T>, body: usize, p: V3<f64>) -> &'a [T] {
    let nv = model.nv;
    let pw = point_position(data, body, p);
    data.point_jac.fill(c(0.0));
    let mut j = Some(body);
    while let Some(b) = j {
        for k in 0..model.joints[b].kind.nv() {
            let col = world_column(data, b, k);
            // velocity of the point: v_O + w x p_W
            let vp = add(col.lin, cross(col.ang, pw));
            let cidx = model.v_start[b] + k;
            for r in 0..3 {
                data.point_jac[r * nv + cidx] = col.ang[r];
                data.point_jac[(r + 3) * nv + cidx] = vp[r];
            }
        }
        j = model.parent[b];
    }
    &data.point_jac
}

/// Bias accelerations `a_i = iX_lambda a_lambda + c_J + v_i x v_J` (no gravity, `q'' = 0`)
/// into `data.acc`, after [`forward_kinematics`]: the body accelerations are
/// `J_i q'' + J_i' v`, and these are the `J_i' v`.
pub fn bias_accelerations<T: Real>(model: &Model, data: &mut Data<T>) {
    for i in 0..model.nb() {
        let js = &data.joint[i];
        let own = js.cj.add(&data.vel[i].cross_motion(&js.vj));
        data.acc[i] = match model.parent[i] {
            Some(p) => data.x_up[i].apply_motion(&data.acc[p]).add(&own),
            None => own,
        };
    }
}

/// True body accelerations `a_i = iX_lambda a_lambda + S_i q_i'' + c_J + v_i x v_J` (no
/// gravity) for joint accelerations `qdd` into `data.acc`, after [`forward_kinematics`].
/// (RNEA and ABA leave `a_i - a_g` there instead: gravity as a base acceleration.)
pub fn body_accelerations<T: Real>(
    model: &Model,
    data: &mut Data<T>,
    qdd: &[T],
) -> Result<(), MultibodyError> {
    check_len("qdd", qdd, model.nv)?;
    for i in 0..model.nb() {
        let js = &data.joint[i];
        let vs = model.v_start[i];
        let mut own = js.cj.add(&data.vel[i].cross_motion(&js.vj));
        for k in 0..model.joints[i].kind.nv() {
            own = own.add(&js.s[k].scale(qdd[vs + k]));
        }
        data.acc[i] = match model.parent[i] {
            Some(p) => data.x_up[i].apply_motion(&data.acc[p]).add(&own),
            None => own,
        };
    }
    Ok(())
}

/// The classical acceleration of a body point from the body's spatial acceleration in
/// `data.acc` (world axes): `E^T (a_o + al x p + w x (v_o + w x p))` (Featherstone 2008,
/// Sec. 2.11).
pub fn point_acceleration<T: Real>(data: &Data<T>, body: usize, p: V3<f64>) -> V3<T> {
    let (v, a) = (&data.vel[body], &data.acc[body]);
    let p: V3<T> = lift(p);
    let vp = add(v.lin, cross(v.ang, p));
    tmul(&data.x_world[body].rot, add(add(a.lin, cross(a.ang, p)), cross(v.ang, vp)))
}

/// World angular acceleration of a body from `data.acc`.
pub fn angular_acceleration<T: Real>(data: &Data<T>, body: usize) -> V3<T> {
    tmul(&data.x_world[body].rot, data.acc[body].ang)
}

/// The configuration rate `q'` for velocity `v` (equal to `v` except for floating joints).
pub fn configuration_rate<T: Real>(
    model: &Model,
    q: &[T],
    v: &[T],
    out: &mut [T],
) -> Result<(), MultibodyError> {
    check_len("q", q, model.nq)?;
    check_len("v", v, model.nv)?;
    check_len("q rate", out, model.nq)?;
    for (i, j) in model.joints.iter().enumerate() {
        let (qs, vs, nq) = (model.q_start[i], model.v_start[i], j.kind.nq());
        joint_q_rate(&j.kind, &q[qs..qs + nq], &v[vs..vs + j.kind.nv()], &mut out[qs..qs + nq]);
    }
    Ok(())
}
