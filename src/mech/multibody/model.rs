//! The constant model: a tree of bodies, each attached to its parent by one joint.

use super::joint::JointKind;
use super::spatial::{Inertia, M3, Transform, V3, dot};
use thiserror::Error;

/// What is wrong with a tree being built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TreeError {
    #[error("body '{body}': parent {parent} does not exist yet (bodies 0..{count} do)")]
    NoSuchParent { body: String, parent: usize, count: usize },
    #[error("body '{body}': {quantity} = {value} is not finite and >= 0")]
    BadMass { body: String, quantity: &'static str, value: f64 },
    #[error("body '{body}': joint axis {axis:?} has length {norm}, not 1 (to 1e-9)")]
    AxisNotUnit { body: String, axis: [f64; 3], norm: f64 },
    #[error(
        "body '{body}': rotational inertia about the mass centre is not symmetric positive semi-definite"
    )]
    BadInertia { body: String },
    #[error("contact '{contact}': body {body} does not exist (the tree has {count})")]
    NoSuchBody { contact: String, body: usize, count: usize },
    #[error(
        "contact '{contact}': radius {radius} is not finite and >= 0, or normal {normal:?} is not a unit vector"
    )]
    BadContact { contact: String, radius: f64, normal: [f64; 3] },
}

/// A rigid body: its mass properties in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: String,
    /// Mass [kg or M], >= 0.
    pub mass: f64,
    /// Mass centre in the body frame [m or l].
    pub com: V3<f64>,
    /// Rotational inertia about the mass centre, body axes [kg m^2], symmetric PSD.
    pub inertia_com: M3<f64>,
    /// The same as a spatial inertia about the body frame's origin.
    pub inertia: Inertia<f64>,
}

/// A joint: where it sits on the parent, and how it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub kind: JointKind,
    /// From the parent body's frame (the world's for a root) to the joint's frame at `q = 0`
    /// (Featherstone's tree transform `X_T`).
    pub placement: Transform<f64>,
}

/// Which rows of a contact's velocity are constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactRows {
    /// World x and y (a planar model: the z row is identically zero).
    Planar,
    /// World x, y and z.
    Spatial,
}

impl ContactRows {
    pub fn count(self) -> usize {
        match self {
            ContactRows::Planar => 2,
            ContactRows::Spatial => 3,
        }
    }
}

/// A contact: a foot arc (a disc or sphere of `radius` about `centre`, fixed to `body`)
/// rolling on a ground of unit normal `normal` (world axes). The contact point is
/// `centre - radius normal`; radius 0 is a point foot.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    pub name: String,
    pub body: usize,
    /// Arc centre in the body frame.
    pub centre: V3<f64>,
    /// Arc radius [m or l], >= 0.
    pub radius: f64,
    /// Ground normal, world axes, unit length.
    pub normal: V3<f64>,
    pub rows: ContactRows,
}

/// A kinematic tree, fixed once built. Bodies are numbered so that a parent comes before its
/// children (Featherstone's regular numbering, Sec. 4.1.2); body `i` hangs on joint `i`.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub bodies: Vec<Body>,
    pub joints: Vec<Joint>,
    /// `parent[i]`: the body joint `i` hangs from (`None`: the world).
    pub parent: Vec<Option<usize>>,
    /// First index of joint `i`'s entries in `q` and in `v`.
    pub q_start: Vec<usize>,
    pub v_start: Vec<usize>,
    pub nq: usize,
    pub nv: usize,
    /// Gravitational acceleration, world axes [m/s^2].
    pub gravity: V3<f64>,
    pub contacts: Vec<Contact>,
}

impl Model {
    /// An empty tree under `gravity` (world axes).
    pub fn new(gravity: V3<f64>) -> Model {
        Model {
            bodies: Vec::new(),
            joints: Vec::new(),
            parent: Vec::new(),
            q_start: Vec::new(),
            v_start: Vec::new(),
            nq: 0,
            nv: 0,
            gravity,
            contacts: Vec::new(),
        }
    }

