//! The Rosenbrock-W stepper ROS34PW2 (`ambler::num::rosenbrock`): on two stiff problems with
//! published or closed-form solutions (Robertson's kinetics, Van der Pol's oscillator in
//! relaxation) against an explicit method's cost, and on a non-stiff one against dop853 and
//! at its order 3, whatever matrix it is given in place of the Jacobian.

use ambler::num::lu::{lu_factor, lu_solve};
use ambler::num::{Method, OdeSystem, Options, Rosenbrock, RosenbrockOptions, Stats, StiffSystem, integrate};

/// Robertson's chemical kinetics (HNW II, Sec. IV.1, (1.4)), with its exact Jacobian.
struct Robertson;
impl OdeSystem for Robertson {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
        dy[2] = 3e7 * y[1] * y[1];
        dy[1] = -dy[0] - dy[2];
    }
}
impl StiffSystem for Robertson {
    fn jacobian(&self, _t: f64, y: &[f64], j: &mut [f64]) -> bool {
        j.copy_from_slice(&[
            -0.04,
            1e4 * y[2],
            1e4 * y[1],
            0.04,
            -1e4 * y[2] - 6e7 * y[1],
            -1e4 * y[1],
            0.0,
            6e7 * y[1],
            0.0,
        ]);
        true
    }
}

/// Van der Pol's oscillator in relaxation, `x'' - mu (1 - x^2) x' + x = 0`, `mu = 1000`
/// (its Jacobian by the stepper's forward differences).
struct VanDerPol;
impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = 1000.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
    }
}
impl StiffSystem for VanDerPol {}

/// The pendulum `th'' = -sin th`, not stiff, with `W` the exact Jacobian at the start of the
/// run (`frozen`) or zero.
struct Pendulum {
    zero_w: bool,
}
impl OdeSystem for Pendulum {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0].sin();
    }
}
impl StiffSystem for Pendulum {
    fn jacobian(&self, _t: f64, y: &[f64], j: &mut [f64]) -> bool {
        let c = if self.zero_w { 0.0 } else { -y[0].cos() };
        j.copy_from_slice(&[0.0, if self.zero_w { 0.0 } else { 1.0 }, c, 0.0]);
        true
    }
}

fn run<S: StiffSystem>(sys: &S, o: RosenbrockOptions, x0: &[f64], t1: f64) -> (Vec<f64>, Stats, usize) {
    let mut r = Rosenbrock::new(o, x0.len());
    r.reset(0.0, x0);
    while r.t() < t1 {
        r.step(sys, t1).unwrap();
    }
    assert_eq!(r.t(), t1);
    (r.x().to_vec(), r.stats(), r.jacobians())
}

/// Tolerance `t`, a Jacobian every step.
fn tol(t: f64) -> RosenbrockOptions {
    RosenbrockOptions { rtol: t, atol: t, h_max: f64::INFINITY, jacobian_age: 1 }
}

#[test]
fn lu_solves_a_system_that_needs_pivoting_and_refuses_a_singular_one() {
    // a zero leading entry: without row interchanges the factorisation would divide by 0
    let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, -1.0, 4.0];
    let x = [1.0, -2.0, 0.5];
    let mut b: Vec<f64> = (0..3).map(|i| (0..3).map(|j| a[i * 3 + j] * x[j]).sum()).collect();
    let (mut f, mut piv) = (a, [0; 3]);
    assert!(lu_factor(&mut f, &mut piv, 3));
    lu_solve(&f, &piv, &mut b, 3);
    for i in 0..3 {
        assert!((b[i] - x[i]).abs() < 1e-14, "{b:?}");
    }
    let mut s = [1.0, 2.0, 2.0, 4.0];
    assert!(!lu_factor(&mut s, &mut piv, 2));
}

