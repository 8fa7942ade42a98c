//! Checks that stepping, dense output and event location do not allocate.

use ambler::num::{
    Direction, Integrator, Method, OdeSystem, Options, Rosenbrock, RosenbrockOptions, StiffSystem,
    locate_event,
};
#[path = "support/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::allocs;

/// A chain of n coupled pendulums.
struct Chain(usize);

impl OdeSystem for Chain {
    fn dim(&self) -> usize {
        2 * self.0
    }
    fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        let n = self.0;
        let (q, p) = x.split_at(n);
        let (dq, dp) = dx.split_at_mut(n);
        dq.copy_from_slice(p);
        for i in 0..n {
            let left = if i > 0 { q[i - 1] } else { 0.0 };
            let right = if i + 1 < n { q[i + 1] } else { 0.0 };
            dp[i] = -q[i].sin() + 0.1 * (left - 2.0 * q[i] + right);
        }
    }
}

#[test]
fn stepping_dense_and_events_do_not_allocate() {
    for method in [Method::Euler, Method::Rk4, Method::Dopri5, Method::Dop853] {
        for n in [1, 50] {
            let sys = Chain(n);
            let mut x0 = vec![0.0; 2 * n];
            x0[0] = 1.0;
            let opts = Options { dt: 1e-2, ..Options::with_method(method) };
            let mut integ = Integrator::new(opts, sys.dim());
            let mut out = vec![0.0; sys.dim()];
            integ.reset(0.0, &x0);
            let before = allocs();
            let mut events = 0;
            while integ.t() < 20.0 {
                integ.step(&sys, 20.0).unwrap();
                let mid = 0.5 * (integ.t_prev() + integ.t());
                integ.dense(&sys, mid, &mut out);
                if locate_event(&mut integ, &sys, |x| x[0], Direction::Either, 1, &mut out).is_some() {
                    events += 1;
                }
            }
            integ.reset(0.0, &x0);
            integ.step(&sys, 1.0).unwrap();
            assert_eq!(allocs(), before, "{method} dim {}: allocation while stepping", 2 * n);
            assert!(events > 0);
        }
    }
}

impl StiffSystem for Chain {}

#[test]
fn rosenbrock_stepping_does_not_allocate() {
    for n in [1, 20] {
        let sys = Chain(n);
        let mut x0 = vec![0.0; 2 * n];
        x0[0] = 1.0;
        let mut r = Rosenbrock::new(
            RosenbrockOptions { rtol: 1e-8, atol: 1e-8, h_max: f64::INFINITY, jacobian_age: usize::MAX },
            sys.dim(),
        );
        r.reset(0.0, &x0);
        let before = allocs();
        while r.t() < 20.0 {
            r.step(&sys, 20.0).unwrap();
        }
        let x = [0.5; 40];
        r.restart(0.0, &x[..2 * n]);
        r.step(&sys, 1.0).unwrap();
        assert_eq!(allocs(), before, "dim {}: allocation while stepping", 2 * n);
        assert!(r.jacobians() >= 1);
    }
}
