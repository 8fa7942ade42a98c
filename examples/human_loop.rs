//! The nine-segment model's tracked gait cycle (`ambler human simulate --track pd` on the
//! treadmill trial) in a loop, for profiling:
//! `valgrind --tool=callgrind --dump-instr=no target/release/examples/human_loop 5 ros34pw2 1e-8`;
//! the instructions of one cycle are that run's total less the run with `0` cycles (which only
//! reads the trial and runs the inverse dynamics), over 5. The second argument is the
//! integrator (`ros34pw2` or `dop853`), the third the tolerance; `rhs N` in place of the
//! integrator runs N constrained right-hand sides in double support instead.

use ambler::biomech::io::C3d;
use ambler::human::body::HumanBody;
use ambler::human::inverse::whole_body_inverse;
use ambler::human::nine_segment::{FootContact, NineSegment, Phase, PhaseOde};
use ambler::human::simulate::{SimulationSettings, Stepper, Tracking, simulate};
use ambler::human::trial_motion::{default_settings, trial_motion};
use ambler::num::OdeSystem;
use std::cell::RefCell;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(5);
    let stepper = match args.get(2).map(String::as_str) {
        Some("dop853") => Stepper::Dop853,
        _ => Stepper::Ros34pw2,
    };
    let tol: f64 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(1e-8);
    let file =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d");
    let motion =
        trial_motion(&C3d::read(&file).expect("the trial"), &default_settings(None)).expect("motion");
    let mut model = NineSegment::new(&HumanBody::nine_segment()).expect("the body");
    let inverse = whole_body_inverse(&mut model, &motion).expect("inverse dynamics");
    let settings = SimulationSettings {
        stepper,
        tol,
        ..SimulationSettings::new(Tracking::Pd { kp: 3000.0, kd: 100.0 })
    };
    if args.get(2).map(String::as_str) == Some("rhs") {
        let phase = Phase { feet: [FootContact::Flat, FootContact::Flat], toes_locked: true };
        let f = (motion.time.len() / 2).min(motion.q.len() - 1);
        let x: Vec<f64> = motion.q[f].iter().chain(&motion.v[f]).copied().collect();
        let ode = PhaseOde { model: RefCell::new(model.clone()), phase, u: [10.0; 8] };
        let mut dx = vec![0.0; x.len()];
        let t = std::time::Instant::now();
        let mut s = 0.0;
        for _ in 0..n {
            ode.rhs(0.0, std::hint::black_box(&x), &mut dx);
            s += dx[11];
        }
        println!(
            "{n} right-hand sides, {:.3} us each ({s:e})",
            t.elapsed().as_secs_f64() / n.max(1) as f64 * 1e6
        );
        return;
    }
    let t = std::time::Instant::now();
    for _ in 0..n {
        let sim = simulate(&model, &motion, &inverse, &settings).expect("the cycle");
        let s = sim.stats;
        println!(
            "{}: {} steps ({} rejected), {} right-hand sides",
            stepper.label(),
            s.accepted,
            s.rejected,
            s.rhs_evals
        );
    }
    println!("{n} cycles, {:.2} ms each", t.elapsed().as_secs_f64() / n.max(1) as f64 * 1e3);
}
