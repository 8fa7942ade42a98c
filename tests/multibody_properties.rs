//! Property tests of the multibody core on random trees (planar and spatial, 1 to 12 bodies,
//! random states): the invariants of Featherstone 2008 and an independent Lagrangian
//! formulation evaluated with dual numbers.

// the checks index vectors by row and column, as the equations do
#![allow(clippy::needless_range_loop)]

#[path = "support/random_tree.rs"]
mod random_tree;

use ambler::mech::multibody::spatial::{add, cross, lift, scale as scale3};
use ambler::mech::multibody::{
    self as mb, Constraint, Data, JointKind, Model, angular_momentum_about, angular_velocity, bias_force,
    configuration_rate, constrained_dynamics, contact_point, energy, forward_dynamics, forward_dynamics_crba,
    forward_kinematics, impulse_solve, inverse_dynamics, kinetic_energy, mass_matrix, momentum,
    point_jacobian, point_position, point_velocity, potential_energy,
};
use num_dual::{Dual64, HyperDual64};
use proptest::prelude::*;
use random_tree::{Rng, Root, random_q, random_tree, random_v, scale};

/// Inverse dynamics and the mass matrix against the Lagrangian, relative to the entries' size.
const TOL_ID: f64 = 1e-12;
/// Symmetry of the mass matrix.
const TOL_SYM: f64 = 1e-14;
/// Two forward dynamics algorithms, and RNEA(ABA(tau)) = tau (a solve lies between them).
const TOL_FD: f64 = 1e-10;
/// Constraint residuals and balances (through a Schur-complement solve).
const TOL_CONSTRAINT: f64 = 1e-9;

fn config() -> ProptestConfig {
    ProptestConfig { cases: 96, ..ProptestConfig::default() }
}

fn close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    let s = scale(a).max(scale(b));
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol * s, "{what}[{i}]: {x} vs {y} (scale {s})");
    }
}

fn mat_vec(m: &[f64], x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n).map(|i| (0..n).map(|j| m[i * n + j] * x[j]).sum()).collect()
}

fn tree_and_state(seed: u64, nb: usize, planar: bool, root: Root) -> (Model, Vec<f64>, Vec<f64>, Rng) {
    let model = random_tree(seed, nb, planar, root);
    let mut rng = Rng(seed ^ 0x5EED);
    let q = random_q(&model, &mut rng);
    let v = random_v(model.nv, &mut rng, 2.0);
    (model, q, v, rng)
}

/// Kinetic energy summed body by body, `m |v_c|^2 / 2 + w . I_c w / 2`, from the world
/// velocities of the mass centres (not from the spatial inertias the algorithms use).
fn kinetic_energy_by_bodies<T: ambler::real::Real>(model: &Model, data: &Data<T>) -> T {
    let mut t = T::from(0.0);
    for (i, b) in model.bodies.iter().enumerate() {
        let vc = point_velocity(data, i, b.com);
        // angular velocity in body axes
        let w = data.vel[i].ang;
        let iw: [T; 3] =
            std::array::from_fn(|r| (0..3).fold(T::from(0.0), |s, k| s + w[k] * b.inertia_com[r][k]));
        t += (vc[0] * vc[0] + vc[1] * vc[1] + vc[2] * vc[2]) * (0.5 * b.mass)
            + (w[0] * iw[0] + w[1] * iw[1] + w[2] * iw[2]) * 0.5;
    }
    t
}

