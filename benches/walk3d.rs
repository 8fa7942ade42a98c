//! Speed of McGeer's 3-D biped (`mcgeer-3d`): one stride at tolerance 1e-10 (goal 50 us) and
//! the stride with its exact Jacobian (goal 3 strides), from its gait at w_hip = 0.05, and
//! the whole gait search of `ambler cycle mcgeer-3d`; the same for the roll-spring biped
//! `mcgeer-3d-roll` at its defaults (the multibody core's CRBA on a six-joint tree).

use ambler::gait::{NewtonOptions, StrideMap, find_gaits, fixed_point};
use ambler::num::Options;
use ambler::walkers::{McGeer3d, McGeer3dRoll, Walker};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn stride(c: &mut Criterion) {
    let w = McGeer3d::with(&[("w_hip", 0.05)]).unwrap();
    let opts = Options { rtol: 1e-10, atol: 1e-10, ..Options::default() };
    let mut map = StrideMap::new(&w, opts);
    let fp = w
        .gait_seeds()
        .iter()
        .find_map(|s| fixed_point(&mut map, s, &NewtonOptions::default()).ok())
        .expect("a gait at w_hip = 0.05");
    let x0 = fp.state;
    c.bench_function("mcgeer-3d stride (dop853, tol 1e-10)", |b| {
        b.iter(|| map.stride(black_box(&x0)).unwrap())
    });
    c.bench_function("mcgeer-3d stride with exact Jacobian", |b| {
        b.iter(|| map.stride_with_jacobian(black_box(&x0)).unwrap())
    });
    let mut group = c.benchmark_group("mcgeer-3d cycle");
    group.sample_size(10);
    group.bench_function("find_gaits (every seed, as ambler cycle)", |b| {
        b.iter(|| find_gaits(black_box(&w), Options::default()))
    });
    group.finish();
}

fn roll_stride(c: &mut Criterion) {
    let w = McGeer3dRoll::with(&[]).unwrap();
    let gait = find_gaits(&w, Options::default()).gaits.into_iter().next().expect("the default gait");
    let x0 = gait.fixed_point.state;
    let opts = Options { rtol: 1e-10, atol: 1e-10, ..Options::default() };
    let mut map = StrideMap::new(&w, opts);
    let mut group = c.benchmark_group("mcgeer-3d-roll");
    group.sample_size(10);
    group.bench_function("stride (dop853, tol 1e-10)", |b| b.iter(|| map.stride(black_box(&x0)).unwrap()));
    group.bench_function("stride with exact Jacobian", |b| {
        b.iter(|| map.stride_with_jacobian(black_box(&x0)).unwrap())
    });
    group.bench_function("find_gaits (as ambler cycle)", |b| {
        b.iter(|| find_gaits(black_box(&w), Options::default()))
    });
    group.finish();
}

criterion_group!(benches, stride, roll_stride);
criterion_main!(benches);
