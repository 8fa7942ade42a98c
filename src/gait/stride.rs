//! The stride function: the Poincare map from just after one heel strike to just after the
//! next (McGeer 1991, Sec. 1, eqs. 1-7; Garcia 1998, Sec. 3), with its exact Jacobian.

use crate::hybrid::{Outcome, StepEnd, StepOptions, run_step, stride_options, switch_loss};
use crate::num::{Integrator, Options};
use crate::walkers::Walker;
use std::fmt;

/// One stride from a start-of-step state.
#[derive(Clone, Debug, PartialEq)]
pub struct Stride<const N: usize> {
    /// State just after the next heel strike.
    pub next: [f64; N],
    /// State just before it.
    pub pre: [f64; N],
    /// Step period.
    pub period: f64,
    /// Energy lost at the impacts inside the step before heel strike (the knee strike).
    pub switch_loss: f64,
    /// Work of the actuators that have no closed form for it (a PD torque, a feedback law),
    /// integrated along the step; `None` for a walker without them.
    pub actuator_work: Option<f64>,
    /// `d next / d start`, when asked for.
    pub jacobian: Option<[[f64; N]; N]>,
}

/// Why a stride did not reach heel strike.
#[derive(Clone, Debug, PartialEq)]
pub struct StrideFailure(pub Outcome);

impl StrideFailure {
    /// True when the stride ran out of its work budget (integrator steps, smallest step)
    /// rather than falling: a nearby start will not do better, so a search stops.
    pub fn is_budget(&self) -> bool {
        matches!(self.0, Outcome::IntegratorFailed { .. })
    }
}

impl fmt::Display for StrideFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// The state magnitude an absolute tolerance is written for: a start state with a smaller
/// non-zero component tightens the absolute tolerance.
const STATE_SCALE: f64 = 1e-3;

/// Components below this are taken for zeros (a fixed point at the origin, a state that has
/// settled to round-off), not for a small scale: they leave the absolute tolerance alone,
/// which is already tightened at most a factor 1e-6.
const NEGLIGIBLE: f64 = 1e-9;

/// The factor on the absolute tolerance for a stride from `x`: `s / 0.001`, rounded down to a
/// power of ten, when the smallest non-negligible component `s` of `x` is below 0.001 (at most a
/// factor 1e-6). On a slope of 1e-6 the simplest walker's `phi_dot` is 2e-6 at heel strike, and
/// an absolute tolerance of 1e-10 would leave its long gait's `theta*` wrong by 3e-6 relative.
/// It depends on the state alone, so the same stride is integrated the same way whatever the
/// walker's parameters; in powers of ten, so it changes only rarely along a Newton iteration.
pub fn atol_factor(x: &[f64]) -> f64 {
    let smallest =
        x.iter().map(|v| v.abs()).filter(|v| *v > NEGLIGIBLE && v.is_finite()).fold(f64::INFINITY, f64::min);
    if smallest >= STATE_SCALE {
        return 1.0;
    }
    10f64.powf((smallest / STATE_SCALE).log10().floor()).max(1e-6)
}

/// The stride function of a walker, with its integrators allocated once (again only when the
/// start state's scale asks for another absolute tolerance, `atol_factor`).
pub struct StrideMap<'a, W, const N: usize> {
    pub walker: &'a W,
    options: Options,
    factor: f64,
    plain: Integrator,
    with_sens: Integrator,
}

impl<'a, W: Walker<N>, const N: usize> StrideMap<'a, W, N> {
    pub fn new(walker: &'a W, options: Options) -> Self {
        let options = stride_options(options, walker.step_time_limit());
        StrideMap {
            walker,
            options,
            factor: 1.0,
            plain: Integrator::new(options, N),
            with_sens: Integrator::new(options, N + N * N),
        }
    }

    /// `P(x)`.
    pub fn stride(&mut self, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run(x, false)
    }

    /// `P(x)` and `DP(x)`.
    pub fn stride_with_jacobian(&mut self, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run(x, true)
    }

    /// `P(x)` of another walker of the same kind (the same walker on another slope, for
    /// rough terrain), with this map's integrators.
    pub fn stride_of(&mut self, walker: &W, x: &[f64; N]) -> Result<Stride<N>, StrideFailure> {
        self.run_walker(walker, x, false)
    }

    fn run(&mut self, x: &[f64; N], sensitivities: bool) -> Result<Stride<N>, StrideFailure> {
        self.run_walker(self.walker, x, sensitivities)
    }

    fn run_walker(
        &mut self,
        walker: &W,
        x: &[f64; N],
        sensitivities: bool,
    ) -> Result<Stride<N>, StrideFailure> {
        let time_limit = walker.step_time_limit();
        let factor = atol_factor(x);
        if factor != self.factor {
            let scaled = Options { atol: self.options.atol * factor, ..self.options };
            self.plain = Integrator::new(scaled, N);
            self.with_sens = Integrator::new(scaled, N + N * N);
            self.factor = factor;
        }
        let opts = StepOptions { time_limit, sample_dt: None, sensitivities };
        let integ = if sensitivities { &mut self.with_sens } else { &mut self.plain };
        let res = run_step(walker, integ, x, &opts);
        match res.end {
            StepEnd::HeelStrike { time, pre, post, jacobian, actuator_work } => Ok(Stride {
                next: post,
                pre,
                period: time,
                switch_loss: switch_loss(&res.events),
                actuator_work,
                jacobian,
            }),
            StepEnd::Fell { guard, time, .. } => {
                Err(StrideFailure(Outcome::Fell { guard: guard.into(), step: 0, time }))
            }
            StepEnd::TimeLimit { .. } => Err(StrideFailure(Outcome::NoHeelStrike { step: 0, time_limit })),
            StepEnd::NonFinite { time } => Err(StrideFailure(Outcome::NonFinite { step: 0, time })),
            StepEnd::Integrator(e) => Err(StrideFailure(Outcome::IntegratorFailed { step: 0, error: e })),
        }
    }

    /// `DP(x)` by central finite differences with step `h` (for checking the exact Jacobian).
    pub fn jacobian_fd(&mut self, x: &[f64; N], h: f64) -> Result<[[f64; N]; N], StrideFailure> {
        let mut jac = [[0.0; N]; N];
        for j in 0..N {
            let (mut xp, mut xm) = (*x, *x);
            xp[j] += h;
            xm[j] -= h;
            let p = self.stride(&xp)?.next;
            let m = self.stride(&xm)?.next;
            for i in 0..N {
                jac[i][j] = (p[i] - m[i]) / (2.0 * h);
            }
        }
        Ok(jac)
    }
}
