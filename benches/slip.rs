//! Speed of spring-mass running: one apex-to-apex stride at tolerance 1e-10 (goal 5 us), the
//! stride with its exact Jacobian, one fixed point, and the stability map over the angle of
//! attack and the leg stiffness on 40 x 40 cells and on the 200 x 200 of the goal (2 s; the
//! same map as `time ambler stability slip-run --x alpha:60deg:75deg --y k:10000:40000 --grid
//! 200x200`). `cargo bench --bench slip -- 200` runs the large map alone.

use ambler::gait::{GridAxis, NewtonOptions, StrideMap, fixed_point, stability_map};
use ambler::num::Options;
use ambler::walkers::{AnyWalker, SlipRunner, build};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

fn runner() -> SlipRunner {
    match build("slip-run", &[]).unwrap() {
        AnyWalker::SlipRun(w) => w,
        _ => unreachable!("slip-run builds a SlipRunner"),
    }
}

fn stride(c: &mut Criterion) {
    let w = runner();
    let opts = Options { rtol: 1e-10, atol: 1e-10, ..Options::default() };
    let mut map = StrideMap::new(&w, opts);
    let guess = w.apex_state(0.9, 0.98);
    let fp = fixed_point(&mut map, &guess, &NewtonOptions::default()).unwrap();
    let x0 = fp.state;
    c.bench_function("slip-run stride (dop853, tol 1e-10)", |b| {
        b.iter(|| map.stride(black_box(&x0)).unwrap())
    });
    c.bench_function("slip-run stride with exact Jacobian", |b| {
        b.iter(|| map.stride_with_jacobian(black_box(&x0)).unwrap())
    });
    c.bench_function("slip-run fixed point", |b| {
        b.iter(|| fixed_point(&mut map, black_box(&guess), &NewtonOptions::default()).unwrap())
    });
}

fn stability(c: &mut Criterion) {
    let w = runner();
    let opts = Options { rtol: 1e-10, atol: 1e-10, ..Options::default() };
    let axes = |cells: usize| {
        let alpha = GridAxis { param: "alpha".into(), lo: 60f64.to_radians(), hi: 75f64.to_radians(), cells };
        let k = GridAxis { param: "k".into(), lo: 10000.0, hi: 40000.0, cells };
        (alpha, k)
    };
    let mut g = c.benchmark_group("slip-run stability map");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for cells in [40, 200] {
        let (alpha, k) = axes(cells);
        g.bench_function(format!("{cells} x {cells}, alpha 60-75 deg x k 10-40 kN/m"), |b| {
            b.iter(|| stability_map(&w, black_box(&alpha), &k, opts).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, stride, stability);
criterion_main!(benches);
