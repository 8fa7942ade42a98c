//! A linearly implicit stepper for stiff systems: the Rosenbrock-W method ROS34PW2 of Rang &
//! Angermann (BIT Numer. Math. 45, 2005, 761-787), 4 stages, order 3 with an embedded
//! order-2 solution for the step size, L-stable and stiffly accurate. A step of size `h`
//! from `(t, x)` solves, with a matrix `W` in place of the Jacobian `f_x` (HNW II,
//! Sec. IV.7, (7.4)),
//!
//! `(1 - h gamma W) k_i = h f(t + alpha_i h, x + sum_{j<i} alpha_ij k_j) + h W sum_{j<i} gamma_ij k_j`,
//!
//! `x_1 = x + sum b_i k_i`, and the error estimate `x_1 - x^_1 = sum (b_i - b^_i) k_i`.
//! As a W-method its order conditions hold for any `W` (Steihaug & Wolfbrandt 1979), so `W`
//! may be kept over many steps, and the time derivative `f_t` is left out of it (the method
//! on the autonomous system in `(t, x)`, whose `W` has a zero `t` column): a Jacobian is
//! computed when the stepper starts and again only where a step with an older one is
//! rejected. `W` near `f_x` keeps the step stable on the stiff components, which sets the
//! step of an explicit method there; the step then follows the accuracy asked.
//!
//! The Jacobian is the system's own ([`StiffSystem::jacobian`]) or forward differences, one
//! evaluation of `f` a column (`delta_j = sqrt(eps max(1e-5, |x_j|))`, as in Hairer's
//! RADAU5); each step factors `1 - h gamma W` by LU with partial pivoting ([`super::lu`]).

// the tableau as Rang & Angermann publish it, to 16 digits
#![allow(clippy::excessive_precision)]

use super::control::{Controller, StepLimits, initial_step};
use super::error::NumError;
use super::integrator::Stats;
use super::lu::{lu_factor, lu_solve};
use super::rk::{all_finite, weighted_sum_sq};
use super::system::OdeSystem;

/// A system that may give its own Jacobian to [`Rosenbrock`].
pub trait StiffSystem: OdeSystem {
    /// `f_x(t, x)` into `jac` (row-major, `dim x dim`) and true, or false to have the stepper
    /// take forward differences.
    fn jacobian(&self, _t: f64, _x: &[f64], _jac: &mut [f64]) -> bool {
        false
    }
}

/// ROS34PW2's `gamma` (the diagonal): the root of `x^3 - 3 x^2 + 3 x / 2 - 1 / 6` that makes
/// the method L-stable.
const GAMMA: f64 = 4.358_665_215_084_590e-1;
/// `alpha_ij`, `j < i`, row by row (Rang & Angermann 2005, Table 4.1 of ROS34PW2).
const ALPHA: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [8.717_330_430_169_180e-1, 0.0, 0.0],
    [8.445_706_001_536_942e-1, -1.129_906_423_648_419e-1, 0.0],
    [0.0, 0.0, 1.0],
];
/// `gamma_ij`, `j < i`.
const GAMMA_IJ: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [-8.717_330_430_169_180e-1, 0.0, 0.0],
    [-9.033_805_701_304_408e-1, 5.418_067_238_809_533e-2, 0.0],
    [2.421_238_070_609_535e-1, -1.223_250_583_904_515, 5.452_602_553_351_021e-1],
];
/// Weights of the order-3 solution (`b_i = alpha_4i + gamma_4i`: stiffly accurate).
const B: [f64; 4] = [2.421_238_070_609_535e-1, -1.223_250_583_904_515, 1.545_260_255_335_102, GAMMA];
/// Weights of the embedded order-2 solution.
const B_HAT: [f64; 4] =
    [3.781_090_314_581_937e-1, -9.604_229_221_242_318e-2, 5.0e-1, 2.179_332_607_542_295e-1];
/// `alpha_i = sum_j alpha_ij`: where each stage evaluates `f` in the step.
const C: [f64; 4] = [0.0, 8.717_330_430_169_180e-1, 7.315_799_577_888_523e-1, 1.0];
/// Stages, and evaluations of `f` a step (the first is `f(t, x)`).
const STAGES: usize = 4;
/// More rejections than this in one call of [`Rosenbrock::step`] end it.
const MAX_REJECTIONS: usize = 200;

/// Tolerances and step limits of [`Rosenbrock`].
#[derive(Clone, Copy, Debug)]
pub struct RosenbrockOptions {
    pub rtol: f64,
    pub atol: f64,
    pub h_max: f64,
    /// A Jacobian is computed again once `W` is this many accepted steps old (and where a
    /// step with an older one is rejected); `usize::MAX`: only then.
    pub jacobian_age: usize,
}

