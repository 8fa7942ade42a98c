//! The general multibody core: a kinematic tree of rigid bodies and the algorithms of
//! Featherstone's "Rigid Body Dynamics Algorithms" (Springer 2008) on it, in the spirit of
//! RigidBodyDynamics.jl and Pinocchio.
//!
//! - A constant [`Model`]: bodies (mass, mass centre, inertia) on joints ([`JointKind`]:
//!   revolute, prismatic, planar floating 3-DOF, spatial floating 6-DOF with a quaternion),
//!   numbered parents first, with contacts (foot arcs or points on the ground).
//! - A [`Data`] workspace allocated once per model and scalar type; the algorithms write into
//!   it and allocate nothing.
//! - Free functions named for the book: [`forward_kinematics`] and point kinematics (ch. 4),
//!   [`inverse_dynamics`] (RNEA, ch. 5), [`mass_matrix`] (CRBA, ch. 6),
//!   [`forward_dynamics`] (ABA, ch. 7) and [`forward_dynamics_crba`] (CRBA + Cholesky),
//!   [`constrained_dynamics`] (ch. 8, multipliers as contact forces), [`impulse_solve`]
//!   (ch. 11, plastic impacts), [`project_configuration`] (back onto the constraints after a
//!   step), energy and momentum (ch. 2), and compliant ground contact ([`compliant_forces`]:
//!   spheres on spring-dampers with regularised friction).
//! - Every algorithm is generic over the scalar ([`crate::real::Real`]): on dual
//!   numbers it returns exact derivatives.
//!
//! # Example: a double pendulum
//! Point masses `m1`, `m2` on massless links `l1`, `l2`, hinged about z; the mass matrix is
//! the textbook one, `M11 = m1 l1^2 + m2 (l1^2 + l2^2 + 2 l1 l2 cos q2)`,
//! `M12 = m2 (l2^2 + l1 l2 cos q2)`, `M22 = m2 l2^2` (relative angle `q2`).
//! ```
//! use ambler::mech::multibody::{Data, Joint, JointKind, Model, mass_matrix, spatial::Transform};
//! let (m1, m2, l1, l2) = (1.0, 2.0, 0.7, 0.4);
//! let hinge = |x: f64| Joint {
//!     kind: JointKind::Revolute { axis: [0.0, 0.0, 1.0] },
//!     placement: Transform::translation([x, 0.0, 0.0]),
//! };
//! let mut model = Model::new([0.0, -9.81, 0.0]);
//! let upper = model.add_body(None, hinge(0.0), "upper", m1, [l1, 0.0, 0.0], [[0.0; 3]; 3])?;
//! model.add_body(Some(upper), hinge(l1), "lower", m2, [l2, 0.0, 0.0], [[0.0; 3]; 3])?;
//! let mut data = Data::<f64>::new(&model);
//! let q2 = 0.3f64;
//! let m = mass_matrix(&model, &mut data, &[0.1, q2])?;
//! let m11 = m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * q2.cos());
//! let m12 = m2 * (l2 * l2 + l1 * l2 * q2.cos());
//! assert!((m[0] - m11).abs() < 1e-14 && (m[1] - m12).abs() < 1e-14 && (m[3] - m2 * l2 * l2).abs() < 1e-14);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # One design for planar and spatial trees
//! Everything is spatial algebra in 6-vectors; a planar model is the restriction in which
//! every joint keeps its body in the world's x-y plane (revolute joints about z, prismatic
//! joints and [`JointKind::Planar`] in x-y) and contacts constrain the x and y rows only
//! ([`ContactRows::Planar`]). The alternative, a `Space` trait with planar 3-vectors and
//! spatial 6-vectors, would give every kernel two instantiations to test and keep equal; with
//! the restriction there is one kernel, the planar results are the spatial ones (the
//! out-of-plane terms are exact zeros), and the 3-D walker and the human need nothing new.
//! The price is speed on planar trees (6-vectors where 3 would do; `benches/multibody.rs`
//! measures it), which is why the pair-formula kernel (`mech/pairs.rs`) stays as the fast
//! path for today's planar walkers, tested equal to this core.
//!
//! # Notation
//! | symbol | meaning |
//! | --- | --- |
//! | `q`, `v`, `a` | configuration (`nq`), velocity and acceleration (`nv`); `q' = v` except for floating joints |
//! | `i`, `lambda(i)` | a body and its parent (body `i` hangs on joint `i`) |
//! | `X = (E, r)` | Plücker transform from frame A to frame B: `E` takes A axes to B axes, `r` is B's origin in A |
//! | `iX_lambda`, `iX_0` | parent to body, world to body (`Data::x_up`, `Data::x_world`) |
//! | `(w; v_o)` | a motion 6-vector: angular part, linear part at the frame's origin |
//! | `(n; f)` | a force 6-vector: moment about the frame's origin, force |
//! | `S`, `v_J`, `c_J` | joint motion subspace, joint velocity `S q'`, its velocity-product term |
//! | `I`, `I^c`, `I^A` | body, composite and articulated inertias |
//! | `M`, `C v + g` | mass matrix and bias (`tau = M a + C v + g`) |
//! | `J`, `J' v`, `l` | constraint Jacobian, its velocity-product term, the multipliers |

