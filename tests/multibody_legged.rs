//! The multibody core against today's pair-formula kernel (`mech::pairs`, `dynamics.rs`,
//! `impact.rs`): every preset in `models/*.toml` rebuilt as a planar tree
//! ([`LeggedTree`]) gives the same mass matrix, bias, energy, constrained accelerations and
//! ground force, heel-strike (with and without a push-off) and knee-strike impulses, to 1e-12 at random states in every
//! phase; and the compass gait's tree equals the closed form of Goswami, Thuilot & Espiau
//! (1998).

// the checks index vectors by row and column, as the equations do
#![allow(clippy::needless_range_loop)]

use ambler::hybrid::HybridModel;
use ambler::mech::multibody::{
    Constraint, Data, LeggedTree, angular_acceleration, angular_velocity, constrained_dynamics, energy,
    forward_kinematics, impulse_solve, point_jacobian, point_velocity,
};
use ambler::mech::{self, MAX_LINKS, Model};
use ambler::walkers::{AnyWalker, CompassGait, FILE_MODELS, build};

/// The pair sums and the tree's recursions are rearrangements of the same sums.
const TOL_KERNEL: f64 = 1e-12;

fn states<const N: usize>(seed: f64) -> Vec<[f64; N]> {
    let mut s = seed;
    (0..40)
        .map(|_| {
            std::array::from_fn(|_| {
                s = (s * 9301.0 + 0.49297).fract();
                1.6 * (s - 0.5)
            })
        })
        .collect()
}

fn assert_close(what: &str, name: &str, a: f64, b: f64, scale: f64) {
    assert!((a - b).abs() <= TOL_KERNEL * (1.0 + scale), "{name} {what}: core {a} vs kernel {b}");
}

/// Quantities found by a solve with the mass matrix (accelerations, forces, post-impact
/// rates) agree to the tolerance times the matrix's conditioning, estimated by the ratio of
/// its largest to its smallest diagonal entry (1e6 for the simplest walker's foot mass 1e-6
/// of the hip's: Golub & Van Loan, Sec. 2.6, forward error <= condition x backward error).
fn assert_solved(what: &str, name: &str, a: f64, b: f64, scale: f64, kappa: f64) {
    assert!(
        (a - b).abs() <= TOL_KERNEL * kappa * (1.0 + scale),
        "{name} {what}: core {a} vs kernel {b} (conditioning {kappa:e})"
    );
}

/// The walker state with every locked coordinate moving with its master, as in the phase.
fn in_phase<const N: usize>(model: &Model, phase: usize, x: &[f64; N]) -> [f64; N] {
    let n = model.n;
    let mut x = *x;
    for c in 0..n {
        if !model.is_free(phase, c) {
            x[n + c] = x[n + model.master(phase, c)];
        }
    }
    x
}

/// The walker angle rate of each link from the tree's body angular velocities (`-w_z`).
fn link_rates(tree: &LeggedTree, data: &Data<f64>) -> [f64; MAX_LINKS] {
    std::array::from_fn(|k| {
        if k < tree.legged.nl() { -angular_velocity(data, tree.body_of_link[k])[2] } else { 0.0 }
    })
}

/// The applied generalized forces of the walker (torso PD, hip law) on the link angles, as
/// joint forces of the tree: a torque `Q_k` on angle `th_k` is a couple `-Q_k` about z on
/// link `k`, which every joint between the root and link `k` feels.
fn tree_torques(tree: &LeggedTree, q_link: &[f64; MAX_LINKS]) -> Vec<f64> {
    let m = &tree.model;
    let mut tau = vec![0.0; m.nv];
    for k in 0..tree.legged.nl() {
        let mut j = Some(k);
        while let Some(l) = j {
            let b = tree.body_of_link[l];
            let row = m.v_start[b] + if l == 0 { 2 } else { 0 };
            tau[row] -= q_link[k];
            j = tree.parent_link[l];
        }
    }
    tau
}

