//! The nine-segment model of human gait driven by joint moments, in every phase of the gait
//! cycle (Hu, Lin, Abel & Allaire, seed 004): per foot off the ground, on its heel, flat, or on
//! its toes, so single support (one foot in contact) and double support (both: a closed chain).
//!
//! The raw model is `M q'' + C v + g = B u + J^T l` with the contact constraints `J q'' + J' v
//! = 0` of the phase (the multibody core's [`constrained_dynamics`]); `B` puts the eight joint
//! moments `u` (hip, knee, ankle, toe, left then right) on the joint coordinates. Solving the
//! multipliers out gives, for each phase, the control system model of the seed,
//!
//! `x' = f(x) + g(x) u`, `x = (q, v)`, and the ground reactions `l = l_0(x) + L(x) u`,
//!
//! with `f = (v, q''_0)`, `q''_0` and `l_0` the constrained accelerations and multipliers at
//! `u = 0`, and the columns of `g` and `L` those of a unit moment at each joint:
//! `q''_k = P M^-1 B e_k`, `P = 1 - M^-1 J^T (J M^-1 J^T)^-1 J`, and
//! `l_k = -(J M^-1 J^T)^-1 J M^-1 B e_k`.
//!
//! A foot's contact is physical while every normal force is positive, every contact force is
//! inside the friction cone `|F_t| <= mu F_n`, and the centre of pressure lies under the foot:
//! for a flat foot (heel held, ball on the ground) the centre of pressure lies between heel and
//! ball exactly when both normal forces are positive, so the first check covers the last.

use crate::human::body::{HumanBody, NineSegmentTree};
use crate::human::error::HumanError;
use crate::human::error::Result;
use crate::mech::multibody::{
    Constraint, Data, PlanarData, PlanarTree, cholesky_solve, constrained_dynamics, constraint_positions,
    constraint_response, contact_point, forward_kinematics, impulse_solve, planar_constrained_dynamics,
    project_configuration,
};
use crate::num::OdeSystem;
use std::cell::RefCell;

/// Joint moments of the model: hip, knee, ankle, toe, left then right.
pub const NU: usize = 8;
/// Velocity coordinates of the model: the HAT's x, y and angle, and the eight joints.
const MAX_NV: usize = 3 + NU;

/// How one foot touches the ground.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FootContact {
    /// In the air.
    Off,
    /// On the heel point (after foot strike).
    Heel,
    /// Flat: heel held, ball (metatarsal head) on the ground.
    Flat,
    /// On the toes: with free toes, the ball held and the toe tip on the ground (the rear foot
    /// turns about the ball, the toes lie flat); with the toes locked, the toe tip held.
    Toe,
}

impl FootContact {
    pub fn label(self) -> &'static str {
        match self {
            FootContact::Off => "off",
            FootContact::Heel => "heel",
            FootContact::Flat => "flat",
            FootContact::Toe => "toe",
        }
    }
}

/// A phase of the gait cycle: each foot's contact (left, right), and whether the toe joints
/// are locked (a trial without a toe marker).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Phase {
    pub feet: [FootContact; 2],
    pub toes_locked: bool,
}

impl Phase {
    /// Both feet on the ground.
    pub fn double_support(&self) -> bool {
        self.feet.iter().all(|f| *f != FootContact::Off)
    }
    /// "off/heel/flat/toe" left, then right.
    pub fn label(&self) -> String {
        format!("{}-{}", self.feet[0].label(), self.feet[1].label())
    }
}

/// The control system model at one state: `x' = f + g u`, `l = l0 + lg u`.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlForm {
    /// `2 nv` entries.
    pub f: Vec<f64>,
    /// `2 nv x NU`, row-major.
    pub g: Vec<f64>,
    /// `rows` entries: the multipliers at `u = 0`.
    pub l0: Vec<f64>,
    /// `rows x NU`, row-major.
    pub lg: Vec<f64>,
}

/// A foot's ground reaction: force (world x, y) \[N\], moment about the world origin [N m], and
/// the centre of pressure on the ground `y = 0` (NaN while the vertical force is not positive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootLoad {
    pub force: [f64; 2],
    pub moment: f64,
    pub cop: f64,
}

