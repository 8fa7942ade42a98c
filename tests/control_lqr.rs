//! Issue 6, part 4: step-to-step LQR on the linearised stride function (McGeer 1991,
//! Sec. 5, eqs. 20-22: the stride function linearised in state and control, then any linear
//! design), closing gaits that are unstable open loop.

use ambler::control::{Controller, linearise, lqr_design, run_controlled};
use ambler::gait::{Gait, find_gaits};
use ambler::num::Options;
use ambler::walkers::{SimplestWalker, Walker};

fn gait<const N: usize, W: Walker<N>>(w: &W, name: &str) -> Gait<N> {
    let s = find_gaits(w, Options::default());
    s.gaits.into_iter().find(|g| g.name == name).unwrap_or_else(|| panic!("no {name} gait"))
}

fn max_modulus(m: &[ambler::gait::Mode]) -> f64 {
    m.iter().map(|m| m.value.norm()).fold(0.0, f64::max)
}

#[test]
fn input_jacobian_matches_a_direct_difference() {
    // B = dP/du: the one-sided second-order difference at pushoff = 0 (edge of its range)
    // against a central difference about pushoff = 0.001 with the same state.
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let g = gait(&w, "long-period");
    let lin = linearise(&w, Options::default(), &g.fixed_point, &["pushoff".into()], 1e-5).unwrap();
    let mut map_p = ambler::gait::StrideMap::new(&w, Options::default());
    let base = map_p.stride(&g.fixed_point.state).unwrap();
    let wp = w.with_param("pushoff", 1e-4).unwrap();
    let mut map = ambler::gait::StrideMap::new(&wp, Options::default());
    let moved = map.stride(&g.fixed_point.state).unwrap();
    for i in 0..4 {
        let fd = (moved.next[i] - base.next[i]) / 1e-4;
        assert!((lin.b[0][i] - fd).abs() < 1e-3 * (1.0 + fd.abs()), "{i}: {} vs {fd}", lin.b[0][i]);
    }
    // the push-off acts at heel strike: sin(2 theta-) on theta'+, so B[1] = sin(2 theta-)
    let s2 = (2.0 * g.fixed_point.stride.pre[0]).sin();
    assert!((lin.b[0][1] - s2).abs() < 1e-8, "{} vs {s2}", lin.b[0][1]);
    assert!(lin.d[0].abs() < 1e-9, "push-off cannot change the length of the step it ends");
    let e = ambler::control::footfall_law(&lin).unwrap_err().to_string();
    assert!(e.contains("'pushoff' has no effect"), "{e}");
}