/// The ROS34PW2 stepper, every buffer allocated in [`Rosenbrock::new`].
pub struct Rosenbrock {
    opts: RosenbrockOptions,
    dim: usize,
    t: f64,
    x: Vec<f64>,
    x_new: Vec<f64>,
    /// `f(t, x)`, valid while `f0_valid`.
    f0: Vec<f64>,
    f0_valid: bool,
    /// `W` (row-major) and whether it is `f_x` at the current `(t, x)`.
    jac: Vec<f64>,
    jac_valid: bool,
    jac_fresh: bool,
    /// Accepted steps since `W` was computed.
    jac_age: usize,
    /// `1 - h gamma W` factored, and its pivots.
    lu: Vec<f64>,
    piv: Vec<usize>,
    /// The stages `k_i`, one after another.
    k: Vec<f64>,
    ytmp: Vec<f64>,
    ftmp: Vec<f64>,
    err: Vec<f64>,
    h_next: f64,
    ctrl: Controller,
    stats: Stats,
    jacobians: usize,
}

impl Rosenbrock {
    pub fn new(opts: RosenbrockOptions, dim: usize) -> Rosenbrock {
        Rosenbrock {
            opts,
            dim,
            t: 0.0,
            x: vec![0.0; dim],
            x_new: vec![0.0; dim],
            f0: vec![0.0; dim],
            f0_valid: false,
            jac: vec![0.0; dim * dim],
            jac_valid: false,
            jac_fresh: false,
            jac_age: 0,
            lu: vec![0.0; dim * dim],
            piv: vec![0; dim],
            k: vec![0.0; STAGES * dim],
            ytmp: vec![0.0; dim],
            ftmp: vec![0.0; dim],
            err: vec![0.0; dim],
            h_next: 0.0,
            ctrl: Controller::ros34pw2(),
            stats: Stats::default(),
            jacobians: 0,
        }
    }

    /// Start afresh at `(t, x)`: the next step computes a Jacobian and chooses its size with
    /// HINIT.
    pub fn reset(&mut self, t: f64, x: &[f64]) {
        assert_eq!(x.len(), self.dim, "state length must equal the stepper's dim");
        self.t = t;
        self.x.copy_from_slice(x);
        self.f0_valid = false;
        self.jac_valid = false;
        self.jac_fresh = false;
        self.h_next = 0.0;
        self.ctrl.reset();
    }

    /// Go on from `(t, x)` after a small change of the state or of the system (a projection
    /// back onto constraints, a new piece of a piecewise-smooth input): the step size, the
    /// controller's history and `W` are kept (a W-method needs no fresh Jacobian; a rejected
    /// step computes one). Before any step it is [`Rosenbrock::reset`].
    pub fn restart(&mut self, t: f64, x: &[f64]) {
        let (h, ctrl, valid) = (self.h_next, self.ctrl, self.jac_valid);
        self.reset(t, x);
        self.h_next = h;
        self.ctrl = ctrl;
        self.jac_valid = valid;
    }

    /// Compute a Jacobian before the next step (after a change of the system that moves its
    /// stiff directions: a new set of constraints).
    pub fn refresh_jacobian(&mut self) {
        self.jac_valid = false;
    }

    pub fn t(&self) -> f64 {
        self.t
    }
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// Steps and evaluations of `f` (the forward differences' included).
    pub fn stats(&self) -> Stats {
        self.stats
    }
    /// Jacobians computed.
    pub fn jacobians(&self) -> usize {
        self.jacobians
    }

    fn ensure_f0<S: StiffSystem + ?Sized>(&mut self, sys: &S) -> Result<(), NumError> {
        if !self.f0_valid {
            if !all_finite(&self.x) {
                return Err(NumError::NonFinite { t: self.t });
            }
            sys.rhs(self.t, &self.x, &mut self.f0);
            self.stats.rhs_evals += 1;
            if !all_finite(&self.f0) {
                return Err(NumError::NonFinite { t: self.t });
            }
            self.f0_valid = true;
        }
        Ok(())
    }

    /// `W = f_x(t, x)`, the system's or by forward differences.
    fn update_jacobian<S: StiffSystem + ?Sized>(&mut self, sys: &S) {
        self.jacobians += 1;
        self.jac_valid = true;
        self.jac_fresh = true;
        self.jac_age = 0;
        if sys.jacobian(self.t, &self.x, &mut self.jac) {
            return;
        }
        let n = self.dim;
        self.ytmp.copy_from_slice(&self.x);
        for j in 0..n {
            let xj = self.x[j];
            let delta = (f64::EPSILON * xj.abs().max(1e-5)).sqrt();
            self.ytmp[j] = xj + delta;
            sys.rhs(self.t, &self.ytmp, &mut self.ftmp);
            self.stats.rhs_evals += 1;
            self.ytmp[j] = xj;
            let inv = 1.0 / delta;
            for i in 0..n {
                self.jac[i * n + j] = (self.ftmp[i] - self.f0[i]) * inv;
            }
        }
    }

