//! The three classic walkers against their papers and against invariants.

use ambler::gait::{NewtonOptions, StrideMap, find_gaits, fixed_point, modes};
use ambler::hybrid::{HybridModel, Outcome, simulate};
use ambler::num::{Method, Options};
use ambler::walkers::{CompassGait, RimlessWheel, SimplestWalker, Walker, build};
use num_dual::Dual64;

fn opts() -> Options {
    Options::default()
}

fn max_abs_diff<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> f64 {
    let mut m: f64 = 0.0;
    for i in 0..N {
        for j in 0..N {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

#[test]
fn simplest_walker_gaits_match_garcia_1998() {
    // Garcia, Chatterjee, Ruina & Coleman 1998, Sec. 3: at gamma = 0.009 the long-period gait
    // has theta* = 0.20031090049 and the short-period gait theta* = 0.19393736961.
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let s = find_gaits(&w, opts());
    assert_eq!(s.gaits.len(), 2, "{:?}", s.failures);
    let short = &s.gaits[0];
    let long = &s.gaits[1];
    assert_eq!(short.name, "short-period");
    assert!((long.fixed_point.state[0] - 0.200_310_900_49).abs() < 1e-9);
    assert!((long.fixed_point.state[1] - -0.199_832_472_91).abs() < 1e-9);
    assert!((short.fixed_point.state[0] - 0.193_937_369_61).abs() < 1e-9);
    assert!((short.fixed_point.state[1] - -0.203_866_927_31).abs() < 1e-9);
    // the long gait is stable, the short one unstable (Garcia 1998, Sec. 4)
    assert!(long.stable && !short.stable);
    assert!(long.period > short.period);
}

#[test]
fn simplest_walker_eigenvalues_agree_by_two_methods() {
    // Garcia 1998 prints the long gait's multipliers as -0.19 +/- 0.58i, off in the third
    // digit; computed two ways (exact Jacobian; central differences on the stride function)
    // they are -0.1901 +/- 0.5576i.
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let s = find_gaits(&w, opts());
    let long = &s.gaits[1];
    let mut map = StrideMap::new(&w, opts());
    let fd = map.jacobian_fd(&long.fixed_point.state, 1e-6).unwrap();
    let exact = modes(&long.fixed_point.jacobian).unwrap();
    let approx = modes(&fd).unwrap();
    for (e, a) in exact.iter().zip(&approx) {
        assert!((e.value - a.value).norm() < 1e-6, "{:?} vs {:?}", e.value, a.value);
    }
    assert!((exact[0].value.re - -0.1901).abs() < 1e-4);
    assert!((exact[0].value.im.abs() - 0.5576).abs() < 1e-4);
}

#[test]
fn exact_jacobian_equals_finite_differences_for_every_walker() {
    fn check<const N: usize, W: Walker<N>>(w: &W, x: [f64; N]) {
        let mut map = StrideMap::new(w, opts());
        let exact = map.stride_with_jacobian(&x).unwrap().jacobian.unwrap();
        let fd = map.jacobian_fd(&x, 1e-6).unwrap();
        let d = max_abs_diff(&exact, &fd);
        assert!(d < 2e-6, "{}: |exact - fd| = {d:e}", w.name());
    }
    let s = SimplestWalker::with_slope(0.009).unwrap();
    check(&s, [0.201, -0.2, 0.40, -0.016]);
    let c = CompassGait::goswami(3f64.to_radians()).unwrap();
    check(&c, [-0.22, 0.33, 1.1, 0.4]);
    let r = RimlessWheel::new(ambler::walkers::Params::defaults("rimless", ambler::walkers::MODELS[0].specs))
        .unwrap();
    check(&r, [r.alpha, -0.5]);
}

#[test]
fn compass_gait_matches_goswami_1998() {
    // Goswami, Thuilot & Espiau 1998, Sec. 4: mh/m = 2, a = b = 0.5 m, slope 3 deg: the stable
    // gait has a half inter-leg angle of about 15.5 deg and a step period of about 0.735 s.
    let w = CompassGait::goswami(3f64.to_radians()).unwrap();
    let s = find_gaits(&w, opts());
    let stable: Vec<_> = s.gaits.iter().filter(|g| g.stable).collect();
    assert_eq!(stable.len(), 1);
    let g = stable[0];
    let x = g.fixed_point.state;
    let half = 0.5 * (x[1] - x[0]);
    assert!((half.to_degrees() - 15.5).abs() < 0.1, "half inter-leg angle {}", half.to_degrees());
    assert!((g.period - 0.735).abs() < 0.002, "period {}", g.period);
    assert_eq!(s.gaits.len(), 2, "a short- and a long-period gait");
}

#[test]
fn rimless_wheel_matches_its_closed_form() {
    // McGeer 1990, eq. 3; Coleman, Chatterjee & Ruina 1997: theta'-^2 = 4 sin(a) sin(g) /
    // sin^2(2a), theta'+ = cos(2a) theta'-, multiplier cos^2(2a).
    for (n, slope) in [(8.0, 0.1), (6.0, 0.2), (12.0, 0.05)] {
        let a = build("rimless", &[format!("spokes={n}"), format!("slope={slope}")]).unwrap();
        let ambler::walkers::AnyWalker::Rimless(w) = a else { unreachable!() };
        let s = find_gaits(&w, opts());
        assert_eq!(s.gaits.len(), 1);
        let exact = w.closed_form_fixed_point().unwrap();
        let g = &s.gaits[0];
        assert!((g.fixed_point.state[1] - exact[1]).abs() < 1e-10);
        assert!((g.modes[0].value.re - w.closed_form_eigenvalue()).abs() < 1e-8);
        assert!(g.modes[0].value.im == 0.0);
    }
}

#[test]
fn passive_cost_of_transport_is_the_slope_sine() {
    // At a fixed point the collision loss equals the potential energy released over one step,
    // so the cost of transport is sin(slope) exactly.
    for name in ["simplest", "compass", "compass-hussain", "rimless"] {
        let a = build(name, &[]).unwrap();
        ambler::with_walker!(&a, w => {
            for g in find_gaits(w, opts()).gaits {
                assert!((g.cost_of_transport - w.slope().sin()).abs() < 1e-8, "{name} {}", g.cost_of_transport);
            }
        });
    }
}

#[test]
fn energy_is_kept_during_swing_and_lost_at_heel_strike() {
    fn check<const N: usize, W: Walker<N>>(w: &W) {
        let g = &find_gaits(w, opts()).gaits[0];
        let t = simulate(w, opts(), &g.fixed_point.state, 5, w.step_time_limit(), Some(0.01));
        assert!(t.outcome.is_completed());
        let scale = w.weight() * 1.0;
        for step in 0..5 {
            let e: Vec<f64> = t
                .samples
                .iter()
                .filter(|(s, x)| *s == step && x.time > 0.0 && x.time < t.steps[step].duration)
                .map(|(_, x)| w.energy(x.mode, &x.state))
                .collect();
            let (lo, hi) = e.iter().fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
            assert!((hi - lo) / scale < 1e-10, "{}: energy drift {:e}", w.name(), hi - lo);
        }
        for r in &t.steps {
            let loss = ambler::gait::collision_loss(w, 0, &r.pre_impact, &r.post_impact);
            assert!(loss >= 0.0);
        }
    }
    check(&SimplestWalker::with_slope(0.009).unwrap());
    check(&CompassGait::goswami(0.05).unwrap());
}

/// Angular momentum of the point masses about `p`, velocities from the vector field.
fn angular_momentum<const N: usize, W: Walker<N>>(w: &W, x: &[f64; N], p: [f64; 2]) -> f64 {
    let f = w.field(0, x);
    // positions depend on the angles only, so d/dt r(x(t)) is the derivative along f
    let xd: [Dual64; N] = std::array::from_fn(|i| Dual64::new(x[i], f[i]));
    w.mass_points(&xd)
        .iter()
        .map(|(m, r)| {
            let (rx, ry) = (r[0].re - p[0], r[1].re - p[1]);
            m * (rx * r[1].eps - ry * r[0].eps)
        })
        .sum()
}

#[test]
fn heel_strike_keeps_angular_momentum_about_the_new_contact() {
    fn check<const N: usize, W: Walker<N>>(w: &W) {
        let g = &find_gaits(w, opts()).gaits[0];
        let pre = g.fixed_point.stride.pre;
        let post = g.fixed_point.stride.next;
        let (joints, _) = w.pose(&pre);
        let foot = joints.iter().find(|j| j.name == "swing foot").unwrap().at;
        let h_pre = angular_momentum(w, &pre, foot);
        let h_post = angular_momentum(w, &post, [0.0, 0.0]);
        assert!((h_pre - h_post).abs() < 1e-12 * h_pre.abs().max(1.0), "{}: {h_pre} vs {h_post}", w.name());
        // and kinetic energy is lost, never gained
        let loss = ambler::gait::collision_loss(w, 0, &pre, &post);
        assert!(loss > 0.0);
    }
    check(&SimplestWalker::with_slope(0.009).unwrap());
    check(&CompassGait::goswami(3f64.to_radians()).unwrap());
    let hussain = build("compass-hussain", &[]).unwrap();
    ambler::with_walker!(&hussain, w => check(w));
}

#[test]
fn compass_trailing_leg_keeps_angular_momentum_about_the_hip() {
    // Goswami 1998, eq. 7: the trailing leg leaves the ground without an impulse, so its
    // angular momentum about the hip is kept.
    let w = CompassGait::goswami(3f64.to_radians()).unwrap();
    let g = &find_gaits(&w, opts()).gaits[1];
    let (pre, post) = (g.fixed_point.stride.pre, g.fixed_point.stride.next);
    let leg = |x: &[f64; 4], which: usize| {
        let f = w.field(0, x);
        let xd: [Dual64; 4] = std::array::from_fn(|i| Dual64::new(x[i], f[i]));
        let pts = w.mass_points(&xd);
        let (hip, m) = (pts[1].1, pts[which]);
        let (rx, ry) = (m.1[0].re - hip[0].re, m.1[1].re - hip[1].re);
        m.0 * (rx * m.1[1].eps - ry * m.1[0].eps)
    };
    // before: the stance leg's mass (index 0); after: the swing leg's (index 2)
    assert!((leg(&pre, 0) - leg(&post, 2)).abs() < 1e-12);
}

#[test]
fn uphill_has_no_gait_and_says_why() {
    let w = SimplestWalker::with_slope(-0.01).unwrap();
    let s = find_gaits(&w, opts());
    assert!(s.gaits.is_empty());
    assert!(!s.failures.is_empty());
}

#[test]
fn thousands_of_steps_on_the_stable_gait() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let g = &find_gaits(&w, opts()).gaits[1];
    let mut x0 = g.fixed_point.state;
    x0[1] += 1e-3;
    let t = simulate(&w, opts(), &x0, 3000, w.step_time_limit(), None);
    assert_eq!(t.outcome, Outcome::Completed { steps: 3000 });
    let last = t.steps.last().unwrap().post_impact;
    assert!((last[0] - g.fixed_point.state[0]).abs() < 1e-9, "perturbation decays");
}

#[test]
fn a_fall_is_reported_with_its_guard_and_time() {
    // Far too slow to vault over the stance leg: the walker falls back.
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let x0 = SimplestWalker::on_section(0.3, -0.05);
    let t = simulate(&w, opts(), &x0, 10, w.step_time_limit(), None);
    match t.outcome {
        Outcome::Fell { guard, step, time } => {
            assert!(guard.contains("hip"), "{guard}");
            assert_eq!(step, 0);
            assert!(time > 0.0);
        }
        o => panic!("expected a fall, got {o:?}"),
    }
}

#[test]
fn integrators_agree_on_the_fixed_point() {
    let w = SimplestWalker::with_slope(0.009).unwrap();
    let reference = find_gaits(&w, opts()).gaits[1].fixed_point.state;
    let newton = NewtonOptions { tol: 1e-9, ..NewtonOptions::default() };
    for (method, dt, tol) in
        [(Method::Dopri5, 0.0, 1e-10), (Method::Rk4, 1e-3, 1e-7), (Method::Euler, 1e-4, 3e-3)]
    {
        // Euler at 1e-4 takes about 39000 steps a stride: above the default cap
        let o = Options {
            method,
            dt: if dt > 0.0 { dt } else { 1e-3 },
            max_steps: 100_000,
            ..Options::default()
        };
        let mut map = StrideMap::new(&w, o);
        let fp = fixed_point(&mut map, &reference, &newton).unwrap();
        let err = (fp.state[0] - reference[0]).abs();
        assert!(err < tol, "{}: {err:e}", method.name());
    }
}