impl FootLoad {
    /// The load of a ground wrench `(F_x, F_y, M)` (moment about the origin): its centre of
    /// pressure on `y = 0` is `M / F_y` while `F_y > 0`.
    pub fn from_wrench(w: [f64; 3]) -> FootLoad {
        FootLoad { force: [w[0], w[1]], moment: w[2], cop: if w[1] > 0.0 { w[2] / w[1] } else { f64::NAN } }
    }
}

/// How far a phase's contacts are from being unphysical (each positive while physical).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMargins {
    /// Smallest normal force \[N\].
    pub normal: f64,
    /// Smallest `mu F_n - |F_t|` \[N\].
    pub friction: f64,
}

/// Constraints of a phase at most: two per foot and the two toe locks.
pub const MAX_CONSTRAINTS: usize = 6;

/// A phase's constraints (in the order of [`NineSegment::constraints`]), held without a heap
/// allocation so that a right-hand side can build them; reads as a `[Constraint]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PhaseConstraints {
    items: [Constraint; MAX_CONSTRAINTS],
    len: usize,
}

impl PhaseConstraints {
    fn push(&mut self, c: Constraint) {
        self.items[self.len] = c;
        self.len += 1;
    }
}

impl std::ops::Deref for PhaseConstraints {
    type Target = [Constraint];
    fn deref(&self) -> &[Constraint] {
        &self.items[..self.len]
    }
}

impl<'a> IntoIterator for &'a PhaseConstraints {
    type Item = &'a Constraint;
    type IntoIter = std::slice::Iter<'a, Constraint>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// The model with its workspaces: the spatial core's, and the planar fast path's that the
/// right-hand sides run on ([`NineSegment::rates`]).
#[derive(Debug, Clone)]
pub struct NineSegment {
    pub body: HumanBody,
    pub tree: NineSegmentTree,
    pub data: Data<f64>,
    pub planar: PlanarTree,
    pub planar_data: PlanarData,
}

impl NineSegment {
    pub fn new(body: &HumanBody) -> Result<NineSegment> {
        body.check()?;
        let tree = body.nine_segment_tree()?;
        let data = Data::new(&tree.model);
        let planar = PlanarTree::new(&tree.model).ok_or_else(|| HumanError::Invalid {
            what: body.name.clone(),
            reason: "the nine-segment tree is not planar".into(),
        })?;
        let planar_data = PlanarData::new(&planar);
        Ok(NineSegment { body: body.clone(), tree, data, planar, planar_data })
    }

    /// Velocity coordinates of the joint moments (`B e_k` is the unit vector there).
    pub fn actuated(&self) -> [usize; NU] {
        let [l, r] = self.tree.legs;
        [
            l.joints[0],
            l.joints[1],
            l.joints[2],
            l.joints[3],
            r.joints[0],
            r.joints[1],
            r.joints[2],
            r.joints[3],
        ]
    }

    /// The constraints of a phase: per foot (left, right) its contact rows, then the locks.
    pub fn constraints(&self, phase: &Phase) -> PhaseConstraints {
        let mut c = PhaseConstraints { items: [Constraint::Lock(0); MAX_CONSTRAINTS], len: 0 };
        for (leg, foot) in self.tree.legs.iter().zip(phase.feet) {
            match foot {
                FootContact::Off => {}
                FootContact::Heel => c.push(Constraint::Contact(leg.heel)),
                FootContact::Flat => {
                    c.push(Constraint::Contact(leg.heel));
                    c.push(Constraint::ContactNormal(leg.ball));
                }
                FootContact::Toe if phase.toes_locked => c.push(Constraint::Contact(leg.toe_tip)),
                FootContact::Toe => {
                    c.push(Constraint::Contact(leg.ball));
                    c.push(Constraint::ContactNormal(leg.toe_tip));
                }
            }
        }
        if phase.toes_locked {
            for leg in &self.tree.legs {
                c.push(Constraint::Lock(leg.joints[3]));
            }
        }
        c
    }

