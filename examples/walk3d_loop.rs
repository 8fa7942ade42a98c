//! Strides of McGeer's 3-D biped (`mcgeer-3d`, w_hip = 0.05) in a loop, for profiling:
//! `valgrind --tool=callgrind --dump-instr=no target/release/examples/walk3d_loop 20`, with
//! `jacobian` last for the strides with their exact Jacobian. The instructions of one stride
//! are that run's total less the run with `0` strides (which only finds the gait), over the
//! count.

use ambler::gait::{NewtonOptions, StrideMap, fixed_point};
use ambler::num::Options;
use ambler::walkers::{McGeer3d, Walker};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let jacobian = args.get(2).is_some_and(|a| a == "jacobian");
    let w = McGeer3d::with(&[("w_hip", 0.05)]).expect("a valid hip width");
    let opts = Options { rtol: 1e-10, atol: 1e-10, ..Options::default() };
    let mut map = StrideMap::new(&w, opts);
    let x = w
        .gait_seeds()
        .iter()
        .find_map(|s| fixed_point(&mut map, s, &NewtonOptions::default()).ok())
        .expect("a gait at w_hip = 0.05")
        .state;
    let t = std::time::Instant::now();
    for _ in 0..n {
        if jacobian {
            map.stride_with_jacobian(&x).expect("walks");
        } else {
            map.stride(&x).expect("walks");
        }
    }
    println!("{n} strides, {:.1} us each", t.elapsed().as_secs_f64() / n.max(1) as f64 * 1e6);
}
