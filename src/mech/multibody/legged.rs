//! The core's tree of a legged walker ([`crate::mech::Model`]): the same links, bodies and
//! feet as a planar tree, with the maps from the walker's coordinates to the tree's.
//!
//! The tree's root is the stance link on a [`JointKind::Planar`] joint at the stance arc's
//! centre `C`; every other link hangs on a revolute joint about z at its lower joint. A link
//! at walker angle `th` (from the vertical, leaning forward) turns by `-th` about z, so its
//! frame's x axis is the walker's `p` and its y axis is `u`, and the walker's point
//! `a u + b p` is `(b, a, 0)` in the link's frame. Point masses join the deepest link on their
//! path. The maps are linear in the walker's coordinates:
//! - `q_root = (R (th_0 - g) t + R n, -th_0)` (the arc rolls), `q_k = -(th_k - th_parent)`,
//! - `v = A_phase w` with `A_phase` constant (the stance arc's roll, relative rates, locks),
//!
//! so the walker's mass matrix is `A^T M A` and its bias `-A^T (C v + g)` (no `A'` term).

use super::contact::Constraint;
use super::data::Data;
use super::error::MultibodyError;
use super::joint::JointKind;
use super::model::{Contact, ContactRows, Joint, Model, TreeError};
use super::spatial::{Inertia, Transform, mat_mul, skew};
use super::{bias_force, mass_matrix};
use crate::mech::{MAX_COORDS, MAX_LINKS, Model as LeggedModel, Point};
use crate::real::{Real, c};
use thiserror::Error;

