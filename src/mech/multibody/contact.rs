//! Constraint rows: contacts (a foot arc rolling without slip on the ground, or a point
//! foot) and joint locks, their Jacobian `J` and velocity-product term `J' v`, and the
//! solve of `M x + J^T l` systems shared by constrained dynamics and impacts
//! (Featherstone 2008, Sec. 8.1 and 11.3).

use super::data::Data;
use super::dense::{back_substitute, cholesky, cholesky_solve, forward_substitute};
use super::error::MultibodyError;
use super::joint::JointState;
use super::kinematics::{angular_acceleration, point_acceleration};
use super::model::Model;
use super::spatial::{Transform, V3, add, cross, dot, lift, scale};
use crate::real::{Real, c};

/// One constraint of a set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Constraint {
    /// Contact `k` of the model: the contact point's velocity is zero (rolling without slip);
    /// its rows are world axes (x, y for planar contacts; x, y, z for spatial ones), and its
    /// multipliers the ground's force (or impulse) on the body there.
    Contact(usize),
    /// Contact `k`'s normal row only: the contact point does not move along the ground normal
    /// (it may slide); its multiplier is the normal force. A foot flat on the ground is one
    /// point held (`Contact`) and a second point held on the ground (`ContactNormal`): three
    /// independent rows in the plane, where two full contacts would give four dependent ones.
    ContactNormal(usize),
    /// Velocity coordinate `k` is held (a locked joint); its multiplier is the lock's
    /// generalized force.
    Lock(usize),
}

/// Rows a constraint adds.
pub fn constraint_rows(model: &Model, k: &Constraint) -> usize {
    match k {
        Constraint::Contact(i) => model.contacts[*i].rows.count(),
        Constraint::ContactNormal(_) | Constraint::Lock(_) => 1,
    }
}

/// World position of contact `k`'s contact point, `centre - radius n` (after kinematics).
pub fn contact_point<T: Real>(model: &Model, data: &Data<T>, k: usize) -> V3<T> {
    let ct = &model.contacts[k];
    let centre = data.x_world[ct.body].point_to_parent(lift(ct.centre));
    add(centre, scale(lift(ct.normal), c(-ct.radius)))
}

/// The nonzero Jacobian columns of the velocity of the body-`body` material point at world
/// position `p`: for each velocity coordinate `k` of the joints supporting `body`, with the
/// world column `0X_j S_jk = (w; v_O)`, the point's velocity `v_O + w x p` goes to
/// `put(k, ...)`. Rolling without slip holds the material point at the contact point, so
/// this is a contact's `J` column.
fn contact_columns<T: Real>(
    model: &Model,
    x_world: &[Transform<T>],
    joint: &[JointState<T>],
    body: usize,
    p: V3<T>,
    mut put: impl FnMut(usize, V3<T>),
) {
    let mut j = Some(body);
    while let Some(b) = j {
        for k in 0..model.joints[b].kind.nv() {
            let col = x_world[b].inv_apply_motion(&joint[b].s[k]);
            put(model.v_start[b] + k, add(col.lin, cross(col.ang, p)));
        }
        j = model.parent[b];
    }
}

/// `J` (rows x nv) into `data.jac` and, with `with_jdot_v` (which needs
/// [`super::kinematics::bias_accelerations`] in `data.acc`), `J' v` into `data.jdot_v`.
/// Rolling on a fixed ground: `v_centre + w x r = 0` with `r = -R n` fixed in the world, so
/// `J' v = a'_centre + al' x r` from the bias accelerations.
pub fn constraint_jacobian<T: Real>(
    model: &Model,
    data: &mut Data<T>,
    constraints: &[Constraint],
    with_jdot_v: bool,
) -> Result<usize, MultibodyError> {
    let nv = model.nv;
    let rows: usize = constraints
        .iter()
        .map(|k| match k {
            Constraint::Contact(i) | Constraint::ContactNormal(i) if *i >= model.contacts.len() => {
                Err(MultibodyError::NoSuchConstraint {
                    what: "contact",
                    index: *i,
                    count: model.contacts.len(),
                })
            }
            Constraint::Lock(i) if *i >= nv => {
                Err(MultibodyError::NoSuchConstraint { what: "velocity coordinate", index: *i, count: nv })
            }
            k => Ok(constraint_rows(model, k)),
        })
        .sum::<Result<usize, _>>()?;
    if rows > data.max_rows {
        return Err(MultibodyError::TooManyConstraints { rows, max: data.max_rows });
    }
    data.rows = rows;
    data.jac[..rows * nv].fill(c(0.0));
    let mut row = 0;
    for k in constraints {
        match *k {
            Constraint::Contact(i) => {
                let ct = &model.contacts[i];
                let r: V3<T> = scale(lift(ct.normal), c(-ct.radius));
                let n = ct.rows.count();
                let p = contact_point(model, data, i);
                let jac = &mut data.jac;
                contact_columns(model, &data.x_world, &data.joint, ct.body, p, |col, vp| {
                    for a in 0..n {
                        jac[(row + a) * nv + col] = vp[a];
                    }
                });
                if with_jdot_v {
                    let acc = add(
                        point_acceleration(data, ct.body, ct.centre),
                        cross(angular_acceleration(data, ct.body), r),
                    );
                    data.jdot_v[row..row + n].copy_from_slice(&acc[..n]);
                }
                row += n;
            }
            Constraint::ContactNormal(i) => {
                let ct = &model.contacts[i];
                let r: V3<T> = scale(lift(ct.normal), c(-ct.radius));
                let nrm: V3<T> = lift(ct.normal);
                let p = contact_point(model, data, i);
                let jac = &mut data.jac;
                contact_columns(model, &data.x_world, &data.joint, ct.body, p, |col, vp| {
                    jac[row * nv + col] = dot(nrm, vp);
                });
                if with_jdot_v {
                    let acc = add(
                        point_acceleration(data, ct.body, ct.centre),
                        cross(angular_acceleration(data, ct.body), r),
                    );
                    data.jdot_v[row] = dot(nrm, acc);
                }
                row += 1;
            }
            Constraint::Lock(v) => {
                data.jac[row * nv + v] = c(1.0);
                data.jdot_v[row] = c(0.0);
                row += 1;
            }
        }
    }
    Ok(rows)
}

