//! Ballistic walking with a knee (Mochon & McMahon 1980, "Ballistic walking: an improved
//! model"): the kneed swing solved by shooting on the multibody engine's knee-free mode, its
//! end conditions and energy, the exact shooting Jacobian against finite differences, the
//! light-shank limit in which it must agree with the stiff compass-gait swing, the swing leg's
//! natural period from the Winter (2009) fractions by hand, the checks (normal force, knee
//! hyperextension, foot clearance) and bad input.
//!
//! Mochon and McMahon's published ranges of swing time for each step length (their figures)
//! could not be read here (only the abstract of the Math. Biosci. paper was reachable), so the
//! ranges are compared with the swing leg's natural half-period instead.

use ambler::gait::{
    BALLISTIC_TOLERANCE, check_kneed, end_and_jacobian, kneed_energy, kneed_grid, kneed_leg_length,
    kneed_natural_swing_time, solve_ballistic, solve_kneed,
};
use ambler::hybrid::ModeFlow;
use ambler::num::{Options, integrate};
use ambler::walkers::{AnyWalker, MechPlant, MechWalker, Params, WalkerFile, build};
use std::sync::Arc;

const HUMAN: &str = include_str!("../models/ballistic/human-knee.toml");

fn human(set: &[&str]) -> MechPlant<6> {
    let file = Arc::new(WalkerFile::parse("models/ballistic/human-knee.toml", HUMAN).unwrap());
    let mut p = Params::defaults(file.name, file.specs);
    for a in set {
        p.assign(a).unwrap();
    }
    MechWalker::<6>::new(file, p).unwrap().base
}

fn kneed(name: &str, set: &[&str]) -> MechPlant<6> {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    match build(name, &set).unwrap() {
        AnyWalker::Mech6(w) => w.base,
        other => panic!("{name} built {other:?}"),
    }
}

fn tight() -> Options {
    Options { rtol: 1e-12, atol: 1e-12, ..Options::default() }
}

#[test]
fn the_kneed_swing_joins_the_heel_strikes_and_keeps_its_energy() {
    let w = human(&[]);
    let (length, time) = (0.7, 0.45);
    let s = solve_kneed(&w, length, time, None, tight()).unwrap();
    let alpha = (length / (2.0 * kneed_leg_length(&w))).asin();
    assert_eq!([s.start[0], s.start[1], s.start[2]], [-alpha, alpha, alpha]);
    // integrate the start state again, independently of the solver's sampling
    let sys = ModeFlow { model: &w, mode: 0, sensitivities: false };
    let (x, _) = integrate(&sys, tight(), 0.0, &s.start, time).unwrap();
    for (i, target) in [alpha, -alpha, -alpha].iter().enumerate() {
        assert!((x[i] - target).abs() < 1e-9, "angle {i}: {} vs {target}", x[i]);
    }
    // knee straight at heel strike: theta_sh = theta_th
    assert!((x[2] - x[1]).abs() < 1e-9, "{x:?}");
    assert!((s.end[2] - s.end[1]).abs() < BALLISTIC_TOLERANCE * 2.0);
    // the unpowered swing keeps its energy
    let (e0, e1) = (kneed_energy(&w, &s.start), kneed_energy(&w, &s.end));
    assert!(((e1 - e0) / e0).abs() < 1e-9, "{e0} {e1}");
    // the knee flexes and the foot is lifted clear of the ground at mid-swing
    assert!(s.max_knee_flexion > 0.1, "{}", s.max_knee_flexion);
    assert!(s.feasible() && s.clears(), "{s:?}");
}

#[test]
fn the_exact_shooting_jacobian_matches_finite_differences() {
    let w = human(&[]);
    let s = solve_kneed(&w, 0.6, 0.5, None, tight()).unwrap();
    let (_, jac) = end_and_jacobian(&w, 0, &s.start, 0.5, tight()).unwrap();
    let sys = ModeFlow { model: &w, mode: 0, sensitivities: false };
    let end = |x0: &[f64; 6]| integrate(&sys, tight(), 0.0, x0, 0.5).unwrap().0;
    for j in 0..3 {
        let h = 1e-6;
        let (mut up, mut down) = (s.start, s.start);
        up[3 + j] += h;
        down[3 + j] -= h;
        let (xu, xd) = (end(&up), end(&down));
        for i in 0..3 {
            let fd = (xu[i] - xd[i]) / (2.0 * h);
            let err = (jac[(i, j)] - fd).abs();
            assert!(err < 1e-6 * (1.0 + fd.abs()), "d q{i}(T) / d w{j}(0): exact {} vs {fd}", jac[(i, j)]);
        }
    }
}