    /// One trial step of size `h` into `x_new`; returns the scaled error (infinite if the
    /// step could not be taken: a singular `1 - h gamma W` or a non-finite stage).
    fn attempt<S: StiffSystem + ?Sized>(&mut self, sys: &S, h: f64) -> f64 {
        let n = self.dim;
        let hg = h * GAMMA;
        for (i, (m, w)) in self.lu.chunks_exact_mut(n).zip(self.jac.chunks_exact(n)).enumerate() {
            for (mj, wj) in m.iter_mut().zip(w) {
                *mj = -hg * wj;
            }
            m[i] += 1.0;
        }
        if !lu_factor(&mut self.lu, &mut self.piv, n) {
            return f64::INFINITY;
        }
        for i in 0..STAGES {
            let (done, rest) = self.k.split_at_mut(i * n);
            let ki = &mut rest[..n];
            if i == 0 {
                for (k, f) in ki.iter_mut().zip(&self.f0) {
                    *k = h * f;
                }
            } else {
                // the stage's argument, and sum_j gamma_ij k_j (into err, as scratch)
                self.ytmp.copy_from_slice(&self.x);
                self.err.fill(0.0);
                for (j, kj) in done.chunks_exact(n).enumerate() {
                    let (a, g) = (ALPHA[i][j], GAMMA_IJ[i][j]);
                    for ((y, e), k) in self.ytmp.iter_mut().zip(self.err.iter_mut()).zip(kj) {
                        *y += a * k;
                        *e += g * k;
                    }
                }
                sys.rhs(self.t + C[i] * h, &self.ytmp, &mut self.ftmp);
                self.stats.rhs_evals += 1;
                for (r, (k, f)) in self.jac.chunks_exact(n).zip(ki.iter_mut().zip(&self.ftmp)) {
                    let wg: f64 = r.iter().zip(&self.err).map(|(w, g)| w * g).sum();
                    *k = h * (f + wg);
                }
            }
            lu_solve(&self.lu, &self.piv, ki, n);
            if !all_finite(ki) {
                return f64::INFINITY;
            }
        }
        self.x_new.copy_from_slice(&self.x);
        self.err.fill(0.0);
        for (i, ki) in self.k.chunks_exact(n).enumerate() {
            let (b, e) = (B[i], B[i] - B_HAT[i]);
            for ((x, d), k) in self.x_new.iter_mut().zip(self.err.iter_mut()).zip(ki) {
                *x += b * k;
                *d += e * k;
            }
        }
        let m = sys.error_dim().min(n);
        let (o, r) = (self.opts.atol, self.opts.rtol);
        (weighted_sum_sq(&self.err[..m], &self.x[..m], &self.x_new[..m], o, r) / m as f64).sqrt()
    }

    /// Take one accepted step from `(t, x)` towards `t_end` (never past it; `t_end > t`).
    pub fn step<S: StiffSystem + ?Sized>(&mut self, sys: &S, t_end: f64) -> Result<(), NumError> {
        debug_assert_eq!(sys.dim(), self.dim, "system dim differs from the stepper's");
        if t_end.is_nan() {
            return Err(NumError::NonFinite { t: self.t });
        }
        if t_end <= self.t {
            return Ok(());
        }
        self.ensure_f0(sys)?;
        if !self.jac_valid || self.jac_age >= self.opts.jacobian_age {
            self.update_jacobian(sys);
        }
        if self.h_next == 0.0 {
            let lim =
                StepLimits { atol: self.opts.atol, rtol: self.opts.rtol, h_max: self.opts.h_max, order: 3 };
            let m = sys.error_dim().min(self.dim);
            let (x, f0) = (&self.x, &self.f0);
            self.h_next = initial_step(sys, lim, m, self.t, x, f0, 1.0, &mut self.ytmp, &mut self.ftmp);
            self.stats.rhs_evals += 1;
        }
        let mut rejections = 0;
        loop {
            let mut h = self.h_next.min(self.opts.h_max);
            let remaining = t_end - self.t;
            let last = 1.01 * h >= remaining;
            if last {
                h = remaining;
            }
            if (!last && 0.1 * h <= f64::EPSILON * self.t.abs()) || rejections > MAX_REJECTIONS || h == 0.0 {
                return Err(NumError::StepSizeTooSmall { t: self.t, h });
            }
            let err = self.attempt(sys, h);
            if err <= 1.0 && all_finite(&self.x_new) {
                self.h_next = self.ctrl.accepted(err, h);
                self.t = if last { t_end } else { self.t + h };
                std::mem::swap(&mut self.x, &mut self.x_new);
                self.f0_valid = false;
                self.jac_fresh = false;
                self.jac_age += 1;
                self.stats.accepted += 1;
                return Ok(());
            }
            rejections += 1;
            self.stats.rejected += 1;
            self.h_next = self.ctrl.rejected(if err.is_finite() { err } else { f64::MAX }, h);
            if !self.jac_fresh {
                self.update_jacobian(sys);
            }
        }
    }
}