#![allow(non_snake_case)]

mod aba;
mod compliant;
mod constrained;
mod contact;
mod crba;
mod data;
mod dense;
mod energy;
mod error;
mod impulse;
mod joint;
mod kinematics;
mod legged;
mod model;
mod planar;
mod projection;
mod rnea;
pub mod spatial;
mod tree_factor;

pub use aba::forward_dynamics;
pub use compliant::{ContactSphere, GroundContact, GroundContactError, SphereContact, compliant_forces};
pub use constrained::constrained_dynamics;
pub(crate) use contact::constraint_response;
pub use contact::{Constraint, constraint_jacobian, constraint_rows, contact_point};
pub use crba::{forward_dynamics_crba, mass_matrix};
pub use data::Data;
pub use dense::{cholesky, cholesky_solve};
pub use energy::{
    angular_momentum_about, body_com, centre_of_mass, energy, kinetic_energy, momentum, potential_energy,
};
pub use error::MultibodyError;
pub use impulse::impulse_solve;
pub use joint::{JointKind, JointState, joint_state};
pub use kinematics::{
    angular_acceleration, angular_velocity, bias_accelerations, body_accelerations, configuration_rate,
    forward_kinematics, point_acceleration, point_jacobian, point_position, point_velocity,
};
pub use legged::{LeggedTree, LeggedTreeError};
pub use model::{Body, Contact, ContactRows, Joint, Model, TreeError};
pub use planar::{PlanarData, PlanarTree, planar_constrained_dynamics};
pub use projection::{constraint_positions, project_configuration};
pub use rnea::{bias_force, force_at_point, inverse_dynamics};

use crate::real::Real;

/// [`inverse_dynamics`] into a new vector (allocates a workspace).
pub fn inverse_dynamics_vec<T: Real>(
    model: &Model,
    q: &[T],
    v: &[T],
    a: &[T],
) -> Result<Vec<T>, MultibodyError> {
    let mut d = Data::new(model);
    Ok(inverse_dynamics(model, &mut d, q, v, a, None)?.to_vec())
}

/// [`mass_matrix`] into a new row-major vector (allocates a workspace).
pub fn mass_matrix_vec<T: Real>(model: &Model, q: &[T]) -> Result<Vec<T>, MultibodyError> {
    let mut d = Data::new(model);
    Ok(mass_matrix(model, &mut d, q)?.to_vec())
}

/// [`forward_dynamics`] into a new vector (allocates a workspace).
pub fn forward_dynamics_vec<T: Real>(
    model: &Model,
    q: &[T],
    v: &[T],
    tau: &[T],
) -> Result<Vec<T>, MultibodyError> {
    let mut d = Data::new(model);
    Ok(forward_dynamics(model, &mut d, q, v, tau, None)?.to_vec())
}