#[test]
fn a_massless_shank_leaves_the_stiff_swing() {
    // chen-kneed with point masses: thigh mass mt at b2 below the hip, a vanishing shank mass.
    // The shank then swings on its own without acting on the rest, and its free starting rate
    // only steers the knee straight at T: the stance and thigh rates are the compass gait's
    // with its leg mass m = mt at b = b2, legs of l = a2 + b2 + a1 + b1.
    let w = kneed(
        "chen-kneed",
        &["slope=0", "mh=10", "mt=5", "ms=1e-7", "b2=0.5", "a2=0.1", "b1=0.2", "a1=0.2", "g=9.81"],
    );
    let c = match build(
        "compass",
        &["slope=0".into(), "mh=10".into(), "m=5".into(), "b=0.5".into(), "l=1".into()],
    )
    .unwrap()
    {
        AnyWalker::Compass(c) => c,
        other => panic!("{other:?}"),
    };
    for (length, time) in [(0.5, 0.6), (0.7, 0.5)] {
        let k = solve_kneed(&w, length, time, None, tight()).unwrap();
        let s = solve_ballistic(&c, length, time, None, tight()).unwrap();
        for (a, b) in [(k.start[3], s.start[2]), (k.start[4], s.start[3])] {
            assert!((a - b).abs() < 1e-5 * b.abs().max(1.0), "L = {length}, T = {time}: {a} vs {b}");
        }
    }
}

#[test]
fn the_natural_swing_time_is_the_winter_legs_compound_pendulum() {
    // by hand from the fractions of Winter (2009) Table 4.1 at M = 70 kg, H = 1.70 m: the thigh
    // (0.100 M, c = 0.433 of 0.245 H, gyration 0.323 of it) and the leg and foot (0.061 M, c =
    // 0.606 of 0.246 H below the knee, gyration 0.416 of it) turning rigidly about the hip
    let (m, h, g): (f64, f64, f64) = (70.0, 1.70, 9.81);
    let (mt, lt) = (0.100 * m, 0.245 * h);
    let (ct, kt) = (0.433 * lt, 0.323 * lt);
    let (ms, ls) = (0.061 * m, 0.246 * h);
    let (cs, ks) = (lt + 0.606 * ls, 0.416 * ls);
    let inertia = mt * (ct * ct + kt * kt) + ms * (cs * cs + ks * ks);
    let md = mt * ct + ms * cs;
    let by_hand = std::f64::consts::PI * (inertia / (md * g)).sqrt();
    let w = human(&[]);
    assert!(
        (kneed_natural_swing_time(&w) - by_hand).abs() < 1e-12,
        "{} vs {by_hand}",
        kneed_natural_swing_time(&w)
    );
    assert!((kneed_leg_length(&w) - 0.530 * h).abs() < 1e-12);
    // for point masses (chen-kneed) it is the compound pendulum of its two points
    let c = kneed("chen-kneed", &[]);
    let (i, md) = (0.5 * 0.325f64.powi(2) + 0.05 * 0.625f64.powi(2), 0.5 * 0.325 + 0.05 * 0.625);
    assert!((kneed_natural_swing_time(&c) - std::f64::consts::PI * (i / (md * 9.8)).sqrt()).abs() < 1e-12);
}

#[test]
fn bad_lengths_times_and_walkers_are_refused_by_value() {
    let w = human(&[]);
    let e = solve_kneed(&w, 2.0, 0.5, None, tight()).unwrap_err().to_string();
    assert!(e.contains("step length 2 m") && e.contains("(0, 1.802"), "{e}");
    let e = solve_kneed(&w, 0.6, 0.0, None, tight()).unwrap_err().to_string();
    assert!(e.contains("step time 0 s") && e.contains("positive"), "{e}");
    let e = kneed_grid(&w, &[0.5, 1.9], &[0.5], tight()).unwrap_err().to_string();
    assert!(e.contains("1.9"), "{e}");
    // round feet do not fit the step geometry
    let e = check_kneed(&kneed("mcgeer-kneed", &[])).unwrap_err().to_string();
    assert!(e.contains("mcgeer-kneed") && e.contains("round"), "{e}");
}