    /// Add a body hanging from `parent` on `joint`; returns its index.
    pub fn add_body(
        &mut self,
        parent: Option<usize>,
        joint: Joint,
        name: &str,
        mass: f64,
        com: V3<f64>,
        inertia_com: M3<f64>,
    ) -> Result<usize, TreeError> {
        let body = name.to_string();
        if let Some(p) = parent
            && p >= self.bodies.len()
        {
            return Err(TreeError::NoSuchParent { body, parent: p, count: self.bodies.len() });
        }
        if !(mass.is_finite() && mass >= 0.0) {
            return Err(TreeError::BadMass { body, quantity: "mass", value: mass });
        }
        if !inertia_is_psd(&inertia_com) {
            return Err(TreeError::BadInertia { body });
        }
        if let JointKind::Revolute { axis } | JointKind::Prismatic { axis } = joint.kind {
            let norm = dot(axis, axis).sqrt();
            if (norm - 1.0).abs() > 1e-9 {
                return Err(TreeError::AxisNotUnit { body, axis, norm });
            }
        }
        self.q_start.push(self.nq);
        self.v_start.push(self.nv);
        self.nq += joint.kind.nq();
        self.nv += joint.kind.nv();
        self.parent.push(parent);
        self.joints.push(joint);
        let inertia = Inertia::from_com(mass, com, inertia_com);
        self.bodies.push(Body { name: body, mass, com, inertia_com, inertia });
        Ok(self.bodies.len() - 1)
    }

    /// Add a contact; returns its index.
    pub fn add_contact(&mut self, contact: Contact) -> Result<usize, TreeError> {
        if contact.body >= self.bodies.len() {
            return Err(TreeError::NoSuchBody {
                contact: contact.name,
                body: contact.body,
                count: self.bodies.len(),
            });
        }
        let n = dot(contact.normal, contact.normal).sqrt();
        if !(contact.radius.is_finite() && contact.radius >= 0.0) || (n - 1.0).abs() > 1e-9 {
            return Err(TreeError::BadContact {
                contact: contact.name,
                radius: contact.radius,
                normal: contact.normal,
            });
        }
        self.contacts.push(contact);
        Ok(self.contacts.len() - 1)
    }

    /// Number of bodies.
    pub fn nb(&self) -> usize {
        self.bodies.len()
    }

    /// Total mass.
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// Whether body `j` is body `i` or one of its ancestors.
    pub fn supports(&self, j: usize, i: usize) -> bool {
        let mut k = Some(i);
        while let Some(b) = k {
            if b == j {
                return true;
            }
            k = self.parent[b];
        }
        false
    }

    /// The neutral configuration: zero joint coordinates, identity quaternions.
    pub fn neutral(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for (i, j) in self.joints.iter().enumerate() {
            if let JointKind::Floating = j.kind {
                q[self.q_start[i] + 3] = 1.0;
            }
        }
        q
    }
}

/// Symmetric and positive semi-definite (Sylvester on the leading minors after a small
/// shift, which is enough for the physical inertias a tree is built from).
fn inertia_is_psd(i: &M3<f64>) -> bool {
    let sym = (0..3).all(|r| (0..3).all(|s| (i[r][s] - i[s][r]).abs() <= 1e-12 * (1.0 + i[r][s].abs())));
    let finite = i.iter().flatten().all(|v| v.is_finite());
    if !(sym && finite) {
        return false;
    }
    let eps = 1e-12 * (1.0 + i[0][0].abs() + i[1][1].abs() + i[2][2].abs());
    let a = |r: usize, s: usize| i[r][s] + if r == s { eps } else { 0.0 };
    let m1 = a(0, 0);
    let m2 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
    let m3 = a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1))
        - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0))
        + a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
    m1 > 0.0 && m2 > 0.0 && m3 > 0.0
}