fn check<const N: usize>(name: &str, model: &Model) {
    let tree = LeggedTree::new(model).unwrap_or_else(|e| panic!("{name}: {e}"));
    let n = model.n;
    let (nq, nv) = (tree.model.nq, tree.model.nv);
    let mut d = Data::<f64>::new(&tree.model);
    let (mut q, mut v) = (vec![0.0; nq], vec![0.0; nv]);
    for x0 in states::<N>(0.271_828) {
        for phase in 0..model.phases.len() {
            let x = in_phase(model, phase, &x0);
            // mass matrix and bias
            let (m, h) = tree.walker_dynamics(&mut d, phase, &x, &mut q, &mut v).unwrap();
            let mk = mech::mass_matrix(model, phase, &x);
            let mo = mech::motion(model, phase, &x);
            let coord_of = &model.phases[phase].coord_of;
            let scale = mk.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            let diag: Vec<f64> = (0..n).filter(|&r| model.is_free(phase, r)).map(|r| mk[r][r]).collect();
            let kappa = diag.iter().fold(0.0f64, |a, &v| a.max(v))
                / diag.iter().fold(f64::INFINITY, |a, &v| a.min(v));
            for r in (0..n).filter(|&r| model.is_free(phase, r)) {
                for s in (0..n).filter(|&s| model.is_free(phase, s)) {
                    assert_close(&format!("phase {phase} M[{r}][{s}]"), name, m[r][s], mk[r][s], scale);
                }
                // the kernel's h from its own equations: h = M q'' - Q
                let q_r: f64 = (0..model.nl()).filter(|&k| coord_of[k] == r).map(|k| mo.q_link[k]).sum();
                let hk = (0..n).map(|s| mk[r][s] * mo.acc[s]).sum::<f64>() - q_r;
                assert_close(
                    &format!("phase {phase} h[{r}]"),
                    name,
                    h[r],
                    hk,
                    scale * (1.0 + x.iter().map(|a| a * a).sum::<f64>()),
                );
            }
            // energy
            tree.configuration(&x, &mut q);
            tree.velocity(phase, &x, &mut v);
            forward_kinematics(&tree.model, &mut d, &q, &v).unwrap();
            let (ec, ek) = (energy(&tree.model, &d), mech::energy(model, phase, &x));
            assert_close(&format!("phase {phase} energy"), name, ec, ek, ek.abs());
            // constrained dynamics on the stance contact with the phase's locks: the link
            // accelerations and the ground's force
            let mut cons = vec![Constraint::Contact(tree.stance_contact)];
            cons.extend(tree.locks(coord_of));
            let tau = tree_torques(&tree, &mo.q_link);
            let (_, lambda) = constrained_dynamics(&tree.model, &mut d, &q, &v, &tau, &cons).unwrap();
            let force = [lambda[0], lambda[1]];
            let gk = mech::ground_force(model, phase, &mo);
            for k in 0..model.nl() {
                let a = -angular_acceleration(&d, tree.body_of_link[k])[2];
                let ak = mo.acc[coord_of[k]];
                assert_solved(
                    &format!("phase {phase} link {k} acceleration"),
                    name,
                    a,
                    ak,
                    ak.abs() + scale,
                    kappa,
                );
            }
            for j in 0..2 {
                assert_solved(
                    &format!("phase {phase} ground force {j}"),
                    name,
                    force[j],
                    gk[j],
                    gk[j].abs(),
                    kappa,
                );
            }
            // heel strike: the swing foot's contact becomes active, the stance foot's is
            // released, the knees lock through the impact; the legs swap labels after
            let (post, imp) = mech::heel_strike(model, phase, &x);
            let mut cons = vec![Constraint::Contact(tree.swing_contact)];
            cons.extend(tree.locks(&model.impact_coord_of));
            let (vp, lambda) = impulse_solve(&tree.model, &mut d, &q, &v, &cons, None).unwrap();
            let (vp, lambda) = (vp.to_vec(), lambda.to_vec());
            forward_kinematics(&tree.model, &mut d, &q, &vp).unwrap();
            let rates = link_rates(&tree, &d);
            for c in 0..n {
                let old = model.swap[model.rep[c]];
                assert_solved(
                    &format!("phase {phase} heel strike rate {c}"),
                    name,
                    rates[old],
                    post[n + c],
                    post[n + c].abs(),
                    kappa,
                );
            }
            for j in 0..2 {
                assert_solved(
                    &format!("phase {phase} heel strike impulse {j}"),
                    name,
                    lambda[j],
                    imp.impulse[j],
                    imp.impulse[j].abs(),
                    kappa,
                );
            }
            let stance = &tree.model.contacts[tree.stance_contact];
            let vc = point_velocity(&d, stance.body, stance.centre);
            let vn = vc[0] * stance.normal[0] + vc[1] * stance.normal[1];
            assert_solved(
                "trailing foot normal velocity",
                name,
                vn,
                imp.trailing_normal_velocity,
                vn.abs(),
                kappa,
            );
            // with an impulse P at the hip in the same instant (a push-off, mech/pushoff.rs):
            // the applied generalized impulse J_hip^T P
            let push = [0.07, 0.11];
            let (post, imp) = mech::heel_strike_pushed(model, phase, &x, Some((&model.hip, push)));
            let (hip_body, hip_pt) = tree.body_point(&model.hip).expect("the hip moves with one link");
            let jac = point_jacobian(&tree.model, &mut d, hip_body, hip_pt).to_vec();
            let p: Vec<f64> =
                (0..nv).map(|k| jac[3 * nv + k] * push[0] + jac[4 * nv + k] * push[1]).collect();
            let (vp, lambda) = impulse_solve(&tree.model, &mut d, &q, &v, &cons, Some(&p)).unwrap();
            let (vp, lambda) = (vp.to_vec(), lambda.to_vec());
            forward_kinematics(&tree.model, &mut d, &q, &vp).unwrap();
            let rates = link_rates(&tree, &d);
            for c in 0..n {
                let old = model.swap[model.rep[c]];
                let what = format!("phase {phase} pushed heel strike rate {c}");
                assert_solved(&what, name, rates[old], post[n + c], post[n + c].abs(), kappa);
            }
            for j in 0..2 {
                let what = format!("phase {phase} pushed heel strike impulse {j}");
                assert_solved(&what, name, lambda[j], imp.impulse[j], imp.impulse[j].abs(), kappa);
            }
        }
        // knee strike: the swing knee locks, the stance foot stays
        if model.knees.is_some() {
            let x = in_phase(model, 0, &x0);
            let (post, imp) = mech::knee_strike(model, &x);
            tree.configuration(&x, &mut q);
            tree.velocity(0, &x, &mut v);
            let mut cons = vec![Constraint::Contact(tree.stance_contact)];
            cons.extend(tree.locks(&model.phases[1].coord_of));
            let (vp, lambda) = impulse_solve(&tree.model, &mut d, &q, &v, &cons, None).unwrap();
            let (vp, lambda) = (vp.to_vec(), lambda.to_vec());
            forward_kinematics(&tree.model, &mut d, &q, &vp).unwrap();
            let rates = link_rates(&tree, &d);
            for c in 0..n {
                assert_close(
                    &format!("knee strike rate {c}"),
                    name,
                    rates[model.rep[c]],
                    post[n + c],
                    post[n + c].abs(),
                );
            }
            // the stop's impulse on the shank's absolute angle is minus the lock's impulse on
            // the knee's relative angle -(th_shank - th_thigh)
            let last = lambda.len() - 1;
            assert_close("knee impulse", name, -lambda[last], imp.knee_impulse, imp.knee_impulse.abs());
        }
    }
}

