//! The multibody algorithms allocate nothing once the workspace exists: kinematics, RNEA,
//! CRBA, ABA, CRBA + Cholesky, constrained dynamics, the impulse solve, energy and
//! momentum, on a spatial 12-body tree in `f64` and in dual numbers.

// the checks index vectors by row and column, as the equations do
#![allow(clippy::needless_range_loop)]

#[path = "support/random_tree.rs"]
mod random_tree;

use ambler::mech::multibody::{
    Constraint, Data, Model, bias_force, constrained_dynamics, energy, forward_dynamics,
    forward_dynamics_crba, forward_kinematics, impulse_solve, inverse_dynamics, mass_matrix, momentum,
    point_jacobian,
};
use ambler::real::{Dual, Real};
use random_tree::{Rng, Root, random_q, random_tree, random_v};
#[path = "support/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocs;

/// Every algorithm once; returns a number so nothing is optimised away.
fn run_all<T: Real>(model: &Model, d: &mut Data<T>, q: &[T], v: &[T], tau: &[T], cons: &[Constraint]) -> f64 {
    let mut s = 0.0;
    forward_kinematics(model, d, q, v).unwrap();
    s += energy(model, d).re() + momentum(model, d).lin[0].re();
    s += point_jacobian(model, d, model.nb() - 1, [0.1, 0.2, 0.3])[0].re();
    s += inverse_dynamics(model, d, q, v, tau, None).unwrap()[0].re();
    s += bias_force(model, d, q, v).unwrap()[0].re();
    s += mass_matrix(model, d, q).unwrap()[0].re();
    s += forward_dynamics(model, d, q, v, tau, None).unwrap()[0].re();
    s += forward_dynamics_crba(model, d, q, v, tau).unwrap()[0].re();
    s += constrained_dynamics(model, d, q, v, tau, cons).unwrap().1[0].re();
    s += impulse_solve(model, d, q, v, cons, None).unwrap().1[0].re();
    s += impulse_solve(model, d, q, v, cons, Some(tau)).unwrap().1[0].re();
    s
}

#[test]
fn multibody_algorithms_do_not_allocate() {
    for planar in [false, true] {
        let model = random_tree(11, 12, planar, Root::Floating);
        let mut rng = Rng(3);
        let q = random_q(&model, &mut rng);
        let v = random_v(model.nv, &mut rng, 1.0);
        let tau = random_v(model.nv, &mut rng, 1.0);
        let cons = [Constraint::Contact(0), Constraint::Lock(model.nv - 1)];
        let mut d = Data::<f64>::new(&model);
        let before = allocs();
        let s = run_all(&model, &mut d, &q, &v, &tau, &cons);
        assert_eq!(allocs(), before, "allocation in an f64 algorithm (planar {planar})");
        assert!(s.is_finite());
        let lift = |x: &[f64]| x.iter().map(|&a| Dual::<2>::from(a)).collect::<Vec<_>>();
        let (qd, vd, td) = (lift(&q), lift(&v), lift(&tau));
        let mut dd = Data::<Dual<2>>::new(&model);
        let before = allocs();
        let s = run_all(&model, &mut dd, &qd, &vd, &td, &cons);
        assert_eq!(allocs(), before, "allocation in a dual-number algorithm (planar {planar})");
        assert!(s.is_finite());
    }
}