    /// Generalized forces of the joint moments.
    pub fn tau(&self, u: &[f64; NU]) -> Vec<f64> {
        let mut tau = vec![0.0; self.tree.model.nv];
        for (k, j) in self.actuated().iter().enumerate() {
            tau[*j] = u[k];
        }
        tau
    }

    /// `q''` at `(q, v)` under the generalized forces `tau` and `constraints`, on the planar
    /// fast path ([`planar_constrained_dynamics`]; the same as [`NineSegment::accelerations`]
    /// to rounding).
    pub fn rates(
        &mut self,
        q: &[f64],
        v: &[f64],
        tau: &[f64],
        constraints: &[Constraint],
    ) -> std::result::Result<&[f64], crate::mech::multibody::MultibodyError> {
        let (qdd, _) =
            planar_constrained_dynamics(&self.planar, &mut self.planar_data, q, v, tau, constraints)?;
        Ok(qdd)
    }

    /// `q''` and the multipliers at `(q, v)` under moments `u` in `phase`.
    pub fn accelerations(
        &mut self,
        q: &[f64],
        v: &[f64],
        u: &[f64; NU],
        phase: &Phase,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let cons = self.constraints(phase);
        let tau = self.tau(u);
        let (qdd, l) = constrained_dynamics(&self.tree.model, &mut self.data, q, v, &tau, &cons)?;
        Ok((qdd.to_vec(), l.to_vec()))
    }

    /// The control system model `x' = f(x) + g(x) u`, `l = l0(x) + lg(x) u` of `phase` at `x`.
    pub fn control_form(&mut self, q: &[f64], v: &[f64], phase: &Phase) -> Result<ControlForm> {
        let nv = self.tree.model.nv;
        let (qdd0, l0) = self.accelerations(q, v, &[0.0; NU], phase)?;
        let m = l0.len();
        let mut f = v.to_vec();
        f.extend_from_slice(&qdd0);
        let mut g = vec![0.0; 2 * nv * NU];
        let mut lg = vec![0.0; m * NU];
        let d = &self.data;
        let mut y = vec![0.0; nv];
        let mut z = vec![0.0; nv];
        let mut jy = vec![0.0; m];
        for (k, j) in self.actuated().iter().enumerate() {
            // y = M^-1 B e_k; l_k = -(J M^-1 J^T)^-1 J y; q''_k = y + M^-1 J^T l_k
            y.fill(0.0);
            y[*j] = 1.0;
            cholesky_solve(&d.chol, &mut y, nv);
            for (r, x) in jy.iter_mut().enumerate() {
                *x = -d.jac[r * nv..(r + 1) * nv].iter().zip(&y).map(|(a, b)| a * b).sum::<f64>();
            }
            cholesky_solve(&d.schur_chol[..m * m], &mut jy, m);
            for (r, lr) in jy.iter().enumerate() {
                lg[r * NU + k] = *lr;
            }
            constraint_response(nv, &d.chol, &d.linv_jt, &jy, &mut z);
            for (yc, zc) in y.iter_mut().zip(&z) {
                *yc += zc;
            }
            for (c, yc) in y.iter().enumerate() {
                g[(nv + c) * NU + k] = *yc;
            }
        }
        Ok(ControlForm { f, g, l0, lg })
    }

    /// Each foot's ground reaction from the multipliers `l` of `phase` (after kinematics at the
    /// same `q`, as [`NineSegment::accelerations`] leaves them).
    pub fn foot_loads(&self, phase: &Phase, l: &[f64]) -> [FootLoad; 2] {
        let model = &self.tree.model;
        let mut loads = [FootLoad { force: [0.0; 2], moment: 0.0, cop: f64::NAN }; 2];
        let mut row = 0;
        let cons = self.constraints(phase);
        for k in &cons {
            let (point, f, n) = match *k {
                Constraint::Contact(i) => (i, [l[row], l[row + 1]], 2),
                Constraint::ContactNormal(i) => (i, [0.0, l[row]], 1),
                Constraint::Lock(_) => {
                    row += 1;
                    continue;
                }
            };
            let side = self
                .tree
                .legs
                .iter()
                .position(|leg| [leg.heel, leg.ball, leg.toe_tip].contains(&point))
                .unwrap_or(0);
            let p = contact_point(model, &self.data, point);
            let load = &mut loads[side];
            load.force[0] += f[0];
            load.force[1] += f[1];
            load.moment += p[0] * f[1] - p[1] * f[0];
            row += n;
        }
        loads.map(|l| FootLoad::from_wrench([l.force[0], l.force[1], l.moment]))
    }

