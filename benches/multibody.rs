//! The multibody core's algorithms (RNEA, CRBA, ABA, CRBA + Cholesky, constrained dynamics)
//! on the seven-link planar walker of seed 001 and on a 12-body spatial tree, and the core
//! against the pair-formula kernel on McGeer's kneed walker (`models/mcgeer-kneed.toml`).
//!
//! `cargo bench --bench multibody`

// the checks index vectors by row and column, as the equations do
#![allow(clippy::needless_range_loop)]

#[path = "../tests/support/random_tree.rs"]
mod random_tree;

use ambler::mech::multibody::spatial::Transform;
use ambler::mech::multibody::{
    Constraint, Contact, ContactRows, Data, Joint, JointKind, LeggedTree, Model, constrained_dynamics,
    forward_dynamics, forward_dynamics_crba, inverse_dynamics, mass_matrix,
};
use ambler::mech::{self, solve_spd_upper};
use ambler::walkers::{AnyWalker, build};
use criterion::{Criterion, criterion_group, criterion_main};
use random_tree::{Rng, Root, random_q, random_tree, random_v};
use std::hint::black_box;

/// The seven-link lower-limb model of Sánchez et al. (seed 001, Table 3: shank 4.889 kg,
/// 0.419 m, 0.04202 kg m^2; thigh 5.664 kg, 0.421 m, 0.0982 kg m^2; foot 1.5 kg, 0.225 m,
/// 0.01005 kg m^2), as a planar chain from the stance foot (a planar floating joint) up the
/// stance leg and down the swing leg, with the upper body on the hip. Mass centres at the
/// segments' middles (the homogeneous segments of the paper's Sec. 2.4); the upper body's
/// 50 kg, 0.6 m and 3 kg m^2 are not in Table 3 and are this benchmark's choice.
fn seven_link_walker() -> Model {
    let z = [0.0, 0.0, 1.0];
    let rev = |x: f64, y: f64| Joint {
        kind: JointKind::Revolute { axis: z },
        placement: Transform::translation([x, y, 0.0]),
    };
    let inertia = |i: f64| [[0.0; 3], [0.0; 3], [0.0, 0.0, i]];
    let (ms, ls, is) = (4.889, 0.419, 0.04202);
    let (mt, lt, it) = (5.664, 0.421, 0.0982);
    let (mf, lf, i_f) = (1.5, 0.225, 0.01005);
    let mut m = Model::new([0.0, -9.81, 0.0]);
    let planar = Joint { kind: JointKind::Planar, placement: Transform::identity() };
    let foot = m.add_body(None, planar, "stance foot", mf, [lf / 2.0, 0.0, 0.0], inertia(i_f)).unwrap();
    let shank =
        m.add_body(Some(foot), rev(0.0, 0.0), "stance shank", ms, [0.0, ls / 2.0, 0.0], inertia(is)).unwrap();
    let thigh =
        m.add_body(Some(shank), rev(0.0, ls), "stance thigh", mt, [0.0, lt / 2.0, 0.0], inertia(it)).unwrap();
    let swing_thigh =
        m.add_body(Some(thigh), rev(0.0, lt), "swing thigh", mt, [0.0, -lt / 2.0, 0.0], inertia(it)).unwrap();
    let swing_shank = m
        .add_body(Some(swing_thigh), rev(0.0, -lt), "swing shank", ms, [0.0, -ls / 2.0, 0.0], inertia(is))
        .unwrap();
    let swing_foot = m
        .add_body(Some(swing_shank), rev(0.0, -ls), "swing foot", mf, [lf / 2.0, 0.0, 0.0], inertia(i_f))
        .unwrap();
    m.add_body(Some(thigh), rev(0.0, lt), "upper body", 50.0, [0.0, 0.3, 0.0], inertia(3.0)).unwrap();
    for (name, body) in [("stance heel", foot), ("swing heel", swing_foot)] {
        m.add_contact(Contact {
            name: name.into(),
            body,
            centre: [0.0; 3],
            radius: 0.0,
            normal: [0.0, 1.0, 0.0],
            rows: ContactRows::Planar,
        })
        .unwrap();
    }
    m
}

