//! The seven-link model of seed 001 with spring-damper feet on the treadmill trial's stride 1
//! (data/gaitalytics_treadmill_c3d): one right-hand side with prescribed joints (kinematics,
//! eight sphere contacts, two inverse dynamics), one with torque-driven joints (kinematics,
//! contacts, ABA), and a whole gait cycle (1.168 s) with dop853 at tolerance 1e-8 and with
//! Euler at 2.5e-4 s (within 1 % of body weight of dop853 at 1e-10, tests/human_seven_link.rs).
//! `scripts/seven_link_mujoco.py` times MuJoCo on the same body and contact.

use ambler::human::seven_link::{NQ, SevenLink, SevenLinkBody};
use ambler::human::seven_link_fit::fit_feet;
use ambler::human::seven_link_motion::GaitMotion;
use ambler::human::seven_link_sim::{Gains, Prescribed, Tracked, run_prescribed};
use ambler::num::{Method, OdeSystem, Options};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;

fn seven_link(c: &mut Criterion) {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let mut motion = GaitMotion::from_file(&file, 1).expect("the trial");
    let mut sl = SevenLink::new(&SevenLinkBody::table3(motion.mass_kg)).expect("the body");
    fit_feet(&mut sl, &mut motion).expect("both stances");
    let adaptive = Options { rtol: 1e-8, atol: 1e-8, ..Options::default() };
    let reference = run_prescribed(&sl, &motion, adaptive, 0.0025, 1).expect("the stride");
    let prescribed = Prescribed::new(&sl, &motion);
    let mid = reference.samples[reference.samples.len() / 4];
    let x = [mid.q[0], mid.q[1], mid.v[0], mid.v[1]];
    let mut dx = [0.0; 4];
    c.bench_function("seven-link RHS, prescribed joints (8 spheres)", |b| {
        b.iter(|| prescribed.rhs(black_box(mid.t), black_box(&x), &mut dx))
    });
    let tracked = Tracked::new(&sl, &motion, &reference.samples, Gains { kp: 2000.0, kd: 60.0 });
    let mut xt = [0.0; 2 * NQ];
    xt[..NQ].copy_from_slice(&mid.q);
    xt[NQ..].copy_from_slice(&mid.v);
    let mut dxt = [0.0; 2 * NQ];
    c.bench_function("seven-link RHS, torque-driven joints (ABA, 8 spheres)", |b| {
        b.iter(|| tracked.rhs(black_box(mid.t), black_box(&xt), &mut dxt))
    });
    c.bench_function("seven-link gait cycle, prescribed joints, dop853 tol 1e-8", |b| {
        b.iter(|| run_prescribed(&sl, &motion, adaptive, 0.0025, 1).expect("the stride"))
    });
    let euler = Options { method: Method::Euler, dt: 2.5e-4, ..Options::default() };
    c.bench_function("seven-link gait cycle, prescribed joints, Euler 2.5e-4 s", |b| {
        b.iter(|| run_prescribed(&sl, &motion, euler, 0.0025, 1).expect("the stride"))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = seven_link
}
criterion_main!(benches);
