//! The stepper: one accepted step at a time, with dense output on the last step.
//! Step-size selection follows dopri5.f / dop853.f (HNW I, Sec. II.4); all scratch space
//! is allocated in [`Integrator::new`].

use super::control::{Controller, StepLimits, initial_step};
use super::error::NumError;
use super::method::{Method, Options};
use super::rk::{Stages, Tol, all_finite};
use super::system::OdeSystem;
use super::{dop853, dopri5, fixed};

/// Work counters since [`Integrator::new`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub rhs_evals: usize,
}

/// More rejections than this in one call of [`Integrator::step`] end it with
/// [`NumError::StepSizeTooSmall`].
const MAX_REJECTIONS: usize = 200;
/// Non-finite trial steps in a row tolerated (each shrinks h by fac_min) before
/// [`NumError::NonFinite`].
const MAX_NONFINITE: usize = 30;

/// A stepper with all scratch space allocated once (in new) for a given dim; no heap
/// allocation per step.
pub struct Integrator {
    opts: Options,
    dim: usize,
    t: f64,
    x: Vec<f64>,
    t_prev: f64,
    x_prev: Vec<f64>,
    /// Signed size of the last accepted step.
    h_last: f64,
    /// |h| proposed for the next step; 0 means "choose with HINIT".
    h_next: f64,
    /// Stage derivatives; k[0] = f(t_prev, x_prev) of the last step.
    k: Stages,
    ytmp: Vec<f64>,
    x_new: Vec<f64>,
    cont: Stages,
    /// k[0] = f(t, x).
    k1_valid: bool,
    /// k[end] = f(t, x) (FSAL stage, or Rk4's lazily computed end slope).
    end_valid: bool,
    cont_ready: bool,
    has_step: bool,
    ctrl: Controller,
    /// Fixed-step grid t_base + n dt, to avoid accumulating round-off in t.
    t_base: f64,
    n_fixed: u64,
    fixed_dir: f64,
    stats: Stats,
}

impl Integrator {
    pub fn new(options: Options, dim: usize) -> Self {
        let (n_k, n_cont, ctrl) = match options.method {
            Method::Euler => (1, 0, Controller::dopri5()),
            Method::Rk4 => (5, 0, Controller::dopri5()),
            Method::Dopri5 => (super::dopri5_coeffs::STAGES, dopri5::CONT, Controller::dopri5()),
            Method::Dop853 => (super::dop853_coeffs::STAGES, dop853::CONT, Controller::dop853()),
        };
        Integrator {
            opts: options,
            dim,
            t: 0.0,
            x: vec![0.0; dim],
            t_prev: 0.0,
            x_prev: vec![0.0; dim],
            h_last: 0.0,
            h_next: 0.0,
            k: Stages::new(n_k, dim),
            ytmp: vec![0.0; dim],
            x_new: vec![0.0; dim],
            cont: Stages::new(n_cont, dim),
            k1_valid: false,
            end_valid: false,
            cont_ready: false,
            has_step: false,
            ctrl,
            t_base: 0.0,
            n_fixed: 0,
            fixed_dir: 1.0,
            stats: Stats::default(),
        }
    }

    pub fn options(&self) -> &Options {
        &self.opts
    }

    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Restart at (t, x): forget FSAL stage / step history; the next step chooses its size
    /// with HINIT (adaptive methods).
    pub fn reset(&mut self, t: f64, x: &[f64]) {
        assert_eq!(x.len(), self.dim, "state length must equal the integrator's dim");
        self.t = t;
        self.t_prev = t;
        self.x.copy_from_slice(x);
        self.x_prev.copy_from_slice(x);
        self.h_last = 0.0;
        self.h_next = 0.0;
        self.k1_valid = false;
        self.end_valid = false;
        self.cont_ready = false;
        self.has_step = false;
        self.ctrl.reset();
        self.t_base = t;
        self.n_fixed = 0;
    }

