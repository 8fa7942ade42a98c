//! The nine-segment model of seed 004 on the treadmill trial: the constrained right-hand side
//! (double support, both feet flat, toes locked: 8 constraint rows on 11 coordinates) and one
//! simulated gait cycle (1.17 s, right foot strike to right foot strike) at tolerance 1e-8,
//! driven by the inverse-dynamics moments with PD tracking (`ambler human simulate --track pd`),
//! by dop853 (the default) and by ROS34PW2. The right-hand side runs on the
//! planar fast path; the spatial core's `constrained_dynamics` on the same state is measured
//! beside it.

use ambler::biomech::io::C3d;
use ambler::human::body::HumanBody;
use ambler::human::inverse::whole_body_inverse;
use ambler::human::nine_segment::{FootContact, NineSegment, Phase, PhaseOde};
use ambler::human::simulate::{SimulationSettings, Stepper, Tracking, simulate};
use ambler::human::trial_motion::{default_settings, trial_motion};
use ambler::mech::multibody::constrained_dynamics;
use ambler::num::OdeSystem;
use criterion::{Criterion, criterion_group, criterion_main};
use std::cell::RefCell;
use std::hint::black_box;
use std::path::Path;

fn human(c: &mut Criterion) {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let motion =
        trial_motion(&C3d::read(&file).expect("the trial"), &default_settings(None)).expect("motion");
    let mut model = NineSegment::new(&HumanBody::nine_segment()).expect("the body");
    let inverse = whole_body_inverse(&mut model, &motion).expect("inverse dynamics");
    let settings = SimulationSettings::new(Tracking::Pd { kp: 3000.0, kd: 100.0 });
    let sim = simulate(&model, &motion, &inverse, &settings).expect("the cycle");
    let phase = Phase { feet: [FootContact::Flat, FootContact::Flat], toes_locked: true };
    let s = &sim.samples[sim.samples.len() / 2];
    let u = s.u;
    let x: Vec<f64> = s.q.iter().chain(&s.v).copied().collect();
    let ode = PhaseOde { model: RefCell::new(model.clone()), phase, u };
    let mut dx = vec![0.0; x.len()];
    c.bench_function("nine-segment RHS, double support (flat-flat, toes locked, 8 rows)", |b| {
        b.iter(|| ode.rhs(0.0, black_box(&x), &mut dx))
    });
    let (cons, tau) = (model.constraints(&phase), model.tau(&u));
    let mut spatial = model.clone();
    c.bench_function("nine-segment constrained dynamics on the spatial core (same state)", |b| {
        b.iter(|| {
            let m = &mut spatial;
            let (q, v) = black_box(&x).split_at(11);
            constrained_dynamics(&m.tree.model, &mut m.data, q, v, &tau, &cons).map(|(a, _)| a[0]).unwrap()
        })
    });
    c.bench_function("nine-segment gait cycle, dop853 tol 1e-8, PD tracking", |b| {
        b.iter(|| simulate(&model, &motion, &inverse, &settings).expect("the cycle"))
    });
    let stiff = SimulationSettings { stepper: Stepper::Ros34pw2, ..settings };
    c.bench_function("nine-segment gait cycle, ros34pw2 tol 1e-8, PD tracking", |b| {
        b.iter(|| simulate(&model, &motion, &inverse, &stiff).expect("the cycle"))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = human
}
criterion_main!(benches);
