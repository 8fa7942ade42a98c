//! Constrained forward dynamics of a planar tree on 3-vectors: the fast path of
//! [`super::constrained_dynamics`] for a tree whose every joint keeps its body in the x-y
//! plane (revolute joints about z, the planar floating joint), on the same [`Model`].
//!
//! Motions and forces are planar 3-vectors in world axes about one reference point, the first
//! root's origin at the current configuration (a fixed frame at that instant, so
//! Featherstone's equations hold unchanged, and no lever arm is longer than the body):
//! a twist `V = (w; v)` (`v` the velocity of the material point at the reference point), a
//! wrench `F = (n; f)`. In world axes there is no transform between bodies: a joint column
//! is a twist `s` (a revolute joint at `o`: `(1; o_y, -o_x)`), body velocities and bias
//! accelerations add along the tree, `V_i = V_p + s_i q_i'`, `A_i = A_p + (V x s_i) q_i'`
//! (Featherstone 2008, Sec. 2.15 and 5.3, with `V` the frame the column is fixed in), forces
//! and composite inertias add towards the root. A body's inertia about the reference point
//! is `(m, h = m c, I_O = I_c + m c.c)`, and
//!
//! `I V = (I_O w + h_x v_y - h_y v_x; m v_x - h_y w, m v_y + h_x w)`,
//! `V x S = (0; -w S_y + v_y S_w, w S_x - v_x S_w)`, `V x* F = (v_x F_y - v_y F_x; -w F_y, w F_x)`.
//!
//! The RNEA at `q'' = 0` with gravity as the base's acceleration gives the bias `C v + g`,
//! the CRBA on world-axes composites `M_jk = s_j . (I^c_k s_k)`, the contact rows the velocity
//! of the contact's material point `v + w z x p` per column, and `J' v` its acceleration at
//! `q'' = 0`; the multipliers are solved as in [`super::constrained_dynamics`].

use super::contact::Constraint;
use super::dense::{cholesky, cholesky_solve};
use super::error::{MultibodyError, check_len};
use super::joint::JointKind;
use super::model::{ContactRows, Model};
use super::tree_factor::{NONE, ltl_factor, ltl_solve, ltl_solve_transposed, ltl_solve_transposed_on_path};
use crate::mech::trig::sin_cos_f64;

/// A planar twist `(w; x, y)` or wrench `(n; x, y)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct P3 {
    w: f64,
    x: f64,
    y: f64,
}

impl P3 {
    #[inline(always)]
    fn add(self, o: P3) -> P3 {
        P3 { w: self.w + o.w, x: self.x + o.x, y: self.y + o.y }
    }
    #[inline(always)]
    fn scale(self, s: f64) -> P3 {
        P3 { w: self.w * s, x: self.x * s, y: self.y * s }
    }
    /// Power of a twist on a wrench.
    #[inline(always)]
    fn dot(self, f: P3) -> f64 {
        self.w * f.w + self.x * f.x + self.y * f.y
    }
    /// `self x s` of two twists.
    #[inline(always)]
    fn cross_motion(self, s: P3) -> P3 {
        P3 { w: 0.0, x: -self.w * s.y + self.y * s.w, y: self.w * s.x - self.x * s.w }
    }
    /// `self x* f` of a twist on a wrench.
    #[inline(always)]
    fn cross_force(self, f: P3) -> P3 {
        P3 { w: self.x * f.y - self.y * f.x, x: -self.w * f.y, y: self.w * f.x }
    }
    /// The velocity (or spatial acceleration's linear part) at point `p`: `v + w z x p`.
    #[inline(always)]
    fn at(self, p: [f64; 2]) -> [f64; 2] {
        [self.x - self.w * p[1], self.y + self.w * p[0]]
    }
}

/// A planar rigid-body inertia about the reference point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct PInertia {
    m: f64,
    h: [f64; 2],
    i: f64,
}