fn check_walker(name: &str, w: &AnyWalker) {
    match w {
        AnyWalker::Mech4(w) => check::<4>(name, &w.model),
        AnyWalker::Mech6(w) => check::<6>(name, &w.model),
        AnyWalker::Mech8(w) => check::<8>(name, &w.model),
        _ => panic!("{name} is not a walker file"),
    }
}

#[test]
fn every_preset_tree_equals_the_pair_kernel() {
    for (name, _) in FILE_MODELS {
        check_walker(name, &build(name, &[]).unwrap());
    }
}

#[test]
fn presets_off_their_defaults_equal_the_pair_kernel() {
    // knee stops, forward feet and a slope away from the papers' values
    check_walker("mcgeer-kneed", &build("mcgeer-kneed", &["ek=0.05".into(), "d=0.1".into()]).unwrap());
    check_walker("roundfoot", &build("roundfoot", &["R=0.35".into(), "slope=0.2".into()]).unwrap());
}

#[test]
fn compass_tree_equals_the_closed_form() {
    // Goswami, Thuilot & Espiau 1998: the vector field and the heel-strike map
    let closed = CompassGait::goswami(0.05235987755982989).unwrap();
    let AnyWalker::Mech4(file) = build("compass-file", &[]).unwrap() else { panic!("4-dimensional") };
    let tree = LeggedTree::new(&file.model).unwrap();
    let mut d = Data::<f64>::new(&tree.model);
    let (mut q, mut v) = (vec![0.0; tree.model.nq], vec![0.0; tree.model.nv]);
    for x in states::<4>(0.123_456_789) {
        tree.configuration(&x, &mut q);
        tree.velocity(0, &x, &mut v);
        let tau = vec![0.0; tree.model.nv];
        constrained_dynamics(&tree.model, &mut d, &q, &v, &tau, &[Constraint::Contact(tree.stance_contact)])
            .unwrap();
        let f = closed.field(0, &x);
        for k in 0..2 {
            let a = -angular_acceleration(&d, tree.body_of_link[k])[2];
            assert_close(&format!("acceleration {k}"), "compass", a, f[2 + k], f[2 + k].abs());
        }
        let post = closed.reset(0, 0, &x);
        let (vp, _) =
            impulse_solve(&tree.model, &mut d, &q, &v, &[Constraint::Contact(tree.swing_contact)], None)
                .unwrap();
        let vp = vp.to_vec();
        forward_kinematics(&tree.model, &mut d, &q, &vp).unwrap();
        let rates = link_rates(&tree, &d);
        // the legs swap: the new stance leg is the old swing leg
        assert_close("post rate 0", "compass", rates[1], post[2], post[2].abs());
        assert_close("post rate 1", "compass", rates[0], post[3], post[3].abs());
    }
}