fn algorithms(c: &mut Criterion, label: &str, model: &Model) {
    let mut rng = Rng(42);
    let q = random_q(model, &mut rng);
    let v = random_v(model.nv, &mut rng, 1.0);
    let tau = random_v(model.nv, &mut rng, 1.0);
    let mut d = Data::<f64>::new(model);
    c.bench_function(&format!("{label}: RNEA"), |b| {
        b.iter(|| {
            inverse_dynamics(model, &mut d, black_box(&q), black_box(&v), black_box(&tau), None).unwrap()[0]
        })
    });
    c.bench_function(&format!("{label}: CRBA"), |b| {
        b.iter(|| mass_matrix(model, &mut d, black_box(&q)).unwrap()[0])
    });
    c.bench_function(&format!("{label}: ABA"), |b| {
        b.iter(|| {
            forward_dynamics(model, &mut d, black_box(&q), black_box(&v), black_box(&tau), None).unwrap()[0]
        })
    });
    c.bench_function(&format!("{label}: CRBA + Cholesky"), |b| {
        b.iter(|| {
            forward_dynamics_crba(model, &mut d, black_box(&q), black_box(&v), black_box(&tau)).unwrap()[0]
        })
    });
    c.bench_function(&format!("{label}: constrained dynamics on one contact"), |b| {
        b.iter(|| {
            constrained_dynamics(
                model,
                &mut d,
                black_box(&q),
                black_box(&v),
                black_box(&tau),
                &[Constraint::Contact(0)],
            )
            .unwrap()
            .0[0]
        })
    });
}

fn core(c: &mut Criterion) {
    algorithms(c, "7-link planar walker", &seven_link_walker());
    algorithms(c, "12-body spatial tree", &random_tree(12, 12, false, Root::Floating));
}

/// The pair kernel's vector field against the core on the same walker: the walker's mass
/// matrix and bias from the tree (`A^T M A`, `-A^T (C v + g)`) and the same solve, or the
/// tree's constrained dynamics on the stance contact with the knee locks.
fn against_pairs(c: &mut Criterion) {
    let AnyWalker::Mech6(w) = build("mcgeer-kneed", &[]).expect("built-in") else {
        panic!("mcgeer-kneed is 6-dimensional")
    };
    let model = &w.model;
    let x = [0.19, -0.25, -0.3, -1.1, -0.4, 0.2];
    let tree = LeggedTree::new(model).expect("a tree");
    let mut d = Data::<f64>::new(&tree.model);
    let (mut q, mut v) = (vec![0.0; tree.model.nq], vec![0.0; tree.model.nv]);
    let n = model.n;
    c.bench_function("mcgeer-kneed knee free: pair kernel accelerations", |b| {
        b.iter(|| mech::motion(model, 0, black_box(&x)).acc[0])
    });
    c.bench_function("mcgeer-kneed knee free: core A^T M A, A^T h and solve", |b| {
        b.iter(|| {
            let (m, h) = tree.walker_dynamics(&mut d, 0, black_box(&x), &mut q, &mut v).unwrap();
            solve_spd_upper(m, h, n)[0]
        })
    });
    let mut cons = vec![Constraint::Contact(tree.stance_contact)];
    cons.extend(tree.locks(&model.phases[0].coord_of));
    let tau = vec![0.0; tree.model.nv];
    c.bench_function("mcgeer-kneed knee free: core constrained dynamics", |b| {
        b.iter(|| {
            tree.configuration(black_box(&x), &mut q);
            tree.velocity(0, black_box(&x), &mut v);
            constrained_dynamics(&tree.model, &mut d, &q, &v, &tau, &cons).unwrap().0[0]
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = core, against_pairs
}
criterion_main!(benches);
