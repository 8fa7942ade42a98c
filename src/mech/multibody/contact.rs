//! Constraint rows: contacts (a foot arc rolling without slip on the ground, or a point
//! foot) and joint locks, their Jacobian `J` and velocity-product term `J' v`, and the
//! solve of `M x + J^T l` systems shared by constrained dynamics and impacts
//! (Featherstone 2008, Sec. 8.1 and 11.3).

use super::data::Data;
use super::dense::{cholesky, cholesky_solve};
use super::error::MultibodyError;
use super::kinematics::{angular_acceleration, point_acceleration, point_jacobian};
use super::model::Model;
use super::spatial::{V3, add, cross, lift, scale};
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
                point_jacobian(model, data, ct.body, ct.centre);
                let n = ct.rows.count();
                for col in 0..nv {
                    let w = [data.point_jac[col], data.point_jac[nv + col], data.point_jac[2 * nv + col]];
                    let wr = cross(w, r);
                    for a in 0..n {
                        data.jac[(row + a) * nv + col] = data.point_jac[(3 + a) * nv + col] + wr[a];
                    }
                }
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
                point_jacobian(model, data, ct.body, ct.centre);
                for col in 0..nv {
                    let w = [data.point_jac[col], data.point_jac[nv + col], data.point_jac[2 * nv + col]];
                    let wr = cross(w, r);
                    let mut s = c::<T>(0.0);
                    for a in 0..3 {
                        s += nrm[a] * (data.point_jac[(3 + a) * nv + col] + wr[a]);
                    }
                    data.jac[row * nv + col] = s;
                }
                if with_jdot_v {
                    let acc = add(
                        point_acceleration(data, ct.body, ct.centre),
                        cross(angular_acceleration(data, ct.body), r),
                    );
                    data.jdot_v[row] = nrm[0] * acc[0] + nrm[1] * acc[1] + nrm[2] * acc[2];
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

/// With the mass matrix factored in `data.chol`, `J` in `data.jac` and the right-hand side
/// `b` in `data.lambda`, solve `(J M^-1 J^T) l = b` for `l` (into `data.lambda`) and leave
/// `M^-1 J^T` in `data.minv_jt`.
pub(crate) fn solve_multipliers<T: Real>(
    model: &Model,
    data: &mut Data<T>,
    what: &'static str,
) -> Result<(), MultibodyError> {
    let (nv, m) = (model.nv, data.rows);
    for r in 0..m {
        let row = &mut data.minv_jt[r * nv..(r + 1) * nv];
        row.copy_from_slice(&data.jac[r * nv..(r + 1) * nv]);
        cholesky_solve(&data.chol, row, nv);
    }
    for r in 0..m {
        for s in 0..=r {
            let mut a = c::<T>(0.0);
            for k in 0..nv {
                a += data.jac[r * nv + k] * data.minv_jt[s * nv + k];
            }
            data.schur[r * m + s] = a;
            data.schur[s * m + r] = a;
        }
    }
    cholesky(&data.schur[..m * m], &mut data.schur_chol[..m * m], m, what)?;
    cholesky_solve(&data.schur_chol[..m * m], &mut data.lambda[..m], m);
    Ok(())
}
