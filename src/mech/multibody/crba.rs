//! The joint-space mass matrix by the composite-rigid-body algorithm (Featherstone 2008,
//! ch. 6, Table 6.2), and forward dynamics by `M q'' = tau - C v - g` with a Cholesky
//! factorisation (Sec. 6.1 and 6.5).

use super::data::Data;
use super::dense::{cholesky, cholesky_solve};
use super::error::{MultibodyError, check_len};
use super::kinematics::forward_kinematics;
use super::model::Model;
use super::rnea::bias_force;
use crate::real::{Real, c};

/// `M(q)` into `data.mass` (row-major, full), after the kinematics at `q`.
pub fn mass_matrix<'a, T: Real>(
    model: &Model,
    data: &'a mut Data<T>,
    q: &[T],
) -> Result<&'a [T], MultibodyError> {
    data.tmp.fill(c(0.0));
    let zero = std::mem::take(&mut data.tmp);
    let r = forward_kinematics(model, data, q, &zero);
    data.tmp = zero;
    r?;
    composite_mass_matrix(model, data);
    Ok(&data.mass)
}

/// The CRBA proper, on the joint states already in `data`.
pub(crate) fn composite_mass_matrix<T: Real>(model: &Model, data: &mut Data<T>) {
    let (nb, nv) = (model.nb(), model.nv);
    data.composite.copy_from_slice(&data.inertia);
    // entries between bodies on different branches stay zero
    data.mass.fill(c(0.0));
    // composite inertias, leaves first: I^c_lambda += lambdaX_i^* I^c_i iX_lambda
    for i in (0..nb).rev() {
        if let Some(p) = model.parent[i] {
            let ip = data.composite[i].to_parent(&data.x_up[i]);
            data.composite[p] = data.composite[p].add(&ip);
        }
    }
    for i in 0..nb {
        let (vi, ni) = (model.v_start[i], model.joints[i].kind.nv());
        for k in 0..ni {
            // F = I^c_i S_ik, carried down to each ancestor j: M_jk = S_j^T F
            let mut f = data.composite[i].mul_motion(&data.joint[i].s[k]);
            for l in 0..ni {
                data.mass[(vi + l) * nv + vi + k] = data.joint[i].s[l].dot(&f);
            }
            let mut j = i;
            while let Some(p) = model.parent[j] {
                f = data.x_up[j].inv_apply_force(&f);
                j = p;
                let vj = model.v_start[j];
                for l in 0..model.joints[j].kind.nv() {
                    let m = data.joint[j].s[l].dot(&f);
                    data.mass[(vj + l) * nv + vi + k] = m;
                    data.mass[(vi + k) * nv + vj + l] = m;
                }
            }
        }
    }
}

/// Forward dynamics `q'' = M^-1 (tau - C v - g)` into `data.qdd`, by the CRBA and Cholesky.
pub fn forward_dynamics_crba<'a, T: Real>(
    model: &Model,
    data: &'a mut Data<T>,
    q: &[T],
    v: &[T],
    tau: &[T],
) -> Result<&'a [T], MultibodyError> {
    check_len("tau", tau, model.nv)?;
    bias_force(model, data, q, v)?;
    composite_mass_matrix(model, data);
    let nv = model.nv;
    cholesky(&data.mass, &mut data.chol, nv, "mass matrix")?;
    for r in 0..nv {
        data.qdd[r] = tau[r] - data.bias[r];
    }
    cholesky_solve(&data.chol, &mut data.qdd, nv);
    Ok(&data.qdd)
}
