//! The seven-link model of seed 001 on the treadmill trial's stride 1, torque-driven with PD
//! tracking (`ambler human seven-link TRIAL --tracked`), as JSON for
//! `scripts/seven_link_mujoco.py` to rebuild in MuJoCo and run side by side.
//!
//! It prints the fitted model (bodies, joints, sole spheres, contact law), the tracking law
//! (the reference joints as their Fourier series, the feed-forward torques as the prescribed
//! run's samples, the gains), the start state, and Ambler's own tracked runs: dop853 at
//! tolerance 1e-10 (the reference answer) and each integrator setting of `SETTINGS`, with its
//! wall time (the least of `REPEATS` runs), its steps and its right-hand sides.
//!
//! `cargo run --release --example seven_link_mujoco`

use ambler::human::seven_link::{NQ, SevenLink, SevenLinkBody};
use ambler::human::seven_link_fit::fit_feet;
use ambler::human::seven_link_motion::GaitMotion;
use ambler::human::seven_link_request::SAMPLE_DT;
use ambler::human::seven_link_sim::{Gains, Run, run_prescribed, run_tracked};
use ambler::mech::multibody::JointKind;
use ambler::num::{Method, Options};
use serde_json::{Value, json};
use std::path::Path;
use std::time::Instant;

/// Ambler's settings timed against MuJoCo: Euler at fixed steps, dop853 at tolerances.
const SETTINGS: [(Method, f64); 7] = [
    (Method::Euler, 2.5e-4),
    (Method::Euler, 1.25e-4),
    (Method::Euler, 6.25e-5),
    (Method::Euler, 3.125e-5),
    (Method::Dop853, 1e-4),
    (Method::Dop853, 1e-6),
    (Method::Dop853, 1e-8),
];
const REPEATS: usize = 3;

fn options(method: Method, value: f64) -> Options {
    match method {
        Method::Euler | Method::Rk4 => {
            Options { method, dt: value, max_steps: 1_000_000, ..Options::default() }
        }
        _ => Options { method, rtol: value, atol: value, max_steps: 1_000_000, ..Options::default() },
    }
}

fn method_name(m: Method) -> &'static str {
    match m {
        Method::Euler => "euler",
        Method::Rk4 => "rk4",
        Method::Dopri5 => "dopri5",
        Method::Dop853 => "dop853",
    }
}

/// Time, both feet's ground forces and the coordinates of every sample.
fn samples(run: &Run) -> Value {
    let s = &run.samples;
    json!({
        "t": s.iter().map(|s| s.t).collect::<Vec<_>>(),
        "grf_left": s.iter().map(|s| s.grf[0]).collect::<Vec<_>>(),
        "grf_right": s.iter().map(|s| s.grf[1]).collect::<Vec<_>>(),
        "q": s.iter().map(|s| s.q).collect::<Vec<_>>(),
    })
}

fn main() {
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let mut motion = GaitMotion::from_file(&file, 1).expect("the trial");
    let mut sl = SevenLink::new(&SevenLinkBody::table3(motion.mass_kg)).expect("the body");
    fit_feet(&mut sl, &mut motion).expect("both stances");
    let gains = Gains { kp: 2000.0, kd: 60.0 };
    // The feed-forward, as `ambler human seven-link --tracked` makes it (dop853 at 1e-8).
    let reference =
        run_prescribed(&sl, &motion, options(Method::Dop853, 1e-8), SAMPLE_DT, 1).expect("stride");
    let first: Vec<_> = reference.samples.iter().filter(|s| s.t <= motion.period + 1e-12).collect();
    let truth = run_tracked(&sl, &motion, &reference, gains, options(Method::Dop853, 1e-10), SAMPLE_DT, 1)
        .expect("the tracked stride at 1e-10");

    let mut runs = Vec::new();
    for (method, value) in SETTINGS {
        let mut best = f64::INFINITY;
        let mut last = None;
        for _ in 0..REPEATS {
            let start = Instant::now();
            let run = run_tracked(&sl, &motion, &reference, gains, options(method, value), SAMPLE_DT, 1);
            best = best.min(start.elapsed().as_secs_f64());
            last = Some(run);
        }
        let entry = match last.expect("REPEATS > 0") {
            Ok(run) => json!({
                "method": method_name(method), "setting": value, "seconds": best,
                "steps": run.stats.accepted, "rejected": run.stats.rejected, "rhs": run.stats.rhs_evals,
                "samples": samples(&run),
            }),
            Err(e) => json!({ "method": method_name(method), "setting": value, "error": e.to_string() }),
        };
        runs.push(entry);
    }

    let model = &sl.model;
    let bodies: Vec<_> = (0..model.nb())
        .map(|i| {
            let b = &model.bodies[i];
            let j = &model.joints[i];
            let (kind, axis) = match j.kind {
                JointKind::Prismatic { axis } => ("slide", axis),
                JointKind::Revolute { axis } => ("hinge", axis),
                _ => panic!("the seven-link tree has only slides and hinges"),
            };
            json!({
                "name": b.name, "parent": model.parent[i], "joint": kind, "axis": axis,
                "position": j.placement.trans, "mass": b.mass, "com": b.com,
                "inertia": [b.inertia_com[0][0], b.inertia_com[1][1], b.inertia_com[2][2]],
            })
        })
        .collect();
    let spheres: Vec<_> = sl
        .spheres
        .iter()
        .map(|s| json!({ "name": s.name, "body": s.body, "centre": s.centre, "radius": s.radius }))
        .collect();
    let fourier: Vec<_> = motion.joints.iter().map(|f| json!({ "a0": f.a0, "a": f.a, "b": f.b })).collect();
    let s0 = reference.samples[0];
    let x0: Vec<f64> = s0.q.iter().chain(s0.v.iter()).copied().collect();
    assert_eq!(x0.len(), 2 * NQ);
    let g = &sl.ground;
    let out = json!({
        "gravity": model.gravity,
        "weight": sl.weight(),
        "bodies": bodies,
        "spheres": spheres,
        "feet": sl.feet,
        "contact": { "stiffness": g.stiffness, "damping": g.damping, "friction": g.friction, "slip_speed": g.slip_speed },
        "period": motion.period,
        "gains": { "kp": gains.kp, "kd": gains.kd },
        "reference_joints": fourier,
        "feed_forward": {
            "t": first.iter().map(|s| s.t).collect::<Vec<_>>(),
            "torque": first.iter().map(|s| s.torque).collect::<Vec<_>>(),
        },
        "x0": x0,
        "sample_dt": SAMPLE_DT,
        "truth": samples(&truth),
        "runs": runs,
    });
    println!("{}", serde_json::to_string(&out).expect("json"));
}