proptest! {
    #![proptest_config(config())]

    /// M is symmetric positive definite and v^T M v / 2 is the kinetic energy of the bodies.
    #[test]
    fn mass_matrix_is_spd_and_gives_the_kinetic_energy(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, _) = tree_and_state(seed, nb, planar, Root::Any);
        let nv = model.nv;
        let mut d = Data::<f64>::new(&model);
        let m = mass_matrix(&model, &mut d, &q).unwrap().to_vec();
        let s = scale(&m);
        for i in 0..nv {
            for j in 0..nv {
                prop_assert!((m[i * nv + j] - m[j * nv + i]).abs() <= TOL_SYM * s, "M[{i}][{j}]");
            }
        }
        let mut l = vec![0.0; nv * nv];
        mb::cholesky(&m, &mut l, nv, "M").unwrap();
        let half_vmv = 0.5 * v.iter().zip(mat_vec(&m, &v)).map(|(a, b)| a * b).sum::<f64>();
        forward_kinematics(&model, &mut d, &q, &v).unwrap();
        let (t_spatial, t_bodies) = (kinetic_energy(&model, &d), kinetic_energy_by_bodies(&model, &d));
        prop_assert!((half_vmv - t_bodies).abs() <= TOL_ID * (1.0 + t_bodies), "{half_vmv} vs {t_bodies}");
        prop_assert!((t_spatial - t_bodies).abs() <= TOL_ID * (1.0 + t_bodies));
    }

    /// M is the Hessian of the kinetic energy in v, and the bias C v + g is
    /// d/dt dL/dv - dL/dq at zero acceleration: sum_k d2T/dv_i dq_k v_k - dT/dq_i + dV/dq_i
    /// (trees without quaternion joints, where q' = v).
    #[test]
    fn mass_matrix_and_bias_equal_the_lagrangian(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, _) = tree_and_state(seed, nb, planar, Root::NoQuaternion);
        let nv = model.nv;
        let mut d = Data::<f64>::new(&model);
        let m = mass_matrix(&model, &mut d, &q).unwrap().to_vec();
        let h = bias_force(&model, &mut d, &q, &v).unwrap().to_vec();
        let mut dh = Data::<HyperDual64>::new(&model);
        let lift_h = |x: &[f64]| x.iter().map(|&a| HyperDual64::from_re(a)).collect::<Vec<_>>();
        let mut hess = vec![0.0; nv * nv];
        for i in 0..nv {
            for j in 0..nv {
                let mut vv = lift_h(&v);
                vv[i].eps1 = 1.0;
                vv[j].eps2 = 1.0;
                forward_kinematics(&model, &mut dh, &lift_h(&q), &vv).unwrap();
                hess[i * nv + j] = kinetic_energy_by_bodies(&model, &dh).eps1eps2;
            }
        }
        close("M vs the Hessian of T", &m, &hess, TOL_ID);
        let mut lag = vec![0.0; nv];
        for i in 0..nv {
            // d2T/dv_i dq . v, with q moving along v
            let mut vv = lift_h(&v);
            vv[i].eps1 = 1.0;
            let qq: Vec<HyperDual64> = q.iter().zip(&v).map(|(&a, &b)| HyperDual64::new(a, 0.0, b, 0.0)).collect();
            forward_kinematics(&model, &mut dh, &qq, &vv).unwrap();
            let mixed = kinetic_energy_by_bodies(&model, &dh).eps1eps2;
            // dL/dq_i
            let mut qq = lift_h(&q);
            qq[i].eps1 = 1.0;
            forward_kinematics(&model, &mut dh, &qq, &lift_h(&v)).unwrap();
            let dt = kinetic_energy_by_bodies(&model, &dh).eps1;
            let dv = potential_energy(&model, &dh).eps1;
            lag[i] = mixed - dt + dv;
        }
        close("bias vs the Lagrangian", &h, &lag, TOL_ID);
    }

    /// ABA and CRBA + Cholesky agree, and RNEA undoes them.
    #[test]
    fn rnea_undoes_aba_and_aba_equals_crba(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, mut rng) = tree_and_state(seed, nb, planar, Root::Any);
        let tau = random_v(model.nv, &mut rng, 5.0);
        let mut d = Data::<f64>::new(&model);
        let a_aba = forward_dynamics(&model, &mut d, &q, &v, &tau, None).unwrap().to_vec();
        let a_crba = forward_dynamics_crba(&model, &mut d, &q, &v, &tau).unwrap().to_vec();
        close("ABA vs CRBA", &a_aba, &a_crba, TOL_FD);
        let back = inverse_dynamics(&model, &mut d, &q, &v, &a_aba, None).unwrap().to_vec();
        close("RNEA(ABA(tau))", &back, &tau, TOL_FD);
    }

    /// The energy rate along the motion is the power of the generalized forces, dE/dt = tau . v
    /// (E differentiated with a dual number seeded with q' and v').
    #[test]
    fn energy_rate_is_the_power_of_tau(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, mut rng) = tree_and_state(seed, nb, planar, Root::Any);
        let tau = random_v(model.nv, &mut rng, 5.0);
        let mut d = Data::<f64>::new(&model);
        let acc = forward_dynamics(&model, &mut d, &q, &v, &tau, None).unwrap().to_vec();
        let mut qd = vec![0.0; model.nq];
        configuration_rate(&model, &q, &v, &mut qd).unwrap();
        let qq: Vec<Dual64> = q.iter().zip(&qd).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let vv: Vec<Dual64> = v.iter().zip(&acc).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let mut dd = Data::<Dual64>::new(&model);
        forward_kinematics(&model, &mut dd, &qq, &vv).unwrap();
        let rate = energy(&model, &dd).eps;
        let power: f64 = tau.iter().zip(&v).map(|(a, b)| a * b).sum();
        prop_assert!((rate - power).abs() <= TOL_FD * (1.0 + power.abs() + scale(&acc)), "{rate} vs {power}");
    }

    /// A point's velocity is its Jacobian times v and the time derivative of its position.
    #[test]
    fn point_velocity_is_jacobian_times_v_and_position_rate(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, mut rng) = tree_and_state(seed, nb, planar, Root::Any);
        let body = rng.below(nb);
        let p = [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)];
        let nv = model.nv;
        let mut d = Data::<f64>::new(&model);
        forward_kinematics(&model, &mut d, &q, &v).unwrap();
        let vp = point_velocity(&d, body, p);
        let w = angular_velocity(&d, body);
        let jac = point_jacobian(&model, &mut d, body, p).to_vec();
        let jv: Vec<f64> = (0..6).map(|r| (0..nv).map(|k| jac[r * nv + k] * v[k]).sum()).collect();
        close("J v", &jv, &[w[0], w[1], w[2], vp[0], vp[1], vp[2]], TOL_ID);
        let mut qd = vec![0.0; model.nq];
        configuration_rate(&model, &q, &v, &mut qd).unwrap();
        let qq: Vec<Dual64> = q.iter().zip(&qd).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let mut dd = Data::<Dual64>::new(&model);
        forward_kinematics(&model, &mut dd, &qq, &v.iter().map(|&x| Dual64::from(x)).collect::<Vec<_>>()).unwrap();
        let rate = point_position(&dd, body, p).map(|x| x.eps);
        close("d/dt position", &rate, &vp, TOL_ID);
    }

    /// Constrained dynamics (a floating tree on its contact, with a locked joint): the
    /// constraints hold at acceleration level (J q'' + J' v = 0, with J' v checked against
    /// the time derivative of the contact velocity), the multipliers are the constraint
    /// forces (M q'' + C v + g - tau = J^T l), and the linear momentum changes at the rate
    /// m g + the contact force.
    #[test]
    fn constrained_dynamics_holds_the_constraints_and_balances(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v0, mut rng) = tree_and_state(seed, nb, planar, Root::Floating);
        let nv = model.nv;
        let root_nv = model.joints[0].kind.nv();
        let mut constraints = vec![Constraint::Contact(0)];
        if nv > root_nv {
            constraints.push(Constraint::Lock(root_nv + rng.below(nv - root_nv)));
        }
        let mut d = Data::<f64>::new(&model);
        // a state that satisfies the constraints at velocity level: project v0
        let v = impulse_solve(&model, &mut d, &q, &v0, &constraints, None).unwrap().0.to_vec();
        // joint forces, the floating base unactuated (so only gravity and the contact act
        // on the tree from outside)
        let mut tau = random_v(nv, &mut rng, 5.0);
        tau[..root_nv].fill(0.0);
        let (qdd, lambda) = constrained_dynamics(&model, &mut d, &q, &v, &tau, &constraints).unwrap();
        let (qdd, lambda) = (qdd.to_vec(), lambda.to_vec());
        let rows = d.rows;
        let jac = d.jac[..rows * nv].to_vec();
        let jdv = d.jdot_v[..rows].to_vec();
        let resid: Vec<f64> = (0..rows).map(|r| (0..nv).map(|k| jac[r * nv + k] * qdd[k]).sum::<f64>() + jdv[r]).collect();
        close("J q'' + J' v", &resid, &vec![0.0; rows], TOL_CONSTRAINT);
        // J' v from the time derivative of the contact point's velocity v_c + w x r
        let ct = &model.contacts[0];
        let mut qd = vec![0.0; model.nq];
        configuration_rate(&model, &q, &v, &mut qd).unwrap();
        let qq: Vec<Dual64> = q.iter().zip(&qd).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let vv: Vec<Dual64> = v.iter().zip(&qdd).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let mut dd = Data::<Dual64>::new(&model);
        forward_kinematics(&model, &mut dd, &qq, &vv).unwrap();
        let r = scale3(lift::<Dual64>(ct.normal), Dual64::from(-ct.radius));
        let vc = add(point_velocity(&dd, ct.body, ct.centre), cross(angular_velocity(&dd, ct.body), r));
        let n = ct.rows.count();
        let want: Vec<f64> = (0..n).map(|a| vc[a].eps).collect();
        let got: Vec<f64> = (0..n).map(|a| (0..nv).map(|k| jac[a * nv + k] * qdd[k]).sum::<f64>() + jdv[a]).collect();
        close("d/dt contact velocity", &got, &want, TOL_CONSTRAINT);
        // M q'' + C v + g - tau = J^T l
        let m = mass_matrix(&model, &mut d, &q).unwrap().to_vec();
        let h = bias_force(&model, &mut d, &q, &v).unwrap().to_vec();
        let mq = mat_vec(&m, &qdd);
        let lhs: Vec<f64> = (0..nv).map(|k| mq[k] + h[k] - tau[k]).collect();
        let jtl: Vec<f64> = (0..nv).map(|k| (0..rows).map(|r| jac[r * nv + k] * lambda[r]).sum()).collect();
        close("J^T l", &lhs, &jtl, TOL_CONSTRAINT);
        // dp/dt = m g + f_contact (the lock's force is internal)
        let p_rate = momentum(&model, &dd).lin.map(|x| x.eps);
        let mg = model.total_mass();
        let want: Vec<f64> = (0..3).map(|a| mg * model.gravity[a] + if a < n { lambda[a] } else { 0.0 }).collect();
        close("momentum rate", &p_rate, &want, TOL_CONSTRAINT);
    }

    /// The impulse solve: the contact point is at rest after, kinetic energy is never gained,
    /// the angular momentum about the contact point is kept (the contact impulse acts there and
    /// a lock's is internal), and the linear momentum changes by the contact impulse.
    #[test]
    fn impulse_solve_stops_the_contact_and_keeps_angular_momentum(seed in any::<u64>(), nb in 1usize..=12, planar in any::<bool>()) {
        let (model, q, v, mut rng) = tree_and_state(seed, nb, planar, Root::Floating);
        let nv = model.nv;
        let root_nv = model.joints[0].kind.nv();
        let mut constraints = vec![Constraint::Contact(0)];
        if nv > root_nv && rng.below(2) == 0 {
            constraints.push(Constraint::Lock(root_nv + rng.below(nv - root_nv)));
        }
        let mut d = Data::<f64>::new(&model);
        forward_kinematics(&model, &mut d, &q, &v).unwrap();
        let (t0, h0) = (kinetic_energy(&model, &d), momentum(&model, &d));
        let pc = contact_point(&model, &d, 0);
        let l0 = angular_momentum_about(&model, &d, pc);
        let (vp, imp) = impulse_solve(&model, &mut d, &q, &v, &constraints, None).unwrap();
        let (vp, imp) = (vp.to_vec(), imp.to_vec());
        let rows = d.rows;
        let jac = d.jac[..rows * nv].to_vec();
        let jv: Vec<f64> = (0..rows).map(|r| (0..nv).map(|k| jac[r * nv + k] * vp[k]).sum()).collect();
        close("J v+", &jv, &vec![0.0; rows], TOL_CONSTRAINT);
        forward_kinematics(&model, &mut d, &q, &vp).unwrap();
        let (t1, h1) = (kinetic_energy(&model, &d), momentum(&model, &d));
        prop_assert!(t1 <= t0 * (1.0 + 1e-12) + 1e-12, "kinetic energy gained: {t0} -> {t1}");
        let l1 = angular_momentum_about(&model, &d, pc);
        let axes = if planar { 2..3 } else { 0..3 };
        let (a0, a1): (Vec<f64>, Vec<f64>) = axes.map(|a| (l0[a], l1[a])).unzip();
        close("angular momentum about the contact", &a1, &a0, TOL_CONSTRAINT);
        let n = model.contacts[0].rows.count();
        let dp: Vec<f64> = (0..n).map(|a| h1.lin[a] - h0.lin[a]).collect();
        close("momentum change", &dp, &imp[..n], TOL_CONSTRAINT);
    }
}

#[test]
fn floating_joints_have_the_sizes_of_their_kind() {
    assert_eq!((JointKind::Planar.nq(), JointKind::Planar.nv()), (3, 3));
    assert_eq!((JointKind::Floating.nq(), JointKind::Floating.nv()), (7, 6));
}

#[test]
fn wrong_sizes_and_bad_constraints_are_errors_not_panics() {
    let model = random_tree(7, 4, false, Root::Floating);
    let mut d = Data::<f64>::new(&model);
    let q = model.neutral();
    let v = vec![0.0; model.nv];
    let e = inverse_dynamics(&model, &mut d, &q[..3], &v, &v, None).unwrap_err();
    assert!(e.to_string().contains("q has 3 entries, the model needs"), "{e}");
    let e = impulse_solve(&model, &mut d, &q, &v, &[Constraint::Contact(5)], None).unwrap_err();
    assert!(e.to_string().contains("contact 5 does not exist"), "{e}");
    // two locks on the same coordinate: J M^-1 J^T is singular
    let e =
        impulse_solve(&model, &mut d, &q, &v, &[Constraint::Lock(6), Constraint::Lock(6)], None).unwrap_err();
    assert!(e.to_string().contains("not positive definite"), "{e}");
}