/// Why a legged model has no tree.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LeggedTreeError {
    #[error("link {link} ('{name}'): {reason}")]
    NotATree { link: usize, name: String, reason: &'static str },
    #[error("body '{body}': its mass centre does not move with one link")]
    BodyOnSeveralLinks { body: String },
    #[error(transparent)]
    Tree(#[from] TreeError),
}

/// A legged walker's tree and its coordinate maps.
#[derive(Clone, Debug, PartialEq)]
pub struct LeggedTree {
    pub model: Model,
    /// The walker it was built from.
    pub legged: LeggedModel,
    /// The tree body of each link.
    pub body_of_link: Vec<usize>,
    /// The parent link of each link (`None` for the stance link).
    pub parent_link: Vec<Option<usize>>,
    /// Contacts of the stance foot and of the swing foot.
    pub stance_contact: usize,
    pub swing_contact: usize,
    /// `A_phase` (nv x n, row-major) for each phase, then for the impact's coordinate map.
    velocity_maps: Vec<Vec<f64>>,
}

/// The links on `pt`'s path other than `skip`.
fn path(pt: &Point, nl: usize, skip: usize) -> Vec<usize> {
    (0..nl).filter(|&k| k != skip && pt.on(k)).collect()
}

/// `pt - base` as the local point of link `link`'s frame, if it moves with that link only.
fn local(pt: &Point, base: &Point, link: usize, nl: usize) -> Option<[f64; 3]> {
    let d = pt.minus(base);
    if (0..nl).any(|k| k != link && d.on(k)) {
        return None;
    }
    let [a, b] = d.ab[link];
    Some([b, a, 0.0])
}

impl LeggedTree {
    /// The tree of `legged` (its root link must be link 0, as [`LeggedModel::legged`] builds).
    pub fn new(legged: &LeggedModel) -> Result<LeggedTree, LeggedTreeError> {
        let nl = legged.nl();
        let name = |k: usize| legged.links[k].name.clone();
        // the joint point of each link: its origin without its own term
        let joint_pt: Vec<Point> = (0..nl)
            .map(|k| {
                let mut p = legged.links[k].origin;
                p.ab[k] = [0.0, 0.0];
                p
            })
            .collect();
        let ancestors: Vec<Vec<usize>> = (0..nl).map(|k| path(&joint_pt[k], nl, k)).collect();
        if legged.root != 0 || !ancestors[0].is_empty() {
            return Err(LeggedTreeError::NotATree {
                link: 0,
                name: name(0),
                reason: "the stance link must be link 0, at the arc centre",
            });
        }
        let mut parent_link = vec![None; nl];
        for k in 1..nl {
            // the deepest ancestor: the one with the most ancestors of its own
            let p = ancestors[k].iter().copied().max_by_key(|&j| ancestors[j].len()).ok_or(
                LeggedTreeError::NotATree {
                    link: k,
                    name: name(k),
                    reason: "it is not connected to the stance link",
                },
            )?;
            if ancestors[p].len() + 1 != ancestors[k].len() {
                return Err(LeggedTreeError::NotATree {
                    link: k,
                    name: name(k),
                    reason: "its path is not a chain",
                });
            }
            parent_link[k] = Some(p);
        }
        // bodies to links, merged into one inertia per link (link frame, about its origin)
        let mut inertia = vec![Inertia::<f64>::zero(); nl];
        for b in &legged.bodies {
            let link = match b.link {
                Some(k) => k,
                None => (0..nl).filter(|&k| b.com.on(k)).max_by_key(|&k| ancestors[k].len()).unwrap_or(0),
            };
            let com = local(&b.com, &joint_pt[link], link, nl)
                .ok_or_else(|| LeggedTreeError::BodyOnSeveralLinks { body: b.name.clone() })?;
            let i_c = if b.link.is_some() { b.inertia } else { 0.0 };
            let rot = [[0.0; 3], [0.0; 3], [0.0, 0.0, i_c]];
            inertia[link] = inertia[link].add(&Inertia::from_com(b.mass, com, rot));
        }
        // the tree, parents before children (fewer ancestors first)
        let mut order: Vec<usize> = (0..nl).collect();
        order.sort_by_key(|&k| ancestors[k].len());
        let mut model = Model::new([0.0, -legged.gravity, 0.0]);
        let mut body_of_link = vec![usize::MAX; nl];
        for &k in &order {
            let (parent, joint) = match parent_link[k] {
                None => (None, Joint { kind: JointKind::Planar, placement: Transform::identity() }),
                Some(p) => {
                    let r = local(&joint_pt[k], &joint_pt[p], p, nl).ok_or(LeggedTreeError::NotATree {
                        link: k,
                        name: name(k),
                        reason: "its joint does not move with its parent link",
                    })?;
                    (
                        Some(body_of_link[p]),
                        Joint {
                            kind: JointKind::Revolute { axis: [0.0, 0.0, 1.0] },
                            placement: Transform::translation(r),
                        },
                    )
                }
            };
            let ii = &inertia[k];
            let com = if ii.mass > 0.0 { ii.h.map(|h| h / ii.mass) } else { [0.0; 3] };
            let cc = mat_mul(&skew(com), &skew(com));
            let i_com = std::array::from_fn(|a| std::array::from_fn(|b| ii.rot[a][b] + ii.mass * cc[a][b]));
            body_of_link[k] = model.add_body(parent, joint, &name(k), ii.mass, com, i_com)?;
        }
        let (s, co) = legged.slope.sin_cos();
        let normal = [s, co, 0.0];
        let stance_contact = model.add_contact(Contact {
            name: "stance foot".into(),
            body: body_of_link[0],
            centre: [0.0; 3],
            radius: legged.radius,
            normal,
            rows: ContactRows::Planar,
        })?;
        let sl = legged.swing_foot_link;
        let centre = local(&legged.swing_foot, &joint_pt[sl], sl, nl)
            .ok_or_else(|| LeggedTreeError::BodyOnSeveralLinks { body: "swing foot".into() })?;
        let swing_contact = model.add_contact(Contact {
            name: "swing foot".into(),
            body: body_of_link[sl],
            centre,
            radius: legged.radius,
            normal,
            rows: ContactRows::Planar,
        })?;
        let mut tree = LeggedTree {
            model,
            legged: legged.clone(),
            body_of_link,
            parent_link,
            stance_contact,
            swing_contact,
            velocity_maps: Vec::new(),
        };
        let maps: Vec<Vec<f64>> = legged
            .phases
            .iter()
            .map(|p| tree.map_of(&p.coord_of))
            .chain(std::iter::once(tree.map_of(&legged.impact_coord_of)))
            .collect();
        tree.velocity_maps = maps;
        Ok(tree)
    }

    /// `A` for the rate coordinates `coord_of` of the links.
    fn map_of(&self, coord_of: &[usize; MAX_LINKS]) -> Vec<f64> {
        let (nv, n) = (self.model.nv, self.legged.n);
        let mut a = vec![0.0; nv * n];
        let (t, _) = crate::mech::slope_axes(&self.legged);
        let r = self.legged.radius;
        let root = self.model.v_start[self.body_of_link[0]];
        let c0 = coord_of[0];
        a[root * n + c0] += r * t[0];
        a[(root + 1) * n + c0] += r * t[1];
        a[(root + 2) * n + c0] -= 1.0;
        for (k, p) in self.parent_link.iter().enumerate() {
            if let Some(p) = *p {
                let row = self.model.v_start[self.body_of_link[k]];
                a[row * n + coord_of[k]] -= 1.0;
                a[row * n + coord_of[p]] += 1.0;
            }
        }
        a
    }

    /// The tree body and its local point of a walker point `pt` (the deepest link on its
    /// path carries it), if it moves with one link.
    pub fn body_point(&self, pt: &Point) -> Option<(usize, [f64; 3])> {
        let nl = self.legged.nl();
        let link = (0..nl).filter(|&k| pt.on(k)).max_by_key(|&k| self.depth(k)).unwrap_or(0);
        let mut base = self.legged.links[link].origin;
        base.ab[link] = [0.0, 0.0];
        local(pt, &base, link, nl).map(|p| (self.body_of_link[link], p))
    }

    /// Number of links between link `k` and the stance link.
    fn depth(&self, k: usize) -> usize {
        let mut d = 0;
        let mut j = self.parent_link[k];
        while let Some(p) = j {
            d += 1;
            j = self.parent_link[p];
        }
        d
    }

    /// `A` of phase `phase` (`phases.len()`: the map just after heel strike, knees locked).
    pub fn velocity_map(&self, phase: usize) -> &[f64] {
        &self.velocity_maps[phase]
    }

    /// The walker angle of link `k` at walker state `x` (angles first).
    fn angle<T: Real>(&self, x: &[T], k: usize) -> T {
        x[self.legged.angle_of[k]] + self.legged.angle_offset[k]
    }

    /// The tree's `q` at walker state `x` (its first `n` entries are the angles).
    pub fn configuration<T: Real>(&self, x: &[T], q: &mut [T]) {
        let lg = &self.legged;
        let (t, nrm) = crate::mech::slope_axes(lg);
        let r = lg.radius;
        let th0 = self.angle(x, 0);
        let roll = (th0 - lg.slope) * r;
        let q0 = self.model.q_start[self.body_of_link[0]];
        q[q0] = roll * t[0] + r * nrm[0];
        q[q0 + 1] = roll * t[1] + r * nrm[1];
        q[q0 + 2] = -th0;
        for (k, p) in self.parent_link.iter().enumerate() {
            if let Some(p) = *p {
                q[self.model.q_start[self.body_of_link[k]]] = -(self.angle(x, k) - self.angle(x, p));
            }
        }
    }

    /// The tree's `v = A w` at walker state `x` (rates `w` after the `n` angles) in `phase`.
    pub fn velocity<T: Real>(&self, phase: usize, x: &[T], v: &mut [T]) {
        let n = self.legged.n;
        let a = self.velocity_map(phase);
        for (r, out) in v.iter_mut().enumerate().take(self.model.nv) {
            let mut s = c::<T>(0.0);
            for j in 0..n {
                if a[r * n + j] != 0.0 {
                    s += x[n + j] * a[r * n + j];
                }
            }
            *out = s;
        }
    }

    /// The locks that hold the links of `coord_of` that share their parent's rate coordinate
    /// (a locked knee), as constraints on the tree.
    pub fn locks(&self, coord_of: &[usize; MAX_LINKS]) -> Vec<Constraint> {
        (0..self.legged.nl())
            .filter_map(|k| {
                let p = self.parent_link[k]?;
                (coord_of[k] == coord_of[p])
                    .then(|| Constraint::Lock(self.model.v_start[self.body_of_link[k]]))
            })
            .collect()
    }

    /// The walker's mass matrix `A^T M A` and bias `-A^T (C v + g)` in `phase` at walker
    /// state `x` (the equations `M q'' = h + Q` of [`crate::mech::mass_matrix`]); `q` and
    /// `v` are scratch of the tree's sizes.
    pub fn walker_dynamics<T: Real>(
        &self,
        data: &mut Data<T>,
        phase: usize,
        x: &[T],
        q: &mut [T],
        v: &mut [T],
    ) -> Result<([[T; MAX_COORDS]; MAX_COORDS], [T; MAX_COORDS]), MultibodyError> {
        let (nv, n) = (self.model.nv, self.legged.n);
        self.configuration(x, q);
        self.velocity(phase, x, v);
        let a = self.velocity_map(phase);
        let z = c::<T>(0.0);
        let mut h = [z; MAX_COORDS];
        let bias = bias_force(&self.model, data, q, v)?;
        for j in 0..n {
            for r in 0..nv {
                h[j] -= bias[r] * a[r * n + j];
            }
        }
        let mm = mass_matrix(&self.model, data, q)?;
        let mut m = [[z; MAX_COORDS]; MAX_COORDS];
        for i in 0..n {
            for j in 0..n {
                let mut s = z;
                for r in 0..nv {
                    if a[r * n + i] == 0.0 {
                        continue;
                    }
                    for k in 0..nv {
                        s += mm[r * nv + k] * (a[r * n + i] * a[k * n + j]);
                    }
                }
                m[i][j] = s;
            }
        }
        Ok((m, h))
    }
}
