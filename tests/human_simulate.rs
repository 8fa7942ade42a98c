//! Forward simulation of the nine-segment model on the treadmill trial (issue 14, items 4 and
//! 6): the inverse-dynamics round trip on the simulated states, the open-loop model leaving
//! the measured motion, tracking keeping it there for a whole gait cycle, and the command.

use ambler::biomech::io::C3d;
use ambler::human::body::HumanBody;
use ambler::human::inverse::{WholeBodyInverse, ground_wrench, moments_under, whole_body_inverse};
use ambler::human::nine_segment::{NU, NineSegment};
use ambler::human::simulate::{Moments, Simulation, SimulationSettings, Tracking, simulate};
use ambler::human::trial_motion::{TrialMotion, default_settings, trial_motion};
use std::path::PathBuf;
use std::sync::OnceLock;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn trial() -> PathBuf {
    repo().join("data/gaitalytics_treadmill_c3d/treadmill_events.c3d")
}

fn motion() -> &'static TrialMotion {
    static M: OnceLock<TrialMotion> = OnceLock::new();
    M.get_or_init(|| trial_motion(&C3d::read(&trial()).unwrap(), &default_settings(None)).unwrap())
}

fn setup(gravity: f64) -> (NineSegment, WholeBodyInverse) {
    let mut body = HumanBody::nine_segment();
    body.gravity = gravity;
    let mut m = NineSegment::new(&body).unwrap();
    let wb = whole_body_inverse(&mut m, motion()).unwrap();
    (m, wb)
}

fn run(tracking: Tracking, moments: Moments, gravity: f64) -> Simulation {
    let (m, wb) = setup(gravity);
    let s = SimulationSettings { moments, ..SimulationSettings::new(tracking) };
    simulate(&m, motion(), &wb, &s).unwrap()
}

/// Issue 14 item 6, the round trip: at the simulation's states over its first steps (consistent
/// with the contacts: projected), forward dynamics under the applied moments gives `q''` and
/// the ground reactions; inverse dynamics at `(q, v, q'')` needs exactly that ground wrench,
/// with those feet's loads gives back the moments, and forward dynamics under the moments it
/// gives returns the same reactions, to 1e-8.
#[test]
fn issue_14_forward_and_inverse_dynamics_agree_on_the_first_steps() {
    let sim = run(Tracking::None, Moments::Plates, 9.81);
    let (mut m, _) = setup(9.81);
    let mut checked = 0;
    for s in sim.samples.iter().take(10) {
        let (q, v) = (&s.q[..], &s.v[..]);
        let (qdd, l) = m.accelerations(q, v, &s.u, &s.phase).unwrap();
        let loads = m.foot_loads(&s.phase, &l);
        let feet = [0, 1].map(|k| [loads[k].force[0], loads[k].force[1], loads[k].moment]);
        let total = ground_wrench(&mut m, q, v, &qdd).unwrap();
        let weight = 55.33 * 9.81;
        for k in 0..3 {
            let sum = feet[0][k] + feet[1][k];
            assert!(
                (total[k] - sum).abs() < 1e-8 * weight,
                "t {}: wrench {total:?} vs feet {feet:?}",
                s.time
            );
        }
        let (u, residual) = moments_under(&mut m, q, v, &qdd, &s.phase, &feet).unwrap();
        assert!(residual.iter().all(|r| r.abs() < 1e-8 * weight), "residual {residual:?}");
        let (qdd2, l2) = m.accelerations(q, v, &u, &s.phase).unwrap();
        let loads2 = m.foot_loads(&s.phase, &l2);
        for side in 0..2 {
            for k in 0..2 {
                let (a, b) = (loads[side].force[k], loads2[side].force[k]);
                assert!((a - b).abs() < 1e-8 * weight, "t {}: force {a} vs {b}", s.time);
            }
        }
        for (a, b) in qdd.iter().zip(&qdd2) {
            assert!((a - b).abs() < 1e-8 * (1.0 + a.abs()), "q'' {a} vs {b}");
        }
        // the driven joints' moments are the ones applied (the locked toes carry the lock's)
        for k in [0, 1, 2, 4, 5, 6] {
            assert!((u[k] - s.u[k]).abs() < 1e-8 * (1.0 + s.u[k].abs()), "u[{k}] {} vs {}", u[k], s.u[k]);
        }
        checked += 1;
    }
    assert_eq!(checked, 10);
    assert!(sim.samples[..10].iter().any(|s| s.phase.double_support()), "the start is double support");
    let _ = NU;
}