    /// Restart at (t, x) after a small change of the state or of the system (a projection
    /// back onto constraints, a new piece of a piecewise-smooth input): like
    /// [`Integrator::reset`], but the next step starts from the step size the controller last
    /// proposed (and its error history) instead of HINIT's guess, so a run cut into many
    /// short pieces does not grow its step from scratch in each. Before any step it is
    /// [`Integrator::reset`].
    pub fn restart(&mut self, t: f64, x: &[f64]) {
        let (h_next, ctrl) = (self.h_next, self.ctrl);
        self.reset(t, x);
        self.h_next = h_next;
        self.ctrl = ctrl;
    }

    /// Set the current state in place (used after an impact); same as [`Integrator::reset`].
    pub fn set_state(&mut self, t: f64, x: &[f64]) {
        self.reset(t, x);
    }

    pub fn t(&self) -> f64 {
        self.t
    }
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    pub fn t_prev(&self) -> f64 {
        self.t_prev
    }
    pub fn x_prev(&self) -> &[f64] {
        &self.x_prev
    }
    /// Signed size of the last accepted step (0 before the first step).
    pub fn last_step_size(&self) -> f64 {
        self.h_last
    }
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Take ONE accepted step from the current (t, x) towards t_end (never past it),
    /// rejecting/retrying internally as needed. Afterwards the step's interval
    /// [t_prev(), t()] and its dense output are available. `t_end` may be infinite.
    /// With t_end == t() nothing is integrated and the "last step" is empty.
    pub fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_end: f64) -> Result<(), NumError> {
        debug_assert_eq!(sys.dim(), self.dim, "system dim differs from the integrator's");
        if t_end.is_nan() {
            return Err(NumError::NonFinite { t: self.t });
        }
        if t_end == self.t {
            self.t_prev = self.t;
            self.x_prev.copy_from_slice(&self.x);
            self.has_step = false;
            return Ok(());
        }
        self.has_step = false;
        self.begin_step(sys)?;
        let dir = if t_end > self.t { 1.0 } else { -1.0 };
        if self.opts.method.is_adaptive() {
            self.step_adaptive(sys, t_end, dir)
        } else {
            self.step_fixed(sys, t_end, dir)
        }
    }

    /// Index of the stage holding f(t_new, x_new) after a step, if the method has one.
    fn end_index(&self) -> Option<usize> {
        match self.opts.method {
            Method::Euler => None,
            Method::Rk4 => Some(4),
            Method::Dopri5 => Some(dopri5::END),
            Method::Dop853 => Some(dop853::END),
        }
    }

    /// Make k[0] = f(t, x), reusing the end stage of the last step when available (FSAL).
    fn begin_step<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), NumError> {
        if self.end_valid {
            if let Some(e) = self.end_index() {
                self.k.copy_row(e, 0);
                self.k1_valid = true;
            }
            self.end_valid = false;
        }
        if !self.k1_valid {
            if !all_finite(&self.x) {
                return Err(NumError::NonFinite { t: self.t });
            }
            sys.rhs(self.t, &self.x, self.k.row_mut(0));
            self.stats.rhs_evals += 1;
            if !all_finite(self.k.row(0)) {
                return Err(NumError::NonFinite { t: self.t });
            }
            self.k1_valid = true;
        }
        Ok(())
    }

    fn tol<S: OdeSystem + ?Sized>(&self, sys: &S) -> Tol {
        Tol { atol: self.opts.atol, rtol: self.opts.rtol, n_err: sys.error_dim().min(self.dim) }
    }

    /// Trial step of size h with k[0] = f(t, x) valid: fills x_new (and the stages);
    /// returns the scaled error (0 for the fixed-step methods).
    fn trial<S: OdeSystem + ?Sized>(&mut self, sys: &S, h: f64) -> f64 {
        let tol = self.tol(sys);
        let (t, x, k, xn, y) = (self.t, &self.x, &mut self.k, &mut self.x_new, &mut self.ytmp);
        match self.opts.method {
            Method::Euler => {
                fixed::euler(h, x, k.row(0), xn);
                0.0
            }
            Method::Rk4 => {
                fixed::rk4(sys, t, h, x, k, xn, y);
                self.stats.rhs_evals += 3;
                0.0
            }
            Method::Dopri5 => {
                self.stats.rhs_evals += dopri5::EVALS_PER_STEP;
                dopri5::attempt(sys, t, h, x, k, xn, y, tol)
            }
            Method::Dop853 => {
                self.stats.rhs_evals += dop853::EVALS_PER_STEP;
                dop853::attempt(sys, t, h, x, k, xn, y, tol)
            }
        }
    }

    /// Accept the trial step of size h ending at t_new.
    fn accept<S: OdeSystem + ?Sized>(&mut self, sys: &S, h: f64, t_new: f64) -> Result<(), NumError> {
        match self.opts.method {
            Method::Dop853 => {
                dop853::finish(sys, t_new, &self.x_new, &mut self.k);
                self.stats.rhs_evals += 1;
                self.end_valid = true;
            }
            Method::Dopri5 => self.end_valid = true,
            Method::Euler | Method::Rk4 => self.end_valid = false,
        }
        if let (true, Some(e)) = (self.end_valid, self.end_index())
            && !all_finite(self.k.row(e))
        {
            return Err(NumError::NonFinite { t: t_new });
        }
        self.t_prev = self.t;
        self.t = t_new;
        std::mem::swap(&mut self.x_prev, &mut self.x);
        std::mem::swap(&mut self.x, &mut self.x_new);
        self.h_last = h;
        self.k1_valid = false;
        self.cont_ready = false;
        self.has_step = true;
        self.stats.accepted += 1;
        Ok(())
    }

    fn step_adaptive<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_end: f64,
        dir: f64,
    ) -> Result<(), NumError> {
        if self.h_next == 0.0 {
            let lim = StepLimits {
                atol: self.opts.atol,
                rtol: self.opts.rtol,
                h_max: self.opts.h_max,
                order: self.opts.method.order(),
            };
            let n_err = self.tol(sys).n_err;
            let (x, k0) = (&self.x, self.k.row(0));
            let (ytmp, rest) = (&mut self.ytmp, &mut self.x_new);
            self.h_next = initial_step(sys, lim, n_err, self.t, x, k0, dir, ytmp, rest);
            self.stats.rhs_evals += 1;
        }
        let (mut n_rej, mut n_nonfinite) = (0, 0);
        loop {
            let mut h_abs = self.h_next.min(self.opts.h_max);
            let remaining = (t_end - self.t).abs();
            // dopri5.f: if (x + 1.01 h - xend) posneg > 0, step exactly to xend.
            let last = 1.01 * h_abs >= remaining;
            if last {
                h_abs = remaining;
            }
            // dopri5.f: 0.1 |h| <= |t| uround is an error, except for a (harmless) sliver of
            // a last step that lands on t_end.
            let too_small = !last && 0.1 * h_abs <= f64::EPSILON * self.t.abs();
            if too_small || n_rej > MAX_REJECTIONS || h_abs == 0.0 {
                return Err(NumError::StepSizeTooSmall { t: self.t, h: dir * h_abs });
            }
            if !last && h_abs < self.opts.h_min {
                return Err(NumError::StepBelowMinimum { t: self.t, h: dir * h_abs, h_min: self.opts.h_min });
            }
            let h = dir * h_abs;
            let err = self.trial(sys, h);
            let finite = err.is_finite() && all_finite(&self.x_new);
            if finite && err <= 1.0 {
                self.h_next = self.ctrl.accepted(err, h_abs);
                let t_new = if last { t_end } else { self.t + h };
                return self.accept(sys, h, t_new);
            }
            n_rej += 1;
            self.stats.rejected += 1;
            if finite {
                self.h_next = self.ctrl.rejected(err, h_abs);
            } else {
                n_nonfinite += 1;
                if n_nonfinite > MAX_NONFINITE {
                    return Err(NumError::NonFinite { t: self.t });
                }
                self.h_next = self.ctrl.rejected(f64::MAX, h_abs);
            }
        }
    }

    fn step_fixed<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_end: f64, dir: f64) -> Result<(), NumError> {
        let dt = self.opts.dt.abs();
        assert!(dt > 0.0 && dt.is_finite(), "fixed step dt must be positive and finite");
        if dir != self.fixed_dir {
            self.fixed_dir = dir;
            self.t_base = self.t;
            self.n_fixed = 0;
        }
        let n = self.n_fixed + 1;
        let mut t_new = self.t_base + dir * dt * n as f64;
        // Land exactly on t_end instead of passing it or leaving a sliver.
        let shortened = (t_end - t_new) * dir <= 1e-9 * dt;
        if shortened {
            t_new = t_end;
        }
        let h = t_new - self.t;
        self.trial(sys, h);
        if !all_finite(&self.x_new) {
            return Err(NumError::NonFinite { t: self.t });
        }
        self.accept(sys, h, t_new)?;
        if shortened {
            self.t_base = t_new;
            self.n_fixed = 0;
        } else {
            self.n_fixed = n;
        }
        Ok(())
    }

    /// One step of size exactly h without error control (for tests of the tableaux' order).
    #[doc(hidden)]
    pub fn step_uncontrolled<S: OdeSystem + ?Sized>(&mut self, sys: &S, h: f64) -> Result<(), NumError> {
        self.has_step = false;
        self.begin_step(sys)?;
        self.trial(sys, h);
        let t_new = self.t + h;
        self.accept(sys, h, t_new)
    }

    /// Dense output on the last step at time s in [t_prev, t] (extrapolates outside):
    /// writes the first out.len() components. Dopri5: dopri5.f CONTD5 (order 4);
    /// Dop853: dop853.f CONTD8 (order 7), its three extra stages computed on the first call
    /// per step; Rk4: cubic Hermite on (x, f) at both ends (f at the end is reused as the
    /// next step's first stage); Euler: linear. Before any step: the current state.
    pub fn dense<S: OdeSystem + ?Sized>(&mut self, sys: &S, s: f64, out: &mut [f64]) {
        let n = out.len();
        assert!(n <= self.dim, "dense output longer than the state");
        if !self.has_step {
            out.copy_from_slice(&self.x[..n]);
            return;
        }
        if s == self.t {
            out.copy_from_slice(&self.x[..n]);
            return;
        }
        if s == self.t_prev {
            out.copy_from_slice(&self.x_prev[..n]);
            return;
        }
        let h = self.h_last;
        let theta = (s - self.t_prev) / h;
        match self.opts.method {
            Method::Euler => fixed::linear(&self.x_prev, &self.x, theta, out),
            Method::Rk4 => {
                self.ensure_end_slope(sys);
                fixed::hermite(&self.x_prev, self.k.row(0), &self.x, self.k.row(4), h, theta, out);
            }
            Method::Dopri5 => {
                if !self.cont_ready {
                    dopri5::dense_coeffs(&self.x_prev, &self.x, h, &self.k, &mut self.cont);
                    self.cont_ready = true;
                }
                dopri5::dense_eval(&self.cont, theta, out);
            }
            Method::Dop853 => {
                if !self.cont_ready {
                    let (x0, x1) = (&self.x_prev, &self.x);
                    let (k, y, c) = (&mut self.k, &mut self.ytmp, &mut self.cont);
                    dop853::dense_coeffs(sys, self.t_prev, h, x0, x1, k, y, c);
                    self.stats.rhs_evals += dop853::EVALS_DENSE;
                    self.cont_ready = true;
                }
                dop853::dense_eval(&self.cont, theta, out);
            }
        }
    }

    /// Cheap interpolant for screening sign changes: the cubic Hermite interpolant on the
    /// step's end slopes for Dop853 (no extra evaluations), the dense output otherwise.
    pub fn dense_screen<S: OdeSystem + ?Sized>(&mut self, sys: &S, s: f64, out: &mut [f64]) {
        if self.has_step && self.opts.method == Method::Dop853 && !self.cont_ready {
            let h = self.h_last;
            let theta = (s - self.t_prev) / h;
            let (k0, k1) = (self.k.row(0), self.k.row(dop853::END));
            fixed::hermite(&self.x_prev, k0, &self.x, k1, h, theta, out);
        } else {
            self.dense(sys, s, out);
        }
    }

    /// True if [`Integrator::dense_screen`] currently is the dense output itself.
    pub fn screen_is_exact(&self) -> bool {
        self.opts.method != Method::Dop853 || self.cont_ready || !self.has_step
    }

    /// True once the dense-output coefficients of the last step have been computed
    /// (for Dop853: its three extra stages).
    pub fn dense_prepared(&self) -> bool {
        self.cont_ready
    }

    fn ensure_end_slope<S: OdeSystem + ?Sized>(&mut self, sys: &S) {
        if !self.end_valid {
            sys.rhs(self.t, &self.x, self.k.row_mut(4));
            self.stats.rhs_evals += 1;
            self.end_valid = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::{LimitCycle, PEND_T, Pendulum, limit_cycle_exact, pendulum_exact};
    use super::*;

    /// Max dense-output error over `npts` uniform points in [0, 10 T] for the pendulum.
    fn dense_error(method: Method, npts: usize) -> (f64, Stats) {
        let t1 = 10.0 * PEND_T;
        let mut integ = Integrator::new(Options::with_method(method), 2);
        integ.reset(0.0, &[2.0, 0.0]);
        let mut j = 0;
        let mut worst: f64 = 0.0;
        let mut out = [0.0; 2];
        while j < npts {
            integ.step(&Pendulum, t1).unwrap();
            loop {
                let s = if j + 1 == npts { t1 } else { t1 * j as f64 / (npts - 1) as f64 };
                if j >= npts || s > integ.t() {
                    break;
                }
                integ.dense(&Pendulum, s, &mut out);
                let e = pendulum_exact(s);
                worst = worst.max((out[0] - e[0]).abs()).max((out[1] - e[1]).abs());
                j += 1;
            }
        }
        (worst, integ.stats())
    }

    #[test]
    fn dop853_dense_output_pendulum_10_periods() {
        let (e, stats) = dense_error(Method::Dop853, 2001);
        assert!(e < 2e-8, "dop853 dense error {e:e}");
        eprintln!("dop853 dense error {e:e}, {stats:?}");
        // Global error at the step ends alone, for comparison.
        let mut integ = Integrator::new(Options::default(), 2);
        integ.reset(0.0, &[2.0, 0.0]);
        let mut g: f64 = 0.0;
        while integ.t() < 10.0 * PEND_T {
            integ.step(&Pendulum, 10.0 * PEND_T).unwrap();
            let e = pendulum_exact(integ.t());
            g = g.max((integ.x()[0] - e[0]).abs()).max((integ.x()[1] - e[1]).abs());
        }
        eprintln!("dop853 step-end error {g:e}");
    }

    #[test]
    fn dopri5_dense_output_pendulum_10_periods() {
        let (e, _) = dense_error(Method::Dopri5, 2001);
        assert!(e < 5e-7, "dopri5 dense error {e:e}");
    }

    #[test]
    fn rk4_and_euler_dense_output() {
        let opts = Options { dt: 0.01, ..Options::with_method(Method::Rk4) };
        let mut integ = Integrator::new(opts, 2);
        integ.reset(0.0, &[0.2, 0.0]);
        let mut out = [0.0; 2];
        let mut worst: f64 = 0.0;
        while integ.t() < 2.0 {
            integ.step(&LimitCycle, 2.0).unwrap();
            let s = 0.5 * (integ.t_prev() + integ.t());
            integ.dense(&LimitCycle, s, &mut out);
            let e = limit_cycle_exact(0.2, s);
            worst = worst.max((out[0] - e[0]).abs()).max((out[1] - e[1]).abs());
        }
        // Hermite interpolation error ~ h^4 / 384 |x''''|.
        assert!(worst < 1e-9, "rk4 hermite {worst:e}");
        // The end slope computed for the dense output is reused: 4 evaluations per step.
        // (+1: the end slope of the last step.)
        assert_eq!(integ.stats().rhs_evals, 4 * integ.stats().accepted + 1);
        let mut eu = Integrator::new(Options { dt: 0.5, ..Options::with_method(Method::Euler) }, 2);
        eu.reset(0.0, &[1.0, 0.0]);
        eu.step(&LimitCycle, 10.0).unwrap();
        eu.dense(&LimitCycle, 0.25, &mut out);
        assert_eq!(out, [1.0, 0.25]);
    }

    #[test]
    fn dense_endpoints_and_lazy_extra_stages() {
        for method in Method::ALL {
            let mut integ = Integrator::new(Options { dt: 0.1, ..Options::with_method(method) }, 2);
            integ.reset(0.0, &[2.0, 0.0]);
            let mut out = [0.0; 2];
            integ.dense(&Pendulum, 0.0, &mut out);
            assert_eq!(out, [2.0, 0.0], "before the first step: current state");
            integ.step(&Pendulum, 5.0).unwrap();
            let before = integ.stats().rhs_evals;
            integ.dense(&Pendulum, integ.t(), &mut out);
            assert_eq!(out, integ.x());
            integ.dense(&Pendulum, integ.t_prev(), &mut out);
            assert_eq!(out, integ.x_prev());
            assert_eq!(integ.stats().rhs_evals, before, "{method}: endpoints cost nothing");
            let mid = 0.5 * (integ.t_prev() + integ.t());
            let mut one = [0.0; 1];
            integ.dense(&Pendulum, mid, &mut one);
            let after_first = integ.stats().rhs_evals;
            integ.dense(&Pendulum, mid, &mut out);
            assert_eq!(one[0], out[0]);
            assert_eq!(integ.stats().rhs_evals, after_first, "{method}: second call is free");
            if method == Method::Dop853 {
                assert_eq!(after_first - before, 3);
            }
        }
        // Without dense calls Dop853 spends 12 evaluations per accepted step (+1 initial
        // slope and +1 for HINIT) and 11 per rejected step.
        let opts = Options::default();
        let (_, s) =
            super::super::integrate::integrate(&Pendulum, opts, 0.0, &[2.0, 0.0], 10.0 * PEND_T).unwrap();
        assert_eq!(s.rhs_evals, 12 * s.accepted + 11 * s.rejected + 2);
    }

    #[test]
    fn lands_on_t_end_respects_h_max_and_runs_backwards() {
        let opts = Options { h_max: 0.05, ..Options::default() };
        let mut integ = Integrator::new(opts, 2);
        integ.reset(1.0, &[2.0, 0.0]);
        let mut n = 0;
        while integ.t() < 2.0 {
            integ.step(&Pendulum, 2.0).unwrap();
            assert!(integ.t() - integ.t_prev() <= 0.05 + 1e-15);
            assert!(integ.t() <= 2.0);
            n += 1;
        }
        assert_eq!(integ.t(), 2.0);
        assert!(n >= 20);
        // t_end == t: nothing happens, the last step is empty.
        let x = integ.x().to_vec();
        integ.step(&Pendulum, 2.0).unwrap();
        assert_eq!((integ.t(), integ.t_prev(), integ.x()), (2.0, 2.0, &x[..]));
        // A last step of one ulp is taken, not reported as too small.
        let t_sliver = f64::from_bits(2.0f64.to_bits() + 1);
        integ.step(&Pendulum, t_sliver).unwrap();
        assert_eq!(integ.t(), t_sliver);
        // Backwards to 0 recovers the exact solution.
        integ.set_state(PEND_T, &pendulum_exact(PEND_T));
        while integ.t() > 0.0 {
            integ.step(&Pendulum, 0.0).unwrap();
        }
        assert_eq!(integ.t(), 0.0);
        assert!((integ.x()[0] - 2.0).abs() < 1e-8 && integ.x()[1].abs() < 1e-8);
        for m in [Method::Euler, Method::Rk4] {
            let o = Options { dt: 0.3, ..Options::with_method(m) };
            let mut f = Integrator::new(o, 2);
            f.reset(0.0, &[2.0, 0.0]);
            let mut steps = 0;
            while f.t() != 1.0 {
                f.step(&Pendulum, 1.0).unwrap();
                steps += 1;
            }
            assert_eq!(steps, 4, "{m}: 0.3, 0.6, 0.9, 1.0");
            assert!((f.t_prev() - 0.9).abs() < 1e-15);
        }
    }
}