impl PInertia {
    #[inline(always)]
    fn add(self, o: PInertia) -> PInertia {
        PInertia { m: self.m + o.m, h: [self.h[0] + o.h[0], self.h[1] + o.h[1]], i: self.i + o.i }
    }
    #[inline(always)]
    fn mul(self, v: P3) -> P3 {
        let h = self.h;
        P3 {
            w: self.i * v.w + h[0] * v.y - h[1] * v.x,
            x: self.m * v.x - h[1] * v.w,
            y: self.m * v.y + h[0] * v.w,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum PJoint {
    Revolute,
    /// `q = (x, y, th)`, translations along the joint frame's axes.
    Floating,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct PContact {
    body: usize,
    centre: [f64; 2],
    /// `-radius n`: from the arc's centre to the contact point, world axes.
    offset: [f64; 2],
    normal: [f64; 2],
}

/// The constant planar view of a [`Model`] ([`PlanarTree::new`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarTree {
    parent: Vec<Option<usize>>,
    joint: Vec<PJoint>,
    /// The joint frame on the parent: its angle's cosine and sine, and its origin (parent axes).
    phi: Vec<[f64; 2]>,
    at: Vec<[f64; 2]>,
    q_start: Vec<usize>,
    v_start: Vec<usize>,
    mass: Vec<f64>,
    com: Vec<[f64; 2]>,
    izz: Vec<f64>,
    gravity: [f64; 2],
    contacts: Vec<PContact>,
    nq: usize,
    nv: usize,
    max_rows: usize,
    /// Each velocity coordinate's parent on the path to the root ([`NONE`] at a root's first).
    dof_parent: Vec<usize>,
}

impl PlanarTree {
    /// The planar view of `model`, or None if a joint, body, contact or gravity leaves the
    /// x-y plane (a revolute axis other than +z, a placement turned about another axis or
    /// off z = 0, a mass centre off the plane, products of inertia with z, a spatial joint,
    /// a spatial contact).
    pub fn new(model: &Model) -> Option<PlanarTree> {
        let nb = model.nb();
        let mut t = PlanarTree {
            parent: model.parent.clone(),
            joint: Vec::with_capacity(nb),
            phi: Vec::with_capacity(nb),
            at: Vec::with_capacity(nb),
            q_start: model.q_start.clone(),
            v_start: model.v_start.clone(),
            mass: Vec::with_capacity(nb),
            com: Vec::with_capacity(nb),
            izz: Vec::with_capacity(nb),
            gravity: [model.gravity[0], model.gravity[1]],
            contacts: Vec::with_capacity(model.contacts.len()),
            nq: model.nq,
            nv: model.nv,
            max_rows: model.contacts.iter().map(|k| k.rows.count()).sum::<usize>() + model.nv,
            dof_parent: vec![NONE; model.nv],
        };
        if model.gravity[2] != 0.0 {
            return None;
        }
        for (j, b) in model.joints.iter().zip(&model.bodies) {
            let kind = match j.kind {
                JointKind::Revolute { axis: [0.0, 0.0, 1.0] } => PJoint::Revolute,
                JointKind::Planar => PJoint::Floating,
                _ => return None,
            };
            let e = j.placement.rot;
            let about_z = e[2] == [0.0, 0.0, 1.0] && e[0][2] == 0.0 && e[1][2] == 0.0;
            let ic = b.inertia_com;
            if !about_z
                || j.placement.trans[2] != 0.0
                || b.com[2] != 0.0
                || ic[0][2] != 0.0
                || ic[1][2] != 0.0
            {
                return None;
            }
            // E = R^T: row 0 is (cos, sin)
            t.joint.push(kind);
            t.phi.push([e[0][0], e[0][1]]);
            t.at.push([j.placement.trans[0], j.placement.trans[1]]);
            t.mass.push(b.mass);
            t.com.push([b.com[0], b.com[1]]);
            t.izz.push(ic[2][2]);
        }
        for k in &model.contacts {
            if k.rows != ContactRows::Planar || k.centre[2] != 0.0 || k.normal[2] != 0.0 {
                return None;
            }
            t.contacts.push(PContact {
                body: k.body,
                centre: [k.centre[0], k.centre[1]],
                offset: [-k.radius * k.normal[0], -k.radius * k.normal[1]],
                normal: [k.normal[0], k.normal[1]],
            });
        }
        for i in 0..nb {
            let vs = t.v_start[i];
            for l in 0..t.ncols(i) {
                t.dof_parent[vs + l] = match (l, t.parent[i]) {
                    (0, None) => NONE,
                    (0, Some(p)) => t.v_start[p] + t.ncols(p) - 1,
                    _ => vs + l - 1,
                };
            }
        }
        Some(t)
    }

    fn ncols(&self, i: usize) -> usize {
        match self.joint[i] {
            PJoint::Revolute => 1,
            PJoint::Floating => 3,
        }
    }
}

/// The workspace of [`planar_constrained_dynamics`], allocated once for a tree.
#[derive(Clone, Debug)]
pub struct PlanarData {
    /// Body angle's cosine and sine, origin (about the reference point), joint columns (the
    /// first `ncols`), body velocities.
    rot: Vec<[f64; 2]>,
    origin: Vec<[f64; 2]>,
    cols: Vec<[P3; 3]>,
    vel: Vec<P3>,
    /// Bias accelerations (no gravity, `q'' = 0`), then forces.
    acc: Vec<P3>,
    force: Vec<P3>,
    inertia: Vec<PInertia>,
    /// `C v + g`, `q''`, `M` (row-major) and its factor.
    pub bias: Vec<f64>,
    pub qdd: Vec<f64>,
    pub mass: Vec<f64>,
    pub chol: Vec<f64>,
    tmp: Vec<f64>,
    /// Constraint rows: `J`, `J' v`, multipliers, `L^-1 J^T`, `J M^-1 J^T` and its factor.
    pub rows: usize,
    pub jac: Vec<f64>,
    pub jdot_v: Vec<f64>,
    pub lambda: Vec<f64>,
    linv_jt: Vec<f64>,
    schur: Vec<f64>,
    schur_chol: Vec<f64>,
    /// The locked coordinates eliminated: each row's locked coordinate ([`NONE`] for a contact
    /// row) or its contact's body, the free coordinates, their indices and parents among
    /// themselves, and `M`, `H`'s diagonal, `tau - C v - g`, the contact rows, their paths'
    /// tips and their multipliers on those.
    row_lock: Vec<usize>,
    row_body: Vec<usize>,
    locked: Vec<bool>,
    free: Vec<usize>,
    free_index: Vec<usize>,
    free_parent: Vec<usize>,
    mass_free: Vec<f64>,
    diag: Vec<f64>,
    qdd_free: Vec<f64>,
    jac_free: Vec<f64>,
    tips: Vec<usize>,
    lambda_free: Vec<f64>,
}

impl PlanarData {
    pub fn new(tree: &PlanarTree) -> PlanarData {
        let (nb, nv, r) = (tree.parent.len(), tree.nv, tree.max_rows);
        PlanarData {
            rot: vec![[1.0, 0.0]; nb],
            origin: vec![[0.0; 2]; nb],
            cols: vec![[P3::default(); 3]; nb],
            vel: vec![P3::default(); nb],
            acc: vec![P3::default(); nb],
            force: vec![P3::default(); nb],
            inertia: vec![PInertia::default(); nb],
            bias: vec![0.0; nv],
            qdd: vec![0.0; nv],
            mass: vec![0.0; nv * nv],
            chol: vec![0.0; nv * nv],
            tmp: vec![0.0; nv],
            rows: 0,
            jac: vec![0.0; r * nv],
            jdot_v: vec![0.0; r],
            lambda: vec![0.0; r],
            linv_jt: vec![0.0; r * nv],
            schur: vec![0.0; r * r],
            schur_chol: vec![0.0; r * r],
            row_lock: vec![NONE; r],
            row_body: vec![NONE; r],
            locked: vec![false; nv],
            free: Vec::with_capacity(nv),
            free_index: vec![NONE; nv],
            free_parent: vec![NONE; nv],
            mass_free: vec![0.0; nv * nv],
            diag: vec![0.0; nv],
            qdd_free: vec![0.0; nv],
            jac_free: vec![0.0; r * nv],
            tips: vec![NONE; r],
            lambda_free: vec![0.0; r],
        }
    }
}

/// Kinematics, the bias `C v + g` (RNEA at `q'' = 0`) and `M` (CRBA) into `d`.
fn dynamics_terms(t: &PlanarTree, d: &mut PlanarData, q: &[f64], v: &[f64]) {
    let nv = t.nv;
    let mut reference = None;
    for i in 0..t.parent.len() {
        let (qs, vs) = (t.q_start[i], t.v_start[i]);
        let (ang_p, org_p, vel_p, acc_p) = match t.parent[i] {
            Some(p) => (d.rot[p], d.origin[p], d.vel[p], d.acc[p]),
            None => ([1.0, 0.0], [0.0, 0.0], P3::default(), P3::default()),
        };
        // the joint frame: turned by phi on the parent, its origin at `at` (parent axes)
        let [cf, sf] = t.phi[i];
        let jr = [ang_p[0] * cf - ang_p[1] * sf, ang_p[1] * cf + ang_p[0] * sf];
        let a = t.at[i];
        let mut o =
            [org_p[0] + ang_p[0] * a[0] - ang_p[1] * a[1], org_p[1] + ang_p[1] * a[0] + ang_p[0] * a[1]];
        let th = match t.joint[i] {
            PJoint::Revolute => q[qs],
            PJoint::Floating => {
                let (x, y) = (q[qs], q[qs + 1]);
                o = [o[0] + jr[0] * x - jr[1] * y, o[1] + jr[1] * x + jr[0] * y];
                q[qs + 2]
            }
        };
        if t.parent[i].is_none() && reference.is_none() {
            reference = Some(o);
        }
        let r0 = reference.unwrap_or([0.0; 2]);
        if t.parent[i].is_none() {
            o = [o[0] - r0[0], o[1] - r0[1]];
        }
        let (s, c) = sin_cos_f64(th);
        let rot = [jr[0] * c - jr[1] * s, jr[1] * c + jr[0] * s];
        let spin = P3 { w: 1.0, x: o[1], y: -o[0] };
        let mut vel = vel_p;
        let mut acc = acc_p;
        match t.joint[i] {
            PJoint::Revolute => {
                d.cols[i][0] = spin;
                vel = vel.add(spin.scale(v[vs]));
                // the column is fixed in the parent and in the body alike
                acc = acc.add(vel.cross_motion(spin).scale(v[vs]));
            }
            PJoint::Floating => {
                let tx = P3 { w: 0.0, x: jr[0], y: jr[1] };
                let ty = P3 { w: 0.0, x: -jr[1], y: jr[0] };
                d.cols[i] = [tx, ty, spin];
                vel = vel.add(tx.scale(v[vs])).add(ty.scale(v[vs + 1]));
                // translations fixed in the parent's frame, the spin in the body's
                acc =
                    acc.add(vel_p.cross_motion(tx).scale(v[vs])).add(vel_p.cross_motion(ty).scale(v[vs + 1]));
                vel = vel.add(spin.scale(v[vs + 2]));
                acc = acc.add(vel.cross_motion(spin).scale(v[vs + 2]));
            }
        }
        d.rot[i] = rot;
        d.origin[i] = o;
        d.vel[i] = vel;
        d.acc[i] = acc;
        let cb = t.com[i];
        let cw = [o[0] + rot[0] * cb[0] - rot[1] * cb[1], o[1] + rot[1] * cb[0] + rot[0] * cb[1]];
        let m = t.mass[i];
        let inertia =
            PInertia { m, h: [m * cw[0], m * cw[1]], i: t.izz[i] + m * (cw[0] * cw[0] + cw[1] * cw[1]) };
        d.inertia[i] = inertia;
        // RNEA at q'' = 0, gravity as the base's upward acceleration
        let ag = P3 { w: acc.w, x: acc.x - t.gravity[0], y: acc.y - t.gravity[1] };
        d.force[i] = inertia.mul(ag).add(vel.cross_force(inertia.mul(vel)));
    }
    d.mass.fill(0.0);
    for i in (0..t.parent.len()).rev() {
        let (vs, n) = (t.v_start[i], t.ncols(i));
        let f = d.force[i];
        for k in 0..n {
            d.bias[vs + k] = d.cols[i][k].dot(f);
        }
        // CRBA: the composite inertia of i's subtree (its children already added in)
        let ic = d.inertia[i];
        for k in 0..n {
            let fk = ic.mul(d.cols[i][k]);
            let col = vs + k;
            for l in 0..n {
                d.mass[(vs + l) * nv + col] = d.cols[i][l].dot(fk);
            }
            let mut j = i;
            while let Some(p) = t.parent[j] {
                j = p;
                let vj = t.v_start[j];
                for l in 0..t.ncols(j) {
                    let mjk = d.cols[j][l].dot(fk);
                    d.mass[(vj + l) * nv + col] = mjk;
                    d.mass[col * nv + vj + l] = mjk;
                }
            }
        }
        if let Some(p) = t.parent[i] {
            d.force[p] = d.force[p].add(f);
            d.inertia[p] = d.inertia[p].add(ic);
        }
    }
}

/// `J` and `J' v` of `constraints` into `d`; returns the rows.
fn constraint_rows(
    t: &PlanarTree,
    d: &mut PlanarData,
    constraints: &[Constraint],
) -> Result<usize, MultibodyError> {
    let nv = t.nv;
    let mut rows = 0;
    for k in constraints {
        rows += match *k {
            Constraint::Contact(i) | Constraint::ContactNormal(i) if i >= t.contacts.len() => {
                return Err(MultibodyError::NoSuchConstraint {
                    what: "contact",
                    index: i,
                    count: t.contacts.len(),
                });
            }
            Constraint::Lock(i) if i >= nv => {
                return Err(MultibodyError::NoSuchConstraint {
                    what: "velocity coordinate",
                    index: i,
                    count: nv,
                });
            }
            Constraint::Contact(_) => 2,
            _ => 1,
        };
    }
    if rows > t.max_rows {
        return Err(MultibodyError::TooManyConstraints { rows, max: t.max_rows });
    }
    d.rows = rows;
    d.jac[..rows * nv].fill(0.0);
    let mut row = 0;
    for k in constraints {
        let (i, normal_only) = match *k {
            Constraint::Contact(i) => (i, false),
            Constraint::ContactNormal(i) => (i, true),
            Constraint::Lock(v) => {
                d.jac[row * nv + v] = 1.0;
                d.jdot_v[row] = 0.0;
                d.row_lock[row] = v;
                d.row_body[row] = NONE;
                row += 1;
                continue;
            }
        };
        let ct = &t.contacts[i];
        let b = ct.body;
        let (o, r) = (d.origin[b], d.rot[b]);
        let c = ct.centre;
        let pc = [o[0] + r[0] * c[0] - r[1] * c[1], o[1] + r[1] * c[0] + r[0] * c[1]];
        let p = [pc[0] + ct.offset[0], pc[1] + ct.offset[1]];
        // J' v: the centre's acceleration at q'' = 0, a(pc) + w z x v(pc), plus al z x offset
        let (vb, ab) = (d.vel[b], d.acc[b]);
        let vpc = vb.at(pc);
        let apc = ab.at(pc);
        let acc =
            [apc[0] - vb.w * vpc[1] - ab.w * ct.offset[1], apc[1] + vb.w * vpc[0] + ab.w * ct.offset[0]];
        let n = ct.normal;
        let mut j = Some(b);
        while let Some(bj) = j {
            for l in 0..t.ncols(bj) {
                let col = t.v_start[bj] + l;
                let vp = d.cols[bj][l].at(p);
                if normal_only {
                    d.jac[row * nv + col] = n[0] * vp[0] + n[1] * vp[1];
                } else {
                    d.jac[row * nv + col] = vp[0];
                    d.jac[(row + 1) * nv + col] = vp[1];
                }
            }
            j = t.parent[bj];
        }
        if normal_only {
            d.jdot_v[row] = n[0] * acc[0] + n[1] * acc[1];
            d.row_lock[row] = NONE;
            d.row_body[row] = b;
            row += 1;
        } else {
            d.jdot_v[row] = acc[0];
            d.jdot_v[row + 1] = acc[1];
            d.row_lock[row..row + 2].fill(NONE);
            d.row_body[row..row + 2].fill(b);
            row += 2;
        }
    }
    Ok(rows)
}

/// [`super::constrained_dynamics`] on a planar tree: `q''` and the multipliers (in the order
/// of `constraints`: a contact's world x and y force on the body, a normal row's force, a
/// lock's generalized force) at `(q, v)` under `tau`. The constraint rows must be
/// independent.
///
/// A lock's row is the unit row of its coordinate, so the locked coordinates are eliminated
/// rather than solved for: `M`, `tau - C v - g` and the contact rows are taken on the free
/// coordinates `f` (a tree still, each free coordinate's parent its nearest free ancestor),
/// `M_ff q_f'' = tau_f - b_f + J_f^T l` is solved with `J_f q_f'' = -J' v`, and each lock's
/// multiplier is the force that holds its coordinate, `l_k = (M q'' + C v + g - tau - J^T l)_k`.
/// `M_ff = L^T L` is factored from the leaves in (`tree_factor.rs`), so `W = L^-T J_f^T`
/// keeps each contact row on its body's path, `J M^-1 J^T = W^T W` sums over the paths' common
/// part, and `M^-1 J^T l = L^-1 (W l)`.
pub fn planar_constrained_dynamics<'a>(
    tree: &PlanarTree,
    d: &'a mut PlanarData,
    q: &[f64],
    v: &[f64],
    tau: &[f64],
    constraints: &[Constraint],
) -> Result<(&'a [f64], &'a [f64]), MultibodyError> {
    check_len("q", q, tree.nq)?;
    check_len("v", v, tree.nv)?;
    check_len("tau", tau, tree.nv)?;
    let nv = tree.nv;
    dynamics_terms(tree, d, q, v);
    let m = constraint_rows(tree, d, constraints)?;
    const WHAT: &str = "constraint matrix J M^-1 J^T";
    d.locked.fill(false);
    for r in 0..m {
        let k = d.row_lock[r];
        if k != NONE {
            if d.locked[k] {
                // the same unit row twice: J M^-1 J^T is singular
                return Err(MultibodyError::NotPositiveDefinite {
                    what: WHAT,
                    pivot: r,
                    size: m,
                    value: 0.0,
                });
            }
            d.locked[k] = true;
        }
    }
    d.free.clear();
    d.free.extend((0..nv).filter(|&k| !d.locked[k]));
    let nf = d.free.len();
    // the nearest free coordinate at or above each coordinate
    let nearest_free = |d: &PlanarData, mut k: usize| {
        while k != NONE && d.locked[k] {
            k = tree.dof_parent[k];
        }
        if k == NONE { NONE } else { d.free_index[k] }
    };
    for (a, &i) in d.free.iter().enumerate() {
        d.free_index[i] = a;
    }
    for a in 0..nf {
        let p = nearest_free(d, tree.dof_parent[d.free[a]]);
        d.free_parent[a] = p;
    }
    for (a, &i) in d.free.iter().enumerate() {
        let (row, out) = (&d.mass[i * nv..(i + 1) * nv], &mut d.mass_free[a * nf..(a + 1) * nf]);
        for (o, &j) in out.iter_mut().zip(&d.free) {
            *o = row[j];
        }
        d.qdd_free[a] = tau[i] - d.bias[i];
    }
    let parent = &d.free_parent[..nf];
    ltl_factor(&mut d.mass_free, &mut d.diag, nf, parent, "mass matrix")?;
    let l = &d.mass_free[..nf * nf];
    ltl_solve_transposed(l, &mut d.qdd_free, nf, parent);
    ltl_solve(l, &mut d.qdd_free, nf, parent);
    // the contact rows on the free coordinates, each with W_r = L^-T J_r^T on its path
    let mut mc = 0;
    for r in 0..m {
        if d.row_lock[r] != NONE {
            continue;
        }
        let b = d.row_body[r];
        let tip = nearest_free(d, tree.v_start[b] + tree.ncols(b) - 1);
        let row = &d.jac[r * nv..(r + 1) * nv];
        let out = &mut d.jac_free[mc * nf..(mc + 1) * nf];
        for (o, &j) in out.iter_mut().zip(&d.free) {
            *o = row[j];
        }
        d.lambda_free[mc] = -d.jdot_v[r] - out.iter().zip(&d.qdd_free[..nf]).map(|(a, b)| a * b).sum::<f64>();
        let w = &mut d.linv_jt[mc * nf..(mc + 1) * nf];
        w.copy_from_slice(out);
        if tip != NONE {
            ltl_solve_transposed_on_path(l, w, nf, parent, tip);
        }
        d.tips[mc] = tip;
        mc += 1;
    }
    for r in 0..mc {
        for s in 0..=r {
            let (wr, ws) = (&d.linv_jt[r * nf..(r + 1) * nf], &d.linv_jt[s * nf..(s + 1) * nf]);
            let mut a = 0.0;
            let mut k = d.tips[r];
            while k != NONE {
                a += wr[k] * ws[k];
                k = parent[k];
            }
            d.schur[r * mc + s] = a;
            d.schur[s * mc + r] = a;
        }
    }
    cholesky(&d.schur[..mc * mc], &mut d.schur_chol[..mc * mc], mc, WHAT)?;
    cholesky_solve(&d.schur_chol[..mc * mc], &mut d.lambda_free[..mc], mc);
    // q'' = M^-1 (tau - b) + L^-1 (W l)
    d.tmp[..nf].fill(0.0);
    for (r, lr) in d.lambda_free[..mc].iter().enumerate() {
        for (x, w) in d.tmp[..nf].iter_mut().zip(&d.linv_jt[r * nf..(r + 1) * nf]) {
            *x += w * lr;
        }
    }
    ltl_solve(l, &mut d.tmp, nf, parent);
    d.qdd.fill(0.0);
    for (a, &i) in d.free.iter().enumerate() {
        d.qdd[i] = d.qdd_free[a] + d.tmp[a];
    }
    // the multipliers in the constraints' order: the contacts' from the solve, the locks'
    // from their coordinates' balance
    let mut c = 0;
    for r in 0..m {
        if d.row_lock[r] == NONE {
            d.lambda[r] = d.lambda_free[c];
            c += 1;
        }
    }
    for r in 0..m {
        let k = d.row_lock[r];
        if k == NONE {
            continue;
        }
        let mut f = d.bias[k] - tau[k];
        for (mkj, a) in d.mass[k * nv..(k + 1) * nv].iter().zip(&d.qdd) {
            f += mkj * a;
        }
        for s in 0..m {
            if d.row_lock[s] == NONE {
                f -= d.jac[s * nv + k] * d.lambda[s];
            }
        }
        d.lambda[r] = f;
    }
    Ok((&d.qdd, &d.lambda[..m]))
}