/// Open loop the model is unstable (seed 004 shows only 0.1 s of it, Fig. 3): it leaves the
/// measured motion by 5 deg within the cycle, but not at once.
#[test]
fn issue_14_open_loop_leaves_the_measured_motion() {
    let sim = run(Tracking::None, Moments::Plates, 9.81);
    let d = sim.departure.as_ref().expect("the open-loop model departs");
    assert!(d.time > sim.start + 0.005 && d.percent < 100.0, "{d:?}");
    // at the first frame the state is the measured one, put on the ground
    let e0 = sim.samples[0].joint_errors().iter().fold(0.0f64, |a, e| a.max(e.abs()));
    assert!(e0 < 2f64.to_radians(), "start {} deg off", e0.to_degrees());
}

/// Tracking keeps the model on the measured motion through the whole gait cycle: RMS joint
/// error under the stated bounds (measured: see README, `ambler human simulate`).
#[test]
fn issue_14_tracking_keeps_the_model_on_the_measured_motion() {
    for (tracking, bound_deg) in [(Tracking::Pd { kp: 3000.0, kd: 100.0 }, [1.0, 1.0, 3.0])] {
        let sim = run(tracking, Moments::Plates, 9.81);
        assert!(sim.stopped.is_none(), "{tracking:?}: {:?}", sim.stopped);
        assert!((sim.samples.last().unwrap().time - sim.end).abs() < 1e-9);
        let (rms, _) = sim.rms_errors();
        // hip and knee within 1 deg; the ankles keep the rigid foot's mismatch (2.1 and 2.4 deg)
        for (k, r) in rms.iter().enumerate() {
            assert!(r.to_degrees() < bound_deg[k % 3], "{tracking:?}: RMS {rms:?} rad");
        }
        // and the open loop, given the same moments, does not get through the cycle
        let open = run(Tracking::None, Moments::Plates, 9.81);
        assert!(open.stopped.is_some() && open.samples.len() < sim.samples.len() / 2);
        let share = sim.feedback_share();
        assert!(share > 0.0 && share < 1.0, "{tracking:?}: feedback share {share}");
    }
}

/// Bad input: named with its range, non-zero exit, nothing written; the old verb says where
/// it went.
#[test]
fn issue_14_simulate_bad_input_and_the_moved_verb() {
    let dir = std::env::temp_dir().join(format!("ambler-human-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("sim.csv");
    let (t, o) = (trial(), out.to_str().unwrap().to_string());
    let t = t.to_str().unwrap();
    let cases: [(&[&str], &str); 7] = [
        (&["--track", "lqr"], "--track 'lqr': choose none or pd"),
        (&["--integrator", "rk4"], "--integrator 'rk4': choose dop853 or ros34pw2"),
        (&["--track", "pd", "--kp", "-5"], "--kp -5 is outside its valid range [0, 1e7]"),
        (&["--kd", "3"], "--kp and --kd set the feedback"),
        (&["--stride", "40"], "--stride 40: "),
        (&["--gravity", "-2"], "gravity = -2 is outside its valid range [0, 100]"),
        (&["--tol", "0"], "--tol 0 is outside its valid range [1e-14, 1e-2]"),
    ];
    for (args, says) in cases {
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_ambler"))
            .args(["human", "simulate", t, "--out", &o])
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success() && err.contains(says), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} wrote {o}");
    }
    let r =
        std::process::Command::new(env!("CARGO_BIN_EXE_ambler")).args(["seven-link", t]).output().unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && err.contains("ambler human seven-link"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
