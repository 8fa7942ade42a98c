//! Forward dynamics by the articulated-body algorithm (Featherstone 2008, ch. 7, Table 7.1),
//! `O(n)` in the number of bodies; multi-DOF joints through their `D = S^T U` blocks.

use super::data::Data;
use super::dense::{cholesky, cholesky_solve};
use super::error::{MultibodyError, check_len};
use super::kinematics::forward_kinematics;
use super::model::Model;
use super::rnea::base_acceleration;
use super::spatial::Force;
use crate::real::{Real, c};

type M6<T> = [[T; 6]; 6];

#[inline(always)]
fn mat_vec<T: Real>(a: &M6<T>, x: &[T; 6]) -> [T; 6] {
    std::array::from_fn(|i| (1..6).fold(a[i][0] * x[0], |s, j| s + a[i][j] * x[j]))
}

#[inline(always)]
fn dot6<T: Real>(a: &[T; 6], b: &[T; 6]) -> T {
    (1..6).fold(a[0] * b[0], |s, j| s + a[j] * b[j])
}

/// `X^T A X`: an articulated inertia in the child's frame carried to the parent's.
#[inline]
fn congruence<T: Real>(x: &M6<T>, a: &M6<T>) -> M6<T> {
    let z = c::<T>(0.0);
    let mut ax = [[z; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            ax[i][j] = (1..6).fold(a[i][0] * x[0][j], |s, k| s + a[i][k] * x[k][j]);
        }
    }
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (1..6).fold(x[0][i] * ax[0][j], |s, k| s + x[k][i] * ax[k][j]))
    })
}

/// The accelerations `q''` for generalized forces `tau` at `(q, v)` (and optional external
/// body forces, world axes about the world origin), into `data.qdd`.
pub fn forward_dynamics<'a, T: Real>(
    model: &Model,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
    tau: &[T],
    f_ext: Option<&[Force<T>]>,
) -> Result<&'a [T], MultibodyError> {
    check_len("tau", tau, model.nv)?;
    if let Some(f) = f_ext {
        check_len("external forces", f, model.nb())?;
    }
    forward_kinematics(model, data, q, v)?;
    let nb = model.nb();
    let z = c::<T>(0.0);
    // pass 1: velocity-product accelerations, rigid-body inertias and bias forces
    for i in 0..nb {
        let js = &data.joint[i];
        let vel = data.vel[i];
        data.c_acc[i] = js.cj.add(&vel.cross_motion(&js.vj));
        let inertia = &data.inertia[i];
        data.art_inertia[i] = inertia.matrix();
        let mut pa = vel.cross_force(&inertia.mul_motion(&vel));
        if let Some(fe) = f_ext {
            pa = pa.sub(&data.x_world[i].apply_force(&fe[i]));
        }
        data.art_bias[i] = pa.to_array();
    }
    // pass 2, leaves first: articulated inertias and bias forces
    for i in (0..nb).rev() {
        let (vs, ni) = (model.v_start[i], model.joints[i].kind.nv());
        let s: [[T; 6]; 6] = std::array::from_fn(|k| data.joint[i].s[k].to_array());
        let ia = data.art_inertia[i];
        let mut d = [z; 36];
        for k in 0..ni {
            data.u_cols[i][k] = mat_vec(&ia, &s[k]);
            data.u_vec[i][k] = tau[vs + k] - dot6(&s[k], &data.art_bias[i]);
            for l in 0..ni {
                d[l * ni + k] = dot6(&s[l], &data.u_cols[i][k]);
            }
        }
        let mut l = [z; 36];
        cholesky(&d, &mut l, ni, "joint articulated inertia S^T I^A S")?;
        for k in 0..ni {
            let mut e = [z; 6];
            e[k] = c(1.0);
            cholesky_solve(&l, &mut e, ni);
            for r in 0..ni {
                data.d_inv[i][r][k] = e[r];
            }
        }
        if let Some(p) = model.parent[i] {
            let (u, dinv, uv) = (&data.u_cols[i], &data.d_inv[i], &data.u_vec[i]);
            // I^a = I^A - U D^-1 U^T, p^a = p^A + I^a c + U D^-1 u
            let mut ia_red = ia;
            let mut du = [z; 6];
            for r in 0..ni {
                du[r] = (0..ni).fold(z, |acc, k| acc + dinv[r][k] * uv[k]);
            }
            for a in 0..6 {
                for b in 0..6 {
                    let mut s_ab = z;
                    for r in 0..ni {
                        for k in 0..ni {
                            s_ab += u[r][a] * dinv[r][k] * u[k][b];
                        }
                    }
                    ia_red[a][b] -= s_ab;
                }
            }
            let ic = mat_vec(&ia_red, &data.c_acc[i].to_array());
            let mut pa = data.art_bias[i];
            for a in 0..6 {
                pa[a] += ic[a];
                for r in 0..ni {
                    pa[a] += u[r][a] * du[r];
                }
            }
            let x = data.x_up[i].motion_matrix();
            let carried = congruence(&x, &ia_red);
            let pp = data.x_up[i].inv_apply_force(&Force::from_array(pa));
            for a in 0..6 {
                for b in 0..6 {
                    data.art_inertia[p][a][b] += carried[a][b];
                }
            }
            data.art_bias[p] = Force::from_array(data.art_bias[p]).add(&pp).to_array();
        }
    }
    // pass 3, root first: accelerations
    let a0 = base_acceleration::<T>(model);
    for i in 0..nb {
        let (vs, ni) = (model.v_start[i], model.joints[i].kind.nv());
        let up = match model.parent[i] {
            Some(p) => data.acc[p],
            None => a0,
        };
        let mut acc = data.x_up[i].apply_motion(&up).add(&data.c_acc[i]);
        let aa = acc.to_array();
        let mut rhs = [z; 6];
        for k in 0..ni {
            rhs[k] = data.u_vec[i][k] - dot6(&data.u_cols[i][k], &aa);
        }
        for r in 0..ni {
            let qdd = (0..ni).fold(z, |s, k| s + data.d_inv[i][r][k] * rhs[k]);
            data.qdd[vs + r] = qdd;
            acc = acc.add(&data.joint[i].s[r].scale(qdd));
        }
        data.acc[i] = acc;
    }
    Ok(&data.qdd)
}