/// With the mass matrix factored in `data.chol` (`M = L L^T`), `J` in `data.jac` and the
/// right-hand side `b` in `data.lambda`, solve `(J M^-1 J^T) l = b` for `l` (into
/// `data.lambda`). One forward substitution per row gives `W = L^-1 J^T` (into
/// `data.linv_jt`, row `r` holding `L^-1 J_r^T`), and `J M^-1 J^T = W^T W`;
/// [`constraint_response`] then gives `M^-1 J^T l = L^-T (W l)` with one back substitution.
pub(crate) fn solve_multipliers<T: Real>(
    model: &Model,
    data: &mut Data<T>,
    what: &'static str,
) -> Result<(), MultibodyError> {
    let d = data;
    schur_solve(
        model.nv,
        d.rows,
        &d.chol,
        &d.jac,
        &mut d.linv_jt,
        &mut d.schur,
        &mut d.schur_chol,
        &mut d.lambda,
        what,
    )
}

/// [`solve_multipliers`] on slices: `m` rows of `J` (`m x nv`, row-major) in `jac`, the
/// factor `L` of `M` in `chol`, the right-hand side in `lambda[..m]`; `W = L^-1 J^T` into
/// `linv_jt`, `J M^-1 J^T` and its factor into `schur` and `schur_chol`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn schur_solve<T: Real>(
    nv: usize,
    m: usize,
    chol: &[T],
    jac: &[T],
    linv_jt: &mut [T],
    schur: &mut [T],
    schur_chol: &mut [T],
    lambda: &mut [T],
    what: &'static str,
) -> Result<(), MultibodyError> {
    for r in 0..m {
        let row = &mut linv_jt[r * nv..(r + 1) * nv];
        row.copy_from_slice(&jac[r * nv..(r + 1) * nv]);
        forward_substitute(chol, row, nv);
    }
    for r in 0..m {
        let wr = &linv_jt[r * nv..(r + 1) * nv];
        for s in 0..=r {
            let ws = &linv_jt[s * nv..(s + 1) * nv];
            let mut a = c::<T>(0.0);
            for (x, y) in wr.iter().zip(ws) {
                a += *x * *y;
            }
            schur[r * m + s] = a;
            schur[s * m + r] = a;
        }
    }
    cholesky(&schur[..m * m], &mut schur_chol[..m * m], m, what)?;
    cholesky_solve(&schur_chol[..m * m], &mut lambda[..m], m);
    Ok(())
}

/// `x = M^-1 J^T l` for multipliers `l` (one per row of the last [`solve_multipliers`], whose
/// `W = L^-1 J^T` and factor `L` of `M` are in `data`): `L^-T (W l)`.
pub(crate) fn constraint_response<T: Real>(nv: usize, chol: &[T], linv_jt: &[T], l: &[T], x: &mut [T]) {
    x[..nv].fill(c(0.0));
    for (r, lr) in l.iter().enumerate() {
        for (xk, w) in x[..nv].iter_mut().zip(&linv_jt[r * nv..(r + 1) * nv]) {
            *xk += *w * *lr;
        }
    }
    back_substitute(chol, x, nv);
}