#[test]
fn lqr_on_pushoff_stabilises_the_level_short_period_gait() {
    // Level ground, P = 0.02: the short-period gait is unstable (|lambda| = 2.61).
    let w = SimplestWalker::with_slope(0.0).unwrap().with_param("pushoff", 0.02).unwrap();
    let g = gait(&w, "short-period");
    assert!(!g.stable);
    let opts = Options::default();
    let lin = linearise(&w, opts, &g.fixed_point, &["pushoff".into()], 1e-6).unwrap();
    let design = lqr_design(&lin, 1.0, 1.0).unwrap();
    assert!(max_modulus(&design.open_loop) > 2.5);
    let rho = max_modulus(&design.closed_loop);
    assert!(rho < 1.0, "closed loop {rho}");
    // walk from a perturbed start: open loop it leaves the gait, closed loop it returns
    let mut x0 = g.fixed_point.state;
    x0[1] -= 2e-4;
    x0 = SimplestWalker::on_section(x0[0], x0[1]);
    let steps = 60;
    let open = run_controlled(&w, opts, &["pushoff".into()], &x0, &Controller::Hold, steps).unwrap();
    let drift = open
        .steps
        .iter()
        .map(|s| (0..4).map(|i| (s.start[i] - lin.x_star[i]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    assert!(open.stopped.is_some() || drift > 0.01, "open loop stays within {drift}");
    let ctl = Controller::Lqr { u_star: lin.u_star.clone(), x_star: lin.x_star, k: design.k };
    let closed = run_controlled(&w, opts, &["pushoff".into()], &x0, &ctl, steps).unwrap();
    assert!(closed.stopped.is_none(), "{:?}", closed.stopped);
    assert_eq!(closed.steps.len(), steps);
    let last = closed.steps.last().unwrap();
    assert!(last.state_error.unwrap() < 1e-8, "{:?}", last.state_error);
    assert!((last.input[0] - 0.02).abs() < 1e-8);
    assert!(closed.steps.iter().all(|s| s.input[0] >= 0.0));
    // every step's energy balances (push-off work in, collisions out)
    for s in &closed.steps {
        assert!(s.energy.imbalance.abs() < 1e-10, "{:?}", s.energy);
    }
}

#[test]
fn lqr_on_slope_stabilises_the_long_gait_past_period_doubling() {
    // Garcia 1998, Sec. 4: the long-period gait loses stability by period doubling at
    // gamma ~ 0.0151; at 0.017 it is unstable with a multiplier below -1. The input is the
    // slope of each step (leg-length or ramp modulation, McGeer's "slope/leg length").
    let w = SimplestWalker::with_slope(0.017).unwrap();
    let g = gait(&w, "long-period");
    assert!(!g.stable);
    assert!(g.modes[0].value.re < -1.0, "{:?}", g.modes[0].value);
    let opts = Options::default();
    let lin = linearise(&w, opts, &g.fixed_point, &["slope".into()], 1e-6).unwrap();
    let design = lqr_design(&lin, 1.0, 1.0).unwrap();
    assert!(max_modulus(&design.closed_loop) < 1.0);
    let mut x0 = g.fixed_point.state;
    x0[0] += 1e-3;
    x0 = SimplestWalker::on_section(x0[0], x0[1]);
    let ctl = Controller::Lqr { u_star: lin.u_star.clone(), x_star: lin.x_star, k: design.k };
    let closed = run_controlled(&w, opts, &["slope".into()], &x0, &ctl, 80).unwrap();
    assert!(closed.stopped.is_none(), "{:?}", closed.stopped);
    assert!(closed.steps.last().unwrap().state_error.unwrap() < 1e-8);
}

#[test]
fn lqr_on_hip_torque_stabilises_goswamis_short_period_gait() {
    // Goswami 1998's compass gait on 3 degrees: the short-period gait is unstable
    // (|lambda| = 4.29); a hip torque held through each step closes it.
    let w = ambler::walkers::CompassGait::goswami(3f64.to_radians()).unwrap();
    let g = gait(&w, "short-period");
    assert!(!g.stable && max_modulus(&g.modes) > 4.0);
    let opts = Options::default();
    let lin = linearise(&w, opts, &g.fixed_point, &["hip_torque".into()], 1e-6).unwrap();
    let design = lqr_design(&lin, 1.0, 1.0).unwrap();
    assert!(max_modulus(&design.closed_loop) < 0.5);
    let mut x0 = g.fixed_point.state;
    x0[2] += 1e-3;
    let ctl = Controller::Lqr { u_star: lin.u_star.clone(), x_star: lin.x_star, k: design.k };
    let run = run_controlled(&w, opts, &["hip_torque".into()], &x0, &ctl, 30).unwrap();
    assert!(run.stopped.is_none(), "{:?}", run.stopped);
    assert!(run.steps.last().unwrap().state_error.unwrap() < 1e-10);
    // open loop the same start leaves the gait
    let open = run_controlled(&w, opts, &["hip_torque".into()], &x0, &Controller::Hold, 30).unwrap();
    let far = open.stopped.is_some()
        || open
            .steps
            .iter()
            .any(|s| (0..4).map(|i| (s.start[i] - lin.x_star[i]).abs()).fold(0.0, f64::max) > 0.05);
    assert!(far);
}