#[test]
fn robertson_at_t_40_is_hairer_wanners_reference() {
    // HNW II, Sec. IV.10 (problem ROBER): y(40) = (0.7158271, 0.9185535e-5, 0.2841637)
    let o = RosenbrockOptions { rtol: 1e-8, atol: 1e-14, h_max: f64::INFINITY, jacobian_age: 1 };
    let (y, s, jacs) = run(&Robertson, o, &[1.0, 0.0, 0.0], 40.0);
    assert!((y[0] - 0.7158271).abs() < 1e-6, "{y:?}");
    assert!((y[1] - 0.9185535e-5).abs() < 1e-11, "{y:?}");
    assert!((y[2] - 0.2841637).abs() < 1e-6, "{y:?}");
    // the rates sum to zero, and every stage is a combination of them: mass is kept
    assert!((y.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{y:?}");
    // an explicit method's step is held below 6 / |lambda| with lambda about -1e4 here
    assert!(s.accepted < 2000, "{s:?}, {jacs} Jacobians");
    // a Jacobian kept from the start (and computed again only where a step fails) holds the
    // step down: a W-method keeps its order with any W, its stability needs W near f_x
    let lagged = RosenbrockOptions { jacobian_age: usize::MAX, ..o };
    let (yl, sl, _) = run(&Robertson, lagged, &[1.0, 0.0, 0.0], 40.0);
    assert!((yl[0] - y[0]).abs() < 1e-6 && sl.accepted > 10 * s.accepted, "{sl:?} vs {s:?}");
}

#[test]
fn van_der_pol_in_relaxation_takes_few_steps_where_dop853_needs_many() {
    let t1 = 500.0;
    let (x, s, jacs) = run(&VanDerPol, tol(1e-6), &[2.0, 0.0], t1);
    // on the slow branch, x' = x / (mu (1 - x^2)) to O(1 / mu^2): ln x - x^2 / 2 = t / mu + ln 2 - 2
    let mut xr = 2.0f64;
    for _ in 0..50 {
        let g = xr.ln() - 0.5 * xr * xr - (t1 / 1000.0 + 2f64.ln() - 2.0);
        xr -= g / (1.0 / xr - xr);
    }
    assert!((x[0] - xr).abs() < 1e-3, "{} vs the slow branch's {xr}", x[0]);
    let opts =
        Options { rtol: 1e-6, atol: 1e-6, max_steps: 10_000_000, ..Options::with_method(Method::Dop853) };
    let (xe, se) = integrate(&VanDerPol, opts, 0.0, &[2.0, 0.0], t1).unwrap();
    assert!((xe[0] - x[0]).abs() < 1e-5, "dop853 {} vs {}", xe[0], x[0]);
    assert!(se.accepted > 20 * s.accepted, "dop853 {se:?} vs ros34pw2 {s:?}");
    assert_eq!(jacs, s.accepted, "a Jacobian each step: {s:?}");
    eprintln!("ros34pw2 {s:?} ({jacs} Jacobians), dop853 {se:?}");
}

#[test]
fn on_a_non_stiff_problem_it_agrees_with_dop853_and_converges_at_order_3_whatever_w() {
    let x0 = [2.0, 0.0];
    let t1 = 5.0;
    let reference = Options { rtol: 1e-13, atol: 1e-13, ..Options::default() };
    let (xd, _) = integrate(&Pendulum { zero_w: false }, reference, 0.0, &x0, t1).unwrap();
    let (x, _, _) = run(&Pendulum { zero_w: false }, tol(1e-10), &x0, t1);
    assert!((x[0] - xd[0]).abs() < 1e-7 && (x[1] - xd[1]).abs() < 1e-7, "{x:?} vs dop853 {xd:?}");
    // steps of h and h / 2 (tolerances so loose that every step is accepted, h_max = h): the
    // error falls by 2^3, with W the Jacobian of the start kept throughout and with W = 0
    for zero_w in [false, true] {
        let err = |h: f64| {
            let o = RosenbrockOptions { rtol: 1e6, atol: 1e6, h_max: h, jacobian_age: usize::MAX };
            let (x, s, _) = run(&Pendulum { zero_w }, o, &x0, t1);
            assert_eq!(s.rejected, 0);
            (x[0] - xd[0]).abs().max((x[1] - xd[1]).abs())
        };
        let (e1, e2) = (err(0.05), err(0.025));
        let order = (e1 / e2).log2();
        assert!((order - 3.0).abs() < 0.3, "W = 0: {zero_w}: order {order} ({e1:e}, {e2:e})");
    }
}