    /// The physical-contact margins of the multipliers `l` of `phase`.
    pub fn contact_margins(&self, phase: &Phase, l: &[f64]) -> ContactMargins {
        let mu = self.body.friction;
        let mut out = ContactMargins { normal: f64::INFINITY, friction: f64::INFINITY };
        let mut row = 0;
        for k in &self.constraints(phase) {
            match k {
                Constraint::Contact(_) => {
                    let (ft, fn_) = (l[row], l[row + 1]);
                    out.normal = out.normal.min(fn_);
                    out.friction = out.friction.min(mu * fn_ - ft.abs());
                    row += 2;
                }
                Constraint::ContactNormal(_) => {
                    out.normal = out.normal.min(l[row]);
                    row += 1;
                }
                Constraint::Lock(_) => row += 1,
            }
        }
        out
    }

    /// Where the constraint rows of `phase` are at `q` (the anchors a step is projected back
    /// onto): contact points' world coordinates, heights of normal rows, locked angles.
    pub fn anchors(&mut self, q: &[f64], phase: &Phase) -> Result<Vec<f64>> {
        let cons = self.constraints(phase);
        let zero = vec![0.0; self.tree.model.nv];
        forward_kinematics(&self.tree.model, &mut self.data, q, &zero)?;
        let mut out = vec![0.0; self.data.max_rows];
        let m = constraint_positions(&self.tree.model, &self.data, q, &cons, &mut out)?;
        out.truncate(m);
        Ok(out)
    }

    /// Project `(q, v)` back onto the constraints of `phase` at `anchors`: `q` by mass-weighted
    /// Gauss-Newton steps (to 1e-13), `v` by the `M`-orthogonal projection onto `J v = 0`.
    /// Returns the largest row error left in `q`.
    pub fn project(&mut self, q: &mut [f64], v: &mut [f64], phase: &Phase, anchors: &[f64]) -> Result<f64> {
        let cons = self.constraints(phase);
        let model = &self.tree.model;
        let err = project_configuration(model, &mut self.data, q, &cons, anchors, 1e-13, 8)?;
        let (vp, _) = impulse_solve(model, &mut self.data, q, v, &cons, None)?;
        v.copy_from_slice(vp);
        Ok(err)
    }

    /// World positions of every contact point (after kinematics at `q`).
    pub fn contact_points(&mut self, q: &[f64]) -> Result<Vec<[f64; 3]>> {
        let zero = vec![0.0; self.tree.model.nv];
        forward_kinematics(&self.tree.model, &mut self.data, q, &zero)?;
        Ok((0..self.tree.model.contacts.len())
            .map(|k| contact_point(&self.tree.model, &self.data, k))
            .collect())
    }
}

/// One phase's state equation under fixed joint moments, `x = (q, v)`, `x' = (v, q'')`; a state
/// the model cannot solve (a singular constraint matrix) gives NaN rates, which the integrators
/// reject.
#[derive(Debug)]
pub struct PhaseOde {
    pub model: RefCell<NineSegment>,
    pub phase: Phase,
    pub u: [f64; NU],
}

impl OdeSystem for PhaseOde {
    fn dim(&self) -> usize {
        2 * self.model.borrow().tree.model.nv
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let mut m = self.model.borrow_mut();
        let nv = m.tree.model.nv;
        let (q, v) = x.split_at(nv);
        dx[..nv].copy_from_slice(v);
        let cons = m.constraints(&self.phase);
        let mut tau = [0.0; MAX_NV];
        for (k, j) in m.actuated().iter().enumerate() {
            tau[*j] = self.u[k];
        }
        match m.rates(q, v, &tau[..nv], &cons) {
            Ok(qdd) => dx[nv..].copy_from_slice(qdd),
            Err(_) => dx[nv..].fill(f64::NAN),
        }
    }
}
