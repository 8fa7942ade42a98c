//! Joint models (Featherstone 2008, ch. 4, Table 4.1): the joint transform `X_J(q)`, the
//! motion subspace `S` (successor coordinates), the joint velocity `v_J = S q'` and the
//! velocity-product term `c_J` (the apparent derivative of `S` times `q'`).

use super::spatial::{Motion, Transform, V3, cross, lift, rotation_about_axis, rotation_of_quaternion};
use crate::real::{Real, c};

/// How a joint moves its body relative to the joint frame on the parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// Rotation `q` \[rad\] about a unit `axis` (joint frame axes), right-handed.
    Revolute { axis: [f64; 3] },
    /// Translation `q` [m or l] along a unit `axis` (joint frame axes).
    Prismatic { axis: [f64; 3] },
    /// A planar floating joint, 3 DOF: `q = (x, y, th)`, the body's origin at `(x, y, 0)` in
    /// the joint frame and its axes turned by `th` about z; `v = q'`.
    Planar,
    /// A spatial floating joint, 6 DOF: `q = (x, y, z, qw, qx, qy, qz)`, the body's origin
    /// in the joint frame and a unit quaternion (body to joint axes); `v = (w, v_o)`, the
    /// body's angular velocity and its origin's velocity, both in body axes (so `S = 1`).
    Floating,
}

impl JointKind {
    /// Entries in the configuration `q`.
    pub fn nq(&self) -> usize {
        match self {
            JointKind::Revolute { .. } | JointKind::Prismatic { .. } => 1,
            JointKind::Planar => 3,
            JointKind::Floating => 7,
        }
    }
    /// Entries in the velocity `v`.
    pub fn nv(&self) -> usize {
        match self {
            JointKind::Revolute { .. } | JointKind::Prismatic { .. } => 1,
            JointKind::Planar => 3,
            JointKind::Floating => 6,
        }
    }
}

/// A joint at one state: `X_J` (joint frame to body frame), the columns of `S`, `v_J`, `c_J`.
#[derive(Clone, Copy, Debug)]
pub struct JointState<T> {
    pub x: Transform<T>,
    pub s: [Motion<T>; 6],
    pub vj: Motion<T>,
    pub cj: Motion<T>,
}

fn unit<T: Real>(ang: bool, k: usize) -> Motion<T> {
    let mut m = Motion::zero();
    if ang {
        m.ang[k] = c(1.0);
    } else {
        m.lin[k] = c(1.0);
    }
    m
}

/// `jcalc` (Featherstone 2008, Sec. 4.4) for one joint at its `q`, `v` entries.
#[inline]
pub fn joint_state<T: Real>(kind: &JointKind, q: &[T], v: &[T]) -> JointState<T> {
    let z = Motion::<T>::zero();
    let mut s = [z; 6];
    let (x, cj) = match *kind {
        JointKind::Revolute { axis } => {
            let a: V3<T> = lift(axis);
            s[0] = Motion { ang: a, lin: [c(0.0); 3] };
            (Transform { rot: rotation_about_axis(axis, q[0]), trans: [c(0.0); 3] }, z)
        }
        JointKind::Prismatic { axis } => {
            let a: V3<T> = lift(axis);
            s[0] = Motion { ang: [c(0.0); 3], lin: a };
            (
                Transform {
                    rot: super::spatial::identity3(),
                    trans: [a[0] * q[0], a[1] * q[0], a[2] * q[0]],
                },
                z,
            )
        }
        JointKind::Planar => {
            let e = rotation_about_axis([0.0, 0.0, 1.0], q[2]);
            // the parent-frame translation rates in body axes: columns E e_x, E e_y
            s[0].lin = [e[0][0], e[1][0], e[2][0]];
            s[1].lin = [e[0][1], e[1][1], e[2][1]];
            s[2] = unit(true, 2);
            let lin =
                [s[0].lin[0] * v[0] + s[1].lin[0] * v[1], s[0].lin[1] * v[0] + s[1].lin[1] * v[1], c(0.0)];
            let w = [c(0.0), c(0.0), v[2]];
            // d/dt (E p') = -w x (E p') in body axes
            (
                Transform { rot: e, trans: [q[0], q[1], c(0.0)] },
                Motion { ang: [c(0.0); 3], lin: cross(lin, w) },
            )
        }
        JointKind::Floating => {
            for k in 0..3 {
                s[k] = unit(true, k);
                s[k + 3] = unit(false, k);
            }
            let e = rotation_of_quaternion([q[3], q[4], q[5], q[6]]);
            (Transform { rot: e, trans: [q[0], q[1], q[2]] }, z)
        }
    };
    let mut vj = Motion::zero();
    for k in 0..kind.nv() {
        vj = vj.add(&s[k].scale(v[k]));
    }
    JointState { x, s, vj, cj }
}

/// The configuration rate `q'` of one joint from its `q` and `v` entries: `v` itself, or for
/// the floating joint `p' = R v_o` and `quat' = quat (0, w) / 2`.
#[inline]
pub fn joint_q_rate<T: Real>(kind: &JointKind, q: &[T], v: &[T], out: &mut [T]) {
    match kind {
        JointKind::Floating => {
            let e = rotation_of_quaternion([q[3], q[4], q[5], q[6]]);
            let p = super::spatial::tmul(&e, [v[3], v[4], v[5]]);
            out[..3].copy_from_slice(&p);
            let [w, x, y, zq] = [q[3], q[4], q[5], q[6]];
            let [a, b, cc] = [v[0], v[1], v[2]];
            let h = 0.5;
            out[3] = (-x * a - y * b - zq * cc) * h;
            out[4] = (w * a + y * cc - zq * b) * h;
            out[5] = (w * b + zq * a - x * cc) * h;
            out[6] = (w * cc + x * b - y * a) * h;
        }
        _ => out.copy_from_slice(v),
    }
}
