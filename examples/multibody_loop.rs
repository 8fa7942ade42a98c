//! One multibody algorithm in a loop, for instruction counts that do not depend on the
//! machine's load: `valgrind --tool=callgrind --dump-instr=no
//! target/release/examples/multibody_loop ALGORITHM 1000`, less the run with `0`, over 1000.
//! ALGORITHM is one of `rnea7`, `crba7`, `aba7` (the seven-link walker of seed 001),
//! `rnea12`, `crba12`, `aba12` (a 12-body spatial tree), `pairs` (the pair kernel's
//! accelerations of `mcgeer-kneed`) and `core` (the same from the core: `A^T M A`, `A^T h` and
//! the solve).

#[path = "../tests/support/random_tree.rs"]
mod random_tree;
#[path = "../tests/support/seven_link.rs"]
mod seven_link;

use ambler::mech::multibody::{Data, LeggedTree, Model, forward_dynamics, inverse_dynamics, mass_matrix};
use ambler::mech::{self, solve_spd_upper};
use ambler::walkers::{AnyWalker, build};
use random_tree::{Rng, Root, random_q, random_tree, random_v};
use std::hint::black_box;

fn tree_loop(model: &Model, algorithm: &str, n: usize) -> f64 {
    let mut rng = Rng(42);
    let q = random_q(model, &mut rng);
    let v = random_v(model.nv, &mut rng, 1.0);
    let tau = random_v(model.nv, &mut rng, 1.0);
    let mut d = Data::<f64>::new(model);
    let mut s = 0.0;
    for _ in 0..n {
        s += match algorithm {
            "rnea" => inverse_dynamics(model, &mut d, black_box(&q), &v, &tau, None).unwrap()[0],
            "crba" => mass_matrix(model, &mut d, black_box(&q)).unwrap()[0],
            _ => forward_dynamics(model, &mut d, black_box(&q), &v, &tau, None).unwrap()[0],
        };
    }
    s
}

fn main() {
    let algorithm = std::env::args().nth(1).unwrap_or_else(|| "rnea7".into());
    let n: usize = std::env::args().nth(2).and_then(|a| a.parse().ok()).unwrap_or(1000);
    let s = match algorithm.as_str() {
        "rnea7" | "crba7" | "aba7" => {
            tree_loop(&seven_link::seven_link_walker(), algorithm.trim_end_matches('7'), n)
        }
        "rnea12" | "crba12" | "aba12" => {
            tree_loop(&random_tree(12, 12, false, Root::Floating), algorithm.trim_end_matches("12"), n)
        }
        "pairs" | "core" => {
            let AnyWalker::Mech6(w) = build("mcgeer-kneed", &[]).expect("built-in") else {
                panic!("6-dimensional")
            };
            let x = [0.19, -0.25, -0.3, -1.1, -0.4, 0.2];
            let tree = LeggedTree::new(&w.model).expect("a tree");
            let mut d = Data::<f64>::new(&tree.model);
            let (mut q, mut v) = (vec![0.0; tree.model.nq], vec![0.0; tree.model.nv]);
            let mut s = 0.0;
            for _ in 0..n {
                s += if algorithm == "pairs" {
                    mech::motion(&w.model, 0, black_box(&x)).acc[0]
                } else {
                    let (m, h) = tree.walker_dynamics(&mut d, 0, black_box(&x), &mut q, &mut v).unwrap();
                    solve_spd_upper(m, h, 3)[0]
                };
            }
            s
        }
        other => {
            eprintln!(
                "unknown algorithm '{other}': one of rnea7, crba7, aba7, rnea12, crba12, aba12, pairs, core"
            );
            std::process::exit(2);
        }
    };
    println!("{algorithm} x {n}: {s}");
}
