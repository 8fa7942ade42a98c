//! The multibody core's algorithms (RNEA, CRBA, ABA, CRBA + Cholesky, constrained dynamics)
//! on the seven-link planar walker of seed 001 and on a 12-body spatial tree, and the core
//! against the pair-formula kernel on McGeer's kneed walker (`models/mcgeer-kneed.toml`).
//!
//! `cargo bench --bench multibody`

// the checks index vectors by row and column, as the equations do
#![allow(clippy::needless_range_loop)]

#[path = "../tests/support/random_tree.rs"]
mod random_tree;
#[path = "../tests/support/seven_link.rs"]
mod seven_link;

use ambler::mech::multibody::{
    Constraint, Data, LeggedTree, Model, constrained_dynamics, forward_dynamics, forward_dynamics_crba,
    inverse_dynamics, mass_matrix,
};
use ambler::mech::{self, solve_spd_upper};
use ambler::walkers::{AnyWalker, build};
use criterion::{Criterion, criterion_group, criterion_main};
use random_tree::{Rng, Root, random_q, random_tree, random_v};
use seven_link::seven_link_walker;
use std::hint::black_box;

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
